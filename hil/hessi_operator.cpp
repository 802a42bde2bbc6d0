// hessi_operator.cpp - see hessi_operator.hpp (moved out of main_hessi.cpp unchanged).
#include "hessi_operator.hpp"

#include <cstdio>

extern "C" {
#include "hessi_icd.h"
}

namespace hil {

HessiGroundOperator::HessiGroundOperator(const HessiRunSetup& setup)
    : sequential_(std::make_shared<std::vector<HessiSequentialCommand>>(setup.sequential)),
      stop_after_(setup.stop_after),
      stop_after_mode_(setup.stop_after_mode) {}

void HessiGroundOperator::install(RunConfig& rc) const {
  auto op = op_;
  auto modes = modes_;
  rc.observe = [op, modes](const fsw_can_frame_t& f, uint64_t t) {
    if (f.id != HESSI_ICD_TLM_A_FRAME_ID || f.dlc != HESSI_ICD_TLM_A_LENGTH) return;
    hessi_icd_tlm_a_t m{};
    if (hessi_icd_tlm_a_unpack(&m, f.data, f.dlc) != 0) return;
    op->mode = m.mode;
    if (modes->empty() || modes->back().mode != m.mode || modes->back().flag != m.to_idle_flag)
      modes->push_back(ModeChange{double(t) / 1e6, m.mode, m.to_idle_flag});
  };
  if (!sequential_->empty()) {
    auto sequential = sequential_;
    rc.ground_hook = [op, sequential](uint64_t, uint64_t t, std::vector<fsw_can_frame_t>& out) {
      while (op->pos < sequential->size()) {
        const HessiSequentialCommand& q = (*sequential)[op->pos];
        if (!op->armed) {
          if (q.when_mode >= 0 && op->mode != q.when_mode) return;
          op->armed = true;
          op->armed_us = t;
        }
        if (t < op->armed_us + q.delay_us) return;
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

}  // namespace hil
