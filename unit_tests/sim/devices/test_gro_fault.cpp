// Unit tests: the GRO device fault model shared by the sensor models (sim/devices/gro_fault.hpp).
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <cstdint>
#include <vector>

#include "core/rng.hpp"
#include "devices/gro_fault.hpp"

namespace {

using sim::DeviceFault;
using sim::FaultMode;

// =============================================================================================== DeviceFault

TEST(GroSensFault, NamesDecisionsAndPerturbation) {  // GRO-4.2.4-R1 (gro_fault.hpp contract)
  for (const FaultMode m : {FaultMode::kNone, FaultMode::kStuck, FaultMode::kDead, FaultMode::kBiased,
                            FaultMode::kNoisy, FaultMode::kIntermittent}) {
    FaultMode back = FaultMode::kNone;
    ASSERT_TRUE(sim::parse_fault_mode(sim::fault_mode_name(m), back));
    EXPECT_EQ(back, m);
  }
  FaultMode x = FaultMode::kDead;
  EXPECT_FALSE(sim::parse_fault_mode("broken", x));
  EXPECT_EQ(x, FaultMode::kDead);
  EXPECT_EQ(sim::fault_output(DeviceFault::none(), 0.0), sim::FaultOutput::kLive);
  EXPECT_EQ(sim::fault_output(DeviceFault::stuck(), 0.5), sim::FaultOutput::kFrozen);
  EXPECT_EQ(sim::fault_output(DeviceFault::dead(), 0.5), sim::FaultOutput::kZero);
  EXPECT_EQ(sim::fault_output(DeviceFault::intermittent(0.3), 0.29), sim::FaultOutput::kZero);
  EXPECT_EQ(sim::fault_output(DeviceFault::intermittent(0.3), 0.31), sim::FaultOutput::kLive);
  EXPECT_EQ(sim::fault_output(DeviceFault::biased(1.0), 0.0), sim::FaultOutput::kLive);
  EXPECT_DOUBLE_EQ(sim::fault_perturb(DeviceFault::biased(2.5), 1.0, 7.0), 3.5);
  EXPECT_DOUBLE_EQ(sim::fault_perturb(DeviceFault::noisy(2.0), 1.0, -1.5), -2.0);
  EXPECT_DOUBLE_EQ(sim::fault_perturb(DeviceFault::stuck(), 1.0, 9.0), 1.0);
  EXPECT_TRUE(DeviceFault::intermittent(1.0).valid());
  EXPECT_FALSE(DeviceFault::intermittent(-0.1).valid());
  EXPECT_FALSE(DeviceFault::noisy(-1.0).valid());
  EXPECT_FALSE(DeviceFault::biased(std::nan("")).valid());
  EXPECT_TRUE(DeviceFault::dead() == DeviceFault::dead());
  EXPECT_TRUE(DeviceFault::dead() != DeviceFault::stuck());
}

}  // namespace
