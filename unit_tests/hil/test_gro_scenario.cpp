// test_gro_scenario.cpp - hil/gro_scenario.cpp: a GRO scenario's keys into the simulator and run config.
// Expected values are written by hand from the scenario text (a = Re + altitude, deg -> rad, rpm -> rad/s, the
// inertia list's element order) and from the seed's constants, not from running the runner.
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <string>

#include "gro_scenario.hpp"

namespace {

using nlohmann::json;

constexpr double kDeg = M_PI / 180.0;

hil::GroRunSetup setup(const json& sc, hil::RunnerArgs args = {}) { return hil::gro_setup_from_scenario(sc, args); }

/// The message of the runtime_error that parsing `sc` throws ("" when it does not throw).
std::string error_of(const json& sc) {
  try {
    setup(sc);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

TEST(GroScenario, CircularOrbitGivesEarthRadiusPlusAltitude) {
  const auto s = setup(json::parse(R"({"orbit": {"altitude_km": 450, "inclination_deg": 28.5, "raan_deg": 10,
                                                 "arg_lat_deg": 90, "j2": false}})"));
  const auto& el = s.sim.orbit.elements;
  EXPECT_DOUBLE_EQ(el.a_m, (6378.137 + 450.0) * 1e3);
  EXPECT_EQ(el.e, 0.0);
  EXPECT_DOUBLE_EQ(el.i_rad, 28.5 * kDeg);
  EXPECT_DOUBLE_EQ(el.raan_rad, 10.0 * kDeg);
  EXPECT_EQ(el.argp_rad, 0.0);
  EXPECT_DOUBLE_EQ(el.mean_anomaly_rad, 90.0 * kDeg);  // circular: mean anomaly = argument of latitude
  EXPECT_FALSE(s.sim.orbit.j2_secular);
}

TEST(GroScenario, DefaultsAreTheDeploymentOrbitAndEpoch) {
  const auto s = setup(json::object());
  EXPECT_DOUBLE_EQ(s.sim.orbit.elements.a_m, (6378.137 + 450.0) * 1e3);
  EXPECT_DOUBLE_EQ(s.sim.orbit.elements.i_rad, 28.5 * kDeg);
  EXPECT_TRUE(s.sim.orbit.j2_secular);
  EXPECT_EQ(s.sim.epoch_jd_tt, 2448353.5);  // 1991 Apr 7.0 TT
  EXPECT_EQ(s.run.tick_us, 128000u);
  EXPECT_EQ(s.run.duration_us, 600000000u);
  EXPECT_EQ(s.run.truth_period_us, 1000000u);
  EXPECT_EQ(s.run.dead_ticks, 8u);
  EXPECT_EQ(s.run.tick_timeout_ms, 2000);
  EXPECT_EQ(s.run.scenario, "unnamed");
  EXPECT_FALSE(s.with_obc);
  EXPECT_TRUE(s.run.ground.empty());
  EXPECT_TRUE(s.faults.empty());
}

TEST(GroScenario, KeplerianElements) {
  const auto s = setup(json::parse(R"({"orbit": {"a_km": 7000, "e": 0.01, "inclination_deg": 30,
                                                 "raan_deg": 45, "argp_deg": 60, "mean_anomaly_deg": 120}})"));
  const auto& el = s.sim.orbit.elements;
  EXPECT_DOUBLE_EQ(el.a_m, 7.0e6);
  EXPECT_DOUBLE_EQ(el.e, 0.01);
  EXPECT_DOUBLE_EQ(el.i_rad, 30.0 * kDeg);
  EXPECT_DOUBLE_EQ(el.raan_rad, 45.0 * kDeg);
  EXPECT_DOUBLE_EQ(el.argp_rad, 60.0 * kDeg);
  EXPECT_DOUBLE_EQ(el.mean_anomaly_rad, 120.0 * kDeg);
}

TEST(GroScenario, EpochFromDateTt) {
  // 2000-01-01T12:00:00 TT is J2000.0 = JD 2451545.0
  EXPECT_DOUBLE_EQ(setup(json::parse(R"({"epoch": {"date_tt": "2000-01-01T12:00:00"}})")).sim.epoch_jd_tt, 2451545.0);
  EXPECT_EQ(setup(json::parse(R"({"epoch": {"jd_tt": 2448000.25}})")).sim.epoch_jd_tt, 2448000.25);
}

TEST(GroScenario, InertiaListIsTheSymmetricTensor) {
  // [Ixx, Iyy, Izz, Ixy, Ixz, Iyz]
  const auto s = setup(json::parse(R"({"sim": {"inertia_kgm2": [1, 2, 3, 4, 5, 6]}})"));
  const Eigen::Matrix3d& I = s.sim.inertia_b;
  EXPECT_EQ(I(0, 0), 1.0);
  EXPECT_EQ(I(1, 1), 2.0);
  EXPECT_EQ(I(2, 2), 3.0);
  EXPECT_EQ(I(0, 1), 4.0);
  EXPECT_EQ(I(1, 0), 4.0);
  EXPECT_EQ(I(0, 2), 5.0);
  EXPECT_EQ(I(2, 0), 5.0);
  EXPECT_EQ(I(1, 2), 6.0);
  EXPECT_EQ(I(2, 1), 6.0);
}

TEST(GroScenario, SimSwitchesAndVectors) {
  const auto s = setup(json::parse(R"({"sim": {"cm_m": [0.1, -0.2, 0.3], "igrf_degree": 4,
      "torques": {"aero": false, "thrusters": false}, "residual_dipole_Am2": [1, 2, 3], "eclipse": "conical",
      "aberration": false, "unit_errors": false, "noise": false, "iru_low_range": [true, false, true],
      "sa_steps": [3, -4], "hga_steps": [5, 6], "profile_step_s": 60, "internal_motion": true,
      "amb": {"rel_tol": 1e-9, "k_max": 7}}})"));
  const auto& c = s.sim;
  EXPECT_EQ(c.cm_sc_m, Eigen::Vector3d(0.1, -0.2, 0.3));
  EXPECT_EQ(c.igrf_degree, 4);
  EXPECT_TRUE(c.torques.gravity_gradient);
  EXPECT_FALSE(c.torques.aero);
  EXPECT_TRUE(c.torques.srp);
  EXPECT_FALSE(c.torques.thrusters);
  EXPECT_EQ(c.residual_dipole_b_Am2, Eigen::Vector3d(1, 2, 3));
  EXPECT_EQ(c.eclipse.model, sim::EclipseModel::kConical);
  EXPECT_FALSE(c.aberration);
  EXPECT_FALSE(c.unit_errors);
  EXPECT_FALSE(c.sensor_noise);
  EXPECT_TRUE(c.iru.initial_low_range[0]);
  EXPECT_FALSE(c.iru.initial_low_range[1]);
  EXPECT_TRUE(c.iru.initial_low_range[2]);
  EXPECT_EQ(c.sa_steps0[0], 3);
  EXPECT_EQ(c.sa_steps0[1], -4);
  EXPECT_EQ(c.hga_steps0[1], 6);
  EXPECT_EQ(c.profile_step_s, 60.0);
  EXPECT_TRUE(c.internal_motion);
  EXPECT_EQ(c.amb.rel_tol, 1e-9);
  EXPECT_EQ(c.amb.k_max, 7);
}

TEST(GroScenario, AttitudeQuaternionIsNormalisedAndRatesInRadians) {
  const auto s = setup(json::parse(R"({"attitude": {"initial": {"q_ib": [0, 0, 0, 2]}, "omega_b_deg_s": [1, 0, -2]}})"));
  EXPECT_EQ(s.sim.mode, sim::GroAttitudeMode::kDynamics);
  EXPECT_DOUBLE_EQ(s.sim.q_ib0.w(), 0.0);
  EXPECT_DOUBLE_EQ(s.sim.q_ib0.z(), 1.0);
  EXPECT_DOUBLE_EQ(s.sim.omega_b0.x(), 1.0 * kDeg);
  EXPECT_DOUBLE_EQ(s.sim.omega_b0.z(), -2.0 * kDeg);
}

TEST(GroScenario, TargetAttitudePutsBodyZOnTheTarget) {
  // seed Eq 2-1: Z_B at (RA, Dec) = (90 deg, 0): the GCI +Y axis
  const auto s = setup(json::parse(R"({"attitude": {"initial": {"target_ra_deg": 90, "target_dec_deg": 0}}})"));
  const Eigen::Vector3d z = s.sim.q_ib0 * Eigen::Vector3d::UnitZ();
  EXPECT_NEAR(z.x(), 0.0, 1e-12);
  EXPECT_NEAR(z.y(), 1.0, 1e-12);
  EXPECT_NEAR(z.z(), 0.0, 1e-12);
}

TEST(GroScenario, WheelSpeedsInRpmBecomeMomentumAlongEachAxis) {
  // dynamics at rest: L_i = I_i * (rpm * pi / 30), I_i the truth wheel inertias (D-133: the seed's I_rw =
  // 0.848035 kg m^2 x 1.010, 0.995, 1.005, 0.990 by default; sim.wheel_inertia_kgm2)
  const auto s = setup(json::parse(R"({"attitude": {"wheel_speed_rpm": [1000, -500, 0, 250]}})"));
  EXPECT_NEAR(s.sim.wheel_momentum0_Nms[0], 0.85651535 * 1000.0 * M_PI / 30.0, 1e-9);
  EXPECT_NEAR(s.sim.wheel_momentum0_Nms[1], 0.84379483 * -500.0 * M_PI / 30.0, 1e-9);
  EXPECT_EQ(s.sim.wheel_momentum0_Nms[2], 0.0);
  EXPECT_NEAR(s.sim.wheel_momentum0_Nms[3], 0.83955465 * 250.0 * M_PI / 30.0, 1e-9);
  const auto sc = setup(json::parse(R"({"sim": {"commands": [{"t_s": 1.024, "id": 65, "data": [15, 247]}]}})"));
  ASSERT_EQ(sc.sim.command_schedule.size(), 1u);
  EXPECT_EQ(sc.sim.command_schedule[0].first, 1024000u);
  EXPECT_EQ(sc.sim.command_schedule[0].second.id, 65u);
  EXPECT_EQ(sc.sim.command_schedule[0].second.dlc, 2u);
  EXPECT_EQ(sc.sim.command_schedule[0].second.data[1], 247u);
  const auto w = setup(json::parse(
      R"({"sim": {"wheel_inertia_kgm2": [1, 2, 3, 4]}, "attitude": {"wheel_speed_rpm": [30, 30, 30, 30]}})"));
  EXPECT_EQ(w.sim.wheel_inertia_kgm2, Eigen::Vector4d(1, 2, 3, 4));
  EXPECT_NEAR(w.sim.wheel_momentum0_Nms[3], 4.0 * M_PI, 1e-12);
  const auto h = setup(json::parse(R"({"attitude": {"wheel_momentum_Nms": [1, 2, 3, 4], "wheels": "held"}})"));
  EXPECT_EQ(h.sim.wheel_momentum0_Nms, Eigen::Vector4d(1, 2, 3, 4));
  EXPECT_TRUE(h.sim.wheels_held);
}

TEST(GroScenario, PrescribedSegments) {
  const auto s = setup(json::parse(R"({"attitude": {"mode": "prescribed"}, "prescribed": [
      {"type": "hold", "duration_s": 100},
      {"type": "slew", "duration_s": 50, "axis": [0, 0, 1], "angle_deg": 10},
      {"type": "slew", "duration_s": 20, "axis": [1, 0, 0], "rate_deg_s": 0.5, "profile": "smooth"},
      {"type": "maneuver", "axis": [0, 1, 0], "angle_deg": 45, "law": "sin2", "max_rate_deg_s": 0.1}]})"));
  EXPECT_EQ(s.sim.mode, sim::GroAttitudeMode::kPrescribed);
  ASSERT_EQ(s.sim.prescribed.size(), 4u);
  EXPECT_EQ(s.sim.prescribed[0].kind, sim::AttitudeSegment::Kind::kHold);
  EXPECT_EQ(s.sim.prescribed[0].duration_s, 100.0);
  EXPECT_EQ(s.sim.prescribed[1].kind, sim::AttitudeSegment::Kind::kSlew);
  EXPECT_DOUBLE_EQ(s.sim.prescribed[1].rate_rad_s, 10.0 * kDeg / 50.0);  // constant profile: angle / duration
  EXPECT_TRUE(s.sim.prescribed[2].smooth);
  EXPECT_DOUBLE_EQ(s.sim.prescribed[2].rate_rad_s, 0.5 * kDeg);
  EXPECT_EQ(s.sim.prescribed[3].kind, sim::AttitudeSegment::Kind::kManeuver);
}

TEST(GroScenario, RunKeysAndCommandLineOverrides) {
  hil::RunnerArgs a;
  a.seed = 7;
  a.duration_override = 12.5;
  a.dead_ticks = 3;
  a.speed = 2.0;
  a.out_dir = "/tmp/x";
  const auto s = setup(json::parse(R"({"name": "g", "duration_s": 100, "truth_period_s": 0.128, "dead_ticks": 5,
      "tick_timeout_ms": 500, "bus_log_every_ticks": 4, "bus_log_full_until_s": 2.5, "progress_every_s": 10})"), a);
  EXPECT_EQ(s.run.scenario, "g");
  EXPECT_EQ(s.run.seed, 7u);
  EXPECT_EQ(s.sim.seed, 7u);
  EXPECT_EQ(s.run.duration_us, 12500000u);  // --duration wins
  EXPECT_EQ(s.run.truth_period_us, 128000u);
  EXPECT_EQ(s.run.dead_ticks, 3u);          // --dead-ticks wins
  EXPECT_EQ(s.run.tick_timeout_ms, 500);
  EXPECT_EQ(s.run.bus_log_every_ticks, 4u);
  EXPECT_EQ(s.run.bus_log_full_until_us, 2500000u);
  EXPECT_EQ(s.run.progress_every_s, 10.0);
  EXPECT_EQ(s.run.speed, 2.0);
  EXPECT_EQ(s.run.out_dir, "/tmp/x");
  EXPECT_EQ(s.sim.tick_us, 128000u);
}

TEST(GroScenario, GroundFramesInTimeOrderKeepingScriptOrderInATick) {
  const auto s = setup(json::parse(R"({"ground": [
      {"t_s": 2, "frames": [{"id": 80, "data": [1, 2, 3]}], "what": "a"},
      {"t_s": 1, "frames": [{"id": 80, "data": [9]}, {"id": 81, "data": []}]},
      {"t_s": 2, "frames": [{"id": 82, "data": [255, 256]}]}]})"));
  ASSERT_EQ(s.run.ground.size(), 4u);
  EXPECT_EQ(s.run.ground[0].t_us, 1000000u);
  EXPECT_EQ(s.run.ground[0].frame.id, 80u);
  EXPECT_EQ(s.run.ground[0].frame.dlc, 1u);
  EXPECT_EQ(s.run.ground[1].frame.id, 81u);
  EXPECT_EQ(s.run.ground[1].frame.dlc, 0u);
  EXPECT_EQ(s.run.ground[2].t_us, 2000000u);
  EXPECT_EQ(s.run.ground[2].frame.dlc, 3u);
  EXPECT_EQ(s.run.ground[2].frame.data[2], 3u);
  EXPECT_EQ(s.run.ground[3].frame.id, 82u);
  EXPECT_EQ(s.run.ground[3].frame.data[1], 0u);  // bytes are taken modulo 256
}

TEST(GroScenario, NodesFaultsAndKills) {
  hil::RunnerArgs a;
  a.kill_at = 30.0;
  const auto s = setup(json::parse(R"({"nodes": ["OBC"], "faults": [
      {"t_s": 100, "device": "IRU1", "mode": "biased", "bias": 1e-6},
      {"t_s": 50, "kill_node": "OBC"},
      {"t_s": 10, "device": "TAM2", "mode": "noisy", "sigma": 5, "axis": 1, "probability": 0.5}]})"), a);
  EXPECT_TRUE(s.with_obc);
  ASSERT_EQ(s.faults.size(), 2u);
  EXPECT_EQ(s.faults[0].where, "faults[0]");
  EXPECT_EQ(s.faults[0].t_us, 100000000u);
  EXPECT_EQ(s.faults[0].device, "IRU1");
  EXPECT_EQ(s.faults[0].mode, "biased");
  EXPECT_EQ(s.faults[0].params.bias, 1e-6);
  EXPECT_EQ(s.faults[0].params.axis, -1);
  EXPECT_EQ(s.faults[1].params.sigma, 5.0);
  EXPECT_EQ(s.faults[1].params.axis, 1);
  EXPECT_EQ(s.faults[1].params.probability, 0.5);
  ASSERT_EQ(s.run.kills.size(), 2u);  // sorted by time: --kill-fsw-at 30 s, then the scenario's 50 s
  EXPECT_EQ(s.run.kills[0], std::make_pair(uint64_t(30000000), std::string("OBC")));
  EXPECT_EQ(s.run.kills[1], std::make_pair(uint64_t(50000000), std::string("OBC")));
  hil::RunnerArgs b;
  b.kill_at = 1.0;
  const auto open_loop = setup(json::object(), b);
  EXPECT_TRUE(open_loop.run.kills.empty());
  ASSERT_EQ(open_loop.warnings.size(), 1u);  // --kill-fsw-at without a flight node
}

TEST(GroScenario, DdsSettings) {
  EXPECT_FALSE(setup(json::object()).dds.domain.has_value());
  const auto s = setup(json::parse(R"({"dds": {"truth_rate_hz": 2, "domain": 3}})"));
  EXPECT_EQ(s.dds.truth_rate_hz, 2.0);
  EXPECT_EQ(s.dds.domain.value(), 3);
}

TEST(GroScenario, BadInputThrowsWithTheKeyPath) {
  EXPECT_NE(error_of(json::parse(R"({"orbit": {"altitude_kmm": 450}})")).find("'altitude_kmm' in orbit"),
            std::string::npos);
  EXPECT_NE(error_of(json::parse(R"({"duraton_s": 5})")).find("'duraton_s'"), std::string::npos);
  EXPECT_NE(error_of(json::parse(R"({"orbit": {"altitude_km": "450"}})")).find("orbit.altitude_km"), std::string::npos);
  EXPECT_NE(error_of(json::parse(R"({"sim": {"inertia_kgm2": [1, 2, 3, 4, 5]}})")).find("sim.inertia_kgm2"),
            std::string::npos);
  EXPECT_NE(error_of(json::parse(R"({"sim": {"torques": {"aero": 1}}})")).find("sim.torques.aero"), std::string::npos);
  EXPECT_NE(error_of(json::parse(R"({"attitude": {"mode": "prescribed"}, "prescribed": [{"type": "hold"},
                                     {"type": "spin"}]})")).find("prescribed[1].type"),
            std::string::npos);
  EXPECT_NE(error_of(json::parse(R"({"faults": [{"t_s": 1, "device": "IRU1"}]})")).find("faults[0]"), std::string::npos);
  EXPECT_NE(error_of(json::parse(R"({"ground": [{"t_s": 1, "cmd": "TAM2"}]})")).find("ground[0]"), std::string::npos);
  EXPECT_NE(error_of(json::parse(R"({"ground": [{"frames": [{"id": 80, "data": ["x"]}]}]})")).find("ground[0].frames[0]"),
            std::string::npos);
  EXPECT_NE(error_of(json::parse(R"({"nodes": ["ACE"]})")).find("nodes"), std::string::npos);
  EXPECT_NE(error_of(json::parse(R"({"spacecraft": "hessi"})")).find("spacecraft"), std::string::npos);
  EXPECT_NE(error_of(json::parse(R"({"attitude": {"initial": {"q_ib": [0, 0, 0, 0]}}})")).find("attitude.initial.q_ib"),
            std::string::npos);
  EXPECT_NE(error_of(json::parse(R"({"tick_us": 0})")).find("tick_us"), std::string::npos);
}

}  // namespace
