// Tilted-dipole geomagnetic field (IGRF-13 2020 degree 1). See magfield.hpp.
#include "env/magfield.hpp"

#include <cmath>
#include <stdexcept>

namespace sim {

DipoleField::DipoleField(const DipoleFieldConfig& config) : config_(config) {
  const Eigen::Vector3d g_t(config.g11_nT * 1e-9, config.h11_nT * 1e-9, config.g10_nT * 1e-9);
  b0_t_ = g_t.norm();
  if (!(b0_t_ > 0.0) || !(config.ref_radius_m > 0.0)) {
    throw std::invalid_argument("DipoleField: need non-zero coefficients and a positive reference radius");
  }
  const double a = config.ref_radius_m;
  m_ecef_ = (a * a * a) * g_t;
  axis_ecef_ = g_t / b0_t_;
}

double DipoleField::earth_angle(double t_s) const { return config_.theta0_rad + config_.earth_rate_rad_s * t_s; }

Eigen::Matrix3d DipoleField::ecef_to_eci(double t_s) const {
  const double th = earth_angle(t_s);
  const double c = std::cos(th);
  const double s = std::sin(th);
  Eigen::Matrix3d r;
  r << c, -s, 0.0, s, c, 0.0, 0.0, 0.0, 1.0;
  return r;
}

namespace {

// Centred-dipole field of moment m (T m^3) at position r (m), same axes as m: (3 (m.r) r - m r^2) / r^5.
Eigen::Vector3d dipole_at(const Eigen::Vector3d& m, const Eigen::Vector3d& r) {
  const double r2 = r.squaredNorm();
  const double inv_r5 = 1.0 / (r2 * r2 * std::sqrt(r2));
  return (3.0 * m.dot(r) * r - r2 * m) * inv_r5;
}

}  // namespace

Eigen::Vector3d DipoleField::B_ecef(const Eigen::Vector3d& r_ecef_m) const { return dipole_at(m_ecef_, r_ecef_m); }

Eigen::Vector3d DipoleField::B_eci(const Eigen::Vector3d& r_eci_m, double t_s) const {
  // The dipole is fixed in ECEF: rotate its moment into ECI (equivalent to rotating position and field).
  return dipole_at(ecef_to_eci(t_s) * m_ecef_, r_eci_m);
}

}  // namespace sim
