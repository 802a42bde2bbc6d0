"""Pass/fail criteria of a scenario, evaluated on simulator truth (truth.csv), on the run record
(run.json) and, for mode sequences and counters, on decoded telemetry (telemetry.csv).

core        the context, column access, windows, held values, operators, the @metric registry, evaluate()
generic     truth_* / telemetry_* / run metrics either spacecraft uses
hessi       HESSI mode sequence and entries, Table 7-1 acknowledgements and parameters, spin stability
gro_common  GRO constants (seed; gro.dbc through tools/pil/icd.py), mountings, truth alignment, stars
gro_sim     GRO simulator: decoded sensor counts vs truth, torques vs independent estimates, momentum
gro_obc     GRO OBC: command acknowledgements, processed outputs vs truth
gro_attdet  GRO OBC attitude determination (ATTEST) vs truth and vs its own covariance
gro_ctl     GRO OBC attitude control: truth pointing vs the commanded target, body wheel momentum

Importing the package imports every area module, so every metric is registered (core.METRICS) and is an
attribute of the package: criteria.evaluate(scenario["criteria"], ctx), criteria.gro_attdet_nees(ctx, c).
"""
from . import core, generic, gro_attdet, gro_common, gro_ctl, gro_obc, gro_sim, hessi  # noqa: F401  (registers)
from .core import METRICS, OPS, context, evaluate, metric, mode_entry_time  # noqa: F401
from .gro_common import ARCSEC, att_body_error  # noqa: F401

globals().update(METRICS)  # criteria.<metric name> for every registered metric
