// gro_sim_drives.cpp - GRO simulator drive electronics: solar-array and HGA gimbal drives stepped per tick
// (fsw/icd/gro.dbc OBC_SA / SA_POS, OBC_HGA / HGA_POS; seed 000 Sec 2.2.4.1, 2.2.7; digest I) and the joint
// angles they give the internal-motion model (see gro_sim.hpp).
#include "gro/gro_sim.hpp"

#include <algorithm>
#include <cmath>

namespace sim {

GroJointState GroSim::joints_now() const {
  GroJointState q;
  q.sa1_rad = sa_[0].pos * kGroSaStepRad;
  q.sa2_rad = sa_[1].pos * kGroSaStepRad;
  q.hga_boom_rad = cfg_.internal.reference_joints.hga_boom_rad;
  q.hga_az_rad = hga_steps_[0] * kGroHgaStepRad;
  q.hga_el_rad = hga_steps_[1] * kGroHgaStepRad;
  return q;
}

void GroSim::step_drives(double dt) {
  // HGA: the commanded steps of this tick (ANTCON), clamped at the mechanical stops
  hga_stop_ = {false, false, false, false};
  if (hga_pwr_ && hga_cmdant_) {
    const int lim[2] = {kGroHgaAzStopSteps, kGroHgaElStopSteps};
    for (std::size_t a = 0; a < 2; ++a) {
      const int p = hga_steps_[a] + hga_cmd_[a];
      hga_steps_[a] = std::clamp(p, -lim[a], lim[a]);
    }
  }
  hga_stop_ = {hga_steps_[0] >= kGroHgaAzStopSteps, hga_steps_[0] <= -kGroHgaAzStopSteps,
               hga_steps_[1] >= kGroHgaElStopSteps, hga_steps_[1] <= -kGroHgaElStopSteps};
  // solar-array drives: one step per period toward the target (mode 3) or the index (mode 4)
  for (auto& d : sa_) {
    const int goal = d.mode == 4 ? 0 : d.target;
    if (d.on && (d.mode == 3 || d.mode == 4) && d.pos != goal) {
      const double period = 0.004 * double(1u << std::min(d.per_code, 7u));
      d.carry_s += dt;
      const int n = static_cast<int>(std::floor(d.carry_s / period + 1e-9));
      d.carry_s -= n * period;
      const int move = std::min(n, std::abs(goal - d.pos));
      d.pos += goal > d.pos ? move : -move;
      d.moving = d.pos != goal;
      if (!d.moving) d.carry_s = 0.0;
    } else {
      d.moving = false;
      d.carry_s = 0.0;
    }
    d.limit = std::abs(d.pos) >= kGroSaTravelSteps;
  }
}

}  // namespace sim
