// Coarse Sun sensors (8 Adcole cosine cells) device model: body Sun vector, shadow and albedo -> CSS1..8 counts.
//
// Spec: HESSI seed §3.3 / Table 3-2 (8 CSS, 4 pi coverage, "a few degrees"), §4.2 (current ~ cos(angle), ~1.3 mA at
// normal incidence; albedo up to 37 % of full Sun), Table 7-2 (CSS1..8, 0-1.3 mA); digest P-04 (sf = 1.3e-3 A),
// P-05 (boresights), P-11 (albedo), §6.1 (uint16, LSB 25 nA, full scale 1.6384 mA, OCR-34), §7 CSS.
// Requirements: HESSI-3.2-R8, HESSI-3.3-R1, HESSI-4.2-R1, HESSI-4.2-R2.
//
// Forward model, per sensor i (body frame, SI units), sensors numbered CSS1..CSS8 = index 0..7:
//   I_i = sf_i * max(0, n_i . S_b) * sunlit  +  sf_i * f_albedo,i  +  n_i,       n_i ~ N(0, sigma^2)
//   f_albedo,i = E * max(0, n_i . nadir_b)       (E = AlbedoModel::earth_factor, 0..0.37; see env/albedo.hpp)
//   I_i clipped to [0, full_scale_A], counts = round(I_i / 25 nA) (ties away from zero), saturated to [0, 65535].
// Eight normals are drawn from `rng` per sample (CSS1 first), always, even when sigma = 0 or a sensor has failed, so
// the stream position does not depend on the configuration or the failure state.
// S_b is the unit Sun vector in body axes; sunlit is the sunlit fraction 0..1 (env/eclipse.hpp). Sensor
// self-shadowing by the spacecraft body is not modelled (the cells sit at the array tips).
// Failures (per sensor): kDead -> counts 0; kStuck -> counts = stuck_counts; both independent of the inputs.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>

#include "core/rng.hpp"
#include "hessi_icd_scales.h"

namespace sim {

constexpr int kCssCount = 8;
constexpr double kCssScaleA = 1.3e-3;              ///< P-04: full-Sun current at normal incidence
constexpr double kCssLsbA = HESSI_ICD_CSS_A_CSS1_SCALE;  ///< §6.1: A per count (25 nA, hessi.dbc CSS1..8)
constexpr double kCssFullScaleA = 65536.0 * kCssLsbA;   ///< §6.1 / OCR-34: 1.6384 mA (count 65535 = 1.638375 mA)
static_assert(HESSI_ICD_CSS_A_CSS2_SCALE == kCssLsbA && HESSI_ICD_CSS_A_CSS3_SCALE == kCssLsbA &&
                  HESSI_ICD_CSS_A_CSS4_SCALE == kCssLsbA && HESSI_ICD_CSS_B_CSS5_SCALE == kCssLsbA &&
                  HESSI_ICD_CSS_B_CSS6_SCALE == kCssLsbA && HESSI_ICD_CSS_B_CSS7_SCALE == kCssLsbA &&
                  HESSI_ICD_CSS_B_CSS8_SCALE == kCssLsbA,
              "CoarseSunSensors: one lsb_A for CSS1..8");
constexpr double kCssNoiseSigmaA = 1.0e-6;         ///< digest §7: sigma ~ 1 uA

/// P-05 boresights (body frame): two per array tip, canted +-35.26 deg = atan(1/sqrt 2) out of the array plane;
/// arrays on +X, +Y, -X, -Y; odd sensors tilted towards +Z_B. n = (cos e cos psi, cos e sin psi, +-sin e) with
/// cos e = sqrt(2/3) = 0.816497, sin e = sqrt(1/3) = 0.577350.
std::array<Eigen::Vector3d, kCssCount> css_boresights_p05();

enum class CssFailure { kNone, kDead, kStuck };

struct CssConfig {
  std::array<Eigen::Vector3d, kCssCount> boresights = css_boresights_p05();  ///< normalised by the constructor
  std::array<double, kCssCount> scale_A = {kCssScaleA, kCssScaleA, kCssScaleA, kCssScaleA,
                                           kCssScaleA, kCssScaleA, kCssScaleA, kCssScaleA};  ///< sf_i
  double noise_sigma_A = kCssNoiseSigmaA;
  double full_scale_A = kCssFullScaleA;
  double lsb_A = kCssLsbA;
  std::array<CssFailure, kCssCount> failure = {};     ///< all kNone
  std::array<std::uint16_t, kCssCount> stuck_counts = {};
};

struct CssSample {
  std::array<std::uint16_t, kCssCount> counts{};  ///< CSS1..CSS8 raw ADC counts (what goes on the bus)
  std::array<double, kCssCount> current_A{};      ///< analog current after clipping (truth log); failed: counts*LSB
};

class CoarseSunSensors {
 public:
  /// Throws std::invalid_argument for a zero boresight, a non-positive scale/LSB/full scale or a negative sigma.
  explicit CoarseSunSensors(const CssConfig& config = CssConfig{});

  const CssConfig& config() const { return config_; }

  /// Noise-free, unclipped analog currents (A): direct Sun plus albedo.
  std::array<double, kCssCount> currents_A(const Eigen::Vector3d& S_b, double sunlit, const Eigen::Vector3d& nadir_b,
                                           double albedo_earth_factor) const;

  /// Full sample: draws 8 normals from `rng`, clips, quantises, applies failures.
  CssSample sample(const Eigen::Vector3d& S_b, double sunlit, const Eigen::Vector3d& nadir_b,
                   double albedo_earth_factor, Rng& rng) const;

  /// Noise-free sample (deterministic; does not touch any stream).
  CssSample sample_noiseless(const Eigen::Vector3d& S_b, double sunlit, const Eigen::Vector3d& nadir_b,
                             double albedo_earth_factor) const;

  /// Sets sensor `index` (0..7 = CSS1..CSS8) to a failure mode; `stuck_counts` is used by kStuck. Throws
  /// std::out_of_range for a bad index. kNone restores the sensor.
  void set_failure(int index, CssFailure mode, std::uint16_t stuck_counts = 0);

 private:
  CssSample encode(const std::array<double, kCssCount>& current_A) const;

  CssConfig config_;
};

}  // namespace sim
