// GRO reaction-wheel tachometers (4 wheels) device model: wheel speeds -> the 12-bit up/down counters of frame TACH
// (fsw/icd/gro.dbc).
//
// Spec: seed 000 Sec 1.2.1.7 (+-6000 rpm), Sec 4.2.4.5 (S_i = H_Wi / I_Wi; C_i = S_i K_wh dt counts per cycle),
// Sec 5.2.1.4 (12-bit register, "4096 = total range of the tachometer register plus 1", wrap if |NW| > 2047);
// digest B sec 6.5 (integrate the wheel angle, carry the fraction), digest I sec 1.1 and K8-K10 (60 counts per
// wheel revolution, modulo 4096, consumer difference mod 4096 mapped to -2048..2047, a positive count is positive
// spin about the wheel axis w_j), decision D-048.
// Requirements: GRO-4.2.4.5-R1, GRO-4.2.4-R1, GRO-1.2.1-R1.
//
// Units: wheel speed in rad/s about the wheel's spin axis w_j (positive = right-handed about w_j), wheel angle in
// rad, dt in s. K_wh = 60 / (2 pi) counts per rad of wheel angle.
// Per sample (one call = one tach cycle, 256 ms on the bus), for each wheel i in order 0..3:
//   draws: z_f (normal), u_f (uniform), always
//   phi   = S_i dt                               (sample)  or  the truth integrator's angle increment (sample_angle)
//   phi   = fault_perturb(fault_i, phi / dt, z_f) dt   (kBiased / kNoisy act on the speed, rad/s)
//   x     = carry_i + polarity_i phi K_wh;  n = floor(x + 1e-9);  carry_i = x - n;  N_i = (N_i + n) mod 4096
// polarity_i = +1 (default) or -1 models a tach wired against w_j. The status bits RWON, RWOS (overspeed-protect
// enable) and TRIP are echoed from set_status() (default on, enabled, no trip); they do not change the counting.
// Faults (sim/devices/gro_fault.hpp) act on the reported register; N_i keeps accumulating underneath.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>

#include "core/rng.hpp"
#include "devices/gro_fault.hpp"
#include "gro_icd_scales.h"

namespace sim {

constexpr int kGroTachWheels = 4;
constexpr double kGroTachCountsPerRev = 60.0;  ///< digest I K10
constexpr int kGroTachModulus = 1 << GRO_ICD_TACH_TACH1_COUNT_BITS;  ///< 4096: 12-bit register (gro.dbc TACHn_COUNT)

/// Seed Sec 4.2.4.5 step 1: wheel speed (rad/s) from its momentum along the spin axis (N m s) and inertia (kg m^2).
double gro_wheel_speed(double momentum_Nms, double inertia_kgm2);

/// The consumer's difference (OBC TACPRO / ACE): (n_k - n_km1) mod 4096 mapped to -2048..2047.
int gro_tach_difference(std::uint16_t n_k, std::uint16_t n_km1);

struct GroTachConfig {
  double counts_per_rev = kGroTachCountsPerRev;
  std::array<int, kGroTachWheels> polarity{{1, 1, 1, 1}};  ///< +1 or -1
  std::array<std::uint16_t, kGroTachWheels> initial_counts{};  ///< 0..4095
};

struct GroTachSample {
  std::array<std::uint16_t, kGroTachWheels> counts{};  ///< TACH1..4_COUNT as reported (0..4095)
  std::array<std::uint8_t, kGroTachWheels> rw_on{};    ///< TACHn_RWON
  std::array<std::uint8_t, kGroTachWheels> os_enable{};  ///< TACHn_RWOS
  std::array<std::uint8_t, kGroTachWheels> trip{};     ///< TACHn_TRIP
  // Truth.
  std::array<double, kGroTachWheels> delta_angle_rad{};  ///< wheel angle counted this sample (after perturbation)
};

class GroTach {
 public:
  /// `rng` is this device's own stream, e.g. Rng::stream(seed, "gro.tach"). Throws std::invalid_argument for a
  /// non-positive counts_per_rev, a polarity other than +-1 or an initial count above 4095.
  GroTach(const GroTachConfig& config, Rng rng);

  const GroTachConfig& config() const { return config_; }

  /// One cycle of length dt (> 0) at constant wheel speeds (rad/s, wheels 0..3).
  GroTachSample sample(const Eigen::Vector4d& speed_rad_s, double dt);
  /// One cycle with the wheel-angle increments (rad) from the truth integrator; dt (> 0) scales fault bias/noise.
  GroTachSample sample_angle(const Eigen::Vector4d& delta_angle_rad, double dt);

  /// Status bits echoed in the frame (power, overspeed-protect enable, overspeed trip).
  void set_status(int wheel, bool rw_on, bool os_enable, bool trip);

  /// Fault of wheel 0..3 (bias/sigma in rad/s of wheel speed). Throws for an invalid fault or index.
  void set_fault(int wheel, const DeviceFault& fault);
  const DeviceFault& fault(int wheel) const;

  /// Internal (live) counter of a wheel (truth).
  std::uint16_t counter(int wheel) const;

 private:
  GroTachConfig config_;
  Rng rng_;
  std::array<std::uint16_t, kGroTachWheels> counter_{};
  std::array<double, kGroTachWheels> carry_{};
  std::array<std::uint16_t, kGroTachWheels> reported_{};
  std::array<DeviceFault, kGroTachWheels> fault_{};
  std::array<bool, kGroTachWheels> rw_on_{{true, true, true, true}};
  std::array<bool, kGroTachWheels> os_enable_{{true, true, true, true}};
  std::array<bool, kGroTachWheels> trip_{};
};

}  // namespace sim
