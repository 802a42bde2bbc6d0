// Three-axis magnetometer (Ithaco) device model: true body field -> MAG1..3 field counts + temperature counts.
//
// Spec: HESSI seed §3.3 (3-sigma accuracy 4 mG, range +-600 mG), §4.1.1 (B = A F (V_B - V_bias - C_TQR I_M),
// which this model inverts), Table 7-2 (MAG1..3, +-5 V), §7.3 (MAG temperature 0-5 V, nominal 2.5 V);
// digest P-07 (A = I, F = 1.2e-5 T/V, sigma = 1.333e-7 T), P-21 (TQR->MAG coupling), §6.1 (ADC encodings), §7 MAG.
// Requirements: HESSI-3.3-R3, HESSI-4.1.1-R1/R2/R6.
//
// Forward model (per sample, body frame, SI units):
//   V = (A F)^-1 (B_b + n) + V_bias + C_true I_applied          [V]
//   n ~ N(0, sigma^2) per axis (three draws from `rng`, x then y then z, always drawn even when sigma = 0 so that
//   the stream position does not depend on the configuration)
//   V clipped to +-full_scale_V, then counts = round(V / (5/32768 V)) (ties away from zero), saturated to int16.
// A maps sensor axes to body axes (the FSW applies B = A F V), F = diag(scale_T_per_V).
// Temperature channel: constant temperature_V, counts = round(V / (5/65536 V)) saturated to [0, 65535].
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>

#include "core/rng.hpp"
#include "hessi_icd_scales.h"

namespace sim {

// The ADC LSBs are the scales hessi.dbc states (issue 12: the DBC is the single source of scale factors).
constexpr double kMagFieldLsbV = HESSI_ICD_MAG_MAG1_SCALE;           ///< V per count, MAG1..3 (int16), 5/32768
constexpr double kMagTemperatureLsbV = HESSI_ICD_MAG_MAG_TEMP_SCALE;  ///< V per count, MAG_TEMP (uint16), 5/65536
static_assert(HESSI_ICD_MAG_MAG2_SCALE == kMagFieldLsbV && HESSI_ICD_MAG_MAG3_SCALE == kMagFieldLsbV,
              "Magnetometer: one field_lsb_V for MAG1..3");
constexpr double kMagFullScaleV = 5.0;                 ///< analog output range +-5 V (Table 7-2)
constexpr double kMagScaleTPerV = 1.2e-5;              ///< P-07: +-600 mG over +-5 V
constexpr double kMagNoiseSigmaT = 1.333e-7;           ///< P-07: 4 mG 3-sigma

/// Digest P-21 proposal for the true TQR -> MAG coupling (V/A), MAG on the -X_B face ~0.6 m from the rods.
/// Use as MagnetometerConfig::tqr_coupling_V_per_A for the "coupled" scenarios (S-12); default is zero.
inline const Eigen::Matrix3d kMagTqrCouplingP21 =
    (Eigen::Matrix3d() << 6.0, 0.8, -0.5, 0.8, -3.0, 0.3, -0.5, 0.3, -3.0).finished();

struct MagnetometerConfig {
  Eigen::Matrix3d alignment = Eigen::Matrix3d::Identity();                  ///< A, sensor -> body
  Eigen::Vector3d scale_T_per_V = Eigen::Vector3d::Constant(kMagScaleTPerV);  ///< diagonal of F
  Eigen::Vector3d bias_V = Eigen::Vector3d::Zero();                         ///< true V_bias
  double noise_sigma_T = kMagNoiseSigmaT;                                   ///< per axis, 1-sigma
  Eigen::Matrix3d tqr_coupling_V_per_A = Eigen::Matrix3d::Zero();           ///< C_true
  double temperature_V = 2.5;                                               ///< §7.3 nominal
  double full_scale_V = kMagFullScaleV;                                     ///< clip level
  double field_lsb_V = kMagFieldLsbV;
  double temperature_lsb_V = kMagTemperatureLsbV;
};

struct MagnetometerSample {
  std::array<std::int16_t, 3> field_counts{};  ///< MAG1, MAG2, MAG3
  std::uint16_t temperature_counts = 0;        ///< MAG_TEMP
  Eigen::Vector3d field_V = Eigen::Vector3d::Zero();  ///< analog voltages after clipping (for truth logs)
};

/// Signed 16-bit ADC: round(value / lsb), ties away from zero, saturated to [-32768, 32767]; NaN -> 0.
std::int16_t adc_signed16(double value, double lsb);
/// Unsigned 16-bit ADC: round(value / lsb), saturated to [0, 65535]; NaN -> 0.
std::uint16_t adc_unsigned16(double value, double lsb);

class Magnetometer {
 public:
  /// Throws std::invalid_argument if A F is singular or a scale/LSB is not positive.
  explicit Magnetometer(const MagnetometerConfig& config = MagnetometerConfig{});

  const MagnetometerConfig& config() const { return config_; }

  /// Unclipped analog output (V) for a given true body field (T), applied rod currents (A) and noise (T).
  Eigen::Vector3d analog_voltages(const Eigen::Vector3d& B_b_T, const Eigen::Vector3d& I_applied_A,
                                  const Eigen::Vector3d& noise_T = Eigen::Vector3d::Zero()) const;

  /// Full sample: draws noise from `rng`, clips, quantises field and temperature.
  MagnetometerSample sample(const Eigen::Vector3d& B_b_T, const Eigen::Vector3d& I_applied_A, Rng& rng) const;

  /// Noise-free sample (deterministic; does not touch any stream).
  MagnetometerSample sample_noiseless(const Eigen::Vector3d& B_b_T, const Eigen::Vector3d& I_applied_A) const;

 private:
  MagnetometerSample encode(const Eigen::Vector3d& volts) const;

  MagnetometerConfig config_;
  Eigen::Matrix3d af_inv_;  // (A F)^-1, V/T
};

}  // namespace sim
