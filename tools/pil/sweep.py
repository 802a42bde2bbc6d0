"""./pil sweep: a seeded Monte Carlo sweep of one scenario (default hessi-launch).

Each seed draws its own initial conditions (for hessi-launch: random attitude, random orbit phase and
Sun longitude, tip-off up to 6 deg/s in a random direction) and runs in-process through ./pil run's own
code (tools.pil.run.run, no plots) in out_dir/seed-NNN/, `jobs` cases at a time, each case's output
going to its seed-NNN/run.txt. Per case, the figures come from the case's summary.json, run.json and
scenario.json: pass/fail, the Precession, first Idle (Sun acquisition) and first Normal (acquisition)
entry times, the final pointing error (HESSI-3.2-R3), spin error (HESSI-3.2-R2), spin-rate stability
(HESSI-3.2-R4), the mode sequence, the failed criteria and the drawn initial conditions.

The sweep writes out_dir/sweep.csv (one row per seed), out_dir/sweep.md (table and statistics) and
out_dir/sweep_hist.png (histograms of the acquisition time and of the final pointing error).

The aggregation (case_from_records, statistics, csv_text, markdown, write_histograms) works on
plain case dicts and never needs the simulator.
"""
import argparse
import csv
import io
import json
import math
import os
import sys
import time

# standard library only at import: ./pil parses --seeds (parse_seeds) under the system python3,
# before it re-executes itself in .venv; numpy, matplotlib and the runner are imported where used
ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))

MODE_NAMES = {1: "Acq", 2: "Prec", 3: "Spin", 4: "Normal", 5: "Idle"}
ACQUISITION, PRECESSION, SPIN, NORMAL, IDLE = 1, 2, 3, 4, 5

# (case key, criterion id, metric, a word of its description): several criteria can share an id
# (hessi-launch has HESSI-5.4-R1 twice), so the metric (from the run's scenario.json, whose
# "criteria" are in the order of summary.json's) and then the description decide between them.
CRITERIA = [
    ("pointing_deg", "HESSI-3.2-R3", "truth_max_abs", "pointing"),
    ("spin_err_rad_s", "HESSI-3.2-R2", "truth_max_abs_error", "spin"),
    ("spin_stab_arcsec", "HESSI-3.2-R4", "truth_spin_phase_drift", "stability"),
]
DEFAULT_POINTING_LIMIT_DEG = 0.2

# sweep.csv columns, in order
CSV_COLUMNS = [
    "seed", "result", "pass", "error", "t_prec_s", "t_idle_s", "t_normal_s", "sun_acq_h", "acq_h",
    "pointing_deg", "spin_err_rad_s", "spin_stab_arcsec", "mode_seq", "failed", "init_wt_deg_s",
    "init_tipoff_dir_deg", "init_wz_deg_s", "init_sun_angle_deg", "init_q_ib", "sim_s", "wall_s", "dir",
]


# ----------------------------------------------------------------------------- seeds

def parse_seeds(text):
    """'1-5' -> [1, 2, 3, 4, 5]; '3,7,9' -> [3, 7, 9]; both kinds may be mixed ('1-3,10').
    Raises ValueError with a readable message on anything else (empty, not an integer, a negative
    number, a descending range, a repeated seed)."""
    if text is None or not str(text).strip():
        raise ValueError("empty seed list: give e.g. 1-50 or 3,7,9")
    seeds = []
    for part in str(text).split(","):
        part = part.strip()
        if not part:
            raise ValueError(f"seed list '{text}': empty item (stray comma?)")
        lo, sep, hi = part.partition("-")
        try:
            a = int(lo.strip())
            b = int(hi.strip()) if sep else a
        except ValueError:
            raise ValueError(f"seed list '{text}': '{part}' is not a seed (N) or a range (A-B) of "
                             f"non-negative integers") from None
        if sep and (not lo.strip() or not hi.strip()):
            raise ValueError(f"seed list '{text}': '{part}' is not a range A-B")
        if b < a:
            raise ValueError(f"seed list '{text}': range '{part}' runs backwards")
        seeds.extend(range(a, b + 1))
    dup = sorted({s for s in seeds if seeds.count(s) > 1})
    if dup:
        raise ValueError(f"seed list '{text}': seed(s) {', '.join(map(str, dup))} given more than once")
    return seeds


def case_dirname(seed):
    return f"seed-{seed:03d}"


# ----------------------------------------------------------------------------- one case

def _num(v):
    """A summary 'measured' value as a float (inf for 'inf'), None when absent or not a number."""
    if v is None or isinstance(v, bool) or isinstance(v, list):
        return None
    try:
        return float(v)
    except (TypeError, ValueError):
        return None


def find_criterion(results, scenario_criteria, cid, metric=None, word=None):
    """The summary.json criterion entry with id `cid` (None if there is none). When several share the
    id, the one whose scenario criterion (same position) has `metric`, else whose description
    contains `word`, else the first."""
    hits = [i for i, r in enumerate(results) if r.get("id") == cid]
    if not hits:
        return None
    if len(hits) > 1 and metric and scenario_criteria and len(scenario_criteria) == len(results):
        by_metric = [i for i in hits if scenario_criteria[i].get("id") == cid
                     and scenario_criteria[i].get("metric") == metric]
        if by_metric:
            return results[by_metric[0]]
    if len(hits) > 1 and word:
        by_word = [i for i in hits if word.lower() in str(results[i].get("description", "")).lower()]
        if by_word:
            return results[by_word[0]]
    return results[hits[0]]


def first_entry(mode_log, mode):
    """Simulation time of the first entry into `mode` in run.json's mode_log (inf if never)."""
    for i, e in enumerate(mode_log or []):
        if e["mode"] == mode and (i == 0 or mode_log[i - 1]["mode"] != mode):
            return float(e["t_s"])
    return math.inf


def mode_sequence(mode_log):
    seq = []
    for e in mode_log or []:
        m = int(e["mode"])
        if not seq or seq[-1] != m:
            seq.append(m)
    return seq


def mode_seq_text(seq):
    return ">".join(MODE_NAMES.get(m, str(m)) for m in seq)


def _hours(t_s):
    return None if t_s is None else t_s / 3600.0


def case_from_records(seed, summary, runrec, scenario=None, init_sun_angle_deg=None):
    """The case dict of one finished run, from its summary.json, run.json and scenario.json."""
    runrec = runrec or {}
    sc_crit = (scenario or {}).get("criteria", [])
    results = summary.get("criteria", [])
    ml = runrec.get("mode_log") or []
    t_prec, t_idle, t_norm = (first_entry(ml, m) for m in (PRECESSION, IDLE, NORMAL))
    case = {
        "seed": seed,
        "ran": True,
        "pass": bool(summary.get("pass")),
        "error": None,
        "sim_s": summary.get("sim_seconds"),
        "t_prec_s": t_prec,
        "t_idle_s": t_idle,
        "t_normal_s": t_norm,
        "sun_acq_h": _hours(t_idle),
        "acq_h": _hours(t_norm),
        "modes": mode_sequence(ml),
        "failed": [r["id"] for r in results if r.get("pass") is False],
        "pointing_limit_deg": None,
    }
    case["mode_seq"] = mode_seq_text(case["modes"])
    for key, cid, metric, word in CRITERIA:
        r = find_criterion(results, sc_crit, cid, metric, word)
        case[key] = _num(r.get("measured")) if r else None
        if key == "pointing_deg" and r and _num(r.get("limit")) is not None:
            case["pointing_limit_deg"] = _num(r.get("limit"))
    init = runrec.get("initial") or summary.get("initial") or {}
    w = init.get("omega_b")
    if w and len(w) == 3:
        case["init_wt_deg_s"] = math.degrees(math.hypot(w[0], w[1]))
        case["init_tipoff_dir_deg"] = math.degrees(math.atan2(w[1], w[0])) % 360.0
        case["init_wz_deg_s"] = math.degrees(w[2])
    else:
        case["init_wt_deg_s"] = case["init_tipoff_dir_deg"] = case["init_wz_deg_s"] = None
    case["init_q_ib"] = list(init["q_ib"]) if init.get("q_ib") else None
    case["init_sun_angle_deg"] = init_sun_angle_deg
    return case


def failed_case(seed, error, wall_s=None, case_dir=None):
    """The case dict of a case that did not run to a summary."""
    return {"seed": seed, "ran": False, "pass": False, "error": error, "wall_s": wall_s, "dir": case_dir,
            "sim_s": None, "t_prec_s": None, "t_idle_s": None, "t_normal_s": None, "sun_acq_h": None,
            "acq_h": None, "modes": [], "mode_seq": "", "failed": [], "pointing_deg": None,
            "spin_err_rad_s": None, "spin_stab_arcsec": None, "pointing_limit_deg": None,
            "init_wt_deg_s": None, "init_tipoff_dir_deg": None, "init_wz_deg_s": None, "init_q_ib": None,
            "init_sun_angle_deg": None}


def _initial_sun_angle(case_dir):
    """+Z_B to Sun angle [deg] on the first truth.csv row (None when the column is not there)."""
    path = os.path.join(case_dir, "truth.csv")
    try:
        with open(path) as f:
            head = f.readline().strip().split(",")
            row = f.readline().strip().split(",")
        return float(row[head.index("sun_angle_deg")])
    except (OSError, ValueError, IndexError):
        return None


def read_case(case_dir, seed):
    """The case dict from a finished case folder (summary.json, run.json, scenario.json, truth.csv)."""
    try:
        with open(os.path.join(case_dir, "summary.json")) as f:
            summary = json.load(f)
    except (OSError, json.JSONDecodeError) as e:
        return failed_case(seed, f"no summary.json: {e}", case_dir=case_dir)
    runrec, scenario = {}, None
    try:
        with open(os.path.join(case_dir, "run.json")) as f:
            runrec = json.load(f)
    except (OSError, json.JSONDecodeError):
        pass
    try:
        with open(os.path.join(case_dir, "scenario.json")) as f:
            scenario = json.load(f)
    except (OSError, json.JSONDecodeError):
        pass
    case = case_from_records(seed, summary, runrec, scenario, _initial_sun_angle(case_dir))
    case["dir"] = case_dir
    return case


PRUNED = ("bus.log", "telemetry.csv", "truth.csv")


def prune(case_dir):
    """Delete the bulky per-case logs once the summary is written; returns bytes freed."""
    freed = 0
    for name in PRUNED:
        p = os.path.join(case_dir, name)
        if os.path.exists(p):
            freed += os.path.getsize(p)
            os.remove(p)
    return freed


def _run_case(scenario, seed, case_dir, build_dir):
    """Worker (its own process): one seed through tools.pil.run.run, all of its output (the
    runner's and the lockstep binary's) into case_dir/run.txt. Returns (seed, error or None, wall s)."""
    from . import run as runmod
    os.makedirs(case_dir, exist_ok=True)
    for stale in ("summary.json", "run.json"):
        try:
            os.remove(os.path.join(case_dir, stale))
        except FileNotFoundError:
            pass
    # the namespace ./pil run builds (as tools/pil/tests.py _ns does): inproc, no plots
    ns = argparse.Namespace(scenario=scenario, bus="inproc", seed=seed, speed=0.0, out=case_dir, duration=None,
                            kill_fsw_at=None, dead_ticks=None, tick_timeout_ms=None, no_plots=True,
                            no_candump=True, build_dir=build_dir)
    _, err, wall = runmod.run_logged(ns, os.path.join(case_dir, "run.txt"))
    return seed, err, wall


# ----------------------------------------------------------------------------- aggregation

def _finite(vals):
    return [float(v) for v in vals if v is not None and math.isfinite(v)]


def describe(vals):
    """{n, min, median, p95, max} of the finite values (numpy's linear percentile); None fields when
    there are none."""
    import numpy as np
    v = _finite(vals)
    if not v:
        return {"n": 0, "min": None, "median": None, "p95": None, "max": None}
    a = np.asarray(v)
    return {"n": len(v), "min": float(a.min()), "median": float(np.median(a)),
            "p95": float(np.percentile(a, 95)), "max": float(a.max())}


def statistics(cases):
    """Sweep statistics of the case dicts."""
    ran = [c for c in cases if c.get("ran")]
    return {
        "n": len(cases),
        "ran": len(ran),
        "passed": sum(1 for c in cases if c.get("pass") is True),
        "failed_seeds": [c["seed"] for c in cases if c.get("pass") is not True],
        "not_run_seeds": [c["seed"] for c in cases if not c.get("ran")],
        "no_normal_seeds": [c["seed"] for c in ran if c.get("t_normal_s") is None
                            or not math.isfinite(c["t_normal_s"])],
        "acq_h": describe(c.get("acq_h") for c in ran),
        "sun_acq_h": describe(c.get("sun_acq_h") for c in ran),
        "pointing_deg": describe(c.get("pointing_deg") for c in ran),
        "spin_err_rad_s": describe(c.get("spin_err_rad_s") for c in ran),
        "spin_stab_arcsec": describe(c.get("spin_stab_arcsec") for c in ran),
        "wall_s": describe(c.get("wall_s") for c in cases),
    }


def result_text(c):
    if not c.get("ran"):
        return "NOT RUN"
    return "PASS" if c.get("pass") else "FAIL"


def _g(v, fmt):
    if v is None:
        return "-"
    if isinstance(v, float) and not math.isfinite(v):
        return "never" if v > 0 else str(v)
    return format(v, fmt)


def _gu(v, fmt, unit):
    """_g with the unit after a number (not after 'never' or '-')."""
    t = _g(v, fmt)
    return f"{t} {unit}" if t not in ("-", "never") else t


def _csv_value(v):
    if v is None:
        return ""
    if isinstance(v, bool):
        return "1" if v else "0"
    if isinstance(v, float):
        return repr(v) if math.isfinite(v) else ("inf" if v > 0 else str(v))
    if isinstance(v, list):
        return " ".join(_csv_value(x) for x in v)
    return str(v)


def csv_text(cases):
    """sweep.csv: a header and one row per case (sorted by seed); lists space-separated, inf as
    'inf' (never entered), empty cells for figures that do not exist."""
    buf = io.StringIO()
    w = csv.writer(buf, lineterminator="\n")
    w.writerow(CSV_COLUMNS)
    for c in sorted(cases, key=lambda c: c["seed"]):
        row = dict(c, result=result_text(c))
        w.writerow([_csv_value(row.get(k)) for k in CSV_COLUMNS])
    return buf.getvalue()


def _stat_line(label, d, fmt, unit):
    if d["n"] == 0:
        return f"| {label} | 0 | - | - | - | - | {unit} |"
    return (f"| {label} | {d['n']} | {format(d['min'], fmt)} | {format(d['median'], fmt)} | "
            f"{format(d['p95'], fmt)} | {format(d['max'], fmt)} | {unit} |")


def markdown(cases, title="sweep", pointing_limit=None, stats=None, meta=None):
    """sweep.md: the provenance lines of `meta` ({label: text}), the per-seed table, then the
    statistics block."""
    st = stats or statistics(cases)
    lim = pointing_limit if pointing_limit is not None else _pointing_limit(cases)
    out = [f"# {title}", ""]
    if meta:
        out += [f"- {k}: {v}" for k, v in meta.items()] + [""]
    out.append("| seed | result | Prec entry [h] | Sun acq. (Idle) [h] | Normal [h] | pointing [deg] | "
               "spin err [rad/s] | stability [arcsec] | tip-off [deg/s] | Sun angle at t0 [deg] | modes | "
               "failed criteria | wall [s] |")
    out.append("|---:|:---|---:|---:|---:|---:|---:|---:|---:|---:|:---|:---|---:|")
    for c in sorted(cases, key=lambda c: c["seed"]):
        failed = ", ".join(c.get("failed") or []) or ("-" if c.get("ran") else (c.get("error") or "did not run"))
        out.append(
            f"| {c['seed']} | {result_text(c)} | {_g(_hours(c.get('t_prec_s')), '.3f')} | "
            f"{_g(c.get('sun_acq_h'), '.2f')} | {_g(c.get('acq_h'), '.2f')} | {_g(c.get('pointing_deg'), '.4f')} | "
            f"{_g(c.get('spin_err_rad_s'), '.2e')} | {_g(c.get('spin_stab_arcsec'), '.1f')} | "
            f"{_g(c.get('init_wt_deg_s'), '.2f')} | {_g(c.get('init_sun_angle_deg'), '.1f')} | "
            f"{c.get('mode_seq') or '-'} | {failed.replace('|', '/')} | {_g(c.get('wall_s'), '.0f')} |")
    out += ["", "## Statistics", ""]
    out.append(f"- cases: {st['n']}, ran: {st['ran']}, passed: {st['passed']}, failed or not run: "
               f"{st['n'] - st['passed']}"
               + (f" (seeds {', '.join(map(str, st['failed_seeds']))})" if st["failed_seeds"] else ""))
    if st["not_run_seeds"]:
        out.append(f"- did not run: seeds {', '.join(map(str, st['not_run_seeds']))}")
    if st["no_normal_seeds"]:
        out.append(f"- never reached Normal: seeds {', '.join(map(str, st['no_normal_seeds']))}")
    out += ["", "| figure | n | min | median | 95th pct | max | unit |", "|:---|---:|---:|---:|---:|---:|:---|"]
    out.append(_stat_line("acquisition time (first Normal entry)", st["acq_h"], ".2f", "h"))
    out.append(_stat_line("Sun acquisition (first Idle entry)", st["sun_acq_h"], ".2f", "h"))
    out.append(_stat_line(f"final pointing error (HESSI-3.2-R3, limit {_g(lim, 'g')})", st["pointing_deg"],
                          ".4f", "deg"))
    out.append(_stat_line("spin error (HESSI-3.2-R2)", st["spin_err_rad_s"], ".2e", "rad/s"))
    out.append(_stat_line("spin-rate stability (HESSI-3.2-R4)", st["spin_stab_arcsec"], ".1f", "arcsec"))
    out.append(_stat_line("wall time per case", st["wall_s"], ".0f", "s"))
    out.append("")
    out.append("Percentiles: numpy linear interpolation over the cases that have the figure; times are "
               "simulation time from separation.")
    return "\n".join(out) + "\n"


def _pointing_limit(cases):
    for c in cases:
        if c.get("pointing_limit_deg") is not None:
            return c["pointing_limit_deg"]
    return DEFAULT_POINTING_LIMIT_DEG


def _bins(n):
    return int(min(25, max(5, 2 * math.ceil(math.sqrt(max(n, 1))))))


def write_histograms(cases, path, title="sweep", pointing_limit=None):
    """Two histograms into `path` (PNG): acquisition time to Normal [h] and final pointing error
    [deg] with the limit as a vertical line. Returns the path."""
    import numpy as np
    from . import plots  # sets the Agg backend
    plt = plots.plt
    lim = pointing_limit if pointing_limit is not None else _pointing_limit(cases)
    ran = [c for c in cases if c.get("ran")]
    acq = _finite(c.get("acq_h") for c in ran)
    pe = _finite(c.get("pointing_deg") for c in ran)
    fig, ax = plt.subplots(1, 2, figsize=(11, 4.5))
    if acq:
        ax[0].hist(acq, bins=_bins(len(acq)), color="C0", edgecolor="k", lw=0.5)
    never = len(ran) - len(acq)
    ax[0].set_xlabel("acquisition time: separation to first Normal entry [h]")
    ax[0].set_ylabel("cases")
    ax[0].set_title(f"acquisition time (n = {len(acq)}" + (f", {never} never reached Normal" if never else "") + ")",
                    fontsize=10)
    ax[0].grid(alpha=0.3)
    if pe:
        hi = max(max(pe), lim) * 1.1
        ax[1].hist(pe, bins=np.linspace(0.0, hi, _bins(len(pe)) + 1), color="C1", edgecolor="k", lw=0.5)
    ax[1].axvline(lim, color="r", ls="--", lw=1.0, label=f"{lim:g} deg requirement (HESSI-3.2-R3)")
    ax[1].set_xlabel("final pointing error: max +Z_B to Sun in Normal, eclipse included [deg]")
    ax[1].set_ylabel("cases")
    ax[1].set_title(f"final pointing error (n = {len(pe)})", fontsize=10)
    ax[1].legend(loc="upper right", fontsize=8)
    ax[1].grid(alpha=0.3)
    for a in ax:
        a.yaxis.get_major_locator().set_params(integer=True)
    made = []
    plots._save(fig, os.path.dirname(path) or ".", os.path.basename(path),
                f"{title}: {len(cases)} seeds, {sum(1 for c in cases if c.get('pass') is True)} passed", made)
    return made[0]


def write_outputs(cases, out_dir, title, meta=None):
    """sweep.csv, sweep.md, sweep_hist.png in out_dir; returns their paths."""
    paths = {k: os.path.join(out_dir, f) for k, f in
             (("csv", "sweep.csv"), ("md", "sweep.md"), ("png", "sweep_hist.png"))}
    with open(paths["csv"], "w") as f:
        f.write(csv_text(cases))
    with open(paths["md"], "w") as f:
        f.write(markdown(cases, title, meta=meta))
    write_histograms(cases, paths["png"], title)
    return paths


def sweep_ok(cases):
    return bool(cases) and all(c.get("pass") is True for c in cases)


# ----------------------------------------------------------------------------- the sweep

def provenance(scenario, seeds, jobs, build_dir, spacecraft="hessi"):
    """What the sweep ran: tree commit (+dirty), binary time stamp, seeds, date."""
    import subprocess
    meta = {"scenario": scenario, "seeds": _seed_text(seeds), "jobs": str(jobs), "transport": "inproc"}
    try:
        rev = subprocess.run(["git", "-C", ROOT, "rev-parse", "--short", "HEAD"], capture_output=True, text=True,
                             timeout=10).stdout.strip()
        dirty = subprocess.run(["git", "-C", ROOT, "status", "--porcelain", "--untracked-files=no"],
                               capture_output=True, text=True, timeout=10).stdout.strip()
        if rev:
            meta["tree"] = rev + (" + uncommitted changes" if dirty else "")
    except (OSError, subprocess.SubprocessError):
        pass
    try:
        from . import run as runmod
        exe = runmod.binary(build_dir, spacecraft)
        built = time.strftime("%Y-%m-%d %H:%M:%S", time.localtime(os.path.getmtime(exe)))
        meta["binary"] = f"{os.path.relpath(exe, ROOT)} built {built}"
    except (SystemExit, OSError):
        pass
    meta["started"] = time.strftime("%Y-%m-%d %H:%M:%S")
    return meta


def _seed_text(seeds):
    """[1, 2, 3, 7] -> '1-3,7'."""
    out, s = [], sorted(seeds)
    i = 0
    while i < len(s):
        j = i
        while j + 1 < len(s) and s[j + 1] == s[j] + 1:
            j += 1
        out.append(str(s[i]) if i == j else f"{s[i]}-{s[j]}")
        i = j + 1
    return ",".join(out)


def _dur(s):
    s = int(round(s))
    h, r = divmod(s, 3600)
    m, s = divmod(r, 60)
    return f"{h}h{m:02d}m{s:02d}s" if h else f"{m}m{s:02d}s"


def progress_line(c, done, total, elapsed):
    eta = elapsed / done * (total - done) if done else 0.0
    if c.get("ran"):
        fig = (f"Sun acq {_gu(c.get('sun_acq_h'), '.2f', 'h')}  Normal {_gu(c.get('acq_h'), '.2f', 'h')}  "
               f"pointing {_gu(c.get('pointing_deg'), '.4f', 'deg')}")
        if c.get("failed"):
            fig += f"  failed: {', '.join(c['failed'])}"
    else:
        fig = f"did not run: {c.get('error')}"
    return (f"pil sweep: [{done:>{len(str(total))}}/{total}] seed {c['seed']:>3} {result_text(c):<7} {fig}  "
            f"wall {_g(c.get('wall_s'), '.0f')} s  elapsed {_dur(elapsed)}  ETA {_dur(eta)}")


def _error_text(err, run_txt):
    """The runner's error, with the lockstep binary's own error line from run.txt when there is one."""
    err = err.replace("; see output above", "")
    if not os.path.exists(run_txt):
        return err
    with open(run_txt, errors="replace") as f:
        own = [ln.strip() for ln in f if "error" in ln.lower() and ln.strip() != err and not ln.startswith("pil:")]
    return err + (f": {own[-1]}" if own else "") + f" (see {run_txt})"


class _DaskPool:
    """The executor interface run_sweep uses (submit / as_completed / shutdown), on Dask
    (DESIGN.md sec 9): `address` "local" starts a LocalCluster of `jobs` single-threaded worker
    processes bound to 127.0.0.1 with no dashboard; any other value is a scheduler address
    (tcp://host:port) whose workers see this checkout and its build at the same paths."""

    def __init__(self, address, jobs):
        try:
            from distributed import Client, LocalCluster
        except ImportError:
            raise SystemExit("pil sweep: --dask needs the `distributed` package (tools/requirements.txt; run ./pil build)")
        self.cluster = None
        if address == "local":
            self.cluster = LocalCluster(n_workers=jobs, threads_per_worker=1, processes=True, host="127.0.0.1",
                                        dashboard_address=None, silence_logs=40)
            self.client = Client(self.cluster)
        else:
            self.client = Client(address)

    def submit(self, fn, *args):
        return self.client.submit(fn, *args, pure=False)

    def as_completed(self, futs):
        from distributed import as_completed
        return as_completed(list(futs))

    def shutdown(self, wait=True, cancel_futures=False):
        self.client.close()
        if self.cluster is not None:
            self.cluster.close()

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.shutdown()
        return False


class _LocalPool:
    """concurrent.futures process pool with the same interface as _DaskPool."""

    def __init__(self, jobs):
        import concurrent.futures as cf
        import multiprocessing as mp
        self._cf = cf
        # fork: the workers need nothing re-imported (spawn would re-run __main__, which fails when the
        # caller is `python -` or an interactive session); the parent has no threads at this point
        self.pool = cf.ProcessPoolExecutor(max_workers=jobs, mp_context=mp.get_context("fork"))

    def submit(self, fn, *args):
        return self.pool.submit(fn, *args)

    def as_completed(self, futs):
        return self._cf.as_completed(futs)

    def shutdown(self, wait=True, cancel_futures=False):
        self.pool.shutdown(wait=wait, cancel_futures=cancel_futures)

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.shutdown()
        return False


def run_sweep(scenario, seeds, jobs, out_dir, build_dir, progress=True, prune_logs=False, dask=None):
    """Run `scenario` once per seed (inproc, no plots), `jobs` at a time, each in out_dir/seed-NNN/;
    write sweep.csv, sweep.md and sweep_hist.png; return the case dicts sorted by seed. `dask`: None
    (a local process pool), "local" (a Dask LocalCluster on 127.0.0.1) or a Dask scheduler address."""
    from . import run as runmod
    sc = runmod.load_scenario(scenario)  # unknown scenario or no binary: a clear error before anything starts
    name = sc.get("name", scenario)
    runmod.binary(build_dir, sc.get("spacecraft", "hessi"))
    if os.path.exists(scenario):
        scenario = os.path.abspath(scenario)
    seeds = list(seeds)
    if not seeds:
        raise SystemExit("pil sweep: no seeds")
    jobs = max(1, min(int(jobs), len(seeds)))
    os.makedirs(out_dir, exist_ok=True)
    meta = provenance(name, seeds, jobs, build_dir, sc.get("spacecraft", "hessi"))

    def say(msg):
        if progress:
            print(msg, file=sys.stderr, flush=True)

    say(f"pil sweep: {name}, {len(seeds)} seed{'s' if len(seeds) != 1 else ''} ({_seed_text(seeds)}), "
        f"{jobs} at a time, inproc -> {out_dir}/  (each case's output: seed-NNN/run.txt)")
    cases = {}
    t0 = time.time()
    freed = 0
    if dask:
        say(f"pil sweep: on Dask ({'a LocalCluster on 127.0.0.1' if dask == 'local' else dask})")
    out_dir = os.path.abspath(out_dir)
    build_dir = os.path.abspath(build_dir)
    with (_DaskPool(dask, jobs) if dask else _LocalPool(jobs)) as pool:
        futs = {pool.submit(_run_case, scenario, s, os.path.join(out_dir, case_dirname(s)), build_dir): s
                for s in seeds}
        try:
            for fut in pool.as_completed(futs):
                seed = futs[fut]
                cdir = os.path.join(out_dir, case_dirname(seed))
                try:
                    _, err, wall = fut.result()
                except Exception as e:  # the worker process itself died
                    err, wall = f"worker failed: {type(e).__name__}: {e}", None
                if err:
                    c = failed_case(seed, _error_text(err, os.path.join(cdir, "run.txt")), wall, cdir)
                else:
                    c = read_case(cdir, seed)
                    if prune_logs and c.get("ran"):
                        freed += prune(cdir)
                c["wall_s"] = wall
                cases[seed] = c
                say(progress_line(c, len(cases), len(seeds), time.time() - t0))
        except KeyboardInterrupt:
            say("pil sweep: interrupted; cancelling the cases not yet started")
            pool.shutdown(wait=True, cancel_futures=True)
            raise
    out = [cases[s] for s in sorted(cases)]
    meta["wall time"] = _dur(time.time() - t0)
    paths = write_outputs(out, out_dir, f"{name} sweep", meta)
    st = statistics(out)
    say(f"pil sweep: {st['passed']}/{st['n']} passed in {_dur(time.time() - t0)}"
        + (f"; pruned {freed / 1e6:.0f} MB of bus.log/telemetry.csv" if prune_logs else ""))
    say(f"pil sweep: {paths['md']}  {paths['csv']}  {paths['png']}")
    return out
