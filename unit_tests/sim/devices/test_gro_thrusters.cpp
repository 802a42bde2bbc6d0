// Unit tests: GRO thruster model sim/devices/gro_thrusters and its drive-source selection (seed 000 Sec 4.2.5.3,
// 4.2.5.4, Table 4-1, Sec 1.2.1). Expected values are computed here by hand or from an independent formula:
//   - Table 4-1 is transcribed below from the seed (not taken from the model), thrust directions from the seed's
//     Sec 4.2.5.3 expression, torques r x F with Eigen's cross product, pair sums per digest I sec 1.2;
//   - the digest B sec 7.5 reference torques are published values;
//   - trapezoid impulses: areas of triangles and rectangles worked out in the comments.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <array>
#include <cmath>

#include "devices/gro_thrusters.hpp"
#include "sim/devices/gro_device_testutil.hpp"

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;

using gro_device_testutil::expect_vec_near;

// =============================================================================================== thrusters

// Table 4-1 (m, body), transcribed from the seed; index = thruster (ACT 1..8, then OAT A, B, C, D).
const double kTable41[12][3] = {
    {1.659, 1.546, -0.475},  {-1.659, 1.546, -0.475},  {-1.659, -1.546, -0.475}, {1.659, -1.546, -0.475},
    {1.659, 1.463, -0.475},  {-1.659, 1.463, -0.475},  {-1.659, -1.463, -0.475}, {1.659, -1.463, -0.475},
    {0.381, 0.0, -0.475},    {-0.381, 0.0, -0.475},    {0.0, 0.381, -0.475},     {0.0, -0.381, -0.475}};

Eigen::Vector3d table_r(int i) { return Eigen::Vector3d(kTable41[i][0], kTable41[i][1], kTable41[i][2]); }

// Seed Sec 4.2.5.3 direction with theta = 0: theta_i = 0, 180, 180, 0 deg for 1/5, 2/6, 3/7, 4/8; phi = 29 deg.
Eigen::Vector3d act_dir(int n) {
  const double th = (n % 4 == 2 || n % 4 == 3) ? kPi : 0.0;
  const double ph = 29.0 * kDeg;
  return Eigen::Vector3d(std::cos(th) * std::sin(ph), std::sin(th) * std::sin(ph), std::cos(ph));
}

// Fire ACT mask at t = 0 for 256 ms on a fresh model; evaluate at t = 0.1 s (flat top).
sim::GroActCommand act_cmd(std::uint8_t mask, std::uint16_t on_ms, std::uint8_t seq) {
  sim::GroActCommand c;
  c.valve_mask = mask;
  c.on_time_ms = on_ms;
  c.seq = seq;
  c.llt_en = true;
  return c;
}

std::uint8_t bit(int n) { return static_cast<std::uint8_t>(1u << (n - 1)); }

TEST(GroThrusters, DefaultsFromSeed) {  // GRO-4.2.5.3-R1, GRO-4.2.5.3-R4, GRO-4.2.5.4-R1, GRO-1.2.1-R1
  const sim::GroThrusters thr;
  for (int i = 0; i < 12; ++i) {
    expect_vec_near(thr.spec(i).position_b, table_r(i), 0.0);
    EXPECT_EQ(thr.spec(i).nominal_N, i < 8 ? 22.241 : 444.822);
  }
  for (int n = 1; n <= 8; ++n) expect_vec_near(thr.direction_b(sim::gro_act(n)), act_dir(n), 1e-15);
  expect_vec_near(thr.direction_b(0), Eigen::Vector3d(0.48481, 0.0, 0.87462), 5e-6);  // digest B sec 7.5
  for (int n = 1; n <= 4; ++n) expect_vec_near(thr.direction_b(sim::gro_oat(n)), Eigen::Vector3d::UnitZ(), 1e-15);
}

TEST(GroThrusters, SingleTorquesMatchDigestReference) {  // GRO-4.2.5.3-R5 (digest B sec 7.5 table, V-THR-1)
  const Eigen::Vector3d ref[8] = {{30.0734, -37.3933, -16.6700}, {30.0734, 37.3933, 16.6700},
                                  {-30.0734, 37.3933, -16.6700}, {-30.0734, -37.3933, 16.6700},
                                  {28.4589, -37.3933, -15.7750}, {28.4589, 37.3933, 15.7750},
                                  {-28.4589, 37.3933, -15.7750}, {-28.4589, -37.3933, 15.7750}};
  for (int n = 1; n <= 8; ++n) {
    sim::GroThrusters thr;
    thr.command_act(0.0, act_cmd(bit(n), 256, 1));
    expect_vec_near(thr.torque_b(0.1), ref[n - 1], 1e-3);
    // and from the transcribed table: r x F
    expect_vec_near(thr.torque_b(0.1), table_r(n - 1).cross(22.241 * act_dir(n)), 1e-12);
  }
}

TEST(GroThrusters, PairTorquesFromTable41) {  // GRO-4.2.5.3-R5, GRO-1.2.1.8-R1 (ACT pairs), digest I sec 1.2
  struct Pair {
    int a, b;
    Eigen::Vector3d axis;
  };
  // default pair table: +X = 1+2, -X = 3+4, +Y = 2+3, -Y = 1+4, +Z = 2+4, -Z = 1+3; B side 5..8 the same
  const Pair pairs[6] = {{1, 2, Eigen::Vector3d::UnitX()},  {3, 4, -Eigen::Vector3d::UnitX()},
                         {2, 3, Eigen::Vector3d::UnitY()},  {1, 4, -Eigen::Vector3d::UnitY()},
                         {2, 4, Eigen::Vector3d::UnitZ()},  {1, 3, -Eigen::Vector3d::UnitZ()}};
  const double mag_a[3] = {60.147, 74.787, 33.340};  // digest B sec 7.5 (N m), A side
  for (int side = 0; side < 2; ++side) {
    for (int p = 0; p < 6; ++p) {
      const int a = pairs[p].a + 4 * side, b = pairs[p].b + 4 * side;
      const Eigen::Vector3d expected =
          table_r(a - 1).cross(22.241 * act_dir(a)) + table_r(b - 1).cross(22.241 * act_dir(b));
      sim::GroThrusters thr;
      thr.command_act(0.0, act_cmd(static_cast<std::uint8_t>(bit(a) | bit(b)), 256, 7));
      const Eigen::Vector3d t = thr.torque_b(0.1);
      expect_vec_near(t, expected, 1e-12);
      // pure torque about the pair's axis
      EXPECT_GT(t.dot(pairs[p].axis), 0.0) << "pair " << a << "+" << b;
      EXPECT_NEAR((t - t.dot(pairs[p].axis) * pairs[p].axis).norm(), 0.0, 1e-12);
      if (side == 0) {
        EXPECT_NEAR(t.norm(), mag_a[p / 2], 1e-3);
      }
      // every pair also pushes +Z with 2 F cos 29 = 38.905 N (X components cancel or add for 1+3 / 2+4)
      EXPECT_NEAR(thr.force_b(0.1).z(), 2.0 * 22.241 * std::cos(29.0 * kDeg), 1e-12);
    }
  }
}

TEST(GroThrusters, CgOffsetChangesTorqueByOffsetCrossForce) {  // GRO-4.2.5.3-R5, GRO-1.2.1.8-R1 (CG offset)
  sim::GroThrusters thr;
  thr.command_act(0.0, act_cmd(static_cast<std::uint8_t>(bit(1) | bit(2)), 256, 1));
  const Eigen::Vector3d t0 = thr.torque_b(0.1);
  const Eigen::Vector3d f = thr.force_b(0.1);
  const Eigen::Vector3d c(0.019, -0.019, 0.019);  // 1.9 cm on each axis (Sec 1.2.1.8 3-sigma)
  thr.set_cg_b(c);
  // torque about c: sum (r_i - c) x F_i = T0 - c x F
  expect_vec_near(thr.torque_b(0.1) - t0, -c.cross(f), 1e-12);
  // by hand: F = (0, 0, 38.9052), -c x F = (0.019 Fz, 0.019 Fz, 0)
  const double fz = 2.0 * 22.241 * std::cos(29.0 * kDeg);
  expect_vec_near(thr.torque_b(0.1) - t0, Eigen::Vector3d(0.019 * fz, 0.019 * fz, 0.0), 1e-12);
}

TEST(GroThrusters, PulseImpulseTrapezoid) {  // GRO-4.2.5.3-R2, digest B V-THR-2
  const double F = 22.241, rise = 0.020, fall = 0.040;
  {
    sim::GroThrusters thr(sim::GroThrusterConfig{}, 10.0);
    thr.command_act(10.0, act_cmd(bit(3), 256, 1));
    EXPECT_NEAR(thr.thrust_N(2, 10.010), 0.5 * F, 1e-12);  // half-way up the rise
    EXPECT_NEAR(thr.thrust_N(2, 10.100), F, 1e-12);
    EXPECT_NEAR(thr.thrust_N(2, 10.276), 0.5 * F, 1e-12);  // half-way down the decay
    EXPECT_EQ(thr.thrust_N(2, 10.297), 0.0);
    // impulse = F (T + (t_fall - t_rise) / 2) = 22.241 * 0.266
    const double j = F * (0.256 + (fall - rise) / 2.0);
    EXPECT_NEAR(thr.impulse_Ns(2, 10.0, 11.0), j, 1e-12);
    thr.advance_to(10.128);
    thr.advance_to(11.0);
    EXPECT_NEAR(thr.total_impulse_Ns(2), j, 1e-12);
    EXPECT_NEAR(thr.valve_open_time_s(2), 0.256, 1e-12);
    EXPECT_EQ(thr.pulse_count(2), 1u);
    EXPECT_NEAR(thr.propellant_kg(2), j / (220.0 * 9.80665), 1e-15);
    EXPECT_EQ(thr.act_last_fired_mask(), bit(3));
  }
  {  // zero ramp times: a rectangle, impulse = F T
    sim::GroThrusterConfig cfg;
    cfg.thruster[0].rise_s = 0.0;
    cfg.thruster[0].fall_s = 0.0;
    sim::GroThrusters thr(cfg);
    thr.command_act(0.0, act_cmd(bit(1), 100, 1));
    EXPECT_EQ(thr.thrust_N(0, 0.0), F);
    EXPECT_EQ(thr.thrust_N(0, 0.1000001), 0.0);
    EXPECT_NEAR(thr.impulse_Ns(0, 0.0, 1.0), F * 0.1, 1e-12);
  }
  {  // short pulse (10 ms < rise): up to F/2 at 10 ms, down at slope F/fall in 20 ms
    // area = (F/2)(0.010)/2 + (F/2)(0.020)/2 = 0.0075 F
    sim::GroThrusters thr;
    thr.command_act(0.0, act_cmd(bit(1), 10, 1));
    EXPECT_NEAR(thr.thrust_N(0, 0.010), 0.5 * F, 1e-12);
    EXPECT_NEAR(thr.thrust_N(0, 0.020), 0.25 * F, 1e-12);
    EXPECT_EQ(thr.thrust_N(0, 0.0301), 0.0);
    EXPECT_NEAR(thr.impulse_Ns(0, 0.0, 1.0), 0.0075 * F, 1e-12);
  }
}

TEST(GroThrusters, NewSeqRestartsPulse) {  // GRO-4.2.5.3-R2, digest I sec 1.2 (a new seq restarts a pulse)
  const double F = 22.241;
  {  // restart while on: continuous firing from 0 to 0.18 s, one valve opening
    sim::GroThrusters thr;
    thr.command_act(0.0, act_cmd(bit(1), 100, 1));
    thr.command_act(0.064, act_cmd(bit(1), 100, 1));  // same seq repeated: nothing new
    EXPECT_EQ(thr.thrust_N(0, 0.1401), 0.0);
    thr.command_act(0.080, act_cmd(bit(1), 100, 2));  // new seq: closes at 0.18 instead of 0.10
    EXPECT_NEAR(thr.thrust_N(0, 0.15), F, 1e-12);
    thr.advance_to(1.0);
    EXPECT_NEAR(thr.total_impulse_Ns(0), F * (0.18 + (0.040 - 0.020) / 2.0), 1e-12);
    EXPECT_EQ(thr.pulse_count(0), 1u);
    EXPECT_NEAR(thr.valve_open_time_s(0), 0.18, 1e-12);
  }
  {  // restart during the tail-off continues from the current level
    // open 0..0.1; at 0.11 the level is 1 - 0.01/0.04 = 0.75; reopen for 0.1 s: back at 1 after 0.25 * 0.02 s
    // areas (x F): rise 0.01, flat 0.08, decay 0.1-0.11 0.00875, re-rise 0.11-0.115 0.004375, flat 0.115-0.21
    // 0.095, decay 0.02; total 0.218125
    sim::GroThrusters thr;
    thr.command_act(0.0, act_cmd(bit(2), 100, 1));
    thr.command_act(0.11, act_cmd(bit(2), 100, 2));
    EXPECT_NEAR(thr.thrust_N(1, 0.11), 0.75 * F, 1e-12);
    EXPECT_NEAR(thr.thrust_N(1, 0.1125), 0.875 * F, 1e-12);
    thr.advance_to(1.0);
    EXPECT_NEAR(thr.total_impulse_Ns(1), 0.218125 * F, 1e-12);
    EXPECT_EQ(thr.pulse_count(1), 2u);
  }
  {  // ON_TIME 0 with a new seq stops that valve; thrusters outside the mask keep their pulse
    sim::GroThrusters thr;
    thr.command_act(0.0, act_cmd(static_cast<std::uint8_t>(bit(1) | bit(4)), 200, 1));
    thr.command_act(0.05, act_cmd(bit(1), 0, 2));
    EXPECT_NEAR(thr.thrust_N(0, 0.07), 0.5 * F, 1e-12);  // decaying since 0.05
    EXPECT_NEAR(thr.thrust_N(3, 0.15), F, 1e-12);        // ACT 4 still on
    thr.advance_to(1.0);
    EXPECT_NEAR(thr.total_impulse_Ns(0), F * (0.05 + 0.01), 1e-12);
  }
}

TEST(GroThrusters, GateInhibitScaleAndFaults) {  // GRO-1.2.2-R2 (drive inhibit), GRO-4.2.5.3-R3 (S_i)
  const double F = 22.241;
  sim::GroThrusters thr;
  auto c = act_cmd(bit(1), 256, 1);
  c.llt_en = false;
  thr.command_act(0.0, c);
  EXPECT_EQ(thr.thrust_N(0, 0.1), 0.0);
  c = act_cmd(bit(2), 256, 2);
  c.inhibit = true;  // control laws run, no valve actuation; the PE reports what would have fired
  thr.command_act(0.2, c);
  EXPECT_EQ(thr.thrust_N(1, 0.3), 0.0);
  EXPECT_EQ(thr.act_would_fire_mask(), bit(2));
  EXPECT_FALSE(thr.act_gate());
  // inhibit arriving mid-pulse cuts the valve at that time: open 1.0..1.1 -> impulse F (0.1 + 0.01)
  thr.command_act(1.0, act_cmd(bit(3), 256, 3));
  c = act_cmd(bit(3), 256, 3);
  c.inhibit = true;
  thr.command_act(1.1, c);
  thr.advance_to(2.0);
  EXPECT_NEAR(thr.total_impulse_Ns(2), F * (0.1 + (0.040 - 0.020) / 2.0), 1e-12);
  // scale factor S_i
  thr.set_scale(4, 0.0);  // ACT 5 failed
  thr.set_scale(5, 0.5);  // ACT 6 at half thrust
  thr.command_act(3.0, act_cmd(static_cast<std::uint8_t>(bit(5) | bit(6)), 256, 4));
  EXPECT_EQ(thr.thrust_N(4, 3.1), 0.0);
  EXPECT_NEAR(thr.thrust_N(5, 3.1), 0.5 * F, 1e-12);
  expect_vec_near(thr.force_b(3.1), 0.5 * F * act_dir(6), 1e-12);
  // faults: failed closed never fires; stuck open fires without a command
  thr.set_fault(6, sim::GroThrusterFault::kFailedClosed, 4.0);
  thr.set_fault(7, sim::GroThrusterFault::kStuckOpen, 4.0);
  thr.command_act(4.0, act_cmd(bit(7), 256, 5));
  EXPECT_EQ(thr.thrust_N(6, 4.1), 0.0);
  EXPECT_NEAR(thr.thrust_N(7, 10.0), F, 1e-12);
  thr.abort_all(10.0);  // a stuck valve ignores the abort too
  EXPECT_NEAR(thr.thrust_N(7, 11.0), F, 1e-12);
  thr.set_fault(7, sim::GroThrusterFault::kNone, 11.0);
  EXPECT_EQ(thr.thrust_N(7, 11.05), 0.0);
}

TEST(GroThrusters, MisalignmentDirection) {  // GRO-4.2.5.3-R4, GRO-4.2.5.4-R1 (OAT direction, OCR row 2)
  sim::GroThrusters thr;
  const double da = 0.01, de = -0.02;
  thr.set_misalignment(sim::gro_act(2), da, de);
  // seed expression for theta_2 = 180 deg, phi = 29 deg
  const double th = kPi, ph = 29.0 * kDeg;
  const Eigen::Vector3d v(std::cos(th) * std::sin(ph) - std::sin(th) * da + std::cos(th) * std::cos(ph) * de,
                          std::sin(th) * std::sin(ph) + std::cos(th) * da + std::sin(th) * std::cos(ph) * de,
                          std::cos(ph) - std::sin(ph) * de);
  expect_vec_near(thr.direction_b(1), v.normalized(), 1e-15);
  EXPECT_LT((thr.direction_b(1) - v).norm(), 3e-4);  // the seed's linear form differs by O(d^2)
  // OAT C (alpha = 90 deg): dA tilts toward -X, dE toward +Y (row 2 reads sin(alpha) dE)
  thr.set_misalignment(sim::gro_oat(3), 0.01, 0.0);
  expect_vec_near(thr.direction_b(sim::gro_oat(3)), Eigen::Vector3d(-0.01, 0.0, 1.0).normalized(), 1e-15);
  thr.set_misalignment(sim::gro_oat(3), 0.0, 0.01);
  expect_vec_near(thr.direction_b(sim::gro_oat(3)), Eigen::Vector3d(0.0, 0.01, 1.0).normalized(), 1e-15);
  // OAT A (alpha = 0): dE tilts toward +X (radial)
  thr.set_misalignment(sim::gro_oat(1), 0.0, 0.01);
  expect_vec_near(thr.direction_b(sim::gro_oat(1)), Eigen::Vector3d(0.01, 0.0, 1.0).normalized(), 1e-15);
}

sim::GroOatCommand oat_all(std::uint16_t timer, std::uint8_t seq) {
  sim::GroOatCommand c;
  c.icntl = 0xF;
  c.arm = true;
  c.bank1 = true;
  c.bank2 = true;
  c.chl = 0xF;
  c.timer_load = timer;
  c.seq = seq;
  return c;
}

TEST(GroThrusters, OatTorquesAndNetForce) {  // GRO-4.2.5.4-R1, digest B V-THR-5
  const double F = 444.822;
  // one at a time: A -> -Y, B -> +Y, C -> +X, D -> -X, 444.822 * 0.381 = 169.477 N m
  const Eigen::Vector3d ref[4] = {-Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitX(),
                                  -Eigen::Vector3d::UnitX()};
  for (int n = 1; n <= 4; ++n) {
    sim::GroThrusters thr;
    auto c = oat_all(100, 1);
    c.icntl = static_cast<std::uint8_t>(1u << (n - 1));
    thr.command_oat(0.0, c);
    expect_vec_near(thr.torque_b(1.0), 169.477 * ref[n - 1], 1e-3);
    expect_vec_near(thr.torque_b(1.0), table_r(8 + n - 1).cross(Eigen::Vector3d(0, 0, F)), 1e-12);
  }
  sim::GroThrusters thr;
  thr.command_oat(0.0, oat_all(100, 1));
  expect_vec_near(thr.torque_b(1.0), Eigen::Vector3d::Zero(), 1e-12);
  expect_vec_near(thr.force_b(1.0), Eigen::Vector3d(0.0, 0.0, 4.0 * F), 1e-9);  // 1779.288 N
  EXPECT_NEAR(thr.force_b(1.0).z(), 1779.288, 1e-9);
}

TEST(GroThrusters, OatTimerBanksAndEnables) {  // GRO-4.2.5.4-R1, GRO-1.2.1.8-R1 (OATs fired together)
  const double F = 444.822;
  sim::GroThrusters thr;
  auto c = oat_all(sim::kGroOatTimerNoChange, 1);
  thr.command_oat(0.0, c);  // timer never loaded: no firing
  EXPECT_EQ(thr.force_b(0.5).norm(), 0.0);
  c = oat_all(10, 2);  // 10 x 0.128 s = 1.28 s
  c.bank2 = false;     // roll bank off: only A and B (bank 1 = OATs 1, 2)
  c.chl = 0x7;         // OAT 4 not enabled anyway
  thr.command_oat(1.0, c);
  EXPECT_NEAR(thr.oat_timer_remaining_s(1.5), 0.78, 1e-12);
  thr.advance_to(1.2);
  EXPECT_TRUE(thr.oat_firing(1));
  EXPECT_TRUE(thr.oat_firing(2));
  EXPECT_FALSE(thr.oat_firing(3));
  EXPECT_FALSE(thr.oat_firing(4));
  // the same frame again (same seq, timer field 10) does not reload the timer
  thr.command_oat(1.256, c);
  EXPECT_NEAR(thr.oat_timer_remaining_s(1.256), 1.024, 1e-12);
  thr.advance_to(5.0);
  // timer expiry at 2.28 s closes the valves: impulse F (1.28 + (0.100 - 0.050) / 2) each
  EXPECT_NEAR(thr.total_impulse_Ns(sim::gro_oat(1)), F * (1.28 + 0.025), 1e-9);
  EXPECT_NEAR(thr.total_impulse_Ns(sim::gro_oat(2)), F * (1.28 + 0.025), 1e-9);
  EXPECT_EQ(thr.total_impulse_Ns(sim::gro_oat(3)), 0.0);
  EXPECT_NEAR(thr.valve_open_time_s(sim::gro_oat(1)), 1.28, 1e-12);
  EXPECT_NEAR(thr.propellant_kg(sim::gro_oat(1)), F * 1.305 / (230.0 * 9.80665), 1e-12);
  // disarmed: nothing fires even with a fresh timer
  c = oat_all(10, 3);
  c.arm = false;
  thr.command_oat(6.0, c);
  EXPECT_EQ(thr.force_b(6.5).norm(), 0.0);
  // OAT_INHIBIT, then an off-pulse (ICNTL bit cleared) on OAT 1 only
  c = oat_all(100, 4);
  c.inhibit = true;
  thr.command_oat(7.0, c);
  EXPECT_EQ(thr.force_b(7.5).norm(), 0.0);
  c = oat_all(sim::kGroOatTimerNoChange, 5);
  thr.command_oat(8.0, c);
  c.icntl = 0xE;
  c.seq = 6;
  thr.command_oat(8.256, c);
  EXPECT_EQ(thr.thrust_N(sim::gro_oat(1), 8.5), 0.0);
  EXPECT_NEAR(thr.thrust_N(sim::gro_oat(2), 8.5), F, 1e-9);
  // the off-pulsed OAT leaves a pitch torque of the opposite OAT (B: +Y)
  expect_vec_near(thr.torque_b(8.5), 169.477 * Eigen::Vector3d::UnitY(), 1e-3);
}

TEST(GroThrusters, MeanForceTorqueOverTickIsImpulseOverDuration) {  // GRO-4.2.5.3-R2, GRO-4.2.5.3-R5
  sim::GroThrusters thr;
  thr.command_act(0.0, act_cmd(static_cast<std::uint8_t>(bit(2) | bit(3)), 50, 1));  // +Y pair, 50 ms
  Eigen::Vector3d f, t;
  thr.mean_force_torque(0.0, 0.128, f, t);
  // each: F (0.05 + 0.01) over 0.128 s
  const double j = 22.241 * 0.06;
  const Eigen::Vector3d fe = j / 0.128 * (act_dir(2) + act_dir(3));
  const Eigen::Vector3d te = j / 0.128 * (table_r(1).cross(act_dir(2)) + table_r(2).cross(act_dir(3)));
  expect_vec_near(f, fe, 1e-12);
  expect_vec_near(t, te, 1e-12);
}

TEST(GroDriveSources, SelectionFollowsAceAuthority) {  // digest I sec 3.2 (CONTROL, TCM, COMM)
  using S = sim::GroDriveSource;
  auto s = sim::gro_drive_sources(0, false, false);
  EXPECT_EQ(s.rwea, S::kObc);
  EXPECT_EQ(s.tde, S::kObc);
  EXPECT_EQ(s.pe_act, S::kObc);
  EXPECT_EQ(s.pe_oat, S::kObc);
  s = sim::gro_drive_sources(1, false, false);  // ACE wheels
  EXPECT_EQ(s.rwea, S::kAce);
  EXPECT_EQ(s.tde, S::kAce);
  EXPECT_EQ(s.pe_act, S::kNone);
  EXPECT_EQ(s.pe_oat, S::kNone);
  EXPECT_EQ(s.hgade, S::kObc);
  s = sim::gro_drive_sources(2, false, false);  // ACE thrusters
  EXPECT_EQ(s.rwea, S::kAce);
  EXPECT_EQ(s.pe_act, S::kAce);
  EXPECT_EQ(s.pe_oat, S::kNone);
  EXPECT_EQ(sim::gro_drive_sources(2, false, true).pe_oat, S::kAce);  // COMM
  EXPECT_EQ(sim::gro_drive_sources(0, true, false).pe_act, S::kAce);  // TCM in an OBC mode
  EXPECT_EQ(sim::gro_drive_sources(1, true, false).pe_act, S::kAce);
}

}  // namespace
