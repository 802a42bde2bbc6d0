// Unit tests: GRO OBC star tracker data processing STARDAT (seed Sec 5.2.1.3); digest C sec 2.4, sec 5
// T-STARDAT-1..6, T-FHST-E2E (STARAVG -> STARDAT). STARAVG's own tests: test_gro_staravg.cpp.
// Requirements: GRO-5.2.1.3-R1..R11 (and GRO-5.2.1.6-R2..R4, R9 in the end-to-end case).
// Expected values: hand calculations written out in the comments, closed forms (exact tangent, normalised
// LOS), the App. A.8 mountings written out here, and for the end-to-end case tracker counts made by hand from
// the bus definition (digest I sec 1.1, K17; KST from fsw/icd/gen/gro_icd_scales.h). The simulator's FHST
// model meets STARAVG/STARDAT only in unit_tests/hil/test_gro_sensor_chain.cpp.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <cstdint>
#include <limits>

#include "gro_icd.h"
#include "gro_icd_scales.h"
#include "test_rng.hpp"

extern "C" {
#include "gro_staravg.h"
#include "gro_stardat.h"
}

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;
constexpr double kKst = GRO_ICD_FHST1_FHST1_H_SCALE;  // 3.3937e-5 rad = 7 arcsec, gro.dbc FHSTn_H/V factor
static_assert(GRO_ICD_FHST1_FHST1_V_SCALE == kKst && GRO_ICD_FHST2_FHST2_H_SCALE == kKst &&
                  GRO_ICD_FHST2_FHST2_V_SCALE == kKst,
              "FHST LSBs differ");
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
const double kR = 1.0 / std::sqrt(2.0);

// App. A.8 body -> tracker matrices, rows = tracker axes in body (D-054), written out independently.
Eigen::Matrix3d Mount(int m)
{
    Eigen::Matrix3d M;
    if (m == 0) {
        M << -kR, -kR, 0.0, 0.0, 0.0, 1.0, -kR, kR, 0.0;
    } else {
        M << -kR, kR, 0.0, 0.0, 0.0, -1.0, -kR, -kR, 0.0;
    }
    return M;
}

// Exact LOS in tracker axes for angles (phi = H, theta = V): (-tan theta, tan phi, 1)/|.|.
Eigen::Vector3d ExactLos(double phi, double theta)
{
    return Eigen::Vector3d(-std::tan(theta), std::tan(phi), 1.0).normalized();
}

gro_stardat_input_t ZeroInput()
{
    gro_stardat_input_t in{};
    return in;
}

Eigen::Vector3d LosBody(const gro_stardat_state_t &s)
{
    const Eigen::Vector3d xt(s.xt[0], s.xt[1], s.xt[2]), yt(s.yt[0], s.yt[1], s.yt[2]), zt(s.zt[0], s.zt[1], s.zt[2]);
    return s.xsc * xt + s.ysc * yt + s.zsc * zt;
}

gro_staravg_input_t Frame(int16_t h, int16_t v, uint8_t star, int16_t mag = 250, int8_t temp = 20)
{
    gro_staravg_input_t f{};
    f.h = h;
    f.v = v;
    f.star = star;
    f.mag = mag;
    f.temp = temp;
    return f;
}

}  // namespace

// GRO-5.2.1.3-R1: executes every 32.768 s (ATTEST cycle) = 256 bus ticks of 128 ms.
TEST(GroStardat, StardatPeriod_R1)
{
    // Verifies: GRO-5.2.1.3-R1
    EXPECT_EQ(GRO_STARDAT_PERIOD_MS, 32768u);
    EXPECT_EQ(GRO_STARDAT_PERIOD_MS / 128u, 256u);
}

// T-STARDAT-2, GRO-5.2.1.3-R3: coefficient vector e_n at (H, V, X) = (2, 3, 5) gives the n-th monomial:
// 1, V=3, H=2, X=5, V2=9, VH=6, VX=15, H2=4, HX=10, X2=25, V3=27, V2H=18, V2X=45, VH2=12, VHX=30, VX2=75,
// H3=8, H2X=20, HX2=50. Argument order: 1st = H slot (c3), 2nd = V slot (c2).
TEST(GroStardat, PolynomialMonomials_R3)
{
    // Verifies: GRO-5.2.1.3-R3
    const double expect[19] = {1, 3, 2, 5, 9, 6, 15, 4, 10, 25, 27, 18, 45, 12, 30, 75, 8, 20, 50};
    for (int n = 0; n < 19; ++n) {
        double c[19] = {0};
        c[n] = 1.0;
        EXPECT_EQ(gro_stardat_poly(2.0, 3.0, 5.0, c), expect[n]) << "c" << (n + 1);
    }
    double all[19];
    double sum = 0.0;
    for (int n = 0; n < 19; ++n) {
        all[n] = 1.0;
        sum += expect[n];
    }
    EXPECT_EQ(gro_stardat_poly(2.0, 3.0, 5.0, all), sum);  // 365
    EXPECT_EQ(sum, 365.0);
    EXPECT_EQ(gro_stardat_poly(2.0, 3.0, 5.0, nullptr), 0.0);
}

// T-STARDAT-1, GRO-5.2.1.3-R10: defaults = BASD zero except the self coefficients A3*, B2*, C3*, D2*, EB3*,
// FB2*, EH3*, FH2*, EV3*, FV2* = 1; the used coefficients are then all 0, HHM3 = H, VVM3 = V, PHIM = KST H.
TEST(GroStardat, IdentityDefaults_R10)
{
    // Verifies: GRO-5.2.1.3-R10
    gro_stardat_state_t s;
    gro_stardat_init(&s);
    ASSERT_EQ(gro_stardat_cfg_check(&s.cfg), GRO_STARDAT_CFG_OK);
    EXPECT_EQ(s.cfg.kst, kKst);
    for (int p = 0; p < 10; ++p) {
        const int self = (p % 2 == 0) ? 2 : 1;  // H sets: c3; V sets: c2
        for (int m = 0; m < 2; ++m) {
            for (int n = 0; n < 19; ++n) {
                EXPECT_EQ(s.cfg.basd[p][m][n], n == self ? 1.0 : 0.0) << p << " " << m << " " << n;
                EXPECT_EQ(s.coef[p][m][n], 0.0);
            }
        }
    }
    gro_stardat_input_t in = ZeroInput();
    in.h[0] = 1234.25;
    in.v[0] = -567.5;
    in.ts[0] = 20.0;
    in.is[0] = 310.0;
    in.bes[0] = 0.3;
    in.mds[1] = 500.0;
    gro_stardat_step(&s, &in, 0);
    ASSERT_EQ(s.valid, 1u);
    EXPECT_EQ(s.w.hhm3, 1234.25);
    EXPECT_EQ(s.w.vvm3, -567.5);
    EXPECT_EQ(s.w.phim, kKst * 1234.25);
    EXPECT_EQ(s.w.thetam, kKst * -567.5);
    EXPECT_EQ(s.is, 310.0);
}

// GRO-5.2.1.3-R10 and R4..R8: each polynomial set is applied in its own step with the "BASD - 1.0"
// convention. With the other nine sets at identity, a self coefficient of 1.5 in an H set gives
// HHM3 = 1.5 H (V untouched), in a V set VVM3 = 1.5 V; the used coefficient is 0.5, the stored BASD 1.5.
TEST(GroStardat, SelfCoefficientMinusOneEverySet_R10_R4_R8)
{
    // Verifies: GRO-5.2.1.3-R10 GRO-5.2.1.3-R4 GRO-5.2.1.3-R5 GRO-5.2.1.3-R6 GRO-5.2.1.3-R7 GRO-5.2.1.3-R8
    const double H = 200.0, V = -120.0;
    for (int p = 0; p < 10; ++p) {
        gro_stardat_state_t s;
        gro_stardat_init(&s);
        gro_stardat_cfg_t c = s.cfg;
        const bool hset = (p % 2 == 0);
        c.basd[p][1][hset ? 2 : 1] = 1.5;
        ASSERT_EQ(gro_stardat_load(&s, &c), GRO_STARDAT_CFG_OK);
        EXPECT_EQ(s.cfg.basd[p][1][hset ? 2 : 1], 1.5);
        EXPECT_EQ(s.coef[p][1][hset ? 2 : 1], 0.5);
        EXPECT_EQ(s.coef[p][0][hset ? 2 : 1], 0.0);  // FHST 1 untouched
        gro_stardat_input_t in = ZeroInput();
        in.h[1] = H;
        in.v[1] = V;
        gro_stardat_step(&s, &in, 1);
        ASSERT_EQ(s.valid, 1u);
        EXPECT_DOUBLE_EQ(s.w.hhm3, hset ? 1.5 * H : H) << "set " << p;
        EXPECT_DOUBLE_EQ(s.w.vvm3, hset ? V : 1.5 * V) << "set " << p;
        // the step of set p is the first one that differs from its input
        const double hstep[5] = {s.w.hht, s.w.hhi, s.w.hhm1, s.w.hhm2, s.w.hhm3};
        const double vstep[5] = {s.w.vvt, s.w.vvi, s.w.vvm1, s.w.vvm2, s.w.vvm3};
        for (int k = 0; k < 5; ++k) {
            const bool after = k >= p / 2;
            EXPECT_DOUBLE_EQ(hstep[k], (hset && after) ? 1.5 * H : H) << "set " << p << " step " << k;
            EXPECT_DOUBLE_EQ(vstep[k], (!hset && after) ? 1.5 * V : V) << "set " << p << " step " << k;
        }
    }
}

// GRO-5.2.1.3-R2, R4..R8, R10: a non-trivial coefficient case for FHST 2, every step by hand.
// H = 100, V = -50, TS = 20, IS = 300, BES = (0.2, -0.1, 0.3) G, MDS = (100, -200, 50) counts.
//  1 A1* = 2, A3* = 1.01, A4* = 0.1:   HHT = 100 + 2 + 0.01*100 + 0.1*20          = 105
//    B2* = 0.98, B8* = 1e-4:            VVT = -50 - 0.02*(-50) + 1e-4*100^2        = -48
//  2 C4* = 0.01, C6* = 1e-3 (V H):      HHI = 105 + 0.01*300 + 1e-3*(-48)*105      = 102.96
//    D1* = -1, D17* = 1e-6 (H^3):       VVI = -48 - 1 + 1e-6*105^3                 = -47.842375
//  3 FHST 2 axes XT = (-1,1,0)/r2, YT = (0,0,-1), ZT = (-1,-1,0)/r2:
//    BHF = -0.3/r2, BVF = -0.3, BBF = -0.1/r2; KF_XX = 1e-4, KF_YZ = 3e-4, KF_ZY = -1e-4:
//    BHT = BHF + 0.01, BVT = -0.3 + 0.015 = -0.285, BBT = BBF + 0.02
//    EB4* = 100:                        HHM1 = HHI + 100 BBT
//    FB7* = 0.5 (V X):                  VVM1 = VVI + 0.5 VVI BBT
//  4 EH4* = 10, EH10* = 5 (X^2):        HHM2 = HHM1 + 10 BHT + 5 BHT^2
//    FH2* = 1.002, FH9* = -0.01 (H X):  VVM2 = VVM1 + 0.002 VVM1 - 0.01 HHM1 BHT
//  5 EV19* = 1e-3 (H X^2):              HHM3 = HHM2 + 1e-3 HHM2 BVT^2
//    FV4* = -20, FV16* = 2 (V X^2):     VVM3 = VVM2 - 20 BVT + 2 VVM2 BVT^2
TEST(GroStardat, HandCalculatedCalibrationChain_R4_R8)
{
    // Verifies: GRO-5.2.1.3-R2 GRO-5.2.1.3-R4 GRO-5.2.1.3-R5 GRO-5.2.1.3-R6 GRO-5.2.1.3-R7 GRO-5.2.1.3-R8 GRO-5.2.1.3-R9 GRO-5.2.1.3-R10 GRO-5.2.1.3-R11
    gro_stardat_state_t s;
    gro_stardat_init(&s);
    gro_stardat_cfg_t c = s.cfg;
    const int m = 1;
    c.basd[GRO_STARDAT_A][m][0] = 2.0;
    c.basd[GRO_STARDAT_A][m][2] = 1.01;
    c.basd[GRO_STARDAT_A][m][3] = 0.1;
    c.basd[GRO_STARDAT_B][m][1] = 0.98;
    c.basd[GRO_STARDAT_B][m][7] = 1e-4;
    c.basd[GRO_STARDAT_C][m][3] = 0.01;
    c.basd[GRO_STARDAT_C][m][5] = 1e-3;
    c.basd[GRO_STARDAT_D][m][0] = -1.0;
    c.basd[GRO_STARDAT_D][m][16] = 1e-6;
    c.basd[GRO_STARDAT_EB][m][3] = 100.0;
    c.basd[GRO_STARDAT_FB][m][6] = 0.5;
    c.basd[GRO_STARDAT_EH][m][3] = 10.0;
    c.basd[GRO_STARDAT_EH][m][9] = 5.0;
    c.basd[GRO_STARDAT_FH][m][1] = 1.002;
    c.basd[GRO_STARDAT_FH][m][8] = -0.01;
    c.basd[GRO_STARDAT_EV][m][18] = 1e-3;
    c.basd[GRO_STARDAT_FV][m][3] = -20.0;
    c.basd[GRO_STARDAT_FV][m][15] = 2.0;
    c.kf[m][0][0] = 1e-4;
    c.kf[m][1][2] = 3e-4;
    c.kf[m][2][1] = -1e-4;
    ASSERT_EQ(gro_stardat_load(&s, &c), GRO_STARDAT_CFG_OK);

    gro_stardat_input_t in = ZeroInput();
    in.h[1] = 100.0;
    in.v[1] = -50.0;
    in.ts[1] = 20.0;
    in.is[1] = 300.0;
    in.h[0] = 7.0;  // FHST 1 values must not be used
    in.v[0] = 9.0;
    in.bes[0] = 0.2;
    in.bes[1] = -0.1;
    in.bes[2] = 0.3;
    in.mds[0] = 100.0;
    in.mds[1] = -200.0;
    in.mds[2] = 50.0;
    gro_stardat_step(&s, &in, 1);
    ASSERT_EQ(s.valid, 1u);
    EXPECT_EQ(s.fhst, 1u);

    const double tol = 1e-12;
    EXPECT_NEAR(s.w.hht, 105.0, tol);
    EXPECT_NEAR(s.w.vvt, -48.0, tol);
    EXPECT_NEAR(s.w.hhi, 102.96, tol);
    EXPECT_NEAR(s.w.vvi, -47.842375, tol);
    const double bhf = -0.3 * kR, bvf = -0.3, bbf = -0.1 * kR;
    const double bht = bhf + 0.01, bvt = -0.285, bbt = bbf + 0.02;
    EXPECT_NEAR(s.w.bhf, bhf, tol);
    EXPECT_NEAR(s.w.bvf, bvf, tol);
    EXPECT_NEAR(s.w.bbf, bbf, tol);
    EXPECT_NEAR(s.w.bht, bht, tol);
    EXPECT_NEAR(s.w.bvt, bvt, tol);
    EXPECT_NEAR(s.w.bbt, bbt, tol);
    const double hhm1 = 102.96 + 100.0 * bbt;
    const double vvm1 = -47.842375 + 0.5 * -47.842375 * bbt;
    EXPECT_NEAR(s.w.hhm1, hhm1, tol);
    EXPECT_NEAR(s.w.vvm1, vvm1, tol);
    const double hhm2 = hhm1 + 10.0 * bht + 5.0 * bht * bht;
    const double vvm2 = vvm1 + 0.002 * vvm1 - 0.01 * hhm1 * bht;
    EXPECT_NEAR(s.w.hhm2, hhm2, tol);
    EXPECT_NEAR(s.w.vvm2, vvm2, tol);
    const double hhm3 = hhm2 + 1e-3 * hhm2 * bvt * bvt;
    const double vvm3 = vvm2 - 20.0 * bvt + 2.0 * vvm2 * bvt * bvt;
    EXPECT_NEAR(s.w.hhm3, hhm3, tol);
    EXPECT_NEAR(s.w.vvm3, vvm3, tol);
    // R8: counts -> rad; R9: LOS = exact (-tan theta, tan phi, 1)/|.| to the series error (angles ~3e-3 rad)
    EXPECT_NEAR(s.w.phim, kKst * hhm3, 1e-16);
    EXPECT_NEAR(s.w.thetam, kKst * vvm3, 1e-16);
    const Eigen::Vector3d los = ExactLos(kKst * hhm3, kKst * vvm3);
    EXPECT_NEAR(s.xsc, los.x(), 1e-13);
    EXPECT_NEAR(s.ysc, los.y(), 1e-13);
    EXPECT_NEAR(s.zsc, los.z(), 1e-13);
    // R11: IS and FHST 2 axes out
    EXPECT_EQ(s.is, 300.0);
    EXPECT_NEAR(s.xt[0], -kR, 1e-15);
    EXPECT_NEAR(s.xt[1], kR, 1e-15);
    EXPECT_EQ(s.yt[2], -1.0);
    EXPECT_NEAR(s.zt[1], -kR, 1e-15);

    // same call for FHST 1 (identity defaults): HHM3 = H = 7, VVM3 = V = 9
    gro_stardat_step(&s, &in, 0);
    EXPECT_EQ(s.fhst, 0u);
    EXPECT_EQ(s.w.hhm3, 7.0);
    EXPECT_EQ(s.w.vvm3, 9.0);
    EXPECT_EQ(s.is, 0.0);
}

// T-STARDAT-5, GRO-5.2.1.3-R6..R8: which field drives which step. Axes XT = x, YT = y, ZT = z (body).
// BES = (0.3, 0, 0), KF = 0 -> BHT = 0.3, BVT = BBT = 0; EH4* = 1 -> HHM2 = HHM1 + 0.3.
// KF_XX = 1e-3, MDS = (100, 0, 0) -> BHT = 0.4 -> HHM2 = HHM1 + 0.4.
// BES = (0.1, 0.2, 0.3): EB4* = 1 adds BBT = 0.3 in step 3, EV4* = 10 adds 10 BVT = 2 in step 5,
// FH4* = -1 subtracts BHT = 0.1 from V in step 4.
TEST(GroStardat, FieldComponentsPerStep_R6_R7_R8)
{
    // Verifies: GRO-5.2.1.3-R6 GRO-5.2.1.3-R7 GRO-5.2.1.3-R8
    gro_stardat_state_t s;
    gro_stardat_init(&s);
    gro_stardat_cfg_t c = s.cfg;
    for (int i = 0; i < 3; ++i) {
        c.xt[0][i] = (i == 0) ? 1.0 : 0.0;
        c.yt[0][i] = (i == 1) ? 1.0 : 0.0;
        c.zt[0][i] = (i == 2) ? 1.0 : 0.0;
    }
    c.basd[GRO_STARDAT_EH][0][3] = 1.0;
    ASSERT_EQ(gro_stardat_load(&s, &c), GRO_STARDAT_CFG_OK);
    gro_stardat_input_t in = ZeroInput();
    in.h[0] = 10.0;
    in.v[0] = 20.0;
    in.bes[0] = 0.3;
    gro_stardat_step(&s, &in, 0);
    ASSERT_EQ(s.valid, 1u);
    EXPECT_NEAR(s.w.bht, 0.3, 1e-15);
    EXPECT_EQ(s.w.bvt, 0.0);
    EXPECT_EQ(s.w.bbt, 0.0);
    EXPECT_NEAR(s.w.hhm2, s.w.hhm1 + 0.3, 1e-12);
    EXPECT_NEAR(s.w.hhm3, 10.3, 1e-12);

    c.kf[0][0][0] = 1e-3;
    ASSERT_EQ(gro_stardat_load(&s, &c), GRO_STARDAT_CFG_OK);
    in.mds[0] = 100.0;
    gro_stardat_step(&s, &in, 0);
    EXPECT_NEAR(s.w.bht, 0.4, 1e-15);
    EXPECT_NEAR(s.w.hhm3, 10.4, 1e-12);

    c.kf[0][0][0] = 0.0;
    c.basd[GRO_STARDAT_EH][0][3] = 0.0;
    c.basd[GRO_STARDAT_EB][0][3] = 1.0;
    c.basd[GRO_STARDAT_EV][0][3] = 10.0;
    c.basd[GRO_STARDAT_FH][0][3] = -1.0;
    ASSERT_EQ(gro_stardat_load(&s, &c), GRO_STARDAT_CFG_OK);
    in.mds[0] = 0.0;
    in.bes[0] = 0.1;
    in.bes[1] = 0.2;
    in.bes[2] = 0.3;
    gro_stardat_step(&s, &in, 0);
    EXPECT_NEAR(s.w.hhm1, 10.3, 1e-12);
    EXPECT_NEAR(s.w.hhm2, 10.3, 1e-12);
    EXPECT_NEAR(s.w.hhm3, 12.3, 1e-12);
    EXPECT_NEAR(s.w.vvm1, 20.0, 1e-12);
    EXPECT_NEAR(s.w.vvm2, 19.9, 1e-12);
    EXPECT_NEAR(s.w.vvm3, 19.9, 1e-12);
}

// T-STARDAT-3, GRO-5.2.1.3-R9: THETAM = 0.05, PHIM = -0.03 -> XSC = -0.0499567364, YSC = -0.0299580473,
// ZSC = 0.9983019783 (digest values); |LOS| - 1 = -3.7e-11; vs the exact normalised LOS < 1e-9.
TEST(GroStardat, LosSeries_R9)
{
    // Verifies: GRO-5.2.1.3-R9
    gro_stardat_state_t s;
    gro_stardat_init(&s);
    gro_stardat_input_t in = ZeroInput();
    in.h[0] = -0.03 / kKst;
    in.v[0] = 0.05 / kKst;
    gro_stardat_step(&s, &in, 0);
    ASSERT_EQ(s.valid, 1u);
    EXPECT_NEAR(s.w.phim, -0.03, 1e-15);
    EXPECT_NEAR(s.w.thetam, 0.05, 1e-15);
    EXPECT_NEAR(s.xsc, -0.0499567364, 1e-10);
    EXPECT_NEAR(s.ysc, -0.0299580473, 1e-10);
    EXPECT_NEAR(s.zsc, 0.9983019783, 1e-10);
    const double norm = std::sqrt(s.xsc * s.xsc + s.ysc * s.ysc + s.zsc * s.zsc);
    EXPECT_NEAR(norm - 1.0, -3.7e-11, 0.1e-11);
    const Eigen::Vector3d ex = ExactLos(-0.03, 0.05);
    EXPECT_NEAR(s.xsc, ex.x(), 1e-9);
    EXPECT_NEAR(s.ysc, ex.y(), 1e-9);
    EXPECT_NEAR(s.zsc, ex.z(), 1e-9);
}

// T-STARDAT-4, GRO-5.2.1.3-R9: tangent series at 0.07 rad (TFOV edge): TPHI - tan(0.07) = -17/315 0.07^7
// = -4.45e-10 (first omitted term).
TEST(GroStardat, TangentSeriesErrorAtFieldEdge_R9)
{
    // Verifies: GRO-5.2.1.3-R9
    gro_stardat_state_t s;
    gro_stardat_init(&s);
    gro_stardat_input_t in = ZeroInput();
    in.h[1] = 0.07 / kKst;
    in.v[1] = -0.07 / kKst;
    gro_stardat_step(&s, &in, 1);
    ASSERT_EQ(s.valid, 1u);
    EXPECT_NEAR(s.w.tphi - std::tan(0.07), -4.45e-10, 0.02e-10);
    EXPECT_NEAR(s.w.ttheta - std::tan(-0.07), 4.45e-10, 0.02e-10);
    EXPECT_NEAR(-17.0 / 315.0 * std::pow(0.07, 7), -4.45e-10, 0.01e-10);
}

// Identity round trip (brief, T-FHST-E2E without the bus), GRO-5.2.1.3-R2, R9, R11: a body direction ->
// tracker axes by the App. A.8 mounting -> H = atan2(y, z)/KST, V = atan2(-x, z)/KST (D-054 / K17 count
// definition) -> STARDAT -> LOS rotated back with the output XT, YT, ZT = the body direction to the series
// error (<= 1e-8 inside the 4 deg field). Both trackers, centre, edges, corners.
TEST(GroStardat, IdentityRoundTripBodyDirection_R9_R11)
{
    // Verifies: GRO-5.2.1.3-R2 GRO-5.2.1.3-R9 GRO-5.2.1.3-R11
    gro_stardat_state_t s;
    gro_stardat_init(&s);
    const double hv[][2] = {{0.0, 0.0}, {0.5, -1.2}, {3.9, 3.9}, {-3.9, 2.0}, {-2.5, -3.95}, {1e-3, 0.0}};
    for (int m = 0; m < 2; ++m) {
        for (const auto &a : hv) {
            // body direction: tracker-frame LOS built from the angles, then rotated to body
            const Eigen::Vector3d s_t = ExactLos(a[0] * kDeg, a[1] * kDeg);
            const Eigen::Vector3d s_b = Mount(m).transpose() * s_t;
            const Eigen::Vector3d t = Mount(m) * s_b;  // forward: body -> tracker
            gro_stardat_input_t in = ZeroInput();
            in.h[m] = std::atan2(t.y(), t.z()) / kKst;
            in.v[m] = std::atan2(-t.x(), t.z()) / kKst;
            gro_stardat_step(&s, &in, static_cast<unsigned>(m));
            ASSERT_EQ(s.valid, 1u);
            const Eigen::Vector3d b = LosBody(s);
            EXPECT_LT((b - s_b).norm(), 1e-8) << m << " " << a[0] << " " << a[1];
        }
    }
}

// GRO-5.2.1.3-R2, R11: the default axes equal the App. A.8 mountings written out here (FHST 1: ZT in the X-Y
// plane 45 deg from -X and +Y, YT = +Z_B, XT = YT x ZT = (-1, -1, 0)/r2; FHST 2: ZT 45 deg from -X and -Y,
// YT = -Z_B, XT = (-1, 1, 0)/r2). The simulator's mountings are held to the same defaults in
// GroSensorChain.FhstMountingsMatchStardatDefaults.
TEST(GroStardat, DefaultAxesMatchAppAMountings_R11)
{
    // Verifies: GRO-5.2.1.3-R2 GRO-5.2.1.3-R11
    gro_stardat_cfg_t c;
    gro_stardat_cfg_default(&c);
    for (int m = 0; m < 2; ++m) {
        const Eigen::Matrix3d M = Mount(m);
        EXPECT_NEAR(M.determinant(), 1.0, 1e-15);
        EXPECT_LT((M * M.transpose() - Eigen::Matrix3d::Identity()).norm(), 1e-15);
        for (int i = 0; i < 3; ++i) {
            EXPECT_NEAR(c.xt[m][i], M(0, i), 1e-15);
            EXPECT_NEAR(c.yt[m][i], M(1, i), 1e-15);
            EXPECT_NEAR(c.zt[m][i], M(2, i), 1e-15);
        }
    }
}

// T-STARDAT-6, GRO-5.2.1.3-R2, R11: m selects H, V, TS, IS, the coefficient column and the axes.
// FHST 1: A1* = 5 -> HHM3 = H1 + 5; FHST 2: A1* = -7 -> HHM3 = H2 - 7; A4* = 0.5 on FHST 2 only -> + 0.5 TS2.
TEST(GroStardat, FhstSelection_R2)
{
    // Verifies: GRO-5.2.1.3-R2 GRO-5.2.1.3-R11
    gro_stardat_state_t s;
    gro_stardat_init(&s);
    gro_stardat_cfg_t c = s.cfg;
    c.basd[GRO_STARDAT_A][0][0] = 5.0;
    c.basd[GRO_STARDAT_A][1][0] = -7.0;
    c.basd[GRO_STARDAT_A][1][3] = 0.5;
    ASSERT_EQ(gro_stardat_load(&s, &c), GRO_STARDAT_CFG_OK);
    gro_stardat_input_t in = ZeroInput();
    in.h[0] = 100.0;
    in.v[0] = 200.0;
    in.ts[0] = 10.0;
    in.is[0] = 111.0;
    in.h[1] = -300.0;
    in.v[1] = -400.0;
    in.ts[1] = 30.0;
    in.is[1] = 222.0;
    gro_stardat_step(&s, &in, 0);
    EXPECT_EQ(s.w.hhm3, 105.0);
    EXPECT_EQ(s.w.vvm3, 200.0);
    EXPECT_EQ(s.is, 111.0);
    EXPECT_EQ(s.yt[2], 1.0);
    gro_stardat_step(&s, &in, 1);
    EXPECT_EQ(s.w.hhm3, -300.0 - 7.0 + 15.0);
    EXPECT_EQ(s.w.vvm3, -400.0);
    EXPECT_EQ(s.is, 222.0);
    EXPECT_EQ(s.yt[2], -1.0);
}

// Bad input: m > 1, NaN/Inf inputs, overflowing calibration, angle beyond the limit -> counted, outputs held,
// valid = 0, never NaN.
TEST(GroStardat, StardatBadInputsCountedAndHeld)
{
    // Verifies: GRO-5.2.1.3-R2 GRO-5.2.1.3-R9
    gro_stardat_state_t s;
    gro_stardat_init(&s);
    gro_stardat_input_t in = ZeroInput();
    in.h[0] = 100.0;
    in.v[0] = -100.0;
    gro_stardat_step(&s, &in, 0);
    ASSERT_EQ(s.valid, 1u);
    const double x0 = s.xsc, y0 = s.ysc, z0 = s.zsc;
    gro_stardat_step(&s, &in, 2);
    gro_stardat_step(&s, &in, 0xFFFFFFFFu);
    EXPECT_EQ(s.n_bad_input, 2u);
    EXPECT_EQ(s.valid, 0u);
    in.h[0] = kNaN;
    gro_stardat_step(&s, &in, 0);
    in.h[0] = 100.0;
    in.ts[0] = std::numeric_limits<double>::infinity();
    gro_stardat_step(&s, &in, 0);
    in.ts[0] = 0.0;
    in.bes[2] = kNaN;
    gro_stardat_step(&s, &in, 0);
    in.bes[2] = 0.0;
    in.mds[1] = -std::numeric_limits<double>::infinity();
    gro_stardat_step(&s, &in, 0);
    in.mds[1] = 0.0;
    in.is[0] = kNaN;
    gro_stardat_step(&s, &in, 0);
    in.is[0] = 0.0;
    EXPECT_EQ(s.n_bad_input, 7u);
    EXPECT_EQ(s.xsc, x0);
    EXPECT_EQ(s.ysc, y0);
    EXPECT_EQ(s.zsc, z0);
    // PHIM beyond 0.2 rad: H = 2047 with A3* = 3 -> HHT = 6141 -> 0.208 rad
    gro_stardat_cfg_t c = s.cfg;
    c.basd[GRO_STARDAT_A][0][2] = 3.0;
    ASSERT_EQ(gro_stardat_load(&s, &c), GRO_STARDAT_CFG_OK);
    in.h[0] = 2047.0;
    gro_stardat_step(&s, &in, 0);
    EXPECT_EQ(s.n_range, 1u);
    EXPECT_EQ(s.valid, 0u);
    // overflow: A8* = 1e308 (H^2) -> Inf
    c.basd[GRO_STARDAT_A][0][2] = 1.0;
    c.basd[GRO_STARDAT_A][0][7] = 1e308;
    ASSERT_EQ(gro_stardat_load(&s, &c), GRO_STARDAT_CFG_OK);
    gro_stardat_step(&s, &in, 0);
    EXPECT_EQ(s.n_range, 2u);
    EXPECT_TRUE(std::isfinite(s.xsc) && std::isfinite(s.ysc) && std::isfinite(s.zsc));
    EXPECT_EQ(s.xsc, x0);
    // NULL pointers
    const uint32_t n = s.n_cycles;
    gro_stardat_step(&s, nullptr, 0);
    gro_stardat_step(nullptr, &in, 0);
    EXPECT_EQ(s.n_cycles, n);
    gro_stardat_init(nullptr);
    gro_stardat_cfg_default(nullptr);
}

// Validated load: NaN coefficient, KST out of (0, 1e-3], non-unit / non-orthogonal / left-handed axes are
// refused and the previous set stays in use.
TEST(GroStardat, StardatConfigLoadValidated)
{
    // Verifies: GRO-5.2.1.3-R10
    gro_stardat_state_t s;
    gro_stardat_init(&s);
    gro_stardat_cfg_t good = s.cfg;
    good.basd[GRO_STARDAT_A][0][0] = 3.0;  // recognisable offset
    ASSERT_EQ(gro_stardat_load(&s, &good), GRO_STARDAT_CFG_OK);

    gro_stardat_cfg_t c = good;
    c.basd[GRO_STARDAT_FV][1][18] = kNaN;
    EXPECT_EQ(gro_stardat_load(&s, &c), GRO_STARDAT_CFG_NONFINITE);
    c = good;
    c.kf[1][2][2] = std::numeric_limits<double>::infinity();
    EXPECT_EQ(gro_stardat_load(&s, &c), GRO_STARDAT_CFG_NONFINITE);
    c = good;
    c.zt[0][0] = kNaN;
    EXPECT_EQ(gro_stardat_load(&s, &c), GRO_STARDAT_CFG_NONFINITE);
    const double ksts[] = {0.0, -kKst, 1.1e-3, kNaN};
    for (double k : ksts) {
        c = good;
        c.kst = k;
        EXPECT_NE(gro_stardat_load(&s, &c), GRO_STARDAT_CFG_OK) << k;
    }
    c = good;
    c.xt[1][0] *= 1.01;  // not unit
    EXPECT_EQ(gro_stardat_load(&s, &c), GRO_STARDAT_CFG_AXES);
    c = good;
    for (int i = 0; i < 3; ++i) {
        c.yt[0][i] = -c.yt[0][i];  // left-handed
    }
    EXPECT_EQ(gro_stardat_load(&s, &c), GRO_STARDAT_CFG_AXES);
    c = good;
    c.zt[1][0] = c.xt[1][0];  // ZT = XT: unit but not orthogonal
    c.zt[1][1] = c.xt[1][1];
    c.zt[1][2] = c.xt[1][2];
    EXPECT_EQ(gro_stardat_load(&s, &c), GRO_STARDAT_CFG_AXES);
    EXPECT_EQ(gro_stardat_load(&s, nullptr), GRO_STARDAT_CFG_NULL);
    EXPECT_EQ(gro_stardat_load(nullptr, &good), GRO_STARDAT_CFG_NULL);
    EXPECT_EQ(s.n_load_rejected, 11u);
    EXPECT_EQ(s.n_load_ok, 1u);
    gro_stardat_input_t in = ZeroInput();
    in.h[0] = 10.0;
    gro_stardat_step(&s, &in, 0);
    EXPECT_EQ(s.w.hhm3, 13.0);  // still the good set
    EXPECT_EQ(s.cfg.kst, kKst);
}

// T-FHST-E2E, GRO-5.2.1.6-R2..R4, GRO-5.2.1.3-R2, R9, R11, with counts made by hand: a star at a known body
// direction -> tracker axes by the App. A.8 mounting written out here -> the bus count definition (digest I
// sec 1.1, K17: H = round(atan2(y, z)/KST), V = round(atan2(-x, z)/KST), KST = 3.3937e-5 rad) -> FHSTn frame
// packed and unpacked with the generated ICD code -> STARAVG (4 cycles) -> STARDAT with the averaged counts ->
// LOS rotated to body by XT, YT, ZT. The star is placed at tracker angles (H, V) = (phi, theta), so
// atan2(y, z) = phi and atan2(-x, z) = theta exactly, and by hand:
//   1 deg = 0.017453293/3.3937e-5 = 514.285 -> 514;   -2 deg = -1028.570 -> -1029;
//   -3.5 deg = -1799.998 -> -1800;   3 deg = 1542.855 -> 1543;   0 -> 0.
// With the identity calibration the body direction is reproduced to the count quantisation: each axis within
// half a count, so the angle error <= sqrt(2)/2 KST = 2.4e-5 rad.
// (The simulator's tracker encoder through the same path: GroSensorChain.FhstSimulatorBusStaravgStardat.)
TEST(GroStardat, EndToEndBusStaravgStardat)
{
    // Verifies: GRO-5.2.1.6-R2 GRO-5.2.1.6-R3 GRO-5.2.1.6-R4 GRO-5.2.1.6-R9 GRO-5.2.1.3-R2 GRO-5.2.1.3-R9 GRO-5.2.1.3-R11
    const double dirs[][2] = {{1.0, -2.0}, {-3.5, 3.0}, {0.0, 0.0}};
    const int16_t counts[][2] = {{514, -1029}, {-1800, 1543}, {0, 0}};
    for (int unit = 1; unit <= 2; ++unit) {
        for (int n = 0; n < 3; ++n) {
            const double *d = dirs[n];
            const Eigen::Vector3d s_b = Mount(unit - 1).transpose() * ExactLos(d[0] * kDeg, d[1] * kDeg);
            const Eigen::Vector3d t = Mount(unit - 1) * s_b;  // body -> tracker
            const double h = std::round(std::atan2(t.y(), t.z()) / kKst);
            const double v = std::round(std::atan2(-t.x(), t.z()) / kKst);
            ASSERT_EQ(h, counts[n][0]) << unit << " " << d[0];
            ASSERT_EQ(v, counts[n][1]) << unit << " " << d[1];
            uint8_t buf[8] = {0};
            gro_staravg_input_t fr{};
            if (unit == 1) {
                gro_icd_fhst1_t f{};
                f.fhst1_h = counts[n][0];
                f.fhst1_v = counts[n][1];
                f.fhst1_mag = 312;  // 3.12 mag in 0.01 mag
                f.fhst1_star = 1u;
                f.fhst1_track = 1u;
                f.fhst1_power = 1u;
                f.fhst1_shutter = 1u;
                f.fhst1_temp = 21;
                ASSERT_EQ(gro_icd_fhst1_pack(buf, &f, sizeof buf), 8);
                gro_icd_fhst1_t r{};
                ASSERT_EQ(gro_icd_fhst1_unpack(&r, buf, sizeof buf), 0);
                fr = Frame(r.fhst1_h, r.fhst1_v, r.fhst1_star, r.fhst1_mag, r.fhst1_temp);
            } else {
                gro_icd_fhst2_t f{};
                f.fhst2_h = counts[n][0];
                f.fhst2_v = counts[n][1];
                f.fhst2_mag = 312;
                f.fhst2_star = 1u;
                f.fhst2_track = 1u;
                f.fhst2_power = 1u;
                f.fhst2_shutter = 1u;
                f.fhst2_temp = 21;
                ASSERT_EQ(gro_icd_fhst2_pack(buf, &f, sizeof buf), 8);
                gro_icd_fhst2_t r{};
                ASSERT_EQ(gro_icd_fhst2_unpack(&r, buf, sizeof buf), 0);
                fr = Frame(r.fhst2_h, r.fhst2_v, r.fhst2_star, r.fhst2_mag, r.fhst2_temp);
            }
            EXPECT_EQ(fr.h, counts[n][0]);
            EXPECT_EQ(fr.v, counts[n][1]);
            gro_staravg_state_t avg;
            gro_staravg_init(&avg);
            for (uint32_t k = 0; k < 4; ++k) {
                gro_staravg_input_t in[2] = {Frame(0, 0, 0), Frame(0, 0, 0)};
                in[unit - 1] = fr;
                gro_staravg_step(&avg, in, k);
            }
            const gro_staravg_unit_t &u = avg.u[unit - 1];
            ASSERT_EQ(u.ivasd, 1u);
            EXPECT_EQ(u.fhha, static_cast<double>(counts[n][0]));  // four equal samples
            EXPECT_EQ(u.fhva, static_cast<double>(counts[n][1]));
            EXPECT_EQ(u.fhm, 312);
            EXPECT_EQ(u.fht, 21);

            gro_stardat_state_t sd;
            gro_stardat_init(&sd);
            gro_stardat_input_t in = ZeroInput();
            const unsigned m = static_cast<unsigned>(unit - 1);
            in.h[m] = u.fhha;
            in.v[m] = u.fhva;
            in.ts[m] = u.fht;
            in.is[m] = u.fhm;
            gro_stardat_step(&sd, &in, m);
            ASSERT_EQ(sd.valid, 1u);
            const Eigen::Vector3d b = LosBody(sd);
            const double ang = std::atan2(b.cross(s_b).norm(), b.dot(s_b));
            EXPECT_LE(ang, 1.01 * 0.5 * std::sqrt(2.0) * kKst) << unit << " " << d[0] << " " << d[1];
            EXPECT_EQ(sd.is, 312.0);
        }
    }
}

// GRO-5.2.1.6-R2..R4, GRO-5.2.1.3-R2, R9, R11: the same chain for random star directions over the tracker field
// (|H|, |V| < 3.9 deg, inside the +-2047-count register) on a random tracker (the test RNG, SplitMix64): counts by
// the K17 rule, STARAVG (4 cycles), STARDAT, LOS to body; the body direction within 1.01 sqrt(2)/2 KST.
TEST(GroStardat, RandomDirectionsStaravgStardat)
{
    // Verifies: GRO-5.2.1.6-R2 GRO-5.2.1.6-R4 GRO-5.2.1.3-R2 GRO-5.2.1.3-R9 GRO-5.2.1.3-R11
    testutil::Rng rng(0xF457u);
    for (int n = 0; n < 500; ++n) {
        const unsigned m = rng.P(0.5) ? 1u : 0u;
        const double phi = rng.U(-3.9, 3.9) * kDeg, theta = rng.U(-3.9, 3.9) * kDeg;
        const Eigen::Vector3d s_b = Mount(static_cast<int>(m)).transpose() * ExactLos(phi, theta);
        const Eigen::Vector3d t = Mount(static_cast<int>(m)) * s_b;
        const double h = std::round(std::atan2(t.y(), t.z()) / kKst);
        const double v = std::round(std::atan2(-t.x(), t.z()) / kKst);
        ASSERT_LE(std::fabs(h), 2047.0);
        ASSERT_LE(std::fabs(v), 2047.0);
        gro_staravg_state_t avg;
        gro_staravg_init(&avg);
        for (uint32_t k = 0; k < 4; ++k) {
            gro_staravg_input_t in[2] = {Frame(0, 0, 0), Frame(0, 0, 0)};
            in[m] = Frame(static_cast<int16_t>(h), static_cast<int16_t>(v), 1);
            gro_staravg_step(&avg, in, k);
        }
        const gro_staravg_unit_t &u = avg.u[m];
        ASSERT_EQ(u.ivasd, 1u);
        gro_stardat_state_t sd;
        gro_stardat_init(&sd);
        gro_stardat_input_t in = ZeroInput();
        in.h[m] = u.fhha;
        in.v[m] = u.fhva;
        in.ts[m] = u.fht;
        in.is[m] = u.fhm;
        gro_stardat_step(&sd, &in, m);
        ASSERT_EQ(sd.valid, 1u);
        const Eigen::Vector3d b = LosBody(sd);
        const double ang = std::atan2(b.cross(s_b).norm(), b.dot(s_b));
        ASSERT_LE(ang, 1.01 * 0.5 * std::sqrt(2.0) * kKst) << m << " " << phi / kDeg << " " << theta / kDeg;
    }
}
