// hessi_scenario.hpp - a HESSI scenario (hil/scenarios/hessi-*.json, resolved by ./pil) turned into what pil_hessi
// runs: the simulator config (initial conditions drawn from the seed's "scenario.initial" stream), the lockstep run
// config with its timed ground frames and node kills, the telemetry-triggered (sequential) ground commands, the
// disturbance torques and device faults to schedule. Pure: no I/O, no globals; bad input throws
// std::runtime_error naming the key's path.
//
// HESSI spec sec 3 (orbit, separation), 6.7 (IAD balance), 7 (Table 7-1 commands); DESIGN.md sec 4 (lockstep).
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "hessi/hessi_sim.hpp"
#include "hessi_balance.hpp"
#include "lockstep.hpp"
#include "runner_args.hpp"

namespace hil {

/// The sec 6.7 balance as a sequential ground step (D-141): average measure_s of SAS data (8 pairs per 1-s packet;
/// eclipse and no-solution pairs do not count, at most max_wait_s per pass), command the IADs (IAD_CMD), wait
/// settle_s, and repeat until |b| <= tol_deg or `iterations` moves have been made.
struct HessiBalanceSpec {
  double measure_s = 120.0;  ///< s of valid SAS data averaged per pass (measure_s * 8 pairs)
  double max_wait_s = 6000.0;///< s a pass may wait for them (one 96.7-min orbit: an eclipse of <= 36 min passes)
  double settle_s = 60.0;    ///< s after an IAD move before the next measurement
  int iterations = 5;        ///< at most this many IAD moves
  double tol_deg = 0.0044;   ///< stop when |b| <= this (digest S-13: two IAD steps of 0.0022 deg)
  BalanceGroundModel ground; ///< the ground's spacecraft model (P-08)
};

/// A ground command that waits for telemetry: sent once TLM_A.MODE shows `when_mode` (-1: at once) and, if
/// `when_flag` >= 0, TLM_A.TO_IDLE_FLAG shows it too (Table 7-4: e.g. Idle entered by flag 5), plus delay.
/// With `balance` set it is the sec 6.7 procedure instead of one frame.
struct HessiSequentialCommand {
  int when_mode = -1;
  int when_flag = -1;
  uint64_t delay_us = 0;
  fsw_can_frame_t frame{};
  std::string what;  ///< "<cmd> = <value>", for the log and run.json
  bool balance = false;
  HessiBalanceSpec bal;
};

/// A scenario disturbance torque over [t0_us, t1_us) (t1_us = UINT64_MAX: to the end).
struct HessiDisturbance {
  uint64_t t0_us = 0;
  uint64_t t1_us = UINT64_MAX;
  Eigen::Vector3d torque_Nm = Eigen::Vector3d::Zero();  ///< body, or inertial (ECI or Sun axes resolved to ECI)
  bool inertial = false;
};

struct HessiDeviceFault {
  uint64_t t_us = 0;
  std::string device;  ///< "FSS"
  std::string mode;    ///< "dead"
};

/// `stop_after_mode`: end the run `after_s` after the `nth` (0 = first) entry into `mode`.
struct HessiStopAfterMode {
  int mode = 4;
  double after_s = 3600.0;  ///< s
  int nth = 0;
};

struct HessiRunSetup {
  sim::HessiSimConfig sim;
  /// Everything but the callbacks (stop_when, ground_hook, observe), which the runner adds.
  RunConfig run;
  std::vector<HessiSequentialCommand> sequential;
  std::vector<HessiDisturbance> disturbances;
  std::vector<HessiDeviceFault> device_faults;
  bool stop_after = false;
  HessiStopAfterMode stop_after_mode;
  double duration_s = 0.0;             ///< s, after --duration
  double transverse_rate_rad_s = 0.0;  ///< tip-off |w_t| drawn, rad/s (for the banner)
  double spin_rate_rad_s = 0.0;        ///< w_z drawn, rad/s
};

/// The HESSI run a scenario asks for. `args` supplies the seed, --duration, --dead-ticks, --tick-timeout-ms,
/// --kill-fsw-at, --speed and --out. Throws std::runtime_error("scenario: <path> ...") on bad input.
HessiRunSetup hessi_setup_from_scenario(const nlohmann::json& sc, const RunnerArgs& args);

}  // namespace hil
