#!/usr/bin/env python3
"""Random FIS files evaluated by Octave's evalfis and by `fuzzy eval --format fis-octave`.

A seeded generator writes FIS files over what both Octave's fuzzy-logic-toolkit 0.4.6 and the
library's FIS reader support (Mamdani and Sugeno; every MF type of both; And/Or/Imp/Agg
methods; centroid, mom, som, lom, wtaver, wtsum; rule weights, both connections, NOT, hedges,
0 "don't care"; one to three inputs, one or two outputs), with input rows at MF vertices and
+-1e-9, 1e-7 and 1e-3 beside them, at the range ends, outside the range and uniform in it.
One Octave process per shard evaluates every file (tests/fis/octave_oracle_batch.m); the
library evaluates each with the CLI; every output of every row must agree within 1e-9,
absolute or relative, whichever is larger (NaN only where Octave gives NaN or fails).

Replay a failure with the command the report prints (--seed S --first K --count 1). Each
failing case is written to --failures (default: beside the CTest log) as K.fis, K.fld (the
inputs), K.octave and K.fuzzy (both results) and K.txt (the rows that differ).

What the generator avoids, and why (docs/formats.md, "Octave's toolkit: what the oracle
avoids"), all of it Octave's bugs or gaps, not choices of MATLAB's:
- bisector: the toolkit returns the sample's index, not its x;
- probor: the toolkit has no probor.m (MATLAB has); algebraic_sum, the same s-norm, is used;
- drastic_product / drastic_sum over other than two values: the toolkit's n-ary forms give
  min(x) when max(x) = 1 (and max(x) when min(x) = 0), which is not the t-norm (s-norm) of
  three values, and 0 (1) for one value, where T(x) = x: so these And/Or methods only with
  rules of exactly two antecedents, and drastic_sum aggregation only with exactly two rules;
- a Mamdani FIS with one rule: the toolkit aggregates a 1 x 101 row as a vector, into one
  number (the max of the whole set), so the set becomes constant;
- hamacher_sum as a Sugeno AggMethod: the toolkit merges rules with equal values by its
  two-argument form, (a + b - 2ab) / (1 - ab), which is 0/0 for two weights of 1 (its own
  n-ary form, used for Mamdani aggregation, returns 1 there);
- names with spaces: readfis reads a name up to the first blank.

Rule degrees above 1 (OrMethod 'sum', hamacher_sum and einstein_sum rounded above 1 near 1)
with drastic_product implication and negated Sugeno consequents are drawn: fis-octave
evaluates them as the toolkit does (Semantics::octave, docs/formats.md).
"""

import argparse
import math
import os
import random
import shutil
import subprocess
import sys
import tempfile
import time

T_NORMS = ["min", "prod", "algebraic_product", "bounded_difference", "drastic_product",
           "einstein_product", "hamacher_product"]
S_NORMS = ["max", "algebraic_sum", "bounded_sum", "drastic_sum", "einstein_sum",
           "hamacher_sum", "sum"]
MAMDANI_DEFUZZ = ["centroid", "mom", "som", "lom"]
SUGENO_DEFUZZ = ["wtaver", "wtsum"]
MF_TYPES = ["trimf", "trapmf", "gaussmf", "gauss2mf", "gbellmf", "sigmf", "dsigmf", "psigmf",
            "pimf", "smf", "zmf"]
HEDGE_CODES = ["05", "2", "3", "4"]  # .05 mu^0.5, .2 mu^2, .3 mu^3, .4 mu^4
TOLERANCE = 1e-9
OFFSETS = [0.0, 1e-9, -1e-9, 1e-7, -1e-7, 1e-3, -1e-3]


def number(value):
    """Shortest text that reads back to the same double."""
    text = repr(float(value))
    return text[:-2] if text.endswith(".0") else text


def rounded(rng, value):
    # Few decimals make shared vertices (and so ties between rules) common.
    return round(value, rng.choice([1, 2, 3, 6]))


class Variable:
    def __init__(self, name, lo, hi):
        self.name, self.lo, self.hi = name, lo, hi
        self.mfs = []      # (name, type, params)
        self.points = []   # x positions where an MF has a vertex, knee or centre

    @property
    def width(self):
        return self.hi - self.lo


def sorted_points(rng, var, count, spread=0.2):
    values = sorted(rounded(rng, rng.uniform(var.lo - spread * var.width, var.hi + spread * var.width))
                    for _ in range(count))
    return values


def strictly_increasing(rng, var, count):
    # The toolkit refuses trimf unless a < b < c, trapmf and pimf unless a < b <= c < d
    # (MATLAB allows shoulders, a = b), so the shoulders of its examples reach past the range.
    while True:
        p = sorted_points(rng, var, count)
        if all(x < y for x, y in zip(p, p[1:])):
            return p


def make_mf(rng, var):
    """One MF of a type both Octave and the library evaluate the same way."""
    kind = rng.choice(MF_TYPES)
    w = var.width
    centre = rounded(rng, rng.uniform(var.lo, var.hi))
    if kind == "trimf":
        p = strictly_increasing(rng, var, 3)
        points = p
    elif kind == "trapmf":
        p = strictly_increasing(rng, var, 4)
        if rng.random() < 0.15:
            p[2] = p[1]  # a triangle
        points = p
    elif kind == "gaussmf":
        p = [rounded(rng, rng.uniform(0.03, 0.5) * w) or 0.05 * w, centre]
        points = [centre, centre - p[0], centre + p[0]]
    elif kind == "gauss2mf":
        c1, c2 = sorted_points(rng, var, 2, 0.0)
        s1 = rounded(rng, rng.uniform(0.03, 0.4) * w) or 0.05 * w
        s2 = rounded(rng, rng.uniform(0.03, 0.4) * w) or 0.05 * w
        if rng.random() < 0.2:
            c1, c2 = c2, c1  # Octave's formula holds either way
        p = [s1, c1, s2, c2]
        points = [c1, c2]
    elif kind == "gbellmf":
        a = rounded(rng, rng.uniform(0.05, 0.5) * w) or 0.1 * w
        b = rng.choice([1, 2, 3, 4])  # the toolkit wants an integer (MATLAB does not)
        p = [a, b, centre]
        points = [centre, centre - a, centre + a]
    elif kind == "sigmf":
        a = rounded(rng, rng.choice([-1, 1]) * rng.uniform(1, 30) / w) or 1.0 / w
        p = [a, centre]
        points = [centre]
    elif kind == "dsigmf":
        # Octave's max(0, min(1, s1 - s2)) is the library's |s1 - s2| only where s1 >= s2:
        # equal slopes with the rising sigmoid first (the reader refuses the other cases).
        a = rounded(rng, rng.uniform(1, 30) / w) or 1.0 / w
        c1, c2 = sorted_points(rng, var, 2, 0.0)
        if rng.random() < 0.5:
            p = [a, c1, a, c2]
        else:
            p = [-a, c2, -a, c1]
        points = [c1, c2]
    elif kind == "psigmf":
        a1 = rounded(rng, rng.uniform(1, 30) / w) or 1.0 / w
        a2 = rounded(rng, rng.uniform(1, 30) / w) or 1.0 / w
        c1, c2 = sorted_points(rng, var, 2, 0.0)
        if rng.random() < 0.2:
            a2 = -a2 if rng.random() < 0.5 else a2
        else:
            a2 = -a2
        p = [a1, c1, a2, c2]
        points = [c1, c2]
    elif kind == "pimf":
        p = strictly_increasing(rng, var, 4)
        if rng.random() < 0.15:
            p[2] = p[1]
        points = p + [(p[0] + p[1]) / 2, (p[2] + p[3]) / 2]
    else:  # smf, zmf
        a, b = sorted_points(rng, var, 2)
        if b <= a:
            b = a + 0.05 * w
        p = [a, b]
        points = [a, b, (a + b) / 2]
    return kind, p, points


def make_variable(rng, name, mf_count, mf_prefix):
    lo = rounded(rng, rng.uniform(-100, 100)) if rng.random() < 0.5 else 0.0
    width = rng.choice([1.0, 10.0, 100.0, rounded(rng, rng.uniform(0.5, 300)) or 1.0])
    var = Variable(name, lo, lo + width)
    for m in range(mf_count):
        kind, params, points = make_mf(rng, var)
        var.mfs.append((f"{mf_prefix}{m + 1}", kind, params))
        var.points.extend(points)
    return var


def make_sugeno_output(rng, name, mf_count, input_count):
    lo = rounded(rng, rng.uniform(-10, 10))
    var = Variable(name, lo, lo + rng.choice([1.0, 10.0, 50.0]))
    # Values from a small grid, so that rules with equal consequent values (which Octave
    # merges by AggMethod) are common.
    grid = [rounded(rng, rng.uniform(var.lo, var.hi)) for _ in range(3)]
    for m in range(mf_count):
        if rng.random() < 0.6:
            var.mfs.append((f"c{m + 1}", "constant", [rng.choice(grid)]))
        else:
            coefficients = [rounded(rng, rng.uniform(-2, 2)) for _ in range(input_count + 1)]
            var.mfs.append((f"l{m + 1}", "linear", coefficients))
    return var


def variable_name(rng, prefix, index):
    # Names that are no identifiers are renamed by the reader; the CLI prints the file's own.
    choice = rng.random()
    if choice < 0.15:
        return f"{prefix}-{index}"
    if choice < 0.2:
        return f"{index}{prefix}"
    return f"{prefix}{index}"


def generate(seed, index):
    """The FIS file `index` of the family `seed`, and its input rows."""
    rng = random.Random(f"{seed}:{index}")
    sugeno = rng.random() < 0.45
    n_in = rng.choice([1, 2, 2, 3])
    n_out = rng.choice([1, 1, 2])
    n_rules = rng.randint(1 if sugeno else 2, 6)
    and_method = rng.choice(T_NORMS)
    or_method = rng.choice(S_NORMS)
    # The toolkit's n-ary drastic norms are right for exactly two values only.
    if n_in < 2:
        if and_method == "drastic_product":
            and_method = "min"
        if or_method == "drastic_sum":
            or_method = "max"
    imp_method = rng.choice(T_NORMS)
    agg_method = rng.choice(S_NORMS)
    if not sugeno and agg_method == "drastic_sum" and n_rules != 2:
        agg_method = "max"
    # The toolkit merges equal Sugeno values with the two-argument hamacher_sum, 0/0 at (1, 1).
    if sugeno and agg_method == "hamacher_sum":
        agg_method = "einstein_sum"
    defuzz = rng.choice(SUGENO_DEFUZZ if sugeno else MAMDANI_DEFUZZ)

    inputs = [make_variable(rng, variable_name(rng, "in", i + 1), rng.randint(1, 4), "m")
              for i in range(n_in)]
    if sugeno:
        outputs = [make_sugeno_output(rng, variable_name(rng, "out", o + 1), rng.randint(1, 4), n_in)
                   for o in range(n_out)]
    else:
        outputs = [make_variable(rng, variable_name(rng, "out", o + 1), rng.randint(1, 4), "o")
                   for o in range(n_out)]

    rules = []
    for _ in range(n_rules):
        connection = rng.choice([1, 2])
        drastic = (connection == 1 and and_method == "drastic_product") or \
                  (connection == 2 and or_method == "drastic_sum")
        if drastic:
            used = set(rng.sample(range(n_in), 2))
        else:
            used = {i for i in range(n_in) if rng.random() < 0.75}
            if not used:
                used = {rng.randrange(n_in)}
        antecedent = []
        for i, var in enumerate(inputs):
            if i not in used:
                antecedent.append("0")
                continue
            text = str(rng.randint(1, len(var.mfs)))
            if rng.random() < 0.15:
                text += "." + rng.choice(HEDGE_CODES)
            if rng.random() < 0.2:
                text = "-" + text
            antecedent.append(text)
        consequent = []
        for var in outputs:
            if n_out > 1 and rng.random() < 0.2:
                consequent.append("0")
                continue
            text = str(rng.randint(1, len(var.mfs)))
            if sugeno and rng.random() < 0.15:
                text += "." + rng.choice(HEDGE_CODES)
            if sugeno and rng.random() < 0.15:
                text = "-" + text
            consequent.append(text)
        if all(c == "0" for c in consequent):
            consequent[0] = "1"
        weight = 1.0 if rng.random() < 0.6 else rounded(rng, rng.uniform(0.05, 1.0)) or 0.5
        rules.append(f"{' '.join(antecedent)}, {' '.join(consequent)} ({number(weight)}) : {connection}")

    lines = ["[System]", f"Name='random{index}'", f"Type='{'sugeno' if sugeno else 'mamdani'}'",
             "Version=2.0", f"NumInputs={n_in}", f"NumOutputs={n_out}", f"NumRules={n_rules}",
             f"AndMethod='{and_method}'", f"OrMethod='{or_method}'",
             f"ImpMethod='{imp_method}'", f"AggMethod='{agg_method}'", f"DefuzzMethod='{defuzz}'", ""]
    for section, variables in (("Input", inputs), ("Output", outputs)):
        for k, var in enumerate(variables):
            lines += [f"[{section}{k + 1}]", f"Name='{var.name}'",
                      f"Range=[{number(var.lo)} {number(var.hi)}]", f"NumMFs={len(var.mfs)}"]
            for m, (mf_name, kind, params) in enumerate(var.mfs):
                lines.append(f"MF{m + 1}='{mf_name}':'{kind}',[{' '.join(number(p) for p in params)}]")
            lines.append("")
    lines += ["[Rules]"] + rules
    text = "\n".join(lines) + "\n"

    rows = []
    for _ in range(ROWS_PER_FILE):
        row = []
        for var in inputs:
            pick = rng.random()
            if pick < 0.5 and var.points:
                value = rng.choice(var.points) + rng.choice(OFFSETS)
            elif pick < 0.65:
                value = rng.choice([var.lo, var.hi])
            elif pick < 0.75:
                value = rng.choice([var.lo - rng.uniform(0.01, 0.5) * var.width,
                                    var.hi + rng.uniform(0.01, 0.5) * var.width])
            else:
                value = rng.uniform(var.lo, var.hi)
            row.append(value)
        rows.append(row)
    return text, inputs, outputs, rows


ROWS_PER_FILE = 10


def write_case(directory, index, text, inputs, rows):
    fis = os.path.join(directory, f"{index}.fis")
    with open(fis, "w") as f:
        f.write(text)
    # Octave reads bare rows; the CLI reads FLD, whose header names the inputs by the
    # file's own names.
    with open(os.path.join(directory, f"{index}.rows"), "w") as f:
        for row in rows:
            f.write(" ".join(f"{v:.17g}" for v in row) + "\n")
    with open(os.path.join(directory, f"{index}.fld"), "w") as f:
        f.write(" ".join(v.name for v in inputs) + "\n")
        for row in rows:
            f.write(" ".join(f"{v:.17g}" for v in row) + "\n")
    return fis


def run_octave(octave, batch_script, manifests):
    processes = [subprocess.Popen([octave, "--no-gui", "--quiet", "--norc", batch_script, m],
                                  stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
                 for m in manifests]
    for process in processes:
        output, _ = process.communicate()
        if process.returncode != 0:
            sys.exit(f"octave failed (exit {process.returncode}):\n{output}")


def parse_octave(path, row_count, output_count):
    """Per row: a list of (value or None where evalfis fails, maximum tied within rounding)."""
    results = []
    with open(path) as f:
        lines = f.read().splitlines()
    if lines and lines[0].startswith("readfis-error"):
        return None, lines[0]
    for line in lines:
        values, _, ties = line.partition("|")
        fields = values.split()
        flags = [t == "1" for t in ties.split()] or [False] * len(fields)
        results.append([(None if v == "fails" else float(v), t) for v, t in zip(fields, flags)])
    if len(results) != row_count or any(len(r) != output_count for r in results):
        return None, f"octave wrote {len(results)} rows for {row_count}"
    return results, ""


def agree(a, b):
    if math.isnan(a) or math.isnan(b):
        return math.isnan(a) and math.isnan(b)
    return abs(a - b) <= TOLERANCE * max(1.0, abs(a), abs(b))


def run_library(cli, directory, index, output_count):
    command = [cli, "eval", os.path.join(directory, f"{index}.fis"), "--format", "fis-octave",
               "--data", os.path.join(directory, f"{index}.fld"), "--decimals", "17"]
    result = subprocess.run(command, capture_output=True, text=True)
    if result.returncode != 0:
        return None, result.stderr.strip(), result.stdout
    lines = result.stdout.splitlines()[1:]
    return [[float(v) for v in line.split()[-output_count:]] for line in lines], "", result.stdout


def commit_seed(source_dir):
    try:
        head = subprocess.run(["git", "-C", source_dir, "rev-parse", "HEAD"], capture_output=True,
                              text=True, check=True).stdout.strip()
        return int(head[:12], 16), head[:12]
    except (OSError, subprocess.CalledProcessError, ValueError):
        return 1, "no git"


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--cli", required=True, help="the fuzzy tool")
    parser.add_argument("--octave", default=shutil.which("octave") or "octave")
    parser.add_argument("--seed", type=int, help="default: from the source tree's commit")
    parser.add_argument("--source-dir", default=os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))
    parser.add_argument("--first", type=int, default=0, help="index of the first file")
    parser.add_argument("--count", type=int, default=200, help="number of files")
    parser.add_argument("--rows", type=int, default=10, help="input rows per file")
    parser.add_argument("--jobs", type=int, default=2, help="Octave processes")
    parser.add_argument("--failures", help="folder for failing cases (default: ./fis_octave_oracle_failures)")
    parser.add_argument("--keep", help="write every case into this folder and keep it")
    args = parser.parse_args()

    global ROWS_PER_FILE
    ROWS_PER_FILE = args.rows
    seed, origin = (args.seed, "--seed") if args.seed is not None else commit_seed(args.source_dir)
    print(f"fis octave oracle: seed {seed} ({origin}), files {args.first}..{args.first + args.count - 1}, "
          f"{args.rows} rows each")
    start = time.monotonic()
    work = args.keep or tempfile.mkdtemp(prefix="fis_octave_oracle_")
    os.makedirs(work, exist_ok=True)
    batch_script = os.path.join(os.path.dirname(os.path.abspath(__file__)), "octave_oracle_batch.m")

    cases = {}
    manifests = [os.path.join(work, f"manifest{j}.txt") for j in range(max(1, args.jobs))]
    handles = [open(m, "w") for m in manifests]
    for k, index in enumerate(range(args.first, args.first + args.count)):
        text, inputs, outputs, rows = generate(seed, index)
        fis = write_case(work, index, text, inputs, rows)
        cases[index] = (text, inputs, outputs, rows)
        handles[k % len(handles)].write(
            f"{fis}\t{os.path.join(work, f'{index}.rows')}\t{os.path.join(work, f'{index}.octave')}\n")
    for h in handles:
        h.close()
    generated = time.monotonic()
    run_octave(args.octave, batch_script, manifests)
    octave_done = time.monotonic()

    failures_dir = args.failures or os.path.join(os.getcwd(), "fis_octave_oracle_failures")
    shutil.rmtree(failures_dir, ignore_errors=True)  # an earlier run's cases would mislead
    failing, compared, octave_errors, nan_outputs, tied_outputs = [], 0, 0, 0, 0
    worst = 0.0
    for index, (text, inputs, outputs, rows) in cases.items():
        expected, problem = parse_octave(os.path.join(work, f"{index}.octave"), len(rows), len(outputs))
        actual, error, raw = run_library(args.cli, work, index, len(outputs))
        report = []
        if expected is None:
            report.append(f"Octave: {problem}")
        if actual is None:
            report.append(f"fuzzy: {error}")
        if not report:
            for r, (want, got) in enumerate(zip(expected, actual)):
                compared += 1
                for o, ((a, tied), b) in enumerate(zip(want, got)):
                    where = f"row {r + 1} {rows[r]} output {outputs[o].name}"
                    if a is None:
                        # The toolkit fails where no rule of a Sugeno output fires; NaN here.
                        octave_errors += 1
                        if not math.isnan(b):
                            report.append(f"{where}: Octave fails, fuzzy {b!r}")
                        continue
                    if math.isnan(a):
                        nan_outputs += 1
                    # Compared like any other: which samples equal the maximum depends on
                    # the last bits, and fis-octave computes the toolkit's arithmetic
                    # (Semantics::octave, engine/octave_terms.cpp). Counted, to show they occur.
                    if tied:
                        tied_outputs += 1
                    if not (math.isnan(a) or math.isnan(b)):
                        worst = max(worst, abs(a - b) / max(1.0, abs(a), abs(b)))
                    if not agree(a, b):
                        report.append(f"{where}: Octave {a!r}, fuzzy {b!r}")
        if report:
            failing.append(index)
            os.makedirs(failures_dir, exist_ok=True)
            for suffix in ("fis", "fld", "octave"):
                source = os.path.join(work, f"{index}.{suffix}")
                if os.path.exists(source):
                    shutil.copy(source, os.path.join(failures_dir, f"{index}.{suffix}"))
            with open(os.path.join(failures_dir, f"{index}.fuzzy"), "w") as f:
                f.write(raw)
            with open(os.path.join(failures_dir, f"{index}.txt"), "w") as f:
                f.write("\n".join(report) + "\n")
            print(f"FAIL file {index} ({len(report)} differences), e.g. {report[0]}")
    if not args.keep:
        shutil.rmtree(work, ignore_errors=True)
    elapsed = time.monotonic() - start
    print(f"{args.count} files, {compared} rows; outputs where Octave fails: {octave_errors}, NaN: "
          f"{nan_outputs}, of-maximum outputs with a sample within 1e-9 of the maximum "
          f"(ties decided by the last bits, compared): {tied_outputs}; "
          f"largest relative difference {worst:.3g}; generating {generated - start:.1f} s, "
          f"Octave {octave_done - generated:.1f} s, total {elapsed:.1f} s")
    if failing:
        me = os.path.abspath(__file__)
        print(f"{len(failing)} files disagree; cases in {failures_dir}; replay one with:\n"
              f"  python3 {me} --cli {args.cli} --seed {seed} --rows {args.rows} --first {failing[0]} --count 1")
        return 1
    print("0 disagreements")
    return 0


if __name__ == "__main__":
    sys.exit(main())
