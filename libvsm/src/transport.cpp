// Endpoint parsing and the in-memory test network.
#include "vsm/transport.hpp"

#include <arpa/inet.h>
#include <netdb.h>
#include <netinet/in.h>

#include <charconv>

#include "vsm/error.hpp"

namespace vsm {

const char* to_string(SendResult r) {
  switch (r) {
    case SendResult::Sent: return "Sent";
    case SendResult::WouldBlock: return "WouldBlock";
    case SendResult::TooLarge: return "TooLarge";
    case SendResult::Failed: return "Failed";
  }
  return "unnamed";
}

Endpoint Endpoint::parse(std::string_view text) {
  const auto bad = [&](const char* why) {
    return Error("endpoint \"" + std::string(text) + "\": " + why +
                 " (expected a.b.c.d or a.b.c.d:port)");
  };
  Endpoint e;
  std::string_view rest = text;
  const auto colon = rest.find(':');
  std::string_view addr = rest.substr(0, colon);
  if (colon != std::string_view::npos) {
    const std::string_view p = rest.substr(colon + 1);
    unsigned port = 0;
    auto [ptr, ec] = std::from_chars(p.data(), p.data() + p.size(), port);
    if (p.empty() || ec != std::errc{} || ptr != p.data() + p.size() || port > 65535) {
      throw bad("bad port");
    }
    e.port = static_cast<std::uint16_t>(port);
  }
  std::uint32_t a = 0;
  for (int i = 0; i < 4; ++i) {
    const auto dot = addr.find('.');
    if ((i < 3) == (dot == std::string_view::npos)) throw bad("bad IPv4 address");
    const std::string_view part = addr.substr(0, dot);
    unsigned v = 0;
    auto [ptr, ec] = std::from_chars(part.data(), part.data() + part.size(), v);
    if (part.empty() || ec != std::errc{} || ptr != part.data() + part.size() || v > 255) {
      throw bad("bad IPv4 address");
    }
    a = (a << 8) | v;
    addr = dot == std::string_view::npos ? std::string_view{} : addr.substr(dot + 1);
  }
  e.address = a;
  return e;
}

Endpoint Endpoint::resolve(std::string_view text) {
  try {
    return parse(text);
  } catch (const Error&) {
  }
  const auto colon = text.rfind(':');
  const std::string host(text.substr(0, colon));
  Endpoint e;
  if (colon != std::string_view::npos) e = parse("0.0.0.0" + std::string(text.substr(colon)));  // checks the port
  if (host.empty()) throw Error("endpoint \"" + std::string(text) + "\": no host (expected HOST or HOST:port)");
  addrinfo hints{};
  hints.ai_family = AF_INET;
  hints.ai_socktype = SOCK_DGRAM;
  addrinfo* found = nullptr;
  const int rc = ::getaddrinfo(host.c_str(), nullptr, &hints, &found);
  if (rc != 0 || !found) {
    throw Error("endpoint \"" + std::string(text) + "\": cannot resolve host '" + host + "' to an IPv4 address (" +
                ::gai_strerror(rc) + ")");
  }
  e.address = ntohl(reinterpret_cast<const sockaddr_in*>(found->ai_addr)->sin_addr.s_addr);
  ::freeaddrinfo(found);
  return e;
}

std::string Endpoint::to_string() const {
  return std::to_string(address >> 24) + "." + std::to_string((address >> 16) & 0xFF) + "." +
         std::to_string((address >> 8) & 0xFF) + "." + std::to_string(address & 0xFF) + ":" +
         std::to_string(port);
}

bool Transport::wait_readable(double /*timeout_s*/) { return false; }

InMemoryNetwork::~InMemoryNetwork() {
  for (auto& [at, node] : nodes_) node->net_ = nullptr;
}

std::unique_ptr<InMemoryTransport> InMemoryNetwork::attach(const Endpoint& at) {
  if (nodes_.count(at) != 0) throw Error("InMemoryNetwork: endpoint " + at.to_string() + " is taken");
  std::unique_ptr<InMemoryTransport> t(new InMemoryTransport(*this, at));
  nodes_[at] = t.get();
  return t;
}

void InMemoryNetwork::detach(const Endpoint& at) { nodes_.erase(at); }

bool InMemoryNetwork::inject(std::span<const std::uint8_t> datagram, const Endpoint& from,
                             const Endpoint& to) {
  bool delivered = false;
  for (auto& [at, node] : nodes_) {
    const bool match = to.address == 0xFFFFFFFFu ? (at.port == to.port && at != from) : at == to;
    if (!match) continue;
    node->inbox_.push_back({std::vector<std::uint8_t>(datagram.begin(), datagram.end()), from});
    delivered = true;
  }
  if (!delivered) ++undeliverable_;
  return delivered;
}

InMemoryTransport::~InMemoryTransport() {
  if (net_) net_->detach(at_);
}

SendResult InMemoryTransport::send(std::span<const std::uint8_t> datagram, const Endpoint& to) {
  if (datagram.size() > 65507) return SendResult::TooLarge;
  if (!net_) return SendResult::Failed;
  sent_.emplace_back(datagram.begin(), datagram.end());
  (void)net_->inject(datagram, at_, to);
  return SendResult::Sent;  // like UDP: sent even when nobody listens
}

std::size_t InMemoryTransport::receive(const ReceiveHandler& handler, std::size_t max_datagrams) {
  std::size_t n = 0;
  while (n < max_datagrams && !inbox_.empty()) {
    Datagram d = std::move(inbox_.front());
    inbox_.pop_front();
    handler(std::span<const std::uint8_t>(d.bytes.data(), d.bytes.size()), d.from);
    ++n;
  }
  return n;
}

bool InMemoryTransport::wait_readable(double /*timeout_s*/) { return !inbox_.empty(); }

}  // namespace vsm
