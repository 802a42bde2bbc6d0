// GRO maneuver profiles (seed 000 Sec 2.2.6), sim/gro/gro_maneuver.
// Expected values: hand calculation in the comments, the seed's own formulas written out here (2-39..2-41), closed
// forms, or a second method in the test (RK4 integration of the kinematics).
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "core/attitude.hpp"
#include "gro/gro_maneuver.hpp"
#include "sim/core/attitude_testutil.hpp"

namespace {

using sim::GroManeuverPlan;
using sim::GroManeuverSegment;
using sim::GroSlewLaw;
using sim::GroSlewLimits;

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;

using attitude_testutil::quat_angle;

}  // namespace

// ============================================================================================== maneuvers

// GRO-2.2.6-R1 (2-39, 2-40), digest A verification 22-23: a 270 deg turn about Z is 90 deg about -Z the short way
// (Case 1) and 270 deg about +Z the long way (Case 2); 180 deg is kept; the sign of q_n does not matter; the angle
// equals the seed's 2 acos(q4) and 2 asin(sqrt(1 - q4^2)) on both sides of |q4| = 0.707.
TEST(GroManeuver, EigenAxisShortAndLongWay) {
  const Eigen::Quaterniond q0(Eigen::AngleAxisd(0.3, Eigen::Vector3d(1, 2, 3).normalized()));
  const Eigen::Quaterniond qn = q0 * Eigen::Quaterniond(Eigen::AngleAxisd(270 * kDeg, Eigen::Vector3d::UnitZ()));
  const sim::GroEigenAxis s = sim::gro_eigen_axis(q0, qn);
  EXPECT_NEAR(s.angle_rad, 90 * kDeg, 1e-13);
  EXPECT_LT((s.axis_b + Eigen::Vector3d::UnitZ()).norm(), 1e-13);
  const sim::GroEigenAxis l = sim::gro_eigen_axis(q0, qn, true);
  EXPECT_NEAR(l.angle_rad, 270 * kDeg, 1e-13);
  EXPECT_LT((l.axis_b - Eigen::Vector3d::UnitZ()).norm(), 1e-13);
  Eigen::Quaterniond mqn = qn;
  mqn.coeffs() = -mqn.coeffs();
  EXPECT_NEAR(sim::gro_eigen_axis(q0, mqn).angle_rad, 90 * kDeg, 1e-13);
  const Eigen::Quaterniond q180 = q0 * Eigen::Quaterniond(Eigen::AngleAxisd(kPi, Eigen::Vector3d::UnitX()));
  EXPECT_NEAR(sim::gro_eigen_axis(q0, q180).angle_rad, kPi, 1e-13);
  EXPECT_NEAR(std::abs(sim::gro_eigen_axis(q0, q180).axis_b.x()), 1.0, 1e-13);
  EXPECT_THROW(sim::gro_eigen_axis(q0, q0, true), std::invalid_argument);
  EXPECT_EQ(sim::gro_eigen_axis(q0, q0).angle_rad, 0.0);
  for (double q4 : {0.69, 0.7069, 0.7072, 0.72, 0.99}) {
    const double th = 2.0 * std::acos(q4);
    const Eigen::Vector3d e = Eigen::Vector3d(0.3, -0.5, 0.8).normalized();
    const Eigen::Quaterniond qt(q4, std::sin(th / 2) * e.x(), std::sin(th / 2) * e.y(), std::sin(th / 2) * e.z());
    const double got = sim::gro_eigen_axis(Eigen::Quaterniond::Identity(), qt).angle_rad;
    EXPECT_NEAR(got, 2.0 * std::acos(q4), 1e-13);
    EXPECT_NEAR(got, 2.0 * std::asin(std::sqrt(1.0 - q4 * q4)), 1e-13);
  }
}

// GRO-2.2.6-R1, GRO-2.1.1-R7: a trapezoid slew ends on the commanded attitude with zero rate; duration, peak rate and
// ramp by hand: 60 deg at 0.5 deg/s and 1e-3 rad/s^2: T = Theta/w + w/alpha = 120 + 8.7266 s; the peak rate and the
// acceleration stay within the limits; a 1 deg slew is a triangle, T = 2 sqrt(Theta/alpha) = 8.3554 s; with a longer
// T the peak is w_p = (alpha T - sqrt(alpha^2 T^2 - 4 alpha Theta)) / 2.
TEST(GroManeuver, TrapezoidSlewEndsAtTargetWithinLimits) {
  const GroSlewLimits lim{0.5 * kDeg, 1e-3};
  const Eigen::Quaterniond q0(Eigen::AngleAxisd(-0.7, Eigen::Vector3d(0.2, 1, -0.4).normalized()));
  const Eigen::Vector3d e = Eigen::Vector3d(1, -2, 0.5).normalized();
  const Eigen::Quaterniond qn = q0 * Eigen::Quaterniond(Eigen::AngleAxisd(60 * kDeg, e));
  const GroManeuverPlan plan(100.0, q0, {GroManeuverSegment::slew_to(qn, GroSlewLaw::kTrapezoid, 0.0, lim)});
  const double T = 60 * kDeg / lim.max_rate_rad_s + lim.max_rate_rad_s / lim.max_accel_rad_s2;
  EXPECT_NEAR(plan.end_time() - 100.0, T, 1e-9);
  EXPECT_LT((plan.segment(0).axis_b - e).norm(), 1e-12);
  const sim::GroManeuverState end = plan.at(plan.end_time());
  EXPECT_LT(quat_angle(end.q_ib, qn), 1e-12);
  EXPECT_EQ(end.omega_b.norm(), 0.0);
  EXPECT_LT(plan.at(plan.end_time() - 1e-6).omega_b.norm(), 1.01e-9);  // alpha x 1 us
  double wmax = 0.0, amax = 0.0;
  for (double t = 100.0; t <= plan.end_time(); t += 0.01) {
    const sim::GroManeuverState s = plan.at(t);
    wmax = std::max(wmax, s.omega_b.norm());
    amax = std::max(amax, s.omega_dot_b.norm());
    EXPECT_LT(std::abs(s.omega_b.dot(e) - s.omega_b.norm()), 1e-15);  // about the eigen axis, positive
  }
  EXPECT_LE(wmax, lim.max_rate_rad_s * (1 + 1e-12));
  EXPECT_GT(wmax, lim.max_rate_rad_s * (1 - 1e-12));
  EXPECT_LE(amax, lim.max_accel_rad_s2 * (1 + 1e-12));

  const sim::GroSlewProfile tri = sim::GroSlewProfile::make(GroSlewLaw::kTrapezoid, 1 * kDeg, 0.0, lim);
  EXPECT_NEAR(tri.duration_s, 2.0 * std::sqrt(1 * kDeg / 1e-3), 1e-12);
  EXPECT_NEAR(tri.peak_rate_rad_s, std::sqrt(1 * kDeg * 1e-3), 1e-15);
  const double Tl = 200.0, th = 60 * kDeg, a = 1e-3;
  const sim::GroSlewProfile lng = sim::GroSlewProfile::make(GroSlewLaw::kTrapezoid, th, Tl, lim);
  EXPECT_NEAR(lng.peak_rate_rad_s, (a * Tl - std::sqrt(a * a * Tl * Tl - 4 * a * th)) / 2, 1e-13);
  EXPECT_NEAR(lng.accel_rad_s2, a, 1e-12);
  double phi, rate, acc;
  lng.eval(Tl, phi, rate, acc);
  EXPECT_NEAR(phi, th, 1e-15);
  EXPECT_THROW(sim::GroSlewProfile::make(GroSlewLaw::kTrapezoid, th, 100.0, lim), std::invalid_argument);
  // sine-squared: T_min = max(2 Theta / w, sqrt(2 pi Theta / alpha)) = 240 s for 60 deg at 0.5 deg/s
  const sim::GroSlewProfile sn = sim::GroSlewProfile::make(GroSlewLaw::kSineSquared, th, 0.0, lim);
  EXPECT_NEAR(sn.duration_s, 240.0, 1e-9);
  EXPECT_LE(sn.peak_rate_rad_s, lim.max_rate_rad_s * (1 + 1e-12));
  EXPECT_LE(sn.accel_rad_s2, lim.max_accel_rad_s2);
}

namespace {

// hold, trapezoid slew to a target, hold, sine slew about an axis, the seed's constant-rate slew, hold
GroManeuverPlan mixed_plan(Eigen::Quaterniond& q_target1, Eigen::Quaterniond& q_target2) {
  const GroSlewLimits lim{0.5 * kDeg, 1e-3};
  const Eigen::Quaterniond q0(Eigen::AngleAxisd(1.1, Eigen::Vector3d(-0.3, 0.4, 1).normalized()));
  q_target1 = Eigen::Quaterniond(Eigen::AngleAxisd(0.4, Eigen::Vector3d(1, 1, 0).normalized())) * q0;
  q_target2 = Eigen::Quaterniond(Eigen::AngleAxisd(-0.3, Eigen::Vector3d(0, 1, 2).normalized())) * q_target1;
  return GroManeuverPlan(
      5.0, q0,
      {GroManeuverSegment::hold(20.0), GroManeuverSegment::slew_to(q_target1, GroSlewLaw::kTrapezoid, 0.0, lim),
       GroManeuverSegment::hold(10.0),
       GroManeuverSegment::slew_about(Eigen::Vector3d(1, 1, 1), -20 * kDeg, GroSlewLaw::kSineSquared, 0.0, lim),
       GroManeuverSegment::slew_to(q_target2, GroSlewLaw::kConstantRate, 50.0, lim),
       GroManeuverSegment::hold(5.0)});
}

}  // namespace

// GRO-2.2.6-R1, GRO-2.1.1-R7: integrating the plan's body rate (RK4 of q_dot = 1/2 q (x) (0, w_B), split at the
// breakpoints) reproduces its quaternion; integrating its acceleration (Simpson) reproduces its rate; integrating the
// rate reproduces theta_b.
TEST(GroManeuver, IntegratedRateReproducesQuaternion) {
  Eigen::Quaterniond t1, t2;
  const GroManeuverPlan plan = mixed_plan(t1, t2);
  const std::vector<double> bp = plan.breakpoints();
  ASSERT_GE(bp.size(), 8u);
  Eigen::Quaterniond q = plan.at(bp.front()).q_ib;
  Eigen::Vector3d theta = Eigen::Vector3d::Zero();
  double worst_q = 0.0, worst_w = 0.0, worst_th = 0.0;
  for (std::size_t i = 0; i + 1 < bp.size(); ++i) {
    const double a = bp[i], b = bp[i + 1];
    const int n = std::max(4, static_cast<int>(std::ceil((b - a) / 0.25)));
    const double dt = (b - a) / n;
    // rate from the acceleration over this smooth piece (Simpson), against the plan's rate at the end of it
    Eigen::Vector3d dw = Eigen::Vector3d::Zero();
    for (int k = 0; k < n; ++k) {
      const double t = a + k * dt;
      // evaluate strictly inside the piece (a breakpoint itself may round to either side of a ramp switch)
      auto in = [&](double tt) { return std::clamp(tt, a + 1e-9, b - 1e-9); };
      auto w = [&](double tt) { return plan.at(in(tt)).omega_b; };
      auto wd = [&](double tt) { return plan.at(in(tt)).omega_dot_b; };
      dw += dt / 6.0 * (wd(t) + 4.0 * wd(t + dt / 2) + wd(t + dt));
      theta += dt / 6.0 * (w(t) + 4.0 * w(t + dt / 2) + w(t + dt));
      auto f = [&](const Eigen::Quaterniond& qq, double tt) { return sim::quat_derivative(qq, w(tt)); };
      Eigen::Quaterniond qa = q, qb, qc;
      const Eigen::Vector4d k1 = f(q, t);
      qa.coeffs() = q.coeffs() + dt / 2 * k1;
      const Eigen::Vector4d k2 = f(qa, t + dt / 2);
      qb.coeffs() = q.coeffs() + dt / 2 * k2;
      const Eigen::Vector4d k3 = f(qb, t + dt / 2);
      qc.coeffs() = q.coeffs() + dt * k3;
      const Eigen::Vector4d k4 = f(qc, t + dt);
      q.coeffs() += dt / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
      const sim::GroManeuverState st = plan.at(in(t + dt));  // every step, inside the segments too
      worst_q = std::max(worst_q, quat_angle(q, st.q_ib));
      worst_th = std::max(worst_th, (theta - st.theta_b).norm());
    }
    const Eigen::Vector3d w_a = plan.at(a + 1e-9).omega_b, w_b = plan.at(b - 1e-9).omega_b;
    worst_w = std::max(worst_w, (w_a + dw - w_b).norm());
    worst_q = std::max(worst_q, quat_angle(q, plan.at(b).q_ib));
  }
  EXPECT_LT(worst_q, 1e-10);
  EXPECT_LT(worst_w, 1e-11);
  EXPECT_LT(worst_th, 1e-9);
  EXPECT_LT((theta - plan.at(plan.end_time()).theta_b).norm(), 1e-9);
  EXPECT_LT(quat_angle(plan.final_attitude(), t2), 1e-12);
  EXPECT_LT(quat_angle(plan.segment(1).q_end, t1), 1e-12);
}

// GRO-2.2.6-R1: continuity between segments: the attitude is continuous at every breakpoint; the rate is continuous
// (and zero) at the ends of holds, trapezoid and sine slews; the seed's constant-rate law steps by Theta / T at its
// ends (as specified); holds keep the attitude fixed with zero rate; before t0 and after the end the plan rests.
TEST(GroManeuver, ContinuityBetweenSegments) {
  Eigen::Quaterniond t1, t2;
  const GroManeuverPlan plan = mixed_plan(t1, t2);
  const double eps = 1e-7;
  for (double b : plan.breakpoints()) {
    const sim::GroManeuverState m = plan.at(b - eps), p = plan.at(b + eps);
    EXPECT_LT(quat_angle(m.q_ib, p.q_ib), 2 * eps * 0.5 * kDeg + 1e-13) << b;
    EXPECT_LT((m.theta_b - p.theta_b).norm(), 2 * eps * 0.5 * kDeg + 1e-13) << b;
  }
  const sim::GroManeuverPlan::Resolved& cst = plan.segment(4);
  ASSERT_EQ(cst.profile.law, GroSlewLaw::kConstantRate);
  for (std::size_t i = 0; i < plan.size(); ++i) {
    const sim::GroManeuverPlan::Resolved& r = plan.segment(i);
    const double jump_start = (plan.at(r.t_start_s + eps).omega_b - plan.at(r.t_start_s - eps).omega_b).norm();
    const double jump_end = (plan.at(r.t_end_s + eps).omega_b - plan.at(r.t_end_s - eps).omega_b).norm();
    if (i == 4) {
      EXPECT_NEAR(jump_start, cst.profile.angle_rad / 50.0, 1e-12);
      EXPECT_NEAR(jump_end, cst.profile.angle_rad / 50.0, 1e-12);
    } else if (i != 3 && i != 5) {  // neighbours of the constant-rate slew see its step
      EXPECT_LT(jump_start, 2 * eps * 1e-3 + 1e-15) << i;
      EXPECT_LT(jump_end, 2 * eps * 1e-3 + 1e-15) << i;
    }
  }
  // holds
  const sim::GroManeuverState h0 = plan.at(7.0), h1 = plan.at(24.0);
  EXPECT_EQ(h0.omega_b.norm(), 0.0);
  EXPECT_LT(quat_angle(h0.q_ib, h1.q_ib), 1e-15);
  EXPECT_EQ(plan.at(0.0).segment, -1);
  EXPECT_EQ(plan.at(plan.end_time() + 100.0).segment, static_cast<int>(plan.size()));
  EXPECT_EQ(plan.at(plan.end_time() + 100.0).omega_b.norm(), 0.0);
  // the sine slew's rate is about -(1,1,1)/sqrt3 with peak 2 Theta / T
  const sim::GroManeuverPlan::Resolved& sn = plan.segment(3);
  EXPECT_LT((sn.axis_b + Eigen::Vector3d(1, 1, 1).normalized()).norm(), 1e-15);
  const double mid = 0.5 * (sn.t_start_s + sn.t_end_s);
  EXPECT_NEAR(plan.at(mid).omega_b.norm(), 2 * 20 * kDeg / sn.profile.duration_s, 1e-15);
}

// GRO-2.2.6-R1 (2-41): the seed's literal sampling, q_k = (Delta q)^k * q_0 every Delta t = 120 s, equals the closed
// form q_0 (x) (e sin(w t/2), cos(w t/2)) with w = Theta / T; the angle from q_0 grows linearly at w about a fixed
// axis; the final partial step lands on q_n at t_e; the plan's constant-rate slew passes through the same samples.
TEST(GroManeuver, SeedConstantRateSampling) {
  const Eigen::Quaterniond q0(Eigen::AngleAxisd(2.0, Eigen::Vector3d(0.1, -0.7, 0.2).normalized()));
  const Eigen::Vector3d e = Eigen::Vector3d(-1, 0.3, 0.8).normalized();
  const double th = 100 * kDeg, ts = 50.0, te = 1050.0, w = th / (te - ts);
  const Eigen::Quaterniond qn = q0 * Eigen::Quaterniond(Eigen::AngleAxisd(th, e));
  const auto samples = sim::gro_seed_maneuver_samples(q0, qn, ts, te);
  ASSERT_EQ(samples.size(), 10u);  // t_s, 8 steps of 120 s (170 .. 1010), t_e
  EXPECT_EQ(samples[1].first, 170.0);
  EXPECT_EQ(samples.back().first, 1050.0);
  EXPECT_LT(quat_angle(samples.back().second, qn), 1e-15);
  const GroManeuverPlan plan(ts, q0,
                             {GroManeuverSegment::slew_to(qn, GroSlewLaw::kConstantRate, te - ts,
                                                          GroSlewLimits{1.0, 1.0})});
  for (std::size_t k = 0; k + 1 < samples.size(); ++k) {
    const double t = samples[k].first;
    const Eigen::Quaterniond closed = q0 * Eigen::Quaterniond(Eigen::AngleAxisd(w * (t - ts), e));
    EXPECT_LT(quat_angle(samples[k].second, closed), 1e-14) << k;
    EXPECT_NEAR(quat_angle(samples[k].second, q0), w * (t - ts), 1e-14) << k;
    EXPECT_LT(quat_angle(plan.at(t).q_ib, closed), 1e-14) << k;
    if (k > 0) {
      EXPECT_LT((plan.at(t).omega_b - w * e).norm(), 1e-16);
    }
  }
  EXPECT_THROW(sim::gro_seed_maneuver_samples(q0, qn, 10.0, 10.0), std::invalid_argument);
}

// GRO-2.2.6-R1: invalid inputs are refused: negative hold, zero axis, a duration the limits cannot meet, zero limits,
// the long way of no rotation.
TEST(GroManeuver, InvalidInputsThrow) {
  const Eigen::Quaterniond q0 = Eigen::Quaterniond::Identity();
  EXPECT_THROW(GroManeuverPlan(0.0, q0, {GroManeuverSegment::hold(-1.0)}), std::invalid_argument);
  EXPECT_THROW(GroManeuverPlan(0.0, q0, {GroManeuverSegment::slew_about(Eigen::Vector3d::Zero(), 0.1)}),
               std::invalid_argument);
  EXPECT_THROW(GroManeuverPlan(0.0, q0,
                               {GroManeuverSegment::slew_about(Eigen::Vector3d::UnitX(), 1.0,
                                                               GroSlewLaw::kSineSquared, 10.0)}),
               std::invalid_argument);
  EXPECT_THROW(GroManeuverPlan(0.0, q0,
                               {GroManeuverSegment::slew_about(Eigen::Vector3d::UnitX(), 1.0,
                                                               GroSlewLaw::kTrapezoid, 0.0, GroSlewLimits{0.0, 1.0})}),
               std::invalid_argument);
  EXPECT_THROW(GroManeuverPlan(0.0, q0,
                               {GroManeuverSegment::slew_to(q0, GroSlewLaw::kTrapezoid, 0.0, GroSlewLimits{}, true)}),
               std::invalid_argument);
  EXPECT_THROW(GroManeuverPlan(0.0, q0,
                               {GroManeuverSegment::slew_about(Eigen::Vector3d::UnitX(), 1.0,
                                                               GroSlewLaw::kConstantRate, 1.0)}),
               std::invalid_argument);  // 1 rad/s > 0.1 deg/s
  // a zero slew is a hold of its duration
  const GroManeuverPlan p(0.0, q0, {GroManeuverSegment::slew_to(q0, GroSlewLaw::kTrapezoid, 30.0)});
  EXPECT_NEAR(p.end_time(), 30.0, 1e-15);
  EXPECT_EQ(p.at(10.0).omega_b.norm(), 0.0);
}
