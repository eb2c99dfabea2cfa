// avsim-cucs's command input (line_input.hpp): readline's callback interface on a terminal,
// plain reads otherwise.
#include "line_input.hpp"

#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <vector>

#ifdef AVSIM_HAVE_READLINE
#include <readline/history.h>
#include <readline/readline.h>
#endif

namespace avsim_cucs {

namespace {

#ifdef AVSIM_HAVE_READLINE
// readline calls a plain function: the lines it completes wait here for LineInput::read().
std::vector<std::string>* g_lines = nullptr;
bool g_eof = false;
void on_readline(char* line) {
  if (!line) {
    g_eof = true;
    return;
  }
  if (*line) add_history(line);
  if (g_lines) g_lines->emplace_back(line);
  std::free(line);
}
#endif

}  // namespace

LineInput::LineInput(bool interactive) : open_(interactive) {
#ifdef AVSIM_HAVE_READLINE
  if (interactive && ::isatty(STDIN_FILENO) == 1 && ::isatty(STDOUT_FILENO) == 1) {
    editing_ = true;
    if (const char* f = std::getenv("AVSIM_CUCS_HISTORY"); f && *f) {
      history_file_ = f;
    } else if (const char* home = std::getenv("HOME"); home && *home) {
      history_file_ = std::string(home) + "/.avsim_cucs_history";
    }
    using_history();
    stifle_history(500);
    if (!history_file_.empty()) (void)read_history(history_file_.c_str());
    rl_callback_handler_install("cucs> ", on_readline);
  }
#endif
}

LineInput::~LineInput() {
#ifdef AVSIM_HAVE_READLINE
  if (editing_) {
    rl_callback_handler_remove();
    if (!history_file_.empty()) (void)write_history(history_file_.c_str());
    std::fputs("\n", stdout);
  }
#endif
}

void LineInput::read(const std::function<void(const std::string&)>& on_line) {
  if (!open_) return;
#ifdef AVSIM_HAVE_READLINE
  if (editing_) {
    std::vector<std::string> lines;
    g_lines = &lines;
    g_eof = false;
    rl_callback_read_char();
    g_lines = nullptr;
    for (const std::string& l : lines) on_line(l);
    if (g_eof) open_ = false;
    return;
  }
#endif
  char buf[4096];
  const ssize_t n = ::read(STDIN_FILENO, buf, sizeof buf);
  if (n <= 0) {
    open_ = false;
    if (!pending_.empty()) on_line(pending_);
    pending_.clear();
    return;
  }
  pending_.append(buf, static_cast<std::size_t>(n));
  for (std::size_t nl; (nl = pending_.find('\n')) != std::string::npos;) {
    on_line(pending_.substr(0, nl));
    pending_.erase(0, nl + 1);
  }
}

}  // namespace avsim_cucs
