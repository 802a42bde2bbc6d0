// gro_dds_control.cpp - see gro_dds_control.hpp (moved out of main_gro.cpp unchanged).
#include "gro_dds_control.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <thread>
#include <vector>

#include "truth_bridge.hpp"

namespace hil {

namespace {

struct DdsState {
  uint64_t every_ticks = 1;
  uint32_t last_seq = 0;
  bool last_ok = true;
  bool stop = false;
  uint64_t controls = 0;
};

}  // namespace

struct GroDdsControl::Impl {
  std::unique_ptr<pil::dds::TruthPublisher> pub;
  std::shared_ptr<DdsState> state = std::make_shared<DdsState>();
  sim::GroSim* model = nullptr;
  uint64_t tick_us = 0;
};

GroDdsControl::GroDdsControl(const GroDdsSettings& settings, int domain_arg, uint64_t tick_us, sim::GroSim& model)
    : impl_(std::make_unique<Impl>()) {
  impl_->model = &model;
  impl_->tick_us = tick_us;
  pil::dds::TruthPublisher::Options o;
  o.spacecraft = "gro";
  o.domain_id = uint32_t(domain_arg >= 0 ? domain_arg : settings.domain.value_or(0));
  if (const char* d = std::getenv("PIL_DDS_DOMAIN"); d && domain_arg < 0 && !settings.domain)
    o.domain_id = uint32_t(std::atoi(d));
  impl_->pub = std::make_unique<pil::dds::TruthPublisher>(o);
  const double hz = settings.truth_rate_hz;
  impl_->state->every_ticks = std::max<uint64_t>(1, uint64_t(std::llround(1e6 / (hz * double(tick_us)))));
  std::fprintf(stderr, "pil: DDS truth every %llu ticks on domain %u (%s)\n",
               (unsigned long long)impl_->state->every_ticks, o.domain_id, impl_->pub->config_in_use().c_str());
  impl_->pub->publish_status(0, pil::dds::SimState::Running, 0, true);
}

GroDdsControl::~GroDdsControl() = default;

std::function<bool(uint64_t, uint64_t)> GroDdsControl::stop_when() {
  pil::dds::TruthPublisher* p = impl_->pub.get();
  sim::GroSim* m = impl_->model;
  const uint64_t tick_us = impl_->tick_us;
  auto dds_state = impl_->state;
  return [p, m, dds_state, tick_us](uint64_t k, uint64_t t) -> bool {
    const uint64_t t1 = t + tick_us;  // the state after this tick
    if ((k + 1) % dds_state->every_ticks == 0) {
      pil::dds::TruthSample s;
      s.sim_time_us = int64_t(t1);
      const Eigen::Quaterniond q = m->attitude();
      s.q_ib = {q.w(), q.x(), q.y(), q.z()};
      const Eigen::Vector3d w = m->body_rate();
      s.omega_b = {w.x(), w.y(), w.z()};
      const Eigen::Vector4d ws = m->wheel_speeds_relative();
      s.wheel_speed = {ws[0], ws[1], ws[2], ws[3]};
      std::vector<double> row;
      m->truth_row(row);
      const auto cols = m->truth_columns();
      auto col = [&](const char* name) {
        for (std::size_t i = 0; i < cols.size(); ++i)
          if (cols[i] == name) return row[i];
        return 0.0;
      };
      s.r_i = {col("r_x"), col("r_y"), col("r_z")};
      s.v_i = {col("v_x"), col("v_y"), col("v_z")};
      s.sun_b = {col("sun_bx"), col("sun_by"), col("sun_bz")};
      s.b_b = {col("bx"), col("by"), col("bz")};
      s.torque_gg_b = {col("tgg_x"), col("tgg_y"), col("tgg_z")};
      s.torque_aero_b = {col("taero_x"), col("taero_y"), col("taero_z")};
      s.torque_srp_b = {col("tsrp_x"), col("tsrp_y"), col("tsrp_z")};
      s.torque_mag_b = {col("tmag_x") + col("tres_x"), col("tmag_y") + col("tres_y"), col("tmag_z") + col("tres_z")};
      s.torque_thr_b = {col("tthr_x"), col("tthr_y"), col("tthr_z")};
      for (int a = 0; a < 3; ++a) {
        const char* ax[3] = {"x", "y", "z"};
        double sum = 0.0;
        for (const char* pre : {"tgg_", "taero_", "tsrp_", "tmag_", "tres_", "tthr_"})
          sum += col((std::string(pre) + ax[a]).c_str());
        s.torque_total_b[std::size_t(a)] = sum;
      }
      p->publish(s);
    }
    // control at the end of the cycle (GRO-3.1.1-R5): PAUSE blocks here until RESUME or STOP
    bool paused = false;
    for (;;) {
      std::vector<pil::dds::ControlCmd> cmds;
      p->poll_control(cmds);
      for (const auto& c : cmds) {
        ++dds_state->controls;
        dds_state->last_seq = c.seq;
        dds_state->last_ok = true;
        switch (c.kind) {
          case pil::dds::ControlKind::Pause:
            paused = true;
            break;
          case pil::dds::ControlKind::Resume:
            paused = false;
            break;
          case pil::dds::ControlKind::Stop:
            dds_state->stop = true;
            paused = false;
            break;
          case pil::dds::ControlKind::Fault:
            try {
              // FAULT: device as in the scenario (IRU3, RW1, ...), mode "stuck", "dead", ..., from the given time
              // (or the next tick if it is in the past)
              const uint64_t tf = std::max<uint64_t>(uint64_t(std::max<int64_t>(c.fault_time_us, 0)), t1);
              m->schedule_fault(tf, c.fault_device, c.fault_mode);
              std::fprintf(stderr, "pil: t=%.3f s: DDS fault %s %s from t=%.3f s\n", double(t1) / 1e6,
                           c.fault_device.c_str(), c.fault_mode.c_str(), double(tf) / 1e6);
            } catch (const std::exception& e) {
              dds_state->last_ok = false;
              std::fprintf(stderr, "pil: DDS fault rejected: %s\n", e.what());
            }
            break;
        }
        p->publish_status(int64_t(t1), dds_state->stop ? pil::dds::SimState::Stopped
                                                       : (paused ? pil::dds::SimState::Paused : pil::dds::SimState::Running),
                          dds_state->last_seq, dds_state->last_ok);
      }
      if (!paused) break;
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    return dds_state->stop;
  };
}

RunRecord GroDdsControl::record() const {
  RunRecord j;
  j["controls"] = impl_->state->controls;
  j["stopped"] = impl_->state->stop;
  return j;
}

void GroDdsControl::finish(const RunResult& r) {
  impl_->pub->publish_status(int64_t(r.ticks * impl_->tick_us), pil::dds::SimState::Stopped, impl_->state->last_seq,
                             impl_->state->last_ok);
  impl_->pub->wait_status_acked(1.0);
}

}  // namespace hil
