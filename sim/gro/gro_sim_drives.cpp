// gro_sim_drives.cpp - GRO simulator drive electronics: the solar-array and HGA gimbal drives stepped per tick
// (fsw/icd/gro.dbc OBC_SA / SA_POS, OBC_HGA / HGA_POS; seed 000 Sec 2.2.4.1, 2.2.7; digest I sec 3.2) and the joint
// angles they give the internal-motion model (see gro_sim.hpp). One implementation: the GroSaDrive / GroHgaDrive
// classes of gro_internal.hpp (unit-tested in unit_tests/sim/gro/test_gro_internal.cpp).
#include "gro/gro_sim.hpp"

namespace sim {

void GroSim::init_drives() {
  hga_ = GroHgaDrive(cfg_.hga_steps0[0], cfg_.hga_steps0[1]);
  for (std::size_t a = 0; a < 2; ++a) {
    sa_[a] = GroSaDrive(cfg_.sa_steps0[a]);
    // the simulator's drive electronics start stopped and unpowered (SAn_ON_ST = 0) until an OBC_SA / ACE_SA frame
    // sets SAON; the class's default command has SAON = 1 (App. D SAnEN "(default)", the OBC's variable)
    GroSaDriveCommand c;
    c.on = false;
    c.target_steps = sa_[a].position_steps();
    sa_[a].command(c);
  }
}

GroJointState GroSim::joints_now() const {
  GroJointState q;
  q.sa1_rad = sa_[0].angle_rad();
  q.sa2_rad = sa_[1].angle_rad();
  q.hga_boom_rad = cfg_.internal.reference_joints.hga_boom_rad;
  q.hga_az_rad = hga_.az_rad();
  q.hga_el_rad = hga_.el_rad();
  return q;
}

void GroSim::step_drives(double dt) {
  // HGA: the commanded steps of this tick (ANTCON), clamped at the mechanical stops
  hga_.advance(dt);
  // solar-array drives: one step per period toward the target (mode 3) or the index (mode 4)
  for (auto& d : sa_) d.advance(dt);
}

}  // namespace sim
