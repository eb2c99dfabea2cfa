// Parsing of avsim-vsm's control lines (control_protocol.hpp).
#include "control_protocol.hpp"

#include <cmath>
#include <cstdlib>
#include <sstream>
#include <vector>

namespace avsim_vsm_app {

namespace {

std::vector<std::string> words_of(std::string_view line) {
  std::vector<std::string> w;
  std::string cur;
  for (const char c : line) {
    if (c == ' ' || c == '\t' || c == '\r' || c == '\n') {
      if (!cur.empty()) w.push_back(std::move(cur));
      cur.clear();
    } else {
      cur.push_back(c);
    }
  }
  if (!cur.empty()) w.push_back(std::move(cur));
  return w;
}

[[noreturn]] void fail(const std::string& verb, const std::string& what) {
  throw ControlError(verb + ": " + what);
}

double number_of(const std::string& verb, const std::string& name, const std::string& word,
                 double lo, double hi) {
  char* end = nullptr;
  const double v = std::strtod(word.c_str(), &end);
  if (word.empty() || end != word.c_str() + word.size() || !std::isfinite(v)) {
    fail(verb, name + " '" + word + "' is not a number");
  }
  if (v < lo || v > hi) {
    std::ostringstream m;
    m << name << " " << word << " is outside [" << lo << ", " << hi << "]";
    fail(verb, m.str());
  }
  return v;
}

void count(const std::string& verb, const std::vector<std::string>& w, std::size_t lo,
           std::size_t hi, const char* usage) {
  const std::size_t n = w.size() - 1;
  if (n < lo || n > hi) fail(verb, std::string("expected '") + usage + "'");
}

}  // namespace

const char* to_string(ControlVerb v) {
  switch (v) {
    case ControlVerb::Help: return "help";
    case ControlVerb::Status: return "status";
    case ControlVerb::Pause: return "pause";
    case ControlVerb::Resume: return "resume";
    case ControlVerb::Step: return "step";
    case ControlVerb::Speed: return "speed";
    case ControlVerb::Fail: return "fail";
    case ControlVerb::Clear: return "clear";
    case ControlVerb::Wind: return "wind";
    case ControlVerb::Move: return "move";
    case ControlVerb::Add: return "add";
    case ControlVerb::Remove: return "remove";
    case ControlVerb::Record: return "record";
    case ControlVerb::RecordStop: return "record stop";
    case ControlVerb::FlightGear: return "flightgear";
    case ControlVerb::Stop: return "stop";
    case ControlVerb::Close: return "close";
  }
  return "?";
}

std::string control_help() {
  return "commands: status | pause | resume | step N | speed X | fail VEHICLE KIND [ENGINE] | "
         "clear VEHICLE KIND | wind FROM_DEG SPEED_M_S | move VEHICLE LAT_DEG LON_DEG ALT_M "
         "[HEADING_DEG] | add VEHICLE AIRCRAFT LAT_DEG LON_DEG ALT_M SPEED_M_S HEADING_DEG | "
         "add {JSON vehicle entry} | remove VEHICLE | record FILE.pcap | record stop | "
         "flightgear HOST:PORT [VEHICLE] | stop | "
         "close | help (docs/avsim-vsm.md)";
}

std::optional<ControlCommand> parse_control_line(std::string_view line) {
  const std::vector<std::string> w = words_of(line);
  if (w.empty() || w[0][0] == '#') return std::nullopt;
  const std::string& verb = w[0];
  ControlCommand c;
  auto simple = [&](ControlVerb v) {
    count(verb, w, 0, 0, verb.c_str());
    c.verb = v;
    return c;
  };
  if (verb == "help") return simple(ControlVerb::Help);
  if (verb == "status") return simple(ControlVerb::Status);
  if (verb == "pause") return simple(ControlVerb::Pause);
  if (verb == "resume") return simple(ControlVerb::Resume);
  if (verb == "stop") return simple(ControlVerb::Stop);
  if (verb == "close" || verb == "bye") return simple(ControlVerb::Close);
  if (verb == "step") {
    count(verb, w, 0, 1, "step [N]");
    c.verb = ControlVerb::Step;
    c.frames = 1;
    if (w.size() == 2) {
      const std::string& n = w[1];
      if (n.find_first_not_of("0123456789") != std::string::npos || n.size() > 9) {
        fail(verb, "'" + n + "' is not a frame count (1.." + std::to_string(kMaxStepFrames) + ")");
      }
      c.frames = std::stoull(n);
      if (c.frames < 1 || c.frames > kMaxStepFrames) {
        fail(verb, n + " frames is outside 1.." + std::to_string(kMaxStepFrames));
      }
    }
    return c;
  }
  if (verb == "speed") {
    count(verb, w, 1, 1, "speed X");
    c.verb = ControlVerb::Speed;
    c.value = number_of(verb, "factor", w[1], 1e-3, 1e4);
    return c;
  }
  if (verb == "fail") {
    count(verb, w, 2, 3, "fail VEHICLE KIND [ENGINE]");
    c.verb = ControlVerb::Fail;
    c.vehicle = w[1];
    c.text = w[2];
    if (w.size() == 4) c.engine = static_cast<int>(number_of(verb, "engine", w[3], -1, 63));
    if (w.size() == 4 && std::to_string(c.engine) != w[3]) fail(verb, "engine '" + w[3] + "' is not an integer");
    return c;
  }
  if (verb == "clear") {
    count(verb, w, 2, 2, "clear VEHICLE KIND");
    c.verb = ControlVerb::Clear;
    c.vehicle = w[1];
    c.text = w[2];
    return c;
  }
  if (verb == "wind") {
    count(verb, w, 2, 2, "wind FROM_DEG SPEED_M_S");
    c.verb = ControlVerb::Wind;
    c.value = number_of(verb, "direction", w[1], -360, 360);
    c.wind_speed_m_s = number_of(verb, "speed", w[2], 0, 100);
    return c;
  }
  if (verb == "move") {
    count(verb, w, 4, 5, "move VEHICLE LAT_DEG LON_DEG ALT_M [HEADING_DEG]");
    c.verb = ControlVerb::Move;
    c.vehicle = w[1];
    c.latitude_deg = number_of(verb, "latitude", w[2], -90, 90);
    c.longitude_deg = number_of(verb, "longitude", w[3], -180, 180);
    c.altitude_m = number_of(verb, "altitude", w[4], -500, 30000);
    if (w.size() == 6) c.heading_deg = number_of(verb, "heading", w[5], -360, 360);
    return c;
  }
  if (verb == "add") {
    c.verb = ControlVerb::Add;
    if (w.size() >= 2 && w[1][0] == '{') {
      // The rest of the line, verbatim, is one vehicle entry of the scenario format.
      const std::size_t at = line.find('{');
      c.text = std::string(line.substr(at));
      while (!c.text.empty() && (c.text.back() == '\r' || c.text.back() == ' ')) c.text.pop_back();
      return c;
    }
    count(verb, w, 7, 7, "add VEHICLE AIRCRAFT LAT_DEG LON_DEG ALT_M SPEED_M_S HEADING_DEG");
    c.vehicle = w[1];
    c.text = w[2];
    c.latitude_deg = number_of(verb, "latitude", w[3], -90, 90);
    c.longitude_deg = number_of(verb, "longitude", w[4], -180, 180);
    c.altitude_m = number_of(verb, "altitude", w[5], -500, 30000);
    c.speed_m_s = number_of(verb, "speed", w[6], 1e-3, 400);
    c.heading_deg = number_of(verb, "heading", w[7], -360, 360);
    return c;
  }
  if (verb == "remove") {
    count(verb, w, 1, 1, "remove VEHICLE");
    c.verb = ControlVerb::Remove;
    c.vehicle = w[1];
    return c;
  }
  if (verb == "flightgear") {
    count(verb, w, 1, 2, "flightgear HOST:PORT [VEHICLE]");
    c.verb = ControlVerb::FlightGear;
    c.text = w[1];
    if (w.size() == 3) c.vehicle = w[2];
    return c;
  }
  if (verb == "record") {
    count(verb, w, 1, 1, "record FILE.pcap | record stop");
    c.verb = w[1] == "stop" ? ControlVerb::RecordStop : ControlVerb::Record;
    c.text = w[1];
    if (c.text == "-") fail(verb, "'-': standard output carries the status lines; name a file");
    return c;
  }
  throw ControlError("unknown command '" + verb + "' (help lists them)");
}

}  // namespace avsim_vsm_app
