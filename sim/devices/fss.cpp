// Fine Sun sensor device model. See fss.hpp.
#include "devices/fss.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "devices/magnetometer.hpp"  // adc_signed16, adc_unsigned16: the project's one ADC rounding rule (D-025)

namespace sim {

namespace {
constexpr double kTwoPi = 6.283185307179586476925;
}  // namespace

Eigen::Vector2d fss_image_plane(double alpha_rad, double beta_rad, double refractive_index, double thickness_sq) {
  const double u = std::tan(alpha_rad);
  const double v = std::tan(beta_rad);
  const double n2 = refractive_index * refractive_index;
  const double d = std::sqrt(thickness_sq) / std::sqrt(1.0 + (n2 - 1.0) * (u * u + v * v) / n2);
  return Eigen::Vector2d(u * d / refractive_index, v * d / refractive_index);
}

double fss_total_count(double image_coord, double pitch, double half_range) {
  return (image_coord + half_range) / pitch;
}

int fss_coarse_decimal(double total_count, double misregistration_cycles) {
  const double c = std::floor(2.0 * (total_count + misregistration_cycles));
  if (std::isnan(c)) {
    return 0;
  }
  return static_cast<int>(std::clamp(c, 0.0, 63.0));
}

std::uint8_t gray_encode6(int n) {
  const int b = std::clamp(n, 0, 63);
  return static_cast<std::uint8_t>(b ^ (b >> 1));
}

FineSunSensor::FineSunSensor(const FssConfig& config) : config_(config) {
  if (!(config.refractive_index > 0.0) || !(config.thickness_sq > 0.0) || !(config.pitch > 0.0) ||
      !(config.half_range > 0.0) || !(config.lsb_V > 0.0) || !(config.full_scale_V > 0.0) ||
      !(config.amplitude_V >= 0.0) || !(config.noise_sigma_inner_rad >= 0.0) ||
      !(config.noise_sigma_outer_rad >= 0.0) || !(config.soh_lsb_V > 0.0)) {
    throw std::invalid_argument("FineSunSensor: optical constants, pitch, range, LSB, full scale must be positive");
  }
}

FssSample FineSunSensor::produce(const Eigen::Vector3d& S_b, double sunlit, double noise_alpha, double noise_beta) {
  const Eigen::Vector3d s = config_.body_to_sensor * S_b;
  FssSample out;
  // True aspect angles and the cone angle that selects the noise level.
  const double cone = std::atan2(std::hypot(s.x(), s.y()), s.z());
  const double sigma = cone <= config_.inner_cone_rad ? config_.noise_sigma_inner_rad : config_.noise_sigma_outer_rad;
  out.alpha_rad = std::atan2(s.x(), s.z()) + sigma * noise_alpha;
  out.beta_rad = std::atan2(s.y(), s.z()) + sigma * noise_beta;

  const bool front = s.z() > 0.0;
  if (front) {
    const Eigen::Vector2d xy = fss_image_plane(out.alpha_rad - config_.alpha0_rad, out.beta_rad - config_.beta0_rad,
                                               config_.refractive_index, config_.thickness_sq);
    out.image_x = xy.x();
    out.image_y = xy.y();
    out.count_x = fss_total_count(xy.x(), config_.pitch, config_.half_range);
    out.count_y = fss_total_count(xy.y(), config_.pitch, config_.half_range);
  }
  const double lit = std::clamp(sunlit, 0.0, 1.0);
  const bool in_fov = front && std::abs(out.image_x) < config_.half_range && std::abs(out.image_y) < config_.half_range;
  out.spi = (in_fov && lit >= config_.spi_min_sunlit) ? 1 : 0;
  out.soh_counts = adc_unsigned16(config_.soh_V, config_.soh_lsb_V);
  if (out.spi == 0) {
    return out;  // no light on the reticle: codes 0, voltages 0
  }
  out.coarse_x = gray_encode6(fss_coarse_decimal(out.count_x, config_.coarse_misregistration_x_cycles));
  out.coarse_y = gray_encode6(fss_coarse_decimal(out.count_y, config_.coarse_misregistration_y_cycles));
  const double amp = config_.amplitude_V * lit;
  const double fs = config_.full_scale_V;
  const double px = kTwoPi * out.count_x;
  const double py = kTwoPi * out.count_y;
  out.sin_x = adc_signed16(std::clamp(amp * std::sin(px), -fs, fs), config_.lsb_V);
  out.cos_x = adc_signed16(std::clamp(amp * std::cos(px), -fs, fs), config_.lsb_V);
  out.sin_y = adc_signed16(std::clamp(amp * std::sin(py), -fs, fs), config_.lsb_V);
  out.cos_y = adc_signed16(std::clamp(amp * std::cos(py), -fs, fs), config_.lsb_V);
  return out;
}

FssSample FineSunSensor::sample(const Eigen::Vector3d& S_b, double sunlit, Rng& rng) {
  const double na = rng.gaussian();
  const double nb = rng.gaussian();
  if (failed_) {
    FssSample frozen = last_;
    frozen.spi = 0;
    frozen.soh_counts = adc_unsigned16(config_.soh_failed_V, config_.soh_lsb_V);
    return frozen;
  }
  last_ = produce(S_b, sunlit, na, nb);
  return last_;
}

FssSample FineSunSensor::sample_noiseless(const Eigen::Vector3d& S_b, double sunlit) {
  if (failed_) {
    FssSample frozen = last_;
    frozen.spi = 0;
    frozen.soh_counts = adc_unsigned16(config_.soh_failed_V, config_.soh_lsb_V);
    return frozen;
  }
  last_ = produce(S_b, sunlit, 0.0, 0.0);
  return last_;
}

}  // namespace sim
