"""Every tutorial of docs/tutorials/ (but README.md) runs as written, one pytest case each
(tests/python/run_tutorials.py has the convention; docs/tutorials/README.md explains it to
writers). Then the runner's own rules, on small pages written here: the order of the blocks,
the files they name, the fresh folder, the environment, and a failure naming the page, the
block's line and its output."""

import os
import pathlib
import sys
import time

import pytest

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
import run_tutorials  # noqa: E402  (tests/python/run_tutorials.py)

TUTORIALS = run_tutorials.tutorial_paths()


@pytest.mark.parametrize("tutorial", TUTORIALS, ids=[p.stem for p in TUTORIALS])
def test_tutorial_runs_as_written(tutorial, tirewear_binary, monkeypatch):
    monkeypatch.setenv("TIREWEAR_BINARY", str(tirewear_binary))
    try:
        done = run_tutorials.run_tutorial(tutorial)
    except run_tutorials.TutorialError as e:
        pytest.fail(str(e), pytrace=False)
    assert any(kind in ("sh", "python") for _, kind, _ in done), f"{tutorial}: nothing ran"


def test_the_tutorials_of_the_issue_are_there():
    """Issue 13 item 3 names four tutorials; the cluster one is written beside the others."""
    names = {p.stem for p in TUTORIALS}
    for name in ("own_tire_from_tir", "own_car_own_route", "calibrate_to_measurements"):
        assert name in names, f"docs/tutorials/{name}.md is missing"


def page(tmp_path, text):
    path = tmp_path / "page.md"
    path.write_text(text, encoding="utf-8")
    return path


def test_blocks_run_in_order_with_files_in_a_fresh_folder(tmp_path, tirewear_binary, monkeypatch):
    monkeypatch.setenv("TIREWEAR_BINARY", str(tirewear_binary))
    out = tmp_path / "out"
    md = page(tmp_path, """# A page

```toml
# file: a.toml
x = 1
```

```csv file=sub/b.csv
distance_m,speed_kmh
0,10
```

```sh
test "$(pwd)" = "$PWD"
listing=$(ls -A)
echo "$listing" > listing.txt
echo "$TIREWEAR_ROOT" > root.txt
command -v tirewear > which.txt
```

```text
echo this is not run > shown.txt
```

```sh norun
echo neither is this > shown.txt
```

~~~python
import os, pathlib
assert pathlib.Path("sub/b.csv").read_text() == "distance_m,speed_kmh\\n0,10\\n"
assert pathlib.Path("a.toml").read_text() == "# file: a.toml\\nx = 1\\n"
pathlib.Path("py.txt").write_text(os.environ["PYTHONPATH"])
import tirewear
~~~

```sh exit=2
tirewear run does_not_exist.toml
```
""")
    done = run_tutorials.run_tutorial(md, folder=out)
    assert [kind for _, kind, _ in done] == ["file", "file", "sh", "python", "sh"]
    assert [line for line, _, _ in done] == [3, 8, 13, 29, 37]  # the opening fences' lines
    assert (out / "listing.txt").read_text().split() == ["a.toml", "sub"]  # the folder was empty
    assert (out / "root.txt").read_text().strip() == str(run_tutorials.ROOT.resolve())
    assert pathlib.Path((out / "which.txt").read_text().strip()) == tirewear_binary.resolve()
    assert not (out / "shown.txt").exists()
    assert all(os.path.isabs(p) for p in (out / "py.txt").read_text().split(os.pathsep))


def test_a_failing_block_names_the_page_its_line_and_its_output(tmp_path, tirewear_binary,
                                                                monkeypatch):
    monkeypatch.setenv("TIREWEAR_BINARY", str(tirewear_binary))
    md = page(tmp_path,
              "text\n\n```sh\necho fine\n```\n\n```sh\necho before\nfalse\necho after\n```\n")
    with pytest.raises(run_tutorials.TutorialError) as e:
        run_tutorials.run_tutorial(md)
    message = str(e.value)
    assert f"{md}:7:" in message and "exited 1" in message
    assert message.endswith("--- output ---\nbefore\n")  # bash -e stopped at `false`


def test_pipefail_and_unset_variables_fail(tmp_path, tirewear_binary, monkeypatch):
    monkeypatch.setenv("TIREWEAR_BINARY", str(tirewear_binary))
    for body in ("false | cat\n", "echo $NOT_SET_ANYWHERE\n"):
        md = page(tmp_path, f"```sh\n{body}```\n")
        with pytest.raises(run_tutorials.TutorialError):
            run_tutorials.run_tutorial(md)


def test_a_python_error_and_a_wrong_exit_status_fail(tmp_path, tirewear_binary, monkeypatch):
    monkeypatch.setenv("TIREWEAR_BINARY", str(tirewear_binary))
    md = page(tmp_path, "```python\nraise SystemExit('no')\n```\n")
    with pytest.raises(run_tutorials.TutorialError, match=r"page.md:1: ```python block exited 1"):
        run_tutorials.run_tutorial(md)
    md = page(tmp_path, "```sh exit=2\ntrue\n```\n")
    with pytest.raises(run_tutorials.TutorialError, match=r"exited 0 \(expected 2\)"):
        run_tutorials.run_tutorial(md)


def test_bad_pages_are_refused(tmp_path, tirewear_binary, monkeypatch):
    monkeypatch.setenv("TIREWEAR_BINARY", str(tirewear_binary))
    with pytest.raises(run_tutorials.TutorialError, match=r"page.md:3: the block opened here"):
        run_tutorials.run_tutorial(page(tmp_path, "x\n\n```sh\necho\n"))
    with pytest.raises(run_tutorials.TutorialError, match=r"must be a relative name"):
        run_tutorials.run_tutorial(page(tmp_path, "```csv file=../escape.csv\na\n```\n"))


def test_the_car_tutorial_keeps_the_bundled_tire():
    """docs/tutorials/own_car_own_route.md says its tire, thermal and wear sections are those of
    scenarios/passenger_car_gps.toml: held here, so that a change of the bundled tire shows."""
    import tomllib

    md = run_tutorials.TUTORIALS / "own_car_own_route.md"
    (block,) = [b for b in run_tutorials.parse_blocks(md) if b.file_name == "my_scenario.toml"]
    mine = tomllib.loads(block.text)
    with open(run_tutorials.ROOT / "scenarios" / "passenger_car_gps.toml", "rb") as f:
        bundled = tomllib.load(f)
    for section in ("tire", "contact_patch", "friction", "rubber", "thermal", "wear"):
        assert mine[section] == bundled[section], f"[{section}] differs from the bundled scenario"


def test_a_background_process_left_behind_is_stopped(tmp_path, tirewear_binary, monkeypatch):
    """A block that starts a server in the background and exits does not hang the runner
    (its output goes to a file, not a pipe), and what it left is stopped with it."""
    monkeypatch.setenv("TIREWEAR_BINARY", str(tirewear_binary))
    out = tmp_path / "out"
    md = page(tmp_path, "```sh\nsleep 300 &\necho $! > pid.txt\n```\n")
    start = time.monotonic()
    run_tutorials.run_tutorial(md, folder=out)
    assert time.monotonic() - start < 30
    pid = int((out / "pid.txt").read_text())
    assert not pathlib.Path(f"/proc/{pid}").exists() or "Z" in _state(pid)


def _state(pid):
    """The process state letter of /proc/PID/stat (Z: a zombie, not running)."""
    try:
        return pathlib.Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()[0]
    except FileNotFoundError:
        return "Z"


def test_a_block_past_its_time_limit_fails(tmp_path, tirewear_binary, monkeypatch):
    monkeypatch.setenv("TIREWEAR_BINARY", str(tirewear_binary))
    md = page(tmp_path, "```sh\necho started\nsleep 300\n```\n")
    with pytest.raises(run_tutorials.TutorialError, match=r"(?s)ran past 1 s.*started"):
        run_tutorials.run_tutorial(md, timeout_s=1)
