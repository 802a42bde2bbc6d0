// Circular Keplerian orbit (two-body, no perturbations): ECI position and velocity at time t.
//
// Spec: HESSI digest P-11 (600 km circular, i = 38 deg, period ~96.7 min) and §7 "Environment". GRO uses the same
// model for its operational orbit (seed 000 Sec 1.1: 350-450 km, i = 28.5 deg).
//
// Frame: ECI (J2000-like, Z = Earth's axis, X = vernal equinox). Units: m, m/s, s since the scenario epoch, rad.
// Geometry: r(t) = a (cos u P + sin u Q), u(t) = u0 + n t, with
//   P = (cos RAAN, sin RAAN, 0)                         (unit vector to the ascending node)
//   Q = (-sin RAAN cos i, cos RAAN cos i, sin i)        (in-plane, 90 deg ahead of P)
// so u is the argument of latitude measured from the ascending node, and the orbit normal is P x Q.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace sim {

constexpr double kMuEarth = 3.986004418e14;  ///< m^3/s^2 (WGS-84 / EGM96 GM)
constexpr double kEarthRadius = 6378137.0;   ///< m (WGS-84 equatorial radius)

struct CircularOrbitConfig {
  double altitude_m = 600.0e3;                           ///< above kEarthRadius (P-11: 600 km)
  double inclination_rad = 38.0 * 0.017453292519943295;  ///< P-11: 38 deg
  double raan_rad = 0.0;                                 ///< right ascension of the ascending node
  double arg_latitude0_rad = 0.0;                        ///< argument of latitude at t = 0
};

class CircularOrbit {
 public:
  explicit CircularOrbit(const CircularOrbitConfig& config = CircularOrbitConfig{});

  const CircularOrbitConfig& config() const { return config_; }
  double semi_major_axis() const { return a_; }   ///< m, = kEarthRadius + altitude
  double mean_motion() const { return n_; }       ///< rad/s, sqrt(mu / a^3)
  double period() const;                          ///< s, 2 pi sqrt(a^3 / mu)
  double speed() const { return a_ * n_; }        ///< m/s, sqrt(mu / a)

  double argument_of_latitude(double t_s) const;  ///< rad, u0 + n t (not wrapped)
  Eigen::Vector3d position_eci(double t_s) const;  ///< m
  Eigen::Vector3d velocity_eci(double t_s) const;  ///< m/s
  void state_eci(double t_s, Eigen::Vector3d& r_eci_m, Eigen::Vector3d& v_eci_m_s) const;
  Eigen::Vector3d orbit_normal_eci() const { return p_.cross(q_); }  ///< unit, along r x v

 private:
  CircularOrbitConfig config_;
  double a_;
  double n_;
  Eigen::Vector3d p_;
  Eigen::Vector3d q_;
};

}  // namespace sim
