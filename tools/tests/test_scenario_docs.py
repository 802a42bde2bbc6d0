"""hil/scenarios/README.md's key tables are what tools/gen_scenario_docs.py generates from the scenario schemas."""
from tools import gen_scenario_docs as gen


def test_readme_tables_are_generated_from_the_schemas():
    with open(gen.README) as f:
        text = f.read()
    assert gen.render(text) == text, "hil/scenarios/README.md is stale: run tools/gen_scenario_docs.py --write"


def test_every_schema_key_is_in_the_readme():
    with open(gen.README) as f:
        text = f.read()
    docs = gen._docs()
    for name in ("hessi", "gro"):
        for key in docs[f"{name}.schema.json"]["properties"]:
            assert f"| `{key}` |" in text, f"{name}: {key} not documented"
    for key in docs["common.schema.json"]["definitions"]["criterion"]["properties"]:
        assert f"| `{key}` |" in text, f"criteria: {key} not documented"
