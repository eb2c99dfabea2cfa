// avsim-vsm's control channel sockets and console (control_channel.hpp).
#include "control_channel.hpp"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netdb.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/un.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <iostream>
#include <stdexcept>

namespace avsim_vsm_app {

namespace {

constexpr std::size_t kMaxLine = 64 * 1024;

void set_nonblocking(int fd) { ::fcntl(fd, F_SETFL, ::fcntl(fd, F_GETFL, 0) | O_NONBLOCK); }

[[noreturn]] void fail(const std::string& address, const std::string& what) {
  throw std::runtime_error("--control=" + address + ": " + what);
}

}  // namespace

ControlChannel::ControlChannel(const std::string& address, bool console) {
  if (console) {
    Client c;
    c.fd = STDIN_FILENO;
    c.console = true;
    clients_.push_back(c);
  }
  if (address.empty()) return;
  if (address.rfind("unix:", 0) == 0) {
    unix_path_ = address.substr(5);
    sockaddr_un sa{};
    if (unix_path_.empty() || unix_path_.size() >= sizeof sa.sun_path) {
      fail(address, "a unix socket path of 1.." + std::to_string(sizeof sa.sun_path - 1) + " characters");
    }
    struct stat st {};
    if (::stat(unix_path_.c_str(), &st) == 0) {
      if (!S_ISSOCK(st.st_mode)) fail(address, "'" + unix_path_ + "' exists and is not a socket");
      ::unlink(unix_path_.c_str());
    }
    sa.sun_family = AF_UNIX;
    std::memcpy(sa.sun_path, unix_path_.c_str(), unix_path_.size());
    listen_fd_ = ::socket(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0);
    if (listen_fd_ < 0 || ::bind(listen_fd_, reinterpret_cast<sockaddr*>(&sa), sizeof sa) != 0 ||
        ::listen(listen_fd_, 8) != 0) {
      const std::string why = std::strerror(errno);
      if (listen_fd_ >= 0) ::close(listen_fd_);
      listen_fd_ = -1;
      unix_path_.clear();
      fail(address, why);
    }
    address_ = address;
  } else {
    const std::size_t colon = address.rfind(':');
    if (colon == std::string::npos || colon == 0) fail(address, "expected HOST:PORT or unix:PATH");
    const std::string host = address.substr(0, colon);
    const std::string port_text = address.substr(colon + 1);
    if (port_text.empty() || port_text.size() > 5 || port_text.find_first_not_of("0123456789") != std::string::npos ||
        std::stoi(port_text) > 65535) {
      fail(address, "port '" + port_text + "' is not 0..65535");
    }
    addrinfo hints{};
    hints.ai_family = AF_INET;
    hints.ai_socktype = SOCK_STREAM;
    addrinfo* found = nullptr;
    if (const int rc = ::getaddrinfo(host.c_str(), nullptr, &hints, &found); rc != 0 || !found) {
      fail(address, "cannot resolve '" + host + "' to an IPv4 address (" + ::gai_strerror(rc) + ")");
    }
    sockaddr_in sa = *reinterpret_cast<sockaddr_in*>(found->ai_addr);
    ::freeaddrinfo(found);
    sa.sin_port = htons(static_cast<std::uint16_t>(std::stoi(port_text)));
    listen_fd_ = ::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
    const int one = 1;
    if (listen_fd_ >= 0) ::setsockopt(listen_fd_, SOL_SOCKET, SO_REUSEADDR, &one, sizeof one);
    if (listen_fd_ < 0 || ::bind(listen_fd_, reinterpret_cast<sockaddr*>(&sa), sizeof sa) != 0 ||
        ::listen(listen_fd_, 8) != 0) {
      const std::string why = std::strerror(errno);
      if (listen_fd_ >= 0) ::close(listen_fd_);
      listen_fd_ = -1;
      fail(address, why);
    }
    socklen_t len = sizeof sa;
    ::getsockname(listen_fd_, reinterpret_cast<sockaddr*>(&sa), &len);
    char ip[INET_ADDRSTRLEN] = {};
    ::inet_ntop(AF_INET, &sa.sin_addr, ip, sizeof ip);
    address_ = std::string(ip) + ":" + std::to_string(ntohs(sa.sin_port));
  }
  set_nonblocking(listen_fd_);
}

ControlChannel::~ControlChannel() {
  for (const Client& c : clients_) {
    if (!c.console) ::close(c.fd);
  }
  if (listen_fd_ >= 0) ::close(listen_fd_);
  if (!unix_path_.empty()) ::unlink(unix_path_.c_str());
}

void ControlChannel::add_fds(std::vector<pollfd>& fds) const {
  if (listen_fd_ >= 0) fds.push_back({listen_fd_, POLLIN, 0});
  for (const Client& c : clients_) fds.push_back({c.fd, POLLIN, 0});
}

void ControlChannel::reply(const Client& c, const std::string& text) {
  if (text.empty()) return;
  const std::string line = text + "\n";
  if (c.console) {
    std::cout << line << std::flush;
    return;
  }
  // The socket is non-blocking: a reply that does not fit the socket's send buffer (a client that
  // stopped reading) is cut short rather than stalling the simulation.
  std::size_t done = 0;
  while (done < line.size()) {
    const ssize_t n = ::send(c.fd, line.data() + done, line.size() - done, MSG_NOSIGNAL | MSG_DONTWAIT);
    if (n <= 0) break;
    done += static_cast<std::size_t>(n);
  }
}

void ControlChannel::serve(Client& c, const Handler& handler) {
  char buf[4096];
  for (;;) {
    pollfd p{c.fd, POLLIN, 0};
    if (::poll(&p, 1, 0) <= 0) break;  // nothing waiting (the console's stdin stays blocking)
    const ssize_t n = ::read(c.fd, buf, sizeof buf);
    if (n == 0 || (n < 0 && errno != EINTR && errno != EAGAIN)) {
      c.closing = true;
      break;
    }
    if (n < 0) break;
    c.in.append(buf, static_cast<std::size_t>(n));
    std::size_t start = 0;
    for (std::size_t nl; (nl = c.in.find('\n', start)) != std::string::npos; start = nl + 1) {
      const std::string_view line(c.in.data() + start, nl - start);
      const std::string r = handler(line);
      reply(c, r);
      if (r == "ok bye") c.closing = !c.console;
    }
    c.in.erase(0, start);
    if (c.in.size() > kMaxLine) {
      reply(c, "error line longer than 65536 bytes dropped");
      c.in.clear();
    }
    if (c.closing) break;
  }
}

void ControlChannel::service(const Handler& handler) {
  if (listen_fd_ >= 0) {
    // Non-blocking: a client that stops reading its replies must not stall the simulation.
    for (int fd; (fd = ::accept4(listen_fd_, nullptr, nullptr, SOCK_CLOEXEC | SOCK_NONBLOCK)) >= 0;) {
      Client c;
      c.fd = fd;
      clients_.push_back(c);
    }
  }
  for (std::size_t i = 0; i < clients_.size(); ++i) serve(clients_[i], handler);
  for (std::size_t i = clients_.size(); i-- > 0;) {
    if (clients_[i].closing) {
      if (!clients_[i].console) ::close(clients_[i].fd);
      clients_.erase(clients_.begin() + static_cast<std::ptrdiff_t>(i));
    }
  }
}

}  // namespace avsim_vsm_app
