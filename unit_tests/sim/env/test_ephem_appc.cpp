// Unit tests: GRO Profile ephemerides (issue 4) -- SMPOS Sun and Moon, Julian dates and aberration
// (sim/env/ephem_appc).
//
// Expected values: closed forms and hand calculations written here, published examples (Meeus, Astronomical
// Algorithms, 2nd ed.: ex. 7.a-7.c, 25.b, 26.a, 47.a), the spec digests' worked values (digest A sec 5, digest C
// T-C-8/9/11), and second methods coded in this file (Astronomical Almanac low-precision Sun and Moon formulas).
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "env/ephem_appc.hpp"
#include "sim/env/ephem_testutil.hpp"

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;
constexpr double kArcsec = kDeg / 3600.0;
constexpr double kAu = 1.495978707e11;
constexpr double kRe = 6378137.0;

using ephem_testutil::angle_between;
using ephem_testutil::wrap180;

// ------------------------------------------------------------------------------------------------------- time

TEST(GroEphemTime, JulianDateAnchorsAndMeeusExamples) {  // GRO-C.1.9-R1, GRO-C.1.3-R1
  EXPECT_DOUBLE_EQ(sim::julian_date(1957, 9, 1, 0, 0, 0.0), 2436082.5);  // TCON epoch (digest C)
  EXPECT_DOUBLE_EQ(sim::julian_date(2000, 1, 1, 12, 0, 0.0), 2451545.0);
  EXPECT_DOUBLE_EQ(sim::julian_date(1900, 1, 0.5), 2415020.0);          // SMPOS epoch, 1900 Jan 0.5
  EXPECT_NEAR(sim::julian_date(1957, 10, 4.81), 2436116.31, 1e-9);      // Meeus ex. 7.a
  EXPECT_DOUBLE_EQ(sim::julian_date(333, 1, 27.5), 1842713.0);          // Meeus ex. 7.b (Julian calendar)
  EXPECT_DOUBLE_EQ(sim::julian_date(1991, 4, 7.0), 2448353.5);          // default epoch of AppCEphemerisConfig
  EXPECT_DOUBLE_EQ(sim::AppCEphemerisConfig{}.epoch_jd, 2448353.5);
  const sim::CalendarDate c = sim::calendar_date(2436116.31);  // Meeus ex. 7.c: 1957 October 4.81
  EXPECT_EQ(c.year, 1957);
  EXPECT_EQ(c.month, 10);
  EXPECT_EQ(c.day, 4);
  EXPECT_NEAR(c.day_fraction, 4.81, 1e-8);
  const sim::CalendarDate j = sim::calendar_date(1842713.0);  // 333 January 27.5
  EXPECT_EQ(j.year, 333);
  EXPECT_EQ(j.month, 1);
  EXPECT_NEAR(j.day_fraction, 27.5, 1e-9);
  const sim::CalendarDate y2k = sim::calendar_date(2451545.0);
  EXPECT_EQ(y2k.year, 2000);
  EXPECT_EQ(y2k.month, 1);
  EXPECT_EQ(y2k.day, 1);
  EXPECT_EQ(y2k.hour, 12);
  EXPECT_EQ(y2k.minute, 0);
  EXPECT_NEAR(y2k.second, 0.0, 1e-4);
  // Round trip over leap years and month ends.
  for (int y : {1900, 1957, 1990, 1991, 1992, 2000, 2024}) {
    for (int m = 1; m <= 12; ++m) {
      for (int d : {1, 15, 28}) {
        const double jd = sim::julian_date(y, m, d, 17, 23, 45.5);
        const sim::CalendarDate r = sim::calendar_date(jd);
        EXPECT_EQ(r.year, y);
        EXPECT_EQ(r.month, m);
        EXPECT_EQ(r.day, d);
        EXPECT_EQ(r.hour, 17);
        EXPECT_EQ(r.minute, 23);
        EXPECT_NEAR(r.second, 45.5, 1e-3);
      }
    }
  }
  EXPECT_DOUBLE_EQ(sim::julian_date(1992, 3, 1.0) - sim::julian_date(1992, 2, 28.0), 2.0);  // 1992 is a leap year
  EXPECT_DOUBLE_EQ(sim::julian_date(1900, 3, 1.0) - sim::julian_date(1900, 2, 28.0), 1.0);  // 1900 is not
}

// -------------------------------------------------------------------------------------------------------- Sun

// Astronomical Almanac low-precision Sun (AA C24; 0.01 deg, 1950-2050): second method. Its longitude includes the
// aberration (-20.5"/R), removed here to compare geometric longitudes.
void aa_sun(double jd, double& lon_deg, double& r_au) {
  const double n = jd - 2451545.0;
  const double l = 280.460 + 0.9856474 * n;
  const double g = (357.528 + 0.9856003 * n) * kDeg;
  r_au = 1.00014 - 0.01671 * std::cos(g) - 0.00014 * std::cos(2.0 * g);
  lon_deg = l + 1.915 * std::sin(g) + 0.020 * std::sin(2.0 * g) + 20.4955 / 3600.0 / r_au;
}

TEST(GroEphemSun, MeeusExample25bAnd26a) {  // GRO-C.2.2-R1, GRO-2.2.2.1-R1
  const double jd = 2448908.5;  // 1992 October 13.0 TD
  const sim::EclipticCoordinates s = sim::smpos_sun(jd);
  // Meeus 25.b (VSOP87, FK5): geometric longitude 199.907347 deg (mean equinox of date), R = 0.99760775 au.
  const double dlon_deg = wrap180(s.longitude_rad / kDeg - 199.907347);
  EXPECT_LT(std::fabs(dlon_deg), 0.01);  // seed: "solar position errors up to about 0.01 deg"
  EXPECT_EQ(s.latitude_rad, 0.0);
  EXPECT_NEAR(s.distance_m / kAu, 0.99760775, 1e-4);
  // Meeus 26.a: rectangular equatorial coordinates (au), mean equinox of date and J2000 (FK5).
  const Eigen::Vector3d of_date(-0.9379952, -0.3116544, -0.1351215);
  const Eigen::Vector3d j2000(-0.9373959, -0.3131679, -0.1357792);
  const Eigen::Vector3d got_date = sim::smpos_sun_gci(jd, sim::GciFrame::kMeanOfDate);
  const Eigen::Vector3d got_j2000 = sim::smpos_sun_gci(jd, sim::GciFrame::kMeanOfJ2000);
  EXPECT_LT(angle_between(got_date, of_date), 0.01 * kDeg);
  EXPECT_LT(angle_between(got_j2000, j2000), 0.01 * kDeg);
  // The frame step alone (same input vector): the precession 1992.8 -> J2000 reproduces 26.a to 0.05".
  const Eigen::Vector3d precessed = sim::precession_j2000_to_date(jd).transpose() * of_date;
  EXPECT_LT(angle_between(precessed, j2000), 0.05 * kArcsec);
  EXPECT_NEAR(sim::mean_obliquity_rad(jd) / kDeg, 23.4402297, 1e-7);  // Meeus 25.a/26.a eps0
  std::printf("[ measured ] Sun 1992-10-13: longitude error %.2f arcsec, distance error %.2e au, J2000 direction "
              "error %.2f arcsec\n",
              dlon_deg * 3600.0, s.distance_m / kAu - 0.99760775, angle_between(got_j2000, j2000) / kArcsec);
}

TEST(GroEphemSun, DigestSelfConsistencyValues) {  // GRO-C.2.2-R1 (digest C T-C-11, computed from the formulas)
  EXPECT_NEAR(sim::smpos_sun(2451545.0).longitude_rad / kDeg, 280.38136, 1e-5);
  EXPECT_NEAR(sim::smpos_sun(2415020.0).longitude_rad / kDeg, 279.64459, 1e-5);
  // The digest used the printed 1.495e8 km semi-major axis; this model uses 1 au = 1.495978707e8 km.
  EXPECT_NEAR(sim::smpos_sun(2451545.0).distance_m, 1.46998e11 * (1.495978707 / 1.495), 1e6);
}

TEST(GroEphemSun, AgreesWithAstronomicalAlmanacFormula1990To2000) {  // GRO-C.2.2-R1
  double max_lon = 0.0, max_r = 0.0;
  for (double jd = 2447892.5; jd < 2451910.5; jd += 3.7) {
    double lon, r;
    aa_sun(jd, lon, r);
    const sim::EclipticCoordinates s = sim::smpos_sun(jd);
    max_lon = std::max(max_lon, std::fabs(wrap180(s.longitude_rad / kDeg - lon)));
    max_r = std::max(max_r, std::fabs(s.distance_m / kAu - r));
  }
  std::printf("[ measured ] SMPOS vs AA Sun 1990-2000: max %.4f deg, max %.2e au\n", max_lon, max_r);
  EXPECT_LT(max_lon, 0.01);  // both 0.01 deg series
  EXPECT_LT(max_r, 1.0e-4);
}

TEST(GroEphemSun, DistanceAndAnnualMotion) {  // GRO-C.2.2-R1
  // Over 1991: perihelion 0.98329 au near Jan 3, aphelion 1.01671 au near Jul 6 (Earth's orbit, a(1 -+ e)).
  double rmin = 1e99, rmax = 0.0, jd_min = 0.0;
  const double jd0 = sim::julian_date(1991, 1, 1.0);
  for (double jd = jd0; jd < jd0 + 365.0; jd += 0.1) {
    const double r = sim::smpos_sun(jd).distance_m / kAu;
    if (r < rmin) {
      rmin = r;
      jd_min = jd;
    }
    rmax = std::max(rmax, r);
  }
  EXPECT_NEAR(rmin, 0.98329, 2e-4);
  EXPECT_NEAR(rmax, 1.01671, 2e-4);
  EXPECT_NEAR(jd_min - sim::julian_date(1991, 1, 3.0), 0.0, 2.0);
  // Mean motion over a tropical year: 360 / 365.2422 = 0.9856473 deg/day.
  const double l0 = sim::smpos_sun(jd0).longitude_rad;
  const double l1 = sim::smpos_sun(jd0 + 365.2422).longitude_rad;
  EXPECT_NEAR(wrap180((l1 - l0) / kDeg) / 365.2422 + 360.0 / 365.2422, 0.9856473, 3e-6);
  // Daily motion at perihelion and aphelion, Kepler: n (1 +- e)^2 / (1 - e^2)^1.5 with n = 0.9856 deg/day.
  auto rate = [](double jd) {
    return wrap180((sim::smpos_sun(jd + 0.5).longitude_rad - sim::smpos_sun(jd - 0.5).longitude_rad) / kDeg);
  };
  const double e = 0.016751, n = 0.9856003;
  EXPECT_NEAR(rate(jd_min), n * (1 + e) * (1 + e) / std::pow(1 - e * e, 1.5), 5e-4);  // 1.0193 deg/day
  EXPECT_NEAR(rate(jd_min + 182.6), n * (1 - e) * (1 - e) / std::pow(1 - e * e, 1.5), 5e-4);  // 0.9533 deg/day
}

// ------------------------------------------------------------------------------------------------------- Moon

// Astronomical Almanac low-precision Moon (AA D46; 0.3 deg in longitude, 0.2 deg in latitude, 0.003 deg in
// horizontal parallax): second method.
void aa_moon(double jd, double& lon_deg, double& lat_deg, double& dist_m) {
  const double t = (jd - 2451545.0) / 36525.0;
  auto s = [](double x) { return std::sin(x * kDeg); };
  auto c = [](double x) { return std::cos(x * kDeg); };
  lon_deg = 218.32 + 481267.881 * t + 6.29 * s(135.0 + 477198.87 * t) - 1.27 * s(259.3 - 413335.36 * t) +
            0.66 * s(235.7 + 890534.22 * t) + 0.21 * s(269.9 + 954397.74 * t) - 0.19 * s(357.5 + 35999.05 * t) -
            0.11 * s(186.5 + 966404.03 * t);
  lat_deg = 5.13 * s(93.3 + 483202.02 * t) + 0.28 * s(228.2 + 960400.89 * t) - 0.28 * s(318.3 + 6003.15 * t) -
            0.17 * s(217.6 - 407332.21 * t);
  const double par = 0.9508 + 0.0518 * c(135.0 + 477198.87 * t) + 0.0095 * c(259.3 - 413335.36 * t) +
                     0.0078 * c(235.7 + 890534.22 * t) + 0.0028 * c(269.9 + 954397.74 * t);
  dist_m = 6378.14e3 / std::sin(par * kDeg);
}

TEST(GroEphemMoon, MeeusExample47a) {  // GRO-C.2.2-R1, GRO-2.2.2.1-R1
  // 1992 April 12 0h TD: geocentric longitude 133.162655 deg, latitude -3.229126 deg, distance 368409.7 km.
  const sim::EclipticCoordinates m = sim::smpos_moon(2448724.5);
  const double dlon = wrap180(m.longitude_rad / kDeg - 133.162655);
  const double dlat = m.latitude_rad / kDeg + 3.229126;
  const double ddist = m.distance_m - 368409.7e3;
  std::printf("[ measured ] Moon 1992-04-12: longitude error %.4f deg, latitude error %.4f deg, distance error "
              "%.1f km\n",
              dlon, dlat, ddist / 1e3);
  EXPECT_LT(std::fabs(dlon), 0.25);  // seed: "lunar position errors up to about 0.25 deg"
  EXPECT_LT(std::fabs(dlat), 0.25);
  EXPECT_LT(std::fabs(ddist), 0.002 * 368409.7e3);  // 9 parallax terms > 1": ~0.1 %
  // The GCI vector carries the same direction (frame change only).
  const Eigen::Vector3d ref = sim::ecliptic_of_date_to_gci(2448724.5, sim::GciFrame::kMeanOfJ2000) *
                              Eigen::Vector3d(std::cos(-3.229126 * kDeg) * std::cos(133.162655 * kDeg),
                                              std::cos(-3.229126 * kDeg) * std::sin(133.162655 * kDeg),
                                              std::sin(-3.229126 * kDeg));
  EXPECT_LT(angle_between(sim::smpos_moon_gci(2448724.5), ref), 0.25 * kDeg);
}

TEST(GroEphemMoon, DigestSelfConsistencyValues) {  // GRO-C.2.2-R1 (digest C T-C-11; node rate OCR repaired)
  const sim::EclipticCoordinates m = sim::smpos_moon(2451545.0);
  EXPECT_NEAR(m.longitude_rad / kDeg, 223.36691, 1e-5);
  EXPECT_NEAR(m.latitude_rad / kDeg, 5.09148, 1e-5);
  EXPECT_NEAR(m.distance_m, 402425.0e3, 1.0e3);
}

TEST(GroEphemMoon, AgreesWithAstronomicalAlmanacFormula1990To2000) {  // GRO-C.2.2-R1
  double max_lon = 0.0, max_lat = 0.0, max_rel = 0.0;
  for (double jd = 2447892.5; jd < 2451910.5; jd += 0.37) {
    double lon, lat, dist;
    aa_moon(jd, lon, lat, dist);
    const sim::EclipticCoordinates m = sim::smpos_moon(jd);
    max_lon = std::max(max_lon, std::fabs(wrap180(m.longitude_rad / kDeg - lon)));
    max_lat = std::max(max_lat, std::fabs(m.latitude_rad / kDeg - lat));
    max_rel = std::max(max_rel, std::fabs(m.distance_m / dist - 1.0));
  }
  std::printf("[ measured ] SMPOS vs AA Moon 1990-2000: max %.3f deg longitude, %.3f deg latitude, %.3f %% "
              "distance\n",
              max_lon, max_lat, 100.0 * max_rel);
  EXPECT_LT(max_lon, 0.55);  // 0.25 + 0.3
  EXPECT_LT(max_lat, 0.45);  // 0.25 + 0.2
  EXPECT_LT(max_rel, 0.004);
}

// ------------------------------------------------------------------------------------------------- aberration

TEST(GroEphemAberration, PerpendicularVelocityHandValues) {  // GRO-2.2.2.3-R1, GRO-2.1.1-R5
  const Eigen::Vector3d u0 = Eigen::Vector3d::UnitX();
  // Earth's orbital speed 29.78 km/s across the line of sight: atan(v/c) = 20.49".
  const Eigen::Vector3d ua = sim::aberrate(u0, Eigen::Vector3d(0.0, 29780.0, 0.0));
  EXPECT_NEAR(angle_between(u0, ua) / kArcsec, 20.489, 0.001);
  EXPECT_GT(ua.y(), 0.0);  // displaced toward the velocity
  EXPECT_NEAR(ua.norm(), 1.0, 1e-15);
  // Orbital aberration at 7.7 km/s: 5.30".
  EXPECT_NEAR(angle_between(u0, sim::aberrate(u0, Eigen::Vector3d(0.0, 0.0, 7700.0))) / kArcsec, 5.298, 0.001);
  // Source at the apex of the motion: no shift; 45 deg from it: (v/c) sin 45.
  EXPECT_LT(angle_between(u0, sim::aberrate(u0, Eigen::Vector3d(29780.0, 0.0, 0.0))), 1e-15);
  const Eigen::Vector3d u45 = Eigen::Vector3d(1.0, 1.0, 0.0).normalized();
  EXPECT_NEAR(angle_between(u45, sim::aberrate(u45, Eigen::Vector3d(29780.0, 0.0, 0.0))) / kArcsec,
              20.489 * std::sqrt(0.5), 0.002);
  // Constant of aberration: |V_E| = kappa c = 29.789 km/s.
  EXPECT_NEAR(sim::kEarthOrbitalSpeed, 29789.0, 1.0);
}

TEST(GroEphemAberration, Eq2_13EarthVelocityDirection) {  // GRO-2.2.2.3-R1
  // Digest A sec 5 #7: at the March equinox (R = +X) V_E_hat = (0, -cos eps, -sin eps).
  const double eps = sim::kMeanObliquityJ2000Rad;
  const Eigen::Vector3d w(0.0, -std::sin(eps), std::cos(eps));
  const Eigen::Vector3d ve = sim::earth_velocity_direction(Eigen::Vector3d(1.5e11, 0.0, 0.0), w);
  EXPECT_LT((ve - Eigen::Vector3d(0.0, -std::cos(eps), -std::sin(eps))).norm(), 1e-15);
  // The ephemeris pole of the J2000 frame at J2000 is that W.
  sim::AppCEphemerisConfig cfg;
  cfg.epoch_jd = 2451545.0;
  const sim::AppCEphemeris eph(cfg);
  EXPECT_LT((eph.ecliptic_pole_eci(0.0) - w).norm(), 1e-12);
  // At any date V_E is perpendicular to R and to W and close to -dR/dt of the Sun (to the flight-path angle of
  // Earth's orbit, at most e = 0.96 deg); -dR/dt has 29.29..30.29 km/s (aphelion .. perihelion).
  cfg.epoch_jd = 2448353.5;
  const sim::AppCEphemeris eq(cfg);
  cfg.earth_velocity = sim::EarthVelocityModel::kEphemerisDerivative;
  const sim::AppCEphemeris deriv(cfg);
  for (int k = 0; k < 60; ++k) {
    const double t = k * 6.1 * 86400.0;
    const Eigen::Vector3d v = eq.earth_velocity_eci(t);
    const Eigen::Vector3d r = eq.sun_position_eci(t);
    EXPECT_NEAR(v.norm(), sim::kEarthOrbitalSpeed, 1e-6);
    EXPECT_LT(std::fabs(v.normalized().dot(r.normalized())), 1e-12);
    EXPECT_LT(std::fabs(v.normalized().dot(eq.ecliptic_pole_eci(t))), 1e-12);
    const Eigen::Vector3d vd = deriv.earth_velocity_eci(t);
    EXPECT_LT(angle_between(v, vd), 1.1 * kDeg);
    EXPECT_GT(vd.norm(), 29280.0);
    EXPECT_LT(vd.norm(), 30300.0);
  }
}

TEST(GroEphemAberration, AnnualAberrationOfTheSun) {  // GRO-2.2.2.3-R1, GRO-2.1.1-R5
  // The Sun seen from the Earth's centre (V_S = 0) is displaced by the annual aberration along -longitude: Meeus
  // ch. 25: -20.4898" / R. With Eq 2-13 at constant speed, exactly atan(kappa) = 20.4955".
  sim::AppCEphemerisConfig cfg;
  cfg.epoch_jd = 2448908.5;
  cfg.frame = sim::GciFrame::kMeanOfDate;
  const sim::AppCEphemeris eph(cfg);
  const Eigen::Vector3d u0 = eph.sun_direction_eci(0.0);
  const Eigen::Vector3d ua = eph.apparent_direction(u0, Eigen::Vector3d::Zero(), 0.0);
  EXPECT_NEAR(angle_between(u0, ua) / kArcsec, 20.4955, 1e-3);
  const Eigen::Matrix3d to_ecl = sim::ecliptic_to_equatorial(sim::mean_obliquity_rad(2448908.5)).transpose();
  const Eigen::Vector3d e0 = to_ecl * u0, ea = to_ecl * ua;
  const double dlon = std::remainder(std::atan2(ea.y(), ea.x()) - std::atan2(e0.y(), e0.x()), 2.0 * kPi);
  EXPECT_NEAR(dlon / kArcsec, -20.4955, 1e-3);
  EXPECT_NEAR(std::asin(ea.z()) / kArcsec, 0.0, 1e-6);
  // With V_E from the ephemeris: Meeus's -20.4898"/R (R = 0.99761 au -> 20.539"), to 0.1".
  cfg.earth_velocity = sim::EarthVelocityModel::kEphemerisDerivative;
  const sim::AppCEphemeris eph_d(cfg);
  const Eigen::Vector3d ud = eph_d.apparent_direction(u0, Eigen::Vector3d::Zero(), 0.0);
  EXPECT_NEAR(angle_between(u0, ud) / kArcsec, 20.4898 / 0.99760775, 0.1);
  // Spacecraft: parallax is included (direction from the spacecraft) and the orbital velocity adds <= 5.3".
  const Eigen::Vector3d r_sc(0.0, 0.0, kRe + 350.0e3), v_sc(7700.0, 0.0, 0.0);
  const Eigen::Vector3d us = eph.apparent_sun_direction(r_sc, v_sc, 0.0);
  const double extra = angle_between(us, ua) / kArcsec;
  EXPECT_LT(extra, 5.3 + 9.3);  // 5.3" orbital + parallax R_sc / R = 9.3"
  EXPECT_GT(angle_between(eph.sun_direction_from(r_sc, 0.0), u0) / kArcsec, 9.0);
}

}  // namespace
