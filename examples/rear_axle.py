"""The rear axle of Schuette and Sextro 2021 (scenarios/rear_axle_series.toml): the series toe
against a toe of 20 arcmin, each over the acceleration / constant / deceleration maneuver, with a
short 40,000 km projection (one road seed, 0.2 km instead of five seeds x 10 km).

    PYTHONPATH=build/release/python /usr/bin/python3 examples/rear_axle.py
"""

import pathlib

import tirewear

ROOT = pathlib.Path(__file__).resolve().parents[1]

base = tirewear.load(ROOT / "scenarios" / "rear_axle_series.toml")
# The bundled projection runs 5 x 10 km (about a minute); a short one is enough to show it.
base = base.with_values({"projection.num_seeds": 1, "projection.phase_length_km": 0.2})

for toe in (base["axle.toe_arcmin"], 20.0):
    r = base.with_values({"axle.toe_arcmin": toe}).run(timeseries=False)
    print(f"toe {toe:+.0f} arcmin (camber {base['axle.camber_arcmin']:+.0f} arcmin):")
    for phase in ("acceleration", "constant", "deceleration"):
        print(f"  {phase:12s} left {r.figures['left.' + phase + '.mass_loss_g'] * 1000:8.3f} mg, "
              f"right {r.figures['right.' + phase + '.mass_loss_g'] * 1000:8.3f} mg")
    print(f"  projected to {base['projection.target_distance_km']:.0f} km: "
          f"left {r.figures['left.projection.mass_loss_g']:.1f} g, "
          f"right {r.figures['right.projection.mass_loss_g']:.1f} g; maneuver "
          f"{r.figures['abrasion_figures.mg_per_km']:.1f} mg/km (both tires)")
