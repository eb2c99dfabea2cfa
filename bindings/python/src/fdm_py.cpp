// avsim.fdm: bindings of libfdm (aircraft definitions, initial conditions, the Model and its
// property tree). Vectors are numpy arrays; fdm::Error and its kinds become Python exceptions
// with the C++ message; stepping releases the GIL.
#include <pybind11/eigen.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <memory>
#include <optional>
#include <string>

#include "fdm/error.hpp"
#include "fdm/model.hpp"

namespace py = pybind11;

namespace {

using DefinitionPtr = std::shared_ptr<fdm::AircraftDefinition>;

DefinitionPtr unconst(std::shared_ptr<const fdm::AircraftDefinition> p) {
  return std::const_pointer_cast<fdm::AircraftDefinition>(std::move(p));
}

// Quaternion as a numpy-friendly [w, x, y, z] vector.
Eigen::Vector4d wxyz(const Eigen::Quaterniond& q) { return {q.w(), q.x(), q.y(), q.z()}; }

}  // namespace

void init_fdm(py::module_& m) {
  auto error = py::register_exception<fdm::Error>(m, "Error", PyExc_RuntimeError);
  error.doc() = "Error raised by the flight model (bad file, bad input, unknown property).";
  py::register_exception<fdm::XmlError>(m, "XmlError", error.ptr());
  py::register_exception<fdm::TrimError>(m, "TrimError", error.ptr());

  py::enum_<fdm::BuiltinPlanet>(m, "BuiltinPlanet", "A built-in Earth model.")
      .value("Wgs84", fdm::BuiltinPlanet::Wgs84,
             "The WGS-84 ellipsoid (geodetic latitudes, heights above it): libfdm's default.")
      .value("Jsbsim2020", fdm::BuiltinPlanet::Jsbsim2020,
             "The reference JSBSim 2020.3's Earth (a sphere of the equatorial radius): "
             "avsim-fdm's and avsim.jsbsim's default.");

  py::class_<fdm::LoadOptions>(m, "LoadOptions", "Options for loading an aircraft definition.")
      .def(py::init<>())
      .def_readwrite("warn_unknown_elements", &fdm::LoadOptions::warn_unknown_elements,
                     "Log a warning for XML elements the loader does not know.")
      .def_readwrite("default_planet", &fdm::LoadOptions::default_planet,
                     "The Earth of an aircraft that names no <planet> (default Wgs84).")
      .def_readwrite("planet_override", &fdm::LoadOptions::planet_override,
                     "A built-in Earth that replaces the aircraft's own <planet> (None: keep it).");

  py::class_<fdm::AircraftDefinition, DefinitionPtr>(
      m, "AircraftDefinition",
      "An aircraft loaded from JSBSim-format XML; immutable and shared by the models flying it.")
      .def_static(
          "load",
          [](const std::filesystem::path& root_dir, const std::string& name,
             const fdm::LoadOptions& options) {
            return unconst(fdm::AircraftDefinition::load(root_dir, name, options));
          },
          py::arg("root_dir"), py::arg("name"), py::arg("options") = fdm::LoadOptions{},
          R"pbdoc(Load aircraft `name` from `root_dir`/aircraft/`name`/`name`.xml (engines and
systems looked up under `root_dir`). Raises avsim.fdm.Error with the loader's message.)pbdoc")
      .def_static(
          "load_file",
          [](const std::filesystem::path& file, const std::filesystem::path& root_dir,
             const fdm::LoadOptions& options) {
            return unconst(fdm::AircraftDefinition::load_file(file, root_dir, options));
          },
          py::arg("file"), py::arg("root_dir"), py::arg("options") = fdm::LoadOptions{},
          "Load an aircraft from an explicit XML file; engines are looked up under root_dir.")
      .def_property_readonly("name", &fdm::AircraftDefinition::name, "Aircraft name.")
      .def_property_readonly("aircraft_dir", &fdm::AircraftDefinition::aircraft_dir,
                             "Folder of the aircraft file.")
      .def_property_readonly("root_dir", &fdm::AircraftDefinition::root_dir,
                             "Root folder (holding aircraft/, engine/, systems/).")
      .def_property_readonly("engine_count", &fdm::AircraftDefinition::engine_count,
                             "Number of engines.")
      .def_property_readonly("wing_area_m2", &fdm::AircraftDefinition::wing_area_m2,
                             "Reference wing area [m^2].")
      .def_property_readonly("wing_span_m", &fdm::AircraftDefinition::wing_span_m,
                             "Wing span [m].")
      .def_property_readonly("wing_chord_m", &fdm::AircraftDefinition::wing_chord_m,
                             "Mean aerodynamic chord [m].")
      .def_property_readonly("empty_mass_kg", &fdm::AircraftDefinition::empty_mass_kg,
                             "Empty mass [kg].")
      .def("__repr__", [](const fdm::AircraftDefinition& d) {
        return "<avsim.fdm.AircraftDefinition '" + d.name() + "'>";
      });

  py::enum_<fdm::TrimMode>(m, "TrimMode", "Kind of trim solved by Model.trim.")
      .value("Longitudinal", fdm::TrimMode::Longitudinal, "Steady wings-level flight.")
      .value("Full", fdm::TrimMode::Full, "Longitudinal with the lateral axes balanced.")
      .value("CoordinatedTurn", fdm::TrimMode::CoordinatedTurn, "Steady coordinated turn.")
      .value("Ground", fdm::TrimMode::Ground, "At rest on the ground contacts.");

  py::enum_<fdm::Integrator>(m, "Integrator", "Integration method of one state.")
      .value("None_", fdm::Integrator::None)
      .value("RectangularEuler", fdm::Integrator::RectangularEuler)
      .value("Trapezoidal", fdm::Integrator::Trapezoidal)
      .value("AdamsBashforth2", fdm::Integrator::AdamsBashforth2)
      .value("AdamsBashforth3", fdm::Integrator::AdamsBashforth3)
      .value("AdamsBashforth4", fdm::Integrator::AdamsBashforth4)
      .value("RungeKutta4", fdm::Integrator::RungeKutta4);

  py::enum_<fdm::GravityModel>(m, "GravityModel", "Gravity model.")
      .value("Wgs84J2", fdm::GravityModel::Wgs84J2, "WGS-84 with the J2 harmonic.")
      .value("Spherical", fdm::GravityModel::Spherical, "GM / r^2.");

  py::class_<fdm::IntegratorOptions>(m, "IntegratorOptions", "Per-state integration methods.")
      .def(py::init<>())
      .def_readwrite("rotational_rate", &fdm::IntegratorOptions::rotational_rate)
      .def_readwrite("translational_rate", &fdm::IntegratorOptions::translational_rate)
      .def_readwrite("rotational_position", &fdm::IntegratorOptions::rotational_position)
      .def_readwrite("translational_position", &fdm::IntegratorOptions::translational_position);

  py::class_<fdm::ModelOptions>(m, "ModelOptions", "Options of a Model.")
      .def(py::init<>())
      .def_readwrite("dt_s", &fdm::ModelOptions::dt_s, "Fixed step length [s].")
      .def_readwrite("integrators", &fdm::ModelOptions::integrators, "Integration methods.")
      .def_readwrite("gravity", &fdm::ModelOptions::gravity, "Gravity model.")
      .def_readwrite("earth_rotation", &fdm::ModelOptions::earth_rotation,
                     "False: the Earth does not rotate.")
      .def_readwrite("seed", &fdm::ModelOptions::seed, "Seed of turbulence and noise.")
      .def_readwrite("outputs_on_demand", &fdm::ModelOptions::outputs_on_demand,
                     "True: outputs the aircraft does not read are computed when read.")
      .def("validate", &fdm::ModelOptions::validate,
           "Empty string if valid, otherwise what is wrong.");

  using IC = fdm::InitialConditions;
  py::class_<IC>(m, "InitialConditions",
                 "Initial state of a Model (SI units; angles in radians; None = unset).")
      .def(py::init<>())
      .def_readwrite("latitude_geod_rad", &IC::latitude_geod_rad, "Geodetic latitude [rad].")
      .def_readwrite("longitude_rad", &IC::longitude_rad, "Longitude [rad].")
      .def_readwrite("altitude_msl_m", &IC::altitude_msl_m, "Altitude above MSL [m].")
      .def_readwrite("altitude_agl_m", &IC::altitude_agl_m, "Altitude above terrain [m].")
      .def_readwrite("terrain_elevation_m", &IC::terrain_elevation_m, "Terrain height [m].")
      .def_readwrite("true_airspeed_m_s", &IC::true_airspeed_m_s, "True airspeed [m/s].")
      .def_readwrite("calibrated_airspeed_m_s", &IC::calibrated_airspeed_m_s,
                     "Calibrated airspeed [m/s].")
      .def_readwrite("mach", &IC::mach, "Mach number.")
      .def_readwrite("velocity_body_m_s", &IC::velocity_body_m_s,
                     "Body velocity u, v, w relative to Earth [m/s].")
      .def_readwrite("velocity_ned_m_s", &IC::velocity_ned_m_s,
                     "NED velocity relative to Earth [m/s].")
      .def_readwrite("psi_rad", &IC::psi_rad, "True heading [rad].")
      .def_readwrite("theta_rad", &IC::theta_rad, "Pitch [rad].")
      .def_readwrite("phi_rad", &IC::phi_rad, "Roll [rad].")
      .def_readwrite("alpha_rad", &IC::alpha_rad, "Angle of attack [rad].")
      .def_readwrite("beta_rad", &IC::beta_rad, "Sideslip [rad].")
      .def_readwrite("gamma_rad", &IC::gamma_rad, "Flight path angle [rad].")
      .def_readwrite("body_rates_rad_s", &IC::body_rates_rad_s, "p, q, r [rad/s].")
      .def_readwrite("wind_from_rad", &IC::wind_from_rad, "Wind direction (from, true) [rad].")
      .def_readwrite("wind_speed_m_s", &IC::wind_speed_m_s, "Wind speed [m/s].")
      .def_readwrite("wind_ned_m_s", &IC::wind_ned_m_s, "Wind NED vector [m/s], overrides.")
      .def_readwrite("radius_m", &IC::radius_m,
                     "(v2) Distance from the planet's centre [m]; replaces the altitude.")
      .def_readwrite("position_ecef_m", &IC::position_ecef_m,
                     "(v2) ECEF position [m]; replaces latitude, longitude and altitude.")
      .def_property(
          "q_ecef_from_body_wxyz",
          [](const IC& ic) -> std::optional<Eigen::Vector4d> {
            if (!ic.q_ecef_from_body) return std::nullopt;
            const Eigen::Quaterniond& q = *ic.q_ecef_from_body;
            return Eigen::Vector4d(q.w(), q.x(), q.y(), q.z());
          },
          [](IC& ic, const std::optional<Eigen::Vector4d>& v) {
            if (v) {
              ic.q_ecef_from_body = Eigen::Quaterniond((*v)[0], (*v)[1], (*v)[2], (*v)[3]);
            } else {
              ic.q_ecef_from_body.reset();
            }
          },
          "(v2) Body attitude relative to ECEF as (w, x, y, z); replaces psi, theta and phi.")
      .def_readwrite("velocity_ecef_m_s", &IC::velocity_ecef_m_s,
                     "(v2) Velocity relative to the Earth, ECEF components [m/s].")
      .def_readwrite("velocity_eci_m_s", &IC::velocity_eci_m_s,
                     "(v2) Inertial velocity, ECI components [m/s].")
      .def_readwrite("body_rates_local_rad_s", &IC::body_rates_local_rad_s,
                     "(v2) Rates relative to the local NED frame, NED components [rad/s].")
      .def_readwrite("body_rates_ecef_rad_s", &IC::body_rates_ecef_rad_s,
                     "(v2) Rates relative to ECEF, ECEF components [rad/s].")
      .def_readwrite("body_rates_eci_rad_s", &IC::body_rates_eci_rad_s,
                     "(v2) Rates relative to ECI, ECI components [rad/s].")
      .def_readwrite("running_engines", &IC::running_engines,
                     "Engines running at start (-1: all).");

  m.def("load_initial_conditions", &fdm::load_initial_conditions, py::arg("file"),
        "Read a JSBSim <initialize> file (reset00.xml style) into InitialConditions.");

  using S = fdm::ModelState;
  py::class_<S>(m, "ModelState",
                "Snapshot of a Model's state (SI; vectors are numpy arrays; NED / body frames).")
      .def_readonly("time_s", &S::time_s, "Simulation time [s].")
      .def_readonly("latitude_geod_rad", &S::latitude_geod_rad, "Geodetic latitude [rad].")
      .def_readonly("longitude_rad", &S::longitude_rad, "Longitude [rad].")
      .def_readonly("altitude_msl_m", &S::altitude_msl_m, "Altitude above MSL [m].")
      .def_readonly("altitude_agl_m", &S::altitude_agl_m, "Altitude above terrain [m].")
      .def_readonly("position_ecef_m", &S::position_ecef_m, "ECEF position [m].")
      .def_readonly("velocity_ned_m_s", &S::velocity_ned_m_s, "NED velocity [m/s].")
      .def_readonly("velocity_body_m_s", &S::velocity_body_m_s, "Body velocity [m/s].")
      .def_property_readonly(
          "q_ned_from_body", [](const S& s) { return wxyz(s.q_ned_from_body); },
          "Attitude quaternion NED-from-body as [w, x, y, z].")
      .def_readonly("phi_rad", &S::phi_rad, "Roll [rad].")
      .def_readonly("theta_rad", &S::theta_rad, "Pitch [rad].")
      .def_readonly("psi_rad", &S::psi_rad, "True heading [rad].")
      .def_readonly("body_rates_rad_s", &S::body_rates_rad_s, "p, q, r relative to ECEF [rad/s].")
      .def_readonly("body_rates_inertial_rad_s", &S::body_rates_inertial_rad_s,
                    "p, q, r relative to ECI [rad/s].")
      .def_readonly("accel_body_m_s2", &S::accel_body_m_s2, "Specific force at the CG [m/s^2].")
      .def_readonly("true_airspeed_m_s", &S::true_airspeed_m_s, "TAS [m/s].")
      .def_readonly("calibrated_airspeed_m_s", &S::calibrated_airspeed_m_s, "CAS [m/s].")
      .def_readonly("equivalent_airspeed_m_s", &S::equivalent_airspeed_m_s, "EAS [m/s].")
      .def_readonly("ground_speed_m_s", &S::ground_speed_m_s, "Ground speed [m/s].")
      .def_readonly("mach", &S::mach, "Mach number.")
      .def_readonly("alpha_rad", &S::alpha_rad, "Angle of attack [rad].")
      .def_readonly("beta_rad", &S::beta_rad, "Sideslip [rad].")
      .def_readonly("dynamic_pressure_pa", &S::dynamic_pressure_pa, "Dynamic pressure [Pa].")
      .def_readonly("mass_kg", &S::mass_kg, "Mass [kg].")
      .def_readonly("wind_ned_m_s", &S::wind_ned_m_s, "Wind NED [m/s].");

  using M = fdm::Model;
  py::class_<M>(m, "Model", "One 6-DoF flight model instance flying an AircraftDefinition.")
      .def(py::init([](DefinitionPtr definition, const fdm::ModelOptions& options) {
             if (!definition) throw fdm::Error("Model: definition is None");
             return std::make_unique<M>(std::move(definition), options);
           }),
           py::arg("definition"), py::arg("options") = fdm::ModelOptions{},
           "Create a model of `definition` (steps of options.dt_s).")
      .def("set_initial_conditions", &M::set_initial_conditions, py::arg("ic"),
           "Reset the state to the given initial conditions.")
      .def("step", py::overload_cast<>(&M::step), py::call_guard<py::gil_scoped_release>(),
           "Advance one step of dt_s.")
      .def("step", py::overload_cast<int>(&M::step), py::arg("n"),
           py::call_guard<py::gil_scoped_release>(), "Advance n steps.")
      .def("run_until", &M::run_until, py::arg("time_s"),
           py::call_guard<py::gil_scoped_release>(), "Step until the time reaches time_s [s].")
      .def("trim", &M::trim, py::arg("mode") = fdm::TrimMode::Longitudinal,
           py::call_guard<py::gil_scoped_release>(),
           "Trim the aircraft; raises avsim.fdm.TrimError if it cannot.")
      .def_property_readonly("time_s", &M::time_s, "Simulation time [s].")
      .def_property_readonly("diverged", &M::diverged, "True once the state went non-finite.")
      .def_property_readonly(
          "state", [](const M& model) { return model.state(); }, "Copy of the current state.")
      .def_property_readonly(
          "definition", [](const M& model) { return unconst(model.definition_ptr()); },
          "The aircraft flown.")
      .def_property_readonly(
          "dt_s", [](const M& model) { return model.options().dt_s; }, "Step length [s].")
      .def(
          "property", [](const M& model, std::string_view name) { return model.property(name); },
          py::arg("name"), "Value of a property (JSBSim name and units).")
      .def(
          "set_property",
          [](M& model, std::string_view name, double value) { model.set_property(name, value); },
          py::arg("name"), py::arg("value"), "Set a property by JSBSim name.")
      .def("__getitem__",
           [](const M& model, std::string_view name) { return model.property(name); },
           py::arg("name"), "model['position/h-sl-ft']: property value.")
      .def(
          "__setitem__",
          [](M& model, std::string_view name, double value) { model.set_property(name, value); },
          py::arg("name"), py::arg("value"), "model['fcs/throttle-cmd-norm'] = 1.0.")
      .def("__contains__",
           [](const M& model, std::string_view name) {
             return model.find_property(name) != fdm::kNoProperty;
           },
           py::arg("name"), "True if the property exists.")
      .def_property_readonly(
          "property_names", [](const M& model) { return model.property_names(); },
          "Names of every property.")
      .def("add_property", &M::add_property, py::arg("name"), py::arg("value") = 0.0,
           "Create a property (returns its index).")
      .def("set_wind_ned_m_s", &M::set_wind_ned_m_s, py::arg("wind_ned_m_s"),
           "Set a steady wind, NED [m/s].")
      .def("set_engine_running", &M::set_engine_running, py::arg("engine"), py::arg("running"),
           "Start or stop engine number `engine`.");
}
