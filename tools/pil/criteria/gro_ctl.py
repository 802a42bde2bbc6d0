"""GRO OBC attitude control on simulator truth (issue 14, D-144): the pointing error of the truth attitude
against the attitude the ground commanded (DCMD1..4 in the scenario's ground list, ATTERR's target with QOA =
identity), and the body wheel momentum from the truth wheel momenta (hw1..4) on the pyramid axes. Neither uses
a flight estimate or a flight constant: the target is what the ground sent, the geometry is written out here
from the seed (Sec 5.2.4.4: base angle 45 deg, inclination 61 deg from +X_B)."""
import math
import struct

import numpy as np

from .core import column, metric, require, stat, time_mask
from .gro_common import ARCSEC

_CA, _SA = math.cos(math.radians(45.0)), math.sin(math.radians(45.0))
_CB, _SB = math.cos(math.radians(61.0)), math.sin(math.radians(61.0))
# spin axes a1..a4 in body axes (columns of A), the seed's H = A THW (Sec 5.2.4.4 lines 5614-5622)
GRO_RW_AXES = np.array([[_CB, -_CA * _SB, _SA * _SB], [_CB, _SA * _SB, _CA * _SB],
                        [_CB, -_SA * _SB, -_CA * _SB], [_CB, _CA * _SB, -_SA * _SB]])


_DCMD_OPCODES = {279: "DCMD1", 280: "DCMD2", 281: "DCMD3", 282: "DCMD4"}  # App. D additions A079..A082


def commanded_target(scenario):
    """The last DCMD1..4 the scenario's ground list sends (q_ib as (w, x, y, z); DCMD4 is the scalar), or None.
    Entries as written ({"cmd": "DCMD1", "value": v}) or as the runner resolved them (GND_CMD frames: opcode,
    CMD_TYPE 4, the float32 the OBC receives)."""
    d = {}
    for g in scenario.get("ground", []):
        m = g.get("cmd", "")
        if m in ("DCMD1", "DCMD2", "DCMD3", "DCMD4"):
            d[m] = float(np.float32(g["value"]))
        for f in g.get("frames", []):
            b = bytes(f.get("data", []))
            if int(f.get("id", 0)) != 0x050 or len(b) != 8:
                continue
            op, _seq, typ, bits = struct.unpack("<HBBI", b)
            if op in _DCMD_OPCODES and typ == 4:
                d[_DCMD_OPCODES[op]] = struct.unpack("<f", struct.pack("<I", bits))[0]
    if len(d) != 4:
        return None
    q = np.array([d["DCMD4"], d["DCMD1"], d["DCMD2"], d["DCMD3"]])
    return q / np.linalg.norm(q)


@metric
def gro_pointing_axis_error(ctx, c):
    """Per-axis (body) pointing error of the TRUTH attitude against the commanded target, arcsec: 2 vec(conj(q_t)
    (x) q_true) at every truth row inside [from_s, until_s]; `stat` max (largest |e_i|) or rms; `axis` 0..2 for
    one axis. The target is c["target_q_ib"] ([w, x, y, z]) or the DCMD1..4 of the scenario's ground list."""
    tr = ctx["truth"]
    qt = np.array(c["target_q_ib"], dtype=float) if "target_q_ib" in c else commanded_target(ctx["scenario"])
    if qt is None:
        raise ValueError("gro_pointing_axis_error: no target_q_ib and no DCMD1..4 in the ground list")
    qt = qt / np.linalg.norm(qt)
    t = column(tr, "t_s")
    q = np.stack([column(tr, n) for n in ("qw", "qx", "qy", "qz")], axis=1)
    q = q / np.linalg.norm(q, axis=1)[:, None]
    aw, av = qt[0], -qt[1:]
    dw = aw * q[:, 0] - q[:, 1:] @ av
    dv = aw * q[:, 1:] + q[:, :1] * av[None, :] + np.cross(np.broadcast_to(av, q[:, 1:].shape), q[:, 1:])
    sgn = np.where(dw < 0.0, -1.0, 1.0)
    e = 2.0 * dv * sgn[:, None] / ARCSEC
    e = e[time_mask(c, t)]
    if "axis" in c:
        e = e[:, int(c["axis"])]
    return stat(e.ravel(), c)


def _body_wheel_momentum(ctx):
    tr = ctx["truth"]
    hw = np.stack([column(tr, f"hw{i}") for i in range(1, 5)], axis=1)  # N m s along each spin axis
    return column(tr, "t_s"), hw @ GRO_RW_AXES


@metric
def gro_wheel_body_momentum(ctx, c):
    """Body wheel momentum H = sum_j hw_j a_j from truth (N m s) inside the window. `quantity`: "max" (the
    default: largest |H_i| over axes and rows, or `axis`), or "secular": the largest per-axis change of the
    mean of H_i over one `period_s` (an orbit) between the first and the last such period of the window,
    divided by the time between them and given per period_s (N m s per orbit): the momentum that MAGCON fails
    to unload."""
    t, h = _body_wheel_momentum(ctx)
    ok = time_mask(c, t)
    t, h = t[ok], h[ok]
    if c.get("quantity", "max") == "max":
        if "axis" in c:
            h = h[:, int(c["axis"])]
        return stat(h.ravel(), c)
    p = float(c["period_s"])
    h = require(h, c, "truth rows")
    first = (t - t[0]) < p
    last = (t[-1] - t) < p
    if t[-1] - t[0] < 2.0 * p:
        raise ValueError("gro_wheel_body_momentum secular: the window must span two periods")
    dt = np.mean(t[last]) - np.mean(t[first])
    rate = (np.mean(h[last], axis=0) - np.mean(h[first], axis=0)) / dt * p
    if "axis" in c:
        return float(rate[int(c["axis"])])
    return float(np.max(np.abs(rate)))
