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

from ..model.parameters import ModelParameters, ParameterError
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


def add_axes(parser) -> None:
    """The grid's axes R, K, Theta, omega, v: what ``sweep`` and ``atlas`` both take."""
    add = parser.add_argument
    add("--radius", type=parse_axis, default=(0.3,), help="roller radius R (m)")
    add("--stiffness", type=parse_axis, default=(22000.0,), help="limb stiffness K (N/m)")
    add("--angle", type=parse_axis, default=(25.25,), help="impact angle Theta (degrees)")
    add(
        "--retraction",
        type=parse_axis,
        default=(0.0,),
        help="swing-leg retraction rate omega (rad/s, >= 0)",
    )
    add("--speed", type=parse_axis, default=(1.35,), help="mean speed v (m/s)")


def add_model_and_work(parser) -> None:
    """The model's other parameters, the gait kind and tolerance, and where the work runs."""
    defaults = ModelParameters()
    add = parser.add_argument
    add("--mass", type=float, default=defaults.mass)
    add("--height", type=float, default=defaults.height)
    add("--gravity", type=float, default=defaults.gravity)
    add(
        "--gait",
        choices=("walk", "run", "any"),
        default="walk",
        help="gait kind to map: walk (the paper's), run (flight), any (either, per point)",
    )
    add("--rtol", type=float, default=1e-10)
    add("--workers", type=int, default=None, help="processes (default: all cores)")
    add("--scheduler", default=None, help="Dask scheduler address, e.g. tcp://host:8786")
    add("--no-progress", action="store_true", help="no progress bar")


def grid_of(args, **variant) -> Grid:
    """The Grid of parsed ``args`` (of :func:`add_axes` and :func:`add_model_and_work`), with
    the damped, actuated leg's ``variant`` options; the workers checked too."""
    if args.workers is not None and args.workers < 1:
        raise ParameterError("--workers must be >= 1")
    return Grid(
        args.radius,
        args.stiffness,
        args.angle,
        args.speed,
        retraction=args.retraction,
        mass=args.mass,
        height=args.height,
        gravity=args.gravity,
        rtol=args.rtol,
        gait=args.gait,
        **variant,
    )


def build_parser(prog: str = "python -m rollerwalk.sweep"):
    parser = Parser(
        prog=prog, description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    add_axes(parser)
    add = parser.add_argument
    add(
        "--damping",
        type=parse_axis,
        default=(0.0,),
        help="leg damping b (N s/m^2, >= 0; needs --solve-for): the damped, actuated leg",
    )
    add("--hip-torque", type=parse_axis, default=(0.0,), help="hip torque tau (N m, + forward)")
    add("--push-off", type=parse_axis, default=(0.0,), help="push-off dL (m)")
    add(
        "--solve-for",
        choices=("hip-torque", "push-off"),
        help="the actuator solved for the speed at every point (the damped, actuated leg)",
    )
    add_model_and_work(parser)
    add("--out", required=True, help="result table: .csv (streamed, resumable) or .parquet")
    return parser


def run_grid(parser, args, work, output, **variant) -> int:
    """Build the grid of ``args`` (with ``variant``), check ``output(args.out)`` and run
    ``work`` (a sweep's or an atlas's ``run``) on it: 0 when done, the status of a stop by a
    signal (its one line printed), bad input one line with exit 2 (``parser.error``)."""
    try:
        grid = grid_of(args, **variant)
        work(
            grid,
            output(args.out),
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


def main(argv=None, prog: str = "python -m rollerwalk.sweep") -> int:
    parser = build_parser(prog)
    args = parser.parse_args(argv)
    return run_grid(
        parser,
        args,
        run,
        lambda path: writable_output(path, (".csv", ".parquet"), "--out"),
        damping=args.damping,
        hip_torque=args.hip_torque,
        push_off=args.push_off,
        solve_for=args.solve_for,
    )


if __name__ == "__main__":
    exit_cli(main())
