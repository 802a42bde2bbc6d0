// hessi_sim.hpp - the HESSI spacecraft as the flight node sees it through the bus
// (seed 001 sec 3, 4.1, 7.2; digest H sec 7). Rigid spinning body in a circular orbit, tilted-dipole
// field, gravity gradient, magnetometer and torque rods as devices producing and consuming the
// counts of fsw/icd/hessi.dbc.
//
// Sun (mean-Sun ephemeris), Earth shadow, albedo on the CSS, the 8 CSS, the FSS and the SAS (packets
// with their 2.5 s delay) produce the Table 7-2 Sun-sensor counts. Disturbances: gravity gradient and
// a residual body dipole; device faults are scheduled in simulation time.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <string>
#include <vector>

#include "core/rigid_body.hpp"
#include "core/rng.hpp"
#include "core/sim_model.hpp"
#include "devices/css.hpp"
#include "devices/fss.hpp"
#include "devices/iad.hpp"
#include "devices/magnetometer.hpp"
#include "devices/sas.hpp"
#include "devices/torque_rod.hpp"
#include "env/albedo.hpp"
#include "env/eclipse.hpp"
#include "env/magfield.hpp"
#include "env/orbit.hpp"
#include "env/sun.hpp"

namespace sim {

struct HessiSimConfig {
    Eigen::Matrix3d inertia = Eigen::Vector3d(95.0, 95.0, 100.0).asDiagonal();  ///< kg m2 (P-08)
    CircularOrbitConfig orbit;        ///< 600 km, 38 deg (P-11)
    DipoleFieldConfig field;
    MagnetometerConfig mag;
    TorqueRodConfig tqr;
    SunConfig sun;
    EclipseConfig eclipse;
    AlbedoConfig albedo;
    CssConfig css;
    FssConfig fss;
    SasConfig sas;
    RigidBodyState initial;           ///< attitude and body rates at t = 0
    bool gravity_gradient = true;
    int substeps = 4;                 ///< RK4 steps per 125 ms tick
    uint32_t sc_time_epoch_ticks = 0; ///< SC_time at simulation t = 0, 1/8-s ticks
    uint64_t seed = 0;
    IadConfig iad;                    ///< IAD geometry (sec 6.7, P-08)
    double iad_initial_m[2] = {0.0, 0.0}; ///< IAD micrometer positions at t = 0 (already in `inertia`), m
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
    /// Device fault at simulation time t_us: device "FSS" mode "dead" (SPI 0, outputs frozen).
    void schedule_fault(uint64_t t_us, const std::string& device, const std::string& mode);
    /// Scenario disturbance torque over [t0_us, t1_us): `torque` N m, fixed in the body frame or, when
    /// `inertial`, fixed in inertial space (a transverse inertial torque walks the momentum vector off
    /// the Sun; a body Z torque changes the spin rate). For the Idle-trip scenarios (issue 3, S-09).
    void schedule_disturbance(uint64_t t0_us, uint64_t t1_us, const Eigen::Vector3d& torque, bool inertial);
    /// Sum of the scheduled disturbance torques acting at t_s on a body in state x (body frame, N m).
    /// propagate() tests the windows at the middle of each tick: a disturbance acts over whole ticks.
    Eigen::Vector3d disturbance_torque(double t_s, const RigidBodyState& x) const;
    Eigen::Vector3d sun_body(double t_s, const RigidBodyState& x) const;
    uint64_t bad_frames() const { return bad_frames_; }
    /// IAD_CMD frames applied / refused (out of travel); the IAD positions now, steps from as-built (sec 6.7).
    uint64_t iad_frames() const { return iad_frames_; }
    uint64_t iad_refused() const { return iad_refused_; }
    int iad_steps(int axis) const { return iad_steps_[axis & 1]; }
    /// Angle between +Z_B and the principal axis nearest it, deg (the imbalance the balance removes).
    double principal_tilt_deg() const;

private:
    HessiSimConfig cfg_;
    RigidBody body_;
    CircularOrbit orbit_;
    DipoleField field_;
    Magnetometer mag_;
    TorqueRods rods_;
    Rng mag_rng_;
    SunModel sun_;
    Eclipse eclipse_;
    AlbedoModel albedo_;
    CoarseSunSensors css_;
    FineSunSensor fss_;
    SolarAspectSystem sas_;
    Rng css_rng_;
    Rng fss_rng_;
    Rng sas_rng_;
    double sunlit_ = 1.0;
    struct Fault {
        uint64_t t_us;
        std::string device;
        std::string mode;
    };
    std::vector<Fault> faults_;
    struct Disturbance {
        double t0_s, t1_s;
        Eigen::Vector3d torque;
        bool inertial;
    };
    std::vector<Disturbance> disturbances_;
    Eigen::Vector3d last_torque_dist_ = Eigen::Vector3d::Zero();
    double t_s_ = 0.0;
    uint8_t sc_seq_ = 0;
    uint8_t fss_seq_ = 0;
    uint64_t tqr_frames_ = 0;
    uint64_t bad_frames_ = 0;
    uint64_t iad_frames_ = 0;
    uint64_t iad_refused_ = 0;
    int iad_steps_[2] = {0, 0};          ///< IAD micrometer positions, steps of cfg_.iad.step_m (IAD_CMD)
    Eigen::Matrix3d inertia_design_;     ///< the inertia with both IADs at 0 (arrays in the X-Y plane)
    void apply_iad(int steps_x, int steps_y);
    Eigen::Vector3d last_torque_tqr_ = Eigen::Vector3d::Zero();
    Eigen::Vector3d last_torque_gg_ = Eigen::Vector3d::Zero();
};

}  // namespace sim
