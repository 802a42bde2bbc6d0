// Unit tests: sim/env/gravity_gradient, on principal and tilted attitudes and on the GRO Profile orbit with J2
// (issue 4). Expected values come from closed-form expressions or hand calculation.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/attitude.hpp"
#include "env/gravity_gradient.hpp"
#include "env/orbit_j2.hpp"

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;

// ----------------------------------------------------------------------------------------------- gravity gradient

TEST(SimGravityGradient, ZeroForPrincipalAxisAlongNadir) {
  const Eigen::Matrix3d inertia = Eigen::Vector3d(95, 97, 100).asDiagonal();
  const double r = 6978137.0;
  for (const Eigen::Vector3d& dir : {Eigen::Vector3d(0, 0, -1), Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(0, 1, 0)}) {
    EXPECT_EQ(sim::gravity_gradient_torque(inertia, Eigen::Vector3d(r * dir)).norm(), 0.0);
  }
}

TEST(SimGravityGradient, SmallTiltClosedForm) {
  // r_hat_b = (0, sin th, cos th): r_hat x I r_hat = ((Iz - Iy) sin th cos th, 0, 0).
  const double ix = 95, iy = 97, iz = 100;
  const Eigen::Matrix3d inertia = Eigen::Vector3d(ix, iy, iz).asDiagonal();
  const double r = 6978137.0;
  const double k = 3.0 * 3.986004418e14 / (r * r * r);  // 3.519e-6 s^-2
  for (double th_deg : {0.5, 2.0, 10.0}) {
    const double th = th_deg * kDeg;
    const Eigen::Vector3d t =
        sim::gravity_gradient_torque(inertia, Eigen::Vector3d(0, r * std::sin(th), r * std::cos(th)));
    const double expected = k * (iz - iy) * std::sin(th) * std::cos(th);
    EXPECT_NEAR(t.x(), expected, 1e-12 * std::abs(expected));
    EXPECT_NEAR(t.y(), 0.0, 1e-20);
    EXPECT_NEAR(t.z(), 0.0, 1e-20);
  }
  // 2 deg: 3.519e-6 * 3 * sin(2 deg) cos(2 deg) = 3.682e-7 N m (hand).
  EXPECT_NEAR(sim::gravity_gradient_torque(inertia, Eigen::Vector3d(0, r * std::sin(2 * kDeg), r * std::cos(2 * kDeg)))
                  .x(),
              3.682e-7, 0.001e-7);
  // Attitude form: body tilted by th about X with the Earth-to-S/C vector along inertial +Z:
  // r_b = Rx(-th) (0, 0, r) = r (0, sin th, cos th) -> same torque.
  const double th = 3.0 * kDeg;
  const Eigen::Quaterniond q = sim::quat_from_axis_angle(Eigen::Vector3d::UnitX(), th);
  const Eigen::Vector3d tq = sim::gravity_gradient_torque(inertia, q, Eigen::Vector3d(0, 0, r));
  EXPECT_NEAR(tq.x(), k * (iz - iy) * std::sin(th) * std::cos(th), 1e-18);
  EXPECT_NEAR(tq.y(), 0.0, 1e-20);
  EXPECT_NEAR(tq.z(), 0.0, 1e-20);
}

// ------------------------------------------------------------------------------------------- gravity gradient

TEST(GroEphemGravityGradient, ClosedFormAt350And450km) {  // GRO-2.2.5.3-R1, GRO-2.1.1-R2
  // Table P-1 inertia (kg m^2), tensor elements as listed (digest A 3.1).
  Eigen::Matrix3d inertia;
  inertia << 54696.0, 32.5, -3974.0, 32.5, 82440.0, -6.8, -3974.0, -6.8, 100991.0;
  constexpr double kMuGro = 3.986005e14;  // GRO-2.2.5.3-R1
  struct Case {
    double altitude_m;
    double pitch_deg;
    Eigen::Vector3d hand_torque;  // digest A sec 5 #11 / hand calculation, N m
  };
  const Case cases[] = {
      {350.0e3, -45.0, Eigen::Vector3d(-5.045e-5, -0.090882, 5.045e-5)},  // r_hat_b = -(1, 0, 1)/sqrt 2
      {350.0e3, 45.0, Eigen::Vector3d(7.715e-5, 0.090882, 7.715e-5)},     // r_hat_b = (1, 0, -1)/sqrt 2
      {350.0e3, 90.0, Eigen::Vector3d(0.0, 0.015603, 0.0001276)},         // r_hat_b = +X_B
      {450.0e3, 90.0, Eigen::Vector3d(0.0, 0.014927, 0.00012208)},
  };
  for (const Case& c : cases) {
    sim::OrbitJ2Config cfg;
    cfg.elements = sim::circular_elements(0.0, 28.5 * kDeg, 0.4, 1.3);
    cfg.elements.a_m = 6378.14e3 + c.altitude_m;  // digest: Re = 6378.14 km
    const sim::OrbitJ2 orbit(cfg);
    Eigen::Vector3d r, v;
    orbit.state_eci(1234.0, r, v);
    // LVLH (App. A.3): X_R along the motion, Z_R to the geocentre, Y_R = -(r x v)/|r x v|; body = LVLH pitched by
    // theta about Y_R, so r_hat in body axes is (sin theta, 0, -cos theta).
    const Eigen::Vector3d zr = -r.normalized();
    const Eigen::Vector3d yr = -r.cross(v).normalized();
    const Eigen::Vector3d xr = yr.cross(zr);
    const double th = c.pitch_deg * kDeg;
    Eigen::Matrix3d r_ib;  // columns: body axes in GCI
    r_ib.col(0) = std::cos(th) * xr - std::sin(th) * zr;
    r_ib.col(1) = yr;
    r_ib.col(2) = std::sin(th) * xr + std::cos(th) * zr;
    const Eigen::Quaterniond q_ib(r_ib);
    const Eigen::Vector3d torque = sim::gravity_gradient_torque(inertia, q_ib, r, kMuGro);
    // Closed form with the hand body vector.
    const Eigen::Vector3d u(std::sin(th), 0.0, -std::cos(th));
    const double rn = cfg.elements.a_m;
    const Eigen::Vector3d closed = (3.0 * kMuGro / (rn * rn * rn)) * u.cross(inertia * u);
    EXPECT_NEAR(r.norm(), rn, 1e-6);
    EXPECT_LT((torque - closed).norm(), 1e-12 * closed.norm() + 1e-15);
    for (int k = 0; k < 3; ++k) {
      EXPECT_NEAR(torque(k), c.hand_torque(k), 1e-6 + 1e-4 * std::fabs(c.hand_torque(k)))
          << "h=" << c.altitude_m << " pitch=" << c.pitch_deg << " k=" << k;
    }
    EXPECT_LT(std::fabs(torque.dot(u)), 1e-12 * torque.norm());  // T_gg perpendicular to r_hat
  }
  // 3 mu / R^3 hand values (digest A): 3.92621e-6 at 350 km, 3.75623e-6 at 450 km (s^-2).
  EXPECT_NEAR(3.0 * kMuGro / std::pow(6728.14e3, 3), 3.92621e-6, 1e-11);
  EXPECT_NEAR(3.0 * kMuGro / std::pow(6828.14e3, 3), 3.75623e-6, 1e-11);
  // r_hat along a principal axis of a diagonal inertia: no torque.
  const Eigen::Matrix3d diag = Eigen::Vector3d(54357.0, 82440.0, 101330.0).asDiagonal();
  EXPECT_LT(sim::gravity_gradient_torque(diag, Eigen::Vector3d(0.0, 6728.14e3, 0.0), kMuGro).norm(), 1e-15);
}

}  // namespace
