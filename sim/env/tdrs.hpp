// TDRS ephemerides for the GRO truth model: TDRS-East and TDRS-West as ideal geostationary satellites.
//
// Seed 000 Sec 2.2.2.1 (S/C and TDRS positions "via FASTOX (Earth orbit) or DTAPRE"; no TDRS elements or longitudes
// given), Sec 2.2.7 (the HGA tracks TDRS-E or TDRS-W; it needs their directions T_E, T_W), Sec 5 EPHEM inputs
// TDREP_i / TDRWP_i "TDRS-East/West current position in ECI coordinates (from Truth Model)"; digest A sec 6 item 1
// (TDRS E/W positions are ours to choose). Requirement: GRO-2.1.1-R3 (TDRS ephemerides).
//
// Model (decision): each TDRS is on the circular equatorial orbit of radius a_geo = (mu / omega_E^2)^(1/3)
// (42 164.17 km with mu = 3.986004418e14 m^3/s^2, omega_E = 7.292115e-5 rad/s), fixed above the geographic
// longitude lambda (east positive): TDRS-East at 41 deg W (lambda = -41 deg), TDRS-West at 171 deg W (-171 deg),
// the two operational TDRS slots of the GRO era. Station-keeping residuals (inclination, drift) are not modelled.
// Frames, as the GRO truth model uses them (D-057): Earth-fixed -> GCI of date by the Greenwich sidereal angle
//   theta(t) = GMST(JD0) + omega_E t   (GMST IAU 1982 at the epoch, TT taken for UT1 as in D-051; the same Earth
//                                       rotation the IGRF conversion uses)
//   r_of_date = a_geo (cos(theta + lambda), sin(theta + lambda), 0)
// and GCI J2000 = P^T r_of_date, P the IAU 1976 precession J2000 -> mean of date at the epoch (held over the run, as
// the field conversion holds it). Velocity: omega_E z x r, rotated the same way. Units: m, m/s, s since the epoch.
#pragma once

#include <Eigen/Core>

namespace sim {

enum class TdrsId { kEast = 0, kWest = 1 };

constexpr double kTdrsEastLongitudeDeg = -41.0;   ///< 41 deg W (decision, see the file comment)
constexpr double kTdrsWestLongitudeDeg = -171.0;  ///< 171 deg W

/// (mu / omega^2)^(1/3), m. Throws std::invalid_argument for non-positive or non-finite inputs.
double geostationary_radius_m(double mu_m3_s2, double earth_rate_rad_s);

struct TdrsConfig {
  double epoch_jd_tt = 2448353.5;                                    ///< t = 0
  double east_longitude_rad = kTdrsEastLongitudeDeg * 0.017453292519943295;
  double west_longitude_rad = kTdrsWestLongitudeDeg * 0.017453292519943295;
  double radius_m = 0.0;     ///< 0 = geostationary_radius_m(kMuEarth, kEarthRotationRate)
  bool precess_to_j2000 = true;  ///< false: positions stay in the mean equator of date (at the epoch)
};

class TdrsEphemeris {
 public:
  /// Throws std::invalid_argument for a non-finite epoch or longitude, or a negative / non-finite radius.
  explicit TdrsEphemeris(const TdrsConfig& cfg = TdrsConfig{});

  /// Greenwich sidereal angle at t (rad, not wrapped).
  double sidereal_angle_rad(double t_s) const;
  /// Position in the mean equator and equinox of date (at the epoch), m.
  Eigen::Vector3d position_of_date(TdrsId id, double t_s) const;
  /// Position in GCI J2000 (or of date when precess_to_j2000 is false), m.
  Eigen::Vector3d position_gci(TdrsId id, double t_s) const;
  /// Velocity in the same frame as position_gci, m/s.
  Eigen::Vector3d velocity_gci(TdrsId id, double t_s) const;
  double radius_m() const { return radius_; }
  double longitude_rad(TdrsId id) const { return id == TdrsId::kEast ? cfg_.east_longitude_rad : cfg_.west_longitude_rad; }
  const Eigen::Matrix3d& precession() const { return prec_; }

 private:
  TdrsConfig cfg_;
  double radius_ = 0.0;
  double gmst0_ = 0.0;
  Eigen::Matrix3d prec_ = Eigen::Matrix3d::Identity();  // J2000 -> of date (identity when not precessing)
};

}  // namespace sim
