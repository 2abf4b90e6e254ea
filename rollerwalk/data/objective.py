"""What a fit minimises: the subject-scaled search box, the grid of model gaits over it, and the
score of a candidate (K, Theta[, R][, omega]) against one set of measured curves.

The score (:func:`cost`) is the mean of the SD-normalised squared differences between the
model's and the measured per-limb Fx and Fy over % stance; a candidate whose gait does not lie
within 1 SD of the measured cadence and step length, or that leaves the box, scores infinity.
The fit (:mod:`rollerwalk.data.fit`) and its intervals (:mod:`rollerwalk.data.uncertainty`)
are built on :class:`Objective`.
"""

from __future__ import annotations

import dataclasses
import math
import signal
import tempfile
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from ..model.declarations import PARAMETERS
from ..model.parameters import ModelParameters, ParameterError
from ..solve.periodic import solve
from ..solve.sensitivity import stance_curves
from ..solve.sweep import Grid, SweepInterrupted, run
from .gait_data import PERCENT, GaitData

#: SD floor (BW) so that near-zero spread at the ends of stance does not dominate the cost.
SD_FLOOR_BW = 0.02
#: Relative SD assumed for cadence or step length when the data cannot give one (< 2 steps).
FALLBACK_RELATIVE_SD = 0.05
#: An SD below this share of its value is taken as zero (identical steps, or steps equal to
#: within the event clock: 6e-7 steps/s in a Schreiber & Moissenet trial), i.e. unmeasured.
ZERO_SD_SHARE = 1e-4
#: The search box in dimensionless form, so that it scales with the subject: stiffness
#: K H / (M g) and radius R / H (8-40 kN/m and 0-0.4 m for M = 80 kg, H = 1 m, g = 9.81:
#: the paper's adult range), impact angle in degrees, retraction rate in rad/s.
STIFFNESS_RANGE_DIMENSIONLESS = (8000.0 / (80.0 * 9.81), 40000.0 / (80.0 * 9.81))
#: R <= 0.4 H is the range the paper studied (R = 0.0-0.4 m at H = 1 m; its 0.3 m is Hansen's
#: roll-over radius of 30 % of leg length), not a physical bound: the model only needs R < H,
#: but as R -> H the spring's slack length L0 = H - R goes to 0 (a leg that is all roller and
#: no spring).  A fit on this edge is flagged; a fixed R outside it is noted (data/subject.py).
RADIUS_RANGE_OF_HEIGHT = (0.0, 0.4)
ANGLE_RANGE = (12.0, 34.0)  # deg
RETRACTION_RANGE = (0.0, 4.0)  # rad/s, with fit_retraction
#: Leg damping b (N s/m^2) of the damped, actuated leg's fit, as b H / (M sqrt(g / H)): 0-25
#: kN s/m^2 for M = 80 kg, H = 1 m (a damping ratio b (L0 - L_min) / (2 sqrt(K M)) up to about
#: 0.6 at the paper's preferred gait, whose peak compression is 7 cm).
DAMPING_RANGE_DIMENSIONLESS = (0.0, 100.0)
#: Grid points per axis: coarse, since the Gauss-Newton refinement converges from any grid
#: gait in or near the band (25 with Nelder-Mead, the first version's; make bench compares).
GRID_POINTS = 9
#: A grid this small is solved in this process: forking workers cost more than its 81 points
#: take (make bench: 0.20 s against 0.14 s for a whole fit on 2 cores).
SERIAL_GRID_SIZE = 200
#: The fit's gaits are solved without trajectory samples: their curves are sampled exactly at
#: the % stance points (model_curves).
FIT_DT_OUT = 0.0
#: The optimiser's unit of each parameter (kN/m, deg, cm, rad/s), in which the refinement's
#: tolerances are set.
UNITS = dict(stiffness=1000.0, angle=1.0, radius=0.01, retraction=1.0, damping=1000.0)
#: How each fitted parameter is shown: symbol, unit (both declared:
#: rollerwalk.model.declarations), number format.
SHOWN = {
    name: (PARAMETERS[name].symbol, PARAMETERS[name].unit, shown)
    for name, shown in (
        ("stiffness", ".0f"),
        ("angle", ".2f"),
        ("radius", ".3f"),
        ("retraction", ".2f"),
        ("damping", ".0f"),
    )
}
#: How a fit refines its best grid gait (rollerwalk.data.refine): exact-gradient Gauss-Newton,
#: or Nelder-Mead (kept for comparison: make bench).
REFINEMENTS = ("gauss-newton", "nelder-mead")
#: Grid tables kept in memory by :func:`grid_search` (fits at one speed share their grid).
GRID_CACHE_SIZE = 8
_grid_cache: dict = {}


class FitError(ValueError):
    """No model gait matches the data (the message says how close the nearest one came)."""


class FitInterrupted(Exception):
    """SIGINT or SIGTERM stopped a fit: nothing of it is kept (its grid is a temporary file)."""

    def __init__(self, signum: int):
        self.signum, self.exit_status = signum, 128 + signum
        super().__init__(f"interrupted by {signal.Signals(signum).name}: no fit")


def model_curves(gait, percent=PERCENT, threshold_bw: float = 0.0) -> tuple[np.ndarray, np.ndarray]:
    """One limb's Fx, Fy (BW) exactly at ``percent`` stance (solve/sensitivity.py): from
    touchdown to lift-off, or with ``threshold_bw`` between the vertical force's crossings of
    that share of body weight, as the data's stances were cut (GaitData.contact_threshold_bw)."""
    bw = gait.params.body_weight
    curves = stance_curves(gait, percent, threshold=threshold_bw * bw)
    return curves.fx / bw, curves.fy / bw


def residual_sds(data: GaitData) -> np.ndarray:
    """What each residual is divided by: the SD (BW) of Fx then Fy over % stance, floored at
    SD_FLOOR_BW."""
    return np.maximum(np.concatenate([data.fx_sd, data.fy_sd]), SD_FLOOR_BW)


def normalised_residuals(data: GaitData, fx: np.ndarray, fy: np.ndarray) -> np.ndarray:
    """(model - data) / SD for Fx then Fy over % stance (SD floored at SD_FLOOR_BW)."""
    measured = np.concatenate([data.fx_mean, data.fy_mean])
    return (np.concatenate([fx, fy]) - measured) / residual_sds(data)


def cost(data: GaitData, fx: np.ndarray, fy: np.ndarray) -> float:
    """Mean of the SD-normalised squared differences over both components and % stance."""
    sx = np.maximum(data.fx_sd, SD_FLOOR_BW)
    sy = np.maximum(data.fy_sd, SD_FLOOR_BW)
    return float(np.mean(((fx - data.fx_mean) / sx) ** 2 + ((fy - data.fy_mean) / sy) ** 2) / 2)


def search_box(mass: float, height: float, gravity: float = 9.81) -> dict:
    """Bounds of the fitted parameters for a subject: K (N/m), R (m) and b (N s/m^2) scaled by
    M g / H, H and M sqrt(g / H) / H (STIFFNESS_RANGE_DIMENSIONLESS, RADIUS_RANGE_OF_HEIGHT,
    DAMPING_RANGE_DIMENSIONLESS), Theta (deg), omega (rad/s)."""
    weight_per_height = mass * gravity / height
    damping_scale = mass * math.sqrt(gravity / height) / height
    return dict(
        stiffness=tuple(v * weight_per_height for v in STIFFNESS_RANGE_DIMENSIONLESS),
        angle=ANGLE_RANGE,
        radius=tuple(v * height for v in RADIUS_RANGE_OF_HEIGHT),
        retraction=RETRACTION_RANGE,
        damping=tuple(v * damping_scale for v in DAMPING_RANGE_DIMENSIONLESS),
    )


def constraint_sds(data: GaitData, notes: list[str] | None = None) -> tuple[float, float]:
    """The 1-SD widths of the cadence and step-length constraint (FALLBACK_RELATIVE_SD of the
    value where the data give no SD, or a zero one: one stride, identical steps; said in
    ``notes``)."""

    def sd(value, spread, name):
        if spread and math.isfinite(spread) and spread > ZERO_SD_SHARE * value:
            return spread
        if notes is not None:
            why = "not measurable from these data" if not math.isfinite(spread) else "zero"
            notes.append(f"{name} SD {why}: using {100 * FALLBACK_RELATIVE_SD:g} %")
        return FALLBACK_RELATIVE_SD * value

    return (
        sd(data.cadence, data.cadence_sd, "cadence"),
        sd(data.step_length, data.step_length_sd, "step length"),
    )


@dataclass
class Search:
    """The parameters a fit varies (``names``, bounds in UNITS), the fixed ones, and the grid's
    converged gaits (``table``, one row per grid point, the sweep's columns)."""

    names: tuple[str, ...]
    lower: np.ndarray
    upper: np.ndarray
    step: np.ndarray  # grid spacing, UNITS
    radius: float  # m, when not fitted
    mass: float
    height: float
    table: object  # pandas.DataFrame of the converged grid gaits
    grid_size: int
    #: the damped, actuated leg's fit: the actuator solved for the speed ("hip-torque" or
    #: "push-off"; solve/actuated.py), with "damping" among the names; None: the paper's model
    solve_for: str | None = None

    def params_of(self, x) -> ModelParameters:
        value = dict(zip(self.names, x))
        return ModelParameters(
            radius=value["radius"] * UNITS["radius"] if "radius" in value else self.radius,
            stiffness=value["stiffness"] * UNITS["stiffness"],
            angle=value["angle"],
            mass=self.mass,
            height=self.height,
            retraction=value.get("retraction", 0.0),
            damping=value.get("damping", 0.0) * UNITS["damping"],
        )

    def with_damping(self, solve_for: str) -> Search:
        """This search with the leg damping b fitted too (the damped, actuated leg, its
        ``solve_for`` actuator solved for the speed): b in the subject's box, from 0."""
        box = search_box(self.mass, self.height)["damping"]
        return dataclasses.replace(
            self,
            names=self.names + ("damping",),
            lower=np.append(self.lower, box[0] / UNITS["damping"]),
            upper=np.append(self.upper, box[1] / UNITS["damping"]),
            step=np.append(self.step, (box[1] - box[0]) / UNITS["damping"] / 8),
            solve_for=solve_for,
        )

    def x_of(self, row) -> np.ndarray:
        """A grid row's parameters in UNITS (the grid is the paper model's: b = 0)."""
        return np.array(
            [(0.0 if n == "damping" else getattr(row, n)) / UNITS[n] for n in self.names]
        )

    def physical(self, name: str, value: float) -> float:
        """A value in UNITS as N/m, deg, m or rad/s."""
        return value * UNITS[name]


def search_grid(
    mass: float | None,
    speed: float,
    *,
    radius: float,
    fit_radius: bool,
    fit_retraction: bool,
    height: float,
    grid_points: int,
):
    """The sweep grid a fit solves first (:class:`rollerwalk.solve.sweep.Grid`) over the box
    of a subject of ``mass`` kg (None: the model's default) at ``speed``: building it checks
    every value and the size (ParameterError), which is how a command checks its options
    before any work."""
    mass = ModelParameters().mass if mass is None else mass
    ModelParameters(radius=radius, mass=mass, height=height)  # before the box divides by H
    box = search_box(mass, height)
    return Grid(
        tuple(np.linspace(*box["radius"], 5)) if fit_radius else (radius,),
        tuple(np.linspace(*box["stiffness"], grid_points)),
        tuple(np.linspace(*ANGLE_RANGE, grid_points)),
        (speed,),
        retraction=tuple(np.linspace(*RETRACTION_RANGE, 5)) if fit_retraction else (0.0,),
        mass=mass,
        height=height,
    )


def grid_search(
    data: GaitData,
    *,
    radius: float,
    fit_radius: bool,
    fit_retraction: bool,
    height: float,
    grid_points: int,
    workers: int | None,
    progress: bool,
) -> Search:
    """Solve the grid over the subject's box at the data's speed (kept in memory for the next
    fit at the same speed and subject)."""
    import pandas as pd

    mass = data.body_mass if math.isfinite(data.body_mass) else ModelParameters().mass
    box = search_box(mass, height)
    names = ("stiffness", "angle") + (("radius",) if fit_radius else ())
    names += ("retraction",) if fit_retraction else ()
    grid = search_grid(
        mass,
        data.speed,
        radius=radius,
        fit_radius=fit_radius,
        fit_retraction=fit_retraction,
        height=height,
        grid_points=grid_points,
    )
    if grid not in _grid_cache:
        solvers = 1 if grid.size <= SERIAL_GRID_SIZE else workers
        with tempfile.TemporaryDirectory() as tmp:
            try:
                csv = run(grid, Path(tmp) / "fit.csv", workers=solvers, progress=progress)
            except SweepInterrupted as stop:  # its "run again to resume" is not for a fit
                raise FitInterrupted(stop.signum) from None
            table = pd.read_csv(csv)
        if len(_grid_cache) >= GRID_CACHE_SIZE:
            _grid_cache.pop(next(iter(_grid_cache)))
        _grid_cache[grid] = table[table["converged"].astype(bool)].copy()
    lower = np.array([box[n][0] / UNITS[n] for n in names])
    upper = np.array([box[n][1] / UNITS[n] for n in names])
    spacing = dict(
        stiffness=(upper[0] - lower[0]) / (grid_points - 1),
        angle=(upper[1] - lower[1]) / (grid_points - 1),
        radius=(box["radius"][1] - box["radius"][0]) / UNITS["radius"] / 8,
        retraction=1.0,
    )
    return Search(
        names,
        lower,
        upper,
        np.array([spacing[n] for n in names]),
        radius,
        mass,
        height,
        _grid_cache[grid],
        grid.size,
    )


def warm_start(gait) -> tuple[float, ...]:
    """The solve's guess for a gait near ``gait``: its initial (L, theta_dot), and for the
    damped, actuated leg also L_dot and the solved actuator (Newton starts there)."""
    start = (gait.initial_L, gait.initial_theta_dot)
    if gait.solved_for is None:
        return start
    return start + (gait.initial_L_dot, getattr(gait.params, gait.solved_for))


class Objective:
    """The score of candidate parameters x (in UNITS) against ``data``: :func:`cost`, or
    infinity outside the box or when the gait is not within 1 SD of the cadence and step
    length.  Calls are cached; each returns (score, gait or None).  A call without a guess
    starts the shooter from the last converged gait's initial state (the refinement moves in
    small steps: 5x faster than the default guesses), falling back on the default guesses."""

    def __init__(
        self,
        data: GaitData,
        search: Search,
        cadence_sd: float,
        step_sd: float,
        method: str = "gauss-newton",
    ):
        if method not in REFINEMENTS:
            raise ValueError(f"refinement must be one of {', '.join(REFINEMENTS)}, got {method!r}")
        self.method = method
        self.data, self.search = data, search
        self.cadence_sd, self.step_sd = cadence_sd, step_sd
        self._cache: dict = {}
        self._last = None  # the last converged gait's warm start (warm_start)

    def inside(self, cadence: float, step_length: float) -> bool:
        return (
            abs(cadence - self.data.cadence) <= self.cadence_sd
            and abs(step_length - self.data.step_length) <= self.step_sd
        )

    def __call__(self, x, guess=None):
        key = tuple(np.round(x, 9))
        if key in self._cache:
            return self._cache[key]
        search, speed = self.search, self.data.speed
        result = (math.inf, None)
        if np.all(x >= search.lower) and np.all(x <= search.upper):  # never leave the box
            try:
                params = search.params_of(x)
            except ParameterError:
                params = None
            if params is not None:
                guess = self._last if guess is None else guess
                options = dict(dt_out=FIT_DT_OUT, solve_for=search.solve_for)
                gait = solve(params, speed, guess=guess, **options)
                if guess is not None and not gait.converged:
                    gait = solve(params, speed, max_starts=4, coarse=True, **options)
                if gait.converged:
                    self._last = warm_start(gait)
                ok = gait.converged and self.inside(gait.cadence, gait.step_length)
                result = (cost(self.data, *self.curves(gait)) if ok else math.inf, gait)
        self._cache[key] = result
        return result

    def curves(self, gait) -> tuple[np.ndarray, np.ndarray]:
        """The gait's Fx, Fy (BW) on the data's % stance, cut as the data's stances were."""
        return model_curves(gait, threshold_bw=self.data.contact_threshold_bw)

    def region(self):
        """The grid gaits within 1 SD of the cadence and step length."""
        table = self.search.table
        return table[
            (abs(table["cadence"] - self.data.cadence) <= self.cadence_sd)
            & (abs(table["step_length"] - self.data.step_length) <= self.step_sd)
        ]

    def best_grid_point(self) -> np.ndarray:
        """The region's grid gait of least score (FitError when there is none)."""
        table, data = self.search.table, self.data
        if table.empty:
            raise FitError(f"no model gait at {data.speed} m/s anywhere on the search grid")
        region = self.region()
        if region.empty:
            nearest = self.nearest_grid_gait()
            raise FitError(
                f"no model gait within 1 SD of cadence {data.cadence:.3f} +- "
                f"{self.cadence_sd:.3f} steps/s and step length {data.step_length:.3f} +- "
                f"{self.step_sd:.3f} m; nearest: cadence {nearest['cadence']:.3f}, step "
                f"{nearest['step_length']:.3f} at K = {nearest['stiffness']:.0f} N/m, Theta = "
                f"{nearest['angle']:.2f} deg, R = {nearest['radius']:.2f} m"
            )
        best_x, best = None, math.inf
        for row in region.itertuples():
            x = self.search.x_of(row)
            value, _ = self(x, guess=(row.L_initial, row.theta_dot_initial))
            if value < best:
                best_x, best = x, value
        if best_x is None:
            raise FitError("the 1-SD region's gaits could not be re-solved")
        return best_x

    def nearest_grid_gait(self):
        table, data = self.search.table, self.data
        distance = np.hypot(
            (table["cadence"] - data.cadence) / self.cadence_sd,
            (table["step_length"] - data.step_length) / self.step_sd,
        )
        return table.iloc[int(np.argmin(distance.to_numpy()))]
