"""Scenario schemas (hil/scenarios/schema/): every committed scenario validates, in its user-facing and its resolved
form; bad files fail with the key's path, what is wrong, the range and the unit (the table of
tools/tests/data/bad_scenarios/expected.json, written by hand); the C++ runners say the same; the schemas keep their
own rules (a unit on every numeric key, no unknown key anywhere, the criteria metrics of tools/pil/criteria.py)."""
import glob
import json
import os
import re
import subprocess

import pytest

from tools.pil import run as runmod
from tools.pil import scenario_schema as ss

ROOT = ss.ROOT
SCENARIOS = sorted(glob.glob(os.path.join(ROOT, "hil", "scenarios", "*.json")))
BAD_DIR = os.path.join(ROOT, "tools", "tests", "data", "bad_scenarios")
with open(os.path.join(BAD_DIR, "expected.json")) as _f:
    EXPECTED = {k: v for k, v in json.load(_f).items() if not k.startswith("_")}


@pytest.mark.parametrize("path", SCENARIOS, ids=os.path.basename)
def test_every_committed_scenario_validates(path):
    assert ss.problems(ss.load_json_file(path)) == []


@pytest.mark.parametrize("path", SCENARIOS, ids=os.path.basename)
def test_every_resolved_scenario_validates(path):
    """What the runners get: ground commands resolved (HESSI param_id, GRO frames)."""
    sc = runmod.resolve(ss.load_json_file(path))
    assert ss.problems(json.loads(json.dumps(sc))) == []


def test_every_bad_file_is_in_the_table():
    files = sorted(os.path.basename(p) for p in glob.glob(os.path.join(BAD_DIR, "*.json")) if not p.endswith("expected.json"))
    assert files == sorted(EXPECTED)


@pytest.mark.parametrize("name", sorted(EXPECTED))
def test_bad_file_fails_with_path_range_and_unit(name):
    probs = ss.problems(ss.load_json_file(os.path.join(BAD_DIR, name)))
    assert probs, f"{name} validated"
    text = "\n".join(probs)
    for want in EXPECTED[name]:
        assert want in text, f"{name}: {want!r} not in {probs}"


def test_the_issue_examples():
    """A misspelled key, a wrong type, a HESSI orbit at -50 km, an out-of-range value (issue 12)."""
    assert ss.problems({"orbit": {"altitud_km": 600}}) == [
        "unknown key 'altitud_km' in orbit (allowed: altitude_km, arg_lat_deg, earth_angle_deg, inclination_deg, "
        "raan_deg)"]
    assert ss.problems({"duration_s": "600"}) == ['duration_s = "600" must be a number in (0, 10000000] s']
    assert ss.problems({"orbit": {"altitude_km": -50}}) == ["orbit.altitude_km = -50 km is out of range [100, 100000] km"]
    assert ss.problems({"spacecraft": "gro", "orbit": {"inclination_deg": 190.5}}) == [
        "orbit.inclination_deg = 190.5 deg is out of range [0, 180] deg"]
    assert ss.problems({"spacecraft": "gro", "dds": {"truth_rate_hz": 0}}) == [
        "dds.truth_rate_hz = 0 Hz is out of range (0, 1000] Hz"]
    assert ss.problems({"spacecraft": "voyager"}) == ['spacecraft = "voyager" must be one of "gro", "hessi"']
    assert ss.problems([1, 2]) == ["the scenario must be a JSON object"]


def test_run_refuses_a_bad_scenario_before_anything_else(tmp_path):
    p = tmp_path / "hessi-x.json"
    p.write_text(json.dumps({"name": "hessi-x", "orbit": {"altitude_km": -50}}))
    with pytest.raises(SystemExit) as e:
        runmod.load_scenario(str(p))
    assert str(e.value) == "pil: scenario hessi-x.json: orbit.altitude_km = -50 km is out of range [100, 100000] km"
    assert not (tmp_path / "runs").exists()


def test_nan_and_infinity_are_refused(tmp_path):
    p = tmp_path / "hessi-nan.json"
    p.write_text('{"orbit": {"altitude_km": NaN}}')
    with pytest.raises(SystemExit) as e:
        ss.check_file(str(p))
    assert "NaN is not a JSON number" in str(e.value)
    p.write_text('{"duration_s": Infinity}')
    with pytest.raises(SystemExit):
        ss.check_file(str(p))


def test_numbers_are_printed_as_python_repr():
    assert [ss.fmt_number(v) for v in (-50, 1.0, 0.5, 1e-05, 1e16, 123456.75, True)] == \
        ["-50", "1.0", "0.5", "1e-05", "1e+16", "123456.75", "true"]


# ---------------------------------------------------------------------------------------------- the schemas' rules

def _schemas():
    return {os.path.basename(p): ss.load_json_file(p) for p in glob.glob(os.path.join(ss.SCHEMA_DIR, "*.schema.json"))}


def _walk(node, where):
    if isinstance(node, dict):
        yield where, node
        for k, v in node.items():
            yield from _walk(v, f"{where}/{k}")
    elif isinstance(node, list):
        for i, v in enumerate(node):
            yield from _walk(v, f"{where}/{i}")


def _types(s):
    t = s.get("type", [])
    return [t] if isinstance(t, str) else t


def test_every_numeric_key_has_a_unit():
    missing = []
    for name, doc in _schemas().items():
        for where, s in _schema_nodes(name, doc):
            if any(t in ("number", "integer") for t in _types(s)) and "x-unit" not in s:
                missing.append(where)
            if "array" in _types(s) and isinstance(s.get("items"), dict) and \
                    any(t in ("number", "integer") for t in _types(s["items"])) and "x-unit" not in s["items"]:
                missing.append(where + "/items")
    assert missing == []


def _schema_nodes(name, doc):
    """Every (path, subschema) that describes a value: the root, properties, items, definitions."""
    node_re = re.compile(r"/(properties/[^/]+|items(/[0-9]+)?|definitions/[^/]+|additionalProperties)$")
    for where, s in _walk(doc, name):
        if (where == name and "properties" in s) or node_re.search(where):
            yield where, s


def test_no_object_takes_unknown_keys():
    """additionalProperties false on every record; only declared maps (x-map: column or signal -> value) are open."""
    open_objects = []
    for name, doc in _schemas().items():
        for where, s in _schema_nodes(name, doc):
            if "object" in _types(s) or "properties" in s:
                ap = s.get("additionalProperties", True)
                if ap is not False and not (s.get("x-map") and isinstance(ap, dict)):
                    open_objects.append(where)
    assert open_objects == []


def test_criteria_metrics_are_those_of_tools_pil_criteria():
    from tools.pil.criteria import core
    registry = core.METRICS  # the @metric registry (importing the package registers every area module)
    assert registry
    enum = _schemas()["common.schema.json"]["definitions"]["criterion"]["properties"]["metric"]["enum"]
    assert sorted(enum) == sorted(registry)


def test_every_described_key_has_a_description():
    undocumented = []
    for name, doc in _schemas().items():
        for where, s in _walk(doc, name):
            if where.endswith("/properties"):
                for k, v in s.items():
                    if "$ref" not in v and "description" not in v:
                        undocumented.append(f"{where}/{k}")
    assert undocumented == []


# ---------------------------------------------------------------------------------------------- the C++ runners

def _runner(spacecraft):
    exe = os.path.join(ROOT, "build", "hil", f"pil_{spacecraft}")
    return exe if os.path.exists(exe) else None


@pytest.mark.parametrize("name", sorted(EXPECTED))
def test_runner_refuses_the_same_bad_file_with_the_same_words(name, tmp_path):
    path = os.path.join(BAD_DIR, name)
    sc = ss.load_json_file(path)
    spacecraft = sc.get("spacecraft", "hessi")
    exe = _runner(spacecraft)
    if exe is None:
        pytest.skip(f"build/hil/pil_{spacecraft} not built")
    r = subprocess.run([exe, "--scenario", path, "--out", str(tmp_path / "out")], capture_output=True, text=True,
                       timeout=60)
    assert r.returncode == 2, r.stderr
    prefix = f"pil_{spacecraft}: scenario {name}: "
    lines = [ln[len(prefix):] for ln in r.stderr.splitlines() if ln.startswith(prefix)]
    assert lines == ss.problems(sc), r.stderr
    assert not (tmp_path / "out" / "bus.log").exists()
