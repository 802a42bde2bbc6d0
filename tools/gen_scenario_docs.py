#!/usr/bin/env python3
"""The key tables of hil/scenarios/README.md, generated from the scenario schemas (hil/scenarios/schema/).

  gen_scenario_docs.py            print the generated README
  gen_scenario_docs.py --write    rewrite the generated blocks of hil/scenarios/README.md in place
  gen_scenario_docs.py --check    exit 1 when the README differs from what the schemas give

The README keeps its hand-written prose; each table sits between
  <!-- BEGIN GENERATED <name> (tools/gen_scenario_docs.py from hil/scenarios/schema/): do not edit -->
  <!-- END GENERATED <name> -->
with <name> one of hessi, gro, criteria. tools/tests/test_scenario_docs.py fails when a table is stale.
"""
import argparse
import json
import os
import re
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, ROOT)

from tools.pil import scenario_schema as ss  # noqa: E402

README = os.path.join(ROOT, "hil", "scenarios", "README.md")
BEGIN = "<!-- BEGIN GENERATED {} (tools/gen_scenario_docs.py from hil/scenarios/schema/): do not edit -->"
END = "<!-- END GENERATED {} -->"


def _docs():
    return {n: ss.load_json_file(os.path.join(ss.SCHEMA_DIR, n)) for n in os.listdir(ss.SCHEMA_DIR)
            if n.endswith(".schema.json")}


def _resolve(node, file, docs):
    while isinstance(node, dict) and "$ref" in node:
        target, _, pointer = node["$ref"].partition("#")
        file = target or file
        node = docs[file]
        for part in [p for p in pointer.split("/") if p]:
            node = node[part]
    return node, file


def _cell(text):
    return str(text).replace("|", "\\|").replace("\n", " ")


def _type(s):
    if "x-allowed" in s and not isinstance(s.get("type"), str):
        return s["x-allowed"]
    t = s.get("type")
    types = [t] if isinstance(t, str) else (t or [])
    if types == ["array"]:
        items = s.get("items")
        n = s.get("minItems") if s.get("minItems") == s.get("maxItems") else None
        if isinstance(items, list):
            inner = "numbers"
        elif isinstance(items, dict) and isinstance(items.get("type"), str):
            inner = {"object": "objects", "number": "numbers", "integer": "integers", "boolean": "booleans",
                     "string": "strings", "array": "lists"}.get(items["type"], items["type"])
        else:
            inner = "values"
        return f"list of {n} {inner}" if n else f"list of {inner}"
    if not types:
        return "any"
    return " or ".join(types)


def _allowed(s):
    if "enum" in s:
        return ", ".join(f"`{ss.fmt_value(v)}`" for v in s["enum"])
    rng = ss._range(s)
    if rng is None and isinstance(s.get("items"), dict):
        rng = ss._range(s["items"])
    if rng is None and isinstance(s.get("items"), list):
        rng = "; ".join(r for r in (ss._range(i) for i in s["items"]) if r)
    if "pattern" in s and "x-allowed" in s and isinstance(s.get("type"), str):
        return s["x-allowed"]
    return rng or ""


def _rows(schema, file, docs, prefix):
    """(key, type, allowed, unit, default, meaning) for every key under `schema`, depth first."""
    schema, file = _resolve(schema, file, docs)
    out = []
    for key, sub in schema.get("properties", {}).items():
        sub, sfile = _resolve(sub, file, docs)
        path = f"{prefix}{key}"
        if key == "criteria" and prefix == "":
            out.append((path, "list of criteria", "", "", "", sub.get("description", "") + " (table below)"))
            continue
        unit = sub.get("x-unit", "")
        out.append((path, _type(sub), _allowed(sub), "" if unit == "1" else unit,
                    ss.fmt_value(sub["default"]) if "default" in sub else "", sub.get("description", "")))
        if sub.get("properties") and "object" in ([sub.get("type")] if isinstance(sub.get("type"), str)
                                                  else sub.get("type", [])):
            out += _rows(sub, sfile, docs, path + ".")
        items = sub.get("items")
        if isinstance(items, dict):
            items, ifile = _resolve(items, sfile, docs)
            if items.get("properties"):
                out += _rows(items, ifile, docs, path + "[].")
    return out


def table(name, docs=None):
    docs = docs or _docs()
    if name == "criteria":
        schema, file = docs["common.schema.json"]["definitions"]["criterion"], "common.schema.json"
        rows = _rows(schema, file, docs, "")
    else:
        rows = _rows(docs[f"{name}.schema.json"], f"{name}.schema.json", docs, "")
    lines = ["| key | type | allowed | unit | default | meaning |", "|---|---|---|---|---|---|"]
    for r in rows:
        key, typ, allowed, unit, default, meaning = (_cell(x) for x in r)
        lines.append(f"| `{key}` | {typ} | {allowed} | {unit} | {f'`{default}`' if default else ''} | {meaning} |")
    return "\n".join(lines)


def render(text, docs=None):
    """`text` (the README) with every generated block replaced by what the schemas give."""
    docs = docs or _docs()
    for name in ("hessi", "gro", "criteria"):
        b, e = BEGIN.format(name), END.format(name)
        pat = re.compile(re.escape(b) + r".*?" + re.escape(e), re.S)
        if not pat.search(text):
            raise SystemExit(f"gen_scenario_docs: {README} has no block {b}")
        text = pat.sub(lambda _: f"{b}\n{table(name, docs)}\n{e}", text)
    return text


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    g = ap.add_mutually_exclusive_group()
    g.add_argument("--write", action="store_true", help="rewrite the README's generated blocks")
    g.add_argument("--check", action="store_true", help="exit 1 when the README is stale")
    a = ap.parse_args(argv)
    with open(README) as f:
        text = f.read()
    new = render(text)
    if a.write:
        if new != text:
            with open(README, "w") as f:
                f.write(new)
            print(f"gen_scenario_docs: wrote {README}", file=sys.stderr)
        return 0
    if a.check:
        if new != text:
            print(f"gen_scenario_docs: {README} differs from the schemas: run tools/gen_scenario_docs.py --write",
                  file=sys.stderr)
            return 1
        return 0
    sys.stdout.write(new)
    return 0


if __name__ == "__main__":
    sys.exit(main())
