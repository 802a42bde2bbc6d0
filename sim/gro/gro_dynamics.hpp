// GRO truth-model equations of motion: rigid body with four reaction wheels, total-momentum form.
//
// Seed 000 Sec 4.2.1.6 (digest B_sec4_truth.md sec 3). Requirements GRO-4.2.1.6-R1..R7, GRO-4.1.1-R5.
//
// State (4-29), 11 components, in the seed's order:
//   X1..X4  = q1..q4  attitude quaternion, q4 scalar. The seed's q (inertial -> body, Wertz convention, matrix
//             A_BI(q) = (q4^2 - |e|^2) I + 2 e e^T - 2 q4 [e x]) has numerically the same four numbers as the
//             project's q_ib (body -> inertial, Hamilton, core/attitude.hpp) in Eigen's coeffs() order (x, y, z, w):
//             A_BI = R_ib^T. So X1..X4 = q_ib.coeffs() and no conversion is needed.
//   X5..X7  = L_T     total spacecraft angular momentum, BODY frame, N m s
//   X8..X11 = L_mw_i  angular momentum of wheel i along its spin axis w_i, N m s
// Equations:
//   q_dot    = 1/2 [Omega(w_B)] q                 (4-30, 4-36; equals 1/2 q (x) (0, w_B) of attitude.hpp)
//   L_T_dot  = N_e + L_T x w_B                    (4-31; N_e net external torque, body, N m)
//   L_mw_dot = N_mw                               (4-32..4-35; motor torque on wheel i along w_i, N m)
//   w_B      = I_T^-1 (L_T - L_INT),  L_INT = sum_i L_mw_i w_i + L_other(t)     (4-37, 4-38)
// with L_other = L_Si + L_TR + L_HGA + L_SA from an optional hook (body, N m s; scan instruments, tape recorders,
// HGA, solar arrays - not modelled yet). Because L_T is total momentum, a time-varying I_T(t) (optional hook) needs
// no dI/dt term.
//
// Interpretation (decision): L_mw_i is the wheel's own axial angular momentum (so that its rate is exactly the
// motor torque, 4-32). Strictly, I_T in (4-37) is then the inertia without the rotors' axial inertias; for GRO
// (4 x 0.85 kg m^2 against ~1e5 kg m^2) the difference is below the inertia knowledge and I_T is used as given.
// Wheel speed (seed): w_mw_i = L_mw_i / I_mw (absolute); wheel_speeds_relative() gives L_mw_i / I_mw - w_i . w_B,
// the speed a body-mounted tachometer sees.
//
// Wheel geometry (seed Sec 5.2.4.4 body-momentum equations, lines 5616-5620; digest A sec A.4): pyramid about +X_B,
// base angle alpha = 45 deg, inclination beta = 61 deg from +X_B:
//   w1 = (cb, -ca sb,  sa sb), w2 = (cb, sa sb, ca sb), w3 = (cb, -sa sb, -ca sb), w4 = (cb, ca sb, -sa sb).
// Wheel inertia default I_rw = 0.62547892 slug ft^2 = 0.848035 kg m^2 (seed line 3093).
//
// Quaternion normalisation policy (seed silent, decision): the integrated q is NOT renormalised step by step
// (that would inject a non-smooth correction into the multistep difference table). The kinematics is linear in
// q, so the raw q is used there; every consumer of the attitude (torque callbacks, momentum_inertial, outputs)
// gets q/|q|. Renormalise (renormalize_quaternion) at each full integrator restart, when the table is rebuilt
// anyway; quaternion_norm_error() is for monitoring (typically < 1e-10 after 6000 s at GRO rates).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <functional>

#include "core/amb.hpp"

namespace sim {

constexpr int kGroStateSize = 11;
constexpr int kGroWheels = 4;
constexpr double kSlugFt2ToKgM2 = 1.3558179483314004;  ///< 1 slug ft^2 in kg m^2
constexpr double kGroWheelInertia = 0.62547892 * kSlugFt2ToKgM2;  ///< I_rw (seed line 3093), kg m^2

struct GroWheelConfig {
  std::array<Eigen::Vector3d, kGroWheels> axes_b;  ///< unit spin axes w_i, body frame
  /// I_mw of each wheel about its spin axis (default the seed's nominal; GroSim passes its truth wheels'
  /// inertias, GroSimConfig::wheel_inertia_kgm2)
  Eigen::Vector4d inertia_kgm2 = Eigen::Vector4d::Constant(kGroWheelInertia);
};

/// The GRO pyramid (alpha = 45 deg, beta = 61 deg about +X_B).
GroWheelConfig gro_default_wheels();
/// Pyramid about +X_B with base angle alpha and inclination beta from +X_B (rad), seed Sec 5.2.4.4 equations.
GroWheelConfig gro_pyramid_wheels(double alpha_rad, double beta_rad, double inertia_kgm2 = kGroWheelInertia);

/// Unpacked attitude state.
struct GroAttitudeState {
  Eigen::Quaterniond q_ib = Eigen::Quaterniond::Identity();  ///< body -> inertial (X1..X4 = coeffs())
  Eigen::Vector3d L_total_b = Eigen::Vector3d::Zero();       ///< L_T, N m s, body
  Eigen::Vector4d L_wheel = Eigen::Vector4d::Zero();         ///< L_mw_i, N m s, along w_i
};

/// Pack into the 11-vector (4-29). The quaternion is stored as given (not normalised).
Eigen::VectorXd gro_pack(const GroAttitudeState& x);
/// Unpack the 11-vector; `normalize` returns q/|q| (the policy for consumers), otherwise the raw q.
GroAttitudeState gro_unpack(const Eigen::VectorXd& x, bool normalize = true);
/// |q| - 1 of the packed state.
double gro_quaternion_norm_error(const Eigen::VectorXd& x);
/// q <- q/|q| in the packed state (at restarts).
void gro_renormalize_quaternion(Eigen::VectorXd& x);
/// [Omega] of (4-36): q_dot = 1/2 Omega(w) q for q = (q1, q2, q3, q4), q4 scalar.
Eigen::Matrix4d gro_omega_matrix(const Eigen::Vector3d& w_b);

class GroDynamics {
 public:
  /// Net external torque (body, N m); the state has a normalised quaternion.
  using TorqueFunction = std::function<Eigen::Vector3d(double t, const GroAttitudeState& x)>;
  /// Motor torques on the four wheels (N m, along w_i).
  using WheelTorqueFunction = std::function<Eigen::Vector4d(double t, const GroAttitudeState& x)>;
  /// Total inertia tensor I_T(t) (body, kg m^2).
  using InertiaFunction = std::function<Eigen::Matrix3d(double t)>;
  /// Other internal momentum L_Si + L_TR + L_HGA + L_SA (body, N m s).
  using MomentumFunction = std::function<Eigen::Vector3d(double t)>;

  /// `inertia_b` symmetric positive definite (std::invalid_argument otherwise).
  explicit GroDynamics(const Eigen::Matrix3d& inertia_b, const GroWheelConfig& wheels = gro_default_wheels());

  // ---- inputs. Held values (zero-order hold over a frame, GRO-4.2.1.5-R6) and optional callbacks add up.
  void set_inertia(const Eigen::Matrix3d& inertia_b);
  /// Time-varying inertia hook (replaces the constant one while set; pass nullptr to clear).
  void set_inertia_function(InertiaFunction f) { inertia_fn_ = std::move(f); }
  void set_external_torque(const Eigen::Vector3d& torque_b) { torque_b_ = torque_b; }
  void set_external_torque_function(TorqueFunction f) { torque_fn_ = std::move(f); }
  void set_wheel_torques(const Eigen::Vector4d& torques) { wheel_torque_ = torques; }
  void set_wheel_torque_function(WheelTorqueFunction f) { wheel_torque_fn_ = std::move(f); }
  void set_internal_momentum_function(MomentumFunction f) { internal_fn_ = std::move(f); }

  const GroWheelConfig& wheels() const { return wheels_; }
  /// 3 x 4 matrix whose columns are the wheel axes (L_mw body = W L_mw).
  const Eigen::Matrix<double, 3, 4>& wheel_matrix() const { return w_; }
  const Eigen::Vector3d& external_torque() const { return torque_b_; }
  const Eigen::Vector4d& wheel_torques() const { return wheel_torque_; }

  /// I_T at time t (the hook if set, else the constant inertia).
  Eigen::Matrix3d inertia(double t) const;

  /// dX/dt (4-30..4-35) at (t, X).
  Eigen::VectorXd derivative(double t, const Eigen::VectorXd& x) const;
  /// The derivative as an AMB callback (captures this object by reference: it must outlive the integrator).
  OdeFunction ode() const;

  /// L_INT = W L_mw + L_other(t) (body, N m s).
  Eigen::Vector3d internal_momentum(double t, const Eigen::Vector4d& L_wheel) const;
  /// w_B = I_T^-1 (L_T - L_INT) (4-37), rad/s body.
  Eigen::Vector3d body_rate(double t, const GroAttitudeState& x) const;
  Eigen::Vector3d body_rate(double t, const Eigen::VectorXd& x) const { return body_rate(t, gro_unpack(x)); }
  /// Seed 4.2.1.6: w_mw_i = L_mw_i / I_mw (rad/s).
  Eigen::Vector4d wheel_speeds(const GroAttitudeState& x) const;
  /// Speed relative to the body: L_mw_i / I_mw - w_i . w_B (rad/s).
  Eigen::Vector4d wheel_speeds_relative(double t, const GroAttitudeState& x) const;
  /// Body part 1/2 w_B^T I_T w_B (J); constant when torque-free with constant wheel momenta.
  double body_kinetic_energy(double t, const GroAttitudeState& x) const;
  /// Body part plus sum_i L_mw_i^2 / (2 I_mw) (J); its rate is w_B . N_e + sum_i N_mw_i (relative speed i).
  double kinetic_energy(double t, const GroAttitudeState& x) const;
  /// Total angular momentum in inertial axes, q_ib * L_T (N m s); constant when N_e = 0.
  static Eigen::Vector3d momentum_inertial(const GroAttitudeState& x);

 private:
  Eigen::Vector3d solve_inertia(double t, const Eigen::Vector3d& L_b) const;

  Eigen::Matrix3d inertia_;
  Eigen::Matrix3d inertia_inv_;
  GroWheelConfig wheels_;
  Eigen::Matrix<double, 3, 4> w_;
  Eigen::Vector3d torque_b_ = Eigen::Vector3d::Zero();
  Eigen::Vector4d wheel_torque_ = Eigen::Vector4d::Zero();
  InertiaFunction inertia_fn_;
  TorqueFunction torque_fn_;
  WheelTorqueFunction wheel_torque_fn_;
  MomentumFunction internal_fn_;
};

}  // namespace sim
