"""fuzzyengine.marine: the MVFF navigator's simulator and seeded random-encounter sweeps.

``simulate`` runs one scenario (docs/marine.md) as ``mvff simulate`` does; ``sweep`` runs the
encounters of ``mvff sweep`` and returns its CSV rows as NumPy columns; ``sweep_dask`` shards a
sweep over a dask.distributed cluster and gathers the same rows bit for bit, however it is
split and whichever workers die on the way.
"""

import json as _json
import os as _os
from collections import namedtuple as _namedtuple

import numpy as _np

from . import _marine

__all__ = ["Simulation", "SweepResult", "simulate", "random_encounter", "sweep", "sweep_dask", "sweep_shard",
           "sweep_csv", "read_sweep_csv", "merge_rows", "sweep_summary", "ROW_COLUMNS", "ORACLE_COLUMNS"]

#: The columns of a sweep's rows, in ``mvff sweep --out`` order.
ROW_COLUMNS = ("index", "obstacles", "min_distance_nm", "collision", "clear_of_safety_radius", "reached_goal",
               "time_min", "path_length_nm", "max_cross_track_nm", "avoidance_time_min", "heading_span_deg", "finite",
               "max_port_alteration_deg", "max_starboard_alteration_deg", "forbidden_port_alteration_deg",
               "last_resort_port_alteration_deg", "ruled_out_port_alteration_deg")

Simulation = _namedtuple("Simulation", ["summary", "trajectory"])
Simulation.__doc__ = """One run: ``summary`` is the dict of ``mvff simulate``'s summary.json; ``trajectory``
the columns of its trajectory.csv (a pandas DataFrame when pandas is installed, else a dict of
NumPy arrays)."""

SweepResult = _namedtuple("SweepResult", ["rows", "summary", "wall_seconds", "threads"])
SweepResult.__doc__ = """A sweep: ``rows`` a dict of NumPy columns (ROW_COLUMNS), one entry per encounter in
index order, equal to ``mvff sweep --out``'s CSV; ``summary`` the dict of its --summary JSON."""

#: The avoidability oracle's columns, after ROW_COLUMNS when the sweep ran it (``oracle=True``).
ORACLE_COLUMNS = ("oracle_best_cpa_nm", "oracle_avoidable", "oracle_safety_achievable", "oracle_no_manoeuvre_cpa_nm",
                  "oracle_detection_min", "oracle_turn_deg", "oracle_hold_min")

_DEFAULTS = dict(duration_min=60.0, track_length_nm=13.0, track_keeping_rules="track_keeping.json",
                 collision_avoidance_rules="collision_avoidance_colreg.json", oracle=False)


def _frame(columns):
    columns = {k: (_np.array(v) if isinstance(v, list) else v) for k, v in columns.items()}
    try:
        import pandas
    except ImportError:
        return columns
    return pandas.DataFrame(columns)


def simulate(scenario, as_frame=None):
    """simulate(scenario, as_frame=None) -> Simulation(summary, trajectory)

    Runs a scenario: a path to a scenario file, or a dict in the scenario format
    (docs/marine.md; relative rule file names are looked up as for a file in the current
    folder). ``summary`` equals ``mvff simulate``'s summary.json; ``trajectory`` holds the
    columns of its trajectory.csv (full doubles where the CSV has 10 digits), as a pandas
    DataFrame when pandas is installed (``as_frame=False``: always a dict of arrays).
    A bad scenario or rule file raises fuzzyengine.FuzzyError with mvff's message.
    """
    if isinstance(scenario, dict):
        summary, columns = _marine.simulate_text(_json.dumps(scenario), "<dict>", _os.getcwd())
    else:
        summary, columns = _marine.simulate_file(_os.fspath(scenario))
    if as_frame is False:
        trajectory = {k: (_np.array(v) if isinstance(v, list) else v) for k, v in columns.items()}
    else:
        trajectory = _frame(columns)
    return Simulation(_json.loads(summary), trajectory)


def random_encounter(seed, index, duration_min=60.0, track_length_nm=13.0,
                     track_keeping_rules="track_keeping.json", collision_avoidance_rules="collision_avoidance_colreg.json"):
    """random_encounter(seed, index, ...) -> dict

    Encounter ``index`` of the sweep with ``seed`` (the same one ``mvff sweep`` and ``sweep``
    run) as a scenario dict; ``simulate(random_encounter(s, i))`` gives row i of that sweep."""
    return _json.loads(_marine.random_encounter(seed, index, duration_min, track_length_nm,
                                                track_keeping_rules, collision_avoidance_rules))


def sweep(n, seed=1, threads=0, first=0, progress=None, **settings):
    """sweep(n, seed=1, threads=0, first=0, progress=None, duration_min=60, track_length_nm=13,
    track_keeping_rules=..., collision_avoidance_rules=..., oracle=False) -> SweepResult

    Runs encounters ``first .. first + n - 1`` of the sweep with ``seed`` on ``threads``
    threads (0: all cores), as ``mvff sweep`` does; the rows do not depend on the thread
    count, and ``first`` runs a shard of a larger sweep. ``oracle=True`` also runs the
    avoidability oracle (``mvff sweep --oracle``; its columns are ORACLE_COLUMNS).
    ``progress(done)`` is called about every 0.2 s with the count finished. The GIL is
    released while it runs.
    """
    unknown = set(settings) - set(_DEFAULTS)
    if unknown:
        raise TypeError("sweep() got unknown settings: " + ", ".join(sorted(unknown)))
    s = dict(_DEFAULTS, **settings)
    rows, wall, used, navigator_cpu, oracle_cpu = _marine.sweep(
        n, seed, threads, first, s["duration_min"], s["track_length_nm"], s["track_keeping_rules"],
        s["collision_avoidance_rules"], bool(s["oracle"]), progress)
    return SweepResult(rows, sweep_summary(rows, wall, used, navigator_cpu, oracle_cpu), wall, used)


def sweep_shard(n, k, shards):
    """sweep_shard(n, k, shards) -> (first, count): shard k (1-based) of ``shards`` as
    ``mvff sweep --shard k/shards`` runs it."""
    return _marine.sweep_shard(n, k, shards)


def sweep_csv(rows):
    """sweep_csv(rows) -> str: the rows as ``mvff sweep --out`` writes them."""
    return _marine.sweep_csv(rows)


def read_sweep_csv(path_or_text):
    """read_sweep_csv(path_or_text) -> rows: rows from ``mvff sweep --out`` CSV (a path or the text)."""
    if "\n" in path_or_text:
        return _marine.read_sweep_csv(path_or_text, "<string>")
    with open(path_or_text, "rb") as file:
        return _marine.read_sweep_csv(file.read(), _os.fspath(path_or_text))


def merge_rows(parts, n):
    """merge_rows(parts, n) -> rows: several shards' rows as the one sweep of ``n`` encounters
    (sorted by index; raises FuzzyError naming a missing or repeated index)."""
    parts = [p for p in parts if len(p["index"])] or [{c: [] for c in ROW_COLUMNS}]
    columns = ROW_COLUMNS + (ORACLE_COLUMNS if ORACLE_COLUMNS[0] in parts[0] else ())
    for p in parts:
        if (ORACLE_COLUMNS[0] in p) != (ORACLE_COLUMNS[0] in parts[0]):
            raise ValueError("shards differ: only some have the oracle's columns (run with and without oracle)")
    joined = {c: _np.concatenate([_np.asarray(p[c]) for p in parts]) for c in columns}
    return _marine.merge_rows(joined, n)


def sweep_summary(rows, wall_seconds=0.0, threads=0, navigator_cpu_seconds=0.0, oracle_cpu_seconds=0.0):
    """sweep_summary(rows, wall_seconds=0, threads=0, navigator_cpu_seconds=0, oracle_cpu_seconds=0) -> dict:
    the aggregate as ``mvff sweep --summary`` writes it (shares, percentiles, histogram, the
    oracle's figures when the rows have its columns, and the timing given)."""
    return _json.loads(_marine.sweep_summary(rows, wall_seconds, threads, navigator_cpu_seconds,
                                             oracle_cpu_seconds)[0])


def _shard(seed, first, count, threads, settings):
    # A pure function of its arguments: any worker may run it, any number of times (the CPU
    # times are measurements, not part of the result that must not change).
    s = dict(_DEFAULTS, **settings)
    rows, _, _, navigator_cpu, oracle_cpu = _marine.sweep(
        count, seed, threads, first, s["duration_min"], s["track_length_nm"], s["track_keeping_rules"],
        s["collision_avoidance_rules"], bool(s["oracle"]), None)
    return rows, navigator_cpu, oracle_cpu


def sweep_dask(client, n, seed=1, chunk=1000, threads_per_task=1, progress=True, **settings):
    """sweep_dask(client, n, seed=1, chunk=1000, threads_per_task=1, progress=True, **settings) -> SweepResult

    Runs the sweep of ``n`` encounters with ``seed`` on a dask.distributed cluster: one task
    per ``chunk`` consecutive indices, each a pure function of (seed, first, count), so the
    gathered rows equal ``sweep(n, seed)``'s bit for bit whatever the chunking, and a task
    lost with a dead worker is simply run again elsewhere. ``progress``: True prints a line
    per finished shard to stderr, a callable is called as progress(done_encounters, n).
    ``settings`` as for sweep(). The summary's timing is the wall time of the whole run.
    """
    import sys
    import time
    from distributed import as_completed

    if chunk < 1:
        raise ValueError("chunk must be >= 1")
    unknown = set(settings) - set(_DEFAULTS)
    if unknown:
        raise TypeError("sweep_dask() got unknown settings: " + ", ".join(sorted(unknown)))
    s = dict(_DEFAULTS, **settings)
    start = time.perf_counter()
    futures = {}
    for first in range(0, n, chunk):
        count = min(chunk, n - first)
        # pure=True keys the task by its arguments: resubmitting the same shard reuses it.
        future = client.submit(_shard, seed, first, count, threads_per_task, s, pure=True)
        futures[future] = count
    parts = []
    navigator_cpu = oracle_cpu = 0.0
    done = 0
    for future in as_completed(list(futures)):
        rows, shard_navigator, shard_oracle = future.result()
        parts.append(rows)
        navigator_cpu += shard_navigator
        oracle_cpu += shard_oracle
        done += futures[future]
        if callable(progress):
            progress(done, n)
        elif progress:
            print("sweep_dask: %d / %d encounters (%d / %d shards)" % (done, n, len(parts), len(futures)),
                  file=sys.stderr, flush=True)
    rows = merge_rows(parts, n)
    wall = time.perf_counter() - start
    workers = len(client.scheduler_info().get("workers", {}))
    return SweepResult(rows, sweep_summary(rows, wall, workers * threads_per_task, navigator_cpu, oracle_cpu), wall,
                       workers * threads_per_task)
