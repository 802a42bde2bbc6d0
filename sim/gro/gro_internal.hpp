// GRO internal motion and mass properties: solar arrays, high-gain antenna (boom + az/el gimbals), scanning
// instruments; the time-varying inertia I_T(t), the centre of mass and the internal angular momenta that the
// equations of motion (gro_dynamics.hpp, 4-37/4-38) take through their hooks.
//
// Seed 000 Sec 2.2.4 (2.2.4.1 array angle and rate 2-14/2-15, 2.2.4.2 CM 2-16..2-18, 2.2.4.3 inertia 2-19/2-20,
// 2.2.4.4 internal momentum 2-21..2-23), Sec 4.2.1.6 (L_INT = L_mw + L_Si + L_TR + L_HGA + L_SA), Sec 4.2.3 (scanning
// instruments, Fig 4-2), Sec 1.1.2 Table P-1 (mass, inertia), App. A.10 / Sec 2.2.7 (HGA frame, az/el), App. B Table
// B-1 (geometry), fsw/icd/gro.dbc (OBC_SA / SA_POS, OBC_HGA / HGA_POS), digests A sec 2.4, 3.1, 3.6 and B sec 5.
// Requirements: GRO-2.2.4-R1, GRO-2.2.4.1-R1, GRO-2.1.1-R4, GRO-2.1.1-R11, GRO-2.1.1-R12, GRO-4.2.1.6-R5,
// GRO-4.2.1.6-R6, GRO-4.2.3-R1, GRO-B-R1.
//
// Frames and units: body = BCS axes; positions in S/C coordinates (App. A.2.2: BCS axes, origin fixed in the
// structure where Z meets the trunnion plane; Table B-1's frame), m; SI throughout, angles rad.
//
// Components (seed 2.2.4: B_0 main body, then the moving parts), each rigid, with mass m_j, CM r_j0 and inertia
// J'_j about its own CM in body-parallel axes, all given in the REFERENCE GEOMETRY (every joint angle 0):
//   SA1, SA2   solar-array wings at +Y / -Y (Table B-1 rows 10-13), hinge on the drive axis, joint axis -Y_B, angle
//              w1, w2 (= Table B-1's omega, Eq 2-14's alpha, SA_POS steps * 2 pi/16384): active normal (cos w, 0, sin w).
//   HGA boom   rotates about -Y_B through the root (1.71, 0, -1.07) by @ (Table B-1; reference geometry @ = 0 is the
//              boom along -Z_B; default @ = 49.7423 deg, App. A.10), boom direction (sin @, 0, -cos @).
//   HGA dish   dish + gimbal head at the boom end; turns with the boom and with the az/el gimbals about the gimbal
//              centre g on the boom line. ACS (antenna frame, digest A sec 2.7 matrix R-A): Z_A = boom direction,
//              Y_A = +Y_B, X_A = Y_A x Z_A. Gimbal rotation in ACS: G(a, e) = Rz(-a) Ry(-e) (azimuth outer, about
//              Z_A), so the line of sight G z_A = (-sin e cos a, sin e sin a, cos e)_A: a = atan2(T_Y, -T_X) (2-44),
//              e = acos(T_Z) (2-45). Resolver/stepper counts: 2^-13 rad (gro.dbc).
// Pose of a part: rotation R_j (reference -> current, body axes; the seed's C_j^T) and CM r_j:
//   arrays, boom  r_j = h_j + R_j (r_j0 - h_j)                      (2-16)
//   dish          p_g = h + R_boom (g0 - h),  R_d = R_boom R_g,  r_d = p_g + R_d (r_d0 - g0)   (the chain boom->gimbal)
// Mass properties (seed 2.2.4.2-2.2.4.3), M = sum m_j:
//   R_C = sum m_j r_j / M (2-17),  rho_j = r_j - R_C (2-18),
//   I_T = sum_j [ R_j J'_j R_j^T + m_j (|rho_j|^2 I - rho_j rho_j^T) ]   (2-19, 2-20), about R_C, body axes.
// Internal momentum (2-23), with w_j the rate of part j RELATIVE to the main body (digest A sec 2.4 flag: the EOM
// takes L_B = L_T - L_INT, w_B = I_T^-1 L_B, so the inertial rate would count w_B twice) and v_j = dr_j/dt relative to
// the body:
//   L_j = R_j J'_j R_j^T w_j + m_j rho_j x v_j
// For a single hinge v_j = w_j x (r_j - h_j) and this is exactly (2-23) m_j[(rho_j.d_j) I - d_j rho_j^T] w_j,
// d_j = r_j - h_j. It is exact, CM motion included: the total momentum about the moving CM is
// I_T w_B + sum_j L_j because sum_j m_j rho_j = 0 removes the dR_C/dt terms. So with these L_j the total-momentum EOM
// of gro_dynamics.hpp needs no dI/dt and no CM-rate term (GRO-4.2.1.6-R5). Signs: L_SA, L_HGA are ADDED to L_INT.
//
// Main body: the seed gives only the whole spacecraft (Table P-1: mass, I about the CM). By default the main body is
// derived so that at the reference configuration (arrays at index w = 0, boom at @ = 49.7423 deg, az = el = 0) the
// total is exactly Table P-1 with the CM at cm_ref_sc_m: m_0 = M - sum m_j, r_0 = (M R_C0 - sum m_j r_j)/m_0,
// J'_0 = I_P1 - sum_j J_j - m_0 (|rho_0|^2 I - rho_0 rho_0^T). It must come out positive definite and satisfy the
// triangle inequalities (checked; std::invalid_argument otherwise). It can also be given directly.
//
// ESTIMATES (the seed gives no part masses, inertias, hinges or array size; decision, see the report):
//   total mass 15 694 kg (Table P-1 "maximum weight", the BOL-maximum state whose inertia the table gives);
//   CM at the reference configuration: S/C origin (as the surface-torque default, D-053);
//   each array wing 60 kg, a flat plate 5.66 m (along Y) x 3.36 m (19.00 m^2 = Table B-1), CM at Table B-1's centroid
//   (0, +-7.82, 0) on the drive axis, hinge (0, +-1.82, 0) on the body face; outer edge at 10.65 m (21.3 m span);
//   HGA boom 25 kg, uniform rod root -> gimbal 5.60 m; dish + gimbal head 40 kg, disc D = 1.518 m (1.81 m^2 =
//   pi D^2/4), CM 5.87 m along the boom (Table B-1 rim centroid), gimbal centre 5.60 m along the boom;
//   scanning instruments (OSSE, two tape recorders): magnitudes TBD in the seed, default 0 and disabled.
//
// Drives (gro.dbc semantics; GroSim's drive electronics, sim/gro/gro_sim_drives.cpp; the HGA stop counts are the
// largest whole steps inside 200 / 110 deg, not digest I's 28596 / 15729, which lie 0.5 and 1.5 steps beyond them):
//   GroSaDrive   stepper, 2 pi/16384 rad/step, travel +-4574 steps (SAMOVE <= 1.754 rad), MODESA 0 stop / 3 move to the
//                signed target / 4 index (to step 0), period 4 * 2^code ms (code 0..7), SAON; INDEXED = step 0,
//                LIMIT = |step| >= 4574. DIR_NEG is kept but the signed target decides the direction (decision).
//   GroHgaDrive  az/el steppers, 2^-13 rad/step, ANTCON "steps to move in the next 128 ms": a command moves the
//                gimbal once (the next advance), with CMDANT and HGA power; clamped at the mechanical stops
//                +-200 deg / +-110 deg (the largest whole step inside: 28595 / 15727 steps).
//   For the EOM the motion over a tick is linear: angle(t) = angle0 + rate (t - t0), rate = steps moved * step / dt
//   (set_motion); the angle is continuous, the rate (and L_INT) changes only at tick boundaries.
//
// NOT modelled here: the HGA's TDRS tracking law (seed 2.2.7, which supplies the az/el rates in the Profile); array
// or boom flexibility; drive-motor reaction torques beyond the rigid-body momentum exchange; HGA boom deployment
// commands (the boom angle is an input, fixed by default); mass change by propellant use.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <functional>
#include <string>
#include <vector>

#include "env/surface_torques.hpp"

#include "gro_icd_scales.h"

namespace sim {

/// One rigid part of the spacecraft in the reference geometry (every joint angle 0).
struct GroBodyPart {
  std::string name;
  double mass_kg = 0.0;                                     ///< >= 0 (0: the part is absent)
  Eigen::Vector3d cm_ref_sc_m = Eigen::Vector3d::Zero();    ///< r_j0, S/C coordinates
  Eigen::Matrix3d inertia_ref_b = Eigen::Matrix3d::Zero();  ///< J'_j about its own CM, body-parallel axes (PSD)
};

/// Scanning instrument of seed 4.2.3: L_Si = S L_Si U_SBi, S = +1 in odd and -1 in even scan intervals.
struct GroScanInstrument {
  std::string name;
  bool enabled = false;                                  ///< user option (GRO-4.2.1.6-R6)
  Eigen::Vector3d axis_b = Eigen::Vector3d::UnitY();     ///< U_SBi, unit (normalised on construction)
  double momentum_Nms = 0.0;                             ///< L_Si (TBD in the seed)
  double t_on_s = 0.0;                                   ///< t_on: turn-on time (simulation time)
  double t_scan_s = 120.0;                               ///< t_scan: one complete scan, > 0
};

/// Sign S of Fig 4-2 at time t: 0 before t_on, else +1 if X = floor((t - t_on)/t_scan) + 1 is odd, -1 if even.
/// (The printed X = MOD(t - t_on, t_scan) + 1 is a real number; digest B sec 5 reconstruction.)
int gro_scan_sign(double t_s, double t_on_s, double t_scan_s);
/// L_Si of one instrument at t, body axes (zero when disabled).
Eigen::Vector3d gro_scan_momentum(const GroScanInstrument& s, double t_s);

/// m (|d|^2 I - d d^T): inertia of a point mass m at offset d (parallel-axis term of 2-20), kg m^2.
Eigen::Matrix3d gro_parallel_axis(double mass_kg, const Eigen::Vector3d& d_m);
/// Thin flat plate of mass m with its normal along x, side a along y and side b along z (about its centre).
Eigen::Matrix3d gro_plate_inertia_x_normal(double mass_kg, double a_y_m, double b_z_m);

/// Joint angles of the moving parts, rad.
struct GroJointState {
  double sa1_rad = 0.0;                         ///< w1 (SA1 at +Y), positive toward +Z_B
  double sa2_rad = 0.0;                         ///< w2 (SA2 at -Y)
  double hga_boom_rad = kGroHgaBoomDefaultRad;  ///< @, boom from -Z_B toward +X_B
  double hga_az_rad = 0.0;                      ///< a, about Z_A, + from -X_A toward +Y_A
  double hga_el_rad = 0.0;                      ///< e, from Z_A toward -X_A at a = 0
};

/// Joint rates, rad/s.
struct GroJointRates {
  double sa1 = 0.0, sa2 = 0.0, hga_boom = 0.0, hga_az = 0.0, hga_el = 0.0;
};

/// Linear motion between two joint states over [t0, t1] (t1 > t0): rates = (q1 - q0) / (t1 - t0).
GroJointRates gro_joint_rates_between(const GroJointState& q0, const GroJointState& q1, double dt_s);

struct GroInternalConfig {
  // ---- the whole spacecraft at the reference configuration (seed Table P-1)
  double total_mass_kg = 15694.0;
  Eigen::Matrix3d inertia_ref_b = Eigen::Matrix3d::Identity();  ///< I_T about the CM at reference_joints
  Eigen::Vector3d cm_ref_sc_m = Eigen::Vector3d::Zero();        ///< CM at reference_joints, S/C coordinates
  GroJointState reference_joints;                               ///< the configuration Table P-1 describes
  bool derive_main_body = true;  ///< true: main body from the totals above; false: `main_body` as given
  GroBodyPart main_body;         ///< used when derive_main_body = false (total mass = sum of the parts)
  // ---- solar arrays [0] = SA1 (+Y), [1] = SA2 (-Y)
  std::array<GroBodyPart, 2> solar_array;
  std::array<Eigen::Vector3d, 2> sa_hinge_sc_m;
  Eigen::Vector3d sa_axis_b = -Eigen::Vector3d::UnitY();  ///< joint axis (positive angle: +X_B toward +Z_B)
  // ---- high-gain antenna
  GroBodyPart hga_boom;                                   ///< reference: along -Z_B from the root
  GroBodyPart hga_dish;                                   ///< dish + gimbal head, reference: on the boom line
  Eigen::Vector3d hga_root_sc_m = Eigen::Vector3d(1.71, 0.0, -1.07);
  Eigen::Vector3d hga_boom_axis_b = -Eigen::Vector3d::UnitY();
  Eigen::Vector3d hga_gimbal_ref_sc_m = Eigen::Vector3d(1.71, 0.0, -1.07 - 5.60);  ///< g0 (reference geometry)
  // ---- scanning instruments (seed 4.2.3): OSSE, tape recorders 1 and 2
  std::vector<GroScanInstrument> scanners;
};

/// The estimates listed in the file comment with Table P-1 as the reference inertia.
GroInternalConfig gro_default_internal_config();

enum class GroPart { kMain = 0, kSa1, kSa2, kHgaBoom, kHgaDish };
constexpr int kGroPartCount = 5;

/// Pose of one part at a configuration (body axes; positions in S/C coordinates).
struct GroPartPose {
  double mass_kg = 0.0;
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();  ///< R_j: reference -> current (C_j^T of 2-16)
  Eigen::Vector3d cm_sc_m = Eigen::Vector3d::Zero();       ///< r_j(t)
  Eigen::Vector3d cm_rate_m_s = Eigen::Vector3d::Zero();   ///< dr_j/dt relative to the main body
  Eigen::Vector3d omega_rel_b = Eigen::Vector3d::Zero();   ///< w_j relative to the main body, rad/s
  Eigen::Matrix3d inertia_own_b = Eigen::Matrix3d::Zero(); ///< R_j J'_j R_j^T about r_j
  Eigen::Vector3d momentum_b = Eigen::Vector3d::Zero();    ///< L_j (2-23), about R_C, N m s
};

/// Mass properties and internal momenta at one configuration.
struct GroMassProperties {
  double mass_kg = 0.0;
  Eigen::Vector3d cm_sc_m = Eigen::Vector3d::Zero();       ///< R_C (2-17), S/C coordinates
  Eigen::Vector3d cm_rate_m_s = Eigen::Vector3d::Zero();   ///< dR_C/dt relative to the body
  Eigen::Matrix3d inertia_b = Eigen::Matrix3d::Zero();     ///< I_T about R_C (2-19)
  Eigen::Vector3d L_sa1_b = Eigen::Vector3d::Zero();       ///< N m s, body
  Eigen::Vector3d L_sa2_b = Eigen::Vector3d::Zero();
  Eigen::Vector3d L_hga_b = Eigen::Vector3d::Zero();       ///< boom + dish
  std::array<GroPartPose, kGroPartCount> parts;
  Eigen::Vector3d L_sa_b() const { return L_sa1_b + L_sa2_b; }
  /// Unit line of sight of the HGA (dish axis), body.
  Eigen::Vector3d hga_los_b = Eigen::Vector3d::UnitZ();
  /// Body -> ACS matrix (rows X_A, Y_A, Z_A in body; the seed's [R] of 2-42) for the current boom angle.
  Eigen::Matrix3d hga_acs_from_body = Eigen::Matrix3d::Identity();
};

class GroInternalMotion {
 public:
  /// Validates (masses >= 0, part inertias symmetric PSD, unit joint axes, the derived main body PD and physical)
  /// and throws std::invalid_argument.
  explicit GroInternalMotion(const GroInternalConfig& cfg = gro_default_internal_config());

  const GroInternalConfig& config() const { return cfg_; }
  /// The main body actually used (derived or given).
  const GroBodyPart& main_body() const { return main_; }
  double total_mass_kg() const { return mass_; }

  /// Mass properties and L_SA, L_HGA at joint angles q moving at `rates`.
  GroMassProperties evaluate(const GroJointState& q, const GroJointRates& rates = GroJointRates{}) const;

  // ---- time-dependent motion: q(t) = q0 + rates (t - t0) (set by the simulator each tick)
  void set_motion(double t0_s, const GroJointState& q0, const GroJointRates& rates);
  void hold(const GroJointState& q) { set_motion(0.0, q, GroJointRates{}); }
  GroJointState joints(double t_s) const;
  const GroJointRates& rates() const { return rates_; }
  GroMassProperties at(double t_s) const { return evaluate(joints(t_s), rates_); }
  Eigen::Matrix3d inertia(double t_s) const { return at(t_s).inertia_b; }
  Eigen::Vector3d cm_sc(double t_s) const { return at(t_s).cm_sc_m; }
  /// L_Si + L_TR: the enabled scanning instruments (4.2.3), body.
  Eigen::Vector3d scan_momentum(double t_s) const;
  /// L_Si + L_TR + L_HGA + L_SA at t: the L_other of gro_dynamics.hpp, body, N m s.
  Eigen::Vector3d momentum(double t_s) const;
  /// Hooks for GroDynamics::set_inertia_function / set_internal_momentum_function (capture this object: it must
  /// outlive the dynamics).
  std::function<Eigen::Matrix3d(double)> inertia_function() const;
  std::function<Eigen::Vector3d(double)> momentum_function() const;

  /// The surface-model angles (Table B-1 omega1, omega2, @) of a configuration.
  static GroArticulation articulation(const GroJointState& q);

 private:
  GroMassProperties evaluate_parts(const GroJointState& q, const GroJointRates& rates,
                                   const GroBodyPart& main) const;

  GroInternalConfig cfg_;
  GroBodyPart main_;
  double mass_ = 0.0;
  Eigen::Matrix3d acs_ref_ = Eigen::Matrix3d::Identity();  // columns X_A, Y_A, Z_A at @ = 0 (body)
  double t0_ = 0.0;
  GroJointState q0_;
  GroJointRates rates_;
};

// ------------------------------------------------------------------------------------------------ drives

/// OBC_SA / ACE_SA fields of one array (gro.dbc).
struct GroSaDriveCommand {
  unsigned mode = 0;      ///< MODESA: 0 stop, 3 move, 4 index; anything else stops
  bool dir_neg = false;   ///< SAnNEG (kept; the signed target decides the direction)
  unsigned per_code = 4;  ///< step period 4 * 2^code ms, code 0..7 (default 4 = 64 ms)
  bool on = true;         ///< SAON
  int target_steps = 0;   ///< signed, clamped to the travel
};

/// One solar-array drive (stepper), the semantics of gro.dbc / digest I (see the file comment).
class GroSaDrive {
 public:
  /// 2 pi/16384 rad per step, as gro.dbc's OBC_SA/SA_POS comments state: its SAn_TARGET/SAn_POS factor 0.000383495 is
  /// this value rounded (3.8349519697e-4); the model keeps the exact step (the decimal would move the arrays by
  /// 5.1e-7 relative, changing the truth's SA angles, CSS shadowing and the inertia with internal motion).
  static constexpr double kStepRad = 2.0 * 3.14159265358979323846 / 16384.0;
  static_assert(GRO_ICD_SA_POS_SA1_POS_SCALE - kStepRad < 0.5e-9 && kStepRad - GRO_ICD_SA_POS_SA1_POS_SCALE < 0.5e-9 &&
                    GRO_ICD_OBC_SA_SA1_TARGET_SCALE == GRO_ICD_SA_POS_SA1_POS_SCALE &&
                    GRO_ICD_ACE_SA_SA1_TARGET_SCALE == GRO_ICD_SA_POS_SA1_POS_SCALE,
                "gro.dbc SA factor is 2 pi/16384 to 6 digits");
  static constexpr int kTravelSteps = 4574;

  explicit GroSaDrive(int position_steps = 0);
  void command(const GroSaDriveCommand& c);
  /// MODESA = 0 (e.g. when the drive electronics change source).
  void stop() { cmd_.mode = 0; }
  /// Steps toward the goal for dt seconds (whole periods, the remainder carried); returns the signed steps moved.
  int advance(double dt_s);

  int position_steps() const { return pos_; }
  double angle_rad() const { return pos_ * kStepRad; }
  const GroSaDriveCommand& last_command() const { return cmd_; }
  bool on() const { return cmd_.on; }
  bool moving() const { return moving_; }
  bool indexed() const { return pos_ == 0; }
  bool at_limit() const { return pos_ >= kTravelSteps || pos_ <= -kTravelSteps; }
  double step_period_s() const;
  /// Mean rate over the last advance (rad/s, signed; 0 before any).
  double rate_rad_s() const { return rate_; }

 private:
  int pos_ = 0;
  GroSaDriveCommand cmd_;
  bool moving_ = false;
  double carry_s_ = 0.0;
  double rate_ = 0.0;
};

/// The HGA az/el gimbal drives (OBC_HGA / HGA_POS, gro.dbc).
class GroHgaDrive {
 public:
  /// 2^-13 rad per step = resolver count (RPC), as gro.dbc's OBC_HGA/HGA_POS comments state: its ANAZ/AZRES factor
  /// 0.00012207 is 2^-13 = 1.220703125e-4 rounded; the model keeps the exact binary step (the decimal would move the
  /// gimbals by 2.6e-5 relative, changing the truth's HGA angles and, with internal motion, the dynamics).
  static constexpr double kStepRad = 1.0 / 8192.0;
  static_assert(GRO_ICD_HGA_POS_AZRES_SCALE - kStepRad < 0.5e-8 && kStepRad - GRO_ICD_HGA_POS_AZRES_SCALE < 0.5e-8 &&
                    GRO_ICD_HGA_POS_ELRES_SCALE == GRO_ICD_HGA_POS_AZRES_SCALE &&
                    GRO_ICD_OBC_HGA_ANAZ_SCALE == GRO_ICD_HGA_POS_AZRES_SCALE &&
                    GRO_ICD_OBC_HGA_ANEL_SCALE == GRO_ICD_HGA_POS_AZRES_SCALE,
                "gro.dbc HGA factor is 2^-13 to 5 digits");
  static constexpr int kAzStopSteps = 28595;  ///< floor(200 deg / 2^-13 rad)
  static constexpr int kElStopSteps = 15727;  ///< floor(110 deg / 2^-13 rad)

  /// max_steps_per_advance: 0 = no drive limit (the OBC's LIM4 limits the commands); else |steps| clamped to it.
  explicit GroHgaDrive(int az_steps = 0, int el_steps = 0, int max_steps_per_advance = 0);
  void set_power(bool on) { power_ = on; }
  bool powered() const { return power_; }
  /// ANAZ, ANEL, CMDANT: steps to move during the next advance only.
  void command(int az_steps, int el_steps, bool cmdant);
  /// Applies the pending command (if powered and CMDANT), clamps at the stops, clears it; returns steps moved.
  std::array<int, 2> advance(double dt_s);

  int az_steps() const { return pos_[0]; }
  int el_steps() const { return pos_[1]; }
  double az_rad() const { return pos_[0] * kStepRad; }
  double el_rad() const { return pos_[1] * kStepRad; }
  /// Mean rates over the last advance, rad/s.
  double az_rate_rad_s() const { return rate_[0]; }
  double el_rate_rad_s() const { return rate_[1]; }
  bool az_pos_stop() const { return pos_[0] >= kAzStopSteps; }
  bool az_neg_stop() const { return pos_[0] <= -kAzStopSteps; }
  bool el_pos_stop() const { return pos_[1] >= kElStopSteps; }
  bool el_neg_stop() const { return pos_[1] <= -kElStopSteps; }

 private:
  std::array<int, 2> pos_{{0, 0}};
  std::array<int, 2> cmd_{{0, 0}};
  std::array<double, 2> rate_{{0.0, 0.0}};
  bool cmdant_ = false;
  bool power_ = true;
  int max_steps_ = 0;
};

// ------------------------------------------------------------------------------------------------ 2.2.4.1

/// Eq 2-14: array angle from the Sun direction in body, alpha = atan2(S_z, S_x) limited to +-limit (default 90 deg;
/// atan2 then clamp, digest A sec 2.4). A zero vector gives 0.
double gro_sa_sun_angle(const Eigen::Vector3d& sun_b, double limit_rad = 1.5707963267948966);

struct GroSaTrackerConfig {
  double max_rate_rad_s = GroSaDrive::kStepRad / 0.064;  ///< alpha_dot_M (TBD; default the drive's 64 ms rate)
  double limit_rad = 1.5707963267948966;                 ///< +-90 deg
  bool fixed = false;                                    ///< bypass flag: hold fixed_angle_rad, rate 0
  double fixed_angle_rad = 0.0;
};

/// Profile-side array pointing of seed 2.2.4.1: angle 2-14, rate by differencing 2-15 clamped to alpha_dot_M, the
/// angle then moved at the clamped rate (so it lags when the Sun moves faster), or the fixed-angle bypass.
class GroSaSunTracker {
 public:
  explicit GroSaSunTracker(const GroSaTrackerConfig& cfg = GroSaTrackerConfig{}, double angle0_rad = 0.0);
  /// One step of dt > 0 seconds with the Sun direction in body; returns the new angle.
  double update(const Eigen::Vector3d& sun_b, double dt_s);
  double angle_rad() const { return angle_; }
  double rate_rad_s() const { return rate_; }

 private:
  GroSaTrackerConfig cfg_;
  double angle_ = 0.0;
  double rate_ = 0.0;
};

}  // namespace sim
