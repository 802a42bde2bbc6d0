// gro_dds_control.hpp - pil_gro --dds: simulator truth published over Cyclone DDS and simulation control (PAUSE,
// RESUME, STOP, FAULT) obeyed at the end of each lockstep cycle (seed 000 Sec 3.1.1: GRO-3.1.1-R5; DESIGN.md
// sec 6). Never on the lockstep path: the lockstep's stop_when callback publishes and polls. Built only with PIL_DDS.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>

#include "gro/gro_sim.hpp"
#include "gro_scenario.hpp"
#include "lockstep.hpp"
#include "run_record.hpp"

namespace hil {

class GroDdsControl {
 public:
  /// Opens the publisher: domain --dds-domain (domain_arg >= 0), else the scenario's dds.domain, else
  /// PIL_DDS_DOMAIN, else 0; truth every max(1, round(1e6 / (truth_rate_hz * tick_us))) ticks. Publishes Running.
  GroDdsControl(const GroDdsSettings& settings, int domain_arg, uint64_t tick_us, sim::GroSim& model);
  ~GroDdsControl();
  GroDdsControl(const GroDdsControl&) = delete;
  GroDdsControl& operator=(const GroDdsControl&) = delete;

  /// The RunConfig::stop_when callback: truth after tick k, then the control commands (PAUSE blocks here until
  /// RESUME or STOP); true once STOP came.
  std::function<bool(uint64_t tick, uint64_t t_us)> stop_when();

  /// run.json's "dds" block: {controls, stopped}.
  RunRecord record() const;

  /// Publishes Stopped at the end of the run and waits (at most 1 s) for its acknowledgement.
  void finish(const RunResult& r);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace hil
