"""The bus ICD as the ground tools see it: cantools on fsw/icd/<spacecraft>.dbc, python-can for logs."""
import csv
import math
import os
from array import array

import can
import cantools

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
DBC = {"hessi": os.path.join(ROOT, "fsw", "icd", "hessi.dbc"), "gro": os.path.join(ROOT, "fsw", "icd", "gro.dbc")}

# Frames that are lockstep bookkeeping, not telemetry (kept in bus.log, left out of telemetry.csv).
LOCKSTEP = {"STEP", "PING", "HELLO_ACS", "DONE_ACS", "HELLO_OBC", "HELLO_ACE", "DONE_OBC", "DONE_ACE"}

_cache = {}


def load(spacecraft="hessi"):
    if spacecraft not in _cache:
        _cache[spacecraft] = cantools.database.load_file(DBC[spacecraft])
    return _cache[spacecraft]


def message(spacecraft, name):
    """Message `name` of fsw/icd/<spacecraft>.dbc (cantools Message: frame_id, length, comment, signals)."""
    return load(spacecraft).get_message_by_name(name)


def signal(spacecraft, message_name, name):
    """Signal `name` of `message_name` (cantools Signal: scale, offset, length, is_signed, minimum, maximum,
    unit, choices), e.g. signal("gro", "FHST1", "FHST1_H").scale, the tracker LSB in rad."""
    return message(spacecraft, message_name).get_signal_by_name(name)


def modulus(sig):
    """Counts of a wrapping register: 2^bits (an accumulating counter such as IRU_CH1 or TACH1_COUNT)."""
    return 1 << sig.length


def count_limit(sig):
    """The register value (counts) of the signal's stated maximum, maximum / scale; raises when the DBC's range
    is not a whole number of counts (then the range and the scale disagree)."""
    n = sig.maximum / sig.scale
    if abs(n - round(n)) > 1e-6:
        raise ValueError(f"{sig.name}: maximum {sig.maximum} is {n} counts of {sig.scale}, not a whole number")
    return int(round(n))


def choices(spacecraft, message_name, name):
    """The value table (VAL_) of a signal as {name: code}, e.g. ACK_STATUS of OBC_CMD_ACK."""
    return {str(v): int(k) for k, v in signal(spacecraft, message_name, name).choices.items()}


def comment_match(spacecraft, message_name, pattern):
    """re.search(pattern) in the DBC comment of `message_name`: the facts the ICD states in words (a counter's
    counts per revolution, a register's LSB per range, an epoch). Raises KeyError naming both when absent, so a
    reworded comment fails loudly instead of silently changing a constant."""
    import re
    text = message(spacecraft, message_name).comment or ""
    m = re.search(pattern, text)
    if m is None:
        raise KeyError(f"{spacecraft}.dbc {message_name} comment does not state /{pattern}/: {text!r}")
    return m


def tick_s(spacecraft):
    """The lockstep tick the ICD states in the STEP comment ("tick k (128 ms)"), in s."""
    return float(comment_match(spacecraft, "STEP", r"tick k \((\d+) ms\)").group(1)) / 1000.0


def gro_sclk_epoch_jd():
    """Julian date of the GRO spacecraft clock's zero, from the SCLK comment of gro.dbc ("seconds since
    1957-09-01 0h", the TCON20 epoch): 2436082.5."""
    import datetime
    m = comment_match("gro", "SCLK", r"seconds since (\d{4})-(\d{2})-(\d{2}) 0h")
    t = datetime.datetime(int(m.group(1)), int(m.group(2)), int(m.group(3)))
    return 2451545.0 + (t - datetime.datetime(2000, 1, 1, 12, 0, 0)).total_seconds() / 86400.0


def command_ids(db):
    """Ground-command names -> PARAM_ID (from the PARAM_SET value table; {} on a bus without one)."""
    try:
        sig = db.get_message_by_name("PARAM_SET").get_signal_by_name("PARAM_ID")
    except KeyError:
        return {}
    return {str(name): int(value) for value, name in sig.choices.items()}


def command_names(db):
    return {v: k for k, v in command_ids(db).items()}


def resolve_command(db, name):
    ids = command_ids(db)
    key = name.upper()
    if key not in ids:
        close = [n for n in ids if key in n or n in key][:5]
        hint = f" (did you mean {', '.join(close)}?)" if close else ""
        raise SystemExit(f"pil: unknown ground command '{name}'{hint}; see ./pil cmd --list")
    return ids[key]


def read_log(path):
    """Yield python-can Messages from a candump -l log (python-can's own reader)."""
    with can.LogReader(path) as reader:
        for msg in reader:
            yield msg


def telemetry_columns(db, include_sensors=True):
    """The telemetry.csv columns, known in advance from the DBC (so the CSV can be streamed)."""
    names = command_names(db)
    cols = ["t_s"]
    for m in db.messages:
        if m.name in LOCKSTEP or (not include_sensors and m.senders == ["SIM"]):
            continue
        if m.name == "TLM_PARAM":
            cols += ["P." + names[i] for i in sorted(names) if i < 200]
        elif m.name == "CMD_ACK":
            cols += ["ACK.ID", "ACK.NAME", "ACK.SEQ", "ACK.STATUS", "ACK.VALUE"]
        elif m.name == "PARAM_SET":
            cols += ["CMD.ID", "CMD.NAME", "CMD.SEQ", "CMD.VALUE", "CMD.FLAGS"]
        else:
            cols += [f"{m.name}.{sg.name}" for sg in m.signals]
    return cols


def iter_log_frames(path):
    """(timestamp s, can id, data bytes) of every frame of a candump -l log, parsed directly (the
    format is fixed: "(sec.usec) iface ID#HEX"); lines that are not frames are skipped. ~20x faster
    than python-can's reader, which read_log() keeps for everything else."""
    fromhex = bytes.fromhex
    with open(path) as f:
        for line in f:
            if not line.startswith("("):
                continue
            try:
                close = line.index(")")
                rest = line[close + 1:].split()
                cid, _, hexdata = rest[1].partition("#")
                yield float(line[1:close]), int(cid, 16), fromhex(hexdata)
            except (ValueError, IndexError):
                continue


def _frame_decoder(m):
    """A decoder for message `m` equivalent to m.decode(data, decode_choices=False, scaling=True) for
    little-endian signals (every signal of our DBCs): (name, shift, mask, sign bit, scale, offset,
    is_float, as_int) per signal; None when a signal is big-endian or multiplexed (cantools is used)."""
    import struct
    sigs = []
    for sg in m.signals:
        if sg.byte_order != "little_endian" or sg.multiplexer_ids or sg.is_multiplexer:
            return None
        scale, offset = sg.conversion.scale, sg.conversion.offset
        as_int = isinstance(scale, int) and isinstance(offset, int)
        sigs.append((sg.name, sg.start, (1 << sg.length) - 1, (1 << (sg.length - 1)) if sg.is_signed else 0,
                     scale, offset, sg.is_float, as_int, sg.length))
    unpack_f = struct.Struct("<f").unpack
    unpack_d = struct.Struct("<d").unpack
    length = m.length

    def decode(data):
        if len(data) < length:
            raise ValueError("short frame")
        word = int.from_bytes(data, "little")
        out = {}
        for name, shift, mask, sign, scale, offset, is_float, as_int, nbits in sigs:
            raw = (word >> shift) & mask
            if is_float:
                v = (unpack_f(raw.to_bytes(4, "little")) if nbits == 32 else unpack_d(raw.to_bytes(8, "little")))[0]
                out[name] = v * scale + offset
                continue
            if sign and raw & sign:
                raw -= mask + 1
            out[name] = raw * scale + offset if not (as_int and scale == 1 and offset == 0) else raw
        return out

    return decode


def decode_log(path, out_csv, spacecraft="hessi", include_sensors=True):
    """bus.log -> telemetry.csv: one row per simulation time stamp (two when a frame repeats within
    one stamp, e.g. two acknowledgements), one column per signal (MESSAGE.SIGNAL, engineering units).
    The TLM_PARAM and CMD_ACK multiplexed values are spread into P.<NAME> and ACK.* columns.
    Rows are streamed to the file, so memory does not grow with the log. Returns (rows, columns)."""
    db = load(spacecraft)
    names = command_names(db)
    by_id = {}
    for m in db.messages:
        if m.name in LOCKSTEP or (not include_sensors and m.senders == ["SIM"]):
            continue
        fast = _frame_decoder(m)
        by_id[m.frame_id] = (m, fast or (lambda data, m=m: m.decode(data, decode_choices=False, scaling=True)))
    columns = telemetry_columns(db, include_sensors)
    colset = set(columns)
    col_index = {c: i for i, c in enumerate(columns)}
    nrows = 0
    with open(out_csv, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(columns)

        def emit(row):
            cells = [""] * len(columns)
            for k, v in row.items():
                cells[col_index[k]] = f"{v:.9g}" if isinstance(v, float) else v
            w.writerow(cells)

        cur = None
        cur_t = None
        for ts, cid, data in iter_log_frames(path):
            entry = by_id.get(cid)
            if entry is None:
                continue
            m, dec = entry
            try:
                vals = dec(data)
            except Exception:  # a malformed frame is visible in bus.log; telemetry skips it
                continue
            t = round(ts, 6)
            if t != cur_t:
                if cur is not None:
                    emit(cur)
                    nrows += 1
                cur = {"t_s": t}
                cur_t = t
            if m.name == "TLM_PARAM":
                items = {"P." + names.get(int(vals["TLM_PARAM_ID"]), str(int(vals["TLM_PARAM_ID"]))):
                         vals["TLM_PARAM_VALUE"]}
            elif m.name == "CMD_ACK":
                nm = names.get(int(vals["ACK_PARAM_ID"]), str(int(vals["ACK_PARAM_ID"])))
                items = {"ACK.ID": int(vals["ACK_PARAM_ID"]), "ACK.NAME": nm, "ACK.SEQ": int(vals["ACK_SEQ"]),
                         "ACK.STATUS": int(vals["ACK_STATUS"]), "ACK.VALUE": vals["ACK_VALUE"]}
            elif m.name == "PARAM_SET":
                nm = names.get(int(vals["PARAM_ID"]), str(int(vals["PARAM_ID"])))
                items = {"CMD.ID": int(vals["PARAM_ID"]), "CMD.NAME": nm, "CMD.SEQ": int(vals["CMD_SEQ"]),
                         "CMD.VALUE": vals["PARAM_VALUE"], "CMD.FLAGS": int(vals["CMD_FLAGS"])}
            else:
                items = {f"{m.name}.{k}": v for k, v in vals.items()}
            if any(k in cur for k in items):
                emit(cur)  # a second frame of the same kind at this time stamp: new row, no loss
                nrows += 1
                cur = {"t_s": t}
            cur.update((k, v) for k, v in items.items() if k in colset)
        if cur is not None:
            emit(cur)
            nrows += 1
    return nrows, columns


def read_csv_columns(path):
    """CSV -> dict of column name -> numpy float array (NaN where empty or not numeric). Columns
    that are empty throughout are left out (telemetry.csv has one per DBC signal, sent or not)."""
    import numpy as np
    with open(path, newline="") as f:
        r = csv.reader(f)
        header = next(r)
        cols = [array("d") for _ in header]
        nan = math.nan
        for row in r:
            for c, v in zip(cols, row):
                if v == "":
                    c.append(nan)
                else:
                    try:
                        c.append(float(v))
                    except ValueError:
                        c.append(nan)
    out = {}
    for h, c in zip(header, cols):
        a = np.frombuffer(c, dtype=float) if len(c) else np.zeros(0)
        if h == "t_s" or not np.all(np.isnan(a)):
            out[h] = a
    return out
