/// @file
/// vsm::UdpTransport: UDP/IPv4 over POSIX sockets, unicast, broadcast and multicast.
///
/// One non-blocking socket serves every peer (one socket set for many CUCS): the VSM learns each
/// CUCS's address from the datagrams it receives and answers there. Multicast: join groups to
/// receive datagrams sent to them (e.g. discovery to 224.10.10.10:4586), and send to a group
/// address like any other endpoint.
///
/// Threading: no thread is started. receive() drains the socket on the calling thread (call it
/// from your loop, e.g. through Vsm::service()); send() returns WouldBlock instead of blocking;
/// wait_readable() sleeps in poll(2) until a datagram arrives (Vsm::service_wait() uses it).
/// Thread-compatible: one instance per thread.
///
/// Options (slot table):
/// | option              | type     | default   | meaning                                         |
/// |---------------------|----------|-----------|-------------------------------------------------|
/// | bind_address        | string   | "0.0.0.0" | local IPv4 address (or host name, e.g. localhost) to bind |
/// | port                | uint16   | 4586      | local port (0 = any free port)                  |
/// | multicast_groups    | strings  | none      | IPv4 groups joined for receiving                 |
/// | multicast_interface | string   | "0.0.0.0" | interface address for joins and multicast sends  |
/// | multicast_ttl       | int      | 1         | IP_MULTICAST_TTL of sent datagrams (0..255)      |
/// | multicast_loopback  | bool     | true      | IP_MULTICAST_LOOP                                |
/// | allow_broadcast     | bool     | true      | SO_BROADCAST, to send to 255.255.255.255         |
/// | reuse_address       | bool     | true      | SO_REUSEADDR (several listeners on one group)    |
/// | receive_buffer_bytes| int      | 1 MiB     | SO_RCVBUF requested (0 = system default)         |
///
///     vsm::UdpOptions o; o.bind_address = "127.0.0.1"; o.port = 4586;
///     vsm::UdpTransport udp{o};
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "vsm/transport.hpp"

namespace vsm {

/// UdpTransport options; see the slot table in the file comment.
struct UdpOptions {
  std::string bind_address{"0.0.0.0"};
  std::uint16_t port{4586};
  std::vector<std::string> multicast_groups;
  std::string multicast_interface{"0.0.0.0"};
  int multicast_ttl{1};
  bool multicast_loopback{true};
  bool allow_broadcast{true};
  bool reuse_address{true};
  int receive_buffer_bytes{1 << 20};
  /// @param error receives the first problem (may be null). @return true when valid.
  [[nodiscard]] bool is_valid(std::string* error) const;
};

/// UDP transport (see file comment).
class UdpTransport final : public Transport {
 public:
  /// Open, configure and bind the socket, join the groups.
  /// @throws vsm::Error naming the option and the system error when any step fails.
  explicit UdpTransport(const UdpOptions& options);
  ~UdpTransport() override;
  [[nodiscard]] SendResult send(std::span<const std::uint8_t> datagram,
                                const Endpoint& to) override;
  std::size_t receive(const ReceiveHandler& handler, std::size_t max_datagrams) override;
  /// @return the bound address and port (the real port when options.port was 0).
  [[nodiscard]] Endpoint local_endpoint() const override { return local_; }
  /// Sleep in poll(2) until the socket is readable or timeout_s passes (sub-millisecond
  /// resolution). Interrupted by a signal: returns false early.
  /// @param timeout_s longest wait [s]; <= 0 only checks.
  /// @return true when a datagram is waiting.
  bool wait_readable(double timeout_s) override;
  /// @return the socket descriptor, e.g. for poll()/select() in the caller's loop.
  [[nodiscard]] int native_handle() const { return fd_; }
  /// @return receive errors other than "nothing waiting" since construction.
  [[nodiscard]] std::uint64_t receive_errors() const { return receive_errors_; }

 private:
  int fd_{-1};
  Endpoint local_;
  std::uint64_t receive_errors_{0};
};

}  // namespace vsm
