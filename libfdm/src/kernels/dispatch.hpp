#pragma once
// The dispatch of libfdm's two interpreters (the function batch of math/function_batch.cpp and the
// systems row of systems/systems.cpp): how an operation goes on to the next one's code.
//
// Each interpreter lists its labels once, as an X-macro of (index, label) entries, and writes
// the jump to the next operation with the macros below:
//   - threaded (GCC and Clang, unless AVSIM_FDM_PORTABLE_KERNELS): every operation stores the
//     address of its label (labels as values, a GNU extension), and the jump is one indirect
//     jump, predicted per operation; AVSIM_FDM_THREADED_DISPATCH is defined;
//   - portable (standard C++): the jump goes to one switch on the operation's index, whose
//     cases jump to the same labels. The operations' code is the same; only the way to it
//     changes, so the results are the same to the bit (slower: one shared, less predictable
//     jump).
//
//   #define MY_LABELS(X) X(0, op_add) X(1, op_end)
//   #if defined(AVSIM_FDM_THREADED_DISPATCH)
//     static const void* const kLabels[] = {MY_LABELS(AVSIM_FDM_LABEL_ADDRESS)};
//   #endif
//   ...
//   dispatch: switch (op->kind) { MY_LABELS(AVSIM_FDM_LABEL_CASE) }

#if !defined(AVSIM_FDM_PORTABLE_KERNELS) && defined(__GNUC__)
#define AVSIM_FDM_THREADED_DISPATCH 1
/// A label table's entry: the address of `label` (GCC's and Clang's labels as values).
#define AVSIM_FDM_LABEL_ADDRESS(index, label) &&label,
#endif

/// A dispatch switch's case: operation `index` runs at `label`.
#define AVSIM_FDM_LABEL_CASE(index, label) \
  case index:                              \
    goto label;
