// Earth shadow models. See eclipse.hpp.
#include "env/eclipse.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace sim {

bool in_cylindrical_shadow(const Eigen::Vector3d& r_eci_m, const Eigen::Vector3d& sun_dir_eci,
                           double earth_radius_m) {
  const double n = sun_dir_eci.norm();
  if (!(n > 0.0)) {
    return false;
  }
  const Eigen::Vector3d s = sun_dir_eci / n;
  const double along = r_eci_m.dot(s);
  if (along >= 0.0) {
    return false;  // day side (or the terminator plane)
  }
  return (r_eci_m - along * s).squaredNorm() < earth_radius_m * earth_radius_m;
}

double sunlit_fraction_conical(const Eigen::Vector3d& r_eci_m, const Eigen::Vector3d& sun_pos_eci_m,
                               double earth_radius_m, double sun_radius_m) {
  constexpr double kPi = 3.14159265358979323846;
  const double r = r_eci_m.norm();
  if (!(r > earth_radius_m)) {
    return 0.0;
  }
  const Eigen::Vector3d to_sun = sun_pos_eci_m - r_eci_m;
  const double d_sun = to_sun.norm();
  if (!(d_sun > sun_radius_m)) {
    return 1.0;  // degenerate: observer inside the Sun
  }
  const double a = std::asin(sun_radius_m / d_sun);  // apparent Sun radius
  const double b = std::asin(earth_radius_m / r);    // apparent Earth radius
  const Eigen::Vector3d to_earth = -r_eci_m;
  const double c = std::atan2(to_earth.cross(to_sun).norm(), to_earth.dot(to_sun));  // separation, well conditioned
  if (c >= a + b) {
    return 1.0;
  }
  if (c <= b - a) {
    return 0.0;
  }
  if (c <= a - b) {
    return 1.0 - (b * b) / (a * a);
  }
  const double x = (c * c + a * a - b * b) / (2.0 * c);
  const double y = std::sqrt(std::max(0.0, a * a - x * x));
  const double area = a * a * std::acos(std::clamp(x / a, -1.0, 1.0)) +
                      b * b * std::acos(std::clamp((c - x) / b, -1.0, 1.0)) - c * y;
  return std::clamp(1.0 - area / (kPi * a * a), 0.0, 1.0);
}

Eclipse::Eclipse(const EclipseConfig& config) : config_(config) {
  if (!(config.earth_radius_m > 0.0) || !(config.sun_radius_m > 0.0)) {
    throw std::invalid_argument("Eclipse: radii must be positive");
  }
}

double Eclipse::sunlit_fraction(const Eigen::Vector3d& r_eci_m, const Eigen::Vector3d& sun_pos_eci_m) const {
  if (config_.model == EclipseModel::kConical) {
    return sunlit_fraction_conical(r_eci_m, sun_pos_eci_m, config_.earth_radius_m, config_.sun_radius_m);
  }
  return in_cylindrical_shadow(r_eci_m, sun_pos_eci_m, config_.earth_radius_m) ? 0.0 : 1.0;
}

}  // namespace sim
