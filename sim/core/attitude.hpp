// Quaternion and rotation helpers on Eigen (header-only).
//
// Convention (binding for the whole simulator):
//  - Eigen::Quaterniond q_ib rotates body vectors into inertial: v_I = q_ib * v_B (Hamilton product, Eigen's
//    operator*). Its rotation matrix R_ib = q_ib.toRotationMatrix() has the body axes as its columns.
//  - omega_b is the body rate of B relative to I, in rad/s, expressed in the body frame.
//  - Kinematics: q_dot = 1/2 q (x) (0, omega_b)  (Hamilton product, body rate on the right; HESSI digest §7
//    writes the same pure quaternion vector-first as (omega, 0)).
//  - For a vector fixed in inertial space, its body components obey v_B_dot = -omega_b x v_B.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>

namespace sim {

/// Cross-product (skew-symmetric) matrix: skew(a) * b == a.cross(b).
inline Eigen::Matrix3d skew(const Eigen::Vector3d& a) {
  Eigen::Matrix3d m;
  m << 0.0, -a.z(), a.y(), a.z(), 0.0, -a.x(), -a.y(), a.x(), 0.0;
  return m;
}

/// Quaternion rate q_dot = 1/2 q (x) (0, omega_b), returned as coefficients (x, y, z, w) (Eigen's coeffs() order).
inline Eigen::Vector4d quat_derivative(const Eigen::Quaterniond& q, const Eigen::Vector3d& omega_b) {
  const Eigen::Quaterniond w(0.0, omega_b.x(), omega_b.y(), omega_b.z());
  return 0.5 * (q * w).coeffs();
}

/// Rotation by `angle_rad` (right-hand rule) about `axis` (need not be unit; zero axis gives identity).
inline Eigen::Quaterniond quat_from_axis_angle(const Eigen::Vector3d& axis, double angle_rad) {
  const double n = axis.norm();
  if (!(n > 0.0)) {
    return Eigen::Quaterniond::Identity();
  }
  return Eigen::Quaterniond(Eigen::AngleAxisd(angle_rad, axis / n));
}

/// Exponential map: quaternion of the rotation vector phi (rad), exp(phi/2) = (cos|phi|/2, sin(|phi|/2) phi/|phi|).
/// For a constant body rate omega_b over dt: q(t + dt) = q(t) * quat_exp(omega_b * dt).
inline Eigen::Quaterniond quat_exp(const Eigen::Vector3d& phi) {
  const double angle = phi.norm();
  const double half = 0.5 * angle;
  // sin(half)/angle with a series near zero (error < 1e-20 for angle < 1e-4).
  const double k = angle > 1e-4 ? std::sin(half) / angle : 0.5 - angle * angle / 48.0;
  return Eigen::Quaterniond(std::cos(half), k * phi.x(), k * phi.y(), k * phi.z());
}

/// Logarithm map: rotation vector (rad, |phi| <= pi) of a unit quaternion (sign-insensitive: q and -q agree).
inline Eigen::Vector3d quat_log(const Eigen::Quaterniond& q_in) {
  Eigen::Quaterniond q = q_in.normalized();
  if (q.w() < 0.0) {
    q.coeffs() = -q.coeffs();
  }
  const Eigen::Vector3d v = q.vec();
  const double s = v.norm();
  if (!(s > 1e-12)) {
    return 2.0 * v;  // small-angle limit
  }
  const double angle = 2.0 * std::atan2(s, q.w());
  return v * (angle / s);
}

/// Rotation angle (rad, in [0, pi]) of the relative rotation between two attitudes (sign-insensitive).
inline double quat_angle_between(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b) {
  const double d = std::abs(a.normalized().dot(b.normalized()));
  return 2.0 * std::acos(d > 1.0 ? 1.0 : d);
}

/// Canonical sign (w >= 0) of a normalised quaternion, for logging and comparisons.
inline Eigen::Quaterniond quat_canonical(const Eigen::Quaterniond& q) {
  Eigen::Quaterniond r = q.normalized();
  if (r.w() < 0.0) {
    r.coeffs() = -r.coeffs();
  }
  return r;
}

/// v_I = q_ib * v_B.
inline Eigen::Vector3d body_to_inertial(const Eigen::Quaterniond& q_ib, const Eigen::Vector3d& v_b) {
  return q_ib * v_b;
}

/// v_B = conj(q_ib) * v_I.
inline Eigen::Vector3d inertial_to_body(const Eigen::Quaterniond& q_ib, const Eigen::Vector3d& v_i) {
  return q_ib.conjugate() * v_i;
}

}  // namespace sim
