// gro_sim.hpp - the GRO spacecraft as the flight nodes see it through the bus: the Truth Model Subsystem of seed
// 000 Sec 4 assembled from the unit-tested models, stepped by the lockstep harness (SimModel) on fsw/icd/gro.dbc.
//
// Seed 000 Sec 3 (SCIO: one cycle = one pass of truth and flight code), Sec 4.1 (truth model processing:
// decode commands, effect actuators, update/interpolate the profile, integrate the EOM, model the sensors, output
// truth), Sec 2.2.1 (initial attitude), Sec 2.2.6 (nominal maneuver: eigen-axis slew), digest B sec 8 (per-frame
// order), digest I sec 2.2 (frame rates) and sec 3.2 (drive-electronics source selection), decisions D-048..D-055.
// Requirements: GRO-4-R1..R5, GRO-4.1.1-R1..R8, GRO-4.1.1-R10, GRO-4.1.1-R11, GRO-4.1.2-R1, GRO-4.1.2-R4,
// GRO-4.1.3-R1, GRO-4.1.3-R2, GRO-4.2.1.6-R1..R7, GRO-4.2.2-R1, GRO-4.2.4-R1, GRO-1.2.1-R1, GRO-2.2.1-R1,
// GRO-2.2.6-R1, GRO-2.2.5.5-R1, GRO-3.1.2-R6, GRO-3.1.3-R2.
//
// Files by role (one class, its members defined across them): gro_sim.cpp (configuration, construction, truth state,
// integration, propagate), gro_sim_env.cpp (profile: Sun/Moon grid, field, environment at t), gro_sim_torques.cpp
// (the torque assembly), gro_sim_drives.cpp (SA and HGA drive electronics), gro_sim_bus_in.cpp (frames in: latching
// and command decoding), gro_sim_bus_out.cpp (sensor frames), gro_sim_faults.cpp (device faults),
// gro_sim_truth.cpp (truth output). Only the two bus files include the generated ICD. The prescribed attitude is in
// gro_prescribed.hpp, beside the maneuver profiles (gro_maneuver.hpp).
//
// Per lockstep tick k (t_k = k * tick, tick = 128 ms, digest I):
//   sensor_frames(t_k)  the profile at t_k (orbit, Sun, Moon, field, shadow), then the sensor registers sampled at
//                       t_k with the truth state at t_k, packed with the generated gro_icd functions:
//                         every tick   SCLK, IRU_A, IRU_B, HGA_POS
//                         k odd        TACH, FSS, CSS, TAM1, TAM2, FHST1, FHST2, SA_POS
//                         k = 1 (4)    MTA_DPM
//                         k = 1 (8)    HW_STATUS (and the tick after a hardware level changed, per the DBC comment)
//                       The IRU counts the body-frame angle integral(w_B dt) since its previous sample, the tachs the
//                       wheel angle relative to the body (both integrated with the truth state); the first sample of
//                       a device counts one period at the initial rate (the device was running before t = 0).
//   on_frame(f)         every frame a node sends is kept (wrong DLC, or an unknown id in the simulator's command or
//                       sensor bands: counted as bad, never fatal); nothing acts before the next propagate(). An
//                       actuator frame with a field outside its gro.dbc range is counted as rejected at the latch
//                       and never applied (D-132). GroSimConfig::command_schedule frames are received the same
//                       way at the propagate() of their time (D-134: actuators without a flight node).
//   propagate(t_k, t_k+1)  latches the frames of tick k: ACE_AUTH(k) (or the last one; after 3 silent ticks, or
//                       before any ACE_AUTH, CONTROL = 0 = OBC) picks the source of each drive electronics with
//                       gro_drive_sources(); frames of the other source are counted as ignored; a source change zeroes
//                       the held wheel / torquer commands, stops the array drives and aborts the thrusters. Then the
//                       held inputs (wheel duty, torquer dipoles, mean thruster torque over the tick, Coulomb friction
//                       sign, sunlit fraction) are fixed for the tick, and the state is integrated to t_k+1.
//
// Attitude modes:
//   kDynamics    GroDynamics (11-state total-momentum EOM, 4-29..4-38) through the AMB predictor-corrector, frame H =
//                one tick; the state is augmented with the body angle integral(w_B) (3) and the wheel angles relative
//                to the body (4) for the IRU and tach counts. The held inputs change only at tick boundaries: when
//                they change, rebase_derivative() (D-049). External torque, evaluated in the derivative with the
//                current attitude: MTA m x B, residual dipole m_r x B, gravity gradient (2-37), aerodynamic and SRP
//                (App. B surfaces, 2-24..2-36; SRP scaled by the sunlit fraction held over the tick), thrusters (the
//                exact impulse of the tick as a mean torque). Wheel torque N_mw (RWA 4-53..4-56) at the current
//                relative speed with the Coulomb sign held over the tick (a wheel that would stop within the tick
//                under friction alone, with a motor torque below N_coul, is held: N_mw = 0); internal, so L_T only
//                changes by N_e.
//   kPrescribed  the attitude follows a profile (issue 4: attitude determination is verified against it before
//                control exists): inertial holds and eigen-axis slews (GRO-2.2.6-R1), see AttitudeSegment. Body rate
//                = the profile's rate; the sensors see the prescribed truth; the wheels still spin per their commands
//                (AMB on the wheel states alone) or are held; torques are computed for the truth output only.
// wheels_held (both modes): the wheels keep their momenta (an ideal speed loop; no motor, no friction).
//
// Profile (GRO-4.1.1-R1, R2): the Sun and Moon positions are computed on a grid of profile_step_s (default 120 s,
// the seed's 2-min grid) and interpolated with the five-point Lagrange interpolator; the orbit (OrbitJ2, analytic)
// and the field (IgrfField) are evaluated at every request. Frame (D-051's open point, decided here): GCI is the
// mean equator and equinox of J2000 for everything: the orbit elements, SMPOS (kMeanOfJ2000), the star catalogue;
// the IGRF's Earth-fixed conversion is applied to the position precessed to the equator of date (IAU 1976 matrix
// at the epoch, held over the run) and the field rotated back. All times TT; GMST from the TT Julian date.
// Shadow: sim::Eclipse (cylindrical by default, which is the seed's test 2-31 / 4.2.4.2.1 for parallel rays);
// sensors see shadow = sunlit fraction < 0.5. Apparent Sun and star directions (Eq 2-12) when `aberration`.
//
// Internal motion (GroSimConfig::internal_motion): arrays and HGA as moving parts (gro_internal.hpp) feed I_T(t),
// CM(t) and L_SA + L_HGA into the dynamics (see the config comment). TDRS-E / TDRS-W positions (sim/env/tdrs.hpp) are
// in the truth output.
// Thrust on the orbit and the mass (issue 14, D-130..D-132): the analytic orbit (OrbitJ2) is the truth until the
// first tick with thrust (a non-zero mean force or propellant use); from that tick on the state is augmented with
// (r, v) (GCI J2000) and integrated by the same AMB alongside the attitude (Cowell):
//   dr/dt = v,  dv/dt = g(r) + q_ib(t) F_b / m(t),
// g = j2_acceleration with the orbit's mu, J2, Re (Kepler when orbit.j2_secular is false: the same gravity model
// the analytic orbit uses), F_b = the thrusters' exact impulse of the tick as a mean body force (the zero-order
// hold the torque already uses), rotated with the integrated truth attitude at every derivative evaluation.
// The switch is continuous in (r, v) (the analytic state at that tick start). Everything that uses the position
// or velocity (the environment at every tick: Sun, Moon, field, shadow, aberration; the torques in the
// derivative: gravity gradient, field, aero, SRP; truth) then takes the integrated state. A run without thrust
// never switches: it is bit for bit the analytic-orbit run. Not modelled on the orbit: drag and SRP forces,
// third bodies (the analytic orbit has none either).
// Propellant (D-131): dm/dt = -sum F_i / (Isp_i g0) from the thrusters' impulse of the tick (held as a constant
// rate over it), m(0) = dry_mass_kg + propellant_kg (seed Sec 1.1.2); once propellant_kg is used the thrust stops
// (force, torque and flow scaled to what is left). The used propellant leaves the tanks (tank_b_m, point masses,
// drained equally) so the CM moves by -dm (tank centroid - CM) / m and the inertia about the new CM loses
// sum dm/4 J(rho_k) + m J(d) (J(x) = |x|^2 E - x x^T). cm_offset_b_m is a truth CM displacement from the nominal
// (Table 4-1 origin). Both enter the thruster lever arms (r_i - r_cm) x F_i and the surface torques.
// Wheels (D-133): the truth wheel inertias are GroSimConfig::wheel_inertia_kgm2, per wheel, not the flight
// nominal I_rw that the OBC's TACPRO uses.
// Not modelled (say so): the HGA's TDRS tracking law (2.2.7: the HGA moves only as commanded); Earth albedo on the
// CSS; the HGA gimbal angles in the surface model (the boom stays at its reference angle; the dish surfaces do not
// turn with az/el); propellant slosh and the momentum the exhaust carries off.
//
// Frames and units: SI, rad (GRO-4.1.1-R11). q_ib body -> inertial (Hamilton; the seed's inertial -> body q1..q4 are
// the same numbers in coeffs() order, D-049); v_b = conj(q_ib) * v_i. Body = BCS. Time: microseconds of simulation
// time from the harness, seconds since the epoch inside.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "core/amb.hpp"
#include "core/lagrange.hpp"
#include "core/rng.hpp"
#include "core/sim_model.hpp"
#include "devices/gro_css.hpp"
#include "devices/gro_fault.hpp"
#include "devices/gro_fhst.hpp"
#include "devices/gro_fss.hpp"
#include "devices/gro_iru.hpp"
#include "devices/gro_mta.hpp"
#include "devices/gro_rwa.hpp"
#include "devices/gro_tach.hpp"
#include "devices/gro_tam.hpp"
#include "devices/gro_thrusters.hpp"
#include "env/eclipse.hpp"
#include "env/ephem_appc.hpp"
#include "env/igrf.hpp"
#include "env/orbit_j2.hpp"
#include "env/surface_torques.hpp"
#include "env/tdrs.hpp"
#include "gro/gro_dynamics.hpp"
#include "gro/gro_internal.hpp"
#include "gro/gro_maneuver.hpp"
#include "gro/gro_prescribed.hpp"

namespace sim {

constexpr uint64_t kGroTickUs = 128000;                 ///< lockstep tick (digest I: ACE cycle, ANTCON)
constexpr double kGroSclkEpochJd = 2436082.5;           ///< 1957-09-01 0h (TCON20 epoch of SCLK, gro.dbc)
// The drive electronics are GroSaDrive / GroHgaDrive (gro_internal.hpp); these names are theirs.
constexpr double kGroSaStepRad = GroSaDrive::kStepRad;         ///< SA drive step 2 pi/16384 rad (gro.dbc comment)
constexpr int kGroSaTravelSteps = GroSaDrive::kTravelSteps;    ///< SAMOVE <= 1.754 rad (digest I)
constexpr double kGroHgaStepRad = GroHgaDrive::kStepRad;       ///< HGA step = resolver count = 2^-13 rad (gro.dbc)
constexpr int kGroHgaAzStopSteps = GroHgaDrive::kAzStopSteps;  ///< +-200 deg: last whole step inside (28595.47)
constexpr int kGroHgaElStopSteps = GroHgaDrive::kElStopSteps;  ///< +-110 deg: last whole step inside (15727.51)

/// Table P-1 (seed Sec 1.1.2, BOL maximum limits), kg m^2, tensor elements as printed (products taken as the tensor's
/// off-diagonal elements).
Eigen::Matrix3d gro_table_p1_inertia();

enum class GroAttitudeMode { kDynamics, kPrescribed };

/// Which external torques act (GRO-2.2.5.5-R1: each one separately; the seed's "flags to include gravity-gradient
/// torque and magnetic dipole moment", GRO-4.1.2-R2).
struct GroTorqueSwitches {
  bool gravity_gradient = true;
  bool aero = true;
  bool srp = true;
  bool residual_dipole = true;
  bool magnetic = true;   ///< MTA m x B
  bool thrusters = true;
};

/// Parameters of a scheduled fault (see GroSim::schedule_fault).
struct GroFaultParams {
  double bias = 0.0;
  double sigma = 0.0;
  double probability = 0.0;
  int axis = -1;  ///< TAM only: 0..2, or -1 = all three axes
};

struct GroSimConfig {
  GroSimConfig();
  // ---- epoch, orbit, mass properties
  double epoch_jd_tt = 2448353.5;          ///< t = 0 (TT); default 1991 Apr 7.0 (GRO deployment)
  OrbitJ2Config orbit;                     ///< mean elements at the epoch, J2000 GCI
  Eigen::Matrix3d inertia_b;               ///< I_T, body, kg m^2 (default: Table P-1)
  Eigen::Vector3d cm_sc_m = Eigen::Vector3d::Zero();  ///< CM in S/C coordinates (surfaces, thrusters)
  // ---- mass and propellant (D-131; see the header comment)
  double dry_mass_kg = 13555.0;    ///< seed Sec 1.1.2: total mass EOL, empty (29,820 lbm)
  double propellant_kg = 1931.0;   ///< seed Sec 1.1.2: hydrazine load (4,248 lbm), all in the tanks at t = 0
  /// Propellant tanks as point masses, Table 4-1 coordinates (origin = nominal CM), m [assumed, D-131: the seed
  /// only says the OATs sit "between the fuel tanks" on the -Z_B underside]
  std::array<Eigen::Vector3d, 4> tank_b_m{{Eigen::Vector3d(0.9, 0.9, -0.475), Eigen::Vector3d(-0.9, 0.9, -0.475),
                                           Eigen::Vector3d(-0.9, -0.9, -0.475), Eigen::Vector3d(0.9, -0.9, -0.475)}};
  /// Truth CM displacement from the nominal CM (Table 4-1 origin), body, m: thruster lever arms and surfaces
  /// (seed Sec 1.2.1.8: 1.9 cm 3-sigma per axis)
  Eigen::Vector3d cm_offset_b_m = Eigen::Vector3d::Zero();
  bool thrust_translation = true;  ///< thrust moves the orbit and uses propellant (false: the force is dropped)
  bool integrate_orbit_from_start = false;  ///< Cowell from t = 0 instead of from the first thrust (cross-checks)
  /// A prescribed command schedule (issue 14: actuators without a flight node): each frame is received by the
  /// simulator as if from the bus (on_frame, same counters and source rules) at the first propagate() starting at
  /// or after its time, before that tick's frames are latched. Sorted by time on construction.
  std::vector<std::pair<uint64_t, CanFrame>> command_schedule;  ///< (t_us, frame)
  // ---- attitude and wheels at t = 0
  GroAttitudeMode mode = GroAttitudeMode::kDynamics;
  Eigen::Quaterniond q_ib0 = Eigen::Quaterniond::Identity();
  Eigen::Vector3d omega_b0 = Eigen::Vector3d::Zero();           ///< dynamics only (prescribed: the profile's)
  Eigen::Vector4d wheel_momentum0_Nms = Eigen::Vector4d::Zero();  ///< L_mw_i along w_i
  bool wheels_held = false;
  std::vector<AttitudeSegment> prescribed;  ///< kPrescribed: the profile from q_ib0
  // ---- environment
  int igrf_degree = kIgrfDefaultDegree;
  Eigen::Vector3d field_bias_gci_nT = Eigen::Vector3d::Zero();
  GroTorqueSwitches torques;
  Eigen::Vector3d residual_dipole_b_Am2 = Eigen::Vector3d::Zero();
  AtmosphereConfig atmosphere;
  bool corotating_atmosphere = false;
  EclipseConfig eclipse;
  bool aberration = true;        ///< apparent Sun and star directions (Eq 2-12)
  double profile_step_s = 120.0; ///< Sun/Moon Lagrange grid; <= 0: SMPOS at every request
  // ---- devices
  GroIruConfig iru;
  GroFssConfig fss;
  GroCssConfig css;
  GroTamConfig tam;
  GroTachConfig tach;
  std::array<fhst::FhstConfig, 2> fhst;
  /// Truth wheel spin-axis inertias, kg m^2 (D-133): the flight nominal 0.848035 (seed line 3093, the OBC's
  /// TACPRO) x (1.010, 0.995, 1.005, 0.990), a +-1 % manufacturing spread inside the +-1.35 % by which the seed's
  /// own figures disagree (540 N m s at 6000 rpm, Sec 1.2.1.7, against I_rw x 6000 rpm = 532.8 N m s)
  Eigen::Vector4d wheel_inertia_kgm2{0.85651535, 0.84379483, 0.85227518, 0.83955465};
  GroRwaConfig rwa;              ///< inertia and axes are overwritten with the dynamics' (one wheel model)
  GroMtaConfig mta;
  GroThrusterConfig thrusters;
  bool unit_errors = true;       ///< draw the IRU turn-on biases / scale errors and CSS scale errors from the seed
  bool sensor_noise = true;      ///< false: every sensor noise sigma is set to 0 (IRU, FSS, CSS, TAM, FHST)
  std::string star_catalog_path; ///< "" = the shipped BSC5 catalogue
  std::array<int, 2> sa_steps0{{0, 0}};
  std::array<int, 2> hga_steps0{{0, 0}};  ///< az, el
  /// Internal motion (seed 2.2.4, 4.2.1.6 L_INT; sim/gro/gro_internal.hpp): the solar arrays and the HGA (boom, az/el
  /// gimbal head and dish) as moving rigid parts, driven by the SA and HGA drives. The dynamics then use I_T(t)
  /// about the moving CM, L_INT = W L_mw + L_SA + L_HGA (+ enabled scanners), the gravity-gradient torque with I_T(t),
  /// the surface torques about CM(t) with the arrays at their angles, and the thruster lever arms from CM(t).
  /// Over a tick the angles move linearly from their values at its start to those at its end (the drives are
  /// stepped at the start of propagate, after the commands are latched), so the joint rates, hence L_INT and w_B,
  /// change only at ticks. `internal`'s reference inertia and CM are replaced by inertia_b and cm_sc_m (the whole
  /// spacecraft at the reference configuration: arrays indexed, az = el = 0). false: rigid body with inertia_b.
  bool internal_motion = false;
  GroInternalConfig internal = gro_default_internal_config();
  // ---- integration and time
  AmbConfig amb;                 ///< frame_s is set to the tick
  uint64_t tick_us = kGroTickUs;
  uint64_t seed = 0;
};

/// Counters of what the simulator did with the frames it received.
struct GroFrameCounters {
  uint64_t received = 0;  ///< frames passed to on_frame()
  uint64_t applied = 0;   ///< actuator / hardware frames acted on
  uint64_t ignored = 0;   ///< from a node that does not own that drive electronics this tick
  uint64_t bad = 0;       ///< wrong DLC or an id the simulator does not know in its command / sensor bands
  uint64_t rejected = 0;  ///< actuator / hardware frames with a field outside its gro.dbc range: never applied
  uint64_t foreign = 0;   ///< valid frames not addressed to the simulator (telemetry, node-to-node)
};

class GroSim : public SimModel {
 public:
  explicit GroSim(const GroSimConfig& cfg);
  GroSim(const GroSim&) = delete;
  GroSim& operator=(const GroSim&) = delete;

  void sensor_frames(uint64_t t_us, std::vector<CanFrame>& out) override;
  void on_frame(const CanFrame& f, uint64_t t_us) override;
  void propagate(uint64_t t0_us, uint64_t t1_us) override;
  std::vector<std::string> truth_columns() const override;
  void truth_row(std::vector<double>& row) const override;

  /// Fault of one device channel from simulation time t_us on (sensors: from the frame sampled at t_us; actuators:
  /// from the propagate() starting at t_us). device: "IRU1".."IRU6" (channels XA, XB, YA, YB, ZA, ZB), "FSS1".."FSS2"
  /// (heads), "CSS1".."CSS4", "TAM1".."TAM2" (params.axis 0..2 or all), "FHST1".."FHST2", "TACH1".."TACH4",
  /// "RW1".."RW4", "MTA1".."MTA3", "ACT1".."ACT8", "OAT1".."OAT4". mode: none, stuck, dead, biased, noisy,
  /// intermittent (sim::DeviceFault), and for RW also high_friction. Units of bias / sigma: the sensor's
  /// (gro_fault.hpp); RW N m of wheel torque; MTA A m^2 of coil dipole; thrusters relative thrust scale.
  /// Actuator semantics: dead = RW drive dead / MTA coil open / valve failed closed; stuck = RW duty frozen / MTA
  /// drive frozen / valve stuck open; biased = added torque / dipole / scale; noisy = per-tick Gaussian of sigma;
  /// intermittent = per tick with probability p the device is dead for that tick. Throws std::invalid_argument
  /// for an unknown device, number or mode, or invalid parameters.
  void schedule_fault(uint64_t t_us, const std::string& device, const std::string& mode,
                      const GroFaultParams& params = GroFaultParams{});

  // ---- truth and state access (tests, runner)
  const GroSimConfig& config() const { return cfg_; }
  double time_s() const { return t_s_; }
  Eigen::Quaterniond attitude() const;
  Eigen::Vector3d body_rate() const;
  Eigen::Vector4d wheel_momenta() const;              ///< L_mw_i, N m s
  Eigen::Vector4d wheel_speeds_relative() const;      ///< rad/s, relative to the body (what the tach counts)
  Eigen::Vector3d momentum_inertial() const;          ///< total angular momentum, GCI, N m s
  Eigen::Vector4d wheel_torques() const;              ///< N_mw_i with the inputs held now, N m
  Eigen::Vector3d mta_dipole_b() const;               ///< actual dipole in body (incl. fault additions), A m^2
  const GroFrameCounters& frame_counters() const { return frames_; }
  AmbCounters integrator_counters() const;
  const GroDriveSources& drive_sources() const { return sources_; }
  unsigned ace_control() const { return auth_control_; }
  const GroRwa& rwa() const { return rwa_; }
  const GroMta& mta() const { return mta_; }
  const GroThrusters& thrusters() const { return thr_; }
  const PrescribedAttitude& profile() const { return profile_; }
  /// Apparent Sun unit vector in body at the current time (what the Sun sensors see).
  Eigen::Vector3d sun_body() const;
  /// Geomagnetic field in body at the current time (T).
  Eigen::Vector3d field_body() const;
  bool in_shadow() const;
  /// I_T at the current time as the dynamics use it (internal motion: about the current CM), kg m^2.
  Eigen::Matrix3d inertia_b() const;
  /// Centre of mass, S/C coordinates, m (cm_sc_m without internal motion).
  Eigen::Vector3d cm_sc() const;
  /// L_SA + L_HGA + scanner momenta at the current time (body, N m s); 0 without internal motion.
  Eigen::Vector3d internal_momentum_b() const;
  /// Joint angles now (SA1, SA2, HGA boom, az, el).
  GroJointState joint_state() const;
  /// The internal-motion model (nullptr when internal_motion is off).
  const GroInternalMotion* internal_motion() const { return internal_.get(); }
  /// Spacecraft mass now (dry + propellant left), kg.
  double mass_kg() const { return mass_at(t_s_); }
  /// Propellant used since t = 0, kg.
  double propellant_used_kg() const { return prop_used_at(t_s_); }
  /// CM relative to the nominal CM (Table 4-1 origin), body, m: what the thruster lever arms are taken from.
  Eigen::Vector3d cm_offset_b() const { return cm_at(t_s_) - cfg_.cm_sc_m; }
  /// Position and velocity now (GCI J2000, m, m/s): the analytic orbit, or the integrated one after the first thrust.
  void orbit_state(Eigen::Vector3d& r_m, Eigen::Vector3d& v_m_s) const { orbit_rv(t_s_, r_m, v_m_s); }
  /// True from the first tick with thrust on: (r, v) are integrated (see the header comment).
  bool orbit_integrated() const { return translating_; }
  /// Mean thrust force of the last tick, body, N (zero when thrust_translation is off).
  const Eigen::Vector3d& thrust_force_b() const { return thr_force_held_; }
  /// TDRS position (sim/env/tdrs.hpp), GCI J2000, m, at the current time.
  Eigen::Vector3d tdrs_gci(TdrsId id) const;
  /// SCLK seconds (with fraction) at t = 0.
  double sclk_epoch_s() const { return sclk0_int_ + sclk0_frac_; }

  /// Wall-clock cost split for the benchmark (steady clock, seconds; the simulator is not flight code):
  /// integrate = propagate()'s integration, of which env_in_integrate went to the environment torques
  /// evaluated in the derivative; env = the per-tick profile (orbit, Sun/Moon, field) outside it;
  /// devices = sensor sampling and frame packing, command decoding, drives and thruster electronics.
  struct CostSplit {
    double integrate_s = 0.0, env_in_integrate_s = 0.0, env_s = 0.0, devices_s = 0.0;
    uint64_t torque_evaluations = 0;
  };
  const CostSplit& cost_split() const { return cost_; }

 private:
  mutable CostSplit cost_;
  struct Env {
    double t = -1.0;
    Eigen::Vector3d r = Eigen::Vector3d::Zero(), v = Eigen::Vector3d::Zero();
    Eigen::Vector3d sun_pos = Eigen::Vector3d::UnitX(), moon_pos = Eigen::Vector3d::UnitY();
    Eigen::Vector3d sun_sc = Eigen::Vector3d::UnitX();   ///< geometric S/C -> Sun unit (GCI)
    Eigen::Vector3d sun_app = Eigen::Vector3d::UnitX();  ///< apparent S/C -> Sun unit (GCI)
    Eigen::Vector3d v_obs = Eigen::Vector3d::Zero();     ///< V_E + V_S (aberration; zero when off)
    Eigen::Vector3d b_gci = Eigen::Vector3d::Zero();     ///< T
    double sunlit = 1.0;
  };
  struct Torques {
    Eigen::Vector3d gg = Eigen::Vector3d::Zero(), aero = Eigen::Vector3d::Zero(), srp = Eigen::Vector3d::Zero(),
                    mag = Eigen::Vector3d::Zero(), res = Eigen::Vector3d::Zero(), thr = Eigen::Vector3d::Zero(),
                    wheels = Eigen::Vector3d::Zero();
  };
  struct Kinematics {
    Eigen::Quaterniond q_ib;
    Eigen::Vector3d omega_b;
    Eigen::Vector4d L_mw;
    Eigen::Vector3d theta_b;  ///< integral of w_B since t = 0
    Eigen::Vector4d phi_rel;  ///< wheel angles relative to the body since t = 0
  };
  enum class Dev { kIru, kFss, kCss, kTam, kFhst, kTach, kRw, kMta, kThr };
  struct ScheduledFault {
    uint64_t t_us;
    Dev dev;
    int index;  // 0-based
    std::string mode;
    DeviceFault fault;
    int axis;
    bool high_friction;
  };
  struct ActuatorFault {
    DeviceFault f;
    bool high_friction = false;
  };

  // environment
  Eigen::Vector3d sun_moon(double t, Eigen::Vector3d& moon) const;
  Env env_at(double t, bool with_moon) const;
  Eigen::Vector3d field_gci(const Eigen::Vector3d& r, double t) const;
  // internal motion
  GroJointState joints_now() const;                    // from the drive positions
  const GroMassProperties& mass_props(double t) const; // cached per t
  GroArticulation articulation_at(double t) const;
  Eigen::Vector3d cm_at(double t) const;
  // propellant and translation (D-130, D-131)
  double prop_used_at(double t) const;                 // linear over the current tick
  double mass_at(double t) const { return cfg_.dry_mass_kg + cfg_.propellant_kg - prop_used_at(t); }
  Eigen::Matrix3d inertia_at(double t) const;          // I_T with the propellant taken out (mass_active_)
  void orbit_rv(double t, Eigen::Vector3d& r, Eigen::Vector3d& v) const;
  void start_translation(double t0);                   // augment the state with (r, v) at the tick start
  // state
  Kinematics kin() const;
  Kinematics kin_of(double t, const Eigen::VectorXd& y) const;
  /// The one torque assembly: each external torque apart (body, N m) at time t with attitude q_ib and the inputs held
  /// over the current tick; sources orbit_rv(t), field_gci(r, t), sun_moon(t). Torques::wheels is not set.
  Torques torques_at(double t, const Eigen::Quaterniond& q_ib) const;
  Eigen::Vector3d external_torque(double t, const GroAttitudeState& x) const;  // the sum, for the integrator
  Torques torques_now() const;                                                 // at t_s_ with the wheels, for truth
  Eigen::Vector4d wheel_torque_vec(const Eigen::Vector4d& s_rel) const;
  Eigen::VectorXd derivative(double t, const Eigen::VectorXd& y) const;
  // per tick
  void apply_faults(uint64_t t_us);
  void draw_actuator_faults(double t0);  // per-tick noisy / intermittent actuator faults
  void latch_commands(double t0, double t1);
  void apply_hw(unsigned group, unsigned mask, unsigned value);
  void init_drives();            // the drives at t = 0 (gro_sim_drives.cpp)
  void step_drives(double dt);  // the SA and HGA drives over one tick of dt seconds (gro_sim_drives.cpp)
  bool update_held_inputs(double t0, double t1);
  void integrate(double t0, double t1);
  // frames
  void push_sensors_every(uint64_t k, const Env& e, const Kinematics& s, std::vector<CanFrame>& out);
  void push_sensors_odd(uint64_t k, const Env& e, const Kinematics& s, std::vector<CanFrame>& out);
  Eigen::Vector3d coil_dipoles() const;  // per coil, incl. fault additions

  GroSimConfig cfg_;
  double tick_s_;
  // models
  OrbitJ2 orbit_;
  AppCEphemeris eph_;
  IgrfField igrf_;
  Eigen::Matrix3d prec_;  // J2000 -> mean of date at the epoch
  Eclipse eclipse_;
  SurfaceModel surfaces_;
  GroDynamics dyn_;
  PrescribedAttitude profile_;
  std::unique_ptr<AmbIntegrator> amb_;
  mutable std::unique_ptr<Lagrange5Interpolator> sunmoon_;
  GroIru iru_;
  GroFss fss_;
  GroCss css_;
  GroTam tam_;
  GroTach tach_;
  fhst::StarCatalog catalog_;
  std::array<std::unique_ptr<fhst::StarTracker>, 2> fhst_;
  std::array<Rng, 2> fhst_rng_;
  GroRwa rwa_;
  GroMta mta_;
  GroThrusters thr_;
  Rng act_fault_rng_;
  TdrsEphemeris tdrs_;
  std::unique_ptr<GroInternalMotion> internal_;
  mutable double mp_t_ = std::numeric_limits<double>::quiet_NaN();
  mutable GroMassProperties mp_;
  // state
  Eigen::VectorXd y_;  // dynamics: 11 + 3 + 4; prescribed: 4 + 4; then (r, v) at rv_ once translating_
  bool translating_ = false;
  Eigen::Index rv_ = 0;
  bool restart_needed_ = false;  // the state was augmented: the integrator restarts at the tick start
  J2Field gravity_;
  // the (r, v) of the derivative evaluation in progress (torques_at inside the integrator)
  mutable bool rv_eval_ = false;
  mutable Eigen::Vector3d r_eval_ = Eigen::Vector3d::Zero(), v_eval_ = Eigen::Vector3d::Zero();
  // propellant: used up to the current tick start, flow held over the tick
  double prop_used0_ = 0.0, mdot_held_ = 0.0, tick_t0_ = 0.0;
  bool mass_active_ = false;  // some propellant used: the mass properties follow it
  Eigen::Vector3d thr_force_held_ = Eigen::Vector3d::Zero();  // body, N, mean over the tick
  double t_s_ = 0.0;
  Env env_;            // at t_s_
  bool started_ = false;
  // held inputs over the current tick
  Eigen::Vector3d mta_dipole_held_ = Eigen::Vector3d::Zero();  // body
  Eigen::Vector3d thr_torque_held_ = Eigen::Vector3d::Zero();
  Eigen::Vector4d coulomb_sign_ = Eigen::Vector4d::Zero();     // +-1, or 0 = held at rest
  Eigen::Vector4d wheel_extra_torque_ = Eigen::Vector4d::Zero();
  double sunlit_held_ = 1.0;
  Eigen::VectorXd held_key_;  // every held input of the last tick (change detection for the rebase)
  std::array<double, kGroThrusters> thr_scale0_{};
  // device sampling
  Eigen::Vector3d iru_theta_last_ = Eigen::Vector3d::Zero();
  std::array<double, kGroIruChannels> iru_bias_last_{};  ///< truth: per-channel rate bias of the last IRU sample
  Eigen::Vector4d tach_phi_last_ = Eigen::Vector4d::Zero();
  double iru_t_last_ = 0.0, tach_t_last_ = 0.0, fhst_t_last_ = 0.0;
  bool iru_first_ = true, tach_first_ = true, fhst_first_ = true;
  uint8_t tam_seq_[2] = {0, 0};
  uint8_t dpm_seq_ = 0;
  // faults
  std::vector<ScheduledFault> faults_;  // sorted by time, applied in order
  std::size_t fault_pos_ = 0;
  std::array<ActuatorFault, kGroRwaWheels> rw_fault_{};
  std::array<ActuatorFault, kGroTorquers> mta_fault_{};
  std::array<ActuatorFault, kGroThrusters> thr_fault_{};
  Eigen::Vector3d mta_extra_Am2_ = Eigen::Vector3d::Zero();  // per coil
  // commands
  std::vector<CanFrame> pending_;
  std::size_t schedule_pos_ = 0;  // next cfg_.command_schedule entry
  GroFrameCounters frames_;
  bool auth_seen_ = false, auth_tcm_ = false, auth_comm_ = false;
  unsigned auth_control_ = 0;
  unsigned auth_silent_ticks_ = 0;
  GroDriveSources sources_;
  // hardware levels (HW_CMD)
  bool hw_changed_ = false;
  bool css_en_[4] = {true, true, true, true};
  bool fss_en_ = true;
  bool tam_pwr_[2] = {true, true};
  bool act_llt_en_ = false, act_inhibit_ = false;
  bool oat_arm_ = false, oat_bank1_ = false, oat_bank2_ = false;
  // drive electronics: HGA gimbals (power = HW_CMD group 9) and solar arrays (gro_internal.hpp)
  GroHgaDrive hga_;
  std::array<GroSaDrive, 2> sa_{{GroSaDrive(0), GroSaDrive(0)}};
  double sclk0_int_ = 0.0, sclk0_frac_ = 0.0;
};

}  // namespace sim
