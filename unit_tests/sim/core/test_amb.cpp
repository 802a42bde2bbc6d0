// Unit tests: GRO truth model integrator (AMB PECE, seed 000 Sec 4.2.1), sim/core/amb. Suite GroAmbIntegrator
// (its EOM checks on the GRO gyrostat are in sim/gro/test_gro_dynamics.cpp).
// Expected values come from closed-form solutions, physical invariants, the seed's rational coefficients, operator
// series computed here independently, or hand calculation - never from the code under test.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <cstdio>
#include <vector>

#include "core/amb.hpp"
#include "core/attitude.hpp"
#include "gro/gro_dynamics.hpp"
#include "sim/core/attitude_testutil.hpp"

namespace {

using sim::AmbConfig;
using sim::AmbIntegrator;
using sim::GroAttitudeState;
using sim::GroDynamics;
using Eigen::Matrix3d;
using Eigen::Quaterniond;
using Eigen::Vector3d;
using Eigen::Vector4d;
using Eigen::VectorXd;

using attitude_testutil::att_err;

// ------------------------------------------------------------------------------------- operator series helpers
// Truncated power series in the backward-difference operator (coefficients of grad^0..grad^(N-1)).
constexpr int kN = 8;
using Series = std::vector<double>;

Series mul(const Series& a, const Series& b) {
  Series c(kN, 0.0);
  for (int i = 0; i < kN; ++i) {
    for (int j = 0; i + j < kN; ++j) {
      c[i + j] += a[i] * b[j];
    }
  }
  return c;
}

// (1 - x)^p = sum_k binom(p, k) (-x)^k
Series one_minus_pow(double p) {
  Series s(kN, 0.0);
  double b = 1.0;
  for (int k = 0; k < kN; ++k) {
    s[k] = b * ((k % 2) ? -1.0 : 1.0);
    b *= (p - k) / (k + 1);
  }
  return s;
}

// a / b for b[0] != 0
Series div(const Series& a, const Series& b) {
  Series q(kN, 0.0);
  for (int k = 0; k < kN; ++k) {
    double r = a[k];
    for (int j = 1; j <= k; ++j) {
      r -= b[j] * q[k - j];
    }
    q[k] = r / b[0];
  }
  return q;
}

// -ln(1 - x)/x = sum_k x^k/(k+1)
Series neg_log_over_x() {
  Series s(kN, 0.0);
  for (int k = 0; k < kN; ++k) {
    s[k] = 1.0 / (k + 1);
  }
  return s;
}

// ------------------------------------------------------------------------------------------------- problems
sim::OdeFunction oscillator() {  // x' = v, v' = -x: x = sin t, v = cos t from (0, 1)
  return [](double, const VectorXd& y) {
    VectorXd d(2);
    d << y[1], -y[0];
    return d;
  };
}

VectorXd vec2(double a, double b) {
  VectorXd v(2);
  v << a, b;
  return v;
}

AmbConfig fixed_config(int k, double frame = 1.0) {
  AmbConfig c;
  c.frame_s = frame;
  c.k_initial = k;
  c.variable_step = false;
  c.startup_substeps = 8;
  return c;
}

// ===================================================================================================== AMB

// GRO-4.2.1.1-R1, GRO-4.2.1.1-R3 (V-INT-1): the predictor is the series (E-1)/hD = -grad/((1-grad) ln(1-grad))
// truncated after grad^4 (4-13, 4-14), the corrector grad/hD (4-16d, 4-17); the ordinate forms sum to 720/720.
TEST(GroAmbIntegrator, CoefficientsAreTheOperatorSeries) {
  // (E - 1)/hD = [(1-x)^-1 - 1] / (-ln(1-x)) = [x/(1-x)] / [x * (-ln(1-x)/x)] = (1/(1-x)) / (-ln(1-x)/x)
  const Series ab = div(one_minus_pow(-1.0), neg_log_over_x());
  for (int k = 0; k < 5; ++k) {
    EXPECT_NEAR(AmbIntegrator::kAb[k], ab[k], 1e-15) << k;
  }
  EXPECT_NEAR(ab[5], 95.0 / 288.0, 1e-15);  // AB error constant used in the Milne estimate
  // Corrector: grad/hD = 1 / (-ln(1-x)/x): 1, -1/2, -1/12, -1/24, -19/720, -3/160
  Series one(kN, 0.0);
  one[0] = 1.0;
  const Series am = div(one, neg_log_over_x());
  EXPECT_NEAR(am[4], -19.0 / 720.0, 1e-15);
  EXPECT_NEAR(am[5], -3.0 / 160.0, 1e-15);
  EXPECT_DOUBLE_EQ(AmbIntegrator::kMilne, (3.0 / 160.0) / (95.0 / 288.0 + 3.0 / 160.0));
  // (4-5) first form: y_n + h/720 (469 + 109 grad + 49 grad^2 + 19 grad^3) y'_n + 251/720 h y'_{n+1} equals the
  // second form y_p + 251/720 h (y'_{n+1} - sum grad^i y'_n): coefficient of grad^k y'_n in the second form is
  // AB_k - 251/720, which must be (469, 109, 49, 19, 0)/720.
  const double first[5] = {469.0, 109.0, 49.0, 19.0, 0.0};
  for (int k = 0; k < 5; ++k) {
    EXPECT_NEAR((AmbIntegrator::kAb[k] - AmbIntegrator::kAmLast) * 720.0, first[k], 1e-12) << k;
  }
  // Ordinate forms (digest 2.2, 2.4) sum to 720.
  EXPECT_EQ(1901 - 2774 + 2616 - 1274 + 251, 720);
  EXPECT_EQ(251 + 646 - 264 + 106 - 19, 720);
}

// GRO-4.2.1.3-R1, GRO-4.2.1.5-R5 (V-INT-5): (4-27)/(4-28) are [1-(1-grad)^p]^m truncated at grad^4, and inverse.
TEST(GroAmbIntegrator, HalvingAndDoublingMatricesFromSeries) {
  for (double p : {0.5, 2.0}) {
    Series g = one_minus_pow(p);  // 1 - (1-x)^p
    for (double& c : g) {
      c = -c;
    }
    g[0] += 1.0;
    Eigen::Matrix4d expect = Eigen::Matrix4d::Zero();
    Series gm(kN, 0.0);
    gm[0] = 1.0;
    for (int m = 1; m <= 4; ++m) {
      gm = mul(gm, g);
      for (int j = 1; j <= 4; ++j) {
        expect(m - 1, j - 1) = gm[j];
      }
    }
    const Eigen::Matrix4d got = p < 1.0 ? AmbIntegrator::halving_matrix() : AmbIntegrator::doubling_matrix();
    EXPECT_LT((got - expect).cwiseAbs().maxCoeff(), 1e-14) << "p = " << p;
  }
  EXPECT_EQ(AmbIntegrator::doubling_matrix() * AmbIntegrator::halving_matrix(), Eigen::Matrix4d::Identity());
  EXPECT_EQ(AmbIntegrator::halving_matrix() * AmbIntegrator::doubling_matrix(), Eigen::Matrix4d::Identity());
}

// GRO-4.2.1.4-R1 (V-INT-6): (4-26) c_k(p) are the series [(1-grad)^-p - 1]/(-ln(1-grad)); c_k(1) = AB, c_k(0) = 0.
TEST(GroAmbIntegrator, PartialStepCoefficientsFromSeries) {
  for (double p : {0.0, 0.13, 0.37, 0.5, 0.81, 1.0}) {
    Series num = one_minus_pow(-p);  // (1-x)^-p - 1, divided by x: shift
    num[0] -= 1.0;
    Series num_over_x(kN, 0.0);
    for (int k = 0; k + 1 < kN; ++k) {
      num_over_x[k] = num[k + 1];
    }
    const Series c = div(num_over_x, neg_log_over_x());
    const auto got = AmbIntegrator::partial_step_coefficients(p);
    for (int k = 0; k < 5; ++k) {
      EXPECT_NEAR(got[k], c[k], 1e-14) << "p = " << p << " k = " << k;
    }
  }
  const auto c1 = AmbIntegrator::partial_step_coefficients(1.0);
  for (int k = 0; k < 5; ++k) {
    EXPECT_DOUBLE_EQ(c1[k], AmbIntegrator::kAb[k]);
  }
  EXPECT_EQ(AmbIntegrator::partial_step_coefficients(0.0).norm(), 0.0);
}

// GRO-4.2.1.1-R1..R4, GRO-4.1.1-R6 (V-INT-4): fifth order. Fixed step on the harmonic oscillator over 10 s; the
// global error ratio on halving h must be near 2^5 = 32.
TEST(GroAmbIntegrator, FifthOrderOnHarmonicOscillator) {
  std::vector<double> errs;
  for (int k = 3; k <= 6; ++k) {  // h = 1/8 .. 1/64
    AmbIntegrator amb(oscillator(), fixed_config(k));
    amb.restart(0.0, vec2(0.0, 1.0));
    for (int f = 0; f < 10; ++f) {
      amb.advance_frame();
    }
    ASSERT_EQ(amb.t(), 10.0);
    EXPECT_EQ(amb.counters().steps, 10u << k);  // 2^K steps per frame
    EXPECT_EQ(amb.counters().halvings + amb.counters().doublings, 0u);
    errs.push_back(std::hypot(amb.y()[0] - std::sin(10.0), amb.y()[1] - std::cos(10.0)));
  }
  for (std::size_t i = 0; i + 1 < errs.size(); ++i) {
    const double ratio = errs[i] / errs[i + 1];
    std::printf("[GroAmb] order: h = 1/%d err = %.3e, ratio to h/2 = %.2f\n", 8 << i, errs[i], ratio);
    EXPECT_GT(ratio, 25.0);
    EXPECT_LT(ratio, 40.0);
  }
  EXPECT_LT(errs.front(), 1e-5);
}

// GRO-4.2.1.1-R1 (V-INT-3): exact for y' a polynomial of degree <= 4 (y' = f(t) only, so the RK4 startup history
// is exact too); degree 5 is not exact (negative control).
TEST(GroAmbIntegrator, ExactForQuarticDerivative) {
  auto run = [](int degree) {
    auto f = [degree](double t, const VectorXd&) {
      VectorXd d(1);
      d[0] = degree == 4 ? 1.0 + t - 2.0 * t * t + 0.5 * t * t * t + 0.25 * t * t * t * t : std::pow(t, 5);
      return d;
    };
    AmbIntegrator amb(f, fixed_config(2));
    VectorXd y0(1);
    y0[0] = 0.0;
    amb.restart(0.0, y0);
    for (int i = 0; i < 12; ++i) {
      amb.step();
    }
    const double t = amb.t();
    const double exact = degree == 4 ? t + t * t / 2 - 2.0 * t * t * t / 3 + 0.125 * std::pow(t, 4) + 0.05 * std::pow(t, 5)
                                     : std::pow(t, 6) / 6.0;
    return std::abs(amb.y()[0] - exact) / std::abs(exact);
  };
  EXPECT_LT(run(4), 1e-14);
  EXPECT_GT(run(5), 1e-7);
}

// GRO-4.2.1.3-R1, GRO-4.2.1.5-R5 (V-INT-5): on the backward differences of a quartic, (4-27) and (4-28) give exactly
// the differences at spacing h/2 and 2h, computed here directly from the ordinates.
TEST(GroAmbIntegrator, HalvingAndDoublingExactOnQuarticTable) {
  auto g = [](double t) { return 0.7 - 1.3 * t + 0.4 * t * t + 0.9 * t * t * t - 0.35 * t * t * t * t; };
  auto diffs = [&](double tn, double h) {  // [grad, grad^2, grad^3, grad^4] of g at tn, spacing h
    double v[5];
    for (int k = 0; k < 5; ++k) {
      v[k] = g(tn - k * h);
    }
    Eigen::Vector4d d;
    for (int r = 1; r <= 4; ++r) {
      for (int j = 0; j < 5 - r; ++j) {
        v[j] = v[j] - v[j + 1];
      }
      d[r - 1] = v[0];
    }
    return d;
  };
  const double tn = 1.3;
  const double h = 0.4;
  const Eigen::Vector4d d = diffs(tn, h);
  EXPECT_LT((AmbIntegrator::halving_matrix() * d - diffs(tn, h / 2)).cwiseAbs().maxCoeff(), 1e-14);
  EXPECT_LT((AmbIntegrator::doubling_matrix() * d - diffs(tn, 2 * h)).cwiseAbs().maxCoeff(), 1e-13);
}

// GRO-4.2.1.3-R1, GRO-4.2.1.5-R2, GRO-4.2.1.5-R5 (V-INT-3, V-INT-5): with a quartic derivative the error estimate is
// ~0, so the integrator doubles from K = 3 up to the maximum step H (as the frame rules allow) and stays exact.
TEST(GroAmbIntegrator, DoublingUpToMaxStepStaysExact) {
  auto f = [](double t, const VectorXd&) {
    VectorXd d(1);
    d[0] = 2.0 - t + 3.0 * std::pow(t, 4);
    return d;
  };
  AmbConfig c;
  c.frame_s = 1.0;
  c.k_initial = 3;
  c.rel_tol = 1e-3;
  c.abs_tol = 1e-3;
  AmbIntegrator amb(f, c);
  VectorXd y0(1);
  y0[0] = 1.0;
  amb.restart(0.0, y0);
  for (int i = 0; i < 8; ++i) {
    amb.advance_frame();
  }
  EXPECT_EQ(amb.counters().doublings, 3u);
  EXPECT_EQ(amb.k(), 0);
  EXPECT_EQ(amb.t(), 8.0);
  const double t = amb.t();
  const double exact = 1.0 + 2.0 * t - t * t / 2.0 + 0.6 * std::pow(t, 5);
  EXPECT_LT(std::abs(amb.y()[0] - exact) / exact, 1e-13);
}

// GRO-4.2.1.5-R2, GRO-4.2.1.5-R3 (V-INT-8): frames end exactly on t0 + n H (integer bookkeeping) while the step
// changes, 2^K steps per frame, doubling only with an even number of steps left; the max step is H.
TEST(GroAmbIntegrator, FrameBookkeepingIsExact) {
  // y' = -lambda(t) (y - cos t) - sin t with a stiff spell around t = 6 (exact solution y = cos t).
  auto f = [](double t, const VectorXd& y) {
    const double lam = 1.0 + 300.0 * std::exp(-std::pow((t - 6.0) / 1.0, 2));
    VectorXd d(1);
    d[0] = -lam * (y[0] - std::cos(t)) - std::sin(t);
    return d;
  };
  AmbConfig c;
  c.frame_s = 0.256;  // not a power of two: times must still land exactly
  c.rel_tol = 1e-9;
  c.abs_tol = 1e-9;
  AmbIntegrator amb(f, c);
  VectorXd y0(1);
  y0[0] = 1.0;
  const double t0 = 100.0;
  amb.restart(t0, y0);
  int max_k = 0;
  for (int n = 1; n <= 60; ++n) {
    ASSERT_EQ(amb.steps_left_in_frame(), std::int64_t{1} << amb.k());  // at a frame start: 2^K steps left
    do {
      amb.step();
      max_k = std::max(max_k, amb.k());
      EXPECT_LE(amb.h(), c.frame_s);
    } while (amb.frame() < n);
    ASSERT_EQ(amb.t(), t0 + n * c.frame_s) << n;  // bit-exact
    ASSERT_EQ(amb.frame_start(), t0 + n * c.frame_s);
  }
  EXPECT_GE(max_k, 5);  // the step did change (stiff spell) ...
  EXPECT_GT(amb.counters().halvings, 0u);
  EXPECT_GT(amb.counters().doublings, 0u);  // ... both ways
}

// GRO-4.2.1.5-R4 (V-INT-8): at K = k_max halving stops although the accuracy is not met; the run continues.
// K = 31 (2^31 steps) is refused.
TEST(GroAmbIntegrator, HalvingStopsAtKMax) {
  AmbConfig c;
  c.frame_s = 1.0;
  c.k_initial = 0;
  c.k_max = 2;
  c.rel_tol = 1e-15;
  c.abs_tol = 1e-15;
  AmbIntegrator amb(oscillator(), c);
  amb.restart(0.0, vec2(0.0, 1.0));
  for (int i = 0; i < 5; ++i) {
    amb.advance_frame();
  }
  EXPECT_EQ(amb.t(), 5.0);
  EXPECT_EQ(amb.k(), 2);
  EXPECT_GT(amb.counters().halvings_refused, 0u);
  // Still a sane solution at h = 1/4: about 32 x the 1/8-step error of the order test (~7e-6 over 10 s).
  EXPECT_NEAR(amb.y()[0], std::sin(5.0), 1e-3);

  AmbConfig c31 = c;
  c31.k_max = 31;
  AmbIntegrator amb31(oscillator(), c31);
  EXPECT_THROW(amb31.restart(0.0, vec2(0.0, 1.0), 31), std::invalid_argument);
  EXPECT_NO_THROW(amb31.restart(0.0, vec2(0.0, 1.0), 30));
  EXPECT_EQ(amb31.steps_left_in_frame(), std::int64_t{1} << 30);
}

// GRO-4.2.1.3-R1, GRO-4.2.1.5-R2, GRO-4.2.1.5-R5: a problem whose stiffness rises and falls again makes the
// integrator halve and then double back; the error stays within the tolerance throughout (exact solution cos t).
// Negative control: the fixed coarse step is unstable in the stiff spell.
TEST(GroAmbIntegrator, StepControlFollowsStiffness) {
  auto f = [](double t, const VectorXd& y) {
    const double lam = 1.0 + 500.0 * std::exp(-std::pow((t - 20.0) / 2.0, 2));
    VectorXd d(1);
    d[0] = -lam * (y[0] - std::cos(t)) - std::sin(t);
    return d;
  };
  const double tol = 1e-8;
  AmbConfig c;
  c.frame_s = 1.0;
  c.rel_tol = tol;
  c.abs_tol = tol;
  AmbIntegrator amb(f, c);
  VectorXd y0(1);
  y0[0] = 1.0;
  amb.restart(0.0, y0);
  double max_err = 0.0;
  int k_before = -1;
  int k_peak = 0;
  std::uint64_t doublings_at_peak = 0;
  for (int n = 0; n < 40; ++n) {
    amb.advance_frame();
    max_err = std::max(max_err, std::abs(amb.y()[0] - std::cos(amb.t())));
    if (amb.t() == 10.0) {
      k_before = amb.k();  // lambda - 1 < 1e-8 here: the step is set by accuracy alone
    }
    if (amb.k() > k_peak) {
      k_peak = amb.k();
      doublings_at_peak = amb.counters().doublings;
    }
  }
  std::printf("[GroAmb] stiffness: K before %d, peak %d, end %d; halvings %llu, doublings %llu, steps %llu, "
              "max err %.2e (tol %.0e)\n",
              k_before, k_peak, amb.k(), static_cast<unsigned long long>(amb.counters().halvings),
              static_cast<unsigned long long>(amb.counters().doublings),
              static_cast<unsigned long long>(amb.counters().steps), max_err, tol);
  // PECE AB5/AM5 is stable only for |lambda h| below ~1: at lambda ~ 500 the step must come down >= 3 halvings.
  EXPECT_GE(k_peak, k_before + 3);
  EXPECT_GE(amb.counters().halvings, static_cast<std::uint64_t>(k_peak - k_before));
  EXPECT_GE(amb.counters().doublings - doublings_at_peak, static_cast<std::uint64_t>(k_peak - k_before));
  EXPECT_LE(amb.k(), k_before);  // back to the accuracy-limited step after the spell
  // Contractive problem (lambda >= 1): the global error is at most the local errors of one unit of time,
  // (1/h) tol with h = 2^-K_before.
  EXPECT_LT(max_err, tol * std::ldexp(1.0, k_before));

  AmbIntegrator coarse(f, fixed_config(0));
  coarse.restart(0.0, y0);
  double coarse_err = 0.0;
  for (int n = 0; n < 25; ++n) {
    coarse.advance_frame();
    coarse_err = std::max(coarse_err, std::abs(coarse.y()[0] - std::cos(coarse.t())));
  }
  EXPECT_GT(coarse_err, 1.0);
}

// GRO-4.2.1.4-R1 (V-INT-6): integrate_to a time that is not on the step grid returns y exactly there, within the
// partial-step truncation bound (c5(p) h^6 max|y^(6)|, c5 of 4-26); the grid and later results are unaffected.
TEST(GroAmbIntegrator, PartialStepLandsOnOutputTime) {
  const int k = 3;
  const double h = 1.0 / 8.0;
  AmbIntegrator amb(oscillator(), fixed_config(k));
  amb.restart(0.0, vec2(0.0, 1.0));
  for (double t_out : {0.3, 1.37, 2.0, 3.0001, 4.999}) {
    const VectorXd y = amb.integrate_to(t_out);
    EXPECT_LE(amb.t(), t_out);
    EXPECT_GT(amb.t() + h, t_out);
    const double p = (t_out - amb.t()) / h;
    const double c5 = (2 * std::pow(p, 6) + 24 * std::pow(p, 5) + 105 * std::pow(p, 4) + 200 * std::pow(p, 3) +
                       144 * p * p) /
                      1440.0;
    const double grid_err = std::hypot(amb.y()[0] - std::sin(amb.t()), amb.y()[1] - std::cos(amb.t()));
    const double bound = grid_err + 2.0 * c5 * std::pow(h, 6) * std::sqrt(2.0) + 1e-15;
    const double err = std::hypot(y[0] - std::sin(t_out), y[1] - std::cos(t_out));
    EXPECT_LT(err, bound) << t_out;
  }
  // The partial steps did not disturb the step sequence: same result as a run without them.
  amb.integrate_to(8.0);
  AmbIntegrator plain(oscillator(), fixed_config(k));
  plain.restart(0.0, vec2(0.0, 1.0));
  plain.integrate_to(8.0);
  EXPECT_EQ(amb.t(), 8.0);
  EXPECT_EQ(amb.y(), plain.y());
  EXPECT_EQ(amb.counters().partial_steps, 4u);  // t = 2.0 is on the grid: no partial step
  EXPECT_THROW(amb.integrate_to(7.0), std::invalid_argument);
}

// GRO-4.2.1.5-R3, GRO-4.2.1.5-R6 (V-INT-7): a torque step at a frame boundary. Body at rest, principal inertia,
// constant torque T about +Y from t = 5 s: L_T = T (t - 5) y, w_y = T (t - 5)/I_yy, angle T (t - 5)^2/(2 I_yy).
// At the fixed step h = H = 1 s: restart() gives the analytic result; rebase_derivative() gets the momentum exact
// and the attitude nearly; doing nothing leaves the 0.5 h T momentum error of the digest's analysis (negative
// control). At the variable step the error test catches an unhandled jump by halving.
TEST(GroAmbIntegrator, RestartAtTorqueStepGivesAnalyticResult) {
  const Matrix3d inertia = Eigen::Vector3d(1000.0, 1500.0, 2000.0).asDiagonal();
  const double torque = 0.5;
  enum Mode { kRestart, kRebase, kNaive };
  struct Result {
    double L_err, angle_err, w_err, h;
    sim::AmbCounters counters;
  };
  auto run = [&](Mode mode, bool variable) {
    GroDynamics dyn(inertia);
    AmbConfig c = fixed_config(0);
    c.variable_step = variable;
    AmbIntegrator amb(dyn.ode(), c);
    amb.restart(0.0, sim::gro_pack(GroAttitudeState{}));
    while (amb.t() < 5.0) {
      amb.advance_frame();
    }
    EXPECT_EQ(amb.t(), 5.0);
    dyn.set_external_torque(Vector3d(0.0, torque, 0.0));
    if (mode == kRestart) {
      amb.restart(amb.t(), amb.y());
    } else if (mode == kRebase) {
      amb.rebase_derivative();
    }
    const double t0 = amb.t();
    for (int n = 0; n < 15; ++n) {
      amb.advance_frame();
    }
    const double dt = amb.t() - t0;
    EXPECT_EQ(dt, 15.0);
    const GroAttitudeState s = sim::gro_unpack(amb.y());
    Result r;
    r.L_err = (s.L_total_b - Vector3d(0.0, torque * dt, 0.0)).norm();
    const Quaterniond q_exact = sim::quat_from_axis_angle(Vector3d::UnitY(), torque * dt * dt / (2.0 * 1500.0));
    r.angle_err = att_err(s.q_ib, q_exact);
    r.w_err = (dyn.body_rate(amb.t(), s) - Vector3d(0.0, torque * dt / 1500.0, 0.0)).norm();
    r.h = amb.h();
    r.counters = amb.counters();
    return r;
  };
  const double L = torque * 15.0;
  const double angle = torque * 225.0 / 3000.0;
  // Attitude truncation error at h = 1: q_y = sin(theta/2), theta = a t^2/2 (a = T/I_yy) has the t^6 term
  // -a^3 t^6/384, q^(6) = -1.875 a^3; the PECE local error is ~ 3/160 h^6 |q^(6)| a step, 15 steps.
  const double a = torque / 1500.0;
  const double trunc = 15.0 * 3.0 / 160.0 * 1.875 * a * a * a;
  const Result restart = run(kRestart, false);
  EXPECT_LT(restart.L_err, 1e-13 * L);
  EXPECT_LT(restart.w_err, 1e-13 * L / 1500.0);
  EXPECT_LT(restart.angle_err, 5.0 * trunc);
  const Result rebase = run(kRebase, false);
  EXPECT_LT(rebase.L_err, 1e-13 * L);
  EXPECT_LT(rebase.angle_err, 5.0 * trunc);
  const Result naive = run(kNaive, false);
  EXPECT_EQ(rebase.counters.evaluations, naive.counters.evaluations + 2u);  // a rebase costs 2 evaluations
  EXPECT_NEAR(naive.L_err, 0.5 * naive.h * torque, 0.05 * 0.5 * naive.h * torque);
  EXPECT_GT(naive.angle_err, 1e3 * trunc);
  EXPECT_LT(trunc, 1e-9 * angle);
  const Result caught = run(kNaive, true);
  std::printf("[GroAmb] torque step: restart dL %.1e dang %.1e; rebase dL %.1e dang %.1e; naive fixed dL %.3f; "
              "naive variable dL %.1e with %llu halvings\n",
              restart.L_err, restart.angle_err, rebase.L_err, rebase.angle_err, naive.L_err, caught.L_err,
              static_cast<unsigned long long>(caught.counters.halvings));
  EXPECT_GT(caught.counters.halvings, 10u);
  EXPECT_LT(caught.L_err, 1e-6 * L);
}

// GRO-4.2.1.5-R3, GRO-4.2.1.5-R6 (V-INT-7): a single-frame torque pulse N for H seconds on a body at rest with
// spherical inertia (L_T stays parallel to N, L_T x w = 0), with a rebase at every frame boundary, gives
// L_T = N H afterwards, in body and inertial axes, at the fixed step H and at the variable step.
TEST(GroAmbIntegrator, SingleFrameTorquePulse) {
  for (bool variable : {false, true}) {
    GroDynamics dyn(Matrix3d::Identity() * 2000.0);
    AmbConfig c = fixed_config(0, 0.512);
    c.variable_step = variable;
    AmbIntegrator amb(dyn.ode(), c);
    amb.restart(0.0, sim::gro_pack(GroAttitudeState{}));
    const Vector3d n(0.3, 0.1, -0.2);
    for (int f = 0; f < 6; ++f) {
      dyn.set_external_torque(f == 2 ? n : Vector3d::Zero());  // pulse in frame 2
      if (f > 0) {
        amb.rebase_derivative();
      }
      amb.advance_frame();
    }
    const GroAttitudeState s = sim::gro_unpack(amb.y());
    EXPECT_LT((s.L_total_b - 0.512 * n).norm(), 1e-12 * 0.512 * n.norm()) << variable;
    EXPECT_LT((GroDynamics::momentum_inertial(s) - 0.512 * n).norm(), 1e-12 * 0.512 * n.norm()) << variable;
  }
}

// Performance figure for the report: GRO inertia (Table P-1) at GRO-like rates (~0.1 deg/s) with wheels, H = 1 s,
// default tolerances: torques constant; torques changed every frame with a full restart, with a rebase, and with
// nothing (the error test then halves). No timing assertions; the expectations check the runs end on time and
// that handling the boundary is cheaper than not handling it.
TEST(GroAmbIntegrator, EvaluationsPerSimulatedSecondAtGroRates) {
  Matrix3d inertia;
  inertia << 54696.0, 32.5, -3974.0,  //
      32.5, 82440.0, -6.8,            //
      -3974.0, -6.8, 100991.0;
  const char* name[] = {"constant torques", "torque change + restart every frame",
                        "torque change + rebase every frame", "torque change, no action"};
  double eps[4] = {0, 0, 0, 0};
  for (int mode = 0; mode < 4; ++mode) {
    GroDynamics dyn(inertia);
    GroAttitudeState s0;
    s0.L_wheel = Vector4d(120.0, -80.0, 60.0, 40.0);
    s0.L_total_b = inertia * Vector3d(0.002, -0.001, 0.0015) + dyn.wheel_matrix() * s0.L_wheel;
    dyn.set_wheel_torques(Vector4d(0.01, -0.01, 0.005, 0.0));
    dyn.set_external_torque(Vector3d(1e-3, -2e-3, 5e-4));
    AmbIntegrator amb(dyn.ode(), AmbConfig{});
    amb.restart(0.0, sim::gro_pack(s0));
    const std::uint64_t e0 = amb.counters().evaluations;
    const int frames = 300;
    for (int n = 0; n < frames; ++n) {
      if (mode > 0) {
        dyn.set_wheel_torques(Vector4d(0.01, -0.01, 0.005, 0.0) * std::cos(0.05 * n));
        dyn.set_external_torque(Vector3d(1e-3, -2e-3, 5e-4) * std::cos(0.003 * n));
      }
      if (mode == 1) {
        amb.restart(amb.t(), amb.y());
      } else if (mode == 2) {
        amb.rebase_derivative();
      }
      amb.advance_frame();
    }
    EXPECT_EQ(amb.t(), frames * 1.0);
    eps[mode] = static_cast<double>(amb.counters().evaluations - e0) / frames;
    std::printf("[GroAmb] GRO inertia, ~0.1 deg/s, H = 1 s, %s: %.2f evaluations per simulated second (K = %d, "
                "halvings %llu)\n",
                name[mode], eps[mode], amb.k(), static_cast<unsigned long long>(amb.counters().halvings));
    ::testing::Test::RecordProperty(std::string("evals_per_s_mode") + std::to_string(mode), std::to_string(eps[mode]));
  }
  EXPECT_LT(eps[2], eps[3]);
}

// GRO-4.2.1.1-R1..R4: forward startup (for derivatives that cannot be evaluated before t0) also lands on the
// frame grid and keeps fifth-order accuracy.
TEST(GroAmbIntegrator, ForwardStartupStaysInFirstFrame) {
  AmbConfig c;
  c.startup = AmbConfig::Startup::kForward;
  c.rel_tol = 1e-12;
  c.abs_tol = 1e-12;
  int calls_before_t0 = 0;
  auto f = [&](double t, const VectorXd& y) {
    if (t < 0.0) {
      ++calls_before_t0;
    }
    return oscillator()(t, y);
  };
  AmbIntegrator amb(f, c);
  amb.restart(0.0, vec2(0.0, 1.0));
  EXPECT_EQ(amb.t(), 1.0);  // 4 RK4 intervals of H/4
  EXPECT_EQ(amb.k(), 2);
  for (int n = 0; n < 20; ++n) {
    amb.advance_frame();
  }
  EXPECT_EQ(amb.t(), 21.0);
  EXPECT_EQ(calls_before_t0, 0);
  EXPECT_NEAR(amb.y()[0], std::sin(21.0), 1e-9);
  EXPECT_NEAR(amb.y()[1], std::cos(21.0), 1e-9);
}

}  // namespace
