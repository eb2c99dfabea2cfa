/// @file
/// Dead reckoning as IEEE 1278.1 describes it (algorithms 1-9): extrapolation of a PDU's
/// position and orientation; the sender's model that decides when a new Entity State PDU is due
/// (position error over its threshold, orientation error over its threshold, or heartbeat);
/// and the receiver's table of remote entities, extrapolated to the time asked.
///
/// Position and velocity are in the world (geocentric) frame; orientation is psi/theta/phi
/// (world to body, Z-Y-X); angular velocity is in body axes. F algorithms keep the orientation
/// fixed, R algorithms rotate it at the constant body angular velocity. P: first order
/// (P = P0 + V0 t), V: second order (+ A0 t^2 / 2). B algorithms hold velocity and acceleration
/// constant in body axes while the body rotates (the standard's R1/R2 integrals).
#pragma once

#include <cstddef>
#include <map>
#include <string>
#include <vector>

#include "dis/entity_state.hpp"

namespace dis {

/// Defaults of IEEE 1278.1-2012 (the standard's DRA_POS_THRESHOLD, DRA_ORIENT_THRESHOLD,
/// HBT_PDU_ENTITY and the entity time-out of 2.4 heartbeats).
inline constexpr double kDefaultPositionThreshold_m = 1.0;
inline constexpr double kDefaultOrientationThreshold_deg = 3.0;
inline constexpr double kDefaultHeartbeat_s = 5.0;
inline constexpr double kDefaultEntityTimeout_s = 12.0;

/// A kinematic state in the DIS world frame.
struct KinematicState {
  Vec3d position_m;              ///< geocentric [m]
  Vec3d velocity_m_s;            ///< world frame [m/s]
  Vec3d acceleration_m_s2;       ///< world frame [m/s^2]
  Vec3d orientation_rad;         ///< psi, theta, phi (x, y, z) [rad]
  Vec3d angular_velocity_rad_s;  ///< body axes p, q, r [rad/s]
};

/// @return the state a receiver extrapolates `dt_s` after `pdu` (its algorithm and fields).
///         Algorithm 0 (other) and 1 (static) keep position and orientation.
KinematicState extrapolate(const EntityStatePdu& pdu, double dt_s);

/// Fills the kinematic fields of `pdu` (velocity, location, orientation, DR acceleration in the
/// frame its algorithm wants, angular velocity) from `s`. The algorithm is pdu's.
void set_kinematics(EntityStatePdu& pdu, const KinematicState& s);

/// @return the angle [rad] of the rotation between two psi/theta/phi orientations.
double orientation_difference_rad(const Vec3d& a, const Vec3d& b);

/// Sender thresholds.
struct DeadReckoningThresholds {
  double position_m{kDefaultPositionThreshold_m};
  double orientation_deg{kDefaultOrientationThreshold_deg};
  double heartbeat_s{kDefaultHeartbeat_s};
};

/// The sender's dead-reckoning model of one entity: it extrapolates the last PDU sent as the
/// receivers do, and says a new PDU is due when the truth leaves the thresholds.
class DeadReckoningSender {
 public:
  /// Why a PDU was due.
  enum class Reason { None, First, Position, Orientation, Heartbeat };

  explicit DeadReckoningSender(DrAlgorithm algorithm = DrAlgorithm::FPW,
                               DeadReckoningThresholds thresholds = {});
  /// Checks `truth` at `time_s`. When a PDU is due, fills `pdu`'s kinematics from the truth,
  /// makes it the new reference and returns why; else returns Reason::None and leaves `pdu`.
  Reason update(double time_s, const KinematicState& truth, EntityStatePdu& pdu);
  /// Forgets the reference: the next update sends.
  void reset() { has_reference_ = false; }
  [[nodiscard]] DrAlgorithm algorithm() const { return algorithm_; }
  [[nodiscard]] const DeadReckoningThresholds& thresholds() const { return thresholds_; }
  /// PDUs due so far, in total and by reason.
  [[nodiscard]] std::size_t sent() const { return sent_; }
  [[nodiscard]] std::size_t sent_for(Reason r) const { return by_reason_[static_cast<int>(r)]; }

 private:
  DrAlgorithm algorithm_;
  DeadReckoningThresholds thresholds_;
  bool has_reference_{false};
  double reference_time_s_{0.0};
  EntityStatePdu reference_;
  std::size_t sent_{0};
  std::size_t by_reason_[5]{};
};

/// What a receiver knows of one remote entity.
struct RemoteEntity {
  EntityId id;
  std::uint8_t exercise_id{0};
  ForceId force_id{ForceId::Other};
  EntityType type;
  std::string marking;
  KinematicState state;      ///< extrapolated to the time asked
  double last_update_s{0.0}; ///< receive time of the last PDU
  double age_s{0.0};         ///< time asked minus last_update_s
  std::size_t pdus{0};       ///< PDUs received for it
  EntityStatePdu last_pdu;
};

/// The receiver's table of remote entities, keyed by entity ID.
class RemoteEntityTable {
 public:
  explicit RemoteEntityTable(double timeout_s = kDefaultEntityTimeout_s) : timeout_s_(timeout_s) {}
  /// Records `pdu` received at `time_s` (the receiver's clock).
  void apply(const EntityStatePdu& pdu, double time_s);
  /// @return every entity heard within the time-out, extrapolated to `time_s`; entities older
  ///         than the time-out are dropped.
  std::vector<RemoteEntity> entities_at(double time_s);
  /// @return the number of entities held (stale ones included until the next entities_at).
  [[nodiscard]] std::size_t size() const { return entries_.size(); }

 private:
  double timeout_s_;
  std::map<EntityId, RemoteEntity> entries_;
};

}  // namespace dis
