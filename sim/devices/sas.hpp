// Solar aspect system (the imager's SAS, via the IDPU) device model: 8 Hz samples of the Sun offset, packed into
// 1-s packets of 8 (X, Y) int8 count pairs, delivered 2.5 s after the first pair with a SAS_time tag.
//
// Spec: HESSI seed §3.3 (backup Sun sensor, 3-sigma ~28" in its 1 deg FOV), §4.4 (8 pairs = 1 s at 8 Hz,
// synchronised to the PACI 1 Hz clock; 1 s serial delay + 0.5 s read; -128 = no solution), Table 7-2 (SASx1..8,
// SASy1..8, SAS_time); digest P-10 (frame = body, sigma 9.4", FOV +-1 deg, -128 outside or in eclipse, time tag =
// pair 1), §6.1 (int8, 1/128 deg; SAS_time uint32 1/8-s ticks, P-24), §7 SAS.
// Requirements: HESSI-3.3-R5, HESSI-4.4-R1, HESSI-4.4-R2, HESSI-4.4-R3.
//
// Sample (sensor frame = body_to_sensor * body; default identity, boresight +Z_B):
//   a_x = atan2(S_x, S_z), a_y = atan2(S_y, S_z)        true offsets (rad)
//   if sunlit < min_sunlit, or S_z <= 0, or |a_x| > fov or |a_y| > fov (fov = 1 deg):  X = Y = -128 (no solution)
//   else X = clamp(round(deg(a_x + n_x) * 128), -127, +127), same for Y, n ~ N(0, (9.4")^2) (ties away from zero)
// Two normals (x then y) are drawn per sample, always, so the stream position does not depend on the geometry.
//
// Timing (integer microseconds, tick = 125 000 us): call tick() at every 125-ms tick, t_us strictly increasing and
// a multiple of 125 000. The 1-Hz packet boundaries are whole seconds of SC_time = time_epoch_ticks + t_us/125000
// (1/8-s ticks; with time_epoch_ticks a multiple of 8 they are whole seconds of simulation time). For a packet
// starting at T0: pair i (i = 1..8) is sampled at T0 + (i-1) 0.125 s; the packet is complete after pair 8 and is
// returned by the first tick() with t_us >= T0 + delivery_delay_us (default 2.5 s = 1 s accumulation + 1 s serial
// delay + 0.5 s read, HESSI-4.4-R2), with SAS_time = T0 in 1/8-s ticks of SC_time and a packet counter (0 for the
// first packet delivered, +1 per packet, wrapping at 2^32). Pairs that were not sampled (the model started, or
// ticks were skipped, inside a second) are -128. At most one packet is returned per call, oldest first.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <deque>
#include <optional>

#include "core/rng.hpp"
#include "hessi_icd_scales.h"

namespace sim {

constexpr int kSasPairs = 8;
constexpr std::int8_t kSasNoSolution = -128;
constexpr double kSasLsbDeg = HESSI_ICD_SAS_X_SASX1_SCALE;  ///< §4.4 / §6.1: deg per count (1/128, hessi.dbc SASX/Y)
static_assert(HESSI_ICD_SAS_X_SASX8_SCALE == kSasLsbDeg && HESSI_ICD_SAS_Y_SASY1_SCALE == kSasLsbDeg &&
                  HESSI_ICD_SAS_Y_SASY8_SCALE == kSasLsbDeg,
              "SolarAspectSystem: one lsb_deg for SASX1..8 and SASY1..8");
constexpr double kSasNoiseSigmaRad = 9.4 / 3600.0 * 0.017453292519943295;        ///< P-10: 9.4" 1 sigma
constexpr double kSasFovHalfRad = 1.0 * 0.017453292519943295;                    ///< P-10: +-1 deg per axis
constexpr std::uint64_t kSasSamplePeriodUs = 125000;                              ///< 8 Hz (IDPU)
// The model counts SAS_time (and SC_time) in sample periods: one 1/8-s tick is one SAS_TIME count of hessi.dbc.
static_assert(double(kSasSamplePeriodUs) == HESSI_ICD_SAS_T_SAS_TIME_SCALE * 1e6 &&
                  double(kSasSamplePeriodUs) == HESSI_ICD_SC_TIME_SC_TIME_SCALE * 1e6,
              "SolarAspectSystem: the sample period is the SAS_TIME / SC_TIME count");
constexpr std::uint64_t kSasDeliveryDelayUs = 2500000;                            ///< HESSI-4.4-R2: 2.5 s

struct SasConfig {
  Eigen::Matrix3d body_to_sensor = Eigen::Matrix3d::Identity();  ///< P-10: SAS axes parallel to body
  double lsb_deg = kSasLsbDeg;
  double noise_sigma_rad = kSasNoiseSigmaRad;
  double fov_half_rad = kSasFovHalfRad;
  double min_sunlit = 0.5;                       ///< below this sunlit fraction: no solution
  std::uint64_t delivery_delay_us = kSasDeliveryDelayUs;  ///< T0 -> availability; multiple of 125 000, >= 875 000
  std::uint32_t time_epoch_ticks = 0;            ///< SC_time (1/8-s ticks) at simulation t = 0
};

struct SasPacket {
  std::array<std::int8_t, kSasPairs> x{};  ///< SASx1..8
  std::array<std::int8_t, kSasPairs> y{};  ///< SASy1..8
  std::uint32_t time_ticks = 0;           ///< SAS_time = T0 (pair 1), 1/8-s ticks of SC_time
  std::uint32_t counter = 0;              ///< packets delivered before this one
  std::int64_t t0_us = 0;                 ///< simulation time of pair 1 (truth; negative if before t = 0)
};

class SolarAspectSystem {
 public:
  /// Throws std::invalid_argument for a non-positive LSB or FOV, a negative sigma, or a delivery delay that is not a
  /// multiple of 125 000 us or is shorter than 875 000 us.
  explicit SolarAspectSystem(const SasConfig& config = SasConfig{});

  const SasConfig& config() const { return config_; }

  /// One 8 Hz tick: samples the pair for t_us and returns the packet due at this tick, if any. Throws
  /// std::invalid_argument if t_us is not a multiple of 125 000 or not later than the previous call.
  std::optional<SasPacket> tick(std::uint64_t t_us, const Eigen::Vector3d& S_b, double sunlit, Rng& rng);

  /// One (X, Y) count pair for given unit normals (noise = sigma * n); pure, no state.
  std::array<std::int8_t, 2> sample_pair(const Eigen::Vector3d& S_b, double sunlit, double n_x = 0.0,
                                         double n_y = 0.0) const;

  /// Packets being accumulated or awaiting delivery (at most 3 with the default delay).
  std::size_t pending() const { return pending_.size() + (has_current_ ? 1U : 0U); }

 private:
  struct InFlight {
    SasPacket packet;
    std::uint64_t due_us = 0;
  };
  void finish_current();

  SasConfig config_;
  bool has_current_ = false;
  bool started_ = false;
  std::uint64_t last_t_us_ = 0;
  std::uint64_t current_t0_ticks_ = 0;  // SC ticks of the packet being accumulated
  SasPacket current_{};
  std::deque<InFlight> pending_;
  std::uint32_t delivered_ = 0;
};

}  // namespace sim
