"""What gets compiled: every generated kernel as a symbolic expression plus its documentation.

Each :class:`Kernel` names its inputs (flat arrays whose element order comes from
:mod:`derive.layout`), its output (a matrix written into ``out`` or a scalar returned), the
paper equation it implements and the derive function its expression comes from (written into
the generated docstring, and into docs/equations.md's trail).  :mod:`derive.codegen` renders
these; tests lambdify the same
expressions to check the generated code.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cache

import sympy as sp

from . import actuation, flight, layout, variants
from .constraint import leading_rates
from .kinematics import (
    centre_of_pressure,
    gravitational_energy,
    kinetic_energy,
    mass_position,
    mass_velocity,
    spring_energy,
    total_energy,
)
from .lagrange import double_support_accelerations, single_support_accelerations
from .reactions import ground_reaction
from .symbols import L0, LEADING, PARAMS, STANCE, TRAILING, H, R, Theta, push_off, t
from .variants import Theta_td, time_derivative


@dataclass(frozen=True)
class Argument:
    """A flat float array argument: its name, symbols in element order, and their declarations
    (``scalar``: a single float passed as itself, e.g. the time t)."""

    name: str
    symbols: tuple[sp.Symbol, ...]
    quantities: tuple[layout.Quantity, ...]
    scalar: bool = False


@dataclass(frozen=True)
class Kernel:
    name: str
    summary: str
    equation: str
    arguments: tuple[Argument, ...]
    output: sp.Expr | sp.Matrix
    output_doc: str
    derived_by: str  # the derive function(s) the expression comes from
    #: a kernel whose output this one writes first, into a ``rates`` argument before ``out``:
    #: one pass for the variational equations' rates and Jacobian, each from its own CSE (so
    #: the rates are those of the rates kernel to the last bit), inputs and sin/cos shared
    rates: Kernel | None = None
    #: add the output into ``out`` (and ``rates``) instead of writing it, skipping zero entries:
    #: the terms a variant adds to the paper's kernels (derive/actuation.py)
    accumulate: bool = False

    @property
    def returns_scalar(self) -> bool:
        return not isinstance(self.output, sp.MatrixBase)

    def in_parameters(self):
        """The output with L0 = H - R and Theta_td = Theta - omega t: a function of the
        arguments alone."""
        return variants.in_parameters(self.output).subs(L0, H - R)


SS_STATE = Argument(
    "x", (STANCE.theta, STANCE.L, STANCE.theta_dot, STANCE.L_dot), layout.SINGLE_SUPPORT_STATE
)
DS_STATE = Argument(
    "x",
    (TRAILING.theta, TRAILING.L, TRAILING.theta_dot, TRAILING.L_dot, LEADING.theta, LEADING.L),
    layout.DOUBLE_SUPPORT_STATE,
)
FL_STATE = Argument("x", flight.FLIGHT, layout.FLIGHT_STATE)
REST_OFFSET = Argument(
    "rest_offset",
    (actuation.rest_offset,),
    (
        layout.Quantity(
            "rest_offset", "m", 0.0, "the limb's rest length less L0 (push-off in double support)"
        ),
    ),
    scalar=True,
)
PARAMETERS = Argument("p", PARAMS, layout.PARAMETERS)
UNKNOWNS = Argument("u", (STANCE.L, STANCE.theta_dot), layout.UNKNOWNS)
TIME = Argument(
    "t",
    (t,),
    (layout.Quantity("t", "s", 0.0, "time from the upright start of the half cycle"),),
    scalar=True,
)


def _column(*entries) -> sp.Matrix:
    return sp.Matrix(list(entries))


def _event_gradients(values: sp.Matrix, state: Argument) -> sp.Matrix:
    return values.jacobian(sp.Matrix(state.symbols))


#: The symbols of layout.SENSITIVITY_PARAMETERS, in column order.
SENSITIVITY_SYMBOLS = tuple(
    s for s in PARAMS if s.name in {q.name for q in layout.SENSITIVITY_PARAMETERS}
)
assert tuple(s.name for s in SENSITIVITY_SYMBOLS) == tuple(
    q.name for q in layout.SENSITIVITY_PARAMETERS
)


def parameter_jacobian(expr) -> sp.Matrix:
    """d expr / d(R, K, Theta, omega) (rows: entries of expr; columns: SENSITIVITY_PARAMETERS)
    with L0 = H - R and Theta_td = Theta - omega t substituted first, so that d/dR moves L0 and
    d/dTheta, d/domega move the swing angle."""
    matrix = expr if isinstance(expr, sp.MatrixBase) else sp.Matrix([expr])
    return variants.in_parameters(matrix).subs(L0, H - R).jacobian(sp.Matrix(SENSITIVITY_SYMBOLS))


def _rates_and_jacobian(rates: Kernel, state: Argument, support: str) -> Kernel:
    """The variational equations' kernel of a phase: its rates (as ``rates``) and their state
    Jacobian, written in one call."""
    n = len(state.symbols)
    return Kernel(
        f"{rates.name}_jacobian",
        f"Right-hand side dx/dt of {support} and its state Jacobian d(dx/dt)/dx, in one pass.",
        f"{rates.equation}, and its derivative (variational equations)",
        rates.arguments,
        rates.output.jacobian(sp.Matrix(state.symbols)),
        f"rates: dx/dt, shape ({n},), as {rates.name} to the last bit; "
        f"out: shape ({n}, {n}), row = rate",
        f"{rates.derived_by}, differentiated",
        rates=rates,
    )


def _parameter_kernel(name, of, arguments, expr, rows, derived_by, accumulate=False) -> Kernel:
    """The kernel of d(``of``)/d(R, K, Theta, omega) (the inhomogeneous columns of the
    parameter sensitivities, hybrid.py)."""
    jac = parameter_jacobian(expr)
    shape = f"({rows},)" if jac.shape[0] == 1 else f"({rows}, {len(SENSITIVITY_SYMBOLS)})"
    return Kernel(
        name,
        f"Jacobian of {of} with respect to the parameters R, K, Theta, omega.",
        "parameter sensitivities (the fit's exact gradient)",
        arguments,
        jac.T if jac.shape[0] == 1 else jac,
        f"out: shape {shape}, column = layout SENS_*" + (", added to" if accumulate else ""),
        derived_by + ", differentiated in the parameters",
        accumulate=accumulate,
    )


def _actuation_kernels(prefix: str, support: str, state: Argument, addend, power) -> tuple:
    """The damped, actuated leg's kernels of a phase (derive/actuation.py): what it adds to the
    rates, to their state Jacobian and to their parameter Jacobian (each added into ``out``),
    and the damper and actuator power."""
    n = len(state.symbols)
    arguments = (state, PARAMETERS)
    derived_by = f"derive.actuation.{support.replace(' ', '_')}_accelerations"
    rates = Kernel(
        f"{prefix}_actuation_rhs",
        f"What the damper, hip torque and push-off add to dx/dt of {support}.",
        "Eq. 1 with generalized forces Q1 + J^T Q2 (derive/actuation.py)",
        arguments,
        addend,
        f"out: dx/dt, shape ({n},), added to",
        derived_by,
        accumulate=True,
    )
    jacobian = Kernel(
        f"{prefix}_actuation_rhs_jacobian",
        f"{prefix}_actuation_rhs and its state Jacobian, in one pass (added to both).",
        "the same, differentiated (variational equations)",
        arguments,
        addend.jacobian(sp.Matrix(state.symbols)),
        f"rates: shape ({n},), added to; out: shape ({n}, {n}), row = rate, added to",
        derived_by + ", differentiated",
        rates=rates,
        accumulate=True,
    )
    parameters = _parameter_kernel(
        f"{prefix}_actuation_parameter_jacobian",
        f"{prefix}_actuation_rhs",
        arguments,
        addend,
        n,
        derived_by,
        accumulate=True,
    )
    power_kernel = Kernel(
        f"{prefix}_power",
        f"Power of the dampers and actuators in {support}, dE/dt in W.",
        "dE/dt = sum of -b (L0_i - L_i) L_i'^2 + tau theta_i' (derive/actuation.py)",
        arguments,
        power,
        "returns: dE/dt (W)",
        f"derive.actuation.{support.replace(' ', '_')}_power",
    )
    return rates, jacobian, parameters, power_kernel


@cache
def single_support_rhs() -> sp.Matrix:
    acc = single_support_accelerations()
    return _column(STANCE.theta_dot, STANCE.L_dot, acc[0], acc[1])


@cache
def double_support_rhs() -> sp.Matrix:
    acc = double_support_accelerations()
    l2_dot, theta2_dot = leading_rates()
    return _column(TRAILING.theta_dot, TRAILING.L_dot, acc[0], acc[1], theta2_dot, l2_dot)


@cache
def single_support_actuation_rhs() -> sp.Matrix:
    """What the damped, actuated leg adds to dx/dt of single support."""
    acc = actuation.single_support_accelerations()
    return _column(0, 0, acc[0], acc[1])


@cache
def double_support_actuation_rhs() -> sp.Matrix:
    """What the damped, actuated leg adds to dx/dt of double support (the leading limb's
    rates are kinematic, Eq. 2: nothing)."""
    acc = actuation.double_support_accelerations()
    return _column(0, 0, acc[0], acc[1], 0, 0)


def single_support_events() -> sp.Matrix:
    th, L = STANCE.theta, STANCE.L
    guards = {
        "touchdown": L * sp.cos(th) - L0 * sp.cos(Theta_td),
        "takeoff": L - L0,
        "upright": th,
        "falling_backward": STANCE.theta_dot,
        "bottom_out": L * sp.cos(th),
    }
    return _column(*(guards[e.name] for e in layout.SINGLE_SUPPORT_EVENTS))


def double_support_events() -> sp.Matrix:
    guards = {
        "liftoff": TRAILING.L - L0 - push_off,
        "leading_unload": LEADING.L - L0,
        "falling_backward": TRAILING.theta_dot,
        "bottom_out": TRAILING.L * sp.cos(TRAILING.theta),
    }
    return _column(*(guards[e.name] for e in layout.DOUBLE_SUPPORT_EVENTS))


def flight_events() -> sp.Matrix:
    guards = {"touchdown": flight.touchdown_guard(), "bottom_out": flight.y - R}
    return _column(*(guards[e.name] for e in layout.FLIGHT_EVENTS))


def touchdown_reset() -> sp.Matrix:
    """Single-support state at touchdown -> double-support state (leading limb at the swing
    angle, spring slack)."""
    return _column(*SS_STATE.symbols, -Theta_td, L0)


def touchdown_step_length() -> sp.Expr:
    """c2 - c1: at touchdown the mass x through limb 1 equals c2 + R theta2 + L0 sin(theta2)
    with theta2 = -swing_angle()."""
    return mass_position(STANCE)[0] + R * Theta_td + L0 * sp.sin(Theta_td)


def liftoff_reset() -> sp.Matrix:
    """Double-support state at trailing lift-off -> single-support state of limb 2."""
    l2_dot, theta2_dot = leading_rates()
    return _column(LEADING.theta, LEADING.L, theta2_dot, l2_dot)


def single_support_energy_parts() -> sp.Matrix:
    """(kinetic, spring, gravitational) energy through the stance limb (the swing spring is
    slack)."""
    return _column(kinetic_energy(STANCE), spring_energy(STANCE), gravitational_energy(STANCE))


def double_support_energy_parts() -> sp.Matrix:
    """(kinetic, spring, gravitational) energy in double support, both springs loaded."""
    return _column(
        kinetic_energy(TRAILING),
        spring_energy(TRAILING) + spring_energy(LEADING),
        gravitational_energy(TRAILING),
    )


def start_margins() -> sp.Matrix:
    """Margins that must all be > 0 at an upright start: 0 < L < L0 and the swing roller above
    the ground, L cos(theta) > L0 cos(Theta)."""
    th, L = STANCE.theta, STANCE.L
    return _column(L, L0 - L, L * sp.cos(th) - L0 * sp.cos(Theta))


def swing_limb_state() -> sp.Matrix:
    """The massless swing limb at time t: at -Theta_td with its spring slack, rotating at
    d/dt(-Theta_td) (0 without retraction)."""
    return _column(-Theta_td, L0, time_derivative(-Theta_td), sp.Integer(0))


def upright_start() -> sp.Matrix:
    """Single-support state (theta = 0, L, theta_dot, L_dot = 0) of the shooter's unknowns."""
    return _column(sp.Integer(0), STANCE.L, STANCE.theta_dot, sp.Integer(0))


def limb_outputs() -> sp.Matrix:
    """Mass position and velocity, ground reaction and COP through one limb in contact."""
    position = mass_position(STANCE)
    velocity = mass_velocity(STANCE)
    force = ground_reaction(STANCE)
    return _column(
        position[0],
        position[1],
        velocity[0],
        velocity[1],
        force[0],
        force[1],
        centre_of_pressure(STANCE),
    )


_SS = (SS_STATE, PARAMETERS)
_SS_REST = (SS_STATE, PARAMETERS, REST_OFFSET)
_SS_T = (SS_STATE, PARAMETERS, TIME)
_DS = (DS_STATE, PARAMETERS)
_FL = (FL_STATE, PARAMETERS)
_FL_T = (FL_STATE, PARAMETERS, TIME)
_LAGRANGE = "derive.lagrange.{}_support_accelerations"
_EVENTS = "derive.kernels.{}_support_events"


def _push_off_column(column: sp.Matrix) -> sp.Matrix:
    """``column`` as the push-off column of a parameter Jacobian (column = layout SENS_*)."""
    jac = sp.zeros(column.shape[0], len(SENSITIVITY_SYMBOLS))
    jac[:, SENSITIVITY_SYMBOLS.index(push_off)] = column
    return jac


def _limb_actuation_kernels() -> tuple[Kernel, ...]:
    """What the damper, hip torque and push-off add to limb_outputs (the ground reaction), its
    state Jacobian and its parameter Jacobian, each added into ``out``."""
    force = actuation.limb_force()
    added = _column(0, 0, 0, 0, force[0], force[1], 0)
    derived_by = "derive.actuation.limb_force"
    return (
        Kernel(
            "limb_actuation_outputs",
            "What the damped, actuated leg adds to limb_outputs (its ground reaction).",
            "F . dr/dq = Q (virtual work of the limb, derive/actuation.py)",
            _SS_REST,
            added,
            "out: shape (7,), added to (fx, fy)",
            derived_by,
            accumulate=True,
        ),
        Kernel(
            "limb_actuation_outputs_jacobian",
            "Jacobian of limb_actuation_outputs with respect to the limb state.",
            "the same, differentiated",
            _SS_REST,
            added.jacobian(sp.Matrix(SS_STATE.symbols)),
            "out: shape (7, 4), added to",
            derived_by + ", differentiated",
            accumulate=True,
        ),
        _parameter_kernel(
            "limb_actuation_outputs_parameter_jacobian",
            "limb_actuation_outputs",
            _SS_REST,
            added,
            7,
            derived_by,
            accumulate=True,
        ),
        Kernel(
            "limb_trailing_offset_parameter_jacobian",
            "What the trailing limb's rest-length offset (the push-off dL in double support) adds "
            "to the push-off column of limb_actuation_outputs_parameter_jacobian.",
            "the same, differentiated in rest_offset = dL",
            _SS_REST,
            _push_off_column(added.diff(actuation.rest_offset)),
            "out: shape (7, 7), column = layout SENS_*, added to",
            derived_by + ", differentiated in rest_offset",
            accumulate=True,
        ),
    )


def _quantities_doc(quantities) -> str:
    return ", ".join(f"{q.name} ({q.unit})" for q in quantities)


def _events_doc(events) -> str:
    return ", ".join(f"{e.name} ({e.direction:+d})" for e in events)


@cache
def modules() -> dict[str, tuple[str, tuple[Kernel, ...]]]:
    """Generated module name -> (module docstring, kernels)."""
    ss_rhs = single_support_rhs()
    ds_rhs = double_support_rhs()
    ss_events = single_support_events()
    ds_events = double_support_events()
    td_reset = touchdown_reset()
    lo_reset = liftoff_reset()
    step = touchdown_step_length()
    fl_rhs = flight.flight_rhs()
    fl_events = flight_events()
    fl_parts = flight.flight_energy_parts()
    to_reset = flight.takeoff_state()
    land_reset = flight.touchdown_state()
    land_step = flight.touchdown_step_length()
    limb = limb_outputs()
    ss_rates = Kernel(
        "ss_rhs",
        "Right-hand side dx/dt of single support.",
        "Eq. 1 with L2 = L0 (A.9, A.10), solved for (theta'', L'')",
        _SS,
        ss_rhs,
        "out: dx/dt, shape (4,)",
        _LAGRANGE.format("single"),
    )
    ds_rates = Kernel(
        "ds_rhs",
        "Right-hand side dx/dt of double support.",
        "Eq. 1 (A.7-A.10) with the leading-limb rates of Eq. 2",
        _DS,
        ds_rhs,
        "out: dx/dt, shape (6,)",
        _LAGRANGE.format("double") + ", derive.constraint.leading_rates",
    )
    fl_rates = Kernel(
        "fl_rhs",
        "Right-hand side dx/dt of flight.",
        "ballistic flight (gravity alone)",
        _FL,
        fl_rhs,
        "out: dx/dt, shape (4,)",
        "derive.flight.flight_rhs",
    )
    parts = "out: shape (3,): " + _quantities_doc(layout.ENERGY_PARTS)
    return {
        "single_support": (
            "Single support: one stance limb, the swing spring slack (L2 = L0).",
            (
                ss_rates,
                _rates_and_jacobian(ss_rates, SS_STATE, "single support"),
                _parameter_kernel(
                    "ss_parameter_jacobian",
                    "ss_rhs",
                    _SS,
                    ss_rhs,
                    4,
                    _LAGRANGE.format("single"),
                ),
                Kernel(
                    "ss_energy",
                    "Total energy TE in J (kinetic + springs + gravity).",
                    "Eq. 4",
                    _SS,
                    total_energy(STANCE),
                    "returns: TE (J)",
                    "derive.kinematics.total_energy",
                ),
                Kernel(
                    "ss_energy_parts",
                    "Energy partition of single support in J.",
                    "Eq. 4, term by term (A.1, A.3)",
                    _SS,
                    single_support_energy_parts(),
                    parts,
                    "derive.kernels.single_support_energy_parts",
                ),
                Kernel(
                    "ss_events",
                    "Guard values of single support at time t.",
                    "docs/conventions.md events; touchdown at the swing angle (derive/variants.py)",
                    _SS_T,
                    ss_events,
                    f"out: shape ({len(layout.SINGLE_SUPPORT_EVENTS)},): "
                    + _events_doc(layout.SINGLE_SUPPORT_EVENTS),
                    _EVENTS.format("single"),
                ),
                Kernel(
                    "ss_event_gradients",
                    "Gradients of the single-support guards with respect to the state.",
                    "docs/conventions.md events",
                    _SS_T,
                    _event_gradients(ss_events, SS_STATE),
                    f"out: shape ({len(layout.SINGLE_SUPPORT_EVENTS)}, 4)",
                    _EVENTS.format("single") + ", differentiated",
                ),
                _parameter_kernel(
                    "ss_event_parameter_gradients",
                    "ss_events",
                    _SS_T,
                    ss_events,
                    len(layout.SINGLE_SUPPORT_EVENTS),
                    _EVENTS.format("single"),
                ),
                Kernel(
                    "ss_event_time_derivatives",
                    "Explicit time derivatives dg/dt of the single-support guards.",
                    "the saltation matrix's time term (retraction, derive/variants.py)",
                    _SS_T,
                    time_derivative(ss_events),
                    f"out: shape ({len(layout.SINGLE_SUPPORT_EVENTS)},)",
                    _EVENTS.format("single") + ", differentiated in t",
                ),
                Kernel(
                    "ss_start_margins",
                    "Margins of a valid upright start (all must be > 0).",
                    "docs/conventions.md, half cycle step 1",
                    _SS,
                    start_margins(),
                    "out: shape (3,): " + _quantities_doc(layout.START_MARGINS),
                    "derive.kernels.start_margins",
                ),
                *_actuation_kernels(
                    "ss",
                    "single support",
                    SS_STATE,
                    single_support_actuation_rhs(),
                    actuation.single_support_power(),
                ),
            ),
        ),
        "double_support": (
            "Double support: trailing limb states plus the leading limb's "
            "configuration, closed loop by Eq. 2.",
            (
                ds_rates,
                _rates_and_jacobian(ds_rates, DS_STATE, "double support"),
                _parameter_kernel(
                    "ds_parameter_jacobian",
                    "ds_rhs",
                    _DS,
                    ds_rhs,
                    6,
                    _LAGRANGE.format("double") + ", derive.constraint.leading_rates",
                ),
                Kernel(
                    "ds_energy",
                    "Total energy TE in J (kinetic + both springs + gravity).",
                    "Eq. 4",
                    _DS,
                    total_energy(TRAILING, LEADING.L),
                    "returns: TE (J)",
                    "derive.kinematics.total_energy",
                ),
                Kernel(
                    "ds_energy_parts",
                    "Energy partition of double support in J.",
                    "Eq. 4, term by term (A.1, A.3)",
                    _DS,
                    double_support_energy_parts(),
                    parts,
                    "derive.kernels.double_support_energy_parts",
                ),
                Kernel(
                    "ds_events",
                    "Guard values of double support.",
                    "docs/conventions.md events",
                    _DS,
                    ds_events,
                    f"out: shape ({len(layout.DOUBLE_SUPPORT_EVENTS)},): "
                    + _events_doc(layout.DOUBLE_SUPPORT_EVENTS),
                    _EVENTS.format("double"),
                ),
                Kernel(
                    "ds_event_gradients",
                    "Gradients of the double-support guards.",
                    "docs/conventions.md events",
                    _DS,
                    _event_gradients(ds_events, DS_STATE),
                    f"out: shape ({len(layout.DOUBLE_SUPPORT_EVENTS)}, 6)",
                    _EVENTS.format("double") + ", differentiated",
                ),
                _parameter_kernel(
                    "ds_event_parameter_gradients",
                    "ds_events",
                    _DS,
                    ds_events,
                    len(layout.DOUBLE_SUPPORT_EVENTS),
                    _EVENTS.format("double"),
                ),
                Kernel(
                    "ds_push_off_energy",
                    "What the push-off adds to the spring energy of double support, J.",
                    "Eq. 4 with the trailing spring from its rest length L0 + dL",
                    _DS,
                    actuation.push_off_energy(),
                    "returns: energy (J), added to ds_energy and the spring part",
                    "derive.actuation.push_off_energy",
                ),
                *_actuation_kernels(
                    "ds",
                    "double support",
                    DS_STATE,
                    double_support_actuation_rhs(),
                    actuation.double_support_power(),
                ),
            ),
        ),
        "flight": (
            "Flight: the mass flies ballistically, both limbs off the ground (running).",
            (
                fl_rates,
                _rates_and_jacobian(fl_rates, FL_STATE, "flight"),
                _parameter_kernel(
                    "fl_parameter_jacobian", "fl_rhs", _FL, fl_rhs, 4, "derive.flight.flight_rhs"
                ),
                Kernel(
                    "fl_energy",
                    "Total energy TE in J (kinetic + gravity; both springs slack).",
                    "Eq. 4 in flight",
                    _FL,
                    sum(fl_parts),
                    "returns: TE (J)",
                    "derive.flight.flight_energy_parts",
                ),
                Kernel(
                    "fl_energy_parts",
                    "Energy partition of flight in J.",
                    "Eq. 4 in flight, term by term",
                    _FL,
                    fl_parts,
                    parts,
                    "derive.flight.flight_energy_parts",
                ),
                Kernel(
                    "fl_events",
                    "Guard values of flight at time t.",
                    "docs/conventions.md events; touchdown at the swing angle (derive/variants.py)",
                    _FL_T,
                    fl_events,
                    f"out: shape ({len(layout.FLIGHT_EVENTS)},): "
                    + _events_doc(layout.FLIGHT_EVENTS),
                    "derive.kernels.flight_events",
                ),
                Kernel(
                    "fl_event_gradients",
                    "Gradients of the flight guards with respect to the state.",
                    "docs/conventions.md events",
                    _FL_T,
                    _event_gradients(fl_events, FL_STATE),
                    f"out: shape ({len(layout.FLIGHT_EVENTS)}, 4)",
                    "derive.kernels.flight_events, differentiated",
                ),
                _parameter_kernel(
                    "fl_event_parameter_gradients",
                    "fl_events",
                    _FL_T,
                    fl_events,
                    len(layout.FLIGHT_EVENTS),
                    "derive.kernels.flight_events",
                ),
                Kernel(
                    "fl_event_time_derivatives",
                    "Explicit time derivatives dg/dt of the flight guards.",
                    "the saltation matrix's time term (retraction, derive/variants.py)",
                    _FL_T,
                    time_derivative(fl_events),
                    f"out: shape ({len(layout.FLIGHT_EVENTS)},)",
                    "derive.kernels.flight_events, differentiated in t",
                ),
            ),
        ),
        "transitions": (
            "Reset maps at touchdown, lift-off and take-off, their Jacobians, and the step length.",
            (
                Kernel(
                    "touchdown_reset",
                    "Single-support state at touchdown (time t) -> double-support state.",
                    "Fig. 2, touchdown (theta2 = -(Theta - omega t), L2 = L0)",
                    _SS_T,
                    td_reset,
                    "out: double-support state, shape (6,)",
                    "derive.kernels.touchdown_reset",
                ),
                Kernel(
                    "touchdown_reset_jacobian",
                    "Jacobian of touchdown_reset with respect to the state.",
                    "Fig. 2",
                    _SS_T,
                    td_reset.jacobian(sp.Matrix(SS_STATE.symbols)),
                    "out: shape (6, 4)",
                    "derive.kernels.touchdown_reset, differentiated",
                ),
                _parameter_kernel(
                    "touchdown_reset_parameter_jacobian",
                    "touchdown_reset",
                    _SS_T,
                    td_reset,
                    6,
                    "derive.kernels.touchdown_reset",
                ),
                Kernel(
                    "touchdown_reset_time_derivative",
                    "Explicit time derivative of touchdown_reset.",
                    "the saltation matrix's time term (retraction, derive/variants.py)",
                    _SS_T,
                    time_derivative(td_reset),
                    "out: shape (6,)",
                    "derive.kernels.touchdown_reset, differentiated in t",
                ),
                Kernel(
                    "touchdown_step_length",
                    "Step length c2 - c1 (m) fixed at touchdown (time t).",
                    "A.2 at touchdown (docs/conventions.md geometry)",
                    _SS_T,
                    step,
                    "returns: c2 - c1 (m)",
                    "derive.kernels.touchdown_step_length",
                ),
                Kernel(
                    "touchdown_step_length_gradient",
                    "Gradient of touchdown_step_length with respect to the state.",
                    "A.2 at touchdown, differentiated",
                    _SS_T,
                    sp.Matrix([step]).jacobian(sp.Matrix(SS_STATE.symbols)).T,
                    "out: shape (4,)",
                    "derive.kernels.touchdown_step_length, differentiated",
                ),
                _parameter_kernel(
                    "touchdown_step_length_parameter_gradient",
                    "touchdown_step_length",
                    _SS_T,
                    step,
                    len(SENSITIVITY_SYMBOLS),
                    "derive.kernels.touchdown_step_length",
                ),
                Kernel(
                    "touchdown_step_length_time_derivative",
                    "Explicit time derivative of touchdown_step_length (m/s).",
                    "A.2 at touchdown, differentiated in t (retraction)",
                    _SS_T,
                    time_derivative(step),
                    "returns: d(c2 - c1)/dt (m/s)",
                    "derive.kernels.touchdown_step_length, differentiated in t",
                ),
                Kernel(
                    "liftoff_reset",
                    "Double-support state at lift-off -> limb-2 single support.",
                    "Eq. 2 (leading-limb rates)",
                    _DS,
                    lo_reset,
                    "out: single-support state, shape (4,)",
                    "derive.kernels.liftoff_reset",
                ),
                Kernel(
                    "liftoff_reset_jacobian",
                    "Jacobian of liftoff_reset.",
                    "derivative of Eq. 2",
                    _DS,
                    lo_reset.jacobian(sp.Matrix(DS_STATE.symbols)),
                    "out: shape (4, 6)",
                    "derive.kernels.liftoff_reset, differentiated",
                ),
                _parameter_kernel(
                    "liftoff_reset_parameter_jacobian",
                    "liftoff_reset",
                    _DS,
                    lo_reset,
                    4,
                    "derive.kernels.liftoff_reset",
                ),
                Kernel(
                    "takeoff_reset",
                    "Single-support state at take-off -> flight state (origin: the stance "
                    "roller's c).",
                    "A.2 at take-off (mass position and velocity through the stance limb)",
                    _SS,
                    to_reset,
                    "out: flight state, shape (4,)",
                    "derive.flight.takeoff_state",
                ),
                Kernel(
                    "takeoff_reset_jacobian",
                    "Jacobian of takeoff_reset with respect to the state.",
                    "A.2, differentiated",
                    _SS,
                    to_reset.jacobian(sp.Matrix(SS_STATE.symbols)),
                    "out: shape (4, 4)",
                    "derive.flight.takeoff_state, differentiated",
                ),
                _parameter_kernel(
                    "takeoff_reset_parameter_jacobian",
                    "takeoff_reset",
                    _SS,
                    to_reset,
                    4,
                    "derive.flight.takeoff_state",
                ),
                Kernel(
                    "landing_reset",
                    "Flight state at touchdown (time t) -> single-support state of the limb "
                    "that lands.",
                    "A.2 inverted at theta = -(Theta - omega t), L = L0",
                    _FL_T,
                    land_reset,
                    "out: single-support state, shape (4,)",
                    "derive.flight.touchdown_state",
                ),
                Kernel(
                    "landing_reset_jacobian",
                    "Jacobian of landing_reset with respect to the state.",
                    "A.2 inverted, differentiated",
                    _FL_T,
                    land_reset.jacobian(sp.Matrix(FL_STATE.symbols)),
                    "out: shape (4, 4)",
                    "derive.flight.touchdown_state, differentiated",
                ),
                _parameter_kernel(
                    "landing_reset_parameter_jacobian",
                    "landing_reset",
                    _FL_T,
                    land_reset,
                    4,
                    "derive.flight.touchdown_state",
                ),
                Kernel(
                    "landing_reset_time_derivative",
                    "Explicit time derivative of landing_reset.",
                    "the saltation matrix's time term (retraction, derive/variants.py)",
                    _FL_T,
                    time_derivative(land_reset),
                    "out: shape (4,)",
                    "derive.flight.touchdown_state, differentiated in t",
                ),
                Kernel(
                    "landing_step_length",
                    "Step length c2 - c1 (m) fixed at a touchdown from flight (time t).",
                    "A.2 at touchdown (docs/conventions.md geometry)",
                    _FL_T,
                    land_step,
                    "returns: c2 - c1 (m)",
                    "derive.flight.touchdown_step_length",
                ),
                Kernel(
                    "landing_step_length_gradient",
                    "Gradient of landing_step_length with respect to the state.",
                    "A.2 at touchdown, differentiated",
                    _FL_T,
                    sp.Matrix([land_step]).jacobian(sp.Matrix(FL_STATE.symbols)).T,
                    "out: shape (4,)",
                    "derive.flight.touchdown_step_length, differentiated",
                ),
                _parameter_kernel(
                    "landing_step_length_parameter_gradient",
                    "landing_step_length",
                    _FL_T,
                    land_step,
                    len(SENSITIVITY_SYMBOLS),
                    "derive.flight.touchdown_step_length",
                ),
                Kernel(
                    "landing_step_length_time_derivative",
                    "Explicit time derivative of landing_step_length (m/s).",
                    "A.2 at touchdown, differentiated in t (retraction)",
                    _FL_T,
                    time_derivative(land_step),
                    "returns: d(c2 - c1)/dt (m/s)",
                    "derive.flight.touchdown_step_length, differentiated in t",
                ),
                Kernel(
                    "upright_start",
                    "Upright single-support start of limb 1 from the shooter's unknowns.",
                    "docs/conventions.md, half cycle step 1 (theta = 0, L_dot = 0)",
                    (UNKNOWNS,),
                    upright_start(),
                    "out: single-support state, shape (4,)",
                    "derive.kernels.upright_start",
                ),
            ),
        ),
        "limb": (
            "Per-limb outputs: mass position and velocity, ground reaction, centre of pressure.",
            (
                Kernel(
                    "limb_outputs",
                    "Mass kinematics, ground reaction and COP through one limb in contact.",
                    "A.2, B.1-B.5 (reaction along COP -> mass, axial part K (L0 - L))",
                    _SS,
                    limb,
                    "out: shape (7,): " + _quantities_doc(layout.LIMB_OUTPUTS),
                    "derive.kernels.limb_outputs",
                ),
                Kernel(
                    "limb_outputs_jacobian",
                    "Jacobian of limb_outputs with respect to the limb state.",
                    "A.2, B.1-B.5, differentiated",
                    _SS,
                    limb.jacobian(sp.Matrix(SS_STATE.symbols)),
                    "out: shape (7, 4)",
                    "derive.kernels.limb_outputs, differentiated",
                ),
                _parameter_kernel(
                    "limb_outputs_parameter_jacobian",
                    "limb_outputs",
                    _SS,
                    limb,
                    7,
                    "derive.kernels.limb_outputs",
                ),
                *_limb_actuation_kernels(),
                Kernel(
                    "swing_limb_state",
                    "State of the massless swing limb at time t, off the ground.",
                    "docs/conventions.md, half cycle step 1 (theta2 = -(Theta - omega t), L2 = L0)",
                    (PARAMETERS, TIME),
                    swing_limb_state(),
                    "out: limb state, shape (4,)",
                    "derive.kernels.swing_limb_state",
                ),
                Kernel(
                    "slack_length",
                    "Spring slack length L0 (m).",
                    "docs/conventions.md symbols (L0 from H and R)",
                    (PARAMETERS,),
                    L0,
                    "returns: L0 (m)",
                    "derive.symbols.L0",
                ),
            ),
        ),
    }


def all_kernels() -> dict[str, Kernel]:
    return {k.name: k for _, kernels in modules().values() for k in kernels}
