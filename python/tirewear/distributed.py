"""Sweeps on a Dask cluster (dask.distributed, Debian python3-distributed).

    from dask.distributed import Client
    import tirewear
    client = Client("tcp://scheduler-host:8786")
    r = tirewear.sweep("scenarios/r25b_load_sweep.toml", client=client,
                       output="results/r25b_load_sweep")

or from the shell: `tirewear sweep FILE --dask tcp://scheduler-host:8786` (the command line
hands off to `python3 -m tirewear sweep ...`). docs/tutorials/sweep_on_a_cluster.md shows how to
start a scheduler and workers.

How a sweep runs:
- The sweep file is read and split into cases on the client (tirewear._core.parse_sweep, so a
  bad sweep raises tirewear.InputError naming file, line and key before anything is sent).
- One Dask task per case (client.submit, a key per case and sweep). The task starts a child
  process on the worker, `sys.executable -m tirewear._case_process`, hands it the case on stdin
  and reads the result as JSON from stdout. The child runs exactly what the local sweep runs
  for one case (tirewear._core.run_sweep_case, jobs::RunSweepCase). A case that crashes the
  child (a segfault, an abort, a kill) fails alone, with the error "case process died: signal
  11 (SIGSEGV)"; the worker and every other case go on. case_timeout (seconds) kills a child
  that runs longer: "case timed out after N s". A running case whose task is cancelled (the
  client interrupted or gone) has its process killed within a second (_POLL_S), so that an
  interrupted sweep leaves no case running on the workers.
- The child finds the tirewear package through PYTHONPATH: the folder above the package that
  the worker itself imported (the worker must import tirewear to run the task: the same build
  at the same path on every machine, or PYTHONPATH set for the worker).
- The sweep file's folder is made absolute on the client (the workers may have another working
  directory); file keys of the cases are made absolute against it as in a local sweep, so the
  workers must see those files at the same absolute paths.
- The results are gathered on the client, assembled in case order by tirewear._core.
  finish_sweep and published (sweep.csv and every case_NNN/ folder) through the same locked,
  atomic result set as a local sweep: the same sweep.csv, byte for byte, as `tirewear sweep`
  (also the error column: the output folder is passed to the cases as given, since the
  messages name "<output>/case_NNN/scenario.toml").

Resume: with an output folder, each case that finishes without error is written at once to a
journal beside the output, "<output>.journal/case_NNN.json" (its result, its files and the
case's scenario text, base folder, source and output name). resume=True reuses the journal's
entries whose case is unchanged and runs only the other cases (failed cases, changed cases,
cases never finished); without resume an old journal is discarded. The journal is removed once
the whole sweep is published. SweepResult.ran lists the cases this call ran.

Progress: sweep(..., progress=callable) calls progress(done, total) after each case (the
command line prints a line on stderr when stderr is a terminal).

Test hooks (for the tests of crash containment; documented in tirewear/_case_process.py): the
environment variables TIREWEAR_TEST_CRASH_CASES="3,5" (those cases' child processes kill
themselves with SIGSEGV, or SIGABRT with TIREWEAR_TEST_CRASH_SIGNAL=ABRT) and
TIREWEAR_TEST_HANG_CASES="2" (that case sleeps an hour). They are read in the client's
environment when sweep() is called and handed to the cases' child processes (so a test can set
them after the cluster is up), or else in the worker's environment.
"""

import json
import os
import shutil
import signal
import subprocess
import sys
import time
import uuid

from . import _core

_POLL_S = 1.0  # s: how often a running case looks for its timeout and its task's cancellation

_HOOK_VARIABLES = (
    "TIREWEAR_TEST_CRASH_CASES",
    "TIREWEAR_TEST_CRASH_SIGNAL",
    "TIREWEAR_TEST_HANG_CASES",
)


# -- on the worker ----------------------------------------------------------------------------
def _package_parent():
    """The folder holding the tirewear package this process imported (for the child's
    PYTHONPATH)."""
    here = os.path.dirname(os.path.abspath(__file__))
    return os.path.dirname(here)


def _signal_name(number):
    try:
        return signal.Signals(number).name
    except ValueError:
        return "unknown signal"


def _failed(request, message):
    case = request["case"]
    return {
        "index": case["index"],
        "values": [list(v) for v in case["values"]],
        "ok": False,
        "error": message,
        "figures": [],
        "files": [],
    }


def run_case(request, case_timeout=None, hooks=None):
    """Runs one case (a request as tirewear/_case_process.py reads it) in a child process of
    this one and returns its result dict. Never raises for what the case does: a crash, a
    timeout or a broken reply becomes the case's error. This is the Dask task."""
    env = dict(os.environ)
    parent = _package_parent()
    env["PYTHONPATH"] = parent + (os.pathsep + env["PYTHONPATH"] if env.get("PYTHONPATH") else "")
    for name, value in (hooks or {}).items():
        env[name] = value
    cancelled = _cancel_check()
    child = subprocess.Popen(
        [sys.executable, "-m", "tirewear._case_process"],
        stdin=subprocess.PIPE,
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        env=env,
    )
    start = time.monotonic()
    data = json.dumps(request).encode("utf-8")
    try:
        while True:
            # Wait in steps of a second at most, to notice a timeout or a cancelled task (the
            # client interrupted or gone) and kill the child then, rather than leave it to run
            # on a worker thread that the scheduler counts as free.
            step = _POLL_S
            if case_timeout is not None:
                step = min(step, max(0.0, start + case_timeout - time.monotonic()))
            try:
                out, err = child.communicate(input=data, timeout=step)
                break
            except subprocess.TimeoutExpired:
                data = None  # handed over already; communicate() keeps what it has read
                if case_timeout is not None and time.monotonic() >= start + case_timeout:
                    _kill(child)
                    return _failed(request, f"case timed out after {case_timeout:g} s")
                if cancelled():
                    _kill(child)
                    return _failed(request, "case cancelled")
    except BaseException:
        _kill(child)
        raise
    if child.returncode < 0:
        number = -child.returncode
        return _failed(
            request, f"case process died: signal {number} ({_signal_name(number)})"
        )
    if child.returncode != 0:
        tail = err.decode("utf-8", "replace").strip().splitlines()
        last = tail[-1] if tail else ""
        return _failed(request, f"case process failed: exit status {child.returncode}: {last}")
    try:
        return json.loads(out.decode("utf-8"))
    except ValueError as e:
        return _failed(request, f"case process gave no readable result: {e}")


def _kill(child):
    """SIGKILL and reap the child (its pipes closed)."""
    try:
        child.kill()
    except OSError:
        pass
    child.communicate()


def _cancel_check():
    """A function that tells whether the Dask task running in this thread was cancelled (its
    client interrupted or gone); always False outside a Dask worker."""
    try:
        from distributed import get_worker
        from distributed.worker import thread_state

        worker = get_worker()
        key = thread_state.key
    except (ImportError, ValueError, AttributeError):
        return lambda: False

    def cancelled():
        try:
            ts = worker.state.tasks.get(key)
        except AttributeError:  # another version's worker: no way to tell
            return False
        return ts is None or ts.state in ("cancelled", "released", "forgotten")

    return cancelled


# -- the journal (on the client) --------------------------------------------------------------
def journal_dir(output):
    """The journal folder of a sweep into `output`: "<output>.journal"."""
    return os.path.normpath(os.fspath(output)) + ".journal"


def _journal_path(journal, index):
    return os.path.join(journal, f"case_{index:03d}.json")


def _write_journal(journal, request, result):
    os.makedirs(journal, exist_ok=True)
    path = _journal_path(journal, request["case"]["index"])
    tmp = f"{path}.tmp-{os.getpid()}"
    entry = {
        "case": request["case"],
        "base_dir": request["base_dir"],
        "source": request["source"],
        "output_dir": request["output_dir"],
        "result": result,
    }
    with open(tmp, "w", encoding="utf-8") as f:
        json.dump(entry, f)
        f.flush()
        os.fsync(f.fileno())
    os.replace(tmp, path)


def _read_journal(journal, request):
    """The journalled result of this request's case, or None (none, unreadable, a changed case
    or a failed one)."""
    path = _journal_path(journal, request["case"]["index"])
    try:
        with open(path, encoding="utf-8") as f:
            entry = json.load(f)
    except (OSError, ValueError):
        return None
    same = (
        entry.get("case") == request["case"]
        and entry.get("base_dir") == request["base_dir"]
        and entry.get("source") == request["source"]
        and entry.get("output_dir") == request["output_dir"]
    )
    result = entry.get("result")
    if not same or not isinstance(result, dict) or not result.get("ok"):
        return None
    return result


# -- the sweep (on the client) ----------------------------------------------------------------
def _json_case(case):
    return {
        "index": int(case["index"]),
        "values": [[str(k), str(v)] for k, v in case["values"]],
        "scenario_text": case["scenario_text"],
    }


def _scenario_file(requests, index):
    """[(case_NNN/scenario.toml, text)] of a case, as jobs::RunSweepCase writes it first."""
    req = next(r for r in requests if r["case"]["index"] == index)
    try:
        text = _core.case_scenario_text(req["case"]["scenario_text"], req["base_dir"])
    except Exception:  # noqa: BLE001 (the case's own error is already recorded)
        return []
    return [(f"case_{index:03d}/scenario.toml", text)]


def sweep(
    text,
    source,
    base_dir,
    client,
    output=None,
    resume=False,
    case_timeout=None,
    progress=None,
):
    """Runs the sweep `text` (a sweep file's text, `source` its name in messages, `base_dir` the
    folder its relative paths resolve against) on the Dask cluster of `client`, one task per
    case. output: the result folder (None: nothing written); resume: reuse the journal of an
    interrupted sweep into `output`; case_timeout: seconds a case may run; progress(done,
    total): called after each case. Returns a tirewear.SweepResult (its `ran`: the cases run
    by this call). tirewear.sweep(..., client=...) calls this."""
    from dask.distributed import as_completed

    from . import SweepResult

    if resume and not output:
        raise ValueError("resume=True needs an output folder (the journal lives beside it)")
    if case_timeout is not None:
        case_timeout = float(case_timeout)
        if not case_timeout > 0:
            raise ValueError("case_timeout must be a number of seconds > 0")
    spec = _core.parse_sweep(text, source)
    output_dir = os.fspath(output) if output else ""
    with_files = bool(output_dir)
    base_abs = os.path.abspath(os.fspath(base_dir) or ".")
    hooks = {name: os.environ[name] for name in _HOOK_VARIABLES if name in os.environ}

    # The output is locked now, as a local sweep does, so that a second sweep into it fails
    # at once rather than after its cases.
    result_set = _core.ResultSet(output_dir) if with_files else None
    journal = journal_dir(output_dir) if with_files else None
    if journal and not resume and os.path.isdir(journal):
        shutil.rmtree(journal)

    requests = [
        {
            "case": _json_case(c),
            "base_dir": base_abs,
            "source": source,
            "output_dir": output_dir,
            "with_files": with_files,
        }
        for c in spec["cases"]
    ]
    total = len(requests)
    results = {}
    if journal and resume:
        for req in requests:
            old = _read_journal(journal, req)
            if old is not None:
                results[req["case"]["index"]] = old
    to_run = [req for req in requests if req["case"]["index"] not in results]
    ran = [req["case"]["index"] for req in to_run]

    token = uuid.uuid4().hex[:12]
    futures = {}
    for req in to_run:
        index = req["case"]["index"]
        future = client.submit(
            run_case,
            req,
            case_timeout,
            hooks,
            key=f"tirewear-{spec['name']}-case_{index:03d}-{token}",
            pure=False,
            retries=0,
        )
        futures[future] = req
    done = len(results)
    if progress and done:
        progress(done, total)
    try:
        for future in as_completed(list(futures)):
            req = futures[future]
            try:
                res = future.result()
            except Exception as e:  # the task itself failed (its worker lost, ...)
                res = _failed(req, f"case task failed: {type(e).__name__}: {e}")
            results[req["case"]["index"]] = res
            if journal and res.get("ok"):
                _write_journal(journal, req, res)
            done += 1
            if progress:
                progress(done, total)
    except BaseException:
        # Interrupted (Ctrl-C, an exception from progress, ...): the cases still queued or
        # running are cancelled; the journal keeps those finished for a resume, and the result
        # set is abandoned (the output keeps its previous contents).
        client.cancel(list(futures))
        result_set = None  # abandoned now (lock released), not when the traceback goes
        raise

    ordered = [results[req["case"]["index"]] for req in requests]
    cases = [
        {
            "index": int(r["index"]),
            "values": [tuple(v) for v in r["values"]],
            "ok": bool(r["ok"]),
            "error": r["error"],
            "figures": [(name, float(v)) for name, v in r["figures"]],
        }
        for r in ordered
    ]
    finished = _core.finish_sweep(spec["mode"], spec["figure"], spec["goal"], spec["keys"], cases)
    if result_set is not None:
        for r in ordered:
            files = r["files"]
            if not files and not r["ok"]:
                # A case whose process died wrote nothing: its scenario.toml, as a local
                # sweep writes it for every case.
                files = _scenario_file(requests, r["index"])
            for name, content in files:
                result_set.add(name, content)
        result_set.add("sweep.csv", finished["csv"])
        result_set.publish()
        if os.path.isdir(journal):
            shutil.rmtree(journal)
    return SweepResult(finished, ran=ran)
