// dds_truth_demo.cpp - publishes the truth of a synthetic spinning body over DDS and obeys simulation control.
//
// Seed/spec: GRO seed 000 Sec 3.1.1 (run-time stop and interrupts, only at the end of a simulation cycle; every
// change logged), Sec 4.1.3 (truth every step); DESIGN.md sec 6. Requirements: GRO-3.1.1-R1, GRO-3.1.1-R4,
// GRO-3.1.1-R5, GRO-3.1.1-R6, GRO-4.1.3-R1. Used by tools/tests/test_dds_monitor.py and as a smoke test of a
// machine's DDS set-up; it is not the simulator (the HESSI / GRO runners publish their own truth through pil_dds).
//
// The body (closed form, so that a subscriber can check every value independently), t = sim_time_us * 1e-6 s:
//   omega_b = (0.01, -0.02, 0.30) rad/s, constant            q_ib(t) = exp(omega_b t / 2), scalar first, q(0) = 1
//   r_i = R (cos nt, sin nt, 0), v_i = R n (-sin nt, cos nt, 0), R = 6 978 137 m, n = sqrt(mu / R^3),
//         mu = 3.986004418e14 m^3/s^2
//   sun_b = R_ib(t)^T (1, 0, 0)                              b_b = R_ib(t)^T (1e-5, -2e-5, 3e-5) T
//   wheel j (0-based, --wheels of them): 100 (j + 1) + t rad/s
//   torque kind k (gg=1, aero=2, srp=3, mag=4, thr=5), axis a (0..2): (10 k + a + 1) * 1e-7 N m; total = sum
// Sample k has sim_time_us = k * dt_us. While paused, no truth is written and simulation time does not advance.
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <thread>
#include <vector>

#include "truth_bridge.hpp"

namespace {

using pil::dds::ControlCmd;
using pil::dds::ControlKind;
using pil::dds::SimState;
using pil::dds::TruthPublisher;
using pil::dds::TruthSample;

volatile std::sig_atomic_t g_signal = 0;
void on_signal(int sig) { g_signal = sig; }

constexpr double kOmega[3] = {0.01, -0.02, 0.30};
constexpr double kOrbitRadius = 6978137.0;
constexpr double kMu = 3.986004418e14;
constexpr double kSunI[3] = {1.0, 0.0, 0.0};
constexpr double kFieldI[3] = {1e-5, -2e-5, 3e-5};

// v_B = R_ib^T v_I for a unit quaternion q = (w, x, y, z) mapping body to inertial.
void inertial_to_body(const double q[4], const double vi[3], double vb[3]) {
  const double w = q[0], x = q[1], y = q[2], z = q[3];
  const double r[3][3] = {{1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)},
                          {2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)},
                          {2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)}};
  for (int i = 0; i < 3; ++i) {
    vb[i] = r[0][i] * vi[0] + r[1][i] * vi[1] + r[2][i] * vi[2];
  }
}

TruthSample synthetic(std::int64_t t_us, int wheels) {
  const double t = static_cast<double>(t_us) * 1e-6;
  TruthSample s;
  s.sim_time_us = t_us;
  const double wn = std::sqrt(kOmega[0] * kOmega[0] + kOmega[1] * kOmega[1] + kOmega[2] * kOmega[2]);
  const double half = 0.5 * wn * t;
  s.q_ib = {std::cos(half), std::sin(half) * kOmega[0] / wn, std::sin(half) * kOmega[1] / wn,
            std::sin(half) * kOmega[2] / wn};
  s.omega_b = {kOmega[0], kOmega[1], kOmega[2]};
  for (int j = 0; j < wheels; ++j) {
    s.wheel_speed.push_back(100.0 * (j + 1) + t);
  }
  const double n = std::sqrt(kMu / (kOrbitRadius * kOrbitRadius * kOrbitRadius));
  s.r_i = {kOrbitRadius * std::cos(n * t), kOrbitRadius * std::sin(n * t), 0.0};
  s.v_i = {-kOrbitRadius * n * std::sin(n * t), kOrbitRadius * n * std::cos(n * t), 0.0};
  double q[4] = {s.q_ib[0], s.q_ib[1], s.q_ib[2], s.q_ib[3]};
  double vb[3];
  inertial_to_body(q, kSunI, vb);
  s.sun_b = {vb[0], vb[1], vb[2]};
  inertial_to_body(q, kFieldI, vb);
  s.b_b = {vb[0], vb[1], vb[2]};
  std::array<double, 3>* kinds[5] = {&s.torque_gg_b, &s.torque_aero_b, &s.torque_srp_b, &s.torque_mag_b,
                                     &s.torque_thr_b};
  for (int k = 0; k < 5; ++k) {
    for (int a = 0; a < 3; ++a) {
      (*kinds[k])[static_cast<std::size_t>(a)] = (10.0 * (k + 1) + a + 1) * 1e-7;
      s.torque_total_b[static_cast<std::size_t>(a)] += (*kinds[k])[static_cast<std::size_t>(a)];
    }
  }
  return s;
}

void usage(FILE* f) {
  std::fprintf(f,
      "usage: dds_truth_demo [--count N] [--rate HZ] [--dt-us US] [--wheels 0..4] [--spacecraft NAME]\n"
      "                      [--domain D] [--wait-readers N] [--wait-timeout S]\n"
      "Publishes N truth samples (topic pil_truth) of a synthetic spinning body at HZ samples per wall-clock\n"
      "second, sample k at simulation time k*US (default US = 1e6/HZ), and obeys pil_sim_control:\n"
      "PAUSE (no truth, time frozen), RESUME, STOP (exit), FAULT (logged, applied at its onset time).\n"
      "Status (pil_sim_status) acknowledges every command by its seq. Exit 0 after N samples or STOP.\n"
      "  --count N          samples to publish (default 100)\n"
      "  --rate HZ          samples per wall-clock second (default 10)\n"
      "  --dt-us US         simulation time step per sample, us (default 1e6/HZ)\n"
      "  --wheels K         wheel speeds per sample (default 4)\n"
      "  --spacecraft NAME  instance key of truth and status (default demo)\n"
      "  --domain D         DDS domain id (default $PIL_DDS_DOMAIN or 0)\n"
      "  --wait-readers N   wait for N truth readers before the first sample (default 0)\n"
      "  --wait-timeout S   give up waiting after S s, exit 3 (default 10)\n"
      "DDS configuration: $CYCLONEDDS_URI if set, else the loopback file (%s).\n",
      pil::dds::default_config_path());
}

bool parse_num(const char* s, double& out) {
  char* end = nullptr;
  out = std::strtod(s, &end);
  return end != s && *end == '\0' && std::isfinite(out);
}

}  // namespace

int main(int argc, char** argv) {
  long count = 100;
  double rate = 10.0;
  double dt_us = -1.0;
  int wheels = 4;
  std::string spacecraft = "demo";
  long domain = 0;
  if (const char* d = std::getenv("PIL_DDS_DOMAIN"); d != nullptr && d[0] != '\0') {
    domain = std::strtol(d, nullptr, 10);
  }
  int wait_readers = 0;
  double wait_timeout = 10.0;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "-h" || a == "--help") {
      usage(stdout);
      return 0;
    }
    double v = 0.0;
    if (i + 1 >= argc) {
      std::fprintf(stderr, "dds_truth_demo: %s needs a value\n", a.c_str());
      usage(stderr);
      return 2;
    }
    const char* val = argv[++i];
    if (a == "--spacecraft") {
      spacecraft = val;
      continue;
    }
    if (!parse_num(val, v)) {
      std::fprintf(stderr, "dds_truth_demo: %s: not a number: %s\n", a.c_str(), val);
      return 2;
    }
    if (a == "--count" && v >= 0) {
      count = static_cast<long>(v);
    } else if (a == "--rate" && v > 0 && v <= 10000) {
      rate = v;
    } else if (a == "--dt-us" && v > 0) {
      dt_us = v;
    } else if (a == "--wheels" && v >= 0 && v <= 4) {
      wheels = static_cast<int>(v);
    } else if (a == "--domain" && v >= 0 && v <= 230) {
      domain = static_cast<long>(v);
    } else if (a == "--wait-readers" && v >= 0) {
      wait_readers = static_cast<int>(v);
    } else if (a == "--wait-timeout" && v >= 0) {
      wait_timeout = v;
    } else {
      std::fprintf(stderr, "dds_truth_demo: bad option or value: %s %s\n", a.c_str(), val);
      usage(stderr);
      return 2;
    }
  }
  if (dt_us <= 0) {
    dt_us = 1e6 / rate;
  }
  const auto step_us = static_cast<std::int64_t>(std::llround(dt_us));
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);

  try {
    TruthPublisher::Options opt;
    opt.spacecraft = spacecraft;
    opt.domain_id = static_cast<std::uint32_t>(domain);
    TruthPublisher pub(opt);
    std::printf("dds_truth_demo: spacecraft %s, domain %ld, %ld samples at %.3g Hz, dt %lld us, config %s\n",
                spacecraft.c_str(), domain, count, rate, static_cast<long long>(step_us),
                pub.config_in_use().c_str());
    std::fflush(stdout);

    SimState state = SimState::Running;
    std::uint32_t last_seq = 0;
    bool last_ok = true;
    std::int64_t t_us = 0;  // simulation time of the last sample written
    pub.publish_status(t_us, state, last_seq, last_ok);
    if (wait_readers > 0 && !pub.wait_for_truth_readers(wait_readers, wait_timeout)) {
      std::fprintf(stderr, "dds_truth_demo: no %d truth reader(s) after %.1f s\n", wait_readers, wait_timeout);
      return 3;
    }

    struct Fault {
      std::string device, mode;
      std::int64_t at_us;
      bool applied;
    };
    std::vector<Fault> faults;
    std::vector<ControlCmd> cmds;
    const auto period = std::chrono::duration_cast<std::chrono::steady_clock::duration>(
        std::chrono::duration<double>(1.0 / rate));
    auto next = std::chrono::steady_clock::now();
    auto next_status = next;
    long k = 0;
    bool stop_cmd = false;
    while (k < count && !stop_cmd && g_signal == 0) {
      if (state == SimState::Running) {
        t_us = k * step_us;
        pub.publish(synthetic(t_us, wheels));
        ++k;
        for (Fault& f : faults) {
          if (!f.applied && f.at_us <= t_us) {
            f.applied = true;
            std::printf("dds_truth_demo: fault applied: %s %s at t=%lld us\n", f.device.c_str(), f.mode.c_str(),
                        static_cast<long long>(t_us));
          }
        }
      }
      // End of the simulation cycle: the only place where commands take effect (GRO-3.1.1-R5).
      cmds.clear();
      pub.poll_control(cmds);
      for (const ControlCmd& c : cmds) {
        bool ok = true;
        switch (c.kind) {
          case ControlKind::Pause: state = SimState::Paused; break;
          case ControlKind::Resume: state = SimState::Running; break;
          case ControlKind::Stop:
            state = SimState::Stopped;
            stop_cmd = true;
            break;
          case ControlKind::Fault:
            ok = !c.fault_device.empty() && !c.fault_mode.empty();
            if (ok) {
              faults.push_back({c.fault_device, c.fault_mode, c.fault_time_us, false});
            }
            break;
        }
        last_seq = c.seq;
        last_ok = ok;
        std::string what = pil::dds::to_string(c.kind);
        if (c.kind == ControlKind::Fault) {
          what += " device '" + c.fault_device + "' mode '" + c.fault_mode + "' at " +
                  std::to_string(c.fault_time_us) + " us";
        }
        std::printf("dds_truth_demo: control seq %u %s %s at t=%lld us, state %s\n", c.seq, what.c_str(),
                    ok ? "accepted" : "rejected", static_cast<long long>(t_us), pil::dds::to_string(state));
        std::fflush(stdout);
        pub.publish_status(t_us, state, last_seq, last_ok);
        next_status = std::chrono::steady_clock::now() + std::chrono::seconds(1);
        if (stop_cmd) {
          break;
        }
      }
      const auto now = std::chrono::steady_clock::now();
      if (now >= next_status) {  // 1 Hz heartbeat, also while paused
        pub.publish_status(t_us, state, last_seq, last_ok);
        next_status = now + std::chrono::seconds(1);
      }
      if (stop_cmd) {
        break;
      }
      next += period;
      if (next < now) {
        next = now;  // overrun: do not try to catch up
      }
      std::this_thread::sleep_until(next);
    }
    state = SimState::Stopped;
    pub.publish_status(t_us, state, last_seq, last_ok);
    const bool acked = pub.wait_status_acked(2.0);
    const char* why = stop_cmd ? "STOP" : (g_signal != 0 ? "signal" : "count reached");
    std::printf("dds_truth_demo: published %ld samples, last t=%lld us, ended by %s%s\n", k,
                static_cast<long long>(t_us), why, acked ? "" : " (final status not acknowledged)");
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "dds_truth_demo: %s\n", e.what());
    return 1;
  }
}
