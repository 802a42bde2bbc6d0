#!/usr/bin/env python3
"""Generates the flight command table fsw/gro/obc/gen/gro_cmd_table.[ch] from the GRO OBC ground-command
dictionary fsw/gro/obc/cmd/gro_cmd_dict.tsv (issue 5; seed App. D, digest F sec 5 / 5.1, GRO-D-R1..R7), read
by tools/pil/gro_cmd_dict.py (the one reader of the TSV).

The TSV is the single source: one row per App. D command D001-D187 plus the project additions
A001... (digest F sec 5.1 "Variables other sections need"). The generated code holds
  - the opcode enum GRO_CMD_<MNEMONIC> (D0nn -> opcode nn, A0nn -> opcode 200 + nn),
  - gro_cmd_vars_t, one field per dictionary variable (lower-case spec name; arrays sized by the
    largest element used), and GRO_CMD_DEFAULTS, the boot values,
  - GRO_CMD_DESC[], the const descriptor table (field offset, element, wire type, fixed value,
    range, allowed set, side-effect writes) that gro_cmd.c interprets.

    .venv/bin/python tools/gen_gro_cmd_table.py [--check]

--check exits 1 when the committed gro_cmd_table.[ch] differ from what this script would write.
"""
import argparse
import os
import re
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, ROOT)
from tools.pil.gro_cmd_dict import PATH as TSV, DictError, read_rows  # noqa: E402,F401  (DictError: model() raises it)

OBC = os.path.join(ROOT, "fsw", "gro", "obc")
OUT_H = os.path.join(OBC, "gen", "gro_cmd_table.h")
OUT_C = os.path.join(OBC, "gen", "gro_cmd_table.c")
# The generator name the committed tables carry in their banner. Kept as it was when this script was
# tools/gen_gro_cmds.py (issue 12: the tables must stay byte-identical, and fsw/ is not this change's);
# change it together with a regeneration of gro_cmd_table.[ch].
GENERATED_BY = "tools/gen_gro_cmds.py"
WIRE = {"Byte": "GRO_WT_BYTE", "L1": "GRO_WT_L1", "I4": "GRO_WT_I4", "R4": "GRO_WT_R4", "R8": "GRO_WT_R8"}
CTYPE = {"u8": ("uint8_t", "GRO_CT_U8"), "i8": ("int8_t", "GRO_CT_I8"), "bool": ("bool", "GRO_CT_BOOL"),
         "i32": ("int32_t", "GRO_CT_I32"), "f32": ("float", "GRO_CT_F32"), "f64": ("double", "GRO_CT_F64")}
WIRE_CTYPES = {"Byte": {"u8", "i8"}, "L1": {"bool"}, "I4": {"i32"}, "R4": {"f32"}, "R8": {"f64"}}
SIDE_RE = re.compile(r"([a-z_][a-z0-9_]*)\[(\d+)\]:(Byte|L1|I4|R4|R8)=(-?[\d.eE+-]+)")
ADD_BASE = 200
MAX_SIDE = 2


def opcode_of(row_id):
    if re.fullmatch(r"D\d{3}", row_id):
        return int(row_id[1:])
    if re.fullmatch(r"A\d{3}", row_id):
        return ADD_BASE + int(row_id[1:])
    raise DictError(f"bad id {row_id!r}")


def ctype_of_wire(w):
    return {"Byte": "u8", "L1": "bool", "I4": "i32", "R4": "f32", "R8": "f64"}[w]


def model(rows):
    """Checks the dictionary and returns (commands, variables, defaults).
    variables: ordered {field: [ctype, n_elem]}; defaults: {(field, elem): value}."""
    variables, defaults, cmds = {}, {}, []
    seen_mn, seen_op = set(), set()

    def use(field, elem, ct):
        if not re.fullmatch(r"[a-z_][a-z0-9_]*", field):
            raise DictError(f"bad field name {field!r}")
        v = variables.setdefault(field, [ct, 0])
        if v[0] != ct:
            raise DictError(f"field {field}: ctype {ct} != {v[0]}")
        v[1] = max(v[1], elem)

    def set_default(field, elem, val, who):
        k = (field, elem)
        if k in defaults and defaults[k] != val:
            raise DictError(f"{who}: conflicting defaults for {field}[{elem}]: {defaults[k]} vs {val}")
        defaults[k] = val

    for r in rows:
        op = opcode_of(r["id"])
        mn = r["mnemonic"]
        if not re.fullmatch(r"[A-Z][A-Z0-9]*", mn) or mn in seen_mn:
            raise DictError(f"{r['id']}: bad or duplicate mnemonic {mn!r}")
        if op in seen_op:
            raise DictError(f"{r['id']}: duplicate opcode {op}")
        seen_mn.add(mn)
        seen_op.add(op)
        w, ct, kind = r["type"], r["ctype"], r["kind"]
        if w not in WIRE or ct not in CTYPE or ct not in WIRE_CTYPES[w]:
            raise DictError(f"{r['id']}: type {w} / ctype {ct}")
        elem = int(r["elem"])
        use(r["var"], elem, ct)
        cmd = {"op": op, "row": r, "elem": elem, "side": []}
        if kind == "fixed":
            if r["value"] == "" or r["min"] or r["max"] or r["allowed"]:
                raise DictError(f"{r['id']}: fixed command needs a value and no range")
            if r["default"] in ("Y", "P"):
                set_default(r["var"], elem, float(r["value"]), r["id"])
            elif r["default"]:
                raise DictError(f"{r['id']}: fixed default flag must be Y, P or empty")
        elif kind == "param":
            if r["value"]:
                raise DictError(f"{r['id']}: param command has a fixed value")
            if r["allowed"]:
                cmd["allowed"] = [float(x) for x in r["allowed"].split(",")]
            elif r["min"] == "" or r["max"] == "":
                raise DictError(f"{r['id']}: param command needs min/max or an allowed set")
            elif float(r["min"]) > float(r["max"]):
                raise DictError(f"{r['id']}: min > max")
            if r["default"]:
                set_default(r["var"], elem, float(r["default"]), r["id"])
        else:
            raise DictError(f"{r['id']}: kind {kind!r}")
        for s in filter(None, r["side_effects"].split(";")):
            m = SIDE_RE.fullmatch(s)
            if not m:
                raise DictError(f"{r['id']}: bad side effect {s!r}")
            f, e, sw, sv = m.group(1), int(m.group(2)), m.group(3), float(m.group(4))
            use(f, e, ctype_of_wire(sw) if f not in variables else variables[f][0])
            cmd["side"].append((f, e, sv))
        if len(cmd["side"]) > MAX_SIDE:
            raise DictError(f"{r['id']}: more than {MAX_SIDE} side effects")
        cmds.append(cmd)
    return cmds, variables, defaults


def _num(x):
    s = repr(float(x))
    return s if ("e" in s or "." in s or "inf" in s) else s + ".0"


def _lit(ct, x):
    if ct == "bool":
        return "true" if x != 0 else "false"
    if ct == "f32":
        return _num(x) + "f"
    if ct == "f64":
        return _num(x)
    if ct == "u8":
        return f"{int(x)}u"
    return str(int(x))


def _off(variables, field, elem):
    ctn = CTYPE[variables[field][0]][0]
    if variables[field][1] == 0:
        return f"(uint16_t)offsetof(gro_cmd_vars_t, {field})"
    return f"(uint16_t)(offsetof(gro_cmd_vars_t, {field}) + {elem - 1}u * sizeof({ctn}))"


HEADER_TYPES = """\
/* Wire type of CMD_VALUE (= CMD_TYPE byte of GND_CMD). GRO_WT_R8 is sent as two frames: CMD_TYPE
 * GRO_WT_R8_HI (upper 32 bits of the IEEE-754 double) then GRO_WT_R8_LO (lower 32 bits, CMD_SEQ + 1). */
typedef enum {
    GRO_WT_BYTE = 1,
    GRO_WT_L1 = 2,
    GRO_WT_I4 = 3,
    GRO_WT_R4 = 4,
    GRO_WT_R8 = 5,
    GRO_WT_R8_HI = 5,
    GRO_WT_R8_LO = 6
} gro_cmd_wire_t;

/* Storage type of a gro_cmd_vars_t element. */
typedef enum {
    GRO_CT_U8 = 1,
    GRO_CT_I8 = 2,
    GRO_CT_BOOL = 3,
    GRO_CT_I32 = 4,
    GRO_CT_F32 = 5,
    GRO_CT_F64 = 6
} gro_cmd_ctype_t;

/* One extra write of a multi-variable command (GRO-D-R6): element at `offset` := `value`. */
typedef struct {
    uint16_t offset;
    uint8_t ctype;
    double value;
} gro_cmd_write_t;

/* One dictionary row. mnemonic == NULL marks an unused opcode. */
typedef struct {
    const char *mnemonic;   /* App. D mnemonic (GRO_CMD_<mnemonic>) */
    const char *dict_id;    /* "D001".."D187" (digest F sec 5) or "A001".. (project additions) */
    uint8_t wire;           /* gro_cmd_wire_t: the CMD_TYPE the frame must carry (GRO-D-R3) */
    uint8_t is_param;       /* 0: sets `fixed`, CMD_VALUE must be 0; 1: sets the uplinked value */
    uint8_t ctype;          /* gro_cmd_ctype_t of the primary element */
    uint8_t elem;           /* 1-based element of an array variable; 0 = scalar */
    uint16_t offset;        /* byte offset of the primary element in gro_cmd_vars_t */
    double fixed;           /* value of a fixed command */
    double min;             /* inclusive range of a parametric command (GRO-D-R5) */
    double max;
    uint8_t n_allowed;      /* > 0: the value must be one of allowed[0..n_allowed-1] */
    const double *allowed;
    uint8_t n_side;         /* extra writes, applied together with the primary (GRO-D-R6) */
    gro_cmd_write_t side[GRO_CMD_MAX_SIDE];
} gro_cmd_desc_t;
"""


def render(rows):
    cmds, variables, defaults = model(rows)
    size = max(c["op"] for c in cmds) + 1
    n_d = sum(1 for c in cmds if c["row"]["id"].startswith("D"))
    n_a = len(cmds) - n_d
    h = []
    h.append("/*\n * gro_cmd_table.h - GRO OBC ground-command dictionary: opcodes, command variables, descriptors.\n"
             f" * GENERATED by {GENERATED_BY} from gro_cmd_dict.tsv - do not edit; edit the TSV and re-run.\n"
             " * Seed App. D (digest F sec 5, D001-D187) + project additions (digest F sec 5.1).\n"
             " * Requirements: GRO-D-R1 (every App. D command), GRO-D-R2 (defaults), GRO-D-R3 (types),\n"
             " * GRO-D-R4 (mode commands -> acadmdg), GRO-D-R5 (ranges), GRO-D-R6 (multi-variable writes).\n"
             " * Name clashes (digest F sec 5.1): opcodes are GRO_CMD_<MNEMONIC>, variables are lower-case fields,\n"
             " * so GRO_CMD_FSSON (sets ifsf = F) and the field fsson (set by FSSEN/FSSDIS) do not collide; likewise\n"
             " * GRO_CMD_B1ON/B2ON/HGAON/OATEN and b1on/b2on/hgaon/oaten.\n */\n")
    h.append("#ifndef GRO_CMD_TABLE_H\n#define GRO_CMD_TABLE_H\n\n#include <stdbool.h>\n#include <stdint.h>\n\n"
             "#ifdef __cplusplus\nextern \"C\" {\n#endif\n\n")
    h.append(f"#define GRO_CMD_TABLE_SIZE {size}u /* opcodes 0..{size - 1}; 0 and 188..{ADD_BASE} unused */\n")
    h.append(f"#define GRO_CMD_N_APPD {n_d}u    /* App. D rows D001-D{n_d:03d} = opcodes 1..{n_d} */\n")
    h.append(f"#define GRO_CMD_N_ADD {n_a}u     /* project additions A001.. = opcodes {ADD_BASE + 1}.. */\n")
    h.append(f"#define GRO_CMD_ADD_BASE {ADD_BASE}u\n#define GRO_CMD_MAX_SIDE {MAX_SIDE}u\n\n")
    h.append(HEADER_TYPES + "\n")
    h.append("/* Opcodes (CMD_OPCODE of GND_CMD). */\ntypedef enum {\n    GRO_CMD_NONE = 0,\n")
    for c in cmds:
        r = c["row"]
        h.append(f"    GRO_CMD_{r['mnemonic']} = {c['op']}, /* {r['id']} */\n")
    h.append("    GRO_CMD_OPCODE_END = %d\n} gro_cmd_opcode_t;\n\n" % size)
    h.append("/* Every variable the dictionary names (one per field; arrays are 0-based, element e of the spec\n"
             " * is [e - 1]). Boot values in GRO_CMD_DEFAULTS. */\ntypedef struct {\n")
    for f, (ct, n) in variables.items():
        users = [c["row"]["mnemonic"] for c in cmds if c["row"]["var"] == f or any(s[0] == f for s in c["side"])]
        dim = f"[{n}]" if n else ""
        h.append(f"    {CTYPE[ct][0]} {f}{dim}; /* {', '.join(users)} */\n")
    h.append("} gro_cmd_vars_t;\n\n")
    h.append("/* Boot (FSW-init) values: App. D \"(default)\" entries, parametric defaults, project decisions. */\n"
             "extern const gro_cmd_vars_t GRO_CMD_DEFAULTS;\n\n"
             "/* Descriptor table indexed by opcode; unused opcodes have mnemonic NULL. */\n"
             "extern const gro_cmd_desc_t GRO_CMD_DESC[GRO_CMD_TABLE_SIZE];\n\n"
             "#ifdef __cplusplus\n}\n#endif\n\n#endif /* GRO_CMD_TABLE_H */\n")

    c_ = []
    c_.append("/*\n * gro_cmd_table.c - GRO OBC ground-command dictionary tables.\n"
              f" * GENERATED by {GENERATED_BY} from gro_cmd_dict.tsv - do not edit; edit the TSV and re-run.\n"
              " * Requirements: GRO-D-R1, GRO-D-R2, GRO-D-R3, GRO-D-R4, GRO-D-R5, GRO-D-R6.\n */\n")
    c_.append('#include "gro_cmd_table.h"\n\n#include <stddef.h>\n\n')
    sets = {}
    for c in cmds:
        if "allowed" in c:
            key = tuple(c["allowed"])
            if key not in sets:
                sets[key] = f"GRO_CMD_ALLOWED_{len(sets)}"
                c_.append(f"static const double {sets[key]}[{len(key)}] = {{ {', '.join(_num(x) for x in key)} }};\n")
    c_.append("\n/* GRO-D-R2 */\nconst gro_cmd_vars_t GRO_CMD_DEFAULTS = {\n")
    for f, (ct, n) in variables.items():
        if n == 0:
            if (f, 0) in defaults:
                c_.append(f"    .{f} = {_lit(ct, defaults[(f, 0)])},\n")
        else:
            vals = [defaults.get((f, e)) for e in range(1, n + 1)]
            if any(v is not None for v in vals):
                c_.append(f"    .{f} = {{ {', '.join(_lit(ct, v or 0.0) for v in vals)} }},\n")
    c_.append("};\n\n/* GRO-D-R1, GRO-D-R3..R6 */\nconst gro_cmd_desc_t GRO_CMD_DESC[GRO_CMD_TABLE_SIZE] = {\n")
    for c in cmds:
        r = c["row"]
        ct = variables[r["var"]][0]
        fixed = float(r["value"]) if r["kind"] == "fixed" else 0.0
        lo = float(r["min"]) if r["min"] else 0.0
        hi = float(r["max"]) if r["max"] else 0.0
        if "allowed" in c:
            al = f"{len(c['allowed'])}u, {sets[tuple(c['allowed'])]}"
        else:
            al = "0u, NULL"
        side = []
        for f, e, v in c["side"]:
            side.append(f"{{ {_off(variables, f, e)}, (uint8_t){CTYPE[variables[f][0]][1]}, {_num(v)} }}")
        while len(side) < MAX_SIDE:
            side.append("{ 0u, 0u, 0.0 }")
        c_.append(f"    [GRO_CMD_{r['mnemonic']}] = {{ \"{r['mnemonic']}\", \"{r['id']}\", (uint8_t){WIRE[r['type']]}, "
                  f"{1 if r['kind'] == 'param' else 0}u, (uint8_t){CTYPE[ct][1]}, {c['elem']}u,\n"
                  f"        {_off(variables, r['var'], c['elem'])}, {_num(fixed)}, {_num(lo)}, {_num(hi)}, {al},\n"
                  f"        {len(c['side'])}u, {{ {', '.join(side)} }} }},\n")
    c_.append("};\n")
    return "".join(h), "".join(c_)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--check", action="store_true", help="compare with the committed files instead of writing")
    a = ap.parse_args()
    try:
        h, c = render(read_rows())
    except DictError as e:
        print(f"gen_gro_cmd_table: {TSV}: {e}", file=sys.stderr)
        return 2
    if a.check:
        bad = []
        for path, text in [(OUT_H, h), (OUT_C, c)]:
            if not os.path.exists(path) or open(path, encoding="utf-8").read() != text:
                bad.append(os.path.basename(path))
        print("gen_gro_cmd_table: " + ("DRIFT in " + ", ".join(bad) if bad else "gro_cmd_table.[ch] match the TSV"))
        return 1 if bad else 0
    for path, text in [(OUT_H, h), (OUT_C, c)]:
        with open(path, "w", encoding="utf-8") as f:
            f.write(text)
    print(f"gen_gro_cmd_table: wrote {OUT_H} and {OUT_C}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
