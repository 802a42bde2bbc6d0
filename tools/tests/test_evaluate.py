"""tools/pil/evaluate.py (./pil evaluate): a run folder judged again gives the summary.json criteria back, a
difference in a measured value or a verdict is found, --write updates summary.json, --scenario judges with
another scenario's criteria. A hand-made run folder; expected values by inspection."""
import argparse
import json
import os
import sys

import pytest

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__)))))
from tools.pil import evaluate  # noqa: E402

CRITERIA = [{"id": "A", "description": "max |x|", "metric": "truth_max_abs", "columns": ["x"], "limit": 2.5},
            {"id": "B", "description": "final counter", "metric": "telemetry_final", "columns": ["C.N"], "limit": 0,
             "op": "=="},
            {"id": "C", "description": "full run", "metric": "sim_time", "limit": 4.0, "op": ">=",
             "needs_full_run": True}]


def _run_dir(tmp_path, sim_seconds=4.0):
    d = tmp_path / "run"
    d.mkdir()
    (d / "truth.csv").write_text("t_s,x\n0,1\n1,-3\n2,2\n")
    (d / "telemetry.csv").write_text("t_s,C.N,D.M\n0,0,\n1,,\n2,1,\n")
    (d / "run.json").write_text(json.dumps({"sim_seconds": sim_seconds, "nodes": []}))
    (d / "scenario.json").write_text(json.dumps({"name": "t", "duration_s": 4.0, "criteria": CRITERIA}))
    # what ./pil run wrote: |x| 3 > 2.5 fails, the counter ends at 1 (fails), the run is full
    summ = {"scenario": "t", "seed": 1, "transport": "inproc", "sim_seconds": sim_seconds, "wall_seconds": 0.1,
            "pass": False, "truncated": False, "dead_nodes": [], "files": {},
            "criteria": [{"id": "A", "description": "max |x|", "limit": 2.5, "op": "<=", "units": "",
                          "measured": 3.0, "pass": False},
                         {"id": "B", "description": "final counter", "limit": 0, "op": "==", "units": "",
                          "measured": 1.0, "pass": False},
                         {"id": "C", "description": "full run", "limit": 4.0, "op": ">=", "units": "",
                          "measured": 4.0, "pass": True}]}
    (d / "summary.json").write_text(json.dumps(summ))
    return str(d)


def _args(*dirs, **kw):
    a = dict(run_dirs=list(dirs), scenario=None, check=False, write=False, quiet=True)
    a.update(kw)
    return argparse.Namespace(**a)


def test_judged_again_equals_summary(tmp_path):
    d = _run_dir(tmp_path)
    results, t_read, t_eval = evaluate.evaluate_run(d)
    assert [c["measured"] for c in results] == [3.0, 1.0, 4.0] and [c["pass"] for c in results] == [False, False, True]
    with open(os.path.join(d, "summary.json")) as f:
        assert evaluate.differences(json.load(f)["criteria"], results) == []
    assert evaluate.main(_args(d, check=True)) == 0
    assert t_read >= 0.0 and t_eval >= 0.0


def test_differences_are_found_and_written(tmp_path, capsys):
    d = _run_dir(tmp_path)
    p = os.path.join(d, "summary.json")
    with open(p) as f:
        s = json.load(f)
    s["criteria"][0]["measured"] = 3.0000000000000004   # one ulp off
    s["criteria"][1]["measured"] = 1                    # an int where a float was written
    s["criteria"][2]["pass"] = False
    with open(p, "w") as f:
        json.dump(s, f)
    with open(p) as f:
        diffs = evaluate.differences(json.load(f)["criteria"], evaluate.evaluate_run(d)[0])
    assert [(i, field) for i, _, field, _, _ in diffs] == [(0, "measured"), (1, "measured"), (2, "pass")]
    assert evaluate.main(_args(d, check=True)) == 1
    assert "DIFFERS" in capsys.readouterr().out
    assert evaluate.main(_args(d, write=True)) == 1          # written; the run fails its criteria (A, B)
    assert evaluate.main(_args(d, check=True)) == 0
    with open(p) as f:
        s = json.load(f)
    assert s["pass"] is False and s["criteria"][0]["measured"] == 3.0 and s["seed"] == 1


def test_truncated_run_skips_full_run_criteria(tmp_path):
    d = _run_dir(tmp_path, sim_seconds=3.0)
    results = evaluate.evaluate_run(d)[0]
    assert results[2]["pass"] is None and results[2]["measured"] is None


def test_another_scenarios_criteria(tmp_path):
    d = _run_dir(tmp_path)
    other = tmp_path / "other.json"
    other.write_text(json.dumps({"name": "t", "duration_s": 4.0, "criteria": [dict(CRITERIA[0], limit=3.5)]}))
    results, _, _ = evaluate.evaluate_run(d, json.loads(other.read_text()))
    assert len(results) == 1 and results[0]["pass"] is True
    assert evaluate.main(_args(d, scenario=str(other))) == 0                # passes with the wider limit
    assert evaluate.main(_args(d, scenario=str(other), check=True)) == 1   # summary.json has three criteria


def test_missing_files_are_a_clear_error(tmp_path):
    with pytest.raises(SystemExit, match="has no scenario.json"):
        evaluate.evaluate_run(str(tmp_path))
