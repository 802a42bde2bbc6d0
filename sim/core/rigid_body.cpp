// Rigid-body truth model, RK4. See rigid_body.hpp.
#include "core/rigid_body.hpp"

#include <Eigen/Cholesky>
#include <stdexcept>

#include "core/attitude.hpp"

namespace sim {

namespace {

struct Deriv {
  Eigen::Vector4d dq;  // quaternion coefficients (x, y, z, w) per second
  Eigen::Vector3d dw;  // rad/s^2
};

inline Eigen::Quaterniond add_scaled(const Eigen::Quaterniond& q, const Eigen::Vector4d& dq, double h) {
  Eigen::Quaterniond r;
  r.coeffs() = q.coeffs() + h * dq;
  return r;
}

}  // namespace

RigidBody::RigidBody(const Eigen::Matrix3d& inertia_b, const RigidBodyState& x0) {
  set_inertia(inertia_b);
  set_state(x0);
}

void RigidBody::set_inertia(const Eigen::Matrix3d& inertia_b) {
  if (!inertia_b.allFinite() || (inertia_b - inertia_b.transpose()).cwiseAbs().maxCoeff() >
                                    1e-12 * inertia_b.cwiseAbs().maxCoeff()) {
    throw std::invalid_argument("RigidBody: inertia must be finite and symmetric");
  }
  const Eigen::LLT<Eigen::Matrix3d> llt(inertia_b);
  if (llt.info() != Eigen::Success) {
    throw std::invalid_argument("RigidBody: inertia must be positive definite");
  }
  inertia_ = inertia_b;
  inertia_inv_ = llt.solve(Eigen::Matrix3d::Identity());
}

void RigidBody::set_state(const RigidBodyState& x) {
  state_ = x;
  state_.q_ib.normalize();
}

Eigen::Vector3d RigidBody::omega_dot(const Eigen::Vector3d& omega_b, const Eigen::Vector3d& torque_b) const {
  return inertia_inv_ * (torque_b - omega_b.cross(inertia_ * omega_b));
}

template <typename TorqueAt>
RigidBodyState RigidBody::rk4(const RigidBodyState& x, double t, double dt, TorqueAt&& torque_at) const {
  const auto f = [&](double ts, const RigidBodyState& s) {
    return Deriv{quat_derivative(s.q_ib, s.omega_b), omega_dot(s.omega_b, torque_at(ts, s))};
  };
  const double h2 = 0.5 * dt;
  const Deriv k1 = f(t, x);
  const RigidBodyState x2{add_scaled(x.q_ib, k1.dq, h2), x.omega_b + h2 * k1.dw};
  const Deriv k2 = f(t + h2, x2);
  const RigidBodyState x3{add_scaled(x.q_ib, k2.dq, h2), x.omega_b + h2 * k2.dw};
  const Deriv k3 = f(t + h2, x3);
  const RigidBodyState x4{add_scaled(x.q_ib, k3.dq, dt), x.omega_b + dt * k3.dw};
  const Deriv k4 = f(t + dt, x4);
  const double w = dt / 6.0;
  RigidBodyState out;
  out.q_ib = add_scaled(x.q_ib, k1.dq + 2.0 * k2.dq + 2.0 * k3.dq + k4.dq, w);
  out.q_ib.normalize();
  out.omega_b = x.omega_b + w * (k1.dw + 2.0 * k2.dw + 2.0 * k3.dw + k4.dw);
  return out;
}

RigidBodyState RigidBody::rk4_step(const RigidBodyState& x, double t, double dt,
                                   const TorqueFunction& torque_b) const {
  return rk4(x, t, dt, [&](double ts, const RigidBodyState& s) { return torque_b(ts, s); });
}

RigidBodyState RigidBody::rk4_step(const RigidBodyState& x, double dt, const Eigen::Vector3d& torque_b) const {
  return rk4(x, 0.0, dt, [&](double, const RigidBodyState&) { return torque_b; });
}

void RigidBody::step(double dt, const Eigen::Vector3d& torque_b) { state_ = rk4_step(state_, dt, torque_b); }

void RigidBody::step(double t, double dt, const TorqueFunction& torque_b) {
  state_ = rk4_step(state_, t, dt, torque_b);
}

void RigidBody::propagate(double duration, int substeps, const Eigen::Vector3d& torque_b) {
  if (substeps < 1) {
    throw std::invalid_argument("RigidBody::propagate: substeps must be >= 1");
  }
  const double dt = duration / static_cast<double>(substeps);
  for (int i = 0; i < substeps; ++i) {
    state_ = rk4_step(state_, dt, torque_b);
  }
}

void RigidBody::propagate(double t0, double duration, int substeps, const TorqueFunction& torque_b) {
  if (substeps < 1) {
    throw std::invalid_argument("RigidBody::propagate: substeps must be >= 1");
  }
  const double dt = duration / static_cast<double>(substeps);
  for (int i = 0; i < substeps; ++i) {
    // t computed from the step index (not accumulated) so that times do not drift.
    state_ = rk4_step(state_, t0 + dt * static_cast<double>(i), dt, torque_b);
  }
}

double RigidBody::kinetic_energy(const RigidBodyState& x) const {
  return 0.5 * x.omega_b.dot(inertia_ * x.omega_b);
}

Eigen::Vector3d RigidBody::angular_momentum_body(const RigidBodyState& x) const { return inertia_ * x.omega_b; }

Eigen::Vector3d RigidBody::angular_momentum_inertial(const RigidBodyState& x) const {
  return x.q_ib * (inertia_ * x.omega_b);
}

}  // namespace sim
