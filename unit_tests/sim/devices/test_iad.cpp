// Unit tests: sim/devices/iad (IAD array tilt -> inertia change -> principal-axis tilt; seed 001 sec 6.7,
// digest E-BAL, P-08). Expected values: point-mass quadrature (independent of the closed-form rod
// integrals), the small-angle product of inertia derived by hand, and the exact 2x2 principal angle
// tan(2 phi) = 2 J_xz / (I_s - I_t).
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

#include "devices/iad.hpp"

namespace {

using sim::IadConfig;

// inertia of the array as N point masses (midpoint rule over the rod) plus the tip mass
Eigen::Matrix3d quadrature_array(const Eigen::Vector3d& h, const Eigen::Vector3d& u, const IadConfig& c, int n) {
  Eigen::Matrix3d J = Eigen::Matrix3d::Zero();
  const double dm = c.m_array_kg / n;
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3d p = h + (c.length_m * (i + 0.5) / n) * u;
    J += dm * (p.squaredNorm() * Eigen::Matrix3d::Identity() - p * p.transpose());
  }
  const Eigen::Vector3d t = h + c.length_m * u;
  J += c.m_tip_kg * (t.squaredNorm() * Eigen::Matrix3d::Identity() - t * t.transpose());
  return J;
}

TEST(SimIad, DisplacementToArrayAngle) {  // HESSI-6.7-R2, HESSI-6.7-R3 (d = -f theta, f = 20.4 cm)
  const IadConfig c;
  EXPECT_DOUBLE_EQ(c.fulcrum_m, 0.204);
  EXPECT_DOUBLE_EQ(c.step_m, 4.3e-6);  // 0.00043 cm
  // one IAD step: 4.3e-6 / 0.204 = 2.1078e-5 rad (digest E-BAL: 0.00121 deg)
  EXPECT_NEAR(sim::iad_array_angle(c.step_m, c), -2.10784e-5, 1e-9);
  EXPECT_NEAR(sim::iad_array_angle(-c.step_m, c) * 180.0 / M_PI, 0.0012077, 1e-6);
}

TEST(SimIad, ClosedFormRodMatchesPointMassQuadrature) {  // HESSI-6.7-R2 (array mass model, P-08)
  const IadConfig c;
  const double th = 0.3;  // a large tilt, so every term of the tensor is exercised
  const Eigen::Vector3d h(c.bus_radius_m, 0, 0), u(std::cos(th), 0, -std::sin(th));
  const Eigen::Matrix3d a = sim::array_inertia(h, u, c);
  const Eigen::Matrix3d q = quadrature_array(h, u, c, 20000);
  // midpoint rule error ~ m L^2 / (12 n^2) ~ 4e-9 kg m2
  EXPECT_LT((a - q).cwiseAbs().maxCoeff(), 1e-7);
  EXPECT_NEAR(a(0, 2), a(2, 0), 1e-15);
}

TEST(SimIad, SmallAngleProductOfInertia) {  // HESSI-6.7-R3 (E-BAL [derived]: P ~ coefficient * theta)
  // +X array tilted tip-towards -Z_B by theta: x = R + s, z = -s theta, so the tensor element
  // J_xz = -sum m x z = theta * [m_a (R L / 2 + L^2 / 3) + m_t (R L + L^2)]  (hand-derived)
  const IadConfig c;
  const double R = c.bus_radius_m, L = c.length_m;
  const double k = c.m_array_kg * (R * L / 2 + L * L / 3) + c.m_tip_kg * (R * L + L * L);
  EXPECT_NEAR(k, 11.7085, 1e-3);  // 4*(0.667 + 1.76333) + 0.3*(1.334 + 5.29) = 9.7213 + 1.9872
  const double th = 1e-4;
  const Eigen::Matrix3d d = sim::iad_inertia_delta(th, 0.0, c);
  EXPECT_NEAR(d(0, 2), k * th, 1e-6 * k * th);
  EXPECT_NEAR(d(1, 2), 0.0, 1e-15);
  // +Y array by theta_y: the same coefficient in J_yz
  const Eigen::Matrix3d e = sim::iad_inertia_delta(0.0, th, c);
  EXPECT_NEAR(e(1, 2), k * th, 1e-6 * k * th);
  EXPECT_NEAR(e(0, 2), 0.0, 1e-15);
  // the spec's lumped-mass coefficient (m_a + m_t)(R + Lbar) Lbar = 9.576 (digest P-08) is 18 % smaller
  const double Lbar = (c.m_array_kg * L / 2 + c.m_tip_kg * L) / (c.m_array_kg + c.m_tip_kg);
  EXPECT_NEAR((c.m_array_kg + c.m_tip_kg) * (R + Lbar) * Lbar, 9.576, 2e-3);
}

TEST(SimIad, PrincipalAxisTiltOfAProduct) {  // HESSI-6.7-R2
  // J = diag(95, 95, 100) with J_xz = 0.0087: tan(2 phi) = 2 * 0.0087 / 5
  Eigen::Matrix3d J = Eigen::Vector3d(95, 95, 100).asDiagonal();
  J(0, 2) = J(2, 0) = 0.0087;
  const double phi = 0.5 * std::atan(2 * 0.0087 / 5.0);
  EXPECT_NEAR(sim::principal_axis_tilt(J), phi, 1e-12);
  const Eigen::Vector3d p = sim::principal_spin_axis(J);
  EXPECT_GT(p.z(), 0.0);
  EXPECT_NEAR(p.x(), std::sin(phi), 1e-12);  // eigenvector (sin phi, 0, cos phi): J_xz > 0 tilts it to +X
  EXPECT_NEAR(p.y(), 0.0, 1e-12);
}

TEST(SimIad, SpecProcedureSignRemovesTheTilt) {  // HESSI-6.7-R3 (sign convention D-043)
  // A SAS bias b_x (Sun x component in body, spin axis on the Sun) = the principal axis x component.
  // Spec step 3 theta = -(I_s - I_t) b / coefficient, step 4 d = -f theta; applying d must reduce the tilt.
  const IadConfig c;
  Eigen::Matrix3d J = Eigen::Vector3d(95, 95, 100).asDiagonal();
  J(0, 2) = J(2, 0) = 0.0087;  // ~0.1 deg imbalance
  const double b = sim::principal_spin_axis(J).x();
  const double Lbar = (c.m_array_kg * c.length_m / 2 + c.m_tip_kg * c.length_m) / (c.m_array_kg + c.m_tip_kg);
  const double theta = -(100.0 - 95.0) * b / ((c.m_array_kg + c.m_tip_kg) * (c.bus_radius_m + Lbar) * Lbar);
  const double d = -c.fulcrum_m * theta;
  const Eigen::Matrix3d J2 = J + sim::iad_inertia_delta(sim::iad_array_angle(d, c), 0.0, c);
  const double before = sim::principal_axis_tilt(J), after = sim::principal_axis_tilt(J2);
  // the plant's coefficient is 11.709 against the formula's 9.576: one pass over-corrects by 22 %
  EXPECT_NEAR(after / before, std::abs(11.7085 / 9.576 - 1.0), 0.01);
  EXPECT_LT(sim::principal_spin_axis(J2).x(), 0.0);  // over-corrected: the axis crossed to -X
}

}  // namespace
