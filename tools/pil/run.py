"""./pil run: one scenario, end to end (DESIGN.md sec 8).

Resolves the scenario (ground-command names against the DBC), picks the transport, runs the
lockstep binary (which writes bus.log, truth.csv, run.json), records the bus with the real
candump -l when on SocketCAN, then decodes telemetry, evaluates the criteria, draws the plots and
writes summary.json.
"""
import glob
import json
import os
import signal
import shutil
import subprocess
import sys
import time

from . import criteria as crit
from . import icd

ROOT = icd.ROOT
SCENARIO_DIR = os.path.join(ROOT, "hil", "scenarios")


def log(msg):
    print(f"pil: {msg}", file=sys.stderr, flush=True)


def scenario_names():
    return sorted(os.path.splitext(os.path.basename(p))[0] for p in glob.glob(os.path.join(SCENARIO_DIR, "*.json")))


def load_scenario(name):
    """The scenario file `name` (hil/scenarios/<name>.json or a path), checked against its schema
    (hil/scenarios/schema/, tools/pil/scenario_schema.py): SystemExit naming every problem otherwise."""
    path = name if name.endswith(".json") and os.path.exists(name) else os.path.join(SCENARIO_DIR, name + ".json")
    if not os.path.exists(path):
        raise SystemExit(f"pil: no scenario '{name}'; known: {', '.join(scenario_names())}")
    from . import scenario_schema
    return scenario_schema.check_file(path)


def default_bus():
    if os.path.exists("/sys/class/net/vcan0"):
        return "socketcan:vcan0", "vcan0 exists"
    return "inproc", "no vcan0 interface on this kernel"


def resolve(sc):
    if sc.get("spacecraft", "hessi") == "gro":
        from . import gro_cmd
        out = dict(sc)
        out["ground"] = gro_cmd.resolve_ground(sc)
        return out
    db = icd.load(sc.get("spacecraft", "hessi"))
    out = dict(sc)
    ground = []
    for g in sc.get("ground", []):
        g = dict(g)
        if "cmd" in g:
            g["param_id"] = icd.resolve_command(db, g["cmd"])
        ground.append(g)
    out["ground"] = ground
    return out


def binary(build_dir, spacecraft):
    exe = os.path.join(build_dir, "hil", f"pil_{spacecraft}")
    if not os.path.exists(exe):
        raise SystemExit(f"pil: {exe} not built")
    return exe


def start_candump(ifname, out_dir):
    """The real can-utils recorder, alongside the runner's own simulation-time log."""
    if shutil.which("candump") is None:
        log("candump not installed: no real candump recording")
        return None
    p = subprocess.Popen(["candump", "-l", ifname], cwd=out_dir, stdout=subprocess.DEVNULL,
                         stderr=subprocess.DEVNULL)
    time.sleep(0.3)
    return p


def stop_candump(p, out_dir):
    if p is None:
        return None
    time.sleep(0.3)
    p.send_signal(signal.SIGINT)  # the process this run started, by its pid
    try:
        p.wait(timeout=5)
    except subprocess.TimeoutExpired:
        p.kill()
        p.wait()
    logs = sorted(glob.glob(os.path.join(out_dir, "candump-*.log")))
    if not logs:
        return None
    dst = os.path.join(out_dir, "candump.log")
    os.replace(logs[-1], dst)
    return dst


def run(args):
    sc = load_scenario(args.scenario)
    name = sc.get("name", args.scenario)
    spacecraft = sc.get("spacecraft", "hessi")
    bus = args.bus
    if bus is None:
        bus, why = default_bus()
        log(f"transport: {bus} ({why}; use --bus to choose)")
    else:
        log(f"transport: {bus}")
    out_dir = args.out or os.path.join(ROOT, "runs", f"{name}-{time.strftime('%Y%m%d-%H%M%S')}")
    os.makedirs(out_dir, exist_ok=True)
    resolved = resolve(sc)
    rpath = os.path.join(out_dir, "scenario.json")
    with open(rpath, "w") as f:
        json.dump(resolved, f, indent=2)

    cmd = [binary(args.build_dir, spacecraft), "--scenario", rpath, "--bus", bus, "--seed", str(args.seed),
           "--speed", str(args.speed), "--out", out_dir]
    if args.duration:
        cmd += ["--duration", str(args.duration)]
    if args.kill_fsw_at is not None:
        cmd += ["--kill-fsw-at", str(args.kill_fsw_at)]
    if args.dead_ticks:
        cmd += ["--dead-ticks", str(args.dead_ticks)]
    if args.tick_timeout_ms:
        cmd += ["--tick-timeout-ms", str(args.tick_timeout_ms)]
    cd = start_candump(bus.split(":", 1)[1], out_dir) if bus.startswith("socketcan:") and not args.no_candump else None
    t0 = time.time()
    limit = getattr(args, "wall_limit", None)
    try:
        rc = run_limited(cmd, limit)
    finally:
        candump_log = stop_candump(cd, out_dir)
    if rc is None:
        raise SystemExit(f"pil: {name} exceeded its wall-time limit of {limit:.0f} s and was stopped "
                         f"(a hang, or a much slower machine: see {out_dir}; --wall-limit raises it)")
    if rc != 0:
        raise SystemExit(f"pil: lockstep run failed (exit {rc}); see output above")
    return post_process(out_dir, sc, args, time.time() - t0, candump_log, bus)


def run_logged(args, log_path):
    """run(args) with every line of output, this process's and the lockstep binary's, going to log_path
    (for worker processes: sweep cases, test-tier scenarios). Returns (summary or None, error text or
    None, wall seconds); a failure of the run is returned, not raised."""
    import traceback
    os.makedirs(os.path.dirname(os.path.abspath(log_path)), exist_ok=True)
    sys.stdout.flush()
    sys.stderr.flush()
    saved = os.dup(1), os.dup(2)
    fd = os.open(log_path, os.O_WRONLY | os.O_CREAT | os.O_TRUNC, 0o644)
    os.dup2(fd, 1)
    os.dup2(fd, 2)
    os.close(fd)
    t0 = time.time()
    summary, err = None, None
    try:
        summary = run(args)
    except SystemExit as e:
        err = str(e.code) if e.code not in (None, 0) else None
        if err:
            print(err, file=sys.stderr)
    except Exception as e:  # one broken case is a failed case, not the end of its caller
        traceback.print_exc()
        err = f"{type(e).__name__}: {e}"
    finally:
        sys.stdout.flush()
        sys.stderr.flush()
        os.dup2(saved[0], 1)
        os.dup2(saved[1], 2)
        os.close(saved[0])
        os.close(saved[1])
    return summary, err, time.time() - t0


def run_limited(cmd, limit_s=None):
    """Runs the lockstep binary; returns its exit status, or None when it outlived limit_s of wall time.
    With a limit the runner gets a process group of its own, so that on expiry it and the flight
    processes it started (and nothing else) are killed."""
    if not limit_s:
        return subprocess.run(cmd).returncode
    p = subprocess.Popen(cmd, start_new_session=True)
    try:
        return p.wait(timeout=limit_s)
    except subprocess.TimeoutExpired:
        try:
            os.killpg(p.pid, signal.SIGKILL)  # this run's own group: the runner and its flight processes
        except ProcessLookupError:
            pass
        p.wait()
        return None
    except BaseException:
        try:
            os.killpg(p.pid, signal.SIGKILL)
        except ProcessLookupError:
            pass
        p.wait()
        raise


def post_process(out_dir, sc, args, wall_total, candump_log=None, bus=None):
    name = sc.get("name", args.scenario)
    with open(os.path.join(out_dir, "run.json")) as f:
        runrec = json.load(f)
    nrows, _ = icd.decode_log(os.path.join(out_dir, "bus.log"), os.path.join(out_dir, "telemetry.csv"),
                              sc.get("spacecraft", "hessi"))
    truth = icd.read_csv_columns(os.path.join(out_dir, "truth.csv"))
    telem = icd.read_csv_columns(os.path.join(out_dir, "telemetry.csv"))
    fsw_log = os.path.join(out_dir, (runrec["nodes"][0]["name"] if runrec.get("nodes") else "ACS") + ".log")
    if "fsw_cycle" not in runrec and os.path.exists(fsw_log):
        runrec["fsw_cycle"] = parse_fsw_cycle(fsw_log)
    truncated = runrec["sim_seconds"] + 1e-6 < sc.get("duration_s", 0)
    ctx = crit.context(truth, telem, runrec, sc, truncated)
    harness = {"transport": bus, "kill_fsw_at": args.kill_fsw_at}
    with open(os.path.join(out_dir, "harness.json"), "w") as f:
        json.dump(harness, f, indent=2)
    criteria_list = with_harness_criteria(sc.get("criteria", []), harness, runrec)
    results = crit.evaluate(criteria_list, ctx)
    evaluated = [c for c in results if c["pass"] is not None]
    summary = {
        "scenario": name,
        "seed": runrec["seed"],
        "transport": runrec["transport"],
        "sim_seconds": runrec["sim_seconds"],
        "wall_seconds": round(runrec["wall_seconds"], 3),
        "pass": bool(evaluated) and all(c["pass"] for c in evaluated),
        "truncated": truncated,
        "criteria": results,
        "dead_nodes": [n["name"] for n in runrec["nodes"] if n["dead"]],
        "nodes": runrec["nodes"],
        "overruns": runrec["overruns"],
        "frames_logged": runrec["frames_logged"],
        "fsw_cycle": runrec.get("fsw_cycle"),
        "initial": runrec.get("initial"),
        "files": {"bus_log": "bus.log", "truth": "truth.csv", "telemetry": "telemetry.csv",
                  "candump": os.path.basename(candump_log) if candump_log else None},
    }
    if not args.no_plots:
        plots = __import__("tools.pil.plots", fromlist=["make_plots"])
        make = plots.make_gro_plots if sc.get("spacecraft", "hessi") == "gro" else plots.make_plots
        made = make(out_dir, truth, telem, name)
        summary["files"]["plots"] = [os.path.relpath(p, out_dir) for p in made]
    with open(os.path.join(out_dir, "summary.json"), "w") as f:
        json.dump(summary, f, indent=2)
    print_summary(summary, out_dir)
    summary["out_dir"] = out_dir  # for callers; not in summary.json
    return summary


def with_harness_criteria(criteria_list, harness, runrec):
    """The scenario's criteria plus the checks the harness makes of every run (harness.json in the run folder:
    what the run was started with), so that no run passes on a bus it was not meant to use or with a node
    that stopped answering:
      DESIGN-4-TRANSPORT  run.json's transport is the one the run was started on (no silent in-process run
                          where SocketCAN was asked for)
      DESIGN-4-LOCKSTEP   no flight node declared dead (added when the run has flight nodes - the simulator-only
                          scenarios have none - and the scenario no dead-node criterion of its own)
      DESIGN-4-DEAD       with kill_fsw_at (the node is killed on purpose): declared dead within dead_ticks + 1
                          ticks of the kill; replaces the scenario's own dead-node criteria"""
    out = list(criteria_list)
    node = runrec["nodes"][0]["name"] if runrec.get("nodes") else "ACS"
    if harness.get("kill_fsw_at") is not None:
        k = harness["kill_fsw_at"]
        out = [c for c in out if c["metric"] != "dead_nodes"] + [{
            "id": "DESIGN-4-DEAD", "description": "flight node killed: declared dead after dead_ticks missed ticks",
            "metric": "node_dead_at", "node": node, "op": "in",
            "limit": [k, k + (runrec["dead_ticks"] + 1) * runrec["tick_us"] / 1e6]}]
    elif runrec.get("nodes") and not any(c["metric"] in ("dead_nodes", "node_dead_at") for c in out):
        out.append({"id": "DESIGN-4-LOCKSTEP", "description": "no flight node declared dead (harness check)",
                    "metric": "dead_nodes", "op": "==", "limit": 0, "units": "nodes"})
    if harness.get("transport"):
        out.append({"id": "DESIGN-4-TRANSPORT",
                    "description": f"the run used the transport it was started on, {harness['transport']} "
                                   "(harness check)",
                    "metric": "run_transport", "op": "==", "limit": harness["transport"], "units": ""})
    return out


def parse_fsw_cycle(path):
    import re
    with open(path, errors="replace") as f:
        for line in f:
            m = re.search(r"(\d+) steps, cycle mean ([\d.]+) us, worst ([\d.]+) us", line)
            if m:
                return {"source": "socketcan process (hal)", "steps": int(m.group(1)),
                        "mean_us": float(m.group(2)), "worst_us": float(m.group(3))}
    return None


def _fmt(v):
    if v is None:
        return "-"
    if isinstance(v, float):
        return f"{v:.4g}"
    if isinstance(v, list):
        return "[" + ", ".join(_fmt(x) for x in v) + "]"
    return str(v)


def print_summary(s, out_dir):
    print(f"\n=== {s['scenario']}  seed {s['seed']}  {s['transport']}  "
          f"{s['sim_seconds']:.1f} sim s in {s['wall_seconds']:.1f} wall s"
          f"{'  (TRUNCATED run)' if s['truncated'] else ''}")
    for c in s["criteria"]:
        st = "PASS" if c["pass"] else ("skip" if c["pass"] is None else "FAIL")
        print(f"  [{st}] {c['id']:<16} {c['description']}\n"
              f"         measured {_fmt(c['measured'])} {c['units']}  (limit {c['op']} {_fmt(c['limit'])})"
              + (f"  {c['note']}" if c.get("note") else ""))
    if s["dead_nodes"]:
        print(f"  dead nodes: {', '.join(s['dead_nodes'])}")
    if s.get("fsw_cycle"):
        fc = s["fsw_cycle"]
        print(f"  flight cycle: mean {fc['mean_us']:.1f} us, worst {fc['worst_us']:.1f} us ({fc['source']})")
    print(f"  RESULT: {'PASS' if s['pass'] else 'FAIL'}")
    print(f"  run folder: {out_dir}")
    if s["files"].get("plots"):
        print(f"  plots: {os.path.join(out_dir, 'plots')}/ ({', '.join(os.path.basename(p) for p in s['files']['plots'])})")
