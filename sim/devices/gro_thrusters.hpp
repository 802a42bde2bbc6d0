// GRO thrusters and their propulsion electronics (PE): attitude control thrusters ACT 1..8 and orbit adjust
// thrusters OAT A..D; valve commands -> trapezoidal thrust -> force (body) and torque about the current centre of
// mass; impulse, valve-time and propellant counters. Also the drive electronics' command-source selection.
//
// Spec: GRO seed 000 Sec 4.2.5.3 (ACT: 22.241 N, primary set 1-4; trapezoid t_s -> t_1 rise, t_2 -> t_f decay,
// user-set, may be 0; scale factor S_i; thrust direction from theta_i and the cant phi = 29 deg with misalignments
// dA, dE; theta_i = theta, 180 - theta, 180 + theta, -theta for 1/5, 2/6, 3/7, 4/8, theta = 0; N_T = R x F_B summed
// over the firing thrusters, R from Table 4-1), Sec 4.2.5.4 (OAT: 444.822 N, same trapezoid, direction
// (-sin a dA + cos a dE, cos a dA + sin a dE, 1), a = 0, 180, 90, 270 deg for A, B, C, D), Table 4-1 (locations),
// Sec 1.2.1.8 (BOL/EOL thrust, 1 deg misalignment and 1.9 cm CG offset 3-sigma: inputs here), Sec 1.2.2 (thruster
// drive inhibit); digest B sec 7.3-7.5 (OCR: ACT row 1 "Delta a" = dA; OAT row 2 "cos a dE" = sin a dE;
// short pulse rule), digest I sec 1.2 / sec 3.2 and gro.dbc OBC_ACT/ACE_ACT (valve mask, on-time 1 ms/count, a new
// ACT_SEQ starts a pulse; LLT_EN, INHIBIT) and OBC_OAT/ACE_OAT (ICNTL fire bits, ARM, BANK1 = OATs 1-2 = A, B
// (pitch), BANK2 = OATs 3-4 = C, D (roll), OAT_INHIBIT, CHL enables, backup timer 0.128 s/count, 65535 = no
// change); digest E sec 5.2.4.1 (OAT 1..4 = A..D, banks).
// Requirements: GRO-4.2.5.3-R1, GRO-4.2.5.3-R2, GRO-4.2.5.3-R3, GRO-4.2.5.3-R4, GRO-4.2.5.3-R5, GRO-4.2.5.4-R1,
// GRO-1.2.1-R1, GRO-1.2.1.8-R1, GRO-1.2.2-R2.
//
// Frames and units: body frame (BCS); positions in m from the Table 4-1 origin (the nominal centre of mass); the
// current centre of mass cg_b is an input in the same coordinates; force N, torque N m about cg_b, time s (one
// simulation time base, monotonic), impulse N s, propellant kg.
// Indices: 0..7 = ACT 1..8 (valve-mask bit n-1), 8..11 = OAT A..D = OAT 1..4 (ICNTL/CHL bit n-1).
//
// Thrust of thruster i (normalised level l in [0, 1], F = S_i F_nom,i l):
//   valve opened at t_o with level l0 (l0 > 0 if still in tail-off): ramp reference t_r = t_o - l0 t_rise
//   t <= t_c (valve closes at t_c):  l = clamp((t - t_r) / t_rise, 0, 1)        (t_rise = 0: a step at t_r)
//   t >  t_c:                        l = max(0, l(t_c) - (t - t_c) / t_fall)    (t_fall = 0: 0 at once)
// For a full pulse of on-time T = t_c - t_o >= t_rise this is the seed's trapezoid (t_1 = t_o + t_rise,
// t_f = t_c + t_fall), impulse F (T + (t_fall - t_rise) / 2). A short pulse (T < t_rise) ramps up to
// l = T / t_rise and then decays at the same slope 1 / t_fall (digest B [SUG]). A restart while the thrust is
// non-zero continues from the current level, so back-to-back commands give continuous firing.
// Direction (unit; cant phi_i, azimuth az_i; ACT: phi = 29 deg, az = theta_i; OAT: phi = 0, az = alpha):
//   u = normalise( cos az sin phi - sin az dA + cos az cos phi dE,
//                  sin az sin phi + cos az dA + sin az cos phi dE,
//                  cos phi - sin phi dE )
// (the seed's first-order expression, normalised so |F| = F exactly; the difference is O(d^2)).
//   F_b = sum F_i u_i,  T_b = sum (r_i - cg_b) x F_i u_i
//
// ACT PE (command_act, one call per received frame): the gate is LLT_EN and not INHIBIT; a closed gate closes
// every ACT valve at once. A frame with a new ACT_SEQ (or the first frame) (re)starts, for every thruster in the
// mask, a pulse of ON_TIME ms from the command time (ON_TIME 0 closes that valve); thrusters outside the mask
// keep their own running pulse. Repeating a seq does nothing. ROLL/PITCH/YAW_DIS and B_SIDE_SET are applied by
// the sending node (the mask already reflects them). With INHIBIT, the mask is reported as "would fire".
// OAT PE (command_oat): fire_i = ARM and BANK(i) and CHL(i) and ICNTL(i) and not OAT_INHIBIT and timer > 0,
// a level re-evaluated at every frame; the backup timer is loaded from TIMER_LOAD on a new OAT_SEQ (65535 = no
// change), counts down continuously and closes every OAT valve when it reaches 0 (at its exact expiry time).
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>

#include "gro_icd_scales.h"

namespace sim {

constexpr int kGroActs = 8;
constexpr int kGroOats = 4;
constexpr int kGroThrusters = kGroActs + kGroOats;
constexpr double kGroActThrustN = 22.241;          ///< Sec 4.2.5.3 (5 lbf)
constexpr double kGroOatThrustN = 444.822;         ///< Sec 4.2.5.4 (100 lbf)
constexpr double kGroActCantDeg = 29.0;            ///< Sec 4.2.5.3
constexpr double kGroActRiseS = 0.020;             ///< representative [decision]
constexpr double kGroActFallS = 0.040;
constexpr double kGroOatRiseS = 0.050;
constexpr double kGroOatFallS = 0.100;
constexpr double kGroActIspS = 220.0;              ///< representative hydrazine values [decision]
constexpr double kGroOatIspS = 230.0;
constexpr double kGroOatTimerLsbS = GRO_ICD_OBC_OAT_TIMER_LOAD_SCALE;  ///< 0.128 s per count (gro.dbc TIMER_LOAD)
static_assert(GRO_ICD_ACE_OAT_TIMER_LOAD_SCALE == kGroOatTimerLsbS, "gro.dbc: one TIMER_LOAD LSB for OBC and ACE");
/// TIMER_LOAD all ones (65535, 16 bits) = no change
constexpr std::uint16_t kGroOatTimerNoChange = static_cast<std::uint16_t>((1UL << GRO_ICD_OBC_OAT_TIMER_LOAD_BITS) - 1);
constexpr double kGroThrusterG0 = 9.80665;       ///< m/s^2, for Isp

/// Index of ACT n (1..8) and of OAT n (1..4 = A..D).
constexpr int gro_act(int n) { return n - 1; }
constexpr int gro_oat(int n) { return kGroActs + n - 1; }

/// Device faults of one thruster (sim/devices/gro_fault.hpp did not exist when this model was written).
/// Degraded performance is the scale factor S_i (GroThrusterSpec::scale), as in the seed.
enum class GroThrusterFault : std::uint8_t {
  kNone = 0,
  kFailedClosed,  ///< the valve never opens
  kStuckOpen,     ///< the valve stays open whatever the commands
};

struct GroThrusterSpec {
  Eigen::Vector3d position_b = Eigen::Vector3d::Zero();  ///< Table 4-1, m
  double azimuth_rad = 0.0;   ///< theta_i (ACT) or alpha (OAT), from +X_B toward +Y_B
  double cant_rad = 0.0;      ///< phi from +Z_B (ACT 29 deg, OAT 0)
  double misalign_lateral_rad = 0.0;  ///< dA
  double misalign_updown_rad = 0.0;   ///< dE
  double nominal_N = 0.0;     ///< F_i
  double scale = 1.0;         ///< S_i (hot > 1, under-performing < 1, failed 0)
  double rise_s = 0.0;        ///< t_1 - t_s
  double fall_s = 0.0;        ///< t_f - t_2
  double isp_s = 0.0;         ///< specific impulse for the propellant counter
};

/// ACT azimuth theta_i for thruster n (1..8) and the common angle theta (seed table: 1/5 theta, 2/6 180 - theta,
/// 3/7 180 + theta, 4/8 -theta).
double gro_act_azimuth_rad(int n, double theta_rad);

struct GroThrusterConfig {
  GroThrusterConfig();  ///< Table 4-1 positions, theta = 0, the nominal values above
  std::array<GroThrusterSpec, kGroThrusters> thruster;
  double oat_timer_lsb_s = kGroOatTimerLsbS;
};

/// One received OBC_ACT / ACE_ACT frame.
struct GroActCommand {
  std::uint8_t valve_mask = 0;     ///< bit n-1 = ACT n
  std::uint16_t on_time_ms = 0;
  std::uint8_t seq = 0;
  bool llt_en = false;
  bool inhibit = false;
};

/// One received OBC_OAT / ACE_OAT frame.
struct GroOatCommand {
  std::uint8_t icntl = 0;          ///< bit n-1 = OAT n fire/enabled
  bool arm = false;
  bool bank1 = false;              ///< OATs 1, 2 (A, B)
  bool bank2 = false;              ///< OATs 3, 4 (C, D)
  bool inhibit = false;
  std::uint8_t chl = 0;            ///< bit n-1 = OAT n enabled (CHL)
  std::uint16_t timer_load = kGroOatTimerNoChange;  ///< counts of 0.128 s
  std::uint8_t seq = 0;
};

class GroThrusters {
 public:
  /// Throws std::invalid_argument for negative thrust/scale/ramp times or non-positive Isp.
  explicit GroThrusters(const GroThrusterConfig& config = GroThrusterConfig{}, double t0_s = 0.0);

  const GroThrusterConfig& config() const { return config_; }
  const GroThrusterSpec& spec(int i) const { return config_.thruster[idx(i)]; }

  // ----------------------------------------------------------------------------------------------- inputs
  void set_cg_b(const Eigen::Vector3d& cg_b) { cg_b_ = cg_b; }  ///< centre of mass in Table 4-1 coordinates, m
  const Eigen::Vector3d& cg_b() const { return cg_b_; }
  void set_misalignment(int i, double lateral_rad, double updown_rad);
  void set_scale(int i, double scale);
  void set_fault(int i, GroThrusterFault fault, double t_s);
  GroThrusterFault fault(int i) const { return fault_[idx(i)]; }

  // ----------------------------------------------------------------------------------------------- PE
  void command_act(double t_s, const GroActCommand& cmd);
  void command_oat(double t_s, const GroOatCommand& cmd);
  /// Close every valve now (source change, digest I sec 3.2); stuck-open valves stay open.
  void abort_all(double t_s);
  /// Accumulate the counters up to t_s (>= the previous time; command_* and set_fault call it themselves).
  void advance_to(double t_s);
  double time() const { return t_now_; }

  // ----------------------------------------------------------------------------------------------- outputs
  /// Unit thrust direction of thruster i in body.
  const Eigen::Vector3d& direction_b(int i) const { return dir_[idx(i)]; }
  /// Thrust magnitude S_i F_i l(t) (N), valid for t >= time().
  double thrust_N(int i, double t_s) const;
  Eigen::Vector3d force_b(double t_s) const;   ///< sum of thrust vectors (N, body)
  Eigen::Vector3d torque_b(double t_s) const;  ///< about cg_b (N m, body)
  /// Exact impulse magnitude of thruster i over [t0, t1] (N s), t1 >= t0 >= time().
  double impulse_Ns(int i, double t0_s, double t1_s) const;
  /// Mean force and torque over [t0, t1] (impulse / duration): the zero-order hold for a lockstep tick.
  void mean_force_torque(double t0_s, double t1_s, Eigen::Vector3d& force_b, Eigen::Vector3d& torque_b) const;
  bool valve_open(int i) const;  ///< at time()

  // counters (up to time())
  double total_impulse_Ns(int i) const { return impulse_[idx(i)]; }
  double valve_open_time_s(int i) const { return open_time_[idx(i)]; }
  std::uint32_t pulse_count(int i) const { return pulses_[idx(i)]; }  ///< closed -> open transitions
  double propellant_kg(int i) const;
  double total_propellant_kg() const;

  // PE status (HW_STATUS)
  std::uint8_t act_last_fired_mask() const { return act_last_mask_; }
  std::uint8_t act_would_fire_mask() const { return act_would_fire_; }  ///< last new-seq mask while inhibited
  bool act_gate() const { return act_gate_; }
  double oat_timer_remaining_s(double t_s) const;
  bool oat_firing(int n) const;  ///< OAT n = 1..4 valve open at time()

 private:
  struct Pulse {
    bool any = false;     ///< a pulse record exists
    double t_ref = 0.0;   ///< ramp reference
    double t_open = 0.0;  ///< valve opened
    double t_close = 0.0; ///< valve closes (may be +inf)
  };
  static std::size_t idx(int i);
  double level(std::size_t i, double t) const;
  double level_integral(std::size_t i, double a, double b) const;
  void update_direction(std::size_t i);
  void open_valve(std::size_t i, double t, double t_close);
  void close_valve(std::size_t i, double t);
  bool is_open(std::size_t i, double t) const;
  void check_time(double t) const;

  GroThrusterConfig config_;
  std::array<Eigen::Vector3d, kGroThrusters> dir_;
  std::array<Pulse, kGroThrusters> pulse_{};
  std::array<GroThrusterFault, kGroThrusters> fault_{};
  std::array<double, kGroThrusters> impulse_{};
  std::array<double, kGroThrusters> open_time_{};
  std::array<std::uint32_t, kGroThrusters> pulses_{};
  Eigen::Vector3d cg_b_ = Eigen::Vector3d::Zero();
  double t_now_ = 0.0;
  bool act_have_seq_ = false;
  std::uint8_t act_seq_ = 0;
  bool act_gate_ = false;
  std::uint8_t act_last_mask_ = 0;
  std::uint8_t act_would_fire_ = 0;
  bool oat_have_seq_ = false;
  std::uint8_t oat_seq_ = 0;
  double oat_expiry_ = 0.0;  ///< backup timer reaches 0 (never loaded: expired)
};

// ------------------------------------------------------------------------------------------ source selection
/// Command source of one set of drive electronics; values = gro.dbc HW_STATUS PE_SOURCE.
enum class GroDriveSource : std::uint8_t { kNone = 0, kObc = 1, kAce = 2 };

struct GroDriveSources {
  GroDriveSource rwea = GroDriveSource::kObc;   ///< wheels
  GroDriveSource tde = GroDriveSource::kObc;    ///< torquers
  GroDriveSource sade = GroDriveSource::kObc;   ///< solar-array drives
  GroDriveSource pe_act = GroDriveSource::kObc;
  GroDriveSource pe_oat = GroDriveSource::kObc;
  GroDriveSource hgade = GroDriveSource::kObc;  ///< the ACE never drives the HGA
};

/// Digest I sec 3.2 from ACE_AUTH (CONTROL 0 = OBC, 1 = ACE wheels, 2 = ACE thrusters; TCM; COMM):
/// RWEA/TDE/SADE: CONTROL == 0 ? OBC : ACE; PE ACT: (CONTROL == 2 or TCM) ? ACE : (CONTROL == 0 ? OBC : none);
/// PE OAT: CONTROL == 0 ? OBC : (COMM ? ACE : none); HGADE: OBC. On a change the integrator zeroes the held
/// RW/MTA commands and calls GroThrusters::abort_all().
GroDriveSources gro_drive_sources(unsigned control, bool tcm, bool comm);

}  // namespace sim
