"""Table 1's residual: which one change to the printed model would close it.

Our Table 1 gaits (R = 0.3 m, the printed K, Theta and speed) step longer at a lower cadence
than the paper prints (docs/results.md).  At a fixed mean speed v the two are one number,
step length = v / cadence, so each hypothesis is judged by the cadence it brings and checked
on the step length.  Each one changes a single thing, and its gaits are followed from every
row's printed gait by pseudo-arclength continuation (solve/arclength.py) in what it changes:

* (a) the stiffness-to-mass ratio (K = f K_printed; the equations hold K / M alone),
* (c) the impact angle (Theta = Theta_printed + dTheta: a rounded angle),
* (d) gravity g, (e) the leg length H (L0 = H - R) and the roller radius R at H = 1 m.

Along each row's branch: the value at which the cadence is the printed one (a root of the
branch's interpolant, then landed on exactly by a continuation to it and refined by secant
steps, each a landed point), and the window of values where cadence and step length both
round to the printed digits (within ROUNDING).  A hypothesis with one value for the three
rows (``shared``) gets the value that minimises the rounding-normalised squared misfit of
cadence and step length over the rows (on the branches' interpolants, then landed), the
misfit left, and the intersection of the rows' windows: empty means it cannot close the
table.  The speed definitions (b) have no free value: the mean speed is continued until a
section speed (the mass's forward velocity at the upright start, or at heel strike) is the
printed speed.  At every fit, the signature on the measures the paper's figures show:
double-support time (s and % of stance), stance time, peak vertical force, peak braking force.

The figure and the docs/results.md section: rollerwalk/report/table1_residual_doc.py
(``python -m rollerwalk.report.table1_residual_doc [OUT]``; ``make figures`` runs it too).
"""

from __future__ import annotations

import json
from dataclasses import dataclass, replace
from pathlib import Path

import numpy as np

from ..model import paper
from ..model.parameters import ModelParameters
from ..solve import measures
from ..solve.arclength import continue_branch
from ..solve.periodic import simulate, solve

#: Half the last printed digit of Table 1's step length (m) and cadence (steps/s).
ROUNDING = 0.005
#: Largest continuation step (scaled arclength): rows about 0.5 % of the parameter apart.
DS_MAX = 0.005
#: Sampling of the half cycle the signature is read from (s).
DT_OUT = 2e-4
#: Secant refinements of a root at most, and the residual (steps/s or m/s) where they stop.
SECANT_STEPS = 6
SECANT_TOL = 1e-10
#: Interpolant samples between two branch rows.
DENSE = 32
#: The signature's measures, with their units.
SIGNATURE = {
    "cadence": "steps/s",
    "step_length": "m",
    "double_support_time": "s",
    "double_support_percent": "% stance",
    "stance_time": "s",
    "peak_fy_bw": "BW",
    "trough_fy_bw": "BW",
    "min_fx_bw": "BW",
    "total_energy": "J",
}
#: The speed sections of hypothesis (b).
SECTIONS = ("upright", "touchdown")


@dataclass(frozen=True)
class Hypothesis:
    """One change to the printed model: the ``parameter`` continued (solve/arclength.py), its
    ``value`` as the hypothesis states it (``kind`` "ratio": parameter = value x printed,
    "offset": printed + value, "absolute": the parameter itself) within ``bounds``, and
    whether one value serves all rows (``shared``)."""

    key: str
    label: str
    parameter: str
    symbol: str
    unit: str
    kind: str
    shared: bool
    bounds: tuple[float, float]
    #: A value whose prediction is reported too (g = 9.80 against our 9.81).
    probe: float | None = None

    def to_parameter(self, row, value: float) -> float:
        """The continued parameter (its field units) at the hypothesis's ``value`` on ``row``."""
        printed = printed_value(row, self.parameter)
        return {"ratio": value * printed, "offset": printed + value}.get(self.kind, value)

    def to_value(self, row, parameter: float) -> float:
        """The hypothesis's value at the continued ``parameter`` on ``row``."""
        printed = printed_value(row, self.parameter)
        return {"ratio": parameter / printed, "offset": parameter - printed}.get(
            self.kind, parameter
        )


HYPOTHESES = (
    Hypothesis(
        "stiffness_ratio",
        "(a) K / M lower than printed",
        "stiffness",
        "f = K / K_printed",
        "",
        "ratio",
        True,
        (0.85, 1.05),
    ),
    Hypothesis(
        "angle", "(c) a rounded impact angle", "angle", "dTheta", "deg", "offset", False, (-1, 0.5)
    ),
    Hypothesis(
        "gravity", "(d) gravity", "gravity", "g", "m/s^2", "absolute", True, (9.7, 11.5), 9.8
    ),
    Hypothesis("height", "(e) the leg length", "height", "H", "m", "absolute", True, (0.95, 1.02)),
    Hypothesis(
        "radius", "(e) the roller radius", "radius", "R", "m", "absolute", True, (0.25, 0.5)
    ),
)


def printed_value(row, parameter: str) -> float:
    """The value of ``parameter`` the paper's ``row`` was simulated with: its K and Theta, R =
    0.3 m, its speed, and the model defaults for the rest (H = 1 m, M = 80 kg are printed;
    g is not)."""
    if parameter in ("stiffness", "angle", "speed"):
        return float(getattr(row, parameter))
    if parameter == "radius":
        return paper.RADIUS
    return float(getattr(ModelParameters(), parameter))


def printed_gait(row):
    """Our gait at ``row``'s printed parameters and speed."""
    params = ModelParameters(radius=paper.RADIUS, stiffness=row.stiffness, angle=row.angle)
    return solve(params, row.speed, dt_out=0.0)


@dataclass(frozen=True)
class Trace:
    """One row's branch in ``parameter`` both ways from its printed gait ``start``, rows in
    increasing parameter order (cut at a fold); ``stops``: why each side ended."""

    row: paper.Table1Row
    start: object
    parameter: str
    values: np.ndarray
    unknowns: np.ndarray  # (n, 2): L (m), theta_dot (rad/s) at the upright start
    cadence: np.ndarray
    step_length: np.ndarray
    stops: tuple[str, str]

    def dense(self, series: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """``series`` (one number per row) on DENSE points between each pair of rows, by the
        cubic through the four rows around them (fewer at the ends)."""
        x, xs, ys = self.values, [], []
        for i in range(len(x) - 1):
            lo = min(max(i - 1, 0), max(len(x) - 4, 0))
            near = slice(lo, lo + 4)
            scale = x[i + 1] - x[i]
            poly = np.polyfit((x[near] - x[i]) / scale, series[near], min(3, len(x[near]) - 1))
            t = np.linspace(0.0, 1.0, DENSE, endpoint=False)
            xs.append(x[i] + t * scale)
            ys.append(np.polyval(poly, t))
        return np.append(np.concatenate(xs), x[-1]), np.append(np.concatenate(ys), series[-1])

    def derivative(self, series: np.ndarray, x: float) -> float:
        """d series / d parameter at ``x``: the cubic through the four rows nearest it."""
        near = np.sort(np.argsort(np.abs(self.values - x))[:4])
        scale = float(np.ptp(self.values[near]))
        poly = np.polyfit((self.values[near] - x) / scale, series[near], len(near) - 1)
        return float(np.polyval(np.polyder(poly), 0.0) / scale)

    def land(self, value: float) -> dict:
        """The gait exactly at parameter ``value``, by continuation from the printed gait:
        its parameters, mean speed, upright state and the branch's cadence and step length."""
        gait = self.start
        start = printed_value(self.row, self.parameter)
        if value == start:
            return gait_point(gait)
        bounds = (min(start, value), max(start, value))
        direction = 1 if value > start else -1
        branch = continue_branch(gait, self.parameter, bounds, direction=direction)
        if branch.stop != "bound":
            raise ValueError(f"no gait at {self.parameter} = {value:g}: {branch.stop_message}")
        params, speed = branch.params_at(len(branch.values) - 1)
        L, theta_dot = branch.unknowns[-1]
        return dict(
            params=params,
            speed=speed,
            L=float(L),
            theta_dot=float(theta_dot),
            cadence=float(1.0 / branch.half_period[-1]),
            step_length=float(branch.step_length[-1]),
        )


def gait_point(gait) -> dict:
    """A solved gait as a point: its parameters, mean speed, upright state, cadence and step
    length."""
    return dict(
        params=gait.params,
        speed=gait.speed_requested,
        L=gait.initial_L,
        theta_dot=gait.initial_theta_dot,
        cadence=gait.cadence,
        step_length=gait.step_length,
    )


def trace(row, start, parameter: str, lo: float, hi: float) -> Trace:
    """``row``'s branch in ``parameter`` over [lo, hi] from its printed ``start`` gait (the
    special points' rows left out: the regular rows carry the interpolants)."""
    centre = printed_value(row, parameter)
    pieces, stops = [], []
    for direction, bounds in ((-1, (lo, centre)), (1, (centre, hi))):
        if bounds[0] >= bounds[1]:
            stops.append("bound")
            continue
        branch = continue_branch(
            start,
            parameter,
            bounds,
            direction=direction,
            ds=DS_MAX,
            ds_max=DS_MAX,
            max_points=2000,
        )
        regular = branch.point_kind == ""
        values = branch.values[regular]
        bad = np.flatnonzero(np.diff(direction * values) <= 0)
        end = len(values) if bad.size == 0 else int(bad[0]) + 1
        stops.append(branch.stop if bad.size == 0 else "fold")
        part = [
            values,
            branch.unknowns[regular],
            1.0 / branch.half_period[regular],
            branch.step_length[regular],
        ]
        part = [a[:end] if direction > 0 else a[:end][::-1] for a in part]
        pieces.append(part)
    if len(pieces) == 2:  # the printed gait is the first row of both sides: once
        pieces[0] = [a[:-1] for a in pieces[0]]
    values, unknowns, cadence, step = (np.concatenate(a) for a in zip(*pieces))
    return Trace(row, start, parameter, values, unknowns, cadence, step, tuple(stops))


def signature(point: dict) -> dict[str, float]:
    """The measures of the gait at a landed ``point`` (Trace.land), from one half cycle
    simulated from its upright state: SIGNATURE's (the trough: the least Fy between the
    largest of each half of stance), and the mass's forward velocity at the upright start
    and at heel strike (m/s)."""
    half = simulate(point["params"], point["L"], point["theta_dot"], dt_out=DT_OUT)
    if half.outcome.name != "OK":
        raise ValueError(f"the landed gait does not simulate: {half.outcome.message}")
    data = half.trajectory
    heel_strike = int(np.flatnonzero(data["phase"] == 1)[0])  # the event row, t = t_td
    forces = measures.peak_forces_bw(half, point["params"].body_weight)
    stance = measures.stance(half)
    fy, first = stance["fy"] / point["params"].body_weight, stance["percent"] <= 50.0
    peaks = sorted(
        (int(np.argmax(np.where(first, fy, -np.inf))), int(np.argmax(np.where(first, -np.inf, fy))))
    )
    return dict(
        cadence=measures.cadence(half),
        step_length=half.step_length,
        double_support_time=measures.double_support_time(half),
        double_support_percent=100.0
        * measures.double_support_time(half)
        / measures.stance_time(half),
        stance_time=measures.stance_time(half),
        peak_fy_bw=forces["peak_fy_bw"],
        trough_fy_bw=float(fy[peaks[0] : peaks[1] + 1].min()),
        min_fx_bw=forces["min_fx_bw"],
        total_energy=measures.total_energy(point["params"], point["L"], point["theta_dot"], 0.0),
        upright_speed=float(data["x_dot"][0]),
        touchdown_speed=float(data["x_dot"][heel_strike]),
    )


def _crossing(x: np.ndarray, y: np.ndarray, target: float) -> float | None:
    """The first x where the sampled y reaches ``target`` (linear between samples), or None."""
    side = np.sign(y - target)
    hits = np.flatnonzero(side[:-1] * side[1:] <= 0)
    if hits.size == 0:
        return None
    i = int(hits[0])
    if y[i + 1] == y[i]:
        return float(x[i])
    return float(x[i] + (target - y[i]) * (x[i + 1] - x[i]) / (y[i + 1] - y[i]))


def _secant(tr: Trace, residual, x0: float, slope: float) -> tuple[float, dict]:
    """Refine a root of ``residual(point)`` near parameter ``x0`` by secant steps, each a
    point landed on exactly; the first step uses ``slope`` (the interpolant's).  Returns
    (parameter, its landed point)."""
    x, point = x0, tr.land(x0)
    f = residual(point)
    for _ in range(SECANT_STEPS):
        if abs(f) < SECANT_TOL:
            break
        x_new = x - f / slope
        point_new = tr.land(x_new)
        f_new = residual(point_new)
        if f_new != f:
            slope = (f_new - f) / (x_new - x)
        x, point, f = x_new, point_new, f_new
    return x, point


def _root(tr: Trace, series: np.ndarray, target: float, residual) -> tuple[float, dict] | None:
    """Where ``series`` along the trace reaches ``target``: the interpolant's crossing,
    refined on landed points by ``residual``; None where the branch never reaches it."""
    xs, ys = tr.dense(series)
    x0 = _crossing(xs, ys, target)
    if x0 is None:
        return None
    i = min(int(np.searchsorted(xs, x0)), len(xs) - 1)
    slope = float((ys[i] - ys[i - 1]) / (xs[i] - xs[i - 1]))
    return _secant(tr, residual, x0, slope)


def _band(xs: np.ndarray, ys: np.ndarray, centre: float) -> tuple[float, float] | None:
    """The x interval of the dense samples where ys is within ROUNDING of ``centre``, its
    ends interpolated linearly to where ys crosses the band's edge; None where it never is."""
    inside = np.abs(ys - centre) <= ROUNDING
    if not inside.any():
        return None
    ends = []
    for i, j in ((int(np.argmax(inside)), -1), (len(inside) - 1 - int(np.argmax(inside[::-1])), 1)):
        k = i + j
        if 0 <= k < len(xs) and not inside[k]:
            edge = centre + np.sign(ys[k] - centre) * ROUNDING
            ends.append(_crossing(xs[[i, k]], ys[[i, k]], edge))
        else:
            ends.append(float(xs[i]))
    return min(ends), max(ends)


def _window(tr: Trace) -> tuple[float, float] | None:
    """The parameter interval along the trace where cadence and step length both round to
    the printed digits (within ROUNDING), on the interpolants; None where there is none."""
    xs, cadence = tr.dense(tr.cadence)
    _, step = tr.dense(tr.step_length)
    bands = [_band(xs, cadence, tr.row.cadence), _band(xs, step, tr.row.step_length)]
    if None in bands:
        return None
    lo, hi = max(b[0] for b in bands), min(b[1] for b in bands)
    return (lo, hi) if lo <= hi else None


def _deltas(fit: dict, base: dict) -> dict:
    """Each SIGNATURE measure at a fit less the printed gait's."""
    return {name: fit[name] - base[name] for name in SIGNATURE}


def _misfit(row, point: dict) -> dict:
    """Cadence and step length of a landed ``point`` less the printed ones."""
    return dict(
        d_cadence=point["cadence"] - row.cadence, d_step=point["step_length"] - row.step_length
    )


def _cadence_residual(row):
    return lambda point: point["cadence"] - row.cadence


def row_fit(h: Hypothesis, tr: Trace, base: dict) -> dict:
    """One row under ``h``: the slope d cadence / d value at the printed value, the value
    whose cadence is the printed one (None where the branch does not reach it), the misfit
    and signature there, the rounding window and, with ``h.probe``, the probe's misfit."""
    row = tr.row
    printed = printed_value(row, h.parameter)
    dp = h.to_parameter(row, 1.0) - h.to_parameter(row, 0.0)  # d parameter / d value
    out = dict(
        speed=row.speed,
        printed=h.to_value(row, printed),
        slope=tr.derivative(tr.cadence, printed) * dp,
        stops=tr.stops,
        branch=_branch_data(h, tr),
        window=None,
        fit=None,
    )
    window = _window(tr)
    if window is not None:
        out["window"] = sorted(h.to_value(row, x) for x in window)
    found = _root(tr, tr.cadence, row.cadence, _cadence_residual(row))
    if found is not None:
        x, point = found
        sig = signature(point)
        out["fit"] = dict(
            value=h.to_value(row, x),
            parameter=x,
            **_misfit(row, point),
            signature=sig,
            delta=_deltas(sig, base),
        )
    if h.probe is not None:
        out["probe"] = dict(value=h.probe, **_misfit(row, tr.land(h.to_parameter(row, h.probe))))
    return out


def shared_fit(h: Hypothesis, traces: list[Trace], bases: list[dict]) -> dict:
    """One value of ``h`` for all rows: the minimiser of sum over rows of ((cadence -
    printed) / ROUNDING)^2 + ((step - printed) / ROUNDING)^2 on the branches' interpolants
    (the rows' dense points, a parabola through the least and its neighbours), landed on
    for each row; the misfit left, each row's signature there, and whether the rows'
    rounding windows share a value."""
    curves = []
    for tr in traces:
        xs, cadence = tr.dense(tr.cadence)
        _, step = tr.dense(tr.step_length)
        values = np.array([h.to_value(tr.row, x) for x in xs])
        order = np.argsort(values)
        curves.append((values[order], cadence[order], step[order], tr.row))
    lo, hi = max(c[0][0] for c in curves), min(c[0][-1] for c in curves)
    grid = np.unique(np.concatenate([c[0] for c in curves]))
    grid = grid[(grid >= lo) & (grid <= hi)]
    total = sum(
        ((np.interp(grid, v, cad) - row.cadence) / ROUNDING) ** 2
        + ((np.interp(grid, v, step) - row.step_length) / ROUNDING) ** 2
        for v, cad, step, row in curves
    )
    best = float(grid[int(np.argmin(total))])
    k = int(np.argmin(total))
    if 0 < k < len(grid) - 1:  # the parabola's vertex through the least and its neighbours
        x3, y3 = grid[k - 1 : k + 2], total[k - 1 : k + 2]
        a, b, _ = np.polyfit(x3 - grid[k], y3, 2)
        best = float(grid[k] - b / (2 * a)) if a > 0 else best
    rows = []
    for tr, base in zip(traces, bases):
        point = tr.land(h.to_parameter(tr.row, best))
        sig = signature(point)
        rows.append(
            dict(
                speed=tr.row.speed,
                **_misfit(tr.row, point),
                signature=sig,
                delta=_deltas(sig, base),
            )
        )
    misfit = sum((r["d_cadence"] / ROUNDING) ** 2 + (r["d_step"] / ROUNDING) ** 2 for r in rows)
    return dict(value=best, misfit=misfit, rows=rows)


def _common(windows) -> list[float] | None:
    """The values inside every row's window, or None."""
    if any(w is None for w in windows):
        return None
    lo, hi = max(w[0] for w in windows), min(w[1] for w in windows)
    return [lo, hi] if lo <= hi else None


def _gap(windows) -> float | None:
    """How far apart the rows' windows are (the largest lower end less the smallest upper
    end; <= 0: they share a value), or None where a row has none."""
    if any(w is None for w in windows):
        return None
    return max(w[0] for w in windows) - min(w[1] for w in windows)


def _branch_data(h: Hypothesis, tr: Trace) -> dict:
    """A trace's rows for the JSON and the figure: the value, cadence and step length."""
    return dict(
        value=[h.to_value(tr.row, x) for x in tr.values],
        cadence=tr.cadence.tolist(),
        step_length=tr.step_length.tolist(),
    )


def hypothesis_study(h: Hypothesis, starts, bases) -> dict:
    """Every row's branch in ``h.parameter`` over ``h.bounds``, its fit, and the shared fit."""
    traces = [
        trace(row, gait, h.parameter, *(h.to_parameter(row, b) for b in h.bounds))
        for row, gait in zip(paper.TABLE1, starts)
    ]
    rows = [row_fit(h, tr, base) for tr, base in zip(traces, bases)]
    windows = [r["window"] for r in rows]
    out = dict(
        key=h.key,
        label=h.label,
        parameter=h.parameter,
        symbol=h.symbol,
        unit=h.unit,
        kind=h.kind,
        shared=h.shared,
        bounds=list(h.bounds),
        rows=rows,
        common_window=_common(windows),
        window_gap=_gap(windows),
    )
    if h.shared:
        out["shared_fit"] = shared_fit(h, traces, bases)
        if out["window_gap"] is not None:
            out["nearest"] = _nearest(h, traces, windows)
    return out


def _nearest(h: Hypothesis, traces: list[Trace], windows) -> dict:
    """The value nearest to rounding every row (the middle of the rows' windows' overlap, or
    of their gap), landed on for each row: the largest misfit there in units of ROUNDING."""
    value = 0.5 * (max(w[0] for w in windows) + min(w[1] for w in windows))
    misfits = [_misfit(tr.row, tr.land(h.to_parameter(tr.row, value))) for tr in traces]
    worst = max(max(abs(m["d_cadence"]), abs(m["d_step"])) for m in misfits)
    return dict(value=value, rows=misfits, worst=worst / ROUNDING)


def speed_definition_study(section: str, starts, bases) -> dict:
    """(b): the printed speed read as the mass's forward velocity at ``section`` ("upright":
    the start of the half cycle, the shooter's section; "touchdown": heel strike) instead of
    the mean speed.  Each row's branch in the mean speed, the mean speed at which the section
    speed is the printed one, and the misfit and signature there."""
    key = f"{section}_speed"
    rows = []
    for row, gait, base in zip(paper.TABLE1, starts, bases):
        tr = trace(row, gait, "speed", 0.8 * row.speed, 1.3 * row.speed)
        section_speed = np.array([signature(_row_point(tr, i))[key] for i in range(len(tr.values))])
        found = _root(tr, section_speed, row.speed, _section_residual(key, row.speed))
        entry = dict(
            speed=row.speed,
            printed_section_speed=base[key],
            stops=tr.stops,
            reached=[float(tr.values[0]), float(tr.values[-1])],
            branch=dict(
                mean_speed=tr.values.tolist(),
                cadence=tr.cadence.tolist(),
                section_speed=section_speed.tolist(),
            ),
            fit=None,
        )
        if found is not None:
            x, point = found
            sig = signature(point)
            entry["fit"] = dict(
                mean_speed=x, **_misfit(row, point), signature=sig, delta=_deltas(sig, base)
            )
        rows.append(entry)
    return dict(section=section, rows=rows)


def _section_residual(key: str, speed: float):
    """The section speed of a landed point less ``speed`` (m/s)."""
    return lambda point: signature(point)[key] - speed


def _row_point(tr: Trace, i: int) -> dict:
    """Row ``i`` of a trace as a point (its parameters, speed and upright state)."""
    x = float(tr.values[i])
    params, speed = tr.start.params, tr.start.speed_requested
    if tr.parameter == "speed":
        speed = x
    else:
        params = replace(params, **{tr.parameter: x})
    L, theta_dot = tr.unknowns[i]
    return dict(
        params=params,
        speed=speed,
        L=float(L),
        theta_dot=float(theta_dot),
        cadence=float(tr.cadence[i]),
        step_length=float(tr.step_length[i]),
    )


def residual_study() -> dict:
    """Every hypothesis on the three Table 1 rows (the JSON of table1_residual.json)."""
    starts = [printed_gait(row) for row in paper.TABLE1]
    for row, gait in zip(paper.TABLE1, starts):
        if not gait.converged:
            raise ValueError(f"no gait at Table 1's {row.speed} m/s: {gait.failure_message}")
    bases = [signature(gait_point(gait)) for gait in starts]
    baseline = [
        dict(
            speed=row.speed,
            paper_cadence=row.cadence,
            paper_step=row.step_length,
            **_misfit(row, base),
            signature=base,
        )
        for row, base in zip(paper.TABLE1, bases)
    ]
    return dict(
        rounding=ROUNDING,
        units=SIGNATURE,
        baseline=baseline,
        hypotheses=[hypothesis_study(h, starts, bases) for h in HYPOTHESES],
        speed_definitions=[speed_definition_study(s, starts, bases) for s in SECTIONS],
    )


def _plain(value):
    """``value`` with numpy scalars and tuples as JSON types."""
    if isinstance(value, dict):
        return {k: _plain(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [_plain(v) for v in value]
    if isinstance(value, (np.floating, np.integer)):
        return value.item()
    return value


def write_json(study: dict, path: Path) -> None:
    path.write_text(json.dumps(_plain(study), indent=1) + "\n")
