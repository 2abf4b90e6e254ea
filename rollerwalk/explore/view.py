"""What the explorer shows, computed without any web library (so it is tested on its own).

:func:`gait_view` solves one gait from the page's inputs and returns plain data: the key
numbers (the same values as ``shoot --json``), one stance's ground reactions and COP, the energy
split over a half cycle, the Floquet multipliers, and the frames of a stick-figure animation of
one stride.  :func:`stability_map` is the (K, Theta) existence / stability map at the page's R
and speed.  Units: SI, forces in body weights, angles in degrees.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from ..model.parameters import ModelParameters, ParameterError, check_speed

#: The page's inputs: name -> (label, unit, default, slider start, slider end, slider step).
INPUTS = {
    "radius": ("roller radius R", "m", 0.3, 0.0, 0.45, 0.01),
    "stiffness": ("stiffness K", "N/m", 22000.0, 8000.0, 60000.0, 250.0),
    "angle": ("impact angle Theta", "deg", 25.25, 10.0, 40.0, 0.05),
    "speed": ("speed v", "m/s", 1.35, 0.5, 6.0, 0.01),
    "mass": ("mass M", "kg", 80.0, 20.0, 150.0, 0.5),
    "height": ("height H", "m", 1.0, 0.5, 2.0, 0.01),
    "retraction": ("retraction omega", "rad/s", 0.0, 0.0, 6.0, 0.05),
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


def check_inputs(values: dict, gait: str = "walk") -> tuple[ModelParameters, float]:
    """(ModelParameters, speed) from the page's values; ParameterError says what is wrong."""
    unknown = set(values) - set(INPUTS)
    if unknown:
        raise ParameterError(f"unknown inputs: {', '.join(sorted(unknown))}")
    merged = {name: spec[2] for name, spec in INPUTS.items()} | dict(values)
    speed = check_speed(merged.pop("speed"))
    if gait not in ("walk", "run"):
        raise ParameterError(f"gait must be walk or run, got {gait!r}")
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


def gait_view(values: dict, gait: str = "walk") -> GaitView:
    """Solve the gait of the page's ``values`` (INPUTS names) and kind; never raises for a
    missing limit cycle (ParameterError for invalid values)."""
    from ..solve.gait import solve

    params, speed = check_inputs(values, gait)
    solved = solve(params, speed, gait=gait)
    result = solved.to_dict()
    if not solved.converged:
        return GaitView(False, solved.failure_message, result, gait=solved)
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
    )


def _stick_frames(gait) -> dict:
    """Stick-figure frames of one stride (two half cycles, the second mirrored: limbs swapped,
    shifted one step): per frame the mass (x, y) and each limb's roller centre (x, y), m.  A
    roller centre is the mass position less L (sin theta, cos theta) of its limb."""
    data = gait.half.trajectory.data
    frame = gait.half.trajectory.to_dataframe()
    rows = np.linspace(0, len(data) - 1, FRAMES_PER_HALF).round().astype(int)
    x, y = frame["x"].to_numpy()[rows], frame["y"].to_numpy()[rows]
    centres = []
    for limb in ("1", "2"):
        theta, L = frame[f"theta{limb}"].to_numpy()[rows], frame[f"L{limb}"].to_numpy()[rows]
        centres.append((x - L * np.sin(theta), y - L * np.cos(theta)))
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
