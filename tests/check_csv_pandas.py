#!/usr/bin/env python3
"""Every CSV file tirewear writes (run, sweep, calibrate) read by pandas.read_csv with default
options and by csv.DictReader: the header row must be the documented columns (io/results.h for
timeseries.csv and wear_profile.csv, jobs/sweep.h for sweep.csv), with nothing before it.

Usage: check_csv_pandas.py TIREWEAR_BINARY. Exits 77 (ctest: skipped) when pandas is missing;
CI installs it (Debian's python3-pandas, scripts/install_deps.sh)."""
import csv
import json
import pathlib
import subprocess
import sys
import tempfile

try:
    import pandas
except ImportError:
    print("pandas is not installed (Debian: python3-pandas): skipped")
    sys.exit(77)

NUM_STRIPS = 8  # [tire] num_strips below: one wear_profile.csv row per strip (one tire)
SCENARIO = """[scenario]
name = "csvcheck"
[tire]
unloaded_radius_mm = 300.0
tread_width_mm = 200.0
tread_depth_mm = 8.0
tread_density_kg_m3 = 1150.0
vertical_stiffness_base_n_per_mm = 250.0
num_strips = 8
pressure_kpa = 250.0
[contact_patch]
num_elements = 20
[rubber]
hardness_temperature_c = [20.0, 80.0]
hardness_shore_a = [65.0, 60.0]
[thermal]
surface_heat_capacity_j_per_k = 200.0
bulk_heat_capacity_j_per_k = 2000.0
gas_heat_capacity_j_per_k = 1000.0
air_conductance_w_per_k = 5.0
surface_bulk_conductance_w_per_k = 20.0
bulk_gas_conductance_w_per_k = 5.0
[wear]
law = "energy"
energy_coefficient_mm3_per_j = 0.05
[rig]
type = "flat_track"
load_n = 4000.0
slip_angle_deg = 2.0
[[phase]]
name = "p1"
trace_file = "trace.csv"
"""
SWEEP = SCENARIO + """[sweep]
mode = "list"
[sweep.values]
"rig.slip_angle_deg" = [1.0, 3.0]
"""

failures = []


def check(cond, what):
    if not cond:
        failures.append(what)
        print("FAIL:", what)


def read(path, expected_prefix, full=None):
    """pandas and csv.DictReader, default options: the columns and the row count."""
    frame = pandas.read_csv(path)
    cols = list(frame.columns)
    check(cols[: len(expected_prefix)] == expected_prefix,
          f"{path}: pandas header {cols[:len(expected_prefix)]} != {expected_prefix}")
    if full is not None:
        check(cols == full, f"{path}: pandas header {cols} != {full}")
    with open(path, newline="") as f:
        names = csv.DictReader(f).fieldnames
    check(names == cols, f"{path}: csv.DictReader header {names} != pandas' {cols}")
    print(f"ok: {path}: {len(cols)} columns, {len(frame)} rows")
    return frame


def check_result_folder(folder):
    summary = json.loads((folder / "summary.json").read_text())
    files = summary["files"]
    # wear_profile.csv: tire, strip, y_mm, worn_depth_mm, projected_wear_g_per_mm, sector_k_mm.
    wp_cols = files["wear_profile.csv"]["columns"]
    prefix = ["tire", "strip", "y_mm", "worn_depth_mm", "projected_wear_g_per_mm"]
    sectors = wp_cols[len(prefix):]
    check(len(sectors) >= 1 and sectors == [f"sector_{k}_mm" for k in range(len(sectors))],
          f"{folder}: sector columns {sectors}")
    wp = read(folder / "wear_profile.csv", prefix, wp_cols)
    check(len(wp) == NUM_STRIPS, f"{folder}/wear_profile.csv: {len(wp)} rows, not {NUM_STRIPS}")
    check(list(wp["strip"]) == list(range(NUM_STRIPS)), f"{folder}: strips {list(wp['strip'])}")
    # timeseries.csv: phase, time_s, then the rig's channels.
    ts = read(folder / "timeseries.csv", ["phase", "time_s"], files["timeseries.csv"]["columns"])
    check(len(ts) > 0 and set(ts["phase"]) == {"p1"}, f"{folder}/timeseries.csv: phases")


def run(binary, args, cwd):
    p = subprocess.run([binary] + args, cwd=cwd, capture_output=True, text=True, timeout=600)
    check(p.returncode == 0, f"tirewear {' '.join(args)}: exit {p.returncode}: {p.stderr}")


def main():
    binary = str(pathlib.Path(sys.argv[1]).resolve())
    with tempfile.TemporaryDirectory(prefix="tirewear_csv_") as tmp:
        d = pathlib.Path(tmp)
        (d / "trace.csv").write_text("time_s,speed_kmh\n0,36\n5,36\n")
        (d / "s.toml").write_text(SCENARIO)
        (d / "sweep.toml").write_text(SWEEP)
        run(binary, ["run", "s.toml", "-o", "run"], d)
        run(binary, ["sweep", "sweep.toml", "-j", "1", "-o", "sweep"], d)
        run(binary, ["calibrate", "s.toml", "--phase", "p1", "--mass-g", "0.01", "-o", "cal"], d)
        for folder in [d / "run", d / "cal", d / "sweep" / "case_000", d / "sweep" / "case_001"]:
            check_result_folder(folder)
        # sweep.csv: case, each swept key, status, error, then the figures (jobs/sweep.h).
        sw = read(d / "sweep" / "sweep.csv", ["case", "rig.slip_angle_deg", "status", "error"])
        check(list(sw["case"]) == [0, 1], f"sweep.csv cases {list(sw['case'])}")
        check(list(sw["status"]) == ["ok", "ok"], f"sweep.csv status {list(sw['status'])}")
        written = sorted(str(p.relative_to(d)) for p in d.rglob("*.csv") if p.name != "trace.csv")
        print("CSV files checked:", ", ".join(written))
        check(len(written) == 9, f"expected 9 CSV files, found {written}")
    if failures:
        print(f"{len(failures)} failure(s)")
        return 1
    print("all CSV files read with the documented header")
    return 0


if __name__ == "__main__":
    sys.exit(main())
