/// @file
/// Datagram transports for the VSM and the CUCS helper: the abstract vsm::Transport, the IPv4
/// vsm::Endpoint, and an in-memory network for tests (vsm::InMemoryNetwork). The UDP transport
/// is in "vsm/udp_transport.hpp".
///
/// A transport moves whole datagrams; it neither parses nor frames them. Everything is polled:
/// receive() hands over what has arrived, on the caller's thread, and returns; send() never
/// blocks. No transport starts a thread. wait_readable(timeout) lets a loop sleep until a
/// datagram arrives (UDP: poll(2) on the socket; in memory: never blocks).
///
///     vsm::InMemoryNetwork net;
///     auto a = net.attach(vsm::Endpoint::parse("10.0.0.1:4586"));
///     auto b = net.attach(vsm::Endpoint::parse("10.0.0.2:4587"));
///     std::uint8_t bytes[3] = {1, 2, 3};
///     (void)a->send(bytes, b->local_endpoint());
///     b->receive([](std::span<const std::uint8_t> d, const vsm::Endpoint& from) { ... }, 16);
#pragma once

#include <compare>
#include <cstddef>
#include <cstdint>
#include <deque>
#include <functional>
#include <map>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace vsm {

/// An IPv4 address and UDP port, both in host byte order.
struct Endpoint {
  std::uint32_t address{0};  ///< IPv4 address, host order (0x7F000001 = 127.0.0.1).
  std::uint16_t port{0};     ///< UDP port.

  /// Parse "a.b.c.d:port" (port 0..65535) or "a.b.c.d" (port 0).
  /// @param text the endpoint text.
  /// @return the endpoint.
  /// @throws vsm::Error naming the text when it is not a dotted IPv4 address with an optional port.
  static Endpoint parse(std::string_view text);
  /// As parse(), and a host name in place of the dotted address ("localhost:4586"), resolved
  /// to its first IPv4 address (getaddrinfo; may block on a name server). For user input
  /// (command lines, files); wire data and tests use parse().
  /// @param text "HOST:port" or "HOST" (port 0).
  /// @return the endpoint.
  /// @throws vsm::Error naming the text when the port is bad or the host does not resolve.
  static Endpoint resolve(std::string_view text);
  /// @return "a.b.c.d:port".
  [[nodiscard]] std::string to_string() const;
  /// @return true for 224.0.0.0/4.
  [[nodiscard]] bool is_multicast() const { return (address >> 28) == 0xE; }
  friend auto operator<=>(const Endpoint&, const Endpoint&) = default;
};

/// Called once per received datagram with its bytes (valid only during the call) and sender.
using ReceiveHandler = std::function<void(std::span<const std::uint8_t>, const Endpoint&)>;

/// Outcome of Transport::send().
enum class SendResult : std::uint8_t {
  Sent,        ///< Handed to the network.
  WouldBlock,  ///< The socket buffer is full; the datagram was dropped.
  TooLarge,    ///< Larger than the transport accepts.
  Failed       ///< Any other error (unreachable, closed ...).
};
/// @return the enumerator name.
const char* to_string(SendResult r);

/// A datagram transport. Thread-compatible: use an instance from one thread at a time.
class Transport {
 public:
  Transport() = default;
  virtual ~Transport() = default;
  Transport(const Transport&) = delete;
  Transport& operator=(const Transport&) = delete;
  Transport(Transport&&) = delete;
  Transport& operator=(Transport&&) = delete;

  /// Send one datagram. Never blocks.
  /// @param datagram bytes to send.
  /// @param to destination (unicast, broadcast or multicast group).
  /// @return the outcome.
  [[nodiscard]] virtual SendResult send(std::span<const std::uint8_t> datagram,
                                        const Endpoint& to) = 0;
  /// Hand over the datagrams that have arrived, oldest first, on the calling thread.
  /// @param handler called once per datagram.
  /// @param max_datagrams at most this many are handed over in this call.
  /// @return the number handed over.
  virtual std::size_t receive(const ReceiveHandler& handler, std::size_t max_datagrams) = 0;
  /// @return the local address and port datagrams are sent from.
  [[nodiscard]] virtual Endpoint local_endpoint() const = 0;
  /// Block the calling thread until a datagram is waiting or timeout_s has passed, whichever
  /// comes first, so that a loop reacts to a datagram at once without spinning. Transports that
  /// cannot wait (the default implementation) return false at once; callers then fall back to
  /// polling. Returning true does not consume anything: call receive() next.
  /// @param timeout_s longest wait [s]; <= 0 (or NaN) only checks, never blocks.
  /// @return true when at least one datagram is waiting.
  virtual bool wait_readable(double timeout_s);
};

class InMemoryTransport;

/// A loss-free, deterministic in-process network for tests. Each attached transport has an
/// endpoint; a datagram sent to an endpoint is queued at the transport attached there (to
/// 255.255.255.255:port, at every other transport with that port). Datagrams to nobody are
/// counted and dropped. inject() delivers a datagram with any claimed sender (forgery tests).
/// The network must outlive its transports.
class InMemoryNetwork {
 public:
  InMemoryNetwork() = default;
  ~InMemoryNetwork();
  InMemoryNetwork(const InMemoryNetwork&) = delete;
  InMemoryNetwork& operator=(const InMemoryNetwork&) = delete;
  InMemoryNetwork(InMemoryNetwork&&) = delete;
  InMemoryNetwork& operator=(InMemoryNetwork&&) = delete;

  /// Attach a transport at an endpoint.
  /// @param at its endpoint (unique).
  /// @return the transport (the network keeps a non-owning pointer until it is destroyed).
  /// @throws vsm::Error when the endpoint is taken.
  std::unique_ptr<InMemoryTransport> attach(const Endpoint& at);
  /// Queue a datagram at the transport attached to `to`, claiming it came from `from`.
  /// @return false when nobody is attached there.
  bool inject(std::span<const std::uint8_t> datagram, const Endpoint& from, const Endpoint& to);
  /// @return datagrams sent to an endpoint with no transport.
  [[nodiscard]] std::uint64_t undeliverable() const { return undeliverable_; }

 private:
  friend class InMemoryTransport;
  void detach(const Endpoint& at);
  std::map<Endpoint, InMemoryTransport*> nodes_;
  std::uint64_t undeliverable_{0};
};

/// One node of an InMemoryNetwork.
class InMemoryTransport final : public Transport {
 public:
  ~InMemoryTransport() override;
  [[nodiscard]] SendResult send(std::span<const std::uint8_t> datagram,
                                const Endpoint& to) override;
  std::size_t receive(const ReceiveHandler& handler, std::size_t max_datagrams) override;
  [[nodiscard]] Endpoint local_endpoint() const override { return at_; }
  /// Never blocks (a test's clock is its own): @return true when a datagram is waiting.
  bool wait_readable(double timeout_s) override;
  /// @return datagrams waiting.
  [[nodiscard]] std::size_t pending() const { return inbox_.size(); }
  /// @return every datagram this node has sent, in order (for tests to inspect).
  [[nodiscard]] const std::vector<std::vector<std::uint8_t>>& sent_log() const { return sent_; }
  /// Forget the sent log.
  void clear_sent_log() { sent_.clear(); }

 private:
  friend class InMemoryNetwork;
  InMemoryTransport(InMemoryNetwork& net, const Endpoint& at) : net_(&net), at_(at) {}
  struct Datagram {
    std::vector<std::uint8_t> bytes;
    Endpoint from;
  };
  InMemoryNetwork* net_;
  Endpoint at_;
  std::deque<Datagram> inbox_;
  std::vector<std::vector<std::uint8_t>> sent_;
};

}  // namespace vsm
