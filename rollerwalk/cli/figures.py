"""Regenerate every figure of the paper and of our findings, with their data and docs/results.md.

python -m rollerwalk.figures --out figures --results docs/results.md
"""

from __future__ import annotations

import os
from pathlib import Path

from ..report.figures import (
    figure3,
    figure4,
    figure5_and_stability,
    figure6,
    figure7_and_table1,
    human_fits,
    results_markdown,
    shooter_grid,
)
from .common import Parser, exit_cli


def main(argv=None, prog: str = "python -m rollerwalk.figures") -> int:
    parser = Parser(prog=prog, description=__doc__)
    parser.add_argument("--out", type=Path, default=Path("figures"))
    parser.add_argument("--workers", type=int, default=None)
    parser.add_argument("--results", type=Path, default=Path("docs/results.md"))
    args = parser.parse_args(argv)
    args.out.mkdir(parents=True, exist_ok=True)
    fig3 = figure3(args.out)
    fig4 = figure4(args.out)
    fig5 = figure5_and_stability(args.out, args.workers)
    figure6(args.out)
    table = figure7_and_table1(args.out)
    grid = shooter_grid()
    fits = human_fits(args.out)
    args.results.parent.mkdir(parents=True, exist_ok=True)
    relative = Path(os.path.relpath(args.out.resolve(), args.results.resolve().parent)).as_posix()
    args.results.write_text(results_markdown(fig3, fig4, fig5, table, grid, fits, relative))
    print(f"wrote figures to {args.out}/ and {args.results}")
    return 0


if __name__ == "__main__":
    exit_cli(main())
