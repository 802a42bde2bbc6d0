// gro_prescribed.hpp - the prescribed attitude of the GRO simulator: inertial holds, eigen-axis slews and maneuver
// segments (gro_maneuver.hpp) as one profile q_ib(t), w_B(t), dw_B/dt(t) and the body-angle integral, which
// GroSim follows in GroAttitudeMode::kPrescribed (issue 4: attitude determination is verified against it before
// control exists).
//
// Seed 000 Sec 2.2.6 (maneuver simulation, 2-39..2-41), Sec 2.2.1 (the attitude is fixed unless a maneuver is
// modelled). Requirements: GRO-2.2.6-R1, GRO-2.2.1-R1.
// Frames and units: q_ib body -> inertial (Hamilton); w_B, axes in body; rad, s.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstddef>
#include <vector>

#include "gro/gro_maneuver.hpp"

namespace sim {

/// One segment of the prescribed attitude profile.
///   kHold  inertial hold of the attitude reached at the segment start, body rate 0.
///   kSlew  eigen-axis rotation about the body axis `axis_b` (fixed in body and in inertial space during the slew):
///          q(t) = q_start * AngleAxis(phi(tau), axis_b), w_B = axis_b phi'(tau), tau = t - t_start in [0, T]:
///            constant (seed 2.2.6):  phi' = r,                         phi(T) = r T
///            smooth (decision):      phi' = r sin^2(pi tau / T),       phi(T) = r T / 2
///          (rate and acceleration 0 at both ends of a smooth slew; r is then the peak rate). After the last segment
///          the attitude is held.
///          With `has_target`, axis and angle come from the shortest rotation q_start -> target (body axis), and
///          `rate_rad_s` or `duration_s` (whichever is positive; rate wins) fixes the other.
///   kManeuver  one GroManeuverSegment (sim/gro/gro_maneuver.hpp, seed 2.2.6): a hold, an eigen-axis slew to a target
///          attitude (2-39/2-40, Case 1 or the long way) or about a body axis, with the constant-rate (seed),
///          trapezoid or sin^2 law and the rate / acceleration limits; a zero duration is the shortest the limits
///          allow. After construction the segment's duration_s, axis_b (unit), rate_rad_s (peak) and smooth (law is not
///          constant) hold the resolved values.
/// The whole profile is one GroManeuverPlan from t = 0: the holds and slews above are resolved as described and
/// entered as plan segments (their own rate and duration, limits that never bind), so every kind mixes freely.
struct AttitudeSegment {
  enum class Kind { kHold, kSlew, kManeuver };
  Kind kind = Kind::kHold;
  double duration_s = 0.0;  ///< > 0
  Eigen::Vector3d axis_b = Eigen::Vector3d::UnitZ();
  double rate_rad_s = 0.0;  ///< constant rate, or the peak rate of a smooth slew (sign: about axis_b)
  bool smooth = false;
  bool has_target = false;
  Eigen::Quaterniond target_q_ib = Eigen::Quaterniond::Identity();
  GroManeuverSegment maneuver;  ///< kManeuver only
};

/// The prescribed attitude: q_ib(t), w_B(t) and the body-frame angle integral_0^t w_B dt (exact: the sum of
/// axis * angle over the segments, each eigen-axis rotation having a fixed axis).
class PrescribedAttitude {
 public:
  struct State {
    Eigen::Quaterniond q_ib = Eigen::Quaterniond::Identity();
    Eigen::Vector3d omega_b = Eigen::Vector3d::Zero();
    Eigen::Vector3d omega_dot_b = Eigen::Vector3d::Zero();  ///< rad/s^2 (0 for constant-rate slews and holds)
    Eigen::Vector3d theta_b = Eigen::Vector3d::Zero();
  };
  PrescribedAttitude() = default;
  /// Throws std::invalid_argument for a non-positive duration, a zero axis or a slew without rate or duration.
  PrescribedAttitude(const Eigen::Quaterniond& q0, const std::vector<AttitudeSegment>& segments);
  /// State at t (before 0: the initial attitude at rest; after the last segment: its end attitude at rest).
  State at(double t_s) const;
  /// Times at which the rate or its derivative may jump (s), ascending: every segment start, the end of the last
  /// segment and the trapezoid ramp ends (GroManeuverPlan::breakpoints()).
  const std::vector<double>& boundaries() const { return bounds_; }
  double end_time() const { return t_end_; }
  /// Total slew angle of segment i (rad; 0 for a hold).
  double angle(std::size_t i) const { return angle_.at(i); }
  std::size_t size() const { return seg_.size(); }
  const AttitudeSegment& segment(std::size_t i) const { return seg_.at(i); }
  const GroManeuverPlan& plan() const { return plan_; }

 private:
  std::vector<AttitudeSegment> seg_;
  std::vector<double> angle_;
  std::vector<double> bounds_;
  Eigen::Quaterniond q0_ = Eigen::Quaterniond::Identity();
  double t_end_ = 0.0;
  GroManeuverPlan plan_;
};

}  // namespace sim
