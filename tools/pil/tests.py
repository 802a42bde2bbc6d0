"""./pil test: every test tier, in order; each prints what it checks and a PASS/FAIL line, and the
run ends with the time each tier took against its budget (README "Test tiers").

  unit       ctest on build/: the GoogleTest executable, the ICD drift check, the flight-code
             symbol-rule self-test, the Python tool tests (each of these runs once, here only)
  sanitizer  the GoogleTest executable of build-san/ (ASan + UBSan), and one short representative
             scenario per spacecraft area in-process on the sanitizer build
  scenarios  every scenario of hil/scenarios in-process (two at a time), a launch-sweep sample, the
             balance procedure, determinism (same seed -> byte-identical bus.log)
  vm         SocketCAN in the qemu VM: a scenario over vcan0 with real candump, equality of its frames
             with the in-process run, live ./pil cmd + ./pil monitor, dead-node detection

Every scenario run has a wall-time limit (WALL_LIMIT_S), so that a hang fails at once with a message
instead of stalling the suite. Long campaigns are not here: `./pil sweep` (seed sweeps; the tier runs a
sample of two seeds) and `./pil bench`.
"""
import argparse
import concurrent.futures as cf
import filecmp
import json
import multiprocessing as mp
import os
import shutil
import subprocess
import sys
import time

from . import criteria as crit
from . import icd
from . import run as runmod

ROOT = icd.ROOT
PIL = os.path.join(ROOT, "pil")
TEST_RUNS = os.path.join(ROOT, "runs", "test")
JOBS = 2  # scenarios at a time (this machine class has two cores)

INPROC_SCENARIOS = ["hessi-acquisition", "hessi-acquisition-4dps", "hessi-commands", "hessi-fss-failure",
                    "hessi-reboot", "hessi-reboot-spec", "hessi-launch", "hessi-spin-up", "hessi-idle-trip-beta",
                    "hessi-idle-trip-rate", "hessi-eclipse", "hessi-bad-commands", "hessi-balance", "hessi-spin-hold",
                    "hessi-prec-albedo-045", "hessi-mag-coupling", "hessi-spin-hold-eclipse",
                    "hessi-spin-up-spec", "hessi-idle-trip-beta-spec",
                    # hessi-launch-balance judges the pre-balance Normal too, so hessi-launch-prebalance (the same
                    # launch without the balance) is left to ./pil sweep
                    "hessi-launch-balance",
                    "gro-sim-openloop", "gro-sim-orbit", "gro-obc-sensing",
                    "gro-obc-commands", "gro-attdet-hold", "gro-attdet-slew", "gro-attdet-faults",
                    "gro-attdet-fss", "gro-mode-matrix", "gro-sim-oat-burn", "gro-tmm", "gro-npm-hold",
                    "gro-npm-hold-nomag"]
# The sanitizer tier runs the unit tests and a short representative scenario per area on the ASan+UBSan
# build: HESSI's command handlers with bad input and mode changes (hessi-commands), its sensing and
# acquisition with a failed FSS (hessi-fss-failure); the GRO OBC with every ground command, malformed ones
# included (gro-obc-commands), and ATTEST with device faults (gro-attdet-faults). The other scenarios run
# the same code on the release build in the scenarios tier.
SANITIZER_SCENARIOS = ["hessi-commands", "hessi-fss-failure", "gro-obc-commands", "gro-attdet-faults"]
# plots are drawn (and so exercised) for these; the others skip them to keep the tier short
PLOT_SCENARIOS = ("hessi-acquisition", "hessi-launch", "gro-sim-openloop", "gro-obc-sensing", "gro-attdet-hold")
# the launch sweep's sample in the tier (seed 1 runs above; `./pil sweep` runs the full 50)
LAUNCH_SAMPLE_SEEDS = [2, 3]
# extra seeds run in the scenarios tier (sunlit and eclipse reboot starts; the spec case starts in eclipse)
SCENARIO_SEEDS = {"hessi-reboot": [1, 2, 3, 4, 5], "hessi-reboot-spec": [2],
                  # the spec's Spin law fails on 14 of 20 seeds, seed 1 not among them (D-100, D-140)
                  "hessi-spin-up-spec": [3],
                  # seed 1 meets every D-114 figure; seed 20 is the recorded high-range gyro drift finding (D-155)
                  "gro-tmm": [1, 20]}
# Recorded findings (issue 13): scenarios whose criteria are at the seed's figures and which the flight design does
# not meet yet, each failure explained in docs/decisions.md. The limit stays the seed's; the tier checks that such a
# scenario fails exactly these criteria (criterion ids, with multiplicity) - no other criterion, and none of these
# passes unnoticed: a fixed finding fails the check until its entry here is removed. Key: (scenario, seed);
# value: [(criterion id, why)], one pair per failing criterion.
KNOWN_FINDINGS = {
    ("gro-npm-hold", 1): [("DERIVED-NPM-MOMENTUM", "D-145: the orbit-mean body momentum still moves 2.2 N m s per "
                                                   "orbit in orbits 3-5 (MAGCON's HCENT centering, tau 3 orbits, "
                                                   "left out of the limit's derivation)")],
    ("hessi-acquisition", 1): [("HESSI-3.2-R6", "D-095: 6 deg/s tip-off not damped to 0.05 deg/s within 2.5 h")],
    ("hessi-mag-coupling", 1): [("HESSI-3.2-R6", "D-095, D-099: as hessi-acquisition; a 3 % TQR_COMP residual "
                                                 "triples the residual rate")],
    ("hessi-spin-hold", 1): [("HESSI-3.2-R4", "D-094: spin control breaks the 180 arcsec / 10 rev stability where "
                                              "it acts")],
    ("hessi-spin-hold-eclipse", 1): [
        ("HESSI-3.2-R4", "D-094: with spin control in eclipse only (P-18) the eclipse windows carry it"),
        ("HESSI-6.4.2-R1", "D-094: at 10 A.m2 in eclipse only the rate is not recovered against the drag: the "
                           "hysteresis never cycles")],
    ("hessi-idle-trip-beta-spec", 1): [("HESSI-3.2-R3", "D-096: TIME_BETA_PERSIST = 0 (the spec's one-cycle "
                                                        "test): Prec->Normal on one FSS sample, Normal entered "
                                                        "above 0.2 deg (D-140 fixes it)")],
    ("hessi-spin-up-spec", 3): [(i, "D-042 at 0 (the spec's Spin law): Spin ends in Idle with flag 5 at 19752 s, the "
                                   "ground's Precession ends in Idle flag 2 3 s later (14 of 20 seeds fail)") for i in
                                ("HESSI-5.4-R1", "HESSI-5.4-R1", "HESSI-5.3-R1", "HESSI-6.4.2-R1", "HESSI-3.2-R3",
                                 "HESSI-3.2-R2", "HESSI-3.2-R4", "DERIVED-3.2-R4-WINDOWS")],
    ("hessi-launch-balance", 1): [("HESSI-6.7-R3", "D-141, D-043: the first IAD move removes 79 %, not the digest S-13 "
                                                   "90 % (the spec's lumped-mass formula against the distributed "
                                                   "array); met from the second move on")],
    ("gro-tmm", 20): [("D114-TMM-LIMIT-CYCLE-E-X", "D-155: the law holds E in 0.44 deg, the truth limit cycle "
                                                   "is 0.88 deg: high-range gyro drift (6.4 arcsec/s on X) "
                                                   "integrated without ATTEST in TMM (13 of 20 seeds fail a truth "
                                                   "limit-cycle or the Z rate-band criterion)")],
    ("hessi-reboot", 3): [("HESSI-3.2-R3", "D-093: the reboot's pointing settles onto the 0.2 deg bound itself "
                                           "(3 of 20 seeds 0.2001-0.2059 deg)")],
}
# Wall-time limit of one scenario run [s]: a hang fails fast with a clear message. Generous (several times
# what a run takes here on a loaded machine), so that a slow machine does not fail; the sanitizer build runs
# SANITIZER_SLOWDOWN times longer.
WALL_LIMIT_S = 600.0
SANITIZER_SLOWDOWN = 3.0
# Per-tier budget [s] on this 2-core machine (README "Test tiers"); exceeding it is reported, not failed:
# timing is no pass/fail criterion on a shared machine.
TIER_BUDGET_S = {"unit": 60, "sanitizer": 60, "scenarios": 300, "vm": 360}
# hessi-launch (separation to science, ~44 h simulated) passes with the D-042 Spin-mode gate.
VM_DURATION_S = 60.0      # socketcan run in the VM (TCG is slow; the inproc twin is compared frame by frame)
VM_GRO_DURATION_S = 40.96  # 320 ticks: the GRO OBC node over socketcan in the VM, compared with its inproc twin
VM_ATTDET_DURATION_S = 819.2  # 6400 ticks, 25 ATTEST cycles: gro-attdet-hold over socketcan in the VM
VM_ATTDET_SETTLED_S = 300.0   # from here the VM run's estimate must hold the hold scenario's 10 arcsec per axis
VM_SEED = 11
VM_BUS = "socketcan:vcan0"  # every VM run must report this transport (run.json), never a silent in-process run


def log(msg):
    print(f"pil test: {msg}", file=sys.stderr, flush=True)


def _ns(scenario, out, **kw):
    d = dict(scenario=scenario, bus="inproc", seed=1, speed=0.0, out=out, duration=None, kill_fsw_at=None,
             dead_ticks=None, tick_timeout_ms=None, no_plots=False, no_candump=False,
             build_dir=os.path.join(ROOT, "build"), wall_limit=WALL_LIMIT_S)
    d.update(kw)
    return argparse.Namespace(**d)


class Tally:
    def __init__(self):
        self.passed, self.failed = [], []

    def check(self, name, ok, detail=""):
        (self.passed if ok else self.failed).append(name)
        print(f"[{'PASS' if ok else 'FAIL'}] {name}" + (f": {detail}" if detail else ""), flush=True)
        return ok


def _case(ns):
    """Worker process: one scenario run, its output into <out>/run.txt. Returns (summary or None, error)."""
    summary, err, _ = runmod.run_logged(ns, os.path.join(ns.out, "run.txt"))
    if summary:
        summary = {k: summary[k] for k in ("pass", "sim_seconds", "wall_seconds", "criteria", "dead_nodes",
                                           "transport")}
    return summary, err


def judge_case(s, known, require_pass=True):
    """Verdict of one finished run (its summary): (ok, label suffix, detail). ok needs the in-process transport, no
    dead node and, with require_pass, every criterion passed - or, for a recorded finding (`known`, a
    KNOWN_FINDINGS value), exactly the recorded criteria failed, no more and no fewer."""
    failed = [c["id"] for c in s["criteria"] if c["pass"] is False]
    suffix = ""
    if known is not None:
        passes = sorted(failed) == sorted(i for i, _ in known)
        suffix = f" [recorded finding: fails exactly {', '.join(sorted(i for i, _ in known))}]"
    else:
        passes = s["pass"] or not require_pass
    ok = passes and s["transport"] == "inproc" and not s["dead_nodes"]
    detail = (f"{s['sim_seconds']:.0f} sim s in {s['wall_seconds']:.1f} s"
              + (f"; failed: {', '.join(failed)}" if failed else "")
              + (f" ({'; '.join(f'{k}: {v}' for k, v in known)})" if known else "")
              + (f"; dead nodes {s['dead_nodes']}" if s["dead_nodes"] else "")
              + ("" if s["transport"] == "inproc" else f"; transport {s['transport']}, not inproc"))
    return ok, suffix, detail


def run_cases(t, cases, jobs=JOBS, require_pass=True):
    """Runs (label, namespace) cases `jobs` at a time in worker processes and checks each: the run
    finished, it used the in-process transport, no node was declared dead, and (require_pass) every
    criterion passed. Returns {label: summary} of the runs that finished."""
    done = {}
    ctx = mp.get_context("fork")  # the workers need nothing re-imported; the parent has no threads here
    with cf.ProcessPoolExecutor(max_workers=jobs, mp_context=ctx) as pool:
        futs = {pool.submit(_case, ns): (label, ns) for label, ns in cases}
        for fut in cf.as_completed(futs):
            label, ns = futs[fut]
            try:
                s, err = fut.result()
            except Exception as e:  # the worker itself died
                s, err = None, f"worker failed: {type(e).__name__}: {e}"
            if s is None:
                t.check(label, False, f"{err or 'no summary'} (log: {os.path.join(ns.out, 'run.txt')})")
                continue
            ok, suffix, detail = judge_case(s, KNOWN_FINDINGS.get((ns.scenario, ns.seed)) if require_pass else None,
                                            require_pass)
            t.check(label + suffix, ok, detail)
            done[label] = s
    return done


def _ctest(build, label, t):
    r = subprocess.run(["ctest", "--test-dir", os.path.join(ROOT, build), "--output-on-failure", "-j2"])
    t.check(f"{label}: ctest in {build}/", r.returncode == 0, f"exit {r.returncode}")


def tier_unit(t):
    _ctest("build", "unit", t)


def tier_sanitizer(t):
    # the GoogleTest executable once, as one process (ctest would start it once per test: 600 ASan start-ups);
    # the build checks and the Python tests do not depend on the build type and ran in the unit tier
    exe = os.path.join(ROOT, "build-san", "unit_tests", "unit_tests")
    r = subprocess.run([exe, "--gtest_brief=1"])
    t.check("sanitizer: the GoogleTest executable on the ASan+UBSan build (build-san/)", r.returncode == 0,
            f"exit {r.returncode}")
    cases = [(f"sanitizer: {sc} in-process on the ASan+UBSan build",
              _ns(sc, os.path.join(TEST_RUNS, f"san-{sc}"), no_plots=True, seed=SCENARIO_SEEDS.get(sc, [1])[0],
                  build_dir=os.path.join(ROOT, "build-san"), wall_limit=WALL_LIMIT_S * SANITIZER_SLOWDOWN))
             for sc in SANITIZER_SCENARIOS]
    run_cases(t, cases)


def tier_scenarios(t):
    cases = []
    for sc in INPROC_SCENARIOS:
        for seed in SCENARIO_SEEDS.get(sc, [1]):
            out = os.path.join(TEST_RUNS, sc if seed == 1 else f"{sc}-seed{seed}")
            cases.append((f"scenario {sc} seed {seed} (inproc)",
                          _ns(sc, out, seed=seed, no_plots=sc not in PLOT_SCENARIOS or seed != 1)))
    # the longest first, so that the two workers finish together
    order = {n: i for i, n in enumerate(["hessi-bad-commands", "hessi-launch", "gro-attdet-hold", "hessi-spin-hold",
                                         "gro-sim-openloop", "gro-obc-sensing"])}
    cases.sort(key=lambda c: order.get(c[1].scenario, len(order)))
    run_cases(t, cases)
    # "from any orientation": a sample of the launch sweep, in parallel
    from . import sweep
    out = os.path.join(TEST_RUNS, "launch-sweep-sample")
    cases = sweep.run_sweep("hessi-launch", LAUNCH_SAMPLE_SEEDS, JOBS, out, os.path.join(ROOT, "build"),
                            progress=False, prune_logs=True)
    t.check(f"HESSI-3.2-R7 launch sweep sample: seeds {LAUNCH_SAMPLE_SEEDS} all reach Normal and meet every criterion",
            sweep.sweep_ok(cases), "; ".join(f"seed {c['seed']}: {'PASS' if c.get('pass') else 'FAIL'}"
                                             for c in sorted(cases, key=lambda c: c["seed"])))
    # on-orbit balance (sec 6.7): the ground tool closes the loop against the simulated IADs
    from . import balance
    passes = balance.iterate("hessi-balance", os.path.join(TEST_RUNS, "balance"), iterations=5, tol_deg=0.0044)
    tilts = [p["truth_tilt_deg"] for p in passes]
    t.check("HESSI-6.7-R3 balance: the SAS bias converges to <= 0.0044 deg (two 0.0022 deg IAD resolutions) "
            "within 5 IAD moves, on simulator truth too", passes[-1]["b_abs_deg"] <= 0.0044 and tilts[-1] <= 0.0044,
            f"truth tilt per pass {', '.join(f'{x:.5f}' for x in tilts)} deg")
    t.check("HESSI-6.7-R3 balance: each IAD move removes >= 70 % of the tilt while it exceeds one IAD step "
            "(the spec's lumped-mass formula against the distributed-mass plant, D-043)",
            all(b <= 0.3 * a for a, b in zip(tilts, tilts[1:]) if a > 0.006))
    t.check("HESSI-6.7-R3 balance: the ground's SAS bias matches the true principal-axis tilt within 0.001 deg",
            all(abs(p["b_abs_deg"] - p["truth_tilt_deg"]) <= 0.001 for p in passes),
            ", ".join(f"{p['b_abs_deg']:.5f}/{p['truth_tilt_deg']:.5f}" for p in passes))
    # the stock cantools command line decodes the run's bus.log (candump -l format)
    with open(os.path.join(TEST_RUNS, "hessi-acquisition", "bus.log")) as f:
        head = "".join(f.readline() for _ in range(200))
    r = subprocess.run([sys.executable, "-m", "cantools", "decode", icd.DBC["hessi"]], input=head,
                       capture_output=True, text=True)
    t.check("cantools decode fsw/icd/hessi.dbc < bus.log prints decoded telemetry",
            r.returncode == 0 and "TLM_A(" in r.stdout and "SPIN_RATE_EST:" in r.stdout and "rad/s" in r.stdout,
            f"{r.stdout.count('::')} frames decoded")
    # determinism: same seed, same build -> the same bus log and truth, byte for byte. HESSI: 3000 s of
    # hessi-acquisition (every frame logged), twice with seed 1 and once with seed 2. GRO: gro-obc-sensing seed 1
    # again (its first run is the tier's own above) and once with seed 2. The repeats run two at a time.
    det = {"hessi": ("hessi-acquisition", 3000.0, os.path.join(TEST_RUNS, "determinism-a")),
           "gro": ("gro-obc-sensing", None, os.path.join(TEST_RUNS, "gro-obc-sensing"))}
    cases = [("determinism run determinism-a (hessi-acquisition seed 1, 3000 s)",
              _ns("hessi-acquisition", det["hessi"][2], no_plots=True, seed=1, duration=3000.0))]
    for sc_name, (scen, dur, _) in det.items():
        for tag, seed in (("repeat", 1), ("other-seed", 2)):
            out = os.path.join(TEST_RUNS, f"determinism-{sc_name}-{tag}")
            cases.append((f"determinism run {os.path.basename(out)} ({scen} seed {seed}"
                          + (f", {dur:.0f} s)" if dur else ")"),
                          _ns(scen, out, no_plots=True, seed=seed, duration=dur)))
    run_cases(t, cases, require_pass=False)
    for sc_name, (scen, _, first) in det.items():
        rep, other = (os.path.join(TEST_RUNS, f"determinism-{sc_name}-{tag}") for tag in ("repeat", "other-seed"))
        files = [os.path.join(d, f) for d in (first, rep, other) for f in ("bus.log", "truth.csv")]
        missing = [p for p in files if not os.path.exists(p)]
        same = {f: not missing and filecmp.cmp(os.path.join(first, f), os.path.join(rep, f), shallow=False)
                for f in ("bus.log", "truth.csv")}
        t.check(f"determinism: {scen} seed 1 twice gives a byte-identical bus.log and truth.csv",
                not missing and all(same.values()),
                f"missing {missing}" if missing else
                ", ".join(f"{f} {os.path.getsize(os.path.join(first, f))} bytes {'identical' if ok else 'DIFFERENT'}"
                          for f, ok in same.items()))
        t.check(f"determinism: {scen} with a different seed gives a different bus.log",
                not missing and not filecmp.cmp(os.path.join(first, "bus.log"), os.path.join(other, "bus.log"),
                                                shallow=False))


def _spacecraft(scenario):
    """The spacecraft a scenario name belongs to (the scenario files are named gro-* and hessi-*)."""
    return "gro" if scenario.startswith("gro-") else "hessi"


def handshake_ids(spacecraft):
    """IDs of the lockstep start-up handshake (PING, HELLO_<node> of the spacecraft's DBC): on the wire, so candump
    records them, but not in the runner's bus.log."""
    return tuple(m.frame_id for m in icd.load(spacecraft).messages if m.name == "PING" or m.name.startswith("HELLO_"))


def _frames(path, skip_ids=None):
    """(id, data hex, timestamp) of every frame, the lockstep handshake (default: HESSI's) excluded."""
    skip_ids = handshake_ids("hessi") if skip_ids is None else skip_ids
    out = []
    with open(path) as f:
        for line in f:
            parts = line.split()
            if len(parts) < 3:
                continue
            cid, _, data = parts[2].partition("#")
            if int(cid, 16) in skip_ids:
                continue
            out.append((int(cid, 16), data.upper(), parts[0]))
    return out


def _twin_check(t, label, vm_run, twin_out, scenario, duration):
    """Runs the in-process twin of a VM SocketCAN run (same scenario, seed, duration) and checks that both
    bus logs hold the same frames, in the same order, with the same simulation time stamps. Returns the VM
    run's frames."""
    runmod.run(_ns(scenario, twin_out, no_plots=True, seed=VM_SEED, duration=duration))
    with open(os.path.join(vm_run, "run.json")) as f:
        vm_transport = json.load(f).get("transport")  # the VM run must really have been a SocketCAN run
    skip = handshake_ids(_spacecraft(scenario))
    fa = _frames(os.path.join(vm_run, "bus.log"), skip)
    fb = _frames(os.path.join(twin_out, "bus.log"), skip)
    d = next((i for i, (x, y) in enumerate(zip(fa, fb)) if x != y), None)
    n_obc = sum(1 for i, _, _ in fa if 0x300 <= i <= 0x3FF) if _spacecraft(scenario) == "gro" else None
    t.check(label, len(fa) == len(fb) and d is None and len(fa) > 0 and n_obc != 0 and vm_transport == VM_BUS,
            f"VM run transport {vm_transport}, {len(fa)} vs {len(fb)} frames" + (f", {n_obc} OBC telemetry frames" if n_obc is not None else "") +
            (f", first difference at frame {d}: {fa[d]} vs {fb[d]}" if d is not None else ""))
    return fa


def tier_vm(t):
    out = os.path.join(TEST_RUNS, "vm")
    shutil.rmtree(out, ignore_errors=True)
    os.makedirs(out)
    t0 = time.time()
    r = subprocess.run([PIL, "vm", "--rw", out, "--timeout", "1500", "--", PIL, "_vmtests", "--out", out])
    log(f"VM tier took {time.time() - t0:.0f} s")
    res_path = os.path.join(out, "vmtests.json")
    if not os.path.exists(res_path):
        t.check("vm: tests ran inside the virtual machine", False, f"./pil vm exit {r.returncode}, no results")
        return
    with open(res_path) as f:
        res = json.load(f)
    for name, ok, detail in res["checks"]:
        t.check(f"vm: {name}", ok, detail)
    # the same scenario and seed in-process must give the same frames, in the same order, with the
    # same simulation time stamps, as the SocketCAN run inside the VM
    sc_out = os.path.join(out, "socketcan")
    fa = _twin_check(t, "vm: socketcan:vcan0 bus.log == inproc bus.log (IDs, data, simulation time stamps, order)",
                     sc_out, os.path.join(out, "inproc-twin"), "hessi-acquisition", VM_DURATION_S)
    # the GRO OBC node as its own process on vcan0 in the VM against its in-process twin (issue 5)
    gro_sc = os.path.join(out, "gro-socketcan")
    fa_gro = fa_ad = None
    if os.path.exists(os.path.join(gro_sc, "bus.log")):
        fa_gro = _twin_check(t, "vm: gro-obc-sensing socketcan:vcan0 bus.log == inproc bus.log (OBC node as its own process)",
                    gro_sc, os.path.join(out, "gro-inproc-twin"), "gro-obc-sensing", VM_GRO_DURATION_S)
    # ATTEST closing the loop over SocketCAN (issue 6): the VM run's own telemetry against its own truth, and
    # frame for frame against the in-process twin
    ad_sc = os.path.join(out, "attdet-socketcan")
    if os.path.exists(os.path.join(ad_sc, "telemetry.csv")):
        ctx = {"truth": icd.read_csv_columns(os.path.join(ad_sc, "truth.csv")),
               "telemetry": icd.read_csv_columns(os.path.join(ad_sc, "telemetry.csv"))}
        try:
            err = crit.gro_attdet_axis_error(ctx, {"from_s": VM_ATTDET_SETTLED_S})
            n_upd = crit.gro_attest_count(ctx, {"where": {"AE_UPDATE": 1}})
            n_bad = crit.gro_attest_star_id_errors(ctx, {})
            nees = crit.gro_attdet_nees_chi2(ctx, {"from_s": VM_ATTDET_SETTLED_S, "decorrelation_s": 1200.0})
        except (KeyError, ValueError) as e:
            err, n_upd, n_bad, nees = float("inf"), 0, -1, float("nan")
            log(f"vm attdet evaluation failed: {e}")
        t.check(f"vm: gro-attdet-hold over socketcan:vcan0 ({VM_ATTDET_DURATION_S:.0f} s): ATTEST updates, right stars, "
                f"per-axis error on truth <= 10 arcsec from {VM_ATTDET_SETTLED_S:.0f} s, attitude NEES inside its two-sided "
                f"95 % chi-square interval (decorrelation 1200 s as gro-attdet-hold, D-086: the window holds less than "
                f"one independent sample, so this is a weak test)",
                err <= 10.0 and n_upd >= 15 and n_bad == 0 and 0.025 <= nees <= 0.975,
                f"max error {err:.2f} arcsec, {n_upd} updates, {n_bad} wrong identifications, NEES chi-square F {nees:.3f}")
        fa_ad = _twin_check(t, "vm: gro-attdet-hold socketcan:vcan0 bus.log == inproc bus.log (OBC node as its own process)",
                    ad_sc, os.path.join(out, "attdet-inproc-twin"), "gro-attdet-hold", VM_ATTDET_DURATION_S)
    else:
        t.check("vm: gro-attdet-hold over socketcan:vcan0 left its telemetry", False)
    _candump_check(t, "hessi-acquisition", sc_out, fa)
    if fa_gro is not None:
        _candump_check(t, "gro-obc-sensing", gro_sc, fa_gro)
    if fa_ad is not None:
        _candump_check(t, "gro-attdet-hold", ad_sc, fa_ad)


def same_bus(wire, logged, spacecraft):
    """Whether a wire recording (candump) and the runner's bus.log hold one bus: the same frames, and each
    sender's frames (DBC transmitter: SIM, OBC, ACS, ...) in the same order. Frames of different senders may
    interleave differently on the wire: the GRO OBC acknowledges a ground command as soon as it arrives, before the
    STEP of that tick, which bus.log logs after the simulator's frames of the tick. (The order across senders in
    simulation time is what the in-process twin comparison checks.) Returns (ok, first difference or "")."""
    db = icd.load(spacecraft)
    sender = {m.frame_id: (m.senders or ["?"])[0] for m in db.messages}

    def by_sender(frames):
        out = {}
        for i, d in frames:
            out.setdefault(sender.get(i, f"unknown id 0x{i:03X}"), []).append((i, d))
        return out

    a, b = by_sender(wire), by_sender(logged)
    for who in sorted(set(a) | set(b)):
        x, y = a.get(who, []), b.get(who, [])
        if x != y:
            k = next((n for n, (p, q) in enumerate(zip(x, y)) if p != q), min(len(x), len(y)))
            return False, (f"sender {who}: {len(x)} vs {len(y)} frames, from its frame {k}: "
                           f"{x[k:k + 2]} vs {y[k:k + 2]}")
    return True, ""


def _candump_check(t, scenario, run_dir, frames):
    """The real can-utils recorder (wall-clock stamps) and the runner's simulation-time log saw one bus: the
    VM run's candump.log holds the frames of its bus.log (`frames`, from _frames), each sender's in the same order
    (same_bus); whether the whole order is identical is reported too."""
    cd = os.path.join(run_dir, "candump.log")
    if not os.path.exists(cd):
        t.check(f"vm: {scenario}: the real candump -l recording exists", False, f"no {cd}")
        return
    sc = _spacecraft(scenario)
    fc = [(i, d) for i, d, _ in _frames(cd, handshake_ids(sc))]
    fd = [(i, d) for i, d, _ in frames]
    ok, why = same_bus(fc, fd, sc)
    t.check(f"vm: {scenario}: the real candump -l recording holds the frames of bus.log, each sender's in the "
            "same order", ok and len(fc) > 0,
            f"{len(fc)} vs {len(fd)} frames, " + ("whole order identical" if fc == fd else "senders interleave "
                                                 "differently on the wire") + (f"; first difference: {why}" if why else ""))


def inside_vm(out):
    """Runs inside the VM (./pil _vmtests): the SocketCAN checks; results -> out/vmtests.json."""
    checks = []

    def check(name, ok, detail=""):
        checks.append((name, bool(ok), detail))
        print(f"[{'PASS' if ok else 'FAIL'}] {name}: {detail}", flush=True)

    have = os.path.exists("/sys/class/net/vcan0")
    check("vcan0 exists in the VM", have)
    if have:
        # 1. scenario over real SocketCAN, flight node as its own process, real candump -l
        s = runmod.run(_ns("hessi-acquisition", os.path.join(out, "socketcan"), bus=VM_BUS,
                           seed=VM_SEED, duration=VM_DURATION_S, no_plots=True))
        check("hessi-acquisition over socketcan:vcan0 (truncated run: health criteria; transport socketcan:vcan0)",
              s["pass"] and s["transport"] == VM_BUS,
              f"transport {s['transport']}, {s['sim_seconds']:.0f} sim s in {s['wall_seconds']:.1f} s wall")
        # 2. live commanding and monitoring during a running PIL (paced so that it lasts)
        live_out = os.path.join(out, "live")
        env = dict(os.environ)
        # paced so that it outlasts the command and monitor checks even on a loaded machine (Python
        # start-up under TCG takes seconds): 150 sim s at 1.25x real time = 120 s wall
        p = subprocess.Popen([PIL, "run", "hessi-acquisition", "--bus", "socketcan:vcan0", "--speed", "1.25",
                              "--duration", "150", "--out", live_out, "--no-plots", "--seed", "3"], env=env)
        try:
            # commands only once the flight node is up: a fixed wait lost the first command on a loaded host (Python
            # start-up under TCG took longer than the wait, and the command went out before the run existed)
            r0 = subprocess.run([PIL, "monitor", "--bus", "socketcan:vcan0", "--until", "TLM_A.MODE=1",
                                 "--duration", "60"], capture_output=True, text=True)
            check("the live run's flight node is up: ./pil monitor sees TLM_A.MODE = 1 (Acquisition)", r0.returncode == 0,
                  r0.stdout.strip().splitlines()[-1] if r0.stdout.strip() else r0.stderr.strip()[-200:])
            r1 = subprocess.run([PIL, "cmd", "ACQ_SPIN_COM", "0.05", "--bus", "socketcan:vcan0", "--timeout", "15"],
                                capture_output=True, text=True)
            check("./pil cmd ACQ_SPIN_COM 0.05 during the run: accepted", r1.returncode == 0,
                  (r1.stdout + r1.stderr).strip().replace("\n", " | "))
            r2 = subprocess.run([PIL, "cmd", "ACQ_GAIN", "2e11", "--bus", "socketcan:vcan0", "--timeout", "15"],
                                capture_output=True, text=True)
            check("./pil cmd ACQ_GAIN 2e11 (above its 1e11 range): rejected OUT_OF_RANGE",
                  r2.returncode == 1 and "OUT_OF_RANGE" in r2.stdout, (r2.stdout + r2.stderr).strip().replace("\n", " | "))
            r3 = subprocess.run([PIL, "monitor", "--bus", "socketcan:vcan0", "--until", "P.ACQ_SPIN_COM=0.05",
                                 "--duration", "25"], capture_output=True, text=True)
            check("./pil monitor shows the new ACQ_SPIN_COM in telemetry", r3.returncode == 0,
                  r3.stdout.strip().splitlines()[-1] if r3.stdout.strip() else r3.stderr.strip()[-200:])
            r4 = subprocess.run([PIL, "monitor", "--bus", "socketcan:vcan0", "--until", "P.ACQ_GAIN=1e11",
                                 "--duration", "25"], capture_output=True, text=True)
            check("./pil monitor shows ACQ_GAIN unchanged (1e11) after the rejected command", r4.returncode == 0,
                  r4.stdout.strip().splitlines()[-1] if r4.stdout.strip() else r4.stderr.strip()[-200:])
        finally:
            rc = p.wait(timeout=600)
        check("live run finished and passed its health criteria", rc == 0, f"exit {rc}")
        # 3. dead node: kill the flight process mid-run; the simulator declares it dead and finishes
        s = runmod.run(_ns("hessi-acquisition", os.path.join(out, "dead"), bus=VM_BUS, seed=5,
                           duration=40.0, kill_fsw_at=20.0, dead_ticks=8, tick_timeout_ms=500, no_plots=True))
        check("flight process killed at 20 s: declared dead after 8 missed ticks, run finished (socketcan:vcan0)",
              s["pass"] and s["dead_nodes"] == ["ACS"] and s["sim_seconds"] >= 40.0 - 1e-6 and s["transport"] == VM_BUS,
              f"dead nodes {s['dead_nodes']}, transport {s['transport']}, sim {s['sim_seconds']:.1f} s")
        # 4. the GRO OBC flight node as its own process (gro_obc_fsw) on vcan0 (issue 5)
        s = runmod.run(_ns("gro-obc-sensing", os.path.join(out, "gro-socketcan"), bus=VM_BUS,
                           seed=VM_SEED, duration=VM_GRO_DURATION_S, no_plots=True))
        check("gro-obc-sensing over socketcan:vcan0: the OBC process answered every tick, on socketcan:vcan0",
              s["dead_nodes"] == [] and s["sim_seconds"] >= VM_GRO_DURATION_S - 1e-6 and s["transport"] == VM_BUS,
              f"dead nodes {s['dead_nodes']}, transport {s['transport']}, sim {s['sim_seconds']:.1f} s in "
              f"{s['wall_seconds']:.1f} s wall")
        # 5. attitude determination closing the loop over SocketCAN (issue 6); judged on the host (tier_vm)
        s = runmod.run(_ns("gro-attdet-hold", os.path.join(out, "attdet-socketcan"), bus=VM_BUS,
                           seed=VM_SEED, duration=VM_ATTDET_DURATION_S, no_plots=True))
        check("gro-attdet-hold over socketcan:vcan0: the OBC process answered every tick, on socketcan:vcan0",
              s["dead_nodes"] == [] and s["sim_seconds"] >= VM_ATTDET_DURATION_S - 1e-6 and s["transport"] == VM_BUS,
              f"dead nodes {s['dead_nodes']}, transport {s['transport']}, sim {s['sim_seconds']:.1f} s in "
              f"{s['wall_seconds']:.1f} s wall")
    with open(os.path.join(out, "vmtests.json"), "w") as f:
        json.dump({"checks": checks}, f, indent=2)
    return 0 if all(ok for _, ok, _ in checks) else 1


TIERS = [("unit", tier_unit), ("sanitizer", tier_sanitizer), ("scenarios", tier_scenarios), ("vm", tier_vm)]


def run_tiers(selected=None):
    t = Tally()
    t0 = time.time()
    took = []
    for name, fn in TIERS:
        if selected and name not in selected:
            continue
        log(f"--- tier {name} ---")
        ts = time.time()
        try:
            fn(t)
        except SystemExit as e:
            t.check(f"{name}: tier ran to completion", False, str(e))
        except Exception as e:  # a crash in one tier is a failure, not the end of the report
            t.check(f"{name}: tier ran to completion", False, repr(e))
        took.append((name, time.time() - ts))
        log(f"--- tier {name}: {took[-1][1]:.0f} s ---")
    print(f"\npil test: {len(t.passed) + len(t.failed)} checks in {time.time() - t0:.0f} s")
    print(f"  {'tier':<10} {'seconds':>8} {'budget':>7}")
    for name, secs in took:
        b = TIER_BUDGET_S.get(name)
        print(f"  {name:<10} {secs:>8.0f} {b:>7}" + ("  OVER BUDGET" if b is not None and secs > b else ""))
    for n in t.failed:
        print(f"  FAILED: {n}")
    print(f"{len(t.passed)} passed, {len(t.failed)} failed")
    return 0 if not t.failed else 1
