// gro_sim_env.cpp - GRO simulator profile (seed 000 Sec 2.1, 4.1: GRO-4.1.1-R1, R2): Sun and Moon on the
// Lagrange grid, the geomagnetic field in GCI, the environment at one time (see gro_sim.hpp).
#include "gro/gro_sim.hpp"

namespace sim {

Eigen::Vector3d GroSim::sun_moon(double t, Eigen::Vector3d& moon) const {
  if (!sunmoon_) {
    moon = eph_.moon_position_eci(t);
    return eph_.sun_position_eci(t);
  }
  while (sunmoon_->t_last() < t + 3.0 * cfg_.profile_step_s) {
    const double tn = sunmoon_->t_last() + cfg_.profile_step_s;
    Eigen::VectorXd v(6);
    v.head<3>() = eph_.sun_position_eci(tn);
    v.tail<3>() = eph_.moon_position_eci(tn);
    sunmoon_->append(tn, v);
  }
  const Eigen::VectorXd v = sunmoon_->at(t);
  moon = v.tail<3>();
  return v.head<3>();
}

Eigen::Vector3d GroSim::field_gci(const Eigen::Vector3d& r, double t) const {
  return prec_.transpose() * igrf_.B_gci(prec_ * r, t);
}

GroSim::Env GroSim::env_at(double t, bool with_moon) const {
  Env e;
  e.t = t;
  orbit_rv(t, e.r, e.v);  // analytic, or the integrated state once thrust acted (D-130)
  Eigen::Vector3d moon;
  e.sun_pos = sun_moon(t, moon);
  if (with_moon) e.moon_pos = moon;
  e.sun_sc = (e.sun_pos - e.r).normalized();
  if (cfg_.aberration) {
    e.v_obs = eph_.earth_velocity_eci(t) + e.v;
    e.sun_app = aberrate(e.sun_sc, e.v_obs);
  } else {
    e.sun_app = e.sun_sc;
  }
  e.b_gci = field_gci(e.r, t);
  e.sunlit = eclipse_.sunlit_fraction(e.r, e.sun_pos);
  return e;
}

}  // namespace sim
