"""The parts of `scripts/bench.py`, the convergence benchmark (and its light-tree build-time
mode): `suite` (the scenes of a run: built-in XML or exported .blend), `blend` (the bpy
subprocess that exports a .blend or renders it with stock Cycles), `lines` (what each scene
renders: the default, light tree off, the variants, stock bpy), `references` (the cached
high-sample reference), `runs` (the resumable cells), `statistics` (means, log-log ratios,
bootstrap intervals), `tables` (table.md / .csv, ratios.csv, results.json), `plots`
(convergence and build-time PNGs) and `build_time`. The add-on's package (`addon/`) and this
folder's parent (`scripts/`) must be on `sys.path`, as bench.py puts them.
"""


class BenchError(Exception):
    """Bad input or a failed step: one line for the user."""


def parser(prog: str, description: str | None = None):
    """An argparse parser whose errors are a BenchError (one line, exit 1) instead of usage and
    exit 2."""
    import argparse

    class Parser(argparse.ArgumentParser):
        def error(self, message: str):
            raise BenchError(message)

    return Parser(prog=prog, description=description,
                  formatter_class=argparse.RawDescriptionHelpFormatter)


def run_cli(prog: str, main, argv: list[str]) -> None:
    """Run a benchmark script's main(argv) and exit with its status; bad input, a failed render
    or a file error is one line `PROG: error: ...` and exit 1."""
    import sys

    from light_tree_ab import runner
    try:
        sys.exit(main(argv))
    except (BenchError, runner.RenderError, OSError) as e:
        print(f"{prog}: error: {e}", file=sys.stderr)
        sys.exit(1)
