// GRO three-axis magnetometers (Schoenstedt fluxgate, 2 units) device model: field in body + torquer dipoles ->
// the 13-bit signed counts and saturation flags of frames TAM1 / TAM2 (fsw/icd/gro.dbc).
//
// Spec: seed 000 Sec 1.2.1.3 (10 V / 1600 mG, linearity +-0.02 % FS, noise < 6 mV peak to peak), Sec 4.2.4.6
// (H = B_mag + B_bias + B_coils in the magnetometer frame; B_mag = [SC2MAG][C] B_GCI; B_coils = [ETQCPL] m with the
// two-pole torquer-bar model (4-50)..(4-52); misalignment a rigid DCM, Euler order TBD but non-singular at 0),
// Sec 5.2.1.5 Table 5-2 (KB torquer -> magnetometer coupling, G/count; XTDE = 1.02228 count/(A m2)), ACE Table 6-3
// (CMS = -3.315e-4 G/count); digest B sec 6.6, digest C sec 2.6 (KB sign: the flight sum BE = B + KB MD cancels the
// coupling only if the true coupling is -KB), digest I sec 1.1 and K11/K12 (13-bit signed in int16, +-4095,
// saturation flag), decision D-048.
// Requirements: GRO-4.2.4.6-R1..R3, GRO-4.2.4-R1, GRO-1.2.1-R1.
//
// Frames and units: field B_b in body axes, tesla; torquer dipoles m in A m2 along torquer axes 1..3 (the MT frame
// of App. A.6: the quantities MTORQ / DPM count, the seed's M_cx, M_cy, M_cz); TAM axes = body nominally.
// Per sample, for each unit t in order 0, 1 and axis j in order x, y, z:
//   draws: z_n, z_f (normals), u_f (uniform), always, whatever power or fault
//   H   = body_to_tam (B_b + C_t m) + bias_t + sigma_t z_n            (C_t: coupling, T per A m2, body axes)
//   H_j = fault_perturb(fault_tj, H_j, z_f)                            (kBiased / kNoisy in tesla)
//   c   = round(H_j / LSB), LSB = CMS * 1e-4 T = -3.315e-8 T (so +B gives negative counts)
//   counts_j = clamp(c, -4095, 4095), SAT_j = (|c| >= 4095), if the unit is powered; else 0 and SAT 0
// Faults (sim/devices/gro_fault.hpp) act on the reported count and its SAT flag; TAMn_ON = the unit's power.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>

#include "core/rng.hpp"
#include "devices/gro_fault.hpp"
#include "gro_icd_scales.h"

namespace sim {

constexpr int kGroTams = 2;
constexpr double kGroTamLsbT = GRO_ICD_TAM1_TAM1_X_SCALE;            ///< CMS = -3.315e-8 T per count (gro.dbc)
constexpr double kGroTamCmsGaussPerCount = kGroTamLsbT * 1e4;         ///< CMS in G per count (Table 6-3: -3.315e-4)
static_assert(GRO_ICD_TAM1_TAM1_Y_SCALE == kGroTamLsbT && GRO_ICD_TAM1_TAM1_Z_SCALE == kGroTamLsbT &&
                  GRO_ICD_TAM2_TAM2_X_SCALE == kGroTamLsbT && GRO_ICD_TAM2_TAM2_Y_SCALE == kGroTamLsbT &&
                  GRO_ICD_TAM2_TAM2_Z_SCALE == kGroTamLsbT,
              "gro.dbc: one CMS for both magnetometers' axes");
/// The largest max_count a TAMn_X/Y/Z field (16-bit signed, gro.dbc) can carry.
constexpr int kGroTamFieldMaxCount = (1 << (GRO_ICD_TAM1_TAM1_X_BITS - 1)) - 1;
constexpr int kGroTamMaxCount = 4095;                                 ///< 13-bit signed register
constexpr double kGroXtdeCountsPerAm2 = 1.02228;                      ///< XTDE (Table 5-2)
/// 1-sigma noise per axis: "< 6 mV peak to peak" at 10 V / 1600 mG is 0.96 mG = 9.6e-8 T p-p, read as 6 sigma
/// (the bound taken at its value) [decision]: 1.6e-8 T, about 0.48 counts.
constexpr double kGroTamNoiseSigmaT = 6e-3 / (10.0 / 1.6) * 1e-4 / 6.0;

/// Table 5-2 KB (G per count of MD = XTDE * dipole), rows = field axis x, y, z, columns = torquer 1..3.
Eigen::Matrix3d gro_tam_kb_table();

/// True coupling C (T per A m2) from a flight KB table: C = -1e-4 * XTDE * KB (digest C sec 2.6 sign).
Eigen::Matrix3d gro_tam_coupling_from_kb(const Eigen::Matrix3d& kb_gauss_per_count,
                                         double xtde_counts_per_Am2 = kGroXtdeCountsPerAm2);

/// Seed (4-51) in SI: field (T) at the magnetometer of one torquer bar of commanded dipole m (A m2), with r the
/// vector from the bar centre to the magnetometer (m), d the vector from the - pole to the + pole (m, |d| > 0) and
/// K the seed's unitless constant (K M_c = d M):
///   B = 1e-7 (K / |d|) [ (r - d/2) / |r - d/2|^3 - (r + d/2) / |r + d/2|^3 ] m
Eigen::Vector3d gro_torquer_bar_field(const Eigen::Vector3d& r_m, const Eigen::Vector3d& d_m, double K,
                                      double dipole_Am2);

/// [ETQCPL] (T per A m2) of three bars: column i = gro_torquer_bar_field(r[i], d[i], K[i], 1).
Eigen::Matrix3d gro_torquer_coupling(const std::array<Eigen::Vector3d, 3>& r_m,
                                     const std::array<Eigen::Vector3d, 3>& d_m, const std::array<double, 3>& K);

/// [SC2MAG] from small misalignment angles (rad): rotation phi about X, then theta about the new Y, then psi about
/// the new Z (a 1-2-3 sequence, singular only at theta = +-90 deg): R3(psi) R2(theta) R1(phi), R_i the frame
/// rotations (R1(phi) = [[1,0,0],[0,c,s],[0,-s,c]], etc.). Identity at 0.
Eigen::Matrix3d gro_tam_misalignment(double phi_rad, double theta_rad, double psi_rad);

struct GroTamUnitConfig {
  GroTamUnitConfig();
  Eigen::Matrix3d body_to_tam = Eigen::Matrix3d::Identity();  ///< [SC2MAG]
  Eigen::Vector3d bias_T = Eigen::Vector3d::Zero();            ///< B_bias, TAM frame (0: Table 5-2 BB) [decision]
  Eigen::Matrix3d coupling_T_per_Am2;                          ///< C (default: from the Table 5-2 KB)
  double noise_sigma_T = kGroTamNoiseSigmaT;
  bool initial_power = true;
};

struct GroTamConfig {
  std::array<GroTamUnitConfig, kGroTams> units{};
  double lsb_T = kGroTamLsbT;
  int max_count = kGroTamMaxCount;
};

struct GroTamUnitSample {
  std::array<std::int16_t, 3> counts{};    ///< TAMn_X, _Y, _Z as reported
  std::array<std::uint8_t, 3> saturated{};  ///< TAMn_SAT_X, _Y, _Z
  std::uint8_t on = 0;                      ///< TAMn_ON
  Eigen::Vector3d field_T = Eigen::Vector3d::Zero();  ///< truth: H after noise and fault perturbation, TAM frame
};

struct GroTamSample {
  std::array<GroTamUnitSample, kGroTams> units{};
};

class GroTam {
 public:
  /// `rng` is this device's own stream, e.g. Rng::stream(seed, "gro.tam"). Throws std::invalid_argument for a zero
  /// LSB, a max count outside 1..32767 or a negative sigma.
  GroTam(const GroTamConfig& config, Rng rng);

  const GroTamConfig& config() const { return config_; }

  /// One sample of both units: B_b the field at the spacecraft in body (T), dipole the torquer dipoles (A m2,
  /// torquer axes; commanded or actual, the caller's choice).
  GroTamSample sample(const Eigen::Vector3d& B_b_T, const Eigen::Vector3d& dipole_Am2);

  void set_power(int unit, bool on);
  bool power(int unit) const;

  /// Fault of unit 0..1, axis 0..2 (bias/sigma in tesla). Throws for an invalid fault or index.
  void set_fault(int unit, int axis, const DeviceFault& fault);
  const DeviceFault& fault(int unit, int axis) const;

 private:
  GroTamConfig config_;
  Rng rng_;
  std::array<bool, kGroTams> power_{};
  std::array<std::array<DeviceFault, 3>, kGroTams> fault_{};
  std::array<std::array<std::int16_t, 3>, kGroTams> reported_counts_{};
  std::array<std::array<std::uint8_t, 3>, kGroTams> reported_sat_{};
};

}  // namespace sim
