// fdm::OutputRun: writes an OutputSet's records for one Model (files, TCP/UDP sockets,
// FlightGear native-fdm packets), at JSBSim's frame rates.
#include <fcntl.h>
#include <netdb.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>

#include "fdm/error.hpp"
#include "fdm/model.hpp"
#include "fdm/output.hpp"
#include "log_impl.hpp"
#include "output/output_columns.hpp"
#include "output/output_flightgear.hpp"

namespace fdm {
namespace {

using internal::log;

std::string where(const OutputDirective& d) { return d.file + ":" + std::to_string(d.line) + ": "; }

// One directive's writer.
class Writer {
 public:
  explicit Writer(const OutputDirective& d) : directive_(d) {}
  virtual ~Writer() = default;
  Writer(const Writer&) = delete;
  Writer& operator=(const Writer&) = delete;

  virtual void write(const Model& model) = 0;
  virtual void start_new_output(const Model&) {}
  virtual void flush() {}
  virtual std::filesystem::path file() const { return {}; }

  bool active() const { return active_; }
  // JSBSim's frame scheduling: a record when the frame counter wraps at rate_ (1: every frame).
  void restart_count() { counter_ = 1; }
  bool due() {
    if (!active_) return false;
    if (rate_ <= 1) return true;
    if (counter_ >= rate_) counter_ = 0;
    return counter_++ == 0;
  }
  void set_rate(double dt_s) {
    const double hz = directive_.rate_hz;
    if (hz > 0.0) {
      rate_ = static_cast<long>(0.5 + 1.0 / (dt_s * hz));
    } else {
      active_ = false;
    }
  }

 protected:
  void disable(const std::string& why) {
    if (active_) log(LogLevel::Warning, where(directive_) + why + ": this output is disabled");
    active_ = false;
  }
  const OutputDirective directive_;
  bool active_ = true;

 private:
  long rate_ = 1;
  long counter_ = 0;
};

// CSV and TABULAR files (or standard output for the name COUT).
class TextWriter final : public Writer {
 public:
  TextWriter(const OutputDirective& d, const Model& model, const std::filesystem::path& root_dir)
      : Writer(d), layout_(internal::make_layout(d, model)), delimiter_(d.type == OutputType::Tabular ? "\t" : ",") {
    std::string upper = d.name;
    for (char& c : upper) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
    to_stdout_ = upper == "COUT";
    // JSBSim joins the root and the name as strings: an absolute name lands under the root too.
    std::string name = d.name;
    if (!root_dir.empty()) {
      while (!name.empty() && name.front() == '/') name.erase(0, 1);
    }
    base_ = root_dir.empty() ? std::filesystem::path(name) : root_dir / name;
    open(base_);
  }
  ~TextWriter() override { close(); }

  void write(const Model& model) override {
    if (!file_) return;
    line_.clear();
    internal::text_record(line_, layout_, model, delimiter_);
    line_ += '\n';
    if (std::fwrite(line_.data(), 1, line_.size(), file_) != line_.size()) disable("cannot write " + path_.string());
  }
  void start_new_output(const Model&) override {
    // JSBSim: <name>_<n><.ext>, n counting from 0 at each reset
    const std::string stem = base_.stem().string(), ext = base_.extension().string();
    std::filesystem::path next = base_.parent_path() / (stem + "_" + std::to_string(series_++) + ext);
    close();
    if (active_) open(next);
  }
  void flush() override {
    if (file_) std::fflush(file_);
  }
  std::filesystem::path file() const override { return to_stdout_ ? std::filesystem::path("COUT") : path_; }

 private:
  void open(const std::filesystem::path& p) {
    path_ = p;
    if (to_stdout_) {
      file_ = stdout;
    } else {
      file_ = std::fopen(p.string().c_str(), "w");
      if (!file_) {
        disable("unable to open the file " + p.string() + " (" + std::strerror(errno) + ")");
        return;
      }
    }
    line_ = internal::text_header(layout_, delimiter_);
    line_ += '\n';
    std::fwrite(line_.data(), 1, line_.size(), file_);
  }
  void close() {
    if (file_ && !to_stdout_) std::fclose(file_);
    if (file_ == stdout) std::fflush(stdout);
    file_ = nullptr;
  }

  internal::ColumnLayout layout_;
  std::string delimiter_;
  bool to_stdout_ = false;
  std::filesystem::path base_, path_;
  std::FILE* file_ = nullptr;
  std::string line_;
  int series_ = 0;
};

// A connected TCP or UDP socket to name:port.
class Connection {
  // A TCP peer that does not answer at all would otherwise block the run for minutes.
  static constexpr int kConnectTimeoutMs = 2000;

  // connect() on a non-blocking socket, waiting at most timeout_ms; the socket is left blocking.
  static bool connect_within(int fd, const addrinfo* a, int timeout_ms, std::string& error) {
    const int flags = ::fcntl(fd, F_GETFL, 0);
    ::fcntl(fd, F_SETFL, flags | O_NONBLOCK);
    int rc = ::connect(fd, a->ai_addr, a->ai_addrlen);
    if (rc != 0 && errno == EINPROGRESS) {
      pollfd p{fd, POLLOUT, 0};
      rc = ::poll(&p, 1, timeout_ms);
      if (rc == 0) {
        error = "no answer within " + std::to_string(timeout_ms / 1000) + " s";
        return false;
      }
      int so_error = 0;
      socklen_t len = sizeof so_error;
      ::getsockopt(fd, SOL_SOCKET, SO_ERROR, &so_error, &len);
      errno = so_error;
      rc = so_error == 0 ? 0 : -1;
    }
    if (rc != 0) {
      error = std::strerror(errno);
      return false;
    }
    ::fcntl(fd, F_SETFL, flags);
    return true;
  }

 public:
  Connection() = default;
  ~Connection() {
    if (fd_ >= 0) ::close(fd_);
  }
  Connection(const Connection&) = delete;
  Connection& operator=(const Connection&) = delete;
  // @return empty on success, else what failed.
  std::string connect(const std::string& host, int port, OutputProtocol protocol) {
    addrinfo hints{};
    hints.ai_family = AF_INET;
    hints.ai_socktype = protocol == OutputProtocol::Udp ? SOCK_DGRAM : SOCK_STREAM;
    addrinfo* found = nullptr;
    const std::string service = std::to_string(port);
    if (const int rc = ::getaddrinfo(host.c_str(), service.c_str(), &hints, &found); rc != 0) {
      return "cannot resolve the host '" + host + "' (" + gai_strerror(rc) + ")";
    }
    std::string error = "no address";
    for (addrinfo* a = found; a; a = a->ai_next) {
      const int fd = ::socket(a->ai_family, a->ai_socktype, a->ai_protocol);
      if (fd < 0) {
        error = std::strerror(errno);
        continue;
      }
      if (connect_within(fd, a, kConnectTimeoutMs, error)) {
        fd_ = fd;
        udp_ = protocol == OutputProtocol::Udp;
        error.clear();
        break;
      }
      ::close(fd);
    }
    ::freeaddrinfo(found);
    if (!error.empty()) return "could not connect to " + host + ":" + service + "/" + to_string(protocol) + " (" + error + ")";
    return {};
  }
  // @return false if a TCP send failed (a UDP datagram nobody receives is not an error).
  bool send(const void* data, std::size_t size) {
    const ssize_t n = ::send(fd_, data, size, MSG_NOSIGNAL);
    return udp_ || n == static_cast<ssize_t>(size);
  }

 private:
  int fd_ = -1;
  bool udp_ = false;
};

// SOCKET: JSBSim's label line, then one comma-separated line per record.
class SocketWriter final : public Writer {
 public:
  SocketWriter(const OutputDirective& d, const Model& model) : Writer(d), layout_(internal::make_layout(d, model)) {
    if (const std::string e = connection_.connect(d.name, d.port, d.protocol); !e.empty()) {
      disable(e);
      return;
    }
    line_ = internal::socket_header(layout_);
    line_ += '\n';
    if (!connection_.send(line_.data(), line_.size())) disable("send failed");
  }
  void write(const Model& model) override {
    line_.clear();
    internal::socket_record(line_, layout_, model, directive_.precision);
    line_ += '\n';
    if (!connection_.send(line_.data(), line_.size())) disable(std::string("send failed (") + std::strerror(errno) + ")");
  }

 private:
  internal::ColumnLayout layout_;
  Connection connection_;
  std::string line_;
};

// FLIGHTGEAR: one FGNetFDM packet per record.
class FlightGearWriter final : public Writer {
 public:
  FlightGearWriter(const OutputDirective& d, const Model& model)
      : Writer(d), sources_(internal::make_net_fdm_sources(model)) {
    if (const std::string e = connection_.connect(d.name, d.port, d.protocol); !e.empty()) disable(e);
    if (model.definition().engine_count() > internal::NetFdmLayout::kMaxEngines) {
      log(LogLevel::Warning, where(d) + "the aircraft has " + std::to_string(model.definition().engine_count()) +
                                 " engines; FlightGear's native-fdm packet carries the first 4");
    }
  }
  void write(const Model& model) override {
    internal::fill_net_fdm(packet_, sources_, model);
    if (!connection_.send(packet_.data(), packet_.size())) disable(std::string("send failed (") + std::strerror(errno) + ")");
  }

 private:
  internal::NetFdmSources sources_;
  Connection connection_;
  std::array<std::uint8_t, internal::NetFdmLayout::kSize> packet_{};
};

}  // namespace

struct OutputRun::Impl {
  const Model* model = nullptr;
  std::vector<std::unique_ptr<Writer>> writers;  // one per directive (null for NONE)
  double last_time_s = 0.0;                      // the model's time at the last record
};

OutputRun::OutputRun(const OutputSet& outputs, const Model& model, const std::filesystem::path& root_dir)
    : impl_(std::make_unique<Impl>()) {
  impl_->model = &model;
  impl_->last_time_s = model.time_s();
  for (const OutputDirective& d : outputs.directives()) {
    std::unique_ptr<Writer> w;
    switch (d.type) {
      case OutputType::Csv:
      case OutputType::Tabular: w = std::make_unique<TextWriter>(d, model, root_dir); break;
      case OutputType::Socket: w = std::make_unique<SocketWriter>(d, model); break;
      case OutputType::FlightGear: w = std::make_unique<FlightGearWriter>(d, model); break;
      case OutputType::None: break;
    }
    if (w) w->set_rate(model.options().dt_s);
    impl_->writers.push_back(std::move(w));
  }
  count_ = static_cast<std::size_t>(std::count_if(impl_->writers.begin(), impl_->writers.end(),
                                                  [](const auto& w) { return w && w->active(); }));
}

OutputRun::~OutputRun() = default;
OutputRun::OutputRun(OutputRun&&) noexcept = default;
OutputRun& OutputRun::operator=(OutputRun&&) noexcept = default;

void OutputRun::write_initial() {
  for (auto& w : impl_->writers) {
    if (!w || !w->active()) continue;
    w->write(*impl_->model);
    w->restart_count();
  }
  impl_->last_time_s = impl_->model->time_s();
}

void OutputRun::after_step_slow() {
  for (auto& w : impl_->writers) {
    if (w && w->due()) w->write(*impl_->model);
  }
  impl_->last_time_s = impl_->model->time_s();
}

void OutputRun::before_step_slow() {
  const Model& model = *impl_->model;
  if (model.time_s() >= impl_->last_time_s) return;
  // A reset: JSBSim's ResetToInitialConditions(mode) starts new files for mode bit 1 (the
  // `simulation/reset` value 1 scripts write), then its RunIC writes the initial record. The
  // model's reset has put the property back to its default, so the mode is taken to be 1.
  start_new_output();
  write_initial();
}

void OutputRun::write_now() {
  for (auto& w : impl_->writers) {
    if (w && w->active()) w->write(*impl_->model);
  }
}

void OutputRun::start_new_output() {
  for (auto& w : impl_->writers) {
    if (w) w->start_new_output(*impl_->model);
  }
}

void OutputRun::flush() {
  for (auto& w : impl_->writers) {
    if (w) w->flush();
  }
}

std::size_t OutputRun::active_count() const {
  return static_cast<std::size_t>(std::count_if(impl_->writers.begin(), impl_->writers.end(),
                                                [](const auto& w) { return w && w->active(); }));
}

std::filesystem::path OutputRun::file_of(std::size_t i) const {
  if (i >= impl_->writers.size() || !impl_->writers[i]) return {};
  return impl_->writers[i]->file();
}

}  // namespace fdm
