// The userspace UDP impairment proxy for system tests (see udp_impairment_proxy.hpp).
#include "udp_impairment_proxy.hpp"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <queue>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

namespace avsim_test {
namespace {

double mono_s() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

int bind_loopback() {
  const int fd = ::socket(AF_INET, SOCK_DGRAM, 0);
  if (fd < 0) throw std::runtime_error("UdpImpairmentProxy: socket() failed");
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(0x7F000001u);
  a.sin_port = 0;
  if (::bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0) {
    ::close(fd);
    throw std::runtime_error("UdpImpairmentProxy: bind(127.0.0.1) failed");
  }
  int buf = 4 << 20;
  (void)::setsockopt(fd, SOL_SOCKET, SO_RCVBUF, &buf, sizeof buf);
  return fd;
}

vsm::Endpoint local_of(int fd) {
  sockaddr_in a{};
  socklen_t n = sizeof a;
  (void)::getsockname(fd, reinterpret_cast<sockaddr*>(&a), &n);
  return vsm::Endpoint{ntohl(a.sin_addr.s_addr), ntohs(a.sin_port)};
}

sockaddr_in to_sockaddr(const vsm::Endpoint& e) {
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(e.address);
  a.sin_port = htons(e.port);
  return a;
}

void check(const Impairment& m) {
  for (double p : {m.loss, m.duplicate, m.reorder}) {
    if (!(p >= 0.0 && p <= 1.0)) throw std::runtime_error("UdpImpairmentProxy: a probability is not 0..1");
  }
  if (!(m.delay_s >= 0.0 && m.jitter_s >= 0.0 && m.jitter_s <= m.delay_s && m.reorder_delay_s >= 0.0 &&
        m.delay_s < 10.0 && m.reorder_delay_s < 10.0)) {
    throw std::runtime_error("UdpImpairmentProxy: delays must be 0..10 s, jitter <= delay");
  }
}

struct Pending {
  double due_s;
  std::uint64_t order;  // ties keep arrival order
  bool to_server;
  std::vector<std::uint8_t> bytes;
  bool operator>(const Pending& o) const { return due_s != o.due_s ? due_s > o.due_s : order > o.order; }
};

}  // namespace

struct UdpImpairmentProxy::Impl {
  vsm::Endpoint server;
  Impairment imp[2];  // 0: to server, 1: to client
  std::mt19937_64 rng[2];
  int client_fd{-1};  // the client talks to this one
  int server_fd{-1};  // the server hears us from this one
  vsm::Endpoint client{};
  bool have_client{false};
  std::atomic<bool> outage{false};
  std::atomic<bool> stop{false};
  mutable std::mutex m;
  ImpairmentStats stats[2];
  std::priority_queue<Pending, std::vector<Pending>, std::greater<>> queue;
  std::uint64_t order{0};
  std::thread thread;

  void accept(int dir, std::vector<std::uint8_t> bytes) {
    std::uniform_real_distribution<double> u(0.0, 1.0);
    std::lock_guard<std::mutex> lock(m);
    ImpairmentStats& st = stats[dir];
    ++st.received;
    // Draw every decision for every datagram so the sequence depends only on the seed and count.
    const double r_loss = u(rng[dir]), r_dup = u(rng[dir]), r_re = u(rng[dir]);
    const double j1 = u(rng[dir]), j2 = u(rng[dir]);
    if (outage.load()) {
      ++st.outage_dropped;
      return;
    }
    const Impairment& p = imp[dir];
    if (r_loss < p.loss) {
      ++st.lost;
      return;
    }
    const double now = mono_s();
    auto delay = [&](double j) { return p.delay_s + p.jitter_s * (2.0 * j - 1.0); };
    double d = delay(j1);
    if (r_re < p.reorder) {
      d += p.reorder_delay_s;
      ++st.reordered;
    }
    if (r_dup < p.duplicate) {
      ++st.duplicated;
      queue.push(Pending{now + delay(j2), order++, dir == 0, bytes});
    }
    queue.push(Pending{now + d, order++, dir == 0, std::move(bytes)});
  }

  void send_due() {
    std::vector<Pending> out;
    {
      std::lock_guard<std::mutex> lock(m);
      const double now = mono_s();
      while (!queue.empty() && queue.top().due_s <= now) {
        out.push_back(queue.top());
        queue.pop();
      }
    }
    for (auto& p : out) {
      if (p.to_server) {
        const sockaddr_in a = to_sockaddr(server);
        (void)::sendto(server_fd, p.bytes.data(), p.bytes.size(), 0,
                       reinterpret_cast<const sockaddr*>(&a), sizeof a);
      } else if (have_client) {
        const sockaddr_in a = to_sockaddr(client);
        (void)::sendto(client_fd, p.bytes.data(), p.bytes.size(), 0,
                       reinterpret_cast<const sockaddr*>(&a), sizeof a);
      }
      std::lock_guard<std::mutex> lock(m);
      ++stats[p.to_server ? 0 : 1].forwarded;
    }
  }

  double next_due() const {
    std::lock_guard<std::mutex> lock(m);
    return queue.empty() ? mono_s() + 0.01 : queue.top().due_s;
  }

  void run() {
    std::vector<std::uint8_t> buf(65536);
    while (!stop.load()) {
      const double wait_s = std::min(0.01, std::max(0.0, next_due() - mono_s()));
      pollfd fds[2] = {{client_fd, POLLIN, 0}, {server_fd, POLLIN, 0}};
      timespec ts{0, static_cast<long>(wait_s * 1e9)};
      (void)::ppoll(fds, 2, &ts, nullptr);
      for (int i = 0; i < 2; ++i) {
        if (!(fds[i].revents & POLLIN)) continue;
        for (;;) {
          sockaddr_in from{};
          socklen_t n = sizeof from;
          const ssize_t got = ::recvfrom(fds[i].fd, buf.data(), buf.size(), MSG_DONTWAIT,
                                         reinterpret_cast<sockaddr*>(&from), &n);
          if (got < 0) break;
          std::vector<std::uint8_t> bytes(buf.begin(), buf.begin() + got);
          if (i == 0) {
            client = vsm::Endpoint{ntohl(from.sin_addr.s_addr), ntohs(from.sin_port)};
            have_client = true;
            accept(0, std::move(bytes));
          } else {
            accept(1, std::move(bytes));
          }
        }
      }
      send_due();
    }
  }
};

UdpImpairmentProxy::UdpImpairmentProxy(const vsm::Endpoint& server, const Impairment& to_server,
                                       const Impairment& to_client, std::uint64_t seed)
    : impl_(new Impl) {
  try {
    if ((server.address >> 24) != 127) {
      throw std::runtime_error("UdpImpairmentProxy: loopback only, not " + server.to_string());
    }
    check(to_server);
    check(to_client);
    impl_->server = server;
    impl_->imp[0] = to_server;
    impl_->imp[1] = to_client;
    impl_->rng[0].seed(seed);
    impl_->rng[1].seed(seed ^ 0x9E3779B97F4A7C15ull);
    impl_->client_fd = bind_loopback();
    impl_->server_fd = bind_loopback();
  } catch (...) {
    if (impl_->client_fd >= 0) ::close(impl_->client_fd);
    delete impl_;
    throw;
  }
  impl_->thread = std::thread([this] { impl_->run(); });
}

UdpImpairmentProxy::~UdpImpairmentProxy() {
  impl_->stop.store(true);
  impl_->thread.join();
  ::close(impl_->client_fd);
  ::close(impl_->server_fd);
  delete impl_;
}

vsm::Endpoint UdpImpairmentProxy::client_endpoint() const { return local_of(impl_->client_fd); }
void UdpImpairmentProxy::set_outage(bool on) { impl_->outage.store(on); }
ImpairmentStats UdpImpairmentProxy::to_server_stats() const {
  std::lock_guard<std::mutex> lock(impl_->m);
  return impl_->stats[0];
}
ImpairmentStats UdpImpairmentProxy::to_client_stats() const {
  std::lock_guard<std::mutex> lock(impl_->m);
  return impl_->stats[1];
}

}  // namespace avsim_test
