"""Fit the model to measured walking, by the paper's procedure (``python -m rollerwalk.fit``).

1. Sweep (K, Theta) (and R with ``--fit-radius``) at the measured speed and keep the region
   whose cadence and step length lie within 1 SD of the measured values.
2. Over that region, minimise the SD-normalised sum of squared differences between the
   model's and the measured per-limb Fx and Fy over % stance; refine the best grid point
   inside the region by constrained Gauss-Newton on the exact gradient
   (:mod:`rollerwalk.data.gradient`; the box, grid and score: :mod:`rollerwalk.data.objective`).
3. Give every fitted parameter a 95 % interval and say what the forces cannot tell apart
   (:mod:`rollerwalk.data.uncertainty`).
4. Report the parameters, rms errors (% body weight), cadence and step length against the
   data, the Floquet verdict, and a comparison figure.

    python -m rollerwalk.fit data/gaitalytics-SI02/treadmill_events.c3d --mass 55.3
    --speed 1.08
"""

from __future__ import annotations

import itertools
import math
from dataclasses import dataclass, field, replace

import numpy as np

from ..model import paper
from ..model.declarations import PARAMETERS
from ..model.parameters import ModelParameters, ParameterError
from ..solve.actuated import solvable_field
from ..solve.periodic import solve
from . import uncertainty
from .gait_data import GaitData
from .gradient import band_violation
from .objective import (
    GRID_POINTS,
    RADIUS_RANGE_OF_HEIGHT,
    SHOWN,
    STIFFNESS_RANGE_DIMENSIONLESS,
    FitError,
    FitInterrupted,
    Objective,
    constraint_sds,
    grid_search,
    model_curves,
    normalised_residuals,
    warm_start,
)
from .refine import refine, start

#: A fitted value this close to a bound (share of the range) is "on the edge" of the box; a
#: gait this close to 1 SD (share of the SD) is on the edge of the cadence / step constraint.
EDGE_SHARE = 0.01
CONSTRAINT_EDGE = 0.95
#: The early stance over which heel-strike braking is compared (% stance).
EARLY_STANCE_PERCENT = 15.0
#: Model variants a fit can use: the paper's (None) and the damped, actuated leg.
VARIANTS = (None, "damped_actuated")
#: Longest plausible human leg (m, hip to floor); a longer H is likely a body height, of which
#: the leg is about LEG_SHARE_OF_HEIGHT (Winter's anthropometry: greater trochanter 0.53 H).
MAX_LEG_LENGTH = 1.25
LEG_SHARE_OF_HEIGHT = 0.53

__all__ = ["GRID_POINTS", "FitError", "FitInterrupted", "FitResult", "fit", "model_curves"]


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
    #: 95 % intervals per fitted parameter (N/m, deg, m, rad/s) and how they were found
    intervals: dict = field(default_factory=dict)
    interval_method: str = ""
    #: the combination the forces cannot see ({name: change per tenth of the box}) and the 95 %
    #: region's half-length along it (share of the box); None when the forces fix every one
    weak_direction: dict | None = None
    weak_extent: float | None = None
    #: the speed's SD (m/s) added to the intervals, and each interval's share from it (of its
    #: squared half-width, 0-1)
    speed_sd: float = 0.0
    speed_share: dict | None = None
    #: the damped, actuated leg's fit (``variant``): the paper's model fitted to the same data
    #: beside it ({"paper" | "damped_actuated": {parameters, rms, cost, aic}}, see
    #: :func:`model_comparison`); None for the paper's model alone
    comparison: dict | None = None
    #: the paper's model's Fx, Fy (BW on PERCENT) fitted beside the variant
    paper_curves: tuple | None = None

    @property
    def damping_ratio(self) -> float | None:
        """zeta = b (L0 - L_min) / (2 sqrt(K M)) of the fitted gait (None: no damping fitted)."""
        return None if self.comparison is None else self.comparison["damping_ratio"]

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
            variant=self.params.variant,
            damping=self.params.damping,
            hip_torque=self.params.hip_torque,
            push_off=self.params.push_off,
            solved_for=self.gait.solved_for,
            damping_ratio=self.damping_ratio,
            model_comparison=self.comparison,
            intervals={k: list(v) for k, v in self.intervals.items()},
            interval_method=self.interval_method,
            weak_direction=self.weak_direction,
            weak_extent_of_box=self.weak_extent,
            speed_sd=self.speed_sd,
            interval_speed_share=self.speed_share,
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


def fit(
    data: GaitData,
    *,
    radius: float = paper.RADIUS,
    fit_radius: bool = False,
    fit_retraction: bool = False,
    height: float = PARAMETERS["height"].default,
    grid_points: int = GRID_POINTS,
    workers: int | None = None,
    progress: bool = False,
    intervals: bool = True,
    bootstrap: int | None = None,
    seed: int = 0,
    method: str = "gauss-newton",
    speed_sd: float = 0.0,
    variant: str | None = None,
    solve_for: str = "hip-torque",
) -> FitResult:
    """Best (K, Theta[, R][, omega]) for ``data`` within its 1-SD cadence / step-length region
    (``fit_retraction``: the swing-leg retraction rate too, 0-4 rad/s), with 95 % intervals
    (:mod:`rollerwalk.data.uncertainty`: ``bootstrap`` replicates over the stances where there
    are >= 3, else the profile of the objective; ``intervals=False`` skips them).  With
    ``speed_sd`` (m/s), the speed's uncertainty is added to the intervals (refits at the speed
    +- its SD) and its share of each is reported.

    ``variant="damped_actuated"``: the damped, actuated leg, its leg damping b fitted too and
    the ``solve_for`` actuator ("hip-torque" or "push-off") solved for the speed, refined by
    Gauss-Newton on the exact gradient from the paper's fit (b = 0, where the two models are
    the same gait); ``comparison`` sets the two models side by side."""
    solve_for = _check_fit(data, speed_sd, variant, solve_for)
    notes = [_leg_note(height)] if height > MAX_LEG_LENGTH else []
    cadence_sd, step_sd = constraint_sds(data, notes)
    options = dict(
        radius=radius,
        fit_radius=fit_radius,
        fit_retraction=fit_retraction,
        height=height,
        grid_points=grid_points,
        workers=workers,
        progress=progress,
    )
    search, objective, x, paper = _optimum(data, cadence_sd, step_sd, method, options, solve_for)
    value, gait = objective(x)
    comparison, paper_curves = _paper_side(paper, (objective, x))
    fx, fy = objective.curves(gait)
    box_edge, constraint_edge = _edges(search, x, gait, data, (cadence_sd, step_sd), height, notes)
    found = uncertainty.Uncertainty({}, "", [])
    if intervals:
        found = uncertainty.intervals(
            objective, x, bootstrap=bootstrap, seed=seed, progress=progress, workers=workers
        )
        notes += found.notes
        if speed_sd > 0:
            found, more = _with_speed(found, data, x, speed_sd, method, search, options, solve_for)
            notes += more
    return FitResult(
        data,
        gait.params,  # with the solved actuator of the damped, actuated leg
        gait,
        fx,
        fy,
        value,
        100 * float(np.sqrt(np.mean((fx - data.fx_mean) ** 2))),
        100 * float(np.sqrt(np.mean((fy - data.fy_mean) ** 2))),
        int(len(objective.region())),
        int(search.grid_size),
        cadence_sd,
        step_sd,
        notes,
        tuple(box_edge),
        tuple(constraint_edge),
        found.intervals,
        found.method,
        found.weak_direction,
        found.weak_extent,
        speed_sd,
        found.speed_share,
        comparison,
        paper_curves,
    )


def _check_fit(data, speed_sd: float, variant: str | None, solve_for: str) -> str | None:
    """:func:`fit`'s checks of its inputs; the actuator solved for (None for the paper's
    model)."""
    if not isinstance(data, GaitData):
        raise ParameterError(
            "data must be measured walking (rollerwalk.data.loader.load), got "
            f"{type(data).__name__}"
        )
    if not (math.isfinite(speed_sd) and speed_sd >= 0):
        raise ValueError(f"speed_sd must be a finite number >= 0 m/s, got {speed_sd}")
    if variant not in VARIANTS:
        raise ParameterError(
            f"variant must be one of {', '.join(str(v) for v in VARIANTS)}, got {variant!r}"
        )
    solve_for = solve_for if variant else None
    if solve_for is not None:
        solvable_field(solve_for)
    return solve_for


def _paper_side(paper, damped):
    """The damped, actuated leg's fit beside the paper's model (``paper``: the latter's
    objective, optimum or None and why it has none; None for a fit of the paper's model;
    ``damped``: the damped fit's objective and optimum): :func:`model_comparison` and the
    paper's model's curves at its optimum (each None where there is none)."""
    comparison = paper_curves = None
    if paper is not None:
        comparison = model_comparison(paper, damped)
        if paper[1] is not None:
            paper_curves = paper[0].curves(paper[0](paper[1])[1])
    return comparison, paper_curves


def _edges(search, x, gait, data, sds, height: float, notes: list[str]):
    """The fitted parameters on the edge of the search box and the constraints (cadence, step
    length) the optimum ``gait`` sits on the 1-SD edge of (``sds``: their SDs, steps/s and m),
    each said in ``notes``."""
    cadence_sd, step_sd = sds
    names, lower, upper = search.names, search.lower, search.upper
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
        notes += _dimensionless_notes(search, x, box_edge, height)
    if constraint_edge:
        notes.append(
            f"on the 1-SD edge of the {' and '.join(constraint_edge)} constraint: that "
            "constraint, not the forces, decides the parameters"
        )
    return box_edge, constraint_edge


def _optimum(data, cadence_sd, step_sd, method, options, solve_for=None):
    """(search, objective, refined optimum, None) of ``data`` over the grid ``options`` set;
    with ``solve_for``, those of the damped, actuated leg refined from the paper's optimum at
    b = 0, and the paper's (objective, optimum) last."""
    search = grid_search(data, **options)
    objective = Objective(data, search, cadence_sd, step_sd, method)
    if solve_for is None:
        return search, objective, refine(objective, start(objective)), None
    damped = Objective(data, search.with_damping(solve_for), cadence_sd, step_sd, method)
    try:
        x = refine(objective, start(objective))
    except FitError as error:  # the variant may have gaits where the paper's model has none
        begin = _damped_grid_start(damped, error)
        return damped.search, damped, refine(damped, begin), (objective, None, str(error))
    if not math.isfinite(damped(np.append(x, 0.0))[0]):
        raise FitError(
            f"the square shooter found no damped, actuated gait ({solve_for} solved) at the "
            "paper's optimum, where the two are the same gait"
        )
    return damped.search, damped, refine(damped, np.append(x, 0.0)), (objective, x, None)


#: The damped, actuated leg's own start grid, searched where the paper's model has no gait in
#: the 1-SD band: points per axis of K and Theta, and b as shares of the box's upper bound.
DAMPED_GRID_POINTS = 5
DAMPED_GRID_DAMPING = (0.1, 0.3)


def _damped_grid_start(damped, error: FitError) -> np.ndarray:
    """The best gait of a small (K, Theta, b) grid of the damped, actuated leg (the other fitted
    parameters at the box's middle): the least score in the 1-SD band, else the least band
    violation (the refinement then moves into the band); FitError when none has a gait."""
    search = damped.search
    middle = (search.lower + search.upper) / 2
    index = {name: k for k, name in enumerate(search.names)}
    best, best_key = None, (math.inf, math.inf)
    for k_value, angle, share in itertools.product(
        np.linspace(search.lower[0], search.upper[0], DAMPED_GRID_POINTS),
        np.linspace(search.lower[1], search.upper[1], DAMPED_GRID_POINTS),
        DAMPED_GRID_DAMPING,
    ):
        x = middle.copy()
        x[index["stiffness"]], x[index["angle"]] = k_value, angle
        x[index["damping"]] = share * search.upper[index["damping"]]
        value, gait = damped(x)
        key = (band_violation(damped, gait), value)
        if gait is not None and gait.converged and key < best_key:
            best, best_key = x, key
    if best is None:
        raise FitError(f"{error}; nor has the damped, actuated leg a gait on its start grid")
    return best


def model_comparison(paper, damped) -> dict:
    """The paper's model and the damped, actuated leg on the same data, from their (objective,
    optimum[, why the paper's has none]): per model the fitted parameters k, rms Fx and Fy (%
    BW), the cost and Akaike's criterion on the independent residuals, AIC = n ln(RSS / N) + 2 k
    (N = 202 SD-normalised residuals, n = N / kappa of the paper's fit, else the variant's:
    uncertainty.correlation_factor; the same n for both, so their difference is the
    comparison), and the damped fit's damping ratio.  Where the paper's model has no fit, its
    entry says why and delta_aic is None."""
    rows, n = {}, None
    if paper[1] is None:
        rows["paper"] = dict(error=paper[2])
    fits = [fit for fit in (paper[:2], damped) if fit[1] is not None]
    for objective, x in fits:
        value, gait = objective(x)
        fx, fy = objective.curves(gait)
        e = normalised_residuals(objective.data, fx, fy)
        n = e.size / uncertainty.correlation_factor(e) if n is None else n
        data = objective.data
        name = "paper" if objective.search.solve_for is None else "damped_actuated"
        rows[name] = dict(
            parameters=len(x),
            rms_fx_percent_bw=100 * float(np.sqrt(np.mean((fx - data.fx_mean) ** 2))),
            rms_fy_percent_bw=100 * float(np.sqrt(np.mean((fy - data.fy_mean) ** 2))),
            cost=float(value),
            aic=float(n * math.log(float(e @ e) / e.size) + 2 * len(x)),
        )
        if name == "damped_actuated":
            solve_for = objective.search.solve_for  # re-solved with samples for L_min
            unset = replace(gait.params, **{gait.solved_for: 0.0})
            resolved = solve(unset, data.speed, solve_for=solve_for, guess=warm_start(gait))
            rows["damping_ratio"] = resolved.damping_ratio
            rows["solved_for"] = gait.solved_for
    rows["independent_residuals"] = float(n)
    rows["delta_aic"] = (
        rows["damped_actuated"]["aic"] - rows["paper"]["aic"] if "aic" in rows["paper"] else None
    )
    return rows


def _with_speed(found, data, x, speed_sd, method, search, options, solve_for):
    """``found``'s intervals widened by the speed's uncertainty: the data refitted at the speed
    +- its SD (step lengths scaled with it), the parameters' change there taken as the SD the
    speed adds (uncertainty.with_speed); notes when a shifted speed has no fit."""
    shifted, notes = [], []
    for sign in (-1.0, 1.0):
        speed = data.speed + sign * speed_sd
        moved = data.at_speed(speed)
        try:
            shifted.append(_optimum(moved, *constraint_sds(moved), method, options, solve_for)[2])
        except FitError as error:
            notes.append(
                f"no fit at {speed:g} m/s ({error}): the speed's SD is not in the intervals"
            )
            return found, notes
    return uncertainty.with_speed(found, search, x, shifted), notes


def _leg_note(height: float) -> str:
    return (
        f"H = {height:g} m is longer than a human leg (at most {MAX_LEG_LENGTH:g} m): the "
        f"model's H is the leg length, hip to floor, about {LEG_SHARE_OF_HEIGHT:g} of body "
        f"height ({LEG_SHARE_OF_HEIGHT * height:.2f} m if {height:g} m is a body height)"
    )


def _dimensionless_notes(search, x, box_edge, height: float) -> list[str]:
    """Where a fit on the box's stiffness or radius edge sits in the box's dimensionless form
    (K H / (M g), R / H: it scales with H, so a wrong H moves the whole box)."""
    value = dict(zip(search.names, x))
    weight_per_height = search.mass * 9.81 / height
    shown = []
    if "stiffness" in box_edge:
        k = search.physical("stiffness", value["stiffness"]) / weight_per_height
        low, high = STIFFNESS_RANGE_DIMENSIONLESS
        shown.append(f"K H / (M g) = {k:.1f} (box {low:.1f}-{high:.1f})")
    if "radius" in box_edge:
        r = search.physical("radius", value["radius"]) / height
        low, high = RADIUS_RANGE_OF_HEIGHT
        shown.append(f"R / H = {r:.2f} (box {low:g}-{high:g})")
    if not shown:
        return []
    return [
        f"{' and '.join(shown)} at H = {height:g} m: check that H is this subject's leg "
        "length (hip to floor), not the body height or a default"
    ]


def _variant_lines(result: FitResult) -> list[str]:
    """The damped, actuated fit beside the paper's model (format_report)."""
    c = result.comparison
    if c is None:
        return []
    p, solved = result.params, result.gait.solved_for
    unit = "N m" if solved == "hip_torque" else "m"
    paper = c["paper"]
    lines = [
        f"  damped, actuated leg: b = {p.damping:.0f} N s/m^2 (damping ratio "
        f"{c['damping_ratio']:.3f}), {solved.replace('_', ' ')} solved for the speed: "
        f"{getattr(p, solved):.4g} {unit}"
    ]
    if "error" in paper:
        return lines + [f"  paper's model on the same data: no fit ({paper['error']})"]
    return lines + [
        f"  paper's model on the same data: Fx {paper['rms_fx_percent_bw']:.2f}, Fy "
        f"{paper['rms_fy_percent_bw']:.2f} % BW rms; AIC {c['delta_aic']:+.1f} against it (on "
        f"{c['independent_residuals']:.0f} independent residuals; < -2 favours the damped leg)"
    ]


def format_report(result: FitResult) -> str:
    d = result.to_dict()
    lines = [
        f"fit of {d['source']} ({d['n_stances']} stances) at {d['speed']} m/s"
        + (f" +- {d['speed_sd']:g}" if d["speed_sd"] else ""),
        f"  R = {d['radius']:.3f} m, K = {d['stiffness']:.0f} N/m, Theta = {d['angle']:.2f} deg "
        f"(M = {d['mass']} kg, H = {d['height']} m)"
        + (
            f"; retraction {d['retraction']:.3f} rad/s, touchdown angle "
            f"{d['touchdown_angle']:.2f} deg"
            if d["retraction"]
            else ""
        ),
        *_interval_lines(result),
        *_variant_lines(result),
        f"  rms error: Fx {d['rms_fx_percent_bw']:.2f} % BW, Fy {d['rms_fy_percent_bw']:.2f} % BW "
        f"(paper, Table 1: Fx {paper.rms_text('fx')}, Fy {paper.rms_text('fy')} % BW)",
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


def _interval_lines(result: FitResult) -> list[str]:
    if not result.intervals:
        return []
    shown = ", ".join(
        f"{SHOWN[n][0]} {lo:{SHOWN[n][2]}}-{hi:{SHOWN[n][2]}} {SHOWN[n][1]}"
        for n, (lo, hi) in result.intervals.items()
    )
    lines = [f"  95 % intervals ({result.interval_method}): {shown}"]
    if result.speed_share:
        lines.append(
            "  share of each interval from the speed's SD: "
            + ", ".join(f"{SHOWN[n][0]} {v:.0%}" for n, v in result.speed_share.items())
        )
    return lines
