"""docs/results.md's findings on traced boundaries and continuation ends, not grid cells:
the running stability region of each walk / run map panel, the retraction families' stability
onset, and the Fig. 5 plane's existence boundary and low-K crack.  ``make boundaries``
(benchmarks/boundary_findings.py) writes them to figures/boundaries.json; the figures and
docs/results.md read that file (:func:`load`).

Accuracy: a traced point solves the shooter's residuals and its test function to 1e-9
(solve/boundary.py); a point where a curve crosses a line (:func:`on_line`) likewise; a
continuation end lies within the last step, under ``ds_min`` = 1e-6 in scaled arclength
(angle: 1e-6 x the start's angle, ~3e-5 deg); an edge of the walk's starts is traced
EDGE_MARGIN = 1e-6 m inside it.  The numbers docs/results.md states are rounded within those.
"""

from __future__ import annotations

import json
import math
from dataclasses import replace
from pathlib import Path

import numpy as np

from ..model import paper
from ..model.parameters import ModelParameters
from ..solve.arclength import continue_branch
from ..solve.boundary import find_boundary, on_line
from ..solve.periodic import simulate, solve

#: The walk / run map's panels (studies.GAIT_MAP_*): (radius m, second parameter, the
#: stable 5 m/s run each trace starts from: angle deg, stiffness N/m; the panel's fixed
#: value is the one not varied: K = 20 kN/m or Theta = 22 deg).
RUNNING_PANELS = (
    (0.0, "angle", 22.0, 20000.0),
    (0.0, "stiffness", 22.0, 20000.0),
    (0.3, "angle", 24.5, 20000.0),
    (0.3, "stiffness", 22.0, 25000.0),
)
RUN_START_SPEED = 5.0
#: The box of every running trace: speed (m/s), and the second parameter's range.
RUN_SPEEDS = (2.5, 10.0)
RUN_RANGES = dict(angle=(10.0, 34.0), stiffness=(10000.0, 40000.0))
#: Speeds (m/s) at which the stable window between the two curves is stated.
WINDOW_SPEEDS = (3.6, 4.0, 4.5, 5.0)
#: Retraction families: per Table 1 row, the family's rate (rad/s) the trace starts from and
#: the boundary kind met there; the (retraction rad/s, angle deg) box.
RETRACTION_STARTS = {1.07: (1.3, "neimark_sacker"), 1.59: (3.86, "neimark_sacker")}
RETRACTION_BOX = ((0.0, 6.0), (15.0, 89.0))
#: The Fig. 5 plane (R 0.3 m, 1.35 m/s): stiffnesses (N/m) at which the walk is continued in
#: the angle (deg) within FIG5_ANGLES, from FIG5_STARTS (below the crack, above it).
FIG5_ANGLES = (20.0, 30.0)
FIG5_STARTS = (20.0, 23.0)
#: A walk's continuation that stops with its start's spring this close to slack (m) has
#: reached the slack-length edge (the gap is ~5e-7 m where the continuation ends).
SLACK_END = 1e-4


def _curve(boundary) -> dict:
    """A traced boundary as plain data, in arclength order."""
    return dict(
        kind=boundary.kind,
        parameters=list(boundary.parameters),
        points=boundary.values.tolist(),
        borders_stable=boundary.borders_stable.tolist(),
        mu_max=boundary.largest_modulus.tolist(),
        stops=list(boundary.stops),
        residual_max=float(boundary.residual_norm.max()),
    )


def _at_speed(curve: dict, speed: float) -> float:
    """The second parameter of ``curve`` at ``speed`` (linear between traced points; NaN
    outside the traced speeds)."""
    points = np.array(curve["points"])
    order = np.argsort(points[:, 0])
    return float(np.interp(speed, *points[order].T, left=math.nan, right=math.nan))


def running_panel(radius, second, angle, stiffness) -> dict:
    """The stability boundaries of point-foot or roller (``radius`` m) running in (speed,
    ``second``), the other of angle (deg) / stiffness (N/m) fixed: the 5 m/s run at ``angle``,
    ``stiffness`` continued down in speed to its
    +1 boundary and up to its flip, each traced; the slowest stable run (on the curve that
    borders stable gaits, an upper bound where the trace stops at a graze) and the stable
    window between the curves at WINDOW_SPEEDS."""
    params = ModelParameters(radius=radius, stiffness=stiffness, angle=angle)
    run = solve(params, RUN_START_SPEED, gait="run")
    box = (RUN_SPEEDS, RUN_RANGES[second])
    traced = [find_boundary(run, ("speed", second), box, direction=d) for d in (-1, 1)]
    curves = [_curve(b) for b in traced]
    slowest = None
    for boundary, curve in zip(traced, curves):
        row = boundary.slowest_stable()
        if row is not None and (slowest is None or curve["points"][row][0] < slowest["speed"]):
            ends = curve["points"][0][0], curve["points"][-1][0]
            slowest = dict(
                speed=curve["points"][row][0],
                value=curve["points"][row][1],
                unknowns=boundary.unknowns[row].tolist(),
                kind=curve["kind"],
                stop=curve["stops"][int(ends[1] < ends[0])],
            )
    windows = [
        dict(speed=v, lower=min(a, b), upper=max(a, b), width=abs(a - b))
        for v in WINDOW_SPEEDS
        for a, b in [tuple(_at_speed(c, v) for c in curves)]
        if math.isfinite(a) and math.isfinite(b)
    ]
    return dict(
        radius=radius,
        second=second,
        fixed=stiffness if second == "angle" else angle,
        start=dict(speed=RUN_START_SPEED, angle=params.angle, stiffness=params.stiffness),
        curves=curves,
        slowest_stable=slowest,
        windows=windows,
    )


def _retraction_row(row) -> tuple[ModelParameters, float, tuple[float, float]]:
    """(the fixed-leg gait's parameters, its touchdown time s, its initial guess) of a
    Table 1 row."""
    params = ModelParameters(
        **{**paper.PREFERRED_PARAMETERS, "stiffness": row.stiffness, "angle": row.angle}
    )
    fixed = solve(params, row.speed)
    return params, fixed.half.touchdown_time, (fixed.initial_L, fixed.initial_theta_dot)


def retraction_onset(row) -> dict:
    """Where a Table 1 row's retraction family (Theta = Theta_td + omega t_td: the fixed-leg
    orbit kept) becomes stable: the boundary of RETRACTION_STARTS's kind traced in (omega,
    Theta) from a family member, and the point where it crosses the family's line."""
    omega, kind = RETRACTION_STARTS[row.speed]
    params, t_td, guess = _retraction_row(row)
    angle = row.angle + math.degrees(omega * t_td)
    member = solve(
        replace(params, angle=angle, retraction=omega),
        row.speed,
        guess=guess,
    )
    curve = find_boundary(member, ("retraction", "angle"), RETRACTION_BOX, kinds=(kind,))
    # the family's line: Theta - degrees(t_td) omega = Theta_td
    onset = on_line(curve, (-math.degrees(t_td), 1.0), row.angle)
    return dict(
        speed=row.speed,
        touchdown_angle=row.angle,
        touchdown_time=t_td,
        curve=_curve(curve),
        onset=dict(
            retraction=float(onset.values[0]),
            angle=float(onset.values[1]),
            residual=onset.residual_norm,
            multipliers=[[float(m.real), float(m.imag)] for m in onset.multipliers],
        ),
    )


#: Sampling (s) of the half cycle in which the swing roller's clearance is searched for an
#: interior minimum before touchdown.
CLEARANCE_DT = 1e-4


def swing_clearance(params, L: float, theta_dot: float) -> float | None:
    """The smallest interior minimum (m) of the swing roller's height above the ground,
    L1 cos(theta1) - L0 cos(Theta), over the walk's first single support (a parabola through
    the three samples around it), or None where it only falls to the touchdown."""
    half = simulate(params, L, theta_dot, dt_out=CLEARANCE_DT)
    table = half.trajectory.to_dataframe()
    support = table[table["t"] < half.touchdown_time]
    slack = params.height - params.radius
    clear = (support["L1"] * np.cos(support["theta1"])).to_numpy() - slack * math.cos(
        math.radians(params.angle)
    )
    inner = [k for k in range(1, clear.size - 1) if clear[k] < min(clear[k - 1], clear[k + 1])]
    if not inner:
        return None
    k = min(inner, key=lambda k: clear[k])
    a, b, c = clear[k - 1 : k + 2]
    return float(b - (a - c) ** 2 / (8 * (a - 2 * b + c)))


def _end(branch) -> dict:
    """A walk's continuation end in the angle: where, its unknowns, tangent's angle
    component and multipliers, why it ended, the start's margins (m) from the slack length
    (L0 - L) and from the swing roller's ground contact at the upright (L - L0 cos Theta),
    and the swing roller's smallest interior clearance before touchdown (swing_clearance)."""
    angle, L = float(branch.values[-1]), float(branch.unknowns[-1, 0])
    slack = branch.params.height - branch.params.radius
    params = replace(branch.params, angle=angle)
    return dict(
        clearance=swing_clearance(params, *branch.unknowns[-1, :2]),
        angle=angle,
        unknowns=branch.unknowns[-1].tolist(),
        tangent=float(branch.tangent_parameter[-1]),
        multipliers=[[float(m.real), float(m.imag)] for m in branch.multipliers[-1]],
        stop=branch.stop,
        slack_margin=slack - L,
        ground_margin=L - slack * math.cos(math.radians(angle)),
    )


def _walk_end(params, angle: float, direction: int) -> dict | None:
    """The end of the Fig. 5 walk at ``params`` solved at ``angle`` and continued in the angle
    towards ``direction`` within FIG5_ANGLES (None where no walk solves there)."""
    start = solve(replace(params, angle=angle), paper.PREFERRED_SPEED)
    if not start.converged:
        return None
    branch = continue_branch(start, "angle", FIG5_ANGLES, direction=direction, max_points=5000)
    return _end(branch)


def fig5_column(stiffness: float) -> dict:
    """The Fig. 5 plane's walks at ``stiffness`` continued in the angle: up from
    FIG5_STARTS[0] to the existence boundary ("top") or to the crack's lower edge
    ("crack_bottom": the start's spring reaches its slack length, L0 - L < SLACK_END), and in
    that case (or where no walk solves at FIG5_STARTS[0]) from FIG5_STARTS[1] down to the
    crack's upper edge ("crack_top") and up to the top."""
    params = replace(ModelParameters(**paper.PREFERRED_PARAMETERS), stiffness=stiffness)
    first = _walk_end(params, FIG5_STARTS[0], 1)
    column = dict(stiffness=stiffness)
    if first is not None and not (
        first["stop"] == "invalid_start" and first["slack_margin"] < SLACK_END
    ):
        return {**column, "top": first}
    column.update(crack_bottom=first, crack_top=_walk_end(params, FIG5_STARTS[1], -1))
    return {**column, "top": _walk_end(params, FIG5_STARTS[1], 1)}


#: The crack's edges traced in (angle, stiffness) from K = CRACK_STIFFNESS (N/m): each kind
#: with the angle (deg) its walk is solved at and the direction the angle is continued in.
CRACK_STIFFNESS = 15000.0
CRACK_EDGES = (("slack_length", 21.0, 1), ("swing_ground", 23.0, -1))
CRACK_BOX = (FIG5_ANGLES, (10000.0, 25000.0))


def crack_edges() -> list[dict]:
    """The low-K crack's two edges as traced curves (solve/boundary.py's EDGES: the start's
    spring at its slack length, the swing roller on the ground at the upright), each EDGE_MARGIN
    inside its edge, from the Fig. 5 walk at CRACK_STIFFNESS."""
    params = replace(ModelParameters(**paper.PREFERRED_PARAMETERS), stiffness=CRACK_STIFFNESS)
    curves = []
    for kind, angle, direction in CRACK_EDGES:
        walk = solve(replace(params, angle=angle), paper.PREFERRED_SPEED)
        boundary = find_boundary(
            walk, ("angle", "stiffness"), CRACK_BOX, kinds=(kind,), direction=direction
        )
        curves.append(_curve(boundary))
    return curves


#: The Fig. 5 plane's stable walks (below the crack, at low K): the one the stability
#: boundary is traced from (angle deg) and the (angle, stiffness) box.
STABLE_WALK_ANGLE = 20.5
STABLE_BOX = ((15.0, 30.0), (10000.0, 25000.0))


def fig5_stability() -> dict:
    """The stability boundary of the Fig. 5 plane's stable walks: the stable walk at
    CRACK_STIFFNESS, STABLE_WALK_ANGLE continued up in the angle to its first stability
    boundary, traced in (angle, stiffness)."""
    params = replace(ModelParameters(**paper.PREFERRED_PARAMETERS), stiffness=CRACK_STIFFNESS)
    walk = solve(replace(params, angle=STABLE_WALK_ANGLE), paper.PREFERRED_SPEED)
    curve = _curve(find_boundary(walk, ("angle", "stiffness"), STABLE_BOX))
    return dict(curve, start=dict(angle=STABLE_WALK_ANGLE, stiffness=CRACK_STIFFNESS))


def _inside(column: dict, angle: float) -> bool:
    """Whether the continued walks of a fig5_column cover ``angle`` (deg): below its top end
    and outside the crack (the starts at FIG5_STARTS and every angle between them and the
    ends are gaits of the continued families)."""
    top = column.get("top")
    if top is None or angle > top["angle"]:
        return False
    bottom, crack_top = column.get("crack_bottom"), column.get("crack_top")
    if "crack_top" not in column:
        return True
    below = bottom is not None and angle <= bottom["angle"]
    return below or (crack_top is not None and angle >= crack_top["angle"])


def fig5_cells(columns: list[dict], table) -> dict:
    """The Fig. 5 grid (``table``: its sweep rows) against the continued walks of
    ``columns`` (one fig5_column per grid stiffness): per failure name, how many cells lie
    where the families have no gait and how many where they do (a shooter miss); and the
    converged cells outside the families (another family's gaits)."""
    by_k = {round(c["stiffness"], 6): c for c in columns}
    counts: dict = {}
    for k, angle, converged, failure in zip(
        table["stiffness"], table["angle"], table["converged"], table["failure"]
    ):
        inside = _inside(by_k[round(float(k), 6)], float(angle))
        name = "converged" if converged else str(failure)
        entry = counts.setdefault(name, dict(inside=0, outside=0))
        entry["inside" if inside else "outside"] += 1
    return counts


def load(path: Path) -> dict:
    """figures/boundaries.json as written by ``make boundaries``."""
    return json.loads(Path(path).read_text())
