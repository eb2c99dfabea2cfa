// avsim-run: flies a scenario (data/scenarios/README.md) and writes, per vehicle, the true and the
// reported (sensor) state to a CSV file.
//
//   avsim-run SCENARIO [--end=SECONDS] [--csv=OUT] [--rate=HZ] [--data=DIR] [--paced=FACTOR]
//             [--players-csv=OUT] [--payload-csv=OUT]
//
// --players-csv: the truth of the scenario's other players (avsim/players.hpp), one row per player
// per record; --payload-csv: each vehicle's payloads (avsim/payload.hpp: angles, FOV, image centre,
// validity, range, pointing error), one row per payload station per record. Same rate as --csv.
//
// Exit status: 0 done, 2 bad arguments or scenario (one-line message on stderr), 1 other errors.
#include <CLI/CLI.hpp>
#include <cmath>
#include <cstdio>
#include <exception>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>

#include "app_cli.hpp"
#include "avsim/scenario.hpp"
#include "avsim/world.hpp"
#include "fdm/error.hpp"

namespace {

constexpr double kRadToDeg = 180.0 / 3.14159265358979323846;

struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Error messages on one line: newlines of nested messages become "; ".
std::string one_line(std::string s) {
  for (std::size_t i = 0; (i = s.find('\n', i)) != std::string::npos;) s.replace(i, 1, "; ");
  return s;
}

void write_header(std::ostream& out) {
  out << "time_s,id,lat_deg,lon_deg,alt_m,tas_m_s,gs_m_s,heading_deg,pitch_deg,roll_deg,"
         "nav_lat_deg,nav_lon_deg,nav_alt_m,nav_ias_m_s,nav_heading_deg,nav_error_m,"
         "mode,engine_running,energy_fraction,link_lost,gliding,returning_home,on_ground,"
         "worst_health,health_text\n";
}

std::string csv_text(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + "\"";
}

void write_rows(std::ostream& out, const avsim::World& world) {
  char buf[512];
  for (std::size_t i = 0; i < world.size(); ++i) {
    const avsim::SimulatedVehicle& sv = world.vehicle(i);
    const fdm::ModelState& t = sv.vehicle().truth();
    const avsim::NavigationSolution& n = sv.vehicle().navigation();
    const avsim::VehicleSystemsState& s = sv.systems();
    std::string text;
    for (const auto& e : sv.health().entries()) {
      if (e.state == avsim::HealthState::Nominal) continue;
      if (!text.empty()) text += "; ";
      text += e.text;
    }
    std::snprintf(buf, sizeof buf,
                  "%.3f,%s,%.8f,%.8f,%.3f,%.3f,%.3f,%.3f,%.3f,%.3f,%.8f,%.8f,%.3f,%.3f,%.3f,%.2f,"
                  "%s,%d,%.4f,%d,%d,%d,%d,%s,",
                  world.time_s(), sv.id().c_str(), t.latitude_geod_rad * kRadToDeg,
                  t.longitude_rad * kRadToDeg, t.altitude_msl_m, t.true_airspeed_m_s,
                  t.ground_speed_m_s, t.psi_rad * kRadToDeg, t.theta_rad * kRadToDeg,
                  t.phi_rad * kRadToDeg, n.latitude_rad * kRadToDeg, n.longitude_rad * kRadToDeg,
                  n.altitude_msl_m, n.indicated_airspeed_m_s, n.psi_rad * kRadToDeg,
                  sv.sensors().horizontal_error_m(), avsim::to_string(sv.vehicle().mode()),
                  s.engine_running ? 1 : 0, s.energy_fraction, s.link_lost ? 1 : 0,
                  s.gliding ? 1 : 0, s.returning_home ? 1 : 0,
                  (s.on_ground || avsim::on_ground(s.phase)) ? 1 : 0,
                  avsim::to_string(sv.health().worst()));
    out << buf << csv_text(text) << '\n';
  }
}

void write_players_header(std::ostream& out) {
  out << "time_s,id,identity,side,kind,lat_deg,lon_deg,alt_m,heading_deg,speed_m_s,leg,finished\n";
}

void write_player_rows(std::ostream& out, const avsim::World& world) {
  char buf[256];
  const avsim::PlayerSet& ps = world.players();
  for (std::size_t i = 0; i < ps.size(); ++i) {
    const avsim::Player& p = ps.at(i);
    const avsim::PlayerState& s = p.state();
    std::snprintf(buf, sizeof buf, "%.3f,%s,", world.time_s(), p.setup().id.c_str());
    out << buf << csv_text(p.setup().identity);
    std::snprintf(buf, sizeof buf, ",%s,%s,%.8f,%.8f,%.3f,%.3f,%.3f,%d,%d\n",
                  avsim::to_string(p.setup().side), avsim::to_string(p.setup().kind),
                  s.latitude_rad * kRadToDeg, s.longitude_rad * kRadToDeg, s.altitude_m,
                  s.heading_rad * kRadToDeg, s.speed_m_s, s.leg, s.finished ? 1 : 0);
    out << buf;
  }
}

void write_payload_header(std::ostream& out) {
  out << "time_s,id,station,mode,pointing,azimuth_deg,elevation_deg,hfov_deg,vfov_deg,"
         "image_valid,image_lat_deg,image_lon_deg,image_alt_m,slant_range_m,laser_range_m,"
         "pointing_error_deg,outside_field_of_regard,obstructed,target,refused_commands\n";
}

void write_payload_rows(std::ostream& out, const avsim::World& world) {
  char buf[512];
  for (std::size_t i = 0; i < world.size(); ++i) {
    const avsim::SimulatedVehicle& sv = world.vehicle(i);
    for (const avsim::Gimbal& g : sv.payloads().gimbals()) {
      const avsim::GimbalStatus& s = g.status();
      std::snprintf(buf, sizeof buf,
                    "%.3f,%s,%d,%s,%s,%.4f,%.4f,%.4f,%.4f,%d,%.8f,%.8f,%.3f,%.2f,%.2f,%.4f,%d,%d,",
                    world.time_s(), sv.id().c_str(), g.config().station, avsim::to_string(s.mode),
                    avsim::to_string(s.pointing), s.azimuth_rad * kRadToDeg,
                    s.elevation_rad * kRadToDeg, s.hfov_rad * kRadToDeg, s.vfov_rad * kRadToDeg,
                    s.image_valid ? 1 : 0, s.image_latitude_rad * kRadToDeg,
                    s.image_longitude_rad * kRadToDeg, s.image_altitude_m, s.slant_range_m,
                    s.laser_range_m, s.pointing_error_rad * kRadToDeg,
                    s.outside_field_of_regard ? 1 : 0, s.obstructed ? 1 : 0);
      out << buf << csv_text(s.pointing == avsim::PointingMode::TargetSlaved ? g.target_id() : "")
          << ',' << s.refused_commands << '\n';
    }
  }
}

}  // namespace

// The longest run --end may ask for (116 days of simulated time): more is a typo, not a run.
constexpr double kMaxEndS = 1.0e7;

int main(int argc, char** argv) {
  CLI::App app{"avsim-run: fly a scenario file and write truth and sensor state to CSV",
               "avsim-run"};
  std::string scenario_file, csv_file, data_dir, players_csv_file, payload_csv_file;
  double end_s = std::nan("");
  double rate_hz = 1.0;
  double paced = 0.0;
  app.add_option("SCENARIO", scenario_file, "scenario file (data/scenarios/README.md)")->required();
  app.add_option("--end", end_s, "simulated seconds to fly (default: the scenario's end_s)");
  app.add_option("--csv", csv_file, "CSV output file (default: no output)");
  app.add_option("--players-csv", players_csv_file,
                 "CSV file of the other players' truth (default: no output)");
  app.add_option("--payload-csv", payload_csv_file,
                 "CSV file of the vehicles' payload states (default: no output)");
  app.add_option("--rate", rate_hz, "CSV rows per simulated second per vehicle (default 1)");
  app.add_option("--data", data_dir, "data folder with aircraft/ and vehicles/ (default: the "
                                     "scenario's data_dir)");
  app.add_option("--paced", paced,
                 "run paced to the wall clock at this speed factor (1 = real time; default: batch)");
  std::string log_level;  // --version, --log-level: apps/common/app_cli.hpp
  app.set_version_flag("--version", avsim_apps::version_line("avsim-run"));
  app.add_option("--log-level", log_level,
                 "trace, debug, info, warn, error, off (default: SPDLOG_LEVEL, else warn); logs go to stderr");
  try {
    app.parse(argc, argv);
    avsim_apps::setup_logging(log_level);
  } catch (const std::invalid_argument& e) {
    std::cerr << "avsim-run: " << e.what() << "\n";
    return 2;
  } catch (const CLI::CallForHelp&) {
    std::cout << app.help();
    return 0;
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "avsim-run: " << one_line(e.what()) << "\n";
    return 2;
  }

  try {
    // (--end=nan must not read as "not given": the option's count says whether it was)
    const bool end_given = app.count("--end") > 0;
    if (end_given && !(end_s >= 0.0 && end_s <= kMaxEndS)) {
      std::ostringstream m;
      m << "--end=" << end_s << " must be a finite time in [0, " << kMaxEndS << "] s";
      throw UsageError(m.str());
    }
    if (!(rate_hz > 0.0 && rate_hz <= 1000.0)) {
      throw UsageError("--rate=" + std::to_string(rate_hz) + " must be in (0, 1000] Hz");
    }
    if (paced < 0.0 || !std::isfinite(paced)) {
      throw UsageError("--paced=" + std::to_string(paced) + " must be > 0 (or absent: batch)");
    }
    avsim::Scenario scenario;
    try {
      scenario = avsim::load_scenario(scenario_file, data_dir);
    } catch (const std::exception& e) {
      throw UsageError(e.what());
    }
    if (!end_given) end_s = scenario.end_s;

    std::ofstream out;
    if (!csv_file.empty()) {
      out.open(csv_file);
      if (!out) throw UsageError("--csv=" + csv_file + ": cannot open for writing");
      write_header(out);
    }
    std::ofstream players_out, payload_out;
    if (!players_csv_file.empty()) {
      players_out.open(players_csv_file);
      if (!players_out) throw UsageError("--players-csv=" + players_csv_file + ": cannot open for writing");
      write_players_header(players_out);
    }
    if (!payload_csv_file.empty()) {
      payload_out.open(payload_csv_file);
      if (!payload_out) throw UsageError("--payload-csv=" + payload_csv_file + ": cannot open for writing");
      write_payload_header(payload_out);
    }
    avsim::World world = avsim::build_world(scenario);
    const double dt = world.options().step_s;
    const auto every = static_cast<std::uint64_t>(std::max(1.0, std::round(1.0 / (rate_hz * dt))));
    auto record_all = [&](const avsim::World& w) {
      if (out.is_open()) write_rows(out, w);
      if (players_out.is_open()) write_player_rows(players_out, w);
      if (payload_out.is_open()) write_payload_rows(payload_out, w);
    };
    auto record = [&](const avsim::World& w) {
      if (w.step_count() % every == 0) record_all(w);
    };
    record_all(world);
    if (paced > 0.0) {
      world.run_paced(end_s, paced, record);
    } else {
      while (world.time_s() < end_s - 1e-9) {
        world.step();
        record(world);
      }
    }
    if (out.is_open()) {
      out.flush();
      if (!out) throw std::runtime_error("--csv=" + csv_file + ": write failed");
    }
    for (auto [f, name] : {std::pair{&players_out, &players_csv_file}, std::pair{&payload_out, &payload_csv_file}}) {
      if (!f->is_open()) continue;
      f->flush();
      if (!*f) throw std::runtime_error(*name + ": write failed");
    }
    std::size_t on_ground = 0;
    for (std::size_t i = 0; i < world.size(); ++i) {
      const avsim::VehicleSystemsState& s = world.vehicle(i).systems();
      on_ground += s.on_ground || avsim::on_ground(s.phase);  // parked ones too
    }
    std::cerr << "avsim-run: " << scenario.name << ": " << world.size() << " vehicle(s), "
              << world.time_s() << " s flown, " << on_ground << " on the ground";
    if (world.players().size() > 0) std::cerr << ", " << world.players().size() << " other player(s)";
    std::cerr << "\n";
  } catch (const UsageError& e) {
    std::cerr << "avsim-run: " << one_line(e.what()) << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "avsim-run: " << one_line(e.what()) << "\n";
    return 1;
  }
  return 0;
}
