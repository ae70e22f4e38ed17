"""The six-axle steered crane (scenarios/crane_6axle.toml, the multi-axle steering study): lateral
wear per axle over 5000 km, from the first 60 s of each synthetic drive trace (the bundled run
drives each whole trace, 600 s), nonlinear lateral dynamics only (no linear comparison run).

    PYTHONPATH=build/release/python /usr/bin/python3 examples/crane.py
"""

import pathlib

import tirewear

ROOT = pathlib.Path(__file__).resolve().parents[1]

s = tirewear.load(ROOT / "scenarios" / "crane_6axle.toml")
values = {f"phase[{i}].duration_s": 60.0 for i in range(4)}  # urban, suburban, highway, mountain
values["vehicle.compare_linear"] = False
s = s.with_values(values)

r = s.run(timeseries=False)
print(f"{s['vehicle.model']} model, {r.figures['total.duration_s']:.0f} s driven, "
      f"{r.figures['total.distance_km']:.2f} km, "
      f"projected to {s['vehicle.target_distance_km']:.0f} km")
print("axle   left [g]   right [g]   (lateral wear over the target distance)")
for axle in range(1, 7):
    left = r.figures[f"axle{axle}_left.lateral_wear.mass_g"]
    right = r.figures[f"axle{axle}_right.lateral_wear.mass_g"]
    print(f"{axle:4d} {left:10.2f} {right:11.2f}")
print(f"all 12 tires: {r.figures['lateral_wear.total_mass_g']:.1f} g of lateral wear; "
      f"the run itself: {r.figures['total.mass_loss_g']:.3f} g "
      f"over {r.figures['total.distance_km']:.2f} km")
