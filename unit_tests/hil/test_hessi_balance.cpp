// test_hessi_balance.cpp - the sec 6.7 ground balance inside a run (hil/hessi_balance, the IAD_CMD path into
// sim/hessi/hessi_sim; seed 001 sec 6.7, digest E-BAL, S-13; D-141). Expected values by hand from the E-BAL
// formula with the P-08 ground model (numbers worked in the comments), the IAD geometry of sim/devices/iad.hpp,
// and conservation of angular momentum; nothing is copied from a run.
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "devices/iad.hpp"
#include "hessi/hessi_sim.hpp"
#include "hessi_balance.hpp"
#include "hessi_scenario.hpp"

extern "C" {
#include "hessi_icd.h"
}

namespace {

constexpr double kDeg = M_PI / 180.0;

// HESSI-6.7-R3 steps 3-4: Lbar = (4 * 1.15 + 0.3 * 2.3) / 4.3 = 1.2302326 m; coefficient 4.3 * (0.58 + 1.2302326)
// * 1.2302326 = 9.5761302 kg m2 (digest P-08: 9.576); b_x = 0.1 deg = 1.7453293e-3 rad -> theta_x =
// -5 / 9.5761302 * b_x = -9.1129152e-4 rad, d_x = -0.204 * theta_x = 1.8590347e-4 m = 43.23 steps -> 43;
// b_y = -0.05 deg -> theta_y = +4.5564576e-4 rad, d_y = -9.2951735e-5 m = -21.62 steps -> -22.
TEST(HessiBalance, EbalCommandByHand_HESSI_6_7_R3) {
  const hil::BalanceGroundModel g;
  EXPECT_NEAR(g.L_bar(), 1.2302326, 1e-7);
  EXPECT_NEAR(g.coefficient(), 9.5761302, 1e-6);
  const hil::BalanceCommand c = hil::balance_command(0.1 * kDeg, -0.05 * kDeg, g);
  EXPECT_NEAR(c.theta_rad[0], -9.1129152e-4, 1e-11);
  EXPECT_NEAR(c.theta_rad[1], 4.5564576e-4, 1e-11);
  EXPECT_NEAR(c.d_m[0], 1.8590347e-4, 1e-11);
  EXPECT_NEAR(c.d_m[1], -9.2951735e-5, 1e-12);
  EXPECT_EQ(c.steps[0], 43);
  EXPECT_EQ(c.steps[1], -22);
  const hil::BalanceCommand z = hil::balance_command(0.0, 0.0, g);
  EXPECT_EQ(z.steps[0], 0);
  EXPECT_EQ(z.steps[1], 0);
}

// HESSI-6.7-R3 steps 1-2: pairs with either count -128 (no solution, sec 4.4) are left out; the rest averaged,
// 1/128 deg per count: (10, -5), (12, -7) -> b = (11, -6) / 128 deg.
TEST(HessiBalance, SasBiasAverageSkipsNoSolution_HESSI_6_7_R3) {
  hil::SasBiasAverage a;
  a.add_pair(10, -5);
  a.add_pair(-128, 3);
  a.add_pair(4, -128);
  a.add_pair(12, -7);
  EXPECT_EQ(a.pairs(), 2);
  EXPECT_NEAR(a.b_x(), 11.0 / 128.0 * kDeg, 1e-15);
  EXPECT_NEAR(a.b_y(), -6.0 / 128.0 * kDeg, 1e-15);
  a.clear();
  EXPECT_EQ(a.pairs(), 0);
  EXPECT_EQ(a.b_x(), 0.0);
}

sim::CanFrame iad_frame(int x, int y, uint8_t dlc = HESSI_ICD_IAD_CMD_LENGTH) {
  hessi_icd_iad_cmd_t m{};
  m.iad_x_steps = int16_t(x);
  m.iad_y_steps = int16_t(y);
  sim::CanFrame f;
  f.id = HESSI_ICD_IAD_CMD_FRAME_ID;
  f.dlc = uint8_t(hessi_icd_iad_cmd_pack(f.data, &m, sizeof(f.data)));
  f.dlc = dlc;
  return f;
}

// HESSI-6.7-R2 (IADs adjust the array angles): an IAD_CMD sets the inertia to the design inertia plus the IAD
// change at the commanded positions (sim/devices/iad.hpp), whatever the initial setting; the angular momentum
// (inertial) is unchanged by the move (an internal motion); out-of-travel and malformed frames change nothing
// and are counted.
TEST(HessiBalance, IadCommandMovesInertiaConservesMomentum_HESSI_6_7_R2) {
  sim::HessiSimConfig cfg;
  cfg.iad_initial_m[0] = 10 * cfg.iad.step_m;  // as-built setting (10, -4) steps, already in the inertia
  cfg.iad_initial_m[1] = -4 * cfg.iad.step_m;
  const Eigen::Matrix3d design = cfg.inertia;
  cfg.inertia += sim::iad_inertia_delta(sim::iad_array_angle(cfg.iad_initial_m[0], cfg.iad),
                                        sim::iad_array_angle(cfg.iad_initial_m[1], cfg.iad), cfg.iad);
  cfg.initial.omega_b = Eigen::Vector3d(0.01, -0.02, 1.5708);
  sim::HessiSim s(cfg);
  EXPECT_EQ(s.iad_steps(0), 10);
  EXPECT_EQ(s.iad_steps(1), -4);
  const Eigen::Vector3d h0 = s.body().angular_momentum_inertial();
  s.on_frame(iad_frame(43, -22), 0);
  EXPECT_EQ(s.iad_frames(), 1u);
  EXPECT_EQ(s.iad_steps(0), 43);
  EXPECT_EQ(s.iad_steps(1), -22);
  const Eigen::Matrix3d want = design + sim::iad_inertia_delta(sim::iad_array_angle(43 * cfg.iad.step_m, cfg.iad),
                                                               sim::iad_array_angle(-22 * cfg.iad.step_m, cfg.iad),
                                                               cfg.iad);
  EXPECT_LT((s.body().inertia() - want).norm(), 1e-12);
  EXPECT_LT((s.body().angular_momentum_inertial() - h0).norm(), 1e-12 * h0.norm());
  // back to 0: the design inertia (diagonal, no tilt)
  s.on_frame(iad_frame(0, 0), 0);
  EXPECT_LT((s.body().inertia() - design).norm(), 1e-12);
  EXPECT_NEAR(s.principal_tilt_deg(), 0.0, 1e-9);
  // refused: beyond the +/-2000-step travel (the DBC range); malformed: wrong length
  const Eigen::Matrix3d before = s.body().inertia();
  s.on_frame(iad_frame(2001, 0), 0);
  s.on_frame(iad_frame(0, -2001), 0);
  EXPECT_EQ(s.iad_refused(), 2u);
  const uint64_t bad0 = s.bad_frames();
  s.on_frame(iad_frame(5, 5, 4), 0);
  EXPECT_EQ(s.bad_frames(), bad0 + 1u);
  EXPECT_EQ(s.iad_frames(), 2u);
  EXPECT_EQ(s.body().inertia(), before);
  EXPECT_EQ(s.iad_steps(0), 0);
}

// The scenario's balance step (D-141): parsed with its defaults and limits; bad values rejected with the key's path.
TEST(HessiBalance, ScenarioBalanceStep) {
  using nlohmann::json;
  json sc = json::parse(R"({"ground": [{"when_mode": 5, "delay_s": 60, "balance": {"measure_s": 90}}]})");
  const auto s = hil::hessi_setup_from_scenario(sc, hil::RunnerArgs{});
  ASSERT_EQ(s.sequential.size(), 1u);
  EXPECT_TRUE(s.sequential[0].balance);
  EXPECT_EQ(s.sequential[0].when_mode, 5);
  EXPECT_EQ(s.sequential[0].delay_us, 60000000u);
  EXPECT_EQ(s.sequential[0].bal.measure_s, 90.0);
  EXPECT_EQ(s.sequential[0].bal.settle_s, 60.0);
  EXPECT_EQ(s.sequential[0].bal.iterations, 5);
  EXPECT_EQ(s.sequential[0].bal.tol_deg, 0.0044);
  EXPECT_TRUE(s.run.ground_to_model);
  // when_flag (D-142): a sequential command that waits for Idle entered with a given Table 7-4 flag
  const auto f = hil::hessi_setup_from_scenario(
      json::parse(R"({"ground": [{"when_mode": 5, "when_flag": 5, "delay_s": 60, "param_id": 100, "value": 2}]})"),
      hil::RunnerArgs{});
  ASSERT_EQ(f.sequential.size(), 1u);
  EXPECT_EQ(f.sequential[0].when_mode, 5);
  EXPECT_EQ(f.sequential[0].when_flag, 5);
  EXPECT_EQ(s.sequential[0].when_flag, -1);
  for (const char* bad : {R"({"ground": [{"when_flag": 5, "param_id": 100, "value": 2}]})",
                          R"({"ground": [{"t_s": 1, "balance": {}}]})",
                          R"({"ground": [{"balance": {"measure_s": 0}}]})",
                          R"({"ground": [{"balance": {"tol_deg": -1}}]})"}) {
    EXPECT_THROW(hil::hessi_setup_from_scenario(json::parse(bad), hil::RunnerArgs{}), std::runtime_error) << bad;
  }
}

}  // namespace
