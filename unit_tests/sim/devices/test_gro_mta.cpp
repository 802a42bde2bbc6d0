// Unit tests: GRO magnetic torquer model sim/devices/gro_mta (seed 000 Sec 4.2.5.2, Sec 1.2.1). Expected values
// are computed here by hand or from an independent formula:
//   - the V-MTA-1 hysteresis sequence is a published value.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <array>
#include <cmath>

#include "devices/gro_mta.hpp"
#include "sim/devices/gro_device_testutil.hpp"

namespace {

using gro_device_testutil::expect_vec_near;

// =============================================================================================== MTA

TEST(GroMta, DefaultAxesAreAppendixA6) {  // GRO-4.2.5.2-R4 ([T_coils]), GRO-1.2.1-R1 (3 MT)
  const sim::GroMta mta;
  const double m[3][3] = {{0.66674, 0.0, -0.74529}, {0.52701, 0.70711, 0.47145}, {0.52701, -0.70711, 0.47145}};
  // 1.5e-5: the printed 5-digit matrix is itself inconsistent at that level (0.70711 * 0.74529 = 0.52700, printed
  // 0.52701); the model computes it from the App. A.6 angles.
  for (std::size_t k = 0; k < 3; ++k) {
    expect_vec_near(mta.config().axis_b[k], Eigen::Vector3d(m[k][0], m[k][1], m[k][2]), 1.5e-5);
  }
  EXPECT_NEAR(mta.config().axis_b[0].dot(mta.config().axis_b[1]), 0.0, 1e-15);
  EXPECT_NEAR(mta.config().axis_b[1].dot(mta.config().axis_b[2]), 0.0, 1e-15);
  EXPECT_NEAR(mta.config().axis_b[0].cross(mta.config().axis_b[1]).dot(mta.config().axis_b[2]), 1.0, 1e-15);
}

TEST(GroMta, CountsToCommandedDipole) {  // GRO-4.2.5.2-R1 (4-57), digest B V-MTA-3
  sim::GroMta mta;
  mta.command({1022, -2047, 0}, 0);
  EXPECT_NEAR(mta.commanded_dipoles()[0], 1022 / 1.02228, 1e-9);   // 999.726 A m^2
  EXPECT_NEAR(mta.commanded_dipoles()[1], -2047 / 1.02228, 1e-9);  // -2002.396 A m^2 (gro.dbc range)
  // S = 1/XTDE (seed); gro.dbc prints it rounded to 0.97821 (range 2047 * 0.97821 = 2002.39587)
  EXPECT_NEAR(mta.config().scale_Am2_per_count, 0.97821, 5e-6);
  EXPECT_NEAR(mta.commanded_dipoles()[1], -2002.39587, 0.01);
  // first excursion from D_last = 0: on the rising/falling branch, D_CMD -+ D_r
  EXPECT_NEAR(mta.coil_dipoles()[0], 1022 / 1.02228 - 20.0, 1e-9);
  EXPECT_NEAR(mta.coil_dipoles()[1], -2047 / 1.02228 + 20.0, 1e-9);  // -1982.4: the bus cannot reach DP_SAT
  EXPECT_EQ(mta.coil_dipoles()[2], 0.0);
  // DPM = round(D_C * 1.02228): 1022 - 20.4456 = 1001.554 -> 1002; -2047 + 20.4456 -> -2026.554 -> -2027
  const auto dpm = mta.dpm_counts();
  EXPECT_EQ(dpm[0], 1002);
  EXPECT_EQ(dpm[1], -2027);
  EXPECT_EQ(dpm[2], 0);
  mta.command({1022, -2047, 0}, 0, /*zero_command=*/true);  // C.MGTZ: D_CMD = 0
  EXPECT_EQ(mta.commanded_dipoles()[0], 0.0);
}

TEST(GroMta, HysteresisSequenceOfDigest) {  // GRO-4.2.5.2-R2 (4-58), GRO-4.2.5.2-R3, digest B V-MTA-1
  sim::GroMta mta;
  const double cmd[] = {0, 50, 60, 50, 40, 10, -100, -2500, -1990, -1900};
  const double exp[] = {0, 30, 40, 40, 40, 30, -80, -2000, -2000, -1920};
  for (int k = 0; k < 10; ++k) {
    mta.command_dipole(Eigen::Vector3d(cmd[k], 0.0, 0.0));
    EXPECT_NEAR(mta.coil_dipoles()[0], exp[k], 1e-12) << "step " << k;
  }
  EXPECT_EQ(sim::GroMta::hysteresis(60.0, 30.0, 20.0, 2000.0), 40.0);  // the pure operator
}

TEST(GroMta, MajorLoopBranchesAndRemanence) {  // GRO-4.2.5.2-R2, GRO-4.2.5.2-R3, GRO-1.2.1-R1 (< 20 A m^2)
  sim::GroMta mta;
  auto dc = [&](double c) {
    mta.command_dipole(Eigen::Vector3d(c, 0.0, 0.0));
    return mta.coil_dipoles()[0];
  };
  EXPECT_EQ(dc(-2500.0), -2000.0);  // negative saturation
  // rising branch D_CMD - D_r
  EXPECT_NEAR(dc(-1000.0), -1020.0, 1e-12);
  EXPECT_NEAR(dc(0.0), -20.0, 1e-12);  // remanence after a negative excursion: -D_r
  EXPECT_NEAR(dc(1000.0), 980.0, 1e-12);
  EXPECT_EQ(dc(2500.0), 2000.0);  // positive saturation
  // falling branch D_CMD + D_r
  EXPECT_NEAR(dc(1000.0), 1020.0, 1e-12);
  EXPECT_NEAR(dc(0.0), 20.0, 1e-12);  // remanence after a positive excursion: +D_r
  EXPECT_NEAR(dc(-1000.0), -980.0, 1e-12);
  EXPECT_EQ(dc(-2500.0), -2000.0);
  EXPECT_LE(mta.config().residual_Am2, 20.0);
}

TEST(GroMta, MinorLoopStaysInsideMajorLoop) {  // GRO-4.2.5.2-R2
  sim::GroMta mta;
  auto dc = [&](double c) {
    mta.command_dipole(Eigen::Vector3d(c, 0.0, 0.0));
    return mta.coil_dipoles()[0];
  };
  dc(2500.0);
  EXPECT_NEAR(dc(500.0), 520.0, 1e-12);  // on the falling branch
  for (int cycle = 0; cycle < 3; ++cycle) {
    for (double c = 500.0; c <= 700.0; c += 10.0) {  // up to 700
      const double d = dc(c);
      EXPECT_GE(d, c - 20.0 - 1e-12);
      EXPECT_LE(d, c + 20.0 + 1e-12);
    }
    // holds at 520 until D_CMD exceeds 540, then follows the rising branch: 700 - 20
    EXPECT_NEAR(mta.coil_dipoles()[0], 680.0, 1e-12);
    for (double c = 700.0; c >= 300.0; c -= 10.0) {  // down to 300
      const double d = dc(c);
      EXPECT_GE(d, c - 20.0 - 1e-12);
      EXPECT_LE(d, c + 20.0 + 1e-12);
    }
    EXPECT_NEAR(mta.coil_dipoles()[0], 320.0, 1e-12);  // falling branch 300 + 20
    EXPECT_NEAR(dc(500.0), 480.0, 1e-12);              // back up: rising branch (500 - 20)
  }
}

TEST(GroMta, SaturatesAt2000) {  // GRO-4.2.5.2-R3, GRO-1.2.1-R1 (2000 A m^2)
  sim::GroMta mta;
  mta.command_dipole(Eigen::Vector3d(5000.0, -5000.0, 2019.0));
  EXPECT_EQ(mta.coil_dipoles()[0], 2000.0);
  EXPECT_EQ(mta.coil_dipoles()[1], -2000.0);
  EXPECT_NEAR(mta.coil_dipoles()[2], 1999.0, 1e-12);  // 2019 - 20, just inside
  sim::GroMtaConfig cfg;
  cfg.side_scale = {1.1, 1.0};  // a TDE side with +10 % scale reaches saturation through counts
  sim::GroMta hot(cfg);
  hot.command({2047, 0, 0}, 0);
  EXPECT_NEAR(hot.commanded_dipoles()[0], 1.1 * 2047 / 1.02228, 1e-9);  // 2202.6
  EXPECT_EQ(hot.coil_dipoles()[0], 2000.0);
  EXPECT_EQ(hot.dpm_counts()[0], 2045);  // round(2000 * 1.02228) = round(2044.56)
}

TEST(GroMta, TorqueIsDipoleCrossField) {  // GRO-4.2.5.2-R4 (4-59..4-62), digest B V-MTA-2
  sim::GroMtaConfig cfg;
  cfg.axis_b = {Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitZ()};
  sim::GroMta mta(cfg);
  mta.command_dipole(Eigen::Vector3d(1020.0, 0.0, 0.0));  // -> D_C = 1000 A m^2
  expect_vec_near(mta.dipole_b(), Eigen::Vector3d(1000.0, 0.0, 0.0), 1e-12);
  expect_vec_near(mta.torque_b(Eigen::Vector3d(0.0, 3e-5, 0.0)), Eigen::Vector3d(0.0, 0.0, 0.03), 1e-15);
  // default axes: coil 1 only, D_C = 1000 along (0.66674, 0, -0.74529); B = (2e-5, 0, 0) T
  // m x B = (my Bz - mz By, mz Bx - mx Bz, mx By - my Bx) = (0, -745.29 * 2e-5, 0) = (0, -0.0149058, 0)
  sim::GroMta def;
  def.command_dipole(Eigen::Vector3d(1020.0, 0.0, 0.0));
  expect_vec_near(def.torque_b(Eigen::Vector3d(2e-5, 0.0, 0.0)), Eigen::Vector3d(0.0, -0.0149058, 0.0), 2e-7);
}

TEST(GroMta, TdeSidePowerAndFaults) {  // GRO-4.2.5.2-R1, -R2 (remanence, no demagnetisation)
  sim::GroMtaConfig cfg;
  cfg.zero_counts = {0.0, 10.0};  // side B has a 10-count zero offset Z
  sim::GroMta mta(cfg);
  mta.command({1032, 1032, 1032}, 1);
  EXPECT_EQ(mta.tde_side(), 1);
  EXPECT_NEAR(mta.commanded_dipoles()[0], (1032 - 10) / 1.02228, 1e-9);
  mta.command({1032, 1032, 1032}, 0);
  EXPECT_NEAR(mta.commanded_dipoles()[0], 1032 / 1.02228, 1e-9);
  const double d_on = mta.coil_dipoles()[0];
  EXPECT_NEAR(d_on, 1032 / 1.02228 - 20.0, 1e-9);
  // coil 1 off: no current, the bar keeps +D_r (falling branch at 0)
  mta.set_power(0, false);
  EXPECT_EQ(mta.commanded_dipoles()[0], 0.0);
  EXPECT_NEAR(mta.coil_dipoles()[0], 20.0, 1e-12);
  // open coil 2, stuck coil 3
  mta.set_fault(1, sim::GroMtaFault::kOpen);
  EXPECT_NEAR(mta.coil_dipoles()[1], 20.0, 1e-12);
  mta.set_fault(2, sim::GroMtaFault::kStuck);
  mta.command({0, 0, -2047}, 0);
  EXPECT_NEAR(mta.coil_dipoles()[2], d_on, 1e-9);
  // side A fails: no current from it, its DPM reads zero; side B still drives
  mta.set_fault(2, sim::GroMtaFault::kNone);
  mta.set_power(0, true);
  mta.set_fault(1, sim::GroMtaFault::kNone);
  mta.set_side_failed(0, true);
  mta.command({1032, 1032, 1032}, 0);
  EXPECT_EQ(mta.commanded_dipoles()[0], 0.0);
  const auto dpm = mta.dpm_counts();
  EXPECT_EQ(dpm[0], 0);
  EXPECT_EQ(dpm[2], 0);
  mta.command({1032, 1032, 1032}, 1);
  EXPECT_NEAR(mta.commanded_dipoles()[0], (1032 - 10) / 1.02228, 1e-9);
  EXPECT_NE(mta.dpm_counts()[0], 0);
}

}  // namespace
