// gro_prescribed.cpp - the prescribed attitude profile (seed 000 Sec 2.2.6: GRO-2.2.6-R1) built on the maneuver
// plans of gro_maneuver.hpp. See gro_prescribed.hpp.
#include "gro/gro_prescribed.hpp"

#include <cmath>
#include <stdexcept>

namespace sim {

namespace {
/// Limits that never bind: the legacy holds and slews fix their own rate and duration.
GroSlewLimits unbounded_limits() {
  GroSlewLimits l;
  l.max_rate_rad_s = 1e6;
  l.max_accel_rad_s2 = 1e6;
  return l;
}
}  // namespace

PrescribedAttitude::PrescribedAttitude(const Eigen::Quaterniond& q0, const std::vector<AttitudeSegment>& segments)
    : q0_(q0.normalized()) {
  if (!q0.coeffs().allFinite() || !(q0.norm() > 0.0))
    throw std::invalid_argument("PrescribedAttitude: initial quaternion must be finite and non-zero");
  // Every segment becomes one GroManeuverPlan segment (the legacy holds and slews resolved here, exactly as before;
  // kManeuver passed through). The plan is rebuilt after each segment so that a later to-target slew starts from
  // the attitude the earlier ones reach.
  std::vector<GroManeuverSegment> ms;
  Eigen::Quaterniond q = q0_;
  for (AttitudeSegment s : segments) {
    double ang = 0.0;
    if (s.kind == AttitudeSegment::Kind::kManeuver) {
      ms.push_back(s.maneuver);
      const GroManeuverPlan p(0.0, q0_, ms);  // throws std::invalid_argument for a bad maneuver
      const GroManeuverPlan::Resolved& r = p.segment(ms.size() - 1);
      s.duration_s = r.t_end_s - r.t_start_s;
      s.axis_b = r.axis_b;
      ang = r.profile.angle_rad;
      s.rate_rad_s = r.profile.peak_rate_rad_s;
      s.smooth = r.profile.law != GroSlewLaw::kConstantRate;
      seg_.push_back(s);
      angle_.push_back(ang);
      q = p.final_attitude();
      continue;
    }
    if (s.kind == AttitudeSegment::Kind::kSlew) {
      const double k = s.smooth ? 2.0 : 1.0;  // duration * rate = k * angle
      if (s.has_target) {
        Eigen::Quaterniond dq = q.conjugate() * s.target_q_ib.normalized();  // q_target = q dq (body rotation)
        if (dq.w() < 0.0) dq.coeffs() *= -1.0;                                // shortest way
        const Eigen::AngleAxisd aa(dq);
        s.axis_b = aa.angle() > 0.0 ? aa.axis() : Eigen::Vector3d::UnitZ();
        if (s.rate_rad_s > 0.0) {
          s.duration_s = k * aa.angle() / s.rate_rad_s;
        } else if (s.duration_s > 0.0) {
          s.rate_rad_s = k * aa.angle() / s.duration_s;
        } else {
          throw std::invalid_argument("PrescribedAttitude: a slew to a target needs a rate or a duration");
        }
        if (!(s.duration_s > 0.0)) s.duration_s = 1e-9;  // zero-angle slew
      } else {
        if (!(s.axis_b.norm() > 0.0) || !s.axis_b.allFinite())
          throw std::invalid_argument("PrescribedAttitude: slew axis must be finite and non-zero");
        if (!std::isfinite(s.rate_rad_s)) throw std::invalid_argument("PrescribedAttitude: slew rate must be finite");
      }
      s.axis_b.normalize();
      ang = s.rate_rad_s * s.duration_s / k;
    }
    if (!(s.duration_s > 0.0) || !std::isfinite(s.duration_s))
      throw std::invalid_argument("PrescribedAttitude: segment durations must be positive and finite");
    if (s.kind == AttitudeSegment::Kind::kHold) {
      ms.push_back(GroManeuverSegment::hold(s.duration_s));
    } else {
      ms.push_back(GroManeuverSegment::slew_about(
          s.axis_b, ang, s.smooth ? GroSlewLaw::kSineSquared : GroSlewLaw::kConstantRate, s.duration_s,
          unbounded_limits()));
      q = (q * Eigen::Quaterniond(Eigen::AngleAxisd(ang, s.axis_b))).normalized();
    }
    seg_.push_back(s);
    angle_.push_back(ang);
  }
  plan_ = GroManeuverPlan(0.0, q0_, ms);
  bounds_ = plan_.breakpoints();
  if (bounds_.empty()) bounds_.push_back(0.0);
  t_end_ = plan_.end_time();
}

PrescribedAttitude::State PrescribedAttitude::at(double t_s) const {
  const GroManeuverState m = plan_.at(t_s);
  State st;
  st.q_ib = m.q_ib;
  st.omega_b = m.omega_b;
  st.omega_dot_b = m.omega_dot_b;
  st.theta_b = m.theta_b;
  return st;
}

}  // namespace sim
