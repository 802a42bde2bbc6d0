// Rigid-body attitude truth model: Euler's equations plus quaternion kinematics, fixed-step RK4.
//
// Seed/spec: HESSI digest §7 "Dynamics" (I w_dot = -w x I w + T_TQR + T_gg; q_dot = 1/2 q (x) (0, w); RK4 at
// <= h/2, h = 0.125 s) and GRO truth-model rigid-body part (seed 000 Sec 4; wheels are added by the GRO work).
//
// Frames and units: q_ib maps body to inertial (v_I = q_ib * v_B, see core/attitude.hpp); omega_b in rad/s in the
// body frame; inertia in kg m^2 about the centre of mass in body axes (full symmetric 3x3, products allowed);
// torque in N m in body axes; time in s.
//
// Integration: classic 4-stage RK4 on the 7-vector (q as 4 coefficients, omega), the torque callback evaluated at
// the stage times t, t+dt/2, t+dt/2, t+dt (or a value held over the step, the zero-order hold used for actuators
// in lockstep), then the quaternion is renormalised. The inertia is treated as constant over a step (slow IAD
// changes are applied between steps with set_inertia(); the dI/dt term is neglected).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <functional>

namespace sim {

struct RigidBodyState {
  Eigen::Quaterniond q_ib = Eigen::Quaterniond::Identity();  ///< body -> inertial, unit
  Eigen::Vector3d omega_b = Eigen::Vector3d::Zero();         ///< rad/s, body frame
};

/// External torque (N m, body frame) as a function of time (s) and state.
using TorqueFunction = std::function<Eigen::Vector3d(double t, const RigidBodyState& x)>;

class RigidBody {
 public:
  /// `inertia_b` must be symmetric positive definite (throws std::invalid_argument otherwise).
  explicit RigidBody(const Eigen::Matrix3d& inertia_b, const RigidBodyState& x0 = RigidBodyState{});

  void set_inertia(const Eigen::Matrix3d& inertia_b);
  const Eigen::Matrix3d& inertia() const { return inertia_; }
  const Eigen::Matrix3d& inertia_inverse() const { return inertia_inv_; }

  const RigidBodyState& state() const { return state_; }
  void set_state(const RigidBodyState& x);

  /// Euler's equations: omega_dot = I^-1 (T - omega x I omega), rad/s^2.
  Eigen::Vector3d omega_dot(const Eigen::Vector3d& omega_b, const Eigen::Vector3d& torque_b) const;

  /// One RK4 step from state x at time t with the torque callback; pure (does not touch the stored state).
  RigidBodyState rk4_step(const RigidBodyState& x, double t, double dt, const TorqueFunction& torque_b) const;
  /// One RK4 step with the torque held constant over the step; pure.
  RigidBodyState rk4_step(const RigidBodyState& x, double dt, const Eigen::Vector3d& torque_b) const;

  /// Advance the stored state by one RK4 step.
  void step(double dt, const Eigen::Vector3d& torque_b);
  void step(double t, double dt, const TorqueFunction& torque_b);

  /// Advance the stored state by `duration` s in `substeps` equal RK4 steps (substeps >= 1), torque held.
  void propagate(double duration, int substeps, const Eigen::Vector3d& torque_b);
  /// Advance the stored state over [t0, t0 + duration] in `substeps` equal RK4 steps, torque from the callback.
  void propagate(double t0, double duration, int substeps, const TorqueFunction& torque_b);

  /// Rotational kinetic energy 1/2 w^T I w (J).
  double kinetic_energy(const RigidBodyState& x) const;
  double kinetic_energy() const { return kinetic_energy(state_); }
  /// Angular momentum I w in body axes (N m s).
  Eigen::Vector3d angular_momentum_body(const RigidBodyState& x) const;
  Eigen::Vector3d angular_momentum_body() const { return angular_momentum_body(state_); }
  /// Angular momentum in inertial axes, q_ib * (I w) (N m s); constant when torque-free.
  Eigen::Vector3d angular_momentum_inertial(const RigidBodyState& x) const;
  Eigen::Vector3d angular_momentum_inertial() const { return angular_momentum_inertial(state_); }

 private:
  template <typename TorqueAt>
  RigidBodyState rk4(const RigidBodyState& x, double t, double dt, TorqueAt&& torque_at) const;

  Eigen::Matrix3d inertia_;
  Eigen::Matrix3d inertia_inv_;
  RigidBodyState state_;
};

}  // namespace sim
