// Unit tests: sim/devices/torque_rod (and the rod current the magnetometer sees). Expected values are
// hand-calculated.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

#include "core/attitude.hpp"
#include "core/rng.hpp"
#include "devices/magnetometer.hpp"
#include "devices/torque_rod.hpp"

namespace {

constexpr double kPi = 3.14159265358979323846;

using sim::Magnetometer;
using sim::MagnetometerConfig;
using sim::TorqueRods;

// ----------------------------------------------------------------------------------------------- torque rods

TEST(SimTorqueRod, FullScaleCountsGiveSixtyAm2) {  // HESSI-3.3-R4, P-06
  TorqueRods rods;
  rods.command({32767, 0, -32767});
  EXPECT_NEAR(rods.current_A().x(), 0.25, 1e-16);  // 32767 * 0.25/32767
  EXPECT_NEAR(rods.current_A().z(), -0.25, 1e-16);
  EXPECT_NEAR(rods.rod_dipoles_Am2().x(), 60.0, 1e-12);  // 0.25 A / (0.25/60 A per A m^2)
  EXPECT_NEAR(rods.rod_dipoles_Am2().y(), 0.0, 0.0);
  EXPECT_NEAR(rods.rod_dipoles_Am2().z(), -60.0, 1e-12);
  // Half scale: 16384/32767 * 60 = 30.000916 A m^2.
  rods.command({0, 16384, 0});
  EXPECT_NEAR(rods.current_A().y(), 16384.0 * 0.25 / 32767.0, 1e-16);
  EXPECT_NEAR(rods.dipole_b().y(), 30.000915555, 1e-8);
  EXPECT_EQ(rods.commanded_counts()[1], 16384);
}

TEST(SimTorqueRod, SaturatesAtSixtyAm2) {  // HESSI-3.3-R4 (linear capability 60 A m^2)
  TorqueRods rods;
  rods.command({-32768, 0, 0});  // -0.2500076 A -> -60.0018 A m^2 unsaturated
  EXPECT_NEAR(rods.current_A().x(), -32768.0 * 0.25 / 32767.0, 1e-16);  // applied current not clipped
  EXPECT_EQ(rods.rod_dipoles_Am2().x(), -60.0);
  // A stronger rod (sf = 0.25/120 A per A m^2): 0.25 A would be 120 A m^2 -> clipped to 60; 0.1 A -> 48 A m^2.
  sim::TorqueRodConfig cfg;
  cfg.sf_A_per_Am2 = 0.25 / 120.0;
  TorqueRods strong(cfg);
  strong.command_current(Eigen::Vector3d(0.25, -0.25, 0.1));
  EXPECT_EQ(strong.rod_dipoles_Am2().x(), 60.0);
  EXPECT_EQ(strong.rod_dipoles_Am2().y(), -60.0);
  EXPECT_NEAR(strong.rod_dipoles_Am2().z(), 48.0, 1e-12);
}

TEST(SimTorqueRod, TorqueIsDipoleCrossField) {  // HESSI-3.1-R3 (rods along X_B, Y_B, Z_B)
  TorqueRods rods;
  rods.command({32767, 0, 0});  // m = (60, 0, 0)
  const Eigen::Vector3d t = rods.torque_b(Eigen::Vector3d(0, 2e-5, 0));
  EXPECT_NEAR(t.x(), 0.0, 1e-18);
  EXPECT_NEAR(t.y(), 0.0, 1e-18);
  EXPECT_NEAR(t.z(), 1.2e-3, 1e-15);  // x cross y = z: 60 * 2e-5
  // m = (10, -20, 30), B = (1, 2, -3) 1e-5: m x B = (60 - 60, 30 + 30, 20 + 20) 1e-5 = (0, 6e-4, 4e-4).
  rods.command_current(Eigen::Vector3d(10, -20, 30) * (0.25 / 60.0));
  const Eigen::Vector3d b(1e-5, 2e-5, -3e-5);
  const Eigen::Vector3d t2 = rods.torque_b(b);
  EXPECT_NEAR(t2.x(), 0.0, 1e-15);
  EXPECT_NEAR(t2.y(), 6e-4, 1e-15);
  EXPECT_NEAR(t2.z(), 4e-4, 1e-15);
  EXPECT_NEAR(t2.dot(b), 0.0, 1e-20);
  EXPECT_EQ(rods.commanded_counts()[0], 0);
}

TEST(SimTorqueRod, ResidualDipoleAndMisalignment) {
  sim::TorqueRodConfig cfg;
  cfg.residual_dipole_Am2 = Eigen::Vector3d(0.3, -0.1, 0.2);
  const double tilt = 1.0 * kPi / 180.0;
  cfg.axis_b[0] = sim::quat_from_axis_angle(Eigen::Vector3d::UnitZ(), tilt) * Eigen::Vector3d::UnitX();
  cfg.axis_b[2] = Eigen::Vector3d(0, 0, 2.0);  // normalised by the constructor
  TorqueRods rods(cfg);
  EXPECT_NEAR((rods.dipole_b() - cfg.residual_dipole_Am2).norm(), 0.0, 0.0);  // rods off: residual only
  rods.command({32767, 0, 32767});
  const Eigen::Vector3d m = rods.dipole_b();
  EXPECT_NEAR(m.x(), 60.0 * std::cos(tilt) + 0.3, 1e-12);
  EXPECT_NEAR(m.y(), 60.0 * std::sin(tilt) - 0.1, 1e-12);
  EXPECT_NEAR(m.z(), 60.0 + 0.2, 1e-12);
  // Residual dipole alone in a field along X: T = (0.3, -0.1, 0.2) x (3e-5, 0, 0) = (0, 0.2*3e-5, 0.1*3e-5).
  TorqueRods idle(cfg);
  const Eigen::Vector3d tr = idle.torque_b(Eigen::Vector3d(3e-5, 0, 0));
  EXPECT_NEAR(tr.x(), 0.0, 1e-20);
  EXPECT_NEAR(tr.y(), 6e-6, 1e-18);
  EXPECT_NEAR(tr.z(), 3e-6, 1e-18);
}

TEST(SimTorqueRod, AppliedCurrentFeedsMagnetometerCoupling) {  // HESSI-4.1.1-R3, P-13 (I flowing at the sample)
  TorqueRods rods;
  rods.command({32767, 0, 0});  // 0.25 A on X
  MagnetometerConfig cfg;
  cfg.tqr_coupling_V_per_A = Eigen::Vector3d(4, 4, 4).asDiagonal();
  const Magnetometer mag(cfg);
  // 4 V/A * 0.25 A = +1 V on MAG1 on top of 1 V from the field: 2 V -> 13107.2 -> 13107.
  const auto s = mag.sample_noiseless(Eigen::Vector3d(1.2e-5, 0, 0), rods.current_A());
  EXPECT_EQ(s.field_counts[0], 13107);
  EXPECT_EQ(s.field_counts[1], 0);
}

TEST(SimTorqueRod, RejectsBadConfiguration) {
  sim::TorqueRodConfig cfg;
  cfg.sf_A_per_Am2 = 0.0;
  EXPECT_THROW(TorqueRods{cfg}, std::invalid_argument);
  sim::TorqueRodConfig cfg2;
  cfg2.axis_b[1] = Eigen::Vector3d::Zero();
  EXPECT_THROW(TorqueRods{cfg2}, std::invalid_argument);
}

}  // namespace
