// GRO OBC attitude determination wiring (issue 6, D-069): EPHEM's Earth orbital velocity VE, the two
// ATTEST entry points the node uses (gro_attest_reset_bias_axis, gro_attest_end_nomeas), the ATTEST /
// ATTERR ground commands through GND_CMD frames, the ATTEST cycle and its telemetry on the bus, and
// KININT applying an ATTEST update (fsw/gro/obc/gro_obc.c run_attest, apply_attest_variables, KININT block).
//
// Expected values: the seed's equations and App. D rows, hand calculations written out in the comments
// (orbital speed, telemetry scalings, first-cycle covariance), and second methods coded here (a
// hand-written Hamilton quaternion product, DCMs from the quaternions with Eigen).
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <cstring>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "fsw/gro/obc/gro_obc_test_node.hpp"

extern "C" {
#include "gro_attest.h"
#include "gro_cmd.h"
#include "gro_cmd_table.h"
#include "gro_ephem.h"
#include "gro_icd.h"
#include "gro_obc.h"
}

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kArcsec = kPi / (180.0 * 3600.0);
constexpr double kTconJd0 = 2436082.5;  // TCON epoch 1957-09-01 0h (gro_appc.h)

double tconOfJd(double jd) { return (jd - kTconJd0) * 86400.0; }

// GND_CMD wire types (tools/pil/gro_cmd.py docstring): 1 Byte, 2 L*1, 3 I*4, 4 R*4, 5/6 R*8 upper/lower.
constexpr uint8_t kByte = 1, kL1 = 2, kI4 = 3, kR4 = 4, kR8Hi = 5, kR8Lo = 6;

uint32_t f32bits(float f) {
  uint32_t b;
  std::memcpy(&b, &f, 4);
  return b;
}

struct Node : GroObcTestNode {
  uint8_t seq = 0;
  double sclk0 = tconOfJd(2448408.5);  // 1991-06-01 0h UT
  // IRU counters constant (zero rate), gyros in low rate, all valid
  void iru() { GroObcTestNode::iru(0, 0); }
  void sclk(double t) {
    gro_icd_sclk_t s{};
    s.sclk_s = uint32_t(std::floor(t));
    s.sclk_frac = uint16_t(std::floor((t - std::floor(t)) * 65536.0));
    s.sclk_valid = 1;
    uint8_t d[8];
    rx(GRO_ICD_SCLK_FRAME_ID, d, gro_icd_sclk_pack(d, &s, 8));
  }
  // one 128 ms tick with zero-rate IRU data and the clock (no attitude sensors)
  void tick(uint32_t k) {
    iru();
    sclk(sclk0 + 0.128 * k);
    step(k);
  }
  void run(uint32_t from, uint32_t to) {  // ticks from..to-1
    for (uint32_t k = from; k < to; ++k) tick(k);
  }
  void cmd(uint16_t op, uint8_t type, uint32_t value) { gnd_cmd(op, seq++, type, value); }
  void cmdFixed(uint16_t op, uint8_t wire) { cmd(op, wire, 0u); }
  void cmdR4(uint16_t op, float v) { cmd(op, kR4, f32bits(v)); }
  void cmdR8(uint16_t op, double v) {
    uint64_t bits;
    std::memcpy(&bits, &v, 8);
    cmd(op, kR8Hi, uint32_t(bits >> 32));
    cmd(op, kR8Lo, uint32_t(bits & 0xFFFFFFFFu));  // seq + 1 (cmd() increments)
  }
  // status of the last acknowledgement (GRO-D-R7)
  int lastAck() const {
    for (auto it = out.rbegin(); it != out.rend(); ++it) {
      if (it->id == GRO_ICD_OBC_CMD_ACK_FRAME_ID) {
        gro_icd_obc_cmd_ack_t a{};
        gro_icd_obc_cmd_ack_unpack(&a, it->data, it->dlc);
        return a.ack_status;
      }
    }
    return -1;
  }
};

bool allFinite(const double* p, int n) {
  for (int i = 0; i < n; ++i)
    if (!std::isfinite(p[i])) return false;
  return true;
}

// Hamilton product a (x) b, q[0..2] vector, q[3] scalar, written out by hand.
void hamilton(const double a[4], const double b[4], double r[4]) {
  r[0] = a[3] * b[0] + b[3] * a[0] + (a[1] * b[2] - a[2] * b[1]);
  r[1] = a[3] * b[1] + b[3] * a[1] + (a[2] * b[0] - a[0] * b[2]);
  r[2] = a[3] * b[2] + b[3] * a[2] + (a[0] * b[1] - a[1] * b[0]);
  r[3] = a[3] * b[3] - (a[0] * b[0] + a[1] * b[1] + a[2] * b[2]);
}

// Attitude matrix of a frame-rotation quaternion (v_body = A v_eci), Shuster's form
// A = (q4^2 - |qv|^2) I + 2 qv qv^T - 2 q4 [qv x].
Eigen::Matrix3d attMatrix(const double q[4]) {
  const Eigen::Vector3d v(q[0], q[1], q[2]);
  Eigen::Matrix3d cx;
  cx << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  return (q[3] * q[3] - v.squaredNorm()) * Eigen::Matrix3d::Identity() + 2.0 * v * v.transpose() - 2.0 * q[3] * cx;
}

// -------------------------------------------------------------------------------------------- EPHEM VE

// Earth orbital speed, hand values: mean speed v0 = 2 pi au / sidereal year
//   = 2 pi * 1.495978707e8 km / (365.256363 * 86400 s) = 29.7847 km/s,
// vis-viva extremes v0 sqrt((1 + e)/(1 - e)) = 30.287 km/s at perihelion, v0 sqrt((1 - e)/(1 + e)) = 29.291
// km/s at aphelion (e = 0.0167); the brief's range 2 pi au / yr (1 -+ e) = [29.29, 30.29] km/s contains both.
struct VeCase {
  const char* what;
  double jd;
  double speed;  // expected |VE| [km/s], < 0 = only the range
};

std::string veCaseName(const ::testing::TestParamInfo<VeCase>& i) {
  static const char* const names[] = {"Perihelion1992", "Aphelion1991", "Oct1992", "Equinox1991"};
  return std::string(i.index < 4 ? names[i.index] : "Other");
}

class GroObcAttdetEphem : public ::testing::TestWithParam<VeCase> {};

// GRO-5.2.3.4-R28 (FSS aberration VA = VE + VXS), GRO-5.2.3.4-R15 (VEXS in the FHST aberration),
// GRO-5.2.2-R1: VE is the Earth's heliocentric velocity in J2000.
TEST_P(GroObcAttdetEphem, VelocityMagnitudeAndDirection) {
  const VeCase c = GetParam();
  gro_ephem_state_t s{};
  gro_ephem_init(&s);
  gro_ephem_step(&s, tconOfJd(c.jd));
  ASSERT_EQ(s.valid, 1u) << c.what;
  const Eigen::Vector3d ve(s.ve[0], s.ve[1], s.ve[2]);
  const Eigen::Vector3d si(s.si[0], s.si[1], s.si[2]);
  const double v = ve.norm();
  EXPECT_GE(v, 29.29 - 0.01) << c.what;
  EXPECT_LE(v, 30.29 + 0.01) << c.what;
  if (c.speed > 0) {
    EXPECT_NEAR(v, c.speed, 0.02) << c.what;
  }
  // Earth velocity nearly perpendicular to the Earth-Sun line: radial part / speed
  // = e sin(nu) / sqrt(1 + 2 e cos(nu) + e^2) <= e = 0.0167 (+ margin)
  EXPECT_LE(std::abs(ve.dot(si)) / v, 0.0167 + 0.001) << c.what;
  // In the ecliptic: J2000 ecliptic pole (0, -sin eps, cos eps), eps = 23.4392911 deg
  const double eps = 23.4392911 * kDeg;
  const Eigen::Vector3d pole(0.0, -std::sin(eps), std::cos(eps));
  EXPECT_LT(std::abs(ve.dot(pole)) / v, 1e-3) << c.what;
  // Sense: the Earth goes counter-clockwise seen from the north ecliptic pole, so with the heliocentric
  // Earth position r = -SI (unit), v_hat = pole x r_hat = pole x (-SI) = SI x pole (the Sun seen from
  // the Earth then moves along pole x SI, eastward in ecliptic longitude). The angle between VE and
  // SI x pole is the flight-path angle, <= e rad: cos >= cos(0.0167) = 0.99986.
  const Eigen::Vector3d dir = si.cross(pole).normalized();
  EXPECT_GT(ve.normalized().dot(dir), 0.9998) << c.what;
}

INSTANTIATE_TEST_SUITE_P(
    GroObcAttdetDates, GroObcAttdetEphem,
    ::testing::Values(VeCase{"perihelion 1992-01-03 12h", 2448625.0, 30.287},
                      VeCase{"aphelion 1991-07-06 12h", 2448444.0, 29.291},
                      VeCase{"1992-10-13 0h (Meeus 26.a, near max radial part)", 2448908.5, -1.0},
                      VeCase{"1991-03-21 0h (equinox)", 2448336.5, -1.0}),
    veCaseName);

// gro_ephem.h: init leaves the outputs zero -- VE included, whatever the memory held before.
TEST(GroObcAttdetEphemBad, InitZeroesVelocity) {  // GRO-5.2.2.1-R3
  gro_ephem_state_t s;
  std::memset(&s, 0xA5, sizeof s);  // not-zeroed memory (a stack or reused struct)
  gro_ephem_init(&s);
  for (double x : s.si) EXPECT_EQ(x, 0.0);
  for (double x : s.ve) EXPECT_EQ(x, 0.0);
}

// Bad time: VE is held like the other outputs (gro_ephem.h), never NaN; before any good step it is 0.
TEST(GroObcAttdetEphemBad, VelocityHeldOnBadTime) {  // GRO-5.2.2.1-R3
  gro_ephem_state_t s{};
  gro_ephem_init(&s);
  gro_ephem_step(&s, kNaN);
  for (double x : s.ve) EXPECT_EQ(x, 0.0);
  gro_ephem_step(&s, tconOfJd(2448625.0));
  double held[3];
  std::memcpy(held, s.ve, sizeof held);
  const uint32_t bad = s.n_bad_time;
  gro_ephem_step(&s, kNaN);
  gro_ephem_step(&s, -1.0);
  gro_ephem_step(&s, std::numeric_limits<double>::infinity());
  EXPECT_EQ(s.n_bad_time, bad + 3u);
  for (int i = 0; i < 3; ++i) EXPECT_EQ(s.ve[i], held[i]);
  gro_ephem_step(nullptr, 0.0);  // no crash
}

// ------------------------------------------------------------------------ ATTEST entry points (module)

gro_attest_input_t attInput(double tu) {
  gro_attest_input_t in{};
  for (int i = 0; i < 2; ++i) {
    in.fhha[i] = 10.0;
    in.fhva[i] = -5.0;
    in.fhm[i] = 300;
    in.fht[i] = 20;
    in.ivasd[i] = 1;
  }
  in.epa[3] = 1.0;
  in.grop[0] = 6828.0;
  in.grov[1] = 7.6;
  in.si[0] = 1.0;
  in.ve[1] = 29.8;
  in.sunprs = 1;
  in.tu = tu;
  return in;
}

// Two scalar measurements mixing all three attitude axes, so that the updates correlate the axes
// (PM11, PM12, PM22 all get off-diagonal terms).
gro_attest_meas_t mixedMeas(double z1, double z2) {
  gro_attest_meas_t m{};
  const double h1[3] = {0.3, 0.8, -0.52};
  const double h2[3] = {-0.6, 0.2, 0.77};
  for (int i = 0; i < 3; ++i) {
    m.h1[i] = h1[i];
    m.h2[i] = h2[i];
  }
  m.z1 = z1;
  m.z2 = z2;
  m.r1 = m.r2 = 1e-9;
  return m;
}

// Runs n cycles of begin + update(FHST1) with TU advancing 32.768 s.
void runCycles(gro_attest_state_t& s, int n, double& tu) {
  for (int c = 0; c < n; ++c) {
    tu += 32.768;
    const gro_attest_input_t in = attInput(tu);
    ASSERT_EQ(gro_attest_begin(&s, &in), GRO_ATTEST_RUN);
    const gro_attest_meas_t m = mixedMeas(1e-5 * (c + 1), -2e-5);
    ASSERT_EQ(gro_attest_update(&s, GRO_ATTEST_FHST1, &m), GRO_ATTEST_UPD_OK);
  }
}

// D-069: a gyro channel change replaces that axis' drift; its drift variance restarts at PG0, its
// correlations go to zero, the rest of P is untouched and P stays positive definite (a principal
// submatrix of a PD matrix bordered by PG0 > 0 is PD). Drift state of GRO-5.2.3.4-R2, R6 (PG0).
TEST(GroObcAttdetAttest, ResetBiasAxisClearsOnlyThatDrift) {
  gro_attest_state_t s{};
  gro_attest_init(&s);
  double tu = 1.0e9;
  runCycles(s, 4, tu);
  ASSERT_TRUE(gro_attest_cov_pd(&s));
  // precondition: axis 1's drift is correlated with everything (else the test could not fail)
  for (int j = 0; j < 3; ++j) {
    if (j != 1) {
      ASSERT_NE(s.pm22[1 + 3 * j], 0.0) << j;
      ASSERT_NE(s.pm22[j + 3 * 1], 0.0) << j;
    }
    ASSERT_NE(s.pm12[j + 3 * 1], 0.0) << j;
  }
  ASSERT_NE(s.pm22[4], s.cfg.pg0);
  const gro_attest_state_t before = s;

  EXPECT_EQ(gro_attest_reset_bias_axis(&s, 1u), 0);
  EXPECT_EQ(s.n_bias_reset, before.n_bias_reset + 1u);
  EXPECT_EQ(s.n_bad_input, before.n_bad_input);
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) {
      const int k = r + 3 * c;  // (row r, col c), columnwise storage (gro_attest.h)
      EXPECT_EQ(s.pm11[k], before.pm11[k]) << k;  // attitude block untouched
      if (r == 1 && c == 1) {
        EXPECT_EQ(s.pm22[k], s.cfg.pg0);
      } else if (r == 1 || c == 1) {
        EXPECT_EQ(s.pm22[k], 0.0) << k;
      } else {
        EXPECT_EQ(s.pm22[k], before.pm22[k]) << k;
      }
      // PM12 = cov(psi, b): column c = drift axis c
      EXPECT_EQ(s.pm12[k], c == 1 ? 0.0 : before.pm12[k]) << k;
    }
  }
  EXPECT_TRUE(gro_attest_cov_pd(&s));
  for (int i = 0; i < 6; ++i) EXPECT_EQ(s.se[i], before.se[i]);  // the estimate itself is not touched

  // bad axes: rejected, counted, nothing changed
  const gro_attest_state_t mid = s;
  EXPECT_EQ(gro_attest_reset_bias_axis(&s, 3u), -1);
  EXPECT_EQ(gro_attest_reset_bias_axis(&s, 0xFFFFFFFFu), -1);
  EXPECT_EQ(s.n_bad_input, mid.n_bad_input + 2u);
  EXPECT_EQ(s.n_bias_reset, mid.n_bias_reset);
  EXPECT_EQ(std::memcmp(s.pm11, mid.pm11, sizeof s.pm11), 0);
  EXPECT_EQ(std::memcmp(s.pm12, mid.pm12, sizeof s.pm12), 0);
  EXPECT_EQ(std::memcmp(s.pm22, mid.pm22, sizeof s.pm22), 0);
  EXPECT_EQ(gro_attest_reset_bias_axis(nullptr, 0u), -1);  // no crash

  // the filter goes on from the reset covariance: still PD and finite after more cycles
  runCycles(s, 3, tu);
  EXPECT_TRUE(gro_attest_cov_pd(&s));
  EXPECT_TRUE(allFinite(s.pm11, 9) && allFinite(s.pm12, 9) && allFinite(s.pm22, 9) && allFinite(s.se, 6));
}

// gro_attest.h: init sets every counter to 0 -- n_bias_reset included, whatever the memory held before.
TEST(GroObcAttdetAttest, InitZeroesBiasResetCounter) {
  gro_attest_state_t s;
  std::memset(&s, 0xA5, sizeof s);
  gro_attest_init(&s);
  EXPECT_EQ(s.n_override, 0u);
  EXPECT_EQ(s.n_nomeas, 0u);
  EXPECT_EQ(s.n_bias_reset, 0u);
}

// All three axes in turn: each reset leaves P PD; after resetting all three, PM12 = 0 and PM22 = PG0 I.
TEST(GroObcAttdetAttest, ResetAllBiasAxes) {
  gro_attest_state_t s{};
  gro_attest_init(&s);
  double tu = 2.0e9;
  runCycles(s, 5, tu);
  const uint32_t n0 = s.n_bias_reset;
  for (unsigned a = 0; a < 3; ++a) {
    ASSERT_EQ(gro_attest_reset_bias_axis(&s, a), 0);
    EXPECT_TRUE(gro_attest_cov_pd(&s)) << a;
  }
  EXPECT_EQ(s.n_bias_reset, n0 + 3u);
  for (int k = 0; k < 9; ++k) {
    EXPECT_EQ(s.pm12[k], 0.0) << k;
    EXPECT_EQ(s.pm22[k], (k % 4 == 0) ? s.cfg.pg0 : 0.0) << k;
  }
}

// GRO-5.2.3.4-R14: no usable sensor -> measurement processing terminates with no update; n_nomeas counts
// it once; GRO-5.2.3.4-R3: KININT sees UPDATE = 0.
TEST(GroObcAttdetAttest, EndNomeasEndsCycleWithoutUpdate) {
  gro_attest_state_t s{};
  gro_attest_init(&s);
  double tu = 1.0e9;
  runCycles(s, 1, tu);  // a cycle with an update, taken by KININT: SE is non-zero in the state
  double se[6];
  ASSERT_EQ(gro_attest_take(&s, se), 1);
  ASSERT_NE(s.se[0], 0.0);

  tu += 32.768;
  gro_attest_input_t in = attInput(tu);
  ASSERT_EQ(gro_attest_begin(&s, &in), GRO_ATTEST_RUN);
  ASSERT_EQ(s.running, 1u);
  const uint32_t nomeas = s.n_nomeas, nupd = s.n_updates;
  gro_attest_end_nomeas(&s);
  EXPECT_EQ(s.n_nomeas, nomeas + 1u);
  EXPECT_EQ(s.running, 0u);
  EXPECT_EQ(s.vsd, 0u);
  EXPECT_EQ(s.n_updates, nupd);
  double se2[6] = {1, 1, 1, 1, 1, 1};
  EXPECT_EQ(gro_attest_take(&s, se2), 0);
  for (double x : se2) EXPECT_EQ(x, 0.0);
  // the cycle is over: a late measurement is refused (counted), still no update
  const uint32_t bad = s.n_bad_input;
  const gro_attest_meas_t m = mixedMeas(1e-5, 1e-5);
  EXPECT_EQ(gro_attest_update(&s, GRO_ATTEST_FHST1, &m), GRO_ATTEST_UPD_BADSENSOR);
  EXPECT_EQ(s.n_bad_input, bad + 1u);
  EXPECT_EQ(gro_attest_take(&s, se2), 0);
  // a second call is harmless: not counted again
  gro_attest_end_nomeas(&s);
  EXPECT_EQ(s.n_nomeas, nomeas + 1u);
  gro_attest_end_nomeas(nullptr);

  // outside a running cycle (AEOFF: begin returns OFF) it does not count either
  s.cfg.aeoff = 1u;
  tu += 32.768;
  in = attInput(tu);
  ASSERT_EQ(gro_attest_begin(&s, &in), GRO_ATTEST_OFF);
  gro_attest_end_nomeas(&s);
  EXPECT_EQ(s.n_nomeas, nomeas + 1u);
  // the next normal cycle still works
  s.cfg.aeoff = 0u;
  runCycles(s, 1, tu);
  EXPECT_EQ(gro_attest_take(&s, se2), 1);
  EXPECT_TRUE(gro_attest_cov_pd(&s));
}

// ------------------------------------------------------------------------------ node: ground commands

// GRO-5.2.3.4-R13 (ST flags), GRO-5.2.3.4-R5 (AEOFF), GRO-D-R1, GRO-D-R7: ATTST2 goes to both modules,
// AEOFF switches ATTEST off (FLTINIT = 1 at the next cycle) and back on (A-1 re-initialises).
TEST(GroObcAttdetNode, AttstAndAeoffCommands) {
  Node n;
  n.run(0, 2);  // frame 0: SM entry and the first ATTEST cycle
  ASSERT_EQ(n.obc->att.n_init, 1u);
  ASSERT_EQ(n.obc->att.fltinit, 0u);
  n.cmd(GRO_CMD_ATTST2, kByte, 1u);
  EXPECT_EQ(n.lastAck(), GRO_CMD_ST_ACCEPTED);
  n.tick(2);
  EXPECT_EQ(n.obc->att.cfg.st[1], 1u);
  EXPECT_EQ(n.obc->attm.cfg.st[1], 1u);
  EXPECT_EQ(n.obc->att.cfg.st[0], 1u);  // ST1 default (A075 default 1) untouched
  EXPECT_EQ(n.obc->attm.cfg.st[0], 1u);
  EXPECT_EQ(n.obc->att.cfg.st[2], 0u);
  EXPECT_EQ(n.obc->attm.cfg.st[3], 0u);
  EXPECT_EQ(n.obc->err.att_load_rejected, 0u);

  // bad value: ATTST3 = 2 is outside 0..1 -> refused by the decoder, configs unchanged
  n.cmd(GRO_CMD_ATTST3, kByte, 2u);
  EXPECT_EQ(n.lastAck(), GRO_CMD_ST_OUT_OF_RANGE);
  n.cmd(GRO_CMD_ATTST3, kByte, 300u);  // > 255 on a Byte
  EXPECT_EQ(n.lastAck(), GRO_CMD_ST_OUT_OF_RANGE);
  n.tick(3);
  EXPECT_EQ(n.obc->att.cfg.st[2], 0u);
  EXPECT_EQ(n.obc->attm.cfg.st[2], 0u);

  n.cmd(GRO_CMD_AEOFF, kL1, 1u);
  EXPECT_EQ(n.lastAck(), GRO_CMD_ST_ACCEPTED);
  n.tick(4);
  EXPECT_EQ(n.obc->att.cfg.aeoff, 1u);
  n.run(5, 257);  // ATTEST cycle at frame 256 with AEOFF = 1: A-0 sets FLTINIT and exits (R5)
  EXPECT_EQ(n.obc->att.fltinit, 1u);
  EXPECT_EQ(n.obc->att.n_init, 1u);
  const auto aest = n.frames(GRO_ICD_OBC_TLM_AEST_FRAME_ID);
  ASSERT_EQ(aest.size(), 2u);
  gro_icd_obc_tlm_aest_t e{};
  gro_icd_obc_tlm_aest_unpack(&e, aest.back().data, aest.back().dlc);
  EXPECT_EQ(e.ae_aeoff, 1u);
  EXPECT_EQ(e.ae_run, 0u);
  EXPECT_EQ(e.ae_sensor, 3u);

  n.cmd(GRO_CMD_AEOFF, kL1, 0u);
  n.run(257, 513);  // frame 512: ATTEST on again, FLTINIT = 1 -> A-1 (R6)
  EXPECT_EQ(n.obc->att.cfg.aeoff, 0u);
  EXPECT_EQ(n.obc->att.n_init, 2u);
  EXPECT_EQ(n.obc->att.fltinit, 0u);
  EXPECT_EQ(n.obc->err.att_load_rejected, 0u);
}

// GRO-5.2.3.4-R5, R6 (V18) through the node (was gro_attest's R5_R6_AeoffAndReinit, NFAIL part): the star-ID
// bookkeeping lives in gro_attmeas; AEOFF = 1 leaves it alone, the A-1 of the next cycle with ATTEST on resets it.
TEST(GroObcAttdetNode, AeoffKeepsStarIdBookkeeping) {
  Node n;
  n.run(0, 2);  // frame 0: SM entry and the first ATTEST cycle
  ASSERT_EQ(n.obc->att.n_init, 1u);
  n.obc->attm.nfail[1] = 5;
  n.cmd(GRO_CMD_AEOFF, kL1, 1u);
  n.run(2, 257);  // frame 256 with AEOFF = 1: A-0 only
  EXPECT_EQ(n.obc->att.fltinit, 1u);
  EXPECT_EQ(n.obc->attm.nfail[1], 5);
  n.cmd(GRO_CMD_AEOFF, kL1, 0u);
  n.run(257, 513);  // frame 512: A-1 (R6) resets NFAIL with the filter
  EXPECT_EQ(n.obc->att.n_init, 2u);
  EXPECT_EQ(n.obc->attm.nfail[1], 0);
}

// D-069 staged DBC load: A083..A097 only stage, ATTLOAD commits the whole set through the two modules'
// validated loads; a set that fails either check (VLOW > VHIGH) is refused whole and counted.
TEST(GroObcAttdetNode, StagedAttestLoad) {  // GRO-D-R1, GRO-D-R7, GRO-5.2.3.4-R6 (PA0)
  Node n;
  n.run(0, 2);
  gro_attmeas_cfg_t dm;
  gro_attmeas_cfg_default(&dm);
  // the node's FHST variances (D-069, D-087): STARAVG's 4-sample average, 10" / sqrt(4) = 5" over the whole
  // FOV (Sec 1.2.1.1: 10" 1 sigma calibrated over the 8 deg FOV): RL = RU = (5 * 4.8481368e-6)^2 = 5.8761076e-10
  // rad^2 (= the dictionary defaults of A088 / A089)
  EXPECT_NEAR(n.obc->attm.cfg.rl, std::pow(5.0 * kArcsec, 2), 1e-18);
  EXPECT_NEAR(n.obc->attm.cfg.ru, std::pow(5.0 * kArcsec, 2), 1e-18);
  dm.rl = n.obc->attm.cfg.rl;
  dm.ru = n.obc->attm.cfg.ru;
  gro_attest_cfg_t da;
  gro_attest_cfg_default(&da);

  n.cmdR8(GRO_CMD_ATTRL, 3.0e-9);
  EXPECT_EQ(n.lastAck(), GRO_CMD_ST_ACCEPTED);
  n.tick(2);
  EXPECT_EQ(n.obc->attm.cfg.rl, dm.rl);  // staged only
  n.cmdFixed(GRO_CMD_ATTLOAD, kL1);
  EXPECT_EQ(n.lastAck(), GRO_CMD_ST_ACCEPTED);
  n.tick(3);
  EXPECT_EQ(n.obc->attm.cfg.rl, 3.0e-9);
  EXPECT_FALSE(n.obc->v.att_load_pend);
  EXPECT_EQ(n.obc->err.att_load_rejected, 0u);
  // the rest of the set is the App. D defaults = the modules' defaults (dictionary A083..A097)
  EXPECT_EQ(n.obc->attm.cfg.ru, dm.ru);
  EXPECT_EQ(n.obc->attm.cfg.rlm, dm.rlm);
  EXPECT_EQ(n.obc->attm.cfg.ks, dm.ks);
  EXPECT_EQ(n.obc->attm.cfg.vlow, dm.vlow);
  EXPECT_EQ(n.obc->attm.cfg.vhigh, dm.vhigh);
  EXPECT_EQ(n.obc->attm.cfg.rf, dm.rf);
  EXPECT_EQ(n.obc->attm.cfg.tmd, dm.tmd);
  EXPECT_EQ(n.obc->attm.cfg.scp11i, dm.scp11i);
  EXPECT_EQ(n.obc->attm.cfg.nfalim, dm.nfalim);
  EXPECT_EQ(n.obc->att.cfg.pa0, da.pa0);
  EXPECT_EQ(n.obc->att.cfg.pg0, da.pg0);
  EXPECT_EQ(n.obc->att.cfg.tpsnom, da.tpsnom);
  EXPECT_EQ(n.obc->att.cfg.tpd, da.tpd);
  EXPECT_EQ(n.obc->att.cfg.tpmax, da.tpmax);

  // bad set: each value in its App. D range, but VLOW (0.01) > VHIGH (0.001); PA0 staged as well
  n.cmdR8(GRO_CMD_ATTVLOW, 0.01);
  EXPECT_EQ(n.lastAck(), GRO_CMD_ST_ACCEPTED);
  n.cmdR8(GRO_CMD_ATTVHIGH, 0.001);
  EXPECT_EQ(n.lastAck(), GRO_CMD_ST_ACCEPTED);
  n.cmdR8(GRO_CMD_ATTPA0, 2.0e-6);
  n.cmdR8(GRO_CMD_ATTRL, 4.0e-9);
  n.cmdFixed(GRO_CMD_ATTLOAD, kL1);
  EXPECT_EQ(n.lastAck(), GRO_CMD_ST_ACCEPTED);
  n.tick(4);
  EXPECT_EQ(n.obc->err.att_load_rejected, 1u);
  EXPECT_FALSE(n.obc->v.att_load_pend);
  EXPECT_EQ(n.obc->attm.cfg.vlow, dm.vlow);  // active sets unchanged, in both modules
  EXPECT_EQ(n.obc->attm.cfg.vhigh, dm.vhigh);
  EXPECT_EQ(n.obc->attm.cfg.rl, 3.0e-9);
  EXPECT_EQ(n.obc->att.cfg.pa0, da.pa0);
  // the rejection reaches telemetry at the next ATTEST cycle (ARES AE_N_LOADREJ)
  n.run(5, 257);
  const auto ares = n.frames(GRO_ICD_OBC_TLM_ARES_FRAME_ID);
  ASSERT_FALSE(ares.empty());
  gro_icd_obc_tlm_ares_t r{};
  gro_icd_obc_tlm_ares_unpack(&r, ares.back().data, ares.back().dlc);
  EXPECT_EQ(r.ae_n_loadrej, 1u);

  // decoder-level bad values: out of range, NaN, a lone lower half
  n.cmdR8(GRO_CMD_ATTRL, 2.0);  // > 1 rad^2
  EXPECT_EQ(n.lastAck(), GRO_CMD_ST_OUT_OF_RANGE);
  n.cmdR8(GRO_CMD_ATTRL, kNaN);
  EXPECT_EQ(n.lastAck(), GRO_CMD_ST_NOT_FINITE);
  n.cmd(GRO_CMD_ATTRL, kR8Lo, 0u);
  EXPECT_EQ(n.lastAck(), GRO_CMD_ST_SEQUENCE);
  EXPECT_EQ(n.obc->v.att_dbc[5], 4.0e-9);  // the last accepted staged RL
}

// App. D VG/VR (D164..D169, rad^2/s and rad^2/s^3, D-069) and the PM11 diagonal override (D096..D098).
TEST(GroObcAttdetNode, GyroNoiseAndPm11Override) {  // GRO-D-R1, GRO-D-R7, GRO-5.2.3.4-R10 (VG, VR)
  Node n;
  n.run(0, 2);
  gro_attest_cfg_t da;
  gro_attest_cfg_default(&da);
  n.cmdR4(GRO_CMD_VGX, 2e-13f);
  EXPECT_EQ(n.lastAck(), GRO_CMD_ST_ACCEPTED);
  n.cmdR4(GRO_CMD_VRY, 5e-22f);
  EXPECT_EQ(n.lastAck(), GRO_CMD_ST_ACCEPTED);
  n.tick(2);
  EXPECT_EQ(n.obc->att.cfg.vg[0], double(2e-13f));
  EXPECT_EQ(n.obc->att.cfg.vg[1], da.vg[1]);
  EXPECT_EQ(n.obc->att.cfg.vg[2], da.vg[2]);
  EXPECT_EQ(n.obc->att.cfg.vr[1], double(5e-22f));
  EXPECT_EQ(n.obc->att.cfg.vr[0], da.vr[0]);
  EXPECT_EQ(n.obc->err.att_load_rejected, 0u);
  // bad: above the range (1e-6 rad^2/s), NaN bits
  n.cmdR4(GRO_CMD_VGX, 1.0f);
  EXPECT_EQ(n.lastAck(), GRO_CMD_ST_OUT_OF_RANGE);
  n.cmd(GRO_CMD_VGX, kR4, 0x7FC00000u);
  EXPECT_EQ(n.lastAck(), GRO_CMD_ST_NOT_FINITE);
  n.cmdR4(GRO_CMD_VGX, -1e-13f);
  EXPECT_EQ(n.lastAck(), GRO_CMD_ST_OUT_OF_RANGE);
  n.tick(3);
  EXPECT_EQ(n.obc->att.cfg.vg[0], double(2e-13f));

  // PM111 = 1e-8 rad^2: PM11(1,1) replaced, its row/column and the PM12 row zeroed (P stays PD)
  gro_attest_state_t& at = n.obc->att;
  at.pm11[1] = at.pm11[3] = 1e-9;  // give the axis correlations to clear (white box)
  at.pm12[0 + 3 * 2] = 1e-12;
  ASSERT_TRUE(gro_attest_cov_pd(&at));
  const uint32_t nov = at.n_override;
  n.cmdR4(GRO_CMD_PM111, 1e-8f);
  EXPECT_EQ(n.lastAck(), GRO_CMD_ST_ACCEPTED);
  n.tick(4);
  EXPECT_EQ(at.pm11[0], double(1e-8f));
  EXPECT_EQ(at.pm11[1], 0.0);
  EXPECT_EQ(at.pm11[3], 0.0);
  EXPECT_EQ(at.pm12[0 + 3 * 2], 0.0);
  EXPECT_EQ(at.n_override, nov + 1u);
  EXPECT_TRUE(gro_attest_cov_pd(&at));
  // PM115 above the App. D range (10): refused by the decoder
  n.cmdR4(GRO_CMD_PM115, 20.0f);
  EXPECT_EQ(n.lastAck(), GRO_CMD_ST_OUT_OF_RANGE);
  // PM119 = 0 is inside the dictionary range but not a variance (must be > 0): refused by ATTEST, counted
  const double p33 = at.pm11[8];
  n.cmdR4(GRO_CMD_PM119, 0.5f);  // first a good value ...
  n.tick(5);
  EXPECT_EQ(at.pm11[8], 0.5);
  n.cmdR4(GRO_CMD_PM119, 0.0f);  // ... then 0
  n.tick(6);
  EXPECT_EQ(at.pm11[8], 0.5);
  EXPECT_NE(at.pm11[8], p33);
  EXPECT_EQ(n.obc->err.att_load_rejected, 1u);
  EXPECT_TRUE(allFinite(at.pm11, 9));
}

// XCHANB (D175, IGY_X = 1, GRO-5.2.4.7-R3): the X gyro changes channel, so ATTEST's X drift restarts:
// PM22(1,1) = PG0 and the X drift correlations are zeroed (D-069). A repeat of the same command is no change.
TEST(GroObcAttdetNode, GyroChannelChangeResetsDrift) {
  Node n;
  n.run(0, 2);
  gro_attest_state_t& at = n.obc->att;
  at.pm22[0] = 3.0 * at.cfg.pg0;  // white box: a learned X drift, correlated with psi_X and b_Y
  at.pm12[0] = -4.0e-10;          // |rho| = 4e-10 / sqrt(1e-6 * 7e-13) = 0.48
  at.pm22[1] = at.pm22[3] = 1.0e-13;
  ASSERT_TRUE(gro_attest_cov_pd(&at));
  n.cmdFixed(GRO_CMD_XCHANB, kByte);
  EXPECT_EQ(n.lastAck(), GRO_CMD_ST_ACCEPTED);
  n.tick(2);
  EXPECT_EQ(n.obc->gyro.igy[0], 1);
  EXPECT_EQ(at.pm22[0], at.cfg.pg0);
  EXPECT_EQ(at.pm12[0], 0.0);
  EXPECT_EQ(at.pm22[1], 0.0);
  EXPECT_EQ(at.pm22[3], 0.0);
  EXPECT_EQ(at.n_bias_reset, 1u);
  EXPECT_TRUE(gro_attest_cov_pd(&at));
  n.cmdFixed(GRO_CMD_XCHANB, kByte);
  n.tick(3);
  EXPECT_EQ(at.n_bias_reset, 1u);
  n.cmdFixed(GRO_CMD_XCHANA, kByte);  // back to A: another change, another reset
  n.tick(4);
  EXPECT_EQ(n.obc->gyro.igy[0], 0);
  EXPECT_EQ(at.n_bias_reset, 2u);
  // a fixed-value command with a value is refused (reserved bits), nothing applied
  n.cmd(GRO_CMD_XCHANB, kByte, 1u);
  EXPECT_EQ(n.lastAck(), GRO_CMD_ST_RESERVED);
  n.tick(5);
  EXPECT_EQ(n.obc->gyro.igy[0], 0);
  EXPECT_EQ(at.n_bias_reset, 2u);
}

// ATTINIT (A099): FLTINIT = 1 now, A-1 at the next ATTEST cycle (GRO-5.2.3.4-R6).
TEST(GroObcAttdetNode, AttinitRequestsFilterInit) {
  Node n;
  n.run(0, 2);
  ASSERT_EQ(n.obc->att.fltinit, 0u);
  ASSERT_EQ(n.obc->att.n_init, 1u);
  n.cmdFixed(GRO_CMD_ATTINIT, kL1);
  EXPECT_EQ(n.lastAck(), GRO_CMD_ST_ACCEPTED);
  n.tick(2);
  EXPECT_EQ(n.obc->att.fltinit, 1u);
  EXPECT_FALSE(n.obc->v.att_init_pend);
  n.run(3, 257);
  EXPECT_EQ(n.obc->att.n_init, 2u);
  EXPECT_EQ(n.obc->att.fltinit, 0u);
  const auto aest = n.frames(GRO_ICD_OBC_TLM_AEST_FRAME_ID);
  ASSERT_EQ(aest.size(), 2u);
  gro_icd_obc_tlm_aest_t e{};
  gro_icd_obc_tlm_aest_unpack(&e, aest.back().data, aest.back().dlc);
  EXPECT_EQ(e.ae_init, 1u);
  // A-1 restored PM11 = PA0 I before the propagation of that cycle
  EXPECT_GT(n.obc->att.pm11[0], n.obc->att.cfg.pa0);
  EXPECT_LT(n.obc->att.pm11[0], 1.001 * n.obc->att.cfg.pa0);
}

// DCMD1..4 (A079..A082): the commanded attitude D reaches ATTERR. EPA = D = identity -> E = 0; D = a
// rotation of phi = 1e-3 rad about ACAD Z (QOA = identity) -> C = D, E = 2 C(1..3) = (0, 0, 2 sin(phi/2))
// = 9.99999958e-4 rad (R8), AERR_Z = 1000 LSB of 1e-6 rad. A zero D is refused and E held.
TEST(GroObcAttdetNode, CommandedAttitudeReachesAtterr) {  // GRO-5.2.3.3-R3, R8
  Node n;
  n.run(0, 16);
  EXPECT_EQ(n.obc->aerr.valid, 1u);
  for (double x : n.obc->aerr.e) EXPECT_NEAR(x, 0.0, 1e-12);
  const double phi = 1e-3;
  n.cmdR4(GRO_CMD_DCMD3, float(std::sin(phi / 2)));
  n.cmdR4(GRO_CMD_DCMD4, float(std::cos(phi / 2)));
  EXPECT_EQ(n.lastAck(), GRO_CMD_ST_ACCEPTED);
  n.run(16, 32);  // AERR at frame 28 (k % 16 == 12)
  EXPECT_NEAR(n.obc->aerr.e[2], 2 * std::sin(phi / 2), 1e-9);
  EXPECT_NEAR(n.obc->aerr.e[0], 0.0, 1e-12);
  const auto f = n.frames(GRO_ICD_OBC_TLM_AERR_FRAME_ID);
  ASSERT_FALSE(f.empty());
  gro_icd_obc_tlm_aerr_t m{};
  gro_icd_obc_tlm_aerr_unpack(&m, f.back().data, f.back().dlc);
  EXPECT_EQ(m.aerr_z, 1000);
  EXPECT_EQ(m.aerr_x, 0);
  EXPECT_EQ(m.aerr_valid, 1u);
  // bad D: all zero -> refused by ATTERR (counted), E held
  const uint32_t bad = n.obc->aerr.n_bad_cmd;
  n.cmdR4(GRO_CMD_DCMD3, 0.0f);
  n.cmdR4(GRO_CMD_DCMD4, 0.0f);
  n.run(32, 40);
  EXPECT_GT(n.obc->aerr.n_bad_cmd, bad);
  EXPECT_NEAR(n.obc->aerr.e[2], 2 * std::sin(phi / 2), 1e-9);
  EXPECT_TRUE(allFinite(n.obc->aerr.e, 3));
}

// Generic DBC patch (DBCSEL item id, DBCPATCH value; D-070): the node applies the ATTEST items at the next
// STEP, one item in a copy of the active tables, loaded only if the whole table validates (GRO-D-R1, R7).
// Item ids from gro_obc.h: 601 CI, 607 NCAMAX, 611 MAXFOV_1, 613 NFOVO_1, 622 = HRFOV(1, 2).
TEST(GroObcAttdetNode, DbcPatchAttestItems) {
  Node n;
  n.run(0, 4);
  auto patch = [&](int32_t id, float v, uint32_t k) {
    n.cmd(GRO_CMD_DBCSEL, kI4, uint32_t(id));
    n.cmdR4(GRO_CMD_DBCPATCH, v);
    EXPECT_EQ(n.lastAck(), GRO_CMD_ST_ACCEPTED) << id;
    n.run(k, k + 1);
  };
  const uint32_t rej0 = n.obc->err.att_load_rejected;
  // CI = 1 / 299792.458 km/s = 3.33564e-6 s/km by default; a new value in range is taken as float32
  patch(601, 3.0e-6f, 4);
  EXPECT_EQ(n.obc->attm.cfg.ci, double(3.0e-6f));
  // HRFOV(1, 2) = 100 KST counts
  patch(622, 100.0f, 5);
  EXPECT_EQ(n.obc->attm.cfg.hrfov[0][1], 100);
  // NFOVO_1 = 5 (<= MAXFOV_1 = 5 by default): gro_attmeas takes it
  patch(613, 5.0f, 6);
  EXPECT_EQ(n.obc->attm.cfg.nfovo[0], 5u);  // the owner of NFOV (D-069)
  EXPECT_EQ(n.obc->err.att_load_rejected, rej0);
  // refused, each counted, tables unchanged: MAXFOV_1 = 3 < NFOVO_1 = 5 (whole-table check), a
  // non-integral MAXFOV, NCAMAX beyond the ROM catalogue (3616 entries), CI <= 0
  patch(611, 3.0f, 7);
  patch(611, 2.5f, 8);
  patch(607, 5000.0f, 9);
  patch(601, -1.0f, 10);
  EXPECT_EQ(n.obc->err.att_load_rejected, rej0 + 4u);
  EXPECT_EQ(n.obc->attm.cfg.maxfov[0], 5u);
  EXPECT_EQ(n.obc->attm.cfg.ncamax, 3616u);
  EXPECT_EQ(n.obc->attm.cfg.ci, double(3.0e-6f));
  // an id nobody owns
  const uint32_t unk0 = n.obc->err.dbc_patch_unknown;
  patch(999, 1.0f, 11);
  EXPECT_EQ(n.obc->err.dbc_patch_unknown, unk0 + 1u);
  EXPECT_EQ(n.obc->err.att_load_rejected, rej0 + 4u);
  EXPECT_FALSE(n.obc->v.dbc_patch_pend);  // the owner cleared the request
}

// -------------------------------------------------------------------------------------- node: the loop

// GRO-5.2.3.4-R1: ATTEST every 32.768 s = 256 frames in SM; its five frames AEST..ARES once per cycle,
// AERR every 2.048 s (16 frames; ATTERR itself runs every 512 ms, GRO-5.2.3.3-R1). STEP frames only: no
// clock either, so TU is missing and every cycle is skipped (counted as bad input), no NaN in the filter.
TEST(GroObcAttdetNode, StepOnlyLoopRatesAndNoNaN) {
  Node n;
  for (uint32_t k = 0; k < 512; ++k) n.step(k);
  EXPECT_EQ(n.frames(GRO_ICD_OBC_TLM_AEST_FRAME_ID).size(), 2u);
  EXPECT_EQ(n.frames(GRO_ICD_OBC_TLM_ASIG_FRAME_ID).size(), 2u);
  EXPECT_EQ(n.frames(GRO_ICD_OBC_TLM_BSIG_FRAME_ID).size(), 2u);
  EXPECT_EQ(n.frames(GRO_ICD_OBC_TLM_THETB_FRAME_ID).size(), 2u);
  EXPECT_EQ(n.frames(GRO_ICD_OBC_TLM_ARES_FRAME_ID).size(), 2u);
  EXPECT_EQ(n.frames(GRO_ICD_OBC_TLM_AERR_FRAME_ID).size(), 32u);
  EXPECT_EQ(n.obc->tx_dropped, 0u);
  EXPECT_EQ(n.obc->att.n_cycles, 2u);
  EXPECT_EQ(n.obc->att.n_bad_input, 2u);  // TU not finite (no SCLK): GRO_ATTEST_SKIP
  EXPECT_EQ(n.obc->att.n_updates, 0u);
  for (const auto& f : n.frames(GRO_ICD_OBC_TLM_AEST_FRAME_ID)) {
    gro_icd_obc_tlm_aest_t e{};
    gro_icd_obc_tlm_aest_unpack(&e, f.data, f.dlc);
    EXPECT_EQ(e.ae_sensor, 3u);
    EXPECT_EQ(e.ae_vsd, 0u);
    EXPECT_EQ(e.ae_update, 0u);
  }
  const gro_attest_state_t& at = n.obc->att;
  EXPECT_TRUE(allFinite(at.pm11, 9) && allFinite(at.pm12, 9) && allFinite(at.pm22, 9) && allFinite(at.se, 6));
  EXPECT_TRUE(gro_attest_cov_pd(&at));
}

// The same loop with the clock and zero-rate IRU data but no FHST / FSS frames: every cycle runs, finds
// no sensor and ends without an update (GRO-5.2.3.4-R14), counted in n_nomeas and ASIG AE_N_NOSENSOR.
// First-cycle covariance by hand (R6 then R9-R11 with TP = TPSNOM = 32.768 s, PM12 = 0):
//   PM11(1,1) = PA0 + TP^2 PG0 + VG TP + VR TP^3/3
//             = 1e-6 + 1073.742 * 2.35044e-13 + 1e-13 * 32.768 + 1e-21 * 35184.4 / 3
//             = 1e-6 + 2.52377e-10 + 3.2768e-12 + 1.2e-17 = 1.000255654e-6 rad^2
//   sigma = 1.000127819e-3 rad = 206.2911 arcsec -> AE_SIG_AX = 20629 (LSB 0.01")
//   PM22(1,1) = PG0 + VR TP = 2.35044e-13 + 3.3e-20 -> sigma_b = 4.84814e-7 rad/s = 0.1000000"/s
//   -> AE_SIG_BX = 10000 (LSB 1e-5"/s).
TEST(GroObcAttdetNode, NoSensorLoopCountsNomeas) {  // GRO-5.2.3.4-R1, R6, R11, R14
  Node n;
  n.run(0, 768);
  EXPECT_EQ(n.obc->att.n_cycles, 3u);
  EXPECT_EQ(n.obc->att.n_nomeas, 3u);
  EXPECT_EQ(n.obc->att.n_updates, 0u);
  EXPECT_EQ(n.obc->att.update, 0u);
  EXPECT_EQ(n.frames(GRO_ICD_OBC_TLM_AEST_FRAME_ID).size(), 3u);
  EXPECT_EQ(n.frames(GRO_ICD_OBC_TLM_ARES_FRAME_ID).size(), 3u);
  EXPECT_EQ(n.frames(GRO_ICD_OBC_TLM_AERR_FRAME_ID).size(), 48u);
  EXPECT_EQ(n.obc->tx_dropped, 0u);
  const auto aest = n.frames(GRO_ICD_OBC_TLM_AEST_FRAME_ID);
  for (size_t i = 0; i < aest.size(); ++i) {
    gro_icd_obc_tlm_aest_t e{};
    gro_icd_obc_tlm_aest_unpack(&e, aest[i].data, aest[i].dlc);
    EXPECT_EQ(e.ae_cycles, i + 1) << i;
    EXPECT_EQ(e.ae_sensor, 3u) << i;
    EXPECT_EQ(e.ae_vsd, 0u) << i;
    EXPECT_EQ(e.ae_update, 0u) << i;
    EXPECT_EQ(e.ae_run, 1u) << i;
    EXPECT_EQ(e.ae_init, i == 0 ? 1u : 0u) << i;
  }
  const auto asig = n.frames(GRO_ICD_OBC_TLM_ASIG_FRAME_ID);
  ASSERT_EQ(asig.size(), 3u);
  gro_icd_obc_tlm_asig_t a{};
  gro_icd_obc_tlm_asig_unpack(&a, asig[0].data, asig[0].dlc);
  EXPECT_NEAR(a.ae_sig_ax, 20629, 1);
  EXPECT_NEAR(a.ae_sig_az, 20629, 1);
  EXPECT_EQ(a.ae_n_nosensor, 1u);
  gro_icd_obc_tlm_asig_unpack(&a, asig[2].data, asig[2].dlc);
  EXPECT_EQ(a.ae_n_nosensor, 3u);
  const auto bsig = n.frames(GRO_ICD_OBC_TLM_BSIG_FRAME_ID);
  gro_icd_obc_tlm_bsig_t b{};
  gro_icd_obc_tlm_bsig_unpack(&b, bsig[0].data, bsig[0].dlc);
  EXPECT_NEAR(b.ae_sig_bx, 10000, 1);
  const gro_attest_state_t& at = n.obc->att;
  EXPECT_TRUE(allFinite(at.pm11, 9) && allFinite(at.pm12, 9) && allFinite(at.pm22, 9) && allFinite(at.se, 6));
  EXPECT_TRUE(gro_attest_cov_pd(&at));
  // the attitude estimate did not move (zero rate, no update)
  EXPECT_NEAR(n.obc->kin.epa[3], 1.0, 1e-12);
}

// ----------------------------------------------------------------------------- node: KININT applies SE

// GRO-5.2.3.4-R3, GRO-5.2.3.2-R10, R11, R12, GRO-5.2.3.2-R13: with UPDATE = 1 and SE from ATTEST, the next
// KININT rotates EPA by SE1..3 and adds SE4..6 to THETB, which GYROCOMP uses from then on
// (GRO-5.2.1.1.2-R6: THETA = WG - THETB ACSINT). White box: UPDATE and SE set in the ATTEST state.
TEST(GroObcAttdetNode, KinintAppliesAttestUpdate) {
  Node n;
  // a non-trivial attitude from the ground (Q1..Q4, D105..D108), unit in float
  const double q0n = std::sqrt(0.01 + 0.09 + 0.25 + 0.64);
  const float qf[4] = {float(0.1 / q0n), float(-0.3 / q0n), float(0.5 / q0n), float(0.8 / q0n)};
  for (int i = 0; i < 4; ++i) n.cmdR4(uint16_t(GRO_CMD_Q1 + i), qf[i]);
  EXPECT_EQ(n.lastAck(), GRO_CMD_ST_ACCEPTED);
  for (uint32_t k = 0; k < 100; ++k) {  // IRU only (no clock: ATTEST skips and never touches UPDATE)
    n.iru();
    n.step(k);
  }
  ASSERT_EQ(n.obc->gyro.rates_valid, 1u);
  ASSERT_EQ(n.obc->kin.valid, 1u);
  double qn = 0;
  for (float x : qf) qn += double(x) * double(x);
  qn = std::sqrt(qn);
  double epa0[4];
  std::memcpy(epa0, n.obc->kin.epa, sizeof epa0);
  for (int i = 0; i < 4; ++i) ASSERT_NEAR(epa0[i], double(qf[i]) / qn, 1e-14) << i;  // zero rate: EPA held
  for (double t : n.obc->kin.thetb) ASSERT_EQ(t, 0.0);

  const double se[6] = {2.0e-4, -1.0e-4, 3.0e-4, 1.0e-7, -2.0e-7, 3.0e-7};
  n.obc->att.update = 1u;
  std::memcpy(n.obc->att.se, se, sizeof se);
  n.iru();
  n.step(100);  // KININT frame (100 % 4 == 0), not an ATTEST frame

  // Independent: EPA' = EPA (x) dq (Hamilton), dq = (n sin(phi/2), cos(phi/2)), phi = |SE1..3|, n = SE/phi.
  // (Seed K-3 written out: DA1 = S(THZ EPA2 - THY EPA3 + THX EPA4) = the first row of EPA (x) (S TH, CB).)
  // The seed's 3-term series differ from sin/cos by B^6/5040 ~ 1e-24 at B = 1.9e-4.
  const double phi = std::sqrt(se[0] * se[0] + se[1] * se[1] + se[2] * se[2]);
  const double dq[4] = {se[0] / phi * std::sin(phi / 2), se[1] / phi * std::sin(phi / 2),
                        se[2] / phi * std::sin(phi / 2), std::cos(phi / 2)};
  double want[4];
  hamilton(epa0, dq, want);
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(n.obc->kin.epa[i], want[i], 1e-12) << i;
  for (int i = 0; i < 4; ++i) EXPECT_EQ(n.obc->epa[i], n.obc->kin.epa[i]) << i;  // the node's EPA copy
  // Physical check: SE is the small rotation from the estimated to the true body frame, so
  // A_new = (I - [SE x]) A_old to first order (|SE|^2 / 2 = 7e-8).
  Eigen::Matrix3d sx;
  sx << 0, -se[2], se[1], se[2], 0, -se[0], -se[1], se[0], 0;
  const Eigen::Matrix3d dA = attMatrix(n.obc->kin.epa) * attMatrix(epa0).transpose();
  EXPECT_LT((dA - (Eigen::Matrix3d::Identity() - sx)).cwiseAbs().maxCoeff(), 2e-7);
  // THETB += SE4..6 (R11), UPDATE cleared (R12), pushed into GYROCOMP
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(n.obc->kin.thetb[i], se[3 + i]) << i;
    EXPECT_EQ(n.obc->gyro.thetb[i], n.obc->kin.thetb[i]) << i;
  }
  EXPECT_EQ(n.obc->att.update, 0u);
  EXPECT_EQ(n.obc->kin.n_update, 1u);
  EXPECT_EQ(n.obc->thetb_updated, 1u);

  // next KININT: GYROCOMP removes THETB, THETA = 0 - THETB * 0.512 s (zero gyro counts)
  for (uint32_t k = 101; k <= 104; ++k) {
    n.iru();
    n.step(k);
  }
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(n.obc->gyro.theta[i], -se[3 + i] * 0.512, 1e-18) << i;
  EXPECT_EQ(n.obc->kin.n_update, 1u);  // no second application

  // the THETB frame of the next ATTEST cycle carries it (LSB 2e-11 rad/s: 1e-7 -> 5000, -2e-7 -> -10000)
  for (uint32_t k = 105; k <= 256; ++k) {
    n.iru();
    n.step(k);
  }
  const auto tf = n.frames(GRO_ICD_OBC_TLM_THETB_FRAME_ID);
  ASSERT_EQ(tf.size(), 2u);
  gro_icd_obc_tlm_thetb_t t{};
  gro_icd_obc_tlm_thetb_unpack(&t, tf.back().data, tf.back().dlc);
  EXPECT_EQ(t.thetb_x, 5000);
  EXPECT_EQ(t.thetb_y, -10000);
  EXPECT_EQ(t.thetb_z, 15000);
  EXPECT_EQ(t.thetb_updated, 1u);
  EXPECT_EQ(n.obc->thetb_updated, 0u);
}

// Bad SE from ATTEST (NaN, |SE1| > 0.1 rad, |SE4| > 1e-4 rad/s) is refused by KININT (counted): EPA and
// THETB unchanged, never NaN, UPDATE cleared so it is not retried.
TEST(GroObcAttdetNode, KinintRefusesBadAttestUpdate) {  // GRO-5.2.3.2-R10, R11 (bad input)
  Node n;
  for (uint32_t k = 0; k < 100; ++k) {
    n.iru();
    n.step(k);
  }
  ASSERT_EQ(n.obc->gyro.rates_valid, 1u);
  const double bad[3][6] = {{kNaN, 0, 0, 0, 0, 0}, {1.0, 0, 0, 0, 0, 0}, {0, 0, 0, 1e-3, 0, 0}};
  uint32_t k = 100;
  for (int c = 0; c < 3; ++c) {
    double epa0[4];
    std::memcpy(epa0, n.obc->kin.epa, sizeof epa0);
    const uint32_t nb = n.obc->kin.n_bad_estimate;
    n.obc->att.update = 1u;
    std::memcpy(n.obc->att.se, bad[c], sizeof bad[c]);
    for (uint32_t j = 0; j < 4; ++j, ++k) {
      n.iru();
      n.step(k);
    }
    EXPECT_EQ(n.obc->kin.n_bad_estimate, nb + 1u) << c;
    EXPECT_EQ(n.obc->kin.n_update, 0u) << c;
    EXPECT_EQ(n.obc->att.update, 0u) << c;
    for (int i = 0; i < 4; ++i) EXPECT_NEAR(n.obc->kin.epa[i], epa0[i], 1e-15) << c << i;
    EXPECT_TRUE(allFinite(n.obc->kin.epa, 4)) << c;
    for (double t : n.obc->kin.thetb) EXPECT_EQ(t, 0.0) << c;
  }
}

}  // namespace
