"""The HTTP API of `fuzzy studio`, without a browser: who is answered (token, Host, Origin),
what a malformed or oversized request gets (4xx, and nothing changes), that the numbers are
the library's (against `fuzzy eval`), and how a save writes (atomic, FILE~, byte-identical,
refused when the file changed on disk).

Usage: test_studio_api.py --fuzzy PATH --rules DIR --tests DIR
"""

import argparse
import http.client
import json
import os
import random
import stat
import subprocess
import sys
import tempfile

from studio_harness import Studio, g9

failures = []


def check(condition, what):
    if not condition:
        failures.append(what)
        print("FAIL:", what)


def request(studio, method, path, body=None, token=True, host=None, headers=None, raw=None):
    connection = http.client.HTTPConnection("127.0.0.1", studio.port, timeout=30)
    all_headers = {"Host": host if host is not None else "127.0.0.1:%d" % studio.port}
    if token is True:
        all_headers["X-Fuzzy-Token"] = studio.token
    elif token:
        all_headers["X-Fuzzy-Token"] = token
    all_headers.update(headers or {})
    data = raw if raw is not None else (json.dumps(body).encode() if body is not None else None)
    if data is not None:
        all_headers["Content-Type"] = "application/json"
    connection.request(method, path, body=data, headers=all_headers)
    response = connection.getresponse()
    payload = response.read()
    connection.close()
    try:
        decoded = json.loads(payload)
    except ValueError:
        decoded = payload
    return response.status, decoded


def test_who_is_answered(studio):
    port = studio.port
    page = "/?token=" + studio.token
    check(request(studio, "GET", page, token=False)[0] == 200, "the page with the token is served")
    check(request(studio, "GET", "/", token=False)[0] == 403, "the page without the token is refused")
    wrong = "0" * len(studio.token) if studio.token[0] != "0" else "1" * len(studio.token)
    check(request(studio, "GET", "/?token=" + wrong, token=False)[0] == 403, "a wrong token of the right length is refused")
    check(request(studio, "GET", "/?token=" + studio.token[:-1], token=False)[0] == 403, "a token prefix is refused")
    check(request(studio, "GET", "/studio.js", token=False)[0] == 403, "an asset without the token is refused")
    check(request(studio, "GET", "/studio.js?token=" + studio.token, token=False)[0] == 200, "an asset with the token is served")
    check(request(studio, "GET", "/api/state", token=False)[0] == 403, "the API without X-Fuzzy-Token is refused")
    check(request(studio, "GET", "/api/state?token=" + studio.token, token=False)[0] == 403,
          "the API does not take the token from the URL (a cross-site form could send it)")
    check(request(studio, "GET", "/api/state", token=wrong)[0] == 403, "the API with a wrong token is refused")
    check(request(studio, "GET", "/api/state")[0] == 200, "the API with the token answers")
    check(request(studio, "GET", "/api/state", host="localhost:%d" % port)[0] == 200, "Host localhost:PORT is accepted")
    for host in ["evil.example:%d" % port, "127.0.0.1:%d" % (port + 1), "127.0.0.1", "localhost", "",
                 "127.0.0.1:%d.evil.example" % port]:
        status, _ = request(studio, "GET", "/api/state", host=host)
        check(status in (400, 403), "Host %r is refused (DNS rebinding), got %d" % (host, status))
        status, _ = request(studio, "GET", page, token=False, host=host)
        check(status in (400, 403), "the page for Host %r is refused, got %d" % (host, status))
    status, _ = request(studio, "POST", "/api/compile", {"text": "{}"}, headers={"Origin": "http://evil.example"})
    check(status == 403, "a request from another origin is refused, got %d" % status)
    check(request(studio, "GET", "/api/state", headers={"Origin": "http://127.0.0.1:%d" % port})[0] == 200,
          "the page's own origin is accepted")
    # Only the page, its files and the API: no file system behind it.
    for path in ["/index.html/../../etc/passwd", "/../" + os.path.basename(studio.path), "/" + os.path.basename(studio.path),
                 "/etc/passwd", "/api/../studio.js", "/api/nothing", "/favicon.ico"]:
        status, _ = request(studio, "GET", path + "?token=" + studio.token, headers={})
        check(status in (400, 403, 404), "GET %s is not served, got %d" % (path, status))


def test_malformed_requests_change_nothing(studio):
    before = request(studio, "POST", "/api/explain", {"inputs": [1, 0.2, 10, 20]})[1]["outputs"]
    cases = [
        ("/api/explain", b"not json"),
        ("/api/explain", b"[1, 2]"),
        ("/api/explain", b'{"inputs": [1, 2]}'),
        ("/api/explain", b'{"inputs": "1,2,3,4"}'),
        ("/api/explain", b'{"inputs": [1, 2, "x", 4]}'),
        ("/api/explain", b'{}'),
        ("/api/explain", b'{"inputs": [1, 0.2, 10, 20], "picture": "half"}'),
        ("/api/explain", b'{"inputs": [1, 0.2, 10, 20], "picture": true}'),
        ("/api/compile", b'{"text": 5}'),
        ("/api/compile", b'{"text": "{}", "dry_run": "yes"}'),
        ("/api/surface", b'{"inputs": [1, 0.2, 10, 20], "x": "d_obs", "y": "d_obs", "output": "psi_ca"}'),
        ("/api/surface", b'{"inputs": [1, 0.2, 10, 20], "x": "d_obs", "y": "nope", "output": "psi_ca"}'),
        ("/api/surface", b'{"inputs": [1, 0.2, 10, 20], "x": "d_obs", "y": "theta", "output": "psi_ca", "grid": 100000}'),
        ("/api/edit", b'{"text": "x", "kind": 3}'),
        ("/api/save", b'{"txt": "x"}'),
        ("/api/save", b'{"text": ["x"]}'),
        ("/api/save-as", b'{"text": "x", "name": "../escape.json"}'),
        ("/api/explain", b'{"inputs": [1, 0.2, 10, 20]'),
        ("/api/explain", b'\xff\xfe'),
    ]
    for path, body in cases:
        status, reply = request(studio, "POST", path, raw=body)
        check(400 <= status < 500, "%s %r gets a 4xx, got %d %r" % (path, body, status, reply))
    status, _ = request(studio, "PUT", "/api/save", raw=b'{"text": "x"}')
    check(400 <= status < 500, "PUT gets a 4xx, got %d" % status)
    huge = json.dumps({"text": "x" * (9 << 20)}).encode()
    status, _ = request(studio, "POST", "/api/save", raw=huge)
    check(status == 413, "a 9 MB body gets 413, got %d" % status)
    check(studio.disk() == studio.original, "no malformed request touched the file")
    check(sorted(os.listdir(studio.folder)) == [os.path.basename(studio.path)], "no malformed request wrote a file")
    after = request(studio, "POST", "/api/explain", {"inputs": [1, 0.2, 10, 20]})[1]["outputs"]
    check(after == before, "the live engine is the same after the malformed requests")


def test_numbers_are_the_librarys(studio, state):
    model = state["compile"]["model"]
    names = [v["name"] for v in model["inputs"]]
    rng = random.Random(15)
    for _ in range(12):
        values = [rng.uniform(v["min"], v["max"]) for v in model["inputs"]]
        status, reply = request(studio, "POST", "/api/explain", {"inputs": values})
        check(status == 200, "explain answers")
        expected = studio.eval(studio.path, [(n, repr(x)) for n, x in zip(names, values)])
        got = {o["name"]: g9(v) for o, v in zip(model["outputs"], reply["outputs"])}
        check(got == expected, "explain's outputs %r equal fuzzy eval's %r" % (got, expected))
        shares = sum(c["share"] for f in reply["fired"] for c in f["contributions"])
        check(abs(shares - reply["outputs"][0]) < 1e-9 * max(1, abs(shares)), "the shares add up to the output")
        check("<svg" in reply["picture"][:300] and 'class="crisp"' in reply["picture"],
              "the rule viewer picture marks the crisp output")
    # The picture in parts: the result row alone (sent while a slider moves), the rule rows
    # alone, or none; the numbers are the same whichever is asked.
    inputs = {"inputs": [2.5, 0.1, 18, 9]}
    whole = request(studio, "POST", "/api/explain", inputs)[1]
    parts = {kind: request(studio, "POST", "/api/explain", dict(inputs, picture=kind))[1]
             for kind in ("result", "rules", "none")}
    for kind, reply in parts.items():
        check(reply["outputs"] == whole["outputs"] and reply["fired"] == whole["fired"],
              "picture %s: the same outputs and fired rules" % kind)
    rows = whole["picture"].count('class="rule-row"')
    check(rows == len(whole["fired"]) >= 8, "the whole picture has a row per fired rule: %d" % rows)
    check('class="crisp"' in parts["result"]["picture"] and 'class="rule-row"' not in parts["result"]["picture"],
          "the result part has the crisp output and no rule row")
    check(parts["rules"]["picture"].count('class="rule-row"') == rows and 'class="crisp"' not in parts["rules"]["picture"],
          "the rules part has every rule row and no result row")
    check("picture" not in parts["none"], "picture none: no picture")
    status, reply = request(studio, "POST", "/api/surface",
                            {"inputs": [1, 0.2, 10, 20], "x": "d_obs", "y": "theta", "output": "psi_ca", "grid": 12})
    check(status == 200 and reply["picture"].count('class="cell"') == 144, "the surface has grid x grid cells")


def test_invalid_text_keeps_the_live_engine(studio):
    inputs = {"inputs": [1, 0.2, 10, 20]}
    before = request(studio, "POST", "/api/explain", inputs)[1]["outputs"]
    broken = studio.original.decode().replace('"rows"', '"rowz"', 1)
    status, reply = request(studio, "POST", "/api/compile", {"text": broken})
    check(status == 200 and reply["ok"] is False, "an invalid text is reported, not refused")
    error = reply.get("error", {})
    check(error.get("location", "").startswith("/rule_blocks/0/table"), "the error has its JSON pointer: %r" % error)
    check(error.get("source") == studio.path and error.get("message", "").startswith(studio.path + ":"),
          "the message is the library's, naming the file: %r" % error)
    check(request(studio, "POST", "/api/explain", inputs)[1]["outputs"] == before, "the last valid engine stays live")
    status, reply = request(studio, "POST", "/api/compile", {"text": studio.original.decode()[:-30]})
    check(reply["ok"] is False and ":" in reply["error"]["location"], "a syntax error has line:column: %r" % reply)


def test_saving(studio):
    folder, name = studio.folder, os.path.basename(studio.path)
    text = studio.original.decode()
    os.chmod(studio.path, 0o640)
    status, reply = request(studio, "POST", "/api/save", {"text": text})
    check(status == 200, "an unedited save succeeds: %r" % (reply,))
    check(studio.disk() == studio.original, "a JSON file saved without edits is byte-identical")
    check(studio.disk(studio.path + "~") == studio.original, "FILE~ holds what was there")
    check(stat.S_IMODE(os.stat(studio.path).st_mode) == 0o640, "the file keeps its permissions")
    check(sorted(os.listdir(folder)) == [name, name + "~"], "no temporary file is left: %r" % os.listdir(folder))

    edited = text.replace('"parameters": [\n            0,\n            0.3,\n            0.6', '"parameters": [\n            0,\n            0.25,\n            0.6', 1)
    check(edited != text, "the test edits the text")
    status, reply = request(studio, "POST", "/api/save", {"text": edited})
    check(status == 200 and studio.disk() == edited.encode(), "an edited save writes the text")
    check(studio.disk(studio.path + "~") == studio.original, "FILE~ holds the previous content")

    invalid = edited.replace('"rows"', '"rowz"', 1)
    status, reply = request(studio, "POST", "/api/save", {"text": invalid})
    check(status == 422 and reply["error"]["location"].startswith("/rule_blocks"), "an invalid engine is not saved")
    check(studio.disk() == edited.encode(), "the refused save left the file alone")

    behind = edited.replace("collision_avoidance", "changed_behind", 1)
    with open(studio.path, "w") as f:
        f.write(behind)
    status, reply = request(studio, "POST", "/api/save", {"text": edited})
    check(status == 409 and reply.get("conflict") is True and reply.get("disk_text") == behind,
          "a file changed on disk is not overwritten, and the reply shows it: %r" % status)
    check(studio.disk() == behind.encode(), "the file changed behind the studio's back is kept")
    status, reply = request(studio, "POST", "/api/save-as", {"text": edited, "name": name})
    check(status == 409, "save-as never replaces a file")
    status, reply = request(studio, "POST", "/api/save-as", {"text": edited, "name": "copy.fll"})
    check(status == 400, "save-as keeps the format (extension)")
    status, reply = request(studio, "POST", "/api/save-as", {"text": edited, "name": "copy.json"})
    check(status == 200 and studio.disk(os.path.join(folder, "copy.json")) == edited.encode(), "save-as writes a new file")
    status, reply = request(studio, "POST", "/api/save", {"text": text})
    check(status == 200 and studio.disk(os.path.join(folder, "copy.json")) == studio.original,
          "after save-as, the new file is the one saved")
    check(studio.disk() == behind.encode(), "... and the old one stays as it was")


def test_reload(studio):
    with open(studio.path, "w") as f:
        f.write(studio.original.decode().replace("0.3,", "0.35,", 1))
    status, reply = request(studio, "POST", "/api/reload", {})
    check(status == 200 and reply["text"].encode() == studio.disk() and reply["compile"]["ok"], "reload reads the disk")
    status, _ = request(studio, "POST", "/api/save", {"text": reply["text"]})
    check(status == 200, "after a reload, saving works again")


def test_other_formats(fuzzy, rules, tests):
    """Direct edits of FLL, FCL and FIS files are written back by the library's writer in the same format."""
    folder = tempfile.mkdtemp(prefix="fuzzy-studio-formats-")
    files = []
    for fmt in ["fll", "fcl"]:
        path = os.path.join(folder, "ca." + fmt)
        subprocess.run([fuzzy, "convert", os.path.join(rules, "collision_avoidance.json"), path],
                       check=True, capture_output=True)
        files.append((fmt, path))
    files.append(("fis", os.path.join(tests, "fis", "octave", "heart_disease_risk.fis")))
    for fmt, path in files:
        with Studio(fuzzy, path) as studio:
            status, state = request(studio, "GET", "/api/state")
            check(status == 200 and state["compile"]["ok"] and state["format"] == fmt, "%s loads" % fmt)
            model = state["compile"]["model"]
            v, t = next((v, t) for v, var in enumerate(model["inputs"]) for t, term in enumerate(var["terms"])
                        if term["type"] in ("Triangle", "Trapezoid"))
            params = list(model["inputs"][v]["terms"][t]["parameters"])
            params[1] = (params[0] + params[1]) / 2
            status, reply = request(studio, "POST", "/api/edit", {"text": state["text"], "kind": "term", "io": "input",
                                                                  "variable": v, "term": t, "parameters": params})
            check(status == 200 and reply.get("ok"), "%s term edit: %r" % (fmt, reply))
            edited = os.path.join(studio.folder, "edited." + fmt)
            with open(edited, "w") as f:
                f.write(reply.get("text", ""))
            status, compiled = request(studio, "POST", "/api/compile", {"text": reply.get("text", "")})
            check(compiled.get("ok") and compiled["model"]["inputs"][v]["terms"][t]["parameters"] == params,
                  "%s: the edited text reads back with the new parameters" % fmt)
            names = [x["name"] for x in model["inputs"]]
            values = [(x["min"] + x["max"]) / 2 for x in model["inputs"]]
            values[v] = (params[1] + params[2]) / 2
            out = request(studio, "POST", "/api/explain", {"inputs": values})[1]["outputs"]
            expected = studio.eval(edited, list(zip(names, map(repr, values))))
            got = {o["name"]: g9(x) for o, x in zip(model["outputs"], out)}
            # fuzzy eval prints a FIS file's own names ('Heart-Disease-Risk'): compare in order.
            check(list(got.values()) == list(expected.values()),
                  "%s: the edited engine is what fuzzy eval reads: %r %r" % (fmt, got, expected))
            rule = "if %s is %s then %s is Sharp" % (names[0], model["inputs"][0]["terms"][0]["name"], model["outputs"][0]["name"])
            status, reply = request(studio, "POST", "/api/edit", {"text": state["text"], "kind": "add_rule", "block": 0,
                                                                  "rule_text": rule})
            check(status == 200 and reply["ok"] is False and "Sharp" in reply["error"]["message"],
                  "%s: an invalid new rule gets the library's message: %r" % (fmt, reply))
            status, reply = request(studio, "POST", "/api/save", {"text": state["text"]})
            check(status == 200 and studio.disk() == studio.original, "%s: a save without edits keeps the bytes" % fmt)


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--fuzzy", required=True)
    parser.add_argument("--rules", required=True)
    parser.add_argument("--tests", required=True)
    args = parser.parse_args()
    source = os.path.join(args.rules, "collision_avoidance.json")
    with Studio(args.fuzzy, source) as studio:
        status, state = request(studio, "GET", "/api/state")
        check(status == 200 and state["text"].encode() == studio.original and state["compile"]["ok"],
              "the state is the file as loaded")
        test_who_is_answered(studio)
        test_malformed_requests_change_nothing(studio)
        test_numbers_are_the_librarys(studio, state)
        test_invalid_text_keeps_the_live_engine(studio)
        test_saving(studio)
    with Studio(args.fuzzy, source) as studio:
        test_reload(studio)
    test_other_formats(args.fuzzy, args.rules, args.tests)
    with Studio(args.fuzzy, source) as studio:
        studio.process.send_signal(15)
        code = studio.process.wait(timeout=10)
        check(code == 0, "SIGTERM stops the studio cleanly, status %s" % code)
    if failures:
        print("%d check(s) failed" % len(failures))
        return 1
    print("all studio API checks passed")
    return 0


if __name__ == "__main__":
    sys.exit(main())
