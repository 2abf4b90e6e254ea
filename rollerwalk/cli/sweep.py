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
#: declaration's title, unit and domain (rollerwalk.model.declarations): the grid's, then the
#: damped, actuated leg's.
AXES = {"radius": "", "stiffness": "", "angle": "", "retraction": "", "speed": ""}
VARIANT_AXES = {
    "damping": "needs --solve-for: the damped, actuated leg",
    "hip_torque": "",
    "push_off": "",
}


def _add_axis_options(parser, axes: dict) -> None:
    for name, note in axes.items():
        parser.add_argument(
            f"--{name.replace('_', '-')}",
            type=parse_axis,
            default=(INPUTS[name].default,),
            help=INPUTS[name].help + (f": {note}" if note else ""),
        )


def add_axes(parser) -> None:
    """The grid's axes R, K, Theta, omega, v: what ``sweep`` and ``atlas`` both take."""
    _add_axis_options(parser, AXES)


def add_model_and_work(parser) -> None:
    """The model's other parameters, the gait kind and tolerance, and where the work runs."""
    add = parser.add_argument
    for name in ("mass", "height", "gravity"):
        add(f"--{name}", type=float, default=INPUTS[name].default, help=INPUTS[name].help)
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
    from ..solve.integration import current as current_integrator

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
        integrator=args.integrator or current_integrator(),
        **variant,
    )


def build_parser(prog: str = "python -m rollerwalk.sweep"):
    parser = Parser(
        prog=prog, description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    add_axes(parser)
    _add_axis_options(parser, VARIANT_AXES)
    add = parser.add_argument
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
