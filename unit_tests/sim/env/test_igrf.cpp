// Unit tests: sim/env/igrf (GRO IGRF spherical-harmonic field, seed 000 Sec 2.2.3), GCI -> ECEF, GMST and the
// residual-dipole torque of Eq 2-38.
//
// Where the expected values come from:
// - Published IGRF-14 check values: British Geological Survey pyIGRF test table for IGRF-14 (C. D. Beggan, BGS;
//   "values have been checked independently against igrf.f and D. Kerridge Jupyter Notebook implementation"),
//   repository ciaranbe/pyIGRF, tests/tests_igrf14.py: geocentric colatitude, longitude, radius (km), date,
//   and (X north, Y east, Z down) in nT, full degree 13.
// - An independent synthesis written here: coefficients read and interpolated by this file's own parser,
//   Legendre functions from the explicit polynomial formula (not the recursions of igrf.cpp), scalar potential
//   V, and B = -grad V by central differences in Cartesian ECEF.
// - Closed forms: the centred dipole (degree 1), Lowes-Mauersberger spectrum (Parseval over the sphere,
//   Gauss-Legendre x uniform-longitude quadrature, exact for these degrees) for the degree-8 vs 13 difference.
// - Published GMST examples: J. Meeus, Astronomical Algorithms (2nd ed.), Examples 12.a and 12.b; D. Vallado,
//   Fundamentals of Astrodynamics and Applications, Example 3-5.
// - Spec digest A, verification idea 10: m = (0,0,20) A m^2, B = 30 000 nT along X_B -> T = (0, 6e-4, 0) N m.
// - Numbers copied from the published coefficient table (IGRF-14, data/igrf/igrf14coeffs.txt).
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "env/igrf.hpp"
#include "env/magfield.hpp"

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;
constexpr double kA = 6371.2e3;  // IGRF reference radius, m

std::string table_path() { return std::string(PIL_SOURCE_DIR) + "/data/igrf/igrf14coeffs.txt"; }

const sim::IgrfModel& model() {
  static const sim::IgrfModel m(table_path());
  return m;
}

// ------------------------------------------------------------------ independent reference synthesis (test only)

// Own minimal reader of the published table: (g|h, n, m) -> values per epoch, then SV.
struct RefTable {
  std::vector<double> epochs;
  std::map<std::array<int, 3>, std::vector<double>> rows;  // {is_h, n, m}
};

RefTable read_ref_table() {
  RefTable t;
  std::ifstream in(table_path());
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream ls(line);
    std::string c;
    ls >> c;
    if (c == "g/h") {
      std::string n, m, e;
      ls >> n >> m;
      while (ls >> e) {
        if (e.find('-') == std::string::npos) t.epochs.push_back(std::atof(e.c_str()));
      }
    } else if (c == "g" || c == "h") {
      int n = 0, m = 0;
      ls >> n >> m;
      std::vector<double> v;
      double x = 0.0;
      while (ls >> x) v.push_back(x);
      t.rows[{c == "h" ? 1 : 0, n, m}] = v;
    }
  }
  return t;
}

// Coefficient at decimal year: linear between epochs, SV (last column) after the last epoch.
double ref_coef(const RefTable& t, int is_h, int n, int m, double year) {
  if (is_h && m == 0) return 0.0;
  const auto& v = t.rows.at({is_h, n, m});
  const std::size_t ne = t.epochs.size();
  if (year >= t.epochs[ne - 1]) return v[ne - 1] + (year - t.epochs[ne - 1]) * v[ne];
  std::size_t k = 0;
  while (t.epochs[k + 1] <= year) ++k;
  const double w = (year - t.epochs[k]) / (t.epochs[k + 1] - t.epochs[k]);
  return (1.0 - w) * v[k] + w * v[k + 1];
}

double factorial(int k) {
  double f = 1.0;
  for (int i = 2; i <= k; ++i) f *= i;
  return f;
}

double binomial(int n, int k) { return factorial(n) / (factorial(k) * factorial(n - k)); }

// Schmidt quasi-normalised P_n^m(x) from the explicit formula
//   P_n(x) = 2^-n sum_k (-1)^k C(n,k) C(2n-2k,n) x^(n-2k),  P_n^m = (1-x^2)^(m/2) d^m P_n / dx^m,
// times sqrt((2 - delta_m0) (n-m)!/(n+m)!); sin_t = (1-x^2)^(1/2) passed in.
double schmidt_explicit(int n, int m, double x, double sin_t) {
  double d = 0.0;
  for (int k = 0; 2 * k <= n; ++k) {
    const int j = n - 2 * k;  // power of x
    if (j < m) continue;
    const double coef = ((k % 2) ? -1.0 : 1.0) * binomial(n, k) * binomial(2 * n - 2 * k, n) / std::pow(2.0, n);
    d += coef * factorial(j) / factorial(j - m) * std::pow(x, j - m);
  }
  const double norm = std::sqrt((m == 0 ? 1.0 : 2.0) * factorial(n - m) / factorial(n + m));
  return norm * std::pow(sin_t, m) * d;
}

// Scalar potential (nT m) at ECEF p, degree N, decimal year.
double ref_potential(const RefTable& t, const Eigen::Vector3d& p, int degree, double year) {
  const double r = p.norm();
  const double x = p.z() / r;
  const double sin_t = std::hypot(p.x(), p.y()) / r;
  const double phi = std::atan2(p.y(), p.x());
  double v = 0.0;
  for (int n = 1; n <= degree; ++n) {
    double s = 0.0;
    for (int m = 0; m <= n; ++m) {
      s += (ref_coef(t, 0, n, m, year) * std::cos(m * phi) + ref_coef(t, 1, n, m, year) * std::sin(m * phi)) *
           schmidt_explicit(n, m, x, sin_t);
    }
    v += kA * std::pow(kA / r, n + 1) * s;
  }
  return v;
}

// B = -grad V, central differences, step h (m). Truncation ~ B (h/r)^2, rounding ~ eps V / h: ~1e-5 nT at 10 m.
Eigen::Vector3d ref_field_ecef(const RefTable& t, const Eigen::Vector3d& p, int degree, double year) {
  const double h = 10.0;
  Eigen::Vector3d b;
  for (int i = 0; i < 3; ++i) {
    Eigen::Vector3d dp = Eigen::Vector3d::Zero();
    dp[i] = h;
    b[i] = -(ref_potential(t, p + dp, degree, year) - ref_potential(t, p - dp, degree, year)) / (2.0 * h);
  }
  return b;
}

Eigen::Vector3d ecef_from_spherical(double r, double colat, double lon) {
  return r * Eigen::Vector3d(std::sin(colat) * std::cos(lon), std::sin(colat) * std::sin(lon), std::cos(colat));
}

// Gauss-Legendre nodes and weights on [-1, 1] (Newton on P_n by the Bonnet recurrence).
void gauss_legendre(int n, std::vector<double>& x, std::vector<double>& w) {
  x.assign(static_cast<std::size_t>(n), 0.0);
  w.assign(static_cast<std::size_t>(n), 0.0);
  for (int i = 0; i < n; ++i) {
    double z = std::cos(kPi * (i + 0.75) / (n + 0.5));
    double dp = 1.0;
    for (int it = 0; it < 100; ++it) {
      double p0 = 1.0, p1 = z;
      for (int k = 2; k <= n; ++k) {
        const double p2 = ((2.0 * k - 1.0) * z * p1 - (k - 1.0) * p0) / k;
        p0 = p1;
        p1 = p2;
      }
      dp = n * (z * p1 - p0) / (z * z - 1.0);
      const double dz = p1 / dp;
      z -= dz;
      if (std::abs(dz) < 1e-15) break;
    }
    x[static_cast<std::size_t>(i)] = z;
    w[static_cast<std::size_t>(i)] = 2.0 / ((1.0 - z * z) * dp * dp);
  }
}

// ----------------------------------------------------------------------------------------------- table

// GRO-2.2.3-R1: the shipped published table loads whole: 26 epochs 1900..2025, SV to 2030, degree 13.
TEST(GroIgrfTable, LoadsPublishedIgrf14) {
  const auto& m = model();
  ASSERT_EQ(m.epochs().size(), 26u);
  EXPECT_DOUBLE_EQ(m.first_year(), 1900.0);
  EXPECT_DOUBLE_EQ(m.last_epoch(), 2025.0);
  EXPECT_DOUBLE_EQ(m.last_year(), 2030.0);  // SV column "2025-30"
  EXPECT_TRUE(m.has_secular_variation());
  EXPECT_EQ(m.max_degree(), 13);
  for (std::size_t k = 0; k < m.epochs().size(); ++k) EXPECT_DOUBLE_EQ(m.epochs()[k], 1900.0 + 5.0 * k);
  // Values as printed in the table.
  EXPECT_DOUBLE_EQ(m.coefficients(1900.0).gnm(1, 0), -31543.0);
  EXPECT_DOUBLE_EQ(m.coefficients(2020.0).gnm(1, 0), -29403.41);  // DGRF 2020
  EXPECT_DOUBLE_EQ(m.coefficients(2025.0).gnm(1, 1), -1410.3);
  EXPECT_DOUBLE_EQ(m.coefficients(2025.0).hnm(1, 1), 4545.5);
  EXPECT_DOUBLE_EQ(m.coefficients(2025.0).hnm(13, 13), -0.5);
  EXPECT_DOUBLE_EQ(m.coefficients(1990.0).gnm(11, 0), 0.0);  // pre-2000 models stop at degree 10
  EXPECT_DOUBLE_EQ(m.coefficients(2025.0).hnm(3, 0), 0.0);
}

// GRO-2.2.3-R1: the file found by default_igrf_path() is the shipped table.
TEST(GroIgrfTable, DefaultPathFindsShippedTable) {
  const std::string p = sim::default_igrf_path();
  ASSERT_TRUE(std::filesystem::is_regular_file(p)) << p;
  const char* env = std::getenv("PIL_IGRF_COEFFS");
  if (env == nullptr || env[0] == '\0') {
    EXPECT_TRUE(std::filesystem::equivalent(p, table_path())) << p;
  }
  const sim::IgrfField f;  // default config loads it
  EXPECT_EQ(f.model().max_degree(), 13);
  EXPECT_EQ(f.config().degree, 8);  // GRO-2.2.3-R1: eighth order by default
}

// GRO-2.2.3-R1: an IGRF-13-style file (other epochs, SV label) loads; broken files are refused.
TEST(GroIgrfTable, ParsesOtherGenerationsAndRejectsBadFiles) {
  const std::string dir = ::testing::TempDir();
  const std::string good = dir + "/igrf_small.txt";
  {
    std::ofstream o(good);
    o << "# test\nc/s deg ord DGRF IGRF SV\ng/h n m 2015.0 2020.0 2020-25\n"
         "g  1  0 -29441.46 -29404.8     5.7\ng  1  1  -1501.77  -1450.9     7.4\nh  1  1   4795.99   4652.5   -25.9\n";
  }
  const sim::IgrfModel m(good);
  EXPECT_EQ(m.max_degree(), 1);
  EXPECT_DOUBLE_EQ(m.last_year(), 2025.0);
  EXPECT_NEAR(m.coefficients(2017.5).gnm(1, 0), 0.5 * (-29441.46 - 29404.8), 1e-9);
  EXPECT_NEAR(m.coefficients(2024.0).hnm(1, 1), 4652.5 - 4.0 * 25.9, 1e-9);
  EXPECT_THROW(m.coefficients(2025.5), std::out_of_range);
  EXPECT_THROW(m.coefficients(2014.9), std::out_of_range);

  auto write = [&](const std::string& name, const std::string& text) {
    const std::string p = dir + "/" + name;
    std::ofstream o(p);
    o << text;
    return p;
  };
  const std::string hdr = "g/h n m 2015.0 2020.0 2020-25\n";
  EXPECT_THROW(sim::IgrfModel("/nonexistent/igrf.txt"), std::runtime_error);
  EXPECT_THROW(sim::IgrfModel(write("b1.txt", hdr + "g  1  0 -29441.46 -29404.8\n")), std::runtime_error);  // short
  EXPECT_THROW(sim::IgrfModel(write("b2.txt", hdr + "g  1  0 -29441.46 x 5.7\n")), std::runtime_error);
  EXPECT_THROW(sim::IgrfModel(write("b3.txt", hdr + "g  1  0 1 2 3\ng  1  1 1 2 3\n")), std::runtime_error);  // no h11
  EXPECT_THROW(sim::IgrfModel(write("b4.txt", hdr + "h  1  0 1 2 3\n")), std::runtime_error);
  EXPECT_THROW(sim::IgrfModel(write("b5.txt", "g  1  0 1 2 3\n")), std::runtime_error);  // no header
  EXPECT_THROW(sim::IgrfModel(write("b6.txt", "g/h n m 2020.0 2015.0 2020-25\n")), std::runtime_error);
  EXPECT_THROW(sim::IgrfModel(write("b7.txt", "g/h n m 2015.0 2020.0 2015-20\n")), std::runtime_error);
}

// ----------------------------------------------------------------------------------------------- published values

// GRO-2.2.3-R1, GRO-2.1.1-R3: full degree 13 against the BGS IGRF-14 check values (10 points, 1900..2025,
// radius 6300..6900 km, geocentric). Source: ciaranbe/pyIGRF tests/tests_igrf14.py (values to 0.01 nT).
TEST(GroIgrfPublished, BgsIgrf14CheckValues) {
  struct Row {
    double year, colat_deg, lon_deg, r_km, x, y, z;
  };
  const Row rows[] = {
      {1900, 175, -150, 6300, -5072.93, 10620.34, -67233.55}, {1915, 155, -120, 6350, 14692.62, 12387.97, -59640.81},
      {1930, 135, -90, 6400, 23925.47, 10358.94, -30640.98},  {1945, 115, -60, 6450, 23642.86, -200.29, -7607.92},
      {1960, 95, -30, 6500, 23647.00, -9302.27, -3610.73},    {1975, 75, 0, 6550, 30050.59, -3367.82, 6332.69},
      {1990, 55, 30, 6600, 25224.81, 1058.25, 30965.61},      {2005, 35, 60, 6650, 14718.37, 2842.99, 46050.88},
      {2020, 15, 90, 6700, 3734.07, 1294.17, 50833.13},       {2025, 90, 45, 6900, 25587.26, -826.43, -7422.32},
  };
  double worst = 0.0;
  for (const Row& r : rows) {
    const Eigen::Vector3d b = model().field_ned_nT(r.year, r.r_km * 1e3, r.colat_deg * kDeg, r.lon_deg * kDeg, 13);
    const Eigen::Vector3d want(r.x, r.y, r.z);
    EXPECT_NEAR((b - want).cwiseAbs().maxCoeff(), 0.0, 1.0) << "year " << r.year << " got " << b.transpose();
    worst = std::max(worst, (b - want).cwiseAbs().maxCoeff());
    // The ECEF form is the same field.
    const Eigen::Vector3d p = ecef_from_spherical(r.r_km * 1e3, r.colat_deg * kDeg, r.lon_deg * kDeg);
    const Eigen::Vector3d be = model().field_ecef_nT(r.year, p, 13);
    EXPECT_NEAR((be - sim::ned_to_ecef(r.colat_deg * kDeg, r.lon_deg * kDeg) * want).norm(), 0.0, 1.0);
  }
  std::printf("[ IGRF     ] BGS IGRF-14 check values: worst component difference %.4f nT\n", worst);
}

// GRO-2.2.3-R1: degree 13 and 8 at interpolated (1991.26, 2012.7), exact-epoch and SV-extrapolated (2027.3)
// dates against the independent potential-gradient synthesis, at the surface and at 450 km.
TEST(GroIgrfPublished, MatchesIndependentPotentialGradient) {
  const RefTable t = read_ref_table();
  ASSERT_EQ(t.epochs.size(), 26u);
  const double years[] = {1991.26, 2012.7, 2020.0, 2027.3};
  const double pts[][2] = {{30.0, 10.0}, {62.0, -75.0}, {101.0, 140.0}, {150.0, -170.0}};  // colat, lon (deg)
  double worst = 0.0;
  for (double year : years) {
    for (const auto& q : pts) {
      for (double r : {kA, kA + 450e3}) {
        for (int degree : {8, 13}) {
          const Eigen::Vector3d p = ecef_from_spherical(r, q[0] * kDeg, q[1] * kDeg);
          const Eigen::Vector3d want = ref_field_ecef(t, p, degree, year);
          const Eigen::Vector3d got = model().field_ecef_nT(year, p, degree);
          EXPECT_NEAR((got - want).norm(), 0.0, 1e-3) << year << " " << q[0] << " " << q[1] << " N=" << degree;
          worst = std::max(worst, (got - want).norm());
        }
      }
    }
  }
  std::printf("[ IGRF     ] vs independent -grad V: worst |dB| %.2e nT\n", worst);
}

// ----------------------------------------------------------------------------------------------- structure

// GRO-2.2.3-R1: degree 1 is the centred dipole m = a^3 (g11, h11, g10) of the published 2025.0 coefficients,
// B = (3 (m . r^) r^ - m) / r^3; it also equals the HESSI DipoleField configured with the same numbers.
TEST(GroIgrfStructure, DegreeOneIsClosedFormDipole) {
  const double g10 = -29350.0, g11 = -1410.3, h11 = 4545.5;  // IGRF-14 2025.0 (table)
  const Eigen::Vector3d mvec = kA * kA * kA * Eigen::Vector3d(g11, h11, g10);
  sim::DipoleFieldConfig dcfg;
  dcfg.g10_nT = g10;
  dcfg.g11_nT = g11;
  dcfg.h11_nT = h11;
  const sim::DipoleField dip(dcfg);
  for (double colat : {0.0, 20.0, 90.0, 133.0, 180.0}) {
    for (double lon : {-120.0, 0.0, 75.0}) {
      for (double r : {kA, kA + 450e3, 3.0 * kA}) {
        const Eigen::Vector3d p = ecef_from_spherical(r, colat * kDeg, lon * kDeg);
        const Eigen::Vector3d rh = p / r;
        const Eigen::Vector3d want = (3.0 * mvec.dot(rh) * rh - mvec) / (r * r * r);
        const Eigen::Vector3d got = model().field_ecef_nT(2025.0, p, 1);
        EXPECT_NEAR((got - want).norm(), 0.0, 1e-9 * want.norm()) << colat << " " << lon << " " << r;
        EXPECT_NEAR((1e-9 * got - dip.B_ecef(p)).norm(), 0.0, 1e-9 * 1e-9 * want.norm());
      }
    }
  }
  // Equator, Greenwich, surface, by hand: r^ = X, m.r^ = a^3 g11, so
  // B = 3 g11 X - (g11, h11, g10) = (2 g11, -h11, -g10).
  const Eigen::Vector3d b = model().field_ecef_nT(2025.0, Eigen::Vector3d(kA, 0, 0), 1);
  EXPECT_NEAR((b - Eigen::Vector3d(2 * g11, -h11, -g10)).norm(), 0.0, 1e-9);
}

// GRO-2.2.3-R1: truncation at degree 8 (the seed's choice) vs 13. Mean square of B13 - B8 over a sphere equals
// the Lowes-Mauersberger sum over n = 9..13 of (n+1) (a/r)^(2n+4) sum_m (g^2 + h^2); the quadrature
// (20 Gauss-Legendre colatitudes x 64 longitudes) is exact for these degrees. Reports RMS and max.
TEST(GroIgrfStructure, TruncationEightVsThirteenMatchesLowesSpectrum) {
  const double year = 2025.0;
  const sim::IgrfCoefficients c = model().coefficients(year);
  std::vector<double> x, w;
  gauss_legendre(20, x, w);
  const int nlon = 64;
  for (double r : {kA, kA + 450e3}) {
    double lowes = 0.0;
    for (int n = 9; n <= 13; ++n) {
      double s = 0.0;
      for (int m = 0; m <= n; ++m) s += c.gnm(n, m) * c.gnm(n, m) + c.hnm(n, m) * c.hnm(n, m);
      lowes += (n + 1) * std::pow(kA / r, 2 * n + 4) * s;
    }
    double ms = 0.0, mx = 0.0;
    for (std::size_t i = 0; i < x.size(); ++i) {
      const double colat = std::acos(x[i]);
      for (int j = 0; j < nlon; ++j) {
        const double lon = 2.0 * kPi * j / nlon;
        const Eigen::Vector3d d =
            sim::igrf_field_ned_nT(c, r, colat, lon, 13) - sim::igrf_field_ned_nT(c, r, colat, lon, 8);
        ms += 0.5 * w[i] / nlon * d.squaredNorm();
        mx = std::max(mx, d.norm());
      }
    }
    EXPECT_NEAR(ms, lowes, 1e-8 * lowes) << "r = " << r;
    EXPECT_GT(mx, 0.0);
    std::printf("[ IGRF     ] 2025, r = a + %.0f km: |B13 - B8| RMS %.2f nT (Lowes %.2f), max on grid %.2f nT\n",
                (r - kA) / 1e3, std::sqrt(ms), std::sqrt(lowes), mx);
  }
}

// GRO-2.2.3-R1: at the poles (sin theta = 0) the field is finite and equals the limit from nearby points;
// in ECEF it does not depend on the longitude given for the pole.
TEST(GroIgrfStructure, PolesAreFiniteAndContinuous) {
  const sim::IgrfCoefficients c = model().coefficients(2025.0);
  for (double colat0 : {0.0, kPi}) {
    for (int degree : {1, 8, 13}) {
      for (double lon : {0.0, 1.0, -2.5}) {
        const Eigen::Vector3d b0 = sim::igrf_field_ned_nT(c, kA + 450e3, colat0, lon, degree);
        ASSERT_TRUE(b0.allFinite());
        const double eps = 1e-7;
        const Eigen::Vector3d b1 =
            sim::igrf_field_ned_nT(c, kA + 450e3, colat0 == 0.0 ? eps : kPi - eps, lon, degree);
        EXPECT_NEAR((b0 - b1).norm(), 0.0, 0.05) << colat0 << " " << lon << " N=" << degree;
        const Eigen::Vector3d e0 = sim::ned_to_ecef(colat0, lon) * b0;
        const Eigen::Vector3d e_ref =
            sim::ned_to_ecef(colat0, 0.0) * sim::igrf_field_ned_nT(c, kA + 450e3, colat0, 0.0, degree);
        EXPECT_NEAR((e0 - e_ref).norm(), 0.0, 1e-9 * e0.norm());
      }
    }
    // ECEF entry point exactly on the axis, and a point 1 mm off it.
    const double z = (colat0 == 0.0 ? 1.0 : -1.0) * (kA + 450e3);
    const Eigen::Vector3d on = model().field_ecef_nT(2025.0, Eigen::Vector3d(0, 0, z), 13);
    const Eigen::Vector3d off = model().field_ecef_nT(2025.0, Eigen::Vector3d(1e-3, -1e-3, z), 13);
    ASSERT_TRUE(on.allFinite());
    EXPECT_NEAR((on - off).norm(), 0.0, 1e-3);
    EXPECT_GT(on.norm(), 30000.0);  // polar field at 450 km is strong (dipole alone: 2 x 29 700 x 0.816 ~ 48 000)
  }
}

// GRO-2.2.3-R1: |B| at 450 km altitude (r = a + 450 km) on a 5 deg grid stays within [18 000, 55 000] nT for
// degrees 8 and 13 in 1991.26 and 2025.0. Bound: surface extremes ~22 000 nT (South Atlantic anomaly) and
// ~67 000 nT (south magnetic pole region) times (a / (a + 450 km))^3 = 0.816 (higher degrees fall off faster).
// Note: the brief's 50 000 nT upper bound is exceeded (~53 600 nT south of Australia); see the report.
TEST(GroIgrfStructure, MagnitudeAt450kmWithinBounds) {
  double lo = 1e9, hi = 0.0;
  for (double year : {1991.26, 2025.0}) {
    const sim::IgrfCoefficients c = model().coefficients(year);
    for (int degree : {8, 13}) {
      for (int i = 0; i <= 36; ++i) {
        for (int j = 0; j < 72; ++j) {
          const double f = sim::igrf_field_ned_nT(c, kA + 450e3, i * 5.0 * kDeg, j * 5.0 * kDeg, degree).norm();
          lo = std::min(lo, f);
          hi = std::max(hi, f);
          ASSERT_GT(f, 18000.0) << year << " " << i << " " << j;
          ASSERT_LT(f, 55000.0) << year << " " << i << " " << j;
        }
      }
    }
  }
  std::printf("[ IGRF     ] |B| at 450 km, 5 deg grid, 1991.26 and 2025, N = 8 and 13: %.0f .. %.0f nT\n", lo, hi);
}

// ----------------------------------------------------------------------------------------------- time

// GRO-2.2.3-R1: coefficients, and so the field, are linear in time between epochs and along the SV after 2025.
TEST(GroIgrfTime, LinearInterpolationAndSecularVariation) {
  const auto& m = model();
  // Hand calculation on the table's g10: 2022.5 -> mean of -29403.41 and -29350.0; 2027.5 -> -29350.0 + 2.5*12.6.
  EXPECT_NEAR(m.coefficients(2022.5).gnm(1, 0), -29376.705, 1e-9);
  EXPECT_NEAR(m.coefficients(2027.5).gnm(1, 0), -29318.5, 1e-9);
  EXPECT_NEAR(m.coefficients(2030.0).hnm(1, 1), 4545.5 - 5.0 * 21.5, 1e-9);
  const Eigen::Vector3d p = ecef_from_spherical(kA + 450e3, 58.0 * kDeg, -33.0 * kDeg);
  const std::pair<double, double> spans[] = {
      {2010.0, 2015.0}, {1990.0, 1995.0}, {1900.0, 1905.0}, {2025.0, 2030.0}};
  for (const auto& [y0, y1] : spans) {
    const Eigen::Vector3d mid = m.field_ecef_nT(0.5 * (y0 + y1), p, 13);
    const Eigen::Vector3d mean = 0.5 * (m.field_ecef_nT(y0, p, 13) + m.field_ecef_nT(y1, p, 13));
    EXPECT_NEAR((mid - mean).norm(), 0.0, 1e-8) << y0;
    EXPECT_GT((m.field_ecef_nT(y1, p, 13) - m.field_ecef_nT(y0, p, 13)).norm(), 10.0);  // it does change
  }
  // Continuous at an epoch (both sides) and where the SV branch takes over.
  for (double e : {2000.0, 2025.0}) {
    EXPECT_NEAR((m.field_ecef_nT(e - 1e-9, p, 13) - m.field_ecef_nT(e + 1e-9, p, 13)).norm(), 0.0, 1e-5);
  }
  EXPECT_THROW(m.coefficients(1899.9), std::out_of_range);
  EXPECT_THROW(m.coefficients(2030.1), std::out_of_range);
  EXPECT_NO_THROW(m.coefficients(2030.0));
}

// GRO-2.2.3-R1: decimal year from a Julian date (hand calculation: JD(2000-01-01 0h) = 2451544.5, 2024 is a
// leap year, 1991-04-05 is day 95 of 365).
TEST(GroIgrfTime, DecimalYearFromJulianDate) {
  EXPECT_NEAR(sim::decimal_year_from_jd(2451544.5), 2000.0, 1e-12);
  EXPECT_NEAR(sim::decimal_year_from_jd(2460676.5), 2025.0, 1e-12);
  EXPECT_NEAR(sim::decimal_year_from_jd(2460310.5 + 183.0), 2024.5, 1e-12);
  EXPECT_NEAR(sim::decimal_year_from_jd(2448257.5 + 94.0), 1991.0 + 94.0 / 365.0, 1e-12);
  EXPECT_NEAR(sim::decimal_year_from_jd(2460676.5 - 0.25), 2024.0 + 365.75 / 366.0, 1e-12);
}

// ----------------------------------------------------------------------------------------------- GCI, GMST

// GRO-2.1.1-R3: GMST (IAU 1982) against published examples.
TEST(GroIgrfFrames, GmstPublishedExamples) {
  auto hms = [](double h, double m, double s) { return (h + m / 60.0 + s / 3600.0) * 15.0 * kDeg; };
  const double tol = 1e-3 / 86400.0 * 2.0 * kPi;  // 1 ms of sidereal time
  // Meeus Example 12.a: 1987 April 10, 0h UT (JD 2446895.5): 13h10m46.3668s.
  EXPECT_NEAR(sim::gmst_iau1982_rad(2446895.5), hms(13, 10, 46.3668), tol);
  // Meeus Example 12.b: 1987 April 10, 19h21m00s UT (JD 2446896.30625): 8h34m57.0896s.
  EXPECT_NEAR(sim::gmst_iau1982_rad(2446896.30625), hms(8, 34, 57.0896), tol);
  // Vallado Example 3-5: 1992 August 20, 12:14 UT1: 152.578787810 deg.
  EXPECT_NEAR(sim::gmst_iau1982_rad(2448854.5 + (12.0 + 14.0 / 60.0) / 24.0), 152.578787810 * kDeg, tol);
  const double g = sim::gmst_iau1982_rad(2451545.0 + 1234.567);
  EXPECT_GE(g, 0.0);
  EXPECT_LT(g, 2.0 * kPi);
}

// GRO-2.1.1-R3, GRO-2.1.1-R10: GCI -> ECEF is R3(GMST): the vernal equinox sits at east longitude -GMST.
TEST(GroIgrfFrames, GciToEcefRotation) {
  const Eigen::Matrix3d m = sim::gci_to_ecef(90.0 * kDeg);
  EXPECT_NEAR((m * Eigen::Vector3d::UnitX() - Eigen::Vector3d(0, -1, 0)).norm(), 0.0, 1e-15);
  EXPECT_NEAR((m * Eigen::Vector3d::UnitY() - Eigen::Vector3d(1, 0, 0)).norm(), 0.0, 1e-15);
  EXPECT_NEAR((m * Eigen::Vector3d::UnitZ() - Eigen::Vector3d::UnitZ()).norm(), 0.0, 1e-15);
  EXPECT_NEAR(m.determinant(), 1.0, 1e-15);
  // A GCI direction at right ascension = GMST lies on the Greenwich meridian.
  const double g = 0.7;
  const Eigen::Vector3d d(std::cos(g) * std::cos(0.3), std::sin(g) * std::cos(0.3), std::sin(0.3));
  const Eigen::Vector3d e = sim::gci_to_ecef(g) * d;
  EXPECT_NEAR(e.y(), 0.0, 1e-15);
  EXPECT_GT(e.x(), 0.0);
}

// GRO-2.2.3-R1, GRO-2.1.2-R2, GRO-2.1.1-R9: IgrfField gives B in GCI, tesla; rotates with the Earth; user
// degree and constant (GCI) bias are applied; the decimal year advances with t.
TEST(GroIgrfFrames, FieldInGciTeslaWithBiasAndDegree) {
  sim::IgrfFieldConfig cfg;
  cfg.coefficient_path = table_path();
  cfg.year0 = 2025.0;
  cfg.gmst0_rad = 40.0 * kDeg;
  sim::IgrfField f(cfg);
  EXPECT_DOUBLE_EQ(f.year(365.25 * 86400.0), 2026.0);
  // A point fixed on the Earth, seen from GCI at two times.
  const Eigen::Vector3d p_ecef = ecef_from_spherical(kA + 450e3, 70.0 * kDeg, 15.0 * kDeg);
  for (double t : {0.0, 3000.0}) {
    const double th = 40.0 * kDeg + sim::kEarthRotationRate * t;
    const Eigen::Matrix3d rz_ecef_to_gci = Eigen::AngleAxisd(th, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    const Eigen::Vector3d p_gci = rz_ecef_to_gci * p_ecef;
    const Eigen::Vector3d want_T = 1e-9 * (rz_ecef_to_gci * model().field_ecef_nT(f.year(t), p_ecef, 8));
    EXPECT_NEAR((f.B_gci(p_gci, t) - want_T).norm(), 0.0, 1e-15) << t;
    EXPECT_NEAR((f.B_ecef(p_ecef, t) - 1e-9 * model().field_ecef_nT(f.year(t), p_ecef, 8)).norm(), 0.0, 1e-18);
  }
  // Over the geographic north pole the Z component is the same in both frames.
  const Eigen::Vector3d pole(0, 0, kA + 450e3);
  EXPECT_NEAR(f.B_gci(pole, 100.0).z(), f.B_ecef(pole, 100.0).z(), 1e-18);
  // Degree is user-selectable; bias adds in GCI.
  const Eigen::Vector3d p = ecef_from_spherical(kA + 450e3, 100.0 * kDeg, 200.0 * kDeg);
  const Eigen::Vector3d b8 = f.B_gci(p, 0.0);
  f.set_degree(13);
  const Eigen::Vector3d b13 = f.B_gci(p, 0.0);
  EXPECT_GT((b13 - b8).norm(), 1e-12);
  EXPECT_LT((b13 - b8).norm(), 1e-6);
  f.set_bias_gci_nT(Eigen::Vector3d(100.0, -200.0, 300.0));
  EXPECT_NEAR((f.B_gci(p, 0.0) - b13 - Eigen::Vector3d(1e-7, -2e-7, 3e-7)).norm(), 0.0, 1e-18);
  EXPECT_THROW(f.set_degree(0), std::invalid_argument);
  EXPECT_THROW(f.set_degree(14), std::invalid_argument);
  cfg.degree = 14;
  EXPECT_THROW(sim::IgrfField{cfg}, std::invalid_argument);
  cfg.degree = 8;
  cfg.year0 = 1850.0;
  EXPECT_THROW(sim::IgrfField{cfg}, std::invalid_argument);
}

// ----------------------------------------------------------------------------------------------- Eq 2-38

// GRO-2.2.5.4-R1, GRO-2.1.1-R2: T = m x [A] B (digest verification idea 10).
TEST(GroIgrfTorque, ResidualDipoleEq238) {
  const Eigen::Vector3d m(0, 0, 20);  // A m^2, body
  const Eigen::Vector3d t =
      sim::gro_residual_dipole_torque(m, Eigen::Matrix3d::Identity(), Eigen::Vector3d(3e-5, 0, 0));
  EXPECT_NEAR((t - Eigen::Vector3d(0, 6e-4, 0)).norm(), 0.0, 1e-18);
  // Same body geometry with a rotated attitude: [A] maps GCI +Y onto body +X (rotation -90 deg about Z).
  const Eigen::Matrix3d a = Eigen::AngleAxisd(-kPi / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  ASSERT_NEAR((a * Eigen::Vector3d::UnitY() - Eigen::Vector3d::UnitX()).norm(), 0.0, 1e-15);
  const Eigen::Vector3d t2 = sim::gro_residual_dipole_torque(m, a, Eigen::Vector3d(0, 3e-5, 0));
  EXPECT_NEAR((t2 - Eigen::Vector3d(0, 6e-4, 0)).norm(), 0.0, 1e-18);
}

}  // namespace
