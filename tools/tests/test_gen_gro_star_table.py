"""fsw/gro/obc/gen/gro_star_table.[ch] are what tools/gen_gro_star_table.py makes from data/stars/bsc5_v6.csv, and the
table holds exactly the V <= 5.70 stars of the CSV with the right unit vectors and magnitude bands (issue 6, seed
Sec 5.2.3.4 star identification, GRO-5.2.3.4-R22). The C table is parsed here independently of the generator."""
import math
import os
import re
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
CSV = os.path.join(ROOT, "data", "stars", "bsc5_v6.csv")
TABLE_C = os.path.join(ROOT, "fsw", "gro", "obc", "gen", "gro_star_table.c")
TABLE_H = os.path.join(ROOT, "fsw", "gro", "obc", "gen", "gro_star_table.h")
ROW = re.compile(r"\{\{([^,]+), ([^,]+), ([^}]+)\}, (-?\d+), (-?\d+), (\d+)u\},")


def csv_rows():
    out = []
    with open(CSV, encoding="utf-8") as f:
        for ln in f:
            if ln.startswith("#") or ln.startswith("hr,") or not ln.strip():
                continue
            hr, ra, dec, v = ln.strip().split(",")
            out.append((int(hr), float(ra), float(dec), float(v)))
    return out


def table_rows():
    with open(TABLE_C, encoding="utf-8") as f:
        return [(float(m[1]), float(m[2]), float(m[3]), int(m[4]), int(m[5]), int(m[6])) for m in ROW.finditer(f.read())]


def test_committed_table_matches_the_generator():
    r = subprocess.run([sys.executable, os.path.join(ROOT, "tools", "gen_gro_star_table.py"), "--check"],
                       capture_output=True, text=True)
    assert r.returncode == 0, r.stdout + r.stderr


def test_table_is_the_v57_selection_in_csv_order():  # GRO-5.2.3.4-R22 catalogue
    want = [r for r in csv_rows() if r[3] <= 5.70]
    got = table_rows()
    assert len(want) > 3000
    assert [g[5] for g in got] == [w[0] for w in want]
    with open(TABLE_H, encoding="utf-8") as f:
        assert f"#define GRO_STAR_TABLE_N {len(want)}u" in f.read()


def test_unit_vectors_and_bands():  # GRO-5.2.3.4-R22: LSI ECI unit vector, ISL <= IS <= ISU band
    by_hr = {w[0]: w for w in csv_rows()}
    for x, y, z, isl, isu, hr in table_rows():
        assert abs(math.sqrt(x * x + y * y + z * z) - 1.0) < 1e-12
        _, ra, dec, v = by_hr[hr]
        # independent form: Dec from asin(z), RA from atan2(y, x)
        assert abs(math.degrees(math.asin(z)) - dec) < 1e-9
        if abs(dec) < 89.9:
            assert abs(((math.degrees(math.atan2(y, x)) - ra + 180.0) % 360.0) - 180.0) < 1e-8
        assert isu - isl == 100 and abs((isl + isu) / 200.0 - v) < 0.006


def test_sirius_is_first():  # hand value: HR 2491, RA 101.2875 deg, Dec -16.7161 deg, V -1.46
    x, y, z, isl, isu, hr = table_rows()[0]
    assert hr == 2491 and (isl, isu) == (-196, -96)
    cd = math.cos(math.radians(-16.7161))
    assert abs(x - cd * math.cos(math.radians(101.2875))) < 1e-12
    assert abs(y - cd * math.sin(math.radians(101.2875))) < 1e-12
