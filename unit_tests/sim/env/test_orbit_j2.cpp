// Unit tests: GRO Profile ephemerides (issue 4) -- orbit with J2 (sim/env/orbit_j2).
//
// Expected values: closed forms and hand calculations written here, published examples (Meeus, Astronomical
// Algorithms, 2nd ed.: ex. 7.a-7.c, 25.b, 26.a, 47.a), the spec digests' worked values (digest A sec 5, digest C
// T-C-8/9/11), and second methods coded in this file (SGP4 J2 short-period terms).
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "env/orbit_j2.hpp"
#include "sim/env/ephem_testutil.hpp"

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;
constexpr double kMu = 3.986004418e14;
constexpr double kRe = 6378137.0;
constexpr double kJ2 = 1.08262668e-3;

using ephem_testutil::angle_between;
using ephem_testutil::wrap180;

// ---------------------------------------------------------------------------------------------------- orbit

TEST(GroEphemOrbit, KeplerNewtonBoundedIterations) {  // GRO-C.2.1-R1
  // Digest C T-C-9: e = 0.1, M = 30 deg -> E = 0.5782551 rad in 3 iterations at the seed's 1e-7 tolerance.
  const sim::KeplerSolution s7 = sim::solve_kepler(30.0 * kDeg, 0.1, 1e-7, 75);
  EXPECT_TRUE(s7.converged);
  EXPECT_EQ(s7.iterations, 3);
  EXPECT_NEAR(s7.E, 0.5782551, 1e-7);
  // M = 0 -> E = 0 with no iteration (seed: "the solution is trivial").
  const sim::KeplerSolution s0 = sim::solve_kepler(0.0, 0.3);
  EXPECT_EQ(s0.E, 0.0);
  EXPECT_EQ(s0.iterations, 0);
  // Residual of Kepler's equation over a grid of M and e, incl. several turns of M.
  for (double e : {0.0, 1e-3, 0.1, 0.5, 0.9, 0.99}) {
    for (double m = -20.0; m <= 20.0; m += 0.37) {
      const sim::KeplerSolution s = sim::solve_kepler(m, e);
      EXPECT_TRUE(s.converged) << "e=" << e << " M=" << m;
      EXPECT_LE(s.iterations, 75);
      EXPECT_NEAR(s.E - e * std::sin(s.E), m, 1e-11) << "e=" << e << " M=" << m;
    }
  }
  // The bound holds: 2 iterations are not enough for e = 0.99 near perigee; the solver stops and says so.
  const sim::KeplerSolution sb = sim::solve_kepler(0.01, 0.99, 1e-12, 2);
  EXPECT_FALSE(sb.converged);
  EXPECT_EQ(sb.iterations, 2);
  EXPECT_THROW(sim::solve_kepler(1.0, 1.0), std::invalid_argument);
}

TEST(GroEphemOrbit, FastoxDigestCasesWithCosIRepair) {  // GRO-C.2.1-R1, GRO-2.2.2.1-R1
  constexpr double kMuKm = 398600.4418e9;  // digest C T-C-8: mu = 398600.4418 km^3/s^2
  sim::KeplerElements el;
  el.a_m = 6828.14e3;
  el.e = 0.0;
  el.i_rad = 28.5 * kDeg;
  el.raan_rad = 0.0;
  el.argp_rad = 0.0;
  el.mean_anomaly_rad = 0.0;
  Eigen::Vector3d r, v;
  sim::kepler_state(el, kMuKm, r, v);
  EXPECT_LT((r - Eigen::Vector3d(6828.14e3, 0.0, 0.0)).norm(), 1e-3);
  EXPECT_LT((v - Eigen::Vector3d(0.0, 6714.5387, 3645.6971)).norm(), 1e-3);
  el.mean_anomaly_rad = kPi / 2.0;  // T/4
  sim::kepler_state(el, kMuKm, r, v);
  EXPECT_LT((r - Eigen::Vector3d(0.0, 6000.6863e3, 3258.1068e3)).norm(), 0.5);
  EXPECT_LT((v - Eigen::Vector3d(-7640.4279, 0.0, 0.0)).norm(), 1e-3);
  // T-C-9: the case that tells cos i (repaired C-13) from the printed sin i (Omega = 40 deg).
  el.a_m = 7000.0e3;
  el.e = 0.1;
  el.raan_rad = 40.0 * kDeg;
  el.argp_rad = 60.0 * kDeg;
  el.mean_anomaly_rad = 30.0 * kDeg;
  sim::kepler_state(el, kMuKm, r, v);
  EXPECT_LT((r - Eigen::Vector3d(-4148.8109e3, 3830.7801e3, 3041.2860e3)).norm(), 0.5);
  EXPECT_LT((v - Eigen::Vector3d(-6012.6622, -5581.1966, -222.9267)).norm(), 1e-3);
  // Vis-viva: v^2 = mu (2/r - 1/a).
  EXPECT_NEAR(v.squaredNorm(), kMuKm * (2.0 / r.norm() - 1.0 / el.a_m), 1e-6 * v.squaredNorm());
}

TEST(GroEphemOrbit, CircularPeriodAt350kmHandValue) {  // GRO-1.1-R1
  sim::OrbitJ2Config cfg;
  cfg.elements = sim::circular_elements(350.0e3, 28.5 * kDeg, 0.3, 0.2);
  cfg.j2_secular = false;
  const sim::OrbitJ2 orbit(cfg);
  const double a = kRe + 350.0e3;
  const double period = 2.0 * kPi * std::sqrt(a * a * a / kMu);
  EXPECT_NEAR(orbit.keplerian_period(), period, 1e-9 * period);
  EXPECT_NEAR(orbit.keplerian_period(), 5492.287, 0.01);  // 91.54 min (digest A Table P-1 note)
  // Two-body: the state repeats after one period, the radius is a and the speed sqrt(mu/a) everywhere.
  Eigen::Vector3d r0, v0, r1, v1;
  orbit.state_eci(0.0, r0, v0);
  orbit.state_eci(period, r1, v1);
  EXPECT_LT((r1 - r0).norm(), 1e-5);
  EXPECT_LT((v1 - v0).norm(), 1e-8);
  for (int k = 0; k < 50; ++k) {
    Eigen::Vector3d r, v;
    orbit.state_eci(k * 123.4, r, v);
    EXPECT_NEAR(r.norm(), a, 1e-6);
    EXPECT_NEAR(v.norm(), std::sqrt(kMu / a), 1e-9);
  }
}

TEST(GroEphemOrbit, J2NodalRegressionMatchesClosedForm) {  // GRO-1.1-R1, GRO-2.2.2.1-R1
  // Closed form -3/2 n J2 (Re/p)^2 cos i (p = a for the circular GRO orbit), and hand values in deg/day.
  struct Case {
    double altitude_m;
    double hand_deg_per_day;
  };
  for (const Case c : {Case{350.0e3, -7.2632}, Case{450.0e3, -6.8977}}) {
    sim::OrbitJ2Config cfg;
    cfg.elements = sim::circular_elements(c.altitude_m, 28.5 * kDeg, 1.0, 0.0);
    const sim::OrbitJ2 orbit(cfg);
    const double a = kRe + c.altitude_m;
    const double n = std::sqrt(kMu / (a * a * a));
    const double closed = -1.5 * n * kJ2 * (kRe / a) * (kRe / a) * std::cos(28.5 * kDeg);
    EXPECT_NEAR(orbit.rates().raan_rad_s, closed, 1e-12 * std::fabs(closed));
    EXPECT_NEAR(orbit.rates().raan_rad_s * 86400.0 / kDeg, c.hand_deg_per_day, 1e-3);
    // Perigee and mean-anomaly rates, the other two first-order formulas.
    const double k = kJ2 * (kRe / a) * (kRe / a);
    const double s2 = std::pow(std::sin(28.5 * kDeg), 2);
    EXPECT_NEAR(orbit.rates().argp_rad_s, 0.75 * n * k * (4.0 - 5.0 * s2), 1e-18);
    EXPECT_NEAR(orbit.rates().mean_anomaly_rad_s, n * (1.0 + 1.5 * k * (1.0 - 1.5 * s2)), 1e-18);
    // The position follows: the ascending-node crossing (z = 0 upward) nearest one day later lies at the epoch
    // node turned by the regression about Z, one whole number of nodal periods on.
    const double turns = std::round(86400.0 / orbit.nodal_period());
    double lo = (turns - 0.01) * orbit.nodal_period(), hi = (turns + 0.01) * orbit.nodal_period();
    for (int it = 0; it < 100; ++it) {  // bisection on z(t), which rises through 0 at the node
      const double mid = 0.5 * (lo + hi);
      (orbit.position_eci(mid).z() < 0.0 ? lo : hi) = mid;
    }
    const double t_node = 0.5 * (lo + hi);
    const Eigen::Vector3d r_node = orbit.position_eci(t_node);
    EXPECT_NEAR(t_node, turns * orbit.nodal_period(), 1e-6);
    EXPECT_NEAR(wrap180(std::atan2(r_node.y(), r_node.x()) / kDeg - 1.0 / kDeg), closed * t_node / kDeg, 1e-9);
    EXPECT_NEAR(wrap180(std::atan2(r_node.y(), r_node.x()) / kDeg - 1.0 / kDeg) * 86400.0 / t_node,
                c.hand_deg_per_day, 1e-3);
    std::printf("[ measured ] %.0f km: node rate %.5f deg/day (closed form %.5f), nodal period %.2f s\n",
                c.altitude_m / 1e3, orbit.rates().raan_rad_s * 86400.0 / kDeg, closed * 86400.0 / kDeg,
                orbit.nodal_period());
  }
}

TEST(GroEphemOrbit, TwoBodyEnergyAndAngularMomentumConserved) {  // GRO-C.2.1-R1
  sim::OrbitJ2Config cfg;
  cfg.elements.a_m = kRe + 400.0e3;
  cfg.elements.e = 0.1;
  cfg.elements.i_rad = 28.5 * kDeg;
  cfg.elements.raan_rad = 2.0;
  cfg.elements.argp_rad = 1.0;
  cfg.elements.mean_anomaly_rad = 0.5;
  cfg.j2_secular = false;
  const sim::OrbitJ2 orbit(cfg);
  const double a = cfg.elements.a_m;
  const double energy = -kMu / (2.0 * a);
  const double h = std::sqrt(kMu * a * (1.0 - 0.01));
  Eigen::Vector3d r0, v0;
  orbit.state_eci(0.0, r0, v0);
  const Eigen::Vector3d h_dir0 = r0.cross(v0).normalized();
  for (int k = 0; k <= 200; ++k) {
    Eigen::Vector3d r, v;
    orbit.state_eci(k * 432.0, r, v);
    EXPECT_NEAR(0.5 * v.squaredNorm() - kMu / r.norm(), energy, 1e-11 * std::fabs(energy));
    EXPECT_NEAR(r.cross(v).norm(), h, 1e-11 * h);
    EXPECT_LT(angle_between(r.cross(v), h_dir0), 1e-12);
  }
  // The numerical propagator with the J2 term off conserves the same two integrals to integration accuracy.
  sim::J2Field two_body;
  two_body.include_j2 = false;
  sim::OrbitState x0;
  x0.r_m = r0;
  x0.v_m_s = v0;
  sim::J2Propagator prop(x0, 5.0, two_body);
  prop.propagate_to(86400.0);
  const sim::OrbitState& x1 = prop.state();
  EXPECT_NEAR(0.5 * x1.v_m_s.squaredNorm() - kMu / x1.r_m.norm(), energy, 1e-9 * std::fabs(energy));
  EXPECT_NEAR(x1.r_m.cross(x1.v_m_s).norm(), h, 1e-9 * h);
  // ... and lands where Kepler puts it (16 revolutions).
  EXPECT_LT((x1.r_m - orbit.position_eci(86400.0)).norm(), 5.0);
}

TEST(GroEphemOrbit, SecularVelocityIsTimeDerivativeOfPosition) {  // GRO-2.2.2.1-R1, GRO-2.2.2.3-R1 (V_S)
  sim::OrbitJ2Config cfg;
  cfg.elements.a_m = kRe + 350.0e3;
  cfg.elements.e = 0.01;
  cfg.elements.i_rad = 28.5 * kDeg;
  cfg.elements.raan_rad = 0.7;
  cfg.elements.argp_rad = 2.1;
  cfg.elements.mean_anomaly_rad = 4.0;
  const sim::OrbitJ2 orbit(cfg);
  for (double t : {0.0, 1000.0, 33333.3, 86400.0 * 3.0}) {
    const double dt = 0.5;
    const Eigen::Vector3d fd = (orbit.position_eci(t + dt) - orbit.position_eci(t - dt)) / (2.0 * dt);
    const Eigen::Vector3d v = orbit.velocity_eci(t);
    EXPECT_LT((fd - v).norm(), 1e-7 * v.norm()) << "t=" << t;  // (n dt)^2 / 6 = 5e-8 relative
  }
}

TEST(GroEphemOrbit, ElementsFromStateRoundTrip) {  // GRO-2.1.2-R2 (Keplerian elements in and out)
  sim::KeplerElements el;
  el.a_m = 7000.0e3;
  el.e = 0.1;
  el.i_rad = 28.5 * kDeg;
  el.raan_rad = 40.0 * kDeg;
  el.argp_rad = 60.0 * kDeg;
  el.mean_anomaly_rad = 30.0 * kDeg;
  Eigen::Vector3d r, v;
  sim::kepler_state(el, kMu, r, v);
  const sim::KeplerElements back = sim::elements_from_state(r, v, kMu);
  EXPECT_NEAR(back.a_m, el.a_m, 1e-6);
  EXPECT_NEAR(back.e, el.e, 1e-12);
  EXPECT_NEAR(back.i_rad, el.i_rad, 1e-12);
  EXPECT_NEAR(back.raan_rad, el.raan_rad, 1e-12);
  EXPECT_NEAR(back.argp_rad, el.argp_rad, 1e-10);
  EXPECT_NEAR(back.mean_anomaly_rad, el.mean_anomaly_rad, 1e-10);
  // Circular: the mean anomaly returned is the argument of latitude.
  const sim::KeplerElements c = sim::circular_elements(350.0e3, 28.5 * kDeg, 1.0, 2.5);
  sim::kepler_state(c, kMu, r, v);
  const sim::KeplerElements cb = sim::elements_from_state(r, v, kMu);
  EXPECT_LT(cb.e, 1e-10);
  EXPECT_NEAR(cb.raan_rad, 1.0, 1e-12);
  EXPECT_NEAR(std::remainder(cb.argp_rad + cb.mean_anomaly_rad - 2.5, 2.0 * kPi), 0.0, 1e-9);
}

// SGP4's first-order J2 short-period terms (Hoots & Roehrich 1980, SPACETRACK Report No. 3; Vallado et al. 2006),
// for a circular mean orbit: mean elements -> osculating state. Second method for the numerical comparison below.
void j2_short_period_state(const sim::KeplerElements& mean, Eigen::Vector3d& r, Eigen::Vector3d& v) {
  const double a = mean.a_m;
  const double n = std::sqrt(kMu / (a * a * a));
  const double ci = std::cos(mean.i_rad), si = std::sin(mean.i_rad);
  const double temp1 = 0.5 * kJ2 * kRe * kRe / a;  // p = a
  const double temp2 = temp1 / a;
  const double con41 = 3.0 * ci * ci - 1.0;
  const double u_mean = mean.argp_rad + mean.mean_anomaly_rad;
  const double s2u = std::sin(2.0 * u_mean), c2u = std::cos(2.0 * u_mean);
  const double rad = a * (1.0 - 1.5 * temp2 * con41) + 0.5 * temp1 * si * si * c2u;
  const double u = u_mean - 0.25 * temp2 * (7.0 * ci * ci - 1.0) * s2u;
  const double node = mean.raan_rad + 1.5 * temp2 * ci * s2u;
  const double inc = mean.i_rad + 1.5 * temp2 * ci * si * c2u;
  const double rdot = -n * temp1 * si * si * s2u;
  const double rudot = std::sqrt(kMu / a) + n * temp1 * (si * si * c2u + 1.5 * con41);
  const Eigen::Vector3d p(std::cos(node), std::sin(node), 0.0);
  const Eigen::Vector3d q(-std::sin(node) * std::cos(inc), std::cos(node) * std::cos(inc), std::sin(inc));
  const Eigen::Vector3d ur = std::cos(u) * p + std::sin(u) * q;
  const Eigen::Vector3d ut = -std::sin(u) * p + std::cos(u) * q;
  r = rad * ur;
  v = rdot * ur + rudot * ut;
}

TEST(GroEphemOrbit, NumericalJ2AgreesWithSecularModelToShortPeriodAmplitude) {  // GRO-2.2.2.1-R1, GRO-1.1-R1
  sim::OrbitJ2Config cfg;
  cfg.elements = sim::circular_elements(350.0e3, 28.5 * kDeg, 30.0 * kDeg, 50.0 * kDeg);
  const sim::OrbitJ2 orbit(cfg);
  sim::OrbitState x0;
  j2_short_period_state(orbit.elements_at(0.0), x0.r_m, x0.v_m_s);  // a real orbit with these mean elements
  const sim::J2Field field;
  sim::J2Propagator prop(x0, 10.0, field);
  const double e0 = sim::j2_specific_energy(x0.r_m, x0.v_m_s, field);
  const double hz0 = x0.r_m.cross(x0.v_m_s).z();
  // Hand amplitude of the short-period terms (a = 6728 km, i = 28.5 deg, J2 Re^2/a = 6.55 km): mean-radius offset
  // -1.5 (J2 Re^2/a)(1 - 1.5 sin^2 i) = -6.47 km, +-0.37 km radial 2u, +-3.6 km along-track 2u, ~2 km cross-track:
  // about 7.5 km at most. Over a day the omitted second-order (J2^2) secular terms add a few km of along-track drift.
  double max_first_orbit = 0.0, max_day = 0.0, max_sp_first_orbit = 0.0, max_sp_day = 0.0, max_de = 0.0, max_dhz = 0.0;
  const double period = orbit.nodal_period();
  for (int k = 1; k <= 8640; ++k) {
    const double t = 10.0 * k;
    prop.propagate_to(t);
    const sim::OrbitState& x = prop.state();
    const double d = (x.r_m - orbit.position_eci(t)).norm();
    Eigen::Vector3d r_sp, v_sp;
    j2_short_period_state(orbit.elements_at(t), r_sp, v_sp);
    const double d_sp = (x.r_m - r_sp).norm();
    max_day = std::max(max_day, d);
    max_sp_day = std::max(max_sp_day, d_sp);
    if (t <= period) {
      max_first_orbit = std::max(max_first_orbit, d);
      max_sp_first_orbit = std::max(max_sp_first_orbit, d_sp);
    }
    max_de = std::max(max_de, std::fabs(sim::j2_specific_energy(x.r_m, x.v_m_s, field) / e0 - 1.0));
    max_dhz = std::max(max_dhz, std::fabs(x.r_m.cross(x.v_m_s).z() / hz0 - 1.0));
  }
  std::printf(
      "[ measured ] numerical J2 vs secular: first orbit %.3f km, 1 day %.3f km; vs secular + SGP4 short period: "
      "first orbit %.3f km, 1 day %.3f km; energy drift %.2e, h_z drift %.2e\n",
      max_first_orbit / 1e3, max_day / 1e3, max_sp_first_orbit / 1e3, max_sp_day / 1e3, max_de, max_dhz);
  EXPECT_GT(max_first_orbit, 5.0e3);   // the short-period terms are really there (the comparison has teeth) ...
  EXPECT_LT(max_first_orbit, 8.0e3);   // ... and they are all there is in the first orbit
  EXPECT_LT(max_day, 12.0e3);          // a wrong rate coefficient (10 %) would give ~40 km
  EXPECT_LT(max_sp_first_orbit, 0.5e3);  // secular + short period = the real orbit, to second order
  EXPECT_LT(max_sp_day, 8.0e3);
  EXPECT_LT(max_de, 2e-9);  // the J2 field's integrals, energy and z angular momentum (RK4 at 10 s)
  EXPECT_LT(max_dhz, 2e-9);
}

}  // namespace
