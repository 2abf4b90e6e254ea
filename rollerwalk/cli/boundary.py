"""Trace a stability boundary (a flip, a multiplier through +1, or a Neimark-Sacker point), or
with ``--kind fold`` where a family ends (``--kind slack_length`` / ``swing_ground``: where a
walk's admissible starts end), as a curve in the plane of two parameters
(docs/continuation.md).

    rollerwalk boundary --gait run --radius 0 --stiffness 20000 --vary speed,angle --json
    rollerwalk boundary --gait run --radius 0 --stiffness 20000 --vary angle,speed --down
    rollerwalk boundary --vary stiffness,speed --range 18000 24000 1.2 1.5 --csv flip.csv

The start is the gait ``rollerwalk shoot`` solves with the same options (for ``--gait run``
without ``--speed`` and ``--angle``: 5 m/s at 22 deg, ``shoot``'s example run); its family is
continued in the first parameter of ``--vary`` both ways (``--up`` or ``--down``: one way)
until a test function changes sign, and each point so found is traced both ways in the plane.
``--range LO1 HI1 LO2 HI2`` bounds both parameters (default: half to twice the start's
value, the angle 0.5-2 x within 1-89 deg).  Printed: each curve (or JSON / CSV), each end's
stop, and the slowest speed among the points that border stable gaits.  Exit status: 0 a
boundary traced, 1 no start gait or no boundary on the branch (the reason is printed), 2 bad
input (one line, before any work), 130 interrupted, 141 stdout closed.
"""

from __future__ import annotations

import argparse
import sys

from ..model.declarations import PARAMETERS
from ..model.parameters import ParameterError
from ..solve.json_output import strict_json
from .branch import VARIABLE
from .common import EXIT_NO_GAIT, EXIT_OK, EXIT_USAGE, Parser, number, writable_output
from .shoot import add_gait_options, gait_params

#: Boundary kinds (solve/boundary.py's KINDS; named here so a refused command loads no numpy):
#: the fold (the family's end in the first parameter), then the stability boundaries.
KINDS = ("fold", "flip", "plus_one", "neimark_sacker", "slack_length", "swing_ground")
#: The start of ``--gait run`` when neither --speed nor --angle is given (shoot's example).
RUN_START = dict(speed=5.0, angle=22.0)


def build_parser(prog: str = "rollerwalk boundary") -> argparse.ArgumentParser:
    parser = Parser(
        prog=prog, description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    add_gait_options(parser)
    parser.set_defaults(speed=None, angle=None)
    add = parser.add_argument
    add("--vary", required=True, type=_pair, help="the two parameters: FIRST,SECOND")
    add(
        "--range",
        nargs=4,
        type=number,
        metavar=("LO1", "HI1", "LO2", "HI2"),
        help="bounds of both parameters (their options' units)",
    )
    add(
        "--kind",
        choices=KINDS,
        action="append",
        help="the boundary sought, repeatable (default: the stability boundaries; fold, and "
        "the walk's start edges slack_length and swing_ground, only when asked)",
    )
    way = parser.add_mutually_exclusive_group()
    way.add_argument("--up", action="store_true", help="continue the first parameter up only")
    way.add_argument("--down", action="store_true", help="... down only (default: both)")
    add("--max-points", type=int, default=200, help="continuation steps at most, each way")
    add("--ds-max", type=number, default=0.05, help="largest arclength step (scaled units)")
    add("--json", action="store_true", help="print one JSON object instead of a table")
    add("--csv", metavar="PATH", help="write the boundary's points as CSV")
    return parser


def _pair(text: str) -> tuple[str, str]:
    names = tuple(text.split(","))
    if len(names) != 2 or names[0] == names[1] or not set(names) <= set(VARIABLE):
        raise argparse.ArgumentTypeError(
            f"need two different parameters FIRST,SECOND of {', '.join(VARIABLE)}, got {text!r}"
        )
    return names


def _start(args) -> None:
    """Fill in --speed and --angle: the run's start, or Table 1's preferred gait."""
    from .shoot import PAPER_PREFERRED

    run = args.gait == "run" and args.speed is None and args.angle is None
    defaults = RUN_START if run else PAPER_PREFERRED
    args.speed = defaults["speed"] if args.speed is None else args.speed
    args.angle = defaults["angle"] if args.angle is None else args.angle


def _bounds(args, params, names):
    """((lo, hi), (lo, hi)) of the two parameters: --range, or half to twice the start."""
    if args.range is not None:
        return (tuple(args.range[:2]), tuple(args.range[2:]))
    bounds = []
    for name in names:
        value = args.speed if name == "speed" else getattr(params, name)
        lo, hi = sorted((value / 2, value * 2)) if value else (-1.0, 1.0)
        if name == "angle":  # 1 deg inside the angle's declared domain
            angle = PARAMETERS["angle"]
            lo, hi = max(lo, angle.low + 1.0), min(hi, angle.high - 1.0)
        bounds.append((lo, hi))
    return tuple(bounds)


def boundary_json(boundary) -> dict:
    """JSON-ready record of a Boundary: its points, both ends' stops, the slowest stable
    point (None without one)."""
    return dict(
        parameters=list(boundary.parameters),
        kind=boundary.kind,
        gait=boundary.branch.kind,
        start=boundary.start,
        stops=list(boundary.stops),
        stop_messages=list(boundary.stop_messages),
        slowest_stable=_slowest_row(boundary),
        points=boundary.to_frame().to_dict(orient="records"),
    )


def _slowest_row(boundary) -> dict | None:
    row = boundary.slowest_stable()
    return None if row is None else boundary.to_frame().iloc[row].to_dict()


def slowest(boundaries) -> dict | None:
    """The slowest point bordering stable gaits over ``boundaries`` (to_frame's row)."""
    rows = [row for row in map(_slowest_row, boundaries) if row is not None]
    return min(rows, key=lambda row: row["speed"]) if rows else None


def format_table(boundary) -> str:
    """One line per point (both parameters, the largest non-trivial modulus, whether it
    borders stable gaits), then both ends' stops."""
    names = (*boundary.parameters, "|mu|max", "borders")
    lines = ["  ".join(f"{n:>14}" for n in names)]
    for values, modulus, borders in zip(
        boundary.values, boundary.largest_modulus, boundary.borders_stable
    ):
        cells = [f"{v:14.9g}" for v in (*values, modulus)]
        lines.append("  ".join([*cells, f"{'stable' if borders else '-':>14}"]))
    lines.append(f"{boundary.kind} boundary, {len(boundary.values)} points")
    for end, stop, message in zip(("first", "last"), boundary.stops, boundary.stop_messages):
        lines.append(f"{end} end: {stop}: {message}")
    return "\n".join(lines)


def slowest_line(names, row: dict | None) -> str:
    """The slowest speed bordering stable gaits, in words."""
    if "speed" not in names:
        return "slowest stable speed: speed is not varied"
    if row is None:
        return "slowest stable speed: no point of a boundary borders stable gaits"
    values = ", ".join(f"{n} = {row[n]:.10g}" for n in names)
    return f"slowest stable speed along the boundary: {values} ({row['kind']})"


def _trace(start, names, bounds, args) -> tuple[list, list[str]]:
    """The boundaries met by the start's branch each way asked (the NoBoundary errors'
    messages where none is met)."""
    from ..solve.boundary import NoBoundary, find_boundary

    found, reasons = [], []
    for direction in (1, -1):
        if (args.up and direction == -1) or (args.down and direction == 1):
            continue
        try:
            boundary = find_boundary(
                start,
                names,
                bounds,
                kinds=tuple(args.kind or KINDS[1:4]),
                direction=direction,
                ds=min(0.01, args.ds_max),
                ds_max=args.ds_max,
                max_points=args.max_points,
                rtol=args.rtol,
            )
        except NoBoundary as error:
            reasons.append(f"{'up' if direction == 1 else 'down'}: {error}")
            continue
        found.append(boundary)
    return found, reasons


def main(argv=None, prog: str = "rollerwalk boundary") -> int:
    parser = build_parser(prog)
    args = parser.parse_args(argv)
    try:  # every argument, before any work or write
        _start(args)
        params = gait_params(args)
        names = tuple(name.replace("-", "_") for name in args.vary)
        bounds = _bounds(args, params, names)
        csv = None if args.csv is None else writable_output(args.csv, (".csv",), "--csv")
        from ..solve.periodic import solve

        start = solve(params, args.speed, rtol=args.rtol, gait=args.gait, solve_for=args.solve_for)
        if not start.converged:
            print(f"{parser.prog}: no start gait: {start.failure_message}", file=sys.stderr)
            return EXIT_NO_GAIT
        boundaries, reasons = _trace(start, names, bounds, args)
    except ParameterError as error:
        parser.error(str(error))
    if not boundaries:
        print(f"{parser.prog}: no boundary found: {'; '.join(reasons)}", file=sys.stderr)
        return EXIT_NO_GAIT
    slowest_row = slowest(boundaries)
    if args.json:
        result = dict(slowest_stable=slowest_row, boundaries=list(map(boundary_json, boundaries)))
        print(strict_json(result))
    else:
        print("\n\n".join(map(format_table, boundaries)))
        print(slowest_line(names, slowest_row))
    try:
        if csv:
            import pandas as pd

            frames = [b.to_frame().assign(curve=k) for k, b in enumerate(boundaries)]
            pd.concat(frames, ignore_index=True).to_csv(csv, index=False)
    except OSError as error:
        print(f"{parser.prog}: error: cannot write output: {error}", file=sys.stderr)
        return EXIT_USAGE
    return EXIT_OK


if __name__ == "__main__":
    from .process import run_command

    run_command(main, "rollerwalk boundary")
