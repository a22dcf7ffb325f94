#!/usr/bin/env python3
"""Runs bench_engines (or reads its JSON output) and prints a Markdown table, ours vs fuzzylite.

Usage:
  scripts/bench_table.py [--binary build-bench/bench/bench_engines] [--save out.json]
                         [--time cpu|real] [--plot docs/images/scaling.svg]
                         [--output tables.md] [-- extra benchmark arguments]
  scripts/bench_table.py --json results.json [--plot ...]

Prints, in Markdown: ours vs fuzzylite per rule base, the batch rates (evaluations per
second, and per core), the centroid error table the binary prints on stderr (when it is
run here), and the scaling family; --plot writes the scaling family as a log-log SVG.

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
    # The binary writes its output check and the centroid error table to stderr; pass it
    # through so the user sees it, and keep the table.
    result = subprocess.run(command, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                            check=False)
    sys.stderr.write(result.stderr)
    if result.returncode != 0:
        sys.exit(f"bench_table: {binary} exited with status {result.returncode}")
    return result.stdout, error_table(result.stderr)


def error_table(stderr):
    lines = stderr.splitlines()
    if "centroid-errors-begin" not in lines or "centroid-errors-end" not in lines:
        return []
    return lines[lines.index("centroid-errors-begin") + 1:lines.index("centroid-errors-end")]


def medians(report, time_field):
    """({family: {side: ns per evaluation}}, {batch name: benchmark}) from the median
    aggregates (or single runs)."""
    table = {}
    batches = {}
    has_aggregates = any(b.get("run_type") == "aggregate" for b in report["benchmarks"])
    for bench in report["benchmarks"]:
        if has_aggregates and bench.get("aggregate_name") != "median":
            continue
        name = bench.get("run_name", bench["name"])
        if "/ours_batch/" in name:
            batches[name.replace("/real_time", "")] = bench
            continue
        family, _, side = name.rpartition("/")
        if not family:
            continue
        ns = bench[time_field] * TO_NS[bench.get("time_unit", "ns")]
        table.setdefault(family, {})[side] = ns
    return table, batches


def scaling_points(table):
    """[(rules, inputs, ours ns, fuzzylite ns)] of the BM_Scaling family, by rule count."""
    points = []
    for family, sides in table.items():
        if not family.startswith("BM_Scaling/"):
            continue
        fields = dict(part.split(":") for part in family.split("/")[1:])
        points.append((int(fields["rules"]), int(fields["inputs"]), sides.get("ours"),
                       sides.get("fuzzylite")))
    return sorted(points)


def scaling_svg(points):
    """A log-log plot of ns/evaluation against rule count, ours and fuzzylite."""
    import math
    width, height, left, right, top, bottom = 640, 420, 70, 150, 30, 50
    xs = [p[0] for p in points]
    ys = [v for p in points for v in p[2:] if v]
    x_lo, x_hi = math.floor(math.log10(min(xs))), math.ceil(math.log10(max(xs)))
    y_lo, y_hi = math.floor(math.log10(min(ys))), math.ceil(math.log10(max(ys)))
    x_hi = max(x_hi, x_lo + 1)
    y_hi = max(y_hi, y_lo + 1)

    def px(x):
        return left + (math.log10(x) - x_lo) / (x_hi - x_lo) * (width - left - right)

    def py(y):
        return height - bottom - (math.log10(y) - y_lo) / (y_hi - y_lo) * (height - top - bottom)

    out = [f'<svg xmlns="http://www.w3.org/2000/svg" width="{width}" height="{height}" '
           f'font-family="sans-serif" font-size="12">',
           f'<rect width="{width}" height="{height}" fill="white"/>']
    for e in range(x_lo, x_hi + 1):
        x = px(10 ** e)
        out.append(f'<line x1="{x:.1f}" y1="{top}" x2="{x:.1f}" y2="{height - bottom}" stroke="#ddd"/>')
        out.append(f'<text x="{x:.1f}" y="{height - bottom + 16}" text-anchor="middle">{10 ** e:,}</text>')
    for e in range(y_lo, y_hi + 1):
        y = py(10 ** e)
        out.append(f'<line x1="{left}" y1="{y:.1f}" x2="{width - right}" y2="{y:.1f}" stroke="#ddd"/>')
        out.append(f'<text x="{left - 6}" y="{y + 4:.1f}" text-anchor="end">{10 ** e:,}</text>')
    out.append(f'<rect x="{left}" y="{top}" width="{width - left - right}" '
               f'height="{height - top - bottom}" fill="none" stroke="black"/>')
    out.append(f'<text x="{(left + width - right) / 2}" y="{height - 12}" text-anchor="middle">'
               'rules in the base (log)</text>')
    out.append(f'<text transform="translate(16 {(top + height - bottom) / 2}) rotate(-90)" '
               'text-anchor="middle">ns per evaluation (log)</text>')
    for index, (label, colour) in enumerate((("ours", "#1f77b4"), ("fuzzylite", "#d62728"))):
        series = [(p[0], p[2 + index]) for p in points if p[2 + index]]
        path = " ".join(f"{px(x):.1f},{py(y):.1f}" for x, y in series)
        out.append(f'<polyline points="{path}" fill="none" stroke="{colour}" stroke-width="2"/>')
        for x, y in series:
            out.append(f'<circle cx="{px(x):.1f}" cy="{py(y):.1f}" r="3.5" fill="{colour}"/>')
        ly = top + 20 + 20 * index
        out.append(f'<line x1="{width - right + 15}" y1="{ly}" x2="{width - right + 40}" y2="{ly}" '
                   f'stroke="{colour}" stroke-width="2"/>')
        out.append(f'<text x="{width - right + 46}" y="{ly + 4}">{label}</text>')
    out.append("</svg>")
    return "\n".join(out) + "\n"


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
    parser.add_argument("--plot", help="write the scaling family as a log-log SVG to this file")
    parser.add_argument("--output", help="also write the Markdown tables to this file")
    parser.add_argument("extra", nargs="*", help="extra arguments for the benchmark binary")
    args = parser.parse_args()

    stderr_table = []
    if args.json:
        with open(args.json, encoding="utf-8") as file:
            text = file.read()
    else:
        text, stderr_table = run_benchmark(args.binary, args.extra)
    if args.save:
        with open(args.save, "w", encoding="utf-8") as file:
            file.write(text)
    report = json.loads(text)

    field = "cpu_time" if args.time == "cpu" else "real_time"
    table, batches = medians(report, field)
    repetitions = report["benchmarks"][0].get("repetitions", 1) if report["benchmarks"] else 0
    lines = ["| benchmark | ours ns/eval | fuzzylite ns/eval | speed-up (fuzzylite / ours) |",
             "|---|---:|---:|---:|"]
    for family, sides in table.items():
        if family.startswith("BM_Scaling/"):
            continue
        ours = sides.get("ours")
        theirs = sides.get("fuzzylite")
        ratio = f"{theirs / ours:.0f}x" if ours and theirs else "n/a"
        lines.append(f"| {family} | {cell(ours)} | {cell(theirs)} | {ratio} |")
    lines += ["", f"Median {args.time.upper()} time of {repetitions} repetitions.", ""]
    if batches:
        lines += ["| batch (`evaluate_batch`, 100,000 rows) | threads | evaluations/s | per core |",
                  "|---|---:|---:|---:|"]
        for name, bench in batches.items():
            family, _, threads = name.partition("/ours_batch/threads:")
            rate = bench.get("items_per_second", 0.0)
            per_core = bench.get("per_core", rate / max(int(threads), 1))
            lines.append(f"| {family} | {threads} | {rate / 1e6:.2f} M | {per_core / 1e6:.2f} M |")
        lines += ["", "Batch rates from wall-clock time (the threads run at once).", ""]
    if stderr_table:
        lines += stderr_table + [""]
    points = scaling_points(table)
    if points:
        lines += ["| rules | inputs | ours ns/eval | fuzzylite ns/eval | speed-up |",
                  "|---:|---:|---:|---:|---:|"]
        for rules, inputs, ours, theirs in points:
            ratio = f"{theirs / ours:.0f}x" if ours and theirs else "n/a"
            lines.append(f"| {rules:,} | {inputs} | {cell(ours)} | {cell(theirs)} | {ratio} |")
        lines.append("")
        if args.plot:
            with open(args.plot, "w", encoding="utf-8") as file:
                file.write(scaling_svg(points))
            lines += [f"Scaling plot written to `{args.plot}`.", ""]
    lines += machine_lines(report.get("context", {}), bool(args.json))
    output = "\n".join(lines) + "\n"
    sys.stdout.write(output)
    if args.output:
        with open(args.output, "w", encoding="utf-8") as file:
            file.write(output)


if __name__ == "__main__":
    main()
