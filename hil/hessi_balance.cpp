// hessi_balance.cpp - see hessi_balance.hpp.
#include "hessi_balance.hpp"

#include <cmath>

#include "hessi_icd_scales.h"

namespace hil {

namespace {
constexpr double kDeg = M_PI / 180.0;
// SAS count: 1/128 deg (hessi.dbc SAS_X.SASX1); -128, the most negative 8-bit value, = no solution (sec 4.4)
constexpr double kSasRadPerCount = HESSI_ICD_SAS_X_SASX1_SCALE * kDeg;
constexpr int kSasNoSolution = -(1 << (HESSI_ICD_SAS_X_SASX1_BITS - 1));
}  // namespace

BalanceCommand balance_command(double b_x, double b_y, const BalanceGroundModel& g) {
  BalanceCommand c;
  const double k = -(g.I_s - g.I_t) / g.coefficient();
  const double b[2] = {b_x, b_y};
  for (int i = 0; i < 2; ++i) {
    c.theta_rad[i] = k * b[i];
    c.d_m[i] = -g.f * c.theta_rad[i];
    c.steps[i] = int(std::lround(c.d_m[i] / g.step));
  }
  return c;
}

void SasBiasAverage::add_pair(int x_counts, int y_counts) {
  if (x_counts == kSasNoSolution || y_counts == kSasNoSolution) return;
  sx_ += x_counts * kSasRadPerCount;
  sy_ += y_counts * kSasRadPerCount;
  ++n_;
}

}  // namespace hil
