"""./pil vm: run a command inside the qemu vcan virtual machine (hil/vm/vm.py does the work).

Inside, the tree is read-only and runs/ writable (plus each --rw DIR). An --out DIR (or -o FILE) of the command
outside those is shared read-write automatically when that is safe (e.g. --out /tmp/x, which the guest's own /tmp
would otherwise lose at power-off) and refused before booting, saying where to write, when not (vm.py
output_shares)."""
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
