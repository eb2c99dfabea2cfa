// Propulsion: loading <propulsion> (engines, thrusters, tanks, their properties) and the engine
// file resolution; set_running. The per-step loop is propulsion.cpp.
#include "propulsion/propulsion.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <system_error>

#include "fdm/error.hpp"
#include "fdm/units.hpp"
#include "kernels/kernels.hpp"
#include "propulsion/propulsion_impl.hpp"
#include "propulsion/turbine.hpp"
#include "propulsion/turboprop.hpp"
#include "propulsion/rotor.hpp"

namespace fs = std::filesystem;


namespace fdm::internal {

namespace {

constexpr double kDefaultFuelDensityLbsGal = 6.02;  // when an engine has no feed tank

std::string indexed(const std::string& base, int i) {
  return base + "[" + std::to_string(i) + "]";
}

std::string engine_prop(int i, const char* leaf) {
  return "propulsion/engine[" + std::to_string(i) + "]/" + leaf;
}

std::string tank_prop(int i, const char* leaf) {
  return "propulsion/tank[" + std::to_string(i) + "]/" + leaf;
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// File resolution

fs::path resolve_engine_file(const fs::path& aircraft_dir, const fs::path& root_dir,
                             const std::string& name, const xml::Element& where) {
  std::string tag = "<";
  tag += where.name();
  if (name.empty()) where.fail(tag + ">: the file attribute is empty");
  std::string file = name;
  if (fs::path(file).extension() != ".xml") file += ".xml";
  const fs::path candidates[] = {aircraft_dir / file, aircraft_dir / "Engines" / file,
                                 aircraft_dir / "engine" / file, root_dir / "engine" / file};
  std::string looked;
  for (const fs::path& c : candidates) {
    std::error_code ec;
    if (fs::is_regular_file(c, ec)) return c;
    if (!looked.empty()) looked += ", ";
    looked += c.string();
  }
  tag += " file=\"";
  tag += name;
  tag += "\">: file not found (looked in ";
  tag += looked;
  tag += ")";
  where.fail(tag);
}

EngineFileResolver make_engine_file_resolver(const fs::path& aircraft_dir, const fs::path& root_dir) {
  return [aircraft_dir, root_dir](const std::string& name, const xml::Element& where) {
    return resolve_engine_file(aircraft_dir, root_dir, name, where);
  };
}

// ---------------------------------------------------------------------------------------------
// Loading

Propulsion::Propulsion() : data_(std::make_unique<PropulsionData>()) {}
Propulsion::~Propulsion() = default;
Propulsion::Propulsion(Propulsion&&) noexcept = default;
Propulsion& Propulsion::operator=(Propulsion&&) noexcept = default;

void Propulsion::load(const xml::Element& pe, const fs::path& aircraft_dir, const fs::path& root_dir,
                      PropertyCatalog& catalog) {
  load(pe, catalog, make_engine_file_resolver(aircraft_dir, root_dir));
}

void Propulsion::load(const xml::Element& pe, PropertyCatalog& c, const EngineFileResolver& resolve) {
  auto d = std::make_unique<PropulsionData>();
  pe.warn_unknown_children({"engine", "tank", "dump-rate", "refuel-rate", "documentation", "description"});

  // Tanks first: engines refer to them by index.
  for (const xml::Element& te : pe.children("tank")) {
    TankDef t;
    load_tank(te, t);
    const int i = static_cast<int>(d->tanks.size());
    t.contents = c.intern(tank_prop(i, "contents-lbs"));
    c.set_default_value(t.contents, t.initial_contents_lbs);
    t.priority = c.intern(tank_prop(i, "priority"));
    c.set_default_value(t.priority, t.initial_priority);
    t.pct_full = c.intern(tank_prop(i, "pct-full"));
    c.set_default_value(t.pct_full, 100.0 * t.initial_contents_lbs / t.capacity_lbs);
    t.volume_gal = c.intern(tank_prop(i, "contents-volume-gal"));
    c.set_default_value(t.volume_gal, t.initial_contents_lbs / t.density_lbs_gal);
    t.capacity = c.intern(tank_prop(i, "capacity-lbs"));
    c.set_default_value(t.capacity, t.capacity_lbs);
    t.unusable = c.intern(tank_prop(i, "unusable-lbs"));
    c.set_default_value(t.unusable, t.unusable_lbs);
    t.local_ixx = c.intern(tank_prop(i, "local-ixx-slug_ft2"));
    t.local_iyy = c.intern(tank_prop(i, "local-iyy-slug_ft2"));
    t.local_izz = c.intern(tank_prop(i, "local-izz-slug_ft2"));
    t.unusable_gal = c.intern(tank_prop(i, "unusable-volume-gal"));
    c.set_default_value(t.unusable_gal, t.unusable_lbs / t.density_lbs_gal);
    t.density = c.intern(tank_prop(i, "density-lbs_per_gal"));
    c.set_default_value(t.density, t.density_lbs_gal);
    const double f = t.initial_contents_lbs / t.capacity_lbs;
    const Eigen::Vector3d xyz = t.drain_location_in + f * (t.location_in - t.drain_location_in);
    t.x = c.intern(tank_prop(i, "x-position"));
    t.y = c.intern(tank_prop(i, "y-position"));
    t.z = c.intern(tank_prop(i, "z-position"));
    c.set_default_value(t.x, xyz.x());
    c.set_default_value(t.y, xyz.y());
    c.set_default_value(t.z, xyz.z());
    t.temperature = c.intern(tank_prop(i, "temperature-degC"));
    c.set_default_value(t.temperature, t.has_temperature ? t.temperature_degc : 15.0);
    t.external_flow = c.intern(tank_prop(i, "external-flow-rate-pps"));
    t.drain_to_full_in = t.location_in - t.drain_location_in;  // as the step computed it
    d->tanks.push_back(t);
  }

  for (const xml::Element& ee : pe.children("engine")) {
    EngineDef e;
    const int i = static_cast<int>(d->engines.size());
    ee.warn_unknown_children({"location", "orientation", "orient", "feed", "thruster", "documentation", "description"});
    e.file = ee.required_attribute("file");
    const fs::path engine_path = resolve(e.file, ee);
    const xml::Document engine_doc = xml::load_file(engine_path);
    const xml::Element er = engine_doc.root();
    e.name = er.attribute("name", e.file);
    const std::string kind = er.name();
    if (kind == "piston_engine") {
      e.type = EngineType::Piston;
      load_piston(er, e.piston);
    } else if (kind == "electric_engine") {
      e.type = EngineType::Electric;
      load_electric(er, e.electric);
    } else if (kind == "turbine_engine") {
      e.type = EngineType::Turbine;
    } else if (kind == "turboprop_engine") {
      e.type = EngineType::Turboprop;
    } else if (kind == "brushless_dc_motor") {
      e.type = EngineType::Bldc;
      load_bldc(er, e.bldc);
    } else if (kind == "rocket_engine") {
      e.type = EngineType::Rocket;
      load_rocket(er, e.rocket);
    } else {
      er.fail("expected <piston_engine>, <electric_engine>, <turbine_engine>, <turboprop_engine>, <rocket_engine> or "
              "<brushless_dc_motor> as the root element, found <" + kind + ">");
    }
    if (xml::Element loc = ee.child("location")) e.engine_location_in = loc.triplet("IN");
    Eigen::Vector3d engine_orient = Eigen::Vector3d::Zero();
    // JSBSim reads <orient> (older files) as well as <orientation>
    xml::Element engine_o = ee.child("orientation");
    if (!engine_o) engine_o = ee.child("orient");
    if (engine_o) engine_orient = engine_o.triplet("RAD", true);

    for (const xml::Element& fe : ee.children("feed")) {
      const double n = fe.number();
      const int t = static_cast<int>(n);
      if (n != t || t < 0 || t >= static_cast<int>(d->tanks.size())) {
        fe.fail("<feed> " + fe.text() + " is not a tank index (the aircraft has " +
                std::to_string(d->tanks.size()) + " tanks, numbered from 0)");
      }
      if (std::find(e.feeds.begin(), e.feeds.end(), t) == e.feeds.end()) e.feeds.push_back(t);
    }
    if (e.type != EngineType::Electric && e.type != EngineType::Bldc && e.feeds.empty()) {
      ee.warn("engine '" + e.name + "' has no <feed>: it gets no fuel or propellant and will not run");
    }

    const xml::Element th = ee.required_child("thruster");
    th.warn_unknown_children({"location", "orientation", "orient", "sense", "p_factor", "documentation", "description"});
    const std::string thruster_file = th.required_attribute("file");
    const fs::path thruster_path = resolve(thruster_file, th);
    const xml::Document thruster_doc = xml::load_file(thruster_path);
    const xml::Element tr = thruster_doc.root();
    Eigen::Vector3d thruster_orient = engine_orient;
    std::shared_ptr<RotorDef> rotor;
    if (tr.name() == "propeller") {
      e.thruster = ThrusterType::Propeller;
      load_propeller(tr, e.prop);
      e.sense = tr.child_number("sense", "", 1.0);
      e.p_factor = tr.child_number("p_factor", "", 0.0);
    } else if (tr.name() == "direct") {
      e.thruster = ThrusterType::Direct;
      tr.warn_unknown_children({"documentation", "description"});
    } else if (tr.name() == "rotor") {
      e.thruster = ThrusterType::Rotor;
      rotor = std::make_shared<RotorDef>();
      std::vector<double> gear_ratios;
      for (const EngineDef& prev : d->engines) {
        gear_ratios.push_back(prev.rotor ? prev.rotor->spec.gear_ratio
                              : prev.thruster == ThrusterType::Propeller ? prev.prop.gear_ratio : 1.0);
      }
      load_rotor(tr, i, gear_ratios.data(), static_cast<int>(d->engines.size()), rotor->spec);
      // engine_shaft_power_ftlbps knows these engine kinds; another kind driving a rotor needs
      // its branch there (its power at the transmission's engine speed) before it is let in
      if (e.type != EngineType::Piston && e.type != EngineType::Electric) {
        tr.fail("a <rotor> driven by <" + kind + "> is not supported (piston and electric engines drive rotors)");
      }
    } else if (tr.name() == "nozzle") {
      e.thruster = ThrusterType::Nozzle;
      load_nozzle(tr, e.nozzle);
    } else {
      tr.fail("expected <propeller>, <direct>, <nozzle> or <rotor> as the root element, found <" + tr.name() + ">");
    }
    if (e.type == EngineType::Turbine && e.thruster != ThrusterType::Direct) {
      tr.fail("a <turbine_engine> drives a <direct> thruster, not a <" + tr.name() + ">");
    }
    if (e.type == EngineType::Turboprop && e.thruster != ThrusterType::Propeller) {
      tr.fail("a <turboprop_engine> drives a <propeller> thruster, not a <" + tr.name() + ">");
    }
    if (e.type == EngineType::Bldc && e.thruster != ThrusterType::Propeller) {
      tr.fail("a <brushless_dc_motor> drives a <propeller> (JSBSim's motor reads the propeller's torque)");
    }
    if (e.type == EngineType::Rocket && e.thruster != ThrusterType::Nozzle && e.thruster != ThrusterType::Direct) {
      tr.fail("a <rocket_engine> drives a <nozzle> (or <direct>) thruster, not a <" + tr.name() + ">");
    }
    if ((e.type == EngineType::Piston || e.type == EngineType::Electric || e.type == EngineType::Bldc) &&
        e.thruster == ThrusterType::Nozzle) {
      tr.fail("a <nozzle> thruster driven by a piston or electric engine is not supported (a <rocket_engine> drives one)");
    }
    if (xml::Element s = th.child("sense")) e.sense = s.number();
    if (xml::Element p = th.child("p_factor")) e.p_factor = p.number();
    if (e.sense != 0.0) e.sense = e.sense > 0.0 ? 1.0 : -1.0;
    if (xml::Element loc = th.child("location")) {
      e.thruster_location_in = loc.triplet("IN");
    } else {
      e.thruster_location_in = e.engine_location_in;
    }
    xml::Element thruster_o = th.child("orientation");
    if (!thruster_o) thruster_o = th.child("orient");
    if (thruster_o) thruster_orient = thruster_o.triplet("RAD", true);
    if (rotor) {
      // JSBSim's rotor: sense below -0.1 clockwise (-1), below 0.1 coaxial (0), else +1; its
      // shaft turned by all three <orient> angles
      const double sense = th.child_number("sense", "", 1.0);
      rotor->sense = sense < -0.1 ? -1.0 : sense < 0.1 ? 0.0 : 1.0;
      rotor->location_in = e.thruster_location_in;
      rotor->roll_rad = thruster_orient.x();
      rotor->pitch_rad = thruster_orient.y();
      rotor->yaw_rad = thruster_orient.z();
      rotor->body_from_thruster = rotor_body_from_thruster(thruster_orient.x(), thruster_orient.y(),
                                                           thruster_orient.z());
    }

    // Constants of the step, computed here as the step computed them
    e.p_factor_applies = e.p_factor > 1e-4 && e.thruster == ThrusterType::Propeller;
    e.disk_area_ft2 = units::kPi * 0.25 * e.prop.diameter_ft * e.prop.diameter_ft;
    for (int t : e.feeds) {
      const TankDef& tank = d->tanks[static_cast<std::size_t>(t)];
      if (!tank.oxidizer) {
        e.fuel_feeds.push_back({tank.priority, tank.contents, tank.unusable_gal, tank.density_lbs_gal});
      }
    }
    e.feed_density_lbs_gal =
        e.feeds.empty() ? kDefaultFuelDensityLbsGal
                        : d->tanks[static_cast<std::size_t>(e.feeds.front())].density_lbs_gal;
    e.gph_per_pps = 3600.0 / e.feed_density_lbs_gal;
    e.spin_momentum_per_rpm = e.thruster == ThrusterType::Propeller
                                  ? e.prop.ixx_slugft2 * kRpmToRadS * e.sense
                                  : 0.0;

    // Properties
    EngineProps& p = e.p;
    p.throttle = c.intern(indexed("fcs/throttle-pos-norm", i));
    p.mixture = c.intern(indexed("fcs/mixture-pos-norm", i), 1.0);
    p.mixture_cmd = c.intern(indexed("fcs/mixture-cmd-norm", i), 1.0);
    if (e.type == EngineType::Piston) {
      // full rich unless the aircraft says otherwise (the FCS copies cmd to pos)
      c.set_default_value(p.mixture, 1.0);
      c.set_default_value(p.mixture_cmd, 1.0);
    }
    p.advance = c.intern(indexed("fcs/advance-pos-norm", i));
    p.feather = c.intern(indexed("fcs/feather-pos-norm", i));
    p.magneto = c.intern(engine_prop(i, "magneto_cmd"));
    p.starter = c.intern(engine_prop(i, "starter"));
    p.cutoff = c.intern(engine_prop(i, "cutoff"));
    p.set_running = c.intern(engine_prop(i, "set-running"));
    p.pitch_angle = c.intern(engine_prop(i, "pitch-angle-rad"));
    c.set_default_value(p.pitch_angle, thruster_orient.y());
    p.yaw_angle = c.intern(engine_prop(i, "yaw-angle-rad"));
    c.set_default_value(p.yaw_angle, thruster_orient.z());
    p.reverser_angle = c.intern(engine_prop(i, "reverser-angle-rad"));
    p.constant_speed_mode = c.intern(engine_prop(i, "constant-speed-mode"));
    c.set_default_value(p.constant_speed_mode, e.prop.constant_speed ? 1.0 : 0.0);
    p.running = c.intern(engine_prop(i, "running"));
    p.cranking = c.intern(engine_prop(i, "cranking"));
    p.starved = c.intern(engine_prop(i, "starved"));
    p.engine_rpm = c.intern(engine_prop(i, "engine-rpm"));
    p.propeller_rpm = c.intern(engine_prop(i, "propeller-rpm"));
    p.blade_angle = c.intern(engine_prop(i, "blade-angle"));
    c.set_default_value(p.blade_angle, e.prop.min_pitch_deg);
    p.map_inhg = c.intern(engine_prop(i, "map-inhg"));
    c.set_default_value(p.map_inhg, 29.92);
    p.map_pa = c.intern(engine_prop(i, "map-pa"));
    c.set_default_value(p.map_pa, 29.92 * units::kInHgToPa);
    p.power_hp = c.intern(engine_prop(i, "power-hp"));
    p.thrust_lbs = c.intern(engine_prop(i, "thrust-lbs"));
    p.fuel_flow_pps = c.intern(engine_prop(i, "fuel-flow-rate-pps"));
    p.fuel_flow_gph = c.intern(engine_prop(i, "fuel-flow-rate-gph"));
    p.fuel_used_lbs = c.intern(engine_prop(i, "fuel-used-lbs"));
    p.bsfc = c.intern(engine_prop(i, "bsfc-lbs_hphr"));
    c.set_default_value(p.bsfc, e.type == EngineType::Piston ? e.piston.isfc_lbs_hphr : 0.0);
    p.torque_lbsft = c.intern(engine_prop(i, "torque-lbsft"));
    p.prop_torque = c.intern(engine_prop(i, "propeller-torque-ftlb"));
    p.prop_power = c.intern(engine_prop(i, "propeller-power-ftlbps"));
    p.advance_ratio = c.intern(engine_prop(i, "advance-ratio"));
    p.helical_tip_mach = c.intern(engine_prop(i, "helical-tip-Mach"));
    p.induced_velocity = c.intern(engine_prop(i, "prop-induced-velocity_fps"));
    p.thrust_coefficient = c.intern(engine_prop(i, "thrust-coefficient"));
    p.power_coefficient = c.intern(engine_prop(i, "power-coefficient"));
    p.boost_speed = c.intern(engine_prop(i, "boost-speed"));
    p.running_seen = c.intern(engine_prop(i, "internal/running-seen"));
    p.tmap_pa = c.intern(engine_prop(i, "internal/tmap-pa"));
    c.set_default_value(p.tmap_pa, 29.92 * units::kInHgToPa);
    p.rpm_next = c.intern(engine_prop(i, "internal/rpm-next"));
    p.rpm_published = c.intern(engine_prop(i, "internal/rpm-published"));
    p.shaft_k = c.intern(engine_prop(i, "internal/shaft-k"));
    p.k_age = c.intern(engine_prop(i, "internal/shaft-k-age"));
    c.set_default_value(p.k_age, kJacobianRefreshSteps);  // a new Model computes k at once
    p.k_throttle = c.intern(engine_prop(i, "internal/shaft-k-throttle"));
    p.k_phi = c.intern(engine_prop(i, "internal/shaft-k-phi"));
    p.k_map = c.intern(engine_prop(i, "internal/shaft-k-map-pa"));
    p.k_pitch = c.intern(engine_prop(i, "internal/shaft-k-pitch"));
    p.k_j = c.intern(engine_prop(i, "internal/shaft-k-advance-ratio"));
    p.k_rho = c.intern(engine_prop(i, "internal/shaft-k-rho"));
    p.k_rpm = c.intern(engine_prop(i, "internal/shaft-k-rpm"));
    p.k_state = c.intern(engine_prop(i, "internal/shaft-k-state"));
    p.shaft_evaluations = c.intern(engine_prop(i, "internal/shaft-evaluations"));
    p.mixture_row = c.intern(engine_prop(i, "internal/mixture-row"));
    p.j_row = c.intern(engine_prop(i, "internal/advance-ratio-row"));
    p.init_hold = c.intern(engine_prop(i, "internal/init-hold"));
    // One block when every index is the first plus the field's position (kEngineBlockLayout):
    // so when load interned them all just now, in declaration order
    const auto slots = std::bit_cast<std::array<PropertyIndex, kEnginePropCount>>(p);
    bool block = true;
    for (std::size_t k = 0; k < slots.size(); ++k) {
      if (slots[k] != slots[0] + static_cast<PropertyIndex>(k)) block = false;
    }
    e.block_base = block ? slots[0] : kNoProperty;
    if (e.type == EngineType::Turbine) {
      auto spec = std::make_shared<TurbineSpec>();
      load_turbine(er, i, c, *spec);
      e.turbine = std::move(spec);
      c.set_default_value(p.cutoff, 1.0);  // JSBSim's turbines start with the fuel cut off
      d->has_turbines = true;
    } else if (e.type == EngineType::Turboprop) {
      e.turboprop = load_turboprop_spec(er, i, c);
      c.set_default_value(p.cutoff, 1.0);
      d->has_turbines = true;
    }
    if (rotor) {
      intern_rotor_properties(i, *rotor, c);
      e.rotor = std::move(rotor);
      e.block_base = kNoProperty;  // (its step indexes through e.p)
      d->has_rotor = true;
    }
    if (e.type == EngineType::Rocket) intern_rocket_properties(i, e, c);
    if (e.type == EngineType::Bldc) e.bldc.current = c.intern(engine_prop(i, "current-a"));
    if (e.type == EngineType::Electric || e.type == EngineType::Bldc) {
      c.set_default_value(p.running, 1.0);
      c.set_default_value(p.set_running, 1.0);
      c.set_default_value(p.running_seen, 1.0);
    }
    d->engines.push_back(std::move(e));
  }

  d->engine_blocks = std::all_of(d->engines.begin(), d->engines.end(),
                                 [](const EngineDef& e) { return e.block_base != kNoProperty; });
  d->magneto_cmd = c.intern("propulsion/magneto_cmd");
  d->starter_cmd = c.intern("propulsion/starter_cmd");
  d->cutoff_cmd = c.intern("propulsion/cutoff_cmd");
  d->set_running = c.intern("propulsion/set-running", kSetRunningIdle);
  c.set_default_value(d->set_running, kSetRunningIdle);
  d->fuel_freeze = c.intern("propulsion/fuel_freeze");
  d->total_oxidizer = c.intern("propulsion/total-oxidizer-lbs");
  d->refuel = c.intern("propulsion/refuel");
  d->fuel_dump = c.intern("propulsion/fuel_dump");
  d->refuel_rate_lbs_min = pe.child_number("refuel-rate", "LBS/MIN", 6000.0);
  d->dump_rate_lbs_min = pe.child_number("dump-rate", "LBS/MIN", 0.0);
  if (d->refuel_rate_lbs_min < 0.0) pe.required_child("refuel-rate").fail("<refuel-rate> must not be negative");
  if (d->dump_rate_lbs_min < 0.0) pe.required_child("dump-rate").fail("<dump-rate> must not be negative");
  for (PropertyIndex g : {d->magneto_cmd, d->starter_cmd, d->cutoff_cmd}) c.set_default_value(g, kNoCommand);
  double fuel = 0.0, oxidizer = 0.0;
  for (const TankDef& t : d->tanks) (t.oxidizer ? oxidizer : fuel) += t.initial_contents_lbs;
  c.set_default_value(index(CoreProperty::PropulsionTotalFuelLbs), fuel);
  c.set_default_value(d->total_oxidizer, oxidizer);
  std::vector<TankMass> tank_mass;
  for (const TankDef& t : d->tanks) {
    tank_mass.push_back({t.contents, t.capacity_lbs, t.location_in, t.drain_location_in});
  }
  bool local_inertia = false;
  for (const TankDef& t : d->tanks) {
    local_inertia |= (t.grain == TankDef::Grain::None && t.radius_in > 0.0) ||
                     t.grain == TankDef::Grain::Cylindrical || t.grain == TankDef::Grain::EndBurning;
  }
  data_ = std::move(d);
  tank_mass_ = std::move(tank_mass);
  has_local_inertia_ = local_inertia;
}

int Propulsion::engine_count() const { return static_cast<int>(data_->engines.size()); }

Eigen::Vector3d Propulsion::tank_location_in(int i) const {
  if (i < 0 || i >= tank_count()) return Eigen::Vector3d::Zero();
  return data_->tanks[static_cast<std::size_t>(i)].location_in;
}


double Propulsion::total_fuel_lbs(const double* values) const {
  double sum = 0.0;
  for (const TankDef& t : data_->tanks) {
    if (!t.oxidizer) sum += std::max(0.0, values[t.contents]);
  }
  return sum;
}

int Propulsion::engine_of_set_running(PropertyIndex index) const {
  for (std::size_t i = 0; i < data_->engines.size(); ++i) {
    if (data_->engines[i].p.set_running == index) return static_cast<int>(i);
  }
  return -1;
}

void Propulsion::set_running(double* values, int engine, bool running, bool keep_mixture_command,
                             bool initial_condition) const {
  const int n = engine_count();
  // JSBSim searches the steady state of every engine after starting one (GetSteadyState); the
  // propellers' steady state is found in apply_running, the rotors' by time marching (rotor.cpp)
  const auto settle_rotors = [&] {
    if (data_->has_rotor && running) rotor_request_settle(*data_, values);
  };
  if (engine == -1) {
    for (int i = 0; i < n; ++i) {
      apply_running(*data_, values, i, running, keep_mixture_command, initial_condition);
      settle_rotors();
    }
  } else if (engine >= 0 && engine < n) {
    apply_running(*data_, values, engine, running, keep_mixture_command, initial_condition);
    settle_rotors();
  }
}

}  // namespace fdm::internal
