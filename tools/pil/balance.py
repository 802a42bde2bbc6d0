"""HESSI on-orbit balance: the ground procedure of seed 001 sec 6.7 (digest E-BAL), as a tool.

From a run's SAS telemetry (the raw SAS_X / SAS_Y count pairs, 1/128 deg per count, -128 = no
solution) it
  1. computes the imager unit Sun vector of every valid pair,
  2. averages S_x and S_y over the pass to get the biases b_x, b_y,
  3. computes the array angles that remove them,
         theta_{x,y} = -(I_s - I_t) b_{x,y} / [(m_array + m_tip)(R + Lbar) Lbar],
         Lbar = (m_array L / 2 + m_tip L) / (m_array + m_tip),
  4. and the IAD displacements d_{x,y} = -f theta_{x,y} (f = 0.204 m), rounded to IAD steps of
     4.3e-6 m (0.00043 cm).

`./pil balance` closes the loop in simulation: it runs the measurement pass (scenario
hessi-balance: Idle, 15 rpm), applies the commanded displacements to the simulated IADs
(sim.iad_displacement_m) and repeats until |b| is within the tolerance, as the spec's "the above
steps can be iterated" allows. The simulator's array-tilt inertia model is exact for a uniform
array plus a tip mass (sim/devices/iad.hpp), so the spec's lumped-mass formula is an approximation
of the plant and the iteration is needed (decision D-043).

The ground knowledge (inertias, array geometry) defaults to the project's estimates (digest P-08).
"""
import copy
import json
import math
import os
import sys
import time

import numpy as np

from . import icd

DEG = math.pi / 180.0
# SAS angle per count [deg] and the no-solution code [counts]: hessi.dbc SAS_X.SASX1 (scale 1/128 deg, 8-bit
# signed), seed sec 4.4 (-128 = no solution, the most negative 8-bit value)
_SAS = icd.signal("hessi", "SAS_X", "SASX1")
SAS_DEG_PER_COUNT = _SAS.scale
SAS_NO_SOLUTION = -(1 << (_SAS.length - 1))


class GroundModel:
    """What the ground knows about the spacecraft (digest P-08 estimates; seed sec 6.7 f, step)."""

    def __init__(self, I_s=100.0, I_t=95.0, m_array=4.0, m_tip=0.3, L=2.3, R=0.58, f=0.204, step=4.3e-6):
        self.I_s, self.I_t, self.m_array, self.m_tip = I_s, I_t, m_array, m_tip
        self.L, self.R, self.f, self.step = L, R, f, step

    @property
    def L_bar(self):
        return (self.m_array * self.L / 2 + self.m_tip * self.L) / (self.m_array + self.m_tip)

    @property
    def coefficient(self):
        """(m_array + m_tip)(R + Lbar) Lbar, kg m2 (9.576 with the P-08 values)."""
        return (self.m_array + self.m_tip) * (self.R + self.L_bar) * self.L_bar


def sas_sun_vectors(x_counts, y_counts):
    """Step 1: unit Sun vectors (N x 3) of the valid SAS pairs (neither count -128), no propagation:
    the bias to remove is fixed in the body, so the pairs are averaged as measured. The counts are
    1/128 deg each (seed sec 4.4); S_x, S_y = angle (rad) as direction cosines, S_z = sqrt(1 - ...)."""
    x = np.asarray(x_counts, dtype=float).ravel()
    y = np.asarray(y_counts, dtype=float).ravel()
    ok = ~np.isnan(x) & ~np.isnan(y) & (x != SAS_NO_SOLUTION) & (y != SAS_NO_SOLUTION)
    sx = x[ok] * SAS_DEG_PER_COUNT * DEG
    sy = y[ok] * SAS_DEG_PER_COUNT * DEG
    return np.column_stack([sx, sy, np.sqrt(1.0 - sx * sx - sy * sy)])


def balance_command(b_x, b_y, g=None):
    """Steps 3 and 4 for biases b (rad): array angles theta (rad), IAD displacements d (m) and the
    displacements rounded to whole IAD steps."""
    g = g or GroundModel()
    k = -(g.I_s - g.I_t) / g.coefficient
    th = (k * b_x, k * b_y)
    d = (-g.f * th[0], -g.f * th[1])
    steps = (int(round(d[0] / g.step)), int(round(d[1] / g.step)))
    return {"theta_rad": th, "d_m": d, "steps": steps, "d_cmd_m": (steps[0] * g.step, steps[1] * g.step)}


def sas_counts_from_telemetry(telem):
    """(x, y) count arrays of every SAS pair in decoded telemetry (columns SAS_X.SASXi, SAS_Y.SASYi,
    in deg as the DBC scales them: converted back to counts)."""
    xs, ys = [], []
    for i in range(1, 9):
        cx, cy = f"SAS_X.SASX{i}", f"SAS_Y.SASY{i}"
        if cx not in telem or cy not in telem:
            raise KeyError(f"telemetry has no {cx} / {cy}: was the SAS on and the bus logged every tick?")
        xs.append(np.round(np.asarray(telem[cx], dtype=float) / icd.signal("hessi", "SAS_X", f"SASX{i}").scale))
        ys.append(np.round(np.asarray(telem[cy], dtype=float) / icd.signal("hessi", "SAS_Y", f"SASY{i}").scale))
    return np.concatenate(xs), np.concatenate(ys)


def analyse_run(run_dir, g=None):
    """The whole procedure on one run folder: biases, angles, displacements; and, for comparison
    only, the simulator's own principal-axis tilt from run.json (truth)."""
    telem = icd.read_csv_columns(os.path.join(run_dir, "telemetry.csv"))
    x, y = sas_counts_from_telemetry(telem)
    S = sas_sun_vectors(x, y)
    if len(S) < 8:
        raise ValueError(f"{run_dir}: only {len(S)} valid SAS pairs: is the Sun inside the SAS's 1 deg field?")
    b_x, b_y = float(np.mean(S[:, 0])), float(np.mean(S[:, 1]))
    out = {"pairs": int(len(S)), "b_rad": (b_x, b_y), "b_deg": (b_x / DEG, b_y / DEG),
           "b_abs_deg": math.hypot(b_x, b_y) / DEG}
    out.update(balance_command(b_x, b_y, g))
    with open(os.path.join(run_dir, "run.json")) as f:
        ini = json.load(f).get("initial", {})
    if "principal_axis_b" in ini:
        p = ini["principal_axis_b"]
        out["truth_axis_b"] = p
        out["truth_tilt_deg"] = ini.get("principal_axis_tilt_deg")
    return out


def _ns(scenario_path, out, seed, build_dir):
    import argparse
    return argparse.Namespace(scenario=scenario_path, bus="inproc", seed=seed, speed=0.0, out=out, duration=None,
                              kill_fsw_at=None, dead_ticks=None, tick_timeout_ms=None, no_plots=True,
                              no_candump=False, build_dir=build_dir)


def iterate(scenario="hessi-balance", out_dir=None, iterations=5, tol_deg=0.0044, seed=1, build_dir=None,
            g=None, quiet=True):
    """Closed-loop balance in simulation. Returns the list of per-pass records and writes
    balance.json, balance.md and balance.png into out_dir."""
    from . import run as runmod
    g = g or GroundModel()
    build_dir = build_dir or os.path.join(icd.ROOT, "build")
    out_dir = out_dir or os.path.join(icd.ROOT, "runs", f"balance-{time.strftime('%Y%m%d-%H%M%S')}")
    os.makedirs(out_dir, exist_ok=True)
    base = runmod.load_scenario(scenario)
    d = list(base.get("sim", {}).get("iad_displacement_m", [0.0, 0.0]))
    passes = []
    for i in range(iterations + 1):
        sc = copy.deepcopy(base)
        sc.setdefault("sim", {})["iad_displacement_m"] = d
        sc["name"] = f"{base.get('name', 'balance')}-pass{i}"
        pdir = os.path.join(out_dir, f"pass{i}")
        os.makedirs(pdir, exist_ok=True)
        spath = os.path.join(pdir, "scenario.in.json")
        with open(spath, "w") as f:
            json.dump(sc, f, indent=2)
        log_path = os.path.join(pdir, "run.txt")
        with open(log_path, "w") as lf:
            saved = sys.stdout, sys.stderr
            if quiet:
                sys.stdout = lf
            try:
                s = runmod.run(_ns(spath, pdir, seed, build_dir))
            finally:
                sys.stdout, sys.stderr = saved
        if not s["pass"]:
            raise SystemExit(f"pil balance: pass {i} failed its own criteria (see {pdir}/summary.json)")
        a = analyse_run(pdir, g)
        a.update(iteration=i, iad_m=list(d), iad_steps=[int(round(v / g.step)) for v in d])
        passes.append(a)
        done = a["b_abs_deg"] <= tol_deg
        print(f"pil balance: pass {i}: IAD ({a['iad_steps'][0]:+d}, {a['iad_steps'][1]:+d}) steps, SAS bias "
              f"({a['b_deg'][0]:+.5f}, {a['b_deg'][1]:+.5f}) deg, |b| {a['b_abs_deg']:.5f} deg "
              f"(truth axis tilt {a.get('truth_tilt_deg', float('nan')):.5f} deg) "
              f"-> {'within ' + str(tol_deg) + ' deg: done' if done else 'command %+d, %+d steps' % a['steps']}",
              file=sys.stderr, flush=True)
        if done:
            break
        d = [d[0] + a["d_cmd_m"][0], d[1] + a["d_cmd_m"][1]]
    write_report(passes, out_dir, tol_deg, g)
    return passes


def write_report(passes, out_dir, tol_deg, g):
    with open(os.path.join(out_dir, "balance.json"), "w") as f:
        json.dump({"tolerance_deg": tol_deg, "ground_model": vars(g), "passes": passes}, f, indent=2)
    lines = ["# HESSI balance (seed sec 6.7)", "",
             f"Ground model: I_s {g.I_s}, I_t {g.I_t} kg m2; m_array {g.m_array}, m_tip {g.m_tip} kg; "
             f"L {g.L} m, R {g.R} m, Lbar {g.L_bar:.4f} m; f {g.f} m; IAD step {g.step} m; "
             f"coefficient {g.coefficient:.4f} kg m2. Tolerance |b| <= {tol_deg} deg.", "",
             "| pass | IAD x, y (steps) | SAS pairs | b_x (deg) | b_y (deg) | abs(b) (deg) | truth axis tilt (deg) "
             "| theta_x, theta_y (deg) | command d_x, d_y (steps) |",
             "|---|---|---|---|---|---|---|---|---|"]
    for a in passes:
        lines.append(f"| {a['iteration']} | {a['iad_steps'][0]:+d}, {a['iad_steps'][1]:+d} | {a['pairs']} | "
                     f"{a['b_deg'][0]:+.5f} | {a['b_deg'][1]:+.5f} | {a['b_abs_deg']:.5f} | "
                     f"{a.get('truth_tilt_deg', float('nan')):.5f} | {a['theta_rad'][0] / DEG:+.5f}, "
                     f"{a['theta_rad'][1] / DEG:+.5f} | {a['steps'][0]:+d}, {a['steps'][1]:+d} |")
    with open(os.path.join(out_dir, "balance.md"), "w") as f:
        f.write("\n".join(lines) + "\n")
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(6, 4))
    it = [a["iteration"] for a in passes]
    ax.semilogy(it, [a["b_abs_deg"] for a in passes], "o-", label="|SAS bias| (ground)")
    ax.semilogy(it, [max(a.get("truth_tilt_deg") or 1e-6, 1e-6) for a in passes], "s--",
                label="principal-axis tilt (truth)")
    ax.axhline(tol_deg, color="r", lw=0.8, label=f"tolerance {tol_deg} deg")
    ax.set_xlabel("balance pass")
    ax.set_ylabel("deg")
    ax.set_xticks(it)
    ax.grid(True, which="both", alpha=0.3)
    ax.legend()
    ax.set_title("HESSI balance: SAS bias per pass")
    fig.tight_layout()
    fig.savefig(os.path.join(out_dir, "balance.png"), dpi=100)
    plt.close(fig)
