"""The drum wear test (Ly et al. 2025, scenarios/r25b_drum.toml), shortened to one speed cycle
per wear test, with the wheel load raised by 10 %.

    PYTHONPATH=build/release/python /usr/bin/python3 examples/drum.py
"""

import pathlib

import tirewear

ROOT = pathlib.Path(__file__).resolve().parents[1]

s = tirewear.load(ROOT / "scenarios" / "r25b_drum.toml")
print(f"bundled: {s['profile.drum_cycle.repeat']} cycles per wear test, load {s['rig.load_n']} N")

# One 60 s cycle per wear test instead of 15 (seconds, not minutes), and 10 % more load.
s = s.with_values({"profile.drum_cycle.repeat": 1, "rig.load_n": 1.1 * s["rig.load_n"]})
r = s.run()

for phase in ("WT1", "WT2", "WT3"):
    print(f"{phase}: mass loss {r.figures[phase + '.mass_loss_g']:.4f} g, "
          f"friction energy {r.figures[phase + '.friction_energy_j'] / 1000:.2f} kJ")
print(f"total mass loss {r.figures['total.mass_loss_g']:.4f} g "
      f"over {r.figures['total.distance_km']:.3f} km")
print(f"max tread temperature {r.figures['total.max_tread_temperature_c']:.1f} C")

# The time series as a pandas DataFrame (one row per second: [output] timeseries_rate_hz = 1).
ts = r.timeseries_frame()
print(ts[["phase", "time_s", "speed_kmh", "fx_n", "surface_temperature_c"]].head(5).to_string())

# The worn tread: depth lost per strip (mean over the sectors), mm.
wp = r.wear_profile()
worn = wp["depth_mm"].mean(axis=1)
print(f"wear profile: {len(wp['strip_y_mm'])} strips, deepest wear "
      f"{worn.max() * 1000:.2f} um at y = {wp['strip_y_mm'][worn.argmax()]:.1f} mm")
