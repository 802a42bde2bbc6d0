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
  ./pil demo                                  set up, build, run hessi-acquisition, print the summary
  ./pil test                                  set up, build, run every test tier
  ./pil run hessi-acquisition --seed 7        one scenario (transport chosen automatically)
  ./pil decode runs/<run>/bus.log             telemetry in engineering units, CSV on stdout
  ./pil vm -- ./pil run hessi-acquisition --bus socketcan:vcan0 --duration 120 --out /tmp/x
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


def main(argv=None):
    ap = argparse.ArgumentParser(prog="./pil", description=__doc__, epilog=EPILOG,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = ap.add_subparsers(dest="cmd", metavar="<subcommand>")

    p = sub.add_parser("run", help="run one scenario", description="Run one scenario in lockstep and leave "
                       "bus.log, truth.csv, telemetry.csv, plots/*.png and summary.json in the run folder.")
    p.add_argument("scenario", help="scenario name (hil/scenarios/<name>.json) or a path to a .json file")
    _common_run_args(p)

    p = sub.add_parser("decode", help="decode a candump log to telemetry CSV",
                       description="Decode a candump -l log (bus.log or candump.log) with the DBC into CSV in "
                       "engineering units: one row per time stamp, one column per MESSAGE.SIGNAL.")
    p.add_argument("log", help="candump -l log file")
    p.add_argument("-o", "--output", help="CSV file (default: stdout)")
    p.add_argument("--telemetry-only", action="store_true", help="leave out the simulator's sensor frames")

    p = sub.add_parser("vm", help="run a command inside the vcan virtual machine",
                       description="Boot Debian's stock kernel under qemu (TCG), load the CAN modules, create "
                       "vcan0 and run the command there with this tree visible read-only. Folders given "
                       "with --rw (and runs/ of this tree) are writable.")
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

    p = sub.add_parser("demo", help="set up, build and run the default scenario",
                       description="Install what is missing, build, run hessi-acquisition and print its summary.")
    p.add_argument("--seed", type=int, default=1)

    p = sub.add_parser("test", help="set up, build and run every test tier",
                       description="Tiers: unit (ctest: GoogleTest, ICD drift, flight-code symbol rules, Python "
                       "tools), sanitizer (ASan+UBSan unit tests and in-process scenarios), scenarios (inproc, "
                       "determinism), vm (SocketCAN in the qemu VM: scenario, inproc/socketcan equality, live "
                       "command and monitor, dead node).")
    p.add_argument("--tier", action="append", choices=["unit", "sanitizer", "scenarios", "vm"],
                   help="run only these tiers (repeatable; default all)")

    p = sub.add_parser("bench", help="benchmark: simulated seconds per wall second, flight cycle time",
                       description="Runs hessi-acquisition inproc and over SocketCAN in the VM (emulated) and "
                       "prints the simulated-seconds-per-wall-second ratios and the flight node's cycle time.")
    p.add_argument("--duration", type=float, default=9000.0, help="inproc run length [s] (default 9000)")
    p.add_argument("--vm-duration", type=float, default=300.0, help="VM run length [s] (default 300)")
    p.add_argument("--no-vm", action="store_true", help="skip the VM measurement")

    sub.add_parser("build", help="set up and build only (release and sanitizer builds)")
    p = sub.add_parser("_vmtests", help=argparse.SUPPRESS)
    p.add_argument("--out", required=True)

    args = ap.parse_args(argv)
    if args.cmd is None:
        ap.print_help()
        return 0

    kinds = ("release", "san") if args.cmd in ("test", "build") or getattr(args, "sanitize", False) else ("release",)
    setup_env.ensure_all(kinds)
    setup_env.reexec_in_venv()

    if args.cmd == "run":
        from tools.pil import run as runmod
        args.build_dir = os.path.join(ROOT, "build-san" if args.sanitize else "build")
        s = runmod.run(args)
        return 0 if s["pass"] else 1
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
        ns = argparse.Namespace(scenario="hessi-acquisition", bus=None, seed=args.seed, speed=0.0, out=None,
                                duration=None, kill_fsw_at=None, dead_ticks=None, tick_timeout_ms=None,
                                no_plots=False, no_candump=False, build_dir=os.path.join(ROOT, "build"))
        s = runmod.run(ns)
        return 0 if s["pass"] else 1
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
