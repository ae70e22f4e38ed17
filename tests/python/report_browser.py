"""Opens a tirewear HTML report (docs/report.md) in Debian's headless Chromium and reads it back.

Used by tests/python/test_report_browser.py, and by hand:

    /usr/bin/python3 tests/python/report_browser.py results/x/report.html [--screenshot FILE.png]

prints what the page rendered (plots and their marks, console errors, the render time) and
exits 1 when the page failed (a console error, a render error, a plot without marks).

Needs the Debian packages chromium, chromium-driver and python3-selenium
(scripts/install_deps.sh). The report's HTML contract (docs/report.md, brief report14):

- every plot is `<div class="tw-plot" data-plot="NAME">` holding the svg that vega-embed draws
  (renderer "svg"); once every plot is drawn the page sets `document.body.dataset.rendered`
  to the number of plots, on a failure `document.body.dataset.renderError` (and logs it with
  console.error);
- tables `<table class="tw-summary" data-tire="NAME|all_tires">` with cells
  `<td data-key="PHASE.FIELD" data-value="V">` (V the summary.json token);
- `<section id="warnings">` with `<li class="tw-warning" data-code="CODE">` per warning.

Marks are counted from Vega's svg scenegraph: each mark is a `<g class="mark-TYPE role-mark">`
whose children are the drawn items (path for rect/symbol/line/area/arc, line for rule, text for
text). Axes, legends and titles carry other roles (role-axis-*, role-legend-*, role-title) and
are not counted as data marks.
"""

import dataclasses
import os
import pathlib
import sys
import time

CHROMIUM = "/usr/bin/chromium"
CHROMEDRIVER = "/usr/bin/chromedriver"
RENDER_TIMEOUT_S = 20.0
WINDOW = (1366, 900)  # a laptop's width [px]

# Runs before the page's own scripts (CDP Page.addScriptToEvaluateOnNewDocument): keeps
# uncaught exceptions and unhandled promise rejections, and the time [ms since navigation
# start, performance.now()] when body's data-rendered or data-render-error first appears.
_INSTRUMENT_JS = r"""
window.__tw = {errors: [], renderedMs: null, renderErrorMs: null};
window.addEventListener('error', function (e) {
  window.__tw.errors.push('uncaught: ' + (e.message || String(e)) + ' at ' +
                          (e.filename || '?') + ':' + (e.lineno || 0));
});
window.addEventListener('unhandledrejection', function (e) {
  var r = e.reason;
  window.__tw.errors.push('unhandled rejection: ' + (r && r.stack ? r.stack : String(r)));
});
new MutationObserver(function () {
  var b = document.body;
  if (!b) return;
  if (window.__tw.renderedMs === null && b.dataset.rendered !== undefined)
    window.__tw.renderedMs = performance.now();
  if (window.__tw.renderErrorMs === null && b.dataset.renderError !== undefined)
    window.__tw.renderErrorMs = performance.now();
}).observe(document, {attributes: true, subtree: true,
                      attributeFilter: ['data-rendered', 'data-render-error']});
"""

# Reads every plot's marks, the tables and the warnings out of the rendered page.
_READ_JS = r"""
var out = {plots: [], cells: [], warnings: [], warningsSection: null, scenario: null};
document.querySelectorAll('.tw-plot').forEach(function (el) {
  var p = {name: el.dataset.plot || el.id, id: el.id, svgs: el.querySelectorAll('svg').length,
           canvases: el.querySelectorAll('canvas').length, marks: {}, dataMarks: 0,
           width: el.getBoundingClientRect().width, height: el.getBoundingClientRect().height};
  el.querySelectorAll('svg g.role-mark').forEach(function (g) {
    var type = null;
    g.classList.forEach(function (c) { if (c.indexOf('mark-') === 0) type = c.slice(5); });
    if (type === 'group') return;  // a group mark holds other marks, counted themselves
    var n = 0;
    Array.prototype.forEach.call(g.children, function (c) {
      var tag = c.tagName.toLowerCase();
      if (tag === 'path') { if ((c.getAttribute('d') || '').length > 0) n++; }
      else if (tag === 'line' || tag === 'text' || tag === 'rect' || tag === 'circle' ||
               tag === 'image') n++;
      else if (tag === 'g') n++;  // e.g. a text or arc item wrapped in its own group
    });
    p.marks[type] = (p.marks[type] || 0) + n;
    p.dataMarks += n;
  });
  out.plots.push(p);
});
document.querySelectorAll('table.tw-summary').forEach(function (t) {
  t.querySelectorAll('td[data-key]').forEach(function (td) {
    out.cells.push({tire: t.dataset.tire, key: td.dataset.key, value: td.dataset.value,
                    shown: td.textContent.trim()});
  });
});
var w = document.getElementById('warnings');
if (w) {
  out.warningsSection = w.textContent.trim();
  w.querySelectorAll('li.tw-warning').forEach(function (li) {
    out.warnings.push({code: li.dataset.code, text: li.textContent.trim()});
  });
}
var s = document.querySelector('details#scenario pre');
if (s) out.scenario = s.textContent;
out.rendered = document.body.dataset.rendered === undefined ? null : document.body.dataset.rendered;
out.renderError = document.body.dataset.renderError === undefined ? null :
                  document.body.dataset.renderError;
out.instrumented = window.__tw || null;
return out;
"""


@dataclasses.dataclass
class Plot:
    """One `.tw-plot`: its name, how many svg elements it holds, its data marks by Vega mark
    type (rect, line, symbol, rule, text, area, ...) and their total, its box [CSS px]."""

    name: str
    svgs: int
    marks: dict
    data_marks: int
    width: float
    height: float


@dataclasses.dataclass
class PageResult:
    """What the browser saw of one report."""

    path: pathlib.Path
    rendered: str | None  # body's data-rendered (the plot count), None when never set
    render_error: str | None  # body's data-render-error
    render_ms: float | None  # navigation start to data-rendered, performance.now() [ms]
    console: list  # every browser console entry: dicts with level, message
    errors: list  # SEVERE console entries, uncaught exceptions, unhandled rejections [str]
    plots: list  # [Plot]
    cells: list  # [dict(tire, key, value, shown)] of every td[data-key]
    warnings: list  # [dict(code, text)] of every li.tw-warning in #warnings
    warnings_section: str | None  # #warnings' text, None when the section is missing
    scenario: str | None  # the text of details#scenario pre
    screenshot: pathlib.Path | None
    page_bytes: int

    @property
    def plot_names(self):
        """The data-plot names, in page order."""
        return [p.name for p in self.plots]

    def problems(self):
        """Why the page fails the report's contract (empty when it passes): console errors,
        a render error, no data-rendered, a plot count that differs from data-rendered,
        plots without data marks."""
        out = list(self.errors)
        if self.render_error is not None:
            out.append(f"renderError: {self.render_error}")
        if self.rendered is None:
            out.append("document.body.dataset.rendered never set")
        elif self.rendered != str(len(self.plots)):
            out.append(f"dataset.rendered = {self.rendered} but the page has {len(self.plots)} .tw-plot")
        for p in self.plots:
            if p.svgs == 0:
                out.append(f"plot {p.name}: no svg")
            elif p.data_marks == 0:
                out.append(f"plot {p.name}: no data marks drawn")
        return out


def artifact_dir():
    """Where screenshots go: $TIREWEAR_ARTIFACT_DIR, else test_artifacts/report in the build
    folder of $TIREWEAR_BINARY (ctest sets it to build/<preset>/tirewear), else
    build/release/test_artifacts/report in the checkout."""
    value = os.environ.get("TIREWEAR_ARTIFACT_DIR", "")
    if value:
        return pathlib.Path(value)
    binary = os.environ.get("TIREWEAR_BINARY", "")
    build = pathlib.Path(binary).resolve().parent if binary else \
        pathlib.Path(__file__).resolve().parents[2] / "build" / "release"
    return build / "test_artifacts" / "report"


def available():
    """None when headless Chromium can be driven here, else why not (for a pytest skip)."""
    for path in (CHROMIUM, CHROMEDRIVER):
        if not os.path.exists(path):
            return f"{path} missing: run scripts/install_deps.sh (chromium, chromium-driver)"
    try:
        import selenium  # noqa: F401
    except ImportError:
        return "python3-selenium missing: run scripts/install_deps.sh"
    return None


class Browser:
    """One headless Chromium (selenium + chromedriver), reused for several pages.

    with Browser() as b:
        result = b.open(path, screenshot=png_path)
    """

    def __init__(self, window=WINDOW):
        from selenium import webdriver
        from selenium.webdriver.chrome.service import Service

        options = webdriver.ChromeOptions()
        options.binary_location = CHROMIUM
        for arg in ("--headless=new", "--no-sandbox", "--disable-gpu", "--disable-dev-shm-usage",
                    f"--window-size={window[0]},{window[1]}", "--hide-scrollbars",
                    "--force-device-scale-factor=1"):
            options.add_argument(arg)
        options.set_capability("goog:loggingPrefs", {"browser": "ALL"})
        self.driver = webdriver.Chrome(service=Service(CHROMEDRIVER), options=options)
        self.driver.set_page_load_timeout(60)

    def close(self):
        """Quits the browser."""
        if self.driver is not None:
            self.driver.quit()
            self.driver = None

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()

    def open(self, path, screenshot=None, timeout_s=RENDER_TIMEOUT_S):
        """Loads the report at path (file://), waits up to timeout_s [s] for data-rendered or
        data-render-error, reads the page and saves a full-page PNG to screenshot (a path;
        None: no screenshot). Returns a PageResult."""
        path = pathlib.Path(path).resolve()
        d = self.driver
        d.get_log("browser")  # drop what an earlier page left
        script = d.execute_cdp_cmd("Page.addScriptToEvaluateOnNewDocument", {"source": _INSTRUMENT_JS})
        try:
            d.get(path.as_uri())
            deadline = time.monotonic() + timeout_s
            while time.monotonic() < deadline:
                state = d.execute_script(
                    "return [document.body ? document.body.dataset.rendered : undefined,"
                    " document.body ? document.body.dataset.renderError : undefined];")
                if state[0] is not None or state[1] is not None:
                    break
                time.sleep(0.05)
            data = d.execute_script(_READ_JS)
            shot = None
            if screenshot is not None:
                shot = pathlib.Path(screenshot)
                shot.parent.mkdir(parents=True, exist_ok=True)
                shot.write_bytes(self._full_page_png())
            console = [{"level": e.get("level"), "message": e.get("message")} for e in d.get_log("browser")]
        finally:
            d.execute_cdp_cmd("Page.removeScriptToEvaluateOnNewDocument", {"identifier": script["identifier"]})
        inst = data.get("instrumented") or {}
        errors = [f"console {e['level']}: {e['message']}" for e in console if e["level"] == "SEVERE"]
        errors += list(inst.get("errors") or [])
        plots = [Plot(p["name"], p["svgs"], p["marks"], p["dataMarks"], p["width"], p["height"])
                 for p in data["plots"]]
        return PageResult(path=path, rendered=data["rendered"], render_error=data["renderError"],
                          render_ms=inst.get("renderedMs"), console=console, errors=errors,
                          plots=plots, cells=data["cells"], warnings=data["warnings"],
                          warnings_section=data["warningsSection"], scenario=data["scenario"],
                          screenshot=shot, page_bytes=path.stat().st_size)

    def _full_page_png(self):
        """The whole page (not only the window) as PNG bytes, through CDP."""
        import base64

        m = self.driver.execute_cdp_cmd("Page.getLayoutMetrics", {})
        size = m.get("cssContentSize") or m["contentSize"]
        width = max(1, int(size["width"]))
        height = max(1, min(int(size["height"]), 16000))  # keep a very long page's PNG bounded
        shot = self.driver.execute_cdp_cmd("Page.captureScreenshot", {
            "format": "png", "captureBeyondViewport": True,
            "clip": {"x": 0, "y": 0, "width": width, "height": height, "scale": 1}})
        return base64.b64decode(shot["data"])


def open_report(path, screenshot=None, timeout_s=RENDER_TIMEOUT_S):
    """Opens one report in a fresh browser; see Browser.open."""
    with Browser() as b:
        return b.open(path, screenshot=screenshot, timeout_s=timeout_s)


def main(argv):
    """By hand: report_browser.py REPORT.html [--screenshot FILE.png]."""
    import argparse

    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("report")
    ap.add_argument("--screenshot", help="PNG path (default: the artefact folder/<folder name>.png)")
    args = ap.parse_args(argv)
    why = available()
    if why:
        print(why, file=sys.stderr)
        return 2
    report = pathlib.Path(args.report)
    if not report.is_file():
        print(f"{report}: no such file", file=sys.stderr)
        return 2
    shot = pathlib.Path(args.screenshot) if args.screenshot else artifact_dir() / f"{report.resolve().parent.name}.png"
    r = open_report(report, screenshot=shot)
    print(f"{r.path}: {r.page_bytes} bytes, rendered={r.rendered}, render {r.render_ms} ms")
    for p in r.plots:
        print(f"  plot {p.name}: {p.data_marks} data marks {p.marks} ({p.width:.0f} x {p.height:.0f} px)")
    print(f"  {len(r.cells)} table cells, {len(r.warnings)} warnings: {[w['code'] for w in r.warnings]}")
    for e in r.console:
        print(f"  console {e['level']}: {e['message']}")
    print(f"  screenshot: {r.screenshot}")
    problems = r.problems()
    for p in problems:
        print(f"FAIL: {p}")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
