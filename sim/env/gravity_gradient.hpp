// Gravity-gradient torque on a rigid body in a central (point-mass) field.
//
// Spec: HESSI digest P-11 ("Gravity-gradient torque on"), §7 dynamics; GRO seed 000 Sec 4 environmental torques.
// T_b = 3 mu / r^3 * (r_hat_b x I r_hat_b), with r_hat_b the unit vector from the Earth's centre to the spacecraft
// expressed in body axes (the sign of r_hat does not matter: the expression is even in it).
// Units: m, kg m^2, N m. Frames: torque in body axes.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "env/orbit.hpp"

namespace sim {

/// Torque (N m, body) from the position vector expressed in body axes (m).
Eigen::Vector3d gravity_gradient_torque(const Eigen::Matrix3d& inertia_b, const Eigen::Vector3d& r_b_m,
                                        double mu = kMuEarth);

/// Same, from the ECI position and the attitude q_ib (r_b = conj(q_ib) * r_eci).
Eigen::Vector3d gravity_gradient_torque(const Eigen::Matrix3d& inertia_b, const Eigen::Quaterniond& q_ib,
                                        const Eigen::Vector3d& r_eci_m, double mu = kMuEarth);

}  // namespace sim
