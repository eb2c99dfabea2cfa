/// @file
/// A small IPv4 UDP socket for DIS traffic: a sender to a unicast or broadcast address (SO_BROADCAST
/// is set when the address is a broadcast one, or when asked), and a non-blocking receiver bound
/// to a port (SO_REUSEADDR: several programs on one machine can listen to one exercise's
/// broadcast; a unicast datagram reaches only one of them).
#pragma once

#include <cstdint>
#include <span>
#include <stdexcept>
#include <string>

namespace dis {

/// Socket failures (open, bind, bad address), with the address and the system's reason.
class SocketError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Where PDUs go, parsed from "HOST:PORT" or "HOST" (port 3000).
struct Endpoint {
  std::string host{"127.0.0.1"};
  std::uint16_t port{3000};
  /// Parses "HOST[:PORT]". @throws std::invalid_argument naming the text when malformed.
  static Endpoint parse(const std::string& text);
};

/// One UDP socket (move-only; closed when destroyed).
class UdpSocket {
 public:
  /// A socket that sends to `to` (its host an IPv4 address or a name; "255.255.255.255" or a
  /// subnet broadcast address needs `broadcast`, which is also set for .255 addresses).
  /// @throws SocketError.
  static UdpSocket sender(const Endpoint& to, bool broadcast = false);
  /// A non-blocking socket bound to `port` on `bind_address` ("0.0.0.0": all interfaces), with a
  /// receive buffer of at least `receive_buffer_bytes`. @throws SocketError.
  static UdpSocket receiver(std::uint16_t port, const std::string& bind_address = "0.0.0.0",
                            int receive_buffer_bytes = 4 * 1024 * 1024);

  UdpSocket(UdpSocket&& other) noexcept;
  UdpSocket& operator=(UdpSocket&& other) noexcept;
  UdpSocket(const UdpSocket&) = delete;
  UdpSocket& operator=(const UdpSocket&) = delete;
  ~UdpSocket();

  /// Sends one datagram to the sender's endpoint. @return false when the system refused it
  /// (e.g. buffer full); counted in send_failures().
  bool send(std::span<const std::uint8_t> bytes);
  /// Receives one waiting datagram into `buffer`. @return its size, or -1 when none is waiting.
  long receive(std::span<std::uint8_t> buffer);
  /// Waits up to `timeout_ms` for a datagram. @return true when one is waiting.
  bool wait(int timeout_ms);
  [[nodiscard]] std::size_t send_failures() const { return send_failures_; }
  [[nodiscard]] int fd() const { return fd_; }
  /// @return the local port the socket is bound to (0 when not bound).
  [[nodiscard]] std::uint16_t local_port() const;

 private:
  UdpSocket() = default;
  int fd_{-1};
  unsigned char to_[16]{};  // sockaddr_in of the destination
  bool has_to_{false};
  std::size_t send_failures_{0};
};

}  // namespace dis
