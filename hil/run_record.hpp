// run_record.hpp - run.json, the lockstep record a runner leaves (read by tools/pil/run.py, sweep.py, bench.py,
// tests.py), built as a JSON object. The common keys come from the run config and result; each runner appends its
// own (initial state, simulator counters, flight cycle time, ...).
//
// Numbers keep the precision the record has always had (fixed decimals for times, N significant digits for the
// state), so that a tool sees the same values as before: rec_fixed / rec_sig round exactly as printf's %.Nf / %.Ng.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "lockstep.hpp"

namespace hil {

/// Keys in insertion order, as written.
using RunRecord = nlohmann::ordered_json;

/// v rounded as printf("%.*f", decimals, v) rounds it, as a JSON number (null when v is not finite).
RunRecord rec_fixed(double v, int decimals);
/// v rounded as printf("%.*g", digits, v) rounds it (what an ostream with precision(digits) writes), as a JSON
/// number (an integer when that text is one; null when v is not finite).
RunRecord rec_sig(double v, int digits);

/// The keys every runner writes: scenario, seed, transport, sim_seconds, wall_seconds, ticks, tick_us,
/// frames_logged, speed, overruns, bus_log_every_ticks, bus_log_full_until_s, dead_ticks, handshake_ok, nodes.
RunRecord run_record(const RunConfig& cfg, const RunResult& r, const std::string& transport);

/// Writes the record to `path` (2-space indented); throws std::runtime_error when it cannot.
void write_run_record(const std::string& path, const RunRecord& rec);

}  // namespace hil
