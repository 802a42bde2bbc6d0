// hessi_operator.cpp - see hessi_operator.hpp (moved out of main_hessi.cpp unchanged).
#include "hessi_operator.hpp"

#include <cmath>
#include <cstdio>

extern "C" {
#include "hessi_icd.h"
}

namespace hil {

HessiGroundOperator::HessiGroundOperator(const HessiRunSetup& setup)
    : sequential_(std::make_shared<std::vector<HessiSequentialCommand>>(setup.sequential)),
      stop_after_(setup.stop_after),
      stop_after_mode_(setup.stop_after_mode) {
  // the ground knows the IAD setting it left the spacecraft with (the scenario's initial micrometer positions)
  for (int k = 0; k < 2; ++k)
    op_->bal.steps[k] = int(std::lround(setup.sim.iad_initial_m[k] / setup.sim.iad.step_m));
}

bool HessiGroundOperator::balance_tick(OperatorState& op, const HessiBalanceSpec& spec, uint64_t t,
                                       std::vector<fsw_can_frame_t>& out) {
  BalanceState& b = op.bal;
  // a pass wants measure_s of SAS data: 8 valid pairs per 1-s packet (sec 4.4), waiting at most max_wait_s
  const int need_pairs = int(std::lround(spec.measure_s * 8.0));
  const uint64_t wait_us = uint64_t(std::llround(spec.max_wait_s * 1e6));
  const auto start_measurement = [&b, t, wait_us] {
    b.settling = false;
    b.avg.clear();
    b.have_x = false;
    b.phase_end_us = t + wait_us;
  };
  if (!b.active) {  // start: the first measurement
    b.active = b.ran = true;
    start_measurement();
    return false;
  }
  if (b.settling) {
    if (t >= b.phase_end_us) start_measurement();  // settled after a move: measure again
    return false;
  }
  if (b.avg.pairs() < need_pairs && t < b.phase_end_us) return false;
  BalancePass p{double(t) / 1e6, b.avg.pairs(), b.avg.b_x(), b.avg.b_y(), {b.steps[0], b.steps[1]}, {0, 0}};
  const double b_abs_deg = std::hypot(p.b_x_rad, p.b_y_rad) * 180.0 / M_PI;
  const int moves = int(b.passes.size());
  std::fprintf(stderr, "pil: t=%.3f s: balance pass %d: %d SAS pairs, bias (%+.5f, %+.5f) deg, |b| %.5f deg\n",
               p.t_s, moves, p.pairs, p.b_x_rad * 180.0 / M_PI, p.b_y_rad * 180.0 / M_PI, b_abs_deg);
  bool finished = false;
  if (p.pairs < need_pairs) {
    finished = true;  // not enough SAS data within max_wait_s (Sun outside the SAS field): converged stays false
  } else if (b_abs_deg <= spec.tol_deg) {
    b.converged = finished = true;
  } else if (moves >= spec.iterations) {
    finished = true;
  } else {
    const BalanceCommand c = balance_command(p.b_x_rad, p.b_y_rad, spec.ground);
    p.cmd_steps[0] = c.steps[0];
    p.cmd_steps[1] = c.steps[1];
    b.steps[0] += c.steps[0];
    b.steps[1] += c.steps[1];
    hessi_icd_iad_cmd_t m{};
    m.iad_x_steps = int16_t(b.steps[0]);
    m.iad_y_steps = int16_t(b.steps[1]);
    m.iad_seq = b.seq++;
    fsw_can_frame_t f{};
    f.id = HESSI_ICD_IAD_CMD_FRAME_ID;
    f.dlc = uint8_t(hessi_icd_iad_cmd_pack(f.data, &m, sizeof(f.data)));
    out.push_back(f);
    char what[96];
    std::snprintf(what, sizeof what, "IAD_CMD = (%d, %d) steps", b.steps[0], b.steps[1]);
    op.fired.emplace_back(p.t_s, what);
    std::fprintf(stderr, "pil: t=%.3f s: ground operator sends %s\n", p.t_s, what);
    b.settling = true;
    b.phase_end_us = t + uint64_t(std::llround(spec.settle_s * 1e6));
  }
  b.passes.push_back(p);
  if (finished) b.active = false;
  return finished;
}

void HessiGroundOperator::install(RunConfig& rc) const {
  auto op = op_;
  auto modes = modes_;
  rc.observe = [op, modes](const fsw_can_frame_t& f, uint64_t t) {
    if (f.id != HESSI_ICD_TLM_A_FRAME_ID || f.dlc != HESSI_ICD_TLM_A_LENGTH) return;
    hessi_icd_tlm_a_t m{};
    if (hessi_icd_tlm_a_unpack(&m, f.data, f.dlc) != 0) return;
    op->mode = m.mode;
    op->flag = m.to_idle_flag;
    if (modes->empty() || modes->back().mode != m.mode || modes->back().flag != m.to_idle_flag)
      modes->push_back(ModeChange{double(t) / 1e6, m.mode, m.to_idle_flag});
  };
  // raw SAS packets (the SAS data the ground receives) while a balance measurement runs
  rc.observe_sim = [op](const fsw_can_frame_t& f, uint64_t) {
    BalanceState& b = op->bal;
    if (!b.active || b.settling) return;
    if (f.id == HESSI_ICD_SAS_X_FRAME_ID && f.dlc == HESSI_ICD_SAS_X_LENGTH) {
      hessi_icd_sas_x_t x{};
      if (hessi_icd_sas_x_unpack(&x, f.data, f.dlc) != 0) return;
      const int8_t v[8] = {x.sasx1, x.sasx2, x.sasx3, x.sasx4, x.sasx5, x.sasx6, x.sasx7, x.sasx8};
      for (int i = 0; i < 8; ++i) b.sas_x[i] = v[i];
      b.have_x = true;
    } else if (f.id == HESSI_ICD_SAS_Y_FRAME_ID && f.dlc == HESSI_ICD_SAS_Y_LENGTH && b.have_x) {
      hessi_icd_sas_y_t y{};
      if (hessi_icd_sas_y_unpack(&y, f.data, f.dlc) != 0) return;
      const int8_t v[8] = {y.sasy1, y.sasy2, y.sasy3, y.sasy4, y.sasy5, y.sasy6, y.sasy7, y.sasy8};
      for (int i = 0; i < 8; ++i) b.avg.add_pair(b.sas_x[i], v[i]);
      b.have_x = false;
    }
  };
  if (!sequential_->empty()) {
    auto sequential = sequential_;
    rc.ground_hook = [op, sequential](uint64_t, uint64_t t, std::vector<fsw_can_frame_t>& out) {
      while (op->pos < sequential->size()) {
        const HessiSequentialCommand& q = (*sequential)[op->pos];
        if (!op->armed) {
          if (q.when_mode >= 0 && op->mode != q.when_mode) return;
          if (q.when_flag >= 0 && op->flag != q.when_flag) return;
          op->armed = true;
          op->armed_us = t;
        }
        if (t < op->armed_us + q.delay_us) return;
        if (q.balance) {
          if (!balance_tick(*op, q.bal, t, out)) return;
          op->fired.emplace_back(double(t) / 1e6, std::string("balance ") + (op->bal.converged ? "converged" : "ended, not converged"));
          op->armed = false;
          ++op->pos;
          continue;
        }
        out.push_back(q.frame);
        op->fired.emplace_back(double(t) / 1e6, q.what);
        std::fprintf(stderr, "pil: t=%.3f s: ground operator sends %s\n", double(t) / 1e6, q.what.c_str());
        op->armed = false;
        ++op->pos;
      }
    };
  }
  if (stop_after_) {
    // end the run `after_s` after telemetry first shows `mode` (e.g. 2 h into Normal)
    const int stop_mode = stop_after_mode_.mode;
    const double after_s = stop_after_mode_.after_s;
    const int nth = stop_after_mode_.nth;  // 0 = first entry
    rc.stop_when = [modes, stop_mode, after_s, nth](uint64_t, uint64_t t) {
      int n = 0;
      for (std::size_t i = 0; i < modes->size(); ++i) {
        const auto& mc = (*modes)[i];
        if (mc.mode != stop_mode || (i > 0 && (*modes)[i - 1].mode == stop_mode)) continue;
        if (n++ == nth) return double(t) / 1e6 >= mc.t_s + after_s;
      }
      return false;
    };
  }
}

RunRecord HessiGroundOperator::mode_log() const {
  RunRecord a = RunRecord::array();
  for (const auto& m : *modes_) {
    RunRecord j;
    j["t_s"] = rec_sig(m.t_s, 10);
    j["mode"] = m.mode;
    j["to_idle_flag"] = m.flag;
    a.push_back(j);
  }
  return a;
}

RunRecord HessiGroundOperator::fired() const {
  RunRecord a = RunRecord::array();
  for (const auto& f : op_->fired) {
    RunRecord j;
    j["t_s"] = rec_sig(f.first, 10);
    j["cmd"] = f.second;
    a.push_back(j);
  }
  return a;
}

bool HessiGroundOperator::has_balance() const { return op_->bal.ran; }

RunRecord HessiGroundOperator::balance_record() const {
  const BalanceState& b = op_->bal;
  RunRecord passes = RunRecord::array();
  for (const auto& p : b.passes) {
    RunRecord j;
    j["t_s"] = rec_sig(p.t_s, 10);
    j["pairs"] = p.pairs;
    j["b_x_deg"] = rec_sig(p.b_x_rad * 180.0 / M_PI, 6);
    j["b_y_deg"] = rec_sig(p.b_y_rad * 180.0 / M_PI, 6);
    j["b_abs_deg"] = rec_sig(std::hypot(p.b_x_rad, p.b_y_rad) * 180.0 / M_PI, 6);
    j["iad_steps"] = {p.iad_steps[0], p.iad_steps[1]};
    j["cmd_steps"] = {p.cmd_steps[0], p.cmd_steps[1]};
    passes.push_back(j);
  }
  RunRecord r;
  r["passes"] = passes;
  r["converged"] = b.converged;
  r["moves"] = int(b.passes.empty() ? 0 : b.passes.size() - 1);
  if (!b.passes.empty()) {
    const auto& last = b.passes.back();
    r["final_b_abs_deg"] = rec_sig(std::hypot(last.b_x_rad, last.b_y_rad) * 180.0 / M_PI, 6);
  }
  if (b.passes.size() >= 2) {
    const double b0 = std::hypot(b.passes[0].b_x_rad, b.passes[0].b_y_rad);
    const double b1 = std::hypot(b.passes[1].b_x_rad, b.passes[1].b_y_rad);
    r["first_move_ratio"] = rec_sig(b0 > 0 ? b1 / b0 : NAN, 6);
  }
  return r;
}

}  // namespace hil
