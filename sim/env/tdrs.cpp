// tdrs.cpp - TDRS-East / TDRS-West geostationary ephemerides (see tdrs.hpp).
#include "env/tdrs.hpp"

#include <Eigen/Geometry>
#include <cmath>
#include <stdexcept>

#include "env/ephem_appc.hpp"
#include "env/igrf.hpp"
#include "env/magfield.hpp"
#include "env/orbit.hpp"

namespace sim {

double geostationary_radius_m(double mu, double w) {
  if (!(mu > 0.0) || !(w > 0.0) || !std::isfinite(mu) || !std::isfinite(w))
    throw std::invalid_argument("geostationary_radius_m: mu and the Earth rate must be positive and finite");
  return std::cbrt(mu / (w * w));
}

TdrsEphemeris::TdrsEphemeris(const TdrsConfig& cfg) : cfg_(cfg) {
  if (!std::isfinite(cfg.epoch_jd_tt) || !std::isfinite(cfg.east_longitude_rad) ||
      !std::isfinite(cfg.west_longitude_rad))
    throw std::invalid_argument("TdrsEphemeris: epoch and longitudes must be finite");
  if (!(cfg.radius_m >= 0.0) || !std::isfinite(cfg.radius_m))
    throw std::invalid_argument("TdrsEphemeris: radius must be >= 0 (0 = geostationary) and finite");
  radius_ = cfg.radius_m > 0.0 ? cfg.radius_m : geostationary_radius_m(kMuEarth, kEarthRotationRate);
  gmst0_ = gmst_iau1982_rad(cfg.epoch_jd_tt);
  if (cfg.precess_to_j2000) prec_ = precession_j2000_to_date(cfg.epoch_jd_tt);
}

double TdrsEphemeris::sidereal_angle_rad(double t_s) const { return gmst0_ + kEarthRotationRate * t_s; }

Eigen::Vector3d TdrsEphemeris::position_of_date(TdrsId id, double t_s) const {
  const double a = sidereal_angle_rad(t_s) + longitude_rad(id);
  return radius_ * Eigen::Vector3d(std::cos(a), std::sin(a), 0.0);
}

Eigen::Vector3d TdrsEphemeris::position_gci(TdrsId id, double t_s) const {
  return prec_.transpose() * position_of_date(id, t_s);
}

Eigen::Vector3d TdrsEphemeris::velocity_gci(TdrsId id, double t_s) const {
  const Eigen::Vector3d v = Eigen::Vector3d(0.0, 0.0, kEarthRotationRate).cross(position_of_date(id, t_s));
  return prec_.transpose() * v;
}

}  // namespace sim
