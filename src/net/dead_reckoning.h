#pragma once
// DIS dead reckoning (IEEE 1278.1 annex, world-axis algorithms) and the
// sender's rule for when a new Entity State PDU is due.
//
// A receiver extrapolates each entity from its last PDU:
//   static (1)  p = p0
//   FPW (2)     p = p0 + v dt                 attitude fixed
//   RPW (3)     p = p0 + v dt                 attitude rotating
//   RVW (4)     p = p0 + v dt + a dt^2 / 2    attitude rotating
//   FVW (5)     p = p0 + v dt + a dt^2 / 2    attitude fixed
// Rotating: the body turns at its constant body-axis rate w, so
// C_bE(t) = exp(-[w x] dt) C_bE(0), with Rodrigues' formula
// exp(-[w x] dt) = cos(t) I + (1 - cos(t)) k k^T - sin(t) [k x],
// t = |w| dt, k = w / |w|. Body-axis algorithms (6..9) and "other" are
// extrapolated as FPW (documented limitation).
//
// The sender dead-reckons its own last PDU the same way and sends again when
// the extrapolation is off by more than a position or attitude threshold, or
// when the heartbeat interval has passed (IEEE 1278.1 default 5 s).
#include <Eigen/Core>

#include "net/dis_entity_state.h"
#include "net/geodesy.h"

namespace pheagle::net {

struct DeadReckoningModel {
  DeadReckoning algorithm = DeadReckoning::fpw;
  double time_s = 0;  // when the PDU was valid (receiver or sender clock)
  Eigen::Vector3d position_ecef_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d velocity_ecef_mps = Eigen::Vector3d::Zero();
  Eigen::Vector3d acceleration_ecef_mps2 = Eigen::Vector3d::Zero();
  Eigen::Matrix3d body_from_ecef = Eigen::Matrix3d::Identity();
  Eigen::Vector3d angular_velocity_body_radps = Eigen::Vector3d::Zero();
};

DeadReckoningModel dead_reckoning_model(const EntityStatePdu& pdu, double time_s);

struct DeadReckonedPose {
  Eigen::Vector3d position_ecef_m;
  Eigen::Matrix3d body_from_ecef;
};

DeadReckonedPose dead_reckon(const DeadReckoningModel& m, double time_s);

// exp(-[w x] dt): how body axes turn in dt at body rate w.
Eigen::Matrix3d body_rotation_over(const Eigen::Vector3d& w_body_radps, double dt_s);

// Angle (rad) of the rotation between two body-from-world matrices.
double attitude_difference_rad(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b);

struct DisSendThresholds {
  double position_m = 1.0;                    // IEEE 1278.1 default
  double orientation_rad = 3.0 * M_PI / 180;  // IEEE 1278.1 default
  double heartbeat_s = 5.0;
};

// The sender's side: remembers what it last sent and answers "is a PDU due?".
class DisSendPolicy {
 public:
  explicit DisSendPolicy(DisSendThresholds t = {}) : thresholds_(t) {}

  enum class Reason { none, first, position, orientation, heartbeat };
  Reason due(double time_s, const Eigen::Vector3d& position_ecef_m, const Eigen::Matrix3d& body_from_ecef) const;
  void sent(const DeadReckoningModel& what_was_sent) {
    last_ = what_was_sent;
    has_sent_ = true;
  }

 private:
  DisSendThresholds thresholds_;
  DeadReckoningModel last_;
  bool has_sent_ = false;
};

}  // namespace pheagle::net
