// GRO fine Sun sensor (Adcole, 2 heads, 1 electronics) device model: Sun vector in body + shadow flag -> the
// 14-bit tan-linear alpha/beta counts and Sun-presence bits of frame FSS (fsw/icd/gro.dbc).
//
// Spec: seed 000 Sec 1.2.1.4 (FOV 64 x 64 deg per head, accuracy 0.019 deg, resolution 0.004 deg), Sec 4.2.4.2
// (shadow test s.e >= sqrt(R^2 - Re^2)/R; SS = [A]_SB S_B; alpha = atan(SS1/SS3) + N_alpha, beta = atan(SS2/SS3)
// + N_beta, N ~ N(M, D^2); in FOV iff |alpha| <= A and |beta| <= A), App. A.9 (head mountings; digest A sec 4),
// ACE Sec 6.1.3 / Table 6-3 (tan = AF11 + AF12 N, AF11 = -0.62487, AF12 = 7.628e-5); digest B sec 6.2, digest I
// sec 1.1 and K16/K18, decision D-048.
// Requirements: GRO-4.2.4.2-R1..R4, GRO-4.2.4-R1, GRO-1.2.1-R1.
//
// Frames and units: Sun vector S_b in body axes (any length > 0; normalised here); head frame = App. A.9 (rows of
// body_to_head are the head axes in body, +Z = boresight); angles in rad.
//   head 0 (FSS1): Z 60 deg from +X_B toward +Z_B, X = +Y_B     head 1 (FSS2): Z 2 deg from +X_B toward -Z_B, X = +Y_B
// Per sample, for each head h in order 0, 1:
//   draws: z_a, z_b, z_fa, z_fb (normals), u_f (uniform), always, whatever shadow, power or fault
//   SS = body_to_head S_b / |S_b|
//   alpha = atan2(SS1, SS3) + M_a + D_a z_a,  beta = atan2(SS2, SS3) + M_b + D_b z_b     (noise before the FOV test,
//   alpha, beta = fault_perturb(fault_h, ., z_fa / z_fb)                                  as in the seed)
//   present = powered AND NOT shadow AND SS3 > 0 AND |alpha| <= A_a AND |beta| <= A_b  (inclusive; A = 32 deg)
//   counts  = round((tan alpha - AF11) / AF12), clamped to 0..16383 (14 bits), if present; else 0 (digest I)
// Faults (sim/devices/gro_fault.hpp) act on the head's reported counts and presence; units of bias/sigma: rad on
// both alpha and beta. FSS_ON = the electronics' power (set_power).
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>

#include "core/rng.hpp"
#include "devices/gro_fault.hpp"
#include "gro_icd_scales.h"

namespace sim {

constexpr int kGroFssHeads = 2;
/// AF11 = AF21 (Table 6-3): tan at count 0, -0.62487 (gro.dbc FSS_Hn_ALPHA/BETA offset)
constexpr double kGroFssTanOffset = GRO_ICD_FSS_FSS_H1_ALPHA_OFFSET;
/// AF12 = AF22 (Table 6-3): tan per count, 7.628e-5 (gro.dbc FSS_Hn_ALPHA/BETA factor)
constexpr double kGroFssTanLsb = GRO_ICD_FSS_FSS_H1_ALPHA_SCALE;
static_assert(GRO_ICD_FSS_FSS_H1_BETA_SCALE == kGroFssTanLsb && GRO_ICD_FSS_FSS_H2_ALPHA_SCALE == kGroFssTanLsb &&
                  GRO_ICD_FSS_FSS_H2_BETA_SCALE == kGroFssTanLsb &&
                  GRO_ICD_FSS_FSS_H1_BETA_OFFSET == kGroFssTanOffset &&
                  GRO_ICD_FSS_FSS_H2_ALPHA_OFFSET == kGroFssTanOffset &&
                  GRO_ICD_FSS_FSS_H2_BETA_OFFSET == kGroFssTanOffset,
              "gro.dbc: one AF11/AF12 for both heads and axes");
constexpr int kGroFssMaxCount = (1 << GRO_ICD_FSS_FSS_H1_ALPHA_BITS) - 1;  ///< 16383: 14-bit register (gro.dbc)
constexpr double kGroFssHalfFovRad = 32.0 * 3.14159265358979323846 / 180.0;  ///< Sec 1.2.1.4: 64 x 64 deg
/// 1-sigma angle noise per axis: the 0.019 deg "nominal accuracy" of Sec 1.2.1.4 read as 1-sigma [decision].
constexpr double kGroFssNoiseSigmaRad = 0.019 * 3.14159265358979323846 / 180.0;

/// Body -> head matrix of App. A.9 for head 0 (FSS1) or 1 (FSS2); throws std::out_of_range otherwise.
Eigen::Matrix3d gro_fss_mounting(int head);

/// Seed Sec 4.2.4.2.1: the spacecraft is in the Earth's shadow iff s.e >= sqrt(R^2 - Re^2)/R (s: unit vector to
/// the Sun, e: unit vector to the Earth's centre, R: distance to the Earth's centre, Re: Earth radius, R > Re).
bool gro_in_earth_shadow(const Eigen::Vector3d& sun_unit, const Eigen::Vector3d& earth_unit, double R_m, double Re_m);

/// tan(angle) -> register count: round((tan - offset) / lsb) (ties away from zero), clamped to [0, max]; NaN -> 0.
std::uint16_t gro_fss_tan_count(double tan_angle, double offset = kGroFssTanOffset, double lsb = kGroFssTanLsb,
                                int max_count = kGroFssMaxCount);

struct GroFssHeadConfig {
  Eigen::Matrix3d body_to_head = Eigen::Matrix3d::Identity();
  double noise_mean_alpha_rad = 0.0;  ///< M_alpha
  double noise_mean_beta_rad = 0.0;   ///< M_beta
  double noise_sigma_alpha_rad = kGroFssNoiseSigmaRad;  ///< D_alpha
  double noise_sigma_beta_rad = kGroFssNoiseSigmaRad;   ///< D_beta
  double half_fov_alpha_rad = kGroFssHalfFovRad;        ///< A_alpha
  double half_fov_beta_rad = kGroFssHalfFovRad;         ///< A_beta
};

struct GroFssConfig {
  GroFssConfig();  ///< heads with the App. A.9 mountings
  std::array<GroFssHeadConfig, kGroFssHeads> heads;
  double tan_offset = kGroFssTanOffset;
  double tan_lsb = kGroFssTanLsb;
  int max_count = kGroFssMaxCount;
  bool initial_power = true;
};

struct GroFssHeadSample {
  std::uint16_t alpha_counts = 0;  ///< FSS_Hn_ALPHA
  std::uint16_t beta_counts = 0;   ///< FSS_Hn_BETA
  std::uint8_t present = 0;        ///< FSS_Hn_PRS
  // Truth, computed whatever the presence.
  double alpha_rad = 0.0;  ///< alpha with noise (and fault perturbation)
  double beta_rad = 0.0;
  bool in_fov = false;     ///< SS3 > 0 and both angles within the half-FOV (ignores shadow and power)
};

struct GroFssSample {
  std::array<GroFssHeadSample, kGroFssHeads> heads{};
  std::uint8_t on = 0;  ///< FSS_ON
};

class GroFss {
 public:
  /// `rng` is this device's own stream, e.g. Rng::stream(seed, "gro.fss"). Throws std::invalid_argument for a
  /// non-positive LSB, max count or half-FOV, or a negative sigma.
  GroFss(const GroFssConfig& config, Rng rng);

  const GroFssConfig& config() const { return config_; }

  /// One sample: `sun_b` Sun vector in body (need not be unit), `shadow` the spacecraft is in the Earth's shadow.
  GroFssSample sample(const Eigen::Vector3d& sun_b, bool shadow);

  void set_power(bool on) { power_ = on; }
  bool power() const { return power_; }

  /// Fault of head 0..1 (bias/sigma in rad on alpha and beta). Throws for an invalid fault or index.
  void set_fault(int head, const DeviceFault& fault);
  const DeviceFault& fault(int head) const;

 private:
  GroFssConfig config_;
  Rng rng_;
  bool power_ = true;
  std::array<DeviceFault, kGroFssHeads> fault_{};
  std::array<GroFssHeadSample, kGroFssHeads> reported_{};
};

}  // namespace sim
