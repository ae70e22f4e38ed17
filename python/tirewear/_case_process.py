"""One sweep case in its own process: the child that tirewear.distributed starts on a Dask
worker for every case, so that a crash of the case (a segfault, an abort, a kill, running out
of memory) ends this process only, and the worker reports it as that case's error.

    python3 -m tirewear._case_process  < request.json  > result.json

stdin: one JSON object
    {"case": {"index", "values": [[key, printed], ...], "scenario_text"},
     "base_dir": absolute folder of the sweep file, "source": the sweep file's name in messages,
     "output_dir": the sweep's output folder as given (it only appears in messages),
     "with_files": true to return the case's result files}
stdout: one JSON object, what tirewear._core.run_sweep_case returns
    {"index", "values", "ok", "error", "figures": [[name, value], ...],
     "files": [[name, text], ...]}
Floats are written by Python's json module (repr, which round-trips every double exactly;
NaN and infinities as NaN / Infinity, which json.loads reads back). Exit status 0 whenever a
result was written, also for a case that failed with an error (ok false).

Test hooks (for tests of crash containment; never set them otherwise):
    TIREWEAR_TEST_CRASH_CASES="3,5"   cases 3 and 5 crash before running: the process kills
                                      itself with SIGSEGV (TIREWEAR_TEST_CRASH_SIGNAL=ABRT:
                                      os.abort(), SIGABRT)
    TIREWEAR_TEST_HANG_CASES="2"      case 2 sleeps for an hour before running (case_timeout)
"""

import json
import os
import signal
import sys
import time


def _listed(variable, index):
    """Whether `index` is in the comma-separated case list of the environment variable."""
    raw = os.environ.get(variable, "")
    return str(index) in {part.strip() for part in raw.split(",") if part.strip()}


def _test_hooks(index):
    if _listed("TIREWEAR_TEST_CRASH_CASES", index):
        sys.stdout.flush()
        if os.environ.get("TIREWEAR_TEST_CRASH_SIGNAL", "SEGV").upper() == "ABRT":
            os.abort()
        os.kill(os.getpid(), signal.SIGSEGV)
        time.sleep(60)  # the signal is delivered at once; never reached
    if _listed("TIREWEAR_TEST_HANG_CASES", index):
        time.sleep(3600)


def main():
    request = json.load(sys.stdin)
    case = request["case"]
    _test_hooks(int(case["index"]))
    from tirewear import _core

    result = _core.run_sweep_case(
        {
            "index": int(case["index"]),
            "values": [tuple(v) for v in case["values"]],
            "scenario_text": case["scenario_text"],
        },
        request["base_dir"],
        request["source"],
        request["output_dir"],
        bool(request["with_files"]),
    )
    out = {
        "index": result["index"],
        "values": [list(v) for v in result["values"]],
        "ok": bool(result["ok"]),
        "error": result["error"],
        "figures": [[name, float(value)] for name, value in result["figures"]],
        "files": [[name, text] for name, text in result["files"]],
    }
    sys.stdout.write(json.dumps(out))
    sys.stdout.flush()
    return 0


if __name__ == "__main__":
    sys.exit(main())
