// Unit tests: GRO reaction wheel model sim/devices/gro_rwa (seed 000 Sec 4.2.5.1, Sec 1.2.1). Expected values are
// computed here by hand or from an independent formula:
//   - wheel coast-down: the closed form s(t) = (s0 + Nc/fv) exp(-fv t / I) - Nc/fv and its integral.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <array>
#include <cmath>

#include "devices/gro_rwa.hpp"
#include "sim/devices/gro_device_testutil.hpp"

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;
constexpr double kRpm = kPi / 30.0;

// Hand values of the defaults (not read from the model):
constexpr double kAlpha0 = 2047 * 4.2256e-4;           // 0.86498032 N m, full command at zero speed
constexpr double kNc = 0.0528 * 1.3558179;              // TEX ft lbf -> N m = 0.0715872 N m
constexpr double kFv = 5e-5;                            // N m s/rad
constexpr double kIw = 0.8631;                          // kg m^2 (digest I K10)

using gro_device_testutil::expect_vec_near;

// =============================================================================================== RWA

TEST(GroRwa, DefaultGeometryAndCapacity) {  // GRO-1.2.1-R1 (4 RW pyramid, 540 N m s, 6000 rpm), GRO-4.2.1.6-R7
  const sim::GroRwa rwa;
  // digest A App A.5 / E sec 5.2.4.4 printed axes (alpha 45 deg, beta 61 deg): 5-digit values
  const double w[4][3] = {{0.48481, -0.61845, 0.61845},
                          {0.48481, 0.61845, 0.61845},
                          {0.48481, -0.61845, -0.61845},
                          {0.48481, 0.61845, -0.61845}};
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (int i = 0; i < 4; ++i) {
    expect_vec_near(rwa.config().axis_b[static_cast<std::size_t>(i)], Eigen::Vector3d(w[i][0], w[i][1], w[i][2]), 6e-6);
    sum += (i == 0 || i == 3 ? 1.0 : -1.0) * rwa.config().axis_b[static_cast<std::size_t>(i)];
  }
  expect_vec_near(sum, Eigen::Vector3d::Zero(), 1e-15);  // null vector (1, -1, -1, 1), digest E
  // momentum at 6000 rpm: 0.8631 * 628.32 = 542.3 N m s, within 0.5 % of the Sec 1.2.1.7 540 N m s
  EXPECT_NEAR(rwa.config().inertia_kgm2[0] * 6000.0 * kRpm, 540.0, 0.005 * 540.0);
  EXPECT_NEAR(sim::kGroRwMaxTorqueNm, 0.86498032, 1e-12);  // gro.dbc RWn_CMD range
}

TEST(GroRwa, FullCommandAtZeroSpeed) {  // GRO-4.2.5.1-R1, GRO-4.2.5.1-R2
  sim::GroRwa rwa;
  rwa.command({2047, -2047, 1000, 3000});  // 3000 is outside the 12-bit register: clamped to 2047
  EXPECT_EQ(rwa.commanded_counts()[3], 2047);
  EXPECT_NEAR(rwa.motor_torque(0, 0.0), kAlpha0, 1e-12);
  EXPECT_NEAR(rwa.motor_torque(1, 0.0), -kAlpha0, 1e-12);
  EXPECT_NEAR(rwa.motor_torque(2, 0.0), 1000 * 4.2256e-4, 1e-12);
  EXPECT_NEAR(rwa.motor_torque(3, 0.0), kAlpha0, 1e-12);
  // at rest the static friction takes N_coul off the motor torque
  EXPECT_NEAR(rwa.wheel_torque(0, 0.0), kAlpha0 - kNc, 1e-12);
  EXPECT_NEAR(rwa.wheel_torque(1, 0.0), -(kAlpha0 - kNc), 1e-12);
  // a command below N_coul does not move a wheel at rest: 100 counts = 0.042256 N m < 0.0716 N m
  rwa.command({100, 0, 0, 0});
  EXPECT_EQ(rwa.wheel_torque(0, 0.0), 0.0);
}

TEST(GroRwa, TorqueSpeedCurveGoesToZeroAtSpeedLimit) {  // GRO-4.2.5.1-R3, GRO-1.2.1-R1 (+-6000 rpm)
  sim::GroRwa rwa;
  rwa.command({2047, -2047, 2047, -2047});
  EXPECT_NEAR(rwa.motor_torque(0, 4000.0 * kRpm), kAlpha0, 1e-12);        // flat part
  EXPECT_NEAR(rwa.motor_torque(0, 5000.0 * kRpm), kAlpha0, 1e-12);        // knee
  EXPECT_NEAR(rwa.motor_torque(0, 5500.0 * kRpm), 0.5 * kAlpha0, 1e-12);  // halfway down the slope
  EXPECT_NEAR(rwa.motor_torque(0, 6000.0 * kRpm), 0.0, 1e-12);            // speed limit
  EXPECT_EQ(rwa.motor_torque(0, 6500.0 * kRpm), 0.0);                     // clamped beyond (4-55b)
  EXPECT_NEAR(rwa.motor_torque(1, -5500.0 * kRpm), -0.5 * kAlpha0, 1e-12);  // same curve, negative spin
  // braking (command against the spin) has the full torque, also at the limit
  EXPECT_NEAR(rwa.motor_torque(2, -6000.0 * kRpm), kAlpha0, 1e-12);
  EXPECT_NEAR(rwa.motor_torque(3, 6000.0 * kRpm), -kAlpha0, 1e-12);
}

TEST(GroRwa, DutyCycleTableInterpolatesSaturatesAndIsOdd) {  // GRO-4.2.5.1-R2 (4-54), digest B V-RWA-1
  sim::GroRwaConfig cfg;
  cfg.duty_counts = {0.0, 100.0, 1000.0, 1500.0};  // 100-count deadband, then two slopes, saturation at 1500
  cfg.duty_value = {0.0, 0.0, 0.8, 1.0};
  const sim::GroRwa rwa(cfg);
  EXPECT_EQ(rwa.duty_cycle(0), 0.0);
  EXPECT_EQ(rwa.duty_cycle(100), 0.0);
  EXPECT_NEAR(rwa.duty_cycle(550), 0.4, 1e-15);    // (550 - 100) / 900 * 0.8
  EXPECT_NEAR(rwa.duty_cycle(1000), 0.8, 1e-15);
  EXPECT_NEAR(rwa.duty_cycle(1250), 0.9, 1e-15);
  EXPECT_NEAR(rwa.duty_cycle(1500), 1.0, 1e-15);
  EXPECT_NEAR(rwa.duty_cycle(2047), 1.0, 1e-15);   // X_M at and above I_M
  for (int c : {37, 550, 1250, 2047}) EXPECT_EQ(rwa.duty_cycle(-c), -rwa.duty_cycle(c));  // (4-54b)
  // default table is linear: X_DC = counts / 2047
  const sim::GroRwa lin;
  EXPECT_NEAR(lin.duty_cycle(-512), -512.0 / 2047.0, 1e-15);
  // a bad table is refused
  sim::GroRwaConfig bad;
  bad.duty_counts = {0.0, 0.0};
  EXPECT_THROW(sim::GroRwa{bad}, std::invalid_argument);
}

TEST(GroRwa, FrictionCoastDownFollowsClosedForm) {  // GRO-4.2.5.1-R4 (4-56), GRO-4.2.1.6-R4, digest B V-RWA-3
  sim::GroRwa rwa;
  const double s0 = 300.0;  // rad/s, wheel 2, no command
  rwa.set_momentum(Eigen::Vector4d(0.0, s0 * kIw, 0.0, 0.0));
  EXPECT_NEAR(rwa.friction(1, s0), kNc + kFv * s0, 1e-15);
  EXPECT_NEAR(rwa.friction(1, -s0), -(kNc + kFv * s0), 1e-15);
  const double a = kNc / kFv, tau = kIw / kFv;
  auto s_exact = [&](double t) { return (s0 + a) * std::exp(-t / tau) - a; };
  auto phi_exact = [&](double t) { return (s0 + a) * tau * (1.0 - std::exp(-t / tau)) - a * t; };
  const double t_stop = tau * std::log(1.0 + s0 / a);  // 3283.85 s
  rwa.propagate(1000.0, 1000);
  EXPECT_NEAR(rwa.speeds()[1], s_exact(1000.0), 1e-9);
  EXPECT_NEAR(rwa.angles()[1], phi_exact(1000.0), 1e-6);
  EXPECT_EQ(rwa.speeds()[0], 0.0);  // the other wheels stay at rest
  rwa.propagate(t_stop - 20.0 - 1000.0, 2000);
  EXPECT_NEAR(rwa.speeds()[1], s_exact(t_stop - 20.0), 1e-9);
  EXPECT_GT(rwa.speeds()[1], 0.0);
  rwa.propagate(520.0, 520);  // past the stop: the wheel stops and stays at rest
  EXPECT_EQ(rwa.speeds()[1], 0.0);
  EXPECT_NEAR(rwa.angles()[1], phi_exact(t_stop), 1e-3);
}

TEST(GroRwa, DrivenWheelSettlesBelowSpeedLimit) {  // GRO-4.2.5.1-R1, -R3, -R4, GRO-1.2.1-R1 (6000 rpm)
  sim::GroRwa rwa;
  rwa.command({2047, 0, 0, 0});
  // equilibrium on the slope: alpha0 (s_max - s) / (s_max - s_knee) = Nc + fv s
  const double smax = 6000.0 * kRpm, d = 1000.0 * kRpm;
  const double s_eq = (kAlpha0 * smax / d - kNc) / (kAlpha0 / d + kFv);  // 5881.6 rpm
  double s_max_seen = 0.0;
  for (int k = 0; k < 40; ++k) {
    rwa.propagate(100.0, 200);
    s_max_seen = std::max(s_max_seen, rwa.speeds()[0]);
  }
  EXPECT_LE(s_max_seen, s_eq + 1e-9);
  EXPECT_NEAR(rwa.speeds()[0], s_eq, 1e-6);
  EXPECT_LT(s_eq, smax);
  EXPECT_FALSE(rwa.overspeed_tripped(0));
}

TEST(GroRwa, BodyReactionTorqueIsMinusSumAlongAxes) {  // GRO-4.2.5.1-R1, GRO-4.2.1.6-R4
  sim::GroRwa rwa;
  rwa.command({2047, -1000, 0, 500});
  const Eigen::Vector4d s(0.0, 100.0, -50.0, 200.0);
  // by hand: N = X alpha(s_eff) - Nc sign(s) - fv s (all on the flat part of the curve)
  const double n[4] = {kAlpha0 - kNc,                              // at rest, static friction
                       -1000 * 4.2256e-4 - (kNc + kFv * 100.0),   // braking, full torque
                       kNc + kFv * 50.0,                           // free, s < 0: friction pushes +
                       500 * 4.2256e-4 - (kNc + kFv * 200.0)};
  const Eigen::Vector4d got = rwa.wheel_torques(s);
  Eigen::Vector3d body = Eigen::Vector3d::Zero();
  const double ca = std::cos(45 * kDeg), sa = std::sin(45 * kDeg), cb = std::cos(61 * kDeg), sb = std::sin(61 * kDeg);
  const Eigen::Vector3d w[4] = {{cb, -ca * sb, sa * sb}, {cb, sa * sb, ca * sb}, {cb, -sa * sb, -ca * sb},
                                {cb, ca * sb, -sa * sb}};
  for (int i = 0; i < 4; ++i) {
    EXPECT_NEAR(got[i], n[i], 1e-12);
    body -= n[i] * w[i];
  }
  expect_vec_near(rwa.body_torque(s), body, 1e-12);
}

TEST(GroRwa, PowerOffAndFaults) {  // GRO-4.2.5.1-R1, GRO-4.2.5.1-R4
  sim::GroRwa rwa;
  rwa.command({2047, 2047, 2047, 2047});
  rwa.set_power(0, false);
  EXPECT_EQ(rwa.motor_torque(0, 100.0), 0.0);
  EXPECT_NEAR(rwa.wheel_torque(0, 100.0), -(kNc + kFv * 100.0), 1e-15);  // friction still acts
  rwa.set_power(0, true);
  EXPECT_NEAR(rwa.motor_torque(0, 100.0), kAlpha0, 1e-12);
  rwa.set_fault(1, sim::GroRwaFault::kDead);
  EXPECT_EQ(rwa.motor_torque(1, 100.0), 0.0);
  rwa.set_fault(2, sim::GroRwaFault::kStuckDuty);  // frozen at duty 1
  rwa.command({0, 0, -2047, 0});
  EXPECT_NEAR(rwa.motor_torque(2, 100.0), kAlpha0, 1e-12);
  rwa.set_fault(2, sim::GroRwaFault::kNone);
  EXPECT_NEAR(rwa.motor_torque(2, 100.0), -kAlpha0, 1e-12);
  rwa.set_fault(3, sim::GroRwaFault::kHighFriction);
  EXPECT_NEAR(rwa.friction(3, 100.0), 5.0 * (kNc + kFv * 100.0), 1e-15);
}

TEST(GroRwa, OverspeedProtectionInhibitsMotoringOnly) {  // GRO-1.2.1-R1 (speed limit), App. D RWnOS
  sim::GroRwaConfig cfg;  // a curve that would drive past the limit, to exercise the protection
  cfg.curve_speed_radps = {0.0, 10000.0 * kRpm};
  cfg.curve_torque_Nm = {kAlpha0, kAlpha0};
  sim::GroRwa rwa(cfg);
  rwa.command({2047, -2047, 2047, 0});
  rwa.set_momentum(Eigen::Vector4d(6100.0, 6100.0, 0.0, 0.0) * kRpm * kIw);
  EXPECT_TRUE(rwa.overspeed_tripped(0));
  EXPECT_EQ(rwa.motor_torque(0, 6100.0 * kRpm), 0.0);                      // motoring inhibited
  EXPECT_NEAR(rwa.motor_torque(1, 6100.0 * kRpm), -kAlpha0, 1e-12);        // braking still acts
  rwa.set_momentum(Eigen::Vector4d(5800.0, 0.0, 0.0, 0.0) * kRpm * kIw);  // between reset and trip: latched
  EXPECT_TRUE(rwa.overspeed_tripped(0));
  rwa.set_momentum(Eigen::Vector4d(5400.0, 0.0, 0.0, 0.0) * kRpm * kIw);  // below reset (5500 rpm): cleared
  EXPECT_FALSE(rwa.overspeed_tripped(0));
  EXPECT_NEAR(rwa.motor_torque(0, 5400.0 * kRpm), kAlpha0, 1e-12);
  rwa.set_overspeed_protection(0, false);
  rwa.set_momentum(Eigen::Vector4d(6100.0, 0.0, 0.0, 0.0) * kRpm * kIw);
  EXPECT_FALSE(rwa.overspeed_tripped(0));
  EXPECT_NEAR(rwa.motor_torque(0, 6100.0 * kRpm), kAlpha0, 1e-12);
  // with the protection on, a driven wheel is held below the trip speed
  sim::GroRwa rwa2(cfg);
  rwa2.command({2047, 0, 0, 0});
  rwa2.set_momentum(Eigen::Vector4d(5990.0, 0.0, 0.0, 0.0) * kRpm * kIw);
  rwa2.propagate(60.0, 600);
  EXPECT_LT(rwa2.speeds()[0], 6000.0 * kRpm + 0.1 * kAlpha0 / kIw);  // at most one 0.1-s step past the trip
}

}  // namespace
