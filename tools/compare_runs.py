#!/usr/bin/env python3
"""Before/after comparison of every scenario's bus.log and truth.csv (issue 12: a restructuring proves
that it changed no behaviour).

  compare_runs.py run  --checkout DIR --out OUT [--scenarios a,b] [--jobs N]
        runs every scenario of DIR/hil/scenarios with its usual seed (the seed the scenarios tier of
        ./pil test gives it) through DIR's own ./pil (its tools, its build), in-process, without plots,
        into OUT/<scenario>/
  compare_runs.py diff BEFORE AFTER [--markdown FILE]
        compares, per scenario found in both, bus.log and truth.csv byte for byte; where they differ it
        names the first differing frame or row and the largest difference per truth column, and it
        compares the criteria of summary.json (measured value and verdict)

Exit status of diff: 0 when every compared file is byte-identical, 1 otherwise. Standard library only.
"""
import argparse
import concurrent.futures as cf
import hashlib
import json
import os
import subprocess
import sys
import time

# seeds other than 1 that the scenarios tier runs first (tools/pil/tests.py SCENARIO_SEEDS)
USUAL_SEED = {"hessi-reboot-spec": 2}


def sha256(path):
    h = hashlib.sha256()
    with open(path, "rb") as f:
        for block in iter(lambda: f.read(1 << 20), b""):
            h.update(block)
    return h.hexdigest()


def scenarios_of(checkout):
    d = os.path.join(checkout, "hil", "scenarios")
    return sorted(f[:-5] for f in os.listdir(d) if f.endswith(".json") and not f.endswith(".schema.json"))


def run_one(checkout, name, out):
    seed = USUAL_SEED.get(name, 1)
    dest = os.path.join(out, name)
    t0 = time.time()
    with open(os.path.join(out, name + ".txt"), "w") as log:
        r = subprocess.run([os.path.join(checkout, "pil"), "run", name, "--bus", "inproc", "--seed", str(seed),
                            "--no-plots", "--out", dest], cwd=checkout, stdout=log, stderr=subprocess.STDOUT)
    return name, seed, r.returncode, time.time() - t0


def cmd_run(a):
    checkout = os.path.abspath(a.checkout)
    out = os.path.abspath(a.out)
    os.makedirs(out, exist_ok=True)
    names = a.scenarios.split(",") if a.scenarios else scenarios_of(checkout)
    # each ./pil run brings its release build up to date first: the first run goes alone, so that the
    # parallel ones find nothing left to build
    rows = []
    first = [run_one(checkout, names[0], out)] if names else []
    with cf.ThreadPoolExecutor(max_workers=a.jobs) as ex:
        for name, seed, rc, wall in first + list(ex.map(lambda n: run_one(checkout, n, out), names[1:])):
            print(f"compare_runs: {name} seed {seed}: exit {rc}, {wall:.0f} s", file=sys.stderr, flush=True)
            rows.append({"scenario": name, "seed": seed, "exit": rc, "wall_s": round(wall, 1)})
    head = subprocess.run(["git", "-C", checkout, "rev-parse", "HEAD"], capture_output=True, text=True).stdout.strip()
    dirty = subprocess.run(["git", "-C", checkout, "status", "--porcelain"], capture_output=True, text=True).stdout
    with open(os.path.join(out, "runs.json"), "w") as f:
        json.dump({"checkout": checkout, "commit": head, "uncommitted_changes": bool(dirty.strip()), "runs": rows},
                  f, indent=2)
    return 0


def _first_line_difference(pa, pb):
    with open(pa, "rb") as fa, open(pb, "rb") as fb:
        n = 0
        for la, lb in zip(fa, fb):
            n += 1
            if la != lb:
                return n, la.decode(errors="replace").rstrip(), lb.decode(errors="replace").rstrip()
        ra, rb = fa.readline(), fb.readline()
        if ra or rb:
            return n + 1, ra.decode(errors="replace").rstrip(), rb.decode(errors="replace").rstrip()
    return None


def _truth_column_differences(pa, pb):
    """Largest absolute difference per column over the common rows (column sets must agree)."""
    with open(pa) as fa, open(pb) as fb:
        ha = fa.readline().strip().split(",")
        hb = fb.readline().strip().split(",")
        if ha != hb:
            return {"columns_differ": [c for c in ha if c not in hb] + [c for c in hb if c not in ha]}
        worst = {}
        rows = 0
        for la, lb in zip(fa, fb):
            rows += 1
            for c, x, y in zip(ha, la.rstrip("\n").split(","), lb.rstrip("\n").split(",")):
                if x == y:
                    continue
                try:
                    d = abs(float(x) - float(y))
                except ValueError:
                    d = float("inf")
                if d > worst.get(c, (0.0, 0))[0] or d != d:
                    worst[c] = (d, rows)
    return {c: {"max_abs_diff": d, "first_row_of_max": r} for c, (d, r) in sorted(worst.items())}


def _criteria(path):
    if not os.path.exists(path):
        return None
    with open(path) as f:
        s = json.load(f)
    return {c.get("id", c.get("description")): (c.get("measured"), c.get("pass")) for c in s.get("criteria", [])}, \
        s.get("pass")


def compare(before, after, name):
    res = {"scenario": name, "files": {}}
    for fn in ("bus.log", "truth.csv"):
        pa, pb = os.path.join(before, name, fn), os.path.join(after, name, fn)
        if not (os.path.exists(pa) and os.path.exists(pb)):
            res["files"][fn] = {"identical": False, "missing": [p for p in (pa, pb) if not os.path.exists(p)]}
            continue
        same = os.path.getsize(pa) == os.path.getsize(pb) and sha256(pa) == sha256(pb)
        e = {"identical": same, "bytes": [os.path.getsize(pa), os.path.getsize(pb)], "sha256": sha256(pb)[:16]}
        if not same:
            d = _first_line_difference(pa, pb)
            if d:
                e["first_difference"] = {"line": d[0], "before": d[1][:200], "after": d[2][:200]}
            if fn == "truth.csv":
                e["columns"] = _truth_column_differences(pa, pb)
        res["files"][fn] = e
    ca, cb = _criteria(os.path.join(before, name, "summary.json")), _criteria(os.path.join(after, name, "summary.json"))
    if ca and cb:
        changed = {k: {"before": ca[0].get(k), "after": cb[0].get(k)} for k in set(ca[0]) | set(cb[0])
                   if ca[0].get(k) != cb[0].get(k)}
        res["criteria"] = {"pass_before": ca[1], "pass_after": cb[1], "changed": changed}
    res["identical"] = all(f.get("identical") for f in res["files"].values())
    return res


def cmd_diff(a):
    names = sorted(set(os.listdir(a.before)) & set(os.listdir(a.after)))
    names = [n for n in names if os.path.isdir(os.path.join(a.before, n)) and
             (os.path.exists(os.path.join(a.before, n, "bus.log")) or os.path.exists(os.path.join(a.after, n, "bus.log")))]
    if a.scenarios:
        names = [n for n in names if n in a.scenarios.split(",")]
    if not names:
        print("compare_runs: no scenario run found in both folders", file=sys.stderr)
        return 2
    results = [compare(a.before, a.after, n) for n in names]
    lines = ["| scenario | bus.log | truth.csv | criteria (pass before/after, changed) |", "|---|---|---|---|"]
    for r in results:
        cells = []
        for fn in ("bus.log", "truth.csv"):
            e = r["files"][fn]
            if e.get("missing"):
                cells.append("missing")
            elif e["identical"]:
                cells.append(f"identical ({e['bytes'][1]} B, sha256 {e['sha256']})")
            else:
                fd = e.get("first_difference", {})
                cells.append(f"**differs** from line {fd.get('line', '?')}")
        c = r.get("criteria")
        cells.append(f"{c['pass_before']}/{c['pass_after']}, {len(c['changed'])} changed" if c else "no summary")
        lines.append(f"| {r['scenario']} | " + " | ".join(cells) + " |")
    n_same = sum(r["identical"] for r in results)
    lines.append("")
    lines.append(f"{n_same} of {len(results)} scenarios byte-identical (bus.log and truth.csv).")
    text = "\n".join(lines)
    print(text)
    for r in results:
        if not r["identical"] or (r.get("criteria") and r["criteria"]["changed"]):
            print(f"\n## {r['scenario']}\n" + json.dumps({k: v for k, v in r.items() if k != "scenario"}, indent=1))
    if a.markdown:
        with open(a.markdown, "w") as f:
            f.write(text + "\n")
    if a.json:
        with open(a.json, "w") as f:
            json.dump(results, f, indent=1)
    return 0 if n_same == len(results) else 1


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = p.add_subparsers(dest="cmd", required=True)
    r = sub.add_parser("run", help="run every scenario of a checkout with its usual seed")
    r.add_argument("--checkout", required=True, help="project checkout whose ./pil and build run the scenarios")
    r.add_argument("--out", required=True, help="folder for OUT/<scenario>/ run folders")
    r.add_argument("--scenarios", help="comma-separated subset (default: every hil/scenarios/*.json)")
    r.add_argument("--jobs", type=int, default=2, help="scenarios run at once (default 2)")
    d = sub.add_parser("diff", help="compare two folders of runs")
    d.add_argument("before")
    d.add_argument("after")
    d.add_argument("--scenarios", help="comma-separated subset")
    d.add_argument("--markdown", help="also write the table to this file")
    d.add_argument("--json", help="also write every detail to this JSON file")
    a = p.parse_args(argv)
    return cmd_run(a) if a.cmd == "run" else cmd_diff(a)


if __name__ == "__main__":
    sys.exit(main())
