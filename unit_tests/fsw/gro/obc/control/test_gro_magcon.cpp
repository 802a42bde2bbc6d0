// Unit tests: GRO OBC magnetic control law MAGCON (seed Sec 5.2.4.4; digest E sec 2.4, 4 MG-1..MG-6; D-104,
// D-105). Requirements: GRO-5.2.4.4-R2..R13 (R1, the rate and modes, belongs to the executive's schedule).
// Expected values: hand calculations in the comments (decay schedule, HCENT steps, a rounded count), vector
// identities of the cross product, and closed forms of the unloading dynamics dH/dt = -KM 1e-4 |B|^2 HD_perp,
// integrated here with an independent momentum model (torque = dipole x field, tesla = 1e-4 gauss).
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <cstring>
#include <limits>

#include "test_rng.hpp"

extern "C" {
#include "gro_magcon.h"
#include "gro_wheel_geom.h"
}

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kFt = 1.35582;  // the seed's ft lbf s -> N m s (R9)
const double kCb = std::cos(61.0 * kPi / 180.0);

gro_magcon_input_t In(double bx, double by, double bz)
{
    gro_magcon_input_t in{};
    in.be[0] = bx;
    in.be[1] = by;
    in.be[2] = bz;
    in.be_valid = 1u;
    in.cmdmag = 1u;
    return in;
}

gro_magcon_state_t Make(const gro_magcon_cfg_t &c)
{
    gro_magcon_state_t s;
    gro_magcon_init(&s);
    EXPECT_EQ(gro_magcon_load(&s, &c), GRO_MAGCON_OK);
    return s;
}

Eigen::Matrix3d Kbt(const gro_magcon_cfg_t &c)
{
    Eigen::Matrix3d k;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) k(i, j) = c.kbt[i][j];
    return k;
}

// HW giving the body momentum h [ft lbf s] with no null-space part: HW = pinv(A) h, A from the flight geometry
// (checked independently in test_gro_wheel_geom.cpp).
void HwOf(const Eigen::Vector3d &h, double hw[4])
{
    double a[4][3];
    gro_wheel_axes(&GRO_WHEEL_GEOM_DEFAULT, a);
    Eigen::Matrix<double, 3, 4> m;
    for (int j = 0; j < 4; ++j)
        for (int i = 0; i < 3; ++i) m(i, j) = a[j][i];
    const Eigen::Vector4d x = m.transpose() * (m * m.transpose()).inverse() * h;
    for (int j = 0; j < 4; ++j) hw[j] = x[j];
}

}  // namespace

// Default table: valid; KBT is the App. A.6 torquer frame (rows = torquer axes) = ACE AMB to 1e-5 (AMB prints
// sin(phi) sin(theta) as 0.52701 where theta = 48.1842 deg gives 0.527001: the ACE rounding is off in the 5th
// digit; its cos(theta) 0.66674 fixes the angle).
TEST(GroMagcon, DefaultTable)
{
    const gro_magcon_cfg_t &c = GRO_MAGCON_CFG_DEFAULT;
    EXPECT_EQ(gro_magcon_cfg_check(&c), GRO_MAGCON_OK);
    const double amb[3][3] = {{0.66674, 0, -0.74529}, {0.52701, 0.70711, 0.47145}, {0.52701, -0.70711, 0.47145}};
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) EXPECT_NEAR(c.kbt[i][j], amb[i][j], 1e-5);
    EXPECT_LT((Kbt(c) * Kbt(c).transpose() - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff(), 1e-12);
    EXPECT_EQ(c.xtde[0], 1.02228);  // Table 5-2
    gro_magcon_cfg_t d;
    gro_magcon_cfg_default(&d);
    EXPECT_EQ(d.km[2], c.km[2]);
    EXPECT_EQ(d.kbt[1][2], c.kbt[1][2]);
    EXPECT_EQ(d.kmd, c.kmd);
    EXPECT_EQ(d.eadt2, c.eadt2);
    EXPECT_EQ(d.geom.sbetaw, c.geom.sbetaw);
}

// GRO-5.2.4.4-R2 (MG-6): MAGINIT zeroes PEAKP, PEAKN, HCENT, COUNTER and is cleared.
TEST(GroMagcon, InitZeroesMG6)
{
    gro_magcon_state_t s = Make(GRO_MAGCON_CFG_DEFAULT);
    gro_magcon_input_t in = In(0.1, 0.2, -0.1);
    HwOf(Eigen::Vector3d(3, -2, 1), in.hw);
    for (int k = 0; k < 250; ++k) ASSERT_EQ(gro_magcon_step(&s, &in), GRO_MAGCON_OK);
    EXPECT_GT(s.peakp[0], 0.0);
    EXPECT_LT(s.peakn[1], 0.0);
    EXPECT_NE(s.hcent[0], 0.0);
    gro_magcon_request_init(&s);
    EXPECT_EQ(s.maginit, 1u);
    for (double &v : in.hw) v = 0.0;
    ASSERT_EQ(gro_magcon_step(&s, &in), GRO_MAGCON_OK);
    EXPECT_EQ(s.maginit, 0u);
    for (int i = 0; i < 3; ++i) {
        EXPECT_EQ(s.peakp[i], 0.0);
        EXPECT_EQ(s.peakn[i], 0.0);
        EXPECT_EQ(s.hcent[i], 0.0);
        EXPECT_EQ(s.counter[i], 1);  // incremented by this (first) cycle
    }
}

// GRO-5.2.4.4-R3, GRO-5.2.4.4-R4, GRO-5.2.4.4-R9, GRO-5.2.4.4-R10, GRO-5.2.4.4-R11, GRO-5.2.4.4-R12 by hand: KBT =
// I, KM = XTDE = 1, CENFLAG = 0, BE = (0, 0, 0.5) G,
// HW = (2, 2, 2, 2) -> H = (8 cos 61 deg, 0, 0) = 3.878477 ft lbf s, HD_X = 5.258494 N m s,
// M = BE x HD = (0, 0.5 x 5.258494, 0), M_Y = -KM M_Y = -2.629247 -> RND = -3 counts, C.ML = -3 A m^2.
// With FAILW = 1 the same HW gives H_X = 6 cos 61 -> M_Y = -1.971935 -> -2.
TEST(GroMagcon, HandCaseCountsMG3)
{
    gro_magcon_cfg_t c = GRO_MAGCON_CFG_DEFAULT;
    std::memset(c.kbt, 0, sizeof c.kbt);
    for (int i = 0; i < 3; ++i) {
        c.kbt[i][i] = 1.0;
        c.km[i] = 1.0;
        c.xtde[i] = 1.0;
    }
    c.cenflag = 0u;
    gro_magcon_state_t s = Make(c);
    gro_magcon_input_t in = In(0, 0, 0.5);
    for (double &v : in.hw) v = 2.0;
    ASSERT_EQ(gro_magcon_step(&s, &in), GRO_MAGCON_OK);
    EXPECT_NEAR(s.h[0], 8 * kCb, 1e-12);
    EXPECT_NEAR(s.hd[0], 8 * kCb * kFt, 1e-12);
    EXPECT_NEAR(s.m[1], -0.5 * 8 * kCb * kFt, 1e-12);
    EXPECT_EQ(s.m[0], 0.0);
    EXPECT_EQ(s.cnt[0], 0);
    EXPECT_EQ(s.cnt[1], -3);
    EXPECT_EQ(s.cnt[2], 0);
    EXPECT_EQ(s.ml[1], -3.0);
    in.failw = 1u;
    ASSERT_EQ(gro_magcon_step(&s, &in), GRO_MAGCON_OK);
    EXPECT_NEAR(s.m[1], -0.5 * 6 * kCb * kFt, 1e-12);
    EXPECT_EQ(s.cnt[1], -2);
}

// GRO-5.2.4.4-R10 (MG-2): for random BE and H (CENFLAG = 0, small KM: no clamp), M is perpendicular to BE and HD;
// the torque M x B_T (B_T = 1e-4 BE tesla) opposes H (T . H < 0) with |T| = KM 1e-4 |BE|^2 |HD_perp|; the
// torque of the quantised dipole KBT^T C.ML is the same within the count resolution.
TEST(GroMagcon, DipolePerpendicularAndUnloadsMG2)
{
    gro_magcon_cfg_t c = GRO_MAGCON_CFG_DEFAULT;
    c.cenflag = 0u;
    for (double &k : c.km) k = 25.0;
    gro_magcon_state_t s = Make(c);
    testutil::Rng r(5);
    for (int n = 0; n < 200; ++n) {
        gro_magcon_input_t in = In(0.3 * r.Gauss(), 0.3 * r.Gauss(), 0.3 * r.Gauss());
        for (double &b : in.be) b = std::max(-0.9, std::min(0.9, b));
        const Eigen::Vector3d h(20 * r.Gauss(), 20 * r.Gauss(), 20 * r.Gauss());
        HwOf(h, in.hw);
        ASSERT_EQ(gro_magcon_step(&s, &in), GRO_MAGCON_OK);
        const Eigen::Vector3d be(in.be[0], in.be[1], in.be[2]), hd = h * kFt, m(s.m[0], s.m[1], s.m[2]);
        EXPECT_NEAR(m.dot(be), 0.0, 1e-9 * m.norm() * be.norm() + 1e-12);
        EXPECT_NEAR(m.dot(hd), 0.0, 1e-9 * m.norm() * hd.norm() + 1e-12);
        const Eigen::Vector3d t = m.cross(1e-4 * be);
        const Eigen::Vector3d hperp = hd - hd.dot(be.normalized()) * be.normalized();
        EXPECT_LT(t.dot(h), 0.0);
        EXPECT_NEAR(t.norm(), 25.0 * 1e-4 * be.squaredNorm() * hperp.norm(), 1e-9 * t.norm());
        ASSERT_EQ(s.n_clamped, 0u);
        const Eigen::Vector3d ml(s.ml[0], s.ml[1], s.ml[2]);
        const Eigen::Vector3d tq = (Kbt(c).transpose() * ml).cross(1e-4 * be);
        EXPECT_LT((tq - t).norm(), std::sqrt(3.0) * 0.5 / 1.02228 * 1e-4 * be.norm() * 1.0001);
    }
}

// GRO-5.2.4.4-R12, GRO-5.2.4.4-R13 (MG-3): counts = RND(MTORQ XTDE) (round half away from zero), |counts| <= KMD
// (default
// 2047), C.ML = counts / XTDE.
TEST(GroMagcon, QuantisationAndLimitMG3)
{
    gro_magcon_state_t s = Make(GRO_MAGCON_CFG_DEFAULT);
    testutil::Rng r(9);
    uint32_t clamped = 0;
    for (int n = 0; n < 300; ++n) {
        gro_magcon_input_t in = In(0.4 * r.Gauss(), 0.4 * r.Gauss(), 0.4 * r.Gauss());
        for (double &b : in.be) b = std::max(-0.9, std::min(0.9, b));
        HwOf(Eigen::Vector3d(30 * r.Gauss(), 30 * r.Gauss(), 30 * r.Gauss()), in.hw);
        ASSERT_EQ(gro_magcon_step(&s, &in), GRO_MAGCON_OK);
        for (int i = 0; i < 3; ++i) {
            const double x = s.mtorq[i] * 1.02228;
            long expect = std::lround(x);  // half away from zero
            if (expect > 2047) {
                expect = 2047;
                ++clamped;
            }
            if (expect < -2047) {
                expect = -2047;
                ++clamped;
            }
            ASSERT_EQ(s.cnt[i], expect);
            EXPECT_EQ(s.ml[i], s.cnt[i] / 1.02228);
        }
    }
    EXPECT_GT(clamped, 10u);  // the limit was exercised
    EXPECT_EQ(s.n_clamped, clamped);
}

// GRO-5.2.4.4-R13 (MG-4): CMDMAG = 0 (SM) computes but does not send; CMDMAG = 1 (NPM) sends (the schedule of
// R1 is the executive's).
TEST(GroMagcon, CmdmagGatingMG4)
{
    gro_magcon_state_t s = Make(GRO_MAGCON_CFG_DEFAULT);
    gro_magcon_input_t in = In(0.2, 0.1, 0.0);
    HwOf(Eigen::Vector3d(0, 0, 10), in.hw);
    in.cmdmag = 0u;
    ASSERT_EQ(gro_magcon_step(&s, &in), GRO_MAGCON_OK);
    EXPECT_EQ(s.send, 0u);
    EXPECT_EQ(s.cmd_valid, 1u);
    EXPECT_NE(s.cnt[0], 0);
    in.cmdmag = 1u;
    ASSERT_EQ(gro_magcon_step(&s, &in), GRO_MAGCON_OK);
    EXPECT_EQ(s.send, 1u);
}

// GRO-5.2.4.4-R5, GRO-5.2.4.4-R6, GRO-5.2.4.4-R7, GRO-5.2.4.4-R8 (MG-5 schedule, D-104): constant H_X = c = 4 ft
// lbf s, H_Y = -2: COUNTER counts
// every cycle, so the decay happens on cycles 101, 202, 303 (DCYLMT + 1 = 101 apart). On cycle 101: PEAKP_X =
// 4 EADT2, HCENT_X = 0 EADT1 + TSML CENT (4 EADT2 + 0) DCYLMT; between decays PEAKP returns to 4 (H above it).
// HCENT_Y gets the negative peak. A large CENT is clamped at XLIM.
TEST(GroMagcon, DecayScheduleAndCenteringStepMG5)
{
    const gro_magcon_cfg_t &c = GRO_MAGCON_CFG_DEFAULT;
    gro_magcon_state_t s = Make(c);
    gro_magcon_input_t in = In(0.1, 0.1, 0.2);
    HwOf(Eigen::Vector3d(4, -2, 0), in.hw);
    const double step = c.tsml * c.cent * c.dcylmt;  // HCENT increment per unit of PEAKP + PEAKN
    double hc_x = 0.0, hc_y = 0.0;
    for (int k = 1; k <= 303; ++k) {
        ASSERT_EQ(gro_magcon_step(&s, &in), GRO_MAGCON_OK);
        if (k % 101 == 0) {
            hc_x = hc_x * c.eadt1 + step * 4.0 * c.eadt2;
            hc_y = hc_y * c.eadt1 + step * -2.0 * c.eadt2;
            EXPECT_NEAR(s.peakp[0], 4.0 * c.eadt2, 1e-12) << k;
            EXPECT_NEAR(s.peakn[1], -2.0 * c.eadt2, 1e-12) << k;
            EXPECT_EQ(s.counter[0], 0);
        } else {
            EXPECT_NEAR(s.peakp[0], 4.0, 1e-12) << k;
            EXPECT_EQ(s.counter[0], k % 101);
        }
        EXPECT_NEAR(s.hcent[0], hc_x, 1e-15) << k;
        EXPECT_NEAR(s.hcent[1], hc_y, 1e-15) << k;
        EXPECT_NEAR(s.hd[0], (4.0 + hc_x) * kFt, 1e-12);  // CENFLAG = 1
    }
    EXPECT_GT(hc_x, 0.0);
    gro_magcon_cfg_t big = c;
    big.cent = 0.5;
    ASSERT_EQ(gro_magcon_load(&s, &big), GRO_MAGCON_OK);
    for (int k = 0; k < 202; ++k) {
        ASSERT_EQ(gro_magcon_step(&s, &in), GRO_MAGCON_OK);
        ASSERT_LE(std::fabs(s.hcent[0]), c.xlim);
    }
    EXPECT_EQ(s.hcent[0], c.xlim);
    EXPECT_EQ(s.hcent[1], -c.xlim);
}

// D-105 unloading time constant (GRO-5.2.4.4-R10, GRO-5.2.4.4-R12 defaults): H = (20/1.35582, 0, 0) ft lbf s, field
// (0, 0.3, 0) G perpendicular to it, no disturbance: dHD/dt = -KM 1e-4 |B|^2 HD -> tau = 1/(250 x 1e-4 x 0.09) =
// 444.4 s; after 868 cycles (444.4 s) HD = 20/e = 7.358 N m s (Euler at 0.512 s: factor exp(-1.0006)). The
// dipole 250 x 0.3 x 20 = 1500 A m^2 < 2047/1.02228 = 2002 A m^2: no clamp.
TEST(GroMagcon, UnloadingTimeConstantClosedForm)
{
    gro_magcon_cfg_t c = GRO_MAGCON_CFG_DEFAULT;
    c.cenflag = 0u;
    gro_magcon_state_t s = Make(c);
    Eigen::Vector3d hd(20.0, 0, 0);  // N m s
    const Eigen::Vector3d bt(0, 0.3e-4, 0);
    for (int k = 0; k < 868; ++k) {
        gro_magcon_input_t in = In(0, 0.3, 0);
        HwOf(hd / kFt, in.hw);
        ASSERT_EQ(gro_magcon_step(&s, &in), GRO_MAGCON_OK);
        const Eigen::Vector3d ml(s.ml[0], s.ml[1], s.ml[2]);
        hd += (Kbt(c).transpose() * ml).cross(bt) * 0.512;
    }
    EXPECT_EQ(s.n_clamped, 0u);
    EXPECT_NEAR(hd[0], 20.0 * std::exp(-1.0), 0.01 * 7.358);
    EXPECT_LT(std::fabs(hd[1]) + std::fabs(hd[2]), 0.05);
}

// GRO-5.2.4.4-R5..R9 (MG-5 closed loop, D-105): a constant 0.005 N m disturbance along X; the field, 0.3 G,
// rotates in the body Y-Z plane once per 5400 s, so X is always perpendicular to it and the X momentum obeys
// dHD_X/dt = d - KM 1e-4 |B|^2 HD_X exactly: proportional unloading alone holds HD_X = 0.005 / (250 x 1e-4 x
// 0.09) = 2.222 N m s (H_X = 1.639 ft lbf s). With centering the unloader drives H + HCENT there; HCENT steps once
// per 51.712 s by TSML CENT DCYLMT x PEAKP EADT2 (PEAKN stays 0: H_X > 0), less the EADT1 leak:
// dHCENT/dt = CENT (51.2/51.712) EADT2 H_X - (1 - EADT1)/51.712 HCENT = 2.972e-5 H_X - 1.818e-5 HCENT, with
// H_X = 1.639 - HCENT: HCENT -> 1.017 with tau = 20 900 s; at the middle of the 10th orbit (51 300 s) HCENT =
// 0.930, H_X = 0.709 = 43 % of the uncentred offset. Asserted: uncentred mean within 2 % of 1.639, centred ratio
// in [0.38, 0.49]; |HCENT| <= XLIM throughout.
// (A field with a constant component along the disturbance is not in closed form: the momentum along B is only
// removed as B turns, so the offset is larger; that geometry is left to the scenario.)
TEST(GroMagcon, CenteringRemovesBiasOffsetClosedLoopMG5)
{
    double mean[2] = {0, 0};
    for (int cen = 0; cen <= 1; ++cen) {
        gro_magcon_cfg_t c = GRO_MAGCON_CFG_DEFAULT;
        c.cenflag = static_cast<uint8_t>(cen);
        gro_magcon_state_t s = Make(c);
        Eigen::Vector3d hd(0, 0, 0);
        const int per = static_cast<int>(5400.0 / 0.512);
        double sum = 0;
        int n = 0;
        for (int k = 0; k < 10 * per; ++k) {
            const double ph = 2 * kPi * k * 0.512 / 5400.0;
            const Eigen::Vector3d b = 0.3 * Eigen::Vector3d(0.0, std::cos(ph), std::sin(ph));
            gro_magcon_input_t in = In(b[0], b[1], b[2]);
            HwOf(hd / kFt, in.hw);
            ASSERT_EQ(gro_magcon_step(&s, &in), GRO_MAGCON_OK);
            ASSERT_LE(std::fabs(s.hcent[0]), c.xlim);
            const Eigen::Vector3d ml(s.ml[0], s.ml[1], s.ml[2]);
            hd += ((Kbt(c).transpose() * ml).cross(1e-4 * b) + Eigen::Vector3d(0.005, 0, 0)) * 0.512;
            if (k >= 9 * per) {
                sum += hd[0] / kFt;
                ++n;
            }
        }
        mean[cen] = sum / n;
    }
    EXPECT_NEAR(mean[0], 1.639, 0.02 * 1.639);
    EXPECT_GT(mean[1], 0.38 * mean[0]);
    EXPECT_LT(mean[1], 0.49 * mean[0]);
}

// Bad input: BE invalid / NaN / > 1 G, HW NaN / implausible: skipped (law state unchanged), commands zeroed,
// counted; FAILW > 4: last accepted used, counted.
TEST(GroMagcon, BadInputZeroedStateKept)
{
    gro_magcon_state_t s = Make(GRO_MAGCON_CFG_DEFAULT);
    gro_magcon_input_t good = In(0.2, -0.1, 0.15);
    HwOf(Eigen::Vector3d(5, -3, 2), good.hw);
    for (int k = 0; k < 50; ++k) ASSERT_EQ(gro_magcon_step(&s, &good), GRO_MAGCON_OK);
    const gro_magcon_state_t before = s;
    for (int bad = 0; bad < 5; ++bad) {
        gro_magcon_input_t in = good;
        if (bad == 0) in.be_valid = 0u;
        if (bad == 1) in.be[1] = kNaN;
        if (bad == 2) in.be[2] = 1.5;
        if (bad == 3) in.hw[2] = kNaN;
        if (bad == 4) in.hw[0] = 500.0;
        EXPECT_EQ(gro_magcon_step(&s, &in), GRO_MAGCON_EINVAL) << bad;
        for (int i = 0; i < 3; ++i) {
            EXPECT_EQ(s.cnt[i], 0);
            EXPECT_EQ(s.ml[i], 0.0);
            EXPECT_EQ(s.peakp[i], before.peakp[i]);
            EXPECT_EQ(s.peakn[i], before.peakn[i]);
            EXPECT_EQ(s.hcent[i], before.hcent[i]);
            EXPECT_EQ(s.counter[i], before.counter[i]);
        }
        EXPECT_EQ(s.send, 0u);
    }
    EXPECT_EQ(s.n_bad_field, 3u);
    EXPECT_EQ(s.n_bad_hw, 2u);
    gro_magcon_input_t f = good;
    f.failw = 3u;
    ASSERT_EQ(gro_magcon_step(&s, &f), GRO_MAGCON_OK);
    f.failw = 9u;
    ASSERT_EQ(gro_magcon_step(&s, &f), GRO_MAGCON_OK);
    EXPECT_EQ(s.failw, 3u);
    EXPECT_EQ(s.n_bad_failw, 1u);
    EXPECT_EQ(gro_magcon_step(&s, nullptr), GRO_MAGCON_EINVAL);
}

// Validated load: out-of-range gains and limits rejected whole, the active table unchanged, counted.
TEST(GroMagcon, LoadRejectsOutOfRange)
{
    gro_magcon_state_t s;
    gro_magcon_init(&s);
    gro_magcon_cfg_t active = GRO_MAGCON_CFG_DEFAULT;
    active.km[1] = 200.0;
    ASSERT_EQ(gro_magcon_load(&s, &active), GRO_MAGCON_OK);
    const gro_magcon_cfg_t before = s.cfg;
    int n = 0;
    auto reject = [&](const char *what, void (*mut)(gro_magcon_cfg_t &)) {
        gro_magcon_cfg_t c = GRO_MAGCON_CFG_DEFAULT;
        mut(c);
        EXPECT_EQ(gro_magcon_load(&s, &c), GRO_MAGCON_EINVAL) << what;
        ++n;
        EXPECT_EQ(std::memcmp(&s.cfg, &before, sizeof before), 0) << what;
    };
    reject("KM NaN", [](gro_magcon_cfg_t &c) { c.km[0] = kNaN; });
    reject("KM 0", [](gro_magcon_cfg_t &c) { c.km[2] = 0.0; });
    reject("KM huge", [](gro_magcon_cfg_t &c) { c.km[1] = 1e5; });
    reject("KBT not a rotation", [](gro_magcon_cfg_t &c) { c.kbt[1][1] = 0.9; });
    reject("XTDE 0", [](gro_magcon_cfg_t &c) { c.xtde[0] = 0.0; });
    reject("KMD 4096", [](gro_magcon_cfg_t &c) { c.kmd = 4096; });
    reject("KMD 0", [](gro_magcon_cfg_t &c) { c.kmd = 0; });
    reject("CENFLAG 2", [](gro_magcon_cfg_t &c) { c.cenflag = 2u; });
    reject("DCYLMT 0", [](gro_magcon_cfg_t &c) { c.dcylmt = 0; });
    reject("EADT2 > 1", [](gro_magcon_cfg_t &c) { c.eadt2 = 1.01; });
    reject("EADT1 0", [](gro_magcon_cfg_t &c) { c.eadt1 = 0.0; });
    reject("XLIM < 0", [](gro_magcon_cfg_t &c) { c.xlim = -1.0; });
    reject("TSML 0", [](gro_magcon_cfg_t &c) { c.tsml = 0.0; });
    reject("geometry", [](gro_magcon_cfg_t &c) { c.geom.calphaw = 0.9; });
    EXPECT_EQ(s.n_rejected_loads, static_cast<uint32_t>(n));
    EXPECT_EQ(s.cfg.km[1], 200.0);
}
