// Unit tests: GRO OBC ATTEST measurement processing (seed Sec 5.2.3.4, L4358-4835; digest D sec 2.4.8-2.4.11,
// sec 3 V19-V27). Requirements: GRO-5.2.3.4-R6 (reset part), -R12..R34. gro_attmeas is the one owner of the sensor
// selection (ST1, the FHST pointer, the FSS flag, TRY) and of the star-identification bookkeeping (NFAIL, LSTID,
// NFOV, SCP11); the selection tests that were gro_attest's are here (same assertions, same requirement IDs).
// Expected values: closed forms and hand calculations written out in the comments, independent Eigen geometry
// (attitude matrix of digest D sec 0 written out here, exact aberration u' = (u + v/c)/|u + v/c|), central
// differences of the residual for the sensitivity rows, and the real BSC5 stars of the generated table.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <vector>

extern "C" {
#include "gro_attmeas.h"
#include "gro_stardat.h"
#include "gro_star_table.h"
}

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;
constexpr double kC = 299792.458;  // km/s
constexpr double kKst = 3.3937e-5;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
const double kR = 1.0 / std::sqrt(2.0);

using V3 = Eigen::Vector3d;
using M3 = Eigen::Matrix3d;

// App. A.8 FHST mountings, rows = XT, YT, ZT in body (gro_stardat.h defaults, written out independently).
M3 Mount(int m)
{
    M3 M;
    if (m == 0) {
        M << -kR, -kR, 0.0, 0.0, 0.0, 1.0, -kR, kR, 0.0;
    } else {
        M << -kR, kR, 0.0, 0.0, 0.0, -1.0, -kR, -kR, 0.0;
    }
    return M;
}

// Digest D sec 0 attitude matrix A(q), ECI -> body, q4 scalar.
M3 Att(const double q[4])
{
    const double q1 = q[0], q2 = q[1], q3 = q[2], q4 = q[3];
    M3 A;
    A << q1 * q1 - q2 * q2 - q3 * q3 + q4 * q4, 2 * (q1 * q2 + q3 * q4), 2 * (q1 * q3 - q2 * q4),
        2 * (q1 * q2 - q3 * q4), -q1 * q1 + q2 * q2 - q3 * q3 + q4 * q4, 2 * (q2 * q3 + q1 * q4),
        2 * (q1 * q3 + q2 * q4), 2 * (q2 * q3 - q1 * q4), -q1 * q1 - q2 * q2 + q3 * q3 + q4 * q4;
    return A;
}

// Quaternion (q4 scalar) of a passive ECI -> body matrix A; checked against Att().
void QuatOf(const M3 &A, double q[4])
{
    const Eigen::Quaterniond e(M3(A.transpose()));
    q[0] = e.x();
    q[1] = e.y();
    q[2] = e.z();
    q[3] = e.w();
    EXPECT_LT((Att(q) - A).cwiseAbs().maxCoeff(), 1e-12);
}

// Passive matrix C(psi) from the estimated to the true body frame: v_true = C v_est, C ~ I - [psi x].
M3 ErrRot(const V3 &psi)
{
    if (psi.norm() == 0.0) return M3::Identity();
    return Eigen::AngleAxisd(psi.norm(), psi.normalized()).toRotationMatrix().transpose();
}

// A with A u = b_body (unit vectors), extra freedom fixed by a reference pair (p ECI -> c body).
M3 Pointing(const V3 &u, const V3 &b, const V3 &p_hint, const V3 &c_hint)
{
    const V3 e1 = u.normalized(), e2 = (p_hint - p_hint.dot(e1) * e1).normalized(), e3 = e1.cross(e2);
    const V3 f1 = b.normalized(), f2 = (c_hint - c_hint.dot(f1) * f1).normalized(), f3 = f1.cross(f2);
    M3 E, F;
    E << e1, e2, e3;
    F << f1, f2, f3;
    return F * E.transpose();
}

V3 Lsi(int idx) { return V3(gro_star_table[idx].lsi[0], gro_star_table[idx].lsi[1], gro_star_table[idx].lsi[2]); }

gro_attmeas_input_t BaseInput(const M3 &A)
{
    gro_attmeas_input_t in;
    std::memset(&in, 0, sizeof(in));
    QuatOf(A, in.sepa);
    in.sixs[0] = 1.0;
    in.pm11[0][0] = in.pm11[1][1] = in.pm11[2][2] = 1e-10;  // VS1 -> VLOW (R20 hand value below)
    in.staru[0] = in.staru[1] = 1;
    return in;
}

// STARDAT output for FHST m seeing body direction L (identity calibration: XSC = XT.L, YSC = YT.L).
gro_attmeas_star_t StarOut(int m, const V3 &L, double is)
{
    const M3 M = Mount(m);
    gro_attmeas_star_t st;
    st.xsc = M.row(0).dot(L);
    st.ysc = M.row(1).dot(L);
    st.is = is;
    for (int k = 0; k < 3; ++k) {
        st.xt[k] = M(0, k);
        st.yt[k] = M(1, k);
        st.zt[k] = M(2, k);
    }
    return st;
}

V3 Row(const M3 &M, int r) { return V3(M(r, 0), M(r, 1), M(r, 2)); }

// Estimated attitude putting Sirius (table entry 0) on FHST 1 at tracker coordinates (x, y, 1)/|.|.
M3 SiriusAttitude(double x, double y)
{
    const M3 M = Mount(0);
    const V3 l_trk = V3(x, y, 1.0).normalized();
    const V3 l_body = M.transpose() * l_trk;
    return Pointing(Lsi(0), l_body, V3(0, 0, 1), Row(M, 1));
}

class GroObcAttmeas : public ::testing::Test {
  protected:
    void SetUp() override { gro_attmeas_init(&s); }
    gro_attmeas_state_t s;
    gro_attmeas_meas_t out;
};

// ------------------------------------------------------------------------------------------- aberration

// GRO-5.2.3.4-R15: XSA = CI XT.VAV. Earth orbital speed 29.78 km/s along XT: 29.78/299792.458 = 9.9335e-5 rad
// = 20.49 arcsec (the classical aberration constant 20.5"). GROV 7.6 km/s along YT: YSA = 2.5351e-5 rad.
TEST_F(GroObcAttmeas, AberrationSizeClosedFormR15)
{
    const M3 A = SiriusAttitude(0.0, 0.0);
    gro_attmeas_input_t in = BaseInput(A);
    const M3 M = Mount(0);
    const V3 vexs = A.transpose() * (29.78 * Row(M, 0)), vxs = A.transpose() * (7.6 * Row(M, 1));
    for (int k = 0; k < 3; ++k) {
        in.vexs[k] = vexs[k];
        in.vxs[k] = vxs[k];
    }
    const gro_attmeas_star_t st = StarOut(0, A * Lsi(0), -146.0);
    ASSERT_EQ(gro_attmeas_fhst(&s, &in, 0, &st, &out), GRO_ATTMEAS_OK);
    EXPECT_NEAR(out.xsa, 29.78 / kC, 1e-15);
    EXPECT_NEAR(out.xsa / kPi * 648000.0, 20.49, 0.01);
    EXPECT_NEAR(out.ysa, 7.6 / kC, 1e-15);
    EXPECT_NEAR(out.obs[0], -29.78 / kC, 1e-15);  // XS = XSC - XSA with XSC = 0
}

// GRO-5.2.3.4-R15, -R16: the first-order correction recovers the true LOS from the exact aberrated one
// u' = (u + v/c)/|u + v/c|; error bound |XS| |v|/c (digest D sec 2.4.9: 0.07 * 1e-4 = 7e-6 rad) for v along
// the boresight, second order (< 1e-8) for v across it.
TEST_F(GroObcAttmeas, AberrationAgainstExactDirection)
{
    const M3 A = M3::Identity();
    gro_attmeas_input_t in = BaseInput(A);
    const M3 M = Mount(0);
    const V3 u = M.transpose() * V3(0.05, -0.03, 1.0).normalized();  // true LOS, body = ECI
    struct Case {
        V3 v;
        double tol;
    } cases[] = {{30.0 * Row(M, 2), 7e-6}, {30.0 * Row(M, 0), 1e-6}, {V3(10.0, -20.0, 25.0), 7e-6}};
    for (const Case &c : cases) {
        for (int k = 0; k < 3; ++k) in.vexs[k] = c.v[k];
        const V3 up = (u + c.v / kC).normalized();
        const gro_attmeas_star_t st = StarOut(0, up, 300.0);
        ASSERT_EQ(gro_attmeas_fhst(&s, &in, 0, &st, &out), GRO_ATTMEAS_OK);
        EXPECT_NEAR(out.obs[0], Row(M, 0).dot(u), c.tol);
        EXPECT_NEAR(out.obs[1], Row(M, 1).dot(u), c.tol);
        EXPECT_GT(std::fabs(st.xsc - Row(M, 0).dot(u)) + std::fabs(st.ysc - Row(M, 1).dot(u)), 5e-6);
    }
}

// ------------------------------------------------------------------------------------------- time delay

// GRO-5.2.3.4-R18, -R17: star on the boresight (LS = ZT), WU = 1e-3 YT rad/s, TMD = 0.384 s.
// LR = LS x WU = 1e-3 ZT x YT = -1e-3 XT -> XSD = 0.384 * (-1e-3) = -3.84e-4, YSD = 0.
// The body has turned: the current LOS is ZT - 3.84e-4 XT (normalised), where Sirius is placed, so the
// identification succeeds with z ~ 0; H1 must be the pre-correction XT x ZT = -YT (R17), not XT x LS_now.
TEST_F(GroObcAttmeas, TimeDelayHandCalculationR18)
{
    const double d = -0.384e-3;
    const M3 A = SiriusAttitude(d, 0.0);
    gro_attmeas_input_t in = BaseInput(A);
    const M3 M = Mount(0);
    const V3 wu = 1e-3 * Row(M, 1);
    for (int k = 0; k < 3; ++k) in.wu[k] = wu[k];
    const gro_attmeas_star_t st = StarOut(0, Row(M, 2), -146.0);  // stale measurement: on the boresight
    ASSERT_EQ(gro_attmeas_fhst(&s, &in, 0, &st, &out), GRO_ATTMEAS_OK);
    EXPECT_NEAR(out.xsd, -3.84e-4, 1e-15);
    EXPECT_NEAR(out.ysd, 0.0, 1e-15);
    EXPECT_EQ(out.isc, -1);  // new star first (R24)
    ASSERT_EQ(gro_attmeas_fhst(&s, &in, 0, &st, &out), GRO_ATTMEAS_OK);
    ASSERT_EQ(out.vsd, 1);
    EXPECT_NEAR(out.obs[0], -3.84e-4, 1e-15);
    EXPECT_NEAR(out.z[0], 0.0, 1e-10);  // -3.84e-4 vs -3.84e-4/sqrt(1 + 1.47e-7): 3e-11
    EXPECT_NEAR(out.z[1], 0.0, 1e-12);
    const V3 h1(out.h[0][0], out.h[0][1], out.h[0][2]);
    EXPECT_LT((h1 + Row(M, 1)).cwiseAbs().maxCoeff(), 1e-15);
    // WU = 0 -> no correction
    for (int k = 0; k < 3; ++k) in.wu[k] = 0.0;
    ASSERT_EQ(gro_attmeas_fhst(&s, &in, 0, &st, &out), GRO_ATTMEAS_OK);
    EXPECT_EQ(out.xsd, 0.0);
    EXPECT_EQ(out.ysd, 0.0);
}

// --------------------------------------------------------------------------------- star identification

// GRO-5.2.3.4-R21..R24 with the real catalogue: Sirius (HR 2491, entry 1) at (0.01, -0.02) on FHST 1, true
// attitude off the estimate by psi = (2, -1, 3)e-5 rad. Cycle 1: new star (ISC = -1, LSTID = 1, no update);
// cycle 2: ISC = 1, Z = XT.(A_true u) - XT.(A_est u) computed here, HR 2491.
TEST_F(GroObcAttmeas, StarIdAcceptsTheRightStarR22R24)
{
    const M3 A = SiriusAttitude(0.01, -0.02);
    const V3 psi(2e-5, -1e-5, 3e-5);
    const M3 At = ErrRot(psi) * A;
    const gro_attmeas_input_t in = BaseInput(A);
    const gro_attmeas_star_t st = StarOut(0, At * Lsi(0), -146.0);
    ASSERT_EQ(gro_attmeas_fhst(&s, &in, 0, &st, &out), GRO_ATTMEAS_OK);
    EXPECT_EQ(out.isc, -1);
    EXPECT_EQ(out.vsd, 0);
    EXPECT_EQ(out.reason[0], GRO_ATTMEAS_R_NEW_STAR);
    EXPECT_EQ(s.lstid[0], 1);
    EXPECT_EQ(s.nfail[0], 0);
    ASSERT_EQ(gro_attmeas_fhst(&s, &in, 0, &st, &out), GRO_ATTMEAS_OK);
    ASSERT_EQ(out.vsd, 1);
    EXPECT_EQ(out.isc, 1);
    EXPECT_EQ(out.istr, 1);
    EXPECT_EQ(out.hr, 2491);
    EXPECT_EQ(out.ienupd, 1);
    const M3 M = Mount(0);
    EXPECT_NEAR(out.z[0], Row(M, 0).dot(At * Lsi(0)) - Row(M, 0).dot(A * Lsi(0)), 1e-15);
    EXPECT_NEAR(out.z[1], Row(M, 1).dot(At * Lsi(0)) - Row(M, 1).dot(A * Lsi(0)), 1e-15);
    EXPECT_NEAR(out.pred[0], Row(M, 0).dot(A * Lsi(0)), 1e-15);
    // linearisation (digest D V25): z ~= H psi within 1e-3 relative (second order ~ |psi| |z|)
    for (int k = 0; k < 2; ++k) {
        const double hz = out.h[k][0] * psi[0] + out.h[k][1] * psi[1] + out.h[k][2] * psi[2];
        EXPECT_NEAR(out.z[k], hz, 1e-3 * std::fabs(out.z[k]) + 1e-12);
        for (int j = 3; j < 6; ++j) EXPECT_EQ(out.h[k][j], 0.0);
    }
    EXPECT_EQ(out.r[0], 2.35e-9);  // RTP = 5e-4 < RLM -> RL (R19)
    EXPECT_EQ(out.r[1], out.r[0]);
}

// GRO-5.2.3.4-R22, -R23: wrong magnitude, wrong position, the mirror image behind the tracker: all rejected,
// NFAIL counts, LSTID = -1.
TEST_F(GroObcAttmeas, StarIdRejectsAWrongStarR22R23)
{
    const M3 A = SiriusAttitude(0.0, 0.0);
    const gro_attmeas_input_t in = BaseInput(A);
    // magnitude 5.00 at Sirius' place: no V 4.5..5.5 star within VS1 of Sirius
    gro_attmeas_star_t st = StarOut(0, A * Lsi(0), 500.0);
    ASSERT_EQ(gro_attmeas_fhst(&s, &in, 0, &st, &out), GRO_ATTMEAS_OK);
    EXPECT_EQ(out.vsd, 0);
    EXPECT_EQ(out.isc, 0);
    EXPECT_EQ(out.reason[0], GRO_ATTMEAS_R_NO_MATCH);
    EXPECT_EQ(s.nfail[0], 1);
    EXPECT_EQ(s.lstid[0], -1);
    // band edges inclusive: IS = ISL = -196 and ISU = -96 accepted (as a new star)
    st.is = -196.0;
    ASSERT_EQ(gro_attmeas_fhst(&s, &in, 0, &st, &out), GRO_ATTMEAS_OK);
    EXPECT_EQ(out.isc, -1);
    st.is = -96.0;
    ASSERT_EQ(gro_attmeas_fhst(&s, &in, 0, &st, &out), GRO_ATTMEAS_OK);
    EXPECT_EQ(out.isc, 1);
    st.is = -95.0;
    ASSERT_EQ(gro_attmeas_fhst(&s, &in, 0, &st, &out), GRO_ATTMEAS_OK);
    EXPECT_EQ(out.isc, 0);
    // right magnitude, 2 VLOW = 3e-4 rad off in X: outside the window
    const M3 M = Mount(0);
    st = StarOut(0, (M.transpose() * V3(3e-4, 0.0, 1.0)).normalized(), -146.0);
    ASSERT_EQ(gro_attmeas_fhst(&s, &in, 0, &st, &out), GRO_ATTMEAS_OK);
    EXPECT_EQ(out.isc, 0);
    EXPECT_EQ(s.nfail[0], 2);
    // the mirror image: A with Sirius at -ZT (behind); tracker reports XSC = YSC = 0 -> the X/Y test alone
    // would accept it, the hemisphere test (decision) rejects it
    const M3 Ab = Pointing(Lsi(0), -Row(M, 2), V3(0, 0, 1), Row(M, 1));
    const gro_attmeas_input_t inb = BaseInput(Ab);
    st = StarOut(0, Row(M, 2), -146.0);
    ASSERT_EQ(gro_attmeas_fhst(&s, &inb, 0, &st, &out), GRO_ATTMEAS_OK);
    EXPECT_EQ(out.isc, 0);
    EXPECT_EQ(s.lstid[0], -1);
}

// GRO-5.2.3.4-R22, -R23: two real catalogue stars inside one window (VS1 = VHIGH = 5e-3 rad): ambiguous,
// ISC >= 2, no measurement, NFAIL += 1, LSTID = -1. The pair is found here by brute force over the table.
TEST_F(GroObcAttmeas, StarIdRejectsAnAmbiguousMatchR23)
{
    int ia = -1, ib = -1;
    for (unsigned i = 0; i < GRO_STAR_TABLE_N && ia < 0; ++i) {
        for (unsigned j = i + 1; j < GRO_STAR_TABLE_N; ++j) {
            const double sep = std::acos(std::min(1.0, Lsi((int)i).dot(Lsi((int)j))));
            const int lo = std::max(gro_star_table[i].isl, gro_star_table[j].isl);
            const int hi = std::min(gro_star_table[i].isu, gro_star_table[j].isu);
            if (sep > 2e-4 && sep < 4e-3 && lo <= hi) {
                ia = (int)i;
                ib = (int)j;
                break;
            }
        }
    }
    ASSERT_GE(ia, 0) << "no close pair in the catalogue";
    const int is = std::max(gro_star_table[ia].isl, gro_star_table[ib].isl);
    const V3 mid = (Lsi(ia) + Lsi(ib)).normalized();
    const M3 M = Mount(0);
    const M3 A = Pointing(mid, Row(M, 2), V3(0, 0, 1), Row(M, 1));
    gro_attmeas_input_t in = BaseInput(A);
    in.pm11[0][0] = 1e-2;  // window -> VHIGH
    const gro_attmeas_star_t st = StarOut(0, Row(M, 2), (double)is);
    s.lstid[0] = ia + 1;
    ASSERT_EQ(gro_attmeas_fhst(&s, &in, 0, &st, &out), GRO_ATTMEAS_OK);
    EXPECT_EQ(out.vs1, 5e-3);
    EXPECT_GE(out.isc, 2);
    EXPECT_EQ(out.vsd, 0);
    EXPECT_EQ(out.reason[0], GRO_ATTMEAS_R_AMBIGUOUS);
    EXPECT_EQ(s.nfail[0], 1);
    EXPECT_EQ(s.lstid[0], -1);
    EXPECT_EQ(s.n_id_ambig, 1u);
}

// GRO-5.2.3.4-R20: SCP11 = max frexp exponent + 1, VS1 = KS 2^((SCP11 - SCP11I)/2), KS = 1.5e-4, SCP11I = -31.
TEST_F(GroObcAttmeas, AcceptanceWindowR20)
{
    double p[3][3] = {{0}};
    p[0][0] = 0.75 * std::ldexp(1.0, -31);  // exponent -31 (m = 0.75) -> SCP11 = -30 = SCP11I + 1
    EXPECT_NEAR(gro_attmeas_window(&s.cfg, p), 1.5e-4 * std::sqrt(2.0), 1e-18);
    p[1][2] = -0.75 * std::ldexp(1.0, -30);  // |off-diagonal| larger: exponent -30 -> d = 2 -> 2 KS
    EXPECT_NEAR(gro_attmeas_window(&s.cfg, p), 3.0e-4, 1e-18);
    double q[3][3] = {{0}};
    q[2][2] = 2.1e-10;  // (3")^2: 0.9 * 2^-32 -> SCP11 = -31 -> VS1 = KS
    EXPECT_NEAR(gro_attmeas_window(&s.cfg, q), 1.5e-4, 1e-18);
    q[2][2] = 1e-2;
    EXPECT_EQ(gro_attmeas_window(&s.cfg, q), 5e-3);  // clamp VHIGH
    q[2][2] = 1e-20;
    EXPECT_EQ(gro_attmeas_window(&s.cfg, q), 1.5e-4);  // clamp VLOW
    double z[3][3] = {{0}};
    EXPECT_EQ(gro_attmeas_window(&s.cfg, z), 1.5e-4);  // all zero -> VLOW (decision)
    z[0][1] = kNaN;
    EXPECT_EQ(gro_attmeas_window(&s.cfg, z), 5e-3);  // bad covariance -> widest window
}

// GRO-5.2.3.4-R19: RTP = XS^2 + YS^2 > RLM (1.22e-3) -> RU. Star at 0.04 rad off centre: RTP = 1.6e-3.
TEST_F(GroObcAttmeas, NoiseVarianceR19)
{
    const M3 A = SiriusAttitude(0.04, 0.0);
    const gro_attmeas_input_t in = BaseInput(A);
    const gro_attmeas_star_t st = StarOut(0, A * Lsi(0), -146.0);
    s.lstid[0] = 1;
    ASSERT_EQ(gro_attmeas_fhst(&s, &in, 0, &st, &out), GRO_ATTMEAS_OK);
    ASSERT_EQ(out.vsd, 1);
    EXPECT_EQ(out.r[0], 5.29e-9);
    EXPECT_EQ(out.r[1], 5.29e-9);
}

// ------------------------------------------------------------------------------------- sensitivity rows

// GRO-5.2.3.4-R17: h = (XT x LS, 0), (YT x LS, 0) equals dZ/dpsi by central differences (eps = 1e-6) of the
// residual computed by the module on measurements generated here from A_true = C(psi) A_est.
TEST_F(GroObcAttmeas, FhstSensitivityMatchesNumericalDerivativeR17)
{
    const M3 A = SiriusAttitude(0.03, -0.02);
    const gro_attmeas_input_t in = BaseInput(A);
    s.lstid[0] = 1;
    gro_attmeas_star_t st = StarOut(0, A * Lsi(0), -146.0);
    ASSERT_EQ(gro_attmeas_fhst(&s, &in, 0, &st, &out), GRO_ATTMEAS_OK);
    ASSERT_EQ(out.vsd, 1);
    const gro_attmeas_meas_t h0 = out;
    const double eps = 1e-6;
    for (int i = 0; i < 3; ++i) {
        double zp[2], zm[2];
        for (int sgn = -1; sgn <= 1; sgn += 2) {
            V3 psi = V3::Zero();
            psi[i] = sgn * eps;
            st = StarOut(0, ErrRot(psi) * A * Lsi(0), -146.0);
            ASSERT_EQ(gro_attmeas_fhst(&s, &in, 0, &st, &out), GRO_ATTMEAS_OK);
            ASSERT_EQ(out.vsd, 1);
            (sgn > 0 ? zp : zm)[0] = out.z[0];
            (sgn > 0 ? zp : zm)[1] = out.z[1];
        }
        for (int k = 0; k < 2; ++k) {
            EXPECT_NEAR(h0.h[k][i], (zp[k] - zm[k]) / (2 * eps), 1e-8) << "row " << k << " col " << i;
        }
    }
}

// GRO-5.2.3.4-R30..R33: FSS rows by central differences; Sun seen by head 2 at tan a = 0.2, tan b = -0.1.
TEST_F(GroObcAttmeas, FssSensitivityMatchesNumericalDerivativeR33)
{
    const V3 si = V3(0.3, -0.5, 0.8).normalized();
    const V3 xf(s.cfg.xf[1][0], s.cfg.xf[1][1], s.cfg.xf[1][2]), yf(s.cfg.yf[1][0], s.cfg.yf[1][1], s.cfg.yf[1][2]),
        zf(s.cfg.zf[1][0], s.cfg.zf[1][1], s.cfg.zf[1][2]);
    const V3 s_body = (0.2 * xf - 0.1 * yf + zf).normalized();
    const M3 A = Pointing(si, s_body, V3(0, 0, 1), V3(1, 0, 0));
    gro_attmeas_input_t in = BaseInput(A);
    for (int k = 0; k < 3; ++k) in.sixs[k] = si[k];
    in.sunps = 1;
    in.head = 1;
    auto meas = [&](const V3 &psi) {
        const V3 sb = ErrRot(psi) * A * si;
        in.xpc = xf.dot(sb) / zf.dot(sb);
        in.ypc = yf.dot(sb) / zf.dot(sb);
        EXPECT_EQ(gro_attmeas_fss(&s, &in, &out), GRO_ATTMEAS_OK);
        EXPECT_EQ(out.vsd, 1);
        return out;
    };
    const gro_attmeas_meas_t h0 = meas(V3::Zero());
    EXPECT_NEAR(h0.pred[0], 0.2, 1e-15);
    EXPECT_NEAR(h0.pred[1], -0.1, 1e-15);
    EXPECT_NEAR(h0.z[0], 0.0, 1e-15);
    const double eps = 1e-6;
    for (int i = 0; i < 3; ++i) {
        V3 p = V3::Zero();
        p[i] = eps;
        const gro_attmeas_meas_t a = meas(p), b = meas(-p);
        for (int k = 0; k < 2; ++k) EXPECT_NEAR(h0.h[k][i], (a.z[k] - b.z[k]) / (2 * eps), 1e-8);
    }
    for (int k = 0; k < 2; ++k)
        for (int j = 3; j < 6; ++j) EXPECT_EQ(h0.h[k][j], 0.0);
}

// --------------------------------------------------------------------------------------------- FSS path

// GRO-5.2.3.4-R28, -R29, -R31, -R32, -R34: aberrated Sun (exact u' = (u + v/c)/|u + v/c|, v = 30 km/s) is
// compensated to < 1e-8 in tan (digest D V27); R1 = (1 + 0.2^2)^2 RF/4 = 1.0816 * 1.1e-7/4 = 2.9744e-8,
// R2 = (1 + 0.01)^2 RF/4 = 2.805275e-8; Z = (XP - XPE)/2.
TEST_F(GroObcAttmeas, FssCompensationAndVariancesR28R34)
{
    const V3 si = V3(-0.2, 0.6, 0.4).normalized();
    const V3 xf(s.cfg.xf[0][0], s.cfg.xf[0][1], s.cfg.xf[0][2]), yf(s.cfg.yf[0][0], s.cfg.yf[0][1], s.cfg.yf[0][2]),
        zf(s.cfg.zf[0][0], s.cfg.zf[0][1], s.cfg.zf[0][2]);
    const M3 A = Pointing(si, (0.2 * xf - 0.1 * yf + zf).normalized(), V3(0, 0, 1), V3(0, 1, 0));
    gro_attmeas_input_t in = BaseInput(A);
    for (int k = 0; k < 3; ++k) in.sixs[k] = si[k];
    const V3 v(12.0, -25.0, 9.0);  // ECI, split into VXS and VEXS
    in.vxs[0] = 5.0;
    in.vexs[0] = v[0] - 5.0;
    in.vexs[1] = v[1];
    in.vexs[2] = v[2];
    in.sunps = 1;
    in.head = 0;
    const V3 sb = A * ((si + v / kC).normalized());
    in.xpc = xf.dot(sb) / zf.dot(sb);
    in.ypc = yf.dot(sb) / zf.dot(sb);
    ASSERT_EQ(gro_attmeas_fss(&s, &in, &out), GRO_ATTMEAS_OK);
    ASSERT_EQ(out.vsd, 1);
    EXPECT_GT(std::fabs(in.xpc - 0.2), 1e-5);  // the aberration is visible in the raw data
    EXPECT_NEAR(out.obs[0], 0.2, 1e-8);
    EXPECT_NEAR(out.obs[1], -0.1, 1e-8);
    EXPECT_NEAR(out.z[0], (out.obs[0] - out.pred[0]) / 2.0, 1e-18);
    EXPECT_NEAR(out.r[0], 1.0816 * 1.1e-7 / 4.0, 1e-20);
    EXPECT_NEAR(out.r[1], 1.0201 * 1.1e-7 / 4.0, 1e-20);
    EXPECT_EQ(out.ienupd, 1);
    // R30: parallax, SA = SIXS - RSN RXS: GRO at 7000 km along the Sun line's normal shifts XPE
    const V3 rxs = 7000.0 * V3(0, 0, 1).cross(si).normalized();
    for (int k = 0; k < 3; ++k) in.rxs[k] = rxs[k];
    ASSERT_EQ(gro_attmeas_fss(&s, &in, &out), GRO_ATTMEAS_OK);
    const V3 sv = A * (si - rxs / 1.495978707e8);
    EXPECT_NEAR(out.pred[0], xf.dot(sv) / zf.dot(sv), 1e-15);
    EXPECT_NEAR(out.pred[1], yf.dot(sv) / zf.dot(sv), 1e-15);
}

// GRO-5.2.3.4-R14, -R28: FSS invalid cases: no Sun, outside the XPC/YPC limits, bad head, Sun behind the head.
TEST_F(GroObcAttmeas, FssInvalidData)
{
    gro_attmeas_input_t in = BaseInput(M3::Identity());
    in.sunps = 0;
    ASSERT_EQ(gro_attmeas_fss(&s, &in, &out), GRO_ATTMEAS_OK);
    EXPECT_EQ(out.reason[0], GRO_ATTMEAS_R_NO_DATA);
    in.sunps = 1;
    in.xpc = 0.7;  // > 0.6249
    ASSERT_EQ(gro_attmeas_fss(&s, &in, &out), GRO_ATTMEAS_OK);
    EXPECT_EQ(out.reason[0], GRO_ATTMEAS_R_FOV_LIMIT);
    in.xpc = 0.0;
    in.head = 2;
    ASSERT_EQ(gro_attmeas_fss(&s, &in, &out), GRO_ATTMEAS_OK);
    EXPECT_EQ(out.reason[0], GRO_ATTMEAS_R_BAD_INPUT);
    in.head = 0;
    in.sixs[0] = -1.0;  // Sun along -X body: ZF1 . S = -0.5 -> behind head 1
    ASSERT_EQ(gro_attmeas_fss(&s, &in, &out), GRO_ATTMEAS_OK);
    EXPECT_EQ(out.reason[0], GRO_ATTMEAS_R_RANGE);
    EXPECT_EQ(out.vsd, 0);
    EXPECT_EQ(s.n_fss_range, 1u);
    in.xpc = kNaN;
    ASSERT_EQ(gro_attmeas_fss(&s, &in, &out), GRO_ATTMEAS_OK);
    EXPECT_EQ(out.vsd, 0);
    for (int k = 0; k < 2; ++k) EXPECT_TRUE(std::isfinite(out.z[k]) && std::isfinite(out.r[k]));
}

// ----------------------------------------------------------------------------------- sensor selection

// Two-star mini catalogue (ground load, R22's NCAMAX/LSI) on the two FHST boresights at identity attitude,
// and STARDAT input counts H = atan2(y, z)/KST, V = atan2(-x, z)/KST of the LOS (gro_stardat.h identity).
struct SelFixture {
    gro_star_t cat[2];
    gro_stardat_state_t sd;
    gro_stardat_input_t sdin;
    SelFixture()
    {
        for (int m = 0; m < 2; ++m) {
            const V3 z = Row(Mount(m), 2);
            for (int k = 0; k < 3; ++k) cat[m].lsi[k] = z[k];
            cat[m].isl = 200;
            cat[m].isu = 300;
            cat[m].hr = (uint16_t)(100 + m);
        }
        gro_stardat_init(&sd);
        std::memset(&sdin, 0, sizeof(sdin));
        for (int m = 0; m < 2; ++m) {
            const V3 l(1e-4, -2e-4, 1.0);  // tracker coordinates, well inside the window
            sdin.h[m] = std::atan2(l.y(), l.z()) / kKst;
            sdin.v[m] = std::atan2(-l.x(), l.z()) / kKst;
            sdin.is[m] = 250.0;
        }
    }
};

// GRO-5.2.3.4-R12..R14: ST1 = 1 (two FHSTs): the preferred tracker first, the other one (TRY = 2) if it has
// no valid data, none if neither; after a valid measurement the other tracker becomes preferred; occulted
// trackers are skipped.
TEST_F(GroObcAttmeas, SensorSelectionTwoTrackersR12R14)
{
    SelFixture f;
    gro_attmeas_cfg_t c = s.cfg;
    c.cat = f.cat;
    c.ncamax = 2;
    c.st[0] = 1;
    ASSERT_EQ(gro_attmeas_load(&s, &c), GRO_ATTMEAS_CFG_OK);
    gro_attmeas_input_t in = BaseInput(M3::Identity());
    in.pm11[0][0] = 1e-6;
    // cycle 1: both trackers acquire new stars (ISC = -1): nothing valid, both tried
    ASSERT_EQ(gro_attmeas_process(&s, &in, &f.sd, &f.sdin, &out), GRO_ATTMEAS_OK);
    EXPECT_EQ(out.vsd, 0);
    EXPECT_EQ(out.tries, 2);
    EXPECT_EQ(out.tried[0], GRO_ATTMEAS_FHST1);
    EXPECT_EQ(out.tried[1], GRO_ATTMEAS_FHST2);
    EXPECT_EQ(out.reason[0], GRO_ATTMEAS_R_NEW_STAR);
    // cycle 2: FHST 1 (preferred) valid -> FHST 2 preferred next
    ASSERT_EQ(gro_attmeas_process(&s, &in, &f.sd, &f.sdin, &out), GRO_ATTMEAS_OK);
    EXPECT_EQ(out.vsd, 1);
    EXPECT_EQ(out.sensor, GRO_ATTMEAS_FHST1);
    EXPECT_EQ(out.tries, 1);
    EXPECT_EQ(out.hr, 100);
    EXPECT_EQ(s.fhst, 1);
    // cycle 3: FHST 2
    ASSERT_EQ(gro_attmeas_process(&s, &in, &f.sd, &f.sdin, &out), GRO_ATTMEAS_OK);
    EXPECT_EQ(out.sensor, GRO_ATTMEAS_FHST2);
    EXPECT_EQ(out.hr, 101);
    EXPECT_EQ(s.fhst, 0);
    // cycle 4: FHST 1 has no star -> FHST 2 (TRY 2); FHST 1 stays preferred (longest without update)
    in.staru[0] = 0;
    ASSERT_EQ(gro_attmeas_process(&s, &in, &f.sd, &f.sdin, &out), GRO_ATTMEAS_OK);
    EXPECT_EQ(out.sensor, GRO_ATTMEAS_FHST2);
    EXPECT_EQ(out.tries, 2);
    EXPECT_EQ(out.reason[0], GRO_ATTMEAS_R_NO_DATA);
    EXPECT_EQ(s.fhst, 0);
    EXPECT_EQ(s.age[0], 2u);  // last FHST 1 update in cycle 2
    // cycle 5: FHST 1 occulted -> skipped
    in.staru[0] = 1;
    in.ocstats[0] = 1;
    const uint32_t sd_before = f.sd.n_computed;
    ASSERT_EQ(gro_attmeas_process(&s, &in, &f.sd, &f.sdin, &out), GRO_ATTMEAS_OK);
    EXPECT_EQ(out.reason[0], GRO_ATTMEAS_R_OCCULTED);
    EXPECT_EQ(out.sensor, GRO_ATTMEAS_FHST2);
    EXPECT_EQ(f.sd.n_computed, sd_before + 1u);  // STARDAT called for the selected FHST only (R12)
    // cycle 6: neither -> no measurement
    in.ocstats[0] = 0;
    in.staru[0] = in.staru[1] = 0;
    ASSERT_EQ(gro_attmeas_process(&s, &in, &f.sd, &f.sdin, &out), GRO_ATTMEAS_OK);
    EXPECT_EQ(out.vsd, 0);
    EXPECT_EQ(out.sensor, GRO_ATTMEAS_NONE);
    EXPECT_EQ(s.n_no_sensor, 2u);
}

// GRO-5.2.3.4-R13, -R14: ST1 = 0 (FSS + FHST(ptr)), FSS flag alternates; ST2 = 1 inhibits FHST 1 (IENUPD = 0).
TEST_F(GroObcAttmeas, SensorSelectionFssAndTrackerR13)
{
    SelFixture f;
    gro_attmeas_cfg_t c = s.cfg;
    c.cat = f.cat;
    c.ncamax = 2;
    c.st[0] = 0;
    c.st[1] = 1;
    ASSERT_EQ(gro_attmeas_load(&s, &c), GRO_ATTMEAS_CFG_OK);
    gro_attmeas_input_t in = BaseInput(M3::Identity());
    in.sixs[0] = 0.5;  // Sun in head 1's field: ZF1 = (0.5, 0, 0.866)
    in.sixs[2] = std::sqrt(0.75);
    in.sunps = 1;
    in.head = 0;
    in.xpc = 0.0;
    in.ypc = 0.0;
    in.pm11[0][0] = 1e-6;  // window VHIGH: the star offset (1e-4, -2e-4) is inside
    s.lstid[0] = 1;  // star already known
    ASSERT_EQ(gro_attmeas_process(&s, &in, &f.sd, &f.sdin, &out), GRO_ATTMEAS_OK);
    EXPECT_EQ(out.reason[0], GRO_ATTMEAS_R_OK);
    EXPECT_EQ(out.sensor, GRO_ATTMEAS_FHST1);
    EXPECT_EQ(out.vsd, 1);
    EXPECT_EQ(out.ienupd, 0);  // ST2
    EXPECT_EQ(s.fss, 1);
    ASSERT_EQ(gro_attmeas_process(&s, &in, &f.sd, &f.sdin, &out), GRO_ATTMEAS_OK);
    EXPECT_EQ(out.sensor, GRO_ATTMEAS_FSS);
    EXPECT_EQ(out.ienupd, 1);
    EXPECT_EQ(s.fss, 0);
    in.staru[0] = 0;  // tracker gone: FSS on TRY 2; FSS updated last, so FSS = 0 (tracker preferred)
    ASSERT_EQ(gro_attmeas_process(&s, &in, &f.sd, &f.sdin, &out), GRO_ATTMEAS_OK);
    EXPECT_EQ(out.sensor, GRO_ATTMEAS_FSS);
    EXPECT_EQ(out.tries, 2);
    EXPECT_EQ(s.fss, 0);
}

// GRO-5.2.3.4-R13, R14, R44 (was gro_attest's R13_R14_SelectionTwoFhsts, R13_R39_InhibitedSensor and the
// alternation of R2_LongRunMatchesReferenceAndStaysPD): ST1 = 1 alternates FHST1/FHST2; an invalid preferred
// sensor -> TRY 2; neither -> no update (counted); an inhibited sensor (ST2) still takes its turn.
TEST_F(GroObcAttmeas, SelectionOrderTwoFhstsR13R14)
{
    SelFixture f;
    gro_attmeas_cfg_t c = s.cfg;
    c.cat = f.cat;
    c.ncamax = 2;
    ASSERT_EQ(gro_attmeas_load(&s, &c), GRO_ATTMEAS_CFG_OK);
    gro_attmeas_input_t in = BaseInput(M3::Identity());
    in.pm11[0][0] = 1e-6;
    s.lstid[0] = 1;  // both stars already known: a valid tracker gives a measurement (ISC = 1)
    s.lstid[1] = 2;
    // cycle 1: FHST1 first (TRY 1), valid -> FHST2 preferred next
    ASSERT_EQ(gro_attmeas_process(&s, &in, &f.sd, &f.sdin, &out), GRO_ATTMEAS_OK);
    EXPECT_EQ(out.tried[0], GRO_ATTMEAS_FHST1);
    EXPECT_EQ(out.tries, 1);
    EXPECT_EQ(out.sensor, GRO_ATTMEAS_FHST1);
    EXPECT_EQ(s.fhst, 1);
    // cycle 2: FHST2 preferred but without valid data -> the other (FHST1), TRY = 2
    in.staru[1] = 0;
    ASSERT_EQ(gro_attmeas_process(&s, &in, &f.sd, &f.sdin, &out), GRO_ATTMEAS_OK);
    EXPECT_EQ(out.vsd, 1);
    EXPECT_EQ(out.tried[0], GRO_ATTMEAS_FHST2);
    EXPECT_EQ(out.tried[1], GRO_ATTMEAS_FHST1);
    EXPECT_EQ(out.tries, 2);
    EXPECT_EQ(out.sensor, GRO_ATTMEAS_FHST1);  // the measurement handed to the filter is the selected one
    EXPECT_EQ(s.fhst, 1);  // FHST2 still the one longest without an update
    // cycle 3: neither valid
    in.staru[0] = 0;
    const uint32_t nn = s.n_no_sensor;
    ASSERT_EQ(gro_attmeas_process(&s, &in, &f.sd, &f.sdin, &out), GRO_ATTMEAS_OK);
    EXPECT_EQ(out.tried[0], GRO_ATTMEAS_FHST2);
    EXPECT_EQ(out.tried[1], GRO_ATTMEAS_FHST1);
    EXPECT_EQ(out.vsd, 0);
    EXPECT_EQ(out.sensor, GRO_ATTMEAS_NONE);
    EXPECT_EQ(s.n_no_sensor, nn + 1u);
    // both valid from now on: FHST2, FHST1, FHST2, ... (the other one has gone longer without an update)
    in.staru[0] = in.staru[1] = 1;
    for (int k = 0; k < 10; ++k) {
        ASSERT_EQ(gro_attmeas_process(&s, &in, &f.sd, &f.sdin, &out), GRO_ATTMEAS_OK);
        EXPECT_EQ(out.sensor, (k % 2 == 0) ? GRO_ATTMEAS_FHST2 : GRO_ATTMEAS_FHST1) << k;
        EXPECT_EQ(out.tries, 1) << k;
    }
    // ST2 = 1 (FHST1 inhibited): its measurement is produced with IENUPD = 0 and the turn passes to FHST2
    c.st[1] = 1;
    ASSERT_EQ(gro_attmeas_load(&s, &c), GRO_ATTMEAS_CFG_OK);
    ASSERT_EQ(gro_attmeas_set_fhst(&s, 1), 0);
    ASSERT_EQ(gro_attmeas_process(&s, &in, &f.sd, &f.sdin, &out), GRO_ATTMEAS_OK);
    EXPECT_EQ(out.sensor, GRO_ATTMEAS_FHST1);
    EXPECT_EQ(out.ienupd, 0);
    EXPECT_EQ(s.fhst, 1);
}

// GRO-5.2.3.4-R13, R14 (was gro_attest's R13_SelectionFssAndOneFhst): ST1 = 0 (FSS + FHST(pointer)); the FSS
// flag toggles, the FHST pointer does not move.
TEST_F(GroObcAttmeas, SelectionOrderFssAndOneFhstR13R14)
{
    SelFixture f;
    gro_attmeas_cfg_t c = s.cfg;
    c.cat = f.cat;
    c.ncamax = 2;
    c.st[0] = 0;
    ASSERT_EQ(gro_attmeas_load(&s, &c), GRO_ATTMEAS_CFG_OK);
    ASSERT_EQ(gro_attmeas_set_fhst(&s, 2), 0);
    gro_attmeas_input_t in = BaseInput(M3::Identity());
    in.sixs[0] = 0.5;  // Sun in head 1's field: ZF1 = (0.5, 0, 0.866)
    in.sixs[2] = std::sqrt(0.75);
    in.sunps = 1;
    in.head = 0;
    in.pm11[0][0] = 1e-6;
    s.lstid[1] = 2;  // FHST2's star already known
    ASSERT_EQ(gro_attmeas_process(&s, &in, &f.sd, &f.sdin, &out), GRO_ATTMEAS_OK);
    EXPECT_EQ(out.tried[0], GRO_ATTMEAS_FHST2);  // FSS = 0 after init
    EXPECT_EQ(out.sensor, GRO_ATTMEAS_FHST2);
    EXPECT_EQ(s.fss, 1);
    EXPECT_EQ(s.fhst, 1);  // the pointer does not move with ST1 = 0
    // next: FSS first, FHST2 second; neither valid -> none
    in.sunps = 0;
    in.staru[1] = 0;
    ASSERT_EQ(gro_attmeas_process(&s, &in, &f.sd, &f.sdin, &out), GRO_ATTMEAS_OK);
    EXPECT_EQ(out.tried[0], GRO_ATTMEAS_FSS);
    EXPECT_EQ(out.tried[1], GRO_ATTMEAS_FHST2);
    EXPECT_EQ(out.tries, 2);
    EXPECT_EQ(out.sensor, GRO_ATTMEAS_NONE);
    // next: FSS first, valid -> FSS = 0
    in.sunps = 1;
    ASSERT_EQ(gro_attmeas_process(&s, &in, &f.sd, &f.sdin, &out), GRO_ATTMEAS_OK);
    EXPECT_EQ(out.tried[0], GRO_ATTMEAS_FSS);
    EXPECT_EQ(out.sensor, GRO_ATTMEAS_FSS);
    EXPECT_EQ(s.fss, 0);
    EXPECT_EQ(s.fhst, 1);
}

// ------------------------------------------------------------------------------------- offset pointing

// GRO-5.2.3.4-R25..R27: NFOV advances from NFOVO = 1 and wraps at MAXFOV = 5; CBT carries HRFOV/VRFOV(NFOV)
// only if CMDBKT = 1; skipped for OCSTATS, OVRFOV, TFSCAN and for STARU = 1 with NFAIL <= NFALIM = 3.
TEST_F(GroObcAttmeas, OffsetPointingR25R27)
{
    gro_attmeas_input_t in = BaseInput(M3::Identity());
    in.staru[0] = 0;
    in.cmdbkt = 1;
    gro_attmeas_offset(&s, &in, 0);
    EXPECT_EQ(s.nfov[0], 2);
    EXPECT_EQ(s.cbt[0].pending, 1);
    EXPECT_EQ(s.cbt[0].h, 1029);
    EXPECT_EQ(s.cbt[0].v, 1029);
    gro_attmeas_cbt_ack(&s, 0);
    EXPECT_EQ(s.cbt[0].pending, 0);
    for (int i = 0; i < 3; ++i) gro_attmeas_offset(&s, &in, 0);
    EXPECT_EQ(s.nfov[0], 5);
    gro_attmeas_offset(&s, &in, 0);
    EXPECT_EQ(s.nfov[0], 1);  // wrap
    EXPECT_EQ(s.cbt[0].h, 0);
    EXPECT_EQ(s.cbt[0].n_sent, 5u);
    in.cmdbkt = 0;
    gro_attmeas_offset(&s, &in, 0);
    EXPECT_EQ(s.nfov[0], 2);
    EXPECT_EQ(s.cbt[0].n_sent, 5u);
    in.ocstats[0] = 1;
    gro_attmeas_offset(&s, &in, 0);
    EXPECT_EQ(s.nfov[0], 2);
    in.ocstats[0] = 0;
    s.cfg.ovrfov[0] = 1;
    gro_attmeas_offset(&s, &in, 0);
    EXPECT_EQ(s.nfov[0], 2);
    s.cfg.ovrfov[0] = 0;
    s.cfg.tfscan[0] = 1;
    gro_attmeas_offset(&s, &in, 0);
    EXPECT_EQ(s.nfov[0], 2);
    s.cfg.tfscan[0] = 0;
    in.staru[0] = 1;
    s.nfail[0] = 3;
    gro_attmeas_offset(&s, &in, 0);
    EXPECT_EQ(s.nfov[0], 2);  // NFAIL = NFALIM: skipped (Step 1 "<=")
    s.nfail[0] = 4;
    gro_attmeas_offset(&s, &in, 0);
    EXPECT_EQ(s.nfov[0], 3);
    EXPECT_EQ(s.nfov[1], 1);  // the other tracker untouched
}

// GRO-5.2.3.4-R25: through the FHST path, repeated identification failures trigger offset pointing only
// once NFAIL exceeds NFALIM.
TEST_F(GroObcAttmeas, OffsetPointingAfterIdFailures)
{
    const M3 A = SiriusAttitude(0.0, 0.0);
    gro_attmeas_input_t in = BaseInput(A);
    in.cmdbkt = 1;
    const gro_attmeas_star_t st = StarOut(0, A * Lsi(0), 500.0);  // wrong magnitude: never identified
    for (int i = 1; i <= 3; ++i) {
        gro_attmeas_fhst(&s, &in, 0, &st, &out);
        EXPECT_EQ(s.nfail[0], i);
        EXPECT_EQ(s.nfov[0], 1);
    }
    gro_attmeas_fhst(&s, &in, 0, &st, &out);
    EXPECT_EQ(s.nfail[0], 4);
    EXPECT_EQ(s.nfov[0], 2);
    EXPECT_EQ(s.cbt[0].pending, 1);
}

// GRO-5.2.3.4-R6 (this module's part): NFAIL = 0, LSTID = 0, NFOV = NFOVO, FSS = 0.
TEST_F(GroObcAttmeas, ResetR6)
{
    s.nfail[0] = 5;
    s.lstid[1] = -1;
    s.nfov[0] = 4;
    s.fss = 1;
    gro_attmeas_reset(&s);
    EXPECT_EQ(s.nfail[0], 0);
    EXPECT_EQ(s.lstid[1], 0);
    EXPECT_EQ(s.nfov[0], 1);
    EXPECT_EQ(s.fss, 0);
    // with a loaded NFOVO_1 = 3 (was gro_attest's R6_R7_R9_R10_FirstCycleHandValues)
    gro_attmeas_cfg_t c = s.cfg;
    c.nfovo[0] = 3;
    ASSERT_EQ(gro_attmeas_load(&s, &c), GRO_ATTMEAS_CFG_OK);
    s.nfail[0] = 9;
    s.lstid[1] = 4;
    s.fss = 1;
    gro_attmeas_reset(&s);
    EXPECT_EQ(s.nfail[0], 0);
    EXPECT_EQ(s.lstid[1], 0);
    EXPECT_EQ(s.nfov[0], 3);
    EXPECT_EQ(s.fss, 0);
}

// GRO-5.2.3.4-R20: SCP11 = max frexp exponent of |PM11_ij| + 1 (was gro_attest's R20_Scp11).
TEST_F(GroObcAttmeas, Scp11R20)
{
    // PM11 diag 1e-6: 1e-6 = m 2^e with m in [0.5, 1) -> e = floor(log2 1e-6) + 1 = -20 + 1 = -19 -> SCP11 = -18
    double p[3][3] = {{1e-6, 0, 0}, {0, 1e-6, 0}, {0, 0, 1e-6}};
    EXPECT_EQ(gro_attmeas_scp11(p), std::ilogb(1e-6) + 2);
    EXPECT_EQ(gro_attmeas_scp11(p), -18);
    p[0][1] = -3e-3;  // negative off-diagonal counts by magnitude: ilogb(3e-3) = -9 -> -7
    EXPECT_EQ(gro_attmeas_scp11(p), -7);
    for (auto &row : p)
        for (double &v : row) v = 0.0;
    EXPECT_EQ(gro_attmeas_scp11(p), -16384);
    EXPECT_EQ(gro_attmeas_scp11(p), GRO_ATTMEAS_SCP11_NONE);
    EXPECT_EQ(gro_attmeas_scp11(nullptr), -16384);
}

// Table 5-4 FHST pointer (DBC/GND), 1 or 2 (was gro_attest's OverridesValidated / NullSafety part).
TEST_F(GroObcAttmeas, SetFhstPointer)
{
    const uint32_t bad = s.n_bad_input;
    EXPECT_EQ(gro_attmeas_set_fhst(&s, 0), -1);
    EXPECT_EQ(gro_attmeas_set_fhst(&s, 3), -1);
    EXPECT_EQ(s.n_bad_input, bad + 2u);
    EXPECT_EQ(s.fhst, 0);
    EXPECT_EQ(gro_attmeas_set_fhst(&s, 2), 0);
    EXPECT_EQ(s.fhst, 1);  // FHST 2 (0-based pointer)
    EXPECT_EQ(gro_attmeas_set_fhst(&s, 1), 0);
    EXPECT_EQ(s.fhst, 0);
    EXPECT_EQ(gro_attmeas_set_fhst(nullptr, 1), -1);
}

// ------------------------------------------------------------------------------------------ bad input

TEST_F(GroObcAttmeas, BadInputCountedAndSurvived)
{
    const M3 A = SiriusAttitude(0.0, 0.0);
    const gro_attmeas_input_t good = BaseInput(A);
    const gro_attmeas_star_t st = StarOut(0, A * Lsi(0), -146.0);
    SelFixture f;
    uint32_t bad = 0;
    auto expect_rejected = [&](const gro_attmeas_input_t &in) {
        EXPECT_EQ(gro_attmeas_fhst(&s, &in, 0, &st, &out), GRO_ATTMEAS_EBADIN);
        EXPECT_EQ(out.vsd, 0);
        EXPECT_EQ(gro_attmeas_fss(&s, &in, &out), GRO_ATTMEAS_EBADIN);
        EXPECT_EQ(gro_attmeas_process(&s, &in, &f.sd, &f.sdin, &out), GRO_ATTMEAS_EBADIN);
        bad += 3;
        EXPECT_EQ(s.n_bad_input, bad);
        EXPECT_EQ(s.lstid[0], 0);
        EXPECT_EQ(s.nfail[0], 0);
        EXPECT_EQ(s.n_cycles, 0u);
    };
    gro_attmeas_input_t in = good;
    in.sepa[2] = kNaN;
    expect_rejected(in);
    in = good;
    in.sepa[3] *= 1.01;  // not unit
    expect_rejected(in);
    in = good;
    in.wu[1] = std::numeric_limits<double>::infinity();
    expect_rejected(in);
    in = good;
    in.vxs[0] = 1e9;  // huge
    expect_rejected(in);
    in = good;
    in.staru[1] = 7;  // not a flag
    expect_rejected(in);
    // bad index, NULLs
    EXPECT_EQ(gro_attmeas_fhst(&s, &good, 7, &st, &out), GRO_ATTMEAS_EBADIN);
    EXPECT_EQ(gro_attmeas_fhst(&s, &good, 0, nullptr, &out), GRO_ATTMEAS_EBADIN);
    EXPECT_EQ(gro_attmeas_fhst(&s, nullptr, 0, &st, &out), GRO_ATTMEAS_EBADIN);
    EXPECT_EQ(gro_attmeas_fhst(nullptr, &good, 0, &st, &out), GRO_ATTMEAS_EBADIN);
    EXPECT_EQ(gro_attmeas_process(&s, &good, nullptr, &f.sdin, &out), GRO_ATTMEAS_EBADIN);
    EXPECT_EQ(gro_attmeas_fss(&s, &good, nullptr), GRO_ATTMEAS_EBADIN);
    gro_attmeas_offset(&s, &good, 2);
    EXPECT_EQ(s.n_bad_input, bad + 6u);  // the NULL-state call counts nothing
    gro_attmeas_init(nullptr);
    gro_attmeas_reset(nullptr);
    gro_attmeas_cbt_ack(nullptr, 0);
    // STARDAT output out of range: NaN XSC, |LS| > 1, bad axes -> n_fhst_range, no measurement, NaN-free
    gro_attmeas_star_t b = st;
    b.xsc = kNaN;
    EXPECT_EQ(gro_attmeas_fhst(&s, &good, 0, &b, &out), GRO_ATTMEAS_OK);
    EXPECT_EQ(out.reason[0], GRO_ATTMEAS_R_RANGE);
    b = st;
    b.xsc = 0.9;
    b.ysc = 0.6;
    EXPECT_EQ(gro_attmeas_fhst(&s, &good, 0, &b, &out), GRO_ATTMEAS_OK);
    EXPECT_EQ(out.reason[0], GRO_ATTMEAS_R_RANGE);
    b = st;
    b.zt[0] = 2.0;
    EXPECT_EQ(gro_attmeas_fhst(&s, &good, 0, &b, &out), GRO_ATTMEAS_OK);
    EXPECT_EQ(out.reason[0], GRO_ATTMEAS_R_RANGE);
    b = st;
    b.is = 1e12;
    EXPECT_EQ(gro_attmeas_fhst(&s, &good, 0, &b, &out), GRO_ATTMEAS_OK);
    EXPECT_EQ(s.n_fhst_range, 4u);
    for (int k = 0; k < 2; ++k) {
        EXPECT_TRUE(std::isfinite(out.z[k]) && std::isfinite(out.r[k]) && std::isfinite(out.obs[k]));
        for (int j = 0; j < 6; ++j) EXPECT_EQ(out.h[k][j], 0.0);
    }
    // the good measurement still works afterwards
    EXPECT_EQ(gro_attmeas_fhst(&s, &good, 0, &st, &out), GRO_ATTMEAS_OK);
    EXPECT_EQ(out.isc, -1);
}

// Validated DBC loads: every bad set rejected and counted, the active set unchanged.
TEST_F(GroObcAttmeas, ConfigLoadValidation)
{
    gro_attmeas_cfg_t d;
    gro_attmeas_cfg_default(&d);
    EXPECT_EQ(gro_attmeas_cfg_check(&d), GRO_ATTMEAS_CFG_OK);
    EXPECT_EQ(d.ncamax, GRO_STAR_TABLE_N);
    gro_star_t badcat[1] = {{{1.0, 1.0, 0.0}, 0, 100, 1}};
    gro_star_t badband[1] = {{{1.0, 0.0, 0.0}, 100, 0, 1}};
    struct Bad {
        void (*mutate)(gro_attmeas_cfg_t &, gro_star_t *, gro_star_t *);
        gro_attmeas_cfg_status_t want;
    } bads[] = {
        {[](gro_attmeas_cfg_t &c, gro_star_t *, gro_star_t *) { c.ci = kNaN; }, GRO_ATTMEAS_CFG_NONFINITE},
        {[](gro_attmeas_cfg_t &c, gro_star_t *, gro_star_t *) { c.ci = 0.0; }, GRO_ATTMEAS_CFG_RANGE},
        {[](gro_attmeas_cfg_t &c, gro_star_t *, gro_star_t *) { c.vhigh = 1e-5; }, GRO_ATTMEAS_CFG_RANGE},
        {[](gro_attmeas_cfg_t &c, gro_star_t *, gro_star_t *) { c.tmd = -1.0; }, GRO_ATTMEAS_CFG_RANGE},
        {[](gro_attmeas_cfg_t &c, gro_star_t *, gro_star_t *) { c.rf = 0.0; }, GRO_ATTMEAS_CFG_RANGE},
        {[](gro_attmeas_cfg_t &c, gro_star_t *, gro_star_t *) { c.scp11i = 100000; }, GRO_ATTMEAS_CFG_RANGE},
        {[](gro_attmeas_cfg_t &c, gro_star_t *, gro_star_t *) { c.st[2] = 2; }, GRO_ATTMEAS_CFG_FLAG},
        {[](gro_attmeas_cfg_t &c, gro_star_t *, gro_star_t *) { c.ncamax = 0; }, GRO_ATTMEAS_CFG_CATALOG},
        {[](gro_attmeas_cfg_t &c, gro_star_t *, gro_star_t *) { c.ncamax = 100000u; }, GRO_ATTMEAS_CFG_CATALOG},
        {[](gro_attmeas_cfg_t &c, gro_star_t *, gro_star_t *) { c.cat = nullptr; }, GRO_ATTMEAS_CFG_CATALOG},
        {[](gro_attmeas_cfg_t &c, gro_star_t *a, gro_star_t *) { c.cat = a; c.ncamax = 1; }, GRO_ATTMEAS_CFG_CATALOG},
        {[](gro_attmeas_cfg_t &c, gro_star_t *, gro_star_t *b) { c.cat = b; c.ncamax = 1; }, GRO_ATTMEAS_CFG_CATALOG},
        {[](gro_attmeas_cfg_t &c, gro_star_t *, gro_star_t *) { c.maxfov[1] = 6; }, GRO_ATTMEAS_CFG_FOV},
        {[](gro_attmeas_cfg_t &c, gro_star_t *, gro_star_t *) { c.maxfov[0] = 6; }, GRO_ATTMEAS_CFG_FOV},
        {[](gro_attmeas_cfg_t &c, gro_star_t *, gro_star_t *) { c.nfovo[1] = 0; }, GRO_ATTMEAS_CFG_FOV},
        {[](gro_attmeas_cfg_t &c, gro_star_t *, gro_star_t *) { c.maxfov[0] = 0; }, GRO_ATTMEAS_CFG_FOV},
        {[](gro_attmeas_cfg_t &c, gro_star_t *, gro_star_t *) { c.maxfov[0] = 2; c.nfovo[0] = 3; }, GRO_ATTMEAS_CFG_FOV},
        {[](gro_attmeas_cfg_t &c, gro_star_t *, gro_star_t *) { c.hrfov[0][4] = 3000; }, GRO_ATTMEAS_CFG_FOV},
        {[](gro_attmeas_cfg_t &c, gro_star_t *, gro_star_t *) { c.zf[1][0] = 0.5; }, GRO_ATTMEAS_CFG_AXES},
        {[](gro_attmeas_cfg_t &c, gro_star_t *, gro_star_t *) { for (int k = 0; k < 3; ++k) c.zf[0][k] = -c.zf[0][k]; },
         GRO_ATTMEAS_CFG_AXES},
    };
    uint32_t n = 0;
    for (const Bad &b : bads) {
        gro_attmeas_cfg_t c = d;
        b.mutate(c, badcat, badband);
        EXPECT_EQ(gro_attmeas_load(&s, &c), b.want) << n;
        EXPECT_EQ(s.n_load_rejected, ++n);
        EXPECT_EQ(std::memcmp(&s.cfg, &d, sizeof(d)), 0);
    }
    EXPECT_EQ(gro_attmeas_load(&s, nullptr), GRO_ATTMEAS_CFG_NULL);
    gro_attmeas_cfg_t ok = d;
    ok.tmd = 0.5;
    EXPECT_EQ(gro_attmeas_load(&s, &ok), GRO_ATTMEAS_CFG_OK);
    EXPECT_EQ(s.cfg.tmd, 0.5);
    EXPECT_EQ(s.n_load_ok, 1u);
}

// D-075 (a decision, no seed requirement): STARDAT alone (ATTEST off) alternates the usable trackers: the unit after the
// one processed last, else the same again; none usable -> -1. Expected values by the rule's definition.
TEST(GroObcAttmeasStardatAlone, AlternatesUsableTrackers)
{
    const uint8_t both[2] = {1u, 1u};
    const uint8_t only0[2] = {1u, 0u};
    const uint8_t only1[2] = {0u, 1u};
    const uint8_t none[2] = {0u, 0u};
    EXPECT_EQ(gro_attmeas_stardat_alone_unit(both, 1u), 0);  // last FHST 2 -> FHST 1
    EXPECT_EQ(gro_attmeas_stardat_alone_unit(both, 0u), 1);  // last FHST 1 -> FHST 2
    EXPECT_EQ(gro_attmeas_stardat_alone_unit(only0, 0u), 0); // the other is not usable: the same again
    EXPECT_EQ(gro_attmeas_stardat_alone_unit(only0, 1u), 0);
    EXPECT_EQ(gro_attmeas_stardat_alone_unit(only1, 0u), 1);
    EXPECT_EQ(gro_attmeas_stardat_alone_unit(only1, 1u), 1);
    EXPECT_EQ(gro_attmeas_stardat_alone_unit(none, 0u), -1);
    EXPECT_EQ(gro_attmeas_stardat_alone_unit(none, 1u), -1);
    EXPECT_EQ(gro_attmeas_stardat_alone_unit(nullptr, 0u), -1);
    // a `last` out of 0/1 (state corruption) is survived: treated as "not FHST 1", FHST 1 first
    EXPECT_EQ(gro_attmeas_stardat_alone_unit(both, 7u), 0);
}

}  // namespace
