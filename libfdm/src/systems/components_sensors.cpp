// FCS sensors that read the vehicle's state instead of an <input>: <accelerometer>, <gyro> and
// <magnetometer> (JSBSim's FGAccelerometer, FGGyro, FGMagnetometer, all sensors with an
// orientation). Each measures one axis of a vector at a sensor frame given by
//   <location unit="IN"> x y z </location>        structural frame (x aft, y right, z up); default
//                                                 unit IN; absent: at the CG (accelerometer only)
//   <orientation unit="DEG"> roll pitch yaw </orientation>   sensor axes from body axes by the
//                                                 3-2-1 Euler angles yaw, pitch, roll; default
//                                                 unit RAD, absent: aligned with the body
//   <axis> X | Y | Z </axis>                      the sensor axis measured (ROLL, PITCH, YAW are
//                                                 read as X, Y, Z; absent: X with a warning, as
//                                                 JSBSim assumes X)
// then passes the value through JSBSim's sensor chain, in JSBSim's order: <lag> (1/s), <noise
// variation="PERCENT|ABSOLUTE" distribution="UNIFORM|GAUSSIAN">, <drift_rate> (per s), <gain>,
// <bias>, <delay>, the malfunction properties fcs/<name>/malfunction/fail_low|fail_high|
// fail_stuck, <quantization name=> (<bits>, <min>, <max>), <clipto>.
//
// What each measures, in JSBSim's units:
//   accelerometer  specific force (ft/s^2): the body's non-gravitational acceleration (total
//                  force / mass), plus omegadot x r + omega x (omega x r) for the sensor at r from
//                  the CG (omega the inertial body rates). At rest or in level unaccelerated
//                  flight a Z-axis accelerometer reads about -g (-32.17 ft/s^2).
//   gyro           inertial body rates (rad/s) about the axis (velocities/pi-, qi-, ri-rad_sec:
//                  what a rate gyro senses; they differ from p, q, r by the Earth's rotation).
//   magnetometer   the Earth's magnetic field (nT) along the axis. Model: the centred, tilted
//                  dipole of the IGRF-13 main field at epoch 2020.0 (g10 = -29404.8 nT,
//                  g11 = -1450.9 nT, h11 = 4652.5 nT, reference radius 6371.2 km), evaluated at
//                  the geocentric position, rotated to the geodetic local frame and then to body
//                  axes. JSBSim uses the full World Magnetic Model: a dipole differs from it by up
//                  to about 10 % in magnitude and several degrees in declination.
// All read the state from properties the physics core publishes (the previous step's forces and
// accelerations while the systems run, as in JSBSim, whose FCS runs before its accelerations).
#include <algorithm>
#include <cctype>
#include <cmath>

#include <Eigen/Core>

#include "fdm/units.hpp"
#include "load_settings.hpp"
#include "systems/components.hpp"
#include "systems/sensor_chain.hpp"

namespace fdm::internal {

namespace {

// Body-to-sensor transformation for the Euler angles (roll, pitch, yaw) in rad.
Eigen::Matrix3d sensor_from_body(const Eigen::Vector3d& rpy_rad) {
  const double cr = std::cos(rpy_rad.x()), sr = std::sin(rpy_rad.x());
  const double cp = std::cos(rpy_rad.y()), sp = std::sin(rpy_rad.y());
  const double cy = std::cos(rpy_rad.z()), sy = std::sin(rpy_rad.z());
  Eigen::Matrix3d rx, ry, rz;
  rx << 1, 0, 0, 0, cr, sr, 0, -sr, cr;
  ry << cp, 0, -sp, 0, 1, 0, sp, 0, cp;
  rz << cy, sy, 0, -sy, cy, 0, 0, 0, 1;
  return rx * ry * rz;
}

// Base of the three: orientation, axis, and JSBSim's sensor chain.
class OrientedSensor : public ChainedSensor {
 public:
  OrientedSensor(const xml::Element& e, LoadContext& ctx, bool has_location)
      : ChainedSensor(e, ctx, {"location", "orientation", "axis", "lag", "noise", "quantization",
                           "drift_rate", "gain", "bias"}) {
    if (base_path_.empty()) e.fail("<" + type_ + "> needs a name= attribute");
    if (e.child("input")) {
      e.child("input").warn("<" + type_ + "> '" + name_ + "' measures the vehicle's state; its <input> is ignored");
    }
    if (const xml::Element l = e.child("location")) {
      if (has_location) location_in_ = l.triplet("IN");
      else l.warn("<location> has no effect on a <" + type_ + ">");
      located_ = has_location;
    }
    if (const xml::Element o = e.child("orientation")) {
      const Eigen::Vector3d rpy = o.triplet("RAD", true);
      if (!rpy.allFinite()) o.fail("<orientation> angles must be finite");
      transform_ = sensor_from_body(rpy);
    }
    const xml::Element a = e.child("axis");
    if (!a) {
      // JSBSim reports it and measures along X; so does libfdm, with a warning.
      e.warn("<" + type_ + "> '" + name_ + "' has no <axis> (X, Y or Z): the X axis is measured, as JSBSim does");
    } else {
      std::string t = a.text();
      for (char& c : t) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
      // ROLL, PITCH, YAW: the axis names of JSBSim's first gyro, still in some files.
      if (t == "X" || t == "ROLL") axis_ = 0;
      else if (t == "Y" || t == "PITCH") axis_ = 1;
      else if (t == "Z" || t == "YAW") axis_ = 2;
      else a.fail("<axis> must be X, Y or Z, found '" + a.text() + "'");
    }
    row_ = transform_.row(axis_);

    if (const xml::Element l = e.child("lag")) {
      const double lag = l.number();
      if (!std::isfinite(lag) || lag < 0) l.fail("<lag> must be a non-negative rate (1/s)");
    }
    chain_.load(e, ctx, base_path_);
    if (chain_.quantized() != kNoProperty) other_writes_.push_back(chain_.quantized());
  }

 protected:
  // The measured vector in body axes (JSBSim units).
  virtual Eigen::Vector3d measure_body(const double* v) const = 0;

  Eigen::Vector3d location_in_ = Eigen::Vector3d::Zero();
  bool located_ = false;

 private:
  Eigen::Matrix3d transform_ = Eigen::Matrix3d::Identity();
  Eigen::RowVector3d row_;
  int axis_ = 0;

  double measure(const double* v) const final { return row_.dot(measure_body(v)); }
};

struct Vec3Props {
  PropertyIndex i[3] = {kNoProperty, kNoProperty, kNoProperty};
  Vec3Props(PropertyCatalog& c, const char* x, const char* y, const char* z) {
    i[0] = c.intern(x);
    i[1] = c.intern(y);
    i[2] = c.intern(z);
  }
  Eigen::Vector3d read(const double* v) const { return {v[i[0]], v[i[1]], v[i[2]]}; }
};

class Accelerometer final : public OrientedSensor {
 public:
  Accelerometer(const xml::Element& e, LoadContext& ctx)
      : OrientedSensor(e, ctx, true),
        force_(ctx.catalog, "forces/fbx-total-lbs", "forces/fby-total-lbs", "forces/fbz-total-lbs"),
        rates_(ctx.catalog, "velocities/pi-rad_sec", "velocities/qi-rad_sec", "velocities/ri-rad_sec"),
        rates_dot_(ctx.catalog, "accelerations/pdot-rad_sec2", "accelerations/qdot-rad_sec2",
                   "accelerations/rdot-rad_sec2"),
        cg_(ctx.catalog, "inertia/cg-x-in", "inertia/cg-y-in", "inertia/cg-z-in"),
        mass_(ctx.catalog.intern("inertia/mass-slugs")) {}

 protected:
  Eigen::Vector3d measure_body(const double* v) const override {
    const double m = v[mass_];
    Eigen::Vector3d a = m > 0 ? Eigen::Vector3d(force_.read(v) / m) : Eigen::Vector3d::Zero();
    if (located_) {
      const Eigen::Vector3d d = location_in_ - cg_.read(v);
      const Eigen::Vector3d r_ft(-d.x() / 12.0, d.y() / 12.0, -d.z() / 12.0);  // structural -> body
      const Eigen::Vector3d w = rates_.read(v);
      a += rates_dot_.read(v).cross(r_ft) + w.cross(w.cross(r_ft));
    }
    return a;
  }

 private:
  Vec3Props force_, rates_, rates_dot_, cg_;
  PropertyIndex mass_;
};

class Gyro final : public OrientedSensor {
 public:
  Gyro(const xml::Element& e, LoadContext& ctx)
      : OrientedSensor(e, ctx, false),
        rates_(ctx.catalog, "velocities/pi-rad_sec", "velocities/qi-rad_sec", "velocities/ri-rad_sec") {}

 protected:
  Eigen::Vector3d measure_body(const double* v) const override { return rates_.read(v); }

 private:
  Vec3Props rates_;
};

}  // namespace

// The IGRF-13 dipole (epoch 2020.0) in the local geodetic north-east-down frame, nT.
Eigen::Vector3d dipole_field_ned_nt(double lat_gc_rad, double lat_geod_rad, double lon_rad, double radius_m) {
  constexpr double kG10 = -29404.8, kG11 = -1450.9, kH11 = 4652.5;  // nT
  constexpr double kReference_m = 6371200.0;
  const double ratio = radius_m > 0 ? kReference_m / radius_m : 0.0;
  const double k = ratio * ratio * ratio;
  const double colat = 0.5 * 3.14159265358979323846 - lat_gc_rad;
  const double ct = std::cos(colat), st = std::sin(colat);
  const double cl = std::cos(lon_rad), sl = std::sin(lon_rad);
  const double h = kG11 * cl + kH11 * sl;
  // B = -grad V, V = a (a/r)^2 (g10 cos(colat) + (g11 cos(lon) + h11 sin(lon)) sin(colat)).
  const double north = k * (-kG10 * st + h * ct);
  const double east = k * (kG11 * sl - kH11 * cl);
  const double down = -2.0 * k * (kG10 * ct + h * st);
  // Geocentric to geodetic local frame: a rotation by (geocentric - geodetic latitude) about east.
  const double psi = lat_gc_rad - lat_geod_rad;
  return {north * std::cos(psi) - down * std::sin(psi), east, north * std::sin(psi) + down * std::cos(psi)};
}

namespace {

class Magnetometer final : public OrientedSensor {
 public:
  Magnetometer(const xml::Element& e, LoadContext& ctx)
      : OrientedSensor(e, ctx, false),
        euler_(ctx.catalog, "attitude/phi-rad", "attitude/theta-rad", "attitude/psi-rad"),
        lat_gc_(ctx.catalog.intern("position/lat-gc-rad")),
        lat_geod_(ctx.catalog.intern("position/lat-geod-rad")),
        lon_(ctx.catalog.intern("position/long-gc-rad")),
        radius_(ctx.catalog.intern("position/radius-to-vehicle-ft")) {}

 protected:
  Eigen::Vector3d measure_body(const double* v) const override {
    double r_m = v[radius_] * units::kFtToM;
    if (!(r_m > 1000.0)) r_m = 6371200.0;  // not yet published: the reference radius
    const Eigen::Vector3d b_ned = dipole_field_ned_nt(v[lat_gc_], v[lat_geod_], v[lon_], r_m);
    const Eigen::Vector3d e = euler_.read(v);
    return sensor_from_body(e) * b_ned;  // the Euler matrix also takes NED to body
  }

 private:
  Vec3Props euler_;
  PropertyIndex lat_gc_, lat_geod_, lon_, radius_;
};

}  // namespace

std::shared_ptr<const Component> make_sensor_component(const xml::Element& e, LoadContext& ctx) {
  const std::string n = e.name();
  if (n == "accelerometer") return std::make_shared<Accelerometer>(e, ctx);
  if (n == "gyro") return std::make_shared<Gyro>(e, ctx);
  if (n == "magnetometer") return std::make_shared<Magnetometer>(e, ctx);
  return nullptr;
}

}  // namespace fdm::internal
