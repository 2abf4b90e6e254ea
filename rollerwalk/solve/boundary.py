"""Two-parameter boundary tracing: a codimension-1 point of a gait family (a flip, a second
multiplier through +1, a Neimark-Sacker point, a fold where the family ends, or an edge of the
walk's admissible starts) followed as a curve in the plane of two parameters
(docs/continuation.md, "Boundaries in a plane"), and where such a curve crosses a line.

With u the shooter's unknowns and y = (u, p1 / s1, p2 / s2), a boundary point solves

    F(y) = ( r(u, p1, p2),  g(u, p1, p2) ) = 0,

r the limit-cycle residuals of solve/arclength.py's _System and g the test function of the
boundary's kind, a polynomial in the monodromy M (smooth where eigenvalues meet), over the
non-trivial multipliers mu:

    flip            prod (1 + mu)               (a real multiplier at -1),
    plus_one        prod (mu - 1)               (a real multiplier at +1 beside the
                                                 trivial one of a conservative gait),
    neimark_sacker  prod_{i<j} (mu_i mu_j - 1)  (a complex pair on the unit circle),
    fold            det(Q^T dr/du)              (Q: an orthonormal basis of the range of
                                                 dr/d(u, p1), fixed during a step: zero where
                                                 the branch in p1 turns),
    slack_length    L0 - L - EDGE_MARGIN        (the start's spring slack at the upright),
    swing_ground    L - L0 cos(Theta) - EDGE_MARGIN  (the swing roller on the ground there;
                                                 both edges' exact lines are no admissible
                                                 start, so each is traced just inside).

dF/dy: the r rows are exact (the sensitivity columns of the one-parameter system, one
half cycle per parameter); the g row is a **central difference** of g, DIFFERENCE_STEP
(scaled units) either side in each unknown (g holds the monodromy or dr/du, whose
derivatives would be second-order sensitivities; an edge's g is of y alone).  The curve
F(y) = 0 is continued by arclength.py's predictor-corrector (``advance``: the same
corrector, step checks and graze test) with its step control, from a start corrected on the
one-parameter branch's value of p2, in both directions until each end leaves the box of
``bounds`` (landed on exactly), reaches ``max_points`` or the step falls below ``ds_min``
(the family or the boundary ends there).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from itertools import combinations
from types import SimpleNamespace

import numpy as np

from ..model.parameters import ParameterError, check_count
from .arclength import (
    DIFFERENCE_STEP,
    EASY_ITERATIONS,
    GROW,
    MAX_POINTS,
    PARAMETERS,
    REAL_PAIR_TOL,
    Branch,
    _at,
    _correct,
    _oriented,
    _Point,
    _steps,
    _System,
    advance,
    continue_branch,
)
from .gait import Gait
from .integration import accepts_integrator

#: Boundary kinds: the fold (where the family ends in the first parameter), the stability
#: boundaries, each with its test function of the monodromy, and the edges of the shooter's
#: admissible starts (EDGES), where a walk family ends without a fold.
KINDS = ("fold", "flip", "plus_one", "neimark_sacker", "slack_length", "swing_ground")
STABILITY = KINDS[1:4]
EDGES = KINDS[4:]
#: An edge is traced at this margin (m) inside it: its exact line is not an admissible start
#: (the spring slack at the upright, or the swing roller on the ground there).
EDGE_MARGIN = 1e-6
#: A multiplier counts as inside the unit circle below 1 - UNIT_TOL in modulus.
UNIT_TOL = 1e-6


def invariants(monodromy=None, multipliers=None) -> tuple[float, float, float]:
    """(trace, sum of principal 2 x 2 minors, determinant) of the 3 x 3 ``monodromy``, or the
    same of the ``multipliers`` (its eigenvalues): polynomials in the matrix, smooth where
    eigenvalues meet (a multiplier at +1 meets the trivial one; the eigenvalues there move
    with the square root of a perturbation)."""
    if monodromy is not None:
        trace = float(np.trace(monodromy))
        minors = (trace**2 - float(np.trace(monodromy @ monodromy))) / 2
        return trace, minors, float(np.linalg.det(monodromy))
    mu = np.asarray(multipliers)
    minors = sum(a * b for a, b in combinations(mu, 2))
    return float(mu.sum().real), float(minors.real), float(np.prod(mu).real)


def boundary_test(kind: str, trace: float, minors: float, det: float, conservative: bool):
    """The test function of ``kind`` (KINDS) from the monodromy's invariants, with
    p(z) = det(z I - M) = z^3 - trace z^2 + minors z - det.  Of a ``conservative`` gait (one
    multiplier 1): flip -p(-1) / 2 = prod (1 + mu), plus_one p'(1) = prod (mu - 1),
    neimark_sacker det - 1 = mu2 mu3 - 1, over the two non-trivial mu; otherwise over all
    three: flip det(I + M), plus_one det(M - I), neimark_sacker det(C2(M) - I) = prod_{i<j}
    (mu_i mu_j - 1) (C2: the second compound matrix, eigenvalues mu_i mu_j)."""
    if kind == "flip":
        value = 1 + trace + minors + det
        return value / 2 if conservative else value
    if kind == "plus_one":
        return 3 - 2 * trace + minors if conservative else det - 1 - minors + trace
    if conservative:
        return det - 1
    return -(1 - minors + det * trace - det**2)


def edge_margin(kind: str, params, L: float) -> float:
    """The start's margin (m) from an edge of EDGES, less EDGE_MARGIN: ``slack_length``
    L0 - L (the stance spring compressed at the upright, L0 = H - R), ``swing_ground``
    L - L0 cos(Theta) (the swing roller above the ground there); zero on the traced curve."""
    slack = params.height - params.radius
    if kind == "slack_length":
        return slack - L - EDGE_MARGIN
    return L - slack * math.cos(math.radians(params.angle)) - EDGE_MARGIN


def on_circle(kind: str, mu: np.ndarray) -> np.ndarray:
    """Which of ``mu`` the boundary of ``kind`` puts on the unit circle: the one nearest -1
    (flip) or +1 (plus_one), the pair with mu_i mu_j nearest 1 (neimark_sacker), none (a
    fold)."""
    mask = np.zeros(mu.size, dtype=bool)
    if kind == "fold" or kind in EDGES:
        return mask
    if kind == "neimark_sacker":
        i, j = min(combinations(range(mu.size), 2), key=lambda p: abs(mu[p[0]] * mu[p[1]] - 1))
        mask[[i, j]] = True
    else:
        mask[np.argmin(np.abs(mu - (-1.0 if kind == "flip" else 1.0)))] = True
    return mask


class _Plane:
    """F(y) and dF/dy of a boundary of ``kind`` with ``parameters`` (p1, p2) free, y scaled
    by ``scales``: a _System in p1 at each value of p2."""

    def __init__(self, branch: Branch, second: str, scale: float, kind: str):
        self.branch, self.kind = branch, kind
        self.parameters = (branch.parameter, second)
        self.scales = (branch.scale, scale)
        self.basis = None  # a fold's: the range of dr/d(u, p1), fixed during a step

    def prepare(self, jac: np.ndarray) -> None:
        """Fix a fold's basis for the next step: the range of dr/d(u, p1) (``jac``, the
        residual rows of a point's (u, p1) columns), n orthonormal columns."""
        n = jac.shape[1] - 1
        self.basis = np.linalg.svd(jac)[0][:, :n]

    def system(self, y, parameter: int = 0) -> _System:
        """The one-parameter system in parameters[``parameter``] at y's other parameter."""
        b = self.branch
        other = self.parameters[1 - parameter]
        params, speed = _at(
            b.params, b.speed, other, y[-2 + (1 - parameter)] * self.scales[1 - parameter], {}
        )
        return _System(
            params,
            speed,
            b.kind,
            b.solved_for,
            self.parameters[parameter],
            self.scales[parameter],
            b.rtol,
        )

    def params_at(self, y) -> object:
        """The ModelParameters at y (both parameters set; the speed is not one of them)."""
        b = self.branch
        params, speed = b.params, b.speed
        for name, value in zip(self.parameters, y[-2:] * np.array(self.scales)):
            params, speed = _at(params, speed, name, value, {})
        return params

    def _one(self, y, parameter: int = 0):
        """The one-parameter point (its y without the other parameter), or a failure."""
        try:
            system = self.system(y, parameter)
        except ParameterError as error:
            return "domain", str(error)
        keep = np.ones(y.size, dtype=bool)
        keep[-1 if parameter == 0 else -2] = False
        return system(y[keep])

    def test(self, y) -> float | tuple[str, str]:
        """g at y, or a failure."""
        point = self._one(y)
        if not isinstance(point, _Point):
            return point
        return self.value(point, y)

    def value(self, point: _Point | None, y) -> float:
        """g at the extended point y, from its one-parameter ``point``: of its monodromy, a
        fold's det(Q^T dr/du) (Q the basis: zero where dr/du loses rank within the range of
        dr/d(u, p1), i.e. where the branch in p1 at fixed p2 turns), or an edge's margin (of
        y alone: ``point`` may be None)."""
        if self.kind == "fold":
            return float(np.linalg.det(self.basis.T @ point.jac[:, :-1]))
        if self.kind in EDGES:
            return edge_margin(self.kind, self.params_at(y), float(y[0]))
        conservative = self.branch.solved_for is None
        return boundary_test(self.kind, *invariants(point.monodromy), conservative)

    def gradient(self, y) -> np.ndarray | tuple[str, str]:
        """dg/dy by central differences, DIFFERENCE_STEP either side (an edge's g of y alone,
        without half cycles: a step across the edge would be no admissible start)."""
        gradient = np.zeros(y.size)
        test = self.test
        if self.kind in EDGES:
            test = lambda y: self.value(None, y)  # noqa: E731
        for k in range(y.size):
            offset = np.zeros(y.size)
            offset[k] = DIFFERENCE_STEP
            ahead, behind = test(y + offset), test(y - offset)
            for side in (ahead, behind):
                if isinstance(side, tuple):
                    return side
            gradient[k] = (ahead - behind) / (2 * DIFFERENCE_STEP)
        return gradient

    def __call__(self, y) -> _Point | tuple[str, str]:
        """The extended point at y, or (failure name, message)."""
        first = self._one(y, 0)
        if not isinstance(first, _Point):
            return first
        second = self._one(y, 1)
        if not isinstance(second, _Point):
            return second
        gradient = self.gradient(y)
        if isinstance(gradient, tuple):
            return gradient
        g = self.value(first, y)
        jac = np.vstack([np.column_stack([first.jac, second.jac[:, -1]]), gradient])
        return _Point(
            y,
            np.append(first.r, g),
            jac,
            first.monodromy,
            first.multipliers,
            first.half_period,
            first.step_length,
        )

    def grazes(self, point: _Point) -> bool:
        """The one-parameter system's graze test at the point."""
        return self.system(point.y).grazes(SimpleNamespace(y=point.y[:-1]))


@dataclass(frozen=True)
class Boundary:
    """A traced boundary of ``kind`` (KINDS) in the plane of ``parameters`` (field units;
    "speed" in m/s), in arclength order from one end to the other (``start``: the row of
    the point corrected from the one-parameter branch).  ``stops``: why each end (the first
    row's, the last row's) ended, as Branch.stop, with ``stop_messages``."""

    parameters: tuple[str, str]
    kind: str
    branch: Branch  # the one-parameter branch the start came from
    scales: tuple[float, float]
    values: np.ndarray  # (n, 2) the two parameters, field units
    unknowns: np.ndarray  # (n, len(branch.unknown_names))
    arclength: np.ndarray  # (n,) from the first row, scaled units
    tangent: np.ndarray  # (n, 2) d(p / scale) / ds of both parameters
    multipliers: np.ndarray  # (n, 3) complex, stability.py's order
    test: np.ndarray  # (n,) the test function (0 to the tolerance)
    residual_norm: np.ndarray  # (n,) of (r, g)
    half_period: np.ndarray  # (n,) s
    step_length: np.ndarray  # (n,) m
    start: int
    stops: tuple[str, str]
    stop_messages: tuple[str, str]

    def params_at(self, index: int):
        """(ModelParameters, speed in m/s) of row ``index``."""
        b = self.branch
        changes = {} if b.solved_for is None else {b.solved_for: self.unknowns[index, 3]}
        params, speed = _at(b.params, b.speed, self.parameters[1], self.values[index, 1], {})
        return _at(params, speed, self.parameters[0], self.values[index, 0], changes)

    @property
    def largest_modulus(self) -> np.ndarray:
        """(n,) the largest modulus of the non-trivial multipliers."""
        first = 1 if self.branch.solved_for is None else 0
        return np.abs(self.multipliers[:, first:]).max(axis=1)

    @property
    def borders_stable(self) -> np.ndarray:
        """(n,) whether every non-trivial multiplier off the circle is inside it (below
        1 - UNIT_TOL): the gaits on one side of the point are stable."""
        first = 1 if self.branch.solved_for is None else 0
        result = []
        for m in self.multipliers:
            mu = m[first:]
            result.append(bool(np.all(np.abs(mu[~on_circle(self.kind, mu)]) < 1 - UNIT_TOL)))
        return np.array(result, dtype=bool)

    def slowest_stable(self) -> int | None:
        """The row of the smallest speed among those bordering stable gaits (None where no
        row does, or speed is not a parameter)."""
        if "speed" not in self.parameters:
            return None
        rows = np.flatnonzero(self.borders_stable)
        if rows.size == 0:
            return None
        speeds = self.values[rows, self.parameters.index("speed")]
        return int(rows[np.argmin(speeds)])

    def to_frame(self):
        """The boundary as a pandas DataFrame, a row per point: both parameters, kind,
        mu_max (the largest non-trivial modulus), borders_stable, the unknowns, arclength,
        the tangent's parameter components, each multiplier's real and imaginary part, test,
        residual_norm, half_period, step_length."""
        import pandas as pd

        columns = {name: self.values[:, k] for k, name in enumerate(self.parameters)}
        columns.update(kind=self.kind, mu_max=self.largest_modulus)
        columns.update(borders_stable=self.borders_stable)
        columns.update(zip(self.branch.unknown_names, self.unknowns.T))
        columns["arclength"] = self.arclength
        for k, name in enumerate(self.parameters):
            columns[f"tangent_{name}"] = self.tangent[:, k]
        for k in range(self.multipliers.shape[1]):
            columns[f"mu{k + 1}_re"] = self.multipliers[:, k].real
            columns[f"mu{k + 1}_im"] = self.multipliers[:, k].imag
        columns.update(
            test=self.test,
            residual_norm=self.residual_norm,
            half_period=self.half_period,
            step_length=self.step_length,
        )
        return pd.DataFrame(columns)


def boundary_starts(branch: Branch, kinds=STABILITY) -> list[tuple[int, str]]:
    """(row, kind) of every sign change of a test function of ``kinds`` along ``branch``
    (the row before it; a neimark_sacker change only where the pair is complex), in order."""
    conservative = branch.solved_for is None
    tests = {kind: _row_tests(branch, kind) for kind in kinds}
    starts = []
    for i in range(len(branch.values) - 1):
        for kind in kinds:
            a, b = tests[kind][i : i + 2]
            pair = branch.multipliers[i + 1]
            if a * b < 0 and (kind != "neimark_sacker" or _complex(pair, conservative)):
                starts.append((i, kind))
    return starts


def _row_tests(branch: Branch, kind: str) -> np.ndarray:
    """The test function of ``kind`` at every row of ``branch``: a fold's is the tangent's
    parameter component, the others' of the multipliers."""
    if kind == "fold":
        return branch.tangent_parameter
    if kind in EDGES:
        return np.array(
            [
                edge_margin(kind, _at(branch.params, branch.speed, branch.parameter, v, {})[0], u)
                for v, u in zip(branch.values, branch.unknowns[:, 0])
            ]
        )
    conservative = branch.solved_for is None
    return np.array(
        [
            boundary_test(kind, *invariants(multipliers=mu), conservative)
            for mu in branch.multipliers
        ]
    )


def _complex(multipliers, conservative: bool) -> bool:
    """Whether the pair of ``multipliers`` with mu_i mu_j nearest 1 is complex."""
    mu = multipliers[1:] if conservative else multipliers
    return bool(np.all(np.abs(mu[on_circle("neimark_sacker", mu)].imag) > REAL_PAIR_TOL))


class NoBoundary(ValueError):
    """No boundary point of the kinds asked for on the one-parameter branch."""


@accepts_integrator
def trace_boundary(
    branch: Branch,
    row: int,
    kind: str,
    second: str,
    bounds,
    *,
    scale: float | None = None,
    ds: float = 0.01,
    ds_min: float = 1e-6,
    ds_max: float = 0.05,
    max_points: int = 200,
) -> Boundary:
    """The boundary of ``kind`` (KINDS) through the point between rows ``row`` and
    ``row`` + 1 of a symmetric gait's one-parameter ``branch`` (from :func:`continue_branch`,
    where its test function changes sign: :func:`boundary_starts`), followed in the plane of
    the branch's parameter and ``second`` (PARAMETERS) within ``bounds`` ((lo, hi) of each, in
    that order, field units).  The start is corrected at the branch's value of ``second``;
    the curve is traced from it both ways.  The arclength measures ``second`` in units of
    ``scale`` (default: its value, 1 where 0), the branch's parameter in the branch's; steps
    and ``max_points`` (of each way) as :func:`continue_branch`'s."""
    plane, y, box = _checked(branch, row, kind, second, bounds, scale)
    steps = _steps(ds, ds_min, ds_max)
    max_points = check_count(max_points, "max_points", 1, MAX_POINTS)
    axis = np.zeros(y.size)
    axis[-1] = 1.0
    first = plane._one(y)
    if not isinstance(first, _Point):
        raise NoBoundary(f"the start of the {kind} point does not solve: {first[1]}")
    plane.prepare(first.jac)
    start, failure = _correct(plane, y, axis, y[-1])
    if start is None:
        raise NoBoundary(f"no {kind} point solves near row {row} of the branch: {failure[1]}")
    _oriented(start, axis)
    ways = []
    for sign in (1, -1):
        way = _Point(**{**start.__dict__, "tangent": sign * start.tangent})
        ways.append(_walk(plane, way, box, steps, max_points))
    (ahead, s_ahead, stop_ahead), (behind, s_behind, stop_behind) = ways
    points = behind[::-1] + ahead[1:]
    arclength = np.concatenate([-np.array(s_behind[::-1]), s_ahead[1:]]) + s_behind[-1]
    return _boundary(plane, points, arclength, len(behind) - 1, (stop_behind, stop_ahead))


def find_boundary(
    gait: Gait,
    parameters: tuple[str, str],
    bounds,
    *,
    kinds=STABILITY,
    direction: int = 1,
    ds: float = 0.01,
    ds_min: float = 1e-6,
    ds_max: float = 0.05,
    max_points: int = 200,
    rtol: float = 1e-10,
) -> Boundary:
    """The first boundary of ``kinds`` met by the branch of a converged ``gait`` in
    parameters[0] (towards ``direction``, within bounds[0]), traced in the plane of
    ``parameters`` within ``bounds`` by :func:`trace_boundary` (integration tolerance
    ``rtol``).  A :class:`NoBoundary` error where the branch meets none."""
    if not (isinstance(parameters, (tuple, list)) and len(parameters) == 2):
        raise ParameterError(f"parameters must be two names, got {parameters!r}")
    if any(kind not in KINDS for kind in kinds) or not kinds:
        raise ParameterError(f"kinds must be among {', '.join(KINDS)}, got {kinds!r}")
    first, second = parameters
    try:
        bounds = [tuple(float(b) for b in pair) for pair in bounds]
        assert len(bounds) == 2 and all(len(pair) == 2 for pair in bounds)
    except (TypeError, ValueError, AssertionError):
        raise ParameterError(f"bounds must be ((lo, hi), (lo, hi)), got {bounds!r}") from None
    options = dict(ds=ds, ds_min=ds_min, ds_max=ds_max, max_points=max_points)
    branch = continue_branch(gait, first, bounds[0], direction=direction, rtol=rtol, **options)
    starts = boundary_starts(branch, kinds)
    if not starts:
        raise NoBoundary(
            f"no {' / '.join(kinds)} point on the branch in {first} from "
            f"{branch.values[0]:g} to {branch.values[-1]:g} ({branch.stop}: "
            f"{branch.stop_message})"
        )
    row, kind = starts[0]
    return trace_boundary(branch, row, kind, second, bounds, **options)


@dataclass(frozen=True)
class LinePoint:
    """The point of a traced boundary on a line of its plane: both parameters (field units),
    the unknowns, the multipliers, the residual norm of (r, g) and the rows of the Boundary
    it lies between."""

    values: np.ndarray  # (2,)
    unknowns: np.ndarray
    multipliers: np.ndarray  # (3,) complex
    residual_norm: float
    rows: tuple[int, int]


@accepts_integrator
def on_line(boundary: Boundary, weights, value: float) -> LinePoint:
    """Where ``boundary`` crosses the line weights[0] p1 + weights[1] p2 = ``value`` (field
    units; p1, p2 its parameters): the extended system F = (r, g) = 0 corrected on that line
    from the linear interpolation of the first two traced rows either side of it, to the
    tracer's tolerance (|F| < 1e-9).  A :class:`NoBoundary` error where no two rows bracket
    the line or the corrector fails.  ``integrator=``: as trace_boundary's."""
    weights = np.asarray(weights, dtype=float)
    if weights.shape != (2,) or not np.all(np.isfinite(weights)) or not weights.any():
        raise ParameterError(f"weights must be two finite numbers, not both 0, got {weights!r}")
    side = boundary.values @ weights - float(value)
    changes = np.flatnonzero(side[:-1] * side[1:] <= 0)
    if changes.size == 0:
        raise NoBoundary(f"the {boundary.kind} boundary does not cross the line")
    i = int(changes[0])
    weight = side[i] / (side[i] - side[i + 1]) if side[i] != side[i + 1] else 0.0
    scales = np.array(boundary.scales)
    rows = np.column_stack([boundary.unknowns, boundary.values / scales])
    y = (1 - weight) * rows[i] + weight * rows[i + 1]
    plane = _Plane(boundary.branch, boundary.parameters[1], boundary.scales[1], boundary.kind)
    first = plane._one(y)
    if boundary.kind == "fold" and isinstance(first, _Point):
        plane.prepare(first.jac)
    a = np.zeros(y.size)
    a[-2:] = weights * scales
    point, failure = _correct(plane, y, a, float(value))
    if point is None:
        raise NoBoundary(f"the {boundary.kind} point on the line does not solve: {failure[1]}")
    return LinePoint(
        values=point.y[-2:] * scales,
        unknowns=point.y[:-2],
        multipliers=point.multipliers,
        residual_norm=float(np.linalg.norm(point.r)),
        rows=(i, i + 1),
    )


def _checked(branch, row, kind, second, bounds, scale):
    """Validated inputs: (the _Plane, the start's scaled y, the scaled box)."""
    if not isinstance(branch, Branch) or branch.halves != 1:
        raise ParameterError("a boundary starts on a symmetric gait's Branch (continue_branch)")
    if kind not in KINDS:
        raise ParameterError(f"kind must be one of {', '.join(KINDS)}, got {kind!r}")
    if second not in PARAMETERS or second in (branch.parameter, branch.solved_for):
        raise ParameterError(
            f"the second parameter must be one of {', '.join(PARAMETERS)} other than "
            f"{branch.parameter}{' and ' + branch.solved_for if branch.solved_for else ''}, "
            f"got {second!r}"
        )
    if not (isinstance(row, (int, np.integer)) and 0 <= row < len(branch.values) - 1):
        raise ParameterError(f"row must be a row of the branch before its last, got {row!r}")
    value = branch.speed if second == "speed" else getattr(branch.params, second)
    try:
        box = [tuple(float(b) for b in pair) for pair in bounds]
        assert len(box) == 2 and all(len(pair) == 2 for pair in box)
    except (TypeError, ValueError, AssertionError):
        raise ParameterError(f"bounds must be ((lo, hi), (lo, hi)), got {bounds!r}") from None
    for (lo, hi), name, at in zip(box, (branch.parameter, second), (None, value)):
        inside = at is None or lo <= at <= hi
        if not (math.isfinite(lo) and math.isfinite(hi) and lo < hi and inside):
            around = "" if at is None else f" around {at:g}"
            raise ParameterError(
                f"the bounds of {name} must be finite lo < hi{around}, got {(lo, hi)}"
            )
    scale = (abs(value) or 1.0) if scale is None else scale
    if not (isinstance(scale, (int, float)) and math.isfinite(scale) and scale > 0):
        raise ParameterError(f"scale must be a positive number, got {scale!r}")
    plane = _Plane(branch, second, float(scale), kind)
    a, b = _row_tests(branch, kind)[row : row + 2]
    weight = a / (a - b) if a != b else 0.0
    x = (1 - weight) * branch.unknowns[row] + weight * branch.unknowns[row + 1]
    p = (1 - weight) * branch.values[row] + weight * branch.values[row + 1]
    y = np.array([*x, p / branch.scale, value / scale])
    scales = np.array([branch.scale, scale])
    return plane, y, np.array(box) / scales[:, None]


def _crossing(current: _Point, ds: float, box):
    """(step, (index, bound)) to the first bound of the box a step ``ds`` crosses, or None."""
    found = None
    for index, (lo, hi) in zip((current.y.size - 2, current.y.size - 1), box):
        t = current.tangent[index]
        reach = current.y[index] + ds * t
        if not lo <= reach <= hi and t != 0.0:
            bound = hi if reach > hi else lo
            step = (bound - current.y[index]) / t
            if found is None or step < found[0]:
                found = step, (index, bound)
    return found


def _walk(plane: _Plane, current: _Point, box, steps, max_points: int):
    """The points from the oriented ``current`` one way along the boundary: (points,
    arclengths, (stop, message))."""
    ds, ds_min, ds_max = steps
    points, s = [current], [0.0]
    while len(points) < max_points:
        crossing = _crossing(current, ds, box)
        step, land = (ds, None) if crossing is None else crossing
        if land is not None and step <= 0.0:  # already on the bound, heading out
            return points, s, ("bound", _where(plane, current, "reached the bound at"))
        plane.prepare(current.jac[:-1, :-1])
        new, used = advance(plane, current, step, land)
        if new is None:
            ds /= 2
            if ds < ds_min:
                return points, s, (used[0], f"{_where(plane, current, 'ends near')}: {used[1]}")
            continue
        s.append(s[-1] + float(current.tangent @ (new.y - current.y)))
        points.append(new)
        current = new
        if land is not None:
            return points, s, ("bound", _where(plane, current, "reached the bound at"))
        if used <= EASY_ITERATIONS:
            ds = min(GROW * ds, ds_max)
    return points, s, ("max_points", f"{max_points} points traced")


def _where(plane: _Plane, point: _Point, text: str) -> str:
    values = point.y[-2:] * np.array(plane.scales)
    return f"the boundary {text} " + ", ".join(
        f"{name} = {v:.10g}" for name, v in zip(plane.parameters, values)
    )


def _boundary(plane: _Plane, points, arclength, start, stops) -> Boundary:
    """The Boundary record of the traced ``points``."""
    scales = np.array(plane.scales)
    y = np.array([p.y for p in points])
    return Boundary(
        parameters=plane.parameters,
        kind=plane.kind,
        branch=plane.branch,
        scales=plane.scales,
        values=y[:, -2:] * scales,
        unknowns=y[:, :-2],
        arclength=np.asarray(arclength, dtype=float),
        tangent=np.array([p.tangent[-2:] for p in points]),
        multipliers=np.array([p.multipliers for p in points]),
        test=np.array([p.r[-1] for p in points]),
        residual_norm=np.array([np.linalg.norm(p.r) for p in points]),
        half_period=np.array([p.half_period for p in points]),
        step_length=np.array([p.step_length for p in points]),
        start=start,
        stops=tuple(stop[0] for stop in stops),
        stop_messages=tuple(stop[1] for stop in stops),
    )
