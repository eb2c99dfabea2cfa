// Dead-reckoning extrapolation (algorithms 1-9), the sender's threshold model and the
// receiver's table of remote entities.
#include "dis/dead_reckoning.hpp"

#include <cmath>

#include "frames.hpp"

namespace dis {
namespace {

using Eigen::Matrix3d;
using Eigen::Vector3d;

bool rotating(DrAlgorithm a) {
  return a == DrAlgorithm::RPW || a == DrAlgorithm::RVW || a == DrAlgorithm::RPB ||
         a == DrAlgorithm::RVB;
}
bool second_order(DrAlgorithm a) {
  return a == DrAlgorithm::RVW || a == DrAlgorithm::FVW || a == DrAlgorithm::RVB ||
         a == DrAlgorithm::FVB;
}
bool body_frame(DrAlgorithm a) {
  return a == DrAlgorithm::FPB || a == DrAlgorithm::RPB || a == DrAlgorithm::RVB ||
         a == DrAlgorithm::FVB;
}

Matrix3d skew(const Vector3d& w) {
  Matrix3d k;
  k << 0.0, -w.z(), w.y(), w.z(), 0.0, -w.x(), -w.y(), w.x(), 0.0;
  return k;
}

/// exp(K t) for K = skew(w).
Matrix3d rotation(const Vector3d& w, double t) {
  const double n = w.norm();
  if (n * std::abs(t) < 1e-12) return Matrix3d::Identity() + skew(w) * t;
  return Eigen::AngleAxisd(n * t, w / n).toRotationMatrix();
}

/// R1 = integral of exp(K s) ds and R2 = integral of s exp(K s) ds over [0, t].
void integrals(const Vector3d& w, double t, Matrix3d& r1, Matrix3d& r2) {
  const Matrix3d k = skew(w);
  const Matrix3d k2 = k * k;
  const double n = w.norm();
  const double wt = n * t;
  if (wt < 1e-4) {
    r1 = Matrix3d::Identity() * t + k * (t * t / 2.0) + k2 * (t * t * t / 6.0);
    r2 = Matrix3d::Identity() * (t * t / 2.0) + k * (t * t * t / 3.0) + k2 * (t * t * t * t / 8.0);
    return;
  }
  const double s = std::sin(wt), c = std::cos(wt);
  r1 = Matrix3d::Identity() * t + k * ((1.0 - c) / (n * n)) + k2 * ((wt - s) / (n * n * n));
  r2 = Matrix3d::Identity() * (t * t / 2.0) + k * ((s - wt * c) / (n * n * n)) +
       k2 * ((wt * wt / 2.0 + 1.0 - c - wt * s) / (n * n * n * n));
}

}  // namespace

KinematicState extrapolate(const EntityStatePdu& pdu, double dt) {
  const DrAlgorithm alg = pdu.dead_reckoning.algorithm;
  KinematicState s;
  const Vector3d p0 = detail::v(pdu.location_m);
  const Vector3d v0 = detail::v(pdu.linear_velocity_m_s);
  const Vector3d a = detail::v(pdu.dead_reckoning.linear_acceleration_m_s2);
  const Vector3d w = detail::v(pdu.dead_reckoning.angular_velocity_rad_s);
  const Matrix3d r0 = detail::body_to_frame(pdu.orientation_rad.x, pdu.orientation_rad.y,
                                            pdu.orientation_rad.z);
  s.angular_velocity_rad_s = detail::d(w);
  s.orientation_rad = detail::d(detail::v(pdu.orientation_rad));
  s.position_m = pdu.location_m;
  s.velocity_m_s = detail::d(v0);
  if (alg == DrAlgorithm::Other || alg == DrAlgorithm::Static ||
      static_cast<int>(alg) > static_cast<int>(DrAlgorithm::FVB)) {
    s.velocity_m_s = {};
    return s;
  }
  const Vector3d acc = second_order(alg) ? a : Vector3d::Zero();
  Vector3d p, vel;
  if (!body_frame(alg)) {
    p = p0 + v0 * dt + acc * (0.5 * dt * dt);
    vel = v0 + acc * dt;
    s.acceleration_m_s2 = detail::d(acc);
  } else {
    const Vector3d vb = r0.transpose() * v0;  // body velocity
    Matrix3d r1, r2;
    integrals(w, dt, r1, r2);
    p = p0 + r0 * (r1 * vb + r2 * acc);
    const Matrix3d rt = r0 * rotation(w, dt);
    vel = rt * (vb + acc * dt);
    s.acceleration_m_s2 = detail::d(rt * (skew(w) * (vb + acc * dt) + acc));
  }
  s.position_m = detail::d(p);
  s.velocity_m_s = detail::d(vel);
  if (rotating(alg)) s.orientation_rad = detail::d(detail::euler_of(r0 * rotation(w, dt)));
  return s;
}

void set_kinematics(EntityStatePdu& pdu, const KinematicState& s) {
  pdu.location_m = s.position_m;
  pdu.linear_velocity_m_s = detail::f(detail::v(s.velocity_m_s));
  pdu.orientation_rad = detail::f(detail::v(s.orientation_rad));
  const Vector3d w = detail::v(s.angular_velocity_rad_s);
  pdu.dead_reckoning.angular_velocity_rad_s = detail::f(w);
  const Vector3d aw = detail::v(s.acceleration_m_s2);
  if (body_frame(pdu.dead_reckoning.algorithm)) {
    // The body-axes rate of change of the body velocity: a_b = R^T a_w - w x v_b.
    const Matrix3d r0 = detail::body_to_frame(s.orientation_rad.x, s.orientation_rad.y,
                                              s.orientation_rad.z);
    const Vector3d vb = r0.transpose() * detail::v(s.velocity_m_s);
    pdu.dead_reckoning.linear_acceleration_m_s2 = detail::f(r0.transpose() * aw - w.cross(vb));
  } else {
    pdu.dead_reckoning.linear_acceleration_m_s2 = detail::f(aw);
  }
}

double orientation_difference_rad(const Vec3d& a, const Vec3d& b) {
  const Eigen::Quaterniond qa(detail::body_to_frame(a.x, a.y, a.z));
  const Eigen::Quaterniond qb(detail::body_to_frame(b.x, b.y, b.z));
  return qa.angularDistance(qb);
}

DeadReckoningSender::DeadReckoningSender(DrAlgorithm algorithm, DeadReckoningThresholds thresholds)
    : algorithm_(algorithm), thresholds_(thresholds) {
  reference_.dead_reckoning.algorithm = algorithm;
}

DeadReckoningSender::Reason DeadReckoningSender::update(double time_s, const KinematicState& truth,
                                                        EntityStatePdu& pdu) {
  Reason why = Reason::None;
  if (!has_reference_) {
    why = Reason::First;
  } else if (time_s - reference_time_s_ >= thresholds_.heartbeat_s) {
    why = Reason::Heartbeat;
  } else {
    const KinematicState e = extrapolate(reference_, time_s - reference_time_s_);
    const Vector3d dp = detail::v(e.position_m) - detail::v(truth.position_m);
    if (dp.norm() > thresholds_.position_m) {
      why = Reason::Position;
    } else if (orientation_difference_rad(e.orientation_rad, truth.orientation_rad) >
               thresholds_.orientation_deg * M_PI / 180.0) {
      why = Reason::Orientation;
    }
  }
  if (why == Reason::None) return why;
  pdu.dead_reckoning.algorithm = algorithm_;
  set_kinematics(pdu, truth);
  reference_ = pdu;
  reference_time_s_ = time_s;
  has_reference_ = true;
  ++sent_;
  ++by_reason_[static_cast<int>(why)];
  return why;
}

void RemoteEntityTable::apply(const EntityStatePdu& pdu, double time_s) {
  RemoteEntity& e = entries_[pdu.entity_id];
  e.id = pdu.entity_id;
  e.exercise_id = pdu.header.exercise_id;
  e.force_id = pdu.force_id;
  e.type = pdu.entity_type;
  e.marking = pdu.marking_text();
  e.last_update_s = time_s;
  ++e.pdus;
  e.last_pdu = pdu;
}

std::vector<RemoteEntity> RemoteEntityTable::entities_at(double time_s) {
  std::vector<RemoteEntity> out;
  out.reserve(entries_.size());
  for (auto it = entries_.begin(); it != entries_.end();) {
    RemoteEntity& e = it->second;
    const double age = time_s - e.last_update_s;
    if (age > timeout_s_) {
      it = entries_.erase(it);
      continue;
    }
    e.age_s = age;
    e.state = extrapolate(e.last_pdu, age < 0.0 ? 0.0 : age);
    out.push_back(e);
    ++it;
  }
  return out;
}

}  // namespace dis
