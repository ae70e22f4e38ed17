"""Shared fixtures of the Python tests (ctest python.<file> runs each file; README "Python").

ctest sets the environment: PYTHONPATH (build/<preset>/python), TIREWEAR_BINARY (the command
line), TIREWEAR_SOURCE_DIR (the checkout) and TIREWEAR_DATA_DIR (the external data folder).
Run by hand from the checkout:

    PYTHONPATH=build/release/python /usr/bin/python3 -m pytest -q tests/python
"""

import concurrent.futures
import os
import pathlib
import subprocess
import time
import tomllib

import pytest

ROOT = pathlib.Path(os.environ.get("TIREWEAR_SOURCE_DIR", pathlib.Path(__file__).resolve().parents[2]))


@pytest.fixture(scope="session")
def repo_root():
    """The checkout's root."""
    return ROOT


@pytest.fixture(scope="session")
def tirewear_binary():
    """The command-line program."""
    path = pathlib.Path(os.environ.get("TIREWEAR_BINARY", ROOT / "build" / "release" / "tirewear"))
    if not path.exists():
        pytest.fail(f"no tirewear binary at {path}: build first (cmake --build --preset release)")
    return path


@pytest.fixture(scope="session")
def data_dir():
    """The external data folder (TIREWEAR_DATA_DIR, which ctest sets from the CMake cache
    variable of the same name); None where it is unset or absent: tests needing it skip."""
    value = os.environ.get("TIREWEAR_DATA_DIR", "")
    return pathlib.Path(value) if value and pathlib.Path(value).is_dir() else None


# -- every bundled scenario run once by the command line, shared by the test files ----------
# test_module.py compares the module's results with these runs, test_report_browser.py opens
# their reports; ctest runs both files in one pytest process (python.scenarios), so that each
# scenario runs once by the CLI (two at a time, the slowest first) instead of once per file.

SCENARIOS = sorted((ROOT / "scenarios").glob("*.toml"))
LIFE = "passenger_car_r117_life"
LIFE_TS = "life_timeseries"
SWEEP = "r25b_load_sweep"
# The life scenario with a 10 Hz time series: a sweep file with only a base runs the base with
# the file's own sections laid over it (README "Sweeps"); its file keys resolve from this file.
LIFE_TIMESERIES = """[scenario]
name = "life_timeseries"

[output]
timeseries_rate_hz = 10.0

[car]
file = "{car}"

[sweep]
base = "{base}"
"""
# The runs a test needs besides its `name` or `scenario` parameter.
NEEDS = {
    "test_a_warning_run_shows_its_warnings": ["r25b_drum"],
    "test_sweep_report": ["sweep:" + SWEEP],
    "test_report_command_is_byte_identical": ["r25b_drum"],
}


def uses_data_dir(path):
    """Whether a scenario file names a "data:" file, itself or through its [sweep] base."""
    path = pathlib.Path(path)
    if "data:" in path.read_text(encoding="utf-8"):
        return True
    with open(path, "rb") as f:
        doc = tomllib.load(f)
    base = doc.get("sweep", {}).get("base")
    return bool(base) and uses_data_dir(path.parent / base)


def run_env(data_dir):
    env = dict(os.environ)
    if data_dir is not None:
        env["TIREWEAR_DATA_DIR"] = str(data_dir)
    return env


def run_timed(cmd, env, cwd=None):
    """Runs cmd; returns (CompletedProcess, seconds)."""
    start = time.monotonic()
    p = subprocess.run([str(c) for c in cmd], capture_output=True, text=True, env=env, cwd=cwd)
    return p, time.monotonic() - start


def _needed(session):
    """The runs the selected tests use (all of them for the whole files; fewer with -k)."""
    out = set()
    for item in session.items:
        callspec = getattr(item, "callspec", None)
        if callspec is not None:
            if "name" in callspec.params:
                out.add(callspec.params["name"])
            if "scenario" in callspec.params:
                out.add(pathlib.Path(callspec.params["scenario"]).stem)
        out.update(NEEDS.get(getattr(item, "originalname", item.name), []))
    return out


@pytest.fixture(scope="session")
def cli_runs(request, tmp_path_factory, tirewear_binary, data_dir):
    """Every bundled scenario the selected tests need, run by `tirewear run FILE --report
    --output DIR` from the checkout (FILE relative to it, as a user types it), the 10 Hz life
    variant, and the load sweep with `sweep --report`, two at a time:
    {name: (CompletedProcess, output folder, seconds)}. Scenarios naming "data:" files are
    left out where the data folder is absent (their tests skip, saying so)."""
    needed = _needed(request.session)
    out = tmp_path_factory.mktemp("cli_runs")
    env = run_env(data_dir)
    jobs = {}
    for s in SCENARIOS:
        if data_dir is None and uses_data_dir(s):
            continue
        jobs[s.stem] = [tirewear_binary, "run", s.relative_to(ROOT), "--report", "--output", out / s.stem]
    # The life scenario writes no timeseries.csv (timeseries_rate_hz = 0); its variant at 10 Hz
    # (about 50,000 rows, 29 MB) is the large run whose time series the report decimates.
    life_ts = out / "life_timeseries.toml"
    life_ts.write_text(
        LIFE_TIMESERIES.format(
            base=ROOT / "scenarios" / f"{LIFE}.toml",
            car=ROOT / "scenarios" / "vehicles" / "c_segment_car.toml",
        ),
        encoding="utf-8",
    )
    jobs[LIFE_TS] = [tirewear_binary, "run", life_ts, "--report", "--output", out / LIFE_TS]
    jobs["sweep:" + SWEEP] = [tirewear_binary, "sweep", ROOT / "scenarios" / f"{SWEEP}.toml",
                              "--threads", "1", "--report", "--output", out / f"{SWEEP}_sweep"]
    jobs = {n: cmd for n, cmd in jobs.items() if n in needed}
    # The slow ones first so that the pool's two workers finish together.
    order = sorted(jobs, key=lambda n: (not n.startswith("rear_axle") and not n.startswith(LIFE), n))
    with concurrent.futures.ThreadPoolExecutor(max_workers=2) as pool:
        futures = {n: pool.submit(run_timed, jobs[n], env, ROOT) for n in order}
        done = {n: f.result() for n, f in futures.items()}
    return {n: (done[n][0], pathlib.Path(jobs[n][-1]), done[n][1]) for n in jobs}
