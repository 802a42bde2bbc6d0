"""./pil vm: an --out (or -o) of the command run inside that the guest would lose (its /tmp is a tmpfs gone at
power-off; only --rw folders are writable) is shared read-write automatically or refused before booting, saying where
to write (hil/vm/vm.py output_shares). No VM is started here."""
import importlib.util
import os

import pytest

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
_spec = importlib.util.spec_from_file_location("pil_vm", os.path.join(ROOT, "hil", "vm", "vm.py"))
vm = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(vm)

REPO = os.path.realpath(ROOT)
RUNS = os.path.join(REPO, "runs")
TMP = os.path.realpath("/tmp")


def shares(*cmd, cwd=REPO, rw=(RUNS,)):
    return vm.output_shares(list(cmd), cwd, list(rw), repo=REPO)


def refused(*cmd, cwd=REPO, rw=(RUNS,)):
    with pytest.raises(vm.UsageError) as e:
        shares(*cmd, cwd=cwd, rw=rw)
    msg = str(e.value)
    assert RUNS in msg and "--rw" in msg  # says where to write
    return msg


def test_the_readme_example_is_shared():
    assert shares("./pil", "run", "hessi-acquisition", "--bus", "socketcan:vcan0", "--out", "/tmp/x") == [f"{TMP}/x"]


def test_equals_form_and_relative_paths():
    assert shares("./pil", "run", "s", "--out=/tmp/a/b") == [f"{TMP}/a/b"]
    assert shares("./pil", "run", "s", "--out", "out1", cwd=f"{TMP}/work") == [f"{TMP}/work/out1"]


def test_outputs_already_shared_need_nothing():
    assert shares("./pil", "run", "s", "--out", "runs/x") == []
    assert shares("./pil", "run", "s", "--out", f"{RUNS}/a/b") == []
    assert shares("./pil", "run", "s", "--out", "/tmp/mine/run1", rw=(RUNS, "/tmp/mine")) == []
    assert shares("./pil", "run", "s") == []
    assert shares("./pil", "run", "s", "--out") == []  # no value: the command itself complains


def test_file_outputs_share_their_folder():
    assert shares("./pil", "decode", "runs/r/bus.log", "-o", "/tmp/d/tlm.csv") == [f"{TMP}/d"]
    assert shares("python3", "tools/dds_monitor.py", "record", "--out", "/tmp/e/truth.csv") == [f"{TMP}/e"]
    assert shares("./pil", "decode", "x", "--output=/tmp/f/t.csv") == [f"{TMP}/f"]


def test_two_outputs_in_one_folder_share_it_once():
    assert shares("sh", "-c", "x", "--out", "/tmp/g", "-o", "/tmp/g/sub/a.csv") == [f"{TMP}/g"]


def test_guest_tmpfs_itself_is_refused():
    assert "lost at power-off" in refused("./pil", "run", "s", "--out", "/tmp")
    assert "/tmp/pil-out" in refused("./pil", "decode", "x", "-o", "/tmp/tlm.csv")
    refused("./pil", "run", "s", "--out", "/run")


def test_guest_own_file_systems_are_refused():
    assert "guest's own /proc" in refused("./pil", "run", "s", "--out", "/proc/x")
    refused("./pil", "run", "s", "--out", "/dev/shm/x")


def test_source_tree_stays_read_only():
    assert "read-only" in refused("./pil", "run", "s", "--out", "build/x")
    assert "read-only" in refused("./pil", "run", "s", "--out", "fsw")
    refused("./pil", "run", "s", "--out", ".")                   # the repo itself
    refused("./pil", "run", "s", "--out", os.path.dirname(REPO))  # a folder holding it


def test_system_and_top_level_folders_are_refused():
    refused("./pil", "run", "s", "--out", "/")
    refused("./pil", "run", "s", "--out", "/usr/local/x")
    refused("./pil", "run", "s", "--out", "/etc/pil")
    refused("./pil", "run", "s", "--out", "/home")


def test_refusal_comes_before_booting(capsys):
    """vm.py exits 2 (usage) at once: no kernel fetch, no qemu."""
    assert vm.main(["--", "./pil", "run", "s", "--out", "/tmp"]) == vm.EXIT_USAGE
    assert "usage error" in capsys.readouterr().err
