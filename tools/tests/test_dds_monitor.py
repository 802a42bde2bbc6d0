"""DDS truth and simulation control end to end (issue 4, DESIGN.md sec 6): the C++ demo publisher
(dds/dds_truth_demo, Cyclone C from Debian) against tools/dds_monitor.py (the cyclonedds wheel), over loopback.

Requirements: GRO-3.1.1-R1 (control interaction between the simulator and the user), GRO-3.1.1-R4 (stop and
interrupt at run time), GRO-3.1.1-R5 (commands act at the end of a simulation cycle), GRO-4.1.3-R1 (truth
every step: quaternion, rates, wheel speeds, Sun vector, position and velocity), GRO-2.2.5.5-R1 (each torque
separately).

Expected truth values come from the closed form documented in dds/dds_truth_demo.cpp, recomputed here by a
second method (Rodrigues' axis-angle formula instead of the demo's quaternion rotation matrix).

The demo binary is PIL_DDS_DEMO, default build/dds/dds_truth_demo of this tree; the tests that need it skip
(with the reason) only when it is not built.
"""
import csv
import dataclasses
import math
import os
import re
import subprocess
import sys
import time

import pytest

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
sys.path.insert(0, ROOT)

from tools import dds_monitor  # noqa: E402

DEMO = os.environ.get("PIL_DDS_DEMO", os.path.join(ROOT, "build", "dds", "dds_truth_demo"))
MONITOR = os.path.join(ROOT, "tools", "dds_monitor.py")
IDL = os.path.join(ROOT, "dds", "idl", "sim_truth.idl")

RATE_HZ = 100
DT_US = 10_000
OMEGA = (0.01, -0.02, 0.30)
R_ORBIT = 6978137.0
MU = 3.986004418e14
SUN_I = (1.0, 0.0, 0.0)
FIELD_I = (1e-5, -2e-5, 3e-5)


def domain_for_test(offset):
    """A domain id of 1..100 from the pid: away from domain 0 (live monitors) and from a parallel test run;
    its ports (7400 + 250 d + 10 + 2 i) stay below the ephemeral range (32768+)."""
    return 1 + (os.getpid() + offset) % 100


def need_demo():
    if not (os.path.isfile(DEMO) and os.access(DEMO, os.X_OK)):
        pytest.skip(f"dds_truth_demo not built at {DEMO} (PIL_DDS=OFF, or not built yet; PIL_DDS_DEMO sets the path)")


def need_dds_package():
    assert dds_monitor._DDS_IMPORT_ERROR is None, (
        f"the pinned Python package cyclonedds is not importable here ({dds_monitor._DDS_IMPORT_ERROR}); "
        "run the tests with the project's .venv")


def rodrigues_to_body(v, t):
    """v_B = R_ib(t)^T v_I for the rotation by |omega| t about omega (the body turns by +theta, so an inertial
    vector seen from the body turns by -theta): v cos - (u x v) sin + u (u.v)(1 - cos)."""
    wn = math.sqrt(sum(w * w for w in OMEGA))
    u = [w / wn for w in OMEGA]
    th = wn * t
    c, s = math.cos(th), math.sin(th)
    uxv = (u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0])
    ud = sum(a * b for a, b in zip(u, v))
    return [v[i] * c - uxv[i] * s + u[i] * ud * (1 - c) for i in range(3)]


def expected_row(t):
    wn = math.sqrt(sum(w * w for w in OMEGA))
    e = {"qw": math.cos(wn * t / 2)}
    for a, w in zip("xyz", OMEGA):
        e["q" + a] = math.sin(wn * t / 2) * w / wn
        e["w" + a] = w
    for j in range(4):
        e[f"wheel_{j}"] = 100.0 * (j + 1) + t
    n = math.sqrt(MU / R_ORBIT ** 3)
    e.update(r_x=R_ORBIT * math.cos(n * t), r_y=R_ORBIT * math.sin(n * t), r_z=0.0,
             v_x=-R_ORBIT * n * math.sin(n * t), v_y=R_ORBIT * n * math.cos(n * t), v_z=0.0)
    for name, vec in (("sun_b", rodrigues_to_body(SUN_I, t)), ("b", rodrigues_to_body(FIELD_I, t))):
        for a, x in zip("xyz", vec):
            e[name + a] = x
    for k, kind in enumerate(("tgg", "taero", "tsrp", "tmag", "tthr"), start=1):
        for i, a in enumerate("xyz"):
            e[f"{kind}_{a}"] = (10 * k + i + 1) * 1e-7
    for i, a in enumerate("xyz"):
        e[f"ttot_{a}"] = sum((10 * k + i + 1) * 1e-7 for k in range(1, 6))
    return e


def read_rows(path):
    try:
        with open(path, newline="") as f:
            return list(csv.DictReader(f))
    except FileNotFoundError:
        return []


def wait_rows(path, n, timeout, procs):
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        rows = read_rows(path)
        if len(rows) >= n:
            return rows
        for p in procs:
            assert p.poll() is None, f"{p.args[0]} exited early with {p.returncode}"
        time.sleep(0.02)
    raise AssertionError(f"fewer than {n} truth rows in {path} after {timeout} s")


def test_python_types_mirror_the_idl():
    # GRO-4.1.3-R1, GRO-2.2.5.5-R1: the Python declarations list the IDL members in the same order (the
    # XTypes type information of both sides must agree for the topics to match)
    need_dds_package()
    idl = re.sub(r"//[^\n]*", "", open(IDL).read())
    for name, cls in (("Truth", dds_monitor.Truth), ("SimControl", dds_monitor.SimControl),
                      ("SimStatus", dds_monitor.SimStatus)):
        body = re.search(r"struct\s+%s\s*\{(.*?)\};" % name, idl, re.S).group(1)
        members = [re.sub(r"\[.*", "", decl.split()[-1]) for decl in body.split(";") if decl.strip()]
        assert members == [f.name for f in dataclasses.fields(cls)], name
    for name, cls in (("ControlCommand", dds_monitor.ControlCommand), ("SimState", dds_monitor.SimState)):
        lits = [x.strip() for x in re.search(r"enum\s+%s\s*\{(.*?)\}" % name, idl, re.S).group(1).split(",")]
        assert lits == [m.name for m in cls] and [m.value for m in cls] == list(range(len(lits))), name


def test_help_and_missing_config_are_clear(monkeypatch, capsys):
    with pytest.raises(SystemExit) as e:
        dds_monitor.main(["--help"])
    assert e.value.code == 0
    out = capsys.readouterr().out
    assert "record" in out and "control" in out and "CYCLONEDDS_URI" in out
    monkeypatch.delenv("CYCLONEDDS_URI", raising=False)
    monkeypatch.setattr(dds_monitor, "DEFAULT_CONFIG", "/nonexistent/cyclonedds-loopback.xml")
    with pytest.raises(SystemExit) as e:
        dds_monitor.config_in_use()
    assert "configuration missing" in str(e.value) and "/nonexistent/cyclonedds-loopback.xml" in str(e.value)
    monkeypatch.setenv("CYCLONEDDS_URI", "file:///my/own.xml")
    assert dds_monitor.config_in_use() == "CYCLONEDDS_URI=file:///my/own.xml"  # the user's is kept


def test_loopback_config_pins_127_0_0_1():
    # DESIGN.md sec 6: DDS stays on loopback; the shipped configuration says so (multicast off, unicast peer)
    import xml.etree.ElementTree as ET
    dom = ET.parse(dds_monitor.DEFAULT_CONFIG).getroot().find("Domain")
    ifs = dom.findall("General/Interfaces/NetworkInterface")
    assert [(i.get("address"), i.get("multicast")) for i in ifs] == [("127.0.0.1", "false")]
    assert dom.findtext("General/AllowMulticast").strip() == "false"
    assert dom.findtext("General/DontRoute").strip() == "true"
    assert [p.get("address") for p in dom.findall("Discovery/Peers/Peer")] == ["127.0.0.1"]
    assert dom.findtext("Discovery/ParticipantIndex").strip() == "auto"
    assert int(dom.findtext("Discovery/MaxAutoParticipantIndex")) >= 8


def test_both_sides_use_only_127_0_0_1(tmp_path):
    # DESIGN.md sec 6: the Cyclone trace of each side (C demo, Python tool) selects lo only and every
    # address it sends to or advertises (udp/ADDR:PORT) is 127.0.0.1
    need_demo()
    need_dds_package()
    domain = domain_for_test(50)
    traces = {}
    for name, cmd in (("demo", [DEMO, "--count", "3", "--rate", "100", "--domain", str(domain)]),
                      ("python", [sys.executable, MONITOR, "status", "--timeout", "0.3", "--domain", str(domain)])):
        trace = tmp_path / f"{name}.trace"
        uri = (f"file://{dds_monitor.DEFAULT_CONFIG},<Tracing><Category>config,discovery</Category>"
               f"<OutputFile>{trace}</OutputFile></Tracing>")
        subprocess.run(cmd, env=dict(os.environ, CYCLONEDDS_URI=uri), capture_output=True, timeout=30)
        traces[name] = trace.read_text()
    for name, text in traces.items():
        assert re.search(r"selected interfaces: lo \(", text), name
        used = re.findall(r"udp6?/(\[[^\]]*\]|[0-9.]+):\d+", text)
        assert used and set(used) == {"127.0.0.1"}, (name, sorted(set(used)))


def test_truth_pause_resume_stop_over_loopback(tmp_path, monkeypatch):
    # GRO-3.1.1-R1, GRO-3.1.1-R4, GRO-3.1.1-R5, GRO-4.1.3-R1, GRO-2.2.5.5-R1
    need_demo()
    need_dds_package()
    monkeypatch.delenv("CYCLONEDDS_URI", raising=False)  # both sides fall back to dds/cyclonedds-loopback.xml
    domain = domain_for_test(0)
    sc = f"test{os.getpid()}"[:32]
    env = {k: v for k, v in os.environ.items() if k != "CYCLONEDDS_URI"}
    out_csv = str(tmp_path / "truth.csv")
    demo_out = open(tmp_path / "demo.out", "w+")
    demo = subprocess.Popen([DEMO, "--count", "5000", "--rate", str(RATE_HZ), "--spacecraft", sc,
                             "--domain", str(domain), "--wait-readers", "1", "--wait-timeout", "20"],
                            stdout=demo_out, stderr=subprocess.STDOUT, env=env)
    rec = subprocess.Popen([sys.executable, MONITOR, "record", "--out", out_csv, "--spacecraft", sc,
                            "--domain", str(domain), "--duration", "40", "--until-stopped"],
                           stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, env=env)
    try:
        bus = dds_monitor.Bus(domain)
        wait_rows(out_csv, 40, 20.0, [demo, rec])

        st, t_pause_ack = dds_monitor.send_control(bus, "PAUSE", target=sc, timeout=10.0)
        assert st.state == dds_monitor.SimState.STATE_PAUSED and st.last_control_accepted
        n_at_pause = len(read_rows(out_csv))
        time.sleep(0.6)
        t_resume_sent = time.time()
        st, _ = dds_monitor.send_control(bus, "RESUME", target=sc, timeout=10.0)
        assert st.state == dds_monitor.SimState.STATE_RUNNING
        wait_rows(out_csv, n_at_pause + 30, 20.0, [demo, rec])

        stop = subprocess.run([sys.executable, MONITOR, "control", "STOP", "--target", sc, "--domain", str(domain)],
                              capture_output=True, text=True, env=env, timeout=30)
        assert stop.returncode == 0, stop.stdout + stop.stderr
        assert "accepted" in stop.stdout and "stopped" in stop.stdout
        assert demo.wait(timeout=10) == 0
        rec_out = rec.communicate(timeout=10)[0]
        assert rec.returncode == 0 and "end: stopped" in rec_out, rec_out
    finally:
        for p in (demo, rec):
            if p.poll() is None:
                p.kill()
                p.wait()
    demo_out.seek(0)
    demo_log = demo_out.read()
    assert "ended by STOP" in demo_log, demo_log
    published = int(re.search(r"published (\d+) samples", demo_log).group(1))
    assert published < 5000

    rows = read_rows(out_csv)
    assert all(r["spacecraft"] == sc for r in rows)
    us = [int(r["sim_time_us"]) for r in rows]
    assert all(u % DT_US == 0 for u in us)
    ks = [u // DT_US for u in us]
    # in order, nothing lost once flowing (best effort on loopback), nothing lost at the end (the recorder
    # drains truth written before the final status); a few may go before the reader has matched the writer
    assert all(b - a == 1 for a, b in zip(ks, ks[1:])), "gap or reordering in the received sim times"
    assert ks[0] <= 20 and ks[-1] == published - 1
    for r in rows:
        e = expected_row(int(r["sim_time_us"]) * 1e-6)
        for col, want in e.items():
            got = float(r[col])
            assert math.isclose(got, want, rel_tol=1e-12, abs_tol=1e-12 * max(1.0, abs(want))), \
                f"{col} at {r['sim_time_us']} us: {got} != {want}"

    # PAUSE: no truth written between its acknowledgement and RESUME; simulation time frozen across it
    src = [float(r["source_time_s"]) for r in rows]
    assert not any(t_pause_ack < s < t_resume_sent for s in src)
    i = max(j for j, s in enumerate(src) if s <= t_pause_ack)
    assert src[i + 1] >= t_resume_sent and src[i + 1] - src[i] >= 0.6
    assert ks[i + 1] == ks[i] + 1
    assert len(rows) - (i + 1) >= 30


PIL_GRO = os.environ.get("PIL_GRO", os.path.join(ROOT, "build", "hil", "pil_gro"))


def test_gro_simulator_truth_and_pause_over_dds(tmp_path, monkeypatch):
    # GRO-3.1.1-R1, GRO-3.1.1-R4, GRO-3.1.1-R5, GRO-4.1.3-R1: the GRO simulator itself (pil_gro --dds, paced)
    # publishes truth that tools/dds_monitor.py records; PAUSE stops the simulation (no truth, simulation time
    # frozen) until RESUME; STOP ends the run early and cleanly; the DDS samples equal the run's truth.csv.
    if not (os.path.isfile(PIL_GRO) and os.access(PIL_GRO, os.X_OK)):
        pytest.skip(f"pil_gro not built at {PIL_GRO}")
    need_dds_package()
    monkeypatch.delenv("CYCLONEDDS_URI", raising=False)
    env = {k: v for k, v in os.environ.items() if k != "CYCLONEDDS_URI"}
    domain = domain_for_test(37)
    out_csv = str(tmp_path / "dds_truth.csv")
    run_dir = tmp_path / "run"
    import json
    sc = json.load(open(os.path.join(ROOT, "hil", "scenarios", "gro-sim-orbit.json")))
    sc["truth_period_s"] = 0.128
    sc["dds"] = {"truth_rate_hz": 1.0 / 1.024, "domain": domain}
    scen = tmp_path / "scenario.json"
    scen.write_text(json.dumps(sc))
    rec = subprocess.Popen([sys.executable, MONITOR, "record", "--out", out_csv, "--spacecraft", "gro",
                            "--domain", str(domain), "--duration", "60", "--until-stopped"],
                           stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, env=env)
    sim_log = open(tmp_path / "pil_gro.out", "w+")
    sim = subprocess.Popen([PIL_GRO, "--scenario", str(scen), "--out", str(run_dir), "--speed", "20", "--dds",
                            "--dds-domain", str(domain)], stdout=sim_log, stderr=subprocess.STDOUT, env=env)
    try:
        bus = dds_monitor.Bus(domain)
        wait_rows(out_csv, 5, 30.0, [sim, rec])
        st, t_pause_ack = dds_monitor.send_control(bus, "PAUSE", target="", timeout=10.0)
        assert st.state == dds_monitor.SimState.STATE_PAUSED and st.last_control_accepted
        time.sleep(1.5)
        t_resume_sent = time.time()
        st, _ = dds_monitor.send_control(bus, "RESUME", target="", timeout=10.0)
        assert st.state == dds_monitor.SimState.STATE_RUNNING
        n = len(read_rows(out_csv))
        wait_rows(out_csv, n + 5, 30.0, [sim, rec])
        stop = subprocess.run([sys.executable, MONITOR, "control", "STOP", "--domain", str(domain)],
                              capture_output=True, text=True, env=env, timeout=30)
        assert stop.returncode == 0, stop.stdout + stop.stderr
        assert sim.wait(timeout=30) == 0
        rec.communicate(timeout=20)
    finally:
        for p in (sim, rec):
            if p.poll() is None:
                p.kill()
                p.wait()
    rows = read_rows(out_csv)
    assert len(rows) >= 10
    us = [int(r["sim_time_us"]) for r in rows]
    assert all(b > a for a, b in zip(us, us[1:]))
    src = [float(r["source_time_s"]) for r in rows]
    assert not any(t_pause_ack < s < t_resume_sent for s in src), "truth published while paused"
    run = json.load(open(run_dir / "run.json"))
    assert run["sim_seconds"] < sc["duration_s"] - 100   # STOP ended it early
    # every DDS sample equals the run's own truth row at that simulation time
    truth = {}
    with open(run_dir / "truth.csv") as f:
        for row in csv.DictReader(f):
            truth[round(float(row["t_s"]) * 1e6)] = row
    matched = 0
    for r in rows:
        t = truth.get(int(r["sim_time_us"]))
        if t is None:
            continue
        for col in ("qw", "qx", "qy", "qz", "wx", "wy", "wz"):
            assert math.isclose(float(r[col]), float(t[col]), rel_tol=1e-8, abs_tol=1e-12), (col, r["sim_time_us"])
        matched += 1
    assert matched >= 0.8 * len(rows)
