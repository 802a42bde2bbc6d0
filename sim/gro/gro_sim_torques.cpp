// gro_sim_torques.cpp - GRO simulator torque assembly (seed 000 Sec 2.2.5, 4.2.1: GRO-2.2.5.5-R1, GRO-4.1.2-R2):
// the external torques (MTA m x B, residual dipole, gravity gradient 2-37, App. B aerodynamic and SRP, thrusters)
// and the reaction-wheel torques N_mw (see gro_sim.hpp). One assembly, torques_at(): the integrator sums it
// (external_torque, in the derivative) and the truth output reports it (torques_now), from the same sources:
// position and velocity orbit_rv(t) (the analytic orbit, or the integrated (r, v) of the state being evaluated
// once thrust acted, D-130), field field_gci(r, t), Sun sun_moon(t).
#include "gro/gro_sim.hpp"

#include "env/gravity_gradient.hpp"
#include "gro/gro_sim_detail.hpp"

namespace sim {

using gro_sim_detail::AddElapsed;
using gro_sim_detail::kMuGravityGradient;

Eigen::Vector4d GroSim::wheel_torque_vec(const Eigen::Vector4d& s_rel) const {
  Eigen::Vector4d n = Eigen::Vector4d::Zero();
  if (cfg_.wheels_held) return n;
  const GroRwaConfig& rc = rwa_.config();
  for (int i = 0; i < kGroRwaWheels; ++i) {
    if (coulomb_sign_[i] == 0.0) continue;  // held at rest over this tick
    const double s = s_rel[i];
    const double scale = rwa_.fault(i) == GroRwaFault::kHighFriction ? rc.high_friction_factor : 1.0;
    n[i] = rwa_.motor_torque(i, s) + wheel_extra_torque_[i] -
           scale * (rc.coulomb_Nm * coulomb_sign_[i] + rc.viscous_Nms * s);
  }
  return n;
}

GroSim::Torques GroSim::torques_at(double t, const Eigen::Quaterniond& q_ib) const {
  Torques tq;
  const GroTorqueSwitches& sw = cfg_.torques;
  Eigen::Vector3d r, v;
  orbit_rv(t, r, v);
  const Eigen::Quaterniond q_bi = q_ib.conjugate();
  if (sw.magnetic || sw.residual_dipole) {
    const Eigen::Vector3d B_b = q_bi * field_gci(r, t);
    if (sw.magnetic) tq.mag = mta_dipole_held_.cross(B_b);
    if (sw.residual_dipole) tq.res = residual_dipole_torque_body(cfg_.residual_dipole_b_Am2, B_b);
  }
  if (sw.gravity_gradient) tq.gg = gravity_gradient_torque(dyn_.inertia(t), q_ib, r, kMuGravityGradient);
  if (sw.aero || sw.srp) {
    const GroArticulation art = articulation_at(t);
    const Eigen::Vector3d cm = cm_at(t);
    if (sw.aero) {
      const double rho = atmosphere_density_kg_m3(cfg_.atmosphere, r.norm() - kEarthRadius);
      Eigen::Vector3d v_rel = v;
      if (cfg_.corotating_atmosphere) v_rel -= Eigen::Vector3d(0, 0, kEarthRotationRadPerS).cross(r);
      tq.aero = aero_force_torque(surfaces_, art, cm, rho, q_bi * v_rel).torque_b_Nm;
    }
    if (sw.srp && sunlit_held_ > 0.0) {
      Eigen::Vector3d moon;
      const Eigen::Vector3d d = sun_moon(t, moon) - r;
      tq.srp = srp_force_torque(surfaces_, art, cm, q_bi * d, d.norm(), sunlit_held_).torque_b_Nm;
    }
  }
  if (sw.thrusters) tq.thr = thr_torque_held_;
  return tq;
}

Eigen::Vector3d GroSim::external_torque(double t, const GroAttitudeState& x) const {
  const AddElapsed timer{&cost_.env_in_integrate_s};
  ++cost_.torque_evaluations;
  const GroTorqueSwitches& sw = cfg_.torques;
  const Torques tq = torques_at(t, x.q_ib);
  // the sum in the order the sources have always been added (floating point: the order is part of the result)
  Eigen::Vector3d T = Eigen::Vector3d::Zero();
  if (sw.magnetic) T += tq.mag;
  if (sw.residual_dipole) T += tq.res;
  if (sw.gravity_gradient) T += tq.gg;
  if (sw.aero) T += tq.aero;
  if (sw.srp && sunlit_held_ > 0.0) T += tq.srp;
  if (sw.thrusters) T += tq.thr;
  return T;
}

GroSim::Torques GroSim::torques_now() const {
  // the torques the integrator evaluates at the current time and state (the inputs held over the tick that ended
  // here), plus the wheels' reaction on the body
  Torques tq = torques_at(t_s_, kin().q_ib);
  tq.wheels = -(dyn_.wheel_matrix() * wheel_torques());
  return tq;
}

}  // namespace sim
