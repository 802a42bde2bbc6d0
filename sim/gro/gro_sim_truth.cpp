// gro_sim_truth.cpp - GRO simulator truth output (seed 000 Sec 4.1: GRO-4.1.3-R1, R2): the columns of truth.csv
// and one row at the current time (see gro_sim.hpp).
#include "gro/gro_sim.hpp"

namespace sim {

// ------------------------------------------------------------------------------------------ truth

std::vector<std::string> GroSim::truth_columns() const {
  return {"qw", "qx", "qy", "qz",                              // q_ib (body -> inertial)
          "wx", "wy", "wz",                                    // body rate, rad/s
          "h_x", "h_y", "h_z",                                 // total angular momentum, GCI, N m s
          "ws1", "ws2", "ws3", "ws4",                          // wheel speed relative to the body, rad/s
          "hw1", "hw2", "hw3", "hw4",                          // wheel momentum L_mw along w_i, N m s
          "r_x", "r_y", "r_z",                                 // position, GCI (J2000), m
          "v_x", "v_y", "v_z",                                 // velocity, GCI, m/s
          "sun_bx", "sun_by", "sun_bz",                        // apparent S/C -> Sun unit vector, body
          "esun_x", "esun_y", "esun_z",                        // Earth -> Sun unit vector, GCI
          "moon_bx", "moon_by", "moon_bz",                     // S/C -> Moon unit vector, body
          "bx", "by", "bz",                                    // geomagnetic field, body, T
          "tgg_x", "tgg_y", "tgg_z",                           // gravity gradient, body, N m
          "taero_x", "taero_y", "taero_z",                     // aerodynamic
          "tsrp_x", "tsrp_y", "tsrp_z",                        // solar radiation pressure
          "tmag_x", "tmag_y", "tmag_z",                        // torquers m x B
          "tres_x", "tres_y", "tres_z",                        // residual dipole
          "tthr_x", "tthr_y", "tthr_z",                        // thrusters (mean over the last tick)
          "twhl_x", "twhl_y", "twhl_z",                        // wheel reaction on the body, -sum N_mw w_i
          "shadow", "sunlit",                                  // 1 = umbra; sunlit fraction
          "mta_m1", "mta_m2", "mta_m3",                        // torquer coil dipoles, A m2 (torquer axes)
          "fhst1_hr", "fhst2_hr",                              // BSC number of the tracked star, 0 = none
          "sa1_rad", "sa2_rad",                                // solar-array angles
          "hga_az_rad", "hga_el_rad",                          // HGA gimbal angles (resolver steps * 2^-13 rad)
          "cm_x", "cm_y", "cm_z",                              // centre of mass, S/C coordinates, m
          "lint_x", "lint_y", "lint_z",                        // L_SA + L_HGA (+ scanners), body, N m s
          "ixx", "iyy", "izz", "ixy", "ixz", "iyz",            // I_T about the CM, body, kg m2
          "tdrse_x", "tdrse_y", "tdrse_z",                     // TDRS-East position, GCI (J2000), m
          "tdrsw_x", "tdrsw_y", "tdrsw_z",                     // TDRS-West position, GCI (J2000), m
          "amb_steps", "amb_halvings", "amb_doublings", "amb_restarts", "amb_rebases", "amb_evaluations",
          "amb_halvings_refused", "amb_k",
          "iru_b1", "iru_b2", "iru_b3", "iru_b4", "iru_b5", "iru_b6",  // IRU channel drift at the last sample, rad/s
          // issue 14 (D-130..D-133): appended, so every earlier column keeps its place
          "mass_kg", "prop_used_kg",                           // spacecraft mass; propellant used since t = 0
          "sma_m",                                             // osculating two-body semi-major axis from (r, v), m
          "sma_energy_m",                                      // -mu / (2 E), E = specific energy in the
                                                               //   orbit's gravity field (J2 or Kepler): constant
                                                               //   without thrust once integrated; its change =
                                                               //   the thrust's work
          "cmo_x", "cmo_y", "cmo_z",                           // CM - nominal CM (Table 4-1 origin), body, m
          "fthr_x", "fthr_y", "fthr_z",                        // thrust force, mean over the last tick, body, N
          "orbit_integrated",                                  // 1 once (r, v) are integrated (first thrust)
          "frames_bad", "frames_rejected"};                    // simulator frame counters (GroFrameCounters)
}

void GroSim::truth_row(std::vector<double>& row) const {
  const Kinematics k = kin();
  const Eigen::Quaterniond q_bi = k.q_ib.conjugate();
  const Eigen::Vector3d H = momentum_inertial();
  const Eigen::Vector4d ws =
      k.L_mw.cwiseQuotient(dyn_.wheels().inertia_kgm2) - dyn_.wheel_matrix().transpose() * k.omega_b;
  const Eigen::Vector3d sun_b = q_bi * env_.sun_app;
  const Eigen::Vector3d esun = env_.sun_pos.normalized();
  const Eigen::Vector3d moon_b = q_bi * (env_.moon_pos - env_.r).normalized();
  const Eigen::Vector3d B = q_bi * env_.b_gci;
  const Torques tq = torques_now();
  const Eigen::Vector3d m = coil_dipoles();
  auto hr = [&](int u) {
    const int i = fhst_[static_cast<std::size_t>(u)]->tracked_index();
    return i < 0 ? 0.0 : double(catalog_.star(static_cast<std::size_t>(i)).hr);
  };
  const AmbCounters c = integrator_counters();
  row.clear();
  row.reserve(120);
  auto v3 = [&](const Eigen::Vector3d& v) { row.insert(row.end(), {v.x(), v.y(), v.z()}); };
  auto v4 = [&](const Eigen::Vector4d& v) { row.insert(row.end(), {v[0], v[1], v[2], v[3]}); };
  row.insert(row.end(), {k.q_ib.w(), k.q_ib.x(), k.q_ib.y(), k.q_ib.z()});
  v3(k.omega_b);
  v3(H);
  v4(ws);
  v4(k.L_mw);
  v3(env_.r);
  v3(env_.v);
  v3(sun_b);
  v3(esun);
  v3(moon_b);
  v3(B);
  v3(tq.gg);
  v3(tq.aero);
  v3(tq.srp);
  v3(tq.mag);
  v3(tq.res);
  v3(tq.thr);
  v3(tq.wheels);
  row.push_back(env_.sunlit < 0.5 ? 1.0 : 0.0);
  row.push_back(env_.sunlit);
  v3(m);
  row.push_back(hr(0));
  row.push_back(hr(1));
  row.push_back(sa_[0].angle_rad());
  row.push_back(sa_[1].angle_rad());
  row.push_back(hga_.az_rad());
  row.push_back(hga_.el_rad());
  v3(cm_sc());
  v3(internal_momentum_b());
  {
    const Eigen::Matrix3d I = inertia_b();
    row.insert(row.end(), {I(0, 0), I(1, 1), I(2, 2), I(0, 1), I(0, 2), I(1, 2)});
  }
  v3(tdrs_gci(TdrsId::kEast));
  v3(tdrs_gci(TdrsId::kWest));
  row.insert(row.end(), {double(c.steps), double(c.halvings), double(c.doublings), double(c.restarts),
                         double(c.rebases), double(c.evaluations), double(c.halvings_refused),
                         amb_ ? double(amb_->k()) : 0.0});
  row.insert(row.end(), iru_bias_last_.begin(), iru_bias_last_.end());
  {
    const double mu = cfg_.orbit.mu;
    row.push_back(mass_kg());
    row.push_back(propellant_used_kg());
    row.push_back(1.0 / (2.0 / env_.r.norm() - env_.v.squaredNorm() / mu));
    row.push_back(-mu / (2.0 * j2_specific_energy(env_.r, env_.v, gravity_)));
    v3(cm_offset_b());
    v3(thr_force_held_);
    row.push_back(translating_ ? 1.0 : 0.0);
    row.push_back(double(frames_.bad));
    row.push_back(double(frames_.rejected));
  }
}

}  // namespace sim
