"""Pseudo-arclength continuation (rollerwalk/solve/arclength.py, issue 28 item 1), checked
against independent routes: every traced point is a gait the shooter (``solve``, cold and
warm-started) reproduces; a fold is where plain solves on a fine grid of the parameter lose
the gait; flip and Neimark-Sacker points sit between plain solves whose multipliers bracket
-1 and the unit circle; a damping branch lands on the paper's gait at zero damping."""

from dataclasses import replace

import numpy as np
import pytest

from rollerwalk import ModelParameters, ParameterError, simulate, solve
from rollerwalk.generated import layout as lay
from rollerwalk.model import paper
from rollerwalk.solve.arclength import continue_branch, switch_branch
from rollerwalk.solve.periodic import continuation
from rollerwalk.solve.stride import solve_stride

TABLE1 = ModelParameters(**paper.PREFERRED_PARAMETERS)
SPEED = paper.PREFERRED_SPEED
#: Table 1's leg at 0.6 m/s: its branch in the angle folds (the smallest angle) near 23.5 deg.
SLOW = 0.6
#: Plain solves and traced points agree to this in (L m, theta_dot rad/s).
AGREE = 1e-8


@pytest.fixture(scope="module")
def table1():
    return solve(TABLE1, SPEED)


@pytest.fixture(scope="module")
def stiffness_branch(table1):
    return continue_branch(table1, "stiffness", (18000, 24000))


@pytest.fixture(scope="module")
def fold_branch():
    return continue_branch(solve(TABLE1, SLOW), "angle", (15.0, 30.0), direction=-1)


def _state(gait):
    return np.array([gait.initial_L, gait.initial_theta_dot])


def _reproduced(branch, rows, cold, mu_tol=1e-5):
    """The largest distance from each row's unknowns to solve's gait at its parameters, whose
    multipliers agree to ``mu_tol`` relative to max(1, |mu|)."""
    worst = 0.0
    for i in rows:
        params, speed = branch.params_at(i)
        guess = None if cold else tuple(branch.unknowns[i])
        gait = solve(params, speed, guess=guess, dt_out=0.0)
        assert gait.converged, (i, branch.values[i], gait.failure_message)
        worst = max(worst, np.abs(_state(gait) - branch.unknowns[i]).max())
        mu = branch.multipliers[i]
        assert np.all(np.abs(gait.multipliers - mu) < mu_tol * np.maximum(1.0, np.abs(mu)))
    return worst


def test_branch_points_are_gaits_solve_reproduces(stiffness_branch):
    b = stiffness_branch
    assert b.stop == "bound" and b.values[-1] == 24000 and b.values[0] == 22000
    assert len(b.values) >= 5 and np.all(np.diff(b.values) > 0)
    assert np.all(b.residual_norm < 1e-9)
    rows = range(len(b.values))
    assert _reproduced(b, rows, cold=False) < AGREE
    assert _reproduced(b, rows, cold=True) < AGREE


def test_both_directions_and_the_other_bound(table1):
    down = continue_branch(table1, "angle", (24.0, 26.0), direction=-1)
    assert down.stop == "bound" and down.values[-1] == 24.0
    assert np.all(np.diff(down.values) < 0)
    assert _reproduced(down, range(len(down.values)), cold=True) < AGREE


def test_flip_located_between_solves_bracketing_minus_one(stiffness_branch):
    flips = [s for s in stiffness_branch.special if s.kind == "flip"]
    assert len(flips) == 1
    flip = flips[0]
    assert stiffness_branch.point_kind[flip.index] == "flip"
    assert stiffness_branch.values[flip.index] == flip.value
    assert 22000 < flip.value < 24000
    assert np.abs(flip.multipliers[1:] + 1).min() < 1e-6
    # independent: the multiplier nearest -1 of plain cold solves on either side brackets -1
    sides = []
    for factor in (1 - 1e-4, 1 + 1e-4):
        gait = solve(replace(TABLE1, stiffness=flip.value * factor), SPEED, dt_out=0.0)
        assert gait.converged
        mu = gait.multipliers[1:]
        nearest = mu[np.argmin(np.abs(mu + 1))]
        assert abs(nearest.imag) == 0 and abs(nearest.real + 1) < 1e-2
        sides.append(nearest.real)
    assert min(sides) < -1 < max(sides)


def test_fold_where_plain_solves_lose_the_gait(fold_branch):
    b = fold_branch
    folds = [s for s in b.special if s.kind == "fold"]
    assert len(folds) == 1
    fold = folds[0]
    assert abs(b.tangent_parameter[fold.index]) < 1e-8
    # the branch turns there: the angle falls to the fold, then rises on the other gait
    assert np.all(b.values >= fold.value - 1e-12)
    assert b.values[fold.index - 1] > fold.value < b.values[fold.index + 1]
    assert len(b.values) > fold.index + 2
    # the gaits either side are the shooter's; at the fold itself the gait at a fixed angle
    # is a double root, found only to ~sqrt(residual tolerance)
    rows = [i for i in range(len(b.values)) if i != fold.index]
    assert _reproduced(b, rows, cold=False) < AGREE
    assert _reproduced(b, [fold.index], cold=False, mu_tol=1e-2) < 1e-4
    # independent: cold plain solves on a fine grid find a gait just above the fold, none below
    for step in (1e-3, 1e-4, 1e-5):
        above = solve(replace(TABLE1, angle=fold.value * (1 + step)), SLOW, dt_out=0.0)
        below = solve(replace(TABLE1, angle=fold.value * (1 - step)), SLOW, dt_out=0.0)
        assert above.converged, step
        assert not below.converged, step


def test_neimark_sacker_between_solves_on_either_side_of_the_circle(table1):
    b = continue_branch(table1, "speed", (1.35, 1.65))
    sacker = [s for s in b.special if s.kind == "neimark_sacker"]
    assert len(sacker) == 1
    point = sacker[0]
    pair = point.multipliers[1:]
    assert np.all(np.abs(pair.imag) > 0.1) and np.allclose(np.abs(pair), 1.0, atol=1e-6)
    moduli = []
    for factor in (1 - 1e-4, 1 + 1e-4):
        gait = solve(TABLE1, point.value * factor, dt_out=0.0)
        assert gait.converged and np.all(np.abs(gait.multipliers[1:].imag) > 0.1)
        moduli.append(abs(gait.multipliers[1]))
    assert min(moduli) < 1 < max(moduli)


def test_the_family_ends_where_straight_steps_lose_it(table1):
    b = continue_branch(table1, "stiffness", (15000, 40000))
    assert b.stop == "grazing", b.stop_message
    end = b.values[-1]
    # independent: periodic.py's straight-line continuation (warm-started plain solves) follows
    # the gait to just before the end and loses it just after
    close = continuation(TABLE1, replace(TABLE1, stiffness=end * (1 - 1e-3)), SPEED, steps=40)
    assert close.converged
    assert (
        abs(close.initial_L - np.interp(close.params.stiffness, b.values, b.unknowns[:, 0])) < 1e-4
    )
    lost = continuation(TABLE1, replace(TABLE1, stiffness=end * (1 + 1e-3)), SPEED, steps=40)
    assert not lost.converged


def test_mass_by_central_differences_is_the_stiffness_branch_rescaled(stiffness_branch):
    # the equations of motion hold K / M alone: the gait at mass M is Table 1's at stiffness
    # K 80 / M, an independent route for the mass's central-difference column
    b = continue_branch(solve(TABLE1, SPEED), "mass", (70.0, 90.0), direction=-1)
    assert b.stop == "bound" and b.values[-1] == 70.0
    for i, mass in enumerate(b.values):
        gait = solve(replace(TABLE1, stiffness=22000 * 80 / mass), SPEED, dt_out=0.0)
        assert np.abs(_state(gait) - b.unknowns[i]).max() < AGREE
    (flip,) = b.special
    assert flip.kind == "flip"
    exact = stiffness_branch.special[0].value
    assert 22000 * 80 / flip.value == pytest.approx(exact, rel=1e-7)


def test_damping_branch_lands_on_the_papers_gait():
    damped = solve(replace(TABLE1, damping=200.0), SPEED, solve_for="hip-torque")
    b = continue_branch(damped, "damping", (0.0, 400.0), direction=-1)
    assert b.stop == "bound" and b.values[-1] == 0.0
    assert b.unknown_names == ("L", "theta_dot", "L_dot", "hip_torque")
    paper = solve(TABLE1, SPEED)
    L, theta_dot, L_dot, torque = b.unknowns[-1]
    assert abs(L - paper.initial_L) < AGREE and abs(theta_dot - paper.initial_theta_dot) < AGREE
    assert abs(L_dot) < AGREE and abs(torque) < 1e-6
    # an interior point is the square shooter's gait, solved cold
    i = len(b.values) // 2
    params, speed = b.params_at(i)
    gait = solve(replace(params, hip_torque=0.0), speed, solve_for="hip-torque", dt_out=0.0)
    found = [gait.initial_L, gait.initial_theta_dot, gait.initial_L_dot, gait.params.hip_torque]
    assert np.abs(np.array(found) - b.unknowns[i]).max() < 1e-7


def test_period_two_branch_born_at_the_flip(stiffness_branch):
    flip = stiffness_branch.special[0]
    strides = switch_branch(stiffness_branch, flip)
    assert strides.halves == 2 and strides.unknown_names == ("L", "theta_dot", "L_dot")
    assert len(strides.values) >= 5 and np.all(strides.residual_norm < 1e-9)
    rows = [lay.SS_L, lay.SS_THETA_DOT, lay.SS_L_DOT]
    for i, z in enumerate(strides.unknowns):
        params, speed = strides.params_at(i)
        # independent: two plain half cycles return to the start at the mean speed, one does not
        first = simulate(params, *z, dt_out=0.0)
        second = simulate(params, *first.final_state[rows], dt_out=0.0)
        assert np.abs(second.final_state[rows] - z).max() < AGREE
        assert np.abs(first.final_state[rows] - z).max() > 1e-4
        distance = first.step_length + second.step_length
        assert abs(distance / (first.half_period + second.half_period) - speed) < 1e-9
        if i:  # (at the first, a hair from the flip, the stride's Jacobian is near singular)
            # solve_stride's Gauss-Newton from a perturbed start finds the same stride, to the
            # residual tolerance over the Jacobian's smallest scale: near the flip a stride
            # multiplier is near +1 and the stride at a fixed K is that ill-conditioned
            stride = solve_stride(params, speed, tuple(z + [1e-5, -1e-5, 1e-5]), dt_out=0.0)
            assert stride.converged and not stride.symmetric
            gap = min(1.0, np.abs(strides.multipliers[i, 1:] - 1).min())
            assert np.abs(np.array(stride.initial_state) - z).max() < AGREE / gap
    # a period doubling is a pitchfork of the stride map: the parameter moves with the square
    # of the amplitude (twice the amplitude, four times the offset from the flip)
    offsets = [
        switch_branch(stiffness_branch, flip, amplitude=a, max_points=1).values[0] - flip.value
        for a in (1e-3, 2e-3)
    ]
    assert 3.6 < offsets[1] / offsets[0] < 4.4
    # the stride map of the born stride has the flip's -1 squared: a multiplier +1 beside the
    # trivial one, to the amplitude's order
    assert np.abs(strides.multipliers[0, 1:] - 1).min() < 1e-4


def test_period_two_branch_of_the_damped_leg():
    damped = solve(replace(TABLE1, damping=200.0), SPEED, solve_for="hip-torque")
    b = continue_branch(damped, "stiffness", (18000, 24000))
    (flip,) = b.special
    strides = switch_branch(b, flip)
    assert strides.unknown_names == ("L", "theta_dot", "L_dot", "hip_torque")
    assert len(strides.values) >= 5
    for i in range(1, len(strides.values), 4):
        params, speed = strides.params_at(i)
        guess = tuple(strides.unknowns[i] + [1e-5, -1e-5, 1e-5, 0.0])
        passive = replace(params, hip_torque=0.0)
        stride = solve_stride(passive, speed, guess, solve_for="hip-torque", dt_out=0.0)
        assert stride.converged and not stride.symmetric
        found = [*stride.initial_state, stride.params.hip_torque]
        gap = min(1.0, np.abs(strides.multipliers[i] - 1).min())  # no trivial multiplier
        assert np.abs(np.array(found) - strides.unknowns[i]).max() < AGREE / gap


def test_switching_needs_a_flip(fold_branch):
    with pytest.raises(ParameterError, match="a flip point"):
        switch_branch(fold_branch, fold_branch.special[0])


def test_to_frame(stiffness_branch):
    frame = stiffness_branch.to_frame()
    assert len(frame) == len(stiffness_branch.values)
    assert list(frame.columns[:5]) == [
        "stiffness",
        "L",
        "theta_dot",
        "arclength",
        "tangent_parameter",
    ]
    assert (frame.point_kind == "flip").sum() == 1
    assert frame.mu2_re.to_numpy() == pytest.approx(stiffness_branch.multipliers[:, 1].real)
    assert frame.stable.dtype == bool


@pytest.mark.parametrize(
    "parameter, bounds, options, message",
    [
        ("weight", (50, 90), {}, "parameter must be one of"),
        ("damping", (0, 100), {}, "needs a gait of the damped, actuated leg"),
        ("stiffness", (23000, 30000), {}, "lo <= 22000 <= hi"),
        ("stiffness", (20000, 30000), {"direction": 0}, "direction must be 1 or -1"),
        ("stiffness", (20000, 30000), {"ds": 1.0}, "ds_min <= ds <= ds_max"),
    ],
)
def test_clear_errors(table1, parameter, bounds, options, message):
    with pytest.raises(ParameterError, match=message):
        continue_branch(table1, parameter, bounds, **options)


def test_command_offers_every_parameter():
    from rollerwalk.cli.branch import VARIABLE
    from rollerwalk.solve.arclength import PARAMETERS

    assert sorted(v.replace("-", "_") for v in VARIABLE) == sorted(PARAMETERS)


def test_command_json_is_the_branch(stiffness_branch, capsys):
    import json

    from rollerwalk.cli.branch import main

    assert main(["--vary", "stiffness", "--range", "18000", "24000", "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert out["stop"] == "bound" and [s["kind"] for s in out["special"]] == ["flip"]
    values = [row["stiffness"] for row in out["points"]]
    assert values == stiffness_branch.values.tolist()
    assert out["special"][0]["value"] == stiffness_branch.special[0].value


def test_command_switches_at_the_flip(stiffness_branch, capsys):
    import json

    from rollerwalk.cli.branch import main

    argv = ["--vary", "stiffness", "--range", "18000", "24000", "--switch", "--json"]
    assert main(argv) == 0
    strides = json.loads(capsys.readouterr().out)["period_two"]
    expected = switch_branch(stiffness_branch, stiffness_branch.special[0])
    assert strides["halves"] == 2 and strides["stop"] == expected.stop
    assert [row["stiffness"] for row in strides["points"]] == expected.values.tolist()
    assert [row["L_dot"] for row in strides["points"]] == expected.unknowns[:, 2].tolist()


@pytest.mark.parametrize(
    "argv, message",
    [
        (["--vary", "weight", "--range", "50", "90"], "invalid choice: 'weight'"),
        (["--vary", "stiffness", "--range", "23000", "30000"], "lo <= 22000 <= hi"),
        (["--vary", "hip-torque", "--range", "0", "1"], "needs a gait of the damped"),
        (["--vary", "angle", "--range", "20", "30", "--ds-max", "0"], "ds must be a positive"),
    ],
)
def test_command_refuses_in_one_line(argv, message, capsys):
    from rollerwalk.cli.branch import main

    with pytest.raises(SystemExit) as exit_:
        main(argv)
    assert exit_.value.code == 2
    err = capsys.readouterr().err
    assert message in err and err.count("\n") == 1
