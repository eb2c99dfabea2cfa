// Whether this machine delivers IPv4 multicast over the loopback interface at all, probed with
// plain POSIX sockets (none of our code), so that a multicast test can tell "not supported here"
// (skip, saying so) from "our transport is broken" (fail).
#pragma once

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <string>

namespace test_multicast {

/// @return "" when a datagram sent to `group` with IP_MULTICAST_IF 127.0.0.1 comes back to a
///         socket that joined the group on 127.0.0.1 within 1 s; otherwise why not.
inline std::string loopback_unsupported(const char* group) {
  struct Fd {
    int fd;
    ~Fd() {
      if (fd >= 0) ::close(fd);
    }
  };
  auto fail = [](const char* what) { return std::string(what) + ": " + std::strerror(errno); };
  Fd rx{::socket(AF_INET, SOCK_DGRAM, 0)};
  Fd tx{::socket(AF_INET, SOCK_DGRAM, 0)};
  if (rx.fd < 0 || tx.fd < 0) return fail("socket");
  sockaddr_in any{};
  any.sin_family = AF_INET;
  any.sin_addr.s_addr = htonl(INADDR_ANY);
  if (::bind(rx.fd, reinterpret_cast<sockaddr*>(&any), sizeof any) != 0) return fail("bind");
  socklen_t len = sizeof any;
  if (::getsockname(rx.fd, reinterpret_cast<sockaddr*>(&any), &len) != 0) return fail("getsockname");
  ip_mreq mreq{};
  ::inet_pton(AF_INET, group, &mreq.imr_multiaddr);
  ::inet_pton(AF_INET, "127.0.0.1", &mreq.imr_interface);
  if (::setsockopt(rx.fd, IPPROTO_IP, IP_ADD_MEMBERSHIP, &mreq, sizeof mreq) != 0) {
    return fail("IP_ADD_MEMBERSHIP on 127.0.0.1");
  }
  in_addr lo{};
  ::inet_pton(AF_INET, "127.0.0.1", &lo);
  const unsigned char on = 1;
  if (::setsockopt(tx.fd, IPPROTO_IP, IP_MULTICAST_IF, &lo, sizeof lo) != 0) return fail("IP_MULTICAST_IF");
  if (::setsockopt(tx.fd, IPPROTO_IP, IP_MULTICAST_LOOP, &on, sizeof on) != 0) return fail("IP_MULTICAST_LOOP");
  sockaddr_in to{};
  to.sin_family = AF_INET;
  to.sin_port = any.sin_port;
  to.sin_addr = mreq.imr_multiaddr;
  const char byte = 1;
  if (::sendto(tx.fd, &byte, 1, 0, reinterpret_cast<sockaddr*>(&to), sizeof to) != 1) {
    return fail("sendto the group");
  }
  pollfd p{rx.fd, POLLIN, 0};
  if (::poll(&p, 1, 1000) != 1) return "no datagram looped back within 1 s";
  char got = 0;
  if (::recv(rx.fd, &got, 1, 0) != 1) return fail("recv");
  return "";
}

}  // namespace test_multicast
