// Unit tests: GRO equations of motion (seed 000 Sec 4.2.1.6), sim/gro/gro_dynamics, integrated by the AMB.
// Suites GroAmbEom and the GroAmbIntegrator checks of the gyrostat's invariants.
// Expected values come from closed-form solutions, physical invariants, the seed's rational coefficients, operator
// series computed here independently, or hand calculation - never from the code under test.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <cstdio>
#include <vector>

#include "core/amb.hpp"
#include "core/attitude.hpp"
#include "gro/gro_dynamics.hpp"
#include "sim/core/attitude_testutil.hpp"

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;

using sim::AmbConfig;
using sim::AmbIntegrator;
using sim::GroAttitudeState;
using sim::GroDynamics;
using Eigen::Matrix3d;
using Eigen::Quaterniond;
using Eigen::Vector3d;
using Eigen::Vector4d;
using Eigen::VectorXd;

using attitude_testutil::att_err;

double rel(const Vector3d& a, const Vector3d& b) { return (a - b).norm() / b.norm(); }

Matrix3d test_inertia() {
  Matrix3d i;
  i << 1000.0, 30.0, -20.0,  //
      30.0, 1500.0, 15.0,    //
      -20.0, 15.0, 2000.0;
  return i;
}

// ===================================================================================================== EOM

// GRO-4.2.1.6-R1, GRO-4.2.1.6-R2 (V-EOM-5): [Omega] of (4-36) gives the same q_dot as the Hamilton kinematics of
// core/attitude.hpp (1/2 q (x) (0, w)), and the seed's inertial->body matrix A(q) (Wertz) equals R_ib^T for the
// same four numbers, so X1..X4 = q_ib.coeffs().
TEST(GroAmbEom, SeedQuaternionIsProjectQuaternion) {
  const Quaterniond q = Quaterniond(Eigen::AngleAxisd(1.1, Vector3d(0.2, -0.7, 0.4).normalized()));
  const Vector3d w(0.013, -0.021, 0.034);
  const Vector4d seed = 0.5 * sim::gro_omega_matrix(w) * q.coeffs();
  EXPECT_LT((seed - sim::quat_derivative(q, w)).norm(), 1e-17);
  const Vector3d e = q.vec();
  const double q4 = q.w();
  const Matrix3d a_wertz = (q4 * q4 - e.squaredNorm()) * Matrix3d::Identity() + 2.0 * e * e.transpose() -
                           2.0 * q4 * sim::skew(e);
  EXPECT_LT((a_wertz - q.toRotationMatrix().transpose()).norm(), 1e-15);
  // Pack order (4-29).
  GroAttitudeState s;
  s.q_ib = q;
  s.L_total_b = Vector3d(1, 2, 3);
  s.L_wheel = Vector4d(4, 5, 6, 7);
  const VectorXd x = sim::gro_pack(s);
  ASSERT_EQ(x.size(), 11);
  EXPECT_EQ(x[0], q.x());
  EXPECT_EQ(x[3], q.w());
  EXPECT_EQ(x[4], 1.0);
  EXPECT_EQ(x[10], 7.0);
  const GroAttitudeState u = sim::gro_unpack(x);
  EXPECT_EQ(u.L_wheel, s.L_wheel);
  EXPECT_LT(att_err(u.q_ib, q), 1e-15);
}

// GRO-4.2.1.6-R5: wheel axes reproduce the seed's body-momentum equations (Sec 5.2.4.4: H_X = (h1+h2+h3+h4) cb,
// H_Y = [(h4-h1) ca + (h2-h3) sa] sb, H_Z = [(h1-h4) sa + (h2-h3) ca] sb; alpha 45, beta 61 deg).
TEST(GroAmbEom, PyramidMatchesSeedMomentumEquations) {
  const GroDynamics dyn(Matrix3d::Identity() * 1000.0);
  const double ca = std::cos(45 * kDeg), sa = std::sin(45 * kDeg), cb = std::cos(61 * kDeg), sb = std::sin(61 * kDeg);
  const Vector4d h(3.0, -7.0, 11.0, 2.5);
  const Vector3d expect((h[0] + h[1] + h[2] + h[3]) * cb, ((h[3] - h[0]) * ca + (h[1] - h[2]) * sa) * sb,
                        ((h[0] - h[3]) * sa + (h[1] - h[2]) * ca) * sb);
  EXPECT_LT((dyn.wheel_matrix() * h - expect).norm(), 1e-13);
  EXPECT_LT((dyn.wheel_matrix() * Vector4d(1, -1, -1, 1)).norm(), 1e-15);  // null vector
  EXPECT_NEAR(dyn.wheel_matrix()(0, 0), 0.48481, 5e-6);                    // CCBETA of Table 6-3
  EXPECT_NEAR(dyn.wheels().inertia_kgm2[0], 0.848035, 1e-6);                 // 0.62547892 slug ft^2
}

// GRO-4.2.1.6-R3..R5, GRO-4.2.1.6-R7 (V-EOM-3): constant motor torque N on wheel 1 only, body initially at rest
// with L_mw1 = L0 (so L_T = L0 w1), spherical inertia I: L_mw1 = L0 + N t, the other wheels constant, L_T constant
// (internal torque; L_T x w = 0 since w || w1), L_B = -N t w1, w = -N t w1 / I, attitude q0 (x) q(w1, -N t^2/(2I)).
TEST(GroAmbEom, WheelTorqueIsInternal) {
  const double inertia = 1500.0;
  GroDynamics dyn(Matrix3d::Identity() * inertia);
  const double n1 = 0.2;
  const double l0 = 50.0;
  dyn.set_wheel_torques(Vector4d(n1, 0.0, 0.0, 0.0));
  GroAttitudeState s0;
  s0.q_ib = Quaterniond(Eigen::AngleAxisd(0.3, Vector3d(1.0, 1.0, 0.0).normalized()));
  s0.L_wheel = Vector4d(l0, 0.0, 0.0, 0.0);
  const Vector3d w1 = dyn.wheel_matrix().col(0);
  s0.L_total_b = l0 * w1;
  AmbConfig c;
  c.rel_tol = 1e-13;
  c.abs_tol = 1e-13;
  AmbIntegrator amb(dyn.ode(), c);
  amb.restart(0.0, sim::gro_pack(s0));
  const double t = 30.0;
  const GroAttitudeState s = sim::gro_unpack(amb.integrate_to(t));
  EXPECT_NEAR(s.L_wheel[0], l0 + n1 * t, 1e-12 * l0);
  EXPECT_EQ(s.L_wheel.tail<3>(), s0.L_wheel.tail<3>());
  EXPECT_LT((s.L_total_b - s0.L_total_b).norm(), 1e-12 * l0);
  EXPECT_LT((s.L_total_b - dyn.internal_momentum(t, s.L_wheel) - (-n1 * t) * w1).norm(), 1e-12 * l0);
  const Vector3d w = dyn.body_rate(t, s);
  EXPECT_LT((w - (-n1 * t / inertia) * w1).norm(), 1e-14);
  const Quaterniond q_exact = s0.q_ib * sim::quat_from_axis_angle(w1, -n1 * t * t / (2.0 * inertia));
  EXPECT_LT(att_err(s.q_ib, q_exact), 1e-11);
  // Seed 4.2.1.6: wheel speed L_mw / I_mw; relative to the body it is that minus w1 . w.
  EXPECT_DOUBLE_EQ(dyn.wheel_speeds(s)[0], s.L_wheel[0] / sim::kGroWheelInertia);
  EXPECT_NEAR(dyn.wheel_speeds_relative(t, s)[0], s.L_wheel[0] / sim::kGroWheelInertia + n1 * t / inertia, 1e-12);
}

// GRO-4.2.1.6-R2 (V-EOM-2): pure spin about body z: q(t) = (0, 0, sin(w t/2), cos(w t/2)).
TEST(GroAmbEom, PureSpinAboutZ) {
  const Matrix3d inertia = Vector3d(1000.0, 1500.0, 2000.0).asDiagonal();
  GroDynamics dyn(inertia);
  const double wz = 0.05;
  GroAttitudeState s0;
  s0.L_total_b = Vector3d(0.0, 0.0, 2000.0 * wz);
  AmbConfig c;
  c.rel_tol = 1e-13;
  c.abs_tol = 1e-13;
  AmbIntegrator amb(dyn.ode(), c);
  amb.restart(0.0, sim::gro_pack(s0));
  const double t = 500.0;
  const VectorXd x = amb.integrate_to(t);
  EXPECT_NEAR(x[0], 0.0, 1e-15);
  EXPECT_NEAR(x[1], 0.0, 1e-15);
  EXPECT_NEAR(x[2], std::sin(wz * t / 2.0), 1e-10);
  EXPECT_NEAR(x[3], std::cos(wz * t / 2.0), 1e-10);
  EXPECT_LT((dyn.body_rate(t, x) - Vector3d(0, 0, wz)).norm(), 1e-15);
}

// GRO-4.2.1.6-R5: the total-momentum form needs no dI/dt term: with a time-varying inertia hook (torque free) the
// inertial momentum stays constant while the body rate follows w = I(t)^-1 L_B.
TEST(GroAmbEom, TimeVaryingInertiaKeepsTotalMomentum) {
  GroDynamics dyn(test_inertia());
  dyn.set_inertia_function([](double t) {
    Matrix3d m = test_inertia();
    m(1, 1) += 200.0 * std::sin(0.01 * t);  // e.g. an articulating array
    return m;
  });
  GroAttitudeState s0;
  s0.L_total_b = test_inertia() * Vector3d(0.01, 0.02, -0.01);
  AmbConfig c;
  c.rel_tol = 1e-13;
  c.abs_tol = 1e-13;
  AmbIntegrator amb(dyn.ode(), c);
  amb.restart(0.0, sim::gro_pack(s0));
  const GroAttitudeState s = sim::gro_unpack(amb.integrate_to(300.0));
  EXPECT_LT(rel(GroDynamics::momentum_inertial(s), GroDynamics::momentum_inertial(s0)), 1e-10);
  Matrix3d i300 = test_inertia();
  i300(1, 1) += 200.0 * std::sin(3.0);
  EXPECT_LT((dyn.body_rate(300.0, s) - i300.inverse() * s.L_total_b).norm(), 1e-15);
}

// GRO-4.1.1-R5, GRO-4.2.1.6-R3: the external-torque hook receives a normalised quaternion and adds to the held
// torque; the kinetic energy rate equals w . N_e + sum N_i * (relative wheel speed i).
TEST(GroAmbEom, TorqueHooksAndPowerBalance) {
  GroDynamics dyn(test_inertia());
  double seen_norm = 0.0;
  dyn.set_external_torque(Vector3d(0.01, 0.0, 0.0));
  dyn.set_external_torque_function([&](double, const GroAttitudeState& x) {
    seen_norm = x.q_ib.norm();
    return Vector3d(0.0, -0.02, 0.005);
  });
  dyn.set_wheel_torques(Vector4d(0.1, -0.05, 0.02, 0.0));
  GroAttitudeState s;
  s.q_ib.coeffs() = Vector4d(0.2, 0.4, -0.1, 0.9) * 1.001;  // slightly off unit
  s.L_wheel = Vector4d(30, -20, 10, 5);
  s.L_total_b = test_inertia() * Vector3d(0.01, -0.02, 0.03) + dyn.wheel_matrix() * s.L_wheel;
  const VectorXd x = sim::gro_pack(s);
  const VectorXd d = dyn.derivative(0.0, x);
  EXPECT_NEAR(seen_norm, 1.0, 1e-15);
  const Vector3d w = dyn.body_rate(0.0, sim::gro_unpack(x, false));
  const Vector3d ne(0.01, -0.02, 0.005);
  EXPECT_LT((d.segment<3>(4) - (ne + s.L_total_b.cross(w))).norm(), 1e-15);
  // Energy rate by central finite difference of the state along d (independent of the analytic form).
  const double eps = 1e-3;
  const double e_plus = dyn.kinetic_energy(0.0, sim::gro_unpack(x + eps * d, false));
  const double e_minus = dyn.kinetic_energy(0.0, sim::gro_unpack(x - eps * d, false));
  const Vector4d rel_speed = dyn.wheel_speeds_relative(0.0, sim::gro_unpack(x, false));
  const double power = w.dot(ne) + Vector4d(0.1, -0.05, 0.02, 0.0).dot(rel_speed);
  EXPECT_NEAR((e_plus - e_minus) / (2 * eps), power, 1e-9 * std::abs(power) + 1e-12);
}

// ================================================================================================ gyrostat

// GRO-4.2.1.6-R1..R5, GRO-4.1.1-R6: torque-free asymmetric body with products of inertia, tumbling, with constant
// wheel momenta, 6000 s at the variable step with the default tolerances: inertial momentum and kinetic energy
// conserved to 1e-9 relative; |q| drifts < 1e-9 without per-step renormalisation.
TEST(GroAmbIntegrator, TorqueFreeGyrostatConservesMomentumAndEnergy) {
  GroDynamics dyn(test_inertia());
  GroAttitudeState s0;
  s0.q_ib = Quaterniond(Eigen::AngleAxisd(0.7, Vector3d(1.0, -2.0, 0.5).normalized()));
  const Vector3d w0(0.02, -0.03, 0.015);  // rad/s: a tumble (1-2 deg/s)
  s0.L_wheel = Vector4d(10.0, -5.0, 8.0, 3.0);
  s0.L_total_b = test_inertia() * w0 + dyn.wheel_matrix() * s0.L_wheel;
  AmbIntegrator amb(dyn.ode(), AmbConfig{});  // defaults: H = 1 s, tolerances 1e-12
  amb.restart(0.0, sim::gro_pack(s0));
  const Vector3d H0 = GroDynamics::momentum_inertial(s0);
  const double E0 = dyn.body_kinetic_energy(0.0, s0);
  double max_dh = 0.0;
  double max_de = 0.0;
  for (int n = 0; n < 6000; ++n) {
    amb.advance_frame();
    if (n % 100 == 99) {
      const GroAttitudeState s = sim::gro_unpack(amb.y());
      max_dh = std::max(max_dh, rel(GroDynamics::momentum_inertial(s), H0));
      max_de = std::max(max_de, std::abs(dyn.body_kinetic_energy(amb.t(), s) - E0) / E0);
    }
  }
  const GroAttitudeState s = sim::gro_unpack(amb.y());
  const double evals_per_s = static_cast<double>(amb.counters().evaluations) / amb.t();
  std::printf("[GroAmb] gyrostat 6000 s: dH/H %.2e dE/E %.2e |q|-1 %.2e  K %d steps %llu halvings %llu doublings "
              "%llu evaluations/s %.2f\n",
              max_dh, max_de, sim::gro_quaternion_norm_error(amb.y()), amb.k(),
              static_cast<unsigned long long>(amb.counters().steps),
              static_cast<unsigned long long>(amb.counters().halvings),
              static_cast<unsigned long long>(amb.counters().doublings), evals_per_s);
  ::testing::Test::RecordProperty("gyrostat_evaluations_per_sim_second", std::to_string(evals_per_s));
  EXPECT_EQ(amb.t(), 6000.0);
  EXPECT_LT(max_dh, 1e-9);
  EXPECT_LT(max_de, 1e-9);
  EXPECT_LT(std::abs(sim::gro_quaternion_norm_error(amb.y())), 1e-9);  // no per-step renormalisation needed
  EXPECT_EQ(s.L_wheel, s0.L_wheel);                                     // no wheel torque: exactly constant
  EXPECT_NEAR(s.L_total_b.norm(), s0.L_total_b.norm(), 1e-9 * s0.L_total_b.norm());
}

// GRO-4.2.1.6-R2..R5: axisymmetric body (axis +X_B) with wheel momentum h along +X_B from four equal pyramid wheels:
// the transverse body rate rotates about +X_B at lambda = ((I_a - I_t) w_x + h)/I_t and the attitude is
// q(t) = q_H(|L| t/I_t) q0 q_x(-lambda t), q_H about the inertial momentum (closed form).
TEST(GroAmbIntegrator, AxisymmetricPrecessionMatchesClosedForm) {
  const double ia = 1200.0;
  const double it = 1800.0;
  const Matrix3d inertia = Vector3d(ia, it, it).asDiagonal();
  GroDynamics dyn(inertia);
  const double hw = 60.0;  // N m s along +X_B in total (lambda = 0.023 rad/s)
  GroAttitudeState s0;
  s0.q_ib = Quaterniond(Eigen::AngleAxisd(0.4, Vector3d(0.3, 1.0, -0.2).normalized()));
  s0.L_wheel = Vector4d::Constant(hw / (4.0 * std::cos(61.0 * kDeg)));
  const Vector3d w0(0.03, 0.01, -0.005);
  s0.L_total_b = inertia * w0 + Vector3d(hw, 0.0, 0.0);
  ASSERT_LT((dyn.wheel_matrix() * s0.L_wheel - Vector3d(hw, 0, 0)).norm(), 1e-12);

  AmbConfig c;
  c.rel_tol = 1e-13;
  c.abs_tol = 1e-13;
  AmbIntegrator amb(dyn.ode(), c);
  amb.restart(0.0, sim::gro_pack(s0));
  const double lambda = ((ia - it) * w0.x() + hw) / it;
  const Vector3d H_i = s0.q_ib * s0.L_total_b;
  const double wp = H_i.norm() / it;
  const double w_perp = std::hypot(w0.y(), w0.z());
  const double phi0 = std::atan2(w0.z(), w0.y());
  double max_w_err = 0.0;
  double max_att_err = 0.0;
  for (double t_out = 250.0; t_out <= 3000.0; t_out += 250.0) {
    const GroAttitudeState s = sim::gro_unpack(amb.integrate_to(t_out));
    const Vector3d w = dyn.body_rate(t_out, s);
    const Vector3d w_exact(w0.x(), w_perp * std::cos(lambda * t_out + phi0), w_perp * std::sin(lambda * t_out + phi0));
    max_w_err = std::max(max_w_err, (w - w_exact).norm());
    const Quaterniond q_exact = sim::quat_from_axis_angle(H_i, wp * t_out) * s0.q_ib *
                                sim::quat_from_axis_angle(Vector3d::UnitX(), -lambda * t_out);
    max_att_err = std::max(max_att_err, att_err(s.q_ib, q_exact));
  }
  std::printf("[GroAmb] axisymmetric 3000 s: max |w - w_exact| %.2e rad/s, attitude %.2e rad\n", max_w_err,
              max_att_err);
  EXPECT_LT(max_w_err, 1e-11);
  EXPECT_LT(max_att_err, 1e-9);
}

}  // namespace
