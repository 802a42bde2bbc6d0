// Fine Sun sensor (Adcole digital/analog two-axis) device model: body Sun vector -> Gray coarse words, sin/cos fine
// voltages (int16 counts) and the SPI bit, per axis alpha (x) and beta (y).
//
// Spec: HESSI seed §3.3 (primary Sun sensor, +-32 deg FOV, 3-sigma 0.05 deg inside a 10 deg cone, 0.1 deg outside),
// §4.3 (6-bit Gray coarse code, analog sin/cos, SPI), Table 7-2 (coarsex/y, sinx/cosx/siny/cosy +-5 V, FSS_SPI);
// digest E-FSS "Inverse (simulator forward model; closed form)" and its golden table, P-09 (frame = body, alpha0 =
// beta0 = 0, A_fss = 4.0 V, noise, misregistration), §6.1 (int16 LSB 5/32768 V; Gray raw 0..63), §7 FSS.
// Requirements: HESSI-3.3-R2, HESSI-4.3-R1 (and the encoding the FSW inverts under HESSI-4.3-R2..R9).
//
// Forward model, per sample (sensor frame = body_to_sensor * body; default identity: boresight +Z_B, alpha about Y_B
// with tan alpha = S_x/S_z, beta about X_B with tan beta = S_y/S_z):
//   alpha_t = atan2(S_x, S_z), beta_t = atan2(S_y, S_z)                            true aspect angles
//   alpha   = alpha_t + n_a,    beta = beta_t + n_b,  n ~ N(0, sigma^2)           sigma = 0.0167 deg if the Sun is
//             within 10 deg of the boresight (acos S_z <= 10 deg), 0.033 deg outside (P-09; 3 sigma 0.05 / 0.1 deg)
//   alpha'  = alpha - alpha0,   beta' = beta - beta0     (the FSW adds alpha0, beta0 back, HESSI-4.3-R6)
//   u = tan alpha', v = tan beta', D = t / sqrt(1 + (n^2 - 1)(u^2 + v^2)/n^2), X = u D / n, Y = v D / n
//                                                     (n = 1.4553, t^2 = 0.202644: inverse of HESSI-4.3-R6)
//   N = (X + 0.176) / 0.011                          (inverse of HESSI-4.3-R5; 0 <= N < 32 inside the FOV)
//   N_d = clamp(floor(2 (N + delta)), 0, 63), gray = N_d XOR (N_d >> 1)   (delta = coarse misregistration, cycles)
//   V_sin = A f sin(2 pi N), V_cos = A f cos(2 pi N)   (A = 4.0 V, f = sunlit fraction), clipped to +-5 V, then
//   counts = round(V / (5/32768 V)) (ties away from zero), saturated to int16
//   SPI = 1 iff f >= spi_min_sunlit AND S_z > 0 AND |X| < 0.176 AND |Y| < 0.176  (cylindrical shadow: f = 0 or 1)
// When SPI = 0 (eclipse, Sun behind the sensor or outside the +-32 deg square FOV) no light reaches the reticle:
// coarse codes 0 and all four voltages 0 V (the "zero" option; the FSW must gate on SPI, HESSI-4.3-R8).
// Two normals are drawn from `rng` per sample (alpha first), always, whatever the state, so the stream position
// does not depend on geometry, configuration or failure.
// Failure: set_failed(true) makes every later sample return SPI 0 with the coarse codes and voltages frozen at the
// last sample produced before the failure (all zero if there was none) -- digest S-09. set_failed(false) restores.
// State of health (seed §7.3 FSS_SOH, 0-5 V, nominal 3.5 V): constant soh_V while working, soh_failed_V (0 V: the
// seed gives no failure value; a dead sensor's line reads 0 V [decision D-092]) while failed;
// counts = round(V / (5/65536 V)) saturated to [0, 65535], whatever the Sun geometry.
// Units: rad, V; the image-plane coordinates X, Y are in the sensor's own normalised units (E-FSS).
#pragma once

#include <Eigen/Core>
#include <cstdint>

#include "core/rng.hpp"
#include "hessi_icd_scales.h"

namespace sim {

constexpr double kFssRefractiveIndex = 1.4553;   ///< n (E-FSS: 1.117898 = n^2 - 1)
constexpr double kFssThicknessSq = 0.202644;     ///< t^2
constexpr double kFssPitch = 0.011;              ///< image-plane units per fine cycle (HESSI-4.3-R5)
constexpr double kFssHalfRange = 0.176;          ///< |X|, |Y| limit: +-32.0 deg
constexpr double kFssAmplitudeV = 4.0;           ///< P-09
constexpr double kFssLsbV = HESSI_ICD_FSS_ANA_SINX_SCALE;  ///< §6.1: V per count (5/32768, hessi.dbc SINX..COSY)
static_assert(HESSI_ICD_FSS_ANA_COSX_SCALE == kFssLsbV && HESSI_ICD_FSS_ANA_SINY_SCALE == kFssLsbV &&
                  HESSI_ICD_FSS_ANA_COSY_SCALE == kFssLsbV,
              "FineSunSensor: one lsb_V for SINX, COSX, SINY, COSY");
constexpr double kFssFullScaleV = 5.0;           ///< Table 7-2: +-5 V
constexpr double kFssNoiseInnerSigmaRad = 0.0167 * 0.017453292519943295;  ///< P-09: 1 sigma inside the cone
constexpr double kFssNoiseOuterSigmaRad = 0.033 * 0.017453292519943295;   ///< P-09: 1 sigma outside
constexpr double kFssInnerConeRad = 10.0 * 0.017453292519943295;          ///< HESSI-3.3-R2: 10 deg cone
constexpr double kFssSohLsbV = HESSI_ICD_FSS_DIG_FSS_SOH_SCALE;  ///< V per count, FSS_SOH (uint16), 5/65536
constexpr double kFssSohNominalV = 3.5;                          ///< seed §7.3: FSS_SOH nominal 3.5 V

/// Inverse E-FSS (closed form): sensor aspect angles alpha', beta' (rad, |.| < 90 deg) -> image-plane (X, Y).
Eigen::Vector2d fss_image_plane(double alpha_rad, double beta_rad, double refractive_index = kFssRefractiveIndex,
                                double thickness_sq = kFssThicknessSq);

/// Total count N = (X + half_range) / pitch (inverse of HESSI-4.3-R5).
double fss_total_count(double image_coord, double pitch = kFssPitch, double half_range = kFssHalfRange);

/// Coarse decimal N_d = clamp(floor(2 (N + misregistration_cycles)), 0, 63); NaN -> 0.
int fss_coarse_decimal(double total_count, double misregistration_cycles = 0.0);

/// 6-bit binary -> Gray: n XOR (n >> 1), n clamped to 0..63.
std::uint8_t gray_encode6(int n);

struct FssConfig {
  Eigen::Matrix3d body_to_sensor = Eigen::Matrix3d::Identity();  ///< P-09: FSS frame = body frame
  double alpha0_rad = 0.0;                                       ///< Adcole offsets (P-09: 0)
  double beta0_rad = 0.0;
  double refractive_index = kFssRefractiveIndex;
  double thickness_sq = kFssThicknessSq;
  double pitch = kFssPitch;
  double half_range = kFssHalfRange;
  double amplitude_V = kFssAmplitudeV;
  double lsb_V = kFssLsbV;
  double full_scale_V = kFssFullScaleV;
  double noise_sigma_inner_rad = kFssNoiseInnerSigmaRad;
  double noise_sigma_outer_rad = kFssNoiseOuterSigmaRad;
  double inner_cone_rad = kFssInnerConeRad;
  double coarse_misregistration_x_cycles = 0.0;  ///< P-09 robustness tests: |delta| <= 0.2
  double coarse_misregistration_y_cycles = 0.0;
  double spi_min_sunlit = 0.5;                   ///< SPI threshold on the sunlit fraction
  double soh_V = kFssSohNominalV;                ///< FSS_SOH while working (§7.3 nominal)
  double soh_failed_V = 0.0;                     ///< FSS_SOH while failed [decision D-092]
  double soh_lsb_V = kFssSohLsbV;
};

struct FssSample {
  // Raw outputs (what goes on the bus).
  std::uint8_t coarse_x = 0;  ///< 6-bit Gray, alpha axis
  std::uint8_t coarse_y = 0;  ///< 6-bit Gray, beta axis
  std::int16_t sin_x = 0;
  std::int16_t cos_x = 0;
  std::int16_t sin_y = 0;
  std::int16_t cos_y = 0;
  std::uint8_t spi = 0;       ///< FSS_SPI
  std::uint16_t soh_counts = 0;  ///< FSS_SOH (seed §7.3)
  // Truth (for logs and tests), computed even when SPI = 0.
  double alpha_rad = 0.0;     ///< true aspect angle plus noise (what the FSW should decode, offsets included)
  double beta_rad = 0.0;
  double image_x = 0.0;       ///< X, Y of the encoded angles
  double image_y = 0.0;
  double count_x = 0.0;       ///< N_x, N_y
  double count_y = 0.0;
};

class FineSunSensor {
 public:
  /// Throws std::invalid_argument for non-positive optical constants, pitch, range, LSB or full scale, or a
  /// negative amplitude or sigma.
  explicit FineSunSensor(const FssConfig& config = FssConfig{});

  const FssConfig& config() const { return config_; }

  /// Full sample: draws 2 normals from `rng`. `S_b` unit Sun vector in body axes; `sunlit` fraction 0..1.
  FssSample sample(const Eigen::Vector3d& S_b, double sunlit, Rng& rng);

  /// Noise-free sample (does not touch any stream; still subject to the failure state).
  FssSample sample_noiseless(const Eigen::Vector3d& S_b, double sunlit);

  /// Dead sensor from now on (SPI 0, outputs frozen at the last values), or restored.
  void set_failed(bool failed) { failed_ = failed; }
  bool failed() const { return failed_; }

 private:
  FssSample produce(const Eigen::Vector3d& S_b, double sunlit, double noise_alpha, double noise_beta);

  FssConfig config_;
  bool failed_ = false;
  FssSample last_{};
};

}  // namespace sim
