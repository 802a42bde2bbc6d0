"""./pil bench: speed of the bench and of the flight node (figures, never pass/fail).

  - simulated seconds per wall second of hessi-acquisition, inproc (native) and over SocketCAN in
    the qemu VM (emulated: TCG, so not a figure for real hardware);
  - the same ratio for the simulator stepping alone with the flight node absent (the baseline of the
    same run: lockstep and flight-code cost are the difference);
  - the flight node's mean and worst cycle time (STEP received to DONE queued), inproc and as its own
    process on vcan0 in the VM.
"""
import argparse
import json
import os
import shutil
import subprocess
import sys

from . import icd
from . import run as runmod

ROOT = icd.ROOT
OUT = os.path.join(ROOT, "runs", "bench")


def _lockstep_only(duration, out, kill_at=None):
    """The lockstep binary alone (no decoding or plots), as the ratio's measurement."""
    sc = runmod.resolve(runmod.load_scenario("hessi-acquisition"))
    os.makedirs(out, exist_ok=True)
    path = os.path.join(out, "scenario.json")
    with open(path, "w") as f:
        json.dump(sc, f)
    cmd = [os.path.join(ROOT, "build", "hil", "pil_hessi"), "--scenario", path, "--out", out,
           "--duration", str(duration), "--seed", "1"]
    if kill_at is not None:
        cmd += ["--kill-fsw-at", str(kill_at), "--dead-ticks", "1"]
    subprocess.run(cmd, check=True, stderr=subprocess.DEVNULL)
    with open(os.path.join(out, "run.json")) as f:
        return json.load(f)


def gro_bench(build_dir, out_root):
    """The GRO truth model with every device model at the 128-ms bus tick, no flight node: gro-sim-orbit
    (dynamics, every torque) and gro-sim-openloop (prescribed attitude), with the simulator's own cost
    split (run.json cost_split_s: integrator, environment in the derivative, per-tick profile, devices)."""
    rows = []
    for name in ("gro-sim-orbit", "gro-sim-openloop", "gro-obc-sensing"):
        sc = runmod.resolve(runmod.load_scenario(name))
        out = os.path.join(out_root, name)
        os.makedirs(out, exist_ok=True)
        path = os.path.join(out, "scenario.json")
        with open(path, "w") as f:
            json.dump(sc, f)
        subprocess.run([os.path.join(build_dir, "hil", "pil_gro"), "--scenario", path, "--out", out, "--seed", "1"],
                       check=True, stderr=subprocess.DEVNULL)
        with open(os.path.join(out, "run.json")) as f:
            r = json.load(f)
        rows.append((name, r))
    print("\nGRO simulator, all device models, 128-ms tick (gro-sim-*: no flight node; gro-obc-sensing: with the OBC node)")
    print(f"{'scenario':<20} {'sim s':>8} {'wall s':>7} {'sim/wall':>9} {'evals/sim s':>11}   cost split (share of wall)")
    for name, r in rows:
        cs = r.get("cost_split_s", {})
        wall = r["wall_seconds"]
        parts = [("integrator", cs.get("integrator", 0.0)), ("environment", cs.get("environment_in_derivative", 0.0)
                 + cs.get("environment_profile", 0.0)), ("devices", cs.get("devices", 0.0))]
        rest = wall - sum(v for _, v in parts)
        split = ", ".join(f"{k} {100 * v / wall:.0f} %" for k, v in parts) + f", lockstep+logging {100 * rest / wall:.0f} %"
        print(f"{name:<20} {r['sim_seconds']:>8.0f} {wall:>7.2f} {r['sim_seconds'] / wall:>9.0f} "
              f"{r['integrator']['evaluations_per_sim_s']:>11.1f}   {split}")
    obc = dict(rows).get("gro-obc-sensing")
    if obc and obc.get("fsw_cycle"):
        cyc = obc["fsw_cycle"]
        print(f"\nGRO OBC node inproc (gro-obc-sensing, {cyc['steps']} cycles of 128 ms): cycle mean "
              f"{cyc['mean_us']:.2f} us, worst {cyc['worst_us']:.1f} us (wall clock around the STEP handler, shared "
              f"machine)")
    exe = os.path.join(build_dir, "fsw", "gro_obc_fsw")
    lib = os.path.join(build_dir, "fsw", "libfsw_gro_obc.a")
    if os.path.exists(exe) and shutil.which("size"):
        out = subprocess.run(["size", exe], capture_output=True, text=True).stdout.splitlines()
        t, d, b = (int(x) for x in out[1].split()[:3])
        print(f"GRO OBC flight process gro_obc_fsw (node + HAL + libc start-up): text {t} B, data {d} B, bss {b} B")
    if os.path.exists(lib) and shutil.which("size"):
        out = subprocess.run(["size", "-t", lib], capture_output=True, text=True).stdout.splitlines()
        t, d, b = (int(x) for x in out[-1].split()[:3])
        print(f"GRO OBC flight code libfsw_gro_obc.a (all functions, tables): text {t} B, data {d} B, bss {b} B "
              f"(the node's state is one gro_obc_t, in the process's bss)")
    return rows


def run(args):
    if getattr(args, "gro_only", False):
        gro_bench(os.path.join(ROOT, "build"), os.path.join(OUT, "gro"))
        return 0
    rows = []
    r = _lockstep_only(args.duration, os.path.join(OUT, "inproc"))
    rows.append(("inproc (native)", r["sim_seconds"], r["wall_seconds"], r.get("fsw_cycle")))
    b = _lockstep_only(args.duration, os.path.join(OUT, "inproc-no-fsw"), kill_at=0.0)
    rows.append(("inproc, flight node absent (baseline)", b["sim_seconds"], b["wall_seconds"], None))
    if not args.no_vm:
        vm_out = os.path.join(OUT, "vm")
        rc = subprocess.run([os.path.join(ROOT, "pil"), "vm", "--rw", OUT, "--", os.path.join(ROOT, "pil"), "run",
                             "hessi-acquisition", "--bus", "socketcan:vcan0", "--duration", str(args.vm_duration),
                             "--no-plots", "--out", vm_out], stdout=subprocess.DEVNULL).returncode
        if rc in (0, 1) and os.path.exists(os.path.join(vm_out, "summary.json")):
            with open(os.path.join(vm_out, "summary.json")) as f:
                s = json.load(f)
            rows.append(("socketcan:vcan0 in the VM (EMULATED, TCG)", s["sim_seconds"], s["wall_seconds"],
                         s.get("fsw_cycle")))
        else:
            print(f"pil bench: VM run failed (exit {rc})", file=sys.stderr)
    print("\nhessi-acquisition, seed 1")
    print(f"{'configuration':<44} {'sim s':>8} {'wall s':>8} {'sim/wall':>10} {'cycle mean':>11} {'cycle worst':>12}")
    for name, sim_s, wall_s, cyc in rows:
        ratio = sim_s / wall_s if wall_s > 0 else float("nan")
        cm = f"{cyc['mean_us']:.2f} us" if cyc else "-"
        cw = f"{cyc['worst_us']:.1f} us" if cyc else "-"
        print(f"{name:<44} {sim_s:>8.0f} {wall_s:>8.2f} {ratio:>10.0f} {cm:>11} {cw:>12}")
    if len(rows) >= 2 and rows[0][2] > 0:
        print(f"\nlockstep + flight node cost: {rows[0][2] / rows[1][2]:.2f}x the simulator-alone wall time")
    print("cycle time: inproc measured around the node's STEP handler in the harness; socketcan measured by the "
          "node process's HAL (STEP received to DONE sent), both wall clock, on a shared machine")
    gro_bench(os.path.join(ROOT, "build"), os.path.join(OUT, "gro"))
    return 0


if __name__ == "__main__":
    ap = argparse.ArgumentParser()
    ap.add_argument("--duration", type=float, default=9000.0)
    ap.add_argument("--vm-duration", type=float, default=300.0)
    ap.add_argument("--no-vm", action="store_true")
    ap.add_argument("--gro-only", action="store_true")
    sys.exit(run(ap.parse_args()))
