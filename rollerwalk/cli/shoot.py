"""Solve a periodic roller-foot gait from the command line.

    python -m rollerwalk.shoot --radius 0.3 --stiffness 22000 --angle 25.25 --speed 1.35
    python -m rollerwalk.shoot --gait run --radius 0 --stiffness 20000 --angle 22 --speed 5

Exit status: 0 gait found, 1 no limit cycle (the reason is printed), 2 bad input (one line,
before any work: e.g. a speed beyond a Froude number of 100, an output path that is a folder,
empty, of an unknown type or not writable), 130 interrupted, 141 stdout closed.
"""

from __future__ import annotations

import argparse
import sys

from ..model import paper
from ..model.declarations import INPUTS, PARAMETERS
from ..model.parameters import ModelParameters, ParameterError, check_rtol, check_speed
from ..solve.json_output import strict_json
from .common import (
    EXIT_NO_GAIT,
    EXIT_OK,
    EXIT_USAGE,
    FIGURE_FORMATS,
    Parser,
    number,
    writable_output,
)

PAPER_PREFERRED = dict(paper.PREFERRED_PARAMETERS, speed=paper.PREFERRED_SPEED)  # Table 1, 100 %
#: The gait options, in the order shown, each with what its help adds to the declaration's
#: title, unit and domain (rollerwalk.model.declarations).
GAIT_OPTIONS = {
    "radius": "",
    "stiffness": "",
    "angle": "",
    "speed": "",
    "mass": "",
    "height": "upright, unstretched",
    "gravity": "",
    "retraction": "swing-leg retraction: 0 is the paper's fixed swing leg",
    "damping": "axial damper force -b (L0 - L) dL/dt on each stance limb (the damped, actuated "
    "leg; 0: the paper's passive leg)",
    "hip_torque": "constant on each stance limb, + forward",
    "push_off": "the trailing limb's rest length is L0 + dL in double support",
}


def build_parser(prog: str = "python -m rollerwalk.shoot") -> argparse.ArgumentParser:
    parser = Parser(
        prog=prog, description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    add_gait_options(parser)
    add = parser.add_argument
    add("--json", action="store_true", help="print one JSON object instead of a table")
    add("--csv", metavar="PATH", help="write the half-cycle trajectory as CSV")
    add("--plot", metavar="PATH", help="write a GRF / COP / energy figure (PNG, PDF, SVG)")
    return parser


def add_gait_options(parser: argparse.ArgumentParser) -> None:
    """The options that name one gait (the model's parameters, the speed, the gait kind, the
    actuator solved, the integrator's tolerance): Table 1's preferred gait by default."""
    defaults = {**{name: declared.default for name, declared in INPUTS.items()}, **PAPER_PREFERRED}
    add = parser.add_argument
    for name, note in GAIT_OPTIONS.items():
        declared = INPUTS[name]
        add(
            f"--{name.replace('_', '-')}",
            type=number,
            default=defaults[name],
            help=declared.help + (f": {note}" if note else ""),
        )
    add(
        "--solve-for",
        choices=("hip-torque", "push-off"),
        help="the actuator solved for the speed (needed with --damping, --hip-torque or "
        "--push-off: energy is then not conserved)",
    )
    add(
        "--gait",
        choices=("walk", "run", "any"),
        default="walk",
        help="gait kind: walk (double support, the paper's), run (flight), any (the walk if "
        "one exists, else the run)",
    )
    add("--rtol", type=number, default=1e-10, help="integrator relative tolerance")


def gait_params(args) -> ModelParameters:
    """The ModelParameters of parsed :func:`add_gait_options`, with its ``--speed`` and
    ``--rtol`` checked (a ParameterError for a value outside the model's domain)."""
    params = ModelParameters(**{name: getattr(args, name) for name in PARAMETERS})
    check_speed(args.speed, params)
    check_rtol(args.rtol)
    return params


def format_table(result: dict) -> str:
    """Readable plain-text summary of :meth:`Gait.to_dict`."""
    prm = result["parameters"]
    lines = [
        f"roller-foot spring-mass model: R = {prm['radius']} m, K = {prm['stiffness']:g} N/m, "
        f"Theta = {prm['angle']} deg, M = {prm['mass']} kg, H = {prm['height']} m"
        + (f", retraction {prm['retraction']:g} rad/s" if prm["retraction"] else "")
        + (f", damping {prm['damping']:g} N s/m^2" if prm["damping"] else ""),
        f"gait {result['gait']}, requested speed {result['speed_requested']} m/s",
    ]
    if not result["converged"]:
        lines.append(f"no limit cycle: {result['failure_message']}")
        return "\n".join(lines)
    init = result["initial_state"]
    rows = [
        ("initial L1(0)", init["L"], "m"),
        ("initial theta1_dot(0)", init["theta_dot"], "rad/s"),
    ]
    solved = result["solved_for"]
    if solved is not None:
        unit = "N m" if solved == "hip_torque" else "m"
        rows += [
            ("initial L1_dot(0)", init["L_dot"], "m/s"),
            (f"solved {solved.replace('_', ' ')}", prm[solved], unit),
        ]
    rows += [
        ("step length", result["step_length"], "m"),
        ("cadence", result["cadence"], "steps/s"),
        ("half period t_f", result["half_period"], "s"),
        ("mean speed", result["speed"], "m/s"),
        ("double-support time", result["double_support_time"], "s"),
        ("flight time", result["flight_time"], "s"),
        ("contact (stance) time", result["stance_time"], "s"),
        ("duty factor", result["duty_factor"], ""),
        ("COP excursion", result["cop_excursion"], "m"),
        ("touchdown angle", result["touchdown_angle"], "deg"),
        ("total energy", result["total_energy"], "J"),
        ("peak Fy", result["peak_fy_bw"], "BW"),
        ("peak Fx (propulsive)", result["peak_fx_bw"], "BW"),
        ("min Fx (braking)", result["min_fx_bw"], "BW"),
        ("shooter residual", result["residual_norm"], ""),
        ("shooter iterations", result["iterations"], ""),
    ]
    width = max(len(r[0]) for r in rows)
    lines += [f"  {name:<{width}}  {value:>12.6g} {unit}" for name, value, unit in rows]
    multipliers = ", ".join(f"{re:+.4f}{im:+.4f}j" for re, im in result["floquet_multipliers"])
    note = "(first: trivial, energy)" if solved is None else "(no trivial one: not conservative)"
    lines.append(f"  {'Floquet multipliers':<{width}}  {multipliers}  {note}")
    lines.append(f"  {'stable':<{width}}  {'yes' if result['stable'] else 'no'}")
    return "\n".join(lines)


def main(argv=None, prog: str = "python -m rollerwalk.shoot") -> int:
    parser = build_parser(prog)
    args = parser.parse_args(argv)
    try:  # every argument, before any work or write
        params = gait_params(args)
        csv = None if args.csv is None else writable_output(args.csv, (".csv",), "--csv")
        plot = None if args.plot is None else writable_output(args.plot, FIGURE_FORMATS, "--plot")
        from ..solve.periodic import solve

        gait = solve(params, args.speed, rtol=args.rtol, gait=args.gait, solve_for=args.solve_for)
    except ParameterError as error:
        parser.error(str(error))
    result = gait.to_dict()
    if args.json:
        print(strict_json(result))
    else:
        print(format_table(result))
    if not gait.converged:
        if not args.json:
            print(f"error: no limit cycle: {gait.failure_message}", file=sys.stderr)
        return EXIT_NO_GAIT
    try:
        if csv:
            gait.half.trajectory.to_csv(csv)
        if plot:
            from ..report.plotting import gait_figure

            gait_figure(gait).savefig(plot, dpi=120, format=plot.suffix[1:].lower())
    except OSError as error:
        print(f"{parser.prog}: error: cannot write output: {error}", file=sys.stderr)
        return EXIT_USAGE
    return EXIT_OK


if __name__ == "__main__":
    from .process import run_command

    run_command(main, "python -m rollerwalk.shoot")
