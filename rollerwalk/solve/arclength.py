"""Pseudo-arclength continuation of a gait family in one parameter, with its bifurcations
(the method and its checks: docs/continuation.md).

The gait solves r(u, lambda) = 0 (core/shooting.py: r = (L2(tf) - L, theta2_dot(tf) - theta_dot,
L2_dot(tf) [- L_dot], mean speed - v)), u the shooter's unknowns: (L, theta_dot) at the
upright start for the paper's walk or run (four consistent residuals, rank 2), or (L,
theta_dot, L_dot, the solved actuator) for the damped, actuated leg (the square shooter,
solve/actuated.py).  In scaled variables y = (u, lambda / scale) the branch is the curve
r(y) = 0; from a point y_k with unit tangent t_k (the null vector of dr/dy, oriented along
the branch) the next is

    predictor  y = y_k + ds t_k,
    corrector  Newton on  r(y) = 0,  t_k . (y - y_k) = ds

(each step solves the linear constraint exactly and the residual rows by least squares).
dr/dy is exact: the state columns and the parameter column come from one half cycle with
sensitivity columns (core/hybrid.py: R, K, Theta, omega, the actuator and damping) and the
speed enters r alone (dr/dv = (0, 0, 0, -1)).  The mass, height and gravity have no
sensitivity column: theirs is a central difference of residual-only half cycles
(DIFFERENCE_STEP), accurate to ~1e-5 relative, which slows Newton but moves no converged
point.

The step ds grows by GROW after a corrector that converged in EASY_ITERATIONS or fewer, and
halves after one that failed, turned the tangent by more than MAX_TURN, moved farther than
MAX_CORRECTION ds from the predictor, or reached a point whose half cycle without
sensitivities disagrees (GRAZE_TOL: an event met tangentially, where the family ends; a long
step across it lands on another family).  The branch ends at a
parameter bound (landed on exactly), after ``max_points`` points, or where the step falls
below ``ds_min``: the gait ends there, and the last failure says how (take-off, the spring at
slack length at the start, a graze, ...).

Special points, each where a test function changes sign between two points, refined by the
Illinois (regula falsi) method on the arclength between them, every trial a corrected point:

    fold            the tangent's parameter component d lambda / ds,
    flip            Re prod (1 + mu) over the non-trivial multipliers (one through -1),
    Neimark-Sacker  Re prod_{i<j} (mu_i mu_j - 1) over them, kept where the pair with
                    mu_i mu_j = 1 is complex (a real pair there is a neutral saddle, no
                    bifurcation).

The non-trivial multipliers are stability.py's: all but the trivial +1 of a conservative gait,
all three of the damped, actuated leg's.

Branch switching at a flip (:func:`switch_branch`): the same continuation of the stride
problem over two half cycles (solve/stride.py: unknowns (L, theta_dot, L_dot[, a]), r = (the
state two half cycles later - the start, the stride's mean speed - v)), which the symmetric
gaits solve too, started at a small amplitude from the flip along the half-cycle map's
eigenvector for -1, made orthogonal to the symmetric branch's tangent.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace
from itertools import combinations

import numpy as np

from ..core.outcomes import Outcome
from ..generated import layout as lay
from ..model.parameters import ModelParameters, ParameterError, check_count, check_rtol
from .actuated import sensitivity_run
from .integration import accepts_integrator
from .periodic import RESIDUAL_TOL
from .records import Gait, gait_code
from .sensitivity import ACTUATION_FIELDS, FIELD_SCALE, FIELDS
from .stability import floquet_multipliers, is_stable

#: ModelParameters fields without a sensitivity column: their column of dr/dy is a central
#: difference of residual-only half cycles, DIFFERENCE_STEP apart (scaled units) either side.
DIFFERENCED = ("mass", "height", "gravity")
DIFFERENCE_STEP = 1e-5
#: Parameters a branch can follow: the ModelParameters fields with exact sensitivity
#: columns, the mean speed (m/s), and DIFFERENCED.  The actuation fields need an actuator
#: solved.
PARAMETERS = (*FIELDS, "speed", *DIFFERENCED)
#: Corrector: Newton iterations at most; a point reached in EASY_ITERATIONS or fewer lets the
#: step grow by GROW (up to ``ds_max``), a failed one halves it.
MAX_CORRECTOR = 8
EASY_ITERATIONS = 3
GROW = 1.5
#: Largest angle (rad) between successive tangents, and largest corrector move relative to
#: the step: more is a step too long for the curve, or a jump onto another family across a
#: graze (seen at ds 0.2: a move of 0.17 ds onto a walk with another touchdown), retried
#: shorter.
MAX_TURN = 0.4
MAX_CORRECTION = 0.1
#: Refinement of a special point: Illinois iterations at most, and the arclength bracket
#: (scaled units) at which it stops.
MAX_REFINE = 40
REFINE_TOL = 1e-10
#: Imaginary part below which the multiplier pair at mu_i mu_j = 1 counts as real (a neutral
#: saddle, not a Neimark-Sacker point).
REAL_PAIR_TOL = 1e-7
#: A point whose residual from a half cycle without sensitivities exceeds this (mixed SI
#: units; ~1e-9 apart elsewhere, ~1e-2 past a graze) has an event met tangentially.
GRAZE_TOL = 1e-6
#: Most continuation steps of one branch.
MAX_POINTS = 100_000
GRAZING = (
    "an event is met tangentially (the half cycles with and without sensitivities disagree): "
    "the family of gaits ends at a grazing"
)
#: Special point kinds, in the order of their test functions.
KINDS = ("fold", "flip", "neimark_sacker")
#: The state rows of the section map: (L, theta_dot, L_dot).
_ROWS = [lay.SS_L, lay.SS_THETA_DOT, lay.SS_L_DOT]


@dataclass(frozen=True)
class SpecialPoint:
    """A located bifurcation: ``kind`` (KINDS), its row ``index`` in the Branch's arrays,
    the parameter ``value`` (field units), the gait's ``unknowns`` and ``multipliers``
    there, the test function's value there and the final arclength bracket (scaled)."""

    kind: str
    index: int
    value: float
    unknowns: np.ndarray
    multipliers: np.ndarray
    test: float
    bracket: float


@dataclass(frozen=True)
class Branch:
    """A traced branch of gaits of ``params`` with ``parameter`` varied (``speed``: the mean
    speed in m/s where the parameter is another), in arclength order with the special points
    among the rows (``special`` says which).  ``stop``: why it ended, "bound" (landed on
    one), "max_points", "domain" (the parameter left the model's domain) or the Outcome
    name (lower case) of the last failed half cycle where the gait ends; ``stop_message``
    explains it."""

    parameter: str
    params: ModelParameters
    speed: float
    kind: str
    solved_for: str | None
    #: 1: the symmetric gait (the half cycle repeats); 2: a period-two stride (switch_branch)
    halves: int
    bounds: tuple[float, float]  # of the parameter, field units
    rtol: float
    unknown_names: tuple[str, ...]
    scale: float  # the parameter's scale in the arclength (field units)
    values: np.ndarray  # (n,) the parameter, field units (angle deg, speed m/s)
    unknowns: np.ndarray  # (n, len(unknown_names))
    arclength: np.ndarray  # (n,) pseudo-arclength from the start, scaled units
    tangent_parameter: np.ndarray  # (n,) d(parameter / scale) / ds
    multipliers: np.ndarray  # (n, 3) complex, stability.py's order, of the map over ``halves``
    stable: np.ndarray  # (n,) bool
    half_period: np.ndarray  # (n,) s, the mean over the ``halves`` half cycles
    step_length: np.ndarray  # (n,) m, the mean over them
    residual_norm: np.ndarray  # (n,)
    point_kind: np.ndarray  # (n,) "" or the special point's kind
    special: tuple[SpecialPoint, ...]
    stop: str
    stop_message: str

    def params_at(self, index: int) -> tuple[ModelParameters, float]:
        """(ModelParameters, speed in m/s) of row ``index``: the varied parameter and a
        solved actuator at that row's values."""
        changes = {} if self.solved_for is None else {self.solved_for: self.unknowns[index, 3]}
        return _at(self.params, self.speed, self.parameter, self.values[index], changes)

    def to_frame(self):
        """The branch as a pandas DataFrame, a row per point: the parameter, the unknowns,
        arclength, tangent_parameter, each multiplier's real and imaginary part (mu1_re,
        mu1_im, ...), stable, half_period, step_length, residual_norm, point_kind."""
        import pandas as pd

        columns = {self.parameter: self.values}
        columns.update(zip(self.unknown_names, self.unknowns.T))
        columns.update(arclength=self.arclength, tangent_parameter=self.tangent_parameter)
        for k in range(self.multipliers.shape[1]):
            columns[f"mu{k + 1}_re"] = self.multipliers[:, k].real
            columns[f"mu{k + 1}_im"] = self.multipliers[:, k].imag
        columns.update(
            stable=self.stable,
            half_period=self.half_period,
            step_length=self.step_length,
            residual_norm=self.residual_norm,
            point_kind=self.point_kind,
        )
        return pd.DataFrame(columns)


def _at(params, speed, parameter, value, changes):
    """(params, speed) with ``parameter`` at ``value`` and the fields ``changes`` set."""
    changes = dict(changes)
    if parameter == "speed":
        speed = float(value)
    else:
        changes[parameter] = float(value)
    return replace(params, **changes), speed


@dataclass
class _Point:
    """One corrected point: scaled y = (unknowns, parameter / scale), r, dr/dy, its tangent
    (set once oriented), multipliers and measures."""

    y: np.ndarray
    r: np.ndarray
    jac: np.ndarray
    monodromy: np.ndarray  # (3, 3) d(L, theta_dot, L_dot) over the halves / d their start
    multipliers: np.ndarray
    half_period: float
    step_length: float
    tangent: np.ndarray | None = None


class _System:
    """r(y) and dr/dy of a limit-cycle problem over ``halves`` half cycles (1: the symmetric
    gait; 2: a period-two stride, solve/stride.py's residual) with one parameter free, y
    scaled.  The unknowns: (L, theta_dot) of the paper's symmetric gait (L_dot = 0), with
    L_dot where the stride need not be symmetric or the leg is damped, then a solved
    actuator."""

    def __init__(self, params, speed, kind, solved, parameter, scale, rtol, halves=1):
        self.params, self.speed, self.kind, self.solved = params, speed, kind, solved
        self.parameter, self.rtol, self.halves = parameter, rtol, halves
        self.code = gait_code(self.kind)
        self.n_state = 2 if self.solved is None and halves == 1 else 3
        columns = [] if self.solved is None else [FIELDS.index(self.solved)]
        if parameter in FIELDS:
            columns.append(FIELDS.index(parameter))
        self.pcols = np.array(columns, dtype=np.int64)
        self.ncol = 3 + self.pcols.size  # the sensitivity run's: (L, theta_dot, L_dot), then p
        self.n = self.n_state + (self.solved is not None)
        self.scale = np.ones(self.n + 1)
        self.scale[-1] = scale
        self.names = ("L", "theta_dot", "L_dot")[: self.n_state] + (
            () if self.solved is None else (self.solved,)
        )

    def _run(self, y, sensitivities: bool):
        """The ``halves`` half cycles from y (with this problem's sensitivity columns, or
        none), chained as solve/actuated.py's ReturnMap: (d(state after them, mean speed) /
        d(columns) (4, ncol), r, the time and distance they take), or (failure name,
        message) where one fails."""
        x = y * self.scale
        changes = {} if self.solved is None else {self.solved: x[3]}
        try:
            params, speed = _at(self.params, self.speed, self.parameter, x[-1], changes)
        except ParameterError as error:
            return "domain", str(error)
        p = params.to_array()
        x0 = np.zeros(lay.N_SS)
        x0[_ROWS[: self.n_state]] = x[: self.n_state]
        ncol = self.ncol if sensitivities else 0
        pcols = self.pcols if sensitivities else self.pcols[:0]
        state, d_x = x0, np.eye(3, ncol)
        time, step, d_time, d_step = 0.0, 0.0, np.zeros(ncol), np.zeros(ncol)
        for _ in range(self.halves):
            run = sensitivity_run(p, state, pcols, ncol, self.code, self.rtol)
            outcome, x_final, summary, phi, step_grad, time_grad = run
            if outcome != lay.OUT_OK:
                return Outcome(outcome).name.lower(), Outcome(outcome).message
            time += summary[lay.SUM_T_FINAL]
            step += summary[lay.SUM_STEP_LENGTH]
            if ncol:
                chain = np.eye(ncol)  # d(this half's start, parameters) / d(columns)
                chain[:3] = d_x
                d_time, d_step = d_time + time_grad @ chain, d_step + step_grad @ chain
                d_x = phi[_ROWS] @ chain
            state = np.zeros(lay.N_SS)
            state[_ROWS] = x_final[_ROWS]
        full = np.vstack([d_x, (d_step * time - step * d_time) / time**2])
        r = np.append(state[_ROWS] - x0[_ROWS], step / time - speed)
        return full, r, time, step

    def grazes(self, point: _Point) -> bool:
        """Whether the half cycles without sensitivities, which step differently, miss the
        point's residual by more than GRAZE_TOL: an event met tangentially (the swing roller
        grazing the ground), where the gait ends."""
        run = self._run(point.y, False)
        return isinstance(run[0], str) or float(np.linalg.norm(run[1])) > GRAZE_TOL

    def __call__(self, y) -> _Point | tuple[str, str]:
        """The point at y, or (failure name, message) where a half cycle fails."""
        run = self._run(y, True)
        if isinstance(run[0], str):
            return run
        full, r, time, step = run
        jac = np.zeros((lay.N_RESIDUALS, self.n + 1))
        jac[:, : self.n_state] = full[:, : self.n_state]
        jac[:3, : self.n_state] -= np.eye(3)[:, : self.n_state]
        if self.solved is not None:
            jac[:, self.n_state] = full[:, 3]
        if self.parameter == "speed":
            jac[lay.RES_SPEED, -1] = -1.0
        elif self.parameter in DIFFERENCED:
            offset = np.zeros(y.size)
            offset[-1] = DIFFERENCE_STEP
            ahead, behind = self._run(y + offset, False), self._run(y - offset, False)
            for side in (ahead, behind):
                if isinstance(side[0], str):
                    return side
            jac[:, -1] = (ahead[1] - behind[1]) / (2 * DIFFERENCE_STEP * self.scale[-1])
        else:
            jac[:, -1] = full[:, -1] * FIELD_SCALE[self.parameter]
        monodromy = full[:3, :3]
        section = np.zeros((lay.N_SS, 3))  # floquet_multipliers reads the _ROWS of a phi
        section[_ROWS] = monodromy
        multipliers = floquet_multipliers(section, conservative=self.solved is None)
        return _Point(
            y,
            r,
            jac * self.scale,
            monodromy,
            multipliers,
            float(time) / self.halves,
            float(step) / self.halves,
        )

    def nontrivial(self, multipliers: np.ndarray) -> np.ndarray:
        """The multipliers that count for stability (stability.py)."""
        return multipliers[1:] if self.solved is None else multipliers

    def tests(self, point: _Point) -> np.ndarray:
        """The test functions (KINDS' order) at an oriented point."""
        mu = self.nontrivial(point.multipliers)
        flip = np.prod(1.0 + mu).real
        sacker = np.prod([a * b - 1.0 for a, b in combinations(mu, 2)]).real
        return np.array([point.tangent[-1], flip, sacker])

    def complex_pair(self, multipliers: np.ndarray) -> bool:
        """Whether the non-trivial pair closest to mu_i mu_j = 1 is complex."""
        a, _ = min(
            combinations(self.nontrivial(multipliers), 2), key=lambda m: abs(m[0] * m[1] - 1)
        )
        return abs(a.imag) > REAL_PAIR_TOL


def _correct(system: _System, y: np.ndarray, a: np.ndarray, b: float):
    """Newton from y on r(y) = 0 with the linear constraint a . y = b (kept exactly: each step
    lies in a's orthogonal complement, least squares on the residual rows).  Returns
    (_Point, iterations) or (None, (failure name, message))."""
    basis = np.linalg.svd(a.reshape(1, -1))[2][1:].T  # orthonormal basis of a's complement
    y = y + a * (b - a @ y) / (a @ a)
    previous = math.inf
    for iteration in range(MAX_CORRECTOR + 1):
        point = system(y)
        if not isinstance(point, _Point):
            return None, point
        norm = float(np.linalg.norm(point.r))
        if norm < RESIDUAL_TOL:
            return point, iteration
        if norm >= previous or iteration == MAX_CORRECTOR:
            break
        previous = norm
        y = y + basis @ np.linalg.lstsq(point.jac @ basis, -point.r, rcond=None)[0]
    return None, ("not_converged", "the corrector did not converge")


def _oriented(point: _Point, previous: np.ndarray) -> _Point:
    """``point`` with its tangent: dr/dy's null vector, on ``previous``'s side."""
    tangent = np.linalg.svd(point.jac)[2][-1]
    point.tangent = tangent if tangent @ previous >= 0 else -tangent
    return point


def _refine(system: _System, start: _Point, end: float, k: int, f_start, f_end):
    """The zero of test function ``k`` on the arclength (0, ``end``) from ``start``, where it
    changes sign from f_start to f_end: Illinois steps, each a corrected point.  Returns
    (_Point, test value, bracket) or None where a corrector fails."""
    lo, hi, f_lo, f_hi, side = 0.0, end, f_start, f_end, 0
    found = None
    for _ in range(MAX_REFINE):
        sigma = (lo * f_hi - hi * f_lo) / (f_hi - f_lo)
        point, _ = _correct(
            system, start.y + sigma * start.tangent, start.tangent, start.tangent @ start.y + sigma
        )
        if point is None:
            return found
        f = system.tests(_oriented(point, start.tangent))[k]
        if f * f_hi > 0:
            hi, f_hi = sigma, f
            f_lo = f_lo / 2 if side == 1 else f_lo
            side = 1
        else:
            lo, f_lo = sigma, f
            f_hi = f_hi / 2 if side == -1 else f_hi
            side = -1
        found = point, float(f), hi - lo
        if hi - lo < REFINE_TOL or f == 0.0:
            break
    return found


@accepts_integrator
def continue_branch(
    gait: Gait,
    parameter: str,
    bounds: tuple[float, float],
    *,
    direction: int = 1,
    ds: float = 0.01,
    ds_min: float = 1e-6,
    ds_max: float = 0.05,
    max_points: int = 200,
    scale: float | None = None,
    rtol: float = 1e-10,
) -> Branch:
    """Follow the branch of a converged ``gait`` (from :func:`rollerwalk.solve`) in
    ``parameter`` (PARAMETERS: a ModelParameters field in its units, angle in degrees, or
    "speed" in m/s), starting towards increasing (``direction`` 1) or decreasing (-1) values,
    within ``bounds`` (lo, hi) of the parameter.  The arclength measures the unknowns in SI
    units and the parameter in units of ``scale`` (default: its starting value, 1 where that
    is 0); ``ds``, ``ds_min`` and ``ds_max`` are the first, smallest and largest steps in
    them.  ``max_points`` bounds the continuation steps (special points come on top); every
    point is solved to the shooter's residual tolerance at integration tolerance ``rtol``.
    Returns the :class:`Branch`."""
    system, y, bounds = _checked(
        gait, parameter, bounds, direction, (ds, ds_min, ds_max), scale, rtol
    )
    max_points = check_count(max_points, "max_points", 1, MAX_POINTS)
    axis = np.zeros(y.size)
    axis[-1] = 1.0
    current, failure = _correct(system, y, axis, y[-1])
    if current is None:
        raise ValueError(f"the start gait does not solve at rtol {rtol:g}: {failure[1]}")
    _oriented(current, direction * axis)
    return _trace(system, current, bounds, (ds, ds_min, ds_max), max_points)


def switch_branch(
    branch: Branch,
    flip: SpecialPoint,
    *,
    amplitude: float = 1e-3,
    bounds: tuple[float, float] | None = None,
    ds: float = 0.01,
    ds_min: float = 1e-6,
    ds_max: float = 0.05,
    max_points: int = 200,
) -> Branch:
    """The period-two branch born at a ``flip`` point of a symmetric gait's ``branch``: the
    strides of solve/stride.py (unknowns (L, theta_dot, L_dot) at limb 1's upright[, the
    solved actuator]), traced from the stride at ``amplitude`` (scaled units) from the flip
    along the half-cycle map's eigenvector for -1, made orthogonal to the branch's own
    tangent (the period-one gaits solve the stride's problem too), within ``bounds`` (default
    the branch's).  Steps and ``max_points`` as for :func:`continue_branch`."""
    if branch.halves != 1 or flip.kind != "flip" or flip not in branch.special:
        raise ParameterError("switch_branch takes a flip point of a symmetric gait's branch")
    if not (isinstance(amplitude, (int, float)) and math.isfinite(amplitude) and amplitude > 0):
        raise ParameterError(f"amplitude must be a positive number, got {amplitude!r}")
    bounds = branch.bounds if bounds is None else tuple(float(b) for b in bounds)
    max_points = check_count(max_points, "max_points", 1, MAX_POINTS)
    fields = (branch.params, branch.speed, branch.kind, branch.solved_for, branch.parameter)
    symmetric = _System(*fields, branch.scale, branch.rtol)
    y = np.append(flip.unknowns, flip.value) / symmetric.scale
    at_flip = symmetric(y)
    if not isinstance(at_flip, _Point):
        raise ValueError(f"the flip point does not solve: {at_flip[1]}")
    values, vectors = np.linalg.eig(at_flip.monodromy)
    eigenvector = vectors[:, np.argmin(np.abs(values + 1.0))].real
    tangent = np.linalg.svd(at_flip.jac)[2][-1]
    stride = _System(*fields, branch.scale, branch.rtol, halves=2)
    if symmetric.n_state == 2:  # the stride's unknowns add L_dot = 0 of the symmetric gait
        y, tangent = (np.insert(v, 2, 0.0) for v in (y, tangent))
    direction = np.zeros(y.size)
    direction[:3] = eigenvector
    direction -= (direction @ tangent) * tangent
    direction /= np.linalg.norm(direction)
    start, failure = _correct(
        stride, y + amplitude * direction, direction, direction @ y + amplitude
    )
    if start is None:
        raise ValueError(f"no period-two stride found near the flip: {failure[1]}")
    _oriented(start, direction)
    return _trace(stride, start, bounds, _steps(ds, ds_min, ds_max), max_points)


def advance(system, current: _Point, step: float, land: tuple[int, float] | None = None):
    """One continuation step of arclength ``step`` from the oriented point ``current`` of
    ``system`` (a _System, or any r(y) with its dr/dy and ``grazes``): the predictor along its
    tangent, corrected on the hyperplane normal to it, or where ``land`` = (index, value) on
    y[index] = value; refused where the tangent turns by more than MAX_TURN, the corrector
    moves more than MAX_CORRECTION ``step``, or the point grazes.  Returns (the new oriented
    point, corrector iterations) or (None, (failure name, message))."""
    t = current.tangent
    predicted = current.y + step * t
    if land is None:
        new, used = _correct(system, predicted, t, t @ current.y + step)
    else:
        axis = np.zeros(t.size)
        axis[land[0]] = 1.0
        new, used = _correct(system, predicted, axis, land[1])
    if new is not None and (
        _oriented(new, t).tangent @ t < math.cos(MAX_TURN)
        or np.linalg.norm(new.y - predicted) > MAX_CORRECTION * step
    ):
        new, used = None, ("not_converged", "the corrector moved too far: a step too long")
    if new is not None and system.grazes(new):
        new, used = None, ("grazing", GRAZING)
    return new, used


def _trace(system: _System, current: _Point, bounds, steps, max_points: int) -> Branch:
    """The Branch from the oriented point ``current`` (its first row) within ``bounds`` (field
    units), with the steps (ds, ds_min, ds_max) and at most ``max_points`` points."""
    ds, ds_min, ds_max = steps
    lo, hi = (b / system.scale[-1] for b in bounds)
    parameter = system.parameter
    rows = [(current, 0.0, "")]
    special_tests = []
    stop = None
    s, steps = 0.0, 1
    while stop is None:
        if steps >= max_points:
            stop = "max_points", f"{max_points} points traced"
            break
        t, step, land = current.tangent, ds, None
        reach = current.y[-1] + ds * t[-1]
        landing = not lo <= reach <= hi and t[-1] != 0.0
        if landing:  # the bound is crossed: land on it
            bound = hi if reach > hi else lo
            step = (bound - current.y[-1]) / t[-1]
            if step <= 0.0:  # already on it, heading out
                stop = "bound", f"reached the bound {parameter} = {bound * system.scale[-1]:g}"
                break
            land = (current.y.size - 1, bound)
        new, used = advance(system, current, step, land)
        if new is None:
            ds /= 2
            if ds < ds_min:
                value = current.y[-1] * system.scale[-1]
                stop = used[0], f"the branch ends near {parameter} = {value:.10g}: {used[1]}"
            continue
        sigma = float(t @ (new.y - current.y))
        before, after = system.tests(current), system.tests(new)
        found = []
        for k in np.flatnonzero(before * after < 0):
            refined = _refine(system, current, sigma, k, before[k], after[k])
            if refined is None:
                continue
            point, test, bracket = refined
            if KINDS[k] == "neimark_sacker" and not system.complex_pair(point.multipliers):
                continue  # a neutral saddle
            found.append((float(t @ (point.y - current.y)), point, KINDS[k], test, bracket))
        for offset, point, kind, test, bracket in sorted(found, key=lambda f: f[0]):
            rows.append((point, s + offset, kind))
            special_tests.append((len(rows) - 1, test, bracket))
        s += sigma
        rows.append((new, s, ""))
        current, steps = new, steps + 1
        if landing:
            stop = "bound", f"reached the bound {parameter} = {new.y[-1] * system.scale[-1]:g}"
        elif used <= EASY_ITERATIONS:
            ds = min(GROW * ds, ds_max)
    return _branch(system, bounds, rows, special_tests, stop)


def _checked(gait, parameter, bounds, direction, steps, scale, rtol):
    """Validated inputs: (the _System, the start's scaled y, the scaled bounds)."""
    if not isinstance(gait, Gait) or not gait.converged:
        raise ValueError("continuation starts from a converged Gait (rollerwalk.solve)")
    if parameter not in PARAMETERS:
        raise ParameterError(f"parameter must be one of {', '.join(PARAMETERS)}, got {parameter!r}")
    if parameter in ACTUATION_FIELDS and gait.solved_for is None:
        raise ParameterError(
            f"continuation in {parameter} needs a gait of the damped, actuated leg solved with "
            "solve_for (the paper's shooter assumes the energy kept)"
        )
    if parameter == gait.solved_for:
        raise ParameterError(f"{parameter} is solved for the speed: it cannot be varied")
    if direction not in (1, -1):
        raise ParameterError(f"direction must be 1 or -1, got {direction!r}")
    _steps(*steps)
    start = gait.speed_requested if parameter == "speed" else getattr(gait.params, parameter)
    try:
        lo, hi = (float(b) for b in bounds)
    except (TypeError, ValueError):
        raise ParameterError(f"bounds must be (lo, hi), got {bounds!r}") from None
    if not (math.isfinite(lo) and math.isfinite(hi) and lo <= start <= hi and lo < hi):
        raise ParameterError(f"bounds must be finite with lo <= {start:g} <= hi, got {bounds!r}")
    scale = (abs(start) or 1.0) if scale is None else scale
    if not (isinstance(scale, (int, float)) and math.isfinite(scale) and scale > 0):
        raise ParameterError(f"scale must be a positive number, got {scale!r}")
    system = _System(
        gait.params,
        gait.speed_requested,
        gait.kind,
        gait.solved_for,
        parameter,
        float(scale),
        check_rtol(rtol),
    )
    x = [gait.initial_L, gait.initial_theta_dot]
    if gait.solved_for is not None:
        x += [gait.initial_L_dot, getattr(gait.params, gait.solved_for)]
    return system, np.array([*x, start]) / system.scale, (lo, hi)


def _steps(ds, ds_min, ds_max):
    """Validated (ds, ds_min, ds_max)."""
    for name, value in zip(("ds", "ds_min", "ds_max"), (ds, ds_min, ds_max)):
        if not (isinstance(value, (int, float)) and math.isfinite(value) and value > 0):
            raise ParameterError(f"{name} must be a positive number, got {value!r}")
    if not ds_min <= ds <= ds_max:
        raise ParameterError(f"need ds_min <= ds <= ds_max, got {ds_min}, {ds}, {ds_max}")
    return ds, ds_min, ds_max


def _branch(system: _System, bounds, rows, special_tests, stop) -> Branch:
    """The Branch record of the traced ``rows`` (point, arclength, kind)."""
    points = [row[0] for row in rows]
    x = np.array([p.y * system.scale for p in points])
    multipliers = np.array([p.multipliers for p in points])
    special = tuple(
        SpecialPoint(rows[i][2], i, float(x[i, -1]), x[i, :-1], multipliers[i], test, bracket)
        for i, test, bracket in special_tests
    )
    return Branch(
        parameter=system.parameter,
        params=system.params,
        speed=system.speed,
        kind=system.kind,
        solved_for=system.solved,
        halves=system.halves,
        bounds=tuple(bounds),
        rtol=system.rtol,
        unknown_names=system.names,
        scale=float(system.scale[-1]),
        values=x[:, -1],
        unknowns=x[:, :-1],
        arclength=np.array([row[1] for row in rows]),
        tangent_parameter=np.array([p.tangent[-1] for p in points]),
        multipliers=multipliers,
        stable=np.array(
            [is_stable(m, conservative=system.solved is None) for m in multipliers], dtype=bool
        ),
        half_period=np.array([p.half_period for p in points]),
        step_length=np.array([p.step_length for p in points]),
        residual_norm=np.array([np.linalg.norm(p.r) for p in points]),
        point_kind=np.array([row[2] for row in rows], dtype=object),
        special=special,
        stop=stop[0],
        stop_message=stop[1],
    )
