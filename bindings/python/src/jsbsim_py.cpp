// avsim.jsbsim: a JSBSim-style executive (FGFDMExec with JSBSim's Python method names) over
// libfdm's Model, Script, ScriptRunner and OutputRun, so that a JSBSim Python script ports by
// changing its import (docs/python.md, "JSBSim-style API"). The run loop is avsim-fdm's: the
// script's events, then one model step, then the outputs.
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <map>
#include <memory>
#include <numbers>
#include <optional>
#include <string>
#include <vector>

#include "fdm/error.hpp"
#include "fdm/model.hpp"
#include "fdm/output.hpp"
#include "fdm/script.hpp"

namespace py = pybind11;
namespace fs = std::filesystem;

namespace {

constexpr double kFtToM = 0.3048;
constexpr double kKtToMS = 1852.0 / 3600.0;
constexpr double kDegToRad = std::numbers::pi / 180.0;

// The ic/ properties run_ic() applies, as JSBSim's FGInitialCondition names them (JSBSim units).
enum class Ic {
  LatGeodDeg, LatGeodRad, LatGcDeg, LatGcRad, LonDeg, LonRad, HSlFt, HAglFt, TerrainFt, VcKts, VtKts,
  VtFps, Mach, UFps, VFps, WFps, VnFps, VeFps, VdFps, PsiDeg, PsiRad, ThetaDeg, ThetaRad, PhiDeg, PhiRad,
  AlphaDeg, AlphaRad, BetaDeg, BetaRad, GammaDeg, GammaRad, PRadSec, QRadSec, RRadSec
};
const std::map<std::string, Ic>& ic_names() {
  static const std::map<std::string, Ic> m = {
      {"ic/lat-geod-deg", Ic::LatGeodDeg}, {"ic/lat-geod-rad", Ic::LatGeodRad}, {"ic/lat-gc-deg", Ic::LatGcDeg},
      {"ic/lat-gc-rad", Ic::LatGcRad},     {"ic/long-gc-deg", Ic::LonDeg},       {"ic/long-gc-rad", Ic::LonRad},
      {"ic/h-sl-ft", Ic::HSlFt},           {"ic/h-agl-ft", Ic::HAglFt},          {"ic/terrain-elevation-ft", Ic::TerrainFt},
      {"ic/vc-kts", Ic::VcKts},            {"ic/vt-kts", Ic::VtKts},             {"ic/vt-fps", Ic::VtFps},
      {"ic/mach", Ic::Mach},               {"ic/u-fps", Ic::UFps},               {"ic/v-fps", Ic::VFps},
      {"ic/w-fps", Ic::WFps},              {"ic/vn-fps", Ic::VnFps},             {"ic/ve-fps", Ic::VeFps},
      {"ic/vd-fps", Ic::VdFps},            {"ic/psi-true-deg", Ic::PsiDeg},      {"ic/psi-true-rad", Ic::PsiRad},
      {"ic/theta-deg", Ic::ThetaDeg},      {"ic/theta-rad", Ic::ThetaRad},       {"ic/phi-deg", Ic::PhiDeg},
      {"ic/phi-rad", Ic::PhiRad},          {"ic/alpha-deg", Ic::AlphaDeg},       {"ic/alpha-rad", Ic::AlphaRad},
      {"ic/beta-deg", Ic::BetaDeg},        {"ic/beta-rad", Ic::BetaRad},         {"ic/gamma-deg", Ic::GammaDeg},
      {"ic/gamma-rad", Ic::GammaRad},      {"ic/p-rad_sec", Ic::PRadSec},        {"ic/q-rad_sec", Ic::QRadSec},
      {"ic/r-rad_sec", Ic::RRadSec}};
  return m;
}

// Geodetic latitude of a geocentric one at the surface of the WGS-84 ellipsoid.
double geodetic_of_geocentric(double lat_gc_rad) {
  constexpr double kE2 = 6.69437999014e-3;
  return std::atan(std::tan(lat_gc_rad) / (1.0 - kE2));
}

void apply_ic(fdm::InitialConditions& ic, Ic which, double v) {
  auto vec = [](std::optional<Eigen::Vector3d>& o) -> Eigen::Vector3d& {
    if (!o) o = Eigen::Vector3d::Zero();
    return *o;
  };
  switch (which) {
    case Ic::LatGeodDeg: ic.latitude_geod_rad = v * kDegToRad; break;
    case Ic::LatGeodRad: ic.latitude_geod_rad = v; break;
    case Ic::LatGcDeg: ic.latitude_geod_rad = geodetic_of_geocentric(v * kDegToRad); break;
    case Ic::LatGcRad: ic.latitude_geod_rad = geodetic_of_geocentric(v); break;
    case Ic::LonDeg: ic.longitude_rad = v * kDegToRad; break;
    case Ic::LonRad: ic.longitude_rad = v; break;
    case Ic::HSlFt: ic.altitude_msl_m = v * kFtToM; ic.altitude_agl_m.reset(); break;
    case Ic::HAglFt: ic.altitude_agl_m = v * kFtToM; ic.altitude_msl_m.reset(); break;
    case Ic::TerrainFt: ic.terrain_elevation_m = v * kFtToM; break;
    case Ic::VcKts: ic.calibrated_airspeed_m_s = v * kKtToMS; ic.true_airspeed_m_s.reset(); ic.mach.reset(); break;
    case Ic::VtKts: ic.true_airspeed_m_s = v * kKtToMS; ic.calibrated_airspeed_m_s.reset(); ic.mach.reset(); break;
    case Ic::VtFps: ic.true_airspeed_m_s = v * kFtToM; ic.calibrated_airspeed_m_s.reset(); ic.mach.reset(); break;
    case Ic::Mach: ic.mach = v; ic.true_airspeed_m_s.reset(); ic.calibrated_airspeed_m_s.reset(); break;
    case Ic::UFps: vec(ic.velocity_body_m_s).x() = v * kFtToM; break;
    case Ic::VFps: vec(ic.velocity_body_m_s).y() = v * kFtToM; break;
    case Ic::WFps: vec(ic.velocity_body_m_s).z() = v * kFtToM; break;
    case Ic::VnFps: vec(ic.velocity_ned_m_s).x() = v * kFtToM; break;
    case Ic::VeFps: vec(ic.velocity_ned_m_s).y() = v * kFtToM; break;
    case Ic::VdFps: vec(ic.velocity_ned_m_s).z() = v * kFtToM; break;
    case Ic::PsiDeg: ic.psi_rad = v * kDegToRad; break;
    case Ic::PsiRad: ic.psi_rad = v; break;
    case Ic::ThetaDeg: ic.theta_rad = v * kDegToRad; break;
    case Ic::ThetaRad: ic.theta_rad = v; break;
    case Ic::PhiDeg: ic.phi_rad = v * kDegToRad; break;
    case Ic::PhiRad: ic.phi_rad = v; break;
    case Ic::AlphaDeg: ic.alpha_rad = v * kDegToRad; break;
    case Ic::AlphaRad: ic.alpha_rad = v; break;
    case Ic::BetaDeg: ic.beta_rad = v * kDegToRad; break;
    case Ic::BetaRad: ic.beta_rad = v; break;
    case Ic::GammaDeg: ic.gamma_rad = v * kDegToRad; break;
    case Ic::GammaRad: ic.gamma_rad = v; break;
    case Ic::PRadSec: ic.body_rates_rad_s.x() = v; break;
    case Ic::QRadSec: ic.body_rates_rad_s.y() = v; break;
    case Ic::RRadSec: ic.body_rates_rad_s.z() = v; break;
  }
}

std::string trimmed(const std::string& s) {
  const auto b = s.find_first_not_of(" \t");
  const auto e = s.find_last_not_of(" \t");
  return b == std::string::npos ? std::string() : s.substr(b, e - b + 1);
}

// The executive. Holds at most one model (a new load_model/load_script replaces it).
class Exec {
 public:
  explicit Exec(const std::optional<fs::path>& root_dir) {
    fs::path root;
    if (root_dir && !root_dir->empty()) {
      root = *root_dir;
    } else if (const char* env = std::getenv("AVSIM_DATA_DIR"); env && *env) {
      root = env;
    } else {
      throw py::value_error(
          "FGFDMExec: give root_dir (the folder holding aircraft/, engine/, scripts/) or set AVSIM_DATA_DIR");
    }
    set_root_dir(root);
    output_dir_ = fs::current_path();
  }

  void set_root_dir(const fs::path& root) {
    if (!fs::is_directory(root)) {
      throw py::value_error("FGFDMExec: can't find root directory: " + root.string());
    }
    root_ = fs::absolute(root).lexically_normal();
  }
  std::string root_dir() const { return root_.string(); }
  std::string aircraft_path() const { return (root_ / "aircraft").string(); }
  std::string engine_path() const { return (root_ / "engine").string(); }
  std::string systems_path() const { return (root_ / "systems").string(); }
  std::string full_aircraft_path() const {
    return def_ ? def_->aircraft_dir().string() : aircraft_path();
  }
  std::string output_path() const { return output_dir_.string(); }
  bool set_output_path(const fs::path& p) {
    output_dir_ = fs::absolute(p);
    return true;
  }

  // As avsim-fdm (JSBSim's command line) loads: an aircraft that names no <planet> flies the
  // Earth of the reference JSBSim 2020.3 (docs/jsbsim-compatibility.md, difference 4).
  static fdm::LoadOptions load_options() {
    fdm::LoadOptions o;
    o.default_planet = fdm::BuiltinPlanet::Jsbsim2020;
    return o;
  }

  bool load_model(const std::string& model, bool /*add_model_to_path*/) {
    reset();
    def_ = fdm::AircraftDefinition::load(root_, model, load_options());
    fdm::ModelOptions o;
    o.dt_s = dt_s_;
    model_ = std::make_unique<fdm::Model>(def_, o);
    model_name_ = model;
    outputs_set_ = fdm::OutputSet::from_aircraft(*def_);
    return true;
  }

  bool load_script(const std::string& script, double delta_t, const std::string& initfile) {
    const fs::path file = fs::path(script).is_absolute() ? fs::path(script) : root_ / script;
    if (!fs::is_regular_file(file)) {
      throw py::value_error("FGFDMExec.load_script: no such file: " + file.string());
    }
    reset();
    script_ = fdm::Script::load_file(file);
    fdm::ModelOptions o;
    o.dt_s = delta_t > 0.0 ? delta_t : script_->dt_s();
    dt_s_ = o.dt_s;
    model_ = std::make_unique<fdm::Model>(script_->make_model(root_, o, load_options()));
    def_ = model_->definition_ptr();
    model_name_ = script_->aircraft_name();
    if (!initfile.empty()) {
      fs::path init = initfile;
      if (!fs::is_regular_file(init)) init = def_->aircraft_dir() / initfile;
      if (!fs::is_regular_file(init) && init.extension() != ".xml") init += ".xml";
      if (!fs::is_regular_file(init)) {
        throw py::value_error("FGFDMExec.load_script: no init file '" + initfile + "' (looked in " +
                              def_->aircraft_dir().string() + ")");
      }
      apply_initial_conditions(fdm::load_initial_conditions(init));
    } else if (!script_->initialize_name().empty()) {
      fs::path init = def_->aircraft_dir() / script_->initialize_name();
      if (!fs::is_regular_file(init)) init += ".xml";
      if (fs::is_regular_file(init)) base_ic_ = fdm::load_initial_conditions(init);
      ground_trim_ = base_ic_ && base_ic_->ground_trim_requested;
    }
    runner_ = std::make_unique<fdm::ScriptRunner>(*script_, *model_);
    runner_->set_notify_stream(&std::cout);
    outputs_set_ = fdm::OutputSet::from_aircraft(*def_);
    outputs_set_.append(fdm::OutputSet::from_script(*script_));
    return true;
  }

  bool load_ic(const std::string& file, bool use_aircraft_path) {
    need_model("load_ic");
    fs::path p = use_aircraft_path ? def_->aircraft_dir() / file : fs::path(file);
    if (!fs::is_regular_file(p) && p.extension() != ".xml") p += ".xml";
    if (!fs::is_regular_file(p)) throw py::value_error("FGFDMExec.load_ic: no such file: " + p.string());
    base_ic_ = fdm::load_initial_conditions(p);
    ground_trim_ = base_ic_->ground_trim_requested;
    ic_props_.clear();
    ic_dirty_ = true;
    return true;
  }

  bool run_ic() {
    need_model("run_ic");
    if (ic_dirty_) {
      fdm::InitialConditions ic = base_ic_.value_or(fdm::InitialConditions{});
      for (const auto& [name, v] : ic_props_) apply_ic(ic, ic_names().at(name), v);
      model_->set_initial_conditions(ic);
      base_ic_ = ic;
      ic_dirty_ = false;
    }
    if (ground_trim_) {
      ground_trim_ = false;
      model_->trim(fdm::TrimMode::Ground);
    }
    if (outputs_enabled_ && !outputs_set_.empty()) {
      outputs_ = std::make_unique<fdm::OutputRun>(outputs_set_, *model_, output_dir_);
      outputs_->write_initial();
    }
    initialised_ = true;
    return true;
  }

  bool run() {
    need_model("run");
    if (!initialised_) run_ic();
    if (holding_) return true;
    if (runner_ && !runner_->run_events()) return false;
    if (outputs_) outputs_->before_step();
    model_->step();
    if (outputs_) outputs_->after_step();
    return !model_->diverged();
  }

  double get(const std::string& raw) const {
    const std::string name = trimmed(raw);
    if (name.rfind("ic/", 0) == 0 && ic_names().count(name)) {
      auto it = ic_props_.find(name);
      return it == ic_props_.end() ? 0.0 : it->second;
    }
    need_model("get_property_value");
    const fdm::PropertyIndex i = model_->find_property(name);
    if (i == fdm::kNoProperty) throw py::key_error("No property named " + name);
    return model_->property(i);
  }
  void set(const std::string& raw, double value) {
    const std::string name = trimmed(raw);
    if (name.rfind("ic/", 0) == 0) {
      if (!ic_names().count(name)) {
        std::string known;
        for (const auto& [n, k] : ic_names()) known += (known.empty() ? "" : ", ") + n;
        throw py::key_error("No property named " + name + " (the ic/ properties run_ic() applies: " + known + ")");
      }
      ic_props_[name] = value;
      ic_dirty_ = true;
      return;
    }
    need_model("set_property_value");
    const fdm::PropertyIndex i = model_->find_property(name);
    if (i == fdm::kNoProperty) throw py::key_error("No property named " + name);
    model_->set_property(i, value);
  }
  bool has(const std::string& raw) const {
    const std::string name = trimmed(raw);
    if (ic_names().count(name)) return true;
    return model_ && model_->find_property(name) != fdm::kNoProperty;
  }

  std::string query_catalog(const std::string& check) const {
    std::string out;
    for (const std::string& n : catalog_names()) {
      if (check.empty() || n.find(check) != std::string::npos) out += n + " (RW)\n";
    }
    return out;
  }
  std::vector<std::string> catalog(const std::string& check) const {
    std::vector<std::string> out;
    for (const std::string& n : catalog_names()) {
      if (check.empty() || n.find(check) != std::string::npos) out.push_back(n + " (RW)");
    }
    return out;
  }
  void print_catalog() const {
    py::print(py::str("\n  Property Catalog for {}\n").format(model_name_));
    for (const std::string& n : catalog_names()) py::print("    " + n);
  }

  double sim_time() const { return model_ ? model_->time_s() : 0.0; }
  double delta_t() const { return model_ ? model_->options().dt_s : dt_s_; }
  void set_dt(double dt) {
    if (!(dt > 0.0) || !std::isfinite(dt)) throw py::value_error("FGFDMExec.set_dt: dt must be finite and > 0");
    if (model_ && std::abs(dt - model_->options().dt_s) > 1e-15) {
      throw py::value_error("FGFDMExec.set_dt: libfdm fixes the step when the model is built: call set_dt() before "
                            "load_model(), or give load_script() its delta_t");
    }
    dt_s_ = dt;
  }
  void do_trim(int mode) {
    need_model("do_trim");
    if (!initialised_) run_ic();
    model_->set_property("simulation/do_simple_trim", static_cast<double>(mode));
  }
  void hold() { holding_ = true; }
  void resume() { holding_ = false; }
  bool holding() const { return holding_; }
  void enable_output() { outputs_enabled_ = true; }
  void disable_output() {
    outputs_enabled_ = false;
    if (outputs_) outputs_->flush();
    outputs_.reset();
  }
  bool set_output_directive(const std::string& file) {
    fs::path p = fs::path(file).is_absolute() ? fs::path(file) : root_ / file;
    if (!fs::is_regular_file(p) && fs::is_regular_file(file)) p = file;
    outputs_set_.append(fdm::OutputSet::load_directive_file(p));
    return true;
  }
  void reset_to_initial_conditions(int /*mode*/) {
    need_model("reset_to_initial_conditions");
    model_->set_property("simulation/reset", 1.0);
  }
  std::string model_name() const { return model_name_; }
  int debug_level() const { return debug_level_; }
  void set_debug_level(int level) { debug_level_ = level; }
  std::string repr() const {
    return "FGFDMExec \nroot dir\t:\t" + root_dir() + "\naircraft path\t:\t" + aircraft_path() +
           "\nengine path\t:\t" + engine_path() + "\nsystems path\t:\t" + systems_path() +
           "\noutput path\t:\t" + output_path() + "\n";
  }
  const fdm::Model* model() const { return model_.get(); }

 private:
  void reset() {
    if (outputs_) outputs_->flush();
    outputs_.reset();
    runner_.reset();
    model_.reset();
    script_.reset();
    def_.reset();
    base_ic_.reset();
    ic_props_.clear();
    ic_dirty_ = false;
    ground_trim_ = false;
    initialised_ = false;
    holding_ = false;
    outputs_set_ = fdm::OutputSet{};
  }
  void apply_initial_conditions(const fdm::InitialConditions& ic) {
    model_->set_initial_conditions(ic);
    base_ic_ = ic;
    ground_trim_ = ic.ground_trim_requested;
  }
  void need_model(const char* fn) const {
    if (!model_) throw py::value_error(std::string("FGFDMExec.") + fn + ": no model: call load_model() or load_script() first");
  }
  std::vector<std::string> catalog_names() const {
    std::vector<std::string> names;
    if (model_) names = model_->property_names();
    // the model publishes most ic/ names itself (libfdm's ic/ properties): list each once
    for (const auto& [n, k] : ic_names()) {
      if (!model_ || model_->find_property(n) == fdm::kNoProperty) names.push_back(n);
    }
    return names;
  }

  fs::path root_;
  fs::path output_dir_;
  double dt_s_{1.0 / 120.0};
  std::shared_ptr<const fdm::AircraftDefinition> def_;
  std::optional<fdm::Script> script_;
  std::unique_ptr<fdm::Model> model_;
  std::unique_ptr<fdm::ScriptRunner> runner_;
  fdm::OutputSet outputs_set_;
  std::unique_ptr<fdm::OutputRun> outputs_;
  std::optional<fdm::InitialConditions> base_ic_;
  std::map<std::string, double> ic_props_;
  bool ic_dirty_{false};
  bool ground_trim_{false};
  bool initialised_{false};
  bool holding_{false};
  bool outputs_enabled_{true};
  int debug_level_{1};
  std::string model_name_;
};

}  // namespace

void init_jsbsim(py::module_& m) {
  m.attr("BaseError") = py::module_::import("avsim._core.fdm").attr("Error");
  m.attr("TrimFailureError") = py::module_::import("avsim._core.fdm").attr("TrimError");
  py::class_<Exec>(m, "FGFDMExec", R"pbdoc(JSBSim's executive with JSBSim's Python names over libfdm:
load a model or a script, run_ic(), run() one step at a time, read and write properties by their
JSBSim names (fdm["position/h-sl-ft"]), the property catalog. Loading errors raise (avsim.fdm.Error,
XmlError) where JSBSim would print and return False; see docs/python.md for what differs.)pbdoc")
      .def(py::init<const std::optional<fs::path>&>(), py::arg("root_dir") = py::none(),
           "root_dir: the folder holding aircraft/, engine/, systems/ and scripts/ (default: "
           "AVSIM_DATA_DIR). Output files are written relative to the current folder.")
      .def("__repr__", &Exec::repr)
      .def("load_model", &Exec::load_model, py::arg("model"), py::arg("add_model_to_path") = true,
           "Load root_dir/aircraft/<model>/<model>.xml; returns True.")
      .def("load_script", &Exec::load_script, py::arg("script"), py::arg("delta_t") = 0.0,
           py::arg("initfile") = "",
           "Load a run script (path relative to root_dir), its aircraft and init file (initfile "
           "replaces it); delta_t > 0 replaces the script's dt. Returns True.")
      .def("load_ic", &Exec::load_ic, py::arg("rstfile"), py::arg("useAircraftPath"),
           "Read an init file (relative to the aircraft's folder when useAircraftPath); run_ic() applies it.")
      .def("run_ic", &Exec::run_ic,
           "Apply the initial conditions (the init file, then the ic/ properties written since), "
           "write the outputs' first record; returns True.")
      .def("run", &Exec::run,
           "One frame: the script's events, one model step, the outputs. Returns False once the "
           "script has ended (nothing is stepped then) or the model diverged; while holding, True "
           "without stepping.")
      .def("get_property_value", &Exec::get, py::arg("name"), "A property's value (JSBSim units).")
      .def("set_property_value", &Exec::set, py::arg("name"), py::arg("value"),
           "Write a property; ic/ properties are kept for run_ic().")
      .def("__getitem__", &Exec::get, py::arg("name"))
      .def("__setitem__", &Exec::set, py::arg("name"), py::arg("value"))
      .def("__contains__", &Exec::has, py::arg("name"))
      .def("get_property_catalog", &Exec::catalog, py::arg("check") = "",
           "Property names containing check, each followed by ' (RW)' as in JSBSim.")
      .def("query_property_catalog", &Exec::query_catalog, py::arg("check"),
           "The catalog lines containing check, newline-separated.")
      .def("print_property_catalog", &Exec::print_catalog)
      .def("get_sim_time", &Exec::sim_time, "Simulation time [s].")
      .def("get_delta_t", &Exec::delta_t, "Step [s].")
      .def("set_dt", &Exec::set_dt, py::arg("dt"), "Step [s] of the next model (before load_model).")
      .def("do_trim", &Exec::do_trim, py::arg("mode"),
           "Trim as simulation/do_simple_trim (0 longitudinal, 1 full, 2 ground, 5 turn); raises "
           "TrimFailureError.")
      .def("hold", &Exec::hold)
      .def("resume", &Exec::resume)
      .def("holding", &Exec::holding)
      .def("enable_output", &Exec::enable_output)
      .def("disable_output", &Exec::disable_output)
      .def("set_output_directive", &Exec::set_output_directive, py::arg("fname"),
           "Add an output directive file (relative to root_dir), as --logdirectivefile; before run_ic().")
      .def("reset_to_initial_conditions", &Exec::reset_to_initial_conditions, py::arg("mode"),
           "Back to the initial conditions at time 0 (as simulation/reset).")
      .def("get_model_name", &Exec::model_name)
      .def("get_root_dir", &Exec::root_dir)
      .def("set_root_dir", &Exec::set_root_dir, py::arg("path"))
      .def("get_aircraft_path", &Exec::aircraft_path)
      .def("get_engine_path", &Exec::engine_path)
      .def("get_systems_path", &Exec::systems_path)
      .def("get_full_aircraft_path", &Exec::full_aircraft_path)
      .def("get_output_path", &Exec::output_path)
      .def("set_output_path", &Exec::set_output_path, py::arg("path"))
      .def("get_debug_level", &Exec::debug_level)
      .def("set_debug_level", &Exec::set_debug_level, py::arg("level"));
}
