"""Physics invariants of solved gaits, each checked by a route independent of the shooter."""

import numpy as np
import pytest
from conftest import residual_jacobians

from derive.reference import lambdified_half_cycle
from rollerwalk import simulate
from rollerwalk.core.records import problem, tolerances
from rollerwalk.core.shooting import residual
from rollerwalk.generated.layout import GAIT_WALK


def test_energy_conserved_over_half_cycle(table1_gaits):
    """Eq. 4 total energy is constant to 1e-9 relative through all three phases."""
    for gait in table1_gaits:
        energy = gait.half.trajectory["total_energy"]
        assert np.ptp(energy) / energy.mean() < 1e-9


def test_energy_partition_sums_to_total(preferred_gait):
    """Kinetic + spring + gravitational (from mass kinematics) equals the generated Eq. 4 kernel."""
    tr = preferred_gait.half.trajectory
    parts = tr["kinetic_energy"] + tr["spring_energy"] + tr["gravitational_energy"]
    np.testing.assert_allclose(parts, tr["total_energy"], rtol=1e-12)


def test_closed_loop_constraint_holds_in_double_support(table1_gaits):
    """The mass computed through limb 1 and through limb 2 coincide to 1e-10 m."""
    for gait in table1_gaits:
        tr = gait.half.trajectory
        ds = tr["phase"] == 1
        assert ds.sum() > 10
        assert np.abs(tr["constraint_x"][ds]).max() < 1e-10
        assert np.abs(tr["constraint_y"][ds]).max() < 1e-10


def test_limit_cycle_is_periodic(table1_gaits):
    """End state equals start state: L2(tf) = L1(0), theta2_dot(tf) = theta1_dot(0), L2_dot = 0."""
    for gait in table1_gaits:
        final = gait.half.final_state
        assert final[1] == pytest.approx(gait.initial_L, abs=1e-9)
        assert final[2] == pytest.approx(gait.initial_theta_dot, abs=1e-9)
        assert abs(final[3]) < 1e-9


def test_time_reversal_symmetry(preferred_gait):
    """A symmetric gait's stance is mirror symmetric about mid-stance: Fy(t) = Fy(T - t),
    Fx(t) = -Fx(T - t), COP(t) - COP(T/2) odd.  Checked on the interpolated stance curve."""
    s = preferred_gait.stance()
    t, T = s["time"], preferred_gait.stance_time
    probe = np.linspace(0.02, 0.98, 49) * T
    fy = np.interp(probe, t, s["fy"])
    fy_mirror = np.interp(T - probe, t, s["fy"])
    fx = np.interp(probe, t, s["fx"])
    fx_mirror = np.interp(T - probe, t, s["fx"])
    bw = preferred_gait.params.body_weight
    # sampled at 1 ms: linear interpolation error bounds the agreement
    assert np.abs(fy - fy_mirror).max() / bw < 2e-3
    assert np.abs(fx + fx_mirror).max() / bw < 2e-3
    peaks = preferred_gait.peak_forces_bw()
    assert peaks["peak_fx_bw"] == pytest.approx(-peaks["min_fx_bw"], rel=1e-3)


def test_map_jacobian_matches_finite_differences(preferred_gait):
    """Variational equations + saltation matrices vs central differences of the half-cycle map."""
    params = preferred_gait.params
    p = params.to_array()
    u = np.array([preferred_gait.initial_L, preferred_gait.initial_theta_dot])
    phi = residual(u, problem(p, GAIT_WALK, 1.35), tolerances(1e-12, 1e-14, 10.0), 3).phi_final

    def final(z):
        return simulate(params, *z, rtol=1e-13, dt_out=0).final_state[1:]

    z0 = np.array([u[0], u[1], 0.0])
    h = 1e-6
    fd = np.column_stack([(final(z0 + h * e) - final(z0 - h * e)) / (2 * h) for e in np.eye(3)])
    np.testing.assert_allclose(phi[1:, :], fd, atol=1e-6 * np.abs(fd).max())


def test_residual_jacobian_matches_finite_differences(preferred_gait):
    """The shooter's exact 4x2 residual Jacobian (incl. the speed row) vs central differences."""
    jac, fd = residual_jacobians(preferred_gait, 1.35)
    np.testing.assert_allclose(jac, fd, atol=1e-6 * np.abs(fd).max())


def test_trivial_floquet_multiplier_is_one(table1_gaits):
    """Energy conservation makes one multiplier exactly 1 (up to integration accuracy)."""
    for gait in table1_gaits:
        assert abs(gait.multipliers[0] - 1.0) < 1e-7


def test_half_cycle_matches_scipy_baseline(preferred_gait):
    """Compiled DOP853 + dense-output events vs solve_ivp(DOP853) on the lambdified model."""
    ref = lambdified_half_cycle(
        preferred_gait.params.to_array(),
        preferred_gait.initial_L,
        preferred_gait.initial_theta_dot,
        rtol=1e-12,
        atol=1e-14,
    )
    ours = simulate(
        preferred_gait.params,
        preferred_gait.initial_L,
        preferred_gait.initial_theta_dot,
        rtol=1e-12,
        dt_out=0,
    )
    # docs/results.md states agreement to 1e-12 (observed ~4e-14 here)
    assert ours.step_length == pytest.approx(ref.step_length, rel=1e-12)
    assert ours.half_period == pytest.approx(ref.half_period, rel=1e-12)
    assert ours.touchdown_time == pytest.approx(ref.touchdown_time, rel=1e-12)
    assert ours.liftoff_time == pytest.approx(ref.liftoff_time, rel=1e-12)
    np.testing.assert_allclose(ours.final_state, ref.final_state, rtol=0, atol=1e-12)


def test_event_located_on_guard(preferred_gait):
    """At the located touchdown the guard L1 cos(theta1) - L0 cos(Theta) is zero to 1e-12 m."""
    tr = preferred_gait.half.trajectory
    t = tr["t"]
    at_touchdown = np.flatnonzero(np.isclose(t, preferred_gait.half.touchdown_time, atol=0))
    assert at_touchdown.size == 2  # recorded just before and just after the reset
    params = preferred_gait.params
    i = at_touchdown[0]
    guard = tr["L1"][i] * np.cos(tr["theta1"][i]) - params.slack_length * np.cos(
        np.radians(params.angle)
    )
    assert abs(guard) < 1e-12


@pytest.mark.slow
def test_reported_residual_is_the_stored_half_cycles():
    """The residual a Gait reports is that of the half cycle it stores (the final run with
    sensitivities), and it is below the tolerance: before, a search converged on residual-only
    runs could store a half cycle whose residual was up to 40x larger (8 of 461 gaits here)."""
    from rollerwalk import ModelParameters, solve

    rng = np.random.default_rng(1)
    n = 1000
    points = zip(
        rng.uniform(12000, 40000, n),
        rng.uniform(15, 32, n),
        rng.uniform(0.8, 1.8, n),
        rng.uniform(0, 0.45, n),
    )
    converged = 0
    for stiffness, angle, speed, radius in points:
        gait = solve(
            ModelParameters(radius=radius, stiffness=stiffness, angle=angle), speed, dt_out=0
        )
        if not gait.converged:
            continue
        converged += 1
        x = gait.half.final_state
        r = [
            x[1] - gait.initial_L,
            x[2] - gait.initial_theta_dot,
            x[3],
            gait.step_length / gait.half_period - speed,
        ]
        stored = float(np.sqrt(np.sum(np.square(r))))
        assert stored < 1e-9
        assert stored == pytest.approx(gait.residual_norm, rel=1e-12)
    assert converged > 400


def _continue_until_lost(stiffness, angles):
    """Continuation of the walk over ``angles`` (deg; R = 0.3 m, v = 1.35 m/s), each gait
    warm-started from the last: the gaits found, up to the first angle without one."""
    from rollerwalk import ModelParameters, solve

    found, guess = [], None
    for angle in angles:
        gait = solve(
            ModelParameters(radius=0.3, stiffness=stiffness, angle=angle), 1.35, guess=guess
        )
        if not gait.converged:
            break
        found.append(gait)
        guess = (gait.initial_L, gait.initial_theta_dot)
    return found


def test_the_walk_ends_at_slack_length_and_where_the_swing_roller_lands_at_the_upright():
    """The thin band without gaits across the low-K corner of the benchmark map (docs/physics.md,
    "Where the walk ends") is the model's: at K = 15 kN/m the walk continued up in Theta ends as
    L1(0) reaches the slack length L0 = H - R (the stance spring unloaded at the upright, the
    admissible starts' bound); continued down from the far side it ends where the swing
    roller reaches the ground at the upright, L1(0) = L0 cos(Theta) (the other bound), not at a
    fold: no multiplier reaches 1; between them the full default search finds no walk."""
    from rollerwalk import ModelParameters, solve

    slack = 1.0 - 0.3
    below = _continue_until_lost(15000.0, np.arange(21.8, 22.5, 0.01))
    assert 21.95 < below[-1].params.angle < 22.15
    angles = np.array([g.params.angle for g in below])
    gaps = np.array([slack - g.initial_L for g in below])
    assert gaps[-1] < 5e-3 and np.all(np.diff(gaps) < 0)  # closing on L0 all the way
    # ... as a square root (gap^2 linear in Theta): extrapolated, L1(0) = L0 just past the
    # last gait, before the first angle without one
    slope, offset = np.polyfit(angles[-4:], gaps[-4:] ** 2, 1)
    assert angles[-1] < -offset / slope < angles[-1] + 0.01
    above = _continue_until_lost(15000.0, np.arange(22.86, 22.2, -0.01))
    assert 22.55 < above[-1].params.angle < 22.75
    # the swing roller's clearance at the upright closes, linearly: extrapolated, it lands
    # just past the last gait; the multiplier nearest 1 stays ~0.01 away (1.009 at the end,
    # tests/test_boundary_findings.py)
    angles = np.array([g.params.angle for g in above])
    clearance = np.array([g.initial_L - slack * np.cos(np.radians(g.params.angle)) for g in above])
    assert clearance[-1] < 1e-3 and np.all(np.diff(clearance) < 0)
    slope, offset = np.polyfit(angles[-4:], clearance[-4:], 1)
    assert angles[-1] - 0.01 < -offset / slope < angles[-1]
    distance = [np.min(np.abs(np.abs(g.multipliers[1:]) - 1.0)) for g in above]
    assert distance[-1] > 5e-3
    middle = solve(ModelParameters(radius=0.3, stiffness=15000.0, angle=22.35), 1.35)
    assert not middle.converged
