"""The one reader of the GRO OBC ground-command dictionary fsw/gro/obc/cmd/gro_cmd_dict.tsv (seed App. D rows
D001-D187 and the project additions A001..., D-063).

It returns the rows as written: one dict per row, in file order, keyed by the TSV's column names, every cell
a string. It checks only the file's shape (the header, the cell count of every row). What the cells mean is
left to each reader, on purpose:
  tools/gen_gro_cmd_table.py          the flight side: gro_cmd_table.[ch] (opcodes, variables, descriptors)
  tools/gen_gro_cmd_test_scenario.py  the command-test scenario and its independent acknowledgement model
  tools/pil/gro_cmd.py                the ground side: scenario commands -> GND_CMD frames
so that one misreading of the dictionary cannot sit on both sides of the command test.

Standard library only (the table generator must run without the venv's packages).
"""
import os

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
PATH = os.path.join(ROOT, "fsw", "gro", "obc", "cmd", "gro_cmd_dict.tsv")
COLUMNS = ["id", "mnemonic", "var", "elem", "type", "ctype", "kind", "value", "min", "max", "allowed", "units",
           "default", "group", "side_effects", "consumer", "notes"]


class DictError(Exception):
    """The dictionary is malformed (the message names the line or the row)."""


def read_rows(path=PATH):
    """Rows of the dictionary as dicts (column names as in COLUMNS, cells as strings), in file order; blank
    lines are skipped. Raises DictError on another header or a row with another number of cells."""
    with open(path, encoding="utf-8") as f:
        lines = [ln.rstrip("\n") for ln in f if ln.strip()]
    head = lines[0].split("\t") if lines else []
    if head != COLUMNS:
        raise DictError(f"TSV header {head} != {COLUMNS}")
    rows = []
    for n, ln in enumerate(lines[1:], 2):
        cells = ln.split("\t")
        if len(cells) != len(COLUMNS):
            raise DictError(f"line {n}: {len(cells)} cells, want {len(COLUMNS)}")
        rows.append(dict(zip(COLUMNS, cells)))
    return rows
