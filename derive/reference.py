"""Reference simulators that do not use rollerwalk's compiled runtime (for tests and benchmarks).

* :func:`lambdified_half_cycle` is the baseline a user would write without rollerwalk: the
  same symbolic model lambdified from SymPy and integrated phase by phase with
  ``scipy.integrate.solve_ivp`` and terminal events.
* :func:`point_feet_half_cycle` is an independent route for R = 0: Newton's law for the mass in
  Cartesian coordinates with straight springs from point feet (derive/cartesian.py) - no limb
  angles, no Lagrangian, no loop-closure Jacobian; :func:`point_feet_running_half_cycle` is
  the same for running (stance, ballistic flight, stance: the spring-mass runner).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from functools import cache

import numpy as np
import sympy as sp
from scipy.integrate import solve_ivp

from . import flight, kernels, variants
from .cartesian import mass_acceleration_point_feet
from .symbols import PARAMS, H, K, M, R, g, t


@dataclass(frozen=True)
class ReferenceResult:
    touchdown_time: float
    liftoff_time: float
    half_period: float
    step_length: float
    final_state: np.ndarray  # (theta, L, theta_dot, L_dot) of limb 2 (lambdified) or (x, y, vx, vy)
    rhs_evaluations: int


@cache
def _functions():
    """Lambdified (t, state, params) -> value for the RHS, events and resets of derive.kernels
    (t: time from the half cycle's upright start, which the swing angle of a retracting limb
    depends on; derive/variants.py)."""
    ss, ds, fl = kernels.SS_STATE.symbols, kernels.DS_STATE.symbols, kernels.FL_STATE.symbols

    def make(expr, state):
        expr = variants.in_parameters(expr).subs(kernels.L0, H - R)
        return sp.lambdify(
            (t, state, PARAMS),
            list(expr) if isinstance(expr, sp.MatrixBase) else expr,
            "math",
            cse=True,
        )

    return dict(
        ss_rhs=make(kernels.single_support_rhs(), ss),
        ds_rhs=make(kernels.double_support_rhs(), ds),
        ss_events=make(kernels.single_support_events(), ss),
        ds_events=make(kernels.double_support_events(), ds),
        touchdown_reset=make(kernels.touchdown_reset(), ss),
        step_length=make(kernels.touchdown_step_length(), ss),
        liftoff_reset=make(kernels.liftoff_reset(), ds),
        fl_rhs=make(flight.flight_rhs(), fl),
        fl_events=make(kernels.flight_events(), fl),
        takeoff_reset=make(flight.takeoff_state(), ss),
        landing_reset=make(flight.touchdown_state(), fl),
        landing_step_length=make(flight.touchdown_step_length(), fl),
    )


def _event(function, index, direction, p):
    def event(time, y):
        return function(time, y, p)[index]

    event.terminal = True
    event.direction = direction
    return event


def lambdified_half_cycle(
    p, L, theta_dot, L_dot=0.0, *, rtol=1e-10, atol=1e-12, t_max=10.0, gait="walk"
) -> ReferenceResult | None:
    """One half cycle of ``gait`` ("walk" or "run") with solve_ivp(DOP853); None if any phase
    ends on a failure guard.  For a run, ``touchdown_time`` is the landing from flight and
    ``liftoff_time`` the take-off."""
    f = _functions()
    p = tuple(float(v) for v in p)
    nfev = 0
    ss_directions = (-1, 1, 1, -1, -1)
    # (phase, rhs, guards, armed guard indices, their directions, goal guard)
    if gait == "walk":
        plan = (
            ("ss1", f["ss_rhs"], f["ss_events"], (0, 1, 3, 4), ss_directions, 0),  # touchdown
            ("ds", f["ds_rhs"], f["ds_events"], (0, 1, 2, 3), (1, 1, -1, -1), 0),  # liftoff
            ("ss2", f["ss_rhs"], f["ss_events"], (2, 1, 3, 4), ss_directions, 2),  # upright
        )
    else:
        plan = (
            ("ss1", f["ss_rhs"], f["ss_events"], (1, 3, 4), ss_directions, 1),  # take-off
            ("fl", f["fl_rhs"], f["fl_events"], (0, 1), (-1, -1), 0),  # touchdown
            ("ss2", f["ss_rhs"], f["ss_events"], (2, 1, 3, 4), ss_directions, 2),  # upright
        )
    y = [0.0, float(L), float(theta_dot), float(L_dot)]
    t = 0.0
    times = {}
    step = math.nan
    for name, rhs, guards, armed, directions, goal in plan:
        events = [_event(guards, i, directions[i], p) for i in armed]
        sol = solve_ivp(
            lambda time, state, par=p, fun=rhs: fun(time, state, par),
            (t, t_max),
            y,
            method="DOP853",
            rtol=rtol,
            atol=atol,
            events=events,
        )
        nfev += sol.nfev
        hit = [k for k, te in enumerate(sol.t_events) if len(te)]
        if not hit or armed[hit[0]] != goal:
            return None
        t = float(sol.t_events[hit[0]][0])
        state = sol.y_events[hit[0]][0]
        times[name] = t
        if name == "ss1" and gait == "walk":
            step = f["step_length"](t, state, p)
            y = list(f["touchdown_reset"](t, state, p))
        elif name == "ss1":
            y = list(f["takeoff_reset"](t, state, p))
        elif name == "ds":
            y = list(f["liftoff_reset"](t, state, p))
        elif name == "fl":
            step = f["landing_step_length"](t, state, p)
            y = list(f["landing_reset"](t, state, p))
        else:
            y = list(state)
    if gait == "walk":
        return ReferenceResult(times["ss1"], times["ds"], times["ss2"], step, np.array(y), nfev)
    return ReferenceResult(times["fl"], times["ss1"], times["ss2"], step, np.array(y), nfev)


@cache
def _point_feet_acceleration():
    x, y, foot1, foot2 = sp.symbols("x y foot1 foot2", real=True)
    slack = H - R
    single = mass_acceleration_point_feet((foot1,), x, y, K, slack).subs(R, 0)
    double = mass_acceleration_point_feet((foot1, foot2), x, y, K, slack).subs(R, 0)
    args = (x, y, foot1, foot2, M, g, H, K)
    return sp.lambdify(args, list(single), "math"), sp.lambdify(args, list(double), "math")


def _to_event(rhs, y0, t0, event, rtol, atol, what):
    """SciPy's DOP853 from (t0, y0) to the first zero of ``event`` (within 10 s): (time,
    state there, RHS evaluations)."""
    event.terminal = True
    sol = solve_ivp(rhs, (t0, t0 + 10.0), y0, method="DOP853", rtol=rtol, atol=atol, events=[event])
    if not len(sol.t_events[0]):
        raise RuntimeError(f"{what}: phase did not end")
    return float(sol.t_events[0][0]), sol.y_events[0][0], sol.nfev


def point_feet_half_cycle(
    mass, gravity, height, stiffness, angle, L, theta_dot, *, rtol=1e-12, atol=1e-14
) -> ReferenceResult:
    """R = 0 half cycle in Cartesian coordinates: mass (x, y) over foot 1 at x = 0 initially."""
    single, double = _point_feet_acceleration()
    slack = height
    touchdown_height = slack * math.cos(angle)

    def integrate(acceleration, y0, t0, feet, event):
        def rhs(_t, s):
            ax, ay = acceleration(s[0], s[1], feet[0], feet[1], mass, gravity, height, stiffness)
            return [s[2], s[3], ax, ay]

        return _to_event(rhs, y0, t0, event, rtol, atol, "point-foot reference")

    start = [0.0, L, L * theta_dot, 0.0]  # upright: forward speed L theta_dot, L_dot = 0

    def touchdown(_t, s):
        return s[1] - touchdown_height

    touchdown.direction = -1
    t_td, s_td, n1 = integrate(single, start, 0.0, (0.0, 0.0), touchdown)
    foot2 = s_td[0] + slack * math.sin(angle)

    def liftoff(_t, s):
        return math.hypot(s[0], s[1]) - slack

    liftoff.direction = 1
    t_lo, s_lo, n2 = integrate(double, s_td, t_td, (0.0, foot2), liftoff)

    def upright(_t, s):
        return s[0] - foot2

    upright.direction = 1
    t_f, s_f, n3 = integrate(single, s_lo, t_lo, (foot2, 0.0), upright)
    return ReferenceResult(t_td, t_lo, t_f, foot2, s_f, n1 + n2 + n3)


def point_feet_running_half_cycle(
    mass, gravity, height, stiffness, angle, L, theta_dot, *, rtol=1e-12, atol=1e-14
) -> ReferenceResult:
    """R = 0 running half cycle in Cartesian coordinates: stance on foot 1 (x = 0) from the
    upright instant until the spring is slack, ballistic flight until the other leg, slack at
    ``angle`` from the vertical, reaches the ground, stance on foot 2 until the mass is over
    it.  ``liftoff_time`` is the take-off time."""
    single, _ = _point_feet_acceleration()
    slack = height
    touchdown_height = slack * math.cos(angle)

    def phase(acceleration, y0, t0, foot, event):
        def rhs(_t, s):
            if acceleration is None:  # flight: gravity alone
                return [s[2], s[3], 0.0, -gravity]
            ax, ay = acceleration(s[0], s[1], foot, 0.0, mass, gravity, height, stiffness)
            return [s[2], s[3], ax, ay]

        return _to_event(rhs, y0, t0, event, rtol, atol, "point-foot running reference")

    def takeoff(_t, s):
        return math.hypot(s[0], s[1]) - slack

    takeoff.direction = 1
    t_to, s_to, n1 = phase(single, [0.0, L, L * theta_dot, 0.0], 0.0, 0.0, takeoff)

    def touchdown(_t, s):
        return s[1] - touchdown_height

    touchdown.direction = -1
    t_td, s_td, n2 = phase(None, s_to, t_to, 0.0, touchdown)
    foot2 = s_td[0] + slack * math.sin(angle)

    def upright(_t, s):
        return s[0] - foot2

    upright.direction = 1
    t_f, s_f, n3 = phase(single, s_td, t_td, foot2, upright)
    return ReferenceResult(t_td, t_to, t_f, foot2, s_f, n1 + n2 + n3)
