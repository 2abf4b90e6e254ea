"""Map the gait space from the command line: limit cycles over grids of (R, K, Theta, v).

    python -m rollerwalk.sweep --radius 0.3 --stiffness 15000:35000:60 --angle 20:30:60 \\
        --speed 1.35 --out map.csv
    python -m rollerwalk.sweep --damping 0:10000:11 --solve-for hip-torque --out damped.csv

An axis is one value, a comma list, or ``start:stop:count`` (inclusive, evenly spaced).  Rows
are streamed to the CSV as they are solved; re-run the same command to resume.  Every option
and output is checked before the first byte is written.
Exit status: 0 done, 2 bad input, 130 / 143 stopped by SIGINT / SIGTERM (finished rows kept).
"""

from __future__ import annotations

import argparse
import sys

import numpy as np

from ..model.declarations import INPUTS
from ..model.parameters import ParameterError
from ..solve.sweep import MAX_POINTS, Grid, SweepInterrupted, run
from .common import Parser, exit_cli, writable_output


def parse_axis(text: str) -> tuple[float, ...]:
    """``0.3`` | ``0.1,0.2,0.3`` | ``start:stop:count`` (inclusive linspace)."""
    try:
        if ":" in text:
            start, stop, count = text.split(":")
            count = int(count)
            if count < 1:
                raise ValueError
            if count > MAX_POINTS:
                raise argparse.ArgumentTypeError(
                    f"axis {text!r} has {count:,} values, more than the {MAX_POINTS:,} points one "
                    "sweep takes: split it into chunks (one --out each)"
                )
            return tuple(float(v) for v in np.linspace(float(start), float(stop), count))
        return tuple(float(v) for v in text.split(","))
    except ValueError:
        raise argparse.ArgumentTypeError(
            f"not an axis: {text!r} (use a number, a comma list, or start:stop:count)"
        ) from None


#: The options that take an axis, in the order shown, each with what its help adds to the
#: declaration's title, unit and domain (rollerwalk.model.declarations).
AXES = {
    "radius": "",
    "stiffness": "",
    "angle": "",
    "retraction": "",
    "speed": "",
    "damping": "needs --solve-for: the damped, actuated leg",
    "hip_torque": "",
    "push_off": "",
}


def build_parser(prog: str = "python -m rollerwalk.sweep"):
    parser = Parser(
        prog=prog, description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    add = parser.add_argument
    for name, note in AXES.items():
        add(
            f"--{name.replace('_', '-')}",
            type=parse_axis,
            default=(INPUTS[name].default,),
            help=INPUTS[name].help + (f": {note}" if note else ""),
        )
    add(
        "--solve-for",
        choices=("hip-torque", "push-off"),
        help="the actuator solved for the speed at every point (the damped, actuated leg)",
    )
    for name in ("mass", "height", "gravity"):
        add(f"--{name}", type=float, default=INPUTS[name].default, help=INPUTS[name].help)
    add(
        "--gait",
        choices=("walk", "run", "any"),
        default="walk",
        help="gait kind to map: walk (the paper's), run (flight), any (either, per point)",
    )
    add("--rtol", type=float, default=1e-10)
    add("--out", required=True, help="result table: .csv (streamed, resumable) or .parquet")
    add("--workers", type=int, default=None, help="processes (default: all cores)")
    add("--scheduler", default=None, help="Dask scheduler address, e.g. tcp://host:8786")
    add("--no-progress", action="store_true", help="no progress bar")
    return parser


def main(argv=None, prog: str = "python -m rollerwalk.sweep") -> int:
    parser = build_parser(prog)
    args = parser.parse_args(argv)
    try:
        grid = Grid(
            args.radius,
            args.stiffness,
            args.angle,
            args.speed,
            retraction=args.retraction,
            damping=args.damping,
            hip_torque=args.hip_torque,
            push_off=args.push_off,
            solve_for=args.solve_for,
            mass=args.mass,
            height=args.height,
            gravity=args.gravity,
            rtol=args.rtol,
            gait=args.gait,
        )
        if args.workers is not None and args.workers < 1:
            raise ParameterError("--workers must be >= 1")
        run(
            grid,
            writable_output(args.out, (".csv", ".parquet"), "--out"),
            workers=args.workers,
            scheduler=args.scheduler,
            progress=not args.no_progress,
        )
    except SweepInterrupted as stop:
        print(f"{parser.prog}: {stop}", file=sys.stderr)
        return stop.exit_status
    except (ParameterError, OSError) as error:
        parser.error(str(error))
    return 0


if __name__ == "__main__":
    exit_cli(main())
