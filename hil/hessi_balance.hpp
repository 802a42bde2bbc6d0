// hessi_balance.hpp - the HESSI on-orbit balance as the ground operator runs it inside a scenario (seed 001 sec 6.7,
// digest E-BAL, S-13; decision D-141). Ground knowledge only: the spacecraft's estimated inertias and array
// geometry (digest P-08), never the simulator's truth. The same procedure as tools/pil/balance.py (which runs it
// over whole separate runs); the unit test checks this one against hand-computed values.
//
//   1. S_SAS of every valid SAS pair (counts of 1/128 deg as direction cosines; -128 = no solution),
//   2. biases b_x, b_y = the mean S_x, S_y over the measurement,
//   3. theta_{x,y} = -(I_s - I_t) b_{x,y} / [(m_array + m_tip)(R + Lbar) Lbar],
//      Lbar = (m_array L / 2 + m_tip L) / (m_array + m_tip),
//   4. d_{x,y} = -f theta_{x,y}, rounded to whole IAD steps (4.3e-6 m), added to the IAD positions.
#pragma once

#include <cstdint>

namespace hil {

/// What the ground knows (digest P-08 estimates; seed sec 6.7 f and step).
struct BalanceGroundModel {
  double I_s = 100.0;     ///< spin-axis inertia estimate, kg m2
  double I_t = 95.0;      ///< transverse inertia estimate, kg m2
  double m_array = 4.0;   ///< array mass, kg
  double m_tip = 0.3;     ///< tip mass, kg
  double L = 2.3;         ///< array length, m
  double R = 0.58;        ///< bus radius (hinge), m
  double f = 0.204;       ///< IAD fulcrum arm, m (sec 6.7: 20.4 cm)
  double step = 4.3e-6;   ///< IAD step, m (sec 6.7: 0.00043 cm)
  double L_bar() const { return (m_array * L / 2 + m_tip * L) / (m_array + m_tip); }
  /// (m_array + m_tip)(R + Lbar) Lbar, kg m2 (9.576 with the P-08 values).
  double coefficient() const { return (m_array + m_tip) * (R + L_bar()) * L_bar(); }
};

struct BalanceCommand {
  double theta_rad[2] = {0, 0};  ///< array-angle changes (step 3)
  double d_m[2] = {0, 0};        ///< IAD displacement changes (step 4), m
  int steps[2] = {0, 0};         ///< d rounded to whole IAD steps
};

/// Steps 3-4 for the biases b (rad).
BalanceCommand balance_command(double b_x, double b_y, const BalanceGroundModel& g);

/// Steps 1-2, accumulated pair by pair.
class SasBiasAverage {
 public:
  /// One SAS pair in counts (1/128 deg); ignored when either is -128 (no solution).
  void add_pair(int x_counts, int y_counts);
  int pairs() const { return n_; }
  double b_x() const { return n_ > 0 ? sx_ / n_ : 0.0; }  ///< rad
  double b_y() const { return n_ > 0 ? sy_ / n_ : 0.0; }  ///< rad
  void clear() { n_ = 0; sx_ = sy_ = 0.0; }

 private:
  int n_ = 0;
  double sx_ = 0.0, sy_ = 0.0;
};

}  // namespace hil
