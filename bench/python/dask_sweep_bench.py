"""Benchmark (not a test): a 20-case sweep on a Dask LocalCluster of one worker process, then of
two, each worker one thread; the wall time of each and the speed-up. The issue's aim: two local
workers at least 1.7x faster than one.

    PYTHONPATH=build/release/python /usr/bin/python3 bench/python/dask_sweep_bench.py

The sweep: the R25B drum test (scenarios/r25b_drum.toml, WT1-WT3) at a 0.05 s time step over 20
loads of 800-1200 N, about 1-2 s a case; no result files (output=None), so that the time is the
cases' and Dask's, not the disk's. Each case runs in its own child process on a worker
(tirewear.distributed), whose start (interpreter, NumPy, the module) is part of the time. A
warm-up sweep of two cases on each cluster comes first (the workers' first import of
tirewear). The speed-up is bounded by the free cores: on a machine shared with other work it
is lower; the CPU and core count are printed.
"""

import os
import pathlib
import sys
import time

import tirewear
from dask.distributed import Client, LocalCluster

ROOT = pathlib.Path(__file__).resolve().parents[2]
LOADS = [800.0 + 400.0 * i / 19 for i in range(20)]  # N


def cpu_model():
    try:
        with open("/proc/cpuinfo", encoding="utf-8") as f:
            for line in f:
                if line.startswith("model name"):
                    return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return "unknown CPU"


def timed_sweep(n_workers, base):
    with LocalCluster(
        n_workers=n_workers,
        threads_per_worker=1,
        processes=True,
        host="127.0.0.1",
        dashboard_address=None,
    ) as cluster, Client(cluster) as client:
        tirewear.sweep(base, values={"rig.load_n": LOADS[:n_workers]}, client=client)  # warm-up
        print(f"  load average before ({n_workers} worker(s)): {os.getloadavg()[0]:.2f}")
        start = time.perf_counter()
        r = tirewear.sweep(base, values={"rig.load_n": LOADS}, client=client)
        wall = time.perf_counter() - start
    assert r.failed == 0, r.table
    return wall, r


def main():
    base = tirewear.load(ROOT / "scenarios" / "r25b_drum.toml").with_values(
        {"simulation.time_step_s": 0.05}
    )
    start = time.perf_counter()
    base.run(timeseries=False)
    one_case = time.perf_counter() - start
    print(f"CPU: {cpu_model()}, {os.cpu_count()} logical cores (os.cpu_count)")
    print(f"one case in this process: {one_case:.2f} s; sweep of {len(LOADS)} cases")
    wall1, r1 = timed_sweep(1, base)
    print(f"1 worker : {wall1:.2f} s")
    wall2, r2 = timed_sweep(2, base)
    print(f"2 workers: {wall2:.2f} s")
    assert r1.csv == r2.csv
    print(f"speed-up: {wall1 / wall2:.2f}x (aim: >= 1.7x)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
