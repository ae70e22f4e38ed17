"""python3 -m tirewear: the module's command line (what `tirewear sweep --dask` hands off to).

    python3 -m tirewear sweep FILE --dask ADDRESS [--output DIR] [--resume] [--case-timeout S]

runs the sweep file's cases on the Dask cluster whose scheduler listens at ADDRESS (e.g.
tcp://10.0.0.5:8786), one task per case (tirewear.distributed), and prints what `tirewear sweep`
prints: the table of cases, the "results:" line, and each failed case on stderr. The output
folder defaults to results/<scenario name>_sweep, as the local sweep's. Exit codes as the
command line's: 0 when the cases ran (also when some failed), 1 on a runtime failure (no
scheduler at ADDRESS, the output folder locked by another run), 2 on bad input ("tirewear:
error: FILE:LINE: key 'KEY': ...") or a usage error.
"""

import argparse
import os
import sys


class _UsageError(Exception):
    pass


class _Parser(argparse.ArgumentParser):
    def error(self, message):
        raise _UsageError(message)


def _parser():
    p = _Parser(prog="python3 -m tirewear", description="tirewear's Python command line")
    sub = p.add_subparsers(dest="command", required=True)
    s = sub.add_parser(
        "sweep", help="run a sweep file's cases on a Dask cluster, one task per case"
    )
    s.add_argument("scenario", help="scenario TOML file with a [sweep] table")
    s.add_argument(
        "--dask",
        required=True,
        metavar="ADDRESS",
        help="the Dask scheduler's address, e.g. tcp://10.0.0.5:8786",
    )
    s.add_argument(
        "--output", "-o", default="", help="result directory (default: results/<scenario name>_sweep)"
    )
    s.add_argument(
        "--resume",
        action="store_true",
        help="skip the cases that an interrupted sweep into the same output already finished",
    )
    s.add_argument(
        "--case-timeout",
        type=float,
        default=None,
        metavar="S",
        help="seconds a case may run before it is stopped and failed (> 0)",
    )
    return p


def _progress_line():
    if not sys.stderr.isatty():
        return None, lambda: None

    def show(done, total):
        sys.stderr.write(f"\r\033[Kcase {done} of {total} done")
        sys.stderr.flush()

    def clear():
        sys.stderr.write("\r\033[K")
        sys.stderr.flush()

    return show, clear


def sweep_command(args):
    import tirewear
    from tirewear import _core, distributed

    if args.case_timeout is not None and not args.case_timeout > 0:
        raise _UsageError("--case-timeout must be > 0 seconds")
    path = args.scenario
    try:
        with open(path, encoding="utf-8") as f:
            text = f.read()
    except OSError:
        raise tirewear.InputError(f"{path}: cannot open scenario file", path) from None
    spec = _core.parse_sweep(text, path)
    output = args.output or f"results/{spec['name']}_sweep"

    from dask.distributed import Client

    show, clear = _progress_line()
    with Client(args.dask, timeout="30s") as client:
        workers = len(client.scheduler_info().get("workers", {}))
        if workers == 0:
            sys.stderr.write(
                f"tirewear: no workers at {args.dask} yet: the cases wait for the first to join\n"
            )
        # The sweep file's folder, as tirewear.sweep(path) and the local command line take it.
        base_dir = os.path.dirname(path)
        r = distributed.sweep(
            text,
            path,
            base_dir,
            client,
            output=output,
            resume=args.resume,
            case_timeout=args.case_timeout,
            progress=show,
        )
    clear()
    n = len(r.cases)
    skipped = n - len(r.ran)
    resumed = f", {skipped} resumed from the journal" if skipped else ""
    print(
        f"{spec['name']}: {n} case{'' if n == 1 else 's'} ({spec['mode']}), Dask at {args.dask} "
        f"({workers} worker{'' if workers == 1 else 's'}){resumed}"
    )
    sys.stdout.write(r.table)
    print(f"results: {output}/sweep.csv and {output}/case_NNN/")
    sys.stdout.flush()
    if r.failed > 0:
        for c in r.cases:
            if not c["ok"]:
                sys.stderr.write(f"tirewear: case {c['index']:03d} failed: {c['error']}\n")
        sys.stderr.write(f"tirewear: {r.failed} of {n} cases failed\n")
    return 0


def main(argv=None):
    try:
        args = _parser().parse_args(argv)
    except _UsageError as e:
        sys.stderr.write(
            f"tirewear: usage error: {e}\nusage: python3 -m tirewear sweep SCENARIO --dask ADDRESS "
            "[--output DIR] [--resume] [--case-timeout S]\n"
        )
        return 2
    from tirewear import InputError

    try:
        if args.command == "sweep":
            return sweep_command(args)
    except _UsageError as e:
        sys.stderr.write(f"tirewear: usage error: {e}\n")
        return 2
    except InputError as e:
        sys.stderr.write(f"tirewear: error: {e}\n")
        return 2
    except KeyboardInterrupt:
        sys.stderr.write(
            "\ntirewear: interrupted; the same command with --resume runs only the cases not "
            "finished\n"
        )
        return 130
    except Exception as e:  # a runtime failure: no scheduler, a locked output, ...
        sys.stderr.write(f"tirewear: error: {e}\n")
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
