#!/usr/bin/python3
"""Runs the tutorials of docs/tutorials/ as written (docs/tutorials/README.md, "How the
tutorials are run"; tests/python/test_tutorials.py runs each as a pytest case).

The convention, for the writer of a tutorial:

- ```sh blocks run with `bash -euo pipefail`, ```python blocks with this interpreter
  (sys.executable: /usr/bin/python3 under ctest), in the order of the page, each block in its
  own process. A failing block (exit status not 0) stops the tutorial.
- Every tutorial runs in a fresh, empty temporary folder (the cwd of every block), so what one
  block writes there the next one reads; nothing is written into the checkout.
- Environment: TIREWEAR_ROOT = the checkout (bundled files as $TIREWEAR_ROOT/scenarios/... or
  os.environ["TIREWEAR_ROOT"]), PATH with the folder of the `tirewear` program first
  (TIREWEAR_BINARY's folder, default build/release), PYTHONPATH kept (its entries made
  absolute; when unset, the build's python/ folder beside the program).
- A block is a FILE instead of a command when it names one: either its info string has
  `file=NAME` (```csv file=route.csv, ```xml file=track.gpx: any language), or its first line
  is `# file: NAME` (```toml, for one; the line stays in the file as a comment). It is written
  to NAME in the tutorial's folder, byte for byte, when the runner reaches it, before the next
  runnable block. NAME is relative and may not leave the folder.
- Any other fence (```text, ```console, ```toml without a name, ...) is not run.
- Two attributes in the info string of a runnable block: `exit=N` (the block must exit with
  status N, e.g. ```sh exit=2 for a refused input) and `norun` (shown, not run: a command for
  another machine). Use both sparingly: a tutorial is meant to run as written.

Usage: run_tutorials.py [-v] [--keep DIR] [--timeout S] [TUTORIAL.md ...]  (default: every
docs/tutorials/*.md but README.md); -v prints what each block printed. Exit 0 when every
tutorial passed, 1 otherwise.
"""

import argparse
import dataclasses
import os
import pathlib
import re
import signal
import subprocess
import sys
import tempfile
import time

ROOT = pathlib.Path(
    os.environ.get("TIREWEAR_SOURCE_DIR", pathlib.Path(__file__).resolve().parents[2]))
TUTORIALS = ROOT / "docs" / "tutorials"
RUNNABLE = {"sh": "sh", "bash": "sh", "python": "python", "python3": "python", "py": "python"}
FENCE = re.compile(r"^(?P<indent> {0,3})(?P<fence>`{3,}|~{3,})(?P<info>.*)$")
FILE_LINE = re.compile(r"^#\s*file:\s*(?P<name>\S+)\s*$")
#: Seconds one block may run (TIREWEAR_TUTORIAL_TIMEOUT overrides).
DEFAULT_TIMEOUT_S = float(os.environ.get("TIREWEAR_TUTORIAL_TIMEOUT", "600"))


@dataclasses.dataclass
class Block:
    """One fenced block of a tutorial."""

    line: int  # the opening fence's line in the page, 1-based
    lang: str  # the info string's first word, lower case ("" when none)
    attrs: dict  # the info string's other words: key=value, or a bare word -> True
    text: str  # the block's content, each line ending in "\n"

    @property
    def file_name(self):
        """The file this block writes, or None for a command or a block that is only shown."""
        if "file" in self.attrs:
            return self.attrs["file"]
        first = self.text.split("\n", 1)[0]
        m = FILE_LINE.match(first)
        return m.group("name") if m else None

    @property
    def kind(self):
        """"file", "sh", "python" or "shown"."""
        if self.file_name is not None:
            return "file"
        if self.attrs.get("norun"):
            return "shown"
        return RUNNABLE.get(self.lang, "shown")


class TutorialError(Exception):
    """A tutorial that failed: the page, the block's line and what it printed."""


def parse_blocks(path):
    """The fenced blocks of a Markdown page, in order. A block opens with ``` or ~~~ (three or
    more) and closes with the same character, at least as many, and nothing else on the line
    (CommonMark); an unclosed block is refused (TutorialError)."""
    path = pathlib.Path(path)
    lines = path.read_text(encoding="utf-8").split("\n")
    blocks = []
    i = 0
    while i < len(lines):
        m = FENCE.match(lines[i])
        if not m or (m.group("fence")[0] == "`" and "`" in m.group("info")):
            i += 1
            continue
        fence, indent, start = m.group("fence"), len(m.group("indent")), i + 1
        words = m.group("info").split()
        lang = words[0].lower() if words else ""
        attrs = {}
        for w in words[1:]:
            key, eq, value = w.partition("=")
            attrs[key] = value if eq else True
        body = []
        i += 1
        while i < len(lines):
            close = re.match(r"^ {0,3}(`{3,}|~{3,})\s*$", lines[i])
            if close and close.group(1)[0] == fence[0] and len(close.group(1)) >= len(fence):
                break
            # Content lines lose up to the opening fence's indentation (CommonMark).
            line = lines[i]
            strip = min(indent, len(line) - len(line.lstrip(" ")))
            body.append(line[strip:])
            i += 1
        else:
            raise TutorialError(f"{path}:{start}: the block opened here is never closed")
        i += 1
        blocks.append(Block(start, lang, attrs, "".join(b + "\n" for b in body)))
    return blocks


def tutorial_paths():
    """docs/tutorials/*.md but README.md, sorted."""
    return sorted(p for p in TUTORIALS.glob("*.md") if p.name != "README.md")


def environment():
    """The environment every block runs in (see the module's docstring)."""
    env = dict(os.environ)
    binary = pathlib.Path(env.get("TIREWEAR_BINARY", ROOT / "build" / "release" / "tirewear"))
    binary = binary.resolve() if binary.exists() else (ROOT / binary).resolve()
    if not binary.exists():
        raise TutorialError(f"no tirewear program at {binary}: build first, or set TIREWEAR_BINARY")
    env["TIREWEAR_ROOT"] = str(ROOT.resolve())
    env["TIREWEAR_BINARY"] = str(binary)
    env["PATH"] = os.pathsep.join([str(binary.parent), env.get("PATH", "")])
    parts = [p for p in env.get("PYTHONPATH", "").split(os.pathsep) if p]
    if not parts and (binary.parent / "python").is_dir():
        parts = [str(binary.parent / "python")]
    env["PYTHONPATH"] = os.pathsep.join(os.path.abspath(p) for p in parts)
    return env


def _write_file(path, block, folder):
    name = block.file_name
    target = (folder / name).resolve()
    if pathlib.PurePath(name).is_absolute() or folder.resolve() not in target.parents:
        raise TutorialError(f"{path}:{block.line}: file={name!r} must be a relative name inside "
                            "the tutorial's folder")
    target.parent.mkdir(parents=True, exist_ok=True)
    target.write_text(block.text, encoding="utf-8")


def _tail(text, limit=6000):
    return text if len(text) <= limit else "...\n" + text[-limit:]


def _run_block(argv, cwd, env, timeout_s, output_path):
    """Runs one block in its own session (process group); its output (stdout and stderr
    together) goes to a file, so that a background process the block leaves behind cannot hold
    a pipe open. When the block has exited, or has run past timeout_s, what is left of its
    process group is stopped (SIGTERM, then SIGKILL). Returns (exit status or None on timeout,
    output)."""
    with open(output_path, "w+", encoding="utf-8", errors="replace") as out:
        proc = subprocess.Popen(argv, cwd=cwd, env=env, stdin=subprocess.DEVNULL, stdout=out,
                                stderr=subprocess.STDOUT, start_new_session=True)
        try:
            returncode = proc.wait(timeout=timeout_s)
        except subprocess.TimeoutExpired:
            returncode = None
        for sig, grace in ((signal.SIGTERM, 5.0), (signal.SIGKILL, 0.0)):
            try:
                os.killpg(proc.pid, sig)  # the block's own group: its pid is the group's id
            except ProcessLookupError:
                break
            deadline = time.monotonic() + grace
            while time.monotonic() < deadline:
                try:
                    os.killpg(proc.pid, 0)
                except ProcessLookupError:
                    break
                time.sleep(0.05)
        if returncode is None:
            proc.wait()
        out.seek(0)
        return returncode, out.read()


def run_tutorial(path, folder=None, timeout_s=DEFAULT_TIMEOUT_S, log=None, show_output=False):
    """Runs one tutorial in `folder` (default: a fresh temporary folder, removed afterwards).
    Returns [(block line, kind, seconds)] of the blocks run or written; raises TutorialError
    naming the page, the block's line, its exit status and its output when a block fails."""
    path = pathlib.Path(path).resolve()
    blocks = parse_blocks(path)
    env = environment()
    with tempfile.TemporaryDirectory(prefix="tutorial_") as tmp:
        cwd = pathlib.Path(folder) if folder is not None else pathlib.Path(tmp) / "work"
        cwd.mkdir(parents=True, exist_ok=True)
        if any(cwd.iterdir()):
            raise TutorialError(f"{cwd} is not empty: a tutorial starts in an empty folder")
        scripts = pathlib.Path(tmp) / "blocks"  # the blocks' text, outside the cwd
        scripts.mkdir()
        done = []
        for block in blocks:
            kind = block.kind
            if kind == "shown":
                continue
            if kind == "file":
                _write_file(path, block, cwd)
                done.append((block.line, "file", 0.0))
                continue
            script = scripts / f"{path.stem}_line{block.line}.{'sh' if kind == 'sh' else 'py'}"
            script.write_text(block.text, encoding="utf-8")
            argv = (["bash", "-euo", "pipefail", str(script)] if kind == "sh"
                    else [sys.executable, str(script)])
            expected = int(block.attrs.get("exit", 0))
            start = time.monotonic()
            returncode, output = _run_block(argv, cwd, env, timeout_s, scripts / "output.txt")
            if returncode is None:
                raise TutorialError(
                    f"{path}:{block.line}: ```{block.lang} block ran past {timeout_s:g} s\n"
                    f"--- block ---\n{block.text}--- output ---\n{_tail(output)}")
            seconds = time.monotonic() - start
            if log is not None:
                log(f"{path.name}:{block.line}: {kind} {seconds:.2f} s, exit {returncode}")
                if show_output:
                    log(output.rstrip("\n"))
            if returncode != expected:
                raise TutorialError(
                    f"{path}:{block.line}: ```{block.lang} block exited {returncode}"
                    f"{'' if expected == 0 else f' (expected {expected})'} after {seconds:.2f} s"
                    f" in {cwd}\n--- block ---\n{block.text}--- output ---\n{_tail(output)}")
            done.append((block.line, kind, seconds))
        return done


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("tutorials", nargs="*", type=pathlib.Path,
                        help="Markdown pages (default: docs/tutorials/*.md but README.md)")
    parser.add_argument("--keep", type=pathlib.Path,
                        help="run in DIR/<tutorial stem> (created, must be empty) and keep it")
    parser.add_argument("--timeout", type=float, default=DEFAULT_TIMEOUT_S,
                        help="seconds one block may run (default %(default)g)")
    parser.add_argument("-v", "--verbose", action="store_true", help="print each block's output")
    args = parser.parse_args(argv)
    paths = args.tutorials or tutorial_paths()
    failed = 0
    for p in paths:
        folder = args.keep / p.stem if args.keep else None
        start = time.monotonic()
        try:
            done = run_tutorial(p, folder, args.timeout, log=print, show_output=args.verbose)
            print(f"PASS {p} ({len(done)} blocks, {time.monotonic() - start:.1f} s)")
        except TutorialError as e:
            failed += 1
            print(f"FAIL {e}")
    print(f"{len(paths) - failed} of {len(paths)} tutorials passed")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
