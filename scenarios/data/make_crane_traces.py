#!/usr/bin/env python3
"""Writes the SYNTHETIC speed and steering traces of the six-axle crane scenarios.

The multi-axle steering study ("Tire Wear Estimation Based on Nonlinear Lateral Dynamic of
Multi-Axle Steering Vehicle", Int. J. Automotive Technology) drove its model with measured
traces (four groups, 54.72 km in total) that it does not publish. These four groups are
SYNTHETIC representative reconstructions, not measurements:
  urban     10-35 km/h with 90-degree turns at junctions
  suburban  33-57 km/h with moderate bends
  highway   66-78 km/h with lane changes
  mountain  30-40 km/h on continuous curves
Equal left and right turning (the study's eq. 43, dh_i = (dh_iL + dh_iR)/2, assumes that the
vehicle turns left and right with the same probability): every group is a 300 s half followed
by its mirror image, the same speeds with the steering negated (steer(t + 300) = -steer(t),
speed(t + 300) = speed(t)); each half starts and ends at zero steer and the same speed, so the
join is continuous. Every left turn has its right twin at the same speed, exactly.
Columns: time_s, speed_kmh, steer_deg (axle-1 road-wheel steering angle, + to the left).
Deterministic: no random numbers. Run: python3 make_crane_traces.py (writes beside itself).
"""
import math
import os

DT = 0.5  # [s] sample spacing of the written traces


def ramp(t, t0, t1, v0, v1):
    if t <= t0:
        return v0
    if t >= t1:
        return v1
    s = (t - t0) / (t1 - t0)
    return v0 + (v1 - v0) * (0.5 - 0.5 * math.cos(math.pi * s))


def pulse(t, t0, dur, amp):
    """A smooth steering pulse (one half-sine) of duration dur starting at t0."""
    if t < t0 or t > t0 + dur:
        return 0.0
    return amp * math.sin(math.pi * (t - t0) / dur)


def lane_change(t, t0, dur, amp):
    """A full-sine steering input: left then right (a single lane change)."""
    if t < t0 or t > t0 + dur:
        return 0.0
    return amp * math.sin(2.0 * math.pi * (t - t0) / dur)


HALF = 300.0  # [s] each group: a half and its mirror image


def urban(t):
    # 300 s: three blocks of 100 s: accelerate to 35 km/h, cruise, slow to 10 km/h, turn
    # (left, right, left), go on.
    k, tb = divmod(t, 100.0)
    v = ramp(tb, 0, 20, 10, 35) if tb < 60 else ramp(tb, 60, 75, 35, 10)
    steer = pulse(tb, 78, 18, 18.0 * (1 if int(k) % 2 == 0 else -1))
    return max(v, 10.0), steer


def suburban(t):
    v = 45.0 + 12.0 * math.sin(2 * math.pi * t / HALF)
    steer = 1.5 * math.sin(2 * math.pi * t / 75.0) + pulse(t % 150.0, 100, 12, 4.0)
    return v, steer


def highway(t):
    v = 72.0 + 6.0 * math.sin(2 * math.pi * t / HALF)
    steer = 0.3 * math.sin(2 * math.pi * t / 40.0)
    steer += lane_change(t % 150.0, 100, 6, 1.2)
    return v, steer


def mountain(t):
    v = 35.0 + 5.0 * math.sin(2 * math.pi * t / HALF)
    steer = 3.0 * math.sin(2 * math.pi * t / 50.0)
    return v, steer


def mirrored(fn):
    """The group over 2 HALF: fn on the first half, its mirror image (steer negated) after."""
    def group(t):
        if t < HALF:
            return fn(t)
        v, steer = fn(t - HALF)
        return v, -steer
    return group


GROUPS = {"urban": (mirrored(urban), 2 * HALF), "suburban": (mirrored(suburban), 2 * HALF),
          "highway": (mirrored(highway), 2 * HALF), "mountain": (mirrored(mountain), 2 * HALF)}


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    for name, (fn, duration) in GROUPS.items():
        path = os.path.join(here, f"crane_{name}.csv")
        n = int(round(duration / DT))
        dist = 0.0
        with open(path, "w") as f:
            f.write(f"# SYNTHETIC crane trace '{name}' (tirewear, make_crane_traces.py); "
                    "not measured data; equal left and right turning (the second half "
                    "mirrors the first)\n")
            f.write("time_s,speed_kmh,steer_deg\n")
            prev = None
            for i in range(n + 1):
                t = i * DT
                v, d = fn(t)
                d = round(d, 4) + 0.0  # no "-0.0000" in the file
                f.write(f"{t:.1f},{v:.4f},{d:.4f}\n")
                if prev is not None:
                    dist += 0.5 * (prev + v) / 3.6 * DT
                prev = v
        print(f"{path}: {duration:.0f} s, {dist / 1000:.3f} km")


if __name__ == "__main__":
    main()
