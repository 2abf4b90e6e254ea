"""Fit the model to measured walking from the command line.

    python -m rollerwalk.fit data/gaitalytics-SI02/treadmill_events.c3d --mass 55.3 --speed 1.08
    python -m rollerwalk.fit trials/ --out results.csv      # every trial of a folder (or GLOB)

Exit status: 0 fitted (a batch: finished, each trial's status in its row), 1 no fit, 2 bad
input, 130 / 143 a batch stopped by Ctrl-C / SIGTERM (run the same command to resume).
"""

from __future__ import annotations

import argparse
import math
import signal
import sys
from pathlib import Path

from ..data.batch import TRIAL_TIME_LIMIT_S
from ..data.fit import (
    GRID_POINTS,
    VARIANTS,
    FitError,
    FitInterrupted,
    fit,
    format_report,
)
from ..data.frames import FrameError, parse_direction
from ..data.inputs import DataError
from ..data.loader import load
from ..data.objective import (
    RADIUS_RANGE_OF_HEIGHT,
    REFINEMENTS,
    RETRACTION_RANGE,
    search_grid,
)
from ..data.subject import DEFAULT_HEIGHT, sized
from ..data.uncertainty import BOOTSTRAP_REPLICATES
from ..model import paper
from ..model.declarations import INPUTS as DECLARED
from ..model.parameters import ModelParameters, ParameterError, check_speed
from ..solve.actuated import SOLVABLE
from ..solve.json_output import strict_json
from .common import FIGURE_FORMATS, Parser, exit_cli, writable_output


def build_parser(prog: str = "python -m rollerwalk.fit") -> argparse.ArgumentParser:
    """The fit command's options (also what the explorer's upload is fitted with)."""
    parser = Parser(
        prog=prog, description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    for options in (_input_options, _model_options, _search_options, _output_options):
        options(parser.add_argument)
    return parser


def _input_options(add) -> None:
    """What is read and where a batch goes: the file or folder, the batch's table, progress
    bars and manifest, and what a file may lack (mass, speed and its SD, direction)."""
    add(
        "file",
        help="C3D with force plates, an OpenSim .mot/.sto, a force table, or a rollerwalk gait "
        "CSV; with --out, a folder or a glob of them",
    )
    add("--out", default=None, help="batch: fit every trial into this CSV table (resumable)")
    add("--no-progress", action="store_true", help="no progress bars (a terminal shows them)")
    add(
        "--trials",
        default=None,
        metavar="CSV",
        help="batch: manifest of per-trial mass, speed, forward and subject fields (default: "
        "trials.csv in the folder)",
    )
    add(
        "--mass",
        type=float,
        default=None,
        help="body mass (kg): needed when the file lacks it; overrides a C3D's own",
    )
    add("--speed", type=float, default=None, help="walking speed (m/s) if the file lacks it")
    add(
        "--speed-sd",
        type=float,
        default=0.0,
        metavar="M_S",
        help="the speed's SD (m/s): added to the 95 %% intervals, with its share of each",
    )
    add(
        "--forward",
        default=None,
        metavar="±AXIS",
        help="walking direction in a C3D or OpenSim file's lab frame (+x, -y, ...; default: "
        "read from the forces)",
    )


def _model_options(add) -> None:
    """The model fitted: the roller, the free parameters, the height and the variant."""
    radius, retraction = DECLARED["radius"], DECLARED["retraction"]
    add(
        "--radius",
        type=float,
        default=paper.RADIUS,
        help=f"{radius.help}: fixed unless --fit-radius (default: Table 1's {paper.RADIUS:g})",
    )
    low, high = RADIUS_RANGE_OF_HEIGHT
    add("--fit-radius", action="store_true", help=f"fit R in {low:g}-{high:g} H too")
    low, high = RETRACTION_RANGE
    add(
        "--fit-retraction",
        action="store_true",
        help=f"fit the {retraction.title} in {low:g}-{high:g} {retraction.unit} too",
    )
    add(
        "--height",
        type=float,
        default=None,
        help="model height H (m): the leg length, hip to floor (default: the leg length the "
        "file states, else 1 m; in a batch a manifest's height comes first)",
    )
    add(
        "--variant",
        choices=[v for v in VARIANTS if v],
        default=None,
        help="fit the damped, actuated leg too: its leg damping b free, the --solve-for actuator "
        "solved for the speed, compared with the paper's model on the same data",
    )
    add(
        "--solve-for",
        choices=sorted(SOLVABLE),
        default=None,
        help="with --variant: the actuator solved for the speed (default hip-torque)",
    )


def _search_options(add) -> None:
    """How the fit searches and how its 95 % intervals are found, on how many processes."""
    add("--grid", type=int, default=GRID_POINTS, help="grid points per axis of the search")
    add(
        "--refinement",
        choices=REFINEMENTS,
        default=REFINEMENTS[0],
        help="how the best grid gait is refined: Gauss-Newton on the exact gradient (default) "
        "or Nelder-Mead (the first version's, for comparison; use with --grid 25)",
    )
    add(
        "--bootstrap",
        type=int,
        default=BOOTSTRAP_REPLICATES,
        metavar="N",
        help="bootstrap replicates for the 95 %% intervals where the data have >= 3 stances "
        "(else the profile of the objective)",
    )
    add(
        "--workers",
        type=int,
        default=None,
        help="processes (default: all cores): the grid's, or in a batch one trial each",
    )
    add(
        "--trial-time-limit",
        type=float,
        default=None,
        metavar="S",
        help="batch: wall-time seconds one trial may take (default "
        f"{TRIAL_TIME_LIMIT_S:g}); past it the trial's row says so and the batch goes on",
    )


def _output_options(add) -> None:
    """What is written besides the table: the intervals or not, the figure, the data, JSON."""
    add("--no-intervals", action="store_true", help="skip the 95 %% intervals (faster)")
    add("--plot", default=None, help="figure path (default: <file>_fit.png here)")
    add("--export-csv", default=None, help="also write the averaged data in rollerwalk CSV form")
    add("--json", action="store_true", help="print the fit as JSON")


def main(argv=None, prog: str = "python -m rollerwalk.fit") -> int:
    parser = build_parser(prog)
    args = parser.parse_args(argv)
    try:
        check_options(args)
    except ParameterError as error:
        parser.error(str(error))
    if args.out is not None:
        return _batch(args, parser)
    try:
        plot = Path(args.plot) if args.plot else Path(f"{Path(args.file).stem}_fit.png")
        writable_output(plot, FIGURE_FORMATS, "--plot")
        if args.export_csv:
            writable_output(Path(args.export_csv), (".csv",), "--export-csv")
        data = load(args.file, args.mass, args.speed, args.forward)
        if args.export_csv:
            data.to_csv(args.export_csv)
        data, height = sized(data, args.height, args.radius, args.fit_radius)
        result = fit(
            data,
            **{**_fit_options(args), "height": height},
            progress=not args.no_progress and sys.stderr.isatty(),  # bars only in a terminal
        )
    except (DataError, ParameterError, OSError) as error:
        parser.error(str(error))
    except FitError as error:
        print(f"{parser.prog}: no fit: {error}", file=sys.stderr)
        for note in data.notes:
            print(f"  input: {note}", file=sys.stderr)
        return 1
    except (FitInterrupted, KeyboardInterrupt) as error:  # Ctrl-C in the grid, or after it
        stop = error if isinstance(error, FitInterrupted) else FitInterrupted(signal.SIGINT)
        print(f"{parser.prog}: {stop}", file=sys.stderr)
        return stop.exit_status
    from ..report.fit_figure import fit_figure  # matplotlib: only when a figure is drawn

    try:
        fit_figure(result).savefig(plot, dpi=110)
    except OSError as error:  # checked before the fit; the disk can still fill meanwhile
        print(
            f"{parser.prog}: error: cannot write {plot}: {error.strerror}; the fit:",
            file=sys.stderr,
        )
    print(fit_json(result) if args.json else format_report(result))
    if not args.json:
        for note in data.notes:
            print(f"  input: {note}")
        print(f"  figure: {plot}")
    return 0


def fit_json(result) -> str:
    """What ``--json`` prints of one fit: the result and its loader's notes (strict JSON)."""
    return strict_json({**result.to_dict(), "input_notes": list(result.data.notes)})


#: The speed (m/s) at which the fit's grid is checked when the files give theirs.
NOMINAL_SPEED = 1.0
#: Options that apply to one trial only, or to a batch only.
SINGLE_ONLY = ("json", "export_csv")
BATCH_ONLY = ("trials", "trial_time_limit")


def check_options(args) -> None:
    """Refuse, in one line, an option value a fit cannot use: the one check of single-trial
    and batch mode, run before any file is read or written (a batch would otherwise fit every
    trial with it, or write a failed row per trial)."""
    for name, value in vars(args).items():
        if isinstance(value, str) and not value.strip():
            shown = "the FILE argument" if name == "file" else f"--{name.replace('_', '-')}"
            raise ParameterError(f"{shown} is empty")
    mode, wrong = ("a batch (--out)", SINGLE_ONLY) if args.out else ("one trial", BATCH_ONLY)
    for name in wrong:
        if getattr(args, name) not in (None, False):
            raise ParameterError(f"--{name.replace('_', '-')} does not apply to {mode}")
    for name in ("mass", "speed"):
        value, declared = getattr(args, name), DECLARED[name]
        if value is not None and not (math.isfinite(value) and declared.contains(value)):
            raise ParameterError(f"--{name} must be {declared.domain} and finite, got {value}")
    if not 0 <= args.speed_sd < math.inf:
        raise ParameterError(f"--speed-sd must be a number >= 0 m/s, got {args.speed_sd}")
    if args.solve_for is not None and args.variant is None:
        raise ParameterError("--solve-for needs --variant damped_actuated")
    if args.trial_time_limit is not None and not 0 < args.trial_time_limit < math.inf:
        raise ParameterError(
            f"--trial-time-limit must be > 0 s and finite, got {args.trial_time_limit}"
        )
    if args.grid < 3:
        raise ParameterError(f"--grid must be >= 3, got {args.grid}")
    if args.workers is not None and args.workers < 1:
        raise ParameterError(f"--workers must be >= 1, got {args.workers}")
    if args.bootstrap < 20:
        raise ParameterError(f"--bootstrap must be >= 20 replicates, got {args.bootstrap}")
    if args.forward is not None:
        try:
            parse_direction(args.forward)
        except FrameError as error:
            raise ParameterError(f"--forward: {error}") from None
    height = DEFAULT_HEIGHT if args.height is None else args.height  # a file's H comes later
    if args.speed is not None and 0 < height < math.inf:
        try:  # the Froude bound at the model's H (the grid's own check would name the grid)
            check_speed(args.speed, ModelParameters(radius=0.0, height=height))
        except ParameterError as error:
            if str(error).startswith("speed"):
                raise ParameterError(f"--{error}") from None
    try:  # the fit's own grid for the given (or a default) subject: sizes, R, H and the box
        search_grid(
            args.mass,
            args.speed or NOMINAL_SPEED,
            radius=args.radius,
            fit_radius=args.fit_radius,
            fit_retraction=args.fit_retraction,
            height=height,
            grid_points=args.grid,
        )
    except ParameterError as error:
        raise ParameterError(f"--radius/--height/--grid: {error}") from None


def _fit_options(args) -> dict:
    """The options of :func:`rollerwalk.data.fit.fit` the command line sets (in a batch,
    ``workers`` counts trials at a time; ``height`` None: the file's leg length or 1 m)."""
    return dict(
        radius=args.radius,
        fit_radius=args.fit_radius,
        fit_retraction=args.fit_retraction,
        height=args.height,
        grid_points=args.grid,
        method=args.refinement,
        intervals=not args.no_intervals,
        bootstrap=args.bootstrap,
        workers=args.workers,
        speed_sd=args.speed_sd,
        # only when asked: a batch records every option, and older tables have none of these
        **(
            dict(variant=args.variant, solve_for=args.solve_for or "hip-torque")
            if args.variant
            else {}
        ),
    )


def _batch(args, parser) -> int:
    """Every trial of a folder or glob into one table, with a summary figure."""
    from ..data.batch import STATUSES, BatchError, BatchInterrupted, run_batch
    from ..report.batch_summary import summary_figure  # matplotlib: only for a batch

    out = Path(args.out)
    figure = Path(args.plot) if args.plot else out.with_name(out.stem + "_summary.png")
    try:
        writable_output(out, (".csv",), "--out")
        writable_output(figure, FIGURE_FORMATS, "--plot")
        written, skipped = run_batch(
            args.file,
            out,
            manifest=args.trials,
            mass=args.mass,
            speed=args.speed,
            forward=args.forward,
            progress=not args.no_progress,
            trial_time_limit=args.trial_time_limit or TRIAL_TIME_LIMIT_S,
            **_fit_options(args),
        )
    except (BatchError, ParameterError, OSError) as error:
        parser.error(str(error))
    except BatchInterrupted as stop:
        print(f"{parser.prog}: {stop}", file=sys.stderr)
        return stop.exit_status
    summary_figure(out, figure)
    import pandas as pd

    counts = pd.read_csv(out)["status"].value_counts()
    print(
        f"{written} trials fitted now, {skipped} already in {out}; "
        + ", ".join(f"{counts.get(s, 0)} {s}" for s in STATUSES)
        + f"; summary figure {figure}"
    )
    return 0


if __name__ == "__main__":
    exit_cli(main())
