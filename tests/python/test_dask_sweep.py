"""Sweeps on a Dask cluster (tirewear.distributed, docs/tutorials/sweep_on_a_cluster.md).

Every expected value is the local sweep's own output (tirewear.sweep without a client, and
`tirewear sweep` on the command line): an equality test, byte for byte. The cluster is a
LocalCluster of two worker processes on loopback, shared by the tests of this file.

The sweep: the R25B load sweep's base case (WT1 only, scenarios/r25b_load_sweep.toml, about a
quarter of a second a case) over six loads, built with values=; one load (-100 N) is refused by
the scenario reader, so that the error column is compared too.
"""

import json
import os
import pathlib
import subprocess
import sys

import pytest

import tirewear

distributed = pytest.importorskip("dask.distributed")

LOADS = [800.0, 900.0, -100.0, 1000.0, 1100.0, 1200.0]  # case 002 is refused: load_n > 0


@pytest.fixture(scope="module")
def client():
    cluster = distributed.LocalCluster(
        n_workers=2,
        threads_per_worker=1,
        processes=True,
        host="127.0.0.1",
        dashboard_address=None,
    )
    c = distributed.Client(cluster)
    yield c
    c.close()
    cluster.close()


@pytest.fixture(scope="module")
def base(repo_root):
    return tirewear.load(repo_root / "scenarios" / "r25b_load_sweep.toml")


def _files(folder):
    """{relative path: bytes} of every file in a result folder."""
    folder = pathlib.Path(folder)
    return {
        str(p.relative_to(folder)): p.read_bytes() for p in sorted(folder.rglob("*")) if p.is_file()
    }


def _sweep_in(folder, base, **kw):
    """The sweep run from `folder` into its relative output "sweep" (the refused case's message
    names the output as given, "sweep/case_002/scenario.toml", the same in every folder)."""
    here = os.getcwd()
    os.chdir(folder)
    try:
        return tirewear.sweep(base, values={"rig.load_n": LOADS}, output="sweep", **kw)
    finally:
        os.chdir(here)


@pytest.fixture(scope="module")
def local_sweep(base, tmp_path_factory):
    """The local sweep (the reference of every equality below), run once."""
    folder = tmp_path_factory.mktemp("local")
    r = _sweep_in(folder, base)
    return r, folder / "sweep"


def _workers(client):
    return len(client.scheduler_info()["workers"])


def test_dask_sweep_equals_local_sweep_byte_for_byte(client, base, local_sweep, tmp_path):
    local, local_out = local_sweep
    out = tmp_path / "sweep"
    r = _sweep_in(tmp_path, base, client=client)
    assert r.csv == local.csv
    assert r.table == local.table
    assert r.ran == list(range(len(LOADS)))
    assert r.cases[2]["ok"] is False and "rig.load_n" in r.cases[2]["error"]
    assert _files(out) == _files(local_out)  # sweep.csv and every case_NNN/ file
    # Without an output, the same sweep.csv text as a local sweep without one (the refused
    # case's message then names "<sweep source> (case 002)").
    no_output = tirewear.sweep(base, values={"rig.load_n": LOADS})
    assert tirewear.sweep(base, values={"rig.load_n": LOADS}, client=client).csv == no_output.csv


def test_a_crashing_case_fails_alone(client, base, local_sweep, tmp_path, monkeypatch):
    local, local_out = local_sweep
    monkeypatch.setenv("TIREWEAR_TEST_CRASH_CASES", "1,4")
    out = tmp_path / "sweep"
    r = _sweep_in(tmp_path, base, client=client)
    assert _workers(client) == 2  # both workers alive
    for c, ref in zip(r.cases, local.cases):
        if c["index"] in (1, 4):
            assert c["ok"] is False
            assert c["error"] == "case process died: signal 11 (SIGSEGV)"
        else:
            assert c == ref
    lines = r.csv.splitlines()
    ref_lines = local.csv.splitlines()
    assert lines[0] == ref_lines[0]
    for i in (0, 2, 3, 5):
        assert lines[1 + i] == ref_lines[1 + i]
    assert lines[2].startswith('1,900,error,"case process died: signal 11 (SIGSEGV)",')
    # Every file of the other cases equals the local sweep's; a crashed case keeps only its
    # scenario.toml, as a local case that fails.
    files, ref = _files(out), _files(local_out)
    for name, content in ref.items():
        if name.startswith(("case_001/", "case_004/")) and not name.endswith("scenario.toml"):
            assert name not in files
        elif name != "sweep.csv":
            assert files[name] == content, name


def test_case_timeout_stops_a_hanging_case(client, base, tmp_path, monkeypatch):
    monkeypatch.setenv("TIREWEAR_TEST_HANG_CASES", "0")
    r = tirewear.sweep(base, values={"rig.load_n": [800.0, 1200.0]}, client=client, case_timeout=8)
    assert r.cases[0]["ok"] is False
    assert r.cases[0]["error"] == "case timed out after 8 s"
    assert r.cases[1]["ok"] is True
    assert _workers(client) == 2


class _Interrupt(Exception):
    pass


def test_resume_runs_only_the_unfinished_cases(
    client, base, local_sweep, tmp_path, monkeypatch
):
    from tirewear import distributed as twd

    local, local_out = local_sweep
    monkeypatch.chdir(tmp_path)
    out = pathlib.Path("sweep")
    text, src, base_dir = tirewear._sweep_source(
        base, {"rig.load_n": LOADS}, "grid", "total.mass_loss_g", "min"
    )

    def stop_after_three(done, total):
        if done == 3:
            raise _Interrupt

    with pytest.raises(_Interrupt):
        twd.sweep(text, src, base_dir, client, output=str(out), progress=stop_after_three)
    assert not out.exists()  # nothing published
    journal = pathlib.Path(twd.journal_dir(str(out)))
    entries = sorted(journal.glob("case_*.json"))
    finished = {int(p.stem[5:]) for p in entries}
    # Three cases done, one of which may be the refused case 002 (not journalled: failed cases
    # run again).
    assert len(finished) in (2, 3) and finished <= set(range(len(LOADS)))

    # A journalled case whose scenario changed is run again.
    changed = min(finished)
    entry = json.loads((journal / f"case_{changed:03d}.json").read_text())
    entry["case"]["scenario_text"] += "# changed\n"
    (journal / f"case_{changed:03d}.json").write_text(json.dumps(entry))

    r = twd.sweep(text, src, base_dir, client, output=str(out), resume=True)
    assert r.ran == sorted(set(range(len(LOADS))) - finished | {changed})
    assert r.csv == local.csv
    assert _files(out) == _files(local_out)
    assert not journal.exists()  # removed after the publish
    assert journal.as_posix() == "sweep.journal"


def test_command_line_dask_sweep_equals_local_cli(client, tirewear_binary, repo_root, tmp_path):
    sweep_file = repo_root / "scenarios" / "r25b_load_sweep.toml"
    binary = str(pathlib.Path(tirewear_binary).resolve())
    # Each from its own folder into the relative output "sweep": the printed results line
    # names the output as given, the same for both.
    (tmp_path / "local").mkdir()
    (tmp_path / "dask").mkdir()
    local = subprocess.run(
        [binary, "sweep", str(sweep_file), "--threads", "1", "--output", "sweep"],
        cwd=tmp_path / "local",
        capture_output=True,
        text=True,
    )
    assert local.returncode == 0, local.stderr
    address = client.scheduler.address
    dask = subprocess.run(
        [binary, "sweep", str(sweep_file), "--dask", address, "--output", "sweep"],
        cwd=tmp_path / "dask",
        capture_output=True,
        text=True,
    )
    assert dask.returncode == 0, dask.stderr
    assert (tmp_path / "dask" / "sweep" / "sweep.csv").read_bytes() == (
        tmp_path / "local" / "sweep" / "sweep.csv"
    ).read_bytes()
    assert _files(tmp_path / "dask" / "sweep") == _files(tmp_path / "local" / "sweep")
    # The same table and results line as the local command line (the first line names the
    # threads or the cluster).
    assert dask.stdout.splitlines()[1:] == local.stdout.splitlines()[1:]
    assert dask.stdout.splitlines()[0] == (
        f"r25b_load_sweep: 3 cases (grid), Dask at {address} (2 workers)"
    )

    # A crashed case: exit 0, its row "error", and on stderr the local sweep's lines for a
    # failed case.
    crashed = subprocess.run(
        [binary, "sweep", str(sweep_file), "--dask", address, "--output", "crashed"],
        cwd=tmp_path / "dask",
        env=dict(os.environ, TIREWEAR_TEST_CRASH_CASES="1"),
        capture_output=True,
        text=True,
    )
    assert crashed.returncode == 0, crashed.stderr
    assert crashed.stderr.endswith(
        "tirewear: case 001 failed: case process died: signal 11 (SIGSEGV)\n"
        "tirewear: 1 of 3 cases failed\n"
    )

    # --threads with --dask is a usage error.
    both = subprocess.run(
        [str(pathlib.Path(tirewear_binary).resolve()), "sweep", str(sweep_file), "--dask", address, "--threads", "2"],
        cwd=tmp_path,
        capture_output=True,
        text=True,
    )
    assert both.returncode == 2
    assert "--threads" in both.stderr and "--dask" in both.stderr


BAD_SWEEP = """[scenario]
name = "bad_sweep"

[sweep]
base = "{base}"

[sweep.values]
"rig.no_such_key" = [1.0, 2.0]
"""


def test_bad_input_raises_input_error_and_the_cli_exits_2(
    client, tirewear_binary, repo_root, tmp_path
):
    bad = tmp_path / "bad_sweep.toml"
    bad.write_text(BAD_SWEEP.format(base=(repo_root / "scenarios" / "r25b_drum.toml").as_posix()))
    with pytest.raises(tirewear.InputError) as e:
        tirewear.sweep(str(bad), client=client, output=str(tmp_path / "out"))
    assert e.value.file == str(bad)
    assert e.value.line == 8  # the line of the swept key in BAD_SWEEP
    assert e.value.key == "rig.no_such_key"
    assert not (tmp_path / "out").exists()

    # The same message from the command line (local and --dask), exit 2.
    local = subprocess.run(
        [str(pathlib.Path(tirewear_binary).resolve()), "sweep", str(bad)], cwd=tmp_path, capture_output=True, text=True
    )
    dask = subprocess.run(
        [str(pathlib.Path(tirewear_binary).resolve()), "sweep", str(bad), "--dask", client.scheduler.address],
        cwd=tmp_path,
        capture_output=True,
        text=True,
    )
    assert local.returncode == 2 and dask.returncode == 2
    assert dask.stderr == local.stderr
    assert dask.stderr.startswith(f"tirewear: error: {bad}:8: key 'rig.no_such_key'")

    # The module's own command line, directly.
    direct = subprocess.run(
        [sys.executable, "-m", "tirewear", "sweep", str(bad), "--dask", client.scheduler.address],
        cwd=tmp_path,
        capture_output=True,
        text=True,
    )
    assert direct.returncode == 2 and direct.stderr == local.stderr
