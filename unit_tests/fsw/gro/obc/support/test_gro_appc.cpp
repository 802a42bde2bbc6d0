// Unit tests: GRO OBC App. C utilities, FASTOX and SMPOS (fsw/gro/obc/gro_appc.[ch]; seed App. C,
// digest C sec 4, sec 5 T-C-*).
//
// Expected values come from: the seed / digest C (anchors, T-C-2 .. T-C-11 worked values), published
// examples (Meeus, Astronomical Algorithms 2nd ed.: ex. 7.a, 7.c, 25.a, 26.a, 47.a), hand calculations
// written in the comments, and second methods coded here with Eigen (axis-angle DCMs, perifocal orbit
// construction, Kepler's equation by bisection, matrix products and inverses, day counting by loop).
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <limits>
#include <random>

extern "C" {
#include "gro_appc.h"
}

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;
constexpr double kMu = 398600.4418;  // km^3/s^2 (digest C T-C-8)
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

// Independent frame-rotation DCM (Wertz convention, v_body = C v_ref) for a rotation by theta about unit
// axis n: C = R^T with R Eigen's active rotation. The matching quaternion is (n sin(theta/2), cos(theta/2)).
Eigen::Matrix3d dcm_axis_angle(const Eigen::Vector3d& n, double theta) {
  return Eigen::AngleAxisd(theta, n.normalized()).toRotationMatrix().transpose();
}

void to_c(const Eigen::Matrix3d& m, double c[3][3]) {
  for (int r = 0; r < 3; ++r) {
    for (int k = 0; k < 3; ++k) {
      c[r][k] = m(r, k);
    }
  }
}

Eigen::Matrix3d from_c(const double c[3][3]) {
  Eigen::Matrix3d m;
  for (int r = 0; r < 3; ++r) {
    for (int k = 0; k < 3; ++k) {
      m(r, k) = c[r][k];
    }
  }
  return m;
}

// Passive frame rotation about body axis k (1..3), as seed C.1.12, built independently from Eigen.
Eigen::Matrix3d passive(int k, double phi) {
  return Eigen::AngleAxisd(phi, Eigen::Vector3d::Unit(k - 1)).toRotationMatrix().transpose();
}

double angle_between(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::atan2(a.cross(b).norm(), a.dot(b));
}

double wrap180(double deg) {
  double x = std::fmod(deg + 180.0, 360.0);
  if (x < 0.0) x += 360.0;
  return x - 180.0;
}

// ------------------------------------------------------------------------------------------ CEULER/EULERC

TEST(GroObcAppC, EulercMatchesAxisAngleAndC11SignRepair) {  // GRO-C.1.2-R1
  double c[3][3];
  // Identity quaternion: C = I. The printed C11 = q1^2 - q2^2 - q3^2 - q4^2 would give C11 = -1 here.
  const double qi[4] = {0.0, 0.0, 0.0, 1.0};
  ASSERT_EQ(gro_eulerc(qi, 0, c), GRO_APPC_OK);
  EXPECT_EQ(c[0][0], 1.0);
  EXPECT_TRUE(from_c(c).isApprox(Eigen::Matrix3d::Identity(), 1e-15));
  // T-C-2: q = (0, 0, sin 15, cos 15) -> A3(30 deg) = [[.866025, .5, 0], [-.5, .866025, 0], [0, 0, 1]].
  const double q30[4] = {0.0, 0.0, std::sin(15.0 * kDeg), std::cos(15.0 * kDeg)};
  ASSERT_EQ(gro_eulerc(q30, 0, c), GRO_APPC_OK);
  const double h = std::sqrt(3.0) / 2.0;
  EXPECT_NEAR(c[0][0], h, 1e-15);
  EXPECT_NEAR(c[0][1], 0.5, 1e-15);
  EXPECT_NEAR(c[1][0], -0.5, 1e-15);
  EXPECT_NEAR(c[1][1], h, 1e-15);
  EXPECT_NEAR(c[2][2], 1.0, 1e-15);
  // Random axis-angle: EULERC(n sin(t/2), cos(t/2)) equals the independent DCM.
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int k = 0; k < 200; ++k) {
    const Eigen::Vector3d n = Eigen::Vector3d(u(rng), u(rng), u(rng)).normalized();
    const double t = kPi * u(rng);
    const double q[4] = {n.x() * std::sin(t / 2), n.y() * std::sin(t / 2), n.z() * std::sin(t / 2), std::cos(t / 2)};
    ASSERT_EQ(gro_eulerc(q, 0, c), GRO_APPC_OK);
    EXPECT_LT((from_c(c) - dcm_axis_angle(n, t)).cwiseAbs().maxCoeff(), 1e-14);
  }
}

TEST(GroObcAppC, EulercNormalisationT_C_3) {  // GRO-C.1.2-R1
  const double q[4] = {0.1, -0.5, 0.3, std::sqrt(1.0 - 0.01 - 0.25 - 0.09)};
  const double q2[4] = {2 * q[0], 2 * q[1], 2 * q[2], 2 * q[3]};
  double c1[3][3], cn[3][3], cu[3][3];
  ASSERT_EQ(gro_eulerc(q, 0, c1), GRO_APPC_OK);
  ASSERT_EQ(gro_eulerc(q2, 1, cn), GRO_APPC_OK);
  ASSERT_EQ(gro_eulerc(q2, 0, cu), GRO_APPC_OK);
  EXPECT_LT((from_c(cn) - from_c(c1)).cwiseAbs().maxCoeff(), 1e-15);        // normalised = EULERC(q)
  EXPECT_LT((from_c(cu) - 4.0 * from_c(c1)).cwiseAbs().maxCoeff(), 1e-14);  // unnormalised = |2|^2 EULERC(q)
  // Drifted quaternion from integration (|q| = 1.01): normalised output is orthonormal.
  const double qd[4] = {1.01 * q[0], 1.01 * q[1], 1.01 * q[2], 1.01 * q[3]};
  ASSERT_EQ(gro_eulerc(qd, 1, cn), GRO_APPC_OK);
  EXPECT_LT((from_c(cn) * from_c(cn).transpose() - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff(), 1e-15);
}

TEST(GroObcAppC, EulercBadInput) {  // GRO-C.1.2-R1
  double c[3][3];
  const double qn[4] = {kNaN, 0.0, 0.0, 1.0};
  EXPECT_EQ(gro_eulerc(qn, 0, c), GRO_APPC_EBADIN);
  EXPECT_TRUE(from_c(c).isApprox(Eigen::Matrix3d::Identity()));
  const double qz[4] = {0.0, 0.0, 0.0, 0.0};
  EXPECT_EQ(gro_eulerc(qz, 1, c), GRO_APPC_EBADIN);  // cannot normalise a zero quaternion
  EXPECT_TRUE(from_c(c).isApprox(Eigen::Matrix3d::Identity()));
  const double qh[4] = {1e200, 1e200, 0.0, 0.0};  // sum of squares overflows
  EXPECT_EQ(gro_eulerc(qh, 1, c), GRO_APPC_EBADIN);
  EXPECT_TRUE(from_c(c).allFinite());
  EXPECT_EQ(gro_eulerc(nullptr, 0, c), GRO_APPC_EBADIN);
  EXPECT_EQ(gro_eulerc(qz, 0, nullptr), GRO_APPC_EBADIN);
}

TEST(GroObcAppC, CeulerRoundTripAllFourBranchesT_C_1) {  // GRO-C.1.1-R1
  // The first branch whose radicand exceeds eps = 0.1 is taken (seed order, not the largest):
  // (0,0,0,1) -> 1 (1+tr = 4), (1,0,0,0) -> 2 (1+tr = 0, 1+C11-C22-C33 = 4), (0,1,0,0) -> 3,
  // (0,0,1,0) -> 4, (.5,.5,.5,.5) -> 1.
  struct Case {
    Eigen::Vector3d axis;
    double theta;
    int branch;
  };
  const Case cases[] = {{{0, 0, 1}, 0.0, 1}, {{1, 0, 0}, kPi, 2},           {{0, 1, 0}, kPi, 3},
                        {{0, 0, 1}, kPi, 4}, {{1, 1, 1}, 2.0 * kPi / 3.0, 1}, {{1, 0.2, -0.1}, 3.0, 2},
                        {{0.1, 1, 0.3}, 3.0, 3}, {{-0.1, 0.1, 1}, 3.0, 4}};
  for (const Case& cs : cases) {
    const Eigen::Vector3d n = cs.axis.normalized();
    double c[3][3], q[4];
    int branch = -1;
    to_c(dcm_axis_angle(n, cs.theta), c);
    ASSERT_EQ(gro_ceuler(c, GRO_CEULER_EPS, q, &branch), GRO_APPC_OK);
    EXPECT_EQ(branch, cs.branch) << n.transpose() << " " << cs.theta;
    const Eigen::Vector4d expect(n.x() * std::sin(cs.theta / 2), n.y() * std::sin(cs.theta / 2),
                                 n.z() * std::sin(cs.theta / 2), std::cos(cs.theta / 2));
    const Eigen::Vector4d got(q[0], q[1], q[2], q[3]);
    EXPECT_LT(std::min((got - expect).norm(), (got + expect).norm()), 1e-14) << got.transpose();
  }
  // Random rotations: CEULER(EULERC(q)) = +-q, every branch reached.
  std::mt19937 rng(11);
  std::normal_distribution<double> g(0.0, 1.0);
  int seen[5] = {0, 0, 0, 0, 0};
  for (int k = 0; k < 4000; ++k) {
    Eigen::Vector4d qv(g(rng), g(rng), g(rng), g(rng));
    if (k % 2 == 0) qv(3) *= 0.05;  // push half of them to small q4 so branches 2..4 are exercised
    qv.normalize();
    const double q[4] = {qv(0), qv(1), qv(2), qv(3)};
    double c[3][3], qo[4];
    int branch = 0;
    ASSERT_EQ(gro_eulerc(q, 0, c), GRO_APPC_OK);
    ASSERT_EQ(gro_ceuler(c, GRO_CEULER_EPS, qo, &branch), GRO_APPC_OK);
    ASSERT_GE(branch, 1);
    ASSERT_LE(branch, 4);
    ++seen[branch];
    const Eigen::Vector4d got(qo[0], qo[1], qo[2], qo[3]);
    EXPECT_LT(std::min((got - qv).norm(), (got + qv).norm()), 1e-13);
  }
  for (int b = 1; b <= 4; ++b) EXPECT_GT(seen[b], 20) << "branch " << b;
}

TEST(GroObcAppC, CeulerBadInput) {  // GRO-C.1.1-R1
  double c[3][3], q[4];
  int branch = 7;
  to_c(Eigen::Matrix3d::Identity(), c);
  c[1][1] = kNaN;
  EXPECT_EQ(gro_ceuler(c, GRO_CEULER_EPS, q, &branch), GRO_APPC_EBADIN);
  EXPECT_EQ(branch, 0);
  EXPECT_EQ(q[3], 1.0);
  EXPECT_EQ(q[0], 0.0);
  to_c(2.0 * Eigen::Matrix3d::Identity(), c);  // not orthonormal
  EXPECT_EQ(gro_ceuler(c, GRO_CEULER_EPS, q, &branch), GRO_APPC_EBADIN);
  to_c(-Eigen::Matrix3d::Identity(), c);  // orthogonal but a reflection (det = -1)
  EXPECT_EQ(gro_ceuler(c, GRO_CEULER_EPS, q, &branch), GRO_APPC_EBADIN);
  to_c(Eigen::Matrix3d::Identity(), c);
  EXPECT_EQ(gro_ceuler(c, -1.0, q, &branch), GRO_APPC_EBADIN);
  EXPECT_EQ(gro_ceuler(c, kNaN, q, &branch), GRO_APPC_EBADIN);
  EXPECT_EQ(gro_ceuler(nullptr, 0.1, q, &branch), GRO_APPC_EBADIN);
  EXPECT_EQ(gro_ceuler(c, 0.1, nullptr, &branch), GRO_APPC_EBADIN);
  EXPECT_EQ(gro_ceuler(c, 0.1, q, nullptr), GRO_APPC_OK);  // branch output is optional
}

TEST(GroObcAppC, QuatMulComposesDcms) {  // GRO-C.1.2-R1, GRO-5.2.2.2-R3 (T-ORIENT-1)
  std::mt19937 rng(3);
  std::normal_distribution<double> g(0.0, 1.0);
  for (int k = 0; k < 100; ++k) {
    Eigen::Vector4d a(g(rng), g(rng), g(rng), g(rng)), b(g(rng), g(rng), g(rng), g(rng));
    a.normalize();
    b.normalize();
    const double qa[4] = {a(0), a(1), a(2), a(3)}, qb[4] = {b(0), b(1), b(2), b(3)};
    double qr[4], ca[3][3], cb[3][3], cr[3][3];
    gro_quat_mul(qa, qb, qr);
    gro_eulerc(qa, 0, ca);
    gro_eulerc(qb, 0, cb);
    gro_eulerc(qr, 0, cr);
    EXPECT_LT((from_c(cr) - from_c(ca) * from_c(cb)).cwiseAbs().maxCoeff(), 1e-14);
  }
}

// ---------------------------------------------------------------------------------------------- JD / DATE

gro_cal_t cal(int y, int mo, int d, int h = 0, int mi = 0, double s = 0.0) {
  gro_cal_t c;
  c.year = y;
  c.month = mo;
  c.day = d;
  c.hour = h;
  c.minute = mi;
  c.second = s;
  return c;
}

TEST(GroObcAppC, JdAnchorsAndMeeus7a) {  // GRO-C.1.9-R1
  double jd = 0.0;
  gro_cal_t c = cal(1957, 9, 1);
  ASSERT_EQ(gro_jd(&c, &jd), GRO_APPC_OK);
  EXPECT_EQ(jd, 2436082.5);  // digest C anchor: TCON epoch
  c = cal(2000, 1, 1, 12);
  ASSERT_EQ(gro_jd(&c, &jd), GRO_APPC_OK);
  EXPECT_EQ(jd, 2451545.0);  // J2000
  c = cal(1899, 12, 31, 12);
  ASSERT_EQ(gro_jd(&c, &jd), GRO_APPC_OK);
  EXPECT_EQ(jd, 2415020.0);  // 1900 January 0.5 (SMPOS epoch)
  c = cal(1957, 10, 4, 19, 26, 24.0);  // Meeus 7.a: 1957 October 4.81 = 4 d 19 h 26 m 24 s
  ASSERT_EQ(gro_jd(&c, &jd), GRO_APPC_OK);
  EXPECT_NEAR(jd, 2436116.31, 1e-8);
  // Second method: count days from 1957-09-01 month by month (Gregorian leap rule written here).
  auto dim = [](int y, int m) {
    static const int t[12] = {31, 28, 31, 30, 31, 30, 31, 31, 30, 31, 30, 31};
    const bool leap = (y % 4 == 0 && y % 100 != 0) || y % 400 == 0;
    return (m == 2 && leap) ? 29 : t[m - 1];
  };
  long days = 0;
  int y = 1957, m = 9;
  for (int step = 0; step < 12 * 150; ++step) {
    c = cal(y, m, 1);
    ASSERT_EQ(gro_jd(&c, &jd), GRO_APPC_OK);
    ASSERT_EQ(jd, 2436082.5 + static_cast<double>(days)) << y << "-" << m;
    days += dim(y, m);
    if (++m > 12) {
      m = 1;
      ++y;
    }
  }
}

TEST(GroObcAppC, DateInverseAndRoundTrip) {  // GRO-C.1.3-R1
  gro_cal_t c;
  ASSERT_EQ(gro_date(2451545.0, &c), GRO_APPC_OK);  // digest T-C-7: DATE(2451545.0) = 2000-01-01 12:00
  EXPECT_EQ(c.year, 2000);
  EXPECT_EQ(c.month, 1);
  EXPECT_EQ(c.day, 1);
  EXPECT_EQ(c.hour, 12);
  EXPECT_EQ(c.minute, 0);
  EXPECT_NEAR(c.second, 0.0, 1e-6);
  ASSERT_EQ(gro_date(2436116.31, &c), GRO_APPC_OK);  // Meeus 7.c: 1957 October 4.81
  EXPECT_EQ(c.year, 1957);
  EXPECT_EQ(c.month, 10);
  EXPECT_EQ(c.day, 4);
  EXPECT_EQ(c.hour, 19);
  EXPECT_EQ(c.minute, 26);
  EXPECT_NEAR(c.second, 24.0, 1e-4);
  for (int y : {1600, 1900, 1957, 1991, 2000, 2024, 2100}) {
    for (int m = 1; m <= 12; ++m) {
      for (int d : {1, 15, 28}) {
        gro_cal_t in = cal(y, m, d, 17, 23, 45.5), out;
        double jd;
        ASSERT_EQ(gro_jd(&in, &jd), GRO_APPC_OK);
        ASSERT_EQ(gro_date(jd, &out), GRO_APPC_OK);
        EXPECT_EQ(out.year, y);
        EXPECT_EQ(out.month, m);
        EXPECT_EQ(out.day, d);
        EXPECT_EQ(out.hour, 17);
        EXPECT_EQ(out.minute, 23);
        EXPECT_NEAR(out.second, 45.5, 1e-4);  // JD double near 2.4e6: ulp 4.7e-10 d = 40 us
      }
    }
  }
}

TEST(GroObcAppC, JdDateBadInput) {  // GRO-C.1.9-R1, GRO-C.1.3-R1
  double jd = 5.0;
  const gro_cal_t bad[] = {cal(1900, 2, 29), cal(1991, 2, 29), cal(1991, 13, 1), cal(1991, 0, 1),
                           cal(1991, 4, 31), cal(1991, 1, 0),  cal(1991, 1, 1, 24), cal(1991, 1, 1, 0, 60),
                           cal(1991, 1, 1, 0, 0, 60.0), cal(1991, 1, 1, 0, 0, -1e-9), cal(1991, 1, 1, 0, 0, kNaN),
                           cal(1000, 1, 1), cal(10000, 1, 1), cal(-2147483647, 1, 1)};
  for (const gro_cal_t& b : bad) {
    jd = 5.0;
    EXPECT_EQ(gro_jd(&b, &jd), GRO_APPC_EBADIN) << b.year << "-" << b.month << "-" << b.day;
    EXPECT_EQ(jd, 0.0);
  }
  gro_cal_t ok = cal(2000, 2, 29);  // 2000 is a leap year
  EXPECT_EQ(gro_jd(&ok, &jd), GRO_APPC_OK);
  EXPECT_EQ(gro_jd(nullptr, &jd), GRO_APPC_EBADIN);
  gro_cal_t c;
  for (double b : {kNaN, kInf, -kInf, 0.0, 1e300, GRO_JD_MIN - 1.0, GRO_JD_MAX + 1.0}) {
    EXPECT_EQ(gro_date(b, &c), GRO_APPC_EBADIN);
    EXPECT_EQ(c.year, 1957);
  }
}

// --------------------------------------------------------------------------------------------------- TCON

TEST(GroObcAppC, Tcon20Tcon40DigestValues) {  // GRO-C.1.13-R1, GRO-C.1.14-R1
  gro_tcon_t c;
  double packed = 0.0, t = -1.0;
  // T-C-7: TCON20(0) = 570901.000000000.
  ASSERT_EQ(gro_tcon20(0.0, &c), GRO_APPC_OK);
  EXPECT_EQ(c.yymmdd, 570901);
  EXPECT_EQ(c.hhmmssmmm, 0);
  // T-C-7: TCON20(1033475696.789) = 900601.123456789. Hand: JD(1990-06-01 0h) = 2448043.5, minus
  // 2436082.5 = 11961 d = 1033430400 s, plus 12:34:56.789 = 45296.789 s.
  ASSERT_EQ(gro_tcon20(1033475696.789, &c), GRO_APPC_OK);
  EXPECT_EQ(c.yymmdd, 900601);
  EXPECT_EQ(c.hhmmssmmm, 123456789);
  ASSERT_EQ(gro_tcon20_packed(1033475696.789, &packed), GRO_APPC_OK);
  EXPECT_NEAR(packed, 900601.123456789, 2e-10);
  ASSERT_EQ(gro_tcon40(&c, &t), GRO_APPC_OK);
  EXPECT_NEAR(t, 1033475696.789, 1e-6);
  ASSERT_EQ(gro_tcon40_packed(900601.123456789, &t), GRO_APPC_OK);
  EXPECT_NEAR(t, 1033475696.789, 1e-6);
  // J2000 (2000-01-01 12:00) = (2451545.0 - 2436082.5) d = 15462.5 d = 1335960000 s; YY = 100.
  ASSERT_EQ(gro_tcon20(1335960000.0, &c), GRO_APPC_OK);
  EXPECT_EQ(c.yymmdd, 1000101);
  EXPECT_EQ(c.hhmmssmmm, 120000000);
  // Leap day 1992-02-29 23:59:59.999: JD(1992-02-29) = 2448681.5 -> 12599 d.
  ASSERT_EQ(gro_tcon20(12599.0 * 86400.0 + 86399.999, &c), GRO_APPC_OK);
  EXPECT_EQ(c.yymmdd, 920229);
  EXPECT_EQ(c.hhmmssmmm, 235959999);
  // Rounding to the nearest millisecond carries into the next day.
  ASSERT_EQ(gro_tcon20(12599.0 * 86400.0 + 86399.9996, &c), GRO_APPC_OK);
  EXPECT_EQ(c.yymmdd, 920301);
  EXPECT_EQ(c.hhmmssmmm, 0);
}

TEST(GroObcAppC, TconRoundTrips) {  // GRO-C.1.13-R1, GRO-C.1.14-R1
  std::mt19937 rng(17);
  std::uniform_int_distribution<long long> ms(0, 4300000000000LL);
  for (int k = 0; k < 3000; ++k) {
    const double t = static_cast<double>(ms(rng)) / 1000.0;
    gro_tcon_t c;
    double back = -1.0, packed = 0.0, back2 = -1.0;
    ASSERT_EQ(gro_tcon20(t, &c), GRO_APPC_OK);
    ASSERT_EQ(gro_tcon40(&c, &back), GRO_APPC_OK);
    EXPECT_NEAR(back, t, 1e-6);
    ASSERT_EQ(gro_tcon20_packed(t, &packed), GRO_APPC_OK);
    ASSERT_EQ(gro_tcon40_packed(packed, &back2), GRO_APPC_OK);
    EXPECT_NEAR(back2, t, 1e-6);
    // Consistency with JD/DATE (independent calendar path): the date of JD = epoch + t/86400.
    gro_cal_t cd;
    ASSERT_EQ(gro_date(GRO_TCON_EPOCH_JD + std::floor(t / 86400.0) + 0.5, &cd), GRO_APPC_OK);
    EXPECT_EQ(c.yymmdd, (cd.year - 1900) * 10000 + cd.month * 100 + cd.day);
  }
}

TEST(GroObcAppC, TconBadInput) {  // GRO-C.1.13-R1, GRO-C.1.14-R1
  gro_tcon_t c;
  for (double b : {kNaN, kInf, -1.0, -1e-3, 5e9, 1e300}) {
    EXPECT_EQ(gro_tcon20(b, &c), GRO_APPC_EBADIN) << b;
    EXPECT_EQ(c.yymmdd, 570901);
  }
  double t = 7.0;
  const gro_tcon_t bad[] = {{570831, 0},         {911301, 0},         {910230, 0}, {910101, 240000000},
                            {910101, 6000000},   {910101, 60000},     {910101, -1}, {-5, 0},
                            {570901, 1000000000}};
  for (const gro_tcon_t& b : bad) {
    t = 7.0;
    EXPECT_EQ(gro_tcon40(&b, &t), GRO_APPC_EBADIN) << b.yymmdd << "." << b.hhmmssmmm;
    EXPECT_EQ(t, 0.0);
  }
  for (double b : {kNaN, -kInf, 0.0, 570831.5, 2.5e6, 910230.0}) {
    EXPECT_EQ(gro_tcon40_packed(b, &t), GRO_APPC_EBADIN) << b;
  }
  EXPECT_EQ(gro_tcon20(0.0, nullptr), GRO_APPC_EBADIN);
  EXPECT_EQ(gro_tcon40(nullptr, &t), GRO_APPC_EBADIN);
}

// ---------------------------------------------------------------------------------- DCROSS, DGM*, DUNVEC

TEST(GroObcAppC, DcrossT_C_4) {  // GRO-C.1.4-R1
  const double x[3] = {1, 0, 0}, y[3] = {0, 1, 0};
  double z[3];
  ASSERT_EQ(gro_dcross(x, y, z), GRO_APPC_OK);
  EXPECT_EQ(z[0], 0.0);
  EXPECT_EQ(z[1], 0.0);
  EXPECT_EQ(z[2], 1.0);
  const double a[3] = {1.5, -2.0, 0.25}, b[3] = {-0.5, 3.0, 4.0};
  double ab[3], ba[3];
  gro_dcross(a, b, ab);
  gro_dcross(b, a, ba);
  const Eigen::Vector3d e = Eigen::Vector3d(a[0], a[1], a[2]).cross(Eigen::Vector3d(b[0], b[1], b[2]));
  for (int k = 0; k < 3; ++k) {
    EXPECT_DOUBLE_EQ(ab[k], -ba[k]);
    EXPECT_DOUBLE_EQ(ab[k], e(k));
  }
  double al[3] = {a[0], a[1], a[2]};
  gro_dcross(al, b, al);  // aliasing allowed
  EXPECT_DOUBLE_EQ(al[2], e(2));
  const double n[3] = {kNaN, 0, 0};
  EXPECT_EQ(gro_dcross(n, b, z), GRO_APPC_EBADIN);
  EXPECT_EQ(z[0], 0.0);
}

TEST(GroObcAppC, DgmprdDgmtraColumnMajor) {  // GRO-C.1.5-R1, GRO-C.1.6-R1
  // Column-major storage as the seed (FORTRAN): Eigen's default storage is column-major too.
  Eigen::Matrix<double, 2, 3> a;
  a << 1, 2, 3, 4, 5, 6;
  Eigen::Matrix<double, 3, 2> b;
  b << 7, 8, 9, 10, 11, 12;
  double c[4];
  ASSERT_EQ(gro_dgmprd(a.data(), b.data(), 2, 3, 2, c), GRO_APPC_OK);
  // Hand: [1 2 3; 4 5 6] [7 8; 9 10; 11 12] = [58 64; 139 154]; column-major (58, 139, 64, 154).
  EXPECT_EQ(c[0], 58.0);
  EXPECT_EQ(c[1], 139.0);
  EXPECT_EQ(c[2], 64.0);
  EXPECT_EQ(c[3], 154.0);
  double at[6];
  ASSERT_EQ(gro_dgmtra(a.data(), 2, 3, at), GRO_APPC_OK);
  const Eigen::Matrix<double, 3, 2> aT = a.transpose();
  for (int k = 0; k < 6; ++k) EXPECT_EQ(at[k], aT.data()[k]);
  // 6 x 6 random, aliased output.
  Eigen::Matrix<double, 6, 6> m = Eigen::Matrix<double, 6, 6>::Random(), n = Eigen::Matrix<double, 6, 6>::Random();
  const Eigen::Matrix<double, 6, 6> mn = m * n;
  ASSERT_EQ(gro_dgmprd(m.data(), n.data(), 6, 6, 6, m.data()), GRO_APPC_OK);
  EXPECT_LT((m - mn).cwiseAbs().maxCoeff(), 1e-14);
  const Eigen::Matrix<double, 6, 6> mt = mn.transpose();
  ASSERT_EQ(gro_dgmtra(m.data(), 6, 6, m.data()), GRO_APPC_OK);
  EXPECT_EQ(m, mt);
  // Bad dims and NaN.
  EXPECT_EQ(gro_dgmprd(a.data(), b.data(), 0, 3, 2, c), GRO_APPC_EBADIN);
  EXPECT_EQ(gro_dgmprd(a.data(), b.data(), 2, 7, 2, c), GRO_APPC_EBADIN);
  EXPECT_EQ(gro_dgmprd(a.data(), b.data(), 2, 3, -1, c), GRO_APPC_EBADIN);
  EXPECT_EQ(gro_dgmtra(a.data(), 2, 1000000, at), GRO_APPC_EBADIN);
  a(1, 1) = kNaN;
  EXPECT_EQ(gro_dgmprd(a.data(), b.data(), 2, 3, 2, c), GRO_APPC_EBADIN);
  for (double v : c) EXPECT_EQ(v, 0.0);
  EXPECT_EQ(gro_dgmtra(a.data(), 2, 3, at), GRO_APPC_EBADIN);
  for (double v : at) EXPECT_EQ(v, 0.0);
}

TEST(GroObcAppC, Dunvec) {  // GRO-C.1.7-R1
  const double v[3] = {3.0, 4.0, 0.0};
  double u[3], mag = 0.0;
  ASSERT_EQ(gro_dunvec(v, u, &mag), GRO_APPC_OK);
  EXPECT_DOUBLE_EQ(mag, 5.0);
  EXPECT_DOUBLE_EQ(u[0], 0.6);
  EXPECT_DOUBLE_EQ(u[1], 0.8);
  EXPECT_EQ(u[2], 0.0);
  const double z[3] = {0.0, 0.0, 0.0};
  EXPECT_EQ(gro_dunvec(z, u, &mag), GRO_APPC_ESINGULAR);
  EXPECT_EQ(mag, 0.0);
  EXPECT_EQ(u[0], 0.0);
  const double n[3] = {1.0, kNaN, 0.0}, h[3] = {1e300, 1e300, 0.0};
  EXPECT_EQ(gro_dunvec(n, u, &mag), GRO_APPC_EBADIN);
  EXPECT_EQ(gro_dunvec(h, u, &mag), GRO_APPC_EBADIN);  // |v| overflows
  EXPECT_EQ(u[0], 0.0);
  EXPECT_EQ(mag, 0.0);
}

// ------------------------------------------------------------------------------------------------ INVERT

TEST(GroObcAppC, Invert3AgainstEigenAndPivoting) {  // GRO-C.1.10-R1
  std::mt19937 rng(23);
  std::uniform_real_distribution<double> u(-2.0, 2.0);
  for (int k = 0; k < 200; ++k) {
    Eigen::Matrix3d a;
    for (int i = 0; i < 9; ++i) a.data()[i] = u(rng);
    if (std::fabs(a.determinant()) < 0.05) continue;
    const Eigen::Vector3d cv(u(rng), u(rng), u(rng));
    double ac[3][3], ai[3][3], c[3] = {cv(0), cv(1), cv(2)}, x[3];
    to_c(a, ac);
    ASSERT_EQ(gro_invert3(ac, c, ai, x), GRO_APPC_OK);
    EXPECT_LT((from_c(ai) - a.inverse()).cwiseAbs().maxCoeff(), 1e-9 * a.inverse().cwiseAbs().maxCoeff());
    EXPECT_LT((a * Eigen::Vector3d(x[0], x[1], x[2]) - cv).norm(), 1e-10);
  }
  // Zero on the diagonal needs a row swap: a permutation matrix is its own inverse.
  double p[3][3] = {{0, 1, 0}, {1, 0, 0}, {0, 0, 1}}, pi[3][3];
  ASSERT_EQ(gro_invert3(p, nullptr, pi, nullptr), GRO_APPC_OK);
  for (int r = 0; r < 3; ++r)
    for (int k = 0; k < 3; ++k) EXPECT_EQ(pi[r][k], p[r][k]);
  // Singular (rank 2): row 3 = row 1 + row 2.
  double s[3][3] = {{1, 2, 3}, {4, 5, 6}, {5, 7, 9}}, si[3][3], c[3] = {1, 2, 3}, x[3] = {9, 9, 9};
  EXPECT_EQ(gro_invert3(s, c, si, x), GRO_APPC_ESINGULAR);
  EXPECT_EQ(x[0], 0.0);
  EXPECT_EQ(si[0][0], 0.0);
  double z[3][3] = {{0, 0, 0}, {0, 0, 0}, {0, 0, 0}};
  EXPECT_EQ(gro_invert3(z, c, si, x), GRO_APPC_ESINGULAR);
  s[0][0] = kInf;
  EXPECT_EQ(gro_invert3(s, c, si, x), GRO_APPC_EBADIN);
  EXPECT_TRUE(from_c(si).allFinite());
}

// ------------------------------------------------------------------------------------------------- ORTHO

TEST(GroObcAppC, OrthoT_C_5AllOrders) {  // GRO-C.1.11-R1
  const double x[3] = {1, 0, 0}, v[3] = {1, 1, 0};
  double a[3][3];
  ASSERT_EQ(gro_ortho(x, v, 1, 2, 3, a), GRO_APPC_OK);
  EXPECT_LT((from_c(a) - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff(), 1e-15);
  const int perms[6][3] = {{1, 2, 3}, {1, 3, 2}, {2, 1, 3}, {2, 3, 1}, {3, 1, 2}, {3, 2, 1}};
  const Eigen::Vector3d uu = Eigen::Vector3d(0.3, -0.4, 0.8).normalized(), vv(1.0, 2.0, -0.5);
  const double u3[3] = {uu(0), uu(1), uu(2)}, v3[3] = {vv(0), vv(1), vv(2)};
  for (const auto& p : perms) {
    ASSERT_EQ(gro_ortho(u3, v3, p[0], p[1], p[2], a), GRO_APPC_OK);
    const Eigen::Matrix3d m = from_c(a);
    EXPECT_NEAR(m.determinant(), 1.0, 1e-14);
    EXPECT_LT((m * m.transpose() - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff(), 1e-14);
    EXPECT_LT((m.col(p[0] - 1) - uu).norm(), 1e-15);  // column i = u
    // Column j lies along v - (u.v)u (second method: Gram-Schmidt).
    const Eigen::Vector3d j = (vv - uu.dot(vv) * uu).normalized();
    EXPECT_LT((m.col(p[1] - 1) - j).norm(), 1e-14);
  }
  // Degenerate and bad inputs.
  const double par[3] = {-2.0, 0.0, 0.0};
  EXPECT_EQ(gro_ortho(x, par, 1, 2, 3, a), GRO_APPC_ESINGULAR);
  EXPECT_TRUE(from_c(a).isApprox(Eigen::Matrix3d::Identity()));
  const double zero[3] = {0, 0, 0}, nan3[3] = {kNaN, 1, 0};
  EXPECT_EQ(gro_ortho(zero, v, 1, 2, 3, a), GRO_APPC_ESINGULAR);
  EXPECT_EQ(gro_ortho(x, nan3, 1, 2, 3, a), GRO_APPC_EBADIN);
  EXPECT_EQ(gro_ortho(x, v, 1, 1, 3, a), GRO_APPC_EBADIN);
  EXPECT_EQ(gro_ortho(x, v, 0, 2, 3, a), GRO_APPC_EBADIN);
  EXPECT_EQ(gro_ortho(x, v, 1, 2, 4, a), GRO_APPC_EBADIN);
}

// ------------------------------------------------------------------------------------------------ ROTMAT

TEST(GroObcAppC, RotmatT_C_6AndSequenceOrder) {  // GRO-C.1.12-R1
  double t[3][3];
  // T-C-6: A1(90) y = (0, 0, -1); A2(90) z = (-1, 0, 0); A3(90) x = (0, -1, 0).
  const double q = 90.0 * kDeg;
  ASSERT_EQ(gro_axis_rot(1, q, t), GRO_APPC_OK);
  EXPECT_LT((from_c(t) * Eigen::Vector3d::UnitY() - Eigen::Vector3d(0, 0, -1)).norm(), 1e-15);
  ASSERT_EQ(gro_axis_rot(2, q, t), GRO_APPC_OK);
  EXPECT_LT((from_c(t) * Eigen::Vector3d::UnitZ() - Eigen::Vector3d(-1, 0, 0)).norm(), 1e-15);
  ASSERT_EQ(gro_axis_rot(3, q, t), GRO_APPC_OK);
  EXPECT_LT((from_c(t) * Eigen::Vector3d::UnitX() - Eigen::Vector3d(0, -1, 0)).norm(), 1e-15);
  // First rotation applied first (rightmost): sequence 3 then 1, 90 deg each. Hand: A3(90) x = (0,-1,0),
  // then A1(90) (0,-1,0) = (0, 0, 1). The other order would give A3(90) A1(90) x = (0, -1, 0).
  const int ax31[3] = {3, 1, 1};
  const double an31[3] = {q, q, 0.0};
  ASSERT_EQ(gro_rotmat(ax31, an31, t), GRO_APPC_OK);
  EXPECT_LT((from_c(t) * Eigen::Vector3d::UnitX() - Eigen::Vector3d(0, 0, 1)).norm(), 1e-15);
  // Euler 3-1-3 and 3-2-1 against Eigen passive rotations: T = A_k3(p3) A_k2(p2) A_k1(p1).
  const int seqs[4][3] = {{3, 1, 3}, {3, 2, 1}, {1, 2, 3}, {2, 3, 1}};
  const double ang[3] = {0.7, -1.1, 2.5};
  for (const auto& s : seqs) {
    ASSERT_EQ(gro_rotmat(s, ang, t), GRO_APPC_OK);
    const Eigen::Matrix3d e = passive(s[2], ang[2]) * passive(s[1], ang[1]) * passive(s[0], ang[0]);
    EXPECT_LT((from_c(t) - e).cwiseAbs().maxCoeff(), 1e-15);
    float tf[3][3];
    const float angf[3] = {0.7f, -1.1f, 2.5f};
    ASSERT_EQ(gro_rotmt4(s, angf, tf), GRO_APPC_OK);
    for (int r = 0; r < 3; ++r)
      for (int k = 0; k < 3; ++k) EXPECT_NEAR(static_cast<double>(tf[r][k]), e(r, k), 2e-7);
  }
  // Bad axis / angle -> identity.
  const int bad_ax[3] = {3, 0, 1};
  EXPECT_EQ(gro_rotmat(bad_ax, ang, t), GRO_APPC_EBADIN);
  EXPECT_TRUE(from_c(t).isApprox(Eigen::Matrix3d::Identity()));
  const int ax4[3] = {4, 1, 1};
  EXPECT_EQ(gro_rotmat(ax4, ang, t), GRO_APPC_EBADIN);
  const double nan_ang[3] = {0.1, kNaN, 0.2};
  EXPECT_EQ(gro_rotmat(seqs[0], nan_ang, t), GRO_APPC_EBADIN);
  EXPECT_TRUE(from_c(t).isApprox(Eigen::Matrix3d::Identity()));
  EXPECT_EQ(gro_axis_rot(1, kInf, t), GRO_APPC_EBADIN);
}

// ------------------------------------------------------------------------------------------------ FASTOX

// Independent orbit construction: perifocal position/velocity (r cos nu, r sin nu, 0),
// sqrt(mu/p) (-sin nu, e + cos nu, 0), rotated by R3(Omega) R1(i) R3(omega) (active, Eigen).
void perifocal_state(double a, double e, double inc, double raan, double argp, double ecc_anom, Eigen::Vector3d& r,
                     Eigen::Vector3d& v) {
  const double nu =
      2.0 * std::atan2(std::sqrt(1 + e) * std::sin(ecc_anom / 2), std::sqrt(1 - e) * std::cos(ecc_anom / 2));
  const double p = a * (1 - e * e);
  const double rr = p / (1 + e * std::cos(nu));
  const Eigen::Matrix3d rot = (Eigen::AngleAxisd(raan, Eigen::Vector3d::UnitZ()) *
                               Eigen::AngleAxisd(inc, Eigen::Vector3d::UnitX()) *
                               Eigen::AngleAxisd(argp, Eigen::Vector3d::UnitZ()))
                                  .toRotationMatrix();
  r = rot * Eigen::Vector3d(rr * std::cos(nu), rr * std::sin(nu), 0.0);
  v = rot * (std::sqrt(kMu / p) * Eigen::Vector3d(-std::sin(nu), e + std::cos(nu), 0.0));
}

// Kepler's equation by bisection (f(E) = E - e sin E - M is increasing; E lies in [M - e, M + e]).
double kepler_bisect(double m, double e) {
  double lo = m - e - 1e-12, hi = m + e + 1e-12;
  for (int k = 0; k < 200; ++k) {
    const double mid = 0.5 * (lo + hi);
    (mid - e * std::sin(mid) - m < 0.0 ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

gro_kep_t kep(double a, double e, double i, double raan, double argp, double m0, double epoch = 0.0) {
  gro_kep_t k;
  k.a_km = a;
  k.e = e;
  k.i_rad = i;
  k.raan_rad = raan;
  k.argp_rad = argp;
  k.m0_rad = m0;
  k.epoch_s = epoch;
  return k;
}

TEST(GroObcAppC, FastoxCircularQuarterPeriodT_C_8) {  // GRO-C.2.1-R1
  const double a = 6828.14, inc = 28.5 * kDeg;
  const gro_kep_t el = kep(a, 0.0, inc, 0.0, 0.0, 0.0, 1000.0);
  double r[3], v[3];
  int it = -1;
  ASSERT_EQ(gro_fastox(&el, 1000.0, kMu, GRO_FASTOX_OPT_VEL, r, v, &it), GRO_APPC_OK);
  EXPECT_EQ(it, 0);  // M = 0 -> E = 0, no iteration (seed)
  // Closed form: r = (a, 0, 0); v = sqrt(mu/a) (0, cos i, sin i) = (0, 6.7145387, 3.6456971).
  const double vc = std::sqrt(kMu / a);
  EXPECT_NEAR(r[0], a, 1e-9);
  EXPECT_NEAR(r[1], 0.0, 1e-9);
  EXPECT_NEAR(r[2], 0.0, 1e-9);
  EXPECT_NEAR(v[1], vc * std::cos(inc), 1e-12);
  EXPECT_NEAR(v[2], vc * std::sin(inc), 1e-12);
  EXPECT_NEAR(v[1], 6.7145387, 1e-7);
  EXPECT_NEAR(v[2], 3.6456971, 1e-7);
  // A quarter period later: r = a (0, cos i, sin i) = (0, 6000.6863, 3258.1068), v = (-vc, 0, 0).
  const double quarter = 0.25 * 2.0 * kPi * std::sqrt(a * a * a / kMu);
  ASSERT_EQ(gro_fastox(&el, 1000.0 + quarter, kMu, GRO_FASTOX_OPT_VEL, r, v, &it), GRO_APPC_OK);
  EXPECT_NEAR(r[0], 0.0, 1e-6);
  EXPECT_NEAR(r[1], a * std::cos(inc), 1e-6);
  EXPECT_NEAR(r[2], a * std::sin(inc), 1e-6);
  EXPECT_NEAR(r[1], 6000.6863, 1e-4);
  EXPECT_NEAR(r[2], 3258.1068, 1e-4);
  EXPECT_NEAR(v[0], -vc, 1e-9);
  EXPECT_NEAR(v[0], -7.6404279, 1e-7);
  EXPECT_NEAR(v[1], 0.0, 1e-9);
  // Without OPT_VEL, v may be NULL.
  EXPECT_EQ(gro_fastox(&el, 1000.0 + quarter, kMu, 0u, r, nullptr, nullptr), GRO_APPC_OK);
  EXPECT_NEAR(r[1], a * std::cos(inc), 1e-6);
}

TEST(GroObcAppC, FastoxEccentricT_C_9CosIRepairAndBisection) {  // GRO-C.2.1-R1
  // T-C-9: a = 7000, e = 0.1, i = 28.5, Omega = 40, omega = 60, M0 = 30 deg -> E = 0.5782551 (3 iterations),
  // r = (-4148.8109, 3830.7801, 3041.2860), v = (-6.0126622, -5.5811966, -0.2229267). Omega != 0 makes the
  // printed C-13 "sin i" give a different y (the repaired cos i is used).
  const gro_kep_t el = kep(7000.0, 0.1, 28.5 * kDeg, 40.0 * kDeg, 60.0 * kDeg, 30.0 * kDeg);
  double r[3], v[3], ecc;
  int it = 0;
  ASSERT_EQ(gro_kepler(30.0 * kDeg, 0.1, &ecc, &it), GRO_APPC_OK);
  EXPECT_EQ(it, 3);
  EXPECT_NEAR(ecc, 0.5782551, 1e-7);
  EXPECT_NEAR(ecc, kepler_bisect(30.0 * kDeg, 0.1), 1e-12);
  ASSERT_EQ(gro_fastox(&el, 0.0, kMu, GRO_FASTOX_OPT_VEL, r, v, nullptr), GRO_APPC_OK);
  const Eigen::Vector3d rg(r[0], r[1], r[2]), vg(v[0], v[1], v[2]);
  EXPECT_LT((rg - Eigen::Vector3d(-4148.8109, 3830.7801, 3041.2860)).norm(), 5e-4);
  EXPECT_LT((vg - Eigen::Vector3d(-6.0126622, -5.5811966, -0.2229267)).norm(), 5e-7);
  // The printed form y = r[cos u sin O + sin u cos O sin i] differs by far more than the tolerance.
  const double u = 60.0 * kDeg + 2.0 * std::atan(std::sqrt(1.1 / 0.9) * std::tan(0.5782551 / 2));
  const double printed_y =
      rg.norm() * (std::cos(u) * std::sin(40 * kDeg) + std::sin(u) * std::cos(40 * kDeg) * std::sin(28.5 * kDeg));
  EXPECT_GT(std::fabs(printed_y - r[1]), 100.0);
  // Vis-viva.
  EXPECT_NEAR(vg.squaredNorm(), kMu * (2.0 / rg.norm() - 1.0 / 7000.0), 1e-10);
  // Over a whole orbit and several eccentricities: the independent perifocal construction with E by bisection.
  for (double e : {0.0, 0.001, 0.1, 0.5, 0.9}) {
    const gro_kep_t ek = kep(8000.0, e, 63.4 * kDeg, 200.0 * kDeg, 270.0 * kDeg, 10.0 * kDeg, 50.0);
    const double n = std::sqrt(kMu / (8000.0 * 8000.0 * 8000.0));
    for (double t = 50.0; t < 50.0 + 3.0 * 2.0 * kPi / n; t += 313.7) {
      double m = 10.0 * kDeg + n * (t - 50.0);
      m = std::fmod(m, 2 * kPi);
      Eigen::Vector3d re, ve;
      perifocal_state(8000.0, e, 63.4 * kDeg, 200.0 * kDeg, 270.0 * kDeg, kepler_bisect(m, e), re, ve);
      ASSERT_EQ(gro_fastox(&ek, t, kMu, GRO_FASTOX_OPT_VEL, r, v, &it), GRO_APPC_OK) << e << " " << t;
      EXPECT_LE(it, GRO_FASTOX_MAX_ITER);
      EXPECT_LT((Eigen::Vector3d(r[0], r[1], r[2]) - re).norm(), 1e-6) << e << " " << t;
      EXPECT_LT((Eigen::Vector3d(v[0], v[1], v[2]) - ve).norm(), 1e-9) << e << " " << t;
    }
  }
}

TEST(GroObcAppC, FastoxKeplerEdgeCasesT_C_10) {  // GRO-C.2.1-R1
  // M = 0 -> E = 0, r = a(1 - e) at perigee along P (Omega = omega = 0 -> +X).
  const gro_kep_t el = kep(7000.0, 0.3, 0.5, 0.0, 0.0, 0.0);
  double r[3], ecc;
  int it = -1;
  ASSERT_EQ(gro_fastox(&el, 0.0, kMu, 0u, r, nullptr, &it), GRO_APPC_OK);
  EXPECT_EQ(it, 0);
  EXPECT_NEAR(r[0], 7000.0 * 0.7, 1e-9);
  // Near-parabolic: bounded iterations, finite and Kepler-consistent where converged; never a hang.
  for (double e : {0.99, 0.999999, 1.0 - 1e-15}) {
    for (double m = -3.1; m < 3.2; m += 0.05) {
      const int rc = gro_kepler(m, e, &ecc, &it);
      ASSERT_TRUE(rc == GRO_APPC_OK || rc == GRO_APPC_ENOCONV);
      EXPECT_LE(it, GRO_FASTOX_MAX_ITER);
      EXPECT_TRUE(std::isfinite(ecc));
      if (rc == GRO_APPC_OK) {
        EXPECT_NEAR(ecc - e * std::sin(ecc), m, 1e-9) << e << " " << m;
      }
    }
  }
  // Many revolutions of M: E keeps the turns.
  ASSERT_EQ(gro_kepler(100.0, 0.2, &ecc, &it), GRO_APPC_OK);
  EXPECT_NEAR(ecc - 0.2 * std::sin(ecc), 100.0, 1e-9);
}

TEST(GroObcAppC, FastoxJ2SecularRates) {  // GRO-C.2.1-R1
  // 450 km circular, i = 28.5 deg: nodal regression closed form -3/2 n J2 (Re/a)^2 cos i (hand: -6.8977 deg/day).
  const double a = 6378.137 + 450.0, inc = 28.5 * kDeg;
  const double n = std::sqrt(kMu / (a * a * a));
  const double k = 1.08262668e-3 * (6378.137 / a) * (6378.137 / a);
  const double odot = -1.5 * n * k * std::cos(inc);
  EXPECT_NEAR(odot * 86400.0 / kDeg, -6.8977, 1e-3);
  const gro_kep_t el = kep(a, 0.0, inc, 0.3, 0.0, 0.0);
  double r[3], v[3];
  const double t = 86400.0;
  ASSERT_EQ(gro_fastox(&el, t, kMu, GRO_FASTOX_OPT_J2 | GRO_FASTOX_OPT_VEL, r, v, nullptr), GRO_APPC_OK);
  // Closed-form first-order secular model (Vallado 9-41, e = 0, p = a): u = (omega_dot + M_dot) t with
  // omega_dot = 3/4 n k (4 - 5 sin^2 i), M_dot = n (1 + 3/4 k (3 cos^2 i - 1)); Omega = 0.3 + Omega_dot t.
  const double si2 = std::sin(inc) * std::sin(inc);
  const double wdot = 0.75 * n * k * (4.0 - 5.0 * si2);
  const double mdot = n * (1.0 + 0.75 * k * (3.0 * (1.0 - si2) - 1.0));
  const double uu = (wdot + mdot) * t, om = 0.3 + odot * t;
  const Eigen::Vector3d expect =
      a * Eigen::Vector3d(std::cos(uu) * std::cos(om) - std::sin(uu) * std::sin(om) * std::cos(inc),
                          std::cos(uu) * std::sin(om) + std::sin(uu) * std::cos(om) * std::cos(inc),
                          std::sin(uu) * std::sin(inc));
  EXPECT_LT((Eigen::Vector3d(r[0], r[1], r[2]) - expect).norm(), 1e-5);
  // The regression is visible: without it (Omega = 0.3) the point is far off.
  EXPECT_GT((Eigen::Vector3d(r[0], r[1], r[2]) -
             a * Eigen::Vector3d(std::cos(uu) * std::cos(0.3) - std::sin(uu) * std::sin(0.3) * std::cos(inc),
                                 std::cos(uu) * std::sin(0.3) + std::sin(uu) * std::cos(0.3) * std::cos(inc),
                                 std::sin(uu) * std::sin(inc)))
                .norm(),
            100.0);
  // The velocity is the time derivative of the J2 position (central difference, h = 0.05 s).
  double rp[3], rm[3];
  gro_fastox(&el, t + 0.05, kMu, GRO_FASTOX_OPT_J2, rp, nullptr, nullptr);
  gro_fastox(&el, t - 0.05, kMu, GRO_FASTOX_OPT_J2, rm, nullptr, nullptr);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR((rp[i] - rm[i]) / 0.1, v[i], 1e-5);
  // Without J2 the node stays.
  ASSERT_EQ(gro_fastox(&el, t, kMu, GRO_FASTOX_OPT_VEL, r, v, nullptr), GRO_APPC_OK);
  const Eigen::Vector3d h0 = Eigen::Vector3d(r[0], r[1], r[2]).cross(Eigen::Vector3d(v[0], v[1], v[2]));
  EXPECT_NEAR(std::atan2(h0.x(), -h0.y()), 0.3, 1e-12);
}

TEST(GroObcAppC, FastoxBadInput) {  // GRO-C.2.1-R1
  const gro_kep_t good = kep(7000.0, 0.1, 0.5, 0.1, 0.2, 0.3);
  double r[3] = {9, 9, 9}, v[3] = {9, 9, 9};
  auto expect_bad = [&](const gro_kep_t& el, double t, double mu, unsigned opts) {
    r[0] = r[1] = r[2] = v[0] = v[1] = v[2] = 9.0;
    EXPECT_EQ(gro_fastox(&el, t, mu, opts, r, v, nullptr), GRO_APPC_EBADIN);
    for (int i = 0; i < 3; ++i) {
      EXPECT_EQ(r[i], 0.0);
      EXPECT_EQ(v[i], 0.0);
    }
  };
  gro_kep_t b = good;
  b.e = 1.0;
  expect_bad(b, 0.0, kMu, GRO_FASTOX_OPT_VEL);
  b.e = -0.1;
  expect_bad(b, 0.0, kMu, GRO_FASTOX_OPT_VEL);
  b = good;
  b.a_km = -7000.0;
  expect_bad(b, 0.0, kMu, GRO_FASTOX_OPT_VEL);
  b.a_km = kNaN;
  expect_bad(b, 0.0, kMu, GRO_FASTOX_OPT_VEL);
  b = good;
  b.raan_rad = kInf;
  expect_bad(b, 0.0, kMu, GRO_FASTOX_OPT_VEL);
  expect_bad(good, kNaN, kMu, GRO_FASTOX_OPT_VEL);
  expect_bad(good, 1e12, kMu, GRO_FASTOX_OPT_VEL);  // |t - t0| beyond the cap
  expect_bad(good, 0.0, 0.0, GRO_FASTOX_OPT_VEL);
  expect_bad(good, 0.0, -kMu, GRO_FASTOX_OPT_VEL);
  expect_bad(good, 0.0, kMu, 4u);  // unknown option bit
  EXPECT_EQ(gro_fastox(&good, 0.0, kMu, GRO_FASTOX_OPT_VEL, r, nullptr, nullptr), GRO_APPC_EBADIN);
  EXPECT_EQ(gro_fastox(nullptr, 0.0, kMu, 0u, r, v, nullptr), GRO_APPC_EBADIN);
  double ecc = 5.0;
  EXPECT_EQ(gro_kepler(kNaN, 0.1, &ecc, nullptr), GRO_APPC_EBADIN);
  EXPECT_EQ(ecc, 0.0);
  EXPECT_EQ(gro_kepler(1.0, 1.0, &ecc, nullptr), GRO_APPC_EBADIN);
  EXPECT_EQ(gro_kepler(1e300, 0.1, &ecc, nullptr), GRO_APPC_EBADIN);
}

// ------------------------------------------------------------------------------------------------- SMPOS

TEST(GroObcAppC, SmposSunMeeus25aAnd26a) {  // GRO-C.2.2-R1
  gro_smpos_t s;
  ASSERT_EQ(gro_smpos(2448908.5, &s), GRO_APPC_OK);  // 1992 October 13.0 TD
  // Meeus 25.a: true geometric longitude 199.90988 deg (mean equinox of date), R = 0.99766 au.
  EXPECT_LT(std::fabs(wrap180(s.sun_lon_rad / kDeg - 199.90988)), 0.01);  // seed: Sun error ~0.01 deg
  EXPECT_NEAR(s.sun_dist_km / GRO_AU_KM, 0.99766, 2e-4);
  // Meeus 26.a: geometric rectangular coordinates, J2000 (FK5), au.
  const Eigen::Vector3d j2000(-0.9373959, -0.3131679, -0.1357792);
  const Eigen::Vector3d got(s.sun_eci_km[0], s.sun_eci_km[1], s.sun_eci_km[2]);
  EXPECT_LT(angle_between(got, j2000), 0.01 * kDeg);
  EXPECT_NEAR(got.norm() / GRO_AU_KM, j2000.norm(), 2e-4);
  // Digest C T-C-11 formula values: lambda_S(J2000.0) = 280.38136, lambda_S(1900 Jan 0.5) = 279.64459.
  ASSERT_EQ(gro_smpos(2451545.0, &s), GRO_APPC_OK);
  EXPECT_NEAR(s.sun_lon_rad / kDeg, 280.38136, 1e-4);
  EXPECT_NEAR(s.sun_dist_km, 1.46998e8 * (GRO_AU_KM / 1.495e8), 1e3);  // digest used the printed 1.495e8 km
  ASSERT_EQ(gro_smpos(2415020.0, &s), GRO_APPC_OK);
  EXPECT_NEAR(s.sun_lon_rad / kDeg, 279.64459, 1e-4);
  // At J2000 no precession: the J2000 vector is the ecliptic one turned by the obliquity (23.4393 deg).
  ASSERT_EQ(gro_smpos(2451545.0, &s), GRO_APPC_OK);
  const double lam = s.sun_lon_rad, eps = 23.4392911 * kDeg;
  const Eigen::Vector3d ecl_eq(std::cos(lam), std::sin(lam) * std::cos(eps), std::sin(lam) * std::sin(eps));
  EXPECT_LT(angle_between(Eigen::Vector3d(s.sun_eci_km[0], s.sun_eci_km[1], s.sun_eci_km[2]), ecl_eq), 1e-6);
}

TEST(GroObcAppC, SmposMoonMeeus47aAndNodeRateRepair) {  // GRO-C.2.2-R1
  gro_smpos_t s;
  ASSERT_EQ(gro_smpos(2448724.5, &s), GRO_APPC_OK);  // 1992 April 12 0h TD
  // Meeus 47.a: lambda = 133.162655, beta = -3.229126 deg, Delta = 368409.7 km. Seed accuracy 0.25 deg.
  // With the printed node rate 0.529539222 deg/day the node would be ~10^4 deg off and beta wrong in sign.
  EXPECT_LT(std::fabs(wrap180(s.moon_lon_rad / kDeg - 133.162655)), 0.25);
  EXPECT_LT(std::fabs(s.moon_lat_rad / kDeg + 3.229126), 0.25);
  EXPECT_LT(std::fabs(s.moon_dist_km - 368409.7), 0.002 * 368409.7);
  EXPECT_NEAR(Eigen::Vector3d(s.moon_eci_km[0], s.moon_eci_km[1], s.moon_eci_km[2]).norm(), s.moon_dist_km, 1e-6);
  // Digest T-C-11 (J2000.0): lambda_M = 223.36691, beta_M = 5.09148 deg, R_m = 402425 km.
  ASSERT_EQ(gro_smpos(2451545.0, &s), GRO_APPC_OK);
  EXPECT_NEAR(s.moon_lon_rad / kDeg, 223.36691, 1e-4);
  EXPECT_NEAR(s.moon_lat_rad / kDeg, 5.09148, 1e-4);
  EXPECT_NEAR(s.moon_dist_km, 402425.0, 1.0);
}

TEST(GroObcAppC, SmposBadInput) {  // GRO-C.2.2-R1
  gro_smpos_t s;
  for (double b : {kNaN, kInf, -kInf, 0.0, 1e12}) {
    EXPECT_EQ(gro_smpos(b, &s), GRO_APPC_EBADIN);
    EXPECT_EQ(s.sun_dist_km, 0.0);
    EXPECT_EQ(s.moon_eci_km[0], 0.0);
  }
  EXPECT_EQ(gro_smpos(2451545.0, nullptr), GRO_APPC_EBADIN);
}

}  // namespace
