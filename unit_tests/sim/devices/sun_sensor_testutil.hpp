// Shared helpers of the HESSI Sun sensor model tests (test_css.cpp, test_fss.cpp, test_sas.cpp): the Sun vector of
// given aspect angles and the sample mean and standard deviation of a series.
#pragma once

#include <Eigen/Geometry>
#include <cmath>
#include <vector>

namespace sun_sensor_testutil {

constexpr double kDeg = 3.14159265358979323846 / 180.0;

// Unit Sun vector with aspect angles tan(alpha) = Sx/Sz, tan(beta) = Sy/Sz, Sz > 0 (HESSI §4.3 step 6).
inline Eigen::Vector3d sun_from_angles_deg(double alpha_deg, double beta_deg) {
  return Eigen::Vector3d(std::tan(alpha_deg * kDeg), std::tan(beta_deg * kDeg), 1.0).normalized();
}

struct Stats {
  double mean = 0.0;
  double sd = 0.0;
};

inline Stats stats(const std::vector<double>& v) {
  Stats s;
  for (const double x : v) {
    s.mean += x;
  }
  s.mean /= static_cast<double>(v.size());
  for (const double x : v) {
    s.sd += (x - s.mean) * (x - s.mean);
  }
  s.sd = std::sqrt(s.sd / static_cast<double>(v.size() - 1));
  return s;
}

}  // namespace sun_sensor_testutil
