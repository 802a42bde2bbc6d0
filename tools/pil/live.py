"""Live-bus tools: ./pil monitor and ./pil cmd (python-can on SocketCAN, cantools for the DBC)."""
import math
import os
import sys
import time

import can

from . import icd

ACK_NAMES = {0: "ACCEPTED", 1: "UNKNOWN_ID", 2: "OUT_OF_RANGE", 3: "NOT_INTEGER", 4: "NOT_FINITE",
             5: "INCONSISTENT", 6: "BAD_LENGTH", 7: "NOT_ALLOWED", 8: "COUNT_MISMATCH", 9: "STAGED"}

DEFAULT_SIGNALS = ["TLM_A.MODE", "TLM_A.SPIN_RATE_EST", "TLM_MAG.MAGX", "TLM_MAG.MAGY", "TLM_MAG.MAGZ",
                   "TLM_DIPOLE.MX", "TLM_DIPOLE.MY", "TLM_DIPOLE.MZ", "TLM_STATUS.FSW_TICK",
                   "TLM_ERR2.CMD_ACCEPTED", "TLM_ERR2.CMD_REJECTED"]


def _ifname(bus):
    if bus is None:
        if os.path.exists("/sys/class/net/vcan0"):
            return "vcan0"
        raise SystemExit("pil: no --bus given and no vcan0 interface here; live tools need a SocketCAN bus "
                         "(run them inside ./pil vm, or pass --bus socketcan:<if>)")
    if not bus.startswith("socketcan:"):
        raise SystemExit("pil: live tools need --bus socketcan:<if> (the inproc bus lives inside one process)")
    return bus.split(":", 1)[1]


def open_bus(bus):
    ifname = _ifname(bus)
    try:
        return can.Bus(interface="socketcan", channel=ifname, receive_own_messages=False), ifname
    except OSError as e:
        raise SystemExit(f"pil: cannot open socketcan:{ifname}: {e}")


def _key_values(db, names, msg):
    try:
        m = db.get_message_by_frame_id(msg.arbitration_id)
    except KeyError:
        return m_unknown(msg)
    try:
        vals = m.decode(bytes(msg.data), decode_choices=False)
    except Exception:
        return {}
    if m.name == "TLM_PARAM":
        return {"P." + names.get(int(vals["TLM_PARAM_ID"]), str(vals["TLM_PARAM_ID"])): vals["TLM_PARAM_VALUE"]}
    return {f"{m.name}.{k}": v for k, v in vals.items()}


def m_unknown(msg):
    return {f"UNKNOWN.{msg.arbitration_id:03X}": msg.data.hex()}


def monitor(args):
    """Print decoded telemetry from a live bus: one line per `--every` seconds with the latest
    value of each selected signal. --until NAME=VALUE exits 0 as soon as NAME shows VALUE
    (within 1e-6 relative), or 1 at --duration."""
    db = icd.load("hessi")
    names = icd.command_names(db)
    bus, ifname = open_bus(args.bus)
    sel = args.signals.split(",") if args.signals else list(DEFAULT_SIGNALS)
    until = None
    if args.until:
        k, _, v = args.until.partition("=")
        until = (k, float(v))
        if k not in sel:
            sel.append(k)
    print(f"pil monitor: socketcan:{ifname}, signals: {', '.join(sel)}", file=sys.stderr, flush=True)
    latest = {}
    t_end = time.time() + args.duration if args.duration else None
    next_print = time.time()
    try:
        while True:
            msg = bus.recv(timeout=0.2)
            if msg is not None and not msg.is_error_frame:
                latest.update(_key_values(db, names, msg))
            now = time.time()
            if until and until[0] in latest:
                v = latest[until[0]]
                if isinstance(v, (int, float)) and math.isclose(float(v), until[1], rel_tol=1e-6, abs_tol=1e-30):
                    print(f"{until[0]} = {v:.9g}  (reached)", flush=True)
                    return 0
            if now >= next_print:
                print("  ".join(f"{s}={latest[s]:.6g}" if isinstance(latest.get(s), float) else f"{s}={latest.get(s, '-')}"
                                for s in sel), flush=True)
                next_print = now + args.every
            if t_end and now >= t_end:
                if until:
                    print(f"pil monitor: {until[0]} did not reach {until[1]} within {args.duration} s "
                          f"(last {latest.get(until[0], '-')})", file=sys.stderr)
                    return 1
                return 0
    except KeyboardInterrupt:
        return 0
    finally:
        bus.shutdown()


def cmd(args):
    """Send one ground command (PARAM_SET) and wait for its CMD_ACK."""
    db = icd.load("hessi")
    if args.list:
        for name, pid in sorted(icd.command_ids(db).items(), key=lambda kv: kv[1]):
            print(f"{pid:4d}  {name}")
        return 0
    if args.name is None or args.value is None:
        raise SystemExit("pil cmd: NAME and VALUE are required (see --help, --list)")
    pid = icd.resolve_command(db, args.name)
    try:
        value = float(args.value)
    except ValueError:
        raise SystemExit(f"pil cmd: VALUE must be a number, got '{args.value}'")
    seq = args.seq if args.seq is not None else int(time.time() * 1000) % 256
    msg_def = db.get_message_by_name("PARAM_SET")
    data = msg_def.encode({"PARAM_ID": pid, "CMD_SEQ": seq, "CMD_FLAGS": 1 if args.stage else 0,
                           "PARAM_VALUE": value}, strict=False)
    bus, ifname = open_bus(args.bus)
    ack_def = db.get_message_by_name("CMD_ACK")
    try:
        bus.send(can.Message(arbitration_id=msg_def.frame_id, data=data, is_extended_id=False))
        print(f"pil cmd: sent {args.name.upper()} (id {pid}) = {value:g}, seq {seq}, on socketcan:{ifname}",
              file=sys.stderr, flush=True)
        t_end = time.time() + args.timeout
        while time.time() < t_end:
            m = bus.recv(timeout=0.2)
            if m is None or m.arbitration_id != ack_def.frame_id:
                continue
            a = ack_def.decode(bytes(m.data), decode_choices=False)
            if int(a["ACK_PARAM_ID"]) != pid or int(a["ACK_SEQ"]) != seq:
                continue
            st = int(a["ACK_STATUS"])
            name = ACK_NAMES.get(st, str(st))
            print(f"ACK {args.name.upper()} seq {seq}: {name}, value in effect {a['ACK_VALUE']:.9g}", flush=True)
            return 0 if st in (0, 9) else 1
        print(f"pil cmd: no acknowledgement within {args.timeout} s (is a flight node running on {ifname}?)",
              file=sys.stderr)
        return 2
    finally:
        bus.shutdown()
