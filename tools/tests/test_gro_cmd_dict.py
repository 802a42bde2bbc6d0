"""tools/pil/gro_cmd_dict.py, the one reader of fsw/gro/obc/cmd/gro_cmd_dict.tsv: the rows as written (checked
against Python's csv module, an independent reader), in file order, and clear errors on a malformed file."""
import csv
import os
import sys

import pytest

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
sys.path.insert(0, ROOT)
from tools.pil import gro_cmd_dict  # noqa: E402


def test_rows_as_written_in_file_order():
    rows = gro_cmd_dict.read_rows()
    with open(gro_cmd_dict.PATH, newline="", encoding="utf-8") as f:
        ref = list(csv.DictReader(f, delimiter="\t", quoting=csv.QUOTE_NONE))
    assert rows == ref
    assert len(rows) == 187 + 99                                       # App. D D001-D187, additions A001-A099
    assert [r["id"] for r in rows[:3]] == ["D001", "D002", "D003"] and rows[187]["id"] == "A001"
    assert all(isinstance(v, str) for r in rows for v in r.values())   # no interpretation here


def test_blank_lines_skipped(tmp_path):
    p = tmp_path / "d.tsv"
    cells = ["D001", "ATTHOLD", "iah"] + [""] * (len(gro_cmd_dict.COLUMNS) - 3)
    p.write_text("\t".join(gro_cmd_dict.COLUMNS) + "\n\n" + "\t".join(cells) + "\n\n", encoding="utf-8")
    rows = gro_cmd_dict.read_rows(str(p))
    assert len(rows) == 1 and rows[0]["mnemonic"] == "ATTHOLD" and rows[0]["notes"] == ""


def test_malformed_files_are_clear_errors(tmp_path):
    p = tmp_path / "d.tsv"
    p.write_text("id\tmnemonic\n", encoding="utf-8")
    with pytest.raises(gro_cmd_dict.DictError, match="header"):
        gro_cmd_dict.read_rows(str(p))
    p.write_text("\t".join(gro_cmd_dict.COLUMNS) + "\nD001\tATTHOLD\n", encoding="utf-8")
    with pytest.raises(gro_cmd_dict.DictError, match="line 2: 2 cells"):
        gro_cmd_dict.read_rows(str(p))
    p.write_text("", encoding="utf-8")
    with pytest.raises(gro_cmd_dict.DictError):
        gro_cmd_dict.read_rows(str(p))
