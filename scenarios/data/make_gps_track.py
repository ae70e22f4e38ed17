#!/usr/bin/env python3
"""Writes gps_loop.gpx: a SYNTHETIC GPS track for scenarios/passenger_car_gps.toml.

An open 3.1 km track of straights, circular arcs joined by clothoids, and a 30 m hill, sampled
as a car drives it at 50 km/h on the straights and at most 2.5 m/s^2 of lateral acceleration in
the curves (with 1.5 m/s^2 to change speed), at 5 Hz (as a 5 Hz GNSS logger records; at 1 Hz the
12 m chords on the 60 m arcs would leave the 30 m smoothing window two or three points),
positions rounded to 1e-7 deg (about 1 cm, the precision of common GPX writers). The geometry is known exactly, so what the route
reader and smoothing give back can be checked against it. Run: python3 make_gps_track.py
(deterministic; no third-party packages).
"""
import math

LAT0, LON0 = 52.0, 10.0            # reference point (deg)
A_WGS84, F_WGS84 = 6378137.0, 1.0 / 298.257223563
E2 = F_WGS84 * (2.0 - F_WGS84)


def radii(lat_deg):
    s = math.sin(math.radians(lat_deg))
    w = math.sqrt(1.0 - E2 * s * s)
    return A_WGS84 * (1.0 - E2) / w**3, A_WGS84 / w  # meridian M, prime vertical N


def to_geodetic(east, north):
    m, n = radii(LAT0)
    lat = LAT0 + math.degrees(north / m)
    lon = LON0 + math.degrees(east / (n * math.cos(math.radians(LAT0))))
    return lat, lon


# Path as (length [m], curvature at start [1/m], curvature at end [1/m]) pieces: linear
# curvature (clothoid) or constant. Four 90-degree corners of radius 60 m and one S-bend.
def corner(radius, turn_deg, clothoid):
    k = 1.0 / radius
    arc = math.radians(turn_deg) * radius - clothoid  # each clothoid turns clothoid / (2 radius)
    return [(clothoid, 0.0, k), (arc, k, k), (clothoid, k, 0.0)]


pieces = []
pieces += [(600.0, 0.0, 0.0)] + corner(60.0, 90.0, 30.0)
pieces += [(400.0, 0.0, 0.0)] + corner(100.0, 45.0, 20.0) + [(100.0, 0.0, 0.0)]
pieces += [(c[0], -c[1], -c[2]) for c in corner(100.0, 45.0, 20.0)]
pieces += [(300.0, 0.0, 0.0)] + corner(60.0, 90.0, 30.0)
pieces += [(700.0, 0.0, 0.0)] + corner(60.0, 90.0, 30.0)
pieces += [(400.0, 0.0, 0.0)]

ds = 0.5
s, x, y, psi = [0.0], [0.0], [0.0], [0.0]
kappa = [0.0]
for length, k0, k1 in pieces:
    n = max(1, int(round(length / ds)))
    h = length / n
    for i in range(n):
        ka = k0 + (k1 - k0) * (i + 0.5) / n
        psi_mid = psi[-1] + 0.5 * h * ka
        x.append(x[-1] + h * math.cos(psi_mid))
        y.append(y[-1] + h * math.sin(psi_mid))
        psi.append(psi[-1] + h * ka)
        s.append(s[-1] + h)
        kappa.append(k0 + (k1 - k0) * (i + 1) / n)
total = s[-1]


def elevation(d):
    # A 30 m hill between 1.0 and 2.2 km: raised cosine (grade up to about 7.9 %).
    if 1000.0 <= d <= 2200.0:
        return 100.0 + 15.0 * (1.0 - math.cos(2.0 * math.pi * (d - 1000.0) / 1200.0))
    return 100.0


# Speed: 50 km/h limit, curves at most sqrt(2.5/|kappa|), 1.5 m/s^2 up and down, start and end
# at rest; then time stamps at 5 Hz.
vmax = 50.0 / 3.6
lim = [min(vmax, math.sqrt(2.5 / abs(k)) if abs(k) > 1e-9 else vmax) for k in kappa]
lim[0] = lim[-1] = 0.0
v = lim[:]
for i in range(1, len(v)):
    v[i] = min(v[i], math.sqrt(v[i - 1] ** 2 + 2 * 1.5 * (s[i] - s[i - 1])))
for i in range(len(v) - 2, -1, -1):
    v[i] = min(v[i], math.sqrt(v[i + 1] ** 2 + 2 * 1.5 * (s[i + 1] - s[i])))
t = [0.0]
for i in range(1, len(s)):
    vm = 0.5 * (v[i] + v[i - 1])
    t.append(t[-1] + ((s[i] - s[i - 1]) / vm if vm > 0 else 1.0))

out = ['<?xml version="1.0" encoding="UTF-8"?>',
       '<gpx version="1.1" creator="tirewear scenarios/data/make_gps_track.py" '
       'xmlns="http://www.topografix.com/GPX/1/1">',
       '<metadata><name>SYNTHETIC track, 3.1 km, known geometry</name></metadata>',
       '<trk><name>gps_loop</name><trkseg>']
j = 0
tick = 0
while True:
    sec = tick / 5.0  # 5 Hz
    while j + 1 < len(t) and t[j + 1] < sec:
        j += 1
    if j + 1 >= len(t):
        break
    w = (sec - t[j]) / (t[j + 1] - t[j])
    xe = x[j] + w * (x[j + 1] - x[j])
    yn = y[j] + w * (y[j + 1] - y[j])
    d = s[j] + w * (s[j + 1] - s[j])
    lat, lon = to_geodetic(xe, yn)
    hh, mm, ss = tick // 18000, (tick // 300) % 60, (tick % 300) / 5.0
    out.append(f'<trkpt lat="{lat:.7f}" lon="{lon:.7f}"><ele>{elevation(d):.2f}</ele>'
               f'<time>2026-06-01T{8 + hh:02d}:{mm:02d}:{ss:04.1f}Z</time></trkpt>')
    tick += 1
out += ['</trkseg></trk>', '</gpx>']
with open(__file__.rsplit('/', 1)[0] + '/gps_loop.gpx' if '/' in __file__ else 'gps_loop.gpx',
          'w') as f:
    f.write('\n'.join(out) + '\n')
print(f'{len(out) - 6} points, {total:.1f} m, {t[-1]:.1f} s')
