// GRO magnetic torquer assembly (MTA): three Ithaco torquer bars driven by the torque drive electronics (TDE,
// redundant sides A and B): command counts -> commanded dipole -> parallelogram hysteresis -> saturation -> dipole
// in body -> torque m x B; and the TDE's measured-dipole (DPM) counts.
//
// Spec: GRO seed 000 Sec 4.2.5.2 (4-57 D_CMD = S (I_CMD - Z); the MMS parallelogram hysteresis loop of Fig. 4-12
// as the rules 4-58a..c with the residual dipole D_r; |D_C| <= DP_SAT; 4-60 DP_sc = [T_coils] DP_acs; 4-59/4-62
// T = DP_sc x B_sc, "*" read as the cross product; demagnetisation not modelled), Sec 1.2.1.6 (max dipole
// 2000 A m^2, nominal residual < 20 A m^2), App. A.6 (torquer frame: 2-1-3 Euler from body, theta = 48.1842 deg
// about +Y, phi = 45 deg about +X, psi = 0; digest A), App. D (MTAnEN/DIS coil power, MAGFIGA/B TDE side, MO zero
// offset 0 counts); digest B sec 7.2 (V-MTA-1 sequence), digest I sec 1.1/1.2 and gro.dbc OBC_MTA/ACE_MTA/MTA_DPM
// (+-2047 counts of 1/XTDE = 0.97821 A m^2, XTDE = 1.02228; side bit 0 = A, 1 = B; MTA_ZERO_CMD).
// Requirements: GRO-4.2.5.2-R1, GRO-4.2.5.2-R2, GRO-4.2.5.2-R3, GRO-4.2.5.2-R4, GRO-1.2.1-R1.
//
// Frames and units: coil (torquer) axes c_k, k = 0..2 for MTA1..3, unit vectors in body; dipoles in A m^2 (signed
// along c_k); field B in tesla, body; torque N m, body.
//
// Model, per coil k, at every sampling (command(), and any change of power, side, fault):
//   I     = clamp(counts_k, -2047, 2047); I = Z_side if MTA_ZERO_CMD (C.MGTZ)
//   D_CMD = g_side S (I - Z_side)                        (4-57; g_side = side scale factor, 1 by default)
//   D_CMD = 0 if the coil is off, the coil is open (fault), or the selected TDE side has failed
//   D_CMD = value at the time of the fault for a stuck coil
//   play operator of half-width D_r (4-58):  D_C = D_CMD - D_r  if D_CMD - D_last >  D_r
//                                            D_C = D_CMD + D_r  if D_CMD - D_last < -D_r
//                                            D_C = D_last       otherwise
//   D_C = clamp(D_C, -DP_SAT, DP_SAT);  D_last <- D_C;  D_last starts at 0 (digest B [SUG])
// so the loop is the parallelogram: rising branch D_CMD - D_r, falling branch D_CMD + D_r, flat at +-DP_SAT; the
// remanence at zero command is +D_r after a positive excursion and -D_r after a negative one; a minor loop moves
// horizontally between the branches and never leaves them. The loop is rate-independent (repeating a sample
// changes nothing). With the +-2047-count range, |D_CMD| <= 2002.4 A m^2, so the largest dipole reachable through
// the bus is 2002.4 - D_r (1982.4 A m^2 for D_r = 20); DP_SAT = 2000 acts on direct D_CMD inputs and g_side > 1.
//   DP_b  = sum_k D_C,k c_k (4-60);  T_b = DP_b x B_b (4-62)
//   DPM_k = clamp(round(D_C,k XTDE), -2047, 2047) for the selected side (0 counts if that side has failed).
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>

#include "gro_icd_scales.h"

namespace sim {

constexpr int kGroTorquers = 3;
constexpr double kGroMtaXtde = 1.02228;                           ///< counts per A m^2 (seed Table 6-3, line 3159)
constexpr double kGroMtaCountLsbAm2 = 1.0 / kGroMtaXtde;          ///< 0.97821 A m^2 per count (S of 4-57)
// Kept as 1/XTDE = 0.97820557968... on purpose: gro.dbc's OBC_MTA/ACE_MTA/MTA_DPM factor 0.97821 is that value rounded
// to 5 digits (its own comment: "counts of 1/XTDE = 0.97821 A m2"); the hardware is XTDE (seed Table 6-3). Using the
// decimal factor would change every torquer dipole by 4.5e-6 relative (the truth's magnetic torque and the DPM
// counts). The check ties the two: the DBC factor must stay the rounding of 1/XTDE.
static_assert(GRO_ICD_OBC_MTA_MTORQ1_SCALE - kGroMtaCountLsbAm2 < 0.5e-5 &&
                  kGroMtaCountLsbAm2 - GRO_ICD_OBC_MTA_MTORQ1_SCALE < 0.5e-5 &&
                  GRO_ICD_ACE_MTA_MTORQ1_SCALE == GRO_ICD_OBC_MTA_MTORQ1_SCALE &&
                  GRO_ICD_MTA_DPM_DPM_X_SCALE == GRO_ICD_OBC_MTA_MTORQ1_SCALE,
              "gro.dbc MTORQn / DPM_n factor is 1/XTDE to 5 digits");
constexpr int kGroMtaMaxCounts = 2047;
constexpr double kGroMtaSaturationAm2 = 2000.0;                   ///< Sec 1.2.1.6 maximum dipole
constexpr double kGroMtaResidualAm2 = 20.0;                       ///< Sec 1.2.1.6 "< 20 A m^2": the bound [decision]
constexpr double kGroMtaThetaDeg = 48.1842;                       ///< App. A.6 baseline Euler angles
constexpr double kGroMtaPhiDeg = 45.0;
constexpr double kGroMtaPsiDeg = 0.0;

/// Device faults of one torquer (sim/devices/gro_fault.hpp did not exist when this model was written).
enum class GroMtaFault : std::uint8_t {
  kNone = 0,
  kOpen,   ///< coil open circuit: no current (the bar keeps its remanence)
  kStuck,  ///< drive stuck: D_CMD frozen at the value it had when the fault was set
};

/// Torquer axes in body from the App. A.6 2-1-3 Euler angles: the rows of M_B->MT = R3(psi) R1(phi) R2(theta).
std::array<Eigen::Vector3d, kGroTorquers> gro_torquer_axes(double theta_rad, double phi_rad, double psi_rad);

struct GroMtaConfig {
  GroMtaConfig();
  std::array<Eigen::Vector3d, kGroTorquers> axis_b;  ///< columns of [T_coils] (normalised by the constructor)
  double scale_Am2_per_count = kGroMtaCountLsbAm2;   ///< S
  std::array<double, 2> zero_counts{0.0, 0.0};       ///< Z per TDE side A, B (counts)
  std::array<double, 2> side_scale{1.0, 1.0};        ///< g per TDE side (scale-factor error)
  double residual_Am2 = kGroMtaResidualAm2;          ///< D_r
  double saturation_Am2 = kGroMtaSaturationAm2;      ///< DP_SAT
  int max_counts = kGroMtaMaxCounts;
  double dpm_counts_per_Am2 = kGroMtaXtde;           ///< measured-dipole encoding
  int dpm_max_counts = kGroMtaMaxCounts;
};

class GroMta {
 public:
  /// Throws std::invalid_argument for non-positive S/DP_SAT/XTDE, D_r outside [0, DP_SAT) or a zero axis.
  explicit GroMta(const GroMtaConfig& config = GroMtaConfig{});

  const GroMtaConfig& config() const { return config_; }

  /// One sampling of the TDE: latch the three commands (counts, clamped), the side (0 = A, 1 = B) and the
  /// zero-command bit, then apply (4-57), (4-58) and the saturation.
  void command(const std::array<std::int16_t, kGroTorquers>& counts, int tde_side, bool zero_command = false);
  /// One sampling with D_CMD given directly in A m^2 per coil (bypasses counts, power, side, faults: tests).
  void command_dipole(const Eigen::Vector3d& d_cmd_Am2);
  /// Coil power (MTA_PWR, App. D MTAnEN/DIS); default on. Resamples.
  void set_power(int coil, bool on);
  bool power(int coil) const { return power_[idx(coil)]; }
  void set_fault(int coil, GroMtaFault fault);
  GroMtaFault fault(int coil) const { return fault_[idx(coil)]; }
  /// Failure of a whole TDE side (0 = A, 1 = B): no current from it, its DPM reads 0. Resamples.
  void set_side_failed(int tde_side, bool failed);
  bool side_failed(int tde_side) const { return side_failed_[side_idx(tde_side)]; }
  /// Forget the magnetisation: D_last = D_C = 0 (initial state).
  void reset();

  int tde_side() const { return side_; }
  const std::array<int, kGroTorquers>& commanded_counts() const { return counts_; }
  /// D_CMD of the last sampling per coil (A m^2), after power/side/fault gating.
  const Eigen::Vector3d& commanded_dipoles() const { return d_cmd_; }
  /// D_C per coil after hysteresis and saturation (A m^2): the actual dipoles.
  const Eigen::Vector3d& coil_dipoles() const { return d_c_; }
  /// DP_sc = [T_coils] DP_acs (A m^2, body).
  Eigen::Vector3d dipole_b() const;
  /// T = DP_sc x B_sc (N m, body), B in tesla, body.
  Eigen::Vector3d torque_b(const Eigen::Vector3d& B_b_T) const;
  /// Measured dipole counts of the selected TDE side (MTA_DPM DPM_X/Y/Z).
  std::array<std::int16_t, kGroTorquers> dpm_counts() const;

  /// The play operator (4-58) plus saturation, pure: the next D_C from D_CMD and D_last.
  static double hysteresis(double d_cmd, double d_last, double d_r, double dp_sat);

 private:
  static std::size_t idx(int coil);
  static std::size_t side_idx(int side);
  double gated_command(std::size_t k) const;
  void sample();

  GroMtaConfig config_;
  std::array<int, kGroTorquers> counts_{};
  int side_ = 0;
  bool zero_ = false;
  std::array<bool, kGroTorquers> power_{true, true, true};
  std::array<GroMtaFault, kGroTorquers> fault_{};
  std::array<double, kGroTorquers> stuck_cmd_{};
  std::array<bool, 2> side_failed_{};
  Eigen::Vector3d d_cmd_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d d_c_ = Eigen::Vector3d::Zero();
};

}  // namespace sim
