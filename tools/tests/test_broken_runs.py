"""Deliberately broken runs fail, each with a message that says what broke (issue 13): a criterion whose telemetry
column is missing, a flight node declared dead, a run that used another transport than the one it was started on
(a VM run that silently fell back to in-process), and the VM tier's own checks on the VM's run folders (a run
record saying inproc, a candump recording that is missing or differs from bus.log).

The run folders are made by hand (the files ./pil run leaves: scenario.json, run.json, truth.csv,
telemetry.csv, harness.json); the harness's checks come from tools/pil/run.py with_harness_criteria, the same
function ./pil run and ./pil evaluate use. Expected verdicts by inspection of the hand-made data."""
import json
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__)))))
from tools.pil import evaluate  # noqa: E402
from tools.pil import tests as pil_tests  # noqa: E402

CRITERIA = [{"id": "X-1", "description": "final error counter", "metric": "telemetry_final",
             "columns": ["ERR.COUNT"], "limit": 0, "op": "=="}]
NODE_OK = {"name": "ACS", "dead": False, "dead_at_s": None}
NODE_DEAD = {"name": "ACS", "dead": True, "dead_at_s": 1.25}


def _run_dir(tmp_path, telemetry="t_s,ERR.COUNT\n0,0\n1,0\n2,0\n", nodes=(NODE_OK,), transport="inproc",
             started_on="inproc", criteria=CRITERIA, kill_fsw_at=None):
    d = tmp_path / "run"
    d.mkdir()
    (d / "truth.csv").write_text("t_s,x\n0,0\n1,0\n2,0\n")
    (d / "telemetry.csv").write_text(telemetry)
    (d / "run.json").write_text(json.dumps({"sim_seconds": 2.0, "transport": transport, "nodes": list(nodes),
                                            "dead_ticks": 8, "tick_us": 250000}))
    (d / "scenario.json").write_text(json.dumps({"name": "t", "duration_s": 2.0, "criteria": criteria}))
    (d / "harness.json").write_text(json.dumps({"transport": started_on, "kill_fsw_at": kill_fsw_at}))
    return str(d)


def _by_id(results):
    return {c["id"]: c for c in results}


def test_a_healthy_run_passes_with_the_harness_checks(tmp_path):
    r = _by_id(evaluate.evaluate_run(_run_dir(tmp_path))[0])
    assert set(r) == {"X-1", "DESIGN-4-LOCKSTEP", "DESIGN-4-TRANSPORT"}
    assert all(c["pass"] is True for c in r.values())
    assert r["DESIGN-4-TRANSPORT"]["measured"] == "inproc"


def test_missing_telemetry_column_fails_and_names_it(tmp_path):
    r = _by_id(evaluate.evaluate_run(_run_dir(tmp_path, telemetry="t_s,OTHER.X\n0,0\n1,0\n"))[0])
    assert r["X-1"]["pass"] is False and r["X-1"]["measured"] is None
    assert "ERR.COUNT" in r["X-1"]["note"]


def test_dead_node_fails_the_run(tmp_path):
    r = _by_id(evaluate.evaluate_run(_run_dir(tmp_path, nodes=(NODE_DEAD,)))[0])
    assert r["DESIGN-4-LOCKSTEP"]["pass"] is False and r["DESIGN-4-LOCKSTEP"]["measured"] == 1.0
    assert r["X-1"]["pass"] is True  # the run's own criteria alone would not have seen it


def test_killed_node_must_be_declared_dead_in_time(tmp_path):
    # killed at 1.0 s on purpose: dead within (8 + 1) ticks of 0.25 s -> [1.0, 3.25]; 1.25 s is inside
    r = _by_id(evaluate.evaluate_run(_run_dir(tmp_path, nodes=(NODE_DEAD,), kill_fsw_at=1.0))[0])
    assert "DESIGN-4-LOCKSTEP" not in r and r["DESIGN-4-DEAD"]["pass"] is True
    # ... and a node that never died although it was killed fails
    (tmp_path / "b").mkdir()
    r = _by_id(evaluate.evaluate_run(_run_dir(tmp_path / "b", kill_fsw_at=1.0))[0])
    assert r["DESIGN-4-DEAD"]["pass"] is False


def test_silent_fallback_to_inproc_fails(tmp_path):
    # started on socketcan:vcan0 (the VM tier's runs), but the run record says it ran in-process
    r = _by_id(evaluate.evaluate_run(_run_dir(tmp_path, transport="inproc", started_on="socketcan:vcan0"))[0])
    c = r["DESIGN-4-TRANSPORT"]
    assert c["pass"] is False and c["measured"] == "inproc" and c["limit"] == "socketcan:vcan0"
    assert "socketcan:vcan0" in c["description"]


def test_a_simulator_only_run_has_no_node_check(tmp_path):
    r = _by_id(evaluate.evaluate_run(_run_dir(tmp_path, nodes=()))[0])
    assert set(r) == {"X-1", "DESIGN-4-TRANSPORT"}


def test_old_run_folders_without_harness_json_are_judged_on_their_own_criteria(tmp_path):
    d = _run_dir(tmp_path)
    os.remove(os.path.join(d, "harness.json"))
    assert [c["id"] for c in evaluate.evaluate_run(d)[0]] == ["X-1"]


# ----------------------------------------------------------------------------- the VM tier's host-side checks
def _vm_run(tmp_path, name, transport, frames, candump=None):
    d = tmp_path / name
    d.mkdir()
    (d / "run.json").write_text(json.dumps({"transport": transport}))
    (d / "bus.log").write_text("".join(f"({k}.000000) vcan0 {i:03X}#{data}\n" for k, (i, data) in enumerate(frames)))
    if candump is not None:
        (d / "candump.log").write_text("".join(f"(1700000000.{k:06d}) vcan0 {i:03X}#{data}\n"
                                               for k, (i, data) in enumerate(candump)))
    return str(d)


FRAMES = [(0x100, "0102"), (0x012, "00"), (0x101, "FF")]


def _twin(monkeypatch, tmp_path, transport):
    vm_dir = _vm_run(tmp_path, "vm", transport, FRAMES)
    twin = _vm_run(tmp_path, "twin", "inproc", FRAMES)
    monkeypatch.setattr(pil_tests.runmod, "run", lambda ns: None)  # the twin's bus.log is already there
    t = pil_tests.Tally()
    pil_tests._twin_check(t, "twin", vm_dir, twin, "hessi-acquisition", 1.0)
    return t


def test_vm_twin_check_passes_on_a_socketcan_run(monkeypatch, tmp_path):
    assert _twin(monkeypatch, tmp_path, "socketcan:vcan0").failed == []


def test_vm_twin_check_fails_when_the_vm_run_was_in_process(monkeypatch, tmp_path, capsys):
    t = _twin(monkeypatch, tmp_path, "inproc")
    assert t.failed == ["twin"] and "VM run transport inproc" in capsys.readouterr().out


def test_vm_candump_check(tmp_path, capsys):
    fa = pil_tests._frames(_vm_run(tmp_path, "x", "socketcan:vcan0", FRAMES) + "/bus.log")
    good = _vm_run(tmp_path, "good", "socketcan:vcan0", FRAMES, candump=FRAMES)
    bad = _vm_run(tmp_path, "bad", "socketcan:vcan0", FRAMES, candump=[FRAMES[0], (0x101, "FE")])
    none = _vm_run(tmp_path, "none", "socketcan:vcan0", FRAMES)
    t = pil_tests.Tally()
    pil_tests._candump_check(t, "good", good, fa)
    pil_tests._candump_check(t, "bad", bad, fa)
    pil_tests._candump_check(t, "none", none, fa)
    out = capsys.readouterr().out
    assert len(t.passed) == 1 and len(t.failed) == 2
    assert "first difference: sender" in out and "no " + os.path.join(none, "candump.log") in out


def test_same_bus_allows_other_senders_interleaving_but_not_a_senders_reordering():
    # GRO: GND_CMD (0x050) is sent by the simulator's ground side, OBC_CMD_ACK (0x3F0) by the OBC (gro.dbc). On the
    # wire the OBC acknowledges the first command before the second arrives; bus.log has both commands first.
    cmd1, cmd2, ack1, ack2 = (0x050, "0901"), (0x050, "0A01"), (0x3F0, "09"), (0x3F0, "0A")
    logged = [cmd1, cmd2, ack1, ack2]
    assert pil_tests.same_bus([cmd1, ack1, cmd2, ack2], logged, "gro") == (True, "")
    ok, why = pil_tests.same_bus([cmd1, cmd2, ack2, ack1], logged, "gro")    # the OBC's own order changed
    assert not ok and "sender OBC" in why
    ok, why = pil_tests.same_bus([cmd1, cmd2, ack1], logged, "gro")          # a frame missing on the wire
    assert not ok and "sender OBC: 1 vs 2 frames" in why


# ----------------------------------------------------------------------------- recorded findings in the test tier
def _summary(failed_ids, transport="inproc", dead=()):
    crits = [{"id": i, "pass": False} for i in failed_ids] + [{"id": "OK-1", "pass": True}]
    return {"criteria": crits, "pass": not failed_ids, "transport": transport, "dead_nodes": list(dead),
            "sim_seconds": 10.0, "wall_seconds": 1.0}


def test_recorded_finding_passes_only_when_it_fails_exactly_as_recorded():
    known = [("HESSI-3.2-R4", "D-094"), ("HESSI-6.4.2-R1", "D-094")]
    ok, suffix, detail = pil_tests.judge_case(_summary(["HESSI-6.4.2-R1", "HESSI-3.2-R4"]), known)
    assert ok and "recorded finding" in suffix and "D-094" in detail
    assert not pil_tests.judge_case(_summary(["HESSI-3.2-R4"]), known)[0]                      # one now passes
    assert not pil_tests.judge_case(_summary(["HESSI-3.2-R4", "HESSI-6.4.2-R1", "X-9"]), known)[0]  # a new failure
    assert not pil_tests.judge_case(_summary(["HESSI-3.2-R4", "HESSI-3.2-R4", "HESSI-6.4.2-R1"]), known)[0]
    assert not pil_tests.judge_case(_summary(["HESSI-3.2-R4", "HESSI-6.4.2-R1"], dead=["ACS"]), known)[0]


def test_a_scenario_without_a_finding_must_pass_everything():
    assert pil_tests.judge_case(_summary([]), None)[0]
    assert not pil_tests.judge_case(_summary(["X-1"]), None)[0]
    assert pil_tests.judge_case(_summary(["X-1"]), None, require_pass=False)[0]    # determinism runs
    assert not pil_tests.judge_case(_summary([], transport="socketcan:vcan0"), None)[0]


def test_every_recorded_finding_names_its_decision():
    for (scenario, seed), rows in pil_tests.KNOWN_FINDINGS.items():
        assert scenario in pil_tests.INPROC_SCENARIOS and seed in pil_tests.SCENARIO_SEEDS.get(scenario, [1])
        assert rows and all("D-0" in why or "D-1" in why for _, why in rows)
