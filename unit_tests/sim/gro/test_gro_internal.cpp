// GRO internal motion and mass properties (seed 000 Sec 2.2.4, 4.2.3), sim/gro/gro_internal.
// Expected values: hand calculation in the comments, the seed's own formulas written out here (2-14, 2-17, 2-20,
// 2-23, 2-44, 2-45, Table B-1), closed forms, or a second method in the test (particle sums with numerical
// derivatives, RK4 integration of the EOM).
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "core/attitude.hpp"
#include "gro/gro_dynamics.hpp"
#include "gro/gro_internal.hpp"
#include "sim/core/attitude_testutil.hpp"

namespace {

using sim::GroBodyPart;
using sim::GroInternalConfig;
using sim::GroInternalMotion;
using sim::GroJointRates;
using sim::GroJointState;
using sim::GroPart;

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;

int idx(GroPart p) { return static_cast<int>(p); }

using attitude_testutil::quat_angle;

// Main body 1000 kg at the origin with diag(1000, 2000, 3000); SA1 a 10 kg point mass at (1, 2, 0) on an arm from
// the hinge (0, 2, 0); every other moving part massless.
GroInternalConfig two_body_config() {
  GroInternalConfig c = sim::gro_default_internal_config();
  c.derive_main_body = false;
  c.main_body.name = "main";
  c.main_body.mass_kg = 1000.0;
  c.main_body.cm_ref_sc_m = Eigen::Vector3d::Zero();
  c.main_body.inertia_ref_b = Eigen::Vector3d(1000.0, 2000.0, 3000.0).asDiagonal();
  c.solar_array[0].mass_kg = 10.0;
  c.solar_array[0].cm_ref_sc_m = Eigen::Vector3d(1.0, 2.0, 0.0);
  c.solar_array[0].inertia_ref_b.setZero();
  c.sa_hinge_sc_m[0] = Eigen::Vector3d(0.0, 2.0, 0.0);
  c.solar_array[1].mass_kg = 0.0;
  c.solar_array[1].inertia_ref_b.setZero();
  c.hga_boom.mass_kg = 0.0;
  c.hga_boom.inertia_ref_b.setZero();
  c.hga_dish.mass_kg = 0.0;
  c.hga_dish.inertia_ref_b.setZero();
  c.scanners.clear();
  return c;
}

Eigen::Matrix3d point_inertia(double m, const Eigen::Vector3d& r) {
  // written out element by element (not the helper under test)
  Eigen::Matrix3d j;
  j << m * (r.y() * r.y() + r.z() * r.z()), -m * r.x() * r.y(), -m * r.x() * r.z(),  //
      -m * r.x() * r.y(), m * (r.x() * r.x() + r.z() * r.z()), -m * r.y() * r.z(),    //
      -m * r.x() * r.z(), -m * r.y() * r.z(), m * (r.x() * r.x() + r.y() * r.y());
  return j;
}

}  // namespace

// ============================================================================================== mass properties

// GRO-2.2.4-R1 (2-20): the parallel-axis term m (d.d I - d d^T), by hand for m = 2, d = (1, 2, 3):
// d.d = 14 -> diag 2 (13, 10, 5) = (26, 20, 10); off-diagonal -2 (2, 3, 6) = -4, -6, -12.
TEST(GroInternal, ParallelAxisTermByHand) {
  const Eigen::Matrix3d j = sim::gro_parallel_axis(2.0, Eigen::Vector3d(1.0, 2.0, 3.0));
  Eigen::Matrix3d e;
  e << 26.0, -4.0, -6.0, -4.0, 20.0, -12.0, -6.0, -12.0, 10.0;
  EXPECT_LT((j - e).cwiseAbs().maxCoeff(), 1e-14);
}

// GRO-2.2.4-R1, GRO-2.1.1-R11 (2-16..2-20): two bodies. About the common CM the inertia is
// J0 + mu (|r|^2 I - r r^T), mu = m0 m / (m0 + m) (reduced mass), r = the point mass's position relative to the main
// body's CM. The array angle w turns the arm (1, 0, 0) about -Y_B: r = (cos w, 2, sin w) (Table B-1's array normal).
TEST(GroInternal, PointMassMoveChangesInertiaByParallelAxisTheorem) {
  const GroInternalMotion model(two_body_config());
  const double m0 = 1000.0, m = 10.0, mu = m0 * m / (m0 + m);
  const Eigen::Matrix3d j0 = Eigen::Vector3d(1000.0, 2000.0, 3000.0).asDiagonal();
  for (double w_deg : {0.0, 30.0, 90.0, -45.0, 170.0}) {
    GroJointState q;
    q.sa1_rad = w_deg * kDeg;
    const Eigen::Vector3d r(std::cos(q.sa1_rad), 2.0, std::sin(q.sa1_rad));
    const Eigen::Matrix3d expected = j0 + point_inertia(mu, r);
    const sim::GroMassProperties mp = model.evaluate(q);
    EXPECT_LT((mp.inertia_b - expected).cwiseAbs().maxCoeff(), 1e-10) << w_deg;
    EXPECT_NEAR(mp.mass_kg, 1010.0, 1e-12);
  }
  // hand: at w = 0, r = (1, 2, 0): diag mu (4, 1, 5), I_xy = -2 mu; at w = 90 deg, r = (0, 2, 1): diag mu (5, 1, 4),
  // I_yz = -2 mu. The change is m-reduced (d.d I - d d^T) of the two positions.
  GroJointState q90;
  q90.sa1_rad = 90.0 * kDeg;
  const Eigen::Matrix3d d = model.evaluate(q90).inertia_b - model.evaluate(GroJointState{}).inertia_b;
  Eigen::Matrix3d e;
  e << mu * (5.0 - 4.0), 2.0 * mu, 0.0,  //
      2.0 * mu, 0.0, -2.0 * mu,          //
      0.0, -2.0 * mu, mu * (4.0 - 5.0);
  EXPECT_LT((d - e).cwiseAbs().maxCoeff(), 1e-10);
}

// GRO-2.2.4-R1 (2-17): CM shift for a known mass move. SA1's 10 kg point mass goes from (1, 2, 0) to (0, 2, 1):
// dR_C = m dr / M = 10/1010 (-1, 0, 1).
TEST(GroInternal, CentreOfMassShiftForKnownMassMove) {
  const GroInternalMotion model(two_body_config());
  GroJointState q90;
  q90.sa1_rad = 90.0 * kDeg;
  const Eigen::Vector3d c0 = model.evaluate(GroJointState{}).cm_sc_m;
  const Eigen::Vector3d c1 = model.evaluate(q90).cm_sc_m;
  EXPECT_LT((c0 - 10.0 / 1010.0 * Eigen::Vector3d(1.0, 2.0, 0.0)).norm(), 1e-15);
  EXPECT_LT((c1 - c0 - 10.0 / 1010.0 * Eigen::Vector3d(-1.0, 0.0, 1.0)).norm(), 1e-15);
}

// GRO-2.2.4-R1, GRO-B-R1: the HGA boom angle @ moves the boom (CM 2.80 m along it) and the dish (CM 5.87 m, Table
// B-1 rim centroid) on the boom line from the root (1.71, 0, -1.07): r = root + d (sin @, 0, -cos @) (Table B-1).
// dR_C = (m_boom dr_boom + m_dish dr_dish) / M with the default masses 25 kg, 40 kg and M = 15 694 kg.
TEST(GroInternal, CentreOfMassShiftWhenTheBoomMoves) {
  const GroInternalMotion model;
  auto on_boom = [](double d, double at) {
    return Eigen::Vector3d(1.71 + d * std::sin(at), 0.0, -1.07 - d * std::cos(at));
  };
  const double at0 = 49.7423 * kDeg, at1 = 30.0 * kDeg;
  GroJointState q0, q1;
  q0.hga_boom_rad = at0;
  q1.hga_boom_rad = at1;
  const sim::GroMassProperties a = model.evaluate(q0), b = model.evaluate(q1);
  const Eigen::Vector3d expected =
      (25.0 * (on_boom(2.80, at1) - on_boom(2.80, at0)) + 40.0 * (on_boom(5.87, at1) - on_boom(5.87, at0))) / 15694.0;
  EXPECT_LT((b.cm_sc_m - a.cm_sc_m - expected).norm(), 1e-14);
  EXPECT_LT((a.parts[idx(GroPart::kHgaDish)].cm_sc_m - on_boom(5.87, at0)).norm(), 1e-13);
  EXPECT_LT((b.parts[idx(GroPart::kHgaBoom)].cm_sc_m - on_boom(2.80, at1)).norm(), 1e-13);
  EXPECT_NEAR(a.mass_kg, 15694.0, 1e-9);
}

// GRO-2.2.4-R1, GRO-2.1.1-R11, GRO-2.1.1-R12: a symmetric array (flat plate, CM on its drive axis Y) turned about Y
// leaves I_yy, I_xy, I_yz, the trace and the CM unchanged; by hand, at 90 deg the plate's X (normal) and Z moments
// swap: dI_xx = -m W^2/12 and dI_zz = +m W^2/12 per wing (m = 60 kg, W = 3.36 m: 56.448 kg m^2).
TEST(GroInternal, RotatingSymmetricArrayKeepsInertiaAboutItsAxis) {
  GroInternalConfig c = sim::gro_default_internal_config();
  for (auto& p : c.solar_array) {
    Eigen::Matrix3d j = Eigen::Matrix3d::Zero();  // plate in the Y-Z plane: L = 5.66 (Y), W = 3.36 (Z)
    j(0, 0) = 60.0 * (5.66 * 5.66 + 3.36 * 3.36) / 12.0;
    j(1, 1) = 60.0 * 3.36 * 3.36 / 12.0;
    j(2, 2) = 60.0 * 5.66 * 5.66 / 12.0;
    p.inertia_ref_b = j;
  }
  const GroInternalMotion model(c);
  const sim::GroMassProperties ref = model.evaluate(GroJointState{});
  for (double w_deg : {-60.0, 15.0, 30.0, 90.0, 100.0}) {
    GroJointState q;
    q.sa1_rad = q.sa2_rad = w_deg * kDeg;
    const sim::GroMassProperties mp = model.evaluate(q);
    EXPECT_NEAR(mp.inertia_b(1, 1), ref.inertia_b(1, 1), 1e-9) << w_deg;
    EXPECT_NEAR(mp.inertia_b(0, 1), ref.inertia_b(0, 1), 1e-9) << w_deg;
    EXPECT_NEAR(mp.inertia_b(1, 2), ref.inertia_b(1, 2), 1e-9) << w_deg;
    EXPECT_NEAR(mp.inertia_b.trace(), ref.inertia_b.trace(), 1e-8) << w_deg;
    EXPECT_LT((mp.cm_sc_m - ref.cm_sc_m).norm(), 1e-14) << w_deg;
  }
  GroJointState q90;
  q90.sa1_rad = q90.sa2_rad = 90.0 * kDeg;
  const Eigen::Matrix3d d = model.evaluate(q90).inertia_b - ref.inertia_b;
  EXPECT_NEAR(d(0, 0), -2.0 * 56.448, 1e-9);
  EXPECT_NEAR(d(2, 2), 2.0 * 56.448, 1e-9);
  EXPECT_NEAR(d(0, 2), 0.0, 1e-9);
  // the active normal follows Table B-1: (cos w, 0, sin w)
  const double w = 30.0 * kDeg;
  GroJointState q30;
  q30.sa1_rad = w;
  const Eigen::Vector3d n = model.evaluate(q30).parts[idx(GroPart::kSa1)].rotation * Eigen::Vector3d::UnitX();
  EXPECT_LT((n - Eigen::Vector3d(std::cos(w), 0.0, std::sin(w))).norm(), 1e-15);
}

// GRO-2.2.4-R1, GRO-2.2.5.3 input: with the default estimates and Table P-1 the reference configuration (arrays at
// index, boom at 49.7423 deg, gimbals 0) reproduces Table P-1 exactly about the CM at the S/C origin (digest A
// verification 18); the derived main body is 15 694 - (2 x 60 + 25 + 40) = 15 509 kg and physical.
TEST(GroInternal, ReferenceConfigurationReproducesTableP1) {
  const GroInternalMotion model;
  Eigen::Matrix3d p1;
  p1 << 54696.0, 32.5, -3974.0, 32.5, 82440.0, -6.8, -3974.0, -6.8, 100991.0;
  const sim::GroMassProperties mp = model.evaluate(GroJointState{});
  EXPECT_LT((mp.inertia_b - p1).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_LT(mp.cm_sc_m.norm(), 1e-13);
  EXPECT_NEAR(model.main_body().mass_kg, 15509.0, 1e-9);
  const Eigen::Vector3d l = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(model.main_body().inertia_ref_b).eigenvalues();
  EXPECT_GT(l.minCoeff(), 0.0);
  EXPECT_LE(l(2), l(0) + l(1));
  // away from the reference the total stays symmetric positive definite and changes only by the parts' share
  GroJointState q;
  q.sa1_rad = 80.0 * kDeg;
  q.sa2_rad = -40.0 * kDeg;
  q.hga_az_rad = 120.0 * kDeg;
  q.hga_el_rad = 70.0 * kDeg;
  const Eigen::Matrix3d it = model.evaluate(q).inertia_b;
  EXPECT_LT((it - it.transpose()).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_GT(Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(it).eigenvalues().minCoeff(), 5.0e4);
  EXPECT_LT((it - p1).cwiseAbs().maxCoeff(), 2000.0);
  EXPECT_GT((it - p1).cwiseAbs().maxCoeff(), 10.0);
}

// GRO-2.2.4-R1, GRO-2.1.1-R4 (2-21..2-23): array rotating on its axis, CM on the axis: L = J_yy w along the joint axis
// -Y_B. Hand: J_yy = 60 x 3.36^2 / 12 = 56.448 kg m^2; w = 0.006 rad/s -> L = (0, -0.338688, 0) N m s.
// Point mass on an arm (two-body config): L = m rho x (w x d) with d = (1, 0, 0), w = -r Y -> velocity (0, 0, r),
// rho = (m0/M)(1, 2, 0): L = m r (m0/M) (2, -1, 0); and the seed's (2-23) matrix form gives the same.
TEST(GroInternal, ArrayMomentumIsInertiaTimesRate) {
  GroInternalConfig c = sim::gro_default_internal_config();
  for (auto& p : c.solar_array) p.inertia_ref_b = sim::gro_plate_inertia_x_normal(60.0, 5.66, 3.36);
  const GroInternalMotion model(c);
  GroJointRates w;
  w.sa1 = 0.006;
  for (double ang : {0.0, 0.7, -1.2}) {
    GroJointState q;
    q.sa1_rad = ang;
    const sim::GroMassProperties mp = model.evaluate(q, w);
    EXPECT_LT((mp.L_sa1_b - Eigen::Vector3d(0.0, -0.338688, 0.0)).norm(), 1e-12) << ang;
    EXPECT_LT(mp.L_sa2_b.norm(), 1e-15);
    EXPECT_LT(mp.L_hga_b.norm(), 1e-15);
  }

  const GroInternalMotion two(two_body_config());
  const double r = 0.01, m = 10.0, m0 = 1000.0, M = 1010.0;
  GroJointRates w2;
  w2.sa1 = r;
  const sim::GroMassProperties mp = two.evaluate(GroJointState{}, w2);
  EXPECT_LT((mp.L_sa1_b - m * r * (m0 / M) * Eigen::Vector3d(2.0, -1.0, 0.0)).norm(), 1e-15);
  // the seed's (2-23): { C^T J' C + m [ (rho . d) I - d rho^T ] } w_rel, d = rho + R_C - h = r_j - h
  const sim::GroPartPose& p = mp.parts[idx(GroPart::kSa1)];
  const Eigen::Vector3d rho = p.cm_sc_m - mp.cm_sc_m;
  const Eigen::Vector3d dd = rho + mp.cm_sc_m - Eigen::Vector3d(0.0, 2.0, 0.0);
  const Eigen::Matrix3d k = m * (rho.dot(dd) * Eigen::Matrix3d::Identity() - dd * rho.transpose());
  EXPECT_LT((mp.L_sa1_b - k * Eigen::Vector3d(0.0, -r, 0.0)).norm(), 1e-15);
  // CM velocity: the 10 kg moves at (0, 0, r): dR_C/dt = m/M (0, 0, r)
  EXPECT_LT((mp.cm_rate_m_s - m / M * Eigen::Vector3d(0.0, 0.0, r)).norm(), 1e-17);
}

// GRO-2.2.7-R1 conventions used by the mass model (GRO-B-R1): the dish line of sight in the ACS of the seed's [R]
// (2-43, digest A fix R-A with alpha = 90 deg - @) gives back the gimbal angles through (2-44) a = atan2(T_Y, -T_X)
// and (2-45) e = acos(T_Z); the ACS matrix equals [R]; at a = e = 0 the line of sight is the boom direction.
TEST(GroInternal, HgaLineOfSightFollowsSeedAzimuthElevation) {
  const GroInternalMotion model;
  const double at = 49.7423 * kDeg, al = 90.0 * kDeg - at;
  Eigen::Matrix3d R;
  R << -std::sin(al), 0.0, -std::cos(al), 0.0, 1.0, 0.0, std::cos(al), 0.0, -std::sin(al);
  const double az[] = {0.0, 0.4, -1.3, 2.9, -3.0};
  const double el[] = {0.3, 1.2, 0.05, 2.5, 1.9};
  for (int i = 0; i < 5; ++i) {
    GroJointState q;
    q.hga_az_rad = az[i];
    q.hga_el_rad = el[i];
    const sim::GroMassProperties mp = model.evaluate(q);
    EXPECT_LT((mp.hga_acs_from_body - R).cwiseAbs().maxCoeff(), 1e-15);
    const Eigen::Vector3d t = R * mp.hga_los_b;
    EXPECT_NEAR(std::atan2(t.y(), -t.x()), az[i], 1e-12) << i;
    EXPECT_NEAR(std::acos(t.z()), el[i], 1e-12) << i;
  }
  const Eigen::Vector3d los0 = model.evaluate(GroJointState{}).hga_los_b;
  EXPECT_LT((los0 - Eigen::Vector3d(std::sin(at), 0.0, -std::cos(at))).norm(), 1e-15);
}

// GRO-2.2.4-R1, GRO-2.1.1-R4, GRO-4.2.1.6-R5: the internal momentum of arrays, boom and dish (all moving, with
// the gimbal chain) equals a second method: each part as a cloud of point masses, H = sum m_i (p_i - R_C) x dp_i/dt
// with dp_i/dt by central differences of the positions, R_C from the particles.
TEST(GroInternal, InternalMomentumMatchesParticleModel) {
  struct Particle {
    GroPart part;
    double m;
    Eigen::Vector3d p0;
  };
  std::vector<Particle> ps;
  // SA1, SA2: 4 particles each around (0, +-7.82, 0), off-axis so that rotation moves them
  for (int s = 0; s < 2; ++s) {
    const double y = s == 0 ? 7.82 : -7.82;
    const GroPart part = s == 0 ? GroPart::kSa1 : GroPart::kSa2;
    ps.push_back({part, 15.0, Eigen::Vector3d(0.3, y + 2.0, 1.6)});
    ps.push_back({part, 15.0, Eigen::Vector3d(-0.3, y + 2.0, -1.6)});
    ps.push_back({part, 20.0, Eigen::Vector3d(0.2, y - 2.0, 1.1)});
    ps.push_back({part, 10.0, Eigen::Vector3d(-0.1, y - 1.0, -0.9)});
  }
  // boom: 2 particles on the rod; dish: 4 particles on a ring off the gimbal centre plus one on the axis
  ps.push_back({GroPart::kHgaBoom, 12.5, Eigen::Vector3d(1.71, 0.0, -2.5)});
  ps.push_back({GroPart::kHgaBoom, 12.5, Eigen::Vector3d(1.71, 0.05, -5.3)});
  for (int k = 0; k < 4; ++k) {
    const double a = k * kPi / 2.0 + 0.3;
    ps.push_back({GroPart::kHgaDish, 8.0,
                  Eigen::Vector3d(1.71 + 0.7 * std::cos(a), 0.7 * std::sin(a), -1.07 - 5.95)});
  }
  ps.push_back({GroPart::kHgaDish, 8.0, Eigen::Vector3d(1.71, 0.0, -1.07 - 5.70)});

  GroInternalConfig c = sim::gro_default_internal_config();
  auto set_part = [&](GroBodyPart& bp, GroPart which) {
    double m = 0.0;
    Eigen::Vector3d mr = Eigen::Vector3d::Zero();
    for (const auto& p : ps)
      if (p.part == which) {
        m += p.m;
        mr += p.m * p.p0;
      }
    bp.mass_kg = m;
    bp.cm_ref_sc_m = mr / m;
    bp.inertia_ref_b.setZero();
    for (const auto& p : ps)
      if (p.part == which) bp.inertia_ref_b += point_inertia(p.m, p.p0 - bp.cm_ref_sc_m);
  };
  set_part(c.solar_array[0], GroPart::kSa1);
  set_part(c.solar_array[1], GroPart::kSa2);
  set_part(c.hga_boom, GroPart::kHgaBoom);
  set_part(c.hga_dish, GroPart::kHgaDish);
  c.scanners.clear();
  GroInternalMotion model(c);

  GroJointState q0;
  q0.sa1_rad = 0.4;
  q0.sa2_rad = -0.9;
  q0.hga_boom_rad = 45.0 * kDeg;
  q0.hga_az_rad = 0.8;
  q0.hga_el_rad = 1.1;
  GroJointRates w;
  w.sa1 = 0.006;
  w.sa2 = -0.004;
  w.hga_boom = 0.02;
  w.hga_az = 0.049;   // 2.81 deg/s slew
  w.hga_el = -0.03;
  model.set_motion(10.0, q0, w);

  auto positions = [&](double t) {
    const sim::GroMassProperties mp = model.at(t);
    std::vector<Eigen::Vector3d> out;
    for (const auto& p : ps) {
      const sim::GroPartPose& pose = mp.parts[idx(p.part)];
      const GroBodyPart& bp = p.part == GroPart::kSa1   ? c.solar_array[0]
                              : p.part == GroPart::kSa2 ? c.solar_array[1]
                              : p.part == GroPart::kHgaBoom ? c.hga_boom
                                                            : c.hga_dish;
      out.push_back(pose.cm_sc_m + pose.rotation * (p.p0 - bp.cm_ref_sc_m));
    }
    return out;
  };
  const double t = 13.0, h = 1e-3;
  const auto x = positions(t), xp = positions(t + h), xm = positions(t - h);
  const sim::GroBodyPart& mb = model.main_body();
  double M = mb.mass_kg;
  Eigen::Vector3d mr = mb.mass_kg * mb.cm_ref_sc_m;
  for (std::size_t i = 0; i < ps.size(); ++i) {
    M += ps[i].m;
    mr += ps[i].m * x[i];
  }
  const Eigen::Vector3d rc = mr / M;
  Eigen::Vector3d h_sa = Eigen::Vector3d::Zero(), h_hga = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < ps.size(); ++i) {
    const Eigen::Vector3d v = (xp[i] - xm[i]) / (2.0 * h);
    const Eigen::Vector3d li = ps[i].m * (x[i] - rc).cross(v);
    if (ps[i].part == GroPart::kSa1 || ps[i].part == GroPart::kSa2) {
      h_sa += li;
    } else {
      h_hga += li;
    }
  }
  const sim::GroMassProperties mp = model.at(t);
  EXPECT_LT((mp.cm_sc_m - rc).norm(), 1e-13);
  EXPECT_LT((mp.L_sa_b() - h_sa).norm(), 1e-7 * h_sa.norm());
  EXPECT_LT((mp.L_hga_b - h_hga).norm(), 1e-7 * h_hga.norm());
  EXPECT_GT(h_hga.norm(), 1.0);  // the test is not trivially zero: ~ m rho v of the dish on its 6 m boom
  EXPECT_LT((model.momentum(t) - (h_sa + h_hga)).norm(), 1e-7 * (h_sa + h_hga).norm());
}

// GRO-4.2.1.6-R5, GRO-2.1.1-R4: through GroDynamics' hooks, with zero total momentum, turning SA1 by dw = 1 rad makes
// the body counter-rotate about Y by J_yy dw / I_yy (the arrays' CMs on Y and a diagonal main body keep I_T's Y row
// (0, I_yy, 0) for every array angle). Hand: J_yy = 10 x 2^2 / 12 = 3.3333, I_yy = 800 + 2 J_yy = 806.667:
// 4.13223e-3 rad. RK4 of the EOM with the time-varying inertia and L_SA.
TEST(GroInternal, DynamicsCounterRotatesWhenArrayTurns) {
  GroInternalConfig c = two_body_config();
  c.main_body.inertia_ref_b = Eigen::Vector3d(500.0, 800.0, 1000.0).asDiagonal();
  for (int i = 0; i < 2; ++i) {
    c.solar_array[static_cast<std::size_t>(i)].mass_kg = 10.0;
    c.solar_array[static_cast<std::size_t>(i)].cm_ref_sc_m = Eigen::Vector3d(0.0, i == 0 ? 3.0 : -3.0, 0.0);
    c.sa_hinge_sc_m[static_cast<std::size_t>(i)] = Eigen::Vector3d(0.0, i == 0 ? 1.0 : -1.0, 0.0);
    c.solar_array[static_cast<std::size_t>(i)].inertia_ref_b = sim::gro_plate_inertia_x_normal(10.0, 4.0, 2.0);
  }
  GroInternalMotion model(c);
  const double jyy = 10.0 * 4.0 / 12.0, iyy = 800.0 + 2.0 * jyy, r = 0.01;
  sim::GroDynamics dyn(model.evaluate(GroJointState{}).inertia_b);
  dyn.set_inertia_function(model.inertia_function());
  dyn.set_internal_momentum_function(model.momentum_function());

  sim::GroAttitudeState s0;
  Eigen::VectorXd x = sim::gro_pack(s0);
  auto rk4 = [&](double t0, double t1, int n) {
    const double dt = (t1 - t0) / n;
    for (int k = 0; k < n; ++k) {
      const double t = t0 + k * dt;
      const Eigen::VectorXd k1 = dyn.derivative(t, x);
      const Eigen::VectorXd k2 = dyn.derivative(t + dt / 2, x + dt / 2 * k1);
      const Eigen::VectorXd k3 = dyn.derivative(t + dt / 2, x + dt / 2 * k2);
      const Eigen::VectorXd k4 = dyn.derivative(t + dt, x + dt * k3);
      x += dt / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
    }
  };
  GroJointRates w;
  w.sa1 = r;
  model.set_motion(0.0, GroJointState{}, w);
  EXPECT_LT((dyn.body_rate(50.0, x) - Eigen::Vector3d(0.0, jyy * r / iyy, 0.0)).norm(), 1e-15);
  rk4(0.0, 100.0, 200);
  GroJointState q1;
  q1.sa1_rad = 1.0;
  model.hold(q1);
  rk4(100.0, 120.0, 40);
  const sim::GroAttitudeState s = sim::gro_unpack(x);
  const Eigen::Quaterniond expected(Eigen::AngleAxisd(jyy * 1.0 / iyy, Eigen::Vector3d::UnitY()));
  EXPECT_LT(quat_angle(s.q_ib, expected), 1e-12);
  EXPECT_LT(s.L_total_b.norm(), 1e-15);
  EXPECT_LT(dyn.body_rate(120.0, x).norm(), 1e-15);
}

// ============================================================================================== drives

// GRO-2.2.4-R1 inputs, gro.dbc OBC_SA / SA_POS: 2 pi/16384 rad per step, period 4 * 2^code ms, move to the signed
// target, index to 0, stop, SAON, travel limit 4574 steps. Hand: 64 ms -> 2 steps per 128 ms tick.
TEST(GroInternal, SolarArrayDriveSteps) {
  sim::GroSaDrive d;
  EXPECT_TRUE(d.indexed());
  sim::GroSaDriveCommand c;
  c.mode = 3;
  c.per_code = 4;
  c.target_steps = 101;
  d.command(c);
  EXPECT_NEAR(d.step_period_s(), 0.064, 1e-15);
  EXPECT_EQ(d.advance(0.128), 2);
  EXPECT_TRUE(d.moving());
  EXPECT_NEAR(d.rate_rad_s(), 2.0 * 2.0 * kPi / 16384.0 / 0.128, 1e-15);
  EXPECT_NEAR(d.angle_rad(), 2.0 * 2.0 * kPi / 16384.0, 1e-16);
  for (int k = 0; k < 49; ++k) d.advance(0.128);  // 100 steps in 50 ticks
  EXPECT_EQ(d.position_steps(), 100);
  EXPECT_EQ(d.advance(0.128), 1);  // the last step: stops on the target
  EXPECT_FALSE(d.moving());
  EXPECT_EQ(d.advance(0.128), 0);
  // index mode returns to step 0 at 4 ms (code 0): 32 steps per tick
  c.mode = 4;
  c.per_code = 0;
  d.command(c);
  EXPECT_EQ(d.advance(0.128), -32);
  for (int k = 0; k < 3; ++k) d.advance(0.128);
  EXPECT_EQ(d.position_steps(), 0);
  EXPECT_TRUE(d.indexed());
  // stop mode and power off do not move; targets clamp to the travel
  c.mode = 3;
  c.per_code = 7;  // 512 ms
  c.target_steps = 100000;
  c.on = false;
  d.command(c);
  EXPECT_EQ(d.last_command().target_steps, 4574);
  EXPECT_EQ(d.advance(1.024), 0);
  c.on = true;
  d.command(c);
  EXPECT_EQ(d.advance(1.024), 2);
  d.stop();
  EXPECT_EQ(d.advance(1.024), 0);
  sim::GroSaDrive e(4574);
  EXPECT_TRUE(e.at_limit());
  EXPECT_NEAR(4574 * sim::GroSaDrive::kStepRad, 1.754, 1e-3);  // SAMOVE <= 1.754 rad
}

// gro.dbc OBC_HGA / HGA_POS: steps of 2^-13 rad moved once per command (ANTCON, next 128 ms), only with CMDANT and
// power, clamped at the stops +-200 / +-110 deg (floor: 28595 / 15727 steps).
TEST(GroInternal, HgaDriveSteps) {
  EXPECT_EQ(sim::GroHgaDrive::kAzStopSteps, static_cast<int>(std::floor(200.0 * kDeg * 8192.0)));
  EXPECT_EQ(sim::GroHgaDrive::kElStopSteps, static_cast<int>(std::floor(110.0 * kDeg * 8192.0)));
  sim::GroHgaDrive h;
  h.command(51, -3, true);  // 51 steps = 2.81 deg/s slew for one tick
  const auto m = h.advance(0.128);
  EXPECT_EQ(m[0], 51);
  EXPECT_EQ(m[1], -3);
  EXPECT_NEAR(h.az_rate_rad_s(), 51.0 / 8192.0 / 0.128, 1e-15);
  EXPECT_NEAR(h.az_rate_rad_s() / kDeg, 2.786717, 1e-6);  // 51 x 2^-13 rad in 128 ms
  EXPECT_EQ(h.advance(0.128)[0], 0);  // consumed
  h.command(10, 10, false);
  EXPECT_EQ(h.advance(0.128)[0], 0);  // CMDANT = 0
  h.set_power(false);
  h.command(10, 10, true);
  EXPECT_EQ(h.advance(0.128)[0], 0);  // off
  h.set_power(true);
  sim::GroHgaDrive s(28590, -15720);
  s.command(100, -100, true);
  const auto ms = s.advance(0.128);
  EXPECT_EQ(ms[0], 5);
  EXPECT_EQ(ms[1], -7);
  EXPECT_TRUE(s.az_pos_stop());
  EXPECT_TRUE(s.el_neg_stop());
  EXPECT_FALSE(s.az_neg_stop());
  sim::GroHgaDrive lim(0, 0, 51);
  lim.command(200, -200, true);
  const auto ml = lim.advance(0.128);
  EXPECT_EQ(ml[0], 51);
  EXPECT_EQ(ml[1], -51);
}

// GRO-2.2.4.1-R1 (2-14, 2-15), digest A verification 21: Sun at (cos 30, 0, sin 30) -> 30 deg; limited to +-90 deg;
// the rate is clamped to alpha_dot_M and the angle moves at it; the bypass flag holds a fixed angle with rate 0.
TEST(GroInternal, SolarArraySunAngleAndRate) {
  EXPECT_NEAR(sim::gro_sa_sun_angle(Eigen::Vector3d(std::cos(30 * kDeg), 0.2, std::sin(30 * kDeg))), 30 * kDeg, 1e-15);
  EXPECT_NEAR(sim::gro_sa_sun_angle(Eigen::Vector3d(std::cos(30 * kDeg), 0.0, -std::sin(30 * kDeg))), -30 * kDeg,
              1e-15);
  EXPECT_NEAR(sim::gro_sa_sun_angle(Eigen::Vector3d(-1.0, 0.0, 0.1)), 90 * kDeg, 1e-15);
  EXPECT_NEAR(sim::gro_sa_sun_angle(Eigen::Vector3d(-1.0, 0.0, -0.1)), -90 * kDeg, 1e-15);

  sim::GroSaTrackerConfig cfg;
  cfg.max_rate_rad_s = 0.001;
  sim::GroSaSunTracker tr(cfg, 0.0);
  const Eigen::Vector3d sun(std::cos(0.5), 0.0, std::sin(0.5));
  tr.update(sun, 10.0);  // wants 0.05 rad/s: clamped to 0.001 -> 0.01 rad
  EXPECT_NEAR(tr.rate_rad_s(), 0.001, 1e-15);
  EXPECT_NEAR(tr.angle_rad(), 0.01, 1e-15);
  for (int k = 0; k < 100; ++k) tr.update(sun, 10.0);
  EXPECT_NEAR(tr.angle_rad(), 0.5, 1e-12);  // caught up
  EXPECT_NEAR(tr.rate_rad_s(), 0.0, 1e-12);
  cfg.fixed = true;
  cfg.fixed_angle_rad = 0.25;
  sim::GroSaSunTracker fixed(cfg);
  fixed.update(sun, 10.0);
  EXPECT_EQ(fixed.angle_rad(), 0.25);
  EXPECT_EQ(fixed.rate_rad_s(), 0.0);
}

// GRO-4.2.3-R1, GRO-4.2.1.6-R6 (Fig 4-2): square wave: 0 before t_on, +L in the 1st, 3rd ... scan interval, -L in
// the 2nd, 4th ..., along the scan axis (OSSE: +Y_B); disabled instruments contribute nothing; the total goes into
// the L_other hook.
TEST(GroInternal, ScanningInstrumentSquareWave) {
  sim::GroScanInstrument s;
  s.enabled = true;
  s.axis_b = Eigen::Vector3d(0.0, 2.0, 0.0);
  s.momentum_Nms = 1.5;
  s.t_on_s = 100.0;
  s.t_scan_s = 120.0;
  EXPECT_EQ(sim::gro_scan_momentum(s, 99.9).norm(), 0.0);
  EXPECT_LT((sim::gro_scan_momentum(s, 100.0) - Eigen::Vector3d(0.0, 1.5, 0.0)).norm(), 1e-15);
  EXPECT_LT((sim::gro_scan_momentum(s, 219.9) - Eigen::Vector3d(0.0, 1.5, 0.0)).norm(), 1e-15);
  EXPECT_LT((sim::gro_scan_momentum(s, 220.0) - Eigen::Vector3d(0.0, -1.5, 0.0)).norm(), 1e-15);
  EXPECT_LT((sim::gro_scan_momentum(s, 340.5) - Eigen::Vector3d(0.0, 1.5, 0.0)).norm(), 1e-15);
  EXPECT_EQ(sim::gro_scan_sign(100.0 + 7 * 120.0 + 1.0, 100.0, 120.0), -1);  // X = 8
  s.enabled = false;
  EXPECT_EQ(sim::gro_scan_momentum(s, 150.0).norm(), 0.0);

  GroInternalConfig c = sim::gro_default_internal_config();
  ASSERT_EQ(c.scanners.size(), 3u);
  EXPECT_EQ(c.scanners[0].name, "OSSE");
  EXPECT_LT((c.scanners[0].axis_b - Eigen::Vector3d::UnitY()).norm(), 1e-15);
  c.scanners[0].enabled = true;
  c.scanners[0].momentum_Nms = 2.0;
  c.scanners[1].enabled = true;
  c.scanners[1].momentum_Nms = 0.5;
  c.scanners[1].t_on_s = 1000.0;
  const GroInternalMotion model(c);
  EXPECT_LT((model.momentum(130.0) - Eigen::Vector3d(0.0, -2.0, 0.0)).norm(), 1e-15);  // arrays at rest
  EXPECT_LT((model.momentum(1001.0) - Eigen::Vector3d(0.5, 2.0, 0.0)).norm(), 1e-15);   // X = 9 for OSSE
}
