#!/usr/bin/env python3
"""Writes hil/scenarios/gro-mode-matrix.json: every cell of seed Table 5-7 by ground command over the bus (issue 14
"gro-mode-matrix"; seed Sec 5.2.4.6, GRO-5.2.4.6-R8, R12, R15..R18, R20, GRO-D-R4).

For every FROM mode 1..7 and every TO mode 1..7 (49 cells, in that order) the script brings the OBC to FROM with
legal ground mode commands (directly, or through SM; VCM through TMM), then sends the mode command of TO. Every
command goes out in an even tick, so the MODECON cycle of that tick (every 256 ms, Table 5-5) takes it at once.
An independent model in this file (Table 5-7's ground letters, Table 5-8's X marks and Table 5-6's CMDWHE row,
written out again from the seed's printed tables) predicts:
  - every acknowledgement: ACCEPTED with the requested mode in effect, or NOT_ALLOWED with 0 in effect (no request
    pending, D-122); the 15 refused cells (7 diagonal, 8 blank) are tagged R8 / R12;
  - the modes OBC_TLM_MODE shows, in order, and MODECON's refused counter;
  - the Table 5-8 commands on the bus: the PE level of every entry (OBC_ACT LLT_EN: C.LLTE in TMM/VCM, C.LLTD
    otherwise; PITCH_DIS: C.LLTDP on VCM entry with App. D's B1ON = T), C.FWRWS / C.FWTHR (OBC_ACE_MODE ILATCH),
    the BMC request (0 release for an OBC mode, 1 C.FWSRP, 4 C.FWSH: with RECREQ = 0 the hand-over is in the entry
    cycle), and the frame counts of C.HLTD (OBC_OAT), C.GHR (OBC_HW_CMD) and the entries (OBC_ACT, OBC_ACE_MODE)
    through their sequence counters, C.MGTZ as the OBC_MTA frames with the zero-command marker (MAGCON's own
    frames in NPM share the MTA sequence, D-143);
  - a Table 5-6 flag on the bus: CMDWHE (OBC_TLM_MODE) per entry.
Epoch, orbit, attitude and sensor settings are copied from gro-obc-sensing.json.

    .venv/bin/python tools/gen_gro_mode_matrix_scenario.py [--check]
"""
import json
import os
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, ROOT)
from tools import gen_gro_cmd_test_scenario  # noqa: E402
from tools.pil import icd  # noqa: E402

BASE = os.path.join(ROOT, "hil", "scenarios", "gro-obc-sensing.json")
OUT = os.path.join(ROOT, "hil", "scenarios", "gro-mode-matrix.json")
TICK_S = 0.128
FIRST_TICK = 2   # the boot's MODECON cycle (tick 0) has entered SM
GAP_TICKS = 2    # one command per MODECON cycle
MARGIN_TICKS = 40

# App. D mode commands (D153, D074, D073, D154, D129, D162, D170) and their opcodes (Dnnn -> nnn, gro.dbc GND_CMD)
COMMAND = {1: ("STAND", 153), 2: ("NORPNT", 74), 3: ("NORMAN", 73), 4: ("SUNREF", 154), 5: ("SAFEH", 129),
           6: ("THRMAN", 162), 7: ("VELCON", 170)}
# Seed Table 5-7 (lines 6210-6222), the ground's cells: FROM -> the modes it may go to.
GROUND = {1: {2, 3, 4, 5, 6}, 2: {1, 3, 4, 5, 6}, 3: {1, 2, 4, 5, 6}, 4: {1, 2, 3, 5, 6}, 5: {1, 2, 3, 4, 6},
          6: {1, 2, 3, 4, 5, 7}, 7: {1, 5, 6}}
# Seed Table 5-8 (lines 6312-6324): the modes whose entry issues each command.
T58 = {"LLTD": {1, 2, 3, 4, 5}, "LLTE": {6, 7}, "HLTD": {1, 2, 3, 4, 5, 6}, "RWTZ": {1, 4, 5, 6, 7},
       "MGTZ": {1, 3, 4, 5, 6, 7}, "GHR": {1, 6, 7}, "FWRWS": {1, 2, 3, 4}, "FWTHR": {5, 6, 7}}
CMDWHE = {2, 3}   # Table 5-6: CMDWHE = 1 in NPM and NMM
B1ON = 1          # App. D default (D008 B1ON "(default)")
ST = icd.choices("gro", "OBC_CMD_ACK", "ACK_STATUS")


def merged(xs):
    out = []
    for x in xs:
        if not out or out[-1] != x:
            out.append(x)
    return out


def build():
    with open(BASE) as f:
        base = json.load(f)
    tick, seq, mode = FIRST_TICK, 1, 1
    ground, expect = [], []
    entries = [1]  # the boot's SM entry (tick 0)
    refused = 0

    def send(to, req, what):
        nonlocal tick, seq, mode, refused
        name, op = COMMAND[to]
        t = round(tick * TICK_S, 3)
        ground.append({"t_s": t, "cmd": name, "seq": seq})
        ok = to in GROUND[mode]
        expect.append({"t_s": t, "seq": seq, "opcode": op, "status": ST["ACCEPTED" if ok else "NOT_ALLOWED"],
                       "value_bits": to if ok else 0, "req": ["R20"] if ok else req, "what": what})
        if ok:
            mode = to
            entries.append(to)
        else:
            refused += 1
        seq = (seq + 1) & 0xFF
        tick += GAP_TICKS

    def go(x):
        if mode == x:
            return
        if x in GROUND[mode]:
            send(x, [], f"path: {COMMAND[x][0]}")
            return
        if mode != 1:
            send(1, [], "path: STAND")
        if x == 7:
            send(6, [], "path: THRMAN")
        send(x, [], f"path: {COMMAND[x][0]}")

    for frm in range(1, 8):
        for to in range(1, 8):
            go(frm)
            send(to, ["R12"] if to == frm else ["R8"], f"cell {frm} -> {to}: {COMMAND[to][0]}")
    last = tick
    duration = round((last + MARGIN_TICKS) * TICK_S, 3)
    n = len(expect)
    cells_ok = sum(len(v) for v in GROUND.values())
    llt_en = merged([1 if m in T58["LLTE"] else 0 for m in entries])
    pitch_dis = merged([1 if (m == 7 and B1ON) else 0 for m in entries])
    ilatch = merged([1 if m in T58["FWTHR"] else 0 for m in entries])
    bmc = merged([{4: 1, 5: 4}.get(m, 0) for m in entries])
    cmdwhe = merged([1 if m in CMDWHE else 0 for m in entries])
    count = {k: sum(1 for m in entries if m in T58[k]) for k in T58}

    def final(col, n_frames, what):
        return {"id": "GRO-5.2.4.6-R17", "description": f"{what}: frames sent = Table 5-8's entries ({n_frames}), "
                f"the last {col.split('.')[1]} (mod 256)", "metric": "telemetry_final", "columns": [col],
                "limit": n_frames % 256, "op": "==", "units": "frames"}

    return {
        "name": "gro-mode-matrix",
        "spacecraft": "gro",
        "description": (
            "GRO MODECON mode matrix over the bus (issue 14): every cell of seed Table 5-7 from every mode 1..7 to "
            "every mode 1..7 by App. D ground mode command (49 cells, 34 allowed, 15 refused), each FROM mode "
            "reached by legal commands; the acknowledgements, the modes shown in OBC_TLM_MODE, MODECON's refused "
            "counter, the Table 5-8 commands of every entry on the bus and Table 5-6's CMDWHE are compared with an "
            "independent model of Tables 5-6..5-8. The spacecraft holds its attitude; the OBC node runs (no ACE: "
            "SRPM and SHM only send the hand-over). Generated by tools/gen_gro_mode_matrix_scenario.py."),
        "duration_s": duration,
        "tick_us": 128000,
        "truth_period_s": 1.024,
        "epoch": base["epoch"],
        "orbit": base["orbit"],
        "attitude": base["attitude"],
        "prescribed": [{"type": "hold", "duration_s": duration}],
        "sim": base["sim"],
        "nodes": ["OBC"],
        "faults": [],
        "ground": ground,
        "criteria": [
            {"id": "GRO-5.2.4.6-R8", "description": f"every mode command acknowledged in its tick: ACCEPTED with the "
             f"mode requested where Table 5-7 allows the cell, NOT_ALLOWED with nothing pending otherwise ({n} acks): "
             "missing or different", "metric": "gro_obc_acks_expected", "n_expected": n, "expect": expect,
             "limit": 0, "op": "==", "units": "acks"},
            {"id": "GRO-5.2.4.6-R8", "description": "the 34 allowed cells and the path commands: missing or "
             "different", "metric": "gro_obc_acks_expected", "only": "R20", "limit": 0, "op": "==", "units": "acks"},
            {"id": "GRO-5.2.4.6-R8", "description": "the 8 blank cells refused: missing or different",
             "metric": "gro_obc_acks_expected", "only": "R8", "limit": 0, "op": "==", "units": "acks"},
            {"id": "GRO-5.2.4.6-R12", "description": "the 7 diagonal cells (a request for the current mode) "
             "refused: missing or different", "metric": "gro_obc_acks_expected", "only": "R12", "limit": 0,
             "op": "==", "units": "acks"},
            {"id": "GRO-5.2.4.6-R20", "description": f"the modes OBC_TLM_MODE shows, in order ({len(entries)} "
             "entries, boot included)", "metric": "telemetry_value_sequence", "column": "OBC_TLM_MODE.MODE_ACADMD",
             "limit": merged(entries), "op": "==", "units": ""},
            {"id": "GRO-5.2.4.6-R15", "description": f"refused mode requests counted by MODECON ({refused}: the "
             f"49 - {cells_ok} forbidden cells)", "metric": "telemetry_final",
             "columns": ["OBC_TLM_MODE.MODE_N_REJECTED"], "limit": refused, "op": "==", "units": "count"},
            {"id": "GRO-5.2.4.6-R17", "description": "C.LLTE / C.LLTD of every entry: OBC_ACT LLT_EN in order",
             "metric": "telemetry_value_sequence", "column": "OBC_ACT.LLT_EN", "limit": llt_en, "op": "==",
             "units": ""},
            {"id": "GRO-5.2.4.6-R18", "description": "C.LLTDP on VCM entry (B1ON = T): OBC_ACT PITCH_DIS in order",
             "metric": "telemetry_value_sequence", "column": "OBC_ACT.PITCH_DIS", "limit": pitch_dis, "op": "==",
             "units": ""},
            {"id": "GRO-5.2.4.6-R17", "description": "C.FWRWS / C.FWTHR of every entry: OBC_ACE_MODE ILATCH in order",
             "metric": "telemetry_value_sequence", "column": "OBC_ACE_MODE.ILATCH_REQ", "limit": ilatch, "op": "==",
             "units": ""},
            {"id": "GRO-5.2.4.6-R25", "description": "the BMC request of every entry (0 release, 1 C.FWSRP, 4 C.FWSH) "
             "in order", "metric": "telemetry_value_sequence", "column": "OBC_ACE_MODE.BMC_REQ", "limit": bmc,
             "op": "==", "units": ""},
            {"id": "GRO-5.2.4.6-R16", "description": "Table 5-6 CMDWHE of every entry (OBC_TLM_MODE) in order",
             "metric": "telemetry_value_sequence", "column": "OBC_TLM_MODE.MODE_CMDWHE", "limit": cmdwhe,
             "op": "==", "units": ""},
            final("OBC_ACT.ACT_SEQ", len(entries), "C.LLTD / C.LLTE (OBC_ACT)"),
            final("OBC_OAT.OAT_SEQ", count["HLTD"], "C.HLTD (OBC_OAT)"),
            {"id": "GRO-5.2.4.6-R17", "description": f"C.MGTZ (OBC_MTA): frames with MTA_ZERO_CMD = 1 = Table 5-8's "
             f"entries ({count['MGTZ']}; MAGCON's own frames in NPM carry 0, D-143)", "metric": "telemetry_rows_where",
             "where": {"OBC_MTA.MTA_ZERO_CMD": 1}, "limit": count["MGTZ"], "op": "==", "units": "frames"},
            final("OBC_HW_CMD.HW_SEQ", count["GHR"], "C.GHR (OBC_HW_CMD)"),
            final("OBC_ACE_MODE.MODE_SEQ", count["FWRWS"] + count["FWTHR"], "C.FWRWS / C.FWTHR (OBC_ACE_MODE)"),
            {"id": "GRO-D-R7", "description": "OBC_CMD_ACK frames minus GND_CMD frames sent (one ack per frame)",
             "metric": "gro_obc_ack_count_error", "limit": 0, "op": "==", "units": "frames"},
            {"id": "D-059-TX", "description": "OBC transmit frames dropped", "metric": "run_value",
             "path": "obc.tx_dropped", "limit": 0, "op": "==", "units": ""},
            {"id": "DESIGN-4-RUN", "description": "the run reached its end", "metric": "sim_time", "op": ">=",
             "limit": round(duration - 0.1, 3), "units": "s", "needs_full_run": True},
        ],
    }


def main():
    # the command test scenario's writer and command line (one JSON layout for both files)
    return gen_gro_cmd_test_scenario.generator_main("gen_gro_mode_matrix_scenario", __doc__, OUT, build)


if __name__ == "__main__":
    sys.exit(main())
