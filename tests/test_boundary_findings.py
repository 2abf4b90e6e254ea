"""docs/results.md's findings on traced boundaries (figures/boundaries.json, written by
``make boundaries``), each checked by plain solves on either side of the boundary, not by
the tracer: a traced point is exact to the tracer's tolerance (|r, g| < 1e-9), so gaits a
relative 1e-5 (running) or 1e-4 (retraction) either side of it, far beyond that, are stable
on one side and unstable on the other; a continuation end lies within ds_min = 1e-6 (scaled
arclength, ~2e-5 deg) of the last gait, which one plain half cycle shows periodic, and no walk
is found 1e-3 deg beyond it.  One short trace checks that the curves are reproduced."""

import math
from dataclasses import replace
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from rollerwalk import ModelParameters, ParameterError, simulate, solve
from rollerwalk.generated import layout as lay
from rollerwalk.model import paper
from rollerwalk.report import boundary_study as study
from rollerwalk.solve import boundary as bd
from rollerwalk.solve.arclength import continue_branch

FIGURES = Path(__file__).resolve().parent.parent / "figures"
FINDINGS = study.load(FIGURES / "boundaries.json")
#: The walk / run map's grid readings of the slowest stable run (m/s), per (R, panel).
GRID_SLOWEST = {(0.0, "angle"): 3.5, (0.0, "stiffness"): 3.75, (0.3, "angle"): 4.0}
GRID_SLOWEST[(0.3, "stiffness")] = 4.0
#: Relative offset of the plain solves either side of a traced point.
SIDE = 1e-4


def _panel_id(panel):
    return f"R{panel['radius']:g}-{panel['second']}"


def _panel_params(panel, value):
    start = {k: v for k, v in panel["start"].items() if k != "speed"}
    return ModelParameters(radius=panel["radius"], **{**start, panel["second"]: value})


@pytest.mark.parametrize("panel", FINDINGS["running"], ids=_panel_id)
def test_slowest_stable_run_borders_stable_runs_below_the_grid_reading(panel):
    slowest = panel["slowest_stable"]
    speed, value = slowest["speed"], slowest["value"]
    assert speed < GRID_SLOWEST[(panel["radius"], panel["second"])] - 0.2
    # cold solves (the traced point's unknowns as a guess step over the near-grazing
    # touchdown: bottoming out), 1e-5 either side: 1e-4 above is past the family's end at
    # R = 0.3 m
    sides = [
        solve(_panel_params(panel, value * f), speed, gait="run", dt_out=0.0)
        for f in (1 - 1e-5, 1 + 1e-5)
    ]
    assert all(g.converged for g in sides)
    assert sorted(g.stable for g in sides) == [False, True]
    # the multiplier that leaves the disc does so through +1 (beside the trivial one, so it
    # moves with the square root of the offset: ~1.005 at 1e-5)
    unstable = next(g for g in sides if not g.stable)
    mu = unstable.multipliers[1:]
    largest = mu[np.argmax(np.abs(mu))]
    assert largest.imag == 0 and 1 < largest.real < 1.02


@pytest.mark.parametrize("panel", FINDINGS["running"], ids=_panel_id)
def test_stable_window_between_the_curves(panel):
    for window in panel["windows"]:
        speed, lo, hi = window["speed"], window["lower"], window["upper"]
        assert hi - lo == pytest.approx(window["width"])
        inside = solve(_panel_params(panel, (lo + hi) / 2), speed, gait="run", dt_out=0.0)
        assert inside.converged and inside.stable, window
        # the edges are linear interpolations between traced points (spacing <= ds_max):
        # outside by a tenth of the window each side the runs are unstable
        for value in (lo - 0.1 * (hi - lo), hi + 0.1 * (hi - lo)):
            outside = solve(_panel_params(panel, value), speed, gait="run", dt_out=0.0)
            assert outside.converged and not outside.stable, (window, value)


@pytest.mark.parametrize("onset", FINDINGS["retraction"], ids=lambda o: f"{o['speed']} m/s")
def test_retraction_family_becomes_stable_at_the_traced_onset(onset):
    (row,) = [r for r in paper.TABLE1 if r.speed == onset["speed"]]
    params, t_td, guess = study._retraction_row(row)
    omega = onset["onset"]["retraction"]
    assert onset["onset"]["angle"] == pytest.approx(row.angle + math.degrees(omega * t_td))
    gaits = []
    for f in (1 - SIDE, 1, 1 + SIDE):
        angle = row.angle + math.degrees(omega * f * t_td)
        gaits.append(
            solve(replace(params, angle=angle, retraction=omega * f), row.speed, guess=guess)
        )
    below, at, above = gaits
    assert all(g.converged for g in gaits)
    assert not below.stable and above.stable
    # on the line, the orbit is the fixed leg's; at the onset a complex pair has modulus 1
    assert abs(at.initial_L - guess[0]) < 1e-9
    pair = at.multipliers[1:]
    assert np.all(np.abs(pair.imag) > 1e-3) and np.abs(np.abs(pair) - 1).max() < 1e-6


def test_fig5_grid_agrees_with_the_continued_walks():
    """Every converged cell of the committed Fig. 5 grid lies inside the continued families
    and every failed one (the "not converged" band included) outside: no shooter misses."""
    fig5 = FINDINGS["fig5"]
    grid = pd.read_csv(FIGURES / "fig5_map.csv")
    cells = study.fig5_cells(fig5["columns"], grid)
    assert cells == fig5["cells"]
    assert cells["converged"]["outside"] == 0 and cells["converged"]["inside"] > 2000
    failed = {k: v for k, v in cells.items() if k != "converged"}
    assert set(failed) == {"not_converged", "takeoff"}
    assert all(v["inside"] == 0 for v in failed.values())


def _walk(stiffness, angle, guess=None):
    params = ModelParameters(
        **{**paper.PREFERRED_PARAMETERS, "stiffness": stiffness, "angle": angle}
    )
    return solve(params, paper.PREFERRED_SPEED, guess=guess, dt_out=0.0)


@pytest.mark.parametrize("edge", ["crack_bottom", "crack_top", "top"])
def test_fig5_edges_bracketed_by_plain_solves(edge):
    # the crack at K = 15 kN/m (the plane's first column), the top at ~25 kN/m (a graze)
    column = FINDINGS["fig5"]["columns"][0 if edge != "top" else 30]
    end, stiffness = column[edge], column["stiffness"]
    # the last continued point is a gait: one plain half cycle from it returns to its start
    params = ModelParameters(
        **{**paper.PREFERRED_PARAMETERS, "stiffness": stiffness, "angle": end["angle"]}
    )
    half = simulate(params, *end["unknowns"], dt_out=0.0)
    assert int(half.outcome) == lay.OUT_OK
    periodic = half.final_state[[lay.SS_L, lay.SS_THETA_DOT]] - end["unknowns"]
    assert np.abs(periodic).max() < 1e-7 and abs(half.final_state[lay.SS_L_DOT]) < 1e-7
    assert half.step_length / half.half_period == pytest.approx(paper.PREFERRED_SPEED, abs=1e-7)
    # solve finds the walk inside (near the graze a multiplier grows to ~500 and the
    # shooter stalls within ~0.01 deg of the end: 0.03 deg in there) and none outside
    inward = {"crack_bottom": -1, "crack_top": 1, "top": -1}[edge]
    depth = 3e-2 if edge == "top" else 1e-3
    assert _walk(stiffness, end["angle"] + inward * depth, guess=end["unknowns"]).converged
    for guess in (None, end["unknowns"]):
        assert not _walk(stiffness, end["angle"] - inward * 1e-3, guess=guess).converged
    slack = 1.0 - 0.3
    if edge == "top":  # the swing roller scuffs the ground before touchdown at the end
        gait = _walk(stiffness, end["angle"] + inward * depth, guess=end["unknowns"])
        inside = study.swing_clearance(gait.params, gait.initial_L, gait.initial_theta_dot)
        # ... while 0.03 deg inside it falls straight to the touchdown (no interior minimum)
        assert abs(end["clearance"]) < 1e-6 and (inside is None or inside > 1e-6)
    if edge == "crack_bottom":  # the start's spring at its slack length
        assert slack - end["unknowns"][0] < 1e-5
    if edge == "crack_top":  # the swing roller on the ground at the upright: not a fold
        assert end["unknowns"][0] - slack * math.cos(math.radians(end["angle"])) < 1e-5
        assert abs(end["tangent"]) > 0.1
        assert min(abs(abs(complex(*m)) - 1) for m in end["multipliers"][1:]) > 5e-3


def _short_plus_one(max_points):
    """The R = 0.3 m, K = 20 kN/m run's +1 boundary, ``max_points`` each way from its start."""
    panel = FINDINGS["running"][2]
    run = solve(_panel_params(panel, panel["start"]["angle"]), 5.0, gait="run")
    box = (study.RUN_SPEEDS, study.RUN_RANGES["angle"])
    branch = continue_branch(run, "speed", box[0], direction=-1)
    row, kind = [s for s in bd.boundary_starts(branch) if s[1] == "plus_one"][0]
    return panel, bd.trace_boundary(branch, row, kind, "angle", box, max_points=max_points)


def test_a_short_trace_reproduces_the_curve():
    # the same tracer, deterministic: each point on the committed curve to 1e-9
    panel, b = _short_plus_one(6)
    committed = np.array(panel["curves"][0]["points"])
    for point in b.values:
        assert np.min(np.linalg.norm(committed - point, axis=1)) < 1e-9


def test_on_line_refuses_bad_weights_and_a_line_it_does_not_cross():
    panel, b = _short_plus_one(3)
    with pytest.raises(ParameterError, match="weights"):
        bd.on_line(b, (0.0, 0.0), 1.0)
    with pytest.raises(bd.NoBoundary, match="does not cross"):
        bd.on_line(b, (1.0, 0.0), 2.0)
    # a line it crosses: the speed half-way between two traced rows, solved on the curve
    speed = b.values[:2, 0].mean()
    point = bd.on_line(b, (1.0, 0.0), speed)
    assert point.values[0] == pytest.approx(speed, abs=1e-12) and point.residual_norm < 1e-9
    gait = solve(_panel_params(panel, point.values[1]), speed, gait="run", dt_out=0.0)
    assert abs(gait.initial_L - point.unknowns[0]) < 1e-8


def test_fig5_stable_walks_end_at_the_traced_plus_one():
    curve = FINDINGS["fig5"]["stability"]
    assert curve["kind"] == "plus_one" and curve["residual_max"] < 1e-9
    points = np.array(curve["points"])
    # the start's stiffness, and a point half-way along the curve
    for angle, stiffness in (
        points[np.argmin(np.abs(points[:, 1] - 15000.0))],
        points[len(points) // 2],
    ):
        below, above = (_walk(stiffness, angle * f) for f in (1 - SIDE, 1 + SIDE))
        assert below.converged and above.converged
        assert below.stable and not above.stable
        mu = above.multipliers[1:]
        largest = mu[np.argmax(np.abs(mu))]
        assert largest.imag == 0 and 1 < largest.real < 1.2
