"""Scenario files against their JSON Schema (draft-07): hil/scenarios/schema/<spacecraft>.schema.json, with the
definitions both share in common.schema.json.

./pil run and ./pil sweep check a scenario here before anything else; the C++ runners check the resolved copy they
are given with valijson (hil/scenario_schema.cpp), with the same messages. The validator (jsonschema) finds what
fails; describe() says it the same way for every kind of failure: the key's path, what is wrong, the allowed range
and the unit, e.g.

    orbit.altitude_km = -50 km is out of range [100, 100000] km
    unknown key 'altitude_kmm' in orbit (allowed: altitude_km, arg_lat_deg, earth_angle_deg, inclination_deg, raan_deg)

Numeric keys carry their unit in "x-unit" ("1" = dimensionless, not printed); "x-allowed" words what a key takes
where a pattern or a mixed type would say it badly.
"""
import json
import os

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
SCHEMA_DIR = os.path.join(ROOT, "hil", "scenarios", "schema")
SPACECRAFT = ("gro", "hessi")

_validators = {}


def schema_path(spacecraft):
    return os.path.join(SCHEMA_DIR, f"{spacecraft}.schema.json")


def load_json_file(path):
    """JSON with NaN / Infinity refused (Python's json takes them; JSON and the C++ runners do not)."""
    def no_constant(name):
        raise ValueError(f"{name} is not a JSON number")
    with open(path) as f:
        return json.load(f, parse_constant=no_constant)


def validator(spacecraft):
    """A Draft7Validator for the spacecraft's schema, $refs into common.schema.json resolved from SCHEMA_DIR."""
    if spacecraft not in _validators:
        import jsonschema
        from referencing import Registry, Resource
        from referencing.jsonschema import DRAFT7
        registry = Registry()
        for name in os.listdir(SCHEMA_DIR):
            if name.endswith(".schema.json"):
                registry = registry.with_resource(name, Resource.from_contents(
                    load_json_file(os.path.join(SCHEMA_DIR, name)), default_specification=DRAFT7))
        schema = load_json_file(schema_path(spacecraft))
        jsonschema.Draft7Validator.check_schema(schema)
        # "integer" is an integer literal only (valijson, on the C++ side, does not take 8.0 either)
        checker = jsonschema.Draft7Validator.TYPE_CHECKER.redefine(
            "integer", lambda _, v: isinstance(v, int) and not isinstance(v, bool))
        cls = jsonschema.validators.extend(jsonschema.Draft7Validator, type_checker=checker)
        _validators[spacecraft] = cls(schema, registry=registry)
    return _validators[spacecraft]


# ---------------------------------------------------------------------------------------------- messages
# hil/scenario_schema.cpp words every message the same way: keep the two in step.

def fmt_number(v):
    """Python's repr of a number (the C++ side formats the same way)."""
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, int):
        return str(v)
    return repr(float(v))


def fmt_value(v):
    if isinstance(v, (int, float)) and not isinstance(v, bool):
        return fmt_number(v)
    return json.dumps(v, ensure_ascii=False, separators=(", ", ": "))


def fmt_path(path):
    out = ""
    for p in path:
        out += f"[{p}]" if isinstance(p, int) else (f".{p}" if out else str(p))
    return out


def _unit(schema):
    u = schema.get("x-unit", "")
    return "" if u in ("", "1") else u


def _range(schema):
    """'[lo, hi]', '(lo, hi]', '[lo, inf)' ... or None when the schema has no bound."""
    keys = ("minimum", "exclusiveMinimum", "maximum", "exclusiveMaximum")
    if not any(k in schema for k in keys):
        return None
    if "exclusiveMinimum" in schema:
        lo = "(" + fmt_number(schema["exclusiveMinimum"])
    elif "minimum" in schema:
        lo = "[" + fmt_number(schema["minimum"])
    else:
        lo = "(-inf"
    if "exclusiveMaximum" in schema:
        hi = fmt_number(schema["exclusiveMaximum"]) + ")"
    elif "maximum" in schema:
        hi = fmt_number(schema["maximum"]) + "]"
    else:
        hi = "inf)"
    return f"{lo}, {hi}"


def _with_unit(text, unit):
    return f"{text} {unit}" if unit else text


_TYPE_WORDS = {"number": "a number", "integer": "an integer", "boolean": "true or false", "string": "a string",
               "array": "a list", "object": "an object", "null": "null"}


def _is_type(v, t):
    if t == "boolean":
        return isinstance(v, bool)
    if t == "integer":
        return isinstance(v, int) and not isinstance(v, bool)
    if t == "number":
        return isinstance(v, (int, float)) and not isinstance(v, bool)
    if t == "string":
        return isinstance(v, str)
    if t == "array":
        return isinstance(v, list)
    if t == "object":
        return isinstance(v, dict)
    return v is None


def _alternative(alt):
    if "required" in alt:
        return " + ".join(alt["required"])
    t = alt.get("type")
    return _TYPE_WORDS.get(t, str(t)) if isinstance(t, str) else "?"


def describe(schema, value, path):
    """What is wrong with `value` directly at `path` under its (sub)schema `schema`: a list of messages (empty when
    nothing is wrong at this node itself; problems of its children are found at their own paths)."""
    p = fmt_path(path)
    where_in = f"in {p}" if p else "at the top level"
    types = schema.get("type")
    types = [types] if isinstance(types, str) else (types or [])
    unit = _unit(schema)
    rng = _range(schema)
    if types and not any(_is_type(value, t) for t in types):
        if "x-allowed" in schema:
            what = schema["x-allowed"]
        else:
            what = " or ".join(_TYPE_WORDS.get(t, t) for t in types)
            if rng and any(t in ("number", "integer") for t in types):
                what = _with_unit(f"{what} in {rng}", unit)
            elif unit:
                what += f" ({unit})"
        return [f"{p} = {fmt_value(value)} must be {what}"]
    out = []
    if "enum" in schema and value not in schema["enum"]:
        allowed = schema["enum"]
        what = fmt_value(allowed[0]) if len(allowed) == 1 else "one of " + ", ".join(fmt_value(a) for a in allowed)
        out.append(f"{p} = {fmt_value(value)} must be {what}")
    if isinstance(value, str) and "pattern" in schema:
        import re
        if not re.search(schema["pattern"], value):
            out.append(f"{p} = {fmt_value(value)} must be " + schema.get("x-allowed", f"a string matching /{schema['pattern']}/"))
    if isinstance(value, (int, float)) and not isinstance(value, bool) and rng:
        bad = ("minimum" in schema and value < schema["minimum"]) or \
              ("exclusiveMinimum" in schema and value <= schema["exclusiveMinimum"]) or \
              ("maximum" in schema and value > schema["maximum"]) or \
              ("exclusiveMaximum" in schema and value >= schema["exclusiveMaximum"])
        if bad:
            out.append(f"{_with_unit(p + ' = ' + fmt_value(value), unit)} is out of range {_with_unit(rng, unit)}")
    if isinstance(value, list):
        lo, hi = schema.get("minItems"), schema.get("maxItems")
        if (lo is not None and len(value) < lo) or (hi is not None and len(value) > hi):
            if lo is not None and lo == hi:
                want = str(lo)
            elif lo is not None and hi is not None:
                want = f"{lo} to {hi}"
            elif hi is not None:
                want = f"at most {hi}"
            else:
                want = f"at least {lo}"
            out.append(f"{p} has {len(value)} entries, must have {want}")
        if schema.get("uniqueItems") and len({json.dumps(v, sort_keys=True) for v in value}) != len(value):
            out.append(f"{p} has repeated entries")
    if isinstance(value, dict):
        props = schema.get("properties", {})
        if schema.get("additionalProperties") is False:
            allowed = ", ".join(sorted(props))
            for k in value:
                if k not in props:
                    out.append(f"unknown key '{k}' {where_in} (allowed: {allowed})")
        for k in schema.get("required", []):
            if k not in value:
                out.append(f"missing key '{k}' {where_in}")
        for kind, exactly in (("anyOf", False), ("oneOf", True)):
            alts = schema.get(kind)
            if not alts or not all(set(a) <= {"required", "type"} for a in alts):
                continue
            n = sum(1 for a in alts if all(k in value for k in a.get("required", [])) and
                    ("type" not in a or _is_type(value, a["type"])))
            if n == 0 or (exactly and n > 1):
                names = ", ".join(_alternative(a) for a in alts if "required" in a)
                out.append(f"{p or 'the scenario'} needs {'exactly one' if exactly else 'one'} of {names}"
                           + (f" (it has {n})" if n > 1 else ""))
    return out


def problems(sc):
    """Every problem of scenario `sc` (a parsed JSON value) against its spacecraft's schema, sorted by path."""
    if not isinstance(sc, dict):
        return ["the scenario must be a JSON object"]
    spacecraft = sc.get("spacecraft", "hessi")
    if spacecraft not in SPACECRAFT:
        return [f"spacecraft = {fmt_value(spacecraft)} must be one of " + ", ".join(fmt_value(s) for s in SPACECRAFT)]
    v = validator(spacecraft)
    seen, out = set(), []
    errors = sorted(v.iter_errors(sc), key=lambda e: fmt_path(e.absolute_path))
    for e in errors:
        path = tuple(e.absolute_path)
        msgs = describe(e.schema, e.instance, list(path))
        if not msgs:
            msgs = [f"{fmt_path(path) or 'the scenario'}: {e.message}"]
        for m in msgs:
            if m not in seen:
                seen.add(m)
                out.append(m)
    return out


def check(sc, label):
    """Raises SystemExit naming `label` and every problem (one a line) when `sc` does not validate."""
    probs = problems(sc)
    if probs:
        raise SystemExit("\n".join(f"pil: scenario {label}: {m}" for m in probs))


def check_file(path):
    """Loads and checks a scenario file; returns it. SystemExit with the problems otherwise."""
    label = os.path.basename(path)
    try:
        sc = load_json_file(path)
    except ValueError as e:  # json.JSONDecodeError too
        raise SystemExit(f"pil: scenario {label}: {e}")
    check(sc, label)
    return sc

