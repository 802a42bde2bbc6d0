// GRO equations of motion (seed 000 Sec 4.2.1.6). See gro_dynamics.hpp.
#include "gro/gro_dynamics.hpp"

#include <Eigen/Cholesky>
#include <cmath>
#include <stdexcept>
#include <utility>

namespace sim {

namespace {

void check_inertia(const Eigen::Matrix3d& m) {
  if (!m.allFinite() || (m - m.transpose()).cwiseAbs().maxCoeff() > 1e-12 * m.cwiseAbs().maxCoeff()) {
    throw std::invalid_argument("GroDynamics: inertia must be finite and symmetric");
  }
  if (Eigen::LLT<Eigen::Matrix3d>(m).info() != Eigen::Success) {
    throw std::invalid_argument("GroDynamics: inertia must be positive definite");
  }
}

}  // namespace

GroWheelConfig gro_pyramid_wheels(double alpha_rad, double beta_rad, double inertia_kgm2) {
  const double ca = std::cos(alpha_rad);
  const double sa = std::sin(alpha_rad);
  const double cb = std::cos(beta_rad);
  const double sb = std::sin(beta_rad);
  GroWheelConfig w;
  // Columns of H = A h from H_X = (h1+h2+h3+h4) cb, H_Y = [(h4-h1) ca + (h2-h3) sa] sb,
  // H_Z = [(h1-h4) sa + (h2-h3) ca] sb.
  w.axes_b[0] = Eigen::Vector3d(cb, -ca * sb, sa * sb);
  w.axes_b[1] = Eigen::Vector3d(cb, sa * sb, ca * sb);
  w.axes_b[2] = Eigen::Vector3d(cb, -sa * sb, -ca * sb);
  w.axes_b[3] = Eigen::Vector3d(cb, ca * sb, -sa * sb);
  w.inertia_kgm2 = Eigen::Vector4d::Constant(inertia_kgm2);
  return w;
}

GroWheelConfig gro_default_wheels() {
  constexpr double kDeg = 3.14159265358979323846 / 180.0;
  return gro_pyramid_wheels(45.0 * kDeg, 61.0 * kDeg);
}

Eigen::VectorXd gro_pack(const GroAttitudeState& x) {
  Eigen::VectorXd v(kGroStateSize);
  v.segment<4>(0) = x.q_ib.coeffs();
  v.segment<3>(4) = x.L_total_b;
  v.segment<4>(7) = x.L_wheel;
  return v;
}

GroAttitudeState gro_unpack(const Eigen::VectorXd& v, bool normalize) {
  if (v.size() != kGroStateSize) {
    throw std::invalid_argument("gro_unpack: state must have 11 components");
  }
  GroAttitudeState x;
  x.q_ib.coeffs() = v.segment<4>(0);
  if (normalize) {
    x.q_ib.normalize();
  }
  x.L_total_b = v.segment<3>(4);
  x.L_wheel = v.segment<4>(7);
  return x;
}

double gro_quaternion_norm_error(const Eigen::VectorXd& v) { return v.segment<4>(0).norm() - 1.0; }

void gro_renormalize_quaternion(Eigen::VectorXd& v) { v.segment<4>(0).normalize(); }

Eigen::Matrix4d gro_omega_matrix(const Eigen::Vector3d& w) {
  Eigen::Matrix4d m;
  m << 0.0, w.z(), -w.y(), w.x(),  //
      -w.z(), 0.0, w.x(), w.y(),   //
      w.y(), -w.x(), 0.0, w.z(),   //
      -w.x(), -w.y(), -w.z(), 0.0;
  return m;
}

GroDynamics::GroDynamics(const Eigen::Matrix3d& inertia_b, const GroWheelConfig& wheels) : wheels_(wheels) {
  set_inertia(inertia_b);
  if (!(wheels_.inertia_kgm2.array() > 0.0).all()) {
    throw std::invalid_argument("GroDynamics: wheel inertia must be > 0");
  }
  for (int i = 0; i < kGroWheels; ++i) {
    const double n = wheels_.axes_b[i].norm();
    if (!(n > 0.0)) {
      throw std::invalid_argument("GroDynamics: zero wheel axis");
    }
    wheels_.axes_b[i] /= n;
    w_.col(i) = wheels_.axes_b[i];
  }
}

void GroDynamics::set_inertia(const Eigen::Matrix3d& inertia_b) {
  check_inertia(inertia_b);
  inertia_ = inertia_b;
  inertia_inv_ = Eigen::LLT<Eigen::Matrix3d>(inertia_b).solve(Eigen::Matrix3d::Identity());
}

Eigen::Matrix3d GroDynamics::inertia(double t) const { return inertia_fn_ ? inertia_fn_(t) : inertia_; }

Eigen::Vector3d GroDynamics::solve_inertia(double t, const Eigen::Vector3d& L_b) const {
  if (inertia_fn_) {
    return Eigen::LLT<Eigen::Matrix3d>(inertia_fn_(t)).solve(L_b);
  }
  return inertia_inv_ * L_b;
}

Eigen::Vector3d GroDynamics::internal_momentum(double t, const Eigen::Vector4d& L_wheel) const {
  Eigen::Vector3d l = w_ * L_wheel;
  if (internal_fn_) {
    l += internal_fn_(t);
  }
  return l;
}

Eigen::Vector3d GroDynamics::body_rate(double t, const GroAttitudeState& x) const {
  return solve_inertia(t, x.L_total_b - internal_momentum(t, x.L_wheel));
}

Eigen::VectorXd GroDynamics::derivative(double t, const Eigen::VectorXd& x) const {
  if (x.size() != kGroStateSize) {
    throw std::invalid_argument("GroDynamics::derivative: state must have 11 components");
  }
  const Eigen::Vector4d q = x.segment<4>(0);
  const Eigen::Vector3d L_T = x.segment<3>(4);
  const Eigen::Vector4d L_mw = x.segment<4>(7);
  const Eigen::Vector3d w_b = solve_inertia(t, L_T - internal_momentum(t, L_mw));  // (4-37), (4-38)

  Eigen::Vector3d n_e = torque_b_;
  Eigen::Vector4d n_mw = wheel_torque_;
  if (torque_fn_ || wheel_torque_fn_) {
    const GroAttitudeState s = gro_unpack(x, true);
    if (torque_fn_) {
      n_e += torque_fn_(t, s);
    }
    if (wheel_torque_fn_) {
      n_mw += wheel_torque_fn_(t, s);
    }
  }
  Eigen::VectorXd d(kGroStateSize);
  d.segment<4>(0) = 0.5 * (gro_omega_matrix(w_b) * q);  // (4-30)
  d.segment<3>(4) = n_e + L_T.cross(w_b);               // (4-31)
  d.segment<4>(7) = n_mw;                               // (4-32..4-35)
  return d;
}

OdeFunction GroDynamics::ode() const {
  return [this](double t, const Eigen::VectorXd& x) { return derivative(t, x); };
}

Eigen::Vector4d GroDynamics::wheel_speeds(const GroAttitudeState& x) const {
  return x.L_wheel.cwiseQuotient(wheels_.inertia_kgm2);
}

Eigen::Vector4d GroDynamics::wheel_speeds_relative(double t, const GroAttitudeState& x) const {
  const Eigen::Vector3d w_b = body_rate(t, x);
  return wheel_speeds(x) - w_.transpose() * w_b;
}

double GroDynamics::body_kinetic_energy(double t, const GroAttitudeState& x) const {
  const Eigen::Vector3d w_b = body_rate(t, x);
  return 0.5 * w_b.dot(inertia(t) * w_b);
}

double GroDynamics::kinetic_energy(double t, const GroAttitudeState& x) const {
  return body_kinetic_energy(t, x) + 0.5 * x.L_wheel.cwiseProduct(x.L_wheel).cwiseQuotient(wheels_.inertia_kgm2).sum();
}

Eigen::Vector3d GroDynamics::momentum_inertial(const GroAttitudeState& x) {
  return x.q_ib.normalized() * x.L_total_b;
}

}  // namespace sim
