// gro_sim_faults.cpp - GRO simulator device faults: scheduling by simulation time, application to the sensor and
// actuator models, and the per-tick draws of noisy / intermittent actuator faults (see GroSim::schedule_fault).
#include "gro/gro_sim.hpp"

#include <algorithm>
#include <cctype>
#include <stdexcept>

namespace sim {

namespace {

bool parse_device(const std::string& s, std::string& kind, int& n) {
  std::size_t i = 0;
  while (i < s.size() && std::isalpha(static_cast<unsigned char>(s[i]))) ++i;
  if (i == 0 || i == s.size()) return false;
  kind = s.substr(0, i);
  for (auto& ch : kind) ch = static_cast<char>(std::toupper(static_cast<unsigned char>(ch)));
  for (std::size_t j = i; j < s.size(); ++j)
    if (!std::isdigit(static_cast<unsigned char>(s[j]))) return false;
  n = std::stoi(s.substr(i));
  return true;
}

}  // namespace

void GroSim::schedule_fault(uint64_t t_us, const std::string& device, const std::string& mode,
                            const GroFaultParams& p) {
  std::string kind;
  int n = 0;
  if (!parse_device(device, kind, n))
    throw std::invalid_argument("GroSim: fault device '" + device + "' is not NAME<number> (e.g. IRU3, RW1, ACT5)");
  struct K {
    const char* name;
    Dev dev;
    int count;
    int offset;
  };
  static const K kinds[] = {{"IRU", Dev::kIru, kGroIruChannels, 0}, {"FSS", Dev::kFss, kGroFssHeads, 0},
                            {"CSS", Dev::kCss, kGroCssCells, 0},     {"TAM", Dev::kTam, kGroTams, 0},
                            {"FHST", Dev::kFhst, 2, 0},              {"TACH", Dev::kTach, kGroTachWheels, 0},
                            {"RW", Dev::kRw, kGroRwaWheels, 0},      {"MTA", Dev::kMta, kGroTorquers, 0},
                            {"ACT", Dev::kThr, kGroActs, 0},         {"OAT", Dev::kThr, kGroOats, kGroActs}};
  const K* k = nullptr;
  for (const auto& c : kinds)
    if (kind == c.name) k = &c;
  if (!k)
    throw std::invalid_argument("GroSim: unknown fault device '" + device +
                                "' (known: IRU1-6, FSS1-2, CSS1-4, TAM1-2, FHST1-2, TACH1-4, RW1-4, MTA1-3, ACT1-8, OAT1-4)");
  if (n < 1 || n > k->count)
    throw std::invalid_argument("GroSim: fault device '" + device + "': number out of range 1.." +
                                std::to_string(k->count));
  ScheduledFault f;
  f.t_us = t_us;
  f.dev = k->dev;
  f.index = k->offset + n - 1;
  f.mode = mode;
  f.axis = p.axis;
  f.high_friction = false;
  if (mode == "high_friction" && k->dev == Dev::kRw) {
    f.high_friction = true;
  } else {
    FaultMode m;
    if (!parse_fault_mode(mode, m))
      throw std::invalid_argument("GroSim: unknown fault mode '" + mode +
                                  "' (known: none, stuck, dead, biased, noisy, intermittent; RW also high_friction)");
    f.fault = DeviceFault{m, p.bias, p.sigma, p.probability};
    check_fault(f.fault, "GroSim::schedule_fault");
  }
  if (k->dev == Dev::kTam && (p.axis < -1 || p.axis > 2))
    throw std::invalid_argument("GroSim: TAM fault axis must be 0..2 or -1 (all)");
  const auto pos = std::upper_bound(faults_.begin() + static_cast<std::ptrdiff_t>(fault_pos_), faults_.end(), f,
                                    [](const ScheduledFault& a, const ScheduledFault& b) { return a.t_us < b.t_us; });
  faults_.insert(pos, f);
}

void GroSim::apply_faults(uint64_t t_us) {
  while (fault_pos_ < faults_.size() && faults_[fault_pos_].t_us <= t_us) {
    const ScheduledFault& f = faults_[fault_pos_++];
    const int i = f.index;
    switch (f.dev) {
      case Dev::kIru:
        iru_.set_fault(i, f.fault);
        break;
      case Dev::kFss:
        fss_.set_fault(i, f.fault);
        break;
      case Dev::kCss:
        css_.set_fault(i, f.fault);
        break;
      case Dev::kTam:
        for (int a = 0; a < 3; ++a)
          if (f.axis < 0 || f.axis == a) tam_.set_fault(i, a, f.fault);
        break;
      case Dev::kFhst:
        fhst_[static_cast<std::size_t>(i)]->set_fault(f.fault);
        break;
      case Dev::kTach:
        tach_.set_fault(i, f.fault);
        break;
      case Dev::kRw: {
        ActuatorFault& a = rw_fault_[static_cast<std::size_t>(i)];
        a.f = f.fault;
        a.high_friction = f.high_friction;
        GroRwaFault rf = GroRwaFault::kNone;
        if (f.high_friction) rf = GroRwaFault::kHighFriction;
        else if (f.fault.mode == FaultMode::kDead) rf = GroRwaFault::kDead;
        else if (f.fault.mode == FaultMode::kStuck) rf = GroRwaFault::kStuckDuty;
        rwa_.set_fault(i, rf);
        break;
      }
      case Dev::kMta: {
        mta_fault_[static_cast<std::size_t>(i)].f = f.fault;
        GroMtaFault mf = GroMtaFault::kNone;
        if (f.fault.mode == FaultMode::kDead) mf = GroMtaFault::kOpen;
        else if (f.fault.mode == FaultMode::kStuck) mf = GroMtaFault::kStuck;
        mta_.set_fault(i, mf);
        mta_extra_Am2_[i] = f.fault.mode == FaultMode::kBiased ? f.fault.bias : 0.0;
        break;
      }
      case Dev::kThr: {
        thr_fault_[static_cast<std::size_t>(i)].f = f.fault;
        GroThrusterFault tf = GroThrusterFault::kNone;
        if (f.fault.mode == FaultMode::kDead) tf = GroThrusterFault::kFailedClosed;
        else if (f.fault.mode == FaultMode::kStuck) tf = GroThrusterFault::kStuckOpen;
        thr_.set_fault(i, tf, std::max(thr_.time(), double(t_us) / 1e6));
        const double s0 = thr_scale0_[static_cast<std::size_t>(i)];
        thr_.set_scale(i, f.fault.mode == FaultMode::kBiased ? std::max(0.0, s0 * (1.0 + f.fault.bias)) : s0);
        break;
      }
    }
  }
}

void GroSim::draw_actuator_faults(double t0) {
  for (int i = 0; i < kGroRwaWheels; ++i) {
    const ActuatorFault& a = rw_fault_[static_cast<std::size_t>(i)];
    double extra = 0.0;
    if (a.high_friction) {
      // the RWA fault stays kHighFriction
    } else if (a.f.mode == FaultMode::kBiased) {
      extra = a.f.bias;
    } else if (a.f.mode == FaultMode::kNoisy) {
      extra = a.f.sigma * act_fault_rng_.gaussian();
    } else if (a.f.mode == FaultMode::kIntermittent) {
      const bool lost = act_fault_rng_.uniform() < a.f.probability;
      const GroRwaFault want = lost ? GroRwaFault::kDead : GroRwaFault::kNone;
      if (rwa_.fault(i) != want) rwa_.set_fault(i, want);
    }
    wheel_extra_torque_[i] = extra;
  }
  for (int k = 0; k < kGroTorquers; ++k) {
    const DeviceFault& f = mta_fault_[static_cast<std::size_t>(k)].f;
    if (f.mode == FaultMode::kNoisy) {
      mta_extra_Am2_[k] = f.sigma * act_fault_rng_.gaussian();
    } else if (f.mode == FaultMode::kIntermittent) {
      const GroMtaFault want = act_fault_rng_.uniform() < f.probability ? GroMtaFault::kOpen : GroMtaFault::kNone;
      if (mta_.fault(k) != want) mta_.set_fault(k, want);
    }
  }
  for (int i = 0; i < kGroThrusters; ++i) {
    const DeviceFault& f = thr_fault_[static_cast<std::size_t>(i)].f;
    const double s0 = thr_scale0_[static_cast<std::size_t>(i)];
    if (f.mode == FaultMode::kNoisy) {
      thr_.set_scale(i, std::max(0.0, s0 * (1.0 + f.sigma * act_fault_rng_.gaussian())));
    } else if (f.mode == FaultMode::kIntermittent) {
      const GroThrusterFault want =
          act_fault_rng_.uniform() < f.probability ? GroThrusterFault::kFailedClosed : GroThrusterFault::kNone;
      if (thr_.fault(i) != want) thr_.set_fault(i, want, t0);
    }
  }
}

}  // namespace sim
