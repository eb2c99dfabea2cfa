// The mass properties of one step: the empty aircraft, the point masses and the tanks combined
// into the mass, CG and inertia (and its inverse) the equations of motion use, with the
// published inertia/* outputs; cached while no weight changes.
#include <algorithm>
#include <cmath>
#include <cstring>

#include "fdm/units.hpp"
#include "model/model_impl.hpp"
#include "propulsion/propulsion.hpp"

namespace fdm::internal {

namespace u = units;

namespace {

// Inertia of a point mass of `mass` at offset (dx, dy, dz) (body axes): m (|d|^2 I - d d^T), as
// a symmetric tensor.
[[gnu::always_inline]] inline SymmetricTensor parallel_axis(double mass, double dx, double dy, double dz) {
  const double sq = dx * dx + dy * dy + dz * dz;
  return SymmetricTensor{mass * (sq - dx * dx), mass * -(dx * dy), mass * -(dx * dz),
                         mass * (sq - dy * dy), mass * -(dy * dz), mass * (sq - dz * dz)};
}

SymmetricTensor symmetric_of(const Eigen::Matrix3d& j) {
  return SymmetricTensor{j(0, 0), j(0, 1), j(0, 2), j(1, 1), j(1, 2), j(2, 2)};
}

// Inverse of a symmetric 3x3 tensor by its cofactors (the inertia tensor's own symmetry spares
// half of a general inverse's work).
SymmetricTensor symmetric_inverse(const SymmetricTensor& j) {
  const double a = j[kXX], b = j[kXY], c = j[kXZ], d = j[kYY], e = j[kYZ], f = j[kZZ];
  const double A = d * f - e * e, B = c * e - b * f, C = b * e - c * d;
  const double D = a * f - c * c, E = b * c - a * e, F = a * d - b * b;
  const double k = 1.0 / (a * A + b * B + c * C);
  return SymmetricTensor{A * k, B * k, C * k, D * k, E * k, F * k};
}

Eigen::Matrix3d shape_inertia(const PointMass& p, double mass_slug) {
  const double r2 = p.radius_ft * p.radius_ft, l2 = p.length_ft * p.length_ft;
  Eigen::Matrix3d j = Eigen::Matrix3d::Zero();
  switch (p.shape) {
    case PointMass::Shape::None: return p.inertia_slug_ft2;
    case PointMass::Shape::Tube:
      j(0, 0) = mass_slug * r2;
      j(1, 1) = j(2, 2) = mass_slug * (6.0 * r2 + l2) / 12.0;
      break;
    case PointMass::Shape::Cylinder:
      j(0, 0) = 0.5 * mass_slug * r2;
      j(1, 1) = j(2, 2) = mass_slug * (3.0 * r2 + l2) / 12.0;
      break;
    case PointMass::Shape::Sphere: j = Eigen::Matrix3d::Identity() * (2.0 / 3.0) * mass_slug * r2; break;
    case PointMass::Shape::Ball: j = Eigen::Matrix3d::Identity() * 0.4 * mass_slug * r2; break;
  }
  return j;
}

constexpr double kGravityFtS2 = u::kStandardGravityMPerS2 / u::kFtToM;  // 32.174 ft/s^2

// The empty aircraft plus the point masses (their weight, moment and inertia about the empty
// CG) into mc. Out of line: it runs only when a point mass's weight changes.
[[gnu::noinline, gnu::cold]] void cache_static_mass(const Definition& d, const double* v, MassCache& mc) {
  const Eigen::Vector3d& ref_in = d.empty_cg_in;
  mc.point_weights_lbs.resize(d.point_masses.size());
  mc.point_locations_in.resize(3 * d.point_masses.size());
  double weight = d.empty_weight_lbs;
  Eigen::Vector3d moment = Eigen::Vector3d::Zero();  // about the reference
  Eigen::Matrix3d j = d.empty_inertia_slug_ft2;
  for (std::size_t i = 0; i < d.point_masses.size(); ++i) {
    const PointMass& p = d.point_masses[i];
    const double w = v[p.weight_lbs];
    mc.point_weights_lbs[i] = w;
    const Eigen::Vector3d at(v[p.location_prop[0]], v[p.location_prop[1]], v[p.location_prop[2]]);
    for (int k = 0; k < 3; ++k) mc.point_locations_in[3 * i + static_cast<std::size_t>(k)] = at[k];
    weight += w;
    moment += w * (at - ref_in);
    const double ms = w * (1.0 / kGravityFtS2);
    const Eigen::Vector3d b = structural_to_body_ft(at - ref_in);
    j += shape_inertia(p, ms) + matrix_of(parallel_axis(ms, b.x(), b.y(), b.z()));
  }
  mc.static_weight_lbs = weight;
  mc.static_moment_lbs_in = moment;
  mc.static_inertia_slug_ft2 = symmetric_of(j);
  mc.valid = true;
  mc.have_result = false;
}

// The tanks' last weights sized for n tanks (first update).
[[gnu::noinline, gnu::cold]] void size_tank_weights(MassCache& mc, int n) {
  mc.tank_weights_lbs.assign(static_cast<std::size_t>(n), 0.0);
}

// The mass properties from the static part (mc) and the tanks (each read again, with its
// location) into m.mass, mc.published and mc.tank_weights_lbs. About the empty CG a tank of
// weight w at offset o (structural, in) adds w to the weight, w o to the moment and its second
// moment w o o^T to Q; with the weight W and moment M of the whole aircraft, the CG is at
// c = M / W and the tanks and the shift to the CG together add to the static inertia
// (tr(Q') I - Q') / (144 g) with Q' = Q - M c^T (the parallel-axis theorem, in body axes: the
// x and z axes reversed). When no tank's weight changed (and none is empty: an empty tank's
// location is that of its contents, which may be clamped, not known from its weight) and the
// static part is unchanged, the last result is kept. Writes inertia/* into v.
[[gnu::noinline]] void combine_mass(ModelImpl& m, double* v, MassCache& mc) {
  const Definition& d = *m.def;
  bool changed = !mc.have_result;
  const Eigen::Vector3d& ref_in = d.empty_cg_in;
  double weight = mc.static_weight_lbs;
  double mx = mc.static_moment_lbs_in.x(), my = mc.static_moment_lbs_in.y(), mz = mc.static_moment_lbs_in.z();
  double qxx = 0.0, qyy = 0.0, qzz = 0.0, qxy = 0.0, qxz = 0.0, qyz = 0.0;  // lbs in^2
  // A mass of weight w at `at` (structural, in): its weight, moment and second moment about the
  // reference (the tanks' contents, the gas cells' and ballonets' contents).
  auto add_point = [&](double w, const Eigen::Vector3d& at) {
    const double ox = at.x() - ref_in.x(), oy = at.y() - ref_in.y(), oz = at.z() - ref_in.z();
    const double wx = w * ox, wy = w * oy, wz = w * oz;
    weight += w;
    mx += wx;
    my += wy;
    mz += wz;
    qxx += wx * ox;
    qyy += wy * oy;
    qzz += wz * oz;
    qxy += wx * oy;
    qxz += wx * oz;
    qyz += wy * oz;
  };
  if (d.has_propulsion) {
    const Propulsion& prop = *d.propulsion;
    const int n = prop.tank_count();
    if (mc.tank_weights_lbs.size() != static_cast<std::size_t>(n)) {
      size_tank_weights(mc, n);
      changed = true;
    }
    double* last = mc.tank_weights_lbs.data();
    for (int i = 0; i < n; ++i) {
      const double w = prop.tank_weight_lbs(v, i);
      changed |= (w != last[i]) | (w == 0.0);
      last[i] = w;
      add_point(w, prop.tank_location_in(v, i));
    }
  }
  Eigen::Vector3d gas_own_inertia = Eigen::Vector3d::Zero();
  if (!d.gas_cells.empty()) {
    // the gas cells' and ballonets' contents, each at its location, as a tank's contents
    gas_mass_points(m, v, m.gas_points, gas_own_inertia);
    for (const auto& [w, at] : m.gas_points) add_point(w, at);
    changed = true;
  }
  double* out = v + index(CoreProperty::InertiaMassSlugs);  // inertia/*, MassCache::published's order
  if (!changed) {
    std::memcpy(out, mc.published.data(), sizeof mc.published);
    return;
  }
  const SymmetricTensor* js = &mc.static_inertia_slug_ft2;
  SymmetricTensor empty_j;
  if (!(weight > 0.0)) {
    weight = d.empty_weight_lbs;
    mx = my = mz = 0.0;
    qxx = qyy = qzz = qxy = qxz = qyz = 0.0;
    empty_j = symmetric_of(d.empty_inertia_slug_ft2);
    js = &empty_j;
  }
  const double inv_w = 1.0 / weight;
  const double cx = mx * inv_w, cy = my * inv_w, cz = mz * inv_w;  // the CG's offset from the reference
  constexpr double k = 1.0 / (144.0 * kGravityFtS2);               // lbs in^2 to slug ft^2
  qxx -= mx * cx;
  qyy -= my * cy;
  qzz -= mz * cz;
  const SymmetricTensor& s = *js;
  double jxx = s[kXX] + k * (qyy + qzz), jyy = s[kYY] + k * (qxx + qzz), jzz = s[kZZ] + k * (qxx + qyy);
  if (d.has_propulsion && d.propulsion->has_tank_local_inertia()) [[unlikely]] {
    // the contents' own moments of inertia (JSBSim's tanks: liquid spheres, solid grains)
    const Propulsion& prop = *d.propulsion;
    for (int i = 0; i < prop.tank_count(); ++i) {
      const Eigen::Vector3d local = prop.tank_local_inertia_slug_ft2(v, i);
      jxx += local.x();
      jyy += local.y();
      jzz += local.z();
    }
  }
  jxx += gas_own_inertia.x();
  jyy += gas_own_inertia.y();
  jzz += gas_own_inertia.z();
  const double jxy = s[kXY] + k * (qxy - mx * cy);  // -(-x) y: the body x axis is the structural -x
  const double jxz = s[kXZ] - k * (qxz - mx * cz);  // -(-x)(-z)
  const double jyz = s[kYZ] + k * (qyz - my * cz);  // -y (-z)
  MassProperties& mp = m.mass;
  mp.mass_kg = weight * u::kLbmToKg;
  const double cgx = ref_in.x() + cx, cgy = ref_in.y() + cy, cgz = ref_in.z() + cz;
  mp.cg_in = Eigen::Vector3d(cgx, cgy, cgz);
  constexpr double si = u::kSlugFt2ToKgM2;
  const SymmetricTensor j_si{jxx * si, jxy * si, jxz * si, jyy * si, jyz * si, jzz * si};
  mp.inertia_sym_kg_m2 = j_si;
  mp.inertia_inv_sym = symmetric_inverse(j_si);
  // inertia/*, in CoreProperty order from InertiaMassSlugs
  mc.published = {weight * (1.0 / kGravityFtS2), weight, d.empty_weight_lbs, cgx, cgy, cgz, jxx, jyy, jzz, -jxy, -jxz, -jyz};
  std::memcpy(out, mc.published.data(), sizeof mc.published);
  mc.have_result = true;
}

}  // namespace

void update_mass(ModelImpl& m, double* v) {
  const Definition& d = *m.def;
  // The empty aircraft and the point masses change only when a point mass's weight is written:
  // their weight, moment and inertia about the empty CG are kept (m.mass_cache). The mass
  // properties are made again (with the tanks' locations) when a point mass's or a tank's weight
  // differs from the last update's, or a tank is empty (combine_mass()); else they are kept. One
  // compare a point mass and a tank.
  MassCache& mc = m.mass_cache;
  bool same = mc.valid;  // made by cache_static_mass() with this definition's point masses
  if (same) {
    const double* w = mc.point_weights_lbs.data();
    const PointMass* p = d.point_masses.data();
    const std::size_t n_pm = mc.point_weights_lbs.size();  // d.point_masses.size()
    const double* at = mc.point_locations_in.data();
    for (std::size_t i = 0; i < n_pm; ++i) {
      same &= w[i] == v[p[i].weight_lbs];
      same &= (at[3 * i] == v[p[i].location_prop[0]]) & (at[3 * i + 1] == v[p[i].location_prop[1]]) &
              (at[3 * i + 2] == v[p[i].location_prop[2]]);
    }
  }
  if (!same) {
    cache_static_mass(d, v, mc);
    return combine_mass(m, v, mc);
  }
  // with tanks (or the first time) the tanks are read and compared there
  if (!mc.have_result || !mc.tank_weights_lbs.empty() || !d.gas_cells.empty()) return combine_mass(m, v, mc);
  static_assert(index(CoreProperty::InertiaIyzSlugsFt2) - index(CoreProperty::InertiaMassSlugs) == 11 &&
                    index(CoreProperty::InertiaCgXIn) - index(CoreProperty::InertiaMassSlugs) == 3 &&
                    index(CoreProperty::InertiaIxxSlugsFt2) - index(CoreProperty::InertiaMassSlugs) == 6 &&
                    index(CoreProperty::InertiaIxySlugsFt2) - index(CoreProperty::InertiaMassSlugs) == 9,
                "inertia/* are 12 consecutive core properties in MassCache::published's order");
  std::memcpy(v + index(CoreProperty::InertiaMassSlugs), mc.published.data(), sizeof mc.published);
}

}  // namespace fdm::internal
