#!/usr/bin/env python3
"""Before/after comparison of every scenario's run.json (the lockstep record), next to tools/compare_runs.py (which
compares bus.log and truth.csv): same keys in the same order, same values and JSON types, except the wall-clock
figures, which no two runs share.

  compare_run_records.py BEFORE AFTER [--scenarios a,b]

BEFORE and AFTER hold <scenario>/run.json (compare_runs.py run folders). Ignored: wall_seconds, fsw_cycle.mean_us,
fsw_cycle.worst_us, cost_split_s.* (seconds of wall time, by component). Exit 0 when every pair agrees, 1 otherwise,
2 when no scenario is in both. Standard library only.
"""
import argparse
import json
import os
import sys

WALL_CLOCK = {("wall_seconds",), ("fsw_cycle", "mean_us"), ("fsw_cycle", "worst_us"), ("cost_split_s",)}


def differences(a, b, path=()):
    """Where record b differs from record a (keys and their order, values, JSON types), wall clock left out."""
    where = ".".join(str(p) for p in path) or "."
    if path in WALL_CLOCK:
        return []
    if isinstance(a, dict) and isinstance(b, dict):
        if list(a) != list(b):
            return [f"{where}: keys {list(a)} != {list(b)}"]
        out = []
        for k in a:
            out += differences(a[k], b[k], path + (k,))
        return out
    if isinstance(a, list) and isinstance(b, list):
        if len(a) != len(b):
            return [f"{where}: {len(a)} entries != {len(b)}"]
        out = []
        for i, (x, y) in enumerate(zip(a, b)):
            out += differences(x, y, path[:-1] + (f"{path[-1]}[{i}]",) if path else (f"[{i}]",))
        return out
    if type(a) is not type(b) or a != b:
        return [f"{where}: {a!r} != {b!r}"]
    return []


def compare(before, after, name):
    with open(os.path.join(before, name, "run.json")) as f:
        a = json.load(f)
    with open(os.path.join(after, name, "run.json")) as f:
        b = json.load(f)
    return differences(a, b)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("before")
    ap.add_argument("after")
    ap.add_argument("--scenarios", help="comma-separated subset")
    a = ap.parse_args(argv)
    names = sorted(n for n in set(os.listdir(a.before)) & set(os.listdir(a.after))
                   if os.path.exists(os.path.join(a.before, n, "run.json"))
                   and os.path.exists(os.path.join(a.after, n, "run.json")))
    if a.scenarios:
        names = [n for n in names if n in a.scenarios.split(",")]
    if not names:
        print("compare_run_records: no scenario with run.json in both folders", file=sys.stderr)
        return 2
    bad = 0
    print("| scenario | run.json (wall-clock fields ignored) |\n|---|---|")
    for n in names:
        d = compare(a.before, a.after, n)
        bad += bool(d)
        print(f"| {n} | {'same keys, order, values and types' if not d else '**differs**: ' + '; '.join(d[:5])} |")
    print(f"\n{len(names) - bad} of {len(names)} run records agree.")
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
