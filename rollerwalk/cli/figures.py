"""Regenerate every figure of the paper and of our findings, with their data and docs/results.md.

python -m rollerwalk.figures --out figures --results docs/results.md
"""

from __future__ import annotations

from pathlib import Path

from .common import Parser, exit_cli


def main(argv=None, prog: str = "python -m rollerwalk.figures") -> int:
    parser = Parser(prog=prog, description=__doc__)
    parser.add_argument("--out", type=Path, default=Path("figures"), help="figure folder")
    parser.add_argument("--workers", type=int, default=None, help="processes for the map")
    parser.add_argument(
        "--results", type=Path, default=Path("docs/results.md"), help="summary document to write"
    )
    args = parser.parse_args(argv)
    if args.workers is not None and args.workers < 1:
        parser.error("--workers must be >= 1")
    from ..report.figures import make_figures  # matplotlib: only when there is work

    try:
        make_figures(args.out, args.results, args.workers)
    except OSError as error:
        parser.error(f"cannot write output: {error}")
    print(f"wrote figures to {args.out}/ and {args.results}")
    return 0


if __name__ == "__main__":
    exit_cli(main())
