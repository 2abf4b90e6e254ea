"""Fit the model to measured walking, by the paper's procedure (``python -m rollerwalk.fit``).

1. Sweep (K, Theta) (and R with ``--fit-radius``) at the measured speed and keep the region
   whose cadence and step length lie within 1 SD of the measured values.
2. Over that region, minimise the SD-normalised sum of squared differences between the
   model's and the measured per-limb Fx and Fy over % stance; refine the best grid point by
   Nelder-Mead inside the region.
3. Report the parameters, rms errors (% body weight), cadence and step length against the
   data, the Floquet verdict, and a comparison figure.

    python -m rollerwalk.fit data/gaitalytics-SI02/treadmill_events.c3d --mass 55.3
    --speed 1.08
"""

from __future__ import annotations

import math
import tempfile
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from ..model.parameters import ModelParameters, ParameterError
from .human import PERCENT, GaitData

#: SD floor (BW) so that near-zero spread at the ends of stance does not dominate the cost.
SD_FLOOR_BW = 0.02
#: Relative SD assumed for cadence or step length when the data cannot give one (< 2 steps).
FALLBACK_RELATIVE_SD = 0.05
#: The search box in dimensionless form, so that it scales with the subject: stiffness
#: K H / (M g) and radius R / H (8-40 kN/m and 0-0.4 m for M = 80 kg, H = 1 m, g = 9.81:
#: the paper's adult range), impact angle in degrees, retraction rate in rad/s.
STIFFNESS_RANGE_DIMENSIONLESS = (8000.0 / (80.0 * 9.81), 40000.0 / (80.0 * 9.81))
RADIUS_RANGE_OF_HEIGHT = (0.0, 0.4)
ANGLE_RANGE = (12.0, 34.0)  # deg
RETRACTION_RANGE = (0.0, 4.0)  # rad/s, with fit_retraction
#: A fitted value this close to a bound (share of the range) is "on the edge" of the box; a
#: gait this close to 1 SD (share of the SD) is on the edge of the cadence / step constraint.
EDGE_SHARE = 0.01
CONSTRAINT_EDGE = 0.95
#: The early stance over which heel-strike braking is compared (% stance).
EARLY_STANCE_PERCENT = 15.0
GRID_POINTS = 25
FIT_DT_OUT = 1e-3


class FitError(ValueError):
    """No model gait matches the data (the message says how close the nearest one came)."""


@dataclass
class FitResult:
    data: GaitData
    params: ModelParameters
    gait: object  # rollerwalk.Gait of the best fit
    fx_model: np.ndarray  # BW on PERCENT
    fy_model: np.ndarray
    cost: float
    rms_fx_percent_bw: float
    rms_fy_percent_bw: float
    region_points: int
    grid_points: int
    cadence_sd: float
    step_length_sd: float
    notes: list[str]
    box_edge: tuple[str, ...] = ()  # fitted parameters on a bound of the search box
    constraint_edge: tuple[str, ...] = ()  # "cadence" / "step length" within 5 % of 1 SD

    @property
    def early_fx_error_percent_bw(self) -> float:
        """Mean model - data Fx over the first EARLY_STANCE_PERCENT of stance (% BW): negative
        when the model brakes harder at heel strike than the data."""
        early = self.data.percent <= EARLY_STANCE_PERCENT
        return 100 * float(np.mean(self.fx_model[early] - self.data.fx_mean[early]))

    def to_dict(self) -> dict:
        return dict(
            source=self.data.source,
            n_stances=self.data.n_stances,
            radius=self.params.radius,
            stiffness=self.params.stiffness,
            angle=self.params.angle,
            retraction=self.params.retraction,
            touchdown_angle=self.gait.touchdown_angle,
            mass=self.params.mass,
            height=self.params.height,
            speed=self.data.speed,
            rms_fx_percent_bw=self.rms_fx_percent_bw,
            rms_fy_percent_bw=self.rms_fy_percent_bw,
            early_fx_error_percent_bw=self.early_fx_error_percent_bw,
            cost=self.cost,
            cadence_model=self.gait.cadence,
            cadence_data=self.data.cadence,
            cadence_sd=self.cadence_sd,
            step_length_model=self.gait.step_length,
            step_length_data=self.data.step_length,
            step_length_sd=self.step_length_sd,
            stance_time_model=self.gait.stance_time,
            stance_time_data=self.data.stance_time,
            cop_excursion_model=self.gait.cop_excursion,
            cop_excursion_data=self.data.cop_excursion,
            stable=self.gait.stable,
            total_energy=self.gait.total_energy,
            floquet_multipliers=[[float(z.real), float(z.imag)] for z in self.gait.multipliers],
            region_points=self.region_points,
            grid_points=self.grid_points,
            on_box_edge=list(self.box_edge),
            on_constraint_edge=list(self.constraint_edge),
            notes=self.notes,
        )


def model_curves(gait) -> tuple[np.ndarray, np.ndarray]:
    """One limb's Fx, Fy (BW) over PERCENT stance."""
    s = gait.stance()
    bw = gait.params.body_weight
    return (
        np.interp(PERCENT, s["percent"], s["fx"] / bw),
        np.interp(PERCENT, s["percent"], s["fy"] / bw),
    )


def cost(data: GaitData, fx: np.ndarray, fy: np.ndarray) -> float:
    """Mean of the SD-normalised squared differences over both components and % stance."""
    sx = np.maximum(data.fx_sd, SD_FLOOR_BW)
    sy = np.maximum(data.fy_sd, SD_FLOOR_BW)
    return float(np.mean(((fx - data.fx_mean) / sx) ** 2 + ((fy - data.fy_mean) / sy) ** 2) / 2)


def search_box(mass: float, height: float, gravity: float = 9.81) -> dict:
    """Bounds of the fitted parameters for a subject: K (N/m) and R (m) scaled by M g / H and
    H (STIFFNESS_RANGE_DIMENSIONLESS, RADIUS_RANGE_OF_HEIGHT), Theta (deg), omega (rad/s)."""
    weight_per_height = mass * gravity / height
    return dict(
        stiffness=tuple(v * weight_per_height for v in STIFFNESS_RANGE_DIMENSIONLESS),
        angle=ANGLE_RANGE,
        radius=tuple(v * height for v in RADIUS_RANGE_OF_HEIGHT),
        retraction=RETRACTION_RANGE,
    )


def _sd(value, sd, notes, name):
    if sd and math.isfinite(sd) and sd > 0:
        return sd
    notes.append(
        f"{name} SD not measurable from these data: using {100 * FALLBACK_RELATIVE_SD:g} %"
    )
    return FALLBACK_RELATIVE_SD * value


def fit(
    data: GaitData,
    *,
    radius: float = 0.3,
    fit_radius: bool = False,
    fit_retraction: bool = False,
    height: float = 1.0,
    grid_points: int = GRID_POINTS,
    workers: int | None = None,
    progress: bool = False,
) -> FitResult:
    """Best (K, Theta[, R][, omega]) for ``data`` within its 1-SD cadence / step-length region
    (``fit_retraction``: the swing-leg retraction rate too, 0-4 rad/s)."""
    import pandas as pd
    from scipy.optimize import minimize

    from ..solve.gait import solve
    from ..solve.sweep import Grid, run

    notes = []
    mass = data.body_mass if math.isfinite(data.body_mass) else ModelParameters().mass
    cadence_sd = _sd(data.cadence, data.cadence_sd, notes, "cadence")
    step_sd = _sd(data.step_length, data.step_length_sd, notes, "step length")
    box = search_box(mass, height)
    radii = tuple(np.linspace(*box["radius"], 5)) if fit_radius else (radius,)
    grid = Grid(
        radii,
        tuple(np.linspace(*box["stiffness"], grid_points)),
        tuple(np.linspace(*ANGLE_RANGE, grid_points)),
        (data.speed,),
        retraction=tuple(np.linspace(*RETRACTION_RANGE, 5)) if fit_retraction else (0.0,),
        mass=mass,
        height=height,
    )
    with tempfile.TemporaryDirectory() as tmp:
        table = pd.read_csv(run(grid, Path(tmp) / "fit.csv", workers=workers, progress=progress))
    ok = table[table["converged"].astype(bool)].copy()
    if ok.empty:
        raise FitError(f"no model gait at {data.speed} m/s anywhere on the search grid")
    distance = np.hypot(
        (ok["cadence"] - data.cadence) / cadence_sd,
        (ok["step_length"] - data.step_length) / step_sd,
    )
    region = ok[
        (abs(ok["cadence"] - data.cadence) <= cadence_sd)
        & (abs(ok["step_length"] - data.step_length) <= step_sd)
    ]
    if region.empty:
        nearest = ok.iloc[int(np.argmin(distance.to_numpy()))]
        raise FitError(
            f"no model gait within 1 SD of cadence {data.cadence:.3f} +- {cadence_sd:.3f} steps/s "
            f"and step length {data.step_length:.3f} +- {step_sd:.3f} m; nearest: cadence "
            f"{nearest['cadence']:.3f}, step {nearest['step_length']:.3f} at K = "
            f"{nearest['stiffness']:.0f} N/m, Theta = {nearest['angle']:.2f} deg, R = "
            f"{nearest['radius']:.2f} m"
        )

    def params_of(x):
        r = x[2] / 100 if fit_radius else radius
        omega = x[-1] if fit_retraction else 0.0
        return ModelParameters(
            radius=r, stiffness=x[0] * 1000, angle=x[1], mass=mass, height=height, retraction=omega
        )

    names = ["stiffness", "angle"] + (["radius"] if fit_radius else [])
    names += ["retraction"] if fit_retraction else []
    # bounds in the optimiser's units (kN/m, deg, cm, rad/s)
    units = dict(stiffness=1000.0, angle=1.0, radius=0.01, retraction=1.0)
    lower = np.array([box[n][0] / units[n] for n in names])
    upper = np.array([box[n][1] / units[n] for n in names])
    cache = {}

    def evaluate(x, guess=None):
        key = tuple(np.round(x, 9))
        if key not in cache:
            if np.any(x < lower) or np.any(x > upper):  # the refinement stays in the box
                cache[key] = (math.inf, None)
                return cache[key]
            try:
                params = params_of(x)
            except ParameterError:
                cache[key] = (math.inf, None)
                return cache[key]
            gait = solve(params, data.speed, guess=guess, dt_out=FIT_DT_OUT)
            if guess is not None and not gait.converged:
                gait = solve(params, data.speed, dt_out=FIT_DT_OUT, max_starts=4, coarse=True)
            inside = (
                gait.converged
                and abs(gait.cadence - data.cadence) <= cadence_sd
                and abs(gait.step_length - data.step_length) <= step_sd
            )
            cache[key] = (cost(data, *model_curves(gait)) if inside else math.inf, gait)
        return cache[key]

    best_x, best_cost = None, math.inf
    for row in region.itertuples():
        x = np.array(
            [row.stiffness / 1000, row.angle]
            + ([row.radius * 100] if fit_radius else [])
            + ([row.retraction] if fit_retraction else [])
        )
        value, _ = evaluate(x, guess=(row.L_initial, row.theta_dot_initial))
        if value < best_cost:
            best_x, best_cost = x, value
    if best_x is None:
        raise FitError("the 1-SD region's gaits could not be re-solved")
    step = np.array(
        [
            (upper[0] - lower[0]) / (grid_points - 1),
            (upper[1] - lower[1]) / (grid_points - 1),
        ]
        + ([(upper[2] - lower[2]) / 8] if fit_radius else [])
        + ([1.0] if fit_retraction else [])
    )
    simplex = np.vstack([best_x] + [best_x + np.diag(step / 2)[k] for k in range(len(best_x))])
    result = minimize(
        lambda x: evaluate(x)[0],
        best_x,
        method="Nelder-Mead",
        options=dict(initial_simplex=simplex, xatol=1e-3, fatol=1e-6, maxiter=200),
    )
    x = result.x if result.fun <= best_cost else best_x
    value, gait = evaluate(x)
    fx, fy = model_curves(gait)
    box_edge = [
        n
        for n, v, lo, hi in zip(names, x, lower, upper)
        if hi > lo and min(v - lo, hi - v) <= EDGE_SHARE * (hi - lo)
    ]
    constraint_edge = [
        name
        for name, model, measured, sd in (
            ("cadence", gait.cadence, data.cadence, cadence_sd),
            ("step length", gait.step_length, data.step_length, step_sd),
        )
        if abs(model - measured) >= CONSTRAINT_EDGE * sd
    ]
    if box_edge:
        notes.append(
            f"on the edge of the search box in {', '.join(box_edge)}: the best fit may lie "
            "outside it"
        )
    if constraint_edge:
        notes.append(
            f"on the 1-SD edge of the {' and '.join(constraint_edge)} constraint: that "
            "constraint, not the forces, decides the parameters"
        )
    return FitResult(
        data,
        params_of(x),
        gait,
        fx,
        fy,
        value,
        100 * float(np.sqrt(np.mean((fx - data.fx_mean) ** 2))),
        100 * float(np.sqrt(np.mean((fy - data.fy_mean) ** 2))),
        int(len(region)),
        int(grid.size),
        cadence_sd,
        step_sd,
        notes,
        tuple(box_edge),
        tuple(constraint_edge),
    )


def fit_figure(result: FitResult):
    from ..report.plotting import plt

    data = result.data
    fig, axes = plt.subplots(1, 2, figsize=(11, 4.2), constrained_layout=True)
    for ax, mean, sd, model, name in (
        (axes[0], data.fx_mean, data.fx_sd, result.fx_model, "Fx"),
        (axes[1], data.fy_mean, data.fy_sd, result.fy_model, "Fy"),
    ):
        ax.fill_between(
            PERCENT,
            mean - sd,
            mean + sd,
            color="0.8",
            label=f"data mean +- SD ({data.n_stances} stances)",
        )
        ax.plot(PERCENT, mean, color="0.3", lw=1)
        ax.plot(PERCENT, model, color="tab:red", label="model")
        rms = result.rms_fx_percent_bw if name == "Fx" else result.rms_fy_percent_bw
        ax.set(xlabel="% stance", ylabel=f"{name} (BW)", title=f"{name}: rms error {rms:.1f} % BW")
        ax.legend(fontsize=8)
    p = result.params
    fig.suptitle(
        f"{Path(data.source).name}: R = {p.radius:.3f} m, K = {p.stiffness:.0f} N/m, "
        f"Theta = {p.angle:.2f} deg at {data.speed} m/s; cadence {result.gait.cadence:.3f} "
        f"(data {data.cadence:.3f}), step {result.gait.step_length:.3f} m "
        f"(data {data.step_length:.3f})",
        fontsize=9,
    )
    return fig


def format_report(result: FitResult) -> str:
    d = result.to_dict()
    lines = [
        f"fit of {d['source']} ({d['n_stances']} stances) at {d['speed']} m/s",
        f"  R = {d['radius']:.3f} m, K = {d['stiffness']:.0f} N/m, Theta = {d['angle']:.2f} deg "
        f"(M = {d['mass']} kg, H = {d['height']} m)"
        + (
            f"; retraction {d['retraction']:.3f} rad/s, touchdown angle "
            f"{d['touchdown_angle']:.2f} deg"
            if d["retraction"]
            else ""
        ),
        f"  rms error: Fx {d['rms_fx_percent_bw']:.2f} % BW, Fy {d['rms_fy_percent_bw']:.2f} % BW "
        "(paper, Table 1: Fx 2.8 / 4.1 / 5.5, Fy 6.7 / 10.8 / 19.3 % BW)",
        f"  cadence: model {d['cadence_model']:.3f}, data {d['cadence_data']:.3f} "
        f"+- {d['cadence_sd']:.3f} steps/s",
        f"  step length: model {d['step_length_model']:.3f}, data {d['step_length_data']:.3f} "
        f"+- {d['step_length_sd']:.3f} m",
        f"  stance time: model {d['stance_time_model']:.3f}, data {d['stance_time_data']:.3f} s; "
        f"COP excursion: model {d['cop_excursion_model']:.3f}, data "
        f"{d['cop_excursion_data']:.3f} m",
        f"  Floquet: {'stable' if d['stable'] else 'unstable'} (multipliers "
        + ", ".join(f"{re:+.3f}{im:+.3f}j" for re, im in d["floquet_multipliers"])
        + ")",
        f"  {d['region_points']} of {d['grid_points']} grid gaits lie within 1 SD",
    ]
    lines += [f"  note: {n}" for n in d["notes"]]
    return "\n".join(lines)
