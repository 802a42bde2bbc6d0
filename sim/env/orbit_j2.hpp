// GRO spacecraft orbit for the Profile/Truth side: Keplerian elements at an epoch, Kepler's equation (Newton),
// J2 secular rates of the node, perigee and mean anomaly; plus a numerical two-body + J2 propagator (RK4) used to
// cross-check the analytic model.
//
// Seed 000: Sec 1.1 (operational orbit circular, 350-450 km, i = 28.5 deg), Sec 2.2.2.1 (S/C ephemeris from
// FASTOX, "analytic Earth orbit") and App. C.2.1 (FASTOX: Eqs C-6..C-20, Newton iteration on Kepler's equation,
// "a user option indicates if Earth perturbations are to be included"). Requirements: GRO-1.1-R1, GRO-2.1.1-R3,
// GRO-2.1.2-R2 (epoch and initial Keplerian elements), GRO-2.2.2.1-R1, GRO-C.2.1-R1.
//
// OCR repairs (digest C sec 7): Eq C-13 is printed "... cos Omega sin i"; the spherical-triangle expression (and
// C-19's l2 coefficient) needs cos i:  y = r [cos(w+v) sin O + sin(w+v) cos O cos i].  The brackets of C-18..C-20
// are garbled; the velocity used is  v = (n a / r) [a sqrt(1-e^2) cos E Q - a sin E P]  with P = (k2, l2, m2)
// (perigee direction) and Q = (k1, l1, m1) of App. C, i.e. the derivative of C-12..C-14 at fixed elements.
//
// TRUTH MODEL: OrbitJ2 (analytic). Position = FASTOX ellipse evaluated with the mean elements advanced by the
// first-order J2 secular rates (Brouwer/Kozai mean elements, J2 only):
//   p = a (1 - e^2), eta = sqrt(1 - e^2), n = sqrt(mu / a^3), k = J2 (Re / p)^2
//   dOmega/dt = -3/2 n k cos i
//   domega/dt =  3/4 n k (4 - 5 sin^2 i)
//   dM/dt     =  n [1 + 3/4 k eta (3 cos^2 i - 1)]
// Velocity = the exact time derivative of that position:
//   v = (dM/dt / n) v_kepler + domega/dt (h_hat x r) + dOmega/dt (Z x r)
// so r and v are kinematically consistent (v = dr/dt; with J2 off it is the FASTOX velocity). The analytic model
// carries no short-period terms: against a real J2 orbit with the same mean elements its position is off by the
// first-order short-period amplitude, ~7 km at 350 km / 28.5 deg (mostly a constant -1.5 (J2 Re^2/a)(1 - 1.5
// sin^2 i) = -6.5 km radial offset of the mean radius, plus 2u terms), and its velocity by ~10 m/s; second-order
// (J2^2) secular terms are omitted (along-track drift ~5 km/day at 350 km; measured against the numerical
// propagator in unit_tests/sim/env/test_orbit_j2.cpp: 7.2 km max over the first orbit, 9.1 km over a day).
// For attitude work (gravity gradient, field, Sun parallax, aberration) that is negligible, and the analytic model
// is deterministic, cheap, and evaluable at any t with no integration state. J2Propagator (numerical, RK4 on two-body + J2 acceleration) is
// the cross-check; it is not the default truth.
//
// Frame: GCI = mean equator and equinox of J2000 (seed App. A.1 leaves the epoch open). The J2 axis is taken as
// GCI Z, i.e. precession of the Earth's pole since J2000 (0.014 deg/yr) is ignored.
// Units: m, m/s, s since the element epoch, rad. Constants: mu = kMuEarth, Re = kEarthRadius (orbit.hpp),
// J2 = kJ2Earth (EGM96 / WGS-84 value).
#pragma once

#include <Eigen/Core>

#include "env/orbit.hpp"

namespace sim {

constexpr double kJ2Earth = 1.08262668e-3;  ///< EGM96 / WGS-84 unnormalised J2 (-C20)

/// Classical (Keplerian) elements. Angles in rad, a in m. For a circular orbit (e = 0) the perigee is undefined:
/// argp + mean anomaly is then the argument of latitude (measured from the ascending node).
struct KeplerElements {
  double a_m = kEarthRadius + 350.0e3;         ///< semi-major axis
  double e = 0.0;                               ///< eccentricity, 0 <= e < 1
  double i_rad = 28.5 * 0.017453292519943295;  ///< inclination (GRO-1.1-R1: 28.5 deg)
  double raan_rad = 0.0;                        ///< right ascension of the ascending node
  double argp_rad = 0.0;                        ///< argument of perigee
  double mean_anomaly_rad = 0.0;                ///< mean anomaly
};

/// Circular-orbit elements: a = kEarthRadius + altitude, e = 0, argp = 0, mean anomaly = argument of latitude u0.
KeplerElements circular_elements(double altitude_m, double inclination_rad, double raan_rad, double arg_latitude_rad);

struct KeplerSolution {
  double E = 0.0;        ///< eccentric anomaly, rad, in [-pi, pi] + the 2 pi k of the input M
  int iterations = 0;    ///< Newton steps taken
  bool converged = false;
};

/// Kepler's equation M = E - e sin E (C-6) by Newton's method (C-8): E_0 = M (E_0 = pi for e > 0.8, where E_0 = M
/// can overshoot), E_i = E_(i-1) + (M + e sin E_(i-1) - E_(i-1)) / (1 - e cos E_(i-1)), stopping when the correction
/// is below tol_rad or after max_iterations (seed: 75). M == 0 gives E = 0 with no iteration. M is reduced to
/// [-pi, pi) for the iteration and the 2 pi multiple is added back. Requires 0 <= e < 1 (throws otherwise).
KeplerSolution solve_kepler(double mean_anomaly_rad, double e, double tol_rad = 1e-12, int max_iterations = 75);

/// FASTOX position and velocity (C-9..C-20, OCR-repaired) of the elements as given (two-body, no rates), in the
/// frame of the elements. Throws if a <= 0 or e outside [0, 1).
void kepler_state(const KeplerElements& el, double mu, Eigen::Vector3d& r_m, Eigen::Vector3d& v_m_s,
                  double tol_rad = 1e-12, int max_iterations = 75);

/// Osculating elements of a bound state (inverse of kepler_state). e < 1e-11 -> argp = 0 and the mean anomaly is
/// the argument of latitude; i < 1e-11 -> raan = 0 and the node line is +X. Angles wrapped to [0, 2 pi).
/// Throws if the state is not an ellipse.
KeplerElements elements_from_state(const Eigen::Vector3d& r_m, const Eigen::Vector3d& v_m_s, double mu = kMuEarth);

struct J2SecularRates {
  double raan_rad_s = 0.0;          ///< dOmega/dt
  double argp_rad_s = 0.0;          ///< domega/dt
  double mean_anomaly_rad_s = 0.0;  ///< dM/dt (anomalistic mean motion, J2-corrected)
};

/// First-order J2 secular rates of mean elements a, e, i (see the header comment).
J2SecularRates j2_secular_rates(double a_m, double e, double i_rad, double mu = kMuEarth, double j2 = kJ2Earth,
                                double re_m = kEarthRadius);

struct OrbitJ2Config {
  KeplerElements elements;      ///< mean elements at t = 0 (the epoch)
  double mu = kMuEarth;         ///< m^3/s^2
  double j2 = kJ2Earth;
  double re_m = kEarthRadius;   ///< J2 reference radius
  bool j2_secular = true;       ///< false: pure two-body FASTOX
  double kepler_tol_rad = 1e-12;
  int kepler_max_iterations = 75;
};

/// Analytic orbit: FASTOX + J2 secular rates. The truth S/C ephemeris (see the header comment).
class OrbitJ2 {
 public:
  /// Throws std::invalid_argument for a <= 0, e outside [0, 1) or mu <= 0 (a perigee below the surface is not
  /// checked).
  explicit OrbitJ2(const OrbitJ2Config& config = OrbitJ2Config{});

  const OrbitJ2Config& config() const { return config_; }
  const J2SecularRates& rates() const { return rates_; }  ///< all zero when j2_secular is false

  double keplerian_mean_motion() const { return n_; }           ///< rad/s, sqrt(mu / a^3)
  double keplerian_period() const;                              ///< s, 2 pi sqrt(a^3 / mu)
  double nodal_period() const;                                  ///< s, 2 pi / (dM/dt + domega/dt)

  /// Mean elements at t (rates applied, angles not wrapped).
  KeplerElements elements_at(double t_s) const;

  void state_eci(double t_s, Eigen::Vector3d& r_eci_m, Eigen::Vector3d& v_eci_m_s) const;
  Eigen::Vector3d position_eci(double t_s) const;
  Eigen::Vector3d velocity_eci(double t_s) const;

 private:
  OrbitJ2Config config_;
  J2SecularRates rates_;
  double n_ = 0.0;
};

// ------------------------------------------------------------------------------------------ numerical (cross-check)

struct J2Field {
  double mu = kMuEarth;
  double j2 = kJ2Earth;
  double re_m = kEarthRadius;
  bool include_j2 = true;
};

/// Gravitational acceleration (m/s^2, GCI) of the point mass plus the J2 zonal term about GCI Z:
///   a = -mu r / r^3 - 3/2 J2 mu Re^2 / r^5 [x (1 - 5 z^2/r^2), y (1 - 5 z^2/r^2), z (3 - 5 z^2/r^2)].
Eigen::Vector3d j2_acceleration(const Eigen::Vector3d& r_m, const J2Field& field = J2Field{});

/// Specific orbital energy in that field (J/kg), conserved by the exact flow:
///   E = v^2/2 - mu/r + mu J2 Re^2 P2(z/r) / r^3,  P2(s) = (3 s^2 - 1)/2.
/// (The z component of r x v is the other integral of the J2 field.)
double j2_specific_energy(const Eigen::Vector3d& r_m, const Eigen::Vector3d& v_m_s, const J2Field& field = J2Field{});

struct OrbitState {
  double t_s = 0.0;
  Eigen::Vector3d r_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d v_m_s = Eigen::Vector3d::Zero();
};

/// Fixed-step classic RK4 on (r, v) with j2_acceleration.
class J2Propagator {
 public:
  /// Throws std::invalid_argument if max_step_s <= 0 or |r0| == 0.
  J2Propagator(const OrbitState& x0, double max_step_s = 10.0, const J2Field& field = J2Field{});

  const OrbitState& state() const { return x_; }
  const J2Field& field() const { return field_; }

  /// One RK4 step of dt (any sign) from x; pure.
  OrbitState rk4_step(const OrbitState& x, double dt) const;

  /// Advance to time t_s (forward or backward) in equal steps no longer than max_step_s.
  void propagate_to(double t_s);

 private:
  OrbitState x_;
  double max_step_;
  J2Field field_;
};

}  // namespace sim
