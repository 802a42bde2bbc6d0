// main_hessi.cpp - pil_hessi: runs a HESSI scenario in lockstep, inproc or over SocketCAN.
// Usually started by ./pil run (tools/pil), which resolves ground-command names against the DBC.
// The scenario becomes a run in hessi_scenario.cpp (pure), the bus in transport_factory.cpp, the telemetry-driven
// ground operator in hessi_operator.cpp; this file wires them and writes run.json.
#include <cstdio>
#include <exception>
#include <nlohmann/json.hpp>
#include <string>

#include "devices/iad.hpp"
#include "hessi/hessi_sim.hpp"
#include "hessi_operator.hpp"
#include "hessi_scenario.hpp"
#include "lockstep.hpp"
#include "run_record.hpp"
#include "runner_args.hpp"
#include "scenario_file.hpp"
#include "scenario_schema.hpp"
#include "transport_factory.hpp"

extern "C" {
#include "hessi_acs.h"
#include "hessi_icd.h"
}

namespace {

constexpr double kDeg = M_PI / 180.0;

void usage(std::FILE* f) {
    std::fprintf(f,
                 "usage: pil_hessi --scenario FILE.json [--bus inproc|socketcan:IF] [--seed N]\n"
                 "                 [--speed X] [--out DIR] [--duration S] [--fsw PATH] [--no-spawn]\n"
                 "                 [--kill-fsw-at S] [--dead-ticks N] [--tick-timeout-ms MS]\n"
                 "\n"
                 "Runs one HESSI scenario in lockstep at 8 Hz: the simulator (truth, magnetometer, torque\n"
                 "rods) against the HESSI ACS flight node, and writes bus.log (candump -l, simulation\n"
                 "time), truth.csv and run.json into DIR.\n"
                 "  --bus inproc           flight node linked into this process (default)\n"
                 "  --bus socketcan:IF     flight node is its own process on interface IF; started by\n"
                 "                         this program (--fsw PATH, default ../fsw/hessi_fsw next to\n"
                 "                         this binary) unless --no-spawn\n"
                 "  --seed N               seed of every random stream (initial conditions, noise)\n"
                 "  --speed X              pace to X times real time (0 = as fast as possible)\n"
                 "  --kill-fsw-at S        kill the flight node at simulation time S (dead-node test)\n"
                 "  --dead-ticks N         consecutive missed DONEs before a node is declared dead\n"
                 "  --tick-timeout-ms MS   socketcan: wall time to wait for DONE before a tick counts missed\n"
                 "The scenario file's keys are described in hil/scenarios/README.md; the file is checked against\n"
                 "hil/scenarios/schema/hessi.schema.json first (exit 2 with the key, range and unit of each problem).\n");
}

/// run.json "initial": the drawn initial state and orbit (10 significant digits).
hil::RunRecord initial_record(const sim::HessiSimConfig& cfg) {
    auto n = [](double v) { return hil::rec_sig(v, 10); };
    const Eigen::Vector3d pa = sim::principal_spin_axis(cfg.inertia);
    hil::RunRecord j;
    j["q_ib"] = {n(cfg.initial.q_ib.w()), n(cfg.initial.q_ib.x()), n(cfg.initial.q_ib.y()), n(cfg.initial.q_ib.z())};
    j["omega_b"] = {n(cfg.initial.omega_b.x()), n(cfg.initial.omega_b.y()), n(cfg.initial.omega_b.z())};
    j["raan_deg"] = n(cfg.orbit.raan_rad / kDeg);
    j["arg_lat_deg"] = n(cfg.orbit.arg_latitude0_rad / kDeg);
    j["altitude_km"] = n(cfg.orbit.altitude_m / 1e3);
    j["inclination_deg"] = n(cfg.orbit.inclination_rad / kDeg);
    j["sun_ecliptic_longitude_deg"] = n(cfg.sun.ecliptic_longitude0_rad / kDeg);
    j["principal_axis_tilt_deg"] = n(sim::principal_axis_tilt(cfg.inertia) / kDeg);
    j["principal_axis_b"] = {n(pa.x()), n(pa.y()), n(pa.z())};
    return j;
}

}  // namespace

int main(int argc, char** argv) {
    hil::RunnerArgs args;
    const int st = hil::parse_runner_args(argc, argv, "pil_hessi", usage, args, nullptr);
    if (st >= 0) return st;
    nlohmann::json sc;
    if (const int rs = hil::read_scenario("pil_hessi", args.scenario_path, args.out_dir, sc); rs >= 0) return rs;
    if (const int rs = hil::check_scenario_schema("pil_hessi", args.scenario_path, sc, "hessi"); rs >= 0) return rs;
    hil::HessiRunSetup setup;
    try {
        setup = hil::hessi_setup_from_scenario(sc, args);
        hil::parse_bus(args.bus);
    } catch (const std::exception& e) {
        std::fprintf(stderr, "pil_hessi: %s\n", e.what());
        return 2;
    }

    try {
        const sim::HessiSimConfig& cfg = setup.sim;
        hil::RunConfig& rc = setup.run;
        const hil::HessiGroundOperator op(setup);
        op.install(rc);

        // ---------------------------------------------------------------- nodes and transport
        static hessi_acs_t acs;  // the linked flight node (inproc); one state struct
        hessi_acs_init(&acs);
        hil::NodeWanted node;
        node.name = "ACS";
        node.done_id = HESSI_ICD_DONE_ACS_FRAME_ID;
        node.hello_id = HESSI_ICD_HELLO_ACS_FRAME_ID;
        node.ops = &HESSI_ACS_OPS;
        node.node = &acs;
        node.fsw_name = "hessi_fsw";
        hil::TransportSetup t = hil::make_transport(args, rc.step_id, {node});

        sim::HessiSim model(cfg);
        for (const auto& d : setup.disturbances) model.schedule_disturbance(d.t0_us, d.t1_us, d.torque_Nm, d.inertial);
        for (const auto& f : setup.device_faults) model.schedule_fault(f.t_us, f.device, f.mode);
        std::fprintf(stderr,
                     "pil: %s on %s, seed %llu, %.0f s: orbit %.0f km / %.1f deg, tip-off |w_t| = %.2f deg/s, "
                     "spin %.2f deg/s\n",
                     rc.scenario.c_str(), t.name.c_str(), (unsigned long long)args.seed, setup.duration_s,
                     cfg.orbit.altitude_m / 1e3, cfg.orbit.inclination_rad / kDeg, setup.transverse_rate_rad_s / kDeg,
                     setup.spin_rate_rad_s / kDeg);
        const hil::RunResult r = hil::run_lockstep(rc, model, *t.transport, t.nodes);
        if (auto* sct = dynamic_cast<hil::SocketcanTransport*>(t.transport.get())) sct->reap(5000);

        // ---------------------------------------------------------------- run record
        hil::RunRecord rec = hil::run_record(rc, r, t.name);
        rec["initial"] = initial_record(cfg);
        rec["mode_log"] = op.mode_log();
        rec["ground_operator"] = op.fired();
        if (op.has_balance()) rec["balance"] = op.balance_record();
        rec["sim"] = {{"tqr_frames", model.tqr_frames()}, {"bad_frames", model.bad_frames()},
                      {"iad_frames", model.iad_frames()}, {"iad_refused", model.iad_refused()},
                      {"iad_steps", {model.iad_steps(0), model.iad_steps(1)}},
                      {"principal_tilt_deg", hil::rec_sig(model.principal_tilt_deg(), 6)}};
        if (t.inproc) {
            rec["fsw_cycle"] = {{"source", "inproc"},
                                {"steps", t.inproc->steps()},
                                {"mean_us", hil::rec_sig(t.inproc->cycle_mean_us(), 10)},
                                {"worst_us", hil::rec_sig(t.inproc->cycle_worst_us(), 10)}};
        }
        hil::write_run_record(args.out_dir + "/run.json", rec);
        std::fprintf(stderr, "pil: done: %.1f sim s in %.2f wall s (%.0fx real time), %llu frames\n", r.sim_seconds,
                     r.wall_seconds, r.wall_seconds > 0 ? r.sim_seconds / r.wall_seconds : 0.0,
                     (unsigned long long)r.frames_logged);
        return r.handshake_ok ? 0 : 3;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "pil_hessi: error: %s\n", e.what());
        return 1;
    }
}
