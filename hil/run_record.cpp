// run_record.cpp - see run_record.hpp.
#include "run_record.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <stdexcept>

namespace hil {

namespace {

RunRecord parse_number(const char* text, double v) {
  if (!std::isfinite(v)) return nullptr;
  return RunRecord::parse(text);
}

}  // namespace

RunRecord rec_fixed(double v, int decimals) {
  char buf[512];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return parse_number(buf, v);
}

RunRecord rec_sig(double v, int digits) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*g", digits, v);
  return parse_number(buf, v);
}

RunRecord run_record(const RunConfig& cfg, const RunResult& r, const std::string& transport) {
  RunRecord rec;
  rec["scenario"] = cfg.scenario;
  rec["seed"] = cfg.seed;
  rec["transport"] = transport;
  rec["sim_seconds"] = rec_fixed(r.sim_seconds, 6);
  rec["wall_seconds"] = rec_fixed(r.wall_seconds, 3);
  rec["ticks"] = r.ticks;
  rec["tick_us"] = cfg.tick_us;
  rec["frames_logged"] = r.frames_logged;
  rec["speed"] = rec_sig(cfg.speed, 6);
  rec["overruns"] = r.overruns;
  rec["bus_log_every_ticks"] = cfg.bus_log_every_ticks;
  rec["bus_log_full_until_s"] = rec_fixed(double(cfg.bus_log_full_until_us) / 1e6, 3);
  rec["dead_ticks"] = cfg.dead_ticks;
  rec["handshake_ok"] = r.handshake_ok;
  rec["nodes"] = RunRecord::array();
  for (const auto& n : r.nodes) {
    RunRecord j;
    j["name"] = n.name;
    j["dead"] = n.dead;
    j["dead_at_tick"] = n.dead_at_tick;
    j["dead_at_s"] = rec_fixed(double(n.dead_at_tick * cfg.tick_us) / 1e6, 3);
    j["missed_ticks"] = n.missed_ticks;
    j["late_frames"] = n.late_frames;
    rec["nodes"].push_back(j);
  }
  return rec;
}

void write_run_record(const std::string& path, const RunRecord& rec) {
  std::ofstream f(path);
  if (!f) throw std::runtime_error("cannot write " + path);
  f << rec.dump(2) << "\n";
  if (!f) throw std::runtime_error("cannot write " + path);
}

}  // namespace hil
