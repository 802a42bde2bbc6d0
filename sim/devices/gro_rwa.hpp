// GRO reaction wheel assembly (RWA): four Sperry wheels in a pyramid, drive electronics (RWEA) turning the 12-bit
// torque command counts into motor torque, bearing friction, overspeed protection and the wheel momentum state.
//
// Spec: GRO seed 000 Sec 4.2.5.1 (4-53 N_wheel = X_DC N_EM - N_friction; 4-54 duty cycle table on |I_CMD| with the
// sign of I_CMD; 4-55 unity-duty EM torque table on wheel speed, clamped at both ends; 4-56 Coulomb + viscous
// friction), Sec 1.2.1.7 (4 wheels in a pyramid, +-6000 rpm, 540 N m s), Sec 4.2.1.6 (L_mw_i' = N_mw_i, wheel torque
// internal: the body sees -N_wheel along the axis); digest B sec 7.1 (OCR: 4-54a "<" read "<=", 4-55b alpha_8 read
// alpha_n, 4-56 "+ fv" read "+ f_v s_c"); digest A App A.5 / digest E sec 5.2.4.4 (pyramid alpha = 45 deg,
// beta = 61 deg from +X_B); digest I sec 1.2 and gro.dbc OBC_RW/ACE_RW (+-2047 counts of 4.2256e-4 N m at zero
// speed), K10 (I_w = 0.8631 kg m^2, 60 tach counts per revolution).
// Requirements: GRO-4.2.5.1-R1, GRO-4.2.5.1-R2, GRO-4.2.5.1-R3, GRO-4.2.5.1-R4, GRO-1.2.1-R1, GRO-4.2.1.6-R4,
// GRO-4.2.1.6-R7.
//
// Wheels are indexed 0..3 for RW1..RW4.
// Frames and units: body frame (BCS); wheel axis w_i = unit spin axis in body; wheel momentum h_i (N m s) and speed
// s_i = h_i / I_w (rad/s) are signed along w_i; torques in N m; angles in rad; time in s. Command counts are signed
// (+ = increase h_i along w_i), clamped to +-2047 (12-bit register).
//
// Model, per wheel i (all evaluated at the current speed s):
//   I'      = clamp(counts_i, -2047, 2047)
//   X'_DC   = piecewise-linear table (I_j, X_j) at |I'| (4-54a), X_1 below I_1, X_M at and above I_M
//   X_DC    = sign(I') X'_DC  (4-54b); 0 if the wheel is off, or the drive failed (fault kDead)
//   s_eff   = sign(X_DC) s       (> 0: motoring, the drive accelerates the spin; < 0: braking)   [decision]
//   N_EM    = piecewise-linear table (s_j, alpha_j) at s_eff, alpha_1 below s_1, alpha_n above s_n (4-55)
//   N_motor = X_DC N_EM;  set to 0 while the overspeed trip is latched and N_motor s > 0 (motoring)
//   N_fric  = N_coul sign(s) + f_v s                         (4-56), s != 0
//   at s == 0 exactly: static friction holds up to N_coul:  N_fric = clamp(N_motor, -N_coul, N_coul)  [decision]
//   N_wheel = N_motor - N_fric                               (4-53)   torque on the wheel along w_i
//   body reaction torque T_b = -sum_i N_wheel_i w_i         (the wheel torques are internal, Sec 4.2.1.6)
// Defaults: duty table linear (0, 0) .. (2047, 1), so N_motor = counts * 4.2256e-4 N m at zero speed; torque-speed
// curve flat at 2047 * 4.2256e-4 = 0.86498 N m up to 5000 rpm, then linear to 0 at the 6000-rpm speed limit, and 0
// above it (a driven wheel settles just below 6000 rpm, where the curve meets the friction); N_coul = 0.0716 N m
// (the ACE's friction estimate TEX = 0.0528 ft lbf, seed Table 6-3); f_v = 5e-5 N m s/rad (0.031 N m at 6000 rpm).
// Overspeed protection (RW_OS_EN, seed App. D RWnOS): when enabled and |s| >= trip speed (6000 rpm), the trip
// latches and inhibits motoring torque (braking still acts) until |s| <= reset speed (5500 rpm) or protection is
// disabled. The trip is evaluated whenever the momentum is set (set_momentum) and at every propagate() substep.
// Use with the equations of motion (sim/gro): the integrator that owns L_mw calls wheel_torques(speeds) in its
// derivative (speed of the rotor relative to the body: what motor and bearings see) and set_momentum() after
// each step; propagate() is the stand-alone alternative (no body dynamics).
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <vector>

#include "gro_icd_scales.h"

namespace sim {

constexpr int kGroRwaWheels = 4;
constexpr double kGroRwCountLsbNm = GRO_ICD_OBC_RW_RW1_CMD_SCALE;  ///< 4.2256e-4 N m per count at zero speed (gro.dbc)
static_assert(GRO_ICD_OBC_RW_RW2_CMD_SCALE == kGroRwCountLsbNm && GRO_ICD_OBC_RW_RW3_CMD_SCALE == kGroRwCountLsbNm &&
                  GRO_ICD_OBC_RW_RW4_CMD_SCALE == kGroRwCountLsbNm && GRO_ICD_ACE_RW_RW1_CMD_SCALE == kGroRwCountLsbNm &&
                  GRO_ICD_ACE_RW_RW2_CMD_SCALE == kGroRwCountLsbNm && GRO_ICD_ACE_RW_RW3_CMD_SCALE == kGroRwCountLsbNm &&
                  GRO_ICD_ACE_RW_RW4_CMD_SCALE == kGroRwCountLsbNm,
              "gro.dbc: one wheel command LSB");
constexpr int kGroRwMaxCounts = 2047;                                     ///< 12-bit signed command register
constexpr double kGroRwMaxTorqueNm = kGroRwMaxCounts * kGroRwCountLsbNm;  ///< 0.86498 N m
constexpr double kGroRwRpmToRadS = 3.14159265358979323846 / 30.0;         ///< rad/s per rpm
constexpr double kGroRwSpeedLimitRadS = 6000.0 * kGroRwRpmToRadS;         ///< Sec 1.2.1.7: +-6000 rpm
constexpr double kGroRwInertiaKgm2 = 0.8631;                              ///< digest I K10 (D-048)
constexpr double kGroRwCoulombNm = 0.0528 * 1.3558179;                    ///< TEX (seed Table 6-3), 0.07159 N m
constexpr double kGroRwViscousNmsPerRad = 5e-5;                           ///< representative [decision]
constexpr double kGroRwPyramidAlphaDeg = 45.0;                            ///< base angle (App A.5, Sec 5)
constexpr double kGroRwPyramidBetaDeg = 61.0;                             ///< inclination from +X_B

/// Device faults of one wheel (sim/devices/gro_fault.hpp did not exist when this model was written).
enum class GroRwaFault : std::uint8_t {
  kNone = 0,
  kDead,          ///< drive electronics dead: no motor torque (friction still acts; the tach still counts)
  kStuckDuty,     ///< duty cycle frozen at the value it had when the fault was set
  kHighFriction,  ///< Coulomb and viscous friction multiplied by GroRwaConfig::high_friction_factor
};

/// Pyramid spin axes in body (pyramid axis +X_B): w1 = (cb, -ca sb, sa sb), w2 = (cb, sa sb, ca sb),
/// w3 = (cb, -sa sb, -ca sb), w4 = (cb, ca sb, -sa sb)  (digest A App A.5 / E sec 5.2.4.4).
std::array<Eigen::Vector3d, kGroRwaWheels> gro_pyramid_axes(double alpha_rad, double beta_rad);

struct GroRwaConfig {
  GroRwaConfig();
  std::array<Eigen::Vector3d, kGroRwaWheels> axis_b;  ///< spin axes, body (normalised by the constructor)
  Eigen::Vector4d inertia_kgm2 = Eigen::Vector4d::Constant(kGroRwInertiaKgm2);  ///< spin-axis inertia per wheel
  int max_counts = kGroRwMaxCounts;                ///< command clamp (counts)
  /// Duty-cycle table (4-54): |I_CMD| nodes (counts, strictly increasing) and X (in [0, 1]).
  std::vector<double> duty_counts{0.0, static_cast<double>(kGroRwMaxCounts)};
  std::vector<double> duty_value{0.0, 1.0};
  /// Unity-duty EM torque table (4-55) on s_eff (rad/s, strictly increasing) -> N m (>= 0).
  std::vector<double> curve_speed_radps{0.0, 5000.0 * kGroRwRpmToRadS, kGroRwSpeedLimitRadS};
  std::vector<double> curve_torque_Nm{kGroRwMaxTorqueNm, kGroRwMaxTorqueNm, 0.0};
  double coulomb_Nm = kGroRwCoulombNm;              ///< N_coul (4-56)
  double viscous_Nms = kGroRwViscousNmsPerRad;      ///< f_v (4-56), N m per rad/s
  double overspeed_trip_radps = kGroRwSpeedLimitRadS;
  double overspeed_reset_radps = 5500.0 * kGroRwRpmToRadS;
  double high_friction_factor = 5.0;                ///< for GroRwaFault::kHighFriction
};

class GroRwa {
 public:
  /// Throws std::invalid_argument for a bad table (sizes, order, ranges), non-positive inertia, negative friction,
  /// a zero axis or reset speed above trip speed.
  explicit GroRwa(const GroRwaConfig& config = GroRwaConfig{});

  const GroRwaConfig& config() const { return config_; }

  // ------------------------------------------------------------------------------------------ drive electronics
  /// Latch the four torque commands (counts; clamped to +-max_counts), held until the next command.
  void command(const std::array<std::int16_t, kGroRwaWheels>& counts);
  const std::array<int, kGroRwaWheels>& commanded_counts() const { return counts_; }
  /// Wheel power (RW_PWR, App. D C.RWON/C.RWOFF). Off: no motor torque, friction still acts. Default on.
  void set_power(int wheel, bool on);
  bool power(int wheel) const { return power_[idx(wheel)]; }
  /// Overspeed-protect enable (RW_OS_EN, RWnOS). Default on.
  void set_overspeed_protection(int wheel, bool enabled);
  bool overspeed_protection(int wheel) const { return os_enabled_[idx(wheel)]; }
  bool overspeed_tripped(int wheel) const { return os_tripped_[idx(wheel)]; }
  void set_fault(int wheel, GroRwaFault fault);
  GroRwaFault fault(int wheel) const { return fault_[idx(wheel)]; }

  // ------------------------------------------------------------------------------------ the equations (pure)
  /// X_DC from counts through the table (4-54), no power/fault gating.
  double duty_cycle(int counts) const;
  /// N_EM at unity duty for the effective speed s_eff (4-55).
  double em_torque(double s_eff_radps) const;
  /// Friction torque N_fric at speed s != 0 (4-56), including the high-friction fault of `wheel`.
  double friction(int wheel, double speed_radps) const;
  /// Applied duty cycle of `wheel` (after power, fault and the latched command).
  double applied_duty(int wheel) const;
  /// Motor torque X_DC N_EM (with the overspeed inhibit) of `wheel` at speed s.
  double motor_torque(int wheel, double speed_radps) const;
  /// Net torque on the wheel N_wheel (4-53) at speed s: the N_mw_i of the equations of motion.
  double wheel_torque(int wheel, double speed_radps) const;
  /// All four N_wheel for the given speeds (for an external integrator's derivative function).
  Eigen::Vector4d wheel_torques(const Eigen::Vector4d& speeds_radps) const;
  /// Reaction torque on the body -sum N_wheel_i w_i for the given speeds (N m, body).
  Eigen::Vector3d body_torque(const Eigen::Vector4d& speeds_radps) const;

  // ---------------------------------------------------------------------------------------- wheel state
  const Eigen::Vector4d& momentum() const { return h_; }  ///< h_i, N m s along w_i
  Eigen::Vector4d speeds() const { return h_.cwiseQuotient(config_.inertia_kgm2); }
  const Eigen::Vector4d& angles() const { return phi_; }  ///< accumulated wheel angle (rad), for the tachometer
  void set_momentum(const Eigen::Vector4d& h_Nms);       ///< also re-evaluates the overspeed trip
  void set_angles(const Eigen::Vector4d& phi_rad) { phi_ = phi_rad; }
  /// Wheel momentum in body axes sum h_i w_i (N m s).
  Eigen::Vector3d momentum_b() const;
  /// Current N_wheel and body reaction torque at the stored speeds.
  Eigen::Vector4d wheel_torques() const { return wheel_torques(speeds()); }
  Eigen::Vector3d body_torque() const { return body_torque(speeds()); }
  /// Advance h and phi by `duration` s in `substeps` RK4 steps, command held (stand-alone use, no body dynamics).
  /// The Coulomb sign is held over a step; a zero crossing is located by linear interpolation, and a wheel whose
  /// motor torque cannot beat Coulomb friction then stops at zero (otherwise the rest of the step starts from rest).
  void propagate(double duration, int substeps);

 private:
  static std::size_t idx(int wheel);
  void update_trip(int wheel);
  double friction_scale(int wheel) const;
  double net_torque(int wheel, double speed_radps, double coulomb_sign) const;

  GroRwaConfig config_;
  std::array<int, kGroRwaWheels> counts_{};
  std::array<bool, kGroRwaWheels> power_{true, true, true, true};
  std::array<bool, kGroRwaWheels> os_enabled_{true, true, true, true};
  std::array<bool, kGroRwaWheels> os_tripped_{};
  std::array<GroRwaFault, kGroRwaWheels> fault_{};
  std::array<double, kGroRwaWheels> stuck_duty_{};
  Eigen::Vector4d h_ = Eigen::Vector4d::Zero();
  Eigen::Vector4d phi_ = Eigen::Vector4d::Zero();
};

}  // namespace sim
