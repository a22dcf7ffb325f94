"""fuzzyengine.marine against the mvff tool: simulate on the paper's scenarios, random
encounters, sweeps and their shards, and the errors."""

import csv
import io
import json

import numpy as np
import pytest

import fuzzyengine

marine = pytest.importorskip("fuzzyengine.marine")  # FUZZY_BUILD_MARINE=OFF: nothing to test
from conftest import HOSTILE, SCENARIOS, run

PAPER = sorted(SCENARIOS.glob("*.json"))
SHORT = dict(duration_min=20.0)  # short runs keep the suite fast; the code path is the same


def columns(rows):
    return rows if isinstance(rows, dict) else {c: rows[c].to_numpy() for c in rows.columns}


@pytest.mark.parametrize("scenario", PAPER, ids=lambda p: p.stem)
def test_simulate_equals_mvff_simulate(mvff, tmp_path, scenario):
    status, _, err = run([mvff, "simulate", scenario, "--out", tmp_path])
    assert status == 0, err
    result = marine.simulate(scenario)
    assert result.summary == json.loads((tmp_path / "summary.json").read_text())
    # The trajectory: every column of trajectory.csv, which prints 10 significant digits.
    with open(tmp_path / "trajectory.csv") as f:
        table = list(csv.reader(f))
    header, body = table[0], table[1:]
    trajectory = columns(result.trajectory)
    assert list(trajectory) == header
    for j, name in enumerate(header):
        values = trajectory[name]
        assert len(values) == len(body)
        if values.dtype.kind == "f":
            text = ["%.10g" % v for v in values]
        else:
            text = [str(v) for v in values]
        assert text == [row[j] for row in body], name


def test_simulate_a_dict_and_its_errors(mvff, tmp_path):
    scenario = json.loads((SCENARIOS / "C1-head-on.json").read_text())
    by_dict = marine.simulate(scenario, as_frame=False)
    by_file = marine.simulate(SCENARIOS / "C1-head-on.json", as_frame=False)
    assert by_dict.summary == by_file.summary
    assert all(np.array_equal(by_dict.trajectory[c], by_file.trajectory[c]) for c in by_file.trajectory)
    assert isinstance(by_dict.trajectory["time_min"], np.ndarray)
    with pytest.raises(fuzzyengine.FuzzyError, match=r"^<dict>:/own_ship: missing required object"):
        marine.simulate({"waypoints": [[1, 0]]})
    # A bad file: mvff's message after "mvff: error: ".
    for bad in sorted((HOSTILE / "scenario").glob("*.json"))[:12]:
        status, _, err = run([mvff, "simulate", bad, "--out", tmp_path / "x"], errors="backslashreplace")
        if status != 2:
            continue  # a scenario that loads (kind scenario-loads)
        with pytest.raises(fuzzyengine.FuzzyError) as raised:
            marine.simulate(bad)
        assert "mvff: error: " + str(raised.value) + "\n" == err


def test_random_encounters_are_the_sweep_rows(mvff, tmp_path):
    rows = marine.sweep(6, seed=9, **SHORT).rows
    for i in range(6):
        scenario = marine.random_encounter(9, i, **SHORT)
        assert scenario["name"] == "sweep-%d" % i
        assert 1 <= len(scenario["obstacles"]) <= 3
        s = marine.simulate(scenario).summary
        assert s["min_distance_nm"] == rows["min_distance_nm"][i]
        assert s["time_min"] == rows["time_min"][i]
        assert s["path_length_nm"] == rows["path_length_nm"][i]
        assert s["heading_span_deg"] == rows["heading_span_deg"][i]
        assert len(scenario["obstacles"]) == rows["obstacles"][i]
    assert marine.random_encounter(9, 0, **SHORT) != marine.random_encounter(10, 0, **SHORT)


def test_sweep_equals_mvff_sweep(mvff, tmp_path):
    status, _, err = run([mvff, "sweep", "-n", 24, "--seed", 4, "--duration", 20, "-j", 2,
                          "--out", tmp_path / "rows.csv", "--summary", tmp_path / "summary.json"])
    assert status == 0, err
    text = (tmp_path / "rows.csv").read_text()
    progress = []
    result = marine.sweep(24, seed=4, threads=2, progress=progress.append, **SHORT)
    assert marine.sweep_csv(result.rows) == text
    assert list(result.rows) == list(marine.ROW_COLUMNS)
    # The CSV holds every digit: reading it gives the same doubles.
    again = marine.read_sweep_csv(text)
    for c in marine.ROW_COLUMNS:
        assert again[c].tobytes() == result.rows[c].tobytes(), c
    assert result.rows["collision"].dtype == np.bool_
    expected = json.loads((tmp_path / "summary.json").read_text())
    timing = ("threads", "wall_seconds", "scenarios_per_second", "navigator_cpu_seconds")
    assert {k: v for k, v in result.summary.items() if k not in timing} == \
        {k: v for k, v in expected.items() if k not in timing}
    assert progress and progress[-1] == 24 and progress == sorted(progress)
    # One thread, other rows: still the same rows.
    one = marine.sweep(24, seed=4, threads=1, **SHORT)
    assert marine.sweep_csv(one.rows) == text


def test_shards_merge_into_the_unsharded_sweep(mvff, tmp_path):
    n = 17
    status, _, err = run([mvff, "sweep", "-n", n, "--seed", 2, "--duration", 20, "--out", tmp_path / "all.csv",
                          "--summary", tmp_path / "all.json"])
    assert status == 0, err
    whole = (tmp_path / "all.csv").read_text()
    shards = 5
    files = []
    parts = []
    for k in range(1, shards + 1):
        first, count = marine.sweep_shard(n, k, shards)
        path = tmp_path / ("s%d.csv" % k)
        status, _, err = run([mvff, "sweep", "-n", n, "--seed", 2, "--duration", 20, "--shard", "%d/%d" % (k, shards),
                              "--out", path])
        assert status == 0, err
        shard = marine.read_sweep_csv(str(path))
        assert list(shard["index"]) == list(range(first, first + count))
        python_shard = marine.sweep(count, seed=2, first=first, **SHORT).rows
        assert marine.sweep_csv(python_shard) == path.read_text()
        files.append(path)
        parts.append(shard)
    assert sum(len(p["index"]) for p in parts) == n
    # mvff sweep-merge, shards in any order: the unsharded CSV byte for byte.
    status, out, err = run([mvff, "sweep-merge", *reversed(files), "-n", n, "--out", tmp_path / "merged.csv",
                            "--summary", tmp_path / "merged.json"])
    assert status == 0, err
    assert (tmp_path / "merged.csv").read_text() == whole
    timing = ("threads", "wall_seconds", "scenarios_per_second", "navigator_cpu_seconds")
    merged = json.loads((tmp_path / "merged.json").read_text())
    expected = json.loads((tmp_path / "all.json").read_text())
    assert {k: v for k, v in merged.items() if k not in timing} == {k: v for k, v in expected.items() if k not in timing}
    assert marine.sweep_csv(marine.merge_rows(parts[::-1], n)) == whole
    # A missing or repeated shard is an error naming the encounter.
    status, _, err = run([mvff, "sweep-merge", files[0], files[2], "-n", n])
    assert status == 2 and "encounter %d is missing" % marine.sweep_shard(n, 2, shards)[0] in err
    with pytest.raises(fuzzyengine.FuzzyError, match="appears twice"):
        marine.merge_rows(parts + parts[:1], n)
    with pytest.raises(fuzzyengine.FuzzyError, match="is missing"):
        marine.merge_rows(parts[:-1], n)
    with pytest.raises(fuzzyengine.FuzzyError, match="beyond the sweep's 16 encounters"):
        marine.merge_rows(parts, n - 1)


def test_shard_ranges_cover_every_index_once():
    for n in (0, 1, 5, 17, 1000, 2**40 + 3):
        for shards in (1, 2, 3, 7, 64):
            ranges = [marine.sweep_shard(n, k, shards) for k in range(1, shards + 1)]
            assert ranges[0][0] == 0
            assert all(a[0] + a[1] == b[0] for a, b in zip(ranges, ranges[1:]))
            assert ranges[-1][0] + ranges[-1][1] == n
            assert max(c for _, c in ranges) - min(c for _, c in ranges) <= 1
    for bad in ((0, 3), (4, 3), (1, 0)):
        with pytest.raises(fuzzyengine.FuzzyError, match="expected K/N with 1 <= K <= N"):
            marine.sweep_shard(10, *bad)


def test_bad_shard_arguments_and_csv(mvff, tmp_path):
    for shard in ("3", "0/2", "a/b", "2/1", "1/2/3"):
        status, _, err = run([mvff, "sweep", "-n", 4, "--shard", shard])
        assert status == 2 and "expected K/N" in err, (shard, err)
    bad = tmp_path / "bad.csv"
    header, row = marine.sweep_csv(marine.sweep(1, seed=1, duration_min=1).rows).splitlines()
    fields = row.split(",")
    fields[marine.ROW_COLUMNS.index("finite")] = "x"  # a boolean column that is not 0 or 1
    bad.write_text(header + "\n" + ",".join(fields) + "\n")
    status, _, err = run([mvff, "sweep-merge", bad, "-n", 1])
    assert status == 2
    with pytest.raises(fuzzyengine.FuzzyError) as raised:
        marine.read_sweep_csv(str(bad))
    assert "mvff: error: " + str(raised.value) + "\n" == err
    assert raised.value.location == "line 2"
    with pytest.raises(fuzzyengine.FuzzyError, match="line 1: expected the header"):
        marine.read_sweep_csv("a,b\n1,2\n")
    with pytest.raises(ValueError, match="lack the column 'ruled_out_port_alteration_deg'"):
        marine.sweep_csv({c: [] for c in marine.ROW_COLUMNS[:-1]})


def test_oracle_sweeps_and_their_shards(mvff, tmp_path):
    n = 6
    status, _, err = run([mvff, "sweep", "-n", n, "--seed", 8, "--duration", 20, "--oracle",
                          "--out", tmp_path / "all.csv", "--summary", tmp_path / "all.json"])
    assert status == 0, err
    whole = (tmp_path / "all.csv").read_text()
    result = marine.sweep(n, seed=8, oracle=True, **SHORT)
    assert list(result.rows) == list(marine.ROW_COLUMNS + marine.ORACLE_COLUMNS)
    assert marine.sweep_csv(result.rows) == whole
    assert marine.sweep_csv(marine.read_sweep_csv(whole)) == whole
    expected = json.loads((tmp_path / "all.json").read_text())
    assert result.summary["oracle"]["encounters"] == n
    assert {k: v for k, v in result.summary["oracle"].items() if "cpu" not in k} == \
        {k: v for k, v in expected["oracle"].items() if "cpu" not in k}
    files = []
    for k in (1, 2):
        path = tmp_path / ("s%d.csv" % k)
        status, _, err = run([mvff, "sweep", "-n", n, "--seed", 8, "--duration", 20, "--oracle",
                              "--shard", "%d/2" % k, "--out", path])
        assert status == 0, err
        files.append(path)
    status, _, err = run([mvff, "sweep-merge", *files, "-n", n, "--out", tmp_path / "merged.csv",
                          "--summary", tmp_path / "merged.json"])
    assert status == 0, err
    assert (tmp_path / "merged.csv").read_text() == whole
    merged = json.loads((tmp_path / "merged.json").read_text())
    assert {k: v for k, v in merged["oracle"].items() if "cpu" not in k} == \
        {k: v for k, v in expected["oracle"].items() if "cpu" not in k}
    # Shards with and without the oracle do not make one sweep.
    plain = tmp_path / "plain.csv"
    status, _, err = run([mvff, "sweep", "-n", n, "--seed", 8, "--duration", 20, "--shard", "2/2", "--out", plain])
    assert status == 0, err
    status, _, err = run([mvff, "sweep-merge", files[0], plain, "-n", n])
    assert status == 2 and "only one has the oracle's columns" in err
    with pytest.raises(TypeError, match="unknown settings: duration"):
        marine.sweep(1, duration=5)
