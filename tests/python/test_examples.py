"""examples/*.py run as a user runs them (README "Python", examples/README.md): each in its own
process with this interpreter and the PYTHONPATH of the environment (ctest sets it to the
build's python/ folder). Checked: exit 0 and that the printed
figures are sane. Sane means positive where a mass lost, an energy dissipated or a distance
driven cannot be anything else (conservation: a tread only loses rubber, friction only
dissipates); equality to the CLI is tests/python/test_module.py's (the lead's), not here."""

import os
import pathlib
import re
import subprocess
import sys

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]
EXAMPLES = ROOT / "examples"
NUMBER = r"([-+]?\d+(?:\.\d*)?(?:[eE][-+]?\d+)?)"


def child_env():
    """This environment with PYTHONPATH's entries made absolute (a relative one, as in
    `PYTHONPATH=build/release/python`, would not hold in another folder)."""
    env = dict(os.environ)
    parts = [p for p in env.get("PYTHONPATH", "").split(os.pathsep) if p]
    if parts:
        env["PYTHONPATH"] = os.pathsep.join(os.path.abspath(p) for p in parts)
    return env


def run_example(name):
    """Runs examples/NAME from an unrelated folder (the scripts find the scenarios via
    __file__); returns stdout."""
    proc = subprocess.run(
        [sys.executable, str(EXAMPLES / name)],
        cwd=ROOT / "tests",
        env=child_env(),
        capture_output=True,
        text=True,
        timeout=300,
    )
    assert proc.returncode == 0, f"{name} exited {proc.returncode}\n{proc.stdout}\n{proc.stderr}"
    return proc.stdout


def numbers(pattern, text):
    """Every match of `pattern` (with NUMBER groups) in text, as floats."""
    return [tuple(float(g) for g in m) if isinstance(m, tuple) else float(m)
            for m in re.findall(pattern, text)]


def test_drum():
    out = run_example("drum.py")
    losses = numbers(r"WT\d: mass loss " + NUMBER + " g, friction energy " + NUMBER + " kJ", out)
    assert len(losses) == 3, out
    assert all(m > 0 and e > 0 for m, e in losses), out
    (total,) = numbers(r"total mass loss " + NUMBER + " g", out)
    # Mass is additive over the phases (the cooling phases are rests: no sliding, no wear);
    # each phase is printed to 4 decimals.
    assert total == pytest.approx(sum(m for m, _ in losses), abs=2e-4), out
    assert "speed_kmh" in out and "surface_temperature_c" in out, out  # the DataFrame
    (strips,) = numbers(r"wear profile: (\d+) strips", out)
    assert strips == 22, out  # [tire] num_strips of scenarios/r25b_drum.toml


def test_rear_axle():
    out = run_example("rear_axle.py")
    phases = numbers(r"(?:acceleration|constant|deceleration)\s+left\s+" + NUMBER + r" mg, right\s+"
                     + NUMBER + " mg", out)
    assert len(phases) == 6, out  # 3 phases x 2 toe settings
    assert all(l > 0 and r > 0 for l, r in phases), out
    proj = numbers(r"left " + NUMBER + " g, right " + NUMBER + " g; maneuver " + NUMBER, out)
    assert len(proj) == 2 and all(v > 0 for p in proj for v in p), out


def test_crane():
    out = run_example("crane.py")
    axles = re.findall(r"^\s+(\d)\s+" + NUMBER + r"\s+" + NUMBER + r"\s*$", out, re.M)
    assert [int(a) for a, _, _ in axles] == [1, 2, 3, 4, 5, 6], out  # the crane has six axles
    assert all(float(l) > 0 and float(r) > 0 for _, l, r in axles), out
    (total,) = numbers(r"all 12 tires: " + NUMBER + " g", out)
    # The total is the sum of the wheels (summary.json lateral_wear, docs/multi_axle.md). The
    # band is the printing's rounding: 12 wheels to 0.01 g (0.005 each) and the total to 0.1 g.
    assert total == pytest.approx(sum(float(l) + float(r) for _, l, r in axles), abs=12 * 0.005 + 0.05), out


def test_car():
    out = run_example("car.py")
    ((mg, mg_km, mg_km_t),) = numbers(r"car: " + NUMBER + " mg lost, " + NUMBER + " mg/km, "
                                      + NUMBER + " mg/km/t", out)
    assert mg > 0 and mg_km > 0 and mg_km_t > 0, out
    ((km, _),) = numbers(NUMBER + " km in " + NUMBER + " s", out)
    # mg/km is the mass over the distance. The band is the printing's rounding: 0.05 mg of the
    # mass, 0.005 km of the distance, 0.05 of the mg/km, relative to each.
    assert mg_km == pytest.approx(mg / km, rel=0.05 / mg + 0.005 / km + 0.05 / mg_km), out
    tires = re.findall(r"^\s+(front_left|front_right|rear_left|rear_right)\s+" + NUMBER + " mg/km",
                       out, re.M)
    assert [t for t, _ in tires] == ["front_left", "front_right", "rear_left", "rear_right"], out
    # The car's mg/km is the sum of its four tires' (docs/abrasion.md); the band is the printing's
    # rounding, 0.05 for each tire and for the car.
    assert mg_km == pytest.approx(sum(float(v) for _, v in tires), abs=5 * 0.05), out
    assert "front_left_fy_n" in out, out  # the DataFrame
    profile = re.search(r"front_left worn depth \[um\] by strip: (.*)", out)
    depths = [float(v) for v in profile.group(1).split()]
    assert len(depths) == 10 and all(d > 0 for d in depths), out  # num_strips = 10
