// test_hessi_scenario.cpp - hil/hessi_scenario.cpp: a HESSI scenario's keys into the simulator and run config.
// Expected values are written by hand from the scenario text (km -> m, deg -> rad, the inertia lists' element
// order, the Table 7-1 command frame fields), not from running the runner.
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <string>

#include "hessi_scenario.hpp"

extern "C" {
#include "hessi_icd.h"
}

namespace {

using nlohmann::json;

constexpr double kDeg = M_PI / 180.0;

hil::HessiRunSetup setup(const json& sc, hil::RunnerArgs args = {}) { return hil::hessi_setup_from_scenario(sc, args); }

std::string error_of(const json& sc) {
  try {
    setup(sc);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

const json kFixed = json::parse(R"({"orbit": {"altitude_km": 550, "inclination_deg": 38, "raan_deg": 10,
    "arg_lat_deg": 20, "earth_angle_deg": 30}, "sun": {"ecliptic_longitude_deg": 40},
    "initial": {"attitude": "identity", "transverse_rate_deg_s": 0, "spin_rate_deg_s": 6}})");

TEST(HessiScenario, OrbitSunAndInitialStateFromTheScenario) {
  const auto s = setup(kFixed);
  EXPECT_DOUBLE_EQ(s.sim.orbit.altitude_m, 550e3);
  EXPECT_DOUBLE_EQ(s.sim.orbit.inclination_rad, 38.0 * kDeg);
  EXPECT_DOUBLE_EQ(s.sim.orbit.raan_rad, 10.0 * kDeg);
  EXPECT_DOUBLE_EQ(s.sim.orbit.arg_latitude0_rad, 20.0 * kDeg);
  EXPECT_DOUBLE_EQ(s.sim.field.theta0_rad, 30.0 * kDeg);
  EXPECT_DOUBLE_EQ(s.sim.sun.ecliptic_longitude0_rad, 40.0 * kDeg);
  EXPECT_EQ(s.sim.initial.q_ib.w(), 1.0);
  EXPECT_EQ(s.sim.initial.omega_b.x(), 0.0);  // no tip-off
  EXPECT_EQ(s.sim.initial.omega_b.y(), 0.0);
  EXPECT_DOUBLE_EQ(s.sim.initial.omega_b.z(), 6.0 * kDeg);
  EXPECT_DOUBLE_EQ(s.spin_rate_rad_s, 6.0 * kDeg);
}

TEST(HessiScenario, DefaultsAreTheSpecOrbitAndSeparation) {
  const auto s = setup(json::object());
  EXPECT_DOUBLE_EQ(s.sim.orbit.altitude_m, 600e3);  // P-11: 600 km, 38 deg
  EXPECT_DOUBLE_EQ(s.sim.orbit.inclination_rad, 38.0 * kDeg);
  EXPECT_DOUBLE_EQ(s.transverse_rate_rad_s, 6.0 * kDeg);  // tip-off 6 deg/s, release spin 3 deg/s
  EXPECT_DOUBLE_EQ(s.sim.initial.omega_b.head<2>().norm(), 6.0 * kDeg);
  EXPECT_DOUBLE_EQ(s.sim.initial.omega_b.z(), 3.0 * kDeg);
  EXPECT_NEAR(s.sim.initial.q_ib.norm(), 1.0, 1e-15);
  EXPECT_EQ(s.run.tick_us, 125000u);  // 8 Hz
  EXPECT_EQ(s.run.duration_us, 600000000u);
  EXPECT_EQ(s.run.dead_ticks, 8u);
  EXPECT_EQ(s.run.step_id, unsigned(HESSI_ICD_STEP_FRAME_ID));
}

TEST(HessiScenario, SameSeedSameDrawsOtherSeedOtherDraws) {
  hil::RunnerArgs a, b;
  a.seed = b.seed = 4;
  const auto s1 = setup(json::object(), a), s2 = setup(json::object(), b);
  EXPECT_EQ(s1.sim.orbit.raan_rad, s2.sim.orbit.raan_rad);
  EXPECT_EQ(s1.sim.initial.omega_b, s2.sim.initial.omega_b);
  EXPECT_EQ(s1.sim.initial.q_ib.coeffs(), s2.sim.initial.q_ib.coeffs());
  b.seed = 5;
  const auto s3 = setup(json::object(), b);
  EXPECT_NE(s1.sim.orbit.raan_rad, s3.sim.orbit.raan_rad);
  const auto r = setup(json::parse(R"({"orbit": {"raan_deg": "random"}})"), a);
  EXPECT_EQ(r.sim.orbit.raan_rad, s1.sim.orbit.raan_rad);  // "random" = absent: the same draw
  EXPECT_GE(r.sim.orbit.raan_rad, 0.0);
  EXPECT_LT(r.sim.orbit.raan_rad, 2.0 * M_PI);
}

TEST(HessiScenario, RateRangeIsDrawnInsideIt) {
  json sc = kFixed;
  sc["initial"]["transverse_rate_deg_s"] = {2.0, 4.0};
  const auto s = setup(sc);
  EXPECT_GE(s.transverse_rate_rad_s, 2.0 * kDeg);
  EXPECT_LE(s.transverse_rate_rad_s, 4.0 * kDeg);
  EXPECT_NEAR(s.sim.initial.omega_b.head<2>().norm(), s.transverse_rate_rad_s, 1e-15);
}

TEST(HessiScenario, InertiaListsAreTheTensor) {
  json sc = kFixed;
  sc["sim"] = json::parse(R"({"inertia_kgm2": [90, 95, 100], "inertia_products_kgm2": [0.1, 0.2, 0.3]})");
  const Eigen::Matrix3d& I = setup(sc).sim.inertia;
  EXPECT_EQ(I(0, 0), 90.0);
  EXPECT_EQ(I(1, 1), 95.0);
  EXPECT_EQ(I(2, 2), 100.0);
  EXPECT_EQ(I(0, 1), 0.1);
  EXPECT_EQ(I(1, 0), 0.1);
  EXPECT_EQ(I(0, 2), 0.2);
  EXPECT_EQ(I(2, 0), 0.2);
  EXPECT_EQ(I(1, 2), 0.3);
  EXPECT_EQ(I(2, 1), 0.3);
}

TEST(HessiScenario, SpinAboutThePrincipalAxis) {
  json sc = kFixed;
  sc["initial"]["spin_about"] = "principal";
  sc["sim"] = json::parse(R"({"inertia_kgm2": [90, 95, 100]})");
  const auto s = setup(sc);  // diagonal tensor: the principal axis nearest Z_B is Z_B
  EXPECT_NEAR(s.sim.initial.omega_b.x(), 0.0, 1e-15);
  EXPECT_NEAR(s.sim.initial.omega_b.y(), 0.0, 1e-15);
  EXPECT_NEAR(std::fabs(s.sim.initial.omega_b.z()), 6.0 * kDeg, 1e-15);
}

TEST(HessiScenario, SimSwitches) {
  json sc = kFixed;
  sc["sim"] = json::parse(R"({"gravity_gradient": false, "substeps": 8, "mag_noise_sigma_T": 1e-8,
      "residual_dipole_Am2": [0.1, 0.2, 0.3], "sc_time_epoch_ticks": 1000, "albedo": false, "eclipse": "conical",
      "css_noise_sigma_A": 2e-6})");
  const auto s = setup(sc);
  EXPECT_FALSE(s.sim.gravity_gradient);
  EXPECT_EQ(s.sim.substeps, 8);
  EXPECT_EQ(s.sim.mag.noise_sigma_T, 1e-8);
  EXPECT_EQ(s.sim.tqr.residual_dipole_Am2, Eigen::Vector3d(0.1, 0.2, 0.3));
  EXPECT_EQ(s.sim.sc_time_epoch_ticks, 1000u);
  EXPECT_FALSE(s.sim.albedo.enabled);
  EXPECT_EQ(s.sim.eclipse.model, sim::EclipseModel::kConical);
  EXPECT_EQ(s.sim.css.noise_sigma_A, 2e-6);
}

TEST(HessiScenario, TimedAndSequentialGroundCommands) {
  json sc = kFixed;
  sc["ground"] = json::parse(R"([
      {"t_s": 20, "cmd": "ACQ_GAIN", "param_id": 5, "value": 0.5},
      {"t_s": 10, "param_id": 6, "value": 2, "flags": 1, "seq": 40},
      {"when_mode": 4, "delay_s": 30, "cmd": "NORM_SPIN_COM", "param_id": 7, "value": 1.5}])");
  const auto s = setup(sc);
  ASSERT_EQ(s.run.ground.size(), 2u);
  EXPECT_EQ(s.run.ground[0].t_us, 10000000u);  // time order
  hessi_icd_param_set_t m{};
  ASSERT_EQ(hessi_icd_param_set_unpack(&m, s.run.ground[0].frame.data, s.run.ground[0].frame.dlc), 0);
  EXPECT_EQ(s.run.ground[0].frame.id, unsigned(HESSI_ICD_PARAM_SET_FRAME_ID));
  EXPECT_EQ(m.param_id, 6);
  EXPECT_EQ(m.cmd_seq, 40);
  EXPECT_EQ(m.cmd_flags, 1);
  EXPECT_EQ(m.param_value, 2.0f);
  ASSERT_EQ(hessi_icd_param_set_unpack(&m, s.run.ground[1].frame.data, s.run.ground[1].frame.dlc), 0);
  EXPECT_EQ(m.param_id, 5);
  EXPECT_EQ(m.cmd_seq, 0);  // default CMD_SEQ: the entry's index
  EXPECT_EQ(m.param_value, 0.5f);
  ASSERT_EQ(s.sequential.size(), 1u);
  EXPECT_EQ(s.sequential[0].when_mode, 4);
  EXPECT_EQ(s.sequential[0].delay_us, 30000000u);
  EXPECT_EQ(s.sequential[0].what, "NORM_SPIN_COM = 1.500000");
  ASSERT_EQ(hessi_icd_param_set_unpack(&m, s.sequential[0].frame.data, s.sequential[0].frame.dlc), 0);
  EXPECT_EQ(m.param_id, 7);
  EXPECT_EQ(m.cmd_seq, 2);
}

TEST(HessiScenario, DisturbancesFaultsKillsAndStop) {
  json sc = kFixed;
  sc["disturbances"] = json::parse(R"([{"t_s": 5, "until_s": 15, "torque_Nm": [0, 0, 1e-4]},
                                       {"t_s": 1, "torque_Nm": [1e-5, 0, 0], "frame": "inertial"}])");
  sc["faults"] = json::parse(R"([{"t_s": 100, "device": "FSS", "mode": "dead"}, {"t_s": 200, "kill_node": "ACS"}])");
  sc["stop_after_mode"] = json::parse(R"({"mode": 4, "after_s": 7200, "nth": 1})");
  hil::RunnerArgs a;
  a.kill_at = 50;
  const auto s = setup(sc, a);
  ASSERT_EQ(s.disturbances.size(), 2u);
  EXPECT_EQ(s.disturbances[0].t0_us, 5000000u);
  EXPECT_EQ(s.disturbances[0].t1_us, 15000000u);
  EXPECT_EQ(s.disturbances[0].torque_Nm, Eigen::Vector3d(0, 0, 1e-4));
  EXPECT_FALSE(s.disturbances[0].inertial);
  EXPECT_EQ(s.disturbances[1].t1_us, UINT64_MAX);  // no until_s: to the end
  EXPECT_TRUE(s.disturbances[1].inertial);
  ASSERT_EQ(s.device_faults.size(), 1u);
  EXPECT_EQ(s.device_faults[0].t_us, 100000000u);
  EXPECT_EQ(s.device_faults[0].device, "FSS");
  EXPECT_EQ(s.device_faults[0].mode, "dead");
  ASSERT_EQ(s.run.kills.size(), 2u);
  EXPECT_EQ(s.run.kills[0], std::make_pair(uint64_t(50000000), std::string("ACS")));
  EXPECT_EQ(s.run.kills[1], std::make_pair(uint64_t(200000000), std::string("ACS")));
  EXPECT_TRUE(s.stop_after);
  EXPECT_EQ(s.stop_after_mode.mode, 4);
  EXPECT_EQ(s.stop_after_mode.after_s, 7200.0);
  EXPECT_EQ(s.stop_after_mode.nth, 1);
}

TEST(HessiScenario, SunFrameDisturbanceIsInertialWithZOnTheSun) {
  json sc = kFixed;
  sc["disturbances"] = json::parse(R"([{"torque_Nm": [0, 0, 2e-5], "frame": "sun"}])");
  const auto s = setup(sc);
  ASSERT_EQ(s.disturbances.size(), 1u);
  EXPECT_TRUE(s.disturbances[0].inertial);
  EXPECT_NEAR(s.disturbances[0].torque_Nm.norm(), 2e-5, 1e-20);  // a rotation of (0, 0, 2e-5)
}

TEST(HessiScenario, RunKeysAndCommandLineOverrides) {
  json sc = kFixed;
  sc.update(json::parse(R"({"name": "h", "duration_s": 100, "truth_period_s": 0.5, "dead_ticks": 5,
                           "tick_timeout_ms": 300, "bus_log_every_ticks": 8, "bus_log_full_until_s": 3})"));
  hil::RunnerArgs a;
  a.seed = 9;
  a.duration_override = 20;
  a.tick_timeout_ms = 100;
  const auto s = setup(sc, a);
  EXPECT_EQ(s.run.scenario, "h");
  EXPECT_EQ(s.run.seed, 9u);
  EXPECT_EQ(s.sim.seed, 9u);
  EXPECT_EQ(s.run.duration_us, 20000000u);
  EXPECT_EQ(s.duration_s, 20.0);
  EXPECT_EQ(s.run.truth_period_us, 500000u);
  EXPECT_EQ(s.run.dead_ticks, 5u);
  EXPECT_EQ(s.run.tick_timeout_ms, 100);
  EXPECT_EQ(s.run.bus_log_every_ticks, 8u);
  EXPECT_EQ(s.run.bus_log_full_until_us, 3000000u);
}

TEST(HessiScenario, BadInputThrowsWithTheKeyPath) {
  auto with = [](const char* patch) {
    json sc = kFixed;
    sc.merge_patch(json::parse(patch));
    return error_of(sc);
  };
  EXPECT_NE(with(R"({"initial": {"attitude": "sideways"}})").find("initial.attitude"), std::string::npos);
  EXPECT_NE(with(R"({"initial": {"spin_about": "x"}})").find("initial.spin_about"), std::string::npos);
  EXPECT_NE(with(R"({"initial": {"spin_about": "principal", "transverse_rate_deg_s": 1}})").find("initial.spin_about"),
            std::string::npos);
  EXPECT_NE(with(R"({"orbit": {"raan_deg": "randum"}})").find("orbit.raan_deg"), std::string::npos);
  EXPECT_NE(with(R"({"orbit": {"altitude_km": "600"}})").find("orbit.altitude_km"), std::string::npos);
  EXPECT_NE(with(R"({"sim": {"inertia_kgm2": [1, 2]}})").find("sim.inertia_kgm2"), std::string::npos);
  EXPECT_NE(with(R"({"sim": {"mag_tqr_coupling": "P12"}})").find("sim.mag_tqr_coupling"), std::string::npos);
  EXPECT_NE(with(R"({"ground": [{"t_s": 1, "param_id": 1, "value": 1}, {"t_s": 2, "cmd": "ACQ_GAIN", "value": 1}]})")
                .find("ground[1]"),
            std::string::npos);
  EXPECT_NE(with(R"({"disturbances": [{"torque_Nm": [0, 0, 1], "frame": "lvlh"}]})").find("disturbances[0].frame"),
            std::string::npos);
  EXPECT_NE(with(R"({"disturbances": [{"t_s": 5, "until_s": 5, "torque_Nm": [0, 0, 1]}]})").find("disturbances[0]"),
            std::string::npos);
  EXPECT_NE(with(R"({"faults": [{"t_s": "soon", "device": "FSS"}]})").find("faults[0].t_s"), std::string::npos);
}

}  // namespace
