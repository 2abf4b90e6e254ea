"""What gets compiled: every generated kernel as a symbolic expression plus its documentation.

Each :class:`Kernel` names its inputs (flat arrays whose element order comes from
:mod:`derive.layout`), its output (a matrix written into ``out`` or a scalar returned) and the
paper equation it implements.  :mod:`derive.codegen` renders these; tests lambdify the same
expressions to check the generated code.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache

import sympy as sp

from . import layout
from .constraint import leading_rates
from .kinematics import centre_of_pressure, mass_position, mass_velocity, total_energy
from .lagrange import double_support_accelerations, single_support_accelerations
from .reactions import ground_reaction
from .symbols import LEADING, PARAMS, STANCE, TRAILING, H, L0, R, Theta


@dataclass(frozen=True)
class Argument:
    """A flat float array argument: its name, symbols in element order, and their declarations."""

    name: str
    symbols: tuple[sp.Symbol, ...]
    quantities: tuple[layout.Quantity, ...]


@dataclass(frozen=True)
class Kernel:
    name: str
    summary: str
    equation: str
    arguments: tuple[Argument, ...]
    output: sp.Expr | sp.Matrix
    output_doc: str

    @property
    def returns_scalar(self) -> bool:
        return not isinstance(self.output, sp.MatrixBase)

    def in_parameters(self):
        """The output with L0 replaced by H - R: a function of the arguments alone."""
        return self.output.subs(L0, H - R)


SS_STATE = Argument("x", (STANCE.theta, STANCE.L, STANCE.theta_dot, STANCE.L_dot),
                    layout.SINGLE_SUPPORT_STATE)
DS_STATE = Argument("x", (TRAILING.theta, TRAILING.L, TRAILING.theta_dot, TRAILING.L_dot,
                          LEADING.theta, LEADING.L), layout.DOUBLE_SUPPORT_STATE)
PARAMETERS = Argument("p", PARAMS, layout.PARAMETERS)


def _column(*entries) -> sp.Matrix:
    return sp.Matrix(list(entries))


def _event_gradients(values: sp.Matrix, state: Argument) -> sp.Matrix:
    return values.jacobian(sp.Matrix(state.symbols))


@lru_cache(maxsize=None)
def single_support_rhs() -> sp.Matrix:
    acc = single_support_accelerations()
    return _column(STANCE.theta_dot, STANCE.L_dot, acc[0], acc[1])


@lru_cache(maxsize=None)
def double_support_rhs() -> sp.Matrix:
    acc = double_support_accelerations()
    l2_dot, theta2_dot = leading_rates()
    return _column(TRAILING.theta_dot, TRAILING.L_dot, acc[0], acc[1], theta2_dot, l2_dot)


def single_support_events() -> sp.Matrix:
    th, L = STANCE.theta, STANCE.L
    guards = {"touchdown": L * sp.cos(th) - L0 * sp.cos(Theta), "takeoff": L - L0, "upright": th,
              "falling_backward": STANCE.theta_dot, "bottom_out": L * sp.cos(th)}
    return _column(*(guards[e.name] for e in layout.SINGLE_SUPPORT_EVENTS))


def double_support_events() -> sp.Matrix:
    guards = {"liftoff": TRAILING.L - L0, "leading_unload": LEADING.L - L0,
              "falling_backward": TRAILING.theta_dot,
              "bottom_out": TRAILING.L * sp.cos(TRAILING.theta)}
    return _column(*(guards[e.name] for e in layout.DOUBLE_SUPPORT_EVENTS))


def touchdown_reset() -> sp.Matrix:
    """Single-support state at touchdown -> double-support state (leading limb at -Theta, L0)."""
    return _column(*SS_STATE.symbols, -Theta, L0)


def touchdown_step_length() -> sp.Expr:
    """c2 - c1: the mass x through limb 1 equals c2 + R(-Theta) + L0 sin(-Theta) at touchdown."""
    return mass_position(STANCE)[0] + R * Theta + L0 * sp.sin(Theta)


def liftoff_reset() -> sp.Matrix:
    """Double-support state at trailing lift-off -> single-support state of limb 2."""
    l2_dot, theta2_dot = leading_rates()
    return _column(LEADING.theta, LEADING.L, theta2_dot, l2_dot)


def limb_outputs() -> sp.Matrix:
    """Mass position and velocity, ground reaction and COP through one limb in contact."""
    position = mass_position(STANCE)
    velocity = mass_velocity(STANCE)
    force = ground_reaction(STANCE)
    return _column(position[0], position[1], velocity[0], velocity[1], force[0], force[1],
                   centre_of_pressure(STANCE))


LIMB_OUTPUTS = ("x (m, from roller origin c)", "y (m)", "x_dot (m/s)", "y_dot (m/s)",
                "Fx (N)", "Fy (N)", "x_cop (m, from roller origin c)")

_SS = (SS_STATE, PARAMETERS)
_DS = (DS_STATE, PARAMETERS)


def _events_doc(events) -> str:
    return ", ".join(f"{e.name} ({e.direction:+d})" for e in events)


@lru_cache(maxsize=None)
def modules() -> dict[str, tuple[str, tuple[Kernel, ...]]]:
    """Generated module name -> (module docstring, kernels)."""
    ss_rhs = single_support_rhs()
    ds_rhs = double_support_rhs()
    ss_events = single_support_events()
    ds_events = double_support_events()
    td_reset = touchdown_reset()
    lo_reset = liftoff_reset()
    step = touchdown_step_length()
    return {
        "single_support": ("Single support: one stance limb, the swing spring slack (L2 = L0).", (
            Kernel("ss_rhs", "Right-hand side dx/dt of single support.",
                   "Eq. 1 with L2 = L0 (A.9, A.10), solved for (theta'', L'')", _SS, ss_rhs,
                   "out: dx/dt, shape (4,)"),
            Kernel("ss_jacobian", "State Jacobian d(dx/dt)/dx of single support.",
                   "derivative of Eq. 1 (variational equations)", _SS,
                   ss_rhs.jacobian(sp.Matrix(SS_STATE.symbols)), "out: shape (4, 4), row = rate"),
            Kernel("ss_energy", "Total energy TE in J (kinetic + springs + gravity).", "Eq. 4",
                   _SS, total_energy(STANCE), "returns: TE (J)"),
            Kernel("ss_events", "Guard values of single support.", "CONVENTIONS.md events",
                   _SS, ss_events, f"out: shape ({len(layout.SINGLE_SUPPORT_EVENTS)},): "
                   + _events_doc(layout.SINGLE_SUPPORT_EVENTS)),
            Kernel("ss_event_gradients", "Gradients of the single-support guards.",
                   "CONVENTIONS.md events", _SS, _event_gradients(ss_events, SS_STATE),
                   f"out: shape ({len(layout.SINGLE_SUPPORT_EVENTS)}, 4)"),
        )),
        "double_support": ("Double support: trailing limb states plus the leading limb's "
                           "configuration, closed loop by Eq. 2.", (
            Kernel("ds_rhs", "Right-hand side dx/dt of double support.",
                   "Eq. 1 (A.7-A.10) with the leading-limb rates of Eq. 2", _DS, ds_rhs,
                   "out: dx/dt, shape (6,)"),
            Kernel("ds_jacobian", "State Jacobian d(dx/dt)/dx of double support.",
                   "derivative of Eq. 1 and Eq. 2", _DS,
                   ds_rhs.jacobian(sp.Matrix(DS_STATE.symbols)), "out: shape (6, 6), row = rate"),
            Kernel("ds_energy", "Total energy TE in J (kinetic + both springs + gravity).",
                   "Eq. 4", _DS, total_energy(TRAILING, LEADING.L), "returns: TE (J)"),
            Kernel("ds_events", "Guard values of double support.", "CONVENTIONS.md events",
                   _DS, ds_events, f"out: shape ({len(layout.DOUBLE_SUPPORT_EVENTS)},): "
                   + _events_doc(layout.DOUBLE_SUPPORT_EVENTS)),
            Kernel("ds_event_gradients", "Gradients of the double-support guards.",
                   "CONVENTIONS.md events", _DS, _event_gradients(ds_events, DS_STATE),
                   f"out: shape ({len(layout.DOUBLE_SUPPORT_EVENTS)}, 6)"),
        )),
        "transitions": ("Reset maps at touchdown and lift-off, their Jacobians, and the step length.", (
            Kernel("touchdown_reset", "Single-support state at touchdown -> double-support state.",
                   "Fig. 2, touchdown (theta2 = -Theta, L2 = L0)", _SS, td_reset,
                   "out: double-support state, shape (6,)"),
            Kernel("touchdown_reset_jacobian", "Jacobian of touchdown_reset.", "Fig. 2", _SS,
                   td_reset.jacobian(sp.Matrix(SS_STATE.symbols)), "out: shape (6, 4)"),
            Kernel("touchdown_step_length", "Step length c2 - c1 (m) fixed at touchdown.",
                   "CONVENTIONS.md geometry", _SS, step, "returns: c2 - c1 (m)"),
            Kernel("touchdown_step_length_gradient", "Gradient of touchdown_step_length.",
                   "CONVENTIONS.md geometry", _SS,
                   sp.Matrix([step]).jacobian(sp.Matrix(SS_STATE.symbols)).T, "out: shape (4,)"),
            Kernel("liftoff_reset", "Double-support state at lift-off -> limb-2 single support.",
                   "Eq. 2 (leading-limb rates)", _DS, lo_reset, "out: single-support state, shape (4,)"),
            Kernel("liftoff_reset_jacobian", "Jacobian of liftoff_reset.", "derivative of Eq. 2",
                   _DS, lo_reset.jacobian(sp.Matrix(DS_STATE.symbols)), "out: shape (4, 6)"),
        )),
        "limb": ("Per-limb outputs: mass position and velocity, ground reaction, centre of pressure.", (
            Kernel("limb_outputs", "Mass kinematics, ground reaction and COP through one limb in contact.",
                   "A.2, B.1-B.5 (reaction along COP -> mass, axial part K (L0 - L))", _SS,
                   limb_outputs(), "out: shape (7,): " + ", ".join(LIMB_OUTPUTS)),
        )),
    }


def all_kernels() -> dict[str, Kernel]:
    return {k.name: k for _, kernels in modules().values() for k in kernels}
