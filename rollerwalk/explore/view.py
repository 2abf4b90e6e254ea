"""What the explorer shows, computed without any web library (so it is tested on its own).

:func:`gait_view` solves one gait from the page's inputs and returns plain data: the key
numbers (the same values as ``shoot --json``), one stance's ground reactions and COP, the energy
split over a half cycle, the Floquet multipliers, and the frames of a stick-figure animation of
one stride.  :func:`stability_map` is the (K, Theta) existence / stability map at the page's R
and speed.  Units: SI, forces in body weights, angles in degrees.
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass, field
from typing import NamedTuple

import numpy as np

from ..model.declarations import INPUTS as DECLARED
from ..model.declarations import Declaration
from ..model.parameters import ModelParameters, ParameterError, check_speed


class Field(NamedTuple):
    """One input of the page: its declaration (label, unit, default and the model's domain:
    rollerwalk.model.declarations), its slider range and step, and the bounds the page accepts:
    the explorer's own range inside that domain (a person-sized walker, for whom a solve takes
    well under a second)."""

    declared: Declaration
    start: float
    end: float
    step: float
    low: float
    high: float

    @property
    def label(self) -> str:
        return self.declared.title

    @property
    def unit(self) -> str:
        return self.declared.unit

    @property
    def default(self) -> float:
        return self.declared.default


#: The page's inputs, by name (the URL's keys and ModelParameters' fields, and speed): slider
#: (start, end, step) and accepted [low, high].
INPUTS = {
    name: Field(DECLARED[name], *ranges)
    for name, ranges in (
        ("radius", (0.0, 0.45, 0.01, 0.0, 1.0)),
        ("stiffness", (8000.0, 60000.0, 250.0, 1000.0, 500000.0)),
        ("angle", (10.0, 40.0, 0.05, 1.0, 70.0)),
        ("speed", (0.5, 6.0, 0.01, 0.1, 12.0)),
        ("mass", (20.0, 150.0, 0.5, 10.0, 300.0)),
        ("height", (0.5, 2.0, 0.01, 0.2, 3.0)),
        ("retraction", (0.0, 6.0, 0.05, 0.0, 20.0)),
    )
}
#: Key numbers shown in the page's table: name -> (label, unit); values from Gait.to_dict().
NUMBERS = {
    "step_length": ("step length", "m"),
    "cadence": ("cadence", "steps/s"),
    "half_period": ("half period", "s"),
    "double_support_time": ("double-support time", "s"),
    "flight_time": ("flight time", "s"),
    "stance_time": ("stance time", "s"),
    "duty_factor": ("duty factor", ""),
    "peak_fy_bw": ("peak Fy", "BW"),
    "peak_fx_bw": ("peak Fx (propulsive)", "BW"),
    "min_fx_bw": ("min Fx (braking)", "BW"),
    "total_energy": ("total energy", "J"),
    "cop_excursion": ("COP excursion", "m"),
}
#: Stick-figure frames per half cycle.
FRAMES_PER_HALF = 30
#: The (K, Theta) map: (start, stop, count) of K (N/m) and Theta (deg).
MAP_STIFFNESS = (10000.0, 40000.0, 31)
MAP_ANGLES = (12.0, 34.0, 23)


def parse_number(name: str, text) -> float:
    """The number typed in (or in the URL) for input ``name``: a decimal point, never a comma
    ("1,5" is refused, not read as 15); ParameterError names the field."""
    if isinstance(text, (int, float)) and not isinstance(text, bool):
        return float(text)
    label = INPUTS[name].label if name in INPUTS else name
    shown = str(text).strip()
    if "," in shown:
        raise ParameterError(f"{label}: write {shown!r} with a decimal point, not a comma")
    try:
        return float(shown)
    except ValueError:
        raise ParameterError(f"{label} must be a number, got {shown!r}") from None


def check_inputs(values: dict, gait: str = "walk") -> tuple[ModelParameters, float]:
    """(ModelParameters, speed) from the page's values (numbers or their text); ParameterError
    names the first field outside its bounds (INPUTS) or otherwise wrong."""
    unknown = set(values) - set(INPUTS)
    if unknown:
        raise ParameterError(f"unknown inputs: {', '.join(sorted(unknown))}")
    if gait not in ("walk", "run"):
        raise ParameterError(f"gait must be walk or run, got {gait!r}")
    merged = {name: spec.default for name, spec in INPUTS.items()}
    for name, text in values.items():
        value, spec = parse_number(name, text), INPUTS[name]
        if not spec.low <= value <= spec.high:  # NaN fails too
            raise ParameterError(
                f"{spec.label} must be in [{spec.low:g}, {spec.high:g}] {spec.unit}, got {value:g}"
            )
        merged[name] = value
    speed = check_speed(merged.pop("speed"))
    return ModelParameters(**merged), speed


@dataclass
class GaitView:
    """Everything the page draws for one gait (``converged`` False: ``reason`` says why)."""

    converged: bool
    reason: str
    result: dict  # Gait.to_dict(): the same content as shoot --json
    numbers: dict = field(default_factory=dict)
    stance: dict = field(default_factory=dict)  # percent, fx, fy (BW), cop (m)
    energy: dict = field(default_factory=dict)  # t (s), kinetic, spring, gravitational, total (J)
    multipliers: np.ndarray = field(default_factory=lambda: np.empty(0, complex))
    frames: dict = field(default_factory=dict)  # see _stick_frames
    gait: object = None  # the solved rollerwalk Gait
    seconds: float = 0.0  # wall time of the solve (s): what a map at these inputs may cost


def gait_view(values: dict, gait: str = "walk") -> GaitView:
    """Solve the gait of the page's ``values`` (INPUTS names) and kind; never raises for a
    missing limit cycle (ParameterError for invalid values)."""
    from ..solve.periodic import solve

    params, speed = check_inputs(values, gait)
    start = time.perf_counter()
    solved = solve(params, speed, gait=gait)
    seconds = time.perf_counter() - start
    result = solved.to_dict()
    if not solved.converged:
        return GaitView(False, solved.failure_message, result, gait=solved, seconds=seconds)
    data = solved.half.trajectory.to_dataframe()
    stance = solved.stance()
    bw = params.body_weight
    return GaitView(
        True,
        "",
        result,
        numbers={name: result[name] for name in NUMBERS},
        stance=dict(
            percent=stance["percent"], fx=stance["fx"] / bw, fy=stance["fy"] / bw, cop=stance["cop"]
        ),
        energy=dict(
            t=data["t"].to_numpy(),
            kinetic=data["kinetic_energy"].to_numpy(),
            spring=data["spring_energy"].to_numpy(),
            gravitational=data["gravitational_energy"].to_numpy(),
            total=data["total_energy"].to_numpy(),
        ),
        multipliers=solved.multipliers,
        frames=_stick_frames(solved),
        gait=solved,
        seconds=seconds,
    )


def _stick_frames(gait) -> dict:
    """Stick-figure frames of one stride (two half cycles, the second mirrored: limbs swapped,
    shifted one step): per frame the mass (x, y) and each limb's roller centre (x, y), m
    (Trajectory.roller_centres)."""
    trajectory = gait.half.trajectory
    rows = np.linspace(0, len(trajectory.data) - 1, FRAMES_PER_HALF).round().astype(int)
    x, y = trajectory["x"][rows], trajectory["y"][rows]
    centres = [trajectory.roller_centres(limb, rows).T for limb in (1, 2)]
    step = gait.step_length
    return dict(
        x=np.concatenate([x, x + step]),
        y=np.concatenate([y, y]),
        limb1_x=np.concatenate([centres[0][0], centres[1][0] + step]),
        limb1_y=np.concatenate([centres[0][1], centres[1][1]]),
        limb2_x=np.concatenate([centres[1][0], centres[0][0] + step]),
        limb2_y=np.concatenate([centres[1][1], centres[0][1]]),
        radius=gait.params.radius,
    )


def stability_map(values: dict, gait: str = "walk", progress=None) -> dict:
    """Existence and stability over (K, Theta) at the other values: K (N/m), Theta (deg) axes
    and the largest non-trivial multiplier modulus (NaN: no limit cycle), shape (Theta, K).
    ``progress(done, total)`` is called after each continuation line."""
    from ..solve.sweep import Grid, solve_line

    params, speed = check_inputs(values, gait)
    stiffness = tuple(np.linspace(*MAP_STIFFNESS))
    angles = tuple(np.linspace(*MAP_ANGLES))
    grid = Grid(
        (params.radius,),
        stiffness,
        angles,
        (speed,),
        retraction=(params.retraction,),
        mass=params.mass,
        height=params.height,
        gravity=params.gravity,
        gait=gait,
    )
    largest = np.full(grid.size, math.nan)
    lines = grid.lines()
    for done, line in enumerate(lines, start=1):
        for row in solve_line(grid, line):
            if row["converged"]:
                largest[row["index"]] = row["max_nontrivial_multiplier"]
        if progress is not None:
            progress(done, len(lines))
    # grid order: radius, stiffness, angle, speed, retraction (last fastest) -> (K, Theta)
    largest = largest.reshape(len(stiffness), len(angles)).T
    return dict(stiffness=np.array(stiffness), angle=np.array(angles), largest=largest)


def describe_stability(multipliers) -> str:
    """One line: the verdict and the largest non-trivial multiplier modulus."""
    if len(multipliers) < 2:
        return "no multipliers"
    from ..solve.stability import is_stable

    multipliers = np.asarray(multipliers)
    largest = float(np.abs(multipliers[1:]).max())
    verdict = "stable" if is_stable(multipliers) else "unstable"
    return f"{verdict}: largest non-trivial |multiplier| = {largest:.3f}"
