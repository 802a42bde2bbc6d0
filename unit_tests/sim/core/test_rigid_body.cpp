// Unit tests: sim/core/rigid_body (rigid-body RK4).
// Expected values come from published reference vectors, closed-form solutions or hand calculation.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <cstdint>
#include <vector>

#include "core/attitude.hpp"
#include "core/rigid_body.hpp"

namespace {

constexpr double kPi = 3.14159265358979323846;

using sim::RigidBody;
using sim::RigidBodyState;

// ----------------------------------------------------------------------------------------------- rigid body

Eigen::Matrix3d diag3(double a, double b, double c) { return Eigen::Vector3d(a, b, c).asDiagonal(); }

TEST(SimRigidBody, ConstantRateKinematicsMatchesClosedForm) {
  // Spherical inertia -> omega constant. Closed form q(t) = q0 (x) exp(omega t); with q0 = I and omega = w Z,
  // the body X axis in inertial is (cos wt, sin wt, 0).
  const double w = 1.5708;  // 15 rpm
  const Eigen::Vector3d omega(0.0, 0.0, w);
  RigidBody rb(diag3(50, 50, 50), RigidBodyState{Eigen::Quaterniond::Identity(), omega});
  const double dt = 0.01;
  const int n = 10000;  // 100 s
  for (int i = 0; i < n; ++i) {
    rb.step(dt, Eigen::Vector3d::Zero());
  }
  const double t = n * dt;
  const Eigen::Vector3d x_i = rb.state().q_ib * Eigen::Vector3d::UnitX();
  EXPECT_NEAR(x_i.x(), std::cos(w * t), 1e-8);
  EXPECT_NEAR(x_i.y(), std::sin(w * t), 1e-8);
  EXPECT_NEAR(x_i.z(), 0.0, 1e-12);

  // General axis and non-identity q0 (body-rate convention: q(t) = q0 (x) exp(omega t)).
  const Eigen::Vector3d omega2(0.4, -0.9, 1.2);
  const Eigen::Quaterniond q0 = sim::quat_exp(Eigen::Vector3d(0.2, 0.5, -1.0));
  RigidBody rb2(diag3(50, 50, 50), RigidBodyState{q0, omega2});
  for (int i = 0; i < n; ++i) {
    rb2.step(dt, Eigen::Vector3d::Zero());
  }
  const Eigen::Quaterniond q_ref = q0 * sim::quat_exp(omega2 * t);
  // RK4 phase error ~ N (|w| dt/2)^5 / 120 * 2 = 10000 * (0.00809)^5/60 = 5.8e-9 rad.
  EXPECT_LT(sim::quat_angle_between(rb2.state().q_ib, q_ref), 3e-8);
  EXPECT_NEAR(rb2.state().q_ib.norm(), 1.0, 1e-15);
  EXPECT_NEAR((rb2.state().omega_b - omega2).norm(), 0.0, 1e-15);
}

// Torque-free axisymmetric body (I_t, I_t, I_z), closed form:
//   omega_z = const, (omega_x + i omega_y)(t) = (omega_x0 + i omega_y0) e^{i lambda t}, lambda = (I_z - I_t)/I_t w_z
//   q(t) = q0 (x) exp(Omega_p t h_hat_b0) (x) exp(-lambda t Z),  Omega_p = |H| / I_t.
struct AxisymmetricCase {
  double it = 95.0;   // P-08
  double iz = 100.0;  // P-08
  Eigen::Vector3d w0{0.05, 0.03, 1.5708};
  Eigen::Quaterniond q0 = sim::quat_exp(Eigen::Vector3d(0.3, -0.2, 0.9));

  double lambda() const { return (iz - it) / it * w0.z(); }
  Eigen::Vector3d omega(double t) const {
    const double c = std::cos(lambda() * t);
    const double s = std::sin(lambda() * t);
    return {c * w0.x() - s * w0.y(), s * w0.x() + c * w0.y(), w0.z()};
  }
  Eigen::Quaterniond q(double t) const {
    const Eigen::Vector3d h0(it * w0.x(), it * w0.y(), iz * w0.z());
    const double omega_p = h0.norm() / it;
    return q0 * sim::quat_exp(omega_p * t * h0.normalized()) * sim::quat_exp(Eigen::Vector3d(0, 0, -lambda() * t));
  }
};

TEST(SimRigidBody, TorqueFreeAxisymmetricMatchesClosedForm) {  // HESSI-3.1-R1 (major-axis spinner at 15 rpm)
  const AxisymmetricCase c;
  RigidBody rb(diag3(c.it, c.it, c.iz), RigidBodyState{c.q0, c.w0});
  const double dt = 1.0 / 32.0;  // 8 Hz tick with 4 RK4 substeps (the operational step)
  const int n = 600 * 32;
  for (int i = 0; i < n; ++i) {
    rb.step(dt, Eigen::Vector3d::Zero());
  }
  const double t = 600.0;
  EXPECT_NEAR(rb.state().omega_b.z(), c.w0.z(), 1e-13);
  EXPECT_NEAR((rb.state().omega_b - c.omega(t)).norm(), 0.0, 1e-11);
  // Transverse rate rotates at lambda = 5/95 * 1.5708 = 0.082674 rad/s: check the phase directly.
  const double phase = std::atan2(rb.state().omega_b.y(), rb.state().omega_b.x()) -
                       std::atan2(c.w0.y(), c.w0.x());
  EXPECT_NEAR(std::remainder(phase - c.lambda() * t, 2 * kPi), 0.0, 1e-10);
  // Attitude: RK4 phase error ~ N (Omega_p dt / 2)^5 / 60 = 19200 * (0.0258)^5 / 60 = 3.6e-6 rad.
  EXPECT_LT(sim::quat_angle_between(rb.state().q_ib, c.q(t)), 1e-5);
}

TEST(SimRigidBody, TorqueFreeConservesEnergyAndInertialMomentumOver6000s) {
  const AxisymmetricCase c;
  RigidBody rb(diag3(c.it, c.it, c.iz), RigidBodyState{c.q0, c.w0});
  const Eigen::Vector3d h0 = rb.angular_momentum_inertial();
  const double e0 = rb.kinetic_energy();
  // Hand values: E = 1/2 (95 (0.05^2 + 0.03^2) + 100 * 1.5708^2) = 123.53 J; |H| = |(4.75, 2.85, 157.08)|.
  EXPECT_NEAR(e0, 0.5 * (95.0 * (0.0025 + 0.0009) + 100.0 * 1.5708 * 1.5708), 1e-12);
  EXPECT_NEAR(h0.norm(), std::sqrt(4.75 * 4.75 + 2.85 * 2.85 + 157.08 * 157.08), 1e-12);
  // dt = 1/32 s (8 Hz tick, 4 RK4 substeps), callback form.
  rb.propagate(0.0, 6000.0, 6000 * 32, sim::TorqueFunction([](double, const RigidBodyState&) -> Eigen::Vector3d {
                 return Eigen::Vector3d::Zero();
               }));
  EXPECT_LT((rb.angular_momentum_inertial() - h0).norm() / h0.norm(), 1e-9);
  EXPECT_LT(std::abs(rb.kinetic_energy() - e0) / e0, 1e-9);
  EXPECT_NEAR(rb.state().omega_b.z(), c.w0.z(), 1e-12);
  EXPECT_NEAR((rb.state().omega_b - c.omega(6000.0)).norm(), 0.0, 1e-10);
}

TEST(SimRigidBody, Rk4IsFourthOrderAgainstClosedForm) {
  const AxisymmetricCase c;
  const double t_end = 200.0;
  double err[3];
  const double steps[3] = {0.2, 0.1, 0.05};
  for (int k = 0; k < 3; ++k) {
    RigidBody rb(diag3(c.it, c.it, c.iz), RigidBodyState{c.q0, c.w0});
    const int n = static_cast<int>(std::lround(t_end / steps[k]));
    rb.propagate(t_end, n, Eigen::Vector3d::Zero());
    err[k] = sim::quat_angle_between(rb.state().q_ib, c.q(t_end));
  }
  EXPECT_NEAR(err[0] / err[1], 16.0, 1.0);
  EXPECT_NEAR(err[1] / err[2], 16.0, 1.0);
}

TEST(SimRigidBody, Rk4IsFourthOrderSelfConvergenceTriaxialWithTorque) {
  // Full (non-diagonal) inertia and a time-varying torque callback: Richardson ratio
  // |x_h - x_h/2| / |x_h/2 - x_h/4| -> 2^4 = 16.
  Eigen::Matrix3d inertia;
  inertia << 95.0, 1.2, -0.8, 1.2, 97.0, 0.5, -0.8, 0.5, 100.0;
  const RigidBodyState x0{sim::quat_exp(Eigen::Vector3d(0.1, 0.2, 0.3)), Eigen::Vector3d(0.1, -0.05, 1.5)};
  const sim::TorqueFunction torque = [](double t, const RigidBodyState& x) -> Eigen::Vector3d {
    return Eigen::Vector3d(1e-2 * std::sin(0.3 * t), 1e-2 * std::cos(0.2 * t), 5e-3) - 0.01 * x.omega_b;
  };
  const double t_end = 100.0;
  RigidBodyState r[3];
  const int n[3] = {400, 800, 1600};
  for (int k = 0; k < 3; ++k) {
    RigidBody rb(inertia, x0);
    rb.propagate(0.0, t_end, n[k], torque);
    r[k] = rb.state();
  }
  const double dq01 = sim::quat_angle_between(r[0].q_ib, r[1].q_ib);
  const double dq12 = sim::quat_angle_between(r[1].q_ib, r[2].q_ib);
  const double dw01 = (r[0].omega_b - r[1].omega_b).norm();
  const double dw12 = (r[1].omega_b - r[2].omega_b).norm();
  EXPECT_NEAR(dq01 / dq12, 16.0, 1.5);
  EXPECT_NEAR(dw01 / dw12, 16.0, 1.5);
}

TEST(SimRigidBody, TorqueCallbackSeesStageTimes) {
  // Spin-axis torque T_z = T0 cos(nu t) on a body with no transverse rate:
  // omega_z(t) = w0 + T0 sin(nu t) / (nu I_z), exact; RK4 with stage times gives O(dt^4) error.
  const double iz = 100.0;
  const double t0 = 0.02;
  const double nu = 0.5;
  RigidBody rb(diag3(95, 95, iz), RigidBodyState{Eigen::Quaterniond::Identity(), Eigen::Vector3d(0, 0, 1.0)});
  const sim::TorqueFunction torque = [&](double t, const RigidBodyState&) -> Eigen::Vector3d {
    return Eigen::Vector3d(0.0, 0.0, t0 * std::cos(nu * t));
  };
  rb.propagate(0.0, 50.0, 1600, torque);
  EXPECT_NEAR(rb.state().omega_b.z(), 1.0 + t0 * std::sin(nu * 50.0) / (nu * iz), 1e-12);
  // Held constant torque: omega_z = w0 + T t / I_z exactly (RK4 is exact for a linear rate).
  RigidBody rb2(diag3(95, 95, iz), RigidBodyState{Eigen::Quaterniond::Identity(), Eigen::Vector3d(0, 0, 1.0)});
  for (int i = 0; i < 800; ++i) {
    rb2.step(0.125, Eigen::Vector3d(0, 0, 1e-3));
  }
  EXPECT_NEAR(rb2.state().omega_b.z(), 1.0 + 1e-3 * 100.0 / iz, 1e-13);
}

TEST(SimRigidBody, EulerEquationHandValue) {
  // I = diag(1, 2, 3), w = (1, 1, 1), T = 0: w x I w = (1,1,1) x (1,2,3) = (1, -2, 1);
  // w_dot = -I^-1 (1, -2, 1) = (-1, 1, -1/3).
  RigidBody rb(diag3(1, 2, 3));
  const Eigen::Vector3d wd = rb.omega_dot(Eigen::Vector3d(1, 1, 1), Eigen::Vector3d::Zero());
  EXPECT_NEAR(wd.x(), -1.0, 1e-15);
  EXPECT_NEAR(wd.y(), 1.0, 1e-15);
  EXPECT_NEAR(wd.z(), -1.0 / 3.0, 1e-15);
}

TEST(SimRigidBody, RejectsBadInertia) {
  EXPECT_THROW(RigidBody(diag3(1, -2, 3)), std::invalid_argument);
  Eigen::Matrix3d asym = diag3(1, 2, 3);
  asym(0, 1) = 0.5;
  EXPECT_THROW(RigidBody{asym}, std::invalid_argument);
  RigidBody rb(diag3(1, 2, 3));
  EXPECT_THROW(rb.propagate(1.0, 0, Eigen::Vector3d::Zero()), std::invalid_argument);
}

}  // namespace
