// Coarse Sun sensors device model. See css.hpp.
#include "devices/css.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "devices/magnetometer.hpp"  // adc_unsigned16: the project's one ADC rounding rule (D-025)

namespace sim {

std::array<Eigen::Vector3d, kCssCount> css_boresights_p05() {
  const double ce = std::sqrt(2.0 / 3.0);
  const double se = std::sqrt(1.0 / 3.0);
  return {Eigen::Vector3d(ce, 0.0, se),  Eigen::Vector3d(ce, 0.0, -se),  Eigen::Vector3d(0.0, ce, se),
          Eigen::Vector3d(0.0, ce, -se), Eigen::Vector3d(-ce, 0.0, se),  Eigen::Vector3d(-ce, 0.0, -se),
          Eigen::Vector3d(0.0, -ce, se), Eigen::Vector3d(0.0, -ce, -se)};
}

CoarseSunSensors::CoarseSunSensors(const CssConfig& config) : config_(config) {
  if (!(config.lsb_A > 0.0) || !(config.full_scale_A > 0.0) || !(config.noise_sigma_A >= 0.0)) {
    throw std::invalid_argument("CoarseSunSensors: LSB and full scale must be positive, sigma >= 0");
  }
  for (int i = 0; i < kCssCount; ++i) {
    const auto k = static_cast<std::size_t>(i);
    const double n = config_.boresights[k].norm();
    if (!(n > 0.0) || !(config_.scale_A[k] > 0.0)) {
      throw std::invalid_argument("CoarseSunSensors: boresights must be non-zero and scale factors positive");
    }
    config_.boresights[k] /= n;
  }
}

std::array<double, kCssCount> CoarseSunSensors::currents_A(const Eigen::Vector3d& S_b, double sunlit,
                                                           const Eigen::Vector3d& nadir_b,
                                                           double albedo_earth_factor) const {
  std::array<double, kCssCount> current{};
  const double lit = std::clamp(sunlit, 0.0, 1.0);
  for (std::size_t k = 0; k < current.size(); ++k) {
    const Eigen::Vector3d& n = config_.boresights[k];
    const double direct = std::max(0.0, n.dot(S_b)) * lit;
    const double albedo = albedo_earth_factor * std::max(0.0, n.dot(nadir_b));
    current[k] = config_.scale_A[k] * (direct + albedo);
  }
  return current;
}

CssSample CoarseSunSensors::encode(const std::array<double, kCssCount>& current_A) const {
  CssSample s;
  for (std::size_t k = 0; k < current_A.size(); ++k) {
    switch (config_.failure[k]) {
      case CssFailure::kDead:
        s.counts[k] = 0;
        s.current_A[k] = 0.0;
        break;
      case CssFailure::kStuck:
        s.counts[k] = config_.stuck_counts[k];
        s.current_A[k] = config_.stuck_counts[k] * config_.lsb_A;
        break;
      case CssFailure::kNone:
      default: {
        const double i = std::clamp(current_A[k], 0.0, config_.full_scale_A);  // NaN passes and encodes as 0
        s.current_A[k] = i;
        s.counts[k] = adc_unsigned16(i, config_.lsb_A);
        break;
      }
    }
  }
  return s;
}

CssSample CoarseSunSensors::sample(const Eigen::Vector3d& S_b, double sunlit, const Eigen::Vector3d& nadir_b,
                                   double albedo_earth_factor, Rng& rng) const {
  std::array<double, kCssCount> current = currents_A(S_b, sunlit, nadir_b, albedo_earth_factor);
  for (double& i : current) {
    i += config_.noise_sigma_A * rng.gaussian();
  }
  return encode(current);
}

CssSample CoarseSunSensors::sample_noiseless(const Eigen::Vector3d& S_b, double sunlit,
                                             const Eigen::Vector3d& nadir_b, double albedo_earth_factor) const {
  return encode(currents_A(S_b, sunlit, nadir_b, albedo_earth_factor));
}

void CoarseSunSensors::set_failure(int index, CssFailure mode, std::uint16_t stuck_counts) {
  if (index < 0 || index >= kCssCount) {
    throw std::out_of_range("CoarseSunSensors::set_failure: index must be 0..7");
  }
  const auto k = static_cast<std::size_t>(index);
  config_.failure[k] = mode;
  config_.stuck_counts[k] = stuck_counts;
}

}  // namespace sim
