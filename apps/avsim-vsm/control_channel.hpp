// avsim-vsm's control channel transport: a listening stream socket (TCP "HOST:PORT", or a unix
// socket "unix:/path") taking any number of clients, and optionally the console (standard input,
// replies on standard output). Lines in, one reply line out per line; never blocks.
//
// Example:
//   avsim_vsm_app::ControlChannel ch{"127.0.0.1:0", false};
//   std::cout << ch.address();  // "127.0.0.1:40123"
//   ch.add_fds(fds);            // poll() them with the others
//   ch.service([](std::string_view line) { return std::string("ok"); });
#pragma once

#include <poll.h>

#include <functional>
#include <string>
#include <string_view>
#include <vector>

namespace avsim_vsm_app {

/// The socket and console side of the control channel. Not copyable.
class ControlChannel {
 public:
  /// Carries out one line; returns its reply (no newline; empty: no reply).
  using Handler = std::function<std::string(std::string_view line)>;

  /// @param address "" (no socket), "HOST:PORT" (TCP; HOST an IPv4 address or a name such as
  ///        localhost; PORT 0 picks a free one), or "unix:PATH" (a unix socket; an existing
  ///        socket file at PATH is replaced, the file is removed at the end).
  /// @param console also read lines from standard input (replies on standard output).
  /// @throws std::runtime_error naming the address when it cannot be parsed, resolved or bound.
  ControlChannel(const std::string& address, bool console);
  ~ControlChannel();
  ControlChannel(const ControlChannel&) = delete;
  ControlChannel& operator=(const ControlChannel&) = delete;
  ControlChannel(ControlChannel&&) = delete;
  ControlChannel& operator=(ControlChannel&&) = delete;

  /// @return the bound address ("127.0.0.1:40123", "unix:/tmp/x.sock"), empty with no socket.
  [[nodiscard]] const std::string& address() const { return address_; }
  /// @return the number of connected clients.
  [[nodiscard]] std::size_t clients() const { return clients_.size(); }

  /// Appends the descriptors to wait on (POLLIN).
  void add_fds(std::vector<pollfd>& fds) const;
  /// Accepts waiting clients, reads what they sent and answers every complete line (lines of
  /// more than 64 KiB are answered with an error and dropped). Never blocks, never throws.
  void service(const Handler& handler);

 private:
  struct Client {
    int fd{-1};
    std::string in;
    bool console{false};
    bool closing{false};
  };
  void serve(Client& c, const Handler& handler);
  static void reply(const Client& c, const std::string& text);

  int listen_fd_{-1};
  std::string address_;
  std::string unix_path_;
  std::vector<Client> clients_;
};

}  // namespace avsim_vsm_app
