"""The Python module against the command line and against physics (issue 13, must-shows).

- Every bundled scenario: tirewear.load(FILE).run() gives the files `tirewear run FILE` writes,
  byte for byte (the CLI is the reference: the module must add nothing and lose nothing; the
  CLI's runs are conftest.py's cli_runs, shared with test_report_browser.py).
- A local sweep, a calibration and a tire fit from Python equal the CLI's.
- Setting a key moves the figure it should, in the direction (and where the law is exact, by
  the ratio) that the law says, over several points.
- Bad input raises tirewear.InputError with the file, the line and the key.
- The GIL is released: two runs on two threads overlap in time, judged by the engine's own
  start and end stamps (time.monotonic), not by a speed threshold.
"""

import concurrent.futures
import json
import os
import pathlib
import re
import subprocess
import threading
import tomllib

import numpy as np
import pytest

import tirewear

ROOT = pathlib.Path(os.environ.get("TIREWEAR_SOURCE_DIR", pathlib.Path(__file__).resolve().parents[2]))
SCENARIOS = sorted((ROOT / "scenarios").glob("*.toml"))


# -- module == CLI ------------------------------------------------------------------------------
@pytest.fixture(scope="session")
def module_runs(cli_runs):
    """tirewear.load(FILE).run() of every scenario the CLI ran (conftest.py cli_runs), FILE
    relative to the checkout as the CLI got it, two runs at a time on two threads (the GIL is
    released while the engine runs): {stem: Result or the exception}."""
    names = [p.stem for p in SCENARIOS if p.stem in cli_runs]

    def one(stem):
        try:
            return tirewear.load(f"scenarios/{stem}.toml").run()
        except Exception as e:  # noqa: BLE001 (reported by the test of that scenario)
            return e

    cwd = os.getcwd()
    os.chdir(ROOT)  # relative file keys resolve as for the CLI, which ran from the checkout
    try:
        with concurrent.futures.ThreadPoolExecutor(max_workers=2) as pool:
            return dict(zip(names, pool.map(one, names)))
    finally:
        os.chdir(cwd)


@pytest.mark.parametrize("scenario", SCENARIOS, ids=[p.stem for p in SCENARIOS])
def test_module_equals_cli_for_every_bundled_scenario(scenario, cli_runs, module_runs):
    if scenario.stem not in cli_runs:
        pytest.skip(f"{scenario.name} reads the external data folder, which is absent")
    proc, out, _ = cli_runs[scenario.stem]
    assert proc.returncode == 0, proc.stderr
    result = module_runs[scenario.stem]
    if isinstance(result, Exception):
        raise result
    # The folder also holds the result set's marker (.tirewear-result-set, io/output_file.h) and
    # the report (--report), which the module writes only when asked (tirewear.report).
    written = sorted(p.name for p in out.iterdir() if not p.name.startswith(".") and p.name != "report.html")
    assert sorted(result.files) == written
    for name in written:
        assert result.files[name] == (out / name).read_text(encoding="utf-8"), name
    # The dict and the arrays say what the files say.
    assert result.summary == json.loads((out / "summary.json").read_text(encoding="utf-8"))
    if "timeseries.csv" in result.files:
        lines = result.files["timeseries.csv"].splitlines()
        assert lines[0].split(",") == ["phase"] + result.timeseries_columns
        assert result.timeseries.shape == (len(lines) - 1, len(result.timeseries_columns))
        frame = result.timeseries_frame()
        assert list(frame.columns) == ["phase"] + result.timeseries_columns
        assert list(frame["phase"]) == result.timeseries_phase


def _in_root(fn):
    cwd = os.getcwd()
    os.chdir(ROOT)
    try:
        return fn()
    finally:
        os.chdir(cwd)


def test_local_sweep_equals_cli_sweep(tirewear_binary, tmp_path):
    # A sweep built from Python (values=) and the same [sweep] table in a file run by the CLI.
    base = ROOT / "scenarios" / "r25b_load_sweep.toml"
    s = tirewear.load(base)
    r = tirewear.sweep(
        s, values={"rig.load_n": [800.0, 1200.0]}, figure="total.mass_loss_g", output=tmp_path / "py"
    )
    assert [c["ok"] for c in r.cases] == [True, True]
    sweep_file = tmp_path / "sweep.toml"
    sweep_file.write_text(
        tirewear._core.sweep_text(
            s.text, s.source, {"rig.load_n": [800.0, 1200.0]}, "grid", "total.mass_loss_g", "min"
        ),
        encoding="utf-8",
    )
    # The composed base case names its files relative to scenarios/: run the CLI on a copy there.
    local = ROOT / "scenarios" / f".pytest_sweep_{os.getpid()}.toml"
    local.write_text(sweep_file.read_text(encoding="utf-8"), encoding="utf-8")
    try:
        subprocess.run(
            [str(tirewear_binary), "sweep", str(local), "--output", str(tmp_path / "cli"), "-j", "2"],
            check=True,
            capture_output=True,
        )
    finally:
        local.unlink()
    assert (tmp_path / "py" / "sweep.csv").read_text() == (tmp_path / "cli" / "sweep.csv").read_text()
    assert r.csv == (tmp_path / "cli" / "sweep.csv").read_text()
    for case in ("case_000", "case_001"):
        for f in ("summary.json", "wear_profile.csv"):
            assert (tmp_path / "py" / case / f).read_bytes() == (tmp_path / "cli" / case / f).read_bytes()


def test_fit_tire_equals_cli(tirewear_binary, tmp_path):
    tir = ROOT / "scenarios" / "tires" / "c_segment_205_55_r16.tir"
    d = tirewear.fit_tire(tir, write=tmp_path / "py.toml")
    subprocess.run(
        [str(tirewear_binary), "fit-tire", str(tir), "--write", str(tmp_path / "cli.toml")],
        check=True,
        capture_output=True,
    )
    assert (tmp_path / "py.toml").read_text() == (tmp_path / "cli.toml").read_text()
    assert d["toml"] == (tmp_path / "cli.toml").read_text()
    # Five loads 0.5-1.5 FNOMIN (jobs/tire_fit.h), each with both models' stiffness.
    assert [round(p["load_n"] / d["nominal_load_n"], 6) for p in d["points"]] == [0.5, 0.75, 1.0, 1.25, 1.5]


def test_calibrate_equals_cli(tirewear_binary, tmp_path):
    # One measured phase mass: the coefficient the CLI prints and the calibrated file it writes.
    base = "scenarios/r25b_load_sweep.toml"
    s = _in_root(lambda: tirewear.load(base))
    calibrated, info = tirewear.calibrate(s, phase="WT1", mass_g=1.0)
    out = subprocess.run(
        [str(tirewear_binary), "calibrate", base, "--phase", "WT1", "--mass-g", "1.0",
         "--output", str(tmp_path / "cli")],
        cwd=ROOT,
        check=True,
        capture_output=True,
        text=True,
    ).stdout
    assert f"coefficient: {info['coefficient']:.6g} (SI)" in out
    cli_text = (tmp_path / "cli" / f"{s.name}_calibrated.toml").read_text()
    assert calibrated.dump() == tirewear.from_text(cli_text, "cli", str(ROOT / "scenarios")).dump()
    # The calibration point is met (its own tolerance, 1e-6 relative: jobs/calibration.h).
    assert info["predicted_mass_g"] == pytest.approx(1.0, rel=1e-5)


# -- keys move the figures the physics says --------------------------------------------------
def _drum_wt1():
    """The drum test's first 15-minute test alone (the load sweep's base case)."""
    return _in_root(lambda: tirewear.load("scenarios/r25b_load_sweep.toml"))


def test_reading_and_setting_keys_by_name():
    s = _drum_wt1()
    assert s["rig.load_n"] == 978.6  # scenarios/r25b_drum.toml
    assert s["tire.pressure_kpa"] == 82.74
    assert s["wear.law"] == "archard_hardness"
    s["rig.load_n"] = 1100
    assert s["rig.load_n"] == 1100.0
    t = s.with_values({"tire.pressure_kpa": 90.0, "output.timeseries_rate_hz": 0})
    assert (t["tire.pressure_kpa"], s["tire.pressure_kpa"]) == (90.0, 82.74)
    assert t.run().timeseries.shape[0] == 0


def test_dict_and_text_give_the_file_scenario():
    # The same sections from a file, its text and its dict (read by Python's tomllib): the same
    # resolved scenario.
    path = ROOT / "scenarios" / "r25b_drum.toml"
    with open(path, "rb") as f:
        d = tomllib.load(f)
    from_file = tirewear.load(path)
    from_text = tirewear.from_text(path.read_text(encoding="utf-8"), str(path), path.parent)
    from_dict = tirewear.from_dict(d, str(path), path.parent)
    # The dump carries a file's end-of-line comments along; a dict has none.
    def values(dump):
        return [re.sub(r"\s+# .*$", "", line) for line in dump.splitlines()]

    assert from_file.dump() == from_text.dump()
    assert values(from_file.dump()) == values(from_dict.dump())


def test_tread_density_scales_mass_not_volume():
    # m = rho V (the definition of the mass loss): the worn volume is the wear law's, the
    # density only converts it, so mass scales exactly with it and the volume stays.
    s = _drum_wt1().with_values({"output.timeseries_rate_hz": 0})
    rho0 = s["tire.tread_density_kg_m3"]
    runs = [s.with_values({"tire.tread_density_kg_m3": rho0 * f}).run() for f in (0.8, 1.0, 1.25)]
    v = [r.figures["total.volume_loss_mm3"] for r in runs]
    m = [r.figures["total.mass_loss_g"] for r in runs]
    assert v[0] == pytest.approx(v[1], rel=1e-12) and v[2] == pytest.approx(v[1], rel=1e-12)
    assert [mi / m[1] for mi in m] == pytest.approx([0.8, 1.0, 1.25], rel=1e-9)


def test_wear_coefficient_raises_wear():
    # Archard's law (docs/model_reference.md, wear laws): dV = k dE / H; a larger k wears more
    # at every point. The tread feeds back (a worn tread changes the footprint), so the ratio
    # is not exactly k's; the direction is the law's.
    s = _drum_wt1().with_values({"output.timeseries_rate_hz": 0})
    k0 = s["wear.archard_hardness_k_mm3_shore_per_j"]
    m = [s.with_values({"wear.archard_hardness_k_mm3_shore_per_j": k0 * f}).run().figures["total.mass_loss_g"]
         for f in (0.5, 1.0, 2.0)]
    assert m[0] < m[1] < m[2]


def test_crane_lateral_wear_linear_in_power_law_coefficient():
    # The multi-axle study's eq. 37: dm/dt = a P_f^b A_patch, linear in a: the lateral wear of
    # every wheel scales exactly with a, and with b fixed nothing else changes.
    s = _in_root(lambda: tirewear.load("scenarios/crane_6axle.toml")).with_values(
        {"output.timeseries_rate_hz": 0}
    )
    a0 = s["wear.power_law_k1_kg_per_m2_s"]
    runs = [s.with_values({"wear.power_law_k1_kg_per_m2_s": a0 * f}).run() for f in (0.5, 1.0, 3.0)]
    total = [r.figures["lateral_wear.total_mass_g"] for r in runs]
    assert [t / total[1] for t in total] == pytest.approx([0.5, 1.0, 3.0], rel=1e-9)


ROUTE_CSV = """distance_m,curvature_1pm,grade_pct,speed_kmh
0,0,0,90
300,0,0,90
300.001,0.02,0,90
457,0.02,0,90
457.001,0,0,90
757,0,0,90
757.001,-0.02,0,90
914,-0.02,0,90
914.001,0,0,90
1200,0,0,90
"""


def test_car_wears_more_with_faster_cornering(tmp_path):
    # Schlaefle et al. (Atmosphere 2023, the passenger compound's source): tire wear rises
    # steeply with lateral acceleration. On a route of two 50 m arcs under a 90 km/h limit, the
    # planned speed in the arcs is bound by the lateral acceleration (v = sqrt(a R)): a higher
    # bound corners faster, with more side force, and wears more per km, at every point.
    route = tmp_path / "route.csv"
    route.write_text(ROUTE_CSV, encoding="utf-8")
    s = _in_root(lambda: tirewear.load("scenarios/passenger_car_gps.toml")).with_values(
        {
            "output.timeseries_rate_hz": 0,
            "phase[0].route": "route_csv",
            "phase[0].route_file": str(route),
            "phase[0].route_speed": "limit",
        }
    )
    mg = [s.with_values({"phase[0].route_max_lateral_ms2": a}).run().figures["abrasion_figures.mg_per_km"]
          for a in (1.5, 2.5, 3.5)]
    assert mg[0] < mg[1] < mg[2]


# -- bad input ---------------------------------------------------------------------------------
def test_bad_file_raises_with_file_line_and_key(tmp_path):
    text = (ROOT / "scenarios" / "r25b_drum.toml").read_text(encoding="utf-8").splitlines()
    line = next(i for i, l in enumerate(text) if l.startswith("load_n")) + 1
    text[line - 1] = "load_n = -978.6"
    bad = tmp_path / "bad.toml"
    bad.write_text("\n".join(text) + "\n", encoding="utf-8")
    with pytest.raises(tirewear.InputError) as e:
        tirewear.load(bad)
    assert (e.value.file, e.value.line, e.value.key) == (str(bad), line, "rig.load_n")
    assert str(e.value).startswith(f"{bad}:{line}: key 'rig.load_n': ")
    assert isinstance(e.value, ValueError)


def test_bad_text_dict_and_values_raise_with_key():
    lines = (ROOT / "scenarios" / "r25b_drum.toml").read_text(encoding="utf-8").splitlines()
    at = lines.index("[tire]") + 1
    lines.insert(at, "no_such_key = 1")
    with pytest.raises(tirewear.InputError) as e:
        tirewear.from_text("\n".join(lines), source="mine.toml", base_dir=ROOT / "scenarios")
    assert (e.value.file, e.value.line, e.value.key) == ("mine.toml", at + 1, "tire.no_such_key")
    with open(ROOT / "scenarios" / "r25b_drum.toml", "rb") as f:
        d = tomllib.load(f)
    d["rig"]["type"] = "no_such_rig"
    with pytest.raises(tirewear.InputError) as e:
        tirewear.from_dict(d)
    assert e.value.file == "<dict>" and e.value.key == "rig.type"
    s = _drum_wt1()
    with pytest.raises(tirewear.InputError) as e:
        s["rig.load_n"] = -1.0
    assert e.value.key == "rig.load_n" and e.value.line == 0 and "set from Python" in e.value.file
    assert s["rig.load_n"] == 978.6  # unchanged
    with pytest.raises(tirewear.InputError) as e:
        s["tire.no_such_key"] = 1.0
    assert e.value.key == "tire.no_such_key"
    with pytest.raises(tirewear.InputError) as e:
        s["phase[7].duration_s"] = 1.0
    assert e.value.key == "phase[7].duration_s"
    with pytest.raises(tirewear.InputError) as e:
        s["rig.no_such_key"]
    assert e.value.key == "rig.no_such_key"
    with pytest.raises(tirewear.InputError) as e:
        tirewear.sweep(s, values={"rig.no_such_key": [1.0, 2.0]})
    assert e.value.key == "sweep.values.rig.no_such_key" or "rig.no_such_key" in e.value.key


def test_missing_file_raises_input_error(tmp_path):
    with pytest.raises(tirewear.InputError) as e:
        tirewear.load(tmp_path / "absent.toml")
    assert e.value.file == str(tmp_path / "absent.toml")
    with pytest.raises(tirewear.InputError) as e:
        tirewear.sweep(tmp_path / "absent_sweep.toml")
    assert e.value.file == str(tmp_path / "absent_sweep.toml")


# -- the GIL -----------------------------------------------------------------------------------
def test_two_runs_on_two_threads_overlap():
    # Each run stamps its start and end inside the engine, after the GIL is released. Had the
    # module held the GIL, the second run could not start before the first ended.
    s = _drum_wt1().with_values({"output.timeseries_rate_hz": 0})
    results = [None, None]
    barrier = threading.Barrier(2)

    def work(i):
        barrier.wait()
        results[i] = s.run(timeseries=False)

    threads = [threading.Thread(target=work, args=(i,)) for i in range(2)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    (s0, e0), (s1, e1) = results[0].timing, results[1].timing
    assert s0 < e0 and s1 < e1
    assert max(s0, s1) < min(e0, e1), f"runs did not overlap: {results[0].timing}, {results[1].timing}"
    # Two threads, the same scenario: the same figures (the engine shares no state).
    assert results[0].figures == results[1].figures
