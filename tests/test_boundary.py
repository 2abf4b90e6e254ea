"""Two-parameter boundary tracing (rollerwalk/solve/boundary.py), checked against independent
routes: every traced point is a gait ``solve`` finds cold with a multiplier on the unit
circle, and gaits a little either side have it inside and outside; a point of the flip
boundary is the flip the one-parameter continuation locates (Illinois on its own test
function) at the same speed; the test functions from the monodromy's invariants equal the
products over the eigenvalues."""

import json
from dataclasses import replace
from itertools import combinations

import numpy as np
import pytest

from rollerwalk import ModelParameters, ParameterError, simulate, solve
from rollerwalk.generated import layout as lay
from rollerwalk.model import paper
from rollerwalk.solve import boundary as bd
from rollerwalk.solve.arclength import continue_branch

#: Point-foot running at K = 20 kN/m (docs/results.md's plane), started at 5 m/s, 22 deg.
RUN = ModelParameters(radius=0.0, stiffness=20000, angle=22.0)
SPEED = 5.0
AGREE = 1e-8  # (L m, theta_dot rad/s) of solve and a traced point


@pytest.fixture(scope="module")
def start():
    return solve(RUN, SPEED, gait="run")


@pytest.fixture(scope="module")
def flip(start):
    """The flip boundary: the branch in angle at 5 m/s, down, then the plane (angle, speed);
    speed bounded at 4.2 m/s, where the curve lands."""
    return bd.find_boundary(start, ("angle", "speed"), ((15, 25), (4.2, 6.0)), direction=-1)


@pytest.fixture(scope="module")
def plus_one(start):
    """The +1 boundary: the branch in speed at 22 deg, down, then the plane (speed, angle)."""
    return bd.find_boundary(start, ("speed", "angle"), ((3.0, 6.0), (15, 25)), direction=-1)


def _nontrivial(gait):
    return gait.multipliers[1:]


@pytest.mark.parametrize("name", ["flip", "plus_one"])
def test_traced_points_are_gaits_on_the_unit_circle(name, request):
    b = request.getfixturevalue(name)
    assert b.kind == name and len(b.values) > 10
    assert np.all(b.residual_norm < 1e-9)
    target = -1.0 if name == "flip" else 1.0
    for i in range(0, len(b.values), 5):
        params, speed = b.params_at(i)
        gait = solve(params, speed, gait="run", dt_out=0.0)
        assert gait.converged, (i, b.values[i], gait.failure_message)
        assert abs(gait.initial_L - b.unknowns[i, 0]) < AGREE
        assert abs(gait.initial_theta_dot - b.unknowns[i, 1]) < AGREE
        mu = _nontrivial(gait)
        nearest = mu[np.argmin(np.abs(mu - target))]
        # flip: a simple real multiplier, -1 to the residual's order; +1 meets the trivial
        # multiplier, where the eigenvalues split with the square root of the residual
        assert abs(nearest - target) < (1e-6 if name == "flip" else 1e-4)
        # the test function of solve's own multipliers (symmetric in all three) is zero
        test = bd.boundary_test(name, *bd.invariants(multipliers=gait.multipliers), True)
        assert abs(test) < 1e-7


@pytest.mark.parametrize("name", ["flip", "plus_one"])
def test_multiplier_crosses_the_circle_across_the_boundary(name, request):
    b = request.getfixturevalue(name)
    i = len(b.values) // 2
    params, speed = b.params_at(i)
    target = -1.0 if name == "flip" else 1.0
    sides = []
    for factor in (1 - 1e-3, 1 + 1e-3):
        gait = solve(replace(params, angle=params.angle * factor), speed, gait="run", dt_out=0.0)
        assert gait.converged
        mu = _nontrivial(gait)
        nearest = mu[np.argmin(np.abs(mu - target))]
        assert nearest.imag == 0 and abs(nearest.real - target) < 0.1
        sides.append(nearest.real)
    assert min(sides) < target < max(sides)


def test_flip_boundary_meets_the_one_parameter_flip_at_the_same_speed(flip):
    # the curve lands on the speed bound 4.2 m/s exactly; the branch in angle at 4.2 m/s
    # (an independent continuation, its flip located by Illinois steps) flips there too
    assert "bound" in flip.stops
    row = 0 if flip.values[0, 1] == 4.2 else -1
    assert flip.values[row, 1] == 4.2
    angle = flip.values[row, 0]
    gait = solve(replace(RUN, angle=angle + 0.5), 4.2, gait="run")
    branch = continue_branch(gait, "angle", (15, 25), direction=-1)
    flips = [s for s in branch.special if s.kind == "flip"]
    assert flips
    assert abs(flips[0].value - angle) < 1e-7
    assert np.abs(flips[0].unknowns - flip.unknowns[row]).max() < 1e-7
    # and the start: the boundary's point at 5 m/s is the flip of the branch it came from
    (located,) = [s for s in flip.branch.special if s.kind == "flip"]
    assert flip.values[flip.start, 1] == SPEED
    assert abs(flip.values[flip.start, 0] - located.value) < 1e-7


def test_neimark_sacker_boundary_of_the_walk():
    # Table 1's preferred leg: its branch in speed has a Neimark-Sacker point at 1.5993 m/s
    # (tests/test_arclength.py); traced in (speed, K), it lands on K = 20 kN/m
    table1 = ModelParameters(**paper.PREFERRED_PARAMETERS)
    b = bd.find_boundary(
        solve(table1, 1.35),
        ("speed", "stiffness"),
        ((1.35, 1.65), (20000, 24000)),
        kinds=("neimark_sacker",),
    )
    assert b.kind == "neimark_sacker" and b.stops[0] == "bound" and len(b.values) > 5
    for i in range(len(b.values)):
        params, speed = b.params_at(i)
        gait = solve(params, speed, dt_out=0.0)
        assert gait.converged
        pair = gait.multipliers[1:]
        assert np.all(np.abs(pair.imag) > 0.5) and np.abs(np.abs(pair) - 1).max() < 1e-6
    assert b.values[0, 1] == 20000
    branch = continue_branch(solve(replace(table1, stiffness=20000), 1.5), "speed", (1.5, 1.6))
    (located,) = [s for s in branch.special if s.kind == "neimark_sacker"]
    assert abs(located.value - b.values[0, 0]) < 1e-9


def test_flip_boundary_of_the_damped_leg():
    # no trivial multiplier: the test functions over all three (det(I + M)); the solved hip
    # torque is an unknown of every point
    table1 = ModelParameters(**paper.PREFERRED_PARAMETERS, damping=200.0)
    start = solve(table1, 1.35, solve_for="hip-torque")
    b = bd.find_boundary(
        start, ("stiffness", "damping"), ((18000, 24000), (100, 300)), kinds=("flip",)
    )
    assert b.stops == ("bound", "bound") and b.branch.unknown_names[-1] == "hip_torque"
    assert not b.borders_stable.any()  # a second multiplier near -1.8: unstable both sides
    for i in range(0, len(b.values), 5):
        params, speed = b.params_at(i)
        passive = replace(params, hip_torque=0.0)
        gait = solve(passive, speed, solve_for="hip-torque", dt_out=0.0)
        assert gait.converged
        assert abs(gait.params.hip_torque - b.unknowns[i, 3]) < AGREE
        assert np.abs(gait.multipliers + 1).min() < 1e-6


def test_fold_boundary_where_the_walk_ends():
    # Table 1's leg at 0.6 m/s folds in the angle at 23.4959 deg (tests/test_arclength.py);
    # the fold traced in (angle, K) lands on K = 21 kN/m where the branch there folds too
    table1 = ModelParameters(**paper.PREFERRED_PARAMETERS)
    b = bd.find_boundary(
        solve(table1, 0.6),
        ("angle", "stiffness"),
        ((15, 30), (21000, 23000)),
        kinds=("fold",),
        direction=-1,
    )
    assert b.kind == "fold" and b.stops == ("bound", "bound") and len(b.values) > 5
    (located,) = [s for s in b.branch.special if s.kind == "fold"]
    assert abs(b.values[b.start, 0] - located.value) < 1e-9
    row = 0 if b.values[0, 1] == 21000 else -1
    assert b.values[row, 1] == 21000
    gait = solve(replace(table1, stiffness=21000), 0.6)
    branch = continue_branch(gait, "angle", (15, 30), direction=-1)
    (fold,) = [s for s in branch.special if s.kind == "fold"]
    assert abs(fold.value - b.values[row, 0]) < 1e-7
    # independent: cold plain solves find the walk just above the fold's angle, none below
    for i in (row, len(b.values) // 2):
        params, speed = b.params_at(i)
        for factor, exists in ((1 + 1e-4, True), (1 - 1e-4, False)):
            gait = solve(replace(params, angle=params.angle * factor), speed, dt_out=0.0)
            assert gait.converged == exists, (i, factor)


def test_stable_side_and_slowest_stable_speed(plus_one):
    assert plus_one.borders_stable.all()  # mu3 ~ 0 all along the +1 curve
    row = plus_one.slowest_stable()
    speeds = plus_one.values[:, 0]
    assert speeds[row] == speeds.min()
    # the +1 curve stops at the graze test near 3.13 m/s (docs/continuation.md)
    assert plus_one.stops[0] == "grazing" and row == 0
    assert 3.1 < speeds[row] < 3.2
    # gaits just inside the +1 curve (smaller angles) are stable, also near its slowest point
    for i in (np.flatnonzero(speeds >= 3.2)[0], len(speeds) // 2):
        params, speed = plus_one.params_at(i)
        inside = solve(replace(params, angle=params.angle - 0.01), speed, gait="run")
        assert inside.converged and inside.stable, (speed, params.angle)


def test_central_differences_of_the_test_function(plus_one):
    plane = bd._Plane(plus_one.branch, "angle", plus_one.scales[1], "plus_one")
    i = len(plus_one.values) // 2
    y = np.array([*plus_one.unknowns[i], *(plus_one.values[i] / np.array(plus_one.scales))])
    gradients = []
    for step in (1e-4, 1e-5, 1e-6):
        previous, bd.DIFFERENCE_STEP = bd.DIFFERENCE_STEP, step
        try:
            gradients.append(plane.gradient(y))
        finally:
            bd.DIFFERENCE_STEP = previous
    scale = np.abs(gradients[1]).max()
    assert np.abs(gradients[0] - gradients[1]).max() < 1e-5 * scale  # truncation, h^2
    assert np.abs(gradients[2] - gradients[1]).max() < 1e-4 * scale  # noise, 1/h
    assert gradients[1][2] == 0.0  # the speed enters r alone, not the monodromy


@pytest.mark.parametrize("conservative", [True, False])
def test_invariant_test_functions_equal_the_eigenvalue_products(conservative):
    rng = np.random.default_rng(3)
    matrix = rng.normal(size=(3, 3))
    values, vectors = np.linalg.eig(matrix)
    if conservative:  # one eigenvalue exactly 1, as the energy family's
        values[np.argmin(np.abs(values - 1))] = 1.0
        matrix = (vectors @ np.diag(values) @ np.linalg.inv(vectors)).real
    mu = np.linalg.eigvals(matrix)
    rest = sorted(mu, key=lambda z: abs(z - 1))[1:] if conservative else list(mu)
    products = dict(
        flip=np.prod([1 + m for m in rest]),
        plus_one=np.prod([m - 1 for m in rest]),
        neimark_sacker=np.prod([a * b - 1 for a, b in combinations(rest, 2)]),
    )
    for kind, product in products.items():
        for invariants in (bd.invariants(matrix), bd.invariants(multipliers=mu)):
            assert bd.boundary_test(kind, *invariants, conservative) == pytest.approx(
                product.real, rel=1e-10, abs=1e-12
            )


def test_to_frame(plus_one):
    frame = plus_one.to_frame()
    assert list(frame.columns[:5]) == ["speed", "angle", "kind", "mu_max", "borders_stable"]
    assert (frame.kind == "plus_one").all() and len(frame) == len(plus_one.values)
    assert frame.mu_max.to_numpy() == pytest.approx(np.ones(len(frame)), abs=1e-4)


@pytest.mark.parametrize(
    "call, message",
    [
        (lambda b: bd.trace_boundary(b, 0, "flip", "speed", ((3, 6), (3, 6))), "other than"),
        (lambda b: bd.trace_boundary(b, 0, "cusp", "angle", ((3, 6), (15, 25))), "kind must"),
        (lambda b: bd.trace_boundary(b, 0, "flip", "angle", ((3, 6), (23, 25))), "angle must"),
        (lambda b: bd.trace_boundary(b, -1, "flip", "angle", ((3, 6), (15, 25))), "row must"),
    ],
)
def test_clear_errors(plus_one, call, message):
    with pytest.raises(ParameterError, match=message):
        call(plus_one.branch)


def test_command_json_is_the_boundary(plus_one, capsys):
    from rollerwalk.cli.main import main

    argv = "boundary --gait run --radius 0 --stiffness 20000 --vary speed,angle".split()
    argv += ["--range", "3", "6", "15", "25", "--down", "--json"]
    assert main(argv) == 0
    out = json.loads(capsys.readouterr().out)
    (curve,) = out["boundaries"]
    assert curve["kind"] == "plus_one" and curve["stops"] == list(plus_one.stops)
    assert [p["speed"] for p in curve["points"]] == plus_one.values[:, 0].tolist()
    slowest = plus_one.values[plus_one.slowest_stable()]
    assert [out["slowest_stable"][k] for k in ("speed", "angle")] == slowest.tolist()


@pytest.mark.parametrize(
    "argv, message",
    [
        (["--vary", "speed"], "need two different parameters"),
        (["--vary", "speed,speed"], "need two different parameters"),
        (["--vary", "speed,weight"], "need two different parameters"),
        (["--vary", "speed,angle", "--kind", "saddle"], "invalid choice: 'saddle'"),
        (["--vary", "speed,angle", "--range", "6", "3", "15", "25"], "lo <= 5 <= hi"),
        (["--vary", "speed,angle", "--up", "--down"], "not allowed with argument"),
    ],
)
def test_command_refuses_in_one_line(argv, message, capsys):
    from rollerwalk.cli.boundary import main

    with pytest.raises(SystemExit) as exit_:
        main(["--gait", "run", "--radius", "0", "--stiffness", "20000", *argv])
    assert exit_.value.code == 2
    err = capsys.readouterr().err
    assert message in err and err.count("\n") == 1


def test_command_without_a_boundary_exits_1_with_the_reason(capsys):
    from rollerwalk.cli.boundary import main

    argv = "--gait run --radius 0 --stiffness 20000 --vary speed,angle --up".split()
    assert main([*argv, "--range", "4.9", "5.1", "18", "26"]) == 1
    err = capsys.readouterr().err
    assert "no boundary found: up: no flip / plus_one / neimark_sacker point" in err
    assert err.count("\n") == 1


def test_done_when_command_prints_both_boundaries_and_the_slowest_stable_run(tmp_path, capsys):
    # issue 28's command, with the default range (2.5-10 m/s, 11-44 deg): the family of the
    # 5 m/s, 22 deg run meets a flip going up in speed and a +1 going down
    from rollerwalk.cli.main import main

    csv = tmp_path / "boundary.csv"
    argv = "boundary --gait run --radius 0 --stiffness 20000 --vary speed,angle --json".split()
    assert main([*argv, "--csv", str(csv)]) == 0
    out = json.loads(capsys.readouterr().out)
    assert [b["kind"] for b in out["boundaries"]] == ["flip", "plus_one"]
    slowest = out["slowest_stable"]
    assert slowest["kind"] == "plus_one" and 3.1 < slowest["speed"] < 3.2
    assert abs(slowest["mu_max"] - 1) < 1e-4 and slowest["borders_stable"]
    import pandas as pd

    table = pd.read_csv(csv)
    assert sorted(set(table.curve)) == [0, 1] and len(table) == sum(
        len(b["points"]) for b in out["boundaries"]
    )


#: The low-K crack of the Fig. 5 plane at K = 15 kN/m (docs/results.md): the walk continued
#: up in the angle from 21 deg ends where its start's spring reaches the slack length, the
#: one continued down from 23 deg where the swing roller reaches the ground at the upright.
CRACK = {"slack_length": (21.0, 1), "swing_ground": (23.0, -1)}


def _edge_margin(kind, L, angle):
    slack = 1.0 - 0.3
    return slack - L if kind == "slack_length" else L - slack * np.cos(np.radians(angle))


@pytest.mark.parametrize("kind", sorted(CRACK))
def test_start_edges_of_the_walk_are_traced_inside_them(kind):
    angle, direction = CRACK[kind]
    walk = solve(replace(ModelParameters(**paper.PREFERRED_PARAMETERS), stiffness=15000), 1.35)
    walk = solve(replace(walk.params, angle=angle), 1.35)
    box = ((20.0, 30.0), (14000.0, 16000.0))
    b = bd.find_boundary(walk, ("angle", "stiffness"), box, kinds=(kind,), direction=direction)
    assert b.kind == kind and b.stops == ("bound", "bound") and len(b.values) >= 3
    for i in range(len(b.values)):
        params, speed = b.params_at(i)
        L, theta_dot = b.unknowns[i]
        # the margin from the edge, recomputed from the point: EDGE_MARGIN to the tolerance
        assert abs(_edge_margin(kind, L, params.angle) - bd.EDGE_MARGIN) < 1e-9
        half = simulate(params, L, theta_dot, dt_out=0.0)  # a gait: one half cycle returns
        final = half.final_state
        assert abs(final[lay.SS_L] - L) < 1e-8 and abs(final[lay.SS_THETA_DOT] - theta_dot) < 1e-8
    # the start (K = 15 kN/m) is where the branch in the angle ends, by an invalid start, to
    # the edge's margin over the rate the margin closes at along the branch (measured: ~0.5
    # m/deg for the slack length, ~0.07 m/deg for the ground: 2e-6 and 1.5e-5 deg)
    end = b.branch.values[-1]
    assert b.branch.stop == "invalid_start" and b.values[b.start, 1] == 15000.0
    assert abs(b.values[b.start, 0] - end) < 5e-5
    # plain solves a little inside find the walk, a little beyond none
    middle = len(b.values) // 2
    params, speed = b.params_at(middle)
    inside = solve(replace(params, angle=params.angle - direction * 1e-3), speed)
    assert inside.converged
    beyond = replace(params, angle=params.angle + direction * 1e-3)
    for guess in (None, tuple(b.unknowns[middle])):
        assert not solve(beyond, speed, guess=guess, dt_out=0.0).converged


def test_command_traces_an_edge(capsys):
    from rollerwalk.cli.boundary import main

    argv = "--stiffness 15000 --angle 21 --vary angle,stiffness --kind slack_length --up --json"
    assert main([*argv.split(), "--range", "20", "30", "14500", "15500"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert [b["kind"] for b in out["boundaries"]] == ["slack_length"]
