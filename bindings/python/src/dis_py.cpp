// avsim.dis: DIS Entity State PDUs from Python (libdis through avsim_vsm's DisLink helpers): a
// Publisher of vehicles (sim.SimulatedVehicle or a state given in local terms) and a Listener
// whose remote entities come back in local terms.
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <array>
#include <string>
#include <tuple>

#include "avsim/world.hpp"
#include "avsim_vsm/dis_link.hpp"
#include "dis/geodesy.hpp"

namespace py = pybind11;

namespace {

using TypeTuple = std::array<int, 7>;

dis::EntityType type_of(const TypeTuple& t) {
  for (std::size_t i = 0; i < 7; ++i) {
    const int hi = i == 2 ? 65535 : 255;
    if (t[i] < 0 || t[i] > hi)
      throw py::value_error("entity_type[" + std::to_string(i) + "] = " + std::to_string(t[i]) +
                            " is outside [0, " + std::to_string(hi) + "]");
  }
  return {static_cast<std::uint8_t>(t[0]), static_cast<std::uint8_t>(t[1]),
          static_cast<std::uint16_t>(t[2]), static_cast<std::uint8_t>(t[3]),
          static_cast<std::uint8_t>(t[4]), static_cast<std::uint8_t>(t[5]),
          static_cast<std::uint8_t>(t[6])};
}

TypeTuple tuple_of(const dis::EntityType& t) {
  return {t.kind, t.domain, t.country, t.category, t.subcategory, t.specific, t.extra};
}

dis::ForceId force_of(const std::string& f) {
  if (f == "Friendly") return dis::ForceId::Friendly;
  if (f == "Opposing") return dis::ForceId::Opposing;
  if (f == "Neutral") return dis::ForceId::Neutral;
  if (f == "Other") return dis::ForceId::Other;
  throw py::value_error("force '" + f + "' is not Friendly, Opposing, Neutral or Other");
}

const char* force_name(dis::ForceId f) {
  switch (f) {
    case dis::ForceId::Friendly: return "Friendly";
    case dis::ForceId::Opposing: return "Opposing";
    case dis::ForceId::Neutral: return "Neutral";
    default: return "Other";
  }
}

}  // namespace

void init_dis(py::module_& m) {
  py::class_<dis::Publisher>(m, "Publisher", R"pbdoc(Sends DIS Entity State PDUs (IEEE 1278.1-2012)
of local entities over UDP when dead reckoning says one is due (1 m, 3 deg, 5 s heartbeat by
default).)pbdoc")
      .def(py::init([](const std::string& address, int exercise_id, int site, int application,
                       int algorithm, bool broadcast, double position_threshold_m,
                       double orientation_threshold_deg, double heartbeat_s) {
             dis::Publisher::Config c;
             try {
               c.to = dis::Endpoint::parse(address);
             } catch (const std::invalid_argument& e) {
               throw py::value_error(e.what());
             }
             if (exercise_id < 1 || exercise_id > 255) throw py::value_error("exercise_id must be 1..255");
             if (site < 1 || site > 65534 || application < 1 || application > 65534)
               throw py::value_error("site and application must be 1..65534");
             if (algorithm < 1 || algorithm > 9) throw py::value_error("algorithm must be 1..9");
             if (!(position_threshold_m > 0.0) || !(orientation_threshold_deg > 0.0) || !(heartbeat_s > 0.0))
               throw py::value_error("thresholds and heartbeat must be > 0");
             c.exercise_id = static_cast<std::uint8_t>(exercise_id);
             c.site = static_cast<std::uint16_t>(site);
             c.application = static_cast<std::uint16_t>(application);
             c.algorithm = static_cast<dis::DrAlgorithm>(algorithm);
             c.broadcast = broadcast;
             c.thresholds = {position_threshold_m, orientation_threshold_deg, heartbeat_s};
             return std::make_unique<dis::Publisher>(c);
           }),
           py::arg("address") = "127.0.0.1:3000", py::arg("exercise_id") = 1, py::arg("site") = 1,
           py::arg("application") = 1, py::arg("algorithm") = 4, py::arg("broadcast") = false,
           py::arg("position_threshold_m") = 1.0, py::arg("orientation_threshold_deg") = 3.0,
           py::arg("heartbeat_s") = 5.0,
           "A publisher to address 'HOST[:PORT]' (algorithm: 2 FPW, 3 RPW, 4 RVW, 5 FVW, 6-9 body).")
      .def(
          "add_entity",
          [](dis::Publisher& p, int number, const TypeTuple& type, const std::string& marking,
             const std::string& force) {
            if (number < 1 || number > 65534) throw py::value_error("entity number must be 1..65534");
            try {
              return p.add_entity(static_cast<std::uint16_t>(number), type_of(type), marking, force_of(force));
            } catch (const std::invalid_argument& e) {
              throw py::value_error(e.what());
            }
          },
          py::arg("number"), py::arg("entity_type") = TypeTuple{1, 2, 0, 50, 0, 0, 0},
          py::arg("marking") = "", py::arg("force") = "Friendly",
          "Add a local entity; returns its index. entity_type: (kind, domain, country, category, "
          "subcategory, specific, extra).")
      .def(
          "publish_vehicle",
          [](dis::Publisher& p, std::size_t index, const avsim::SimulatedVehicle& v) {
            if (index >= p.entity_count()) throw py::index_error("no entity " + std::to_string(index));
            const fdm::ModelState& s = v.vehicle().truth();
            return p.publish(index, s.time_s, avsim_vsm::dis_kinematics(s));
          },
          py::arg("index"), py::arg("vehicle"),
          "Check entity `index` against a sim.SimulatedVehicle's truth at its time; send when due. "
          "Returns True when a PDU was sent.")
      .def(
          "publish",
          [](dis::Publisher& p, std::size_t index, double time_s, double latitude_rad,
             double longitude_rad, double altitude_m, const std::array<double, 3>& velocity_ned_m_s,
             double heading_rad, double pitch_rad, double roll_rad,
             const std::array<double, 3>& body_rates_rad_s) {
            if (index >= p.entity_count()) throw py::index_error("no entity " + std::to_string(index));
            for (double x : {time_s, latitude_rad, longitude_rad, altitude_m, heading_rad, pitch_rad, roll_rad,
                             velocity_ned_m_s[0], velocity_ned_m_s[1], velocity_ned_m_s[2],
                             body_rates_rad_s[0], body_rates_rad_s[1], body_rates_rad_s[2]})
              if (!std::isfinite(x)) throw py::value_error("publish: every value must be finite");
            dis::KinematicState k;
            k.position_m = dis::geodetic_to_ecef({latitude_rad, longitude_rad, altitude_m});
            k.velocity_m_s = dis::ned_to_ecef(latitude_rad, longitude_rad,
                                              {velocity_ned_m_s[0], velocity_ned_m_s[1], velocity_ned_m_s[2]});
            k.orientation_rad =
                dis::dis_orientation_from_ned(latitude_rad, longitude_rad, {heading_rad, pitch_rad, roll_rad});
            k.angular_velocity_rad_s = {body_rates_rad_s[0], body_rates_rad_s[1], body_rates_rad_s[2]};
            return p.publish(index, time_s, k);
          },
          py::arg("index"), py::arg("time_s"), py::arg("latitude_rad"), py::arg("longitude_rad"),
          py::arg("altitude_m"), py::arg("velocity_ned_m_s") = std::array<double, 3>{0.0, 0.0, 0.0},
          py::arg("heading_rad") = 0.0, py::arg("pitch_rad") = 0.0, py::arg("roll_rad") = 0.0,
          py::arg("body_rates_rad_s") = std::array<double, 3>{0.0, 0.0, 0.0},
          "Check entity `index` at time_s against a state in local terms (WGS-84, NED); send when due.")
      .def_property_readonly("sent", &dis::Publisher::sent, "PDUs sent.")
      .def_property_readonly("send_failures", &dis::Publisher::send_failures, "Sends the system refused.")
      .def("__len__", &dis::Publisher::entity_count, "Number of entities.");

  py::class_<dis::Listener>(m, "Listener", R"pbdoc(Receives DIS Entity State PDUs on a UDP port;
bad datagrams are refused and counted.)pbdoc")
      .def(py::init([](int port, const std::string& bind_address, int exercise_id, int own_site,
                       int own_application, double timeout_s) {
             if (port < 0 || port > 65535) throw py::value_error("port must be 0..65535");
             dis::Listener::Config c;
             c.port = static_cast<std::uint16_t>(port);
             c.bind_address = bind_address;
             c.exercise_id = exercise_id;
             c.own_site = own_site;
             c.own_application = own_application;
             c.timeout_s = timeout_s;
             return std::make_unique<dis::Listener>(c);
           }),
           py::arg("port") = 3000, py::arg("bind_address") = "0.0.0.0", py::arg("exercise_id") = -1,
           py::arg("own_site") = -1, py::arg("own_application") = -1, py::arg("timeout_s") = 12.0,
           "A listener (port 0: any free port; exercise_id -1: every exercise; own_site and "
           "own_application: ignore those entities).")
      .def_property_readonly("port", &dis::Listener::port, "The port listened on.")
      .def("poll", &dis::Listener::poll, py::arg("time_s"),
           "Handle every waiting datagram as received at time_s; returns how many.")
      .def(
          "wait", [](dis::Listener& l, int timeout_ms) { return l.wait(timeout_ms); },
          py::arg("timeout_ms"), py::call_guard<py::gil_scoped_release>(),
          "Wait up to timeout_ms for a datagram; True when one is waiting.")
      .def(
          "entities",
          [](dis::Listener& l, double time_s) {
            py::list out;
            for (const auto& e : l.entities_at(time_s)) {
              const avsim_vsm::DisRemotePlayer p = avsim_vsm::to_local(e);
              py::dict d;
              d["id"] = std::make_tuple(e.id.site, e.id.application, e.id.entity);
              d["exercise_id"] = e.exercise_id;
              d["marking"] = e.marking;
              d["entity_type"] = tuple_of(e.type);
              d["force"] = force_name(e.force_id);
              d["latitude_rad"] = p.latitude_rad;
              d["longitude_rad"] = p.longitude_rad;
              d["altitude_m"] = p.altitude_m;
              d["velocity_ned_m_s"] =
                  std::make_tuple(p.velocity_ned_m_s[0], p.velocity_ned_m_s[1], p.velocity_ned_m_s[2]);
              d["heading_rad"] = p.heading_rad;
              d["pitch_rad"] = p.pitch_rad;
              d["roll_rad"] = p.roll_rad;
              d["age_s"] = e.age_s;
              d["pdus"] = e.pdus;
              out.append(d);
            }
            return out;
          },
          py::arg("time_s"),
          "The remote entities extrapolated to time_s, as dicts: id (site, application, entity), "
          "exercise_id, marking, entity_type, force, latitude_rad, longitude_rad, altitude_m, "
          "velocity_ned_m_s, heading_rad, pitch_rad, roll_rad, age_s, pdus.")
      .def_property_readonly(
          "counts",
          [](const dis::Listener& l) {
            const auto& c = l.counts();
            py::dict d;
            d["datagrams"] = c.datagrams;
            d["accepted"] = c.accepted;
            d["short"] = c.short_;
            d["wrong_version"] = c.wrong_version;
            d["other_pdu_type"] = c.other_pdu_type;
            d["bad_length"] = c.bad_length;
            d["not_finite"] = c.not_finite;
            d["other_exercise"] = c.other_exercise;
            d["own"] = c.own;
            return d;
          },
          "Datagrams by fate.");
}
