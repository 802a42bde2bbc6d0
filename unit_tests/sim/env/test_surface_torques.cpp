// Unit tests: GRO external torques from the App. B surface model (sim/env/surface_torques.hpp).
// Seed 000 Sec 2.2.5.1, 2.2.5.2, 2.2.5.4, 2.2.5.5, App. B Table B-1; digest A verification ideas 10, 12-17, 29.
// Expected values: hand calculation from the seed's equations and Table B-1 numbers (typed here from the seed, not
// read from the CSV, except the optical constants, which the seed does not give), closed forms, a numerical surface
// integration (cylinder SRP) and the independent cylindrical-shadow model of env/eclipse.hpp.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <cstdio>
#include <set>
#include <vector>

#include "env/eclipse.hpp"
#include "env/orbit.hpp"
#include "env/sun.hpp"
#include "env/surface_torques.hpp"

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;
constexpr double kAt = 49.7423 * kDeg;  // default HGA boom angle @ (App. A.10)

const sim::SurfaceModel& gro_table() {
  static const sim::SurfaceModel m = sim::SurfaceModel::load_csv(PIL_SOURCE_DIR "/data/gro/app_b_surfaces.csv");
  return m;
}

sim::SurfaceModel subset(const std::set<int>& ids) {
  std::vector<sim::SurfaceElement> v;
  for (const auto& e : gro_table().elements()) {
    if (ids.count(e.id) != 0) {
      v.push_back(e);
    }
  }
  return sim::SurfaceModel(v);
}

sim::SurfaceElement plate(double area, const Eigen::Vector3d& n, const Eigen::Vector3d& c, double cs = 0.0,
                          double cd = 0.0, double drag = 2.2) {
  sim::SurfaceElement e;
  e.id = 1;
  e.name = "test plate";
  e.shape = sim::SurfaceShape::kPlate;
  e.area_listed_m2 = area;
  e.area_m2 = area;
  e.normal_ref_b = n;
  e.centroid_ref_sc_m = c;
  e.spec_refl = cs;
  e.diff_refl = cd;
  e.drag_coeff = drag;
  return e;
}

void expect_vec_near(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double tol) {
  EXPECT_NEAR(a.x(), b.x(), tol);
  EXPECT_NEAR(a.y(), b.y(), tol);
  EXPECT_NEAR(a.z(), b.z(), tol);
}

// ----------------------------------------------------------------------------------------------- Table B-1

// GRO-B-R1, GRO-2.1.2-R3: the 21 elements with the seed's areas; corrections flagged; digest A idea 29.
TEST(GroSurface, TableB1LoadsWithSeedAreasAndFlaggedCorrections) {
  const auto& m = gro_table();
  ASSERT_EQ(m.elements().size(), 21u);
  // Table B-1 AREA (M2) column, as printed.
  const double listed[21] = {1.81,  1.81, 1.02,  7.79, 13.97, 7.79, 13.97, 15.27, 23.77, 19.00, 19.00,
                             19.00, 19.00, 4.82, 1.28, 1.28,  3.21, 6.96,  2.54,  4.62,  2.30};
  const std::set<int> cylinders = {3, 18, 20};
  const std::set<int> corrected = {1, 2, 3, 7, 11, 14, 15, 18, 19, 20};
  for (int id = 1; id <= 21; ++id) {
    const auto& e = m.element(id);
    EXPECT_DOUBLE_EQ(e.area_listed_m2, listed[id - 1]) << id;
    if (cylinders.count(id) != 0) {
      EXPECT_EQ(e.shape, sim::SurfaceShape::kCylinder) << id;
      EXPECT_NEAR(e.area_m2, listed[id - 1] / kPi, 1e-8) << id;  // C8: D*L = pi*D*L / pi
    } else {
      EXPECT_EQ(e.shape, sim::SurfaceShape::kPlate) << id;
      EXPECT_DOUBLE_EQ(e.area_m2, listed[id - 1]) << id;
    }
    EXPECT_NEAR(e.normal_ref_b.norm(), 1.0, 1e-15) << id;
    EXPECT_EQ(!e.corrected.empty(), corrected.count(id) != 0) << id << ": '" << e.corrected << "'";
    EXPECT_NEAR(e.absorb(), 1.0 - e.spec_refl - e.diff_refl, 1e-15);
    EXPECT_GT(e.drag_coeff, 0.0);
  }
  // Opposite faces have opposite normals and mirrored centroids (C3, C4, C6).
  for (auto [a, b] : std::vector<std::pair<int, int>>{{4, 6}, {5, 7}, {8, 9}, {1, 2}, {10, 11}, {12, 13}, {15, 16}}) {
    expect_vec_near(m.element(a).normal_ref_b, -m.element(b).normal_ref_b, 1e-15);
  }
  EXPECT_DOUBLE_EQ(m.element(7).centroid_ref_sc_m.y(), -1.82);
  EXPECT_DOUBLE_EQ(m.element(15).centroid_ref_sc_m.y(), -1.07);
  // C5: OSSE slanted normal (0.66, 0, 0.75) / 0.99905.
  expect_vec_near(m.element(14).normal_ref_b, Eigen::Vector3d(0.66, 0.0, 0.75) / std::sqrt(0.66 * 0.66 + 0.75 * 0.75),
                  1e-15);
  // Main body = box of half sizes (3.27, 1.82, 1.07): face areas 7.79 / 13.97 / 23.77 within 0.3 %.
  EXPECT_NEAR(2 * 1.82 * 2 * 1.07, 7.79, 0.003 * 7.79);
  EXPECT_NEAR(2 * 3.27 * 2 * 1.07, 13.97, 0.003 * 13.97);
  EXPECT_NEAR(2 * 3.27 * 2 * 1.82, 23.77, 0.003 * 23.77);
  // C8 evidence: cap area pi D^2/4 and height (cap z - deck z 1.07) reproduce the listed cylinder areas as pi*D*L.
  const double d_comptel = std::sqrt(4.0 * 2.54 / kPi), d_egret = std::sqrt(4.0 * 2.30 / kPi);
  EXPECT_NEAR(kPi * d_comptel * (2.30 - 1.07), 6.96, 0.01 * 6.96);
  EXPECT_NEAR(kPi * d_egret * (1.93 - 1.07), 4.62, 0.01 * 4.62);
  EXPECT_NEAR(kPi * std::sqrt(4.0 * 1.81 / kPi) * (5.98 - 5.77), 1.02, 0.02 * 1.02);
  EXPECT_NO_THROW(sim::SurfaceModel::load_csv(sim::default_gro_surfaces_path()));
}

// GRO-B-R1: moving elements follow omega1, omega2 and @ exactly as Table B-1's formulas (with C1, C4).
TEST(GroSurface, ArticulatedElementsMatchTableB1Formulas) {
  const auto& m = gro_table();
  const Eigen::Vector3d cm(0.1, -0.05, 0.2);
  for (double at : {kAt, 30.0 * kDeg, 0.0}) {
    for (auto [w1, w2] : std::vector<std::pair<double, double>>{{25.0 * kDeg, -40.0 * kDeg}, {90.0 * kDeg, 0.0}}) {
      sim::GroArticulation art;
      art.sa1_rad = w1;
      art.sa2_rad = w2;
      art.hga_boom_rad = at;
      const Eigen::Vector3d boom(std::sin(at), 0.0, -std::cos(at));
      const double dist[3] = {5.98, 5.77, 5.87};
      for (int id = 1; id <= 3; ++id) {
        const auto p = sim::SurfaceModel::pose(m.element(id), art, cm);
        const Eigen::Vector3d c(1.71 + dist[id - 1] * std::sin(at), 0.0, -1.07 - dist[id - 1] * std::cos(at));
        expect_vec_near(p.r_cp_b_m, c - cm, 1e-14);
        expect_vec_near(p.normal_b, id == 2 ? Eigen::Vector3d(-boom) : boom, 1e-15);
      }
      const Eigen::Vector3d n1(std::cos(w1), 0.0, std::sin(w1)), n2(std::cos(w2), 0.0, std::sin(w2));
      expect_vec_near(sim::SurfaceModel::pose(m.element(10), art, cm).normal_b, n1, 1e-15);
      expect_vec_near(sim::SurfaceModel::pose(m.element(11), art, cm).normal_b, -n1, 1e-15);
      expect_vec_near(sim::SurfaceModel::pose(m.element(12), art, cm).normal_b, n2, 1e-15);
      expect_vec_near(sim::SurfaceModel::pose(m.element(13), art, cm).normal_b, -n2, 1e-15);
      expect_vec_near(sim::SurfaceModel::pose(m.element(10), art, cm).r_cp_b_m, Eigen::Vector3d(0, 7.82, 0) - cm, 1e-15);
      expect_vec_near(sim::SurfaceModel::pose(m.element(13), art, cm).r_cp_b_m, Eigen::Vector3d(0, -7.82, 0) - cm,
                      1e-15);
      // Fixed elements do not move.
      expect_vec_near(sim::SurfaceModel::pose(m.element(14), art, cm).r_cp_b_m, Eigen::Vector3d(2.41, 0, 1.82) - cm,
                      1e-15);
    }
  }
  // The default @ is App. A.10's 49.7423 deg: boom (0.76315, 0, -0.64623) (digest A sec 2.7).
  EXPECT_NEAR(sim::GroArticulation{}.hga_boom_rad, kAt, 1e-15);
  EXPECT_NEAR(std::sin(kAt), 0.76315, 1e-5);
}

// ----------------------------------------------------------------------------------------------- aerodynamic

// GRO-2.2.5.1-R1: single flat plate facing the flow, tilted, edge-on, backward (digest A idea 12).
TEST(GroSurface, AeroFlatPlateClosedForm) {
  const double rho = 1e-11, v = 7700.0;
  const Eigen::Vector3d r(0.0, 1.0, 0.5);
  const sim::SurfaceModel m({plate(2.0, Eigen::Vector3d::UnitX(), r)});
  const sim::GroArticulation art;
  // Facing: F = -1/2 rho v^2 Cd A v_hat = -0.5 * 1e-11 * 7700^2 * 2.2 * 2 = -1.30438e-3 N along X.
  auto ft = sim::aero_force_torque(m, art, Eigen::Vector3d::Zero(), rho, Eigen::Vector3d(v, 0, 0));
  expect_vec_near(ft.force_b_N, Eigen::Vector3d(-1.30438e-3, 0, 0), 1e-12);
  // T = r x F = (0, 1, 0.5) x (-F, 0, 0) = (0, -0.5 F, F).
  expect_vec_near(ft.torque_b_Nm, Eigen::Vector3d(0, -6.5219e-4, 1.30438e-3), 1e-12);
  // Flow 60 deg off the normal (in X-Y): PAREA = A cos 60 = 1 m2; force along -v_hat.
  const Eigen::Vector3d vhat(std::cos(60 * kDeg), std::sin(60 * kDeg), 0.0);
  ft = sim::aero_force_torque(m, art, Eigen::Vector3d::Zero(), rho, v * vhat);
  expect_vec_near(ft.force_b_N, -0.5 * 1.30438e-3 * vhat, 1e-12);
  expect_vec_near(ft.torque_b_Nm, r.cross(Eigen::Vector3d(-0.5 * 1.30438e-3 * vhat)), 1e-12);
  // Edge-on and backward: zero.
  for (const Eigen::Vector3d& dir : {Eigen::Vector3d(0, 1, 0), Eigen::Vector3d(0, 0, -1), Eigen::Vector3d(-1, 0, 0),
                                     Eigen::Vector3d(-1, 1, 0).normalized()}) {
    ft = sim::aero_force_torque(m, art, Eigen::Vector3d::Zero(), rho, v * dir);
    EXPECT_EQ(ft.force_b_N.norm(), 0.0);
    EXPECT_EQ(ft.torque_b_Nm.norm(), 0.0);
  }
  // Zero density or velocity: zero.
  EXPECT_EQ(sim::aero_force_torque(m, art, Eigen::Vector3d::Zero(), 0.0, Eigen::Vector3d(v, 0, 0)).force_b_N.norm(), 0.0);
}

// GRO-2.2.5.1-R1: cylinder PAREA = A sin(ANGATK) (A = D*L), sphere A/4 (Eqs 2-26, 2-27; digest A idea 12).
TEST(GroSurface, AeroCylinderAndSphere) {
  const double rho = 2e-12, v = 7600.0, q = 0.5 * rho * v * v;  // q = 5.776e-5 Pa
  sim::SurfaceElement cyl = plate(3.0, Eigen::Vector3d::UnitZ(), Eigen::Vector3d(0, 0, 1.5));
  cyl.shape = sim::SurfaceShape::kCylinder;
  const sim::SurfaceModel mc({cyl});
  const sim::GroArticulation art;
  // Axis along the flow: zero.
  auto ft = sim::aero_force_torque(mc, art, Eigen::Vector3d::Zero(), rho, Eigen::Vector3d(0, 0, -v));
  EXPECT_NEAR(ft.force_b_N.norm(), 0.0, 1e-20);
  // Crossflow along +X: F = -Cd q A x = -2.2 * 5.776e-5 * 3 = -3.81216e-4 N; T = (0,0,1.5) x F = (0, -5.71824e-4, 0).
  ft = sim::aero_force_torque(mc, art, Eigen::Vector3d::Zero(), rho, Eigen::Vector3d(v, 0, 0));
  EXPECT_NEAR(q, 5.776e-5, 1e-18);
  expect_vec_near(ft.force_b_N, Eigen::Vector3d(-3.81216e-4, 0, 0), 1e-15);
  expect_vec_near(ft.torque_b_Nm, Eigen::Vector3d(0, -5.71824e-4, 0), 1e-15);
  // 30 deg between axis and flow: PAREA = A sin 30 = 1.5.
  const Eigen::Vector3d d(std::sin(30 * kDeg), 0.0, std::cos(30 * kDeg));
  ft = sim::aero_force_torque(mc, art, Eigen::Vector3d::Zero(), rho, v * d);
  expect_vec_near(ft.force_b_N, -0.5 * 3.81216e-4 * d, 1e-15);
  // Sphere of radius 0.5 m (A = 4 pi r^2 = pi): F = Cd q pi / 4 whatever the direction.
  sim::SurfaceElement sph = plate(kPi, Eigen::Vector3d::UnitX(), Eigen::Vector3d::Zero());
  sph.shape = sim::SurfaceShape::kSphere;
  const sim::SurfaceModel ms({sph});
  for (const Eigen::Vector3d& dir : {Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(0, -1, 0), Eigen::Vector3d(1, 2, 3)}) {
    ft = sim::aero_force_torque(ms, art, Eigen::Vector3d::Zero(), rho, v * dir.normalized());
    EXPECT_NEAR(ft.force_b_N.norm(), 2.2 * q * kPi / 4.0, 1e-18);
    EXPECT_NEAR(ft.force_b_N.normalized().dot(dir.normalized()), -1.0, 1e-15);
  }
}

// ----------------------------------------------------------------------------------------------- SRP

// GRO-2.2.5.2-R1: plate SRP closed forms (digest A idea 13): 1 m2 absorbing plate at 1 AU = 4.56e-6 N.
TEST(GroSurface, SrpFlatPlateClosedForm) {
  const sim::GroArticulation art;
  const Eigen::Vector3d z0 = Eigen::Vector3d::Zero();
  const Eigen::Vector3d r(0.5, 2.0, -1.0);
  const sim::SurfaceModel black({plate(1.0, Eigen::Vector3d::UnitX(), r)});
  auto ft = sim::srp_force_torque(black, art, z0, Eigen::Vector3d::UnitX());
  expect_vec_near(ft.force_b_N, Eigen::Vector3d(-4.56e-6, 0, 0), 1e-20);
  expect_vec_near(ft.torque_b_Nm, r.cross(Eigen::Vector3d(-4.56e-6, 0, 0)), 1e-20);  // (0, 4.56e-6, 9.12e-6)
  expect_vec_near(ft.torque_b_Nm, Eigen::Vector3d(0, 4.56e-6, 9.12e-6), 1e-20);
  // 2 AU: a quarter. Shadow: zero; half-lit (penumbra fraction 0.5): half.
  ft = sim::srp_force_torque(black, art, z0, Eigen::Vector3d::UnitX(), 2.0 * sim::kAstronomicalUnit);
  EXPECT_NEAR(ft.force_b_N.x(), -1.14e-6, 1e-20);
  ft = sim::srp_force_torque(black, art, z0, Eigen::Vector3d::UnitX(), sim::kAstronomicalUnit, 0.0);
  EXPECT_EQ(ft.force_b_N.norm(), 0.0);
  EXPECT_EQ(ft.torque_b_Nm.norm(), 0.0);
  ft = sim::srp_force_torque(black, art, z0, Eigen::Vector3d::UnitX(), sim::kAstronomicalUnit, 0.5);
  EXPECT_NEAR(ft.force_b_N.x(), -2.28e-6, 1e-20);
  // Black plate at 60 deg: F = -P A cos(60) s.
  const Eigen::Vector3d s60(std::cos(60 * kDeg), 0.0, std::sin(60 * kDeg));
  ft = sim::srp_force_torque(black, art, z0, s60);
  expect_vec_near(ft.force_b_N, -4.56e-6 * 0.5 * s60, 1e-20);
  // Edge-on and from behind: zero.
  EXPECT_EQ(sim::srp_force_torque(black, art, z0, Eigen::Vector3d::UnitY()).force_b_N.norm(), 0.0);
  EXPECT_EQ(sim::srp_force_torque(black, art, z0, Eigen::Vector3d(-1, 0.3, 0)).force_b_N.norm(), 0.0);
  // Reflecting plate at normal incidence: F = -P A (1 + Cs + 2 Cd / 3) s = -4.56e-6 * (1 + 0.3 + 0.2) = -6.84e-6 N.
  const sim::SurfaceModel grey({plate(1.0, Eigen::Vector3d::UnitX(), r, 0.3, 0.3)});
  EXPECT_NEAR(sim::srp_force_torque(grey, art, z0, Eigen::Vector3d::UnitX()).force_b_N.x(), -6.84e-6, 1e-20);
  // Perfect mirror at 60 deg: F = -2 P A cos^2(60) n = -2.28e-6 n.
  const sim::SurfaceModel mirror({plate(1.0, Eigen::Vector3d::UnitX(), r, 1.0, 0.0)});
  expect_vec_near(sim::srp_force_torque(mirror, art, z0, s60).force_b_N, Eigen::Vector3d(-2.28e-6, 0, 0), 1e-20);
  // Pure diffuse (Cd = 1) at normal incidence: 1 + 2/3.
  const sim::SurfaceModel lambert({plate(1.0, Eigen::Vector3d::UnitX(), r, 0.0, 1.0)});
  EXPECT_NEAR(sim::srp_force_torque(lambert, art, z0, Eigen::Vector3d::UnitX()).force_b_N.x(), -4.56e-6 * 5.0 / 3.0,
              1e-20);
}

// GRO-2.2.5.2-R1: cylinder Eq 2-34 (A = D*L) equals the integral of Eq 2-33 over the lit lateral surface, and the
// sphere Eq 2-35 has the closed form -P pi r^2 (1 + 4 Cd / 9) s (digest A ideas 14, 15).
TEST(GroSurface, SrpCylinderMatchesSurfaceIntegralAndSphereClosedForm) {
  const double dia = 1.5, len = 2.0, cs = 0.3, cdf = 0.3, p = 4.56e-6;
  sim::SurfaceElement cyl = plate(dia * len, Eigen::Vector3d::UnitZ(), Eigen::Vector3d::Zero(), cs, cdf);
  cyl.shape = sim::SurfaceShape::kCylinder;
  const sim::SurfaceModel m({cyl});
  for (double theta : {0.0, 0.3, 1.0, 1.57, 2.5, kPi}) {
    const Eigen::Vector3d s(std::sin(theta), 0.0, std::cos(theta));
    // Second method: midpoint rule over the lateral surface, element normal (cos phi, sin phi, 0), area (D/2) L dphi.
    const int n = 20000;
    Eigen::Vector3d f = Eigen::Vector3d::Zero();
    for (int k = 0; k < n; ++k) {
      const double phi = 2.0 * kPi * (k + 0.5) / n;
      const Eigen::Vector3d nn(std::cos(phi), std::sin(phi), 0.0);
      const double c = nn.dot(s);
      if (c > 0.0) {
        const double da = 0.5 * dia * len * 2.0 * kPi / n;
        f += -p * c * da * ((1.0 - cs) * s + 2.0 * (cs * c + cdf / 3.0) * nn);
      }
    }
    const Eigen::Vector3d got = sim::srp_force_torque(m, sim::GroArticulation{}, Eigen::Vector3d::Zero(), s).force_b_N;
    expect_vec_near(got, f, 1e-6 * p * dia * len);
  }
  const double rs = 0.8;
  sim::SurfaceElement sph = plate(4.0 * kPi * rs * rs, Eigen::Vector3d::UnitX(), Eigen::Vector3d::Zero(), cs, cdf);
  sph.shape = sim::SurfaceShape::kSphere;
  const sim::SurfaceModel ms({sph});
  const Eigen::Vector3d s = Eigen::Vector3d(1, -2, 2) / 3.0;
  expect_vec_near(sim::srp_force_torque(ms, sim::GroArticulation{}, Eigen::Vector3d::Zero(), s).force_b_N,
                  -p * kPi * rs * rs * (1.0 + 4.0 * cdf / 9.0) * s, 1e-20);
}

// GRO-2.2.5.2-R1: Eq 2-31 is the cylindrical shadow; SHADOW = 1 - sqrt(1 - (Re/r)^2) with the Sun behind the Earth;
// shadow -> no SRP in the combined evaluator (digest A idea 8).
TEST(GroSurface, ShadowTestEq231AndShadowGivesNoSrp) {
  const double r = sim::kEarthRadius + 350e3;
  const double k = sim::kEarthRadius / r;
  EXPECT_NEAR(sim::gro_shadow_function(Eigen::Vector3d(-r, 0, 0), Eigen::Vector3d::UnitX()), 1.0 - std::sqrt(1 - k * k),
              1e-15);
  EXPECT_NEAR(sim::gro_shadow_function(Eigen::Vector3d(r, 0, 0), Eigen::Vector3d::UnitX()), -1.0 - std::sqrt(1 - k * k),
              1e-15);
  // Against env/eclipse.hpp's cylindrical test around a circular orbit (the Sun 20 deg out of the orbit plane).
  const Eigen::Vector3d sun = Eigen::Vector3d(std::cos(20 * kDeg), 0, std::sin(20 * kDeg));
  int shadowed = 0;
  for (int i = 0; i < 3600; ++i) {
    const double u = 2.0 * kPi * (i + 0.25) / 3600.0;
    const Eigen::Vector3d pos(r * std::cos(u), r * std::sin(u), 0.0);
    const bool seed = sim::gro_shadow_function(pos, sun) > 0.0;
    EXPECT_EQ(seed, sim::in_cylindrical_shadow(pos, sun)) << u;
    shadowed += seed ? 1 : 0;
  }
  EXPECT_GT(shadowed, 0);
  // Combined evaluator: sunlit fraction 0 -> SRP exactly 0, 1 -> non-zero.
  sim::GroSurfaceInputs in;
  in.r_eci_m = Eigen::Vector3d(-r, 0, 0);
  in.v_eci_m_s = Eigen::Vector3d(0, 7700, 0);
  in.sun_dir_eci = Eigen::Vector3d::UnitX();
  in.sunlit_fraction = 0.0;
  const auto dark = sim::gro_surface_torques(gro_table(), sim::GroSurfaceTorqueConfig{}, in);
  EXPECT_EQ(dark.srp_Nm.norm(), 0.0);
  EXPECT_EQ(dark.srp_force_b_N.norm(), 0.0);
  in.sunlit_fraction = 1.0;
  EXPECT_GT(sim::gro_surface_torques(gro_table(), sim::GroSurfaceTorqueConfig{}, in).srp_force_b_N.norm(), 1e-5);
}

// ----------------------------------------------------------------------------------------------- symmetry, CM

// GRO-2.2.5.1-R1, GRO-2.2.5.2-R1: the two arrays (rows 10-13) at equal angles are symmetric about the CM: zero
// torque for any wind and Sun (digest A idea 16); unequal angles break it.
TEST(GroSurface, SymmetricArrayPairGivesZeroTorque) {
  const auto arrays = subset({10, 11, 12, 13});
  const auto sa1 = subset({10, 11});
  const std::vector<Eigen::Vector3d> dirs = {Eigen::Vector3d(1, 0.2, 0.3), Eigen::Vector3d(-0.4, 0.7, -0.6),
                                             Eigen::Vector3d(0.1, -0.9, 0.8), Eigen::Vector3d(0.8, 0.1, -0.2)};
  sim::GroArticulation art;
  art.sa1_rad = art.sa2_rad = 35.0 * kDeg;
  const Eigen::Vector3d z0 = Eigen::Vector3d::Zero();
  for (const auto& d : dirs) {
    const Eigen::Vector3d v = 7650.0 * d.normalized();
    const auto aero = sim::aero_force_torque(arrays, art, z0, 1e-11, v);
    const auto aero1 = sim::aero_force_torque(sa1, art, z0, 1e-11, v);
    ASSERT_GT(aero1.torque_b_Nm.norm(), 1e-4);  // each array alone has a torque ...
    EXPECT_LT(aero.torque_b_Nm.norm(), 1e-15);  // ... the pair none
    const auto srp = sim::srp_force_torque(arrays, art, z0, d);
    ASSERT_GT(sim::srp_force_torque(sa1, art, z0, d).torque_b_Nm.norm(), 1e-5);
    EXPECT_LT(srp.torque_b_Nm.norm(), 1e-18);
  }
  art.sa2_rad = 10.0 * kDeg;
  EXPECT_GT(sim::aero_force_torque(arrays, art, z0, 1e-11, 7650.0 * dirs[0].normalized()).torque_b_Nm.norm(), 1e-5);
  EXPECT_GT(sim::srp_force_torque(arrays, art, z0, dirs[0]).torque_b_Nm.norm(), 1e-6);
}

// GRO-2.2.5.1-R1, GRO-2.2.5.2-R1: R = centroid - CM, so T(cm) = T(0) - cm x F_total (digest A idea 17).
TEST(GroSurface, CmOffsetShiftsTorqueByCmCrossForce) {
  const Eigen::Vector3d cm(0.03, -0.02, 0.15);
  sim::GroArticulation art;
  art.sa1_rad = 20 * kDeg;
  art.sa2_rad = -15 * kDeg;
  const Eigen::Vector3d v = 7700.0 * Eigen::Vector3d(0.6, 0.64, -0.48);
  const Eigen::Vector3d s = Eigen::Vector3d(0.48, -0.6, 0.64);
  const auto a0 = sim::aero_force_torque(gro_table(), art, Eigen::Vector3d::Zero(), 1e-11, v);
  const auto a1 = sim::aero_force_torque(gro_table(), art, cm, 1e-11, v);
  expect_vec_near(a1.force_b_N, a0.force_b_N, 1e-18);
  expect_vec_near(a1.torque_b_Nm, a0.torque_b_Nm - cm.cross(a0.force_b_N), 1e-15);
  EXPECT_GT((a1.torque_b_Nm - a0.torque_b_Nm).norm(), 1e-5);
  const auto s0 = sim::srp_force_torque(gro_table(), art, Eigen::Vector3d::Zero(), s);
  const auto s1 = sim::srp_force_torque(gro_table(), art, cm, s);
  expect_vec_near(s1.torque_b_Nm, s0.torque_b_Nm - cm.cross(s0.force_b_N), 1e-19);
}

// ----------------------------------------------------------------------------------------------- residual dipole

// GRO-2.2.5.4-R1: m = (0, 0, 20) A m2, B = 30000 nT along X_B -> T = (0, 6e-4, 0) N m (digest A idea 10), also
// through the combined evaluator with a rotated attitude (B given in GCI).
TEST(GroSurface, ResidualDipoleTorque) {
  expect_vec_near(sim::residual_dipole_torque_body(Eigen::Vector3d(0, 0, 20), Eigen::Vector3d(30000e-9, 0, 0)),
                  Eigen::Vector3d(0, 6e-4, 0), 1e-18);
  sim::GroSurfaceTorqueConfig cfg;
  cfg.residual_dipole_b_Am2 = Eigen::Vector3d(0, 0, 20);
  sim::GroSurfaceInputs in;
  in.q_ib = Eigen::Quaterniond(Eigen::AngleAxisd(1.1, Eigen::Vector3d(1, -2, 0.5).normalized()));
  in.b_eci_T = in.q_ib * Eigen::Vector3d(30000e-9, 0, 0);  // +X_B in GCI
  in.r_eci_m = Eigen::Vector3d(sim::kEarthRadius + 400e3, 0, 0);
  in.v_eci_m_s = Eigen::Vector3d(0, 7670, 0);
  expect_vec_near(sim::gro_surface_torques(gro_table(), cfg, in).residual_dipole_Nm, Eigen::Vector3d(0, 6e-4, 0),
                  1e-17);
}

// ----------------------------------------------------------------------------------------------- atmosphere

// GRO-2.2.5.1-R1 (density substitute, see the header): Vallado Table 8-4 values, one band interpolation by hand,
// override and scale.
TEST(GroSurface, ExponentialAtmosphere) {
  EXPECT_DOUBLE_EQ(sim::exponential_density_kg_m3(350e3), 9.518e-12);
  EXPECT_DOUBLE_EQ(sim::exponential_density_kg_m3(450e3), 1.585e-12);
  // Between nodes the density is log-linear through the node values (D-058): the midpoint is the geometric
  // mean of the two nodes, 430 km is 3/5 of the way from 400 to 450 km.
  EXPECT_NEAR(sim::exponential_density_kg_m3(375e3), std::sqrt(9.518e-12 * 3.725e-12), 1e-24);
  EXPECT_NEAR(sim::exponential_density_kg_m3(430e3), 3.725e-12 * std::pow(1.585e-12 / 3.725e-12, 0.6), 1e-24);
  // ... which stays within 2e-4 of Vallado's own band formula 3.725e-12 exp(-30 / 58.515) = 2.23084e-12
  EXPECT_NEAR(sim::exponential_density_kg_m3(430e3) / 2.23084e-12, 1.0, 2e-4);
  // above the last node (1000 km) Vallado's scale height: 3.019e-15 exp(-100 / 268)
  EXPECT_NEAR(sim::exponential_density_kg_m3(1100e3), 3.019e-15 * std::exp(-100.0 / 268.0), 1e-27);
  // continuous at every node: 2 mm across a node changes the density by ~4e-8 (the slope); the old band
  // formula jumped by up to 5e-5 there
  for (double h0 : {300e3, 350e3, 400e3, 450e3}) {
    const double lo = sim::exponential_density_kg_m3(h0 - 1e-3), hi = sim::exponential_density_kg_m3(h0 + 1e-3);
    EXPECT_NEAR(lo / hi, 1.0, 1e-6) << h0;
  }
  EXPECT_DOUBLE_EQ(sim::exponential_density_kg_m3(0.0), 1.225);
  EXPECT_DOUBLE_EQ(sim::exponential_density_kg_m3(-10.0), 1.225);
  EXPECT_TRUE(std::isnan(sim::exponential_density_kg_m3(std::nan(""))));
  // Monotone decreasing over 0..1200 km.
  double prev = 2.0;
  for (int h = 0; h <= 1200; h += 5) {
    const double rho = sim::exponential_density_kg_m3(h * 1e3);
    EXPECT_LT(rho, prev) << h;
    prev = rho;
  }
  sim::AtmosphereConfig cfg;
  EXPECT_DOUBLE_EQ(sim::atmosphere_density_kg_m3(cfg, 350e3), 9.518e-12);
  cfg.density_scale = 3.0;
  EXPECT_DOUBLE_EQ(sim::atmosphere_density_kg_m3(cfg, 350e3), 3.0 * 9.518e-12);
  cfg.density_override_kg_m3 = 4e-11;
  EXPECT_DOUBLE_EQ(sim::atmosphere_density_kg_m3(cfg, 350e3), 4e-11);
  EXPECT_DOUBLE_EQ(sim::atmosphere_density_kg_m3(cfg, 900e3), 4e-11);
}

// ----------------------------------------------------------------------------------------------- full table

// GRO-2.1.1-R2, GRO-2.2.5.1-R1, GRO-B-R1: whole Table B-1 at 350 and 450 km (circular speed), arrays at 90 deg,
// @ = 49.7423 deg, CM at the S/C origin, in two attitudes, against a hand sum over the elements that face the flow
// (tolerance 1e-7: the CSV gives the cylinder areas D*L to 8 decimals, the hand sum uses listed / pi).
TEST(GroSurface, FullTableAeroAt350And450km) {
  const double s_at = std::sin(kAt), c_at = std::cos(kAt);
  const double n14x = 0.66 / std::sqrt(0.66 * 0.66 + 0.75 * 0.75);
  const double a3 = 1.02 / kPi, a18 = 6.96 / kPi, a20 = 4.62 / kPi;
  sim::GroArticulation art;
  art.sa1_rad = art.sa2_rad = 90.0 * kDeg;  // array normals along +-Z: edge-on to X and Y flows
  for (double h : {350e3, 450e3}) {
    const double v = std::sqrt(sim::kMuEarth / (sim::kEarthRadius + h));
    const double rho = sim::exponential_density_kg_m3(h);
    const double k = 2.2 * 0.5 * rho * v * v;  // CD * QOC
    // (a) Velocity along +X_B: facing the flow are 1 (HGA outer, cos = sin@), 3 (rim, PAREA = A3 cos@), 4 (+X),
    // 14 (OSSE slanted), 18, 20 (cylinders, crossflow). F = -k PAREA x; T = r x F = k PAREA (0, -r_z, r_y).
    const double p1 = 1.81 * s_at, p3 = a3 * c_at, p14 = 4.82 * n14x;
    const double z1 = -1.07 - 5.98 * c_at, z3 = -1.07 - 5.87 * c_at;
    const Eigen::Vector3d f_x(-k * (p1 + p3 + 7.79 + p14 + a18 + a20), 0, 0);
    const Eigen::Vector3d t_x(0, -k * (p1 * z1 + p3 * z3 + p14 * 1.82 + a18 * 1.69 + a20 * 1.50), 0);
    const auto ax = sim::aero_force_torque(gro_table(), art, Eigen::Vector3d::Zero(), rho, Eigen::Vector3d(v, 0, 0));
    expect_vec_near(ax.force_b_N, f_x, 1e-7 * f_x.norm());
    expect_vec_near(ax.torque_b_Nm, t_x, 1e-7 * t_x.norm());
    // (b) Velocity along +Y_B: facing are 5 (+Y, r along Y: no torque), 16 (OSSE +Y) and the three cylinders
    // (crossflow). T = r x (-k A y) = k A (r_z, 0, -r_x).
    const Eigen::Vector3d r16(2.13, 1.07, 1.57), r3(1.71 + 5.87 * s_at, 0, z3), r18(0, 0, 1.69), r20(-2.41, 0, 1.50);
    const Eigen::Vector3d f_y(0, -k * (13.97 + 1.28 + a3 + a18 + a20), 0);
    Eigen::Vector3d t_y = Eigen::Vector3d::Zero();
    for (auto [a, r] : std::vector<std::pair<double, Eigen::Vector3d>>{{1.28, r16}, {a3, r3}, {a18, r18}, {a20, r20}}) {
      t_y += k * a * Eigen::Vector3d(r.z(), 0, -r.x());
    }
    const auto ay = sim::aero_force_torque(gro_table(), art, Eigen::Vector3d::Zero(), rho, Eigen::Vector3d(0, v, 0));
    expect_vec_near(ay.force_b_N, f_y, 1e-7 * f_y.norm());
    expect_vec_near(ay.torque_b_Nm, t_y, 1e-7 * t_y.norm());
    // Order of magnitude expected for GRO at 350 km (brief: ~1e-4 .. 1e-3 N m): within a decade of it.
    EXPECT_GT(ax.torque_b_Nm.norm(), 1e-5);
    EXPECT_LT(ax.torque_b_Nm.norm(), 1e-2);
    std::printf("[ GRO aero ] h = %.0f km  rho = %.4e kg/m3  v = %.1f m/s  q = %.4e Pa\n", h / 1e3, rho, v, 0.5 * rho * v * v);
    std::printf("[ GRO aero ]   v || +X_B: |F| = %.4e N  T = (%.4e, %.4e, %.4e) N m\n", ax.force_b_N.norm(),
                ax.torque_b_Nm.x(), ax.torque_b_Nm.y(), ax.torque_b_Nm.z());
    std::printf("[ GRO aero ]   v || +Y_B: |F| = %.4e N  T = (%.4e, %.4e, %.4e) N m\n", ay.force_b_N.norm(),
                ay.torque_b_Nm.x(), ay.torque_b_Nm.y(), ay.torque_b_Nm.z());
  }
}

// GRO-2.2.5.2-R1, GRO-B-R1: whole table with the Sun along -Z_B and the arrays at -90 deg (active sides to the Sun):
// the lit elements with a moment arm are the HGA outer dish (1) and the rim (3) only; the box face 9 has no arm, the
// arrays cancel, the instrument cylinders are lit end-on (Eq 2-34 gives 0). Hand sum of Eqs 2-33 and 2-34.
TEST(GroSurface, FullTableSrpSunAlongMinusZ) {
  const double s_at = std::sin(kAt), c_at = std::cos(kAt), p = 4.56e-6;
  sim::GroArticulation art;
  art.sa1_rad = art.sa2_rad = -90.0 * kDeg;
  const Eigen::Vector3d s(0, 0, -1), boom(s_at, 0, -c_at);
  const auto& e1 = gro_table().element(1);
  const auto& e3 = gro_table().element(3);
  // Element 1: plate, cos(Theta) = boom . s = cos@.
  const Eigen::Vector3d f1 =
      -p * c_at * 1.81 * ((1.0 - e1.spec_refl) * s + 2.0 * (e1.spec_refl * c_at + e1.diff_refl / 3.0) * boom);
  // Element 3: cylinder along the boom, cos(Theta) = cos@, sin(Theta) = sin@, A = 1.02 / pi.
  const double cs3 = e3.spec_refl, cd3 = e3.diff_refl / 3.0;
  const Eigen::Vector3d f3 = -p * (1.02 / kPi) *
                             (((1.0 + cs3 / 3.0) * s_at + 0.5 * kPi * cd3) * s -
                              c_at * ((4.0 / 3.0) * cs3 * s_at + 0.5 * kPi * cd3) * boom);
  const Eigen::Vector3d r1(1.71 + 5.98 * s_at, 0, -1.07 - 5.98 * c_at), r3(1.71 + 5.87 * s_at, 0, -1.07 - 5.87 * c_at);
  const Eigen::Vector3d t_expected = r1.cross(f1) + r3.cross(f3);
  const auto got = sim::srp_force_torque(gro_table(), art, Eigen::Vector3d::Zero(), s);
  expect_vec_near(got.torque_b_Nm, t_expected, 1e-7 * t_expected.norm());
  // Force: plus face 9 (black-grey plate at normal incidence) and the two arrays (active, normal incidence).
  const auto& e9 = gro_table().element(9);
  const auto& e10 = gro_table().element(10);
  const Eigen::Vector3d f_expected = f1 + f3 - p * 23.77 * (1.0 + e9.spec_refl + 2.0 * e9.diff_refl / 3.0) * s -
                                     2.0 * p * 19.0 * (1.0 + e10.spec_refl + 2.0 * e10.diff_refl / 3.0) * s;
  expect_vec_near(got.force_b_N, f_expected, 1e-7 * f_expected.norm());
  std::printf("[ GRO srp  ] Sun || -Z_B, arrays facing: |F| = %.4e N  T = (%.4e, %.4e, %.4e) N m\n",
              got.force_b_N.norm(), got.torque_b_Nm.x(), got.torque_b_Nm.y(), got.torque_b_Nm.z());
}

// GRO-2.2.5.5-R1, GRO-2.2.5.1-R1: the combined evaluator returns aero, SRP and dipole torques separately, in body
// axes for any attitude (= the body-frame functions on rotated inputs), with the density from |r| - Re, and the
// optional co-rotating atmosphere. Also reports an orbit of torques at 350 / 450 km for an inertial attitude.
TEST(GroSurface, CombinedEvaluatorFramesAndOrbitMagnitudes) {
  sim::GroSurfaceTorqueConfig cfg;
  cfg.residual_dipole_b_Am2 = Eigen::Vector3d(3, -4, 12);
  sim::GroSurfaceInputs in;
  in.q_ib = Eigen::Quaterniond(Eigen::AngleAxisd(0.7, Eigen::Vector3d(0.2, 1, -0.4).normalized()));
  in.r_eci_m = Eigen::Vector3d(0, 0, sim::kEarthRadius + 350e3);
  in.v_eci_m_s = Eigen::Vector3d(7000, 3000, 0);
  in.sun_dir_eci = Eigen::Vector3d(0.3, -0.5, 0.81).normalized();
  in.b_eci_T = Eigen::Vector3d(2e-5, -1e-5, 3e-5);
  in.articulation.sa1_rad = 0.3;
  in.articulation.sa2_rad = -0.2;
  const auto out = sim::gro_surface_torques(gro_table(), cfg, in);
  const Eigen::Quaterniond qbi = in.q_ib.conjugate();
  EXPECT_DOUBLE_EQ(out.density_kg_m3, 9.518e-12);
  EXPECT_NEAR(out.dynamic_pressure_Pa, 0.5 * 9.518e-12 * (7000.0 * 7000.0 + 3000.0 * 3000.0), 1e-16);
  const auto aero = sim::aero_force_torque(gro_table(), in.articulation, cfg.cm_sc_m, 9.518e-12, qbi * in.v_eci_m_s);
  const auto srp = sim::srp_force_torque(gro_table(), in.articulation, cfg.cm_sc_m, qbi * in.sun_dir_eci);
  expect_vec_near(out.aero_Nm, aero.torque_b_Nm, 1e-12 * aero.torque_b_Nm.norm());
  expect_vec_near(out.srp_Nm, srp.torque_b_Nm, 1e-12 * srp.torque_b_Nm.norm());
  const Eigen::Vector3d t_dip = cfg.residual_dipole_b_Am2.cross(qbi * in.b_eci_T);
  expect_vec_near(out.residual_dipole_Nm, t_dip, 1e-12 * t_dip.norm());
  EXPECT_GT(out.aero_Nm.norm(), 0.0);
  EXPECT_GT(out.srp_Nm.norm(), 0.0);
  // Co-rotation: at r on the equator along +X with v along +Y, the air moves at omega_E r along +Y.
  sim::GroSurfaceTorqueConfig rot = cfg;
  rot.corotating_atmosphere = true;
  in.q_ib = Eigen::Quaterniond::Identity();
  in.r_eci_m = Eigen::Vector3d(sim::kEarthRadius + 350e3, 0, 0);
  in.v_eci_m_s = Eigen::Vector3d(0, 7700, 0);
  const double v_rel = 7700.0 - 7.292115e-5 * (sim::kEarthRadius + 350e3);
  EXPECT_NEAR(sim::gro_surface_torques(gro_table(), rot, in).dynamic_pressure_Pa, 0.5 * 9.518e-12 * v_rel * v_rel,
              1e-18);

  // Report: one orbit (i = 28.5 deg), attitude = GCI axes, Sun along +X_GCI, arrays by Eq 2-14 (here 0),
  // shadow by Eq 2-31, CM at the S/C origin, mean-activity density.
  for (double h : {350e3, 450e3}) {
    sim::CircularOrbitConfig oc;
    oc.altitude_m = h;
    oc.inclination_rad = 28.5 * kDeg;
    const sim::CircularOrbit orbit(oc);
    double max_aero = 0.0, max_srp = 0.0, mean_aero = 0.0;
    const int n = 360;
    sim::GroSurfaceInputs o;
    o.sun_dir_eci = Eigen::Vector3d::UnitX();
    for (int i = 0; i < n; ++i) {
      orbit.state_eci(orbit.period() * i / n, o.r_eci_m, o.v_eci_m_s);
      o.sunlit_fraction = sim::gro_shadow_function(o.r_eci_m, o.sun_dir_eci) > 0.0 ? 0.0 : 1.0;
      const auto t = sim::gro_surface_torques(gro_table(), sim::GroSurfaceTorqueConfig{}, o);
      max_aero = std::max(max_aero, t.aero_Nm.norm());
      max_srp = std::max(max_srp, t.srp_Nm.norm());
      mean_aero += t.aero_Nm.norm() / n;
    }
    std::printf("[ GRO orbit] h = %.0f km: |T_aero| max %.3e mean %.3e N m; |T_srp| max %.3e N m\n", h / 1e3,
                max_aero, mean_aero, max_srp);
    EXPECT_GT(max_aero, 1e-5);
    EXPECT_LT(max_aero, 1e-2);
  }
}

// GRO-2.1.2-R3: malformed tables are rejected (the table is fixed data; a broken file must not load silently).
TEST(GroSurface, InvalidElementsRejected) {
  EXPECT_THROW(sim::SurfaceModel({plate(1.0, Eigen::Vector3d(0.5, 0, 0), Eigen::Vector3d::Zero())}),
               std::invalid_argument);  // normal not unit
  EXPECT_THROW(sim::SurfaceModel({plate(-1.0, Eigen::Vector3d::UnitX(), Eigen::Vector3d::Zero())}),
               std::invalid_argument);
  EXPECT_THROW(sim::SurfaceModel({plate(1.0, Eigen::Vector3d::UnitX(), Eigen::Vector3d::Zero(), 0.7, 0.5)}),
               std::invalid_argument);  // C_s + C_d > 1
  EXPECT_THROW(sim::SurfaceModel({plate(1.0, Eigen::Vector3d::UnitX(), Eigen::Vector3d::Zero()),
                                  plate(1.0, Eigen::Vector3d::UnitY(), Eigen::Vector3d::Zero())}),
               std::invalid_argument);  // duplicate id
  EXPECT_THROW(sim::SurfaceModel::load_csv("/nonexistent/app_b_surfaces.csv"), std::runtime_error);
  EXPECT_THROW(gro_table().element(22), std::out_of_range);
}

}  // namespace
