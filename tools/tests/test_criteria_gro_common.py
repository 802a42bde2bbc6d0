"""tools/pil/criteria/gro_common.py: the ICD facts read from fsw/icd/gro.dbc (hand values read off the DBC text
and the seed), the App. A mountings (proper rotations), the truth alignment of telemetry rows and the quaternion
rotations on hand-worked cases."""
import math
import os
import sys

import numpy as np
import pytest

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__)))))
from tools.pil.criteria import gro_common as g  # noqa: E402

ARCSEC = math.pi / 648000.0


def test_icd_facts_from_the_dbc():
    assert g.GRO_TICK_S == 0.128                                       # CM_ BO_ 1: tick k (128 ms)
    assert g.GRO_IRU_LSB_RAD == {0: 0.8 * ARCSEC, 1: 0.05 * ARCSEC}   # CM_ BO_ 256; seed Sec 1.2.1.2
    assert g.GRO_IRU_MODULUS == 65536                                  # IRU_CH1 : 0|16@1+
    assert g.GRO_FHST_KST_RAD == 3.3937e-5                             # FHST1_H (3.3937e-05,0)
    assert g.GRO_FHST_KST_RAD == pytest.approx(7.0 * ARCSEC, rel=1e-4)  # KST = 7 arcsec (digest I K17)
    assert g.GRO_FHST_COUNT_LIMIT == 2047                              # [-0.069469039|0.069469039] = 2047 KST
    assert g.GRO_TACH_MODULUS == 4096                                  # TACH1_COUNT : 0|12@1+
    assert g.GRO_TACH_RAD_PER_COUNT == 2.0 * math.pi / 60.0            # 60 counts per wheel revolution
    assert g.GRO_TACH_PERIOD_S == 0.256                                # TACH every 256 ms
    assert g.GRO_SCLK_EPOCH_JD == 2436082.5                            # 1957-09-01 0h


def test_mountings_are_proper_rotations():
    for m in g.GRO_FSS_MOUNT + g.GRO_FHST_MOUNT:
        assert np.allclose(m @ m.T, np.eye(3), atol=1e-15) and np.linalg.det(m) == pytest.approx(1.0, abs=1e-15)
    # FHST 1 boresight (tracker +Z) is body (-1, 1, 0)/sqrt 2 (App. A.8); FSS 2 boresight 2 deg off +X towards -Z
    assert np.allclose(g.GRO_FHST_MOUNT[0][2], [-math.sqrt(0.5), math.sqrt(0.5), 0.0])
    assert np.allclose(g.GRO_FSS_MOUNT[1][2], [math.cos(math.radians(2)), 0.0, -math.sin(math.radians(2))])


def test_quaternion_rotations_by_hand():
    # q = 90 deg about +Z: (cos 45, 0, 0, sin 45); body +X is inertial +Y
    q = np.array([[math.sqrt(0.5), 0.0, 0.0, math.sqrt(0.5)]])
    assert np.allclose(g.quat_rotate(q, np.array([[1.0, 0.0, 0.0]])), [[0.0, 1.0, 0.0]], atol=1e-15)
    assert np.allclose(g.quat_rotate_inv(q, np.array([[0.0, 1.0, 0.0]])), [[1.0, 0.0, 0.0]], atol=1e-15)


def test_align_telemetry_rows_with_truth_ticks():
    truth = {"t_s": np.arange(10) * 0.128}
    tl = {"t_s": np.array([0.128, 0.256, 0.3, 0.512]), "A.X": np.array([1.0, np.nan, 2.0, 3.0])}
    # rows with A.X: 0.128 (truth row 1), 0.3 (no truth row: dropped, 2 of 3 rows kept is below 90 %: error)
    with pytest.raises(ValueError, match="truth.csv does not hold"):
        g.align({"telemetry": tl, "truth": truth}, ["A.X"])
    tl["t_s"][2] = 0.384
    m, j = g.align({"telemetry": tl, "truth": truth}, ["A.X"])
    assert list(m) == [True, False, True, True] and list(j) == [1, 3, 4]
