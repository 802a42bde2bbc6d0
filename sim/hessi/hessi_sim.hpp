// hessi_sim.hpp - the HESSI spacecraft as the flight node sees it through the bus
// (seed 001 sec 3, 4.1, 7.2; digest H sec 7). Rigid spinning body in a circular orbit, tilted-dipole
// field, gravity gradient, magnetometer and torque rods as devices producing and consuming the
// counts of fsw/icd/hessi.dbc.
//
// Not modelled yet (issue "HESSI ACS complete"): Sun, eclipse, CSS/FSS/SAS devices (their frames are
// not sent), albedo, residual-dipole and other disturbance sets beyond gravity gradient.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <string>
#include <vector>

#include "core/rigid_body.hpp"
#include "core/rng.hpp"
#include "core/sim_model.hpp"
#include "devices/magnetometer.hpp"
#include "devices/torque_rod.hpp"
#include "env/magfield.hpp"
#include "env/orbit.hpp"

namespace sim {

struct HessiSimConfig {
    Eigen::Matrix3d inertia = Eigen::Vector3d(95.0, 95.0, 100.0).asDiagonal();  ///< kg m2 (P-08)
    CircularOrbitConfig orbit;        ///< 600 km, 38 deg (P-11)
    DipoleFieldConfig field;
    MagnetometerConfig mag;
    TorqueRodConfig tqr;
    RigidBodyState initial;           ///< attitude and body rates at t = 0
    bool gravity_gradient = true;
    int substeps = 4;                 ///< RK4 steps per 125 ms tick
    uint32_t sc_time_epoch_ticks = 0; ///< SC_time at simulation t = 0, 1/8-s ticks
    uint64_t seed = 0;
};

class HessiSim : public SimModel {
public:
    explicit HessiSim(const HessiSimConfig& cfg);
    void sensor_frames(uint64_t t_us, std::vector<CanFrame>& out) override;
    void on_frame(const CanFrame& f, uint64_t t_us) override;
    void propagate(uint64_t t0_us, uint64_t t1_us) override;
    std::vector<std::string> truth_columns() const override;
    void truth_row(std::vector<double>& row) const override;

    const RigidBody& body() const { return body_; }
    const TorqueRods& rods() const { return rods_; }
    Eigen::Vector3d field_body(double t_s, const RigidBodyState& x) const;
    uint64_t tqr_frames() const { return tqr_frames_; }
    uint64_t bad_frames() const { return bad_frames_; }

private:
    HessiSimConfig cfg_;
    RigidBody body_;
    CircularOrbit orbit_;
    DipoleField field_;
    Magnetometer mag_;
    TorqueRods rods_;
    Rng mag_rng_;
    double t_s_ = 0.0;
    uint8_t sc_seq_ = 0;
    uint64_t tqr_frames_ = 0;
    uint64_t bad_frames_ = 0;
    Eigen::Vector3d last_torque_tqr_ = Eigen::Vector3d::Zero();
    Eigen::Vector3d last_torque_gg_ = Eigen::Vector3d::Zero();
};

}  // namespace sim
