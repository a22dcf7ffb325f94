#!/usr/bin/env python3
"""Runs bench_engines (or reads its JSON output) and prints a Markdown table, ours vs fuzzylite.

Usage:
  scripts/bench_table.py [--binary build-bench/bench/bench_engines] [--save out.json]
                         [--time cpu|real] [-- extra benchmark arguments]
  scripts/bench_table.py --json results.json

The binary is run with --benchmark_format=json --benchmark_repetitions=5
--benchmark_report_aggregates_only=true; the table shows the medians of the repetitions.
Benchmarks are paired by name: "<family>/ours" and "<family>/fuzzylite".
Python 3 standard library only.
"""

import argparse
import json
import os
import platform
import subprocess
import sys

REPETITIONS = 5
TO_NS = {"ns": 1.0, "us": 1e3, "ms": 1e6, "s": 1e9}


def run_benchmark(binary, extra_args):
    command = [binary, "--benchmark_format=json",
               f"--benchmark_repetitions={REPETITIONS}",
               "--benchmark_report_aggregates_only=true", *extra_args]
    print("running: " + " ".join(command), file=sys.stderr)
    # The binary writes its output check to stderr; pass it through so the user sees it.
    result = subprocess.run(command, stdout=subprocess.PIPE, text=True, check=False)
    if result.returncode != 0:
        sys.exit(f"bench_table: {binary} exited with status {result.returncode}")
    return result.stdout


def medians(report, time_field):
    """{family: {side: ns per evaluation}} from the median aggregates (or single runs)."""
    table = {}
    has_aggregates = any(b.get("run_type") == "aggregate" for b in report["benchmarks"])
    for bench in report["benchmarks"]:
        if has_aggregates and bench.get("aggregate_name") != "median":
            continue
        name = bench.get("run_name", bench["name"])
        family, _, side = name.rpartition("/")
        if not family:
            continue
        ns = bench[time_field] * TO_NS[bench.get("time_unit", "ns")]
        table.setdefault(family, {})[side] = ns
    return table


def cell(ns):
    if ns is None:
        return "n/a"
    return f"{ns:,.0f}" if ns >= 100 else f"{ns:.1f}"


def cpu_model():
    try:
        out = subprocess.run(["lscpu"], stdout=subprocess.PIPE, stderr=subprocess.DEVNULL,
                             text=True, check=False).stdout
        for line in out.splitlines():
            if line.startswith("Model name:"):
                return line.split(":", 1)[1].strip()
    except OSError:
        pass
    try:
        with open("/proc/cpuinfo", encoding="utf-8") as cpuinfo:
            for line in cpuinfo:
                if line.startswith("model name"):
                    return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or "unknown"


def size_text(size_bytes):
    if size_bytes >= 1 << 20 and size_bytes % (1 << 20) == 0:
        return f"{size_bytes >> 20} MiB"
    if size_bytes >= 1 << 10:
        return f"{size_bytes >> 10} KiB"
    return f"{size_bytes} B"


def machine_lines(context, from_file):
    caches = ", ".join(
        f"L{c['level']} {c['type'].lower()} {size_text(c['size'])}"
        + (f" (x{c['num_sharing']} shared)" if c.get("num_sharing", 1) > 1 else "")
        for c in context.get("caches", []))
    load = context.get("load_avg")
    lines = [
        f"- CPU: {cpu_model()}" + (" (of the machine running this script)" if from_file else ""),
        f"- {context.get('num_cpus', '?')} CPUs at {context.get('mhz_per_cpu', '?')} MHz"
        + f"; caches: {caches or 'not reported by the OS'}",
        f"- `uname -a`: {' '.join(os.uname())}" + (" (this machine)" if from_file else ""),
        f"- run: {context.get('date', '?')} on {context.get('host_name', '?')}"
        + (f", load average {', '.join(f'{x:.2f}' for x in load)}" if load else ""),
        f"- Google Benchmark library build type: {context.get('library_build_type', '?')}",
    ]
    if context.get("cpu_scaling_enabled"):
        lines.append("- CPU frequency scaling is enabled: timings are noisier")
    return lines


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    source = parser.add_mutually_exclusive_group()
    default_binary = os.path.join(os.path.dirname(os.path.abspath(__file__)), os.pardir,
                                  "build-bench", "bench", "bench_engines")
    source.add_argument("--binary", default=os.path.normpath(default_binary),
                        help="benchmark executable to run (default: %(default)s)")
    source.add_argument("--json", help="read this benchmark JSON file instead of running")
    parser.add_argument("--save", help="also write the raw benchmark JSON to this file")
    parser.add_argument("--time", choices=("cpu", "real"), default="cpu",
                        help="which time to tabulate (default: cpu; on a loaded machine the "
                             "wall-clock time includes time the process was not running)")
    parser.add_argument("extra", nargs="*", help="extra arguments for the benchmark binary")
    args = parser.parse_args()

    if args.json:
        with open(args.json, encoding="utf-8") as file:
            text = file.read()
    else:
        text = run_benchmark(args.binary, args.extra)
    if args.save:
        with open(args.save, "w", encoding="utf-8") as file:
            file.write(text)
    report = json.loads(text)

    field = "cpu_time" if args.time == "cpu" else "real_time"
    table = medians(report, field)
    repetitions = report["benchmarks"][0].get("repetitions", 1) if report["benchmarks"] else 0
    print("| benchmark | ours ns/eval | fuzzylite ns/eval | speed-up (fuzzylite / ours) |")
    print("|---|---:|---:|---:|")
    for family, sides in table.items():
        ours = sides.get("ours")
        theirs = sides.get("fuzzylite")
        ratio = f"{theirs / ours:.1f}x" if ours and theirs else "n/a"
        print(f"| {family} | {cell(ours)} | {cell(theirs)} | {ratio} |")
    print()
    print(f"Median {args.time.upper()} time of {repetitions} repetitions.")
    print()
    for line in machine_lines(report.get("context", {}), bool(args.json)):
        print(line)


if __name__ == "__main__":
    main()
