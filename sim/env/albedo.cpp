// Earth albedo model. See albedo.hpp.
#include "env/albedo.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace sim {

AlbedoModel::AlbedoModel(const AlbedoConfig& config) : config_(config) {
  if (!(config.peak_fraction >= 0.0 && config.peak_fraction <= 1.0) || !(config.reference_radius_m > 0.0)) {
    throw std::invalid_argument("AlbedoModel: peak fraction must be in [0, 1], reference radius positive");
  }
}

double AlbedoModel::earth_factor(const Eigen::Vector3d& r_eci_m, const Eigen::Vector3d& sun_dir_eci) const {
  if (!config_.enabled) {
    return 0.0;
  }
  const double r2 = r_eci_m.squaredNorm();
  const double rs = std::sqrt(r2) * sun_dir_eci.norm();
  if (!(rs > 0.0)) {
    return 0.0;
  }
  const double cos_zenith = r_eci_m.dot(sun_dir_eci) / rs;
  if (!(cos_zenith > 0.0)) {
    return 0.0;
  }
  const double disc = std::min(1.0, config_.reference_radius_m * config_.reference_radius_m / r2);
  return config_.peak_fraction * disc * std::min(1.0, cos_zenith);
}

double AlbedoModel::sensor_fraction(double earth_factor, const Eigen::Vector3d& boresight,
                                    const Eigen::Vector3d& nadir) {
  return earth_factor * std::max(0.0, boresight.dot(nadir));
}

}  // namespace sim
