// Mean-Sun model. See sun.hpp.
#include "env/sun.hpp"

#include <cmath>
#include <stdexcept>

namespace sim {

double sun_mean_longitude_j2000(double days_since_j2000) {
  constexpr double kDeg = 0.017453292519943295;
  constexpr double kTwoPi = 6.283185307179586476925;
  double l = std::fmod((280.460 + 0.9856474 * days_since_j2000) * kDeg, kTwoPi);
  if (l < 0.0) {
    l += kTwoPi;
  }
  return l;
}

SunModel::SunModel(const SunConfig& config) : config_(config) {
  if (!(config.distance_m > 0.0)) {
    throw std::invalid_argument("SunModel: distance must be positive");
  }
  cos_eps_ = std::cos(config.obliquity_rad);
  sin_eps_ = std::sin(config.obliquity_rad);
}

double SunModel::ecliptic_longitude(double t_s) const {
  return config_.ecliptic_longitude0_rad + config_.rate_rad_per_s * t_s;
}

Eigen::Vector3d SunModel::direction_eci(double t_s) const {
  const double l = ecliptic_longitude(t_s);
  const double c = std::cos(l);
  const double s = std::sin(l);
  return Eigen::Vector3d(c, cos_eps_ * s, sin_eps_ * s);  // unit by construction
}

Eigen::Vector3d SunModel::position_eci(double t_s) const { return config_.distance_m * direction_eci(t_s); }

Eigen::Vector3d SunModel::direction_from(const Eigen::Vector3d& r_eci_m, double t_s) const {
  return (position_eci(t_s) - r_eci_m).normalized();
}

}  // namespace sim
