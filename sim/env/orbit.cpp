// Circular Keplerian orbit. See orbit.hpp.
#include "env/orbit.hpp"

#include <cmath>
#include <stdexcept>

namespace sim {

CircularOrbit::CircularOrbit(const CircularOrbitConfig& config) : config_(config) {
  a_ = kEarthRadius + config.altitude_m;
  if (!(a_ > 0.0)) {
    throw std::invalid_argument("CircularOrbit: semi-major axis must be positive");
  }
  n_ = std::sqrt(kMuEarth / (a_ * a_ * a_));
  const double ci = std::cos(config.inclination_rad);
  const double si = std::sin(config.inclination_rad);
  const double co = std::cos(config.raan_rad);
  const double so = std::sin(config.raan_rad);
  p_ = Eigen::Vector3d(co, so, 0.0);
  q_ = Eigen::Vector3d(-so * ci, co * ci, si);
}

double CircularOrbit::period() const {
  constexpr double kTwoPi = 6.283185307179586476925;
  return kTwoPi / n_;
}

double CircularOrbit::argument_of_latitude(double t_s) const { return config_.arg_latitude0_rad + n_ * t_s; }

Eigen::Vector3d CircularOrbit::position_eci(double t_s) const {
  const double u = argument_of_latitude(t_s);
  return a_ * (std::cos(u) * p_ + std::sin(u) * q_);
}

Eigen::Vector3d CircularOrbit::velocity_eci(double t_s) const {
  const double u = argument_of_latitude(t_s);
  return (a_ * n_) * (-std::sin(u) * p_ + std::cos(u) * q_);
}

void CircularOrbit::state_eci(double t_s, Eigen::Vector3d& r_eci_m, Eigen::Vector3d& v_eci_m_s) const {
  const double u = argument_of_latitude(t_s);
  const double c = std::cos(u);
  const double s = std::sin(u);
  r_eci_m = a_ * (c * p_ + s * q_);
  v_eci_m_s = (a_ * n_) * (-s * p_ + c * q_);
}

}  // namespace sim
