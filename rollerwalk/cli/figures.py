"""Regenerate every figure of the paper and of our findings, with their data and docs/results.md.

python -m rollerwalk.figures --out figures --results docs/results.md
"""

from __future__ import annotations

from pathlib import Path

from .common import Parser, writable_output
from .process import run_command

#: The traced boundaries `make boundaries` writes, read when --boundaries is not given.
DEFAULT_BOUNDARIES = "figures/boundaries.json"


def main(argv=None, prog: str = "python -m rollerwalk.figures") -> int:
    parser = Parser(prog=prog, description=__doc__)
    parser.add_argument("--out", default="figures", help="figure folder")
    parser.add_argument("--workers", type=int, default=None, help="processes for the map")
    parser.add_argument("--results", default="docs/results.md", help="summary document to write")
    parser.add_argument(
        "--boundaries",
        default=None,
        help=f"the traced boundaries drawn over the maps and stated in the summary (default: "
        f"{DEFAULT_BOUNDARIES} where it exists; `make boundaries` writes it)",
    )
    args = parser.parse_args(argv)
    from ..model.parameters import ParameterError

    try:  # every argument, before the minutes of work
        if args.workers is not None and args.workers < 1:
            raise ParameterError(f"--workers must be >= 1, got {args.workers}")
        out = Path(args.out)
        if not args.out.strip() or (out.exists() and not out.is_dir()):
            raise ParameterError(f"--out {args.out!r}: give a folder (made if missing)")
        results = writable_output(args.results, (".md",), "--results")
        boundaries = Path(args.boundaries or DEFAULT_BOUNDARIES)
        if args.boundaries is not None and not boundaries.is_file():
            raise ParameterError(
                f"--boundaries {args.boundaries!r}: no such file (`make boundaries` writes it)"
            )
        boundaries = boundaries if boundaries.is_file() else None
    except ParameterError as error:
        parser.error(str(error))
    from ..report.figures import make_figures  # matplotlib: only when there is work

    try:
        make_figures(out, results, args.workers, boundaries)
    except OSError as error:
        parser.error(f"cannot write output: {error}")
    print(f"wrote figures to {out}/ and {results}")
    return 0


if __name__ == "__main__":
    run_command(main, "python -m rollerwalk.cli.figures")
