"""`fuzzy studio` in a real headless Chromium (selenium + chromedriver), on a copy of
rules/collision_avoidance.json: the slider's output is `fuzzy eval`'s, a term edit changes the
plot and the output, an invalid rule shows the library's message and leaves the file alone,
a save writes the file and FILE~, a file changed behind the page is not overwritten, requests
without the token or with a foreign Host are refused, the surface is drawn; also measures the
latency from slider event to updated picture and takes the screenshots of docs/studio.md.

Usage: test_studio_browser.py --fuzzy PATH --rules DIR [--screenshots DIR] [--latency-json FILE]
"""

import argparse
import json
import os
import statistics
import sys
import tempfile
import time

from selenium import webdriver
from selenium.webdriver.chrome.service import Service
from selenium.webdriver.common.by import By
from selenium.webdriver.common.keys import Keys
from selenium.webdriver.common.action_chains import ActionChains
from selenium.webdriver.support.ui import WebDriverWait

from studio_harness import Studio, g9

REBIND_HOST = "studio-rebind.test"  # resolved to 127.0.0.1 by the browser only: DNS rebinding
failures = []


def check(condition, what):
    print(("ok:   " if condition else "FAIL: ") + what)
    if not condition:
        failures.append(what)


def browser(chromium, chromedriver):
    options = webdriver.ChromeOptions()
    for flag in ["--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
                 "--disable-background-networking", "--disable-component-update", "--disable-sync",
                 "--user-data-dir=" + tempfile.mkdtemp(prefix="fuzzy-studio-chromium-"),
                 "--window-size=1400,1000", "--host-resolver-rules=MAP %s 127.0.0.1" % REBIND_HOST]:
        options.add_argument(flag)
    options.binary_location = chromium
    return webdriver.Chrome(service=Service(chromedriver), options=options)


class Page:
    def __init__(self, driver, studio, shots):
        self.d, self.studio, self.shots = driver, studio, shots

    def js(self, script, *args):
        return self.d.execute_script(script, *args)

    def wait(self, condition, what, timeout=20):
        try:
            return WebDriverWait(self.d, timeout, poll_frequency=0.05).until(lambda d: condition())
        except Exception:
            check(False, "timed out waiting for " + what)
            raise

    def counter(self, name):
        return self.js("return window.studio.%s" % name)

    def wait_counter(self, name, above, what):
        self.wait(lambda: self.counter(name) > above, what)

    def tab(self, view):
        self.d.find_element(By.CSS_SELECTOR, '#tabs button[data-view="%s"]' % view).click()

    def shot(self, name):
        if self.shots:
            self.js("window.scrollTo(0, 0)")
            self.d.save_screenshot(os.path.join(self.shots, name))

    def inputs(self):
        return [(row.get_attribute("data-input"), row.find_element(By.CSS_SELECTOR, "input[type=number]").get_attribute("value"))
                for row in self.d.find_elements(By.CSS_SELECTOR, "#sliders .slider")]

    def output_text(self):
        return {e.get_attribute("data-output"): e.text for e in self.d.find_elements(By.CSS_SELECTOR, "#outputs .output-value")}

    def output_values(self):
        return {e.get_attribute("data-output"): float(e.get_attribute("data-value"))
                for e in self.d.find_elements(By.CSS_SELECTOR, "#outputs .output-value")}

    def page_text(self):
        return self.js("return window.studio.state.text")


def test_refusals(page, studio):
    d = page.d
    d.get(studio.url.split("?")[0])
    check("missing or wrong token" in d.find_element(By.TAG_NAME, "body").text, "the page without the token is refused")
    d.get("http://%s:%d/?token=%s" % (REBIND_HOST, studio.port, studio.token))
    check("Host must be" in d.find_element(By.TAG_NAME, "body").text,
          "a foreign Host (DNS rebinding) is refused even with the token")


def test_slider_is_fuzzy_eval(page, studio):
    before = page.counter("explained")
    slider = page.d.find_element(By.CSS_SELECTOR, '#sliders .slider[data-input="d_obs"] input[type=range]')
    slider.send_keys(Keys.ARROW_RIGHT, Keys.ARROW_RIGHT, Keys.ARROW_RIGHT)
    page.wait(lambda: page.counter("explained") > before and
              json.loads(page.js("return document.getElementById('outputs').dataset.inputs"))[0] == float(slider.get_attribute("value")),
              "the rule viewer to follow the slider")
    inputs = page.inputs()
    check(inputs[0][1] == "2.575", "three arrow keys moved d_obs from 2.5 to 2.575: %r" % inputs[0][1])
    expected = studio.eval(studio.path, inputs)
    check(page.output_text() == expected, "the output shown %r is fuzzy eval's %r" % (page.output_text(), expected))
    exact = {k: g9(v) for k, v in page.output_values().items()}
    check(exact == expected, "the output's exact value %r is fuzzy eval's" % exact)
    fired = page.d.find_elements(By.CSS_SELECTOR, "#fired tr.fired-rule")
    check(len(fired) == 2 and all(".activation" for _ in fired), "the fired rules are listed: %d" % len(fired))
    check(len(page.d.find_elements(By.CSS_SELECTOR, "#inference-result svg line.crisp")) >= 1, "the rule viewer marks the crisp output")
    wait_rule_rows(page)
    rows = page.d.find_elements(By.CSS_SELECTOR, "#inference-rules svg g.rule-row")
    check(len(rows) == len(fired), "the rule rows follow: one per fired rule, %d" % len(rows))


def wait_rule_rows(page):
    """The rule rows are drawn for the inputs the sliders show, and not marked stale."""
    page.wait(lambda: page.js("""const rules = document.getElementById('inference-rules');
        return !rules.classList.contains('stale') && rules.dataset.inputs === JSON.stringify(window.studio.state.inputs)"""),
              "the rule rows to follow the sliders")


def set_inputs(page, values):
    for name, value in values.items():
        before = page.counter("explained")
        page.js("""const s = document.querySelector(`#sliders .slider[data-input="${arguments[0]}"] input[type=range]`);
                   s.value = arguments[1]; s.dispatchEvent(new Event('input'));""", name, str(value))
        page.wait_counter("explained", before, "the viewer at %s = %s" % (name, value))


def fired_now(page):
    return len(page.d.find_elements(By.CSS_SELECTOR, "#fired tr.fired-rule"))


def measure_latency(page, count=100):
    """Slider event to updated picture, one event at a time, over d_obs's whole range, where
    two terms of every other input are met: 8 to 16 of the 210 rules fire."""
    set_inputs(page, {"v_rel": 0.1, "theta": 18, "phi": 9})
    fired = len(page.d.find_elements(By.CSS_SELECTOR, "#fired tr.fired-rule"))
    check(fired >= 8, "the latency is measured with many rules firing: %d" % fired)
    page.js("window.studio.latencies.length = 0")
    rules_before = page.counter("rulesDrawn")
    page.d.set_script_timeout(120)
    page.d.execute_async_script("""
        const done = arguments[arguments.length - 1];
        const count = arguments[0];
        const slider = document.querySelector('#sliders .slider[data-input="d_obs"] input[type=range]');
        (async () => {
          for (let k = 0; k < count; k++) {
            const drawn = new Promise((resolve) => document.addEventListener('studio-explained', resolve, { once: true }));
            slider.value = String(5 * ((k * 37) % count) / count);
            slider.dispatchEvent(new Event('input'));
            await drawn;
          }
          done();
        })();""", count)
    latencies = sorted(page.js("return window.studio.latencies"))
    check(len(latencies) == count, "%d latencies measured" % len(latencies))
    median = statistics.median(latencies)
    p95 = latencies[min(len(latencies) - 1, int(round(0.95 * len(latencies))) - 1)]
    print("latency slider event -> updated picture, %d events, 210 rules: median %.1f ms, p95 %.1f ms, max %.1f ms"
          % (len(latencies), median, p95, latencies[-1]))
    drawn = page.js("return window.studio.drawn.slice(-arguments[0])", count)
    rules_drawn = page.counter("rulesDrawn") - rules_before
    check(rules_drawn < count // 4, "the rule rows are not redrawn for every event while the slider moves: %d of %d"
          % (rules_drawn, count))
    wait_rule_rows(page)
    check(len(page.d.find_elements(By.CSS_SELECTOR, "#inference-rules svg g.rule-row")) == fired_now(page),
          "once the slider rests, the rule rows are those of the last input")
    # Releasing the slider draws the rule rows at once: from the release to the frame.
    release = page.d.execute_async_script("""
        const done = arguments[arguments.length - 1];
        const slider = document.querySelector('#sliders .slider[data-input="d_obs"] input[type=range]');
        (async () => {
          const times = [];
          for (let k = 0; k < 20; k++) {
            const explained = new Promise((resolve) => document.addEventListener('studio-explained', resolve, { once: true }));
            slider.value = String(0.5 + 0.2 * k);
            slider.dispatchEvent(new Event('input'));
            await explained;
            const rules = new Promise((resolve) => document.addEventListener('studio-rules', resolve, { once: true }));
            const start = performance.now();
            slider.dispatchEvent(new Event('change'));
            await rules;
            await new Promise((resolve) => requestAnimationFrame(() => setTimeout(resolve, 0)));
            times.push(performance.now() - start);
          }
          done(times);
        })();""")
    release.sort()
    print("slider released -> rule rows drawn, %d releases: median %.1f ms, p95 %.1f ms, max %.1f ms"
          % (len(release), statistics.median(release), release[int(round(0.95 * len(release))) - 1], release[-1]))
    wait_rule_rows(page)
    return {"events": len(latencies), "median_ms": median, "p95_ms": p95, "max_ms": latencies[-1],
            "release_to_rule_rows_ms": {"median": statistics.median(release), "p95": release[int(round(0.95 * len(release))) - 1],
                                        "max": release[-1]},
            "fired_rules": [min(d[0] for d in drawn), max(d[0] for d in drawn)],
            "picture_bytes": [min(d[1] for d in drawn), max(d[1] for d in drawn)],
            "load_average": os.getloadavg()}


def test_term_edit(page, studio):
    page.js("""const s = document.querySelector('#sliders .slider[data-input="d_obs"] input[type=range]');
               s.value = '2.575'; s.dispatchEvent(new Event('input'));""")
    page.wait(lambda: json.loads(page.js("return document.getElementById('outputs').dataset.inputs"))[0] == 2.575, "d_obs back at 2.575")
    output_before = page.output_values()
    page.tab("variables")
    card = page.d.find_element(By.CSS_SELECTOR, '.variable[data-variable="d_obs"]')
    plot_before = card.find_element(By.CSS_SELECTOR, ".plot svg").get_attribute("innerHTML")
    compiled = page.counter("compiled")
    box = card.find_element(By.CSS_SELECTOR, 'tr[data-term="Near"] input.param[data-index="0"]')
    box.clear()
    box.send_keys("4", Keys.TAB)
    page.wait_counter("compiled", compiled, "the edited text to compile")
    page.wait(lambda: page.output_values() != output_before, "the output to change after the term edit")
    card = page.d.find_element(By.CSS_SELECTOR, '.variable[data-variable="d_obs"]')
    check(card.find_element(By.CSS_SELECTOR, ".plot svg").get_attribute("innerHTML") != plot_before, "the term's plot changed")
    text = page.page_text()
    check('"parameters": [\n            4,\n            0\n          ]' in text, "the JSON text changed only in that number")
    check(len(text) == len(studio.original.decode()), "... and nowhere else (same length)")
    edited = os.path.join(studio.folder, "edited-by-page.json")
    with open(edited, "w") as f:
        f.write(text)
    page.tab("viewer")
    expected = studio.eval(edited, page.inputs())
    check(page.output_text() == expected, "the new output %r is fuzzy eval's of the edited text %r" % (page.output_text(), expected))
    check(studio.disk() == studio.original, "an edit does not touch the file before Save")

    # Dragging the vertex of Far at x = 5 to the left.
    page.tab("variables")
    page.d.find_element(By.CSS_SELECTOR, '.variable[data-variable="d_obs"] tr[data-term="Far"] input[type=radio]').click()
    handle = page.wait(lambda: page.d.find_elements(By.CSS_SELECTOR, '.variable[data-variable="d_obs"] circle.handle[data-parameter="1"]'),
                       "the vertex handles of Far")[0]
    undo = len(page.js("return window.studio.state.undo"))
    ActionChains(page.d).click_and_hold(handle).move_by_offset(-40, 0).move_by_offset(-40, 0).release().perform()
    page.wait(lambda: page.js("return window.studio.state.model.inputs[0].terms[1].parameters[1]") < 4.5,
              "the dragged vertex to move Far's end")
    far = page.js("return window.studio.state.model.inputs[0].terms[1].parameters")
    check(far[0] == 0 and 3 < far[1] < 4.5, "dragging moved Far's parameter: %r" % far)
    check(len(page.js("return window.studio.state.undo")) == undo + 1, "a whole drag is one undo step")
    page.shot("studio-variables.png")


def test_invalid_rule(page, studio):
    page.tab("rules")
    undo = len(page.js("return window.studio.state.undo"))
    box = page.d.find_element(By.CSS_SELECTOR, '.block[data-block="0"] input.new-rule')
    box.send_keys("if d_obs is Near then psi_ca is Sharp")
    message = page.d.find_element(By.CSS_SELECTOR, '.block[data-block="0"] .rule.add .message')
    page.wait(lambda: "Sharp" in message.text, "the library's message for the invalid rule")
    text = message.text
    check(text.startswith(studio.path + ":/rule_blocks/0/rules/0: "), "the message names the file and the JSON pointer: %r" % text)
    check("unknown term 'Sharp'" in text or "Sharp" in text, "the message says what is wrong")
    box.send_keys(Keys.ENTER)
    time.sleep(0.3)
    check(len(page.js("return window.studio.state.undo")) == undo, "an invalid rule is not taken")
    check(studio.disk() == studio.original, "the file on disk is untouched")
    page.shot("studio-rules-invalid.png")
    box.clear()

    # A table cell: a term the output does not have is refused at the cell's JSON pointer.
    cell = page.d.find_element(By.CSS_SELECTOR, 'input.cell[data-location="/rule_blocks/0/table/cells/0/0"]')
    cell.send_keys(Keys.CONTROL, "a")
    cell.send_keys("Hard")
    cells_message = page.d.find_element(By.CSS_SELECTOR, '.block[data-block="0"] .cells .message')
    page.wait(lambda: "/rule_blocks/0/table/cells/0/0" in cells_message.text, "the library's message for the cell")
    check("Hard" in cells_message.text, "the cell's message names the term: %r" % cells_message.text)
    cell.send_keys(Keys.ENTER)
    time.sleep(0.3)
    check(len(page.js("return window.studio.state.undo")) == undo, "an invalid cell is not taken")
    check(studio.disk() == studio.original, "the file on disk is untouched")

    # The text editor takes anything; the library's message says where, the viewer stays live.
    page.tab("text")
    editor = page.d.find_element(By.ID, "editor")
    editor.send_keys(Keys.CONTROL, Keys.END)
    editor.send_keys(Keys.BACKSPACE, Keys.BACKSPACE, "]")
    bar = page.d.find_element(By.ID, "error-bar")
    page.wait(lambda: bar.is_displayed(), "the error bar for a syntax error")
    location = page.js("return window.studio.state.error.location")
    check(":" in location and location.replace(":", "").isdigit(), "a syntax error has line:column: %r" % location)
    check(page.d.find_element(By.ID, "error-message").text.startswith(studio.path + ":" + location), "the bar shows the library's message")
    page.d.find_element(By.ID, "error-goto").click()
    page.shot("studio-text-error.png")
    page.tab("viewer")
    explained = page.counter("explained")
    page.d.find_element(By.CSS_SELECTOR, '#sliders .slider[data-input="theta"] input[type=range]').send_keys(Keys.ARROW_LEFT)
    page.wait_counter("explained", explained, "the last valid engine to answer the slider")
    check(studio.disk() == studio.original, "the file on disk is still untouched")
    page.d.find_element(By.ID, "undo").click()
    page.wait(lambda: not bar.is_displayed(), "Undo to bring back the valid text")


def test_save_and_conflict(page, studio):
    page.d.find_element(By.ID, "save").click()
    status = page.d.find_element(By.ID, "save-status")
    page.wait(lambda: status.text.startswith("saved"), "the save")
    check(studio.disk() == page.page_text().encode(), "the file holds the page's text")
    check(studio.disk() != studio.original, "... which differs from the original")
    check(studio.disk(studio.path + "~") == studio.original, "FILE~ holds the original")

    behind = studio.disk().replace(b'"name": "collision_avoidance"', b'"name": "changed_behind_the_page"')
    with open(studio.path, "wb") as f:
        f.write(behind)
    page.tab("variables")
    box = page.d.find_element(By.CSS_SELECTOR, '.variable[data-variable="d_obs"] tr[data-term="Near"] input.param[data-index="0"]')
    compiled = page.counter("compiled")
    box.clear()
    box.send_keys("4.5", Keys.TAB)
    page.wait_counter("compiled", compiled, "another edit")
    page.d.find_element(By.ID, "save").click()
    dialog = page.d.find_element(By.ID, "conflict")
    page.wait(lambda: dialog.is_displayed(), "the conflict dialog")
    check(studio.disk() == behind, "the file changed behind the page is not overwritten")
    diff = page.d.find_element(By.ID, "conflict-diff").text
    check("changed_behind_the_page" in diff, "the dialog shows the difference")
    page.shot("studio-save-conflict.png")
    page.d.find_element(By.ID, "conflict-reload").click()
    page.wait(lambda: not dialog.is_displayed(), "the reload")
    check(page.page_text().encode() == behind, "Reload shows the file as it is on disk")


def test_surface(page):
    page.tab("surface")
    page.wait(lambda: page.counter("surfaces") > 0, "the first surface")
    cells = page.d.find_elements(By.CSS_SELECTOR, "#surface svg rect.cell")
    check(len(cells) == 41 * 41, "the surface has 41 x 41 cells: %d" % len(cells))
    drawn = page.counter("surfaces")
    page.d.find_element(By.CSS_SELECTOR, '#surface-y option[value="theta"], #surface-y').click()
    page.js("const s = document.getElementById('surface-y'); s.value = 'theta'; s.dispatchEvent(new Event('change'))")
    page.wait_counter("surfaces", drawn, "the surface over d_obs and theta")
    check("theta" in page.d.find_element(By.CSS_SELECTOR, "#surface svg title").get_attribute("textContent"), "the surface is over theta")
    held = [r for r in page.d.find_elements(By.CSS_SELECTOR, "#surface-sliders .slider") if r.is_displayed()]
    check([r.get_attribute("data-input") for r in held] == ["v_rel", "phi"], "the other inputs have sliders")
    drawn = page.counter("surfaces")
    held[1].find_element(By.CSS_SELECTOR, "input[type=range]").send_keys(Keys.END)
    page.wait_counter("surfaces", drawn, "the surface to follow the held input")
    request = json.loads(page.js("return document.getElementById('surface').dataset.request"))
    check(request["inputs"][3] == 180, "the surface is drawn at the held input's new value: %r" % request["inputs"])
    page.shot("studio-surface.png")


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--fuzzy", required=True)
    parser.add_argument("--rules", required=True)
    parser.add_argument("--chromium", default="/usr/bin/chromium")
    parser.add_argument("--chromedriver", default="/usr/bin/chromedriver")
    parser.add_argument("--screenshots", default="")
    parser.add_argument("--latency-json", default="")
    args = parser.parse_args()
    if args.screenshots:
        os.makedirs(args.screenshots, exist_ok=True)
    started = time.monotonic()
    driver = browser(args.chromium, args.chromedriver)
    try:
        with Studio(args.fuzzy, os.path.join(args.rules, "collision_avoidance.json")) as studio:
            page = Page(driver, studio, args.screenshots)
            test_refusals(page, studio)
            driver.get(studio.url)
            page.wait(lambda: page.js("return document.body.dataset.ready") == "true" and page.counter("explained") > 0, "the page")
            check(driver.execute_async_script("""const done = arguments[0];
                fetch('/api/state').then((r) => done(r.status))"""), "(no token header)")
            status = driver.execute_async_script("const done = arguments[0]; fetch('/api/state').then((r) => done(r.status))")
            check(status == 403, "an API request without the token is refused: %r" % status)
            test_slider_is_fuzzy_eval(page, studio)
            latency = measure_latency(page)
            page.shot("studio-rule-viewer.png")  # with 8 to 16 rules firing
            if args.latency_json:
                with open(args.latency_json, "w") as f:
                    json.dump(latency, f, indent=2)
            test_term_edit(page, studio)
            test_invalid_rule(page, studio)
            test_save_and_conflict(page, studio)
            test_surface(page)
            errors = [e for e in driver.get_log("browser") if e["level"] == "SEVERE" and not any(s in e["message"] for s in ("403", "409"))]
            check(not errors, "no errors in the browser console: %r" % errors)
    finally:
        driver.quit()
    print("browser test took %.1f s" % (time.monotonic() - started))
    if failures:
        print("%d check(s) failed" % len(failures))
        return 1
    print("all studio browser checks passed")
    return 0


if __name__ == "__main__":
    sys.exit(main())
