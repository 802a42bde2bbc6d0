// Shared helpers of the GRO device model tests (test_gro_rwa.cpp, test_gro_mta.cpp, test_gro_thrusters.cpp,
// test_gro_iru.cpp, test_gro_fss.cpp, test_gro_css.cpp, test_gro_tam.cpp): a component-wise vector comparison and
// the sample mean and sigma of a series.
#pragma once

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <cmath>
#include <vector>

namespace gro_device_testutil {

inline void expect_vec_near(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double tol) {
  EXPECT_NEAR(a.x(), b.x(), tol);
  EXPECT_NEAR(a.y(), b.y(), tol);
  EXPECT_NEAR(a.z(), b.z(), tol);
}

struct Stats {
  double mean = 0.0;
  double sigma = 0.0;
};

inline Stats stats(const std::vector<double>& v) {
  Stats s;
  for (const double x : v) {
    s.mean += x;
  }
  s.mean /= static_cast<double>(v.size());
  double ss = 0.0;
  for (const double x : v) {
    ss += (x - s.mean) * (x - s.mean);
  }
  s.sigma = std::sqrt(ss / static_cast<double>(v.size() - 1));
  return s;
}

}  // namespace gro_device_testutil
