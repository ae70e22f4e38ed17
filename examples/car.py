"""The C-segment passenger car on the bundled GPS track (scenarios/passenger_car_gps.toml: a
synthetic 3.1 km GPX track with curves both ways and a 30 m hill), with the tires at 200 kPa
instead of 230 kPa: mg/km, the abrasion figures, the time series and a worn tread profile.

    PYTHONPATH=build/release/python /usr/bin/python3 examples/car.py
"""

import pathlib

import tirewear

ROOT = pathlib.Path(__file__).resolve().parents[1]

s = tirewear.load(ROOT / "scenarios" / "passenger_car_gps.toml")
s["tire.pressure_kpa"] = 200.0  # checked at once; a refused value raises tirewear.InputError
r = s.run()

f = r.figures
print(f"{f['total.distance_km']:.2f} km in {f['total.duration_s']:.0f} s, "
      f"mean {f['abrasion_figures.mean_speed_kmh']:.1f} km/h")
print(f"car: {f['total.mass_loss_g'] * 1000:.1f} mg lost, {f['total.mg_per_km']:.1f} mg/km, "
      f"{f['abrasion_figures.mg_per_km_per_t']:.1f} mg/km/t")
print(f"PM10 {f['abrasion_figures.pm10_mg_per_km']:.2f} mg/km "
      f"(EMEP/EEA Tier 2 for the same trip: {f['abrasion_figures.emep_pm10_mg_per_km']:.2f} mg/km)")
for tire in r.tires:
    print(f"  {tire:12s} {f[tire + '.abrasion_figures.mg_per_km']:6.1f} mg/km, tread life "
          f"{f[tire + '.abrasion_figures.projected_life_km'] / 1000:.0f} thousand km")

# The time series (10 rows per second) as a pandas DataFrame; the speed and lateral acceleration.
ts = r.timeseries_frame()
stats = ts[["time_s", "speed_kmh", "ay_ms2", "front_left_fy_n"]].describe()
print(stats.loc[["mean", "min", "max"]].to_string(float_format=lambda v: f"{v:.2f}"))

# The front-left tire's worn tread across its width (mean over the sectors), micrometres.
wp = r.wear_profile("front_left")
worn_um = wp["depth_mm"].mean(axis=1) * 1000
print("front_left worn depth [um] by strip:", " ".join(f"{w:.3f}" for w in worn_um))
