// gro_scenario.hpp - a GRO scenario (hil/scenarios/gro-*.json, resolved by ./pil) turned into what pil_gro runs:
// the simulator config, the lockstep run config, the flight nodes wanted, the device faults and ground frames to
// schedule. Pure: no I/O, no globals; bad input throws std::runtime_error naming the key's path.
//
// Seed 000 Sec 3 (SCIO: initialization, repeatable runs, time-ordered inputs), digest I sec 4 (lockstep).
// Requirements: GRO-3.1.1-R2, GRO-3.1.1-R7, GRO-3.1.2-R1, GRO-3.1.3-R1, GRO-3.1.3-R2.
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "gro/gro_sim.hpp"
#include "lockstep.hpp"
#include "runner_args.hpp"

namespace hil {

/// One scenario `faults[]` entry for a device (kill_node entries go to RunConfig::kills).
struct GroFaultSpec {
  std::string where;  ///< "faults[i]", for messages
  uint64_t t_us = 0;
  std::string device;  ///< IRU1..6, FSS1..2, ... (checked by GroSim::schedule_fault)
  std::string mode;    ///< none, stuck, dead, biased, noisy, intermittent, high_friction
  sim::GroFaultParams params;
};

/// The scenario's `dds` block (used only with --dds).
struct GroDdsSettings {
  double truth_rate_hz = 10.0;  ///< Hz
  std::optional<int> domain;    ///< absent: --dds-domain, PIL_DDS_DOMAIN or 0
};

struct GroRunSetup {
  sim::GroSimConfig sim;
  /// Everything but the callbacks (stop_when, ground_hook, observe), which the runner adds.
  RunConfig run;
  bool with_obc = false;  ///< "nodes": ["OBC"]
  std::vector<GroFaultSpec> faults;
  GroDdsSettings dds;
  std::vector<std::string> warnings;  ///< for the runner to print
};

/// The GRO run a scenario asks for. `args` supplies the seed, --duration, --dead-ticks, --tick-timeout-ms,
/// --kill-fsw-at, --speed and --out. Throws std::runtime_error("scenario: <path> ...") on bad input.
GroRunSetup gro_setup_from_scenario(const nlohmann::json& sc, const RunnerArgs& args);

}  // namespace hil
