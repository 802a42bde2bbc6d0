"""./pil vm: run a command inside the qemu vcan virtual machine (hil/vm/vm.py does the work)."""
import os
import subprocess
import sys

from . import icd

VM_PY = os.path.join(icd.ROOT, "hil", "vm", "vm.py")


def run_in_vm(cmd, rw=(), timeout=1800.0):
    runs = os.path.join(icd.ROOT, "runs")
    os.makedirs(runs, exist_ok=True)
    argv = ["/usr/bin/python3", VM_PY, "--timeout", str(int(timeout)), "--rw", runs]
    for d in rw:
        os.makedirs(d, exist_ok=True)
        argv += ["--rw", os.path.abspath(d)]
    argv += ["--"] + list(cmd)
    return subprocess.run(argv, cwd=icd.ROOT).returncode


if __name__ == "__main__":
    sys.exit(run_in_vm(sys.argv[1:]))
