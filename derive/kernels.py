"""What gets compiled: every generated kernel as a symbolic expression plus its documentation.

The model's expressions are declared once each (:data:`DECLARED`, a :class:`Declaration` per
expression: its name, arguments, the function that builds it and the derivatives wanted of it
in the state, the parameters and time); :func:`modules` expands them into kernels (:class:`Kernel`).
A kernel names its inputs (flat arrays whose element order comes from :mod:`derive.layout`),
its output (a matrix written into ``out`` or a scalar returned), the paper equation it
implements and the derive functions its expression comes from (their names written into the
generated docstring).  :mod:`derive.codegen` renders these; tests lambdify the same
expressions to check the generated code.
"""

from __future__ import annotations

from collections.abc import Callable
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
    roller_centre,
    spring_energy,
    total_energy,
)
from .lagrange import double_support_accelerations, single_support_accelerations
from .reactions import ground_reaction
from .symbols import (
    L0,
    LEADING,
    PARAMS,
    STANCE,
    TRAILING,
    R,
    Theta,
    push_off,
    slack_length_definition,
    t,
)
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
    #: the derive functions the expression comes from, and how (", differentiated", ...)
    sources: tuple[Callable, ...]
    how: str = ""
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

    @property
    def derived_by(self) -> str:
        """Where the expression comes from, named from the functions themselves (written into
        the generated docstring)."""
        return ", ".join(f"{f.__module__}.{f.__qualname__}" for f in self.sources) + self.how

    def in_parameters(self):
        """The output with L0 = H - R and Theta_td = Theta - omega t: a function of the
        arguments alone."""
        return variants.in_parameters(self.output).subs(L0, slack_length_definition())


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
TOUCHDOWN_TIME = Argument(
    "t",
    (t,),
    (layout.Quantity("t", "s", 0.0, "touchdown time, from the upright start of the half cycle"),),
    scalar=True,
)
LIFTOFF_ANGLE = Argument(
    "theta",
    (STANCE.theta,),
    (layout.Quantity("theta", "rad", 0.0, "the stance limb's angle at its lift-off"),),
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
    return (
        variants.in_parameters(matrix)
        .subs(L0, slack_length_definition())
        .jacobian(sp.Matrix(SENSITIVITY_SYMBOLS))
    )


@dataclass(frozen=True)
class Declaration:
    """One expression of the model and the kernels wanted of it: the expression itself
    (``name``) and, each named when wanted, its Jacobian in the state (the first argument),
    in the parameters (:func:`parameter_jacobian`) and its explicit time derivative.

    ``expression`` builds it (no arguments); ``sources`` are the derive functions it comes from
    (default: ``expression`` itself).  ``rates``: the state Jacobian is the variational
    equations' kernel, writing the rates too (:attr:`Kernel.rates`); ``accumulate``: every
    kernel of the family adds into its outputs (a variant's terms)."""

    name: str
    summary: str
    equation: str
    arguments: tuple[Argument, ...]
    expression: Callable[[], sp.Expr | sp.MatrixBase]
    output_doc: str
    sources: tuple[Callable, ...] = ()
    state: str | None = None
    parameters: str | None = None
    time: str | None = None
    rates: bool = False
    accumulate: bool = False

    def kernels(self) -> tuple[Kernel, ...]:
        """The expression's kernel, then those of the derivatives wanted, in that order."""
        base = self._kernel(
            self.name, self.summary, self.equation, self.expression(), self.output_doc
        )
        wanted = (
            (self.state, self._state_kernel),
            (self.parameters, self._parameter_kernel),
            (self.time, self._time_kernel),
        )
        return (base, *(build(name, base) for name, build in wanted if name))

    def _kernel(self, name, summary, equation, output, output_doc, **more) -> Kernel:
        sources = self.sources or (self.expression,)
        return Kernel(
            name,
            summary,
            equation,
            self.arguments,
            output,
            output_doc,
            sources,
            accumulate=self.accumulate,
            **more,
        )

    @property
    def _added(self) -> str:
        return ", added to" if self.accumulate else ""

    def _state_kernel(self, name: str, base: Kernel) -> Kernel:
        """d/d(first argument): the variational equations' kernel (``rates``), a scalar's
        gradient or a matrix's Jacobian."""
        symbols = sp.Matrix(self.arguments[0].symbols)
        n = len(symbols)
        jacobian = _as_matrix(base.output).jacobian(symbols)
        if self.rates:
            rates_doc = (
                f"rates: shape ({n},), added to"
                if self.accumulate
                else f"rates: dx/dt, shape ({n},), as {self.name} to the last bit"
            )
            summary = f"{self.name} and its state Jacobian d(dx/dt)/dx, in one pass" + (
                " (added to both)." if self.accumulate else "."
            )
            output_doc = f"{rates_doc}; out: shape ({n}, {n}), row = rate{self._added}"
        elif base.returns_scalar:
            jacobian = jacobian.T
            summary = f"Gradient of {self.name} with respect to the state."
            output_doc = f"out: shape ({n},){self._added}"
        else:
            summary = f"Jacobian of {self.name} with respect to the state."
            output_doc = f"out: shape ({jacobian.shape[0]}, {n}){self._added}"
        return self._kernel(
            name,
            summary,
            f"{self.equation}, differentiated",
            jacobian,
            output_doc,
            how=", differentiated",
            rates=base if self.rates else None,
        )

    def _parameter_kernel(self, name: str, base: Kernel) -> Kernel:
        jac = parameter_jacobian(base.output)
        columns = len(SENSITIVITY_SYMBOLS)
        shape = f"({columns},)" if base.returns_scalar else f"({jac.shape[0]}, {columns})"
        return self._kernel(
            name,
            f"Jacobian of {self.name} with respect to the parameters R, K, Theta, omega.",
            "parameter sensitivities (the fit's exact gradient)",
            jac.T if base.returns_scalar else jac,
            f"out: shape {shape}, column = layout SENS_*{self._added}",
            how=", differentiated in the parameters",
        )

    def _time_kernel(self, name: str, base: Kernel) -> Kernel:
        rows = _as_matrix(base.output).shape[0]
        return self._kernel(
            name,
            f"Explicit time derivative of {self.name}.",
            "the saltation matrix's time term (retraction, derive/variants.py)",
            time_derivative(base.output),
            f"returns: d({self.name})/dt"
            if base.returns_scalar
            else f"out: shape ({rows},){self._added}",
            how=", differentiated in t",
        )


def _as_matrix(expr) -> sp.Matrix:
    return expr if isinstance(expr, sp.MatrixBase) else sp.Matrix([expr])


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


def touchdown_angle() -> sp.Expr:
    """The landing limb's angle from the vertical at a touchdown at time t (rad): the touchdown
    reset puts it at -Theta_td."""
    return -touchdown_reset()[len(SS_STATE.symbols)]


def cop_excursion() -> sp.Expr:
    """Distance one stance's contact point rolls (m): its COP at lift-off, the limb at theta,
    less its COP at touchdown, the limb at the touchdown reset's angle -Theta_td; the roller's
    ground origin c cancels: R (theta + Theta_td)."""
    c = sp.Symbol("c", real=True)
    liftoff = centre_of_pressure(STANCE, c)
    landing = liftoff.subs(STANCE.theta, -touchdown_angle())
    return sp.factor_terms(liftoff - landing)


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


def start_min_length() -> sp.Expr:
    """The shortest spring length L of a valid upright start (m): where the swing_clearance
    margin of :func:`start_margins` is zero at theta = 0, the swing roller on the ground."""
    names = [q.name for q in layout.START_MARGINS]
    clearance = start_margins()[names.index("swing_clearance")].subs(STANCE.theta, 0)
    (length,) = sp.solve(clearance, STANCE.L)
    return length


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


def roller_centre_offset() -> sp.Matrix:
    """A limb's roller centre less the mass position (m): the centre of a limb in contact
    (:func:`~derive.kinematics.roller_centre`) less the mass through it, -L (sin theta,
    cos theta).  The limb is a rigid link from mass to centre, so it holds off the ground too
    (the swing limb)."""
    return roller_centre(STANCE) - mass_position(STANCE)


def _push_off_column(column: sp.Matrix) -> sp.Matrix:
    """``column`` as the push-off column of a parameter Jacobian (column = layout SENS_*)."""
    jac = sp.zeros(column.shape[0], len(SENSITIVITY_SYMBOLS))
    jac[:, SENSITIVITY_SYMBOLS.index(push_off)] = column
    return jac


def limb_actuation_outputs() -> sp.Matrix:
    """What the damper, hip torque and push-off add to limb_outputs: the ground reaction."""
    force = actuation.limb_force()
    return _column(0, 0, 0, 0, force[0], force[1], 0)


def limb_trailing_offset_parameter_jacobian() -> sp.Matrix:
    """What the trailing limb's rest-length offset (the push-off in double support) adds to
    the push-off column of limb_actuation_outputs' parameter Jacobian."""
    return _push_off_column(limb_actuation_outputs().diff(actuation.rest_offset))


def slack_length() -> sp.Expr:
    """The spring slack length L0 (H - R, substituted by Kernel.in_parameters)."""
    return L0


def _quantities_doc(quantities) -> str:
    return ", ".join(f"{q.name} ({q.unit})" for q in quantities)


def _events_doc(events) -> str:
    return ", ".join(f"{e.name} ({e.direction:+d})" for e in events)


def _phase_actuation(prefix: str, support: str, state: Argument, addend, accelerations, power):
    """The damped, actuated leg's declarations of a phase (derive/actuation.py): what it adds
    to the rates (with their state and parameter Jacobians, added into ``out``), and the
    damper and actuator power."""
    n = len(state.symbols)
    return (
        Declaration(
            f"{prefix}_actuation_rhs",
            f"What the damper, hip torque and push-off add to dx/dt of {support}.",
            "Eq. 1 with generalized forces Q1 + J^T Q2 (derive/actuation.py)",
            (state, PARAMETERS),
            addend,
            f"out: dx/dt, shape ({n},), added to",
            sources=(accelerations,),
            state=f"{prefix}_actuation_rhs_jacobian",
            parameters=f"{prefix}_actuation_parameter_jacobian",
            rates=True,
            accumulate=True,
        ),
        Declaration(
            f"{prefix}_power",
            f"Power of the dampers and actuators in {support}, dE/dt in W.",
            "dE/dt = sum of -b (L0_i - L_i) L_i'^2 + tau theta_i' (derive/actuation.py)",
            (state, PARAMETERS),
            power,
            "returns: dE/dt (W)",
        ),
    )


_PARTS_DOC = "out: shape (3,): " + _quantities_doc(layout.ENERGY_PARTS)
_HALF_CYCLE_START = "docs/conventions.md, half cycle step 1"

#: Every generated module: its docstring and the declarations (or, for a kernel that is no
#: derivative of one, the kernel) it holds, in file order.
DECLARED = {
    "single_support": (
        "Single support: one stance limb, the swing spring slack (L2 = L0).",
        (
            Declaration(
                "ss_rhs",
                "Right-hand side dx/dt of single support.",
                "Eq. 1 with L2 = L0 (A.9, A.10), solved for (theta'', L'')",
                _SS,
                single_support_rhs,
                "out: dx/dt, shape (4,)",
                sources=(single_support_accelerations,),
                state="ss_rhs_jacobian",
                parameters="ss_parameter_jacobian",
                rates=True,
            ),
            Declaration(
                "ss_energy",
                "Total energy TE in J (kinetic + springs + gravity).",
                "Eq. 4",
                _SS,
                lambda: total_energy(STANCE),
                "returns: TE (J)",
                sources=(total_energy,),
            ),
            Declaration(
                "ss_energy_parts",
                "Energy partition of single support in J.",
                "Eq. 4, term by term (A.1, A.3)",
                _SS,
                single_support_energy_parts,
                _PARTS_DOC,
            ),
            Declaration(
                "ss_events",
                "Guard values of single support at time t.",
                "docs/conventions.md events; touchdown at the swing angle (derive/variants.py)",
                _SS_T,
                single_support_events,
                f"out: shape ({len(layout.SINGLE_SUPPORT_EVENTS)},): "
                + _events_doc(layout.SINGLE_SUPPORT_EVENTS),
                state="ss_event_gradients",
                parameters="ss_event_parameter_gradients",
                time="ss_event_time_derivatives",
            ),
            Declaration(
                "ss_start_margins",
                "Margins of a valid upright start (all must be > 0).",
                _HALF_CYCLE_START,
                _SS,
                start_margins,
                "out: shape (3,): " + _quantities_doc(layout.START_MARGINS),
            ),
            Declaration(
                "ss_start_min_length",
                "Shortest spring length of a valid upright start, the swing roller on the ground.",
                f"{_HALF_CYCLE_START} (swing_clearance = 0 at theta = 0)",
                (PARAMETERS,),
                start_min_length,
                "returns: L0 cos(Theta) (m)",
            ),
            *_phase_actuation(
                "ss",
                "single support",
                SS_STATE,
                single_support_actuation_rhs,
                actuation.single_support_accelerations,
                actuation.single_support_power,
            ),
        ),
    ),
    "double_support": (
        "Double support: trailing limb states plus the leading limb's "
        "configuration, closed loop by Eq. 2.",
        (
            Declaration(
                "ds_rhs",
                "Right-hand side dx/dt of double support.",
                "Eq. 1 (A.7-A.10) with the leading-limb rates of Eq. 2",
                _DS,
                double_support_rhs,
                "out: dx/dt, shape (6,)",
                sources=(double_support_accelerations, leading_rates),
                state="ds_rhs_jacobian",
                parameters="ds_parameter_jacobian",
                rates=True,
            ),
            Declaration(
                "ds_energy",
                "Total energy TE in J (kinetic + both springs + gravity).",
                "Eq. 4",
                _DS,
                lambda: total_energy(TRAILING, LEADING.L),
                "returns: TE (J)",
                sources=(total_energy,),
            ),
            Declaration(
                "ds_energy_parts",
                "Energy partition of double support in J.",
                "Eq. 4, term by term (A.1, A.3)",
                _DS,
                double_support_energy_parts,
                _PARTS_DOC,
            ),
            Declaration(
                "ds_events",
                "Guard values of double support.",
                "docs/conventions.md events",
                _DS,
                double_support_events,
                f"out: shape ({len(layout.DOUBLE_SUPPORT_EVENTS)},): "
                + _events_doc(layout.DOUBLE_SUPPORT_EVENTS),
                state="ds_event_gradients",
                parameters="ds_event_parameter_gradients",
            ),
            Declaration(
                "ds_push_off_energy",
                "What the push-off adds to the spring energy of double support, J.",
                "Eq. 4 with the trailing spring from its rest length L0 + dL",
                _DS,
                actuation.push_off_energy,
                "returns: energy (J), added to ds_energy and the spring part",
            ),
            *_phase_actuation(
                "ds",
                "double support",
                DS_STATE,
                double_support_actuation_rhs,
                actuation.double_support_accelerations,
                actuation.double_support_power,
            ),
        ),
    ),
    "flight": (
        "Flight: the mass flies ballistically, both limbs off the ground (running).",
        (
            Declaration(
                "fl_rhs",
                "Right-hand side dx/dt of flight.",
                "ballistic flight (gravity alone)",
                _FL,
                flight.flight_rhs,
                "out: dx/dt, shape (4,)",
                state="fl_rhs_jacobian",
                parameters="fl_parameter_jacobian",
                rates=True,
            ),
            Declaration(
                "fl_energy",
                "Total energy TE in J (kinetic + gravity; both springs slack).",
                "Eq. 4 in flight",
                _FL,
                lambda: sum(flight.flight_energy_parts()),
                "returns: TE (J)",
                sources=(flight.flight_energy_parts,),
            ),
            Declaration(
                "fl_energy_parts",
                "Energy partition of flight in J.",
                "Eq. 4 in flight, term by term",
                _FL,
                flight.flight_energy_parts,
                _PARTS_DOC,
            ),
            Declaration(
                "fl_events",
                "Guard values of flight at time t.",
                "docs/conventions.md events; touchdown at the swing angle (derive/variants.py)",
                _FL_T,
                flight_events,
                f"out: shape ({len(layout.FLIGHT_EVENTS)},): " + _events_doc(layout.FLIGHT_EVENTS),
                state="fl_event_gradients",
                parameters="fl_event_parameter_gradients",
                time="fl_event_time_derivatives",
            ),
        ),
    ),
    "transitions": (
        "Reset maps at touchdown, lift-off and take-off, their Jacobians, the step length, "
        "the touchdown angle and the COP excursion.",
        (
            Declaration(
                "touchdown_reset",
                "Single-support state at touchdown (time t) -> double-support state.",
                "Fig. 2, touchdown (theta2 = -(Theta - omega t), L2 = L0)",
                _SS_T,
                touchdown_reset,
                "out: double-support state, shape (6,)",
                state="touchdown_reset_jacobian",
                parameters="touchdown_reset_parameter_jacobian",
                time="touchdown_reset_time_derivative",
            ),
            Declaration(
                "touchdown_step_length",
                "Step length c2 - c1 (m) fixed at touchdown (time t).",
                "A.2 at touchdown (docs/conventions.md geometry)",
                _SS_T,
                touchdown_step_length,
                "returns: c2 - c1 (m)",
                state="touchdown_step_length_gradient",
                parameters="touchdown_step_length_parameter_gradient",
                time="touchdown_step_length_time_derivative",
            ),
            Declaration(
                "touchdown_angle",
                "The landing limb's angle from the vertical at a touchdown at time t.",
                "Fig. 2, touchdown (theta2 = -(Theta - omega t))",
                (PARAMETERS, TOUCHDOWN_TIME),
                touchdown_angle,
                "returns: Theta - omega t (rad)",
            ),
            Declaration(
                "cop_excursion",
                "COP excursion of one stance: the distance its contact point rolls from a "
                "touchdown at time t to its lift-off at angle theta.",
                "docs/conventions.md geometry and gait measures (x_cop = c + R theta)",
                (PARAMETERS, LIFTOFF_ANGLE, TOUCHDOWN_TIME),
                cop_excursion,
                "returns: R (theta + Theta - omega t) (m)",
            ),
            Declaration(
                "liftoff_reset",
                "Double-support state at lift-off -> limb-2 single support.",
                "Eq. 2 (leading-limb rates)",
                _DS,
                liftoff_reset,
                "out: single-support state, shape (4,)",
                state="liftoff_reset_jacobian",
                parameters="liftoff_reset_parameter_jacobian",
            ),
            Declaration(
                "takeoff_reset",
                "Single-support state at take-off -> flight state (origin: the stance roller's c).",
                "A.2 at take-off (mass position and velocity through the stance limb)",
                _SS,
                flight.takeoff_state,
                "out: flight state, shape (4,)",
                state="takeoff_reset_jacobian",
                parameters="takeoff_reset_parameter_jacobian",
            ),
            Declaration(
                "landing_reset",
                "Flight state at touchdown (time t) -> single-support state of the limb "
                "that lands.",
                "A.2 inverted at theta = -(Theta - omega t), L = L0",
                _FL_T,
                flight.touchdown_state,
                "out: single-support state, shape (4,)",
                state="landing_reset_jacobian",
                parameters="landing_reset_parameter_jacobian",
                time="landing_reset_time_derivative",
            ),
            Declaration(
                "landing_step_length",
                "Step length c2 - c1 (m) fixed at a touchdown from flight (time t).",
                "A.2 at touchdown (docs/conventions.md geometry)",
                _FL_T,
                flight.touchdown_step_length,
                "returns: c2 - c1 (m)",
                state="landing_step_length_gradient",
                parameters="landing_step_length_parameter_gradient",
                time="landing_step_length_time_derivative",
            ),
            Declaration(
                "upright_start",
                "Upright single-support start of limb 1 from the shooter's unknowns.",
                f"{_HALF_CYCLE_START} (theta = 0, L_dot = 0)",
                (UNKNOWNS,),
                upright_start,
                "out: single-support state, shape (4,)",
            ),
        ),
    ),
    "limb": (
        "Per-limb outputs: mass position and velocity, ground reaction, centre of pressure, "
        "roller centre.",
        (
            Declaration(
                "limb_outputs",
                "Mass kinematics, ground reaction and COP through one limb in contact.",
                "A.2, B.1-B.5 (reaction along COP -> mass, axial part K (L0 - L))",
                _SS,
                limb_outputs,
                "out: shape (7,): " + _quantities_doc(layout.LIMB_OUTPUTS),
                state="limb_outputs_jacobian",
                parameters="limb_outputs_parameter_jacobian",
            ),
            Declaration(
                "limb_actuation_outputs",
                "What the damped, actuated leg adds to limb_outputs (its ground reaction).",
                "F . dr/dq = Q (virtual work of the limb, derive/actuation.py)",
                _SS_REST,
                limb_actuation_outputs,
                "out: shape (7,), added to (fx, fy)",
                sources=(actuation.limb_force,),
                state="limb_actuation_outputs_jacobian",
                parameters="limb_actuation_outputs_parameter_jacobian",
                accumulate=True,
            ),
            Declaration(
                "limb_trailing_offset_parameter_jacobian",
                "What the trailing limb's rest-length offset (the push-off dL in double "
                "support) adds to the push-off column of "
                "limb_actuation_outputs_parameter_jacobian.",
                "the same, differentiated in rest_offset = dL",
                _SS_REST,
                limb_trailing_offset_parameter_jacobian,
                "out: shape (7, 7), column = layout SENS_*, added to",
                accumulate=True,
            ),
            Declaration(
                "limb_roller_centre",
                "A limb's roller centre less the mass position, on the ground or off it.",
                "A.2 (mass = roller centre + L (sin theta, cos theta), docs/conventions.md)",
                (SS_STATE,),
                roller_centre_offset,
                "out: shape (2,): x, y of the roller centre less the mass's (m)",
            ),
            Declaration(
                "swing_limb_state",
                "State of the massless swing limb at time t, off the ground.",
                f"{_HALF_CYCLE_START} (theta2 = -(Theta - omega t), L2 = L0)",
                (PARAMETERS, TIME),
                swing_limb_state,
                "out: limb state, shape (4,)",
            ),
            Declaration(
                "slack_length",
                "Spring slack length L0 (m).",
                "docs/conventions.md symbols (L0 from H and R)",
                (PARAMETERS,),
                slack_length,
                "returns: L0 (m)",
            ),
        ),
    ),
}


@cache
def modules() -> dict[str, tuple[str, tuple[Kernel, ...]]]:
    """Generated module name -> (module docstring, kernels): :data:`DECLARED` expanded."""
    return {
        module: (doc, tuple(k for d in declarations for k in d.kernels()))
        for module, (doc, declarations) in DECLARED.items()
    }


def all_kernels() -> dict[str, Kernel]:
    return {k.name: k for _, kernels in modules().values() for k in kernels}
