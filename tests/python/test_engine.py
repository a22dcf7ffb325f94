"""fuzzyengine: loading, errors, evaluation, batches, explain, writers and pickling, each
checked against the `fuzzy` tool (an independent front end of the same library) or by hand."""

import gc
import pickle
import pydoc
import threading
import time
import tracemalloc

import numpy as np
import pytest

import fuzzyengine
from conftest import HOSTILE, RULES, SOURCE, run

OCTAVE_FIS = sorted((SOURCE / "tests" / "fis" / "octave").glob("*.fis"))
JSON_RULES = [RULES / "track_keeping.json", RULES / "collision_avoidance.json", RULES / "collision_avoidance_paper.json"]


def one_line(message):
    """What the `fuzzy` tool does to a message before printing it (cli_common.cpp one_line)."""
    out = []
    for c in message:
        if c == "\r":
            continue
        if c == "\n":
            out.append(" ")
        elif ord(c) < 0x20 or ord(c) == 0x7F:
            out.append("\\x%02x" % ord(c))
        else:
            out.append(c)
    return "".join(out).rstrip(" ")


def cli_error(fuzzy_cli, *args):
    status, _, err = run([fuzzy_cli, *args], errors="backslashreplace")
    assert status == 2, err
    assert err.startswith("fuzzy: ") and err.endswith("\n")
    return err[len("fuzzy: "):-1]


def lattice(engine, rows, seed=7):
    """Random rows over each input's range, plus a margin outside it (clamping, shoulders)."""
    rng = np.random.default_rng(seed)
    lo = np.array([v["range"][0] for v in engine.inputs])
    hi = np.array([v["range"][1] for v in engine.inputs])
    span = hi - lo
    return lo - 0.1 * span + rng.random((rows, len(lo))) * 1.2 * span


def cli_rows(fuzzy_cli, engine_path, rows, tmp_path, fmt=None):
    """`fuzzy eval --data` of ROWS with 17 decimals, as text per row."""
    engine = fuzzyengine.load(engine_path, format=fmt)
    table = tmp_path / "rows.fld"
    with open(table, "w") as f:
        f.write(" ".join(engine.input_names) + "\n")
        for r in rows:
            f.write(" ".join(repr(float(x)) for x in r) + "\n")
    args = [fuzzy_cli, "eval", engine_path, "--data", table, "--decimals", "17"]
    if fmt:
        args += ["--format", fmt]
    status, out, err = run(args)
    assert status == 0, err
    lines = [line.split() for line in out.splitlines() if line and not line.startswith("#")]
    # The tool prints a FIS file's own names ('LDL-Level') where it has them.
    shown = [v["original_name"] or v["name"] for v in engine.inputs + engine.outputs]
    assert lines[0] == shown
    assert len(lines) == len(rows) + 1
    return lines[1:]


# --- loading ----------------------------------------------------------------------------------

def converted(fuzzy_cli, tmp_path, source, fmt, suffix):
    target = tmp_path / (source.stem + suffix)
    status, _, err = run([fuzzy_cli, "convert", source, target, "--to", fmt])
    assert status == 0, err
    return target


@pytest.mark.parametrize("rules", JSON_RULES, ids=lambda p: p.stem)
def test_every_format_loads_the_same_engine(fuzzy_cli, tmp_path, rules):
    engine = fuzzyengine.load(rules)
    assert engine.source == str(rules)
    rows = lattice(engine, 200)
    expected = engine.evaluate_batch(rows)
    for fmt, suffix in [("fll", ".fll"), ("fcl", ".fcl")]:
        if fmt == "fcl" and rules.stem == "track_keeping":
            continue  # exact centroids: FCL cannot say so (test_writer_refusals_raise)
        path = converted(fuzzy_cli, tmp_path, rules, fmt, suffix)
        # By extension, by explicit format, and from text (format sniffed or given).
        by_path = fuzzyengine.load(path)
        text = path.read_text()
        for other in (by_path, fuzzyengine.load(str(path), format=fmt), fuzzyengine.load(text),
                      fuzzyengine.load(text, format=fmt), fuzzyengine.load(text.encode())):
            assert other.input_names == engine.input_names
            # The same outputs as the `fuzzy` tool reading the same file (17 decimals).
        got = by_path.evaluate_batch(rows)
        cli = cli_rows(fuzzy_cli, path, rows[:50], tmp_path)
        for r, line in enumerate(cli):
            outs = line[len(engine.input_names):]
            assert outs == ["%.17f" % v if np.isfinite(v) else "nan" for v in got[r]]
    json_text = rules.read_text()
    assert fuzzyengine.load(json_text).evaluate_batch(rows).tobytes() == expected.tobytes()
    assert fuzzyengine.from_dict(__import__("json").loads(json_text)).evaluate_batch(rows).tobytes() == \
        expected.tobytes()


@pytest.mark.parametrize("fis", OCTAVE_FIS, ids=lambda p: p.stem)
@pytest.mark.parametrize("fmt", ["fis", "fis-octave", "fis-fuzzylite"])
def test_fis_dialects_match_the_cli(fuzzy_cli, tmp_path, fis, fmt):
    if fmt == "fis-fuzzylite":
        # A file in fuzzylite's dialect, as the tool writes it.
        fis = tmp_path / (fis.stem + "_fl.fis")
        status, _, err = run([fuzzy_cli, "convert", OCTAVE_FIS[0].parent / (fis.stem[:-3] + ".fis"), fis,
                              "--from", "fis", "--to", "fis-fuzzylite"])
        if status != 0:
            pytest.skip("not expressible in fuzzylite's dialect: " + err)
    engine = fuzzyengine.load(fis, format=fmt)
    rows = lattice(engine, 40, seed=3)
    got = engine.evaluate_batch(rows)
    for r, line in enumerate(cli_rows(fuzzy_cli, fis, rows, tmp_path, fmt)):
        assert line[len(engine.input_names):] == ["%.17f" % v if np.isfinite(v) else "nan" for v in got[r]]


def hostile_cases():
    cases = []
    for line in (HOSTILE / "expected.tsv").read_text().splitlines():
        if not line or line.startswith("#"):
            continue
        file, kind, expected = (line.split("\t") + [""])[:3]
        if kind in ("engine", "fll", "fcl", "fis"):
            cases.append(pytest.param(file, expected, id=file))
    return cases


@pytest.mark.parametrize("file,expected", hostile_cases())
def test_bad_files_raise_the_cli_message(fuzzy_cli, file, expected):
    path = HOSTILE / file
    message = cli_error(fuzzy_cli, "check", path)
    with pytest.raises(fuzzyengine.FuzzyError) as raised:
        fuzzyengine.load(path)
    assert isinstance(raised.value, ValueError)
    assert one_line(str(raised.value)) == message
    assert expected in str(raised.value)
    error = raised.value
    assert error.source == str(path)
    assert str(error) == ":".join(p for p in (error.source, error.location) if p) + ": " + error.detail


def test_unreadable_files_raise_oserror_with_the_cli_message(fuzzy_cli, tmp_path):
    missing = tmp_path / "missing.json"
    with pytest.raises(FileNotFoundError) as raised:
        fuzzyengine.load(missing)
    assert str(raised.value) == cli_error(fuzzy_cli, "check", missing)
    with pytest.raises(IsADirectoryError) as raised:
        fuzzyengine.load(tmp_path)
    assert str(raised.value) == cli_error(fuzzy_cli, "check", tmp_path)


def test_text_errors_and_formats():
    with pytest.raises(fuzzyengine.FuzzyError, match=r"^<string>:1:7: invalid JSON"):
        fuzzyengine.load('{"x":1')
    with pytest.raises(fuzzyengine.FuzzyError, match=r"^<string>:2:"):
        fuzzyengine.load("Engine: e\nInputVariable x\n")
    with pytest.raises(ValueError, match="unknown format 'xml'; expected one of json, fll, fcl, fis, fis-octave"):
        fuzzyengine.load(RULES / "track_keeping.json", format="xml")
    with pytest.raises(ValueError, match="cannot tell the format"):
        fuzzyengine.load("hello\nworld")
    assert fuzzyengine.input_formats() == ["json", "fll", "fcl", "fis", "fis-octave", "fis-fuzzylite"]
    assert fuzzyengine.output_formats() == ["json", "fll", "fcl", "fis", "fis-fuzzylite"]


# --- the engine ----------------------------------------------------------------------------------

@pytest.fixture(scope="module")
def paper():
    return fuzzyengine.load(RULES / "collision_avoidance_paper.json")


@pytest.fixture(scope="module")
def track():
    return fuzzyengine.load(RULES / "track_keeping.json")


def test_variables_describe_the_file(track):
    assert track.name == "track_keeping"
    assert track.rule_count == 3
    assert track.type == "Mamdani"
    (d,) = track.inputs
    assert d["name"] == "d" and track.input_names == ["d"]
    assert [t["name"] for t in d["terms"]] == ["Near", "Middle", "Far"]
    assert all(t["type"] and isinstance(t["parameters"], list) for t in d["terms"])
    assert track.output_names == ["alpha", "beta"]
    assert track.outputs[0]["defuzzifier"] == "Centroid"
    assert len(track.outputs[0]["range"]) == 2


def test_evaluate_by_name_and_by_row_hand_computed(track):
    # d = 1: Near 0.6 and Middle 0.4 fire (explain of the tool shows the same activations);
    # both ways of calling give the one result.
    by_name = track.evaluate({"d": 1.0})
    row = track.evaluate([1.0])
    assert list(by_name) == ["alpha", "beta"]
    assert isinstance(row, np.ndarray) and row.shape == (2,)
    assert [by_name["alpha"], by_name["beta"]] == row.tolist()
    with pytest.raises(fuzzyengine.FuzzyError, match="unknown input 'x'"):
        track.evaluate({"x": 1.0})
    with pytest.raises(fuzzyengine.FuzzyError, match="missing value for input 'd'"):
        track.evaluate({})
    with pytest.raises(ValueError, match="sequence of 1 numbers"):
        track.evaluate([1.0, 2.0])


def test_evaluate_matches_the_cli(fuzzy_cli, paper, tmp_path):
    rows = lattice(paper, 300, seed=11)
    got = paper.evaluate_batch(rows)
    for r, line in enumerate(cli_rows(fuzzy_cli, RULES / "collision_avoidance_paper.json", rows, tmp_path)):
        assert line[4:] == ["%.17f" % got[r, 0]]


def test_batch_is_bit_equal_to_row_by_row_and_any_thread_count(paper):
    rows = lattice(paper, 5000, seed=5)
    rows[::97, 2] = np.nan  # NaN inputs give the default value
    one = np.array([paper.evaluate(r) for r in rows])
    for threads in (0, 1, 2, 3):
        batch = paper.evaluate_batch(rows, threads=threads)
        assert batch.shape == (5000, 1) and batch.dtype == np.float64
        assert batch.tobytes() == one.tobytes()
    # Any array-like input gives the same, converted once.
    assert paper.evaluate_batch(rows.tolist()).tobytes() == one.tobytes()
    assert paper.evaluate_batch(np.asfortranarray(rows)).tobytes() == one.tobytes()
    assert paper.evaluate_batch(rows.astype(np.float32)).tobytes() == \
        np.array([paper.evaluate(r) for r in rows.astype(np.float32).astype(np.float64)]).tobytes()
    assert paper.evaluate_batch(np.empty((0, 4))).shape == (0, 1)
    with pytest.raises(ValueError, match=r"shape \(n, 4\)"):
        paper.evaluate_batch(np.zeros((3, 5)))
    with pytest.raises(ValueError, match=r"shape \(n, 4\)"):
        paper.evaluate_batch(np.zeros(4))


def peak_bytes(call):
    gc.collect()
    tracemalloc.start()
    tracemalloc.reset_peak()
    before = tracemalloc.get_traced_memory()[0]
    result = call()
    peak = tracemalloc.get_traced_memory()[1] - before
    tracemalloc.stop()
    del result
    return peak


def test_batch_path_names_the_vector_code_and_the_track_keeping_batch_equals_rows(paper, track):
    assert paper.batch_path == "vector, Sugeno grid"
    assert track.batch_path == "vector, piecewise-linear Mamdani"
    rows = np.random.default_rng(16).uniform(-0.5, 5.5, size=(1001, 1))
    one = np.array([track.evaluate(r) for r in rows])
    assert track.evaluate_batch(rows, threads=1).tobytes() == one.tobytes()


def test_batch_reads_a_c_contiguous_float64_array_in_place(paper):
    # NumPy reports its buffers to tracemalloc: a copy of the 32 MB input would show in the
    # peak. The C-contiguous input allocates only the 8 MB result; a Fortran-ordered one is
    # copied once (which shows that the measurement sees a copy when there is one).
    rows = np.ascontiguousarray(lattice(paper, 1_000_000, seed=1))
    fortran = np.asfortranarray(rows)
    in_bytes, out_bytes = rows.nbytes, rows.shape[0] * 8
    in_place = peak_bytes(lambda: paper.evaluate_batch(rows, threads=2))
    copied = peak_bytes(lambda: paper.evaluate_batch(fortran, threads=2))
    assert out_bytes <= in_place < out_bytes + in_bytes // 4
    assert copied >= out_bytes + in_bytes


def test_batch_releases_the_gil(paper):
    # While a long batch runs in another thread, this thread keeps executing Python code: with
    # the GIL held it could not run a single bytecode until the call returned.
    rows = lattice(paper, 2_000_000, seed=2)
    stamps = {}
    started = threading.Event()

    def worker():
        started.set()
        stamps["begin"] = time.perf_counter()
        paper.evaluate_batch(rows, threads=1)
        stamps["end"] = time.perf_counter()

    thread = threading.Thread(target=worker)
    thread.start()
    started.wait()
    ticks = []
    while thread.is_alive():
        ticks.append(time.perf_counter())
    thread.join()
    begin, end = stamps["begin"], stamps["end"]
    inside = [t for t in ticks if begin + 0.2 * (end - begin) < t < end - 0.2 * (end - begin)]
    assert len(inside) > 100, (len(inside), end - begin)


def test_explain_is_plain_data_that_adds_up(paper, fuzzy_cli):
    x = {"d_obs": 1.2, "v_rel": 0.13, "theta": 35.0, "phi": 100.0}
    e = paper.explain(x)
    assert e["inputs"] == x
    assert e["outputs"]["psi_ca"] == paper.evaluate(x)["psi_ca"]
    assert e["fired"], "some rule fires"
    total = 0.0
    for rule in e["fired"]:
        assert set(rule) == {"block", "rule", "text", "activation", "contributions"}
        assert rule["text"].startswith("if ")
        for c in rule["contributions"]:
            assert c["output"] == "psi_ca"
            total += c["share"]
    # Takagi-Sugeno: the shares w z / sum w add up to the output.
    assert total == pytest.approx(e["outputs"]["psi_ca"], abs=1e-9)
    # The tool lists the same rules.
    status, out, err = run([fuzzy_cli, "explain", RULES / "collision_avoidance_paper.json"] +
                           ["%s=%r" % kv for kv in x.items()])
    assert status == 0, err
    assert [r["text"] for r in e["fired"]] == [l.split(": ", 1)[1] for l in out.splitlines()
                                              if l.startswith("  ") and " rule " in l and ": if " in l]
    assert paper.explain([1.2, 0.13, 35.0, 100.0]) == e


@pytest.mark.parametrize("fmt,method", [("json", "to_json"), ("fll", "to_fll"), ("fcl", "to_fcl"), ("fis", "to_fis")])
def test_writers_equal_fuzzy_convert(fuzzy_cli, tmp_path, fmt, method):
    # The paper's base has a default value, which FIS cannot hold: the FIS writer gets a FIS file.
    rules = OCTAVE_FIS[-1] if fmt == "fis" else RULES / "collision_avoidance_paper.json"
    engine = fuzzyengine.load(rules)
    target = tmp_path / ("out." + fmt)
    status, _, err = run([fuzzy_cli, "convert", rules, target, "--to", fmt])
    assert status == 0, err
    assert getattr(engine, method)() == target.read_text()
    assert engine.to_text(fmt) == target.read_text()
    again = fuzzyengine.load(getattr(engine, method)(), format=fmt)
    rows = lattice(engine, 500)
    if fmt in ("fll", "fcl"):
        # Read back, FLL and FCL mean what fuzzylite computes (docs/engine.md, "Semantics"):
        # its 1e-6 comparisons and summation order, not the JSON engine's exact ones.
        assert np.allclose(again.evaluate_batch(rows), engine.evaluate_batch(rows), rtol=1e-9, atol=1e-9)
    else:
        assert again.evaluate_batch(rows).tobytes() == engine.evaluate_batch(rows).tobytes()


def test_writer_refusals_raise(track):
    # FCL has no resolution: the track-keeping file integrates exactly (resolution 0).
    with pytest.raises(fuzzyengine.FuzzyError):
        track.to_fcl()
    with pytest.raises(fuzzyengine.FuzzyError, match="unknown format"):
        track.to_text("xml")


def test_pickle_round_trip(paper, track):
    for engine in (paper, track):
        again = pickle.loads(pickle.dumps(engine))
        assert again.to_json() == engine.to_json()
        assert again.source == engine.source
        rows = lattice(engine, 1000)
        assert again.evaluate_batch(rows).tobytes() == engine.evaluate_batch(rows).tobytes()


def test_help_shows_signatures():
    text = pydoc.render_doc(fuzzyengine.Engine, renderer=pydoc.plaintext)
    for signature in ("evaluate_batch(self: fuzzyengine._core.Engine, inputs: numpy.ndarray[numpy.float64], "
                      "threads: int = 0) -> numpy.ndarray[numpy.float64]",
                      "evaluate(self: fuzzyengine._core.Engine, inputs: dict) -> dict",
                      "explain(self", "to_fis(self: fuzzyengine._core.Engine, fuzzylite: bool = False) -> str"):
        assert signature in text
    assert "load(path_or_text, format=None) -> Engine" in fuzzyengine.load.__doc__
    stub = (SOURCE / "fuzzy" / "python" / "fuzzyengine" / "__init__.pyi").read_text()
    for name in fuzzyengine.__all__:
        assert name in stub
