"""tools/gen_gro_mode_matrix_scenario.py: the committed gro-mode-matrix scenario is the generator's, and its model
covers every Table 5-7 cell (GRO-5.2.4.6-R8, R12)."""
import json
import os
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
sys.path.insert(0, ROOT)
from tools import gen_gro_mode_matrix_scenario as g  # noqa: E402


def test_committed_scenario_matches_generator():
    r = subprocess.run([sys.executable, os.path.join(ROOT, "tools", "gen_gro_mode_matrix_scenario.py"), "--check"],
                       capture_output=True, text=True)
    assert r.returncode == 0, r.stdout + r.stderr


def test_every_cell_once_with_34_allowed():
    with open(g.OUT) as f:
        sc = json.load(f)
    cells = [e for e in sc["criteria"][0]["expect"] if e["what"].startswith("cell ")]
    assert len(cells) == 49
    pairs = {tuple(int(x) for x in e["what"][5:].split(":")[0].split(" -> ")) for e in cells}
    assert pairs == {(a, b) for a in range(1, 8) for b in range(1, 8)}
    ok = [e for e in cells if e["status"] == g.ST["ACCEPTED"]]
    assert len(ok) == 34  # digest F sec 2.5: the ground's 34 allowed pairs
    # the diagonal is refused as R12, the blanks (SM/NPM/NMM/SRPM/SHM -> VCM, VCM -> NPM/NMM/SRPM) as R8
    assert {tuple(int(x) for x in e["what"][5:].split(":")[0].split(" -> ")) for e in cells
            if "R8" in e["req"]} == {(1, 7), (2, 7), (3, 7), (4, 7), (5, 7), (7, 2), (7, 3), (7, 4)}
