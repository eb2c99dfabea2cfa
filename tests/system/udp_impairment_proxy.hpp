/// @file
/// UdpImpairmentProxy: a userspace UDP link impairment for tests (kernel netem is not available
/// here). It sits between one client and one server on 127.0.0.1: the client sends to
/// client_endpoint(), the proxy forwards to the server from its own socket, and the server's
/// answers go back to the client's last address. Each direction applies, in this order, with its
/// own seeded generator: an outage (everything dropped while on), loss, duplication (the copy is
/// delayed independently), and a delay of delay_s +- jitter_s (uniform), plus an extra
/// reorder_delay_s with probability reorder; datagrams leave in the order of their due times, so
/// jitter and reorder change the order. Same seed, same decisions (the timing itself is the
/// machine's). Loopback only: it binds 127.0.0.1 and refuses another server address.
///
///     UdpImpairmentProxy proxy(vsm_endpoint, impairment, 4586);
///     client_config.vsm = proxy.client_endpoint();
///     proxy.set_outage(true); ... proxy.set_outage(false);
#pragma once

#include <atomic>
#include <cstdint>
#include <mutex>
#include <thread>

#include "vsm/transport.hpp"

namespace avsim_test {

/// Impairment of one direction.
struct Impairment {
  double loss{0.0};             ///< Probability a datagram is dropped (0..1).
  double duplicate{0.0};        ///< Probability a datagram is sent twice (0..1).
  double delay_s{0.0};          ///< Mean one-way delay [s] (>= 0).
  double jitter_s{0.0};         ///< Uniform +- around the delay [s] (<= delay_s).
  double reorder{0.0};          ///< Probability of an extra delay (0..1) ...
  double reorder_delay_s{0.0};  ///< ... of this much [s].
};

/// Counters of one direction.
struct ImpairmentStats {
  std::uint64_t received{0}, forwarded{0}, lost{0}, duplicated{0}, reordered{0}, outage_dropped{0};
};

/// The proxy (see file comment). Runs its own thread from construction to destruction.
class UdpImpairmentProxy {
 public:
  /// @param server where datagrams from the client go (127.0.0.x only).
  /// @param to_server impairment of client -> server; @param to_client of server -> client.
  /// @param seed seeds both directions' generators.
  /// @throws std::runtime_error for a non-loopback server, bad probabilities or socket errors.
  UdpImpairmentProxy(const vsm::Endpoint& server, const Impairment& to_server,
                     const Impairment& to_client, std::uint64_t seed);
  ~UdpImpairmentProxy();
  UdpImpairmentProxy(const UdpImpairmentProxy&) = delete;
  UdpImpairmentProxy& operator=(const UdpImpairmentProxy&) = delete;

  /// @return the address the client sends to.
  [[nodiscard]] vsm::Endpoint client_endpoint() const;
  /// Start or end an outage (both directions drop everything).
  void set_outage(bool on);
  /// @return counters, client -> server and server -> client.
  [[nodiscard]] ImpairmentStats to_server_stats() const;
  [[nodiscard]] ImpairmentStats to_client_stats() const;

 private:
  struct Impl;
  Impl* impl_;
};

}  // namespace avsim_test
