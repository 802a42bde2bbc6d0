"""./pil - the user's entry point to the processor-in-the-loop bench.

Every subcommand first makes sure the machine is set up (Debian packages, .venv, build), doing
only what is missing or out of date, then runs. See ./pil <subcommand> --help.
"""
import argparse
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__)))))

from tools.pil import setup_env  # noqa: E402

ROOT = setup_env.ROOT

EPILOG = """examples:
  ./pil demo                                  set up, build, run hessi-launch, print the summary and plots
  ./pil balance                               HESSI balance procedure (sec 6.7) closed in simulation
  ./pil test                                  set up, build, run every test tier
  ./pil run hessi-acquisition --seed 7        one scenario (transport chosen automatically)
  ./pil sweep hessi-launch -n 50 --prune      Monte Carlo: 50 seeds in-process, table + histograms
  ./pil decode runs/<run>/bus.log             telemetry in engineering units, CSV on stdout
  ./pil evaluate runs/<run> --check           judge a run folder again, compare with its summary.json
  ./pil vm -- ./pil run hessi-acquisition --bus socketcan:vcan0 --duration 120 --out /tmp/x   (/tmp/x shared)
  ./pil cmd ACQ_GAIN 5e10 --bus socketcan:vcan0   (on a live bus, e.g. inside ./pil vm)
"""


def _common_run_args(p):
    p.add_argument("--bus", help="inproc or socketcan:<if> (default: socketcan:vcan0 if it exists, else inproc)")
    p.add_argument("--seed", type=int, default=1, help="seed of all random streams (default 1)")
    p.add_argument("--speed", type=float, default=0.0, help="pace at X times real time (default 0 = as fast as possible)")
    p.add_argument("--out", help="run folder (default runs/<scenario>-<time>/)")
    p.add_argument("--duration", type=float, help="override the scenario duration [s] (criteria needing the full run are skipped)")
    p.add_argument("--kill-fsw-at", type=float, help="kill the flight node at this simulation time [s] (dead-node test)")
    p.add_argument("--dead-ticks", type=int, help="missed ticks before a node is declared dead (scenario default 8)")
    p.add_argument("--tick-timeout-ms", type=int, help="socketcan: wall wait per tick for DONE (default 2000)")
    p.add_argument("--no-plots", action="store_true", help="skip the PNG plots")
    p.add_argument("--no-candump", action="store_true", help="socketcan: do not record with the real candump")
    p.add_argument("--sanitize", action="store_true", help="use the ASan+UBSan build (build-san/)")
    p.add_argument("--wall-limit", type=float, metavar="S",
                   help="stop the run and fail after S seconds of wall time (default: no limit)")


SWEEP_HELP = """Monte Carlo sweep: run one scenario once per seed, in-process (--bus inproc, no plots), J cases
at a time, and tabulate them. Every seed draws its own initial conditions; for hessi-launch: a random
attitude, a random 6 deg/s tip-off direction plus the 3 deg/s release spin, random orbit phase and Sun
longitude.

Each case runs in <out>/seed-NNN/ (a normal ./pil run folder; its console output goes to run.txt).
One progress line per finished case goes to stderr. When all have finished, <out>/ holds:
  sweep.csv       one row per seed: pass, Precession / first Idle (Sun acquisition) / first Normal
                  (acquisition) entry times, final pointing error (HESSI-3.2-R3, deg), spin error
                  (HESSI-3.2-R2, rad/s), spin-rate stability (HESSI-3.2-R4, arcsec), mode sequence,
                  failed criteria, drawn tip-off rate and initial Sun angle
  sweep.md        the same as a Markdown table, plus statistics (n, passed, min / median / 95th
                  percentile / max of acquisition time and of pointing error, spin stability)
  sweep_hist.png  histograms of the acquisition time [h] and of the final pointing error [deg]

Exit status 0 only if every case ran and passed all of its criteria.

examples:
  ./pil sweep                                  hessi-launch, seeds 1..50, 2 at a time
  ./pil sweep hessi-launch -n 100 --jobs 4 --prune
  ./pil sweep --seeds 7,12,40-45 --out /tmp/rerun
"""


BALANCE_HELP = """HESSI on-orbit balance, the ground procedure of seed sec 6.7 (tools/pil/balance.py):
  1. unit Sun vector of every valid SAS pair (SAS_X / SAS_Y counts, 1/128 deg, -128 = none)
  2. biases b_x, b_y = mean S_x, S_y over the pass
  3. array angles theta = -(I_s - I_t) b / [(m_array + m_tip)(R + Lbar) Lbar]
  4. IAD displacements d = -f theta (f = 0.204 m), in IAD steps of 4.3e-6 m

Without --from-run it closes the loop in simulation: runs the measurement pass (hessi-balance: Idle
at 15 rpm, principal axis 0.1 deg off the imager axis), moves the simulated IADs by d and repeats
until |b| <= --tolerance-deg. Leaves balance.md (table per pass, with the simulator's true
principal-axis tilt beside the ground's estimate), balance.json and balance.png.

examples:
  ./pil balance
  ./pil balance --from-run runs/hessi-balance-20261212-221500
"""


def _positive_int(text):
    try:
        v = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"'{text}' is not an integer") from None
    if v < 1:
        raise argparse.ArgumentTypeError(f"must be at least 1, got {v}")
    return v


def _seed_list(text):
    from tools.pil import sweep
    try:
        return sweep.parse_seeds(text)
    except ValueError as e:
        raise argparse.ArgumentTypeError(str(e)) from None


def main(argv=None):
    ap = argparse.ArgumentParser(prog="./pil", description=__doc__, epilog=EPILOG,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = ap.add_subparsers(dest="cmd", metavar="<subcommand>")

    p = sub.add_parser("run", help="run one scenario", description="Run one scenario in lockstep and leave "
                       "bus.log, truth.csv, telemetry.csv, plots/*.png and summary.json in the run folder.")
    p.add_argument("scenario", help="scenario name (hil/scenarios/<name>.json) or a path to a .json file")
    _common_run_args(p)
    p.add_argument("--build-dir", help="use the runner binaries in this build folder (DIR/hil/pil_<spacecraft>), "
                   "built by you: ./pil then builds nothing (default: build/, or build-san/ with --sanitize)")

    p = sub.add_parser("sweep", help="Monte Carlo sweep: one scenario over many seeds, table and histograms",
                       formatter_class=argparse.RawDescriptionHelpFormatter, description=SWEEP_HELP)
    p.add_argument("scenario", nargs="?", default="hessi-launch",
                   help="scenario name (hil/scenarios/<name>.json) or a path to a .json file (default hessi-launch)")
    g = p.add_mutually_exclusive_group()
    g.add_argument("-n", type=_positive_int, default=None, metavar="N",
                   help="run seeds 1..N (default 50)")
    g.add_argument("--seeds", type=_seed_list, metavar="LIST",
                   help="the seeds to run: a range A-B, a comma list 3,7,9, or both (1-10,42)")
    p.add_argument("--jobs", "-j", type=_positive_int, default=2, metavar="J",
                   help=f"cases run at the same time (default 2; this machine has {os.cpu_count()} CPUs)")
    p.add_argument("--out", help="sweep folder (default runs/sweep-<scenario>-<YYYYmmdd-HHMMSS>/)")
    p.add_argument("--dask", metavar="ADDRESS",
                   help="run the cases on Dask (DESIGN.md sec 9): 'local' = a LocalCluster of J worker processes "
                   "on 127.0.0.1, or a scheduler address tcp://host:port whose workers see this checkout and "
                   "its build/ at the same paths")
    p.add_argument("--prune", action="store_true",
                   help="delete each case's bus.log, telemetry.csv and truth.csv once its summary and "
                   "table row are written (about 130 MB a hessi-launch case); summary.json, run.json stay")

    p = sub.add_parser("evaluate", help="judge existing run folders again (criteria of this checkout)",
                       description="Re-evaluate the criteria of existing run folders (scenario.json, run.json, "
                       "truth.csv, telemetry.csv) with this checkout's criteria code, without running anything, "
                       "and print the summary. Exit 0 when every run passes; with --check, 0 when every measured value and "
                       "verdict equals the folder's summary.json.")
    p.add_argument("run_dirs", nargs="+", metavar="RUN_DIR", help="run folder(s), e.g. runs/<run>")
    p.add_argument("--scenario", help="judge with this scenario's criteria (a name in hil/scenarios or a .json "
                   "path) instead of the folder's own scenario.json")
    p.add_argument("--check", action="store_true", help="compare every criterion's measured value and verdict "
                   "with the folder's summary.json (exact); exit 1 on any difference")
    p.add_argument("--write", action="store_true", help="replace the criteria and the verdict in summary.json")
    p.add_argument("--quiet", "-q", action="store_true", help="no per-run summary, only differences and the table")

    p = sub.add_parser("decode", help="decode a candump log to telemetry CSV",
                       description="Decode a candump -l log (bus.log or candump.log) with the DBC into CSV in "
                       "engineering units: one row per time stamp, one column per MESSAGE.SIGNAL.")
    p.add_argument("log", help="candump -l log file")
    p.add_argument("-o", "--output", help="CSV file (default: stdout)")
    p.add_argument("--telemetry-only", action="store_true", help="leave out the simulator's sensor frames")

    p = sub.add_parser("vm", help="run a command inside the vcan virtual machine",
                       description="Boot Debian's stock kernel under qemu (TCG), load the CAN modules, create "
                       "vcan0 and run the command there with this tree visible read-only. Folders given "
                       "with --rw (and runs/ of this tree) are writable; the command's own --out DIR / -o FILE "
                       "folders too (shared automatically, or refused before booting with where to write, e.g. "
                       "/tmp itself or the source tree).")
    p.add_argument("--rw", action="append", default=[], help="host folder writable inside the VM (repeatable)")
    p.add_argument("--timeout", type=float, default=1800, help="seconds before the VM is stopped (default 1800)")
    p.add_argument("command", nargs=argparse.REMAINDER, help="-- <command ...>")

    p = sub.add_parser("monitor", help="live decoded telemetry from a running bus",
                       description="Print the latest decoded telemetry values from a live SocketCAN bus.")
    p.add_argument("--bus", help="socketcan:<if> (default socketcan:vcan0)")
    p.add_argument("--signals", help="comma-separated MESSAGE.SIGNAL or P.<PARAM> names (default: a standard set)")
    p.add_argument("--every", type=float, default=1.0, help="seconds between lines (default 1)")
    p.add_argument("--duration", type=float, help="stop after this many seconds")
    p.add_argument("--until", help="NAME=VALUE: exit 0 as soon as NAME shows VALUE (1 at --duration)")

    p = sub.add_parser("cmd", help="send a ground command and wait for its acknowledgement",
                       description="Send one ground command (a Table 7-1 parameter, GROUND_MODE, "
                       "SUN_SENSOR_TOGGLE, TABLE_COMMIT, TABLE_ABORT) onto a live bus and wait for CMD_ACK. "
                       "Exit 0 if accepted, 1 if rejected (the reason is printed), 2 on no answer.")
    p.add_argument("name", nargs="?", help="command name, e.g. ACQ_GAIN (see --list)")
    p.add_argument("value", nargs="?", help="value in the parameter's SI unit")
    p.add_argument("--bus", help="socketcan:<if> (default socketcan:vcan0)")
    p.add_argument("--timeout", type=float, default=10.0, help="seconds to wait for the acknowledgement")
    p.add_argument("--seq", type=int, help="command sequence number 0-255 (default: from the clock)")
    p.add_argument("--stage", action="store_true", help="stage into the whole-table candidate (commit with TABLE_COMMIT <n>)")
    p.add_argument("--list", action="store_true", help="list the command names and ids")

    p = sub.add_parser("demo", help="set up, build and run hessi-launch (separation to science), show its plots",
                       description="Install what is missing, build, run hessi-launch (separation, tip-off, "
                       "acquisition, precession to the Sun, spin-up, Normal; ~45 h simulated in ~15 s) and print "
                       "its summary and plots: plots/overview.png has the pointing error, the spin rate and the "
                       "mode timeline.")
    p.add_argument("--seed", type=int, default=1)
    p.add_argument("--scenario", default="hessi-launch", help="another scenario instead (default hessi-launch)")

    p = sub.add_parser("balance", help="HESSI on-orbit balance (sec 6.7): IAD commands from SAS telemetry",
                       formatter_class=argparse.RawDescriptionHelpFormatter, description=BALANCE_HELP)
    p.add_argument("--from-run", metavar="RUN_DIR",
                   help="only analyse an existing run folder (its telemetry.csv SAS pairs): print b, theta, d")
    p.add_argument("--scenario", default="hessi-balance", help="measurement-pass scenario (default hessi-balance)")
    p.add_argument("--iterations", type=_positive_int, default=5, help="most IAD moves (default 5)")
    p.add_argument("--tolerance-deg", type=float, default=0.0044,
                   help="stop when |SAS bias| <= this (default 0.0044 deg = two 0.0022 deg IAD resolutions)")
    p.add_argument("--seed", type=int, default=1)
    p.add_argument("--out", help="folder (default runs/balance-<YYYYmmdd-HHMMSS>/)")

    p = sub.add_parser("test", help="set up, build and run every test tier",
                       description="Tiers: unit (ctest: GoogleTest, ICD drift, flight-code symbol rules, Python "
                       "tools), sanitizer (ASan+UBSan unit tests and in-process scenarios), scenarios (inproc, "
                       "determinism), vm (SocketCAN in the qemu VM: scenario, inproc/socketcan equality, live "
                       "command and monitor, dead node).")
    p.add_argument("--tier", action="append", choices=["unit", "sanitizer", "scenarios", "vm"],
                   help="run only these tiers (repeatable; default all)")

    p = sub.add_parser("bench", help="benchmark: simulated seconds per wall second, flight cycle time",
                       description="Runs hessi-acquisition inproc and over SocketCAN in the VM (emulated) and "
                       "prints the simulated-seconds-per-wall-second ratios and the flight node's cycle time; then "
                       "the GRO simulator alone (gro-sim-orbit, gro-sim-openloop) with its cost split "
                       "(integrator, environment, devices).")
    p.add_argument("--duration", type=float, default=9000.0, help="inproc run length [s] (default 9000)")
    p.add_argument("--vm-duration", type=float, default=300.0, help="VM run length [s] (default 300)")
    p.add_argument("--no-vm", action="store_true", help="skip the VM measurement")
    p.add_argument("--gro-only", action="store_true", help="only the GRO simulator figures")

    sub.add_parser("build", help="set up and build only (release and sanitizer builds)")
    p = sub.add_parser("_vmtests", help=argparse.SUPPRESS)
    p.add_argument("--out", required=True)

    args = ap.parse_args(argv)
    if args.cmd is None:
        ap.print_help()
        return 0

    kinds = ("release", "san") if args.cmd in ("test", "build") or getattr(args, "sanitize", False) else ("release",)
    if getattr(args, "build_dir", None) or args.cmd == "evaluate":
        kinds = ()  # ./pil run --build-dir: the caller's own build, not ours to (re)build; evaluate runs nothing
    setup_env.ensure_all(kinds)
    setup_env.reexec_in_venv()

    if args.cmd == "run":
        from tools.pil import run as runmod
        args.build_dir = os.path.abspath(args.build_dir) if args.build_dir else \
            os.path.join(ROOT, "build-san" if args.sanitize else "build")
        s = runmod.run(args)
        return 0 if s["pass"] else 1
    if args.cmd == "sweep":
        import time
        from tools.pil import run as runmod
        from tools.pil import sweep
        seeds = args.seeds or list(range(1, (args.n or 50) + 1))
        name = runmod.load_scenario(args.scenario).get("name", os.path.splitext(os.path.basename(args.scenario))[0])
        out = args.out or os.path.join(ROOT, "runs", f"sweep-{name}-{time.strftime('%Y%m%d-%H%M%S')}")
        cases = sweep.run_sweep(args.scenario, seeds, args.jobs, out, os.path.join(ROOT, "build"),
                                progress=True, prune_logs=args.prune, dask=args.dask)
        with open(os.path.join(out, "sweep.md")) as f:
            print(f.read().split("## Statistics", 1)[-1].strip())
        return 0 if sweep.sweep_ok(cases) else 1
    if args.cmd == "evaluate":
        from tools.pil import evaluate
        return evaluate.main(args)
    if args.cmd == "decode":
        from tools.pil import icd
        out = args.output or "/dev/stdout"
        n, cols = icd.decode_log(args.log, out, include_sensors=not args.telemetry_only)
        print(f"pil decode: {n} rows, {len(cols)} columns -> {args.output or 'stdout'}", file=sys.stderr)
        return 0
    if args.cmd == "vm":
        from tools.pil import vmrun
        cmdline = args.command[1:] if args.command[:1] == ["--"] else args.command
        if not cmdline:
            raise SystemExit("pil vm: give a command after --, e.g. ./pil vm -- ip link show vcan0")
        return vmrun.run_in_vm(cmdline, rw=args.rw, timeout=args.timeout)
    if args.cmd == "monitor":
        from tools.pil import live
        return live.monitor(args)
    if args.cmd == "cmd":
        from tools.pil import live
        return live.cmd(args)
    if args.cmd == "demo":
        from tools.pil import run as runmod
        ns = argparse.Namespace(scenario=args.scenario, bus=None, seed=args.seed, speed=0.0, out=None,
                                duration=None, kill_fsw_at=None, dead_ticks=None, tick_timeout_ms=None,
                                no_plots=False, no_candump=False, build_dir=os.path.join(ROOT, "build"))
        s = runmod.run(ns)
        ov = [p for p in s["files"].get("plots", []) if p.endswith("overview.png")]
        if ov:
            print(f"\n  look at: {os.path.join(s.get('out_dir', ''), ov[0]) if s.get('out_dir') else ov[0]}"
                  "  (pointing error, spin rate, mode timeline)")
        return 0 if s["pass"] else 1
    if args.cmd == "balance":
        from tools.pil import balance
        if args.from_run:
            a = balance.analyse_run(args.from_run)
            print(f"SAS pairs {a['pairs']}: bias b = ({a['b_deg'][0]:+.5f}, {a['b_deg'][1]:+.5f}) deg; "
                  f"array angles theta = ({a['theta_rad'][0] / balance.DEG:+.5f}, {a['theta_rad'][1] / balance.DEG:+.5f}) "
                  f"deg; IAD displacements d = ({a['d_m'][0] * 1e6:+.2f}, {a['d_m'][1] * 1e6:+.2f}) um = "
                  f"({a['steps'][0]:+d}, {a['steps'][1]:+d}) steps")
            return 0
        out = args.out or os.path.join(ROOT, "runs", f"balance-{__import__('time').strftime('%Y%m%d-%H%M%S')}")
        passes = balance.iterate(args.scenario, out, args.iterations, args.tolerance_deg, args.seed)
        with open(os.path.join(out, "balance.md")) as f:
            print(f.read())
        print(f"pil balance: {out}/ (balance.md, balance.json, balance.png, pass*/)")
        return 0 if passes[-1]["b_abs_deg"] <= args.tolerance_deg else 1
    if args.cmd == "test":
        from tools.pil import tests
        return tests.run_tiers(args.tier)
    if args.cmd == "bench":
        from tools.pil import bench
        return bench.run(args)
    if args.cmd == "build":
        return 0
    if args.cmd == "_vmtests":
        from tools.pil import tests
        return tests.inside_vm(args.out)
    return 2


if __name__ == "__main__":
    sys.exit(main())
