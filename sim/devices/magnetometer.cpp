// Three-axis magnetometer device model. See magnetometer.hpp.
#include "devices/magnetometer.hpp"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace sim {

std::int16_t adc_signed16(double value, double lsb) {
  const double c = std::round(value / lsb);
  if (std::isnan(c)) {
    return 0;
  }
  return static_cast<std::int16_t>(std::clamp(c, -32768.0, 32767.0));
}

std::uint16_t adc_unsigned16(double value, double lsb) {
  const double c = std::round(value / lsb);
  if (std::isnan(c)) {
    return 0;
  }
  return static_cast<std::uint16_t>(std::clamp(c, 0.0, 65535.0));
}

Magnetometer::Magnetometer(const MagnetometerConfig& config) : config_(config) {
  if (!(config.scale_T_per_V.minCoeff() > 0.0) || !(config.field_lsb_V > 0.0) ||
      !(config.temperature_lsb_V > 0.0) || !(config.full_scale_V > 0.0) || !(config.noise_sigma_T >= 0.0)) {
    throw std::invalid_argument("Magnetometer: scale, LSBs and full scale must be positive, sigma >= 0");
  }
  const Eigen::Matrix3d af = config.alignment * config.scale_T_per_V.asDiagonal();
  const Eigen::FullPivLU<Eigen::Matrix3d> lu(af);
  if (!lu.isInvertible()) {
    throw std::invalid_argument("Magnetometer: A*F must be invertible");
  }
  af_inv_ = lu.inverse();
}

Eigen::Vector3d Magnetometer::analog_voltages(const Eigen::Vector3d& B_b_T, const Eigen::Vector3d& I_applied_A,
                                              const Eigen::Vector3d& noise_T) const {
  return af_inv_ * (B_b_T + noise_T) + config_.bias_V + config_.tqr_coupling_V_per_A * I_applied_A;
}

MagnetometerSample Magnetometer::encode(const Eigen::Vector3d& volts) const {
  MagnetometerSample s;
  const double fs = config_.full_scale_V;
  for (int i = 0; i < 3; ++i) {
    const double v = std::clamp(volts[i], -fs, fs);  // NaN passes through and encodes as 0
    s.field_V[i] = v;
    s.field_counts[static_cast<std::size_t>(i)] = adc_signed16(v, config_.field_lsb_V);
  }
  s.temperature_counts = adc_unsigned16(config_.temperature_V, config_.temperature_lsb_V);
  return s;
}

MagnetometerSample Magnetometer::sample(const Eigen::Vector3d& B_b_T, const Eigen::Vector3d& I_applied_A,
                                        Rng& rng) const {
  Eigen::Vector3d n;
  n.x() = config_.noise_sigma_T * rng.gaussian();
  n.y() = config_.noise_sigma_T * rng.gaussian();
  n.z() = config_.noise_sigma_T * rng.gaussian();
  return encode(analog_voltages(B_b_T, I_applied_A, n));
}

MagnetometerSample Magnetometer::sample_noiseless(const Eigen::Vector3d& B_b_T,
                                                  const Eigen::Vector3d& I_applied_A) const {
  return encode(analog_voltages(B_b_T, I_applied_A));
}

}  // namespace sim
