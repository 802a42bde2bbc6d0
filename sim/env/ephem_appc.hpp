// GRO Profile ephemerides: Sun and Moon from the analytic series of seed App. C.2.2 (SMPOS), Julian-date helpers
// (App. C.1.9 JD, C.1.3 DATE), the ecliptic-of-date -> GCI transformation, and aberration (Eqs 2-12, 2-13).
//
// Seed 000: Sec 2.2.2.1 (Sun/Moon ephemerides from SMPOS), Sec 2.2.2.3 (aberration, Eqs 2-12, 2-13), App. C.2.2
// (SMPOS: "no input other than the time ... solar position errors up to about 0.01 deg and lunar position errors
// up to about 0.25 deg"), App. C.1.3 / C.1.9. Requirements: GRO-2.1.1-R3, GRO-2.2.2.1-R1, GRO-2.2.2.3-R1,
// GRO-2.1.1-R5 (apparent directions), GRO-C.2.2-R1, GRO-C.1.3-R1, GRO-C.1.9-R1.
//
// SMPOS as printed (d = JD - 2415020.0, days from 1900 Jan 0.5; angles in degrees, mean equinox of date):
//   Sun:  L = 279.696678 + 0.9856473354 d + 2.267e-13 d^2                       mean longitude
//         g = 358.475845 + 0.985600267 d - 1.12e-13 d^2 - 7e-20 d^3             mean anomaly
//         lambda = L + 1.918 sin g + 0.0201 sin 2g,  beta = 0
//         R = a (1 - e^2) / (1 + e cos f),  f = g + (lambda - L),  e = 0.016751
//   Moon: C  = 270.434164 + 13.1763965268 d - 8.5e-13 d^2 + 3.9e-20 d^3         mean longitude
//         G' = 334.329356 + 0.1114040803 d - 7.739e-12 d^2 - 2.6e-19 d^3        mean longitude of perigee
//         O  = 259.183275 - 0.0529539222 d + 1.557e-12 d^2 + 5e-20 d^3          mean ascending node
//         D  = 350.737486 + 12.1907491914 d - 1.076e-12 d^2 + 3.9e-20 d^3       mean elongation
//         i  = 5.145396374
//         C' = C + sum A sin[l (C - G') + l' g + F (C - O) + d D]               (Table C-1, 12 terms, A in deg)
//         tan(lambda - O) = tan(C' - O) cos i  (quadrant of C' - O),  tan beta = sin(lambda - O) tan i
//         p  = sum A cos[same arguments]                                        (Table C-2, 9 terms, A in arcsec)
//         R  = 6378.388 km / sin p
// Repairs and choices (digest C; decisions in the issue report):
//   - Node rate printed "0.529539222"; used 0.0529539222 deg/day (18.6-yr nodal period; Omega(J2000) = 125.04 deg).
//   - The Sun's semi-major axis is printed "1.495 x 10^8 km"; used the IAU 2012 au, 1.495978707e8 km (the printed
//     value is 0.065 % = 98 000 km short).
//   - Time: d counts ephemeris days; the seed takes ET = UT. Here every Julian date is TT; the simulation clock is
//     TT (UTC - TT, 57-65 s in the 1990s, moves the Moon by < 0.01 deg and is ignored, as the seed does).
//   - Ecliptic of date -> equator of date with the IAU 1980 mean obliquity of date (Lieske et al. 1977):
//       eps = 84381.448" - 46.8150" T - 0.00059" T^2 + 0.001813" T^3,  T = (JD - 2451545.0) / 36525
//     then, for GciFrame::kMeanOfJ2000 (the default, the frame of orbit_j2.hpp), the IAU 1976 precession from the
//     mean equator/equinox of date to J2000:  r_J2000 = P^T r_date,  P = R3(-z) R2(theta) R3(-zeta),
//       zeta  = 2306.2181" T + 0.30188" T^2 + 0.017998" T^3
//       z     = 2306.2181" T + 1.09468" T^2 + 0.018203" T^3
//       theta = 2004.3109" T - 0.42665" T^2 - 0.041833" T^3.
//     Nutation (< 20") is not applied: the series give mean (not true) coordinates.
// ACCURACY (measured against published values in unit_tests/sim/env/test_ephem_appc.cpp): Sun ~0.002 deg in
// longitude and 5e-5 au in distance; Moon ~0.1 deg in longitude, ~0.01 deg in latitude, ~0.03 % in distance (Meeus
// ex. 47.a).
// Both series are geometric (light time / aberration not included): apply aberrate() for the apparent direction.
//
// Aberration (Eq 2-12, first order in v/c, the seed's form): apparent = (u0 + V/c) / |u0 + V/c|, V = V_E + V_S,
// u0 the true unit direction, V_E Earth's heliocentric velocity, V_S the spacecraft's geocentric velocity.
// Eq 2-13 gives only V_E's direction, V_E_hat = (R x W) / |R x W|, R Earth -> Sun, W the ecliptic north pole. Its
// magnitude is not given; EarthVelocityModel::kEq2_13 (default) uses the constant speed c * kappa with kappa =
// 20.49552" (IAU 1976 constant of aberration; 29.789 km/s), EarthVelocityModel::kEphemerisDerivative uses
// -dR/dt of the SMPOS Sun (central difference, +-1 h): true direction and the +-1.7 % eccentric speed change.
// Annual aberration: 20.5" at most; orbital (7.7 km/s): 5.3".
// Units: m, m/s, s, rad; JD in days (TT). Frames: GCI as chosen by GciFrame, X to the mean equinox, Z to the
// mean pole.
#pragma once

#include <Eigen/Core>

#include "env/sun.hpp"  // kAstronomicalUnit, kSecondsPerDay

namespace sim {

constexpr double kJulianDateJ2000 = 2451545.0;        ///< 2000 Jan 1 12h TT
constexpr double kJulianDate1900 = 2415020.0;         ///< 1900 Jan 0.5 (SMPOS epoch)
constexpr double kDaysPerJulianCentury = 36525.0;
constexpr double kSpeedOfLight = 299792458.0;        ///< m/s (exact)
constexpr double kArcsecToRad = 4.848136811095359935899e-6;
constexpr double kAberrationConstantRad = 20.49552 * kArcsecToRad;  ///< IAU 1976 constant of aberration
constexpr double kEarthOrbitalSpeed = kAberrationConstantRad * kSpeedOfLight;  ///< m/s, 29 789 (Eq 2-13 magnitude)
constexpr double kMeanObliquityJ2000Rad = 84381.448 * kArcsecToRad;  ///< 23.4392911 deg (IAU 1980 at J2000)
constexpr double kSmposMoonParallaxRadius = 6378.388e3;  ///< m, "R_m = 6378.388 / sin(p) km" (App. C.2.2.2.3)
constexpr double kSmposEarthEccentricity = 0.016751;

// ------------------------------------------------------------------------------------------------------- time

/// Julian date of a calendar date (JD, App. C.1.9; Meeus, Astronomical Algorithms, ch. 7): Gregorian calendar from
/// 1582 Oct 15 on, Julian before. `day` may carry a fraction (1957 Oct 4.81 -> 2436116.31).
double julian_date(int year, int month, double day);
double julian_date(int year, int month, int day, int hour, int minute, double second);

struct CalendarDate {
  int year = 2000;
  int month = 1;
  int day = 1;
  int hour = 0;
  int minute = 0;
  double second = 0.0;
  double day_fraction = 0.0;  ///< day + fraction = the "day" argument of julian_date
};

/// Calendar date of a Julian date (DATE, App. C.1.3; Meeus ch. 7, same calendar switch). Throws for jd < 0.
CalendarDate calendar_date(double jd);

/// Julian centuries of 36525 days from J2000.0.
inline double julian_centuries_j2000(double jd) { return (jd - kJulianDateJ2000) / kDaysPerJulianCentury; }

// ----------------------------------------------------------------------------------------------------- frames

enum class GciFrame { kMeanOfJ2000, kMeanOfDate };

/// IAU 1980 mean obliquity of the ecliptic of date (rad).
double mean_obliquity_rad(double jd);

/// Rotation ecliptic -> equatorial for obliquity eps: v_eq = M v_ecl (a rotation by -eps about X).
Eigen::Matrix3d ecliptic_to_equatorial(double obliquity_rad);

/// IAU 1976 precession matrix P: r_mean_of_date = P r_J2000.
Eigen::Matrix3d precession_j2000_to_date(double jd);

/// Rotation from the mean ecliptic and equinox of date to the requested GCI realisation.
Eigen::Matrix3d ecliptic_of_date_to_gci(double jd, GciFrame frame = GciFrame::kMeanOfJ2000);

// ------------------------------------------------------------------------------------------------------ SMPOS

/// Geocentric ecliptic coordinates, mean ecliptic and equinox of date.
struct EclipticCoordinates {
  double longitude_rad = 0.0;  ///< wrapped to [0, 2 pi)
  double latitude_rad = 0.0;
  double distance_m = 0.0;
};

EclipticCoordinates smpos_sun(double jd);
EclipticCoordinates smpos_moon(double jd);

/// Unit vector (cos b cos l, cos b sin l, sin b) times distance, in the ecliptic-of-date axes.
Eigen::Vector3d ecliptic_vector(const EclipticCoordinates& c);

/// Geocentric Sun / Moon position (m) in GCI.
Eigen::Vector3d smpos_sun_gci(double jd, GciFrame frame = GciFrame::kMeanOfJ2000);
Eigen::Vector3d smpos_moon_gci(double jd, GciFrame frame = GciFrame::kMeanOfJ2000);

// ------------------------------------------------------------------------------------------------- aberration

/// Eq 2-12: apparent unit direction of a source at true direction `true_dir` (need not be unit; zero -> zero) seen
/// by an observer moving at `observer_velocity_m_s` (V_E + V_S), first order in v/c.
Eigen::Vector3d aberrate(const Eigen::Vector3d& true_dir, const Eigen::Vector3d& observer_velocity_m_s);

/// Eq 2-13: unit direction of Earth's heliocentric velocity, (R x W) / |R x W|, R = Earth -> Sun, W = ecliptic
/// north pole (both in the same frame). Zero vector if R is parallel to W.
Eigen::Vector3d earth_velocity_direction(const Eigen::Vector3d& earth_to_sun, const Eigen::Vector3d& ecliptic_pole);

enum class EarthVelocityModel { kEq2_13, kEphemerisDerivative };

struct AppCEphemerisConfig {
  double epoch_jd = 2448353.5;  ///< t = 0; default 1991 Apr 7.0 TT (GRO deployment)
  GciFrame frame = GciFrame::kMeanOfJ2000;
  EarthVelocityModel earth_velocity = EarthVelocityModel::kEq2_13;
  double earth_speed_m_s = kEarthOrbitalSpeed;  ///< kEq2_13 only
};

/// SMPOS on the simulation clock (s since epoch_jd, TT), in the configured GCI frame.
class AppCEphemeris {
 public:
  explicit AppCEphemeris(const AppCEphemerisConfig& config = AppCEphemerisConfig{});

  const AppCEphemerisConfig& config() const { return config_; }
  double jd(double t_s) const { return config_.epoch_jd + t_s / kSecondsPerDay; }

  Eigen::Vector3d sun_position_eci(double t_s) const;   ///< m, Earth centre -> Sun
  Eigen::Vector3d moon_position_eci(double t_s) const;  ///< m, Earth centre -> Moon
  Eigen::Vector3d sun_direction_eci(double t_s) const;  ///< unit, Earth centre -> Sun
  Eigen::Vector3d ecliptic_pole_eci(double t_s) const;  ///< unit W of Eq 2-13 (pole of the ecliptic of date)
  Eigen::Vector3d earth_velocity_eci(double t_s) const; ///< m/s, V_E

  /// Eq 2-12 for a star (or any direction) seen from a spacecraft with GCI velocity v_sc: aberrate(u0, V_E + V_S).
  Eigen::Vector3d apparent_direction(const Eigen::Vector3d& true_dir, const Eigen::Vector3d& v_sc_m_s,
                                     double t_s) const;
  /// True (geometric, parallax included) unit direction spacecraft -> Sun.
  Eigen::Vector3d sun_direction_from(const Eigen::Vector3d& r_sc_m, double t_s) const;
  /// Apparent unit direction spacecraft -> Sun (GRO-2.2.2.3-R1): Eq 2-12 applied to sun_direction_from().
  Eigen::Vector3d apparent_sun_direction(const Eigen::Vector3d& r_sc_m, const Eigen::Vector3d& v_sc_m_s,
                                         double t_s) const;

 private:
  AppCEphemerisConfig config_;
};

}  // namespace sim
