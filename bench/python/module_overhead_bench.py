"""What the Python call adds to a run (issue 13, speed: under 1 % of a run of a second).

Not a test: a benchmark. For each repetition, the wall time of Scenario.run() around the call
(time.perf_counter) against the engine's own time from its start to its result files ready in
memory (Result.timing[0] .. Result.files_ready, time.monotonic inside the C++ call): what the
command line does too. The difference is the module's: argument conversion, the dicts, the
NumPy arrays, summary.json parsed into a dict. Median of the repetitions; wall and CPU time
(time.process_time) of the whole call; the CPU named from /proc/cpuinfo.

    PYTHONPATH=build/release/python /usr/bin/python3 bench/python/module_overhead_bench.py [SCENARIO] [REPS]
"""

import os
import pathlib
import statistics
import sys
import time

import tirewear

ROOT = pathlib.Path(__file__).resolve().parents[2]


def cpu_name():
    try:
        for line in open("/proc/cpuinfo", encoding="utf-8"):
            if line.startswith("model name"):
                return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return "unknown CPU"


def main():
    path = sys.argv[1] if len(sys.argv) > 1 else str(ROOT / "scenarios" / "r25b_drum.toml")
    reps = int(sys.argv[2]) if len(sys.argv) > 2 else 7
    s = tirewear.load(path)
    s.run()  # warm-up: page faults, first allocations
    rows = []
    for _ in range(reps):
        c0, w0 = time.process_time(), time.perf_counter()
        r = s.run()
        w1, c1 = time.perf_counter(), time.process_time()
        engine = r.files_ready - r.timing[0]
        rows.append((w1 - w0, c1 - c0, engine, (w1 - w0) - engine))
    wall = statistics.median(x[0] for x in rows)
    cpu = statistics.median(x[1] for x in rows)
    engine = statistics.median(x[2] for x in rows)
    extra = statistics.median(x[3] for x in rows)
    print(f"{cpu_name()}, {os.cpu_count()} logical CPUs; {path}, {reps} repetitions (medians)")
    print(f"  Scenario.run(): wall {wall * 1e3:.1f} ms, CPU {cpu * 1e3:.1f} ms")
    print(f"  engine (run + result files): {engine * 1e3:.1f} ms")
    print(f"  the module's share: {extra * 1e3:.2f} ms = {100 * extra / engine:.2f} % of the run")


if __name__ == "__main__":
    main()
