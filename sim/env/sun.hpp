// Sun direction in ECI: mean-Sun model (uniform motion in ecliptic longitude on a circular orbit).
//
// Spec: HESSI digest P-11 ("Sun: inertial, moving 0.9856 deg/day"), §7 "Environment"; HESSI-3.2-R9 ("track the
// ~1 deg/day motion of the Sun line"). Used by the eclipse, albedo and Sun-sensor models.
//
// Model: ecliptic longitude lambda(t) = lambda0 + w t, w = 2 pi / (365.2422 d) = 0.98564733 deg/day (tropical
// year), ecliptic latitude 0, obliquity eps = 23.439 deg (J2000 mean obliquity, 23.4393 deg rounded). Unit vector
// from the Earth's centre to the Sun, ECI (equator/equinox axes, X = vernal equinox, Z = Earth's axis):
//   s(t) = (cos lambda, cos eps sin lambda, sin eps sin lambda)
// so lambda = 0 is the March equinox (+X), 90 deg the June solstice (declination +eps), 180 deg the September
// equinox (-X), 270 deg the December solstice (declination -eps).
//
// ACCURACY (against the true Sun): the mean Sun ignores the equation of centre (Earth orbit eccentricity 0.0167),
// so its longitude differs from the true Sun's by up to 1.92 deg (2 e sin M), and its daily motion (0.9856
// deg/day) from the true one (0.953 .. 1.019 deg/day) by up to 3.4 %. Precession, nutation, aberration (20.5")
// and the Earth-centred vs spacecraft-centred parallax (< R_orbit / 1 AU = 4.7e-5 rad = 9.7" at 600 km;
// direction_from() removes it) are not modelled. For the bench this is enough: what the HESSI control laws see
// is the Sun line moving ~1 deg/day (HESSI-3.2-R9) and its geometry relative to the orbit, which the scenario
// chooses through lambda0; absolute ephemeris accuracy does not enter any HESSI pass criterion.
// Units: s since the scenario epoch, rad, m.
#pragma once

#include <Eigen/Core>

namespace sim {

constexpr double kAstronomicalUnit = 1.495978707e11;  ///< m (IAU 2012, exact)
constexpr double kSunRadius = 6.957e8;                ///< m (IAU 2015 nominal solar radius)
constexpr double kTropicalYearDays = 365.2422;        ///< days
constexpr double kSecondsPerDay = 86400.0;
constexpr double kObliquityJ2000Rad = 23.439 * 0.017453292519943295;  ///< mean obliquity, rounded to 1e-3 deg
/// Mean-Sun rate 2 pi / tropical year, rad/s (= 360/365.2422 deg/day = 0.98564733 deg/day).
constexpr double kSunMeanRateRadPerS = 6.283185307179586476925 / (kTropicalYearDays * kSecondsPerDay);

struct SunConfig {
  double ecliptic_longitude0_rad = 0.0;     ///< lambda at t = 0 (0 = March equinox)
  double obliquity_rad = kObliquityJ2000Rad;
  double rate_rad_per_s = kSunMeanRateRadPerS;
  double distance_m = kAstronomicalUnit;    ///< constant Earth-Sun distance (circular orbit)
};

/// Mean longitude of the Sun (rad, wrapped to [0, 2 pi)) `days_since_j2000` days after J2000.0 (2000-01-01 12:00
/// TT): L = 280.460 deg + 0.9856474 deg/day * d (Astronomical Almanac low-precision formula). Use it to set
/// SunConfig::ecliptic_longitude0_rad from a calendar epoch if a scenario wants one.
double sun_mean_longitude_j2000(double days_since_j2000);

class SunModel {
 public:
  /// Throws std::invalid_argument if distance_m is not positive.
  explicit SunModel(const SunConfig& config = SunConfig{});

  const SunConfig& config() const { return config_; }

  /// Ecliptic longitude lambda0 + w t (rad, not wrapped).
  double ecliptic_longitude(double t_s) const;

  /// Unit vector Earth centre -> Sun, ECI.
  Eigen::Vector3d direction_eci(double t_s) const;

  /// Sun position relative to the Earth's centre, ECI, m (= distance_m * direction_eci).
  Eigen::Vector3d position_eci(double t_s) const;

  /// Unit vector from an observer at ECI position r (m) to the Sun (parallax included).
  Eigen::Vector3d direction_from(const Eigen::Vector3d& r_eci_m, double t_s) const;

 private:
  SunConfig config_;
  double cos_eps_;
  double sin_eps_;
};

}  // namespace sim
