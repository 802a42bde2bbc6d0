// Geomagnetic field: tilted (centred) dipole rotating with the Earth, evaluated in ECI.
//
// Spec: HESSI digest P-11 ("tilted dipole, rotating with the Earth; IGRF optional") and §7 "Environment".
// SCOPE: dipole only (IGRF degree 1). That is sufficient for the HESSI B-dot / precession / spin laws, whose
// behaviour depends on the field's direction and magnitude at orbit, not on its higher harmonics. The GRO work
// will add the full IGRF (seed 000 Sec 4 profile) behind the same B_eci() signature.
//
// Coefficients: IGRF-13, epoch 2020.0, degree 1 (nT), reference radius a = 6371.2 km:
//   g10 = -29404.8, g11 = -1450.9, h11 = 4652.5.
// The degree-1 potential V = a (a/r)^2 [g10 cos(theta) + (g11 cos(phi) + h11 sin(phi)) sin(theta)] equals, in ECEF
// Cartesian form, V = (m . r) / r^3 with m = a^3 (g11, h11, g10) [nT m^3]. Hence
//   B_ecef(r) = -grad V = (3 (m . r_hat) r_hat - m) / |r|^3      [nT]
// with |B| = B0 (a/r)^3 on the magnetic equator and 2 B0 (a/r)^3 at the magnetic poles,
// B0 = sqrt(g10^2 + g11^2 + h11^2) = 29805.9 nT; the dipole axis is tilted acos(|g10|/B0) = 9.41 deg from Z and m
// points to the southern hemisphere (g10 < 0).
//
// These IGRF-2020 numbers supersede digest P-11's "B0 = 3.01e-5 T, tilt 11 deg" (older-epoch values); at 600 km
// |B| = 22.7 .. 45.4 uT, inside the MAG's +-60 uT range.
//
// Earth rotation: ECEF -> ECI is a rotation about Z by the Earth angle theta(t) = theta0 + omega_E t,
// omega_E = 7.2921150e-5 rad/s: r_eci = Rz(theta) r_ecef. (No precession, nutation or polar motion.)
// Units: position in m, time in s since the scenario epoch, field returned in tesla.
#pragma once

#include <Eigen/Core>

namespace sim {

constexpr double kEarthRotationRate = 7.2921150e-5;  ///< rad/s (IERS nominal)

struct DipoleFieldConfig {
  double g10_nT = -29404.8;          ///< IGRF-13 2020.0
  double g11_nT = -1450.9;           ///< IGRF-13 2020.0
  double h11_nT = 4652.5;            ///< IGRF-13 2020.0
  double ref_radius_m = 6371.2e3;    ///< IGRF reference radius
  double theta0_rad = 0.0;           ///< Earth angle (ECEF X from ECI X, about Z) at t = 0
  double earth_rate_rad_s = kEarthRotationRate;
};

class DipoleField {
 public:
  explicit DipoleField(const DipoleFieldConfig& config = DipoleFieldConfig{});

  const DipoleFieldConfig& config() const { return config_; }

  /// Field at ECI position r (m) and time t (s), tesla, ECI axes.
  Eigen::Vector3d B_eci(const Eigen::Vector3d& r_eci_m, double t_s) const;
  /// Field at ECEF position r (m), tesla, ECEF axes (time-independent).
  Eigen::Vector3d B_ecef(const Eigen::Vector3d& r_ecef_m) const;

  /// Earth angle theta0 + omega_E t (rad, not wrapped).
  double earth_angle(double t_s) const;
  /// Rotation matrix ECEF -> ECI at time t: Rz(theta(t)).
  Eigen::Matrix3d ecef_to_eci(double t_s) const;

  /// Unit dipole-moment direction (ECEF): (g11, h11, g10)/B0; points towards the south geomagnetic pole region.
  Eigen::Vector3d dipole_axis_ecef() const { return axis_ecef_; }
  /// Equatorial field at the reference radius, B0 = sqrt(g10^2 + g11^2 + h11^2), tesla.
  double B0_tesla() const { return b0_t_; }

 private:
  DipoleFieldConfig config_;
  Eigen::Vector3d m_ecef_;  // a^3 (g11, h11, g10) in T m^3
  Eigen::Vector3d axis_ecef_;
  double b0_t_;
};

}  // namespace sim
