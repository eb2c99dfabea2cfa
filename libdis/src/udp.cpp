// POSIX IPv4 UDP socket for DIS.
#include "dis/udp.hpp"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netdb.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <utility>

namespace dis {
namespace {

std::string sys_error() { return std::strerror(errno); }

sockaddr_in resolve(const std::string& host, std::uint16_t port) {
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_port = htons(port);
  if (inet_pton(AF_INET, host.c_str(), &a.sin_addr) == 1) return a;
  addrinfo hints{};
  hints.ai_family = AF_INET;
  hints.ai_socktype = SOCK_DGRAM;
  addrinfo* res = nullptr;
  if (getaddrinfo(host.c_str(), nullptr, &hints, &res) != 0 || res == nullptr)
    throw SocketError("DIS: cannot resolve host '" + host + "'");
  a.sin_addr = reinterpret_cast<sockaddr_in*>(res->ai_addr)->sin_addr;
  freeaddrinfo(res);
  return a;
}

}  // namespace

Endpoint Endpoint::parse(const std::string& text) {
  Endpoint e;
  const auto colon = text.rfind(':');
  e.host = text.substr(0, colon);
  if (e.host.empty()) throw std::invalid_argument("DIS address '" + text + "': empty host");
  if (colon != std::string::npos) {
    const std::string p = text.substr(colon + 1);
    char* end = nullptr;
    const long v = std::strtol(p.c_str(), &end, 10);
    if (p.empty() || *end != '\0' || v < 1 || v > 65535)
      throw std::invalid_argument("DIS address '" + text + "': port '" + p +
                                  "' is not a number in 1..65535");
    e.port = static_cast<std::uint16_t>(v);
  }
  return e;
}

UdpSocket UdpSocket::sender(const Endpoint& to, bool broadcast) {
  UdpSocket s;
  s.fd_ = ::socket(AF_INET, SOCK_DGRAM, 0);
  if (s.fd_ < 0) throw SocketError("DIS: socket(): " + sys_error());
  const sockaddr_in a = resolve(to.host, to.port);
  const bool bcast = broadcast || (ntohl(a.sin_addr.s_addr) & 0xFFu) == 0xFFu;
  if (bcast) {
    int on = 1;
    if (setsockopt(s.fd_, SOL_SOCKET, SO_BROADCAST, &on, sizeof on) != 0)
      throw SocketError("DIS: SO_BROADCAST for " + to.host + ": " + sys_error());
  }
  int size = 4 * 1024 * 1024;
  (void)setsockopt(s.fd_, SOL_SOCKET, SO_SNDBUF, &size, sizeof size);
  static_assert(sizeof(sockaddr_in) <= sizeof(s.to_));
  std::memcpy(s.to_, &a, sizeof a);
  s.has_to_ = true;
  return s;
}

UdpSocket UdpSocket::receiver(std::uint16_t port, const std::string& bind_address,
                              int receive_buffer_bytes) {
  UdpSocket s;
  s.fd_ = ::socket(AF_INET, SOCK_DGRAM, 0);
  if (s.fd_ < 0) throw SocketError("DIS: socket(): " + sys_error());
  int on = 1;
  (void)setsockopt(s.fd_, SOL_SOCKET, SO_REUSEADDR, &on, sizeof on);
  // Not SO_REUSEPORT: Linux would share unicast datagrams out among the sockets on the port.
  (void)setsockopt(s.fd_, SOL_SOCKET, SO_RCVBUF, &receive_buffer_bytes, sizeof receive_buffer_bytes);
  sockaddr_in a = resolve(bind_address, port);
  if (::bind(s.fd_, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0)
    throw SocketError("DIS: bind " + bind_address + ":" + std::to_string(port) + ": " + sys_error());
  const int flags = fcntl(s.fd_, F_GETFL, 0);
  (void)fcntl(s.fd_, F_SETFL, flags | O_NONBLOCK);
  return s;
}

UdpSocket::UdpSocket(UdpSocket&& o) noexcept
    : fd_(std::exchange(o.fd_, -1)), has_to_(o.has_to_), send_failures_(o.send_failures_) {
  std::memcpy(to_, o.to_, sizeof to_);
}

UdpSocket& UdpSocket::operator=(UdpSocket&& o) noexcept {
  if (this != &o) {
    if (fd_ >= 0) ::close(fd_);
    fd_ = std::exchange(o.fd_, -1);
    has_to_ = o.has_to_;
    send_failures_ = o.send_failures_;
    std::memcpy(to_, o.to_, sizeof to_);
  }
  return *this;
}

UdpSocket::~UdpSocket() {
  if (fd_ >= 0) ::close(fd_);
}

bool UdpSocket::send(std::span<const std::uint8_t> bytes) {
  if (!has_to_) {
    ++send_failures_;
    return false;
  }
  const auto n = ::sendto(fd_, bytes.data(), bytes.size(), 0,
                          reinterpret_cast<const sockaddr*>(to_), sizeof(sockaddr_in));
  if (n != static_cast<ssize_t>(bytes.size())) {
    ++send_failures_;
    return false;
  }
  return true;
}

long UdpSocket::receive(std::span<std::uint8_t> buffer) {
  const auto n = ::recv(fd_, buffer.data(), buffer.size(), MSG_DONTWAIT);
  return n < 0 ? -1 : static_cast<long>(n);
}

std::uint16_t UdpSocket::local_port() const {
  sockaddr_in a{};
  socklen_t n = sizeof a;
  if (::getsockname(fd_, reinterpret_cast<sockaddr*>(&a), &n) != 0) return 0;
  return ntohs(a.sin_port);
}

bool UdpSocket::wait(int timeout_ms) {
  pollfd p{fd_, POLLIN, 0};
  return ::poll(&p, 1, timeout_ms) > 0;
}

}  // namespace dis
