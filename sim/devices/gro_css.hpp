// GRO coarse Sun sensors (TRW, 4 cells at the outer corners of the solar arrays) device model: Sun vector in body +
// shadow flag (+ solar-array angle) -> the 12-bit cosine-law counts of frame CSS (fsw/icd/gro.dbc).
//
// Spec: seed 000 Sec 1.2.1.5 (output proportional to the cosine of the Sun angle from the cell normal; 2 pi sr FOV;
// scale-factor variation 12.6 %; normals in the panel plane at 45 deg to the panel edges), Sec 4.2.4.3 (cell
// normals C_Bi with array angle alpha, B = -45, 45, 135, 225 deg, misalignments dA (up/down) and dE (lateral);
// alpha_i = acos(R_SB . C_Bi) + n_i, n_i = xi_i STD_i + AM_i on user option), ACE Sec 6.1.2 / Table 6-3
// (CSF = 2.1379e-4, CTHRESH = 240); digest B sec 6.3, digest I sec 1.1 and K15 (cosine law, K_c = 3307.6 counts
// at normal incidence, 12 bits, saturation 4095, 0 in eclipse), decision D-048.
// Requirements: GRO-4.2.4.3-R1..R3, GRO-1.2.1.5-R1, GRO-4.2.4-R1, GRO-1.2.1-R1.
//
// Frames and units: Sun vector S_b in body (any length > 0; normalised here); angles in rad. Cell normal (4.2.4.3,
// normalised to unit length; its nominal part is R_y(alpha) (0, cos B, sin B)):
//   C = ( -cos(a) dE + sin(a) sin(B) + sin(a) cos(B) dA,   cos(B) - sin(B) dA,   sin(a) dE + cos(a) sin(B) +
//         cos(a) cos(B) dA )
// with a = the solar-array angle (0 = arrays in the Y-Z plane, the Sun-acquisition reference). Cells 0, 1 (CSS1,
// CSS2: cos B > 0, the +Y_B array) use array_angle[0], cells 2, 3 (CSS3, CSS4, the -Y_B array) array_angle[1].
// Per sample, for each cell i in order 0..3:
//   draws: z_n, z_f (normals), u_f (uniform), always
//   theta_i = acos(clamp(S.C_i, -1, 1)) + AM_i + STD_i z_n          (incidence angle with the seed's noise)
//   x_i     = K_c (1 + eps_i) max(0, cos theta_i)                     (cosine law, K15; eps_i = scale-factor error)
//   x_i     = fault_perturb(fault_i, x_i, z_f)                        (kBiased / kNoisy in counts)
//   N_i     = clamp(round(x_i), 0, 4095) if the cell is enabled and not in shadow, else 0
// Faults (sim/devices/gro_fault.hpp) act on the reported count; CSSn_ON echoes the cell's enable (set_enabled).
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>

#include "core/rng.hpp"
#include "devices/gro_fault.hpp"
#include "gro_icd_scales.h"

namespace sim {

constexpr int kGroCssCells = 4;
constexpr double kGroCssCountsAtNormal = 3307.6;  ///< K_c (gro.dbc, digest I K15: 1/(sqrt 2 CSF))
constexpr int kGroCssMaxCount = (1 << GRO_ICD_CSS_CSS1_COUNT_BITS) - 1;  ///< 4095: 12-bit register (gro.dbc CSSn_COUNT)
/// Half-width of the per-cell scale-factor error: the 12.6 % "variation" of Sec 1.2.1.5 read as a total spread,
/// eps ~ U(-6.3 %, +6.3 %) [decision].
constexpr double kGroCssScaleHalfSpread = 0.063;

/// Seed Sec 4.2.4.3 cell normal in body (unit length): array angle a, azimuth B, misalignments dA, dE (rad).
Eigen::Vector3d gro_css_normal(double array_angle_rad, double azimuth_B_rad, double dA_rad = 0.0,
                               double dE_rad = 0.0);

struct GroCssConfig {
  GroCssConfig();
  double counts_at_normal = kGroCssCountsAtNormal;  ///< K_c
  int max_count = kGroCssMaxCount;
  std::array<double, kGroCssCells> azimuth_B_rad{};          ///< -45, 45, 135, 225 deg
  std::array<double, kGroCssCells> scale_factor_error{};     ///< eps_i (0 nominal; draw_gro_css_unit_errors)
  std::array<double, kGroCssCells> misalign_updown_rad{};    ///< dA_i
  std::array<double, kGroCssCells> misalign_lateral_rad{};   ///< dE_i
  std::array<double, kGroCssCells> noise_mean_rad{};         ///< AM_i (user option; 0)
  std::array<double, kGroCssCells> noise_sigma_rad{};        ///< STD_i (user option; 0)
  std::array<bool, kGroCssCells> initial_enabled{{true, true, true, true}};
};

/// Draws eps_i ~ U(-kGroCssScaleHalfSpread, +kGroCssScaleHalfSpread), cells 0..3, into `cfg` from `rng` (a stream
/// of its own, e.g. Rng::stream(seed, "gro.css.unit")).
void draw_gro_css_unit_errors(GroCssConfig& cfg, Rng& rng);

struct GroCssSample {
  std::array<std::uint16_t, kGroCssCells> counts{};  ///< CSS1..4_COUNT as reported
  std::array<std::uint8_t, kGroCssCells> on{};       ///< CSS1..4_ON
  // Truth.
  std::array<double, kGroCssCells> incidence_rad{};  ///< theta_i with noise
  std::array<Eigen::Vector3d, kGroCssCells> normal_b{};  ///< C_i used
};

class GroCss {
 public:
  /// `rng` is this device's own stream, e.g. Rng::stream(seed, "gro.css"). Throws std::invalid_argument for a
  /// non-positive K_c or max count, or a negative sigma.
  GroCss(const GroCssConfig& config, Rng rng);

  const GroCssConfig& config() const { return config_; }

  /// One sample with both arrays at `array_angle_rad` (0 = the Y-Z plane reference of Sun acquisition).
  GroCssSample sample(const Eigen::Vector3d& sun_b, bool shadow, double array_angle_rad = 0.0);
  /// One sample with the +Y_B array (cells 0, 1) at array_angle_rad[0] and the -Y_B array (cells 2, 3) at [1].
  GroCssSample sample(const Eigen::Vector3d& sun_b, bool shadow, const std::array<double, 2>& array_angle_rad);

  void set_enabled(int cell, bool on);
  bool enabled(int cell) const;

  /// Fault of cell 0..3 (bias/sigma in counts). Throws for an invalid fault or index.
  void set_fault(int cell, const DeviceFault& fault);
  const DeviceFault& fault(int cell) const;

 private:
  GroCssConfig config_;
  Rng rng_;
  std::array<bool, kGroCssCells> enabled_{};
  std::array<DeviceFault, kGroCssCells> fault_{};
  std::array<std::uint16_t, kGroCssCells> reported_{};
};

}  // namespace sim
