// hessi_operator.hpp - the HESSI ground operator of a run: watches TLM_A (mode log), sends the scenario's
// sequential commands once telemetry shows their mode (plus their delay), and ends the run `after_s` after the nth
// entry into a mode (stop_after_mode). Installed into the lockstep run config as its observe / ground_hook /
// stop_when callbacks (HESSI spec Table 6-1 modes, Table 7-1 commands).
#pragma once

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "hessi_scenario.hpp"
#include "lockstep.hpp"
#include "run_record.hpp"

namespace hil {

class HessiGroundOperator {
 public:
  explicit HessiGroundOperator(const HessiRunSetup& setup);

  /// Sets rc.observe (always), rc.ground_hook (when there are sequential commands), rc.stop_when (stop_after_mode).
  void install(RunConfig& rc) const;

  /// run.json "mode_log": [{t_s, mode, to_idle_flag}] at every change of TLM_A.MODE or TO_IDLE_FLAG.
  RunRecord mode_log() const;
  /// run.json "ground_operator": [{t_s, cmd}] of the sequential commands sent.
  RunRecord fired() const;
  /// run.json "balance" (only with a balance step): the passes {t_s, pairs, b_x_deg, b_y_deg, b_abs_deg,
  /// iad_steps, cmd_steps}, converged, final_b_abs_deg, first_move_ratio (|b| after / before the first move).
  bool has_balance() const;
  RunRecord balance_record() const;

 private:
  struct BalancePass {
    double t_s;
    int pairs;
    double b_x_rad, b_y_rad;
    int iad_steps[2];
    int cmd_steps[2];  ///< the move commanded after this measurement (0, 0 if none)
  };
  struct BalanceState {
    bool active = false;
    bool settling = false;
    uint64_t phase_end_us = 0;
    SasBiasAverage avg;
    int8_t sas_x[8] = {};
    bool have_x = false;
    int steps[2] = {0, 0};  ///< the IAD positions the ground believes it has set
    uint8_t seq = 0;
    bool ran = false;
    bool converged = false;
    std::vector<BalancePass> passes;
  };
  struct OperatorState {
    std::size_t pos = 0;
    int mode = -1;
    int flag = -1;  ///< TLM_A.TO_IDLE_FLAG of the last tick
    bool armed = false;
    uint64_t armed_us = 0;
    std::vector<std::pair<double, std::string>> fired;
    BalanceState bal;
  };
  /// One tick of a balance step; true when the step has finished.
  static bool balance_tick(OperatorState& op, const HessiBalanceSpec& spec, uint64_t t,
                           std::vector<fsw_can_frame_t>& out);
  struct ModeChange {
    double t_s;
    int mode;
    int flag;
  };
  std::shared_ptr<std::vector<HessiSequentialCommand>> sequential_;
  std::shared_ptr<OperatorState> op_ = std::make_shared<OperatorState>();
  std::shared_ptr<std::vector<ModeChange>> modes_ = std::make_shared<std::vector<ModeChange>>();
  bool stop_after_ = false;
  HessiStopAfterMode stop_after_mode_;
};

}  // namespace hil
