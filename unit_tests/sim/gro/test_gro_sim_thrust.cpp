// GRO simulator: thrust on the orbit and the mass (issue 14, D-130..D-133): Cowell integration of (r, v) from the
// first thrust, propellant flow, CM and inertia with the propellant gone, actuator frames outside their gro.dbc
// range. Expected values are closed forms written out below (Gauss's equation for a circular orbit, the rocket
// equation, the thrusters' trapezoid impulse, r x F by hand, point-mass inertia), or an independent propagator
// (sim::J2Propagator, RK4), never a run of the code under test.
// Seed figures: Sec 1.1.2 (13,555 kg EOL empty, 1,931 kg hydrazine), Sec 4.2.5.4 (OAT 444.822 N along +Z_B,
// Table 4-1 positions), gro.dbc OBC_OAT (TIMER_LOAD 0.128 s/count), D-052 (OAT Isp 230 s, ramps 50/100 ms).
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <string>
#include <vector>

#include "env/orbit_j2.hpp"
#include "gro/gro_sim.hpp"
#include "gro_icd.h"

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;
constexpr uint64_t kTick = 128000;  // us
constexpr double kG0 = 9.80665;

// A quiet GRO on a 400 km circular orbit (u = 0 at t = 0), body +Z_B (the OAT thrust axis) along the velocity at
// t = 0: r = a (1, 0, 0), v = v (0, cos i, sin i), so q_ib = rotation about X by i - 90 deg.
sim::GroSimConfig burn_config(bool j2) {
  sim::GroSimConfig c;
  c.seed = 11;
  c.sensor_noise = false;
  c.unit_errors = false;
  c.mode = sim::GroAttitudeMode::kDynamics;
  c.torques = sim::GroTorqueSwitches{false, false, false, false, false, true};
  const double inc = 28.5 * kDeg;
  c.orbit.elements = sim::circular_elements(400.0e3, inc, 0.0, 0.0);
  c.orbit.j2_secular = j2;
  c.q_ib0 = Eigen::Quaterniond(Eigen::AngleAxisd(inc - 0.5 * kPi, Eigen::Vector3d::UnitX()));
  return c;
}

sim::CanFrame oat_frame(uint8_t icntl, uint16_t timer_counts, uint8_t seq) {
  gro_icd_obc_oat_t m{};
  m.icntl = icntl;
  m.arm = 1;
  m.bank1 = 1;
  m.bank2 = 1;
  m.chl = 0xF;
  m.timer_load = timer_counts;
  m.oat_seq = seq;
  sim::CanFrame f;
  f.id = GRO_ICD_OBC_OAT_FRAME_ID;
  f.dlc = uint8_t(gro_icd_obc_oat_pack(f.data, &m, 8));
  return f;
}

struct BurnRun {
  sim::GroSim s;
  uint64_t k = 0;
  std::vector<std::string> cols;
  explicit BurnRun(const sim::GroSimConfig& c) : s(c), cols(s.truth_columns()) {}
  void tick(const std::vector<sim::CanFrame>& cmds = {}) {
    std::vector<sim::CanFrame> out;
    s.sensor_frames(k * kTick, out);
    for (const auto& f : cmds) s.on_frame(f, k * kTick);
    s.propagate(k * kTick, (k + 1) * kTick);
    ++k;
  }
  double truth(const std::string& name) const {
    std::vector<double> row;
    s.truth_row(row);
    for (std::size_t i = 0; i < cols.size(); ++i)
      if (cols[i] == name) return row[i];
    ADD_FAILURE() << "no truth column " << name;
    return std::nan("");
  }
};

// The burn: all four OATs from t = 0 for 100 timer counts = 12.8 s (valve open), ramps 50 ms up, 100 ms down.
constexpr uint16_t kBurnCounts = 100;
constexpr double kValveOpenS = kBurnCounts * 0.128;
constexpr double kOatN = 444.822;
constexpr double kOatIsp = 230.0;
// Trapezoid impulse of one OAT: F (T + (t_fall - t_rise) / 2) (gro_thrusters.hpp)
constexpr double kImpulseOneNs = kOatN * (kValveOpenS + (0.100 - 0.050) / 2.0);
constexpr double kImpulseNs = 4.0 * kImpulseOneNs;  // 22,819.4 N s
constexpr double kMass0 = 13555.0 + 1931.0;         // seed Sec 1.1.2
const double kPropUsed = kImpulseNs / (kOatIsp * kG0);  // 10.117 kg

void fire_burn(BurnRun& r) {
  r.tick({oat_frame(0xF, kBurnCounts, 1)});
  while (r.k * 0.128 < kValveOpenS + 1.0) r.tick();  // valve closes at 12.8 s, thrust is 0 at 12.9 s
}

// Mass after the burn = m0 - total impulse / (Isp g0), the impulse from the trapezoid (thrust figures of the seed).
TEST(GroSimThrust, MassAfterBurnIsImpulseOverIspG0) {
  BurnRun r(burn_config(false));
  EXPECT_DOUBLE_EQ(r.truth("mass_kg"), kMass0);
  EXPECT_EQ(r.truth("orbit_integrated"), 0.0);
  fire_burn(r);
  EXPECT_NEAR(r.truth("prop_used_kg"), kPropUsed, 1e-9 * kPropUsed);
  EXPECT_NEAR(r.truth("mass_kg"), kMass0 - kPropUsed, 1e-9 * kMass0);
  EXPECT_NEAR(r.s.mass_kg(), kMass0 - kPropUsed, 1e-9 * kMass0);
  EXPECT_EQ(r.truth("orbit_integrated"), 1.0);
}

// The simulator's prescribed command schedule (no flight node): the same OBC_OAT frame at t = 0.128 s gives the
// same propellant as the frame received from the bus, and it counts as received and applied.
TEST(GroSimThrust, CommandScheduleFiresTheOatsWithoutANode) {
  sim::GroSimConfig c = burn_config(false);
  c.command_schedule = {{kTick, oat_frame(0xF, kBurnCounts, 1)}};
  BurnRun r(c);
  while (r.k * 0.128 < kValveOpenS + 1.2) r.tick();
  EXPECT_NEAR(r.s.propellant_used_kg(), kPropUsed, 1e-9 * kPropUsed);
  EXPECT_EQ(r.s.frame_counters().received, 1u);
  EXPECT_EQ(r.s.frame_counters().applied, 1u);
}

// Gauss's equation for a circular orbit: a tangential Delta v changes a by Delta a = 2 a^2 v Delta v / mu, with
// Delta v from the rocket equation, Isp g0 ln(m0 / m1). Kepler (orbit.j2 off): the osculating a is constant
// after the burn. Tolerance 1e-3 of Delta a: the first-order equation leaves out 2.5 Delta v / v = 4.8e-4 of it
// (1/a1 = 1/a - (2 v Dv + Dv^2)/mu expanded), the thrust direction held inertial while the velocity turns by
// n t costs (n T)^2 / 6 = 3.6e-5.
TEST(GroSimThrust, TangentialBurnRaisesSemiMajorAxisByGauss) {
  BurnRun r(burn_config(false));
  const double mu = sim::kMuEarth;
  const double a = sim::kEarthRadius + 400.0e3;
  const double v = std::sqrt(mu / a);
  EXPECT_NEAR(r.truth("sma_m"), a, 1e-6 * a);
  fire_burn(r);
  const double dv = kOatIsp * kG0 * std::log(kMass0 / (kMass0 - kPropUsed));  // 1.4740 m/s
  const double da = 2.0 * a * a * v * dv / mu;                                  // ~2,600 m
  const double a1 = r.truth("sma_m");
  EXPECT_NEAR(a1 - a, da, 1e-3 * da) << "dv " << dv;
  for (int j = 0; j < 200; ++j) r.tick();  // Kepler: nothing else changes a
  EXPECT_NEAR(r.truth("sma_m"), a1, 1e-3);
}

// With J2 on, the osculating a oscillates (short-period J2 terms, km); the energy in the J2 field does not, so
// sma_energy_m = -mu / (2 E) changes only by the thrust's work: Delta a_E = 2 a_E^2 v Delta v / mu with a_E and the
// speed v at the burn start. Tolerance 2e-3: the 1e-3 above plus the speed's change over the burn under J2
// (|dv/dt| <= 1.5 J2 mu Re^2 / r^4 ~ 0.013 m/s^2, x 12.8 s = 0.17 m/s of 7,670: 2.2e-5) with margin.
TEST(GroSimThrust, TangentialBurnChangesEnergySemiMajorAxisUnderJ2) {
  BurnRun r(burn_config(true));
  const double mu = sim::kMuEarth;
  const double aE0 = r.truth("sma_energy_m");
  Eigen::Vector3d r0, v0;
  r.s.orbit_state(r0, v0);
  fire_burn(r);
  const double dv = kOatIsp * kG0 * std::log(kMass0 / (kMass0 - kPropUsed));
  const double da = 2.0 * aE0 * aE0 * v0.norm() * dv / mu;
  EXPECT_NEAR(r.truth("sma_energy_m") - aE0, da, 2e-3 * da);
  const double aE1 = r.truth("sma_energy_m");
  for (int j = 0; j < 2000; ++j) r.tick();  // 256 s: the energy integral holds after the burn
  EXPECT_NEAR(r.truth("sma_energy_m"), aE1, 0.05);
}

// No thrust, Cowell from t = 0: over one orbit the integrated state matches the analytic Kepler orbit (j2 off: the
// analytic model is exact) and an independent RK4 two-body + J2 propagator (j2 on). Tolerance 1 m: the AMB step
// tolerance is rel_tol |r| = 1e-12 x 6.8e6 m = 6.8e-6 m per step, 43,400 steps per orbit: 0.3 m if every local
// error added up.
TEST(GroSimThrust, NoThrustIntegratedOrbitMatchesAnalyticAndRk4OverOneOrbit) {
  for (bool j2 : {false, true}) {
    sim::GroSimConfig c = burn_config(j2);
    c.integrate_orbit_from_start = true;
    BurnRun r(c);
    sim::OrbitJ2 analytic(c.orbit);
    sim::OrbitState x0;
    analytic.state_eci(0.0, x0.r_m, x0.v_m_s);
    sim::J2Field field;
    field.include_j2 = j2;
    sim::J2Propagator rk4(x0, 1.0, field);
    const double period = 2.0 * kPi * std::sqrt(std::pow(c.orbit.elements.a_m, 3) / sim::kMuEarth);
    double worst = 0.0;
    while (r.k * 0.128 < period) {
      r.tick();
      if (r.k % 500 != 0) continue;
      Eigen::Vector3d ri, vi;
      r.s.orbit_state(ri, vi);
      rk4.propagate_to(r.k * 0.128);
      worst = std::max(worst, (ri - rk4.state().r_m).norm());
      if (!j2) worst = std::max(worst, (ri - analytic.position_eci(r.k * 0.128)).norm());
    }
    EXPECT_LT(worst, 1.0) << "j2 " << j2;
    EXPECT_EQ(r.s.propellant_used_kg(), 0.0);
  }
}

// A CM offset enters the thruster torque as (r_i - r_cm) x F_i. All four OATs (Table 4-1: (+-0.381, 0, -0.475),
// (0, +-0.381, -0.475), thrust F z_B): sum (r_i - c) x F z = (-4 c_y F, 4 c_x F, 0), here c = (5 mm, -3 mm, 0):
// (4 x 0.003 x 444.822, 4 x 0.005 x 444.822, 0) = (5.3379, 8.8964, 0) N m on a tick of full thrust. The propellant
// used by then moves the CM by under 1e-7 m (dm = 0.2 kg of 15,486): 1e-4 N m margin.
TEST(GroSimThrust, CmOffsetGivesThrusterTorqueRxF) {
  sim::GroSimConfig c = burn_config(false);
  c.cm_offset_b_m = Eigen::Vector3d(0.005, -0.003, 0.0);
  BurnRun r(c);
  r.tick({oat_frame(0xF, kBurnCounts, 1)});  // ramps up over the first 50 ms
  r.tick();                                  // 0.128 .. 0.256 s: full thrust
  EXPECT_NEAR(r.truth("tthr_x"), 4.0 * 0.003 * kOatN, 1e-4);
  EXPECT_NEAR(r.truth("tthr_y"), 4.0 * 0.005 * kOatN, 1e-4);
  EXPECT_NEAR(r.truth("tthr_z"), 0.0, 1e-4);
  EXPECT_NEAR(r.truth("fthr_z"), 4.0 * kOatN, 1e-9 * kOatN);
  EXPECT_NEAR(r.truth("cmo_x"), 0.005, 1e-7);
  EXPECT_NEAR(r.truth("cmo_y"), -0.003, 1e-7);
}

// The propellant leaves the tanks (point masses at (+-0.9, +-0.9, -0.475) m, drained equally, D-131): with the CM
// at the nominal, the CM moves by d = dm 0.475 / m1 along +Z and the inertia loses, per axis,
//   dIxx = dIyy = -dm (0.9^2 + 0.475^2) - m1 d^2,  dIzz = -dm (0.9^2 + 0.9^2),  products unchanged
// (the four tanks are symmetric about Z).
TEST(GroSimThrust, PropellantMovesCmAndInertiaAsPointMasses) {
  sim::GroSimConfig c = burn_config(false);
  BurnRun r(c);
  const Eigen::Matrix3d I0 = c.inertia_b;
  fire_burn(r);
  const double dm = kPropUsed, m1 = kMass0 - kPropUsed;
  const double d = dm * 0.475 / m1;
  EXPECT_NEAR(r.truth("cmo_z"), d, 1e-9);
  EXPECT_NEAR(r.truth("cmo_x"), 0.0, 1e-12);
  EXPECT_NEAR(r.truth("cmo_y"), 0.0, 1e-12);
  const Eigen::Matrix3d I = r.s.inertia_b();
  EXPECT_NEAR(I(0, 0) - I0(0, 0), -dm * (0.81 + 0.475 * 0.475) - m1 * d * d, 1e-6);
  EXPECT_NEAR(I(1, 1) - I0(1, 1), -dm * (0.81 + 0.475 * 0.475) - m1 * d * d, 1e-6);
  EXPECT_NEAR(I(2, 2) - I0(2, 2), -dm * 1.62, 1e-6);
  EXPECT_NEAR(I(0, 1), I0(0, 1), 1e-9);
  EXPECT_NEAR(I(0, 2), I0(0, 2), 1e-9);
  EXPECT_NEAR(I(1, 2), I0(1, 2), 1e-9);
}

// An empty tank gives no thrust: with 5 kg of propellant the burn stops after 5 kg (impulse 5 Isp g0); the mass
// ends at the dry mass.
TEST(GroSimThrust, BurnStopsWhenThePropellantIsGone) {
  sim::GroSimConfig c = burn_config(false);
  c.propellant_kg = 5.0;
  BurnRun r(c);
  const double a = sim::kEarthRadius + 400.0e3;
  fire_burn(r);
  EXPECT_NEAR(r.s.mass_kg(), 13555.0, 1e-9);
  EXPECT_NEAR(r.s.propellant_used_kg(), 5.0, 1e-9);
  const double dv = kOatIsp * kG0 * std::log(13560.0 / 13555.0);
  const double v = std::sqrt(sim::kMuEarth / a);
  const double da = 2.0 * a * a * v * dv / sim::kMuEarth;
  EXPECT_NEAR(r.truth("sma_m") - a, da, 2e-3 * da);
}

// Actuator frames with a field outside its gro.dbc range (RW and MTA counts beyond the 12-bit +-2047) are counted
// as rejected and never applied; an in-range frame next to them is applied.
TEST(GroSimThrust, OutOfRangeActuatorFramesAreRejectedNotApplied) {
  sim::GroSimConfig c = burn_config(false);
  BurnRun r(c);
  gro_icd_obc_rw_t rw{};
  rw.rw1_cmd = 2048;  // one past the register
  sim::CanFrame f;
  f.id = GRO_ICD_OBC_RW_FRAME_ID;
  f.dlc = uint8_t(gro_icd_obc_rw_pack(f.data, &rw, 8));
  gro_icd_obc_mta_t mt{};
  mt.mtorq2 = -3000;
  sim::CanFrame g;
  g.id = GRO_ICD_OBC_MTA_FRAME_ID;
  g.dlc = uint8_t(gro_icd_obc_mta_pack(g.data, &mt, 8));
  r.tick({f, g});
  EXPECT_EQ(r.s.frame_counters().rejected, 2u);
  EXPECT_EQ(r.s.frame_counters().applied, 0u);
  EXPECT_EQ(r.s.rwa().commanded_counts()[0], 0);
  EXPECT_EQ(r.s.mta().commanded_counts()[1], 0);
  EXPECT_EQ(r.truth("frames_rejected"), 2.0);
  rw.rw1_cmd = 2047;
  f.dlc = uint8_t(gro_icd_obc_rw_pack(f.data, &rw, 8));
  r.tick({f});
  EXPECT_EQ(r.s.frame_counters().rejected, 2u);
  EXPECT_EQ(r.s.frame_counters().applied, 1u);
  EXPECT_EQ(r.s.rwa().commanded_counts()[0], 2047);
}

// Ownership (digest I sec 3.2): before any ACE_AUTH the OBC owns the OAT drive electronics; an ACE_OAT frame that
// would fire is counted as ignored and moves nothing (no propellant, the orbit stays analytic). The same frame
// from the OBC fires.
TEST(GroSimThrust, OatFrameFromTheNonOwnerIsIgnoredAndMovesNothing) {
  BurnRun r(burn_config(false));
  sim::CanFrame f = oat_frame(0xF, kBurnCounts, 1);
  f.id = GRO_ICD_ACE_OAT_FRAME_ID;  // same layout as OBC_OAT
  for (int j = 0; j < 20; ++j) r.tick({f});
  EXPECT_EQ(r.s.frame_counters().ignored, 20u);
  EXPECT_EQ(r.s.propellant_used_kg(), 0.0);
  EXPECT_EQ(r.truth("orbit_integrated"), 0.0);
  r.tick({oat_frame(0xF, kBurnCounts, 1)});
  EXPECT_GT(r.s.propellant_used_kg(), 0.0);
  EXPECT_EQ(r.truth("orbit_integrated"), 1.0);
}

// Truth wheel inertia (D-133): the default is not the flight nominal 0.848035 kg m^2 (seed line 3093, what the OBC's
// TACPRO KWS is built on) but differs from it per wheel by 0.5 % to 1.35 %; the simulator's wheel speeds are
// L_mw_i / I_i with those truth inertias (the tachs count them): 100 N m s on a wheel at rest body gives
// 100 / 0.85651535 = 116.7522 rad/s on wheel 1, not 100 / 0.848035 = 117.9197.
TEST(GroSimThrust, TruthWheelInertiaIsItsOwnParameterNotTheFlightNominal) {
  const sim::GroSimConfig d;
  for (int i = 0; i < 4; ++i) {
    const double rel = std::abs(d.wheel_inertia_kgm2[i] / 0.848035 - 1.0);
    EXPECT_GE(rel, 0.0049) << "wheel " << i + 1;  // 0.5 % (the literals are rounded to 1e-8)
    EXPECT_LE(rel, 0.0135) << "wheel " << i + 1;
  }
  sim::GroSimConfig c = burn_config(false);
  c.torques.thrusters = false;
  c.wheels_held = true;
  c.wheel_momentum0_Nms = Eigen::Vector4d::Constant(100.0);
  c.wheel_inertia_kgm2 = Eigen::Vector4d(0.85651535, 0.84379483, 0.85227518, 0.83955465);
  c.inertia_b = 1e12 * Eigen::Matrix3d::Identity();  // the body does not move: the wheel speed is L / I_i
  sim::GroSim s(c);
  const Eigen::Vector4d w = s.wheel_speeds_relative();
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(w[i], 100.0 / c.wheel_inertia_kgm2[i], 1e-6) << "wheel " << i + 1;
  EXPECT_GT(std::abs(w[0] - 100.0 / 0.848035), 1.0);
  EXPECT_EQ(s.rwa().config().inertia_kgm2, c.wheel_inertia_kgm2);
}

}  // namespace
