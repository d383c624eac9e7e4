"""The config JSON Schemas: generated from the parser (checked in, no drift), every shipped config
valid, and configs the parser rejects for a reason a schema can state rejected by the schema."""

import copy
import json
import random

import jsonschema
import pytest

from conftest import ROOT, hxtube_cli

SCHEMAS = {kind: json.loads((ROOT / f"results_schema/{kind}_config.schema.json").read_text()) for kind in ("run", "sweep")}
CONFIGS = sorted(ROOT.glob("configs/**/*.json"))


def kind_of(doc):
    return "sweep" if any(k in doc for k in ("base", "base_config", "axes", "tubes", "analyses")) else "run"


def validator(kind):
    return jsonschema.Draft202012Validator(SCHEMAS[kind])


@pytest.mark.parametrize("kind", ["run", "sweep"])
def test_checked_in_schema_is_the_generated_one(kind):
    assert json.loads(hxtube_cli("schema", "--config", kind).stdout) == SCHEMAS[kind], \
        f"regenerate: build/hxtube schema --config {kind} > results_schema/{kind}_config.schema.json"


@pytest.mark.parametrize("kind", ["run", "sweep"])
def test_schema_is_valid_json_schema(kind):
    jsonschema.Draft202012Validator.check_schema(SCHEMAS[kind])


@pytest.mark.parametrize("path", CONFIGS, ids=lambda p: str(p.relative_to(ROOT)))
def test_every_shipped_config_validates(path):
    doc = json.loads(path.read_text())
    errors = [f"{'/'.join(map(str, e.absolute_path))}: {e.message}" for e in validator(kind_of(doc)).iter_errors(doc)]
    assert not errors


def shipped_base(name):
    doc = json.loads((ROOT / "configs" / name).read_text())
    return doc.get("base", doc)


def optional_object_configs():
    """Run configs that use an optional object no shipped config does, as docs/CONFIG.md and
    docs/FLUIDELASTIC.md describe it: each one the parser accepts."""
    spectrum = {"integration": {"duration_s": 0.2}, "output": {"spectrum": {"segment_s": 0.1, "sample_rate_Hz": 1000}}}
    confined = shipped_base("case3.json")
    confined["tube"]["section"] = {"added_mass_confinement": {"array": "square", "pitch_ratio": 1.44}}
    time_lag = shipped_base("fluidelastic_wear.json")
    time_lag["flow"]["fluidelastic"] = {"model": "time_lag", "C_d": 0.5, "C_k": 2.0, "mu": 1.0}
    zoned = shipped_base("u_tube.json")
    zoned["flow"]["zones"][0]["fluidelastic"] = {"model": "time_lag", "C_d": 0.5, "C_k": 2.0, "mu": 1.0}
    axial = shipped_base("case1_6dof.json")
    axial["tube"]["dofs"] = {"x": {"mass_kg": 0.3}, "rx": {"held": True}}
    free_stream = shipped_base("fluidelastic_wear.json")
    del free_stream["flow"]["gap_velocity_m_per_s"]
    free_stream["flow"].update({"free_stream_velocity_m_per_s": 0.5, "pitch_ratio": 1.44})
    return {"output.spectrum": spectrum, "tube.section.added_mass_confinement": confined,
            "flow.fluidelastic time_lag": time_lag, "flow.zones[i].fluidelastic": zoned,
            "tube.dofs.x, rx (6-DOF)": axial, "flow.free_stream_velocity_m_per_s": free_stream}


@pytest.mark.parametrize("name", list(optional_object_configs()))
def test_configs_the_parser_accepts_validate(name, tmp_path):
    doc = optional_object_configs()[name]
    path = tmp_path / "config.json"
    path.write_text(json.dumps(doc))
    done = hxtube_cli("validate", path, check=False)
    assert done.returncode == 0, done.stderr
    errors = [f"{'/'.join(map(str, e.absolute_path))}: {e.message}" for e in validator("run").iter_errors(doc)]
    assert not errors


def test_a_sweep_with_base_config_validates(tmp_path):
    sweep = {"base_config": "case1.json", "axes": [{"path": "/support/clearance_m", "values": [2e-4, 3e-4]}],
             "analyses": {"transient": {}}}
    path = ROOT / "configs" / "case1.json"
    (tmp_path / "case1.json").write_text(path.read_text())
    (tmp_path / "sweep.json").write_text(json.dumps(sweep))
    done = hxtube_cli("validate", tmp_path / "sweep.json", check=False)
    assert done.returncode == 0, done.stderr
    assert not list(validator("sweep").iter_errors(sweep))


def resolve(schema, root):
    while "$ref" in schema:
        schema = root["$defs"][schema["$ref"].rsplit("/", 1)[-1]]
    return schema


def sites(doc, schema, root, pointer=""):
    """(pointer, value, schema) of every value in `doc` whose schema says what it must be."""
    schema = resolve(schema, root)
    yield pointer, doc, schema
    if isinstance(doc, dict) and "properties" in schema:
        for key, value in doc.items():
            if key in schema["properties"]:
                yield from sites(value, schema["properties"][key], root, f"{pointer}/{key}")
    elif isinstance(doc, list) and "items" in schema:
        for i, value in enumerate(doc):
            yield from sites(value, schema["items"], root, f"{pointer}/{i}")


def set_at(doc, pointer, value):
    *parents, last = pointer.split("/")[1:]
    for p in parents:
        doc = doc[int(p)] if isinstance(doc, list) else doc[p]
    if isinstance(doc, list):
        doc[int(last)] = value
    else:
        doc[last] = value


def types_of(schema):
    t = schema.get("type", [])
    return set(t if isinstance(t, list) else [t])


def mutants(doc, root, rng):
    """Endless mutants of `doc` of the kinds a schema states: an unknown key, a wrong type, a
    number out of its range, a choice not in its list."""
    candidates = list(sites(doc, root, root))
    while True:
        pointer, value, schema = rng.choice(candidates)
        m = copy.deepcopy(doc)
        types = types_of(schema)
        family = rng.choice(["unknown key", "wrong type", "out of range", "bad choice"])
        if family == "unknown key" and isinstance(value, dict) and schema.get("additionalProperties") is False:
            bad = dict(value)
            bad["no_such_key_" + str(rng.randrange(1000))] = 1.0
            if pointer:
                set_at(m, pointer, bad)
            else:
                m = bad
        elif family == "wrong type" and types and pointer:
            if types & {"number", "integer"}:
                set_at(m, pointer, "not a number")
            elif "boolean" in types:
                set_at(m, pointer, 1)
            elif types & {"string", "object", "array"}:
                set_at(m, pointer, True)
            else:
                continue
        elif family == "out of range" and types & {"number", "integer"} and pointer:
            if "minimum" in schema or "exclusiveMinimum" in schema:
                lo = schema.get("minimum", schema.get("exclusiveMinimum"))
                set_at(m, pointer, lo - max(1.0, abs(lo)) if "minimum" in schema else lo)
            elif "maximum" in schema or "exclusiveMaximum" in schema:
                hi = schema.get("maximum", schema.get("exclusiveMaximum"))
                set_at(m, pointer, hi + max(1.0, abs(hi)) if "maximum" in schema else hi)
            else:
                continue
        elif family == "bad choice" and "enum" in schema and pointer:
            set_at(m, pointer, "no_such_choice")
        else:
            continue
        yield family, pointer, m


def test_configs_the_parser_rejects_are_rejected_by_the_schema(tmp_path):
    rng = random.Random(15)
    seeds = [json.loads(p.read_text()) for p in CONFIGS if p.parent.name == "configs"]
    streams = [(doc, mutants(doc, SCHEMAS[kind_of(doc)], rng)) for doc in seeds]
    rejected, accepted_by_parser, tried = [], 0, 0
    while len(rejected) < 100:
        tried += 1
        assert tried < 2000, "too few mutants the parser rejects"
        doc, stream = streams[tried % len(streams)]
        family, pointer, m = next(stream)
        path = tmp_path / "mutant.json"
        path.write_text(json.dumps(m))
        done = hxtube_cli("validate", path, check=False)
        if done.returncode == 0:
            accepted_by_parser += 1
            continue
        assert done.returncode == 2, done.stderr
        schema_errors = list(validator(kind_of(m)).iter_errors(m))
        assert schema_errors, f"{family} at {pointer}: the parser says {done.stderr.strip()}, the schema accepts it"
        rejected.append(family)
    # Every family took part.
    assert set(rejected) == {"unknown key", "wrong type", "out of range", "bad choice"}
