// Unit tests: GRO reaction wheel pyramid geometry shared by WHECON and MAGCON (seed Sec 5.2.4.4 body-momentum
// equations, Sec 5.2.4.5 DW matrices; digest E sec 2.4, 2.5, WH-1, MG-1; ACE Table 6-2 in digest G sec 2.10).
// Expected values: the spin axes are built here with Eigen from alpha = 45 deg, beta = 61 deg as rotations of
// +X_B (independently of the flight code's component formulas), the inverses by Eigen's LU; the printed
// ACE Table 6-2 (4-5 digits) is the seed-side reference.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <limits>

extern "C" {
#include "gro_wheel_geom.h"
#include "gro_whecon.h"
}

namespace {

constexpr double kPi = 3.14159265358979323846;

// Wheel j spin axis: +X_B tilted by beta towards the direction at azimuth phi_j in the Y-Z plane, where the
// azimuths follow from the seed's H_Y, H_Z equations: wheel 1 at 135 deg, 2 at 45, 3 at 225, 4 at -45 (measured
// from +Y towards +Z). cos(135) = -ca, sin(135) = sa, etc.
Eigen::Matrix<double, 3, 4> AxesIndependent()
{
    const double beta = 61.0 * kPi / 180.0;
    const double az[4] = {135.0, 45.0, 225.0, -45.0};
    Eigen::Matrix<double, 3, 4> a;
    for (int j = 0; j < 4; ++j) {
        const double p = az[j] * kPi / 180.0;
        a.col(j) << std::cos(beta), std::sin(beta) * std::cos(p), std::sin(beta) * std::sin(p);
    }
    return a;
}

}  // namespace

// GRO-5.2.4.4-R4 (MG-1): HW = (1,1,1,1) -> H = (4 cos 61 deg, 0, 0) = (1.93924, 0, 0); the null vector
// (1,-1,-1,1) -> 0; a general HW equals A HW with the independent axes.
TEST(GroWheelGeom, BodyMomentumMG1)
{
    const gro_wheel_geom_t &g = GRO_WHEEL_GEOM_DEFAULT;
    ASSERT_EQ(gro_wheel_geom_check(&g), GRO_WHEEL_GEOM_OK);
    double h[3];
    const double ones[4] = {1, 1, 1, 1};
    gro_wheel_body_momentum(&g, ones, h);
    EXPECT_NEAR(h[0], 1.93924, 1e-5);
    EXPECT_NEAR(h[1], 0.0, 1e-15);
    EXPECT_NEAR(h[2], 0.0, 1e-15);
    const double nul[4] = {1, -1, -1, 1};
    gro_wheel_body_momentum(&g, nul, h);
    for (double v : h) EXPECT_NEAR(v, 0.0, 1e-15);
    const double hw[4] = {12.5, -3.0, 40.0, -7.25};
    gro_wheel_body_momentum(&g, hw, h);
    const Eigen::Vector3d ref = AxesIndependent() * Eigen::Vector4d(hw[0], hw[1], hw[2], hw[3]);
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(h[i], ref[i], 1e-12);
    double a[4][3];
    gro_wheel_axes(&g, a);
    for (int j = 0; j < 4; ++j)
        for (int i = 0; i < 3; ++i) EXPECT_NEAR(a[j][i], AxesIndependent()(i, j), 1e-15);
}

// GRO-5.2.4.4-R3 (MG-1): FAILW = 2 ignores HW2 (THW2 = 0); FAILW = 0 uses it.
TEST(GroWheelGeom, FailedWheelIgnoredMG1)
{
    const double hw[4] = {0.0, 5.0, 0.0, 0.0};
    double h[3];
    gro_wheel_body_momentum_failw(&GRO_WHEEL_GEOM_DEFAULT, hw, 2u, h);
    for (double v : h) EXPECT_EQ(v, 0.0);
    gro_wheel_body_momentum_failw(&GRO_WHEEL_GEOM_DEFAULT, hw, 0u, h);
    const Eigen::Vector3d a2 = AxesIndependent().col(1) * 5.0;
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(h[i], a2[i], 1e-12);
}

// GRO-5.2.4.5-R11 (WH-1): A DW_k = -I3 for k = 0..4 (default WHECON DBCs and the geometry function), row k of
// DW_k zero, DW_0 the minimum-norm solution (-pinv), and both equal to the printed ACE Table 6-2 to its digits.
TEST(GroWheelGeom, DistributionMatricesWH1)
{
    const Eigen::Matrix<double, 3, 4> a = AxesIndependent();
    // ACE Table 6-2 (digest G sec 2.10), rows = wheel, columns = body X, Y, Z; k = none, W1..W4 off.
    const double ace[5][4][3] = {
        {{-0.5157, 0.4042, -0.4042}, {-0.5157, -0.4042, -0.4042},
         {-0.5157, 0.4042, 0.4042}, {-0.5157, -0.4042, 0.4042}},
        {{0, 0, 0}, {-1.031, 0, -0.8085}, {-1.031, 0.8085, 0}, {0, -0.8085, 0.8085}},
        {{-1.031, 0, -0.8085}, {0, 0, 0}, {0, 0.8085, 0.8085}, {-1.031, -0.8085, 0}},
        {{-1.031, 0.8085, 0}, {0, -0.8085, -0.8085}, {0, 0, 0}, {-1.031, 0, 0.8085}},
        {{0, 0.8085, -0.8085}, {-1.031, -0.8085, 0}, {-1.031, 0, 0.8085}, {0, 0, 0}},
    };
    Eigen::Matrix<double, 4, 3> pinv = (a.transpose() * (a * a.transpose()).inverse());
    for (int k = 0; k < 5; ++k) {
        double dwf[4][3];
        ASSERT_EQ(gro_wheel_dist_matrix(&GRO_WHEEL_GEOM_DEFAULT, static_cast<uint8_t>(k), dwf), GRO_WHEEL_GEOM_OK);
        Eigen::Matrix<double, 4, 3> dw, dwg;
        for (int j = 0; j < 4; ++j)
            for (int i = 0; i < 3; ++i) {
                dw(j, i) = GRO_WHECON_CFG_DEFAULT.dw[k][j][i];
                dwg(j, i) = dwf[j][i];
                EXPECT_NEAR(dw(j, i), ace[k][j][i], 6e-4) << "k " << k << " j " << j << " i " << i;
                EXPECT_NEAR(dw(j, i), dwg(j, i), 1e-12);
            }
        const Eigen::Matrix3d p = a * dw;
        EXPECT_LT((p + Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff(), 1e-12) << "k " << k;
        if (k >= 1) {
            for (int i = 0; i < 3; ++i) EXPECT_EQ(dw(k - 1, i), 0.0);
        } else {
            EXPECT_LT((dw + pinv).cwiseAbs().maxCoeff(), 1e-12);
        }
    }
    double dwf[4][3];
    EXPECT_EQ(gro_wheel_dist_matrix(&GRO_WHEEL_GEOM_DEFAULT, 5u, dwf), GRO_WHEEL_GEOM_EINVAL);
}

TEST(GroWheelGeom, CheckRejects)
{
    gro_wheel_geom_t g = GRO_WHEEL_GEOM_DEFAULT;
    g.cbetaw = std::numeric_limits<double>::quiet_NaN();
    EXPECT_EQ(gro_wheel_geom_check(&g), GRO_WHEEL_GEOM_EINVAL);
    g = GRO_WHEEL_GEOM_DEFAULT;
    g.salphaw = 0.8;  // c^2 + s^2 = 1.14
    EXPECT_EQ(gro_wheel_geom_check(&g), GRO_WHEEL_GEOM_EINVAL);
    g = GRO_WHEEL_GEOM_DEFAULT;
    g.sbetaw = -g.sbetaw;
    EXPECT_EQ(gro_wheel_geom_check(&g), GRO_WHEEL_GEOM_EINVAL);
    EXPECT_EQ(gro_wheel_geom_check(nullptr), GRO_WHEEL_GEOM_EINVAL);
}
