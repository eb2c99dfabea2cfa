// The console CUCS command interpreter (see cucs_console.hpp; commands in docs/avsim-vsm.md).
#include "cucs_console.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <memory>
#include <numbers>
#include <optional>
#include <ostream>
#include <sstream>
#include <vector>

#include "avsim/failures.hpp"
#include "avsim_vsm/adapter.hpp"
#include "avsim_vsm/mission_file.hpp"

namespace avsim_vsm {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

struct Outcome {
  enum State { Pending, Ok, Fail } state{Pending};
  std::string message;
  static Outcome ok(std::string m = {}) { return {Ok, std::move(m)}; }
  static Outcome fail(std::string m) { return {Fail, std::move(m)}; }
};

std::optional<double> to_number(const std::string& s) {
  try {
    std::size_t used = 0;
    const double v = std::stod(s, &used);
    if (used != s.size() || !std::isfinite(v)) return std::nullopt;
    return v;
  } catch (const std::exception&) {
    return std::nullopt;
  }
}

std::optional<vsm::FlightPathControlMode> mode_from(const std::string& s) {
  static const std::map<std::string, vsm::FlightPathControlMode> names = {
      {"fd", vsm::FlightPathControlMode::FlightDirector},
      {"flight_director", vsm::FlightPathControlMode::FlightDirector},
      {"flightdirector", vsm::FlightPathControlMode::FlightDirector},
      {"waypoint", vsm::FlightPathControlMode::Waypoint},
      {"loiter", vsm::FlightPathControlMode::Loiter},
      {"none", vsm::FlightPathControlMode::NoMode}};
  std::string l;
  for (char c : s) l += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  auto it = names.find(l);
  if (it == names.end()) return std::nullopt;
  return it->second;
}

std::string hex_id(std::uint32_t id) {
  char b[16];
  std::snprintf(b, sizeof b, "0x%08X", id);
  return b;
}

std::string loi_text(vsm::LoiSet s) {
  std::string t;
  for (int l = 1; l <= 5; ++l) {
    if (!s.has(l)) continue;
    if (!t.empty()) t += ',';
    t += std::to_string(l);
  }
  return t.empty() ? "none" : t;
}

// key=value arguments.
std::map<std::string, std::string> key_values(const std::vector<std::string>& args,
                                              std::size_t first, std::string* error) {
  std::map<std::string, std::string> out;
  for (std::size_t i = first; i < args.size(); ++i) {
    const auto eq = args[i].find('=');
    if (eq == std::string::npos || eq == 0) {
      *error = "argument '" + args[i] + "' is not key=value";
      return {};
    }
    out[args[i].substr(0, eq)] = args[i].substr(eq + 1);
  }
  return out;
}

}  // namespace

struct CucsConsole::Impl {
  Impl(const CucsConsoleOptions& o, vsm::Transport& t, std::ostream& os)
      : options(o), out(os), client(o.client, t) {}

  struct Running {
    std::string text;
    bool negate{false};
    double deadline_s{0.0};
    std::function<Outcome(double)> check;
  };

  CucsConsoleOptions options;
  std::ostream& out;
  vsm::CucsClient client;
  std::deque<std::string> queue;
  std::optional<Running> running;
  int failures{0};
  bool quit{false};
  std::uint32_t vehicle{0};
  std::size_t alerts_seen{0};
  double watch_next_s{0.0};
  double last_now_s{0.0};

  const vsm::VehicleView* view() const { return vehicle ? client.vehicle(vehicle) : nullptr; }

  void finish(const Running& r, const Outcome& o) {
    const bool success = (o.state == Outcome::Ok) != r.negate;
    out << (success ? "OK " : "FAIL ") << r.text;
    if (!o.message.empty()) out << ": " << o.message;
    out << "\n" << std::flush;
    if (!success) {
      ++failures;
      if (options.stop_on_failure) {
        queue.clear();
        quit = true;
      }
    }
  }

  double timeout_arg(std::vector<std::string>& args, std::size_t min_args) const {
    if (args.size() > min_args) {
      if (auto t = to_number(args.back())) {
        args.pop_back();
        return *t;
      }
    }
    return options.default_timeout_s;
  }

  Outcome send(const vsm::Message& m, double now_s) {
    if (!vehicle) return Outcome::fail("no vehicle selected (run discover first)");
    const auto r = client.send(vehicle, m, now_s);
    if (!r.ok()) return Outcome::fail(std::string("cannot encode: ") + r.field);
    return Outcome::ok("sent");
  }

  void start(const std::string& line, double now_s) {
    Running r;
    r.text = line;
    std::string body = line;
    if (!body.empty() && body[0] == '!') {
      r.negate = true;
      body = body.substr(1);
    }
    std::istringstream in(body);
    std::vector<std::string> args;
    for (std::string a; in >> a;) args.push_back(a);
    if (args.empty()) return;
    Outcome now_outcome;
    try {
      now_outcome = execute(args, r, now_s);
    } catch (const std::exception& e) {
      now_outcome = Outcome::fail(e.what());
    }
    if (now_outcome.state == Outcome::Pending) {
      running = std::move(r);
    } else {
      finish(r, now_outcome);
    }
  }

  // Returns the outcome, or Pending with r.check / r.deadline_s set.
  Outcome execute(std::vector<std::string>& a, Running& r, double now_s) {
    const std::string& cmd = a[0];
    auto wait = [&](double timeout_s, std::function<Outcome(double)> check) {
      r.deadline_s = now_s + timeout_s;
      r.check = std::move(check);
      return Outcome{};
    };
    if (cmd == "help") {
      out << "commands: discover, vehicle ID, authorise|override|relinquish LOI..., fields LOI,"
             " upload FILE, download [FILE], compare FILE, mode fd|waypoint|loiter, waypoint N,"
             " steer k=v..., loiter k=v..., fail KIND, recover KIND, engine start|stop [N],"
             " lights BITS, terminate arm|execute|reset, status, watch S, sleep S, wait-mode M,"
             " wait-to N, wait-passed N, wait-alert [TEXT], wait-alt M TOL, wait-heading DEG TOL,"
             " expect-mode M, expect-control yes|no, wait-control yes|no, acquire LOI... [T],"
             " wait-link up|lost, quit\n";
      return Outcome::ok();
    }
    if (cmd == "quit" || cmd == "exit") {
      quit = true;
      queue.clear();
      return Outcome::ok();
    }
    if (cmd == "sleep") {
      const double t = a.size() > 1 ? to_number(a[1]).value_or(-1) : -1;
      if (t < 0) return Outcome::fail("usage: sleep SECONDS");
      return wait(t + 1.0, [end = now_s + t](double n) {
        return n >= end ? Outcome::ok() : Outcome{};
      });
    }
    if (cmd == "discover") {
      const double timeout = timeout_arg(a, 1);
      client.discover(now_s);
      return wait(timeout, [this](double) {
        for (const auto& [id, v] : client.vehicles()) {
          if (!v.identity) continue;
          if (!vehicle) vehicle = id;
          return Outcome::ok("vehicle=" + hex_id(id) + " tail=" +
                             std::string(v.identity->tail_number.view()) +
                             " vehicles=" + std::to_string(client.vehicles().size()));
        }
        return Outcome{};
      });
    }
    if (cmd == "vehicle") {
      if (a.size() != 2) return Outcome::fail("usage: vehicle ID");
      vehicle = static_cast<std::uint32_t>(std::stoul(a[1], nullptr, 0));
      return Outcome::ok(hex_id(vehicle));
    }
    if (cmd == "authorise" || cmd == "authorize" || cmd == "override" || cmd == "relinquish" ||
        cmd == "monitor") {
      if (!vehicle) return Outcome::fail("no vehicle selected (run discover first)");
      const double timeout = options.default_timeout_s;  // the arguments are all levels
      vsm::LoiSet loi;
      if (cmd == "monitor") loi.add(2);
      for (std::size_t i = 1; i < a.size(); ++i) {
        const auto l = to_number(a[i]);
        if (!l || *l < 2 || *l > 5 || *l != std::floor(*l)) {
          return Outcome::fail("level '" + a[i] + "' is not 2..5");
        }
        loi.add(static_cast<int>(*l));
      }
      const auto mode = cmd == "override"     ? vsm::ControlledStationMode::OverrideControl
                        : cmd == "relinquish" ? vsm::ControlledStationMode::Relinquish
                                              : vsm::ControlledStationMode::RequestControl;
      const auto* v = view();
      const std::uint64_t before = v ? v->count(vsm::MessageKind::VsmAuthorisationResponse) : 0;
      client.request_loi(vehicle, loi, mode, {}, now_s);
      return wait(timeout, [this, before](double) {
        const auto* v = view();
        if (!v || v->count(vsm::MessageKind::VsmAuthorisationResponse) <= before ||
            !v->authorisation) {
          return Outcome{};
        }
        const auto& ar = *v->authorisation;
        return Outcome::ok("granted=" + loi_text(ar.loi_granted) + " authorised=" +
                           loi_text(ar.loi_authorised) +
                           " control=" + (client.in_control(vehicle) ? "yes" : "no"));
      });
    }
    if (cmd == "acquire") {
      // RequestControl of the levels, repeated every second until this CUCS is in control (e.g.
      // once another CUCS has relinquished): an event to wait for instead of a guessed sleep.
      if (!vehicle) return Outcome::fail("no vehicle selected (run discover first)");
      // The last argument is the timeout when it cannot be a level (e.g. `acquire 2 4 60`).
      double timeout = options.default_timeout_s;
      if (a.size() > 2) {
        const auto t = to_number(a.back());
        if (t && (*t < 2 || *t > 5 || *t != std::floor(*t))) {
          timeout = *t;
          a.pop_back();
        }
      }
      vsm::LoiSet loi;
      for (std::size_t i = 1; i < a.size(); ++i) {
        const auto l = to_number(a[i]);
        if (!l || *l < 2 || *l > 5 || *l != std::floor(*l)) {
          return Outcome::fail("level '" + a[i] + "' is not 2..5");
        }
        loi.add(static_cast<int>(*l));
      }
      if (!loi.has(4) && !loi.has(5)) return Outcome::fail("usage: acquire LOI... (4 or 5 among them) [TIMEOUT]");
      client.request_loi(vehicle, loi, vsm::ControlledStationMode::RequestControl, {}, now_s);
      return wait(timeout, [this, loi, last = now_s, requests = 1](double n) mutable {
        if (client.in_control(vehicle)) {
          return Outcome::ok("control=yes requests=" + std::to_string(requests));
        }
        if (n - last >= 1.0) {
          client.request_loi(vehicle, loi, vsm::ControlledStationMode::RequestControl, {}, n);
          last = n;
          ++requests;
        }
        return Outcome{};
      });
    }
    if (cmd == "expect-control") {
      if (a.size() != 2 || (a[1] != "yes" && a[1] != "no")) {
        return Outcome::fail("usage: expect-control yes|no");
      }
      const bool c = vehicle && client.in_control(vehicle);
      return c == (a[1] == "yes") ? Outcome::ok() : Outcome::fail(std::string("control=") + (c ? "yes" : "no"));
    }
    if (cmd == "wait-control") {
      const double timeout = timeout_arg(a, 2);
      if (a.size() != 2 || (a[1] != "yes" && a[1] != "no")) {
        return Outcome::fail("usage: wait-control yes|no [TIMEOUT]");
      }
      const bool want = a[1] == "yes";
      return wait(timeout, [this, want](double) {
        const bool c = vehicle && client.in_control(vehicle);
        return c == want ? Outcome::ok() : Outcome{};
      });
    }
    if (cmd == "wait-link") {
      const double timeout = timeout_arg(a, 2);
      if (a.size() != 2 || (a[1] != "up" && a[1] != "lost")) {
        return Outcome::fail("usage: wait-link up|lost [TIMEOUT]");
      }
      const auto want = a[1] == "up" ? vsm::LinkState::Up : vsm::LinkState::Lost;
      return wait(timeout, [this, want](double n) {
        const auto* v = view();
        if (!v || v->link != want) return Outcome{};
        char b[64];
        std::snprintf(b, sizeof b, "age=%.1fs losses=%llu", v->data_age_s(n),
                      static_cast<unsigned long long>(v->link_losses));
        return Outcome::ok(b);
      });
    }
    if (cmd == "fields") {
      if (!vehicle) return Outcome::fail("no vehicle selected (run discover first)");
      const double timeout = timeout_arg(a, 2);
      const int loi = a.size() > 1 ? static_cast<int>(to_number(a[1]).value_or(0)) : 4;
      if (loi < 2 || loi > 5) return Outcome::fail("usage: fields 2..5");
      const auto type = static_cast<vsm::FieldConfigurationRequestType>(loi - 1);
      client.clear_received(vehicle);
      alerts_seen = 0;
      const auto e = client.request_field_configuration(vehicle, type, now_s);
      if (!e.ok()) return Outcome::fail("cannot encode request");
      // Whole or failed: a round ends when answers stop for one second. Ed 2.5 gives no count,
      // so answers lost after the last one received cannot be seen in their own round: a round
      // is accepted only when the next round gives the same answers (in any order: the link
      // may reorder them), without a gap in the VSM's numbering (which continues across
      // rounds, so the next round's first answers also reveal a lost tail of this one). A
      // round without any answer never confirms one (the request or every answer may have been
      // lost), nor one that lacks an answer an earlier round of the same command had (a lost
      // datagram holding every answer of one kind leaves no gap in that kind's numbering). At
      // most 5 requests, then FAIL with what was wrong.
      struct Rounds {
        std::size_t last_count{0};
        double last_change{0};
        int requests{1};
        std::vector<vsm::Message> previous;
        std::vector<vsm::Message> seen;  // every distinct answer of every round of this command
        bool have_previous{false};
        std::string last_problem;
      };
      auto st = std::make_shared<Rounds>();
      st->last_change = now_s;
      return wait(timeout, [this, st, type](double n) {
        const auto* v = view();
        if (!v) return Outcome{};  // until the timeout
        const std::size_t c = v->field_configuration.size();
        if (c != st->last_count) {
          st->last_count = c;
          st->last_change = n;
          return Outcome{};
        }
        if (n - st->last_change < 1.0) return Outcome{};
        // Nothing yet: the first answer may take a while; after 3 s the request counts as lost.
        if (c == 0 && !st->have_previous && st->requests == 1 && n - st->last_change < 3.0) return Outcome{};
        std::size_t commands = 0;
        for (const auto& m : v->field_configuration) {
          if (std::holds_alternative<vsm::FieldConfigurationCommand>(m)) ++commands;
        }
        const std::string counts = "responses=" + std::to_string(c) + " fields=" + std::to_string(commands);
        const auto same_answers = [](const std::vector<vsm::Message>& x, const std::vector<vsm::Message>& y) {
          return x.size() == y.size() && std::is_permutation(x.begin(), x.end(), y.begin());
        };
        std::size_t unseen = 0;  // answers of earlier rounds this round lacks
        for (const auto& m : v->field_configuration) {
          if (std::find(st->seen.begin(), st->seen.end(), m) == st->seen.end()) st->seen.push_back(m);
        }
        for (const auto& m : st->seen) {
          if (std::find(v->field_configuration.begin(), v->field_configuration.end(), m) ==
              v->field_configuration.end()) {
            ++unseen;
          }
        }
        if (c == 0) {
          st->last_problem = "no answer";
          st->have_previous = false;
        } else if (unseen != 0) {
          st->last_problem = std::to_string(unseen) + " answer(s) of an earlier round missing";
          st->have_previous = false;
        } else if (v->field_configuration_missing != 0) {
          st->last_problem = std::to_string(v->field_configuration_missing) + " answer(s) lost";
          st->have_previous = false;  // the gap may be the previous round's lost tail
        } else if (st->have_previous && same_answers(v->field_configuration, st->previous)) {
          return Outcome::ok(counts + " requests=" + std::to_string(st->requests) + " (confirmed)");
        } else {
          if (st->have_previous) {
            st->last_problem = "rounds differ (" + std::to_string(st->previous.size()) + " then " +
                               std::to_string(c) + " answers)";
          }
          st->previous = v->field_configuration;
          st->have_previous = true;
        }
        if (st->requests >= 5) {
          return Outcome::fail("field configuration not whole after " + std::to_string(st->requests) +
                               " requests: " + (st->last_problem.empty() ? "no confirming round" : st->last_problem) +
                               " (" + counts + ")");
        }
        ++st->requests;
        client.clear_received(vehicle);
        alerts_seen = 0;
        (void)client.request_field_configuration(vehicle, type, n);
        st->last_count = 0;
        st->last_change = n;
        return Outcome{};
      });
    }
    if (cmd == "upload") {
      if (!vehicle) return Outcome::fail("no vehicle selected (run discover first)");
      const double timeout = timeout_arg(a, 2);
      if (a.size() != 2) return Outcome::fail("usage: upload FILE");
      const vsm::Mission m = load_mission_file(a[1]);
      const auto e = client.upload_mission(vehicle, m, now_s);
      if (!e.ok()) {
        return Outcome::fail(a[1] + ": a mission item does not fit its wire format: " + e.field +
                             " (too long or out of range for the codec options in use)");
      }
      const std::size_t n = m.items.size();
      return wait(timeout, [this, n](double) {
        const auto* v = view();
        if (!v) return Outcome{};
        const auto& o = v->upload_outcome;
        const std::string tries = " attempts=" + std::to_string(o.attempts);
        if (o.state == vsm::TransferState::Complete) {
          return Outcome::ok("items=" + std::to_string(n) + tries +
                             (o.verified ? " verified by download" : " NOT verified"));
        }
        if (o.state == vsm::TransferState::Failed) return Outcome::fail(o.reason + ";" + tries);
        return Outcome{};
      });
    }
    if (cmd == "download") {
      if (!vehicle) return Outcome::fail("no vehicle selected (run discover first)");
      const double timeout = timeout_arg(a, 2);
      const std::string file = a.size() > 1 ? a[1] : "";
      const auto e = client.download_mission(vehicle, now_s);
      if (!e.ok()) return Outcome::fail("cannot encode request");
      return wait(timeout, [this, file](double) {
        const auto* v = view();
        if (!v) return Outcome{};
        const auto& o = v->download_outcome;
        const std::string tries = " attempts=" + std::to_string(o.attempts);
        // Only a whole download is written: a failed one leaves the file alone.
        if (o.state == vsm::TransferState::Failed) return Outcome::fail(o.reason + ";" + tries);
        if (o.state != vsm::TransferState::Complete) return Outcome{};
        if (!file.empty()) save_mission_file(v->downloaded, file);
        return Outcome::ok("mission_id=" + std::string(v->downloaded.mission_id.view()) +
                           " items=" + std::to_string(v->downloaded.items.size()) + tries +
                           (o.verified ? "" : " NOT verified"));
      });
    }
    if (cmd == "compare") {
      if (a.size() != 2) return Outcome::fail("usage: compare FILE");
      const auto* v = view();
      if (!v || !v->download_complete) return Outcome::fail("no completed download");
      const vsm::Mission m = load_mission_file(a[1]);
      const auto& d = v->downloaded.items;
      if (d.size() != m.items.size()) {
        return Outcome::fail("downloaded " + std::to_string(d.size()) + " items, file has " +
                             std::to_string(m.items.size()));
      }
      for (std::size_t i = 0; i < d.size(); ++i) {
        if (!(d[i] == m.items[i])) return Outcome::fail("item " + std::to_string(i) + " differs");
      }
      if (v->downloaded.mission_id.view() != m.mission_id.view()) {
        return Outcome::fail("mission ID '" + std::string(v->downloaded.mission_id.view()) +
                             "' differs from the file's '" + std::string(m.mission_id.view()) + "'");
      }
      return Outcome::ok("identical mission_id=" + std::string(m.mission_id.view()) +
                         " items=" + std::to_string(d.size()));
    }
    if (cmd == "mode") {
      const auto m = a.size() == 2 ? mode_from(a[1]) : std::nullopt;
      if (!m) return Outcome::fail("usage: mode fd|waypoint|loiter");
      return send(vsm::VehicleOperatingModeCommand{*m}, now_s);
    }
    if (cmd == "waypoint") {
      const auto n = a.size() == 2 ? to_number(a[1]) : std::nullopt;
      if (!n || *n < 1 || *n > 65535) return Outcome::fail("usage: waypoint 1..65535");
      vsm::VehicleSteeringCommand s;
      s.commanded_waypoint_number = static_cast<std::uint16_t>(*n);
      return send(s, now_s);
    }
    if (cmd == "steer") {
      std::string err;
      auto kv = key_values(a, 1, &err);
      if (!err.empty()) return Outcome::fail(err);
      vsm::VehicleSteeringCommand s;
      s.altitude_type = vsm::AltitudeType::Wgs84;
      s.speed_type = vsm::SpeedType::True;
      for (const auto& [k, text] : kv) {
        const auto v = to_number(text);
        if (!v) return Outcome::fail(k + ": '" + text + "' is not a number");
        if (k == "alt") {
          s.altitude_command_type = vsm::AltitudeCommandType::Altitude;
          s.commanded_altitude_m = *v;
        } else if (k == "vs") {
          s.altitude_command_type = vsm::AltitudeCommandType::VerticalSpeed;
          s.commanded_vertical_speed_m_s = *v;
        } else if (k == "heading") {
          s.heading_command_type = vsm::HeadingCommandType::Heading;
          s.commanded_heading_rad = *v * kDeg;
        } else if (k == "course") {
          s.heading_command_type = vsm::HeadingCommandType::Course;
          s.commanded_course_rad = *v * kDeg;
        } else if (k == "roll") {
          s.heading_command_type = vsm::HeadingCommandType::Roll;
          s.commanded_roll_rad = *v * kDeg;
        } else if (k == "turn_rate") {
          s.heading_command_type = vsm::HeadingCommandType::HeadingRate;
          s.commanded_turn_rate_rad_s = *v * kDeg;
        } else if (k == "speed") {
          s.commanded_speed_m_s = *v;
        } else if (k == "ias") {
          s.commanded_speed_m_s = *v;
          s.speed_type = vsm::SpeedType::Indicated;
        } else {
          return Outcome::fail("unknown key '" + k + "' (alt, vs, heading, course, roll, turn_rate, speed, ias)");
        }
      }
      return send(s, now_s);
    }
    if (cmd == "loiter") {
      std::string err;
      auto kv = key_values(a, 1, &err);
      if (!err.empty()) return Outcome::fail(err);
      vsm::LoiterConfiguration l;
      l.altitude_type = vsm::AltitudeType::Wgs84;
      l.speed_type = vsm::SpeedType::True;
      for (const auto& [k, text] : kv) {
        if (k == "type") {
          if (text == "circular") l.loiter_type = vsm::LoiterType::Circular;
          else if (text == "racetrack") l.loiter_type = vsm::LoiterType::Racetrack;
          else if (text == "figure8") l.loiter_type = vsm::LoiterType::FigureEight;
          else if (text == "hover") l.loiter_type = vsm::LoiterType::Hover;
          else return Outcome::fail("type: '" + text + "' is not circular, racetrack, figure8 or hover");
          continue;
        }
        if (k == "dir") {
          if (text == "cw") l.direction = vsm::LoiterDirection::Clockwise;
          else if (text == "ccw") l.direction = vsm::LoiterDirection::CounterClockwise;
          else if (text == "wind") l.direction = vsm::LoiterDirection::IntoTheWind;
          else if (text == "auto") l.direction = vsm::LoiterDirection::VehicleDependent;
          else return Outcome::fail("dir: '" + text + "' is not cw, ccw, wind or auto");
          continue;
        }
        const auto v = to_number(text);
        if (!v) return Outcome::fail(k + ": '" + text + "' is not a number");
        if (k == "radius") l.radius_m = *v;
        else if (k == "length") l.length_m = *v;
        else if (k == "bearing") l.bearing_rad = *v * kDeg;
        else if (k == "alt") l.altitude_m = *v;
        else if (k == "speed") l.speed_m_s = *v;
        else return Outcome::fail("unknown key '" + k + "' (type, radius, length, bearing, dir, alt, speed)");
      }
      return send(l, now_s);
    }
    if (cmd == "fail" || cmd == "recover") {
      const auto k = a.size() == 2 ? avsim::failure_kind_from_string(a[1]) : std::nullopt;
      if (!k) return Outcome::fail("usage: " + cmd + " KIND (engine_stop, gps_loss, ...)");
      vsm::FlightTerminationCommand f;
      f.state = vsm::FlightTerminationState::Reset;
      f.mode = static_cast<std::uint8_t>((cmd == "fail" ? kInjectFailureMode : kRecoverFailureMode) +
                                         static_cast<int>(*k));
      return send(f, now_s);
    }
    if (cmd == "terminate") {
      vsm::FlightTerminationCommand f;
      if (a.size() == 2 && a[1] == "arm") f.state = vsm::FlightTerminationState::Arm;
      else if (a.size() == 2 && a[1] == "execute") f.state = vsm::FlightTerminationState::Execute;
      else if (a.size() == 2 && a[1] == "reset") f.state = vsm::FlightTerminationState::Reset;
      else return Outcome::fail("usage: terminate arm|execute|reset");
      return send(f, now_s);
    }
    if (cmd == "engine") {
      vsm::EngineCommand e;
      if (a.size() >= 2 && a[1] == "start") e.command = vsm::EngineCommandType::Start;
      else if (a.size() >= 2 && a[1] == "stop") e.command = vsm::EngineCommandType::Stop;
      else return Outcome::fail("usage: engine start|stop [N]");
      e.engine_number = a.size() > 2 ? static_cast<std::int32_t>(to_number(a[2]).value_or(-1)) : 0;
      return send(e, now_s);
    }
    if (cmd == "lights") {
      const auto b = a.size() == 2 ? to_number(a[1]) : std::nullopt;
      if (!b || *b < 0 || *b > 65535) return Outcome::fail("usage: lights BITS (0..65535)");
      return send(vsm::VehicleLightsCommand{static_cast<std::uint16_t>(*b)}, now_s);
    }
    if (cmd == "status") return Outcome::ok(telemetry());
    if (cmd == "watch") {
      const double t = a.size() > 1 ? to_number(a[1]).value_or(-1) : -1;
      if (t < 0) return Outcome::fail("usage: watch SECONDS");
      watch_next_s = now_s;
      return wait(t + 1.0, [this, end = now_s + t](double n) {
        if (n >= watch_next_s) {
          out << "  " << telemetry() << "\n" << std::flush;
          watch_next_s = n + options.watch_interval_s;
        }
        return n >= end ? Outcome::ok() : Outcome{};
      });
    }
    if (cmd == "wait-mode" || cmd == "expect-mode") {
      const double timeout = timeout_arg(a, 2);
      const auto m = a.size() == 2 ? mode_from(a[1]) : std::nullopt;
      if (!m) return Outcome::fail("usage: " + cmd + " fd|waypoint|loiter [TIMEOUT]");
      auto check = [this, m = *m](double) {
        const auto* v = view();
        const auto* r = v ? v->get<vsm::VehicleOperatingModeReport>() : nullptr;
        if (r && r->mode == m) return Outcome::ok(vsm::to_string(m));
        return Outcome{};
      };
      if (cmd == "expect-mode") {
        Outcome o = check(now_s);
        if (o.state == Outcome::Pending) {
          const auto* v = view();
          const auto* r = v ? v->get<vsm::VehicleOperatingModeReport>() : nullptr;
          o = Outcome::fail(std::string("mode is ") + (r ? vsm::to_string(r->mode) : "unknown"));
        }
        return o;
      }
      return wait(timeout, check);
    }
    if (cmd == "wait-to" || cmd == "wait-passed") {
      const double timeout = timeout_arg(a, 2);
      const auto n = a.size() == 2 ? to_number(a[1]) : std::nullopt;
      if (!n) return Outcome::fail("usage: " + cmd + " N [TIMEOUT]");
      const bool to = cmd == "wait-to";
      return wait(timeout, [this, to, n = static_cast<std::uint16_t>(*n)](double) {
        const auto* v = view();
        const auto* w = v ? v->get<vsm::FromToNextWaypointStates>() : nullptr;
        if (w && (to ? w->to.waypoint_number : w->from.waypoint_number) == n) {
          return Outcome::ok("from=" + std::to_string(w->from.waypoint_number) +
                             " to=" + std::to_string(w->to.waypoint_number));
        }
        return Outcome{};
      });
    }
    if (cmd == "wait-alert") {
      const double timeout = timeout_arg(a, 1);
      std::string text;
      for (std::size_t i = 1; i < a.size(); ++i) {
        if (i > 1) text += ' ';
        text += a[i];
      }
      return wait(timeout, [this, text](double) {
        const auto* v = view();
        if (!v) return Outcome{};
        for (; alerts_seen < v->alerts.size(); ++alerts_seen) {
          const auto& al = v->alerts[alerts_seen];
          const std::string t(al.text.view());
          if (text.empty() || t.find(text) != std::string::npos ||
              text == vsm::to_string(al.subsystem_id)) {
            ++alerts_seen;
            return Outcome::ok(std::string(vsm::to_string(al.subsystem_id)) + " " +
                               vsm::to_string(al.priority) + " '" + t + "'");
          }
        }
        return Outcome{};
      });
    }
    if (cmd == "wait-alt" || cmd == "wait-heading") {
      const double timeout = timeout_arg(a, 3);
      const auto target = a.size() == 3 ? to_number(a[1]) : std::nullopt;
      const auto tol = a.size() == 3 ? to_number(a[2]) : std::nullopt;
      if (!target || !tol) return Outcome::fail("usage: " + cmd + " VALUE TOLERANCE [TIMEOUT]");
      const bool alt = cmd == "wait-alt";
      return wait(timeout, [this, alt, target = *target, tol = *tol](double) {
        const auto* v = view();
        const auto* s = v ? v->get<vsm::InertialStates>() : nullptr;
        if (!s) return Outcome{};
        double value = alt ? s->altitude_m : s->heading_rad / kDeg;
        double err = value - target;
        if (!alt) err = std::remainder(err, 360.0);
        if (std::abs(err) <= tol) {
          char b[64];
          std::snprintf(b, sizeof b, "%.1f", value);
          return Outcome::ok(b);
        }
        return Outcome{};
      });
    }
    return Outcome::fail("unknown command '" + cmd + "' (try help)");
  }

  std::string telemetry() const {
    const auto* v = view();
    if (!v) return "no vehicle";
    std::ostringstream s;
    s.setf(std::ios::fixed);
    s.precision(1);
    s << "vehicle=" << hex_id(vehicle);
    if (const auto* m = v->get<vsm::VehicleOperatingModeReport>()) s << " mode=" << vsm::to_string(m->mode);
    if (const auto* i = v->get<vsm::InertialStates>()) {
      s.precision(5);
      s << " lat=" << i->latitude_rad / kDeg << "deg lon=" << i->longitude_rad / kDeg << "deg";
      s.precision(1);
      double hdg = std::fmod(i->heading_rad / kDeg + 360.0, 360.0);
      s << " alt=" << i->altitude_m << "m hdg=" << hdg << "deg";
    }
    if (const auto* a = v->get<vsm::AirAndGroundRelativeStates>()) s << " tas=" << a->true_airspeed_m_s << "m/s";
    if (const auto* w = v->get<vsm::FromToNextWaypointStates>()) {
      s << " from=" << w->from.waypoint_number << " to=" << w->to.waypoint_number;
    }
    s << " alerts=" << v->alerts.size() << " control=" << (client.in_control(vehicle) ? "yes" : "no");
    // The link as the VSM sees it: after its session timeout the data are stale and the session
    // (and control) is over until the next authorise.
    const double age = v->data_age_s(last_now_s);
    s << " link=" << (v->link == vsm::LinkState::Lost ? "lost" : v->link == vsm::LinkState::Up ? "up" : "unknown");
    if (std::isfinite(age)) s << " age=" << age << "s";
    if (v->link == vsm::LinkState::Lost) s << " STALE";
    return s.str();
  }

  void poll(double now_s) {
    last_now_s = now_s;
    client.poll(now_s);
    for (int guard = 0; guard < 64; ++guard) {
      if (running) {
        Outcome o = running->check(now_s);
        if (o.state == Outcome::Pending && now_s > running->deadline_s) {
          o = Outcome::fail("timeout");
        }
        if (o.state == Outcome::Pending) return;
        Running r = std::move(*running);
        running.reset();
        finish(r, o);
        continue;
      }
      if (queue.empty() || quit) return;
      const std::string line = queue.front();
      queue.pop_front();
      start(line, now_s);
    }
  }
};

CucsConsole::CucsConsole(const CucsConsoleOptions& options, vsm::Transport& transport,
                         std::ostream& out)
    : impl_(std::make_unique<Impl>(options, transport, out)) {}
CucsConsole::~CucsConsole() = default;

void CucsConsole::add_line(const std::string& line) {
  const auto b = line.find_first_not_of(" \t\r\n");
  if (b == std::string::npos || line[b] == '#') return;
  const auto e = line.find_last_not_of(" \t\r\n");
  impl_->queue.push_back(line.substr(b, e - b + 1));
}
void CucsConsole::poll(double now_s) { impl_->poll(now_s); }
bool CucsConsole::idle() const { return impl_->queue.empty() && !impl_->running; }
bool CucsConsole::quit_requested() const { return impl_->quit; }
int CucsConsole::failures() const { return impl_->failures; }
int CucsConsole::release_all(double now_s) {
  int n = 0;
  for (const auto& [id, v] : impl_->client.vehicles()) {
    if (v.authorisation && v.authorisation->loi_granted.mask() != 0 && v.link != vsm::LinkState::Lost) {
      impl_->client.request_loi(id, vsm::LoiSet{}, vsm::ControlledStationMode::Relinquish, {}, now_s);
      ++n;
    }
  }
  return n;
}

const vsm::CucsClient& CucsConsole::client() const { return impl_->client; }
std::string CucsConsole::telemetry_line() const { return impl_->telemetry(); }

}  // namespace avsim_vsm
