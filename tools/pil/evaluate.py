"""./pil evaluate: judge an existing run folder again, without running anything.

A run folder (./pil run --out DIR, a sweep's seed-NNN/, a compare_runs.py run) holds scenario.json (the
resolved scenario the run had), run.json, truth.csv, telemetry.csv and summary.json. This reads them, builds
the context every metric sees (the same as ./pil run's post-processing), evaluates the criteria with the
criteria package of this checkout and prints the result; with --check it compares every criterion's measured
value and verdict with the summary.json the run wrote (exact equality), with --write it replaces the criteria
and the verdict in summary.json. --scenario judges with another scenario file's criteria (e.g. the current
hil/scenarios/<name>.json after a limit was changed).
"""
import json
import os
import sys
import time

from . import criteria as crit
from . import icd

FILES = ("scenario.json", "run.json", "truth.csv", "telemetry.csv")


def load_context(run_dir, scenario=None):
    """(ctx, criteria list) of a run folder; `scenario` (a dict) replaces the folder's scenario.json."""
    missing = [f for f in FILES if not os.path.exists(os.path.join(run_dir, f))]
    if missing:
        raise SystemExit(f"pil evaluate: {run_dir} has no {', '.join(missing)}")
    with open(os.path.join(run_dir, "run.json")) as f:
        runrec = json.load(f)
    if scenario is None:
        with open(os.path.join(run_dir, "scenario.json")) as f:
            scenario = json.load(f)
    truth = icd.read_csv_columns(os.path.join(run_dir, "truth.csv"))
    telem = icd.read_csv_columns(os.path.join(run_dir, "telemetry.csv"))
    truncated = runrec["sim_seconds"] + 1e-6 < scenario.get("duration_s", 0)
    criteria = scenario.get("criteria", [])
    hpath = os.path.join(run_dir, "harness.json")
    if os.path.exists(hpath):  # what the run was started with: the harness's own checks (run.with_harness_criteria)
        from .run import with_harness_criteria
        with open(hpath) as f:
            criteria = with_harness_criteria(criteria, json.load(f), runrec)
    return crit.context(truth, telem, runrec, scenario, truncated), criteria


def _plain(x):
    """A result as summary.json holds it (numpy scalars and tuples through JSON)."""
    return json.loads(json.dumps(x))


def differences(old, new):
    """[(index, id, field, before, after)] where the measured value or the verdict differ (exact), and one
    row for a differing number of criteria."""
    out = []
    if len(old) != len(new):
        out.append((None, "-", "count", len(old), len(new)))
    for i, (a, b) in enumerate(zip(old, _plain(new))):
        for k in ("measured", "pass"):
            if a.get(k) != b.get(k) or type(a.get(k)) is not type(b.get(k)):
                out.append((i, a.get("id"), k, a.get(k), b.get(k)))
    return out


def evaluate_run(run_dir, scenario=None):
    """(results, seconds spent reading the CSVs, seconds spent evaluating) of one run folder."""
    t0 = time.perf_counter()
    ctx, criteria = load_context(run_dir, scenario)
    t1 = time.perf_counter()
    results = crit.evaluate(criteria, ctx)
    return results, t1 - t0, time.perf_counter() - t1


def main(args):
    """Exit status: with --check 0 when every folder's criteria equal its summary.json, else 0 when every folder
    passes its criteria."""
    from .run import print_summary
    scenario = None
    if args.scenario:
        from .run import load_scenario, resolve
        scenario = resolve(load_scenario(args.scenario))
    status = 0
    table = []
    for run_dir in args.run_dirs:
        results, t_read, t_eval = evaluate_run(run_dir, scenario)
        spath = os.path.join(run_dir, "summary.json")
        old = None
        if os.path.exists(spath):
            with open(spath) as f:
                old = json.load(f)
        evaluated = [c for c in results if c["pass"] is not None]
        verdict = bool(evaluated) and all(c["pass"] for c in evaluated)
        diffs = differences(old.get("criteria", []), results) if old is not None else None
        if args.check and diffs is None:
            print(f"pil evaluate: {run_dir}: no summary.json to check against", file=sys.stderr)
            status = 1
        if args.check and diffs:
            status = 1
        if not args.quiet:
            summary = dict(old or {}, criteria=_plain(results), **{"pass": verdict})
            summary.setdefault("scenario", os.path.basename(os.path.normpath(run_dir)))
            for k, v in (("seed", "-"), ("transport", "-"), ("sim_seconds", 0.0), ("wall_seconds", 0.0),
                         ("truncated", False), ("dead_nodes", []), ("files", {})):
                summary.setdefault(k, v)
            print_summary(summary, run_dir)
        for i, cid, field, a, b in diffs or []:
            print(f"  DIFFERS: criterion {i} ({cid}) {field}: summary.json {a!r}, now {b!r}")
        if args.write:
            if old is None:
                raise SystemExit(f"pil evaluate: {run_dir}: no summary.json to update")
            old["criteria"], old["pass"] = _plain(results), verdict
            with open(spath, "w") as f:
                json.dump(old, f, indent=2)
        table.append((run_dir, len(results), verdict, diffs, t_read, t_eval))
        if not args.check and not verdict:
            status = 1
    if len(table) > 1 or args.check:
        print("\n| run | criteria | pass | against summary.json | read [s] | evaluate [s] |\n|---|---|---|---|---|---|")
        for run_dir, n, verdict, diffs, t_read, t_eval in table:
            same = "no summary" if diffs is None else ("identical" if not diffs else f"**{len(diffs)} differ**")
            print(f"| {os.path.basename(os.path.normpath(run_dir))} | {n} | {verdict} | {same} | {t_read:.2f} | "
                  f"{t_eval:.2f} |")
        print(f"\ntotal: read {sum(r[4] for r in table):.2f} s, evaluate {sum(r[5] for r in table):.2f} s")
    return status
