"""tools/pil/criteria/gro_obc.py on hand-made telemetry: the GRO OBC command acknowledgements
(gro_obc_acks_expected, gro_obc_ack_count_error; GRO-D-R7) and the processed outputs against truth. Expected
values by inspection of the synthetic data."""
import os
import sys

import numpy as np
import pytest

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
sys.path.insert(0, ROOT)
from tools.pil.criteria import core, gro_obc  # noqa: E402


# ----------------------------------------------------------------------------- acknowledgements
def _tl(acks):
    cols = {k: np.array([a[i] for a in acks], dtype=float) for i, k in enumerate(
        ["t_s", "OBC_CMD_ACK.ACK_SEQ", "OBC_CMD_ACK.ACK_OPCODE", "OBC_CMD_ACK.ACK_STATUS", "OBC_CMD_ACK.ACK_VALUE"])}
    return {"telemetry": cols}


def _exp(acks, req=("R1",)):
    return [{"t_s": a[0], "seq": a[1], "opcode": a[2], "status": a[3], "value_bits": a[4], "req": list(req)}
            for a in acks]


def test_metric_acks_expected():
    acks = [(0.256, 255, 3, 0, 7), (0.256, 0, 3, 2, 7), (0.384, 0, 3, 0, 9)]  # seq wraps, (0, 3) twice
    ctx = _tl(acks)
    assert gro_obc.gro_obc_acks_expected(ctx, {"expect": _exp(acks)}) == 0
    bad = _exp(acks)
    bad[1]["value_bits"] = 8
    assert gro_obc.gro_obc_acks_expected(ctx, {"expect": bad}) == 1
    assert gro_obc.gro_obc_acks_expected(ctx, {"expect": bad, "only": "R5"}) == 0
    late = _exp(acks)
    late[2]["t_s"] = 0.512  # acknowledged in another tick: missing
    assert gro_obc.gro_obc_acks_expected(ctx, {"expect": late}) == 1
    assert gro_obc.gro_obc_acks_expected(_tl(acks[:2]), {"expect": _exp(acks)}) == 1
    with pytest.raises(ValueError):
        gro_obc.gro_obc_acks_expected(ctx, {"expect": _exp(acks), "n_expected": 4})
    ref = {"scenario": {"criteria": [{"metric": "gro_obc_acks_expected", "expect": bad, "n_expected": 3}]}}
    assert gro_obc.gro_obc_acks_expected(dict(ctx, **ref), {"only": "R1"}) == 1
    assert core.METRICS["gro_obc_acks_expected"] is gro_obc.gro_obc_acks_expected and "gro_obc_ack_count_error" in core.METRICS


def test_metric_ack_count():
    sc = {"ground": [{"t_s": 0.0, "cmd": "TAM2"}, {"t_s": 0.0, "cmd": "TTURN", "value": 5.0},
                     {"t_s": 0.128, "raw": {"id": 80, "data": [1]}}]}  # 1 + 2 + 1 frames
    acks = [(0.0, 1, 156, 0, 2), (0.0, 2, 163, 9, 0), (0.0, 3, 163, 0, 0)]
    assert gro_obc.gro_obc_ack_count_error(dict(_tl(acks), scenario=sc), {}) == -1
    acks.append((0.128, 0, 0, 6, 0))
    assert gro_obc.gro_obc_ack_count_error(dict(_tl(acks), scenario=sc), {}) == 0
