// Earth shadow: cylindrical (umbra only, boolean) and conical (umbra + penumbra, sunlit fraction 0..1) models.
//
// Spec: HESSI digest §7 "Environment" ("cylindrical shadow (penumbra optional)"), P-11 (eclipse <= ~36 min per
// 96.7-min orbit); the Sun sensors (CSS, FSS, SAS) take the sunlit fraction as input (FSS/SAS SPI = 0 in eclipse).
//
// Cylindrical: the spacecraft at r (ECI, m) is in shadow iff it is behind the Earth, r . s < 0, and inside the
// cylinder of radius R_E about the Sun line, |r - (r . s) s| < R_E (s = unit Earth -> Sun; Sun rays parallel).
// For a circular orbit of radius r with the Sun in the orbit plane (beta = 0) the shadowed arc is
// 2 asin(R_E / r): a fraction asin(R_E / r) / pi of the orbit (0.3670 = 35.49 min of 96.69 min at 600 km).
//
// Conical (Montenbruck & Gill, Satellite Orbits, 2000, §3.4.2): with the apparent radii, seen from the spacecraft,
// of the Sun a = asin(R_S / |r_S - r|) and of the Earth b = asin(R_E / |r|), and their apparent separation c:
//   c >= a + b          -> 1 (full Sun)
//   c <= b - a          -> 0 (umbra)                      (b > a always holds below ~1e8 km)
//   c <= a - b          -> 1 - b^2/a^2 (annular; only far from the Earth)
//   otherwise           -> 1 - A / (pi a^2), A = the overlap area of two discs of radii a, b at distance c
//                          (planar small-disc approximation): x = (c^2 + a^2 - b^2)/(2c), y = sqrt(a^2 - x^2),
//                          A = a^2 acos(x/a) + b^2 acos((c - x)/b) - c y.
// The fraction is continuous in position and close to 1/2 where the Sun's centre sits on the Earth's limb (c = b),
// which is the cylindrical boundary up to the solar parallax (|r| / 1 AU = 5e-5 rad). At 600 km and beta = 0,
// c changes at the orbit rate n, so each penumbra lasts 2 a / n = 8.6 s.
//
// DEFAULT: cylindrical. The HESSI Sun sensors are binary-lit in every digest test, the 8 Hz control laws do not
// resolve an 8-s penumbra, and the digest names cylindrical as the truth model; the conical model is available for
// scenarios that study the SPI transitions. Neither model includes the atmosphere (refraction / absorption adds
// ~1-2 s to the umbra entry at 600 km) or the Earth's oblateness (R_E = WGS-84 equatorial radius).
#pragma once

#include <Eigen/Core>

#include "env/orbit.hpp"
#include "env/sun.hpp"

namespace sim {

enum class EclipseModel { kCylindrical, kConical };

struct EclipseConfig {
  EclipseModel model = EclipseModel::kCylindrical;
  double earth_radius_m = kEarthRadius;
  double sun_radius_m = kSunRadius;  ///< used by the conical model only
};

/// Cylindrical umbra test. `sun_dir_eci` need not be unit (only its direction is used; zero -> never in shadow).
bool in_cylindrical_shadow(const Eigen::Vector3d& r_eci_m, const Eigen::Vector3d& sun_dir_eci,
                           double earth_radius_m = kEarthRadius);

/// Conical model: fraction of the solar disc visible from r (0 = umbra, 1 = full Sun). `sun_pos_eci_m` is the Sun's
/// position relative to the Earth's centre (m). A position inside the Earth returns 0.
double sunlit_fraction_conical(const Eigen::Vector3d& r_eci_m, const Eigen::Vector3d& sun_pos_eci_m,
                               double earth_radius_m = kEarthRadius, double sun_radius_m = kSunRadius);

class Eclipse {
 public:
  /// Throws std::invalid_argument if a radius is not positive.
  explicit Eclipse(const EclipseConfig& config = EclipseConfig{});

  const EclipseConfig& config() const { return config_; }

  /// Sunlit fraction 0..1 with the configured model (cylindrical: exactly 0 or 1).
  double sunlit_fraction(const Eigen::Vector3d& r_eci_m, const Eigen::Vector3d& sun_pos_eci_m) const;

 private:
  EclipseConfig config_;
};

}  // namespace sim
