"""tools/pil/criteria/gro_sim.py on hand-made sensor registers and truth: wheel tachometer increments with
the 12-bit wrap, FSS presence around shadow transitions (the guard), the spacecraft clock against the epoch,
IRU increments with the 16-bit wrap. Expected values by inspection or hand calculation."""
import math
import os
import sys

import numpy as np
import pytest

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__)))))
from tools.pil.criteria import gro_sim  # noqa: E402

TICK = 0.128
ARCSEC = math.pi / 648000.0


def test_tach_increments_wrap_and_match_truth():
    # wheel i turns at exactly 10 * i counts per 256-ms sample (2 pi / 60 rad a count); the counters start near
    # the 4096 wrap; one count too many on wheel 3 at sample 7
    n = 41
    t = np.round(np.arange(n) * TICK, 6)
    truth = {"t_s": t}
    for i in range(1, 5):
        truth[f"ws{i}"] = np.full(n, 10.0 * i * (2.0 * math.pi / 60.0) / 0.256)
    tl = {"t_s": t}
    odd = np.arange(n) % 2 == 1
    k = np.cumsum(odd) - 1
    for i in range(1, 5):
        counts = (4090 + 10 * i * k) % 4096
        if i == 3:
            counts = np.where(k >= 7, (counts + 1) % 4096, counts)
        tl[f"TACH.TACH{i}_COUNT"] = np.where(odd, counts, np.nan).astype(float)
    ctx = {"truth": truth, "telemetry": tl}
    assert gro_sim.gro_tach_residual(ctx, {}) == pytest.approx(1.0, abs=1e-9)


def test_fss_presence_errors_outside_the_guard_only():
    # the Sun on head 1's boresight throughout; shadow from tick 80 (10.24 s) to tick 160; the bus says present
    # when lit, but two ticks late at the shadow entry (10.24 and 10.368 s: within the default 0.3 s guard of the
    # transition, the second not within 0.1 s), and wrongly absent at tick 40 (5.12 s) in sunlight
    from tools.pil.criteria import gro_common
    n = 240
    k = np.arange(n)
    t = np.round(k * TICK, 6)
    sun = np.tile(gro_common.GRO_FSS_MOUNT[0][2], (n, 1))    # head frame +Z in body
    shadow = ((k >= 80) & (k < 160)).astype(float)
    prs = 1.0 - shadow
    prs[[80, 81]] = 1.0
    prs[40] = 0.0
    truth = {"t_s": t, "sun_bx": sun[:, 0], "sun_by": sun[:, 1], "sun_bz": sun[:, 2], "shadow": shadow}
    ctx = {"truth": truth, "telemetry": {"t_s": t, "FSS.FSS_H1_PRS": prs}}
    assert gro_sim.gro_fss_presence_errors(ctx, {"head": 1}) == 1.0
    assert gro_sim.gro_fss_presence_errors(ctx, {"head": 1, "guard_s": 0.1}) == 2.0
    # near the exit transition (tick 160, 20.48 s) too: one tick early there is not judged either
    prs[159] = 1.0
    assert gro_sim.gro_fss_presence_errors(ctx, {"head": 1}) == 1.0
    # the Sun behind the head: expected absent throughout, so every present sample is an error except those
    # within 0.3 s of a transition: 162 present (240 - 80 shadow + ticks 80, 81, 159 - tick 40), of which
    # ticks 78-81 and 159-162 are near one
    for k_ in ("sun_bx", "sun_by", "sun_bz"):
        truth[k_] = -truth[k_]
    assert np.count_nonzero(prs > 0.5) == 162
    assert gro_sim.gro_fss_presence_errors(ctx, {"head": 1}) == 162.0 - 8.0


def test_sclk_against_the_epoch():
    # run epoch 1.5 days after the 1957-09-01 0h SCLK epoch: SCLK = 129600 s + t
    t = np.array([0.0, 0.128, 1.0, 100.256])
    tl = {"t_s": t, "SCLK.SCLK_S": 129600.0 + np.floor(t), "SCLK.SCLK_FRAC": t - np.floor(t)}
    ctx = {"telemetry": tl, "run": {"epoch_jd_tt": 2436082.5 + 1.5}}
    assert gro_sim.gro_sclk_error(ctx, {}) == pytest.approx(0.0, abs=1e-9)
    tl["SCLK.SCLK_FRAC"] = tl["SCLK.SCLK_FRAC"] + np.array([0.0, 0.0, 2 ** -16, 0.0])
    assert gro_sim.gro_sclk_error(ctx, {}) == pytest.approx(2 ** -16, abs=1e-9)


def test_iru_increments_wrap_and_range():
    # body rate 1 arcsec/s on X: over a tick 0.128 arcsec = 0.16 counts of 0.8" (high range) or 2.56 counts of
    # 0.05" (low range, gyro 1 from tick 20 on). Channels 1 (XA, gyro 1) and 2 (XB, gyro 3) count exactly from
    # near the 65536 wrap; the increment across the range change is not judged
    n = 40
    t = np.round(np.arange(n) * TICK, 6)
    w = 1.0 * ARCSEC
    truth = {"t_s": t, "wx": np.full(n, w), "wy": np.zeros(n), "wz": np.zeros(n)}
    low1 = (np.arange(n) >= 20).astype(float)
    ang = w * t
    lsb1 = np.where(low1 > 0.5, 0.05, 0.8) * ARCSEC
    # counts as exact reals (the residual is then 0 but for float rounding): accumulate increments
    inc1 = np.concatenate([[0.0], np.diff(ang) / lsb1[1:]])
    inc1[20] = 0.0
    ch1 = (65530.0 + np.cumsum(inc1)) % 65536.0
    ch2 = (65535.0 + ang / (0.8 * ARCSEC)) % 65536.0
    tl = {"t_s": t, "IRU_A.IRU_CH1": ch1, "IRU_A.IRU_CH2": ch2, "IRU_A.IRU_CH3": np.zeros(n),
          "IRU_A.IRU_CH4": np.zeros(n), "IRU_B.IRU_CH5": np.zeros(n), "IRU_B.IRU_CH6": np.zeros(n),
          "IRU_B.IRU_LOW_G1": low1, "IRU_B.IRU_LOW_G2": np.zeros(n), "IRU_B.IRU_LOW_G3": np.zeros(n)}
    ctx = {"truth": truth, "telemetry": tl}
    assert gro_sim.gro_iru_residual(ctx, {"gyros": [1, 3], "remove_bias": False}) == pytest.approx(0.0, abs=1e-6)
    assert gro_sim.gro_iru_bias(ctx, {"gyros": [1, 3]}) == pytest.approx(0.0, abs=1e-6)
    # a constant 0.5-count excess per tick on channel 2: a bias of 0.5 * 0.8" / 0.128 s = 3.125 arcsec/s
    tl["IRU_A.IRU_CH2"] = (ch2 + 0.5 * np.arange(n)) % 65536.0
    assert gro_sim.gro_iru_bias(ctx, {"gyros": [3]}) == pytest.approx(3.125, rel=1e-9)
    assert gro_sim.gro_iru_residual(ctx, {"gyros": [3]}) == pytest.approx(0.0, abs=1e-6)  # bias removed
