// Unit tests: HESSI simulator scenario disturbances (issue 3 scenario 5; hessi_sim.hpp). Expected
// values by hand: a body torque T over dt on a body at rest changes omega by T dt / I; an inertial
// torque is seen in the body through q_ib^-1.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

#include "hessi/hessi_sim.hpp"

namespace {

TEST(HessiSimDisturbance, WindowAndFrames) {  // issue 3 scenario 5 (Idle trips), D-044
  sim::HessiSimConfig cfg;
  sim::HessiSim s(cfg);
  s.schedule_disturbance(10'000'000, 20'000'000, Eigen::Vector3d(0, 0, -0.01), false);
  s.schedule_disturbance(15'000'000, 30'000'000, Eigen::Vector3d(1e-3, 0, 0), true);
  sim::RigidBodyState x;
  x.q_ib = Eigen::Quaterniond(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()));  // body x = inertial y
  EXPECT_EQ(s.disturbance_torque(9.999, x), Eigen::Vector3d::Zero());
  EXPECT_TRUE(s.disturbance_torque(10.0, x).isApprox(Eigen::Vector3d(0, 0, -0.01), 1e-15));
  // both: inertial (1e-3, 0, 0) in a body turned +90 deg about z is (0, -1e-3, 0)
  const Eigen::Vector3d both = s.disturbance_torque(16.0, x);
  EXPECT_NEAR(both.x(), 0.0, 1e-18);
  EXPECT_NEAR(both.y(), -1e-3, 1e-18);
  EXPECT_NEAR(both.z(), -0.01, 1e-18);
  EXPECT_NEAR(s.disturbance_torque(20.0, x).z(), 0.0, 1e-18);  // [t0, t1): ended
  EXPECT_EQ(s.disturbance_torque(30.0, x), Eigen::Vector3d::Zero());
  EXPECT_THROW(s.schedule_disturbance(5, 5, Eigen::Vector3d::Zero(), false), std::invalid_argument);
  EXPECT_THROW(s.schedule_disturbance(1, 5, Eigen::Vector3d(NAN, 0, 0), false), std::invalid_argument);
}

TEST(HessiSimDisturbance, SpinDownByHand) {  // D-044: flag-4 torque changes w_z by T dt / I_zz
  sim::HessiSimConfig cfg;
  cfg.gravity_gradient = false;
  cfg.tqr.residual_dipole_Am2 = Eigen::Vector3d::Zero();
  cfg.initial.omega_b = Eigen::Vector3d(0, 0, 1.5708);
  sim::HessiSim s(cfg);
  s.schedule_disturbance(0, 10'000'000, Eigen::Vector3d(0, 0, -0.01), false);
  for (uint64_t k = 0; k < 80; ++k) s.propagate(k * 125'000, (k + 1) * 125'000);  // 10 s, rods off
  // diag inertia, torque along the spin axis: w_z(10 s) = 1.5708 - 0.01 * 10 / 100
  EXPECT_NEAR(s.body().state().omega_b.z(), 1.5708 - 0.001, 1e-12);
  EXPECT_NEAR(s.body().state().omega_b.x(), 0.0, 1e-15);
}

}  // namespace
