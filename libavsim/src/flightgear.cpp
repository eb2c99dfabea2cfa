// FlightGear native-fdm output of one vehicle (avsim/flightgear.hpp) over libfdm's FLIGHTGEAR
// output writer.
#include "avsim/flightgear.hpp"

#include <cmath>
#include <sstream>

#include "fdm/output.hpp"

namespace avsim {

std::string FlightGearOptions::validate() const {
  std::ostringstream s;
  if (host.empty()) {
    s << "flightgear: host is empty";
  } else if (port < 1 || port > 65535) {
    s << "flightgear: port = " << port << " must be 1..65535";
  } else if (!(rate_hz > 0.0 && rate_hz <= 1000.0)) {
    s << "flightgear: rate_hz = " << rate_hz << " must be in (0, 1000]";
  }
  return s.str();
}

FlightGearOptions parse_flightgear_address(std::string_view text) {
  const std::size_t colon = text.rfind(':');
  const std::string t(text);
  if (colon == std::string_view::npos || colon == 0 || colon + 1 == text.size()) {
    throw Error("flightgear: '" + t + "' is not HOST:PORT");
  }
  const std::string port(text.substr(colon + 1));
  if (port.size() > 5 || port.find_first_not_of("0123456789") != std::string::npos ||
      std::stoi(port) < 1 || std::stoi(port) > 65535) {
    throw Error("flightgear: '" + t + "': port '" + port + "' is not 1..65535");
  }
  FlightGearOptions o;
  o.host = std::string(text.substr(0, colon));
  o.port = std::stoi(port);
  return o;
}

FlightGearOutput::FlightGearOutput(const SimulatedVehicle& vehicle, const FlightGearOptions& options)
    : vehicle_(&vehicle), options_(options) {
  if (const std::string e = options.validate(); !e.empty()) throw Error(e);
  fdm::OutputDirective d;
  d.type = fdm::OutputType::FlightGear;
  d.name = options.host;
  d.port = options.port;
  d.protocol = fdm::OutputProtocol::Udp;
  d.rate_hz = options.rate_hz;
  d.file = "flightgear output of vehicle '" + vehicle.id() + "'";
  fdm::OutputSet set;
  set.add(d);
  run_ = std::make_unique<fdm::OutputRun>(set, vehicle.vehicle().model(), ".");
  if (run_->active_count() == 0) {
    throw Error("flightgear: cannot send to " + options.host + ":" + std::to_string(options.port) +
                " (the host does not resolve to an IPv4 address)");
  }
  next_s_ = vehicle.vehicle().time_s();
}

FlightGearOutput::~FlightGearOutput() = default;
FlightGearOutput::FlightGearOutput(FlightGearOutput&&) noexcept = default;
FlightGearOutput& FlightGearOutput::operator=(FlightGearOutput&&) noexcept = default;

void FlightGearOutput::send_now() {
  run_->write_now();
  ++packets_;
}

bool FlightGearOutput::update() {
  const double t = vehicle_->vehicle().time_s();
  if (t + 1e-9 < next_s_) return false;
  send_now();
  const double period_s = 1.0 / options_.rate_hz;
  next_s_ += period_s;
  if (next_s_ <= t) next_s_ = t + period_s;  // behind (a reset, a big step): no burst
  return true;
}

}  // namespace avsim
