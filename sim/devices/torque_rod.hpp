// Three electromagnetic torque rods (Ithaco) along X_B, Y_B, Z_B: current command counts -> dipole -> torque.
//
// Spec: HESSI seed §3.1 (rods along X_B, Y_B, Z_B), §3.3 (linear dipole capability 60 A m^2), Table 7-3
// (currents Ix, Iy, Iz, +-0.25 A); digest P-06 (sf_TQR = 0.25/60 A per A m^2), §6.2 (TQR_CMD int16,
// LSB 0.25/32767 A), §7 TQR (zero-order hold over the tick; optional misalignment and residual dipole).
// Requirements: HESSI-3.1-R3, HESSI-3.3-R4.
//
// Model (SI units, body frame):
//   I_i = counts_i * current_lsb_A                                  (applied current, A; what the MAG sees)
//   m_i = clamp(I_i / sf_A_per_Am2, -dipole_limit, +dipole_limit)   (A m^2; linear up to the limit, hard clip)
//   m_b = sum_i m_i * axis_b[i] + residual_dipole                   (axis_b[i] unit; default X, Y, Z)
//   T_b = m_b x B_b                                                  (N m)
// With the defaults, counts 32767 -> 0.25 A -> 60 A m^2; counts -32768 -> -0.2500076 A -> clipped to -60 A m^2.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <cstdint>

#include "hessi_icd_scales.h"

namespace sim {

constexpr double kTqrCurrentLsbA = HESSI_ICD_TQR_CMD_IX_SCALE;  ///< A per count, 0.25/32767 (digest §6.2, hessi.dbc)
static_assert(HESSI_ICD_TQR_CMD_IY_SCALE == kTqrCurrentLsbA && HESSI_ICD_TQR_CMD_IZ_SCALE == kTqrCurrentLsbA,
              "TorqueRods: one current_lsb_A for IX, IY, IZ");
constexpr double kTqrScaleAPerAm2 = 0.25 / 60.0;    ///< sf_TQR, A per A m^2 (P-06)
constexpr double kTqrDipoleLimitAm2 = 60.0;         ///< linear capability (HESSI-3.3-R4)

struct TorqueRodConfig {
  double current_lsb_A = kTqrCurrentLsbA;
  double sf_A_per_Am2 = kTqrScaleAPerAm2;
  double dipole_limit_Am2 = kTqrDipoleLimitAm2;
  /// Rod axes in body frame (normalised by the constructor); misalign here, e.g. quat_exp(phi) * unit axis.
  std::array<Eigen::Vector3d, 3> axis_b = {Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY(),
                                           Eigen::Vector3d::UnitZ()};
  Eigen::Vector3d residual_dipole_Am2 = Eigen::Vector3d::Zero();  ///< spacecraft residual dipole, body
};

class TorqueRods {
 public:
  /// Throws std::invalid_argument for non-positive LSB/scale/limit or a zero axis.
  explicit TorqueRods(const TorqueRodConfig& config = TorqueRodConfig{});

  const TorqueRodConfig& config() const { return config_; }

  /// Latch a TQR_CMD (counts for X, Y, Z rods); held until the next command (zero-order hold).
  void command(const std::array<std::int16_t, 3>& counts);
  /// Set the applied currents directly (A), bypassing the counts (tests, fault injection).
  void command_current(const Eigen::Vector3d& current_A);

  /// Current (A) for a count value.
  double counts_to_current(std::int16_t counts) const { return static_cast<double>(counts) * config_.current_lsb_A; }

  /// Last latched counts (zero if command_current() was used last).
  const std::array<std::int16_t, 3>& commanded_counts() const { return counts_; }
  /// Applied currents (A) per rod X, Y, Z: the I_applied input of Magnetometer::sample().
  const Eigen::Vector3d& current_A() const { return current_A_; }
  /// Signed dipole magnitude of each rod after saturation (A m^2).
  Eigen::Vector3d rod_dipoles_Am2() const;
  /// Total dipole in body axes, rods plus residual (A m^2).
  Eigen::Vector3d dipole_b() const;
  /// Magnetic torque T = m_b x B_b (N m, body), B_b in tesla.
  Eigen::Vector3d torque_b(const Eigen::Vector3d& B_b_T) const;

 private:
  TorqueRodConfig config_;
  std::array<std::int16_t, 3> counts_{};
  Eigen::Vector3d current_A_ = Eigen::Vector3d::Zero();
};

}  // namespace sim
