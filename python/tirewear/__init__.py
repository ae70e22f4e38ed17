"""tirewear from Python: load a scenario, read and set its keys, run it, sweep it, calibrate
it, fit a brush tire to a .tir file. docs/python.md has the reference; docs/tutorials/ the
walk-throughs.

    import tirewear
    s = tirewear.load("scenarios/r25b_drum.toml")
    s["rig.load_n"] = 1100.0            # any key by its scenario name, in the file's units
    r = s.run()                          # the GIL is released while the engine runs
    r.figures["total.mass_loss_g"]       # the figures of summary.json and sweeps
    r.timeseries_frame()                 # a pandas DataFrame (pandas optional)

The module is built by CMake (build/release/python/tirewear/) and found through PYTHONPATH;
it needs NumPy, and pandas only for the DataFrames. Units are those of the scenario files
(docs/scenario_reference: the unit is in each key's name). Bad input raises
tirewear.InputError with the file, line and key.
"""

import json
import os

import numpy as np

from ._errors import InputError
from . import _core

__version__ = _core.__version__
__all__ = [
    "InputError",
    "Scenario",
    "Result",
    "SweepResult",
    "load",
    "from_text",
    "from_dict",
    "default",
    "run",
    "sweep",
    "calibrate",
    "calibrate_measurements",
    "fit_tire",
    "report",
]


class Scenario:
    """A scenario: its TOML text, the source that messages name, and the folder its relative
    file keys resolve against. Every change is checked at once by the scenario reader."""

    def __init__(self, handle):
        self._h = handle

    # -- construction -------------------------------------------------------------------------
    @classmethod
    def load(cls, path):
        """A scenario file, or a sweep file's base case (what `tirewear run FILE` runs)."""
        return cls(_core.read_runnable(os.fspath(path)))

    @classmethod
    def from_text(cls, text, source="<text>", base_dir="."):
        """TOML text; `source` names it in messages, relative paths resolve in base_dir."""
        return cls(_core.parse(text, source, os.fspath(base_dir)))

    @classmethod
    def from_dict(cls, d, source="<dict>", base_dir="."):
        """A dict of sections ({"scenario": {"name": ...}, "phase": [{...}, ...], ...}), the
        same keys and units as a scenario file."""
        if not isinstance(d, dict):
            raise TypeError("Scenario.from_dict expects a dict of sections")
        return cls.from_text(_core.dict_to_toml(d), source, base_dir)

    # -- what it is ---------------------------------------------------------------------------
    @property
    def text(self):
        """The scenario's TOML text (as read, or as rewritten after a change)."""
        return self._h.text

    @property
    def source(self):
        return self._h.source

    @property
    def base_dir(self):
        return self._h.base_dir

    @property
    def name(self):
        return self._h.name

    def dump(self):
        """The fully resolved scenario (every default filled in), as `tirewear run
        --dump-scenario` prints it."""
        return self._h.dump()

    def __getitem__(self, key):
        """A key's value in the resolved scenario, in the file's units: s["rig.load_n"],
        s["phase[0].duration_s"], s["profile.accel.speed_kmh"]."""
        return self._h.get(key)

    def get(self, key, default=None):
        try:
            return self[key]
        except InputError:
            return default

    def __setitem__(self, key, value):
        """Sets a key (a number, string or boolean, in the file's units) and checks the
        scenario; a refused value raises InputError and leaves the scenario as it was."""
        self._h = self.with_values({key: value})._h

    def with_values(self, values):
        """A copy with several keys set: s.with_values({"rig.load_n": 900, "tire.pressure_kpa":
        80}). A value the reader refuses raises InputError naming the key; its file is the
        scenario's source marked "(set from Python)" and its line 0, since the value has no line
        in any file."""
        values = dict(values)
        text = _core.set_values(self.text, self.source, values)
        try:
            return Scenario(_core.parse(text, self.source, self.base_dir))
        except InputError as e:
            where = self.source + " (set from Python)"
            message = f"{where}: key '{e.key}': {e.detail}" if e.key else f"{where}: {e.detail}"
            raise InputError(message, where, 0, e.key, e.detail) from None

    def copy(self):
        return Scenario(self._h)

    def run(self, timeseries=True):
        """Runs the scenario (GIL released) and returns a Result. timeseries=False records no
        time series (as `tirewear run --no-timeseries`)."""
        return Result(_core.run(self._h, timeseries))

    def __repr__(self):
        return f"<tirewear.Scenario {self.name!r} from {self.source!r}>"


class Result:
    """What a run gives: the figures, summary.json as a dict, the time series as a NumPy array
    (and a pandas DataFrame), the worn depth map per tire, and the result files' exact text."""

    def __init__(self, d):
        self._d = d
        self.scenario_name = d["scenario_name"]
        self.rig_type = d["rig_type"]
        self.tire_model = d["tire_model"]
        #: {figure name: value}, the names of sweeps and summary.json ("total.mass_loss_g",
        #: "run1.friction_energy_j", "left.total.mg_per_km", "abrasion_figures.mg_per_km").
        self.figures = dict(d["figures"])
        #: {file name: text}: summary.json, wear_profile.csv, timeseries.csv (when recorded) and
        #: scenario.toml (the resolved scenario): byte for byte what `tirewear run` writes.
        self.files = dict(d["files"])
        #: summary.json as a dict.
        self.summary = json.loads(self.files["summary.json"])
        #: The time series: rows x columns (NumPy float64), its column names and each row's
        #: phase. Units are in the column names.
        self.timeseries = d["timeseries"]
        self.timeseries_columns = list(d["timeseries_columns"])
        self.timeseries_phase = list(d["timeseries_phase"])
        #: The engine's own start and end of the run, time.monotonic() seconds.
        self.timing = (d["start"], d["end"])
        #: When the engine had the result files ready (time.monotonic()): what the command
        #: line also does before it writes them; the rest of the call is the module's.
        self.files_ready = d["files_end"]
        self._tires = {t["name"]: t for t in d["tires"]}

    @property
    def tires(self):
        """The wheel names, in the rig's order ("tire", "left", "front_left", ...)."""
        return list(self._tires)

    @property
    def warnings(self):
        """The run's warnings (docs/warnings.md), as in summary.json."""
        return self.summary.get("warnings", [])

    def wear_profile(self, tire=None):
        """The worn tread of one tire: {"strip_y_mm": (N_y,), "depth_mm": (N_y, N_s)}; the
        only tire when there is one."""
        if tire is None:
            if len(self._tires) != 1:
                raise KeyError(f"name a tire: one of {self.tires}")
            tire = self.tires[0]
        t = self._tires[tire]
        return {"strip_y_mm": t["strip_y_mm"], "depth_mm": t["depth_mm"]}

    def timeseries_frame(self):
        """The time series as a pandas DataFrame: a "phase" column, then the channels."""
        try:
            import pandas as pd
        except ImportError as e:
            raise ImportError(
                "Result.timeseries_frame needs pandas (Debian: python3-pandas); "
                "Result.timeseries is the same data as a NumPy array"
            ) from e
        frame = pd.DataFrame(self.timeseries, columns=self.timeseries_columns)
        frame.insert(0, "phase", self.timeseries_phase)
        return frame

    def write(self, directory):
        """Writes the result files into `directory` as one set, as `tirewear run --output`
        does (locked, swapped into place whole)."""
        rs = _core.ResultSet(os.fspath(directory))
        for name, text in self.files.items():
            rs.add(name, text)
        rs.publish()

    def __repr__(self):
        return (
            f"<tirewear.Result {self.scenario_name!r}: "
            f"{self.figures.get('total.mass_loss_g', float('nan')):.6g} g>"
        )


class SweepResult:
    """The cases of a sweep and their figures; `csv` is sweep.csv's text."""

    def __init__(self, d, ran=None):
        self._d = d
        self.mode = d["mode"]
        self.figure = d["figure"]
        self.goal = d["goal"]
        self.keys = list(d["keys"])
        #: One dict per case: index, values [(key, printed value)], ok, error, figures {name:
        #: value}.
        self.cases = [
            {
                "index": c["index"],
                "values": [tuple(v) for v in c["values"]],
                "ok": c["ok"],
                "error": c["error"],
                "figures": dict(c["figures"]),
            }
            for c in d["cases"]
        ]
        self.figure_names = list(d["figure_names"])
        self.best = d["best"]
        self.best_value = d["best_value"]
        self.failed = d["failed"]
        self.csv = d["csv"]
        self.table = d["table"]
        #: The case indices this call ran (a resumed sweep skips those already done).
        self.ran = list(ran) if ran is not None else [c["index"] for c in self.cases]

    def frame(self):
        """sweep.csv as a pandas DataFrame."""
        import io

        import pandas as pd

        return pd.read_csv(io.StringIO(self.csv))

    def __repr__(self):
        return f"<tirewear.SweepResult {len(self.cases)} cases, {self.failed} failed>"


# -- functions --------------------------------------------------------------------------------
def load(path):
    """Scenario.load(path)."""
    return Scenario.load(path)


def from_text(text, source="<text>", base_dir="."):
    return Scenario.from_text(text, source, base_dir)


def from_dict(d, source="<dict>", base_dir="."):
    return Scenario.from_dict(d, source, base_dir)


def default():
    """The embedded default scenario (`tirewear run` with no file: the R25B drum test)."""
    return Scenario.from_text(
        _core.default_scenario_text,
        f"<embedded {_core.default_scenario_name}>",
        os.getcwd(),
    )


def _scenario(s):
    if isinstance(s, Scenario):
        return s
    if isinstance(s, dict):
        return Scenario.from_dict(s)
    return Scenario.load(s)


def run(scenario, timeseries=True):
    """Runs a Scenario, a scenario file's path or a dict; returns a Result."""
    return _scenario(scenario).run(timeseries)


def _sweep_source(source, values, mode, figure, goal):
    """(text, source name, base folder) of the sweep."""
    if values is not None:
        s = source if isinstance(source, Scenario) else _scenario(source)
        text = _core.sweep_text(s.text, s.source, dict(values), mode, figure, goal)
        return text, s.source, s.base_dir
    if isinstance(source, Scenario):
        return source.text, source.source, source.base_dir
    path = os.fspath(source)
    # The engine's reader: a regular file within the size limit, else InputError naming it.
    return _core.read_scenario_text(path), path, os.path.dirname(path)


def sweep(
    source,
    values=None,
    mode="grid",
    figure="total.mass_loss_g",
    goal="min",
    threads=0,
    output=None,
    client=None,
    resume=False,
    case_timeout=None,
):
    """Runs a sweep and returns a SweepResult.

    source: a sweep file's path (a scenario with a [sweep] table), or a Scenario (or path)
      together with values={"key": [v1, v2, ...], ...}, mode, figure and goal, which build the
      [sweep] table as a file would.
    output: the result folder (case_NNN/ and sweep.csv, as `tirewear sweep`); None writes
      nothing.
    threads: cases at once on this machine (0: every core), without a client.
    client: a dask.distributed Client: one task per case on the cluster, each case in its own
      process on the worker (a crash fails that case alone); the same sweep.csv, byte for byte,
      as a local sweep (tirewear.distributed, docs/tutorials/sweep_on_a_cluster.md).
    resume (with a client and an output): cases already finished in an interrupted sweep into
      the same output are not run again.
    case_timeout (with a client): seconds a case may run before it is stopped and failed.
    """
    text, src, base_dir = _sweep_source(source, values, mode, figure, goal)
    if client is not None:
        from . import distributed

        return distributed.sweep(
            text,
            src,
            base_dir,
            client,
            output=output,
            resume=resume,
            case_timeout=case_timeout,
        )
    if resume:
        raise ValueError("resume=True needs a Dask client (tirewear.sweep(..., client=...))")
    out = os.fspath(output) if output is not None else ""
    return SweepResult(_core.run_sweep(text, src, base_dir, int(threads), out))


def calibrate(scenario, phase=None, mass_g=None, projected_mass_g=None):
    """Fits the wear law's coefficient to a measured mass loss per tire, as `tirewear
    calibrate`: either phase= and mass_g= (that phase's loss) or projected_mass_g= (the
    [projection]'s). Returns (the calibrated Scenario, {coefficient, wear_law,
    predicted_mass_g, runs})."""
    s = _scenario(scenario)
    if projected_mass_g is not None:
        if phase is not None or mass_g is not None:
            raise ValueError("give phase= and mass_g=, or projected_mass_g=, not both")
        d = _core.calibrate(s._h, "", float(projected_mass_g), True)
    else:
        if phase is None or mass_g is None:
            raise ValueError("calibrate needs phase= and mass_g=, or projected_mass_g=")
        d = _core.calibrate(s._h, str(phase), float(mass_g), False)
    calibrated = Scenario.from_text(d.pop("scenario_text"), s.source, s.base_dir)
    return calibrated, d


def calibrate_measurements(scenario_path, measurements_path):
    """Several parameters fitted to several measured figures by weighted least squares, as
    `tirewear calibrate SCENARIO --measurements FILE` (docs/calibration.md). Returns a dict:
    parameters [{key, value, standard_error}], measurements [{scenario, figure, value,
    uncertainty, predicted}], jacobian, chi2, evaluations, runs, stop, report (the text the CLI
    prints), json (calibration.json) and scenario (the calibrated Scenario)."""
    d = _core.calibrate_measurements(os.fspath(scenario_path), os.fspath(measurements_path))
    base = os.path.dirname(os.fspath(scenario_path))
    d["scenario"] = Scenario.from_text(d.pop("scenario_text"), os.fspath(scenario_path), base)
    return d


def fit_tire(tir_path, pressure_kpa=0.0, tread_depth_mm=8.0, shore_a=65.0, write=None):
    """A brush tire fitted to a Magic Formula .tir file, as `tirewear fit-tire`. Returns a dict:
    points [{load_n, kx_mf, kx_brush, ...}], the load exponents, notes, evaluations and toml
    (the [tire], [contact_patch], [friction], [rubber] sections); write= also writes them to
    that file. pressure_kpa 0 takes the file's INFLPRES, else NOMPRES; the tread depth and
    hardness are ESTIMATES unless given (a .tir file has neither)."""
    d = _core.fit_tire(os.fspath(tir_path), float(pressure_kpa), float(tread_depth_mm), float(shore_a))
    if write is not None:
        with open(write, "w", encoding="utf-8") as f:
            f.write(d["toml"])
    return d


def report(results_dir, output=None):
    """Writes the HTML report of a result folder (a run's or a sweep's, as written by
    Result.write, `tirewear run` or `tirewear sweep`) to `output` (default
    results_dir/report.html), as `tirewear report` does; returns the path written. The page
    is self-contained and opens offline (docs/report.md). Raises InputError for a missing or
    broken result file, RuntimeError when the plotting libraries are not installed
    (scripts/install_deps.sh)."""
    results_dir = os.fspath(results_dir)
    path = os.fspath(output) if output is not None else os.path.join(results_dir, "report.html")
    html = _core.report_html(results_dir)
    folder = os.path.dirname(os.path.abspath(path))
    os.makedirs(folder, exist_ok=True)
    tmp = os.path.join(folder, f".{os.path.basename(path)}.tmp-{os.getpid()}")
    with open(tmp, "w", encoding="utf-8", newline="") as f:
        f.write(html)
        f.flush()
        os.fsync(f.fileno())
    os.replace(tmp, path)
    return path
