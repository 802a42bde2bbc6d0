"""fsw/gro/obc/gen/gro_cmd_table.[ch] are what tools/gen_gro_cmd_table.py makes from gro_cmd_dict.tsv, and the TSV
holds exactly the 187 App. D commands of spec digest F sec 5 (parsed here from the digest markdown, the
independent source) plus the project additions A001.. (digest F sec 5.1). GRO-D-R1..R6."""
import os
import re
import subprocess
import sys

import pytest

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
sys.path.insert(0, os.path.join(ROOT, "tools"))
import gen_gro_cmd_table as g  # noqa: E402

DIGEST = os.path.join(os.path.dirname(ROOT), "shared", "spec", "F_sec5.2.4.6-5.2.5_appD.md")
TYPES = {"Byte": "Byte", "L*1": "L1", "I*4": "I4", "R*4": "R4", "R*8": "R8"}
MODES = {"STAND": 1, "NORPNT": 2, "NORMAN": 3, "SUNREF": 4, "SAFEH": 5, "THRMAN": 6, "VELCON": 7, "THRCOM": 8,
         "ORBCON": 9}  # digest F sec 5.1
need_digest = pytest.mark.skipif(not os.path.exists(DIGEST), reason="spec digest F not present next to the checkout")


def digest_rows():
    rows = []
    with open(DIGEST, encoding="utf-8") as f:
        for ln in f:
            c = [x.strip() for x in ln.strip().strip("|").split("|")]
            if len(c) == 9 and re.fullmatch(r"D\d{3}", c[0]):
                rows.append(dict(zip(["id", "mnemonic", "var", "type", "value", "units", "desc", "consumer", "notes"], c)))
    return rows


def split_var(s):
    m = re.fullmatch(r"([A-Z0-9]+)(?:\((\d)\))?", s.strip())
    assert m, s
    return m.group(1), int(m.group(2) or 0)


@pytest.fixture(scope="module")
def tsv():
    return g.read_rows()


def test_committed_tables_match_the_tsv():
    r = subprocess.run([sys.executable, os.path.join(ROOT, "tools", "gen_gro_cmd_table.py"), "--check"],
                       capture_output=True, text=True)
    assert r.returncode == 0, r.stdout + r.stderr


@need_digest
def test_tsv_has_exactly_the_187_appendix_d_commands(tsv):  # GRO-D-R1, GRO-D-R3
    dig = digest_rows()
    assert len(dig) == 187 and [r["id"] for r in dig] == [f"D{i:03d}" for i in range(1, 188)]
    d_rows = [r for r in tsv if r["id"].startswith("D")]
    assert [(r["id"], r["mnemonic"]) for r in d_rows] == [(r["id"], r["mnemonic"]) for r in dig]
    for t, d in zip(d_rows, dig):
        assert t["type"] == TYPES[d["type"]], d["id"]
        prim, _, sec = d["var"].partition(" + ")
        name, elem = split_var(prim)
        if name == "ACADMD":  # GRO-D-R4: mode commands write the ground request
            assert t["var"] == "acadmdg" and int(t["value"]) == MODES[d["mnemonic"]], d["id"]
        else:
            assert (t["var"], int(t["elem"])) == (name.lower(), elem), d["id"]
        if sec:  # GRO-D-R6: the second variable of a "+" row is a side effect with the listed value
            sname, sel = split_var(sec.split("=")[0])
            sval = float(sec.split("=")[1])
            effects = {(f, int(e)): float(v) for f, e, _, v in g.SIDE_RE.findall(t["side_effects"])}
            assert effects[(sname.lower(), sel)] == sval, d["id"]
        v = d["value"]
        rng = re.fullmatch(r"([\d.]+)\.\.([\d.]+)(.*)", v)
        if "(2^n)" in v:  # SAnPER "4..512 (2^n)" = {4, 8, ..., 512} (digest 5.1)
            assert [float(x) for x in t["allowed"].split(",")] == [2.0 ** k for k in range(2, 10)]
        elif rng:  # GRO-D-R5 ranges straight from the digest
            assert t["kind"] == "param" and (float(t["min"]), float(t["max"])) == (float(rng.group(1)), float(rng.group(2)))
        elif t["kind"] == "fixed":
            assert float(t["value"]) == float({"T": 1, "F": 0}.get(v, v)), d["id"]
        else:  # parametric with a listed (boot) value
            assert float(t["default"]) == float(v), d["id"]


@need_digest
def test_default_flags_follow_the_digest(tsv):  # GRO-D-R2
    by_id = {r["id"]: r for r in tsv}
    for d in digest_rows():
        t = by_id[d["id"]]
        if t["kind"] != "fixed":
            continue
        marked = "(default)" in d["desc"]
        if d["mnemonic"] == "NORPNT":  # nominal mode, not a boot value (digest 5.1): boots with no request
            assert t["default"] == ""
        elif marked:
            assert t["default"] == "Y", d["id"]
        else:
            assert t["default"] in ("", "P"), d["id"]


def test_additions_cover_digest_5_1(tsv):
    adds = [r for r in tsv if r["id"].startswith("A")]
    assert [r["id"] for r in adds] == [f"A{i:03d}" for i in range(1, len(adds) + 1)]
    mns = {r["mnemonic"] for r in adds}
    need = {"ENATTER", "ENGYCOMP", "ENGYBAK", "FAILW", "CMDANT", "CMDWHE", "CMDMAG", "CMDBKT", "AERL", "AQTAL",
            "AQTBL", "SBTIMEL", "SYNCTM", "DBCSEL", "DBCPATCH", "SCRESET", "MODE"}
    need |= {f"{n}{j}" for n in ["AECT", "ARCT", "GCCT", "SGCL", "TGCL", "THGCL", "LIMKEY"] for j in range(1, 7)}
    need |= {f"ZWHOFF{i}" for i in range(1, 5)}
    assert need <= mns, need - mns
    assert not mns & {r["mnemonic"] for r in tsv if r["id"].startswith("D")}


def test_generator_rejects_bad_dictionaries(tsv):
    base = [dict(r) for r in tsv]
    dup = base + [dict(base[0], id="A999")]
    with pytest.raises(g.DictError):
        g.model(dup)
    bad = [dict(r) for r in base]
    bad[0]["side_effects"] = "nosuch"
    with pytest.raises(g.DictError):
        g.model(bad)
    bad = [dict(r) for r in base]
    bad[1]["default"] = "Y"  # ATTNO (IAH=0) default clashes with ATTHOLD (IAH=1) default
    with pytest.raises(g.DictError):
        g.model(bad)
    bad = [dict(r) for r in base]
    bad[2]["ctype"] = "i32"  # AZBIAS is R*4
    with pytest.raises(g.DictError):
        g.model(bad)


def test_status_codes_match_the_dbc():  # GRO-D-R7: ack status names in gro.dbc = gro_cmd_status_t
    with open(os.path.join(ROOT, "fsw", "gro", "obc", "cmd", "gro_cmd.h"), encoding="utf-8") as f:
        enum = dict((m.group(1), int(m.group(2))) for m in re.finditer(r"GRO_CMD_ST_([A-Z_]+) = (\d+)", f.read()))
    enum.pop("COUNT")
    with open(os.path.join(ROOT, "fsw", "icd", "gro.dbc"), encoding="utf-8") as f:
        line = next(ln for ln in f if ln.startswith("VAL_ 1008 ACK_STATUS"))
    dbc = {name: int(num) for num, name in re.findall(r'(\d+) "([A-Z_]+)"', line)}
    assert dbc == enum
