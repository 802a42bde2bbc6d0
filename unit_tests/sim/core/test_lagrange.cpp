// Unit tests: GRO profile interpolation (seed 000 Sec 4.2.2), sim/core/lagrange. Suite GroAmbLagrange.
// Expected values come from closed-form solutions, physical invariants, the seed's rational coefficients, operator
// series computed here independently, or hand calculation - never from the code under test.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <cstdio>
#include <vector>

#include "core/lagrange.hpp"

namespace {

using Eigen::VectorXd;

// ================================================================================================= Lagrange

// GRO-4.2.2-R3, GRO-4.1.1-R2 (V-INTERP-1): (4-48) reproduces the Lagrange quartic; at the nodes P = f; the
// general (non-uniform) construction gives the same A_i on the uniform nodes.
TEST(GroAmbLagrange, UniformCoefficientsAreLagrange) {
  sim::Vector5d f;
  f << 0.3, -1.2, 2.5, 0.7, -0.4;
  const sim::Vector5d a = sim::lagrange5_uniform_coefficients(f);
  sim::Vector5d s;
  s << -2, -1, 0, 1, 2;
  for (int j = 0; j < 5; ++j) {
    EXPECT_NEAR(sim::lagrange5_horner(a, s[j]), f[j], 1e-14);
  }
  EXPECT_LT((sim::lagrange5_power_coefficients(s, f) - a).norm(), 1e-14);
  // Product form (4-44) at an off-node point.
  const double ts = 0.37;
  double p = 0.0;
  for (int i = 0; i < 5; ++i) {
    double l = 1.0;
    for (int j = 0; j < 5; ++j) {
      if (j != i) {
        l *= (ts - s[j]) / (s[i] - s[j]);
      }
    }
    p += l * f[i];
  }
  EXPECT_NEAR(sim::lagrange5_horner(a, ts), p, 1e-15);
}

// GRO-4.2.2-R1, GRO-4.2.2-R3 (V-INTERP-1, V-INTERP-2): exact for polynomials of degree <= 4 on a uniform 120-s grid
// at epoch times ~1e9 s and on a non-uniform grid; scalar and vector series.
TEST(GroAmbLagrange, ExactForQuarticsUniformAndNonUniform) {
  const double t0 = 1.0e9;
  auto poly = [t0](double t, int deg) {
    const double x = (t - t0) / 1000.0;  // O(1) argument
    double v = 0.0;
    const double c[5] = {0.5, -1.0, 0.75, 0.2, -0.05};
    for (int k = deg; k >= 0; --k) {
      v = v * x + c[k];
    }
    return v;
  };
  std::vector<double> tu, tn;
  for (int i = 0; i < 40; ++i) {
    tu.push_back(t0 + 120.0 * i);
    tn.push_back(t0 + 120.0 * i + 37.0 * std::sin(1.7 * i));  // jittered grid, still increasing
  }
  for (const auto* grid : {&tu, &tn}) {
    for (int deg = 0; deg <= 4; ++deg) {
      std::vector<double> fv;
      std::vector<VectorXd> vv;
      for (double t : *grid) {
        fv.push_back(poly(t, deg));
        VectorXd v(3);
        v << poly(t, deg), 2.0 * poly(t, deg), -poly(t, deg) + 1.0;
        vv.push_back(v);
      }
      sim::Lagrange5Interpolator scalar(*grid, fv);
      sim::Lagrange5Interpolator vec(*grid, vv);
      for (double t = grid->front(); t <= grid->back(); t += 17.3) {
        const double e = poly(t, deg);
        EXPECT_NEAR(scalar.scalar_at(t), e, 1e-13) << "deg " << deg << " t " << t - t0;
        const VectorXd v = vec.at(t);
        EXPECT_NEAR(v[1], 2.0 * e, 2e-13);
        EXPECT_NEAR(v[2], -e + 1.0, 1e-13);
      }
      EXPECT_EQ(scalar.window_uniform(), grid == &tu);
    }
  }
}

// GRO-4.2.2-R1, GRO-4.2.2-R3: sin(t) on a 0.05 spacing: the error equals the remainder f^(5)(xi)/5! prod(t - t_j)
// with |f^(5)| <= 1 (bound), and matches cos(xbar)/120 prod(t - t_j) (xbar = mean of the nodes and t) to a few %.
TEST(GroAmbLagrange, SineErrorMatchesRemainderTerm) {
  const double dt = 0.05;
  std::vector<double> t, f;
  for (int i = 0; i <= 200; ++i) {
    t.push_back(i * dt);
    f.push_back(std::sin(i * dt));
  }
  sim::Lagrange5Interpolator in(t, f);
  int checked = 0;
  for (double x = 0.0137; x < 10.0; x += 0.0731) {
    const double err = std::sin(x) - in.scalar_at(x);  // remainder f - P
    const std::size_t j0 = in.window_first();
    double w = 1.0;
    double mean = x;
    for (std::size_t j = j0; j < j0 + 5; ++j) {
      w *= x - t[j];
      mean += t[j];
    }
    mean /= 6.0;
    EXPECT_LE(std::abs(err), std::abs(w) / 120.0 * (1.0 + 1e-6) + 1e-16) << x;
    if (std::abs(std::cos(mean)) > 0.3 && std::abs(w) > 1e-9) {
      EXPECT_NEAR(err / (std::cos(mean) * w / 120.0), 1.0, 0.03) << x;
      ++checked;
    }
    EXPECT_GE(in.last_scaled_time(), -2.0);
    EXPECT_LE(in.last_scaled_time(), 2.0);
  }
  EXPECT_GT(checked, 80);
}

// GRO-4.2.2-R1: the window is centred on the grid point at or before t (0 <= t_s < 1) in the interior and shifted
// inward at the data ends; the interpolant is continuous where the window moves; coefficients are recomputed only
// on window changes.
TEST(GroAmbLagrange, WindowChoiceAndContinuity) {
  std::vector<double> t, f;
  for (int i = 0; i < 12; ++i) {
    t.push_back(1000.0 + 120.0 * i);
    f.push_back(std::exp(0.3 * i) * std::cos(0.9 * i));  // not a quartic
  }
  sim::Lagrange5Interpolator in(t, f);
  in.scalar_at(1000.0 + 120.0 * 5 + 60.0);
  EXPECT_EQ(in.window_first(), 3u);
  EXPECT_NEAR(in.last_scaled_time(), 0.5, 1e-15);
  const std::uint64_t updates = in.grid_updates();
  in.scalar_at(1000.0 + 120.0 * 5 + 100.0);  // same interval: no recomputation
  EXPECT_EQ(in.grid_updates(), updates);
  in.scalar_at(1000.0 + 10.0);  // first interval: window at the start, t_s near -2
  EXPECT_EQ(in.window_first(), 0u);
  EXPECT_LT(in.last_scaled_time(), -1.9);
  EXPECT_EQ(in.scalar_at(t.back()), f.back());  // end point, t_s = 2
  EXPECT_EQ(in.window_first(), 7u);
  // Continuity at a window change (grid point 6): both sides converge to f6.
  const double left = in.scalar_at(t[6] - 1e-9);
  const double right = in.scalar_at(t[6]);
  EXPECT_NEAR(left, f[6], 1e-9 * std::abs(f[6]) + 1e-9);
  EXPECT_EQ(right, f[6]);
  // Appending data moves the end window.
  VectorXd v(1);
  v[0] = 3.0;
  in.append(t.back() + 120.0, v);
  EXPECT_NO_THROW(in.scalar_at(t.back() + 60.0));
  EXPECT_THROW(in.append(t.back(), v), std::invalid_argument);
}

// GRO-4.2.2-R2 (V-INTERP-3): a request outside the data sets the error flag and throws (terminates the run).
TEST(GroAmbLagrange, OutOfRangeSetsErrorFlag) {
  std::vector<double> t = {0, 120, 240, 360, 480, 600};
  std::vector<double> f = {1, 2, 3, 4, 5, 6};
  sim::Lagrange5Interpolator in(t, f);
  EXPECT_FALSE(in.error_flag());
  EXPECT_NO_THROW(in.scalar_at(0.0));
  EXPECT_NO_THROW(in.scalar_at(600.0));
  EXPECT_THROW(in.scalar_at(600.001), sim::ProfileRangeError);
  EXPECT_TRUE(in.error_flag());
  in.clear_error_flag();
  EXPECT_THROW(in.scalar_at(-1.0), std::out_of_range);
  EXPECT_TRUE(in.error_flag());
  EXPECT_THROW(sim::Lagrange5Interpolator({0, 1, 2, 3}, std::vector<double>{1, 2, 3, 4}), std::invalid_argument);
  EXPECT_THROW(sim::Lagrange5Interpolator({0, 1, 1, 3, 4}, std::vector<double>{1, 2, 3, 4, 5}), std::invalid_argument);
}

// GRO-4.2.2-R3 (V-INTERP-2): at t ~ 1e9 s with dt = 120 s the scaled evaluation agrees with a long-double product
// form to ~1e-15; unit-vector series are renormalised.
TEST(GroAmbLagrange, EpochTimesKeepPrecision) {
  const double t0 = 1.2e9;
  std::vector<double> t;
  std::vector<VectorXd> v;
  for (int i = 0; i < 10; ++i) {
    t.push_back(t0 + 120.0 * i);
    const double a = 0.01 * i;
    VectorXd u(3);
    u << std::cos(a), std::sin(a), 0.1;
    v.push_back(u.normalized());
  }
  sim::Lagrange5Interpolator in(t, v);
  for (double off : {131.7, 487.25, 599.999}) {
    const double tq = t0 + off;
    const VectorXd got = in.at(tq);
    const std::size_t j0 = in.window_first();
    for (int c = 0; c < 3; ++c) {
      long double p = 0.0L;
      for (std::size_t i = j0; i < j0 + 5; ++i) {
        long double l = 1.0L;
        for (std::size_t j = j0; j < j0 + 5; ++j) {
          if (j != i) {
            l *= (static_cast<long double>(tq) - t[j]) / (static_cast<long double>(t[i]) - t[j]);
          }
        }
        p += l * v[i][c];
      }
      EXPECT_NEAR(got[c], static_cast<double>(p), 2e-15) << off << " " << c;
    }
    EXPECT_NEAR(in.unit_vector_at(tq).norm(), 1.0, 1e-15);
  }
}

}  // namespace
