// avsim-cucs's command input from standard input, never blocking the CUCS loop: on a terminal
// (and built with GNU readline) with line editing and a history kept in
// $AVSIM_CUCS_HISTORY or ~/.avsim_cucs_history (500 lines); otherwise plain lines.
//
// Example:
//   LineInput in{true};
//   pollfd p{in.fd(), POLLIN, 0};
//   if (::poll(&p, 1, 10) > 0) in.read([&](const std::string& line) { console.add_line(line); });
#pragma once

#include <functional>
#include <string>

namespace avsim_cucs {

/// Standard input as command lines. One instance at a time (readline's state is global).
class LineInput {
 public:
  /// @param interactive read stdin at all; line editing only when it is also a terminal.
  explicit LineInput(bool interactive);
  ~LineInput();
  LineInput(const LineInput&) = delete;
  LineInput& operator=(const LineInput&) = delete;

  /// @return the descriptor to poll (-1 once closed or when not interactive).
  [[nodiscard]] int fd() const { return open_ ? 0 : -1; }
  /// @return false once standard input has ended.
  [[nodiscard]] bool open() const { return open_; }
  /// @return true when lines are edited with readline.
  [[nodiscard]] bool editing() const { return editing_; }
  /// Reads what is waiting (call when fd() is readable) and passes each complete line on;
  /// at end of input a last partial line is passed on and open() becomes false.
  void read(const std::function<void(const std::string&)>& on_line);

 private:
  bool open_{false};
  bool editing_{false};
  std::string pending_;
  std::string history_file_;
};

}  // namespace avsim_cucs
