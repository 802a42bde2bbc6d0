// GRO simulator on the bus (sim/gro/gro_sim.hpp): frame plan, counts under a prescribed attitude, command latching,
// drive-source selection, momentum conservation through the assembled simulator, scheduled faults.
// Seed 000 Sec 4.1, Sec 2.2.6; digest I sec 2.2 (frame rates) and sec 3.2 (source selection); decisions D-048,
// D-049. Expected values are hand calculations written out below (rates, LSBs, friction and torque constants of
// the seed and gro.dbc), or conservation laws.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <set>
#include <stdexcept>
#include <vector>

#include "gro/gro_sim.hpp"
#include "gro_icd.h"

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;
constexpr uint64_t kTick = 128000;  // us (digest I)
constexpr double kTickS = 0.128;

sim::GroSimConfig quiet_config() {
  sim::GroSimConfig c;
  c.seed = 7;
  c.sensor_noise = false;
  c.unit_errors = false;
  return c;
}

sim::GroSimConfig torque_free_dynamics() {
  sim::GroSimConfig c = quiet_config();
  c.mode = sim::GroAttitudeMode::kDynamics;
  c.torques = sim::GroTorqueSwitches{false, false, false, false, false, false};
  return c;
}

struct Stepper {
  sim::GroSim& s;
  uint64_t k = 0;
  std::vector<sim::CanFrame> frames;
  /// Sensor frames of tick k, then the given command frames, then propagate to t_{k+1}.
  void tick(const std::vector<sim::CanFrame>& cmds = {}) {
    frames.clear();
    s.sensor_frames(k * kTick, frames);
    for (const auto& f : cmds) s.on_frame(f, k * kTick);
    s.propagate(k * kTick, (k + 1) * kTick);
    ++k;
  }
  const sim::CanFrame* find(uint32_t id) const {
    for (const auto& f : frames)
      if (f.id == id) return &f;
    return nullptr;
  }
};

sim::CanFrame rw_frame(uint32_t id, int16_t c1, int16_t c2 = 0, int16_t c3 = 0, int16_t c4 = 0) {
  gro_icd_obc_rw_t m{};
  m.rw1_cmd = c1;
  m.rw2_cmd = c2;
  m.rw3_cmd = c3;
  m.rw4_cmd = c4;
  sim::CanFrame f;
  f.id = id;
  f.dlc = uint8_t(gro_icd_obc_rw_pack(f.data, &m, 8));
  return f;
}

sim::CanFrame auth_frame(unsigned control) {
  gro_icd_ace_auth_t m{};
  m.control = uint8_t(control);
  m.slot = 1;
  sim::CanFrame f;
  f.id = GRO_ICD_ACE_AUTH_FRAME_ID;
  f.dlc = uint8_t(gro_icd_ace_auth_pack(f.data, &m, 8));
  return f;
}

// Hand values: seed Table 6-3 TEX = 0.0528 ft lbf, 1 ft lbf = 1.3558179 N m; viscous 5e-5 N m s/rad (D-052);
// gro.dbc 4.2256e-4 N m per count (flat torque-speed curve below 5000 rpm).
constexpr double kCoulomb = 0.0528 * 1.3558179;
constexpr double kViscous = 5e-5;
constexpr double kCountNm = 4.2256e-4;

}  // namespace

// GRO-4.1.3-R2, D-048 (digest I sec 2.2): SCLK, IRU_A, IRU_B, HGA_POS every tick; TACH, FSS, CSS, TAM1, TAM2,
// FHST1, FHST2, SA_POS on odd ticks; MTA_DPM on k = 1 (4); HW_STATUS on k = 1 (8); every frame 8 bytes.
TEST(GroSim, FramesOnTheirTicksWithTheirDlc) {
  sim::GroSimConfig c = quiet_config();
  c.mode = sim::GroAttitudeMode::kPrescribed;
  sim::GroSim s(c);
  Stepper st{s};
  const std::set<uint32_t> every = {GRO_ICD_SCLK_FRAME_ID, GRO_ICD_IRU_A_FRAME_ID, GRO_ICD_IRU_B_FRAME_ID,
                                    GRO_ICD_HGA_POS_FRAME_ID};
  const std::set<uint32_t> odd = {GRO_ICD_TACH_FRAME_ID,  GRO_ICD_FSS_FRAME_ID,   GRO_ICD_CSS_FRAME_ID,
                                  GRO_ICD_TAM1_FRAME_ID,  GRO_ICD_TAM2_FRAME_ID,  GRO_ICD_FHST1_FRAME_ID,
                                  GRO_ICD_FHST2_FRAME_ID, GRO_ICD_SA_POS_FRAME_ID};
  for (uint64_t k = 0; k < 24; ++k) {
    st.tick();
    std::set<uint32_t> want = every;
    if (k % 2 == 1) want.insert(odd.begin(), odd.end());
    if (k % 4 == 1) want.insert(GRO_ICD_MTA_DPM_FRAME_ID);
    if (k % 8 == 1) want.insert(GRO_ICD_HW_STATUS_FRAME_ID);
    std::set<uint32_t> got;
    uint32_t last = 0;
    for (const auto& f : st.frames) {
      EXPECT_TRUE(got.insert(f.id).second) << "frame " << f.id << " twice in tick " << k;
      EXPECT_EQ(f.dlc, 8) << "frame " << f.id;
      EXPECT_GE(f.id, last) << "arbitration order";
      last = f.id;
    }
    EXPECT_EQ(got, want) << "tick " << k;
  }
}

// GRO-4.2.4.1-R2, GRO-4.2.4.5-R1, GRO-2.2.1-R1: an inertial hold (zero rate) with noise and unit errors off gives
// constant IRU counters, and a held 600-rpm wheel advances its tach by 600 rpm * 60 counts/rev / 60 s = 600
// counts/s, i.e. floor(153.6 (m + 1)) mod 4096 at odd sample m (first sample counts one 256-ms period).
TEST(GroSim, ZeroRateHoldGivesConstantIruAndTachAtWheelSpeed) {
  sim::GroSimConfig c = quiet_config();
  c.mode = sim::GroAttitudeMode::kPrescribed;
  c.wheels_held = true;
  const Eigen::Vector4d Iw = c.wheel_inertia_kgm2;  // the truth wheels' (D-133), not the seed's nominal I_rw
  c.wheel_momentum0_Nms = Eigen::Vector4d(Iw[0] * 600.0 * kPi / 30.0, -Iw[1] * 300.0 * kPi / 30.0, 0.0, 0.0);
  sim::GroSim s(c);
  Stepper st{s};
  int m = 0;
  for (uint64_t k = 0; k < 64; ++k) {
    st.tick();
    const sim::CanFrame* a = st.find(GRO_ICD_IRU_A_FRAME_ID);
    const sim::CanFrame* b = st.find(GRO_ICD_IRU_B_FRAME_ID);
    ASSERT_TRUE(a && b);
    gro_icd_iru_a_t ia{};
    gro_icd_iru_b_t ib{};
    ASSERT_EQ(gro_icd_iru_a_unpack(&ia, a->data, a->dlc), 0);
    ASSERT_EQ(gro_icd_iru_b_unpack(&ib, b->data, b->dlc), 0);
    EXPECT_EQ(ia.iru_ch1, 0);
    EXPECT_EQ(ia.iru_ch2, 0);
    EXPECT_EQ(ia.iru_ch3, 0);
    EXPECT_EQ(ia.iru_ch4, 0);
    EXPECT_EQ(ib.iru_ch5, 0);
    EXPECT_EQ(ib.iru_ch6, 0);
    EXPECT_EQ(ib.iru_valid, 1);
    EXPECT_EQ(ib.iru_seq, k & 0xFF);
    if (k % 2 == 1) {
      const sim::CanFrame* t = st.find(GRO_ICD_TACH_FRAME_ID);
      ASSERT_TRUE(t);
      gro_icd_tach_t tm{};
      ASSERT_EQ(gro_icd_tach_unpack(&tm, t->data, t->dlc), 0);
      const long n1 = long(std::floor(153.6 * (m + 1) + 1e-6)) % 4096;
      const long n2 = ((-long(std::ceil(76.8 * (m + 1) - 1e-6))) % 4096 + 4096) % 4096;  // -300 rpm, floor of -x
      EXPECT_EQ(tm.tach1_count, n1) << "sample " << m;
      EXPECT_EQ(tm.tach2_count, n2) << "sample " << m;
      EXPECT_EQ(tm.tach3_count, 0);
      EXPECT_EQ(tm.tach1_rwon, 1);
      ++m;
    }
  }
}

// GRO-2.2.6-R1, GRO-4.2.4.1-R3: a constant-rate eigen-axis slew about +Z_B at 0.1 deg/s for 100 s turns the body by
// 10 deg (q = q0 (x) (cos 5 deg, 0, 0, sin 5 deg)); the Z channels count 10 deg / 0.8" = 45000 high-range counts,
// the X, Y channels nothing. A smooth slew of peak rate r over T turns r T / 2.
TEST(GroSim, PrescribedSlewTurnsTheBodyAndTheIruCountsIt) {
  sim::GroSimConfig c = quiet_config();
  c.mode = sim::GroAttitudeMode::kPrescribed;
  c.q_ib0 = Eigen::Quaterniond(Eigen::AngleAxisd(0.3, Eigen::Vector3d(1, 2, 3).normalized()));
  sim::AttitudeSegment hold;
  hold.duration_s = 16.0;
  sim::AttitudeSegment slew;
  slew.kind = sim::AttitudeSegment::Kind::kSlew;
  slew.axis_b = Eigen::Vector3d::UnitZ();
  slew.rate_rad_s = 0.1 * kDeg;
  slew.duration_s = 100.0;
  c.prescribed = {hold, slew, hold};
  sim::GroSim s(c);
  Stepper st{s};
  auto counts = [&](uint16_t& z) {
    gro_icd_iru_b_t ib{};
    const sim::CanFrame* b = st.find(GRO_ICD_IRU_B_FRAME_ID);
    ASSERT_TRUE(b);
    ASSERT_EQ(gro_icd_iru_b_unpack(&ib, b->data, b->dlc), 0);
    z = ib.iru_ch5;
  };
  st.tick();
  uint16_t z0 = 0, z1 = 0;
  counts(z0);
  const uint64_t n = uint64_t(std::llround((16.0 + 100.0 + 16.0) / kTickS)) + 1;
  while (st.k < n) st.tick();
  counts(z1);
  EXPECT_NEAR(double(uint16_t(z1 - z0)), 45000.0, 1.0);
  const Eigen::Quaterniond want = c.q_ib0 * Eigen::Quaterniond(std::cos(5 * kDeg), 0, 0, std::sin(5 * kDeg));
  EXPECT_LT(s.attitude().angularDistance(want), 1e-9);
  EXPECT_NEAR(s.body_rate().norm(), 0.0, 1e-15);

  sim::AttitudeSegment smooth = slew;
  smooth.smooth = true;
  const sim::PrescribedAttitude p(Eigen::Quaterniond::Identity(), {smooth});
  EXPECT_NEAR(p.angle(0), 0.1 * kDeg * 100.0 / 2.0, 1e-15);
  EXPECT_NEAR(p.at(50.0).omega_b.z(), 0.1 * kDeg, 1e-15);  // peak at mid-slew
  EXPECT_NEAR(p.at(100.0).q_ib.angularDistance(Eigen::Quaterniond(Eigen::AngleAxisd(5 * kDeg, Eigen::Vector3d::UnitZ()))),
              0.0, 1e-12);
}

// GRO-4-R1, GRO-4-R2, GRO-4.1.2-R4, GRO-4.2.5.1-R1, GRO-4.2.1.5-R6: a wheel command received during tick k acts from
// the propagate of tick k (zero-order hold over the tick), not before. Wheel 1 at 100 rad/s: before the command
// dL1/dt = -(N_coul + f_v s) = -(0.071587 + 0.005) N m; with 1000 counts, +0.42256 N m more.
TEST(GroSim, WheelCommandActsFromTheNextPropagate) {
  sim::GroSimConfig c = torque_free_dynamics();
  const Eigen::Vector4d Iw = c.wheel_inertia_kgm2;  // the truth wheels' (D-133)
  c.wheel_momentum0_Nms = Eigen::Vector4d(Iw[0] * 100.0, 0.0, 0.0, 0.0);
  sim::GroSim s(c);
  Stepper st{s};
  const double L0 = s.wheel_momenta()[0];
  st.tick();
  const double L1 = s.wheel_momenta()[0];
  EXPECT_NEAR((L1 - L0) / kTickS, -(kCoulomb + kViscous * 100.0), 2e-5);
  // the frame is held until the next propagate: the torque in force is unchanged
  s.sensor_frames(st.k * kTick, st.frames);
  s.on_frame(rw_frame(GRO_ICD_OBC_RW_FRAME_ID, 1000), st.k * kTick);
  EXPECT_NEAR(s.wheel_torques()[0], -(kCoulomb + kViscous * s.wheel_speeds_relative()[0]), 1e-9);
  s.propagate(st.k * kTick, (st.k + 1) * kTick);
  ++st.k;
  const double L2 = s.wheel_momenta()[0];
  EXPECT_NEAR((L2 - L1) / kTickS, 1000 * kCountNm - kCoulomb - kViscous * 100.0, 2e-5);
  // the command is held (no new frame): the same torque over the next tick
  st.tick();
  EXPECT_NEAR((s.wheel_momenta()[0] - L2) / kTickS, 1000 * kCountNm - kCoulomb - kViscous * 100.0, 2e-5);
  EXPECT_EQ(s.frame_counters().applied, 1u);
}

// Digest I sec 3.2 / D-048: ACE_AUTH.CONTROL = 1 gives the wheels to the ACE: an OBC_RW of the same tick is ignored
// (counted), the ACE_RW applied; after 3 ticks without ACE_AUTH the hardware default (OBC) returns and the held ACE
// command is zeroed at the change.
TEST(GroSim, AceAuthControlSelectsTheWheelSource) {
  sim::GroSimConfig c = torque_free_dynamics();
  const Eigen::Vector4d Iw = c.wheel_inertia_kgm2;  // the truth wheels' (D-133)
  c.wheel_momentum0_Nms = Eigen::Vector4d(Iw[0] * 100.0, Iw[1] * 100.0, 0.0, 0.0);
  sim::GroSim s(c);
  Stepper st{s};
  const double fr = kCoulomb + kViscous * 100.0;
  double L0 = s.wheel_momenta()[0], M0 = s.wheel_momenta()[1];
  st.tick({auth_frame(1), rw_frame(GRO_ICD_OBC_RW_FRAME_ID, 1000), rw_frame(GRO_ICD_ACE_RW_FRAME_ID, 0, -500)});
  EXPECT_EQ(s.ace_control(), 1u);
  EXPECT_EQ(s.drive_sources().rwea, sim::GroDriveSource::kAce);
  EXPECT_NEAR((s.wheel_momenta()[0] - L0) / kTickS, -fr, 2e-5);                 // OBC ignored: friction only
  EXPECT_NEAR((s.wheel_momenta()[1] - M0) / kTickS, -500 * kCountNm - fr, 2e-5);  // ACE applied
  EXPECT_EQ(s.frame_counters().ignored, 1u);
  // silent ticks 1 and 2: CONTROL stays 1, OBC_RW still ignored
  for (int i = 0; i < 2; ++i) {
    L0 = s.wheel_momenta()[0];
    st.tick({rw_frame(GRO_ICD_OBC_RW_FRAME_ID, 1000)});
    EXPECT_EQ(s.ace_control(), 1u);
    EXPECT_LT((s.wheel_momenta()[0] - L0) / kTickS, -fr + 1e-3);
  }
  EXPECT_EQ(s.frame_counters().ignored, 3u);
  // third silent tick: OBC owns again; the ACE's -500 is zeroed, the OBC's 1000 applies
  L0 = s.wheel_momenta()[0];
  M0 = s.wheel_momenta()[1];
  st.tick({rw_frame(GRO_ICD_OBC_RW_FRAME_ID, 1000)});
  EXPECT_EQ(s.ace_control(), 0u);
  EXPECT_EQ(s.drive_sources().rwea, sim::GroDriveSource::kObc);
  EXPECT_NEAR((s.wheel_momenta()[0] - L0) / kTickS, 1000 * kCountNm - fr, 2e-4);
  const double s2 = s.wheel_speeds_relative()[1];
  EXPECT_NEAR((s.wheel_momenta()[1] - M0) / kTickS, -(kCoulomb + kViscous * s2), 2e-4);
}

// Bad frames are counted, never fatal (wrong DLC; an id the ICD does not define in the command band; a sensor id).
TEST(GroSim, BadFramesAreCounted) {
  sim::GroSim s(torque_free_dynamics());
  sim::CanFrame f = rw_frame(GRO_ICD_OBC_RW_FRAME_ID, 10);
  f.dlc = 6;
  s.on_frame(f, 0);
  sim::CanFrame u;
  u.id = 0x05A;
  u.dlc = 8;
  s.on_frame(u, 0);
  u.id = GRO_ICD_IRU_A_FRAME_ID;
  s.on_frame(u, 0);
  u.id = 0x3E0;  // node telemetry: not for the simulator, not bad
  s.on_frame(u, 0);
  EXPECT_NO_THROW(s.propagate(0, kTick));
  EXPECT_EQ(s.frame_counters().bad, 3u);
  EXPECT_EQ(s.frame_counters().foreign, 1u);
  EXPECT_EQ(s.frame_counters().applied, 0u);
  EXPECT_EQ(s.rwa().commanded_counts()[0], 0);
}

// The simulation time moves only with the state (issue 12): sensor frames are sampled at the state's time, and a
// propagate() starts where the last one ended. A caller that asks for frames at another time, or propagates from
// another time, gets std::logic_error and the simulator is left as it was (before the fix, sensor_frames() moved
// t_s_ to the requested time without integrating, so the frames and the next propagate() used a state of another
// time). The lockstep order (sensor_frames(t_k), propagate(t_k, t_k+1)) never trips it.
TEST(GroSim, TimeMovesOnlyWithTheState) {
  sim::GroSim s(torque_free_dynamics());
  Stepper st{s};
  for (int i = 0; i < 4; ++i) EXPECT_NO_THROW(st.tick());  // the lockstep order
  const double t = s.time_s();
  EXPECT_DOUBLE_EQ(t, 4 * kTickS);
  const Eigen::Quaterniond q = s.attitude();
  std::vector<sim::CanFrame> out;
  // frames one tick ahead of the state (no propagate in between): refused
  EXPECT_THROW(s.sensor_frames(5 * kTick, out), std::logic_error);
  // and behind it (a rewind)
  EXPECT_THROW(s.sensor_frames(3 * kTick, out), std::logic_error);
  // a propagate that skips a tick (t0 != the state's time) or restarts behind it: refused
  EXPECT_THROW(s.propagate(5 * kTick, 6 * kTick), std::logic_error);
  EXPECT_THROW(s.propagate(3 * kTick, 4 * kTick), std::logic_error);
  EXPECT_TRUE(out.empty());
  EXPECT_EQ(s.time_s(), t);  // unchanged by the refused calls
  EXPECT_EQ(s.attitude().coeffs(), q.coeffs());
  // at the state's time both work, and the run goes on
  EXPECT_NO_THROW(s.sensor_frames(4 * kTick, out));
  EXPECT_FALSE(out.empty());
  EXPECT_NO_THROW(s.propagate(4 * kTick, 5 * kTick));
  EXPECT_DOUBLE_EQ(s.time_s(), 5 * kTickS);
}

// The SA and HGA drives' advance() throws for dt <= 0; the only caller, propagate() (step_drives(t1 - t0)), refuses
// t1_us <= t0_us (std::invalid_argument) and, for times so large that two microsecond counts round to the same double
// second (beyond ~4.5e9 s), dt == 0 (std::logic_error), before any drive is stepped.
TEST(GroSim, PropagateNeverStepsTheDrivesWithZeroDt) {
  sim::GroSim s(torque_free_dynamics());
  EXPECT_THROW(s.propagate(0, 0), std::invalid_argument);
  const uint64_t big = uint64_t(1) << 60;  // 2^60 us: 2^60 + 1 converts to the same double
  ASSERT_EQ(double(big + 1) / 1e6, double(big) / 1e6);
  EXPECT_THROW(s.propagate(big, big + 1), std::logic_error);
  EXPECT_EQ(s.time_s(), 0.0);
  Stepper st{s};
  EXPECT_NO_THROW(st.tick());
}

// GRO-4.2.1.6-R3, GRO-4.1.1-R6, GRO-4.2.1.6-R4: with every external torque off, the total angular momentum in
// inertial axes is constant (L_T' = L_T x w in body) while the body tumbles and friction (internal) slows the
// wheels, one of them to rest: |H(600 s) - H(0)| / |H(0)| < 1e-9.
TEST(GroSim, TorqueFreeDynamicsConserveMomentum) {
  sim::GroSimConfig c = torque_free_dynamics();
  c.omega_b0 = Eigen::Vector3d(0.002, -0.003, 0.0015);
  c.wheel_momentum0_Nms = Eigen::Vector4d(30.0, -12.0, 4.0, 0.0);
  c.q_ib0 = Eigen::Quaterniond(Eigen::AngleAxisd(1.0, Eigen::Vector3d(0.3, -0.5, 0.8).normalized()));
  sim::GroSim s(c);
  const Eigen::Vector3d H0 = s.momentum_inertial();
  const double w3_0 = s.wheel_speeds_relative()[2];
  const uint64_t n = uint64_t(std::ceil(600.0 / kTickS));
  for (uint64_t k = 0; k < n; ++k) s.propagate(k * kTick, (k + 1) * kTick);
  const Eigen::Vector3d H1 = s.momentum_inertial();
  EXPECT_LT((H1 - H0).norm() / H0.norm(), 1e-9) << "H0 " << H0.transpose() << " H1 " << H1.transpose();
  EXPECT_GT(w3_0, 4.0);
  // stopped by friction (4.7 rad/s at 0.084 rad/s^2: ~56 s); a wheel held at rest keeps L_mw, so its speed
  // relative to the body follows -w_3 . w_B (a few mrad/s here)
  EXPECT_LT(std::abs(s.wheel_speeds_relative()[2]), 0.05);
  EXPECT_GT(s.body_rate().norm(), 1e-3);  // the body really moved
  EXPECT_EQ(s.integrator_counters().halvings_refused, 0u);
  // no wall-clock assertion here (shared machine): the propagation speed is a figure of `./pil bench`
  // (gro-sim-orbit sim/wall and its integrator share)
}

// DESIGN sec 6 (faults scheduled in simulation time): FSS head 1 dead from t = 1.28 s: the frames before report the
// Sun (present, counts), from the first FSS frame at or after t the head reads 0 with presence 0; head 2 is
// unaffected. TACH2 stuck from the same time: its count stops changing while TACH1 keeps counting.
TEST(GroSim, ScheduledFaultChangesTheFrameFromItsTime) {
  sim::GroSimConfig c = quiet_config();
  c.mode = sim::GroAttitudeMode::kPrescribed;
  c.wheels_held = true;
  c.wheel_momentum0_Nms = Eigen::Vector4d(50.0, 50.0, 0.0, 0.0);
  Eigen::Vector3d sun_i;
  {
    sim::GroSim probe(c);  // identity attitude: body = GCI
    sun_i = probe.sun_body();
  }
  // FSS1 boresight (App. A.9.1): 60 deg from +X_B toward +Z_B
  c.q_ib0 = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d(std::cos(60 * kDeg), 0, std::sin(60 * kDeg)), sun_i);
  sim::GroSim s(c);
  ASSERT_FALSE(s.in_shadow());
  s.schedule_fault(10 * kTick, "FSS1", "dead");
  s.schedule_fault(10 * kTick, "TACH2", "stuck");
  EXPECT_THROW(s.schedule_fault(0, "FSS3", "dead"), std::invalid_argument);
  EXPECT_THROW(s.schedule_fault(0, "IRU1", "melted"), std::invalid_argument);
  Stepper st{s};
  uint16_t tach2_at_fault = 0, tach1_prev = 0;
  for (uint64_t k = 0; k < 24; ++k) {
    st.tick();
    if (k % 2 == 0) continue;
    gro_icd_fss_t fm{};
    const sim::CanFrame* f = st.find(GRO_ICD_FSS_FRAME_ID);
    ASSERT_TRUE(f);
    ASSERT_EQ(gro_icd_fss_unpack(&fm, f->data, f->dlc), 0);
    gro_icd_tach_t tm{};
    const sim::CanFrame* t = st.find(GRO_ICD_TACH_FRAME_ID);
    ASSERT_TRUE(t);
    ASSERT_EQ(gro_icd_tach_unpack(&tm, t->data, t->dlc), 0);
    EXPECT_EQ(fm.fss_h2_prs, 0) << "the Sun is 62 deg off head 2";
    if (k < 10) {
      EXPECT_EQ(fm.fss_h1_prs, 1) << "tick " << k;
      // boresight: alpha = beta = 0, tan 0 = -0.62487 + 7.628e-5 N -> N = 8191.9 -> 8192
      EXPECT_NEAR(fm.fss_h1_alpha, 8192, 1);
      EXPECT_NEAR(fm.fss_h1_beta, 8192, 1);
      tach2_at_fault = tm.tach2_count;
    } else {
      EXPECT_EQ(fm.fss_h1_prs, 0) << "tick " << k;
      EXPECT_EQ(fm.fss_h1_alpha, 0);
      EXPECT_EQ(fm.fss_h1_beta, 0);
      EXPECT_EQ(tm.tach2_count, tach2_at_fault) << "tick " << k;
      EXPECT_NE(tm.tach1_count, tach1_prev);
    }
    tach1_prev = tm.tach1_count;
  }
}

// ============================================================================================ internal motion (H5)
// Seed 000 Sec 2.2.4 (2-16..2-23), Sec 4.2.1.6 (L_INT = L_mw + L_SA + L_HGA), gro_internal.hpp conventions; the
// expected inertia is the parallel-axis sum (2-19, 2-20) done here from the part data of gro_default_internal_config()
// and the drive angles decoded from the bus (SA_POS: 2 pi / 16384 rad per step; HGA_POS: 2^-13 rad per step,
// gro.dbc), without the main body: I_origin(q) = I_origin(ref) + sum over moving parts [I_j,origin(q) - I_j,origin(ref)],
// I_j,origin = R_j J_j R_j^T + m_j (|r_j|^2 I - r_j r_j^T), CM(q) = CM_ref + sum m_j (r_j(q) - r_j(ref)) / M,
// I_T(q) = I_origin(q) - M (|CM|^2 I - CM CM^T).

namespace {

constexpr double kSaStep = 2.0 * kPi / 16384.0;  // gro.dbc SA_POS
constexpr double kHgaStep = 1.0 / 8192.0;        // gro.dbc HGA_POS

sim::CanFrame sa_frame(int target1, int target2, unsigned per_code = 0, unsigned mode1 = 3, unsigned mode2 = 3) {
  gro_icd_obc_sa_t m{};
  m.sa1_mode = uint8_t(mode1);
  m.sa2_mode = uint8_t(mode2);
  m.sa1_per_code = uint8_t(per_code);
  m.sa2_per_code = uint8_t(per_code);
  m.sa1_on = 1;
  m.sa2_on = 1;
  m.sa1_target = int16_t(target1);
  m.sa2_target = int16_t(target2);
  sim::CanFrame f;
  f.id = GRO_ICD_OBC_SA_FRAME_ID;
  f.dlc = uint8_t(gro_icd_obc_sa_pack(f.data, &m, 8));
  return f;
}

sim::CanFrame hga_frame(int az_steps, int el_steps) {
  gro_icd_obc_hga_t m{};
  m.anaz = int16_t(az_steps);
  m.anel = int16_t(el_steps);
  m.cmdant = 1;
  sim::CanFrame f;
  f.id = GRO_ICD_OBC_HGA_FRAME_ID;
  f.dlc = uint8_t(gro_icd_obc_hga_pack(f.data, &m, 8));
  return f;
}

struct PartPose {
  double m;
  Eigen::Matrix3d R;
  Eigen::Vector3d r;  // CM, S/C coordinates
  Eigen::Matrix3d J;  // reference inertia about own CM
  Eigen::Vector3d hinge;
};

Eigen::Matrix3d point_mass(double m, const Eigen::Vector3d& d) {
  return m * (d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose());
}

/// The four moving parts at SA angles w1, w2 and HGA az, el (boom at its default angle), as gro_internal.hpp
/// documents them: arrays about -Y_B through their hinges; boom about -Y_B through the root; dish R_boom R_g about
/// the gimbal centre, R_g = A Rz(-a) Ry(-e) A^T with A = [X_A Y_A Z_A] at boom angle 0 = (-X_B, +Y_B, -Z_B).
std::vector<PartPose> moving_parts(const sim::GroInternalConfig& c, double w1, double w2, double az, double el) {
  std::vector<PartPose> p;
  const Eigen::Vector3d ay = -Eigen::Vector3d::UnitY();
  for (int i = 0; i < 2; ++i) {
    const auto& sa = c.solar_array[std::size_t(i)];
    const Eigen::Vector3d h = c.sa_hinge_sc_m[std::size_t(i)];
    const Eigen::Matrix3d R = Eigen::AngleAxisd(i == 0 ? w1 : w2, ay).toRotationMatrix();
    p.push_back({sa.mass_kg, R, h + R * (sa.cm_ref_sc_m - h), sa.inertia_ref_b, h});
  }
  const Eigen::Vector3d h = c.hga_root_sc_m;
  const Eigen::Matrix3d Rb = Eigen::AngleAxisd(c.reference_joints.hga_boom_rad, ay).toRotationMatrix();
  p.push_back({c.hga_boom.mass_kg, Rb, h + Rb * (c.hga_boom.cm_ref_sc_m - h), c.hga_boom.inertia_ref_b, h});
  Eigen::Matrix3d A;
  A.col(0) = -Eigen::Vector3d::UnitX();
  A.col(1) = Eigen::Vector3d::UnitY();
  A.col(2) = -Eigen::Vector3d::UnitZ();
  const Eigen::Matrix3d G = (Eigen::AngleAxisd(-az, Eigen::Vector3d::UnitZ()) *
                             Eigen::AngleAxisd(-el, Eigen::Vector3d::UnitY())).toRotationMatrix();
  const Eigen::Matrix3d Rd = Rb * (A * G * A.transpose());
  const Eigen::Vector3d g0 = c.hga_gimbal_ref_sc_m;
  const Eigen::Vector3d pg = h + Rb * (g0 - h);
  p.push_back({c.hga_dish.mass_kg, Rd, pg + Rd * (c.hga_dish.cm_ref_sc_m - g0), c.hga_dish.inertia_ref_b, pg});
  return p;
}

/// I_T and CM at the given angles from the reference totals (Table P-1, CM at the origin) by parallel axes.
void parallel_axis_sum(double w1, double w2, double az, double el, Eigen::Matrix3d& I, Eigen::Vector3d& cm) {
  const sim::GroInternalConfig c = sim::gro_default_internal_config();
  const double M = c.total_mass_kg;
  const auto ref = moving_parts(c, 0.0, 0.0, 0.0, 0.0);
  const auto now = moving_parts(c, w1, w2, az, el);
  Eigen::Matrix3d Io = sim::gro_table_p1_inertia() + point_mass(M, c.cm_ref_sc_m);
  cm = c.cm_ref_sc_m;
  for (std::size_t j = 0; j < ref.size(); ++j) {
    Io += now[j].R * now[j].J * now[j].R.transpose() + point_mass(now[j].m, now[j].r);
    Io -= ref[j].R * ref[j].J * ref[j].R.transpose() + point_mass(ref[j].m, ref[j].r);
    cm += now[j].m * (now[j].r - ref[j].r) / M;
  }
  I = Io - point_mass(M, cm);
}

sim::GroSimConfig internal_config() {
  sim::GroSimConfig c = torque_free_dynamics();
  c.internal_motion = true;
  return c;
}

/// SA and HGA angles decoded from the last SA_POS / HGA_POS frames.
struct BusAngles {
  double w1 = 0, w2 = 0, az = 0, el = 0;
};
void decode_angles(const Stepper& st, BusAngles& a) {
  if (const sim::CanFrame* f = st.find(GRO_ICD_SA_POS_FRAME_ID)) {
    gro_icd_sa_pos_t m{};
    ASSERT_EQ(gro_icd_sa_pos_unpack(&m, f->data, f->dlc), 0);
    a.w1 = m.sa1_pos * kSaStep;
    a.w2 = m.sa2_pos * kSaStep;
  }
  if (const sim::CanFrame* f = st.find(GRO_ICD_HGA_POS_FRAME_ID)) {
    gro_icd_hga_pos_t m{};
    ASSERT_EQ(gro_icd_hga_pos_unpack(&m, f->data, f->dlc), 0);
    a.az = m.azres * kHgaStep;
    a.el = m.elres * kHgaStep;
  }
}

}  // namespace

// GRO-2.2.4-R1, GRO-2.1.1-R11, GRO-2.1.1-R12 (I_T and CM from the moving parts, 2-16..2-20): after the arrays and
// the HGA gimbals have moved (SA1 +1000 steps = 21.97 deg, SA2 -600 steps, HGA az +2000, el -3000 steps), the inertia
// the dynamics use equals the parallel-axis sum at the angles read from the bus, to 1e-6 kg m^2 (round-off of
// 1e5-sized sums), and differs from Table P-1 by more than 5 kg m^2 (a wing's plate term alone: 60 kg (3.36 m)^2 / 12
// sin^2(21.97 deg) = 7.9 kg m^2 on Ixx / Izz), so the check is not trivial.
TEST(GroSimInternal, InertiaAndCmEqualTheParallelAxisSumAtTheDriveAngles) {
  sim::GroSim s(internal_config());
  Stepper st{s};
  EXPECT_LT((s.inertia_b() - sim::gro_table_p1_inertia()).norm(), 1e-8);  // reference configuration = Table P-1
  st.tick({sa_frame(1000, -600), hga_frame(400, -600)});
  for (int i = 0; i < 4; ++i) st.tick({hga_frame(400, -600)});
  while (st.k < 60) st.tick();
  st.tick();  // even tick k = 60: HGA_POS only
  BusAngles a;
  decode_angles(st, a);
  st.tick();  // odd: SA_POS too
  decode_angles(st, a);
  EXPECT_NEAR(a.w1, 1000 * kSaStep, 1e-12);
  EXPECT_NEAR(a.w2, -600 * kSaStep, 1e-12);
  EXPECT_NEAR(a.az, 2000 * kHgaStep, 1e-12);
  EXPECT_NEAR(a.el, -3000 * kHgaStep, 1e-12);
  // sample at the time of the last sensor frames: the state is at t_k, angles at t_k
  Eigen::Matrix3d I;
  Eigen::Vector3d cm;
  parallel_axis_sum(a.w1, a.w2, a.az, a.el, I, cm);
  const Eigen::Matrix3d Isim = s.inertia_b();
  EXPECT_LT((Isim - I).cwiseAbs().maxCoeff(), 1e-6) << "sim\n" << Isim << "\ntest\n" << I;
  EXPECT_LT((s.cm_sc() - cm).norm(), 1e-12);
  EXPECT_GT((Isim - sim::gro_table_p1_inertia()).cwiseAbs().maxCoeff(), 5.0);
  EXPECT_GT(cm.norm(), 1e-4);  // the dish moved the CM
  EXPECT_NEAR(s.internal_momentum_b().norm(), 0.0, 1e-15);  // everything at rest again
}

// GRO-4.2.1.6-R5 (L_INT includes L_SA and L_HGA), GRO-2.1.1-R4, GRO-2.2.4-R1 (2-23): zero total momentum (body at rest,
// wheels held at 0) while SA1 slews at 32 steps per 128 ms (period code 0: 4 ms per step), i.e.
// w_rel = -Y_B 32 (2 pi/16384) / 0.128 = 0.09587 rad/s. The array's CM lies on its drive axis (v = 0), so
// L_SA1 = R J R^T w_rel (2-23), and I_T w_B + L_SA1 = 0 gives the body's counter-rotation w_B = -I_T^-1 L_SA1, about
// 56.4 kg m^2 * 0.0959 / 82440 = 6.6e-5 rad/s about +Y_B (the plate's Iyy = m b^2 / 12).
TEST(GroSimInternal, BodyCounterRotatesAgainstASlewingArray) {
  sim::GroSimConfig c = internal_config();
  c.wheels_held = true;
  sim::GroSim s(c);
  Stepper st{s};
  st.tick({sa_frame(1500, 0)});
  for (int i = 0; i < 9; ++i) st.tick();
  ASSERT_EQ(s.joint_state().sa1_rad, 320 * kSaStep);
  const double w1 = 320 * kSaStep;
  const double rate = 32 * kSaStep / kTickS;
  Eigen::Matrix3d I;
  Eigen::Vector3d cm;
  parallel_axis_sum(w1, 0.0, 0.0, 0.0, I, cm);
  const sim::GroInternalConfig ic = sim::gro_default_internal_config();
  const Eigen::Matrix3d R = Eigen::AngleAxisd(w1, -Eigen::Vector3d::UnitY()).toRotationMatrix();
  const Eigen::Vector3d L = R * ic.solar_array[0].inertia_ref_b * R.transpose() * (-Eigen::Vector3d::UnitY() * rate);
  const Eigen::Vector3d w_expect = -I.ldlt().solve(L);
  EXPECT_NEAR(w_expect.y(), 60.0 * 3.36 * 3.36 / 12.0 * rate / 82440.0, 2e-7);  // the hand value above, to 0.3 %
  EXPECT_LT((s.body_rate() - w_expect).norm(), 1e-12 + 1e-9 * w_expect.norm())
      << s.body_rate().transpose() << " vs " << w_expect.transpose();
  EXPECT_LT((s.internal_momentum_b() - L).norm(), 1e-12);
  EXPECT_LT(s.momentum_inertial().norm(), 1e-12);
  // once the array stops, the body stops too (momentum zero again), turned by -(L/I) t about Y
  while (st.k < 80) st.tick();
  EXPECT_LT(s.body_rate().norm(), 1e-12);
}

// GRO-4.2.1.6-R3, GRO-4.1.1-R6 with internal motion: both arrays and the HGA gimbals slew (ANTCON steps every tick
// for 12.8 s) while the body tumbles and the wheels run down under friction (all internal); no external torque. The
// total momentum in inertial axes, computed here from the pieces - q_ib (I(angles) w_B + W L_mw + L_INT) with the
// parallel-axis I of the test - is conserved. Bound: the AMB error test accepts a step when every component's local
// error is below abs_tol + rel_tol |y| (1e-12 each); over N steps the L_T components drift at most
// N (1 + |H|) 1e-12 each and the attitude by N 2e-12 rad, which turns H by |H| N 2e-12; so
// |dH| <= sqrt(3) N (1 + |H|) 1e-12 + 2 N |H| 1e-12 (N from the integrator's counters; ~2e-6 N m s here).
TEST(GroSimInternal, SlewingArraysAndHgaConserveTotalMomentum) {
  sim::GroSimConfig c = internal_config();
  c.omega_b0 = Eigen::Vector3d(0.001, -0.002, 0.0005);
  c.wheel_momentum0_Nms = Eigen::Vector4d(20.0, -10.0, 5.0, 0.0);
  c.q_ib0 = Eigen::Quaterniond(Eigen::AngleAxisd(0.7, Eigen::Vector3d(1.0, -2.0, 0.5).normalized()));
  sim::GroSim s(c);
  Stepper st{s};
  const sim::GroDynamics dyn(sim::gro_table_p1_inertia());
  const Eigen::Matrix<double, 3, 4> W = dyn.wheel_matrix();
  auto H_test = [&](const BusAngles& a) {  // valid at rest (L_INT = 0)
    Eigen::Matrix3d I;
    Eigen::Vector3d cm;
    parallel_axis_sum(a.w1, a.w2, a.az, a.el, I, cm);
    return Eigen::Vector3d(s.attitude() * (I * s.body_rate() + W * s.wheel_momenta()));
  };
  const Eigen::Vector3d H0 = H_test(BusAngles{});
  EXPECT_LT((H0 - s.momentum_inertial()).norm(), 1e-12 * H0.norm());
  double worst = 0.0;
  for (uint64_t k = 0; k < 800; ++k) {
    std::vector<sim::CanFrame> cmd;
    if (k == 0) cmd.push_back(sa_frame(1200, 900));
    if (k < 100) cmd.push_back(hga_frame(60, -45));
    st.tick(cmd);
    worst = std::max(worst, (s.momentum_inertial() - H0).norm());
  }
  BusAngles a;
  decode_angles(st, a);  // k = 799 odd: SA_POS and HGA_POS
  EXPECT_NEAR(a.w1, 1200 * kSaStep, 1e-12);
  EXPECT_NEAR(a.w2, 900 * kSaStep, 1e-12);
  EXPECT_NEAR(a.az, 6000 * kHgaStep, 1e-12);
  st.tick();  // the state at the angles just decoded moved on one tick with everything at rest: same angles
  const double N = double(s.integrator_counters().steps);
  const double Hn = H0.norm();
  const double bound = std::sqrt(3.0) * N * (1.0 + Hn) * 1e-12 + 2.0 * N * Hn * 1e-12;
  const Eigen::Vector3d H1 = H_test(a);
  EXPECT_LT((H1 - H0).norm(), bound) << "N " << N << " H0 " << H0.transpose() << " H1 " << H1.transpose();
  EXPECT_LT(worst, bound);
  // the motion mattered: the body rate differs from a rigid run's (no commands reach it) by far more than the
  // bound, in momentum units I_T dw
  sim::GroSimConfig rigid = c;
  rigid.internal_motion = false;
  sim::GroSim r(rigid);
  for (uint64_t k = 0; k < 801; ++k) r.propagate(k * kTick, (k + 1) * kTick);
  EXPECT_GT((sim::gro_table_p1_inertia() * (r.body_rate() - s.body_rate())).norm(), 1000.0 * bound);
  std::printf("internal motion: N %.0f steps, |H| %.3f N m s, bound %.3g, worst %.3g, end %.3g, rigid-vs-moving %.3g\n",
              N, Hn, bound, worst, (H1 - H0).norm(),
              (sim::gro_table_p1_inertia() * (r.body_rate() - s.body_rate())).norm());
  EXPECT_EQ(s.integrator_counters().halvings_refused, 0u);
}

// Internal motion off (the default): the arrays move but the dynamics keep Table P-1 and no internal momentum.
TEST(GroSimInternal, OffKeepsTheRigidInertia) {
  sim::GroSim s(torque_free_dynamics());
  Stepper st{s};
  st.tick({sa_frame(500, 500)});
  while (st.k < 20) st.tick();
  EXPECT_EQ(s.inertia_b(), sim::gro_table_p1_inertia());
  EXPECT_EQ(s.internal_momentum_b().norm(), 0.0);
  EXPECT_EQ(s.internal_motion(), nullptr);
  EXPECT_EQ(s.body_rate().norm(), 0.0);
}

// Bad internal-motion inputs are rejected at construction (std::invalid_argument), never integrated.
TEST(GroSimInternal, BadPartDataThrows) {
  sim::GroSimConfig c = internal_config();
  c.internal.solar_array[0].mass_kg = std::nan("");
  EXPECT_THROW(sim::GroSim{c}, std::invalid_argument);
  c = internal_config();
  c.internal.hga_dish.mass_kg = -1.0;
  EXPECT_THROW(sim::GroSim{c}, std::invalid_argument);
  c = internal_config();
  c.inertia_b(0, 0) = 10.0;  // the derived main body would not be physical
  EXPECT_THROW(sim::GroSim{c}, std::invalid_argument);
}

// ============================================================================================ maneuver profiles (H5)
// GRO-2.2.6-R1 (eigen-axis maneuvers, 2-39/2-40), GRO-2.1.1-R7: the prescribed attitude through GroSim with
// GroManeuverPlan segments; expected values are the closed-form laws written out per test.

namespace {

sim::AttitudeSegment maneuver(const sim::GroManeuverSegment& m) {
  sim::AttitudeSegment s;
  s.kind = sim::AttitudeSegment::Kind::kManeuver;
  s.maneuver = m;
  return s;
}

sim::AttitudeSegment hold_for(double t) {
  sim::AttitudeSegment s;
  s.duration_s = t;
  return s;
}

}  // namespace

// Trapezoid about e = (1, 2, 2)/3 by 30 deg with w_max = 0.2 deg/s, alpha = 0.01 deg/s^2, after a 10 s hold:
// ramp t_a = w/alpha = 20 s, ramp angle w^2 / (2 alpha) = 2 deg each, coast 26 deg / 0.2 = 130 s, T = 170 s.
// phi(tau) = 0.005 tau^2 deg (tau < 20), 2 + 0.2 (tau - 20) (20..150), 30 - 0.005 (170 - tau)^2 (150..170).
TEST(GroSimManeuver, TrapezoidRateAndAttitudeMatchTheClosedForm) {
  sim::GroSimConfig c = quiet_config();
  c.mode = sim::GroAttitudeMode::kPrescribed;
  c.wheels_held = true;
  c.q_ib0 = Eigen::Quaterniond(Eigen::AngleAxisd(0.4, Eigen::Vector3d(0.2, -1.0, 0.3).normalized()));
  const Eigen::Vector3d e = Eigen::Vector3d(1, 2, 2) / 3.0;
  sim::GroSlewLimits lim;
  lim.max_rate_rad_s = 0.2 * kDeg;
  lim.max_accel_rad_s2 = 0.01 * kDeg;
  c.prescribed = {hold_for(10.0),
                  maneuver(sim::GroManeuverSegment::slew_about(e, 30 * kDeg, sim::GroSlewLaw::kTrapezoid, 0.0, lim)),
                  hold_for(20.0)};
  sim::GroSim s(c);
  EXPECT_NEAR(s.profile().segment(1).duration_s, 170.0, 1e-9);
  EXPECT_NEAR(s.profile().angle(1), 30 * kDeg, 1e-15);
  EXPECT_NEAR(s.profile().end_time(), 200.0, 1e-9);
  // the ramp ends are profile boundaries (restart points): 30 s and 160 s
  int ramps = 0;
  for (double b : s.profile().boundaries()) ramps += std::abs(b - 30.0) < 1e-9 || std::abs(b - 160.0) < 1e-9;
  EXPECT_EQ(ramps, 2);
  auto phi_deg = [](double tau, double& rate_deg) {
    if (tau <= 0.0) return rate_deg = 0.0;
    if (tau < 20.0) return rate_deg = 0.01 * tau, 0.005 * tau * tau;
    if (tau < 150.0) return rate_deg = 0.2, 2.0 + 0.2 * (tau - 20.0);
    if (tau < 170.0) return rate_deg = 0.01 * (170.0 - tau), 30.0 - 0.005 * (170.0 - tau) * (170.0 - tau);
    return rate_deg = 0.0, 30.0;
  };
  uint64_t k = 0;
  int checked = 0;
  for (; k * kTickS < 205.0; ++k) {
    const double t = k * kTickS;
    double rate = 0.0;
    const double phi = phi_deg(t - 10.0, rate);
    if (k % 25 == 0) {
      const Eigen::Quaterniond want = c.q_ib0 * Eigen::Quaterniond(Eigen::AngleAxisd(phi * kDeg, e));
      EXPECT_LT(s.attitude().angularDistance(want), 1e-11) << "t " << t;
      EXPECT_LT((s.body_rate() - e * rate * kDeg).norm(), 1e-14) << "t " << t;
      ++checked;
    }
    s.propagate(k * kTick, (k + 1) * kTick);
  }
  EXPECT_GT(checked, 60);
  EXPECT_EQ(s.integrator_counters().halvings_refused, 0u);
}

// sin^2 to a target 40 deg about body axis u = (0, 0.6, -0.8) in T = 100 s: phi' = (2 Theta / T) sin^2(pi tau / T),
// phi = Theta (tau / T - sin(2 pi tau / T) / (2 pi)); peak 0.8 deg/s at 50 s. Then the seed's constant-rate law about
// X_B by 10 deg in 50 s (0.2 deg/s), and the attitude lands on the products of the two rotations.
TEST(GroSimManeuver, SineSquaredAndConstantRateMatchTheClosedForm) {
  const Eigen::Quaterniond q0(Eigen::AngleAxisd(1.1, Eigen::Vector3d(-0.5, 0.1, 0.9).normalized()));
  const Eigen::Vector3d u(0.0, 0.6, -0.8);
  const Eigen::Quaterniond q1 = q0 * Eigen::Quaterniond(Eigen::AngleAxisd(40 * kDeg, u));
  sim::GroSlewLimits lim;
  lim.max_rate_rad_s = 1.0 * kDeg;
  lim.max_accel_rad_s2 = 1.0 * kDeg;
  const sim::PrescribedAttitude p(
      q0, {maneuver(sim::GroManeuverSegment::slew_to(q1, sim::GroSlewLaw::kSineSquared, 100.0, lim)),
           maneuver(sim::GroManeuverSegment::slew_about(Eigen::Vector3d::UnitX(), 10 * kDeg,
                                                        sim::GroSlewLaw::kConstantRate, 50.0, lim))});
  const double Th = 40 * kDeg, T = 100.0;
  for (double tau : {0.0, 12.5, 37.0, 50.0, 81.0, 99.9}) {
    const sim::PrescribedAttitude::State st = p.at(tau);
    const double sn = std::sin(kPi * tau / T);
    const double rate = 2.0 * Th / T * sn * sn;
    const double phi = Th * (tau / T - std::sin(2 * kPi * tau / T) / (2 * kPi));
    EXPECT_LT((st.omega_b - u * rate).norm(), 1e-15) << tau;
    EXPECT_LT(st.q_ib.angularDistance(q0 * Eigen::Quaterniond(Eigen::AngleAxisd(phi, u))), 1e-12) << tau;
    EXPECT_LT((st.omega_dot_b - u * (2.0 * Th / T) * (kPi / T) * std::sin(2 * kPi * tau / T)).norm(), 1e-15);
  }
  EXPECT_NEAR(p.at(50.0).omega_b.norm(), 0.8 * kDeg, 1e-15);
  for (double tau : {0.0, 20.0, 49.0}) {
    const sim::PrescribedAttitude::State st = p.at(100.0 + tau);
    EXPECT_LT((st.omega_b - Eigen::Vector3d::UnitX() * 0.2 * kDeg).norm(), 1e-15) << tau;
    EXPECT_LT(st.q_ib.angularDistance(q1 * Eigen::Quaterniond(Eigen::AngleAxisd(0.2 * kDeg * tau, Eigen::Vector3d::UnitX()))),
              1e-12);
  }
  EXPECT_LT(p.at(1000.0).q_ib.angularDistance(q1 * Eigen::Quaterniond(Eigen::AngleAxisd(10 * kDeg, Eigen::Vector3d::UnitX()))),
            1e-12);
  EXPECT_EQ(p.at(1000.0).omega_b.norm(), 0.0);
  // the IRU angle integral: 40 deg about u, then 10 deg about X
  EXPECT_LT((p.at(1000.0).theta_b - (u * Th + Eigen::Vector3d::UnitX() * 10 * kDeg)).norm(), 1e-15);
}

// A legacy to-target slew after a maneuver starts from the attitude the maneuver reached (one plan).
TEST(GroSimManeuver, LegacySegmentsFollowAManeuver) {
  const Eigen::Quaterniond q0 = Eigen::Quaterniond::Identity();
  const Eigen::Quaterniond qa(Eigen::AngleAxisd(20 * kDeg, Eigen::Vector3d::UnitZ()));
  const Eigen::Quaterniond qb(Eigen::AngleAxisd(35 * kDeg, Eigen::Vector3d(1, 1, 0).normalized()));
  sim::AttitudeSegment legacy;
  legacy.kind = sim::AttitudeSegment::Kind::kSlew;
  legacy.has_target = true;
  legacy.target_q_ib = qb;
  legacy.rate_rad_s = 0.1 * kDeg;
  const sim::PrescribedAttitude p(q0, {maneuver(sim::GroManeuverSegment::slew_to(qa)), legacy});
  // default limits 0.1 deg/s, 2e-5 rad/s^2: 20 deg trapezoid T = Theta/w + w/alpha = 200 + 87.27 s
  const double w = 0.1 * kDeg, a = 2e-5;
  EXPECT_NEAR(p.segment(0).duration_s, 20 * kDeg / w + w / a, 1e-9);
  const double ang = qa.angularDistance(qb);
  EXPECT_NEAR(p.segment(1).duration_s, ang / w, 1e-9);
  EXPECT_LT(p.at(p.end_time()).q_ib.angularDistance(qb), 1e-12);
}

// Bad maneuvers throw std::invalid_argument at construction: NaN angle, zero axis, a duration shorter than the
// limits allow, a NaN target.
TEST(GroSimManeuver, BadManeuversThrow) {
  const Eigen::Quaterniond q0 = Eigen::Quaterniond::Identity();
  EXPECT_THROW(sim::PrescribedAttitude(q0, {maneuver(sim::GroManeuverSegment::slew_about(Eigen::Vector3d::UnitX(),
                                                                                       std::nan("")))}),
               std::invalid_argument);
  EXPECT_THROW(sim::PrescribedAttitude(q0, {maneuver(sim::GroManeuverSegment::slew_about(Eigen::Vector3d::Zero(), 1.0))}),
               std::invalid_argument);
  EXPECT_THROW(sim::PrescribedAttitude(q0, {maneuver(sim::GroManeuverSegment::slew_about(
                                               Eigen::Vector3d::UnitX(), 1.0, sim::GroSlewLaw::kTrapezoid, 1.0))}),
               std::invalid_argument);
  Eigen::Quaterniond bad(std::nan(""), 0, 0, 1);
  EXPECT_THROW(sim::PrescribedAttitude(q0, {maneuver(sim::GroManeuverSegment::slew_to(bad))}), std::invalid_argument);
  EXPECT_THROW(sim::PrescribedAttitude(bad, {}), std::invalid_argument);
}
