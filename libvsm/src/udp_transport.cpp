// UDP/IPv4 transport over POSIX sockets: non-blocking, polled.
#include "vsm/udp_transport.hpp"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <ctime>
#include <cstring>

#include "vsm/error.hpp"

namespace vsm {
namespace {

bool parse_ipv4(const std::string& s, std::uint32_t& out) {
  in_addr a{};
  if (inet_pton(AF_INET, s.c_str(), &a) != 1) return false;
  out = ntohl(a.s_addr);
  return true;
}

// The bind address: dotted, or a host name such as localhost (its first IPv4 address).
bool bind_ipv4(const std::string& s, std::uint32_t& out) {
  if (parse_ipv4(s, out)) return true;
  if (s.empty() || s.find(':') != std::string::npos) return false;
  try {
    out = Endpoint::resolve(s).address;
    return true;
  } catch (const Error&) {
    return false;
  }
}

sockaddr_in to_sockaddr(const Endpoint& e) {
  sockaddr_in sa{};
  sa.sin_family = AF_INET;
  sa.sin_addr.s_addr = htonl(e.address);
  sa.sin_port = htons(e.port);
  return sa;
}

}  // namespace

bool UdpOptions::is_valid(std::string* error) const {
  auto bad = [&](const std::string& what) {
    if (error) *error = "UdpOptions: " + what;
    return false;
  };
  std::uint32_t a = 0;
  if (!bind_ipv4(bind_address, a)) {
    return bad("bind_address \"" + bind_address + "\" is not an IPv4 address or a host name that resolves to one");
  }
  if (!parse_ipv4(multicast_interface, a)) {
    return bad("multicast_interface \"" + multicast_interface + "\" is not IPv4");
  }
  for (const auto& g : multicast_groups) {
    if (!parse_ipv4(g, a) || (a >> 28) != 0xE) {
      return bad("multicast group \"" + g + "\" is not an IPv4 multicast address");
    }
  }
  if (multicast_ttl < 0 || multicast_ttl > 255) return bad("multicast_ttl must be 0..255");
  if (receive_buffer_bytes < 0) return bad("receive_buffer_bytes must be >= 0");
  return true;
}

UdpTransport::UdpTransport(const UdpOptions& o) {
  std::string why;
  if (!o.is_valid(&why)) throw Error(why);
  auto sys_fail = [&](const std::string& step) {
    const std::string msg = "UdpTransport: " + step + ": " + std::strerror(errno);
    if (fd_ >= 0) ::close(fd_);
    fd_ = -1;
    throw Error(msg);
  };
  fd_ = ::socket(AF_INET, SOCK_DGRAM, 0);
  if (fd_ < 0) sys_fail("socket()");
  const int one = 1;
  if (o.reuse_address && ::setsockopt(fd_, SOL_SOCKET, SO_REUSEADDR, &one, sizeof one) != 0) {
    sys_fail("SO_REUSEADDR");
  }
  if (o.allow_broadcast && ::setsockopt(fd_, SOL_SOCKET, SO_BROADCAST, &one, sizeof one) != 0) {
    sys_fail("SO_BROADCAST");
  }
  if (o.receive_buffer_bytes > 0) {
    // Best effort: the kernel caps it at net.core.rmem_max.
    (void)::setsockopt(fd_, SOL_SOCKET, SO_RCVBUF, &o.receive_buffer_bytes,
                       sizeof o.receive_buffer_bytes);
  }
  const int flags = ::fcntl(fd_, F_GETFL, 0);
  if (flags < 0 || ::fcntl(fd_, F_SETFL, flags | O_NONBLOCK) != 0) sys_fail("O_NONBLOCK");
  Endpoint bind_at;
  (void)bind_ipv4(o.bind_address, bind_at.address);
  bind_at.port = o.port;
  sockaddr_in sa = to_sockaddr(bind_at);
  if (::bind(fd_, reinterpret_cast<sockaddr*>(&sa), sizeof sa) != 0) {
    sys_fail("bind(" + bind_at.to_string() + ")");
  }
  socklen_t len = sizeof sa;
  if (::getsockname(fd_, reinterpret_cast<sockaddr*>(&sa), &len) != 0) sys_fail("getsockname()");
  local_.address = ntohl(sa.sin_addr.s_addr);
  local_.port = ntohs(sa.sin_port);

  std::uint32_t iface = 0;
  (void)parse_ipv4(o.multicast_interface, iface);
  in_addr if_addr{};
  if_addr.s_addr = htonl(iface);
  if (::setsockopt(fd_, IPPROTO_IP, IP_MULTICAST_IF, &if_addr, sizeof if_addr) != 0) {
    sys_fail("IP_MULTICAST_IF " + o.multicast_interface);
  }
  const unsigned char ttl = static_cast<unsigned char>(o.multicast_ttl);
  if (::setsockopt(fd_, IPPROTO_IP, IP_MULTICAST_TTL, &ttl, sizeof ttl) != 0) {
    sys_fail("IP_MULTICAST_TTL");
  }
  const unsigned char loop = o.multicast_loopback ? 1 : 0;
  if (::setsockopt(fd_, IPPROTO_IP, IP_MULTICAST_LOOP, &loop, sizeof loop) != 0) {
    sys_fail("IP_MULTICAST_LOOP");
  }
  for (const auto& g : o.multicast_groups) {
    std::uint32_t group = 0;
    (void)parse_ipv4(g, group);
    ip_mreq m{};
    m.imr_multiaddr.s_addr = htonl(group);
    m.imr_interface.s_addr = htonl(iface);
    if (::setsockopt(fd_, IPPROTO_IP, IP_ADD_MEMBERSHIP, &m, sizeof m) != 0) {
      sys_fail("IP_ADD_MEMBERSHIP " + g + " on " + o.multicast_interface);
    }
  }
}

UdpTransport::~UdpTransport() {
  if (fd_ >= 0) ::close(fd_);
}

SendResult UdpTransport::send(std::span<const std::uint8_t> datagram, const Endpoint& to) {
  if (datagram.size() > 65507) return SendResult::TooLarge;
  const sockaddr_in sa = to_sockaddr(to);
  const ssize_t n = ::sendto(fd_, datagram.data(), datagram.size(), 0,
                             reinterpret_cast<const sockaddr*>(&sa), sizeof sa);
  if (n == static_cast<ssize_t>(datagram.size())) return SendResult::Sent;
  if (n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK || errno == ENOBUFS)) {
    return SendResult::WouldBlock;
  }
  if (n < 0 && errno == EMSGSIZE) return SendResult::TooLarge;
  return SendResult::Failed;
}

std::size_t UdpTransport::receive(const ReceiveHandler& handler, std::size_t max_datagrams) {
  std::uint8_t buf[65536];
  std::size_t count = 0;
  while (count < max_datagrams) {
    sockaddr_in sa{};
    socklen_t len = sizeof sa;
    const ssize_t n =
        ::recvfrom(fd_, buf, sizeof buf, 0, reinterpret_cast<sockaddr*>(&sa), &len);
    if (n < 0) {
      if (errno == EINTR) continue;
      if (errno == EAGAIN || errno == EWOULDBLOCK) break;
      ++receive_errors_;
      if (errno == ECONNREFUSED) continue;  // an ICMP error from an earlier send: skip it
      break;
    }
    Endpoint from;
    from.address = ntohl(sa.sin_addr.s_addr);
    from.port = ntohs(sa.sin_port);
    handler(std::span<const std::uint8_t>(buf, static_cast<std::size_t>(n)), from);
    ++count;
  }
  return count;
}

bool UdpTransport::wait_readable(double timeout_s) {
  pollfd p{fd_, POLLIN, 0};
  timespec ts{0, 0};
  if (timeout_s > 0.0) {  // false for NaN too
    const double t = std::min(timeout_s, 86400.0);
    ts.tv_sec = static_cast<time_t>(t);
    ts.tv_nsec = static_cast<long>((t - static_cast<double>(ts.tv_sec)) * 1e9);
    if (ts.tv_nsec > 999999999L) ts.tv_nsec = 999999999L;
  }
  const int n = ::ppoll(&p, 1, &ts, nullptr);
  return n > 0 && (p.revents & (POLLIN | POLLERR)) != 0;
}

}  // namespace vsm
