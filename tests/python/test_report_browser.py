"""Every bundled scenario's HTML report (docs/report.md) in Debian's headless Chromium (issue 14).

For each scenarios/*.toml: `tirewear run FILE --report --output TMP` (conftest.py's cli_runs,
shared with test_module.py), then the report opens in
headless Chromium (tests/python/report_browser.py, selenium + chromium-driver) and

- the browser console has no error (SEVERE entry, uncaught exception, unhandled rejection),
  the page sets body's data-rendered (the plot count) and no data-render-error;
- every `.tw-plot` holds a Vega svg with data marks drawn (> 0), and the plots expected from
  the results folder are there: profile-<tire> and depthmap-<tire> for every tire of
  summary.json, a ts- plot when timeseries.csv exists, `vehicle` for a rig of several wheels;
- every table cell's data-value equals, as a float, the summary.json value at its
  PHASE.FIELD of its tire (or all_tires), and every phase (and total) x numeric field of
  summary.json has its cell (the oracle: summary.json, parsed here);
- every warning of summary.json is listed in #warnings by its code (the bundled R25B drum run
  warns: hardness_extrapolated, docs/warnings.md; the rear-axle runs wheel_lift);
- a full-page screenshot PNG (> 10 kB) is kept in $TIREWEAR_ARTIFACT_DIR (default
  test_artifacts/report/<scenario>.png in the build folder of $TIREWEAR_BINARY, which ctest
  sets to build/<preset>/tirewear; else build/release/).

A sweep's report (`tirewear sweep scenarios/r25b_load_sweep.toml --report`) draws its sweep-
plots. The 40,000 km life scenario's report is under 3 MB, and so is that of its variant with a
10 Hz time series (about 50,000 rows, decimated for display); their render time (navigation
start to data-rendered, performance.now()) is measured and printed, and written with every
report's size and render time to the artefact folder's measurements.json -- not asserted (no
timed unit tests).

The harness is itself checked on hand-made pages built from the installed Vega libraries: a
plot whose spec fails and a plot with no data must both fail it.

Generator issue this test found (2026-12-24, commit 7f4508f, fixed in 8c7d29e): the reports of
runs with warnings said "Warnings (0) / no warnings" (jobs/report.cc passed the warning count
to WarningsSection in the same call that counted them; C++ leaves the argument order open).

Scenarios naming "data:" files (directly or through their sweep base) skip, saying so, when
the data folder (TIREWEAR_DATA_DIR) is absent. The runs go two at a time (the CI's 2 cores).
"""

import json
import os
import pathlib
import sys
import tomllib

import pytest

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
import report_browser  # noqa: E402
from conftest import LIFE, LIFE_TS, SWEEP, run_env, run_timed  # noqa: E402

ROOT = pathlib.Path(os.environ.get("TIREWEAR_SOURCE_DIR", pathlib.Path(__file__).resolve().parents[2]))
SCENARIOS = sorted((ROOT / "scenarios").glob("*.toml"))
MAX_LIFE_REPORT_BYTES = 3_000_000  # issue 14: a 40,000 km projection's report under a few MB
MIN_SCREENSHOT_BYTES = 10_000
PNG_MAGIC = b"\x89PNG\r\n\x1a\n"

_why = report_browser.available()
pytestmark = pytest.mark.skipif(_why is not None, reason=_why or "")


@pytest.fixture(scope="session")
def runs(cli_runs):
    """The command line's runs of conftest.py (shared with test_module.py)."""
    return cli_runs


@pytest.fixture(scope="session")
def browser():
    """One headless Chromium for every page."""
    with report_browser.Browser() as b:
        yield b


@pytest.fixture(scope="session")
def measurements():
    """Report sizes [bytes] and render times [ms], written to measurements.json at the end."""
    data = {}
    yield data
    folder = report_browser.artifact_dir()
    folder.mkdir(parents=True, exist_ok=True)
    (folder / "measurements.json").write_text(json.dumps(data, indent=2, sort_keys=True) + "\n")


def _open(runs, browser, measurements, name):
    """The report of run `name` opened in the browser; the screenshot kept as <name>.png."""
    if name not in runs:
        pytest.skip(f"{name}: names data: files and the data folder (TIREWEAR_DATA_DIR) is absent")
    proc, folder, seconds = runs[name]
    assert proc.returncode == 0, f"{name}: exit {proc.returncode}\n{proc.stdout[-2000:]}\n{proc.stderr[-4000:]}"
    report = folder / "report.html"
    assert report.is_file(), f"{name}: no {report}; files: {sorted(p.name for p in folder.iterdir())}"
    shot = report_browser.artifact_dir() / f"{name.replace(':', '_')}.png"
    page = browser.open(report, screenshot=shot)
    measurements[name] = {"run_s": round(seconds, 2), "report_bytes": page.page_bytes,
                          "render_ms": page.render_ms, "plots": len(page.plots)}
    assert not page.problems(), f"{name}: " + "\n".join(page.problems())
    data = shot.read_bytes()
    assert data[:8] == PNG_MAGIC, f"{shot} is not a PNG"
    assert len(data) > MIN_SCREENSHOT_BYTES, f"{shot}: {len(data)} bytes"
    return page, folder


def _blocks_values(blocks):
    """{(block name, "PHASE.FIELD"): value} of every numeric field of every phase and total."""
    out = {}
    for tire, block in blocks:
        for phase in list(block["phases"]) + [block["total"]]:
            for field, value in phase.items():
                if isinstance(value, (int, float)) and not isinstance(value, bool):
                    out[(tire, f"{phase['name']}.{field}")] = value
    return out


def _summary_values(summary):
    """({(tire or "all_tires", "PHASE.FIELD"): value} of every numeric field of every phase and
    total in summary.json, the keys a table must show). A single tire's all_tires block repeats
    the tire (the report shows one table then): not required where its every value equals the
    tire's."""
    values = _blocks_values([(t["name"], t) for t in summary["tires"]])
    required = set(values)
    if "all_tires" in summary:
        all_tires = _blocks_values([("all_tires", summary["all_tires"])])
        values.update(all_tires)
        only = summary["tires"][0]["name"] if len(summary["tires"]) == 1 else None
        if not (only and all(values.get((only, k)) == v for (_, k), v in all_tires.items())):
            required |= set(all_tires)
    return values, required


def _check_tables(page, summary, name):
    """Every td[data-key] equals summary.json at its key; every required key has its cell."""
    values, required = _summary_values(summary)
    seen = {}
    for c in page.cells:
        k = (c["tire"], c["key"])
        assert k not in seen, f"{name}: cell {k} twice"
        assert k in values, f"{name}: cell {k} has no numeric value in summary.json"
        assert c["value"] is not None, f"{name}: cell {k} has no data-value"
        assert float(c["value"]) == values[k], f"{name}: {k}: report {c['value']} != summary.json {values[k]!r}"
        seen[k] = c["value"]
    missing = sorted(required - set(seen))
    assert not missing, f"{name}: {len(missing)} summary.json values have no table cell, e.g. {missing[:5]}"


def _check_warnings(page, summary, name):
    assert page.warnings_section is not None, f"{name}: no section#warnings"
    codes = [w["code"] for w in page.warnings]
    for w in summary["warnings"]:
        assert w["code"] in codes, f"{name}: warning {w['code']} ({w.get('where')}) not in #warnings: {codes}"
    assert len(page.warnings) == len(summary["warnings"]), \
        f"{name}: {len(page.warnings)} li.tw-warning, summary.json has {len(summary['warnings'])} warnings"
    if not summary["warnings"]:
        assert "no warnings" in page.warnings_section.lower(), f"{name}: #warnings: {page.warnings_section!r}"


@pytest.mark.parametrize("name", [s.stem for s in SCENARIOS])
def test_scenario_report(runs, browser, measurements, name):
    """Opens without console errors, draws every plot, its tables equal summary.json, it shows
    every warning and the scenario, and a screenshot is kept."""
    page, folder = _open(runs, browser, measurements, name)
    summary = json.loads((folder / "summary.json").read_text())
    names = page.plot_names
    assert len(names) == len(set(names)), f"{name}: plot names repeat: {names}"
    expected = [f"{kind}-{t['name']}" for t in summary["tires"] for kind in ("profile", "depthmap")]
    if (folder / "timeseries.csv").is_file():
        assert any(n.startswith("ts-") for n in names), f"{name}: timeseries.csv but no ts- plot: {names}"
    if len(summary["tires"]) > 1:
        expected.append("vehicle")
    missing = [n for n in expected if n not in names]
    assert not missing, f"{name}: plots {missing} missing; the page has {names}"
    _check_tables(page, summary, name)
    _check_warnings(page, summary, name)
    scenario_file = folder / "scenario.toml"
    if scenario_file.is_file():
        assert page.scenario is not None and page.scenario.strip() == scenario_file.read_text().strip(), \
            f"{name}: details#scenario differs from scenario.toml"


def test_a_warning_run_shows_its_warnings(runs, browser, measurements):
    """The R25B drum run warns (hardness_extrapolated at T_b, docs/warnings.md); its report
    lists each warning by code with its message. Guards the check above from being vacuous."""
    page, folder = _open(runs, browser, measurements, "r25b_drum")
    summary = json.loads((folder / "summary.json").read_text())
    assert summary["warnings"], "r25b_drum no longer warns: pick another warning scenario"
    _check_warnings(page, summary, "r25b_drum")
    for w, li in zip(summary["warnings"], page.warnings):
        assert li["code"] == w["code"]
        assert w["message"] in li["text"], f"{li} lacks the message {w['message']!r}"


def test_sweep_report(runs, browser, measurements):
    """`tirewear sweep --report`: the sweep's report draws its sweep- plot(s) and lists every
    case's warnings."""
    name = "sweep:" + SWEEP
    page, folder = _open(runs, browser, measurements, name)
    sweep_plots = [p for p in page.plots if p.name.startswith("sweep-")]
    assert sweep_plots, f"{name}: no sweep- plot: {page.plot_names}"
    # The ranking figure and every [sweep] report_figures entry of the sweep file get a plot
    # (plot names: the figure with '.' written '_', docs/report.md).
    with open(ROOT / "scenarios" / f"{SWEEP}.toml", "rb") as f:
        spec = tomllib.load(f)["sweep"]
    for figure in [spec.get("figure", "total.mass_loss_g")] + spec.get("report_figures", []):
        plot = "sweep-" + figure.replace(".", "_")
        assert any(n == plot or n.startswith(plot + "-") for n in page.plot_names), \
            f"{name}: no plot {plot} for {figure}: {page.plot_names}"
    for p in sweep_plots:
        assert p.data_marks > 0, f"{name}: {p.name} draws nothing"
    # Every case's warnings (its summary.json) are listed, by code, in the sweep's #warnings.
    cases = sorted(folder.glob("case_*/summary.json"))
    assert cases, f"{name}: no case_*/summary.json in {folder}"
    expected = [w["code"] for c in cases for w in json.loads(c.read_text())["warnings"]]
    assert sorted(w["code"] for w in page.warnings) == sorted(expected), \
        f"{name}: #warnings {[w['code'] for w in page.warnings]}, the cases' summary.json {expected}"


@pytest.mark.parametrize("name", [LIFE, LIFE_TS])
def test_life_report_size_and_render_time(runs, browser, measurements, name):
    """The 40,000 km projection's report stays under 3 MB, also with a 10 Hz time series (the
    decimated one); its render time is printed, and the time-series plots are drawn."""
    page, folder = _open(runs, browser, measurements, name)
    print(f"{name}: report.html {page.page_bytes} bytes, rendered in {page.render_ms} ms "
          f"(performance.now() at data-rendered), {len(page.plots)} plots")
    assert page.page_bytes < MAX_LIFE_REPORT_BYTES, f"{name}: report.html is {page.page_bytes} bytes"
    if name == LIFE_TS:
        assert (folder / "timeseries.csv").is_file()
        assert any(p.name.startswith("ts-") for p in page.plots), page.plot_names


def test_report_command_is_byte_identical(runs, tirewear_binary, tmp_path, data_dir):
    """`tirewear report DIR --output F` of a run folder gives the same bytes as the report
    `run --report` wrote into it (the same results folder, the same report)."""
    proc, folder, _ = runs["r25b_drum"]
    assert proc.returncode == 0
    again = tmp_path / "again.html"
    p, _ = run_timed([tirewear_binary, "report", folder, "--output", again], run_env(data_dir))
    assert p.returncode == 0, p.stderr
    assert again.read_bytes() == (folder / "report.html").read_bytes()


# --- the harness itself, on hand-made pages that follow the contract --------------------------

def _web_dir():
    d = pathlib.Path(os.environ.get("TIREWEAR_WEB_DIR", ROOT / "node_modules"))
    libs = [d / "vega/build/vega.min.js", d / "vega-lite/build/vega-lite.min.js",
            d / "vega-embed/build/vega-embed.min.js"]
    missing = [str(p) for p in libs if not p.is_file()]
    if missing:
        pytest.skip(f"{missing} missing: run scripts/install_deps.sh (npm ci)")
    return libs


def _hand_page(path, specs):
    """A page following the report's contract: the libraries inlined, one .tw-plot per spec,
    data-rendered after every vegaEmbed resolved, data-render-error and console.error on a
    failure."""
    libs = "".join("<script>" + p.read_text().replace("</script", "<\\/script") + "</script>\n" for p in _web_dir())
    divs = "".join(f'<div class="tw-plot" id="plot-{n}" data-plot="{n}"></div>\n' for n in specs)
    js = ("var specs = " + json.dumps(specs) + ";\n"
          "var ps = Object.keys(specs).map(function (n) { return vegaEmbed("
          "document.getElementById('plot-' + n), specs[n], {renderer: 'svg', actions: false}); });\n"
          "Promise.all(ps).then(function () { document.body.dataset.rendered = String(ps.length); })"
          ".catch(function (e) { console.error('report: ' + e); document.body.dataset.renderError = String(e); });\n")
    path.write_text(f'<!DOCTYPE html><html><head><meta charset="utf-8">{libs}</head><body>'
                    f'<section id="warnings">no warnings</section>{divs}<script>{js}</script></body></html>')
    return path


def _line(values):
    return {"data": {"values": values}, "mark": "line",
            "encoding": {"x": {"field": "x", "type": "quantitative"}, "y": {"field": "y", "type": "quantitative"}}}


def test_harness_passes_a_good_page_and_fails_broken_ones(browser, tmp_path):
    """A drawn line passes; a spec that throws (unknown mark) and a plot with no data fail,
    naming the plot or the error."""
    pts = [{"x": i, "y": i * i} for i in range(10)]
    good = browser.open(_hand_page(tmp_path / "good.html", {"a": _line(pts)}))
    assert not good.problems(), good.problems()
    assert good.plots[0].marks.get("line") == 1

    bad_spec = _line(pts)
    bad_spec["mark"] = "no_such_mark"
    bad = browser.open(_hand_page(tmp_path / "bad.html", {"a": _line(pts), "b": bad_spec}))
    assert bad.errors and bad.render_error is not None, bad

    empty = browser.open(_hand_page(tmp_path / "empty.html", {"a": _line(pts), "e": _line([])}))
    assert "plot e: no data marks drawn" in empty.problems(), empty.problems()
    assert not [p for p in empty.problems() if "plot a" in p]
