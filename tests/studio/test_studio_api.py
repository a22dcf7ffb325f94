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


USER_FLL = """# A heater, as a user wrote it: comments, aligned columns, numbers as typed.
Engine: heater
InputVariable: temp   # degrees Celsius
  enabled: true
  range: 0.000 40.000
  term: cold   Triangle  0.000  0.000 20.000   # below 20 is cold
  term: warm   Triangle 10.000 20.000 30.000
  term: hot    Triangle 20.000 40.000 40.000
OutputVariable: power
  enabled: true
  range: 0.000 100.000
  aggregation: Maximum
  defuzzifier: Centroid 200
  default: nan
  term: low    Triangle  0.000  0.000 50.000
  term: high   Triangle 50.000 100.000 100.000
RuleBlock: rules
  enabled: true
  conjunction: Minimum
  disjunction: Maximum
  implication: Minimum
  activation: General
  rule: if temp is cold then power is high   # the only one that heats
  rule: if temp is warm then power is low
  rule: if temp is hot then power is low
"""

USER_FCL = """(* A heater, as a user wrote it *)
FUNCTION_BLOCK heater

VAR_INPUT
  temp : REAL;   // degrees Celsius
END_VAR

VAR_OUTPUT
  power : REAL;
END_VAR

FUZZIFY temp
  RANGE := (0.000 .. 40.000);
  TERM cold := Triangle 0.000 0.000 20.000;   // below 20 is cold
  TERM warm := Triangle 10.000 20.000 30.000;
  TERM hot  := Triangle 20.000 40.000 40.000;
END_FUZZIFY

DEFUZZIFY power
  RANGE := (0.000 .. 100.000);
  TERM low  := Triangle 0.000 0.000 50.000;
  TERM high := Triangle 50.000 100.000 100.000;
  METHOD : COG;
  ACCU : MAX;
  DEFAULT := nan;
END_DEFUZZIFY

RULEBLOCK rules
  AND : MIN;
  OR : MAX;
  ACT : MIN;
  RULE 1 : IF temp IS cold THEN power IS high;   (* the only one that heats *)
  RULE 2 : IF temp IS warm THEN power IS low;
  RULE 3 : IF temp IS hot THEN power IS low;
END_RULEBLOCK

END_FUNCTION_BLOCK
"""

USER_FIS = """% A heater, as a user wrote it
[System]
Name='heater'
Type='mamdani'
Version=2.0
NumInputs=1
NumOutputs=1
NumRules=3
AndMethod='min'
OrMethod='max'
ImpMethod='min'
AggMethod='max'
DefuzzMethod='centroid'

[Input1]
Name='temp'
Range=[0 40]
NumMFs=3
MF1 = 'cold' : 'trimf', [0   0  20]
MF2 = 'warm' : 'trimf', [10 20  30]
MF3 = 'hot'  : 'trimf', [20 40  40]

[Output1]
Name='power'
Range=[0 100]
NumMFs=2
MF1 = 'low'  : 'trimf', [0    0  50]
MF2 = 'high' : 'trimf', [50 100 100]

[Rules]
1, 2 (1) : 1
2, 1 (1) : 1
3, 1 (1) : 1
"""


def changed_lines(before, after):
    """(lines only in before, lines only in after), in order, from a line diff."""
    import difflib
    matcher = difflib.SequenceMatcher(a=before.splitlines(), b=after.splitlines(), autojunk=False)
    removed, added = [], []
    for tag, i1, i2, j1, j2 in matcher.get_opcodes():
        if tag != "equal":
            removed += before.splitlines()[i1:i2]
            added += after.splitlines()[j1:j2]
    return removed, added


def test_edits_keep_the_users_text(fuzzy):
    """A direct edit of an FLL, FCL or FIS file changes only what it is about in the user's own
    text: the comments, the alignment and the numbers as typed stay (text_patch.cpp)."""
    folder = tempfile.mkdtemp(prefix="fuzzy-studio-user-text-")
    cases = [("fll", USER_FLL, "rule: if temp is cold then power is low"),
             ("fcl", USER_FCL, "RULE 1 : IF temp IS cold THEN power IS high;"),
             ("fis", USER_FIS, "1, 2 (1) : 1")]
    for fmt, text, first_rule_line in cases:
        path = os.path.join(folder, "heater." + fmt)
        with open(path, "w") as f:
            f.write(text)
        with Studio(fuzzy, path) as studio:
            status, state = request(studio, "GET", "/api/state")
            check(status == 200 and state["compile"]["ok"], "%s: the user's file loads: %r" % (fmt, state.get("compile")))
            # warm: 10 20 30 -> 10 22.5 30.
            status, reply = request(studio, "POST", "/api/edit", {"text": text, "kind": "term", "io": "input",
                                                                  "variable": 0, "term": 1, "parameters": [10, 22.5, 30]})
            check(status == 200 and reply.get("ok") and reply.get("layout_kept") is True,
                  "%s: a term edit is made in the user's text: %r" % (fmt, reply))
            removed, added = changed_lines(text, reply["text"])
            check(len(removed) == 1 and len(added) == 1, "%s: one line changed: %r %r" % (fmt, removed, added))
            if len(removed) == 1 and len(added) == 1:
                old_number = "20.000" if fmt != "fis" else "20"
                check(added[0] == removed[0].replace(old_number, "22.5", 1),
                      "%s: only the edited number changed, spacing kept: %r -> %r" % (fmt, removed[0], added[0]))
            status, compiled = request(studio, "POST", "/api/compile", {"text": reply["text"], "dry_run": False})
            check(compiled.get("ok") and compiled["model"]["inputs"][0]["terms"][1]["parameters"] == [10, 22.5, 30],
                  "%s: the edited text reads back with the new parameters" % fmt)
            for comment in ("as a user wrote it", "degrees Celsius", "below 20 is cold", "the only one that heats"):
                if comment in text:
                    check(comment in reply["text"], "%s: the comment %r is kept" % (fmt, comment))
            # A rule's text: the rule's line changes, nothing else.
            rule = "if temp is cold then power is low"
            status, reply = request(studio, "POST", "/api/edit", {"text": text, "kind": "rule", "block": 0, "rule": 0,
                                                                  "rule_text": rule})
            check(status == 200 and reply.get("ok") and reply.get("layout_kept") is True,
                  "%s: a rule edit is made in the user's text: %r" % (fmt, reply))
            removed, added = changed_lines(text, reply["text"])
            check(len(removed) == 1 and len(added) == 1 and first_rule_line.split(":")[0] in removed[0],
                  "%s: the first rule's line changed, and only it: %r %r" % (fmt, removed, added))
            # A new rule: one line, after the block's last rule.
            status, reply = request(studio, "POST", "/api/edit", {"text": text, "kind": "add_rule", "block": 0,
                                                                  "rule_text": "if temp is warm then power is high"})
            check(status == 200 and reply.get("ok") and reply.get("layout_kept") is True,
                  "%s: a new rule is added to the user's text: %r" % (fmt, reply))
            removed, added = changed_lines(text, reply["text"])
            if fmt == "fis":  # and the rule count of [System]
                check(removed == ["NumRules=3"] and "NumRules=4" in added, "fis: NumRules follows: %r %r" % (removed, added))
                removed, added = [], [a for a in added if a != "NumRules=4"]
            check(not removed and len(added) == 1, "%s: one line added: %r %r" % (fmt, removed, added))
            lines = reply["text"].splitlines()
            if len(added) == 1:
                at = lines.index(added[0])
                check(lines[at - 1] == text.splitlines()[at - 1] and ("3" in lines[at - 1] or "hot" in lines[at - 1]),
                      "%s: the new rule follows the last rule: %r" % (fmt, lines[at - 1]))
            status, compiled = request(studio, "POST", "/api/compile", {"text": reply["text"], "dry_run": True})
            check(compiled.get("ok"), "%s: the text with the new rule is valid" % fmt)
    # Where the edited line cannot be found for certain, the writer's text is given, and said.
    split_term = USER_FCL.replace("TERM warm := Triangle 10.000 20.000 30.000;", "TERM warm :=\n    Triangle 10.000 20.000 30.000;")
    path = os.path.join(folder, "split.fcl")
    with open(path, "w") as f:
        f.write(split_term)
    with Studio(fuzzy, path) as studio:
        status, reply = request(studio, "POST", "/api/edit", {"text": split_term, "kind": "term", "io": "input",
                                                              "variable": 0, "term": 1, "parameters": [10, 22.5, 30]})
        check(status == 200 and reply.get("ok") and reply.get("layout_kept") is False,
              "a term written over two lines: the writer's text, layout_kept false: %r" % reply.get("layout_kept"))
        status, compiled = request(studio, "POST", "/api/compile", {"text": reply.get("text", ""), "dry_run": False})
        check(compiled.get("ok") and compiled["model"]["inputs"][0]["terms"][1]["parameters"] == [10, 22.5, 30],
              "... which reads back with the new parameters")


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
    test_edits_keep_the_users_text(args.fuzzy)
    # At once after the URL is printed, and again: a signal that came before the server was
    # listening was lost once, and the studio ran on.
    for attempt in range(6):
        with Studio(args.fuzzy, source) as studio:
            studio.process.send_signal(15 if attempt % 2 == 0 else 2)
            try:
                code = studio.process.wait(timeout=20)
            except subprocess.TimeoutExpired:
                code = "still running after 20 s"
            check(code == 0, "SIGTERM or SIGINT stops the studio cleanly, status %s" % code)
    if failures:
        print("%d check(s) failed" % len(failures))
        return 1
    print("all studio API checks passed")
    return 0


if __name__ == "__main__":
    sys.exit(main())
