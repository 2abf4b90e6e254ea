"""Compute an atlas: the limit cycles of a grid over (R, K, Theta, v, omega) with their
measures and multipliers, one Parquet file per (K, Theta) plane in the folder --out.

    rollerwalk atlas --radius 0:0.4:5 --stiffness 15000:35000:40 --angle 20:30:40 \\
        --speed 1.0:1.6:7 --out atlas
    rollerwalk atlas ... --out atlas --scheduler tcp://host:8786

An axis is one value, a comma list, or ``start:stop:count`` (inclusive, evenly spaced).  Rows
are streamed as they are solved and each plane's file is written when it is complete; re-run
the same command to resume (every gait once).  Read it with ``rollerwalk.atlas.open(DIR)``.
Exit status: 0 done, 2 bad input, 130 / 143 stopped by SIGINT / SIGTERM (finished rows kept).
"""

from __future__ import annotations

import argparse
import os
from pathlib import Path

from ..model.parameters import ParameterError
from ..solve.atlas import run
from ..solve.atlas_reader import open_atlas
from ..solve.json_output import strict_json
from .common import Parser, exit_cli
from .sweep import add_axes, add_model_and_work, run_grid


def build_parser(prog: str = "rollerwalk atlas"):
    parser = Parser(
        prog=prog, description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    add_axes(parser)
    add_model_and_work(parser)
    add = parser.add_argument
    add("--out", required=True, help="the atlas folder (created if missing; resumable)")
    add("--json", action="store_true", help="print a summary as one JSON object when done")
    return parser


def writable_folder(text: str, option: str) -> Path:
    """``text`` as a folder to write in: not empty, not a file, its parent there and
    writable; a ParameterError naming ``option`` otherwise."""
    if not text.strip():
        raise ParameterError(f"{option}: empty path (give a folder, e.g. atlas)")
    path = Path(text)
    if path.exists() and not path.is_dir():
        raise ParameterError(f"{option} {path}: is a file (give a folder)")
    folder = path if path.exists() else path.parent
    if not folder.is_dir():
        raise ParameterError(f"{option} {path}: the folder {folder} does not exist")
    if not os.access(folder, os.W_OK):
        raise ParameterError(f"{option} {path}: not writable")
    return path


def summary(out: Path) -> dict:
    """The --json summary of a finished atlas: where, its size, how many limit cycles."""
    atlas = open_atlas(out)
    table = atlas.select(columns=["converged", "stable"])
    return dict(
        out=str(out),
        gaits=len(table),
        planes=len(atlas.planes),
        plane_axes=["stiffness", "angle"],
        axes={axis: len(values) for axis, values in atlas.axes.items()},
        limit_cycles=int(table["converged"].sum()),
        stable=int(table["stable"].fillna(False).astype(bool).sum()),
    )


def main(argv=None, prog: str = "rollerwalk atlas") -> int:
    parser = build_parser(prog)
    args = parser.parse_args(argv)
    status = run_grid(parser, args, run, lambda path: writable_folder(path, "--out"))
    if status == 0 and args.json:
        print(strict_json(summary(Path(args.out))))
    return status


if __name__ == "__main__":
    exit_cli(main())
