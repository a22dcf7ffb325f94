#!/usr/bin/env python3
"""Checks rules/fuzzy-engine.schema.json against the rule files and a set of broken documents.

1. The schema is a valid draft 2020-12 schema.
2. Every rules/*.json (except the schema) validates and names the schema in "$schema".
3. Documents the loader accepts (built from a small valid engine) are accepted.
4. Documents the loader rejects (one thing broken at a time) are rejected.

Usage: validate_rule_files.py [--rules-dir DIR] [--schema FILE] [--dump DIR]
--dump writes the generated documents to DIR (valid_*.json / invalid_*.json), so they can
be fed to the C++ loader to check that it agrees. Exit status 0 when everything holds.
Needs python3-jsonschema (4.x, for Draft202012Validator).
"""

import argparse
import copy
import json
import pathlib
import sys

try:
    import jsonschema
except ImportError:  # pragma: no cover - CMake skips the test in that case
    print("validate_rule_files.py: the python 'jsonschema' module is missing "
          "(apt-get install python3-jsonschema)", file=sys.stderr)
    sys.exit(2)

SCHEMA_NAME = "fuzzy-engine.schema.json"


def base_engine():
    """A small valid Mamdani engine; each case below changes one thing."""
    return {
        "$schema": SCHEMA_NAME,
        "name": "base",
        "inputs": [
            {
                "name": "x",
                "range": [0, 2],
                "terms": [
                    {"name": "low", "type": "Triangle", "parameters": [0, 1, 2]},
                    {"name": "high", "type": "Ramp", "parameters": [1, 2]},
                ],
            }
        ],
        "outputs": [
            {
                "name": "y",
                "range": [0, 1],
                "defuzzifier": "Centroid",
                "terms": [{"name": "a", "type": "Triangle", "parameters": [0, 0.5, 1]}],
            }
        ],
        "rule_blocks": [{"rules": ["if x is low then y is a"]}],
    }


def sugeno_table_engine():
    """A small valid Takagi-Sugeno engine written as a table."""
    return {
        "$schema": SCHEMA_NAME,
        "inputs": [
            {"name": "a", "range": [0, 1], "terms": [
                {"name": "lo", "type": "Ramp", "parameters": [1, 0]},
                {"name": "hi", "type": "Ramp", "parameters": [0, 1]}]},
            {"name": "b", "range": [0, 1], "terms": [
                {"name": "lo", "type": "Ramp", "parameters": [1, 0]},
                {"name": "mid", "type": "Triangle", "parameters": [0, 0.5, 1]},
                {"name": "hi", "type": "Ramp", "parameters": [0, 1]}]},
        ],
        "outputs": [{"name": "y", "range": [-10, 10], "defuzzifier": "WeightedAverage", "terms": []}],
        "rule_blocks": [{"table": {"rows": ["a"], "columns": ["b"], "output": "y",
                                   "cells": [[1, 2, 3], [4, None, 6]]}}],
    }


def edit(document, change):
    """A deep copy of `document` with `change(copy)` applied."""
    result = copy.deepcopy(document)
    change(result)
    return result


def set_in(path, value):
    """A change that sets document[path...] = value (path: keys and indices)."""
    def change(document):
        node = document
        for key in path[:-1]:
            node = node[key]
        node[path[-1]] = value
    return change


def delete_in(path):
    def change(document):
        node = document
        for key in path[:-1]:
            node = node[key]
        del node[path[-1]]
    return change


def term(name, kind, parameters, **extra):
    return dict({"name": name, "type": kind, "parameters": parameters}, **extra)


def input_term(value):
    return set_in(["inputs", 0, "terms", 0], value)


BASE = base_engine()
TABLE = sugeno_table_engine()

# Accepted by the loader, so they must be accepted by the schema.
VALID = {
    "base": BASE,
    "activation_first": edit(BASE, set_in(["rule_blocks", 0, "activation"], {"type": "First", "rules": 2, "threshold": 0.3})),
    "activation_threshold": edit(BASE, set_in(["rule_blocks", 0, "activation"], {"type": "Threshold", "comparison": "!=", "threshold": 0.5})),
    "activation_name_only": edit(BASE, set_in(["rule_blocks", 0, "activation"], "Proportional")),
    "lock_previous": edit(BASE, set_in(["outputs", 0, "lock_previous"], True)),
    "sugeno_table": TABLE,
    "dollar_keys_and_descriptions": edit(BASE, lambda d: (
        d.update({"$comment": "x", "description": "an engine", "type": "mamdani"}),
        d["inputs"][0].update({"$id": "in", "description": "the input", "unit": "m", "lock_range": True}),
        d["inputs"][0]["terms"][0].update({"description": "a term", "$note": [1, 2]}),
        d["outputs"][0].update({"description": "out", "default": None, "aggregation": "AlgebraicSum",
                                "lock_range": False}),
        d["rule_blocks"][0].update({"name": "b", "description": "block", "$x": None,
                                    "conjunction": "AlgebraicProduct", "disjunction": "AlgebraicSum",
                                    "implication": "AlgebraicProduct", "activation": "General"}))),
    "defuzzifier_object": edit(BASE, set_in(["outputs", 0, "defuzzifier"],
                                            {"type": "Bisector", "resolution": 200, "$c": 1})),
    "every_membership_term": edit(BASE, set_in(["inputs", 0, "terms"], [
        term("t1", "Triangle", [0, 0, 1], height=0.5),
        term("t2", "Trapezoid", [0, 0.5, 1, 2]),
        term("t3", "Rectangle", [0, 1]),
        term("t4", "Ramp", [2, 1]),
        term("t5", "Gaussian", [1, 0.2]),
        term("t6", "GaussianProduct", [0.5, 0.1, 1.5, 0.2]),
        term("t7", "Bell", [1, 0.5, 2]),
        term("t8", "Sigmoid", [1, -4]),
        term("t9", "Discrete", [0, 0, 1, 1, 2, 0]),
        term("t10", "ZShape", [0, 1]),
        term("t11", "SShape", [0, 1], height=0.5),
        term("t12", "PiShape", [0, 0.5, 1, 2]),
        term("t13", "Concave", [0.85, 0.25]),
        term("t14", "Cosine", [1, 0.5]),
        term("t15", "Spike", [1, 0.5]),
        term("t16", "Binary", [1, 2]),
        term("t17", "SigmoidDifference", [0.5, 10, 30, 1.5]),
        term("t18", "SigmoidProduct", [0.5, 20, -10, 1.5]),
        {"name": "t19", "type": "Function", "formula": "exp(-(x - 1)^2)"},
        {"name": "low", "type": "Ramp", "parameters": [1, 0]},
    ])),
    "linear_and_constant": edit(TABLE, lambda d: (
        d.update({"type": "takagi-sugeno"}),
        d["outputs"][0].update({"defuzzifier": {"type": "WeightedSum"},
                                "terms": [term("lin", "Linear", [1, 2, 0.5]),
                                          term("k", "Constant", [3], height=1),
                                          {"name": "f", "type": "Function", "formula": "sin(a) + b"}]}))),
    "table_axis_objects": edit(TABLE, set_in(["rule_blocks", 0, "table"], {
        "description": "subset of b, named cells",
        "rows": [{"variable": "b", "terms": ["hi", "lo"]}],
        "columns": [{"variable": "a"}],
        "output": "y",
        "cells": [[-1.5, 2], [None, "c_2"]]})),
    "rules_and_table_in_one_block": edit(TABLE, lambda d: (
        d["rule_blocks"][0].update({"rules": []}))),
    "tsukamoto": edit(BASE, lambda d: (
        d.update({"type": "tsukamoto"}),
        d["outputs"][0].update({"defuzzifier": {"type": "WeightedAverage", "mode": "Tsukamoto"},
                                "terms": [term(n, k, p) for n, k, p in (
                                    ("a", "Ramp", [0, 1]), ("s", "Sigmoid", [0.5, 10]), ("ss", "SShape", [0, 1]),
                                    ("z", "ZShape", [0, 1]), ("c", "Concave", [0.5, 1]))]}))),
    "takagi_sugeno_mode": edit(TABLE, set_in(["outputs", 0, "defuzzifier"], {"type": "WeightedSum", "mode": "TakagiSugeno"})),
    "hybrid": edit(BASE, lambda d: (
        d.update({"type": "hybrid"}),
        d["outputs"].append({"name": "z", "range": [0, 1], "defuzzifier": "WeightedAverage",
                             "terms": [term("k", "Constant", [0.5])]}),
        d["rule_blocks"][0]["rules"].append("if x is high then z is k with 0.5"))),
}

# Rejected by the loader; the schema must reject them too.
INVALID = {
    "unknown_root_key": edit(BASE, set_in(["rule_block"], [])),
    "unknown_term_key": edit(BASE, input_term(term("low", "Triangle", [0, 1, 2], center=1))),
    "unknown_output_key": edit(BASE, set_in(["outputs", 0, "resolution"], 100)),
    "unknown_block_key": edit(BASE, set_in(["rule_blocks", 0, "rule"], ["if x is low then y is a"])),
    "wrong_term_type": edit(BASE, input_term(term("low", "Triangel", [0, 1, 2]))),
    "triangle_with_2_parameters": edit(BASE, input_term(term("low", "Triangle", [0, 1]))),
    "trapezoid_with_3_parameters": edit(BASE, input_term(term("low", "Trapezoid", [0, 1, 2]))),
    "ramp_with_3_parameters": edit(BASE, input_term(term("low", "Ramp", [0, 1, 2]))),
    "discrete_with_1_point": edit(BASE, input_term(term("low", "Discrete", [0, 1]))),
    "gaussian_zero_sd": edit(BASE, input_term(term("low", "Gaussian", [1, 0]))),
    "bell_negative_width": edit(BASE, input_term(term("low", "Bell", [1, -1, 2]))),
    "cosine_zero_width": edit(BASE, input_term(term("low", "Cosine", [1, 0]))),
    "spike_with_3_parameters": edit(BASE, input_term(term("low", "Spike", [1, 1, 1]))),
    "pishape_with_2_parameters": edit(BASE, input_term(term("low", "PiShape", [0, 1]))),
    "function_without_formula": edit(BASE, input_term({"name": "low", "type": "Function"})),
    "function_with_parameters": edit(BASE, input_term({"name": "low", "type": "Function", "formula": "x", "parameters": [1]})),
    "function_with_height": edit(BASE, input_term({"name": "low", "type": "Function", "formula": "x", "height": 0.5})),
    "formula_on_a_triangle": edit(BASE, input_term(term("low", "Triangle", [0, 1, 2], formula="x"))),
    "any_as_term_name": edit(BASE, set_in(["inputs", 0, "terms", 1, "name"], "any")),
    "parameter_as_string": edit(BASE, input_term(term("low", "Triangle", [0, "1", 2]))),
    "height_above_1": edit(BASE, input_term(term("low", "Triangle", [0, 1, 2], height=1.5))),
    "constant_with_height": edit(TABLE, set_in(["outputs", 0, "terms"], [term("k", "Constant", [1], height=0.5)])),
    "constant_in_input": edit(BASE, input_term(term("low", "Constant", [1]))),
    "membership_term_in_sugeno_output": edit(TABLE, set_in(["outputs", 0, "terms"], [term("t", "Ramp", [0, 1])])),
    "constant_in_mamdani_output": edit(BASE, set_in(["outputs", 0, "terms", 0], term("a", "Constant", [1]))),
    "missing_range": edit(BASE, delete_in(["inputs", 0, "range"])),
    "range_of_3": edit(BASE, set_in(["inputs", 0, "range"], [0, 1, 2])),
    "range_of_strings": edit(BASE, set_in(["inputs", 0, "range"], ["0", "2"])),
    "no_inputs": edit(BASE, set_in(["inputs"], [])),
    "input_without_terms": edit(BASE, set_in(["inputs", 0, "terms"], [])),
    "reserved_term_name": edit(BASE, set_in(["inputs", 0, "terms", 1, "name"], "very")),
    "name_starting_with_digit": edit(BASE, set_in(["inputs", 0, "name"], "2x")),
    "unknown_defuzzifier": edit(BASE, set_in(["outputs", 0, "defuzzifier"], "Centroyd")),
    "tsukamoto_over_triangles": edit(BASE, set_in(["outputs", 0, "defuzzifier"], {"type": "WeightedAverage", "mode": "Tsukamoto"})),
    "mode_on_centroid": edit(BASE, set_in(["outputs", 0, "defuzzifier"], {"type": "Centroid", "mode": "Tsukamoto"})),
    "unknown_mode": edit(BASE, set_in(["outputs", 0, "defuzzifier"], {"type": "WeightedAverage", "mode": "Inverse"})),
    "resolution_0": edit(BASE, set_in(["outputs", 0, "defuzzifier"], {"type": "Centroid", "resolution": 0})),
    "resolution_not_integer": edit(BASE, set_in(["outputs", 0, "defuzzifier"], {"type": "Centroid", "resolution": 10.5})),
    "unknown_tnorm": edit(BASE, set_in(["rule_blocks", 0, "conjunction"], "Min")),
    "snorm_as_implication": edit(BASE, set_in(["rule_blocks", 0, "implication"], "Maximum")),
    "unknown_aggregation": edit(BASE, set_in(["outputs", 0, "aggregation"], "Max")),
    "unknown_activation": edit(BASE, set_in(["rule_blocks", 0, "activation"], "Often")),
    "activation_parameter_of_another_method": edit(BASE, set_in(["rule_blocks", 0, "activation"], {"type": "Highest", "threshold": 0.5})),
    "activation_unknown_comparison": edit(BASE, set_in(["rule_blocks", 0, "activation"], {"type": "Threshold", "comparison": "=>"})),
    "lock_previous_as_number": edit(BASE, set_in(["outputs", 0, "lock_previous"], 1)),
    "default_as_string": edit(BASE, set_in(["outputs", 0, "default"], "nan")),
    "lock_range_as_number": edit(BASE, set_in(["inputs", 0, "lock_range"], 1)),
    "description_as_number": edit(BASE, set_in(["inputs", 0, "description"], 3)),
    "declared_type_mismatch": edit(BASE, set_in(["type"], "takagi-sugeno")),
    "declared_type_capitalized": edit(BASE, set_in(["type"], "Mamdani")),
    "declared_hybrid_but_mamdani": edit(BASE, set_in(["type"], "hybrid")),
    "block_without_rules_or_table": edit(BASE, delete_in(["rule_blocks", 0, "rules"])),
    "block_with_empty_rules": edit(BASE, set_in(["rule_blocks", 0, "rules"], [])),
    "rule_not_a_string": edit(BASE, set_in(["rule_blocks", 0, "rules"], [{"if": "x is low"}])),
    "no_rule_blocks": edit(BASE, set_in(["rule_blocks"], [])),
    "table_cell_boolean": edit(TABLE, set_in(["rule_blocks", 0, "table", "cells", 0, 0], True)),
    "table_unknown_key": edit(TABLE, set_in(["rule_blocks", 0, "table", "rules"], [])),
    "table_missing_output": edit(TABLE, delete_in(["rule_blocks", 0, "table", "output"])),
    "table_empty_rows": edit(TABLE, set_in(["rule_blocks", 0, "table", "rows"], [])),
    "table_axis_unknown_key": edit(TABLE, set_in(["rule_blocks", 0, "table", "rows"], [{"variable": "a", "term": ["lo"]}])),
    "table_axis_empty_terms": edit(TABLE, set_in(["rule_blocks", 0, "table", "rows"], [{"variable": "a", "terms": []}])),
}


def check(validator, name, document, expect_valid, failures):
    errors = sorted(validator.iter_errors(document), key=lambda e: list(e.absolute_path))
    if expect_valid and errors:
        first = errors[0]
        failures.append(f"{name}: expected valid, but at /{'/'.join(map(str, first.absolute_path))}: "
                        f"{first.message[:300]}")
        return False
    if not expect_valid and not errors:
        failures.append(f"{name}: expected the schema to reject it, but it validates")
        return False
    return True


def main():
    here = pathlib.Path(__file__).resolve().parent
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--rules-dir", type=pathlib.Path, default=here.parent.parent / "rules")
    parser.add_argument("--schema", type=pathlib.Path, default=None)
    parser.add_argument("--dump", type=pathlib.Path, default=None)
    args = parser.parse_args()
    schema_path = args.schema or args.rules_dir / SCHEMA_NAME

    if not hasattr(jsonschema, "Draft202012Validator"):
        print(f"jsonschema {getattr(jsonschema, '__version__', '?')} has no Draft202012Validator; need 4.0 or later",
              file=sys.stderr)
        return 2
    schema = json.loads(schema_path.read_text(encoding="utf-8"))
    failures = []
    try:
        jsonschema.Draft202012Validator.check_schema(schema)
    except jsonschema.exceptions.SchemaError as error:
        print(f"FAIL {schema_path}: not a valid draft 2020-12 schema: {error.message}")
        return 1
    validator = jsonschema.Draft202012Validator(schema)

    rule_files = sorted(p for p in args.rules_dir.glob("*.json") if p.resolve() != schema_path.resolve())
    if not rule_files:
        failures.append(f"no rule files found in {args.rules_dir}")
    for path in rule_files:
        try:
            document = json.loads(path.read_text(encoding="utf-8"))
        except json.JSONDecodeError as error:
            failures.append(f"{path.name}: invalid JSON: {error}")
            continue
        if check(validator, path.name, document, True, failures):
            if not isinstance(document, dict) or document.get("$schema") != SCHEMA_NAME:
                failures.append(f'{path.name}: expected "$schema": "{SCHEMA_NAME}"')
            else:
                print(f"ok   {path.name}")

    for name, document in VALID.items():
        if check(validator, "valid case " + name, document, True, failures):
            print(f"ok   accepts {name}")
    for name, document in INVALID.items():
        if check(validator, "invalid case " + name, document, False, failures):
            print(f"ok   rejects {name}")

    if args.dump:
        args.dump.mkdir(parents=True, exist_ok=True)
        for prefix, cases in (("valid", VALID), ("invalid", INVALID)):
            for name, document in cases.items():
                (args.dump / f"{prefix}_{name}.json").write_text(json.dumps(document, indent=2) + "\n",
                                                                  encoding="utf-8")

    for failure in failures:
        print("FAIL " + failure)
    total = len(rule_files) + len(VALID) + len(INVALID)
    print(f"{total - len(failures)} of {total} checks passed" if failures else f"all {total} checks passed")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
