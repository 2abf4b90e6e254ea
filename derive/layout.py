"""The one declaration of parameters, states and events (plain data, no SymPy).

Everything else (symbols, generated index constants, runtime validation, docs) is built from
these tables, so a name, unit or default is written exactly once: the generated
``generated/layout.py`` turns each table into index constants, and the runtime uses only those
names (no magic indices).  Conventions: ``docs/conventions.md``.
"""

from __future__ import annotations

import math
from typing import NamedTuple


class Quantity(NamedTuple):
    name: str  # identifier used in code (and the symbol's name)
    unit: str  # SI unit
    default: float  # docs/conventions.md default (parameters only)
    meaning: str


class Parameter(NamedTuple):
    """One model parameter: its name in code and in ``p``, the user-facing name (the
    ModelParameters field, CLI option and explorer key), label and symbol, its SI unit and
    default in ``p``, its meaning, and the model's domain as users give it: in ``shown_unit``
    (degrees for Theta; "" for ``unit``), ``low`` / ``high`` None when unbounded, ``*_closed``
    whether the bound itself is allowed.  Relations between parameters (R < H, |dL| < H - R,
    K H / (M g) at most rollerwalk.model.parameters.MAX_RELATIVE_STIFFNESS) are checked where
    they are stated, rollerwalk/model/parameters.py."""

    name: str
    field: str
    label: str  # what users read before the symbol: "roller radius" R
    symbol: str
    unit: str
    default: float
    meaning: str
    shown_unit: str = ""  # the unit users give it in when not ``unit``: deg for Theta
    low: float | None = None
    high: float | None = None
    low_closed: bool = False
    high_closed: bool = False

    @property
    def shown_default(self) -> float:
        """The default in ``shown_unit``."""
        return math.degrees(self.default) if self.shown_unit == "deg" else self.default


#: Model parameters, in the order of the flat parameter array ``p``.
PARAMETERS: tuple[Parameter, ...] = (
    Parameter(
        "M",
        field="mass",
        label="mass",
        symbol="M",
        unit="kg",
        default=80.0,
        meaning="point mass (whole-body centre of mass)",
        low=0.0,
    ),
    Parameter(
        "g",
        field="gravity",
        label="gravity",
        symbol="g",
        unit="m/s^2",
        default=9.81,
        meaning="gravitational acceleration",
        low=0.0,
    ),
    Parameter(
        "H",
        field="height",
        label="height",
        symbol="H",
        unit="m",
        default=1.0,
        meaning="height of the mass upright and unstretched; L0 = H - R",
        low=0.0,
    ),
    Parameter(
        "R",
        field="radius",
        label="roller radius",
        symbol="R",
        unit="m",
        default=0.3,
        meaning="roller-foot radius",
        low=0.0,
        low_closed=True,
    ),
    Parameter(
        "K",
        field="stiffness",
        label="stiffness",
        symbol="K",
        unit="N/m",
        default=22000.0,
        meaning="limb stiffness",
        low=0.0,
    ),
    Parameter(
        "Theta",
        field="angle",
        label="impact angle",
        symbol="Theta",
        unit="rad",
        default=math.radians(25.25),
        meaning="limb impact angle (from vertical)",
        shown_unit="deg",
        low=0.0,
        high=90.0,
    ),
    Parameter(
        "omega",
        field="retraction",
        label="retraction",
        symbol="omega",
        unit="rad/s",
        default=0.0,
        meaning="swing-leg retraction rate: the swing limb's angle is Theta - omega t "
        "(variants.py)",
        low=0.0,
        low_closed=True,
    ),
    Parameter(
        "damping",
        field="damping",
        label="leg damping",
        symbol="b",
        unit="N s/m^2",
        default=0.0,
        meaning="leg damping b: axial damper force -b (L0 - L) dL/dt on each stance "
        "limb (variants.py)",
        low=0.0,
        low_closed=True,
    ),
    Parameter(
        "hip_torque",
        field="hip_torque",
        label="hip torque",
        symbol="tau",
        unit="N m",
        default=0.0,
        meaning="constant torque tau on each stance limb's angle theta, + forward (variants.py)",
    ),
    Parameter(
        "push_off",
        field="push_off",
        label="push-off",
        symbol="dL",
        unit="m",
        default=0.0,
        meaning="push-off dL: the trailing limb's rest length is L0 + dL in double "
        "support (variants.py)",
    ),
)

#: The parameters whose sensitivities a half cycle can carry (the ones a fit varies), in the
#: column order of the generated ``*_parameter_*`` kernels (d/dR at fixed H: L0 = H - R moves).
SENSITIVITY_PARAMETERS: tuple[Parameter, ...] = tuple(
    q
    for q in PARAMETERS
    if q.name in ("R", "K", "Theta", "omega", "damping", "hip_torque", "push_off")
)

#: Single support: the stance limb's state (limb 1 before touchdown, limb 2 after lift-off).
SINGLE_SUPPORT_STATE: tuple[Quantity, ...] = (
    Quantity("theta", "rad", math.nan, "stance limb angle from vertical, + when mass ahead"),
    Quantity("L", "m", math.nan, "stance spring length"),
    Quantity("theta_dot", "rad/s", math.nan, "stance limb angular velocity"),
    Quantity("L_dot", "m/s", math.nan, "stance spring lengthening rate"),
)

#: Double support: the trailing limb's four states plus the leading limb's configuration,
#: whose rates follow from the closed loop (Eq. 2).
DOUBLE_SUPPORT_STATE: tuple[Quantity, ...] = (
    Quantity("theta1", "rad", math.nan, "trailing limb angle"),
    Quantity("L1", "m", math.nan, "trailing spring length"),
    Quantity("theta1_dot", "rad/s", math.nan, "trailing limb angular velocity"),
    Quantity("L1_dot", "m/s", math.nan, "trailing spring lengthening rate"),
    Quantity("theta2", "rad", math.nan, "leading limb angle"),
    Quantity("L2", "m", math.nan, "leading spring length"),
)


class Event(NamedTuple):
    name: str
    direction: int  # +1: guard rises through zero, -1: falls through zero
    meaning: str
    outcome: str = ""  # the failure (an OUTCOMES name) this guard reports; "" for a phase's goal


#: Guards of single support, in the order of the generated event vector.
SINGLE_SUPPORT_EVENTS: tuple[Event, ...] = (
    Event(
        "touchdown",
        -1,
        "swing roller reaches the ground: L cos(theta) - L0 cos(Theta - omega t) falls to 0",
    ),
    Event(
        "takeoff", +1, "stance spring reaches slack length L0 before the step is done", "takeoff"
    ),
    Event("upright", +1, "stance limb passes the vertical: theta rises to 0"),
    Event("falling_backward", -1, "stance limb angular velocity falls to 0", "falling_backward"),
    Event(
        "bottom_out", -1, "mass reaches roller-centre height: L cos(theta) falls to 0", "bottom_out"
    ),
)

#: Guards of double support.
DOUBLE_SUPPORT_EVENTS: tuple[Event, ...] = (
    Event(
        "liftoff",
        +1,
        "trailing spring reaches its rest length (slack, plus any push-off): L1 - L0 - dL rises "
        "to 0",
    ),
    Event(
        "leading_unload",
        +1,
        "leading spring reaches slack length first: L2 - L0 rises to 0",
        "leading_unload",
    ),
    Event("falling_backward", -1, "trailing limb angular velocity falls to 0", "falling_backward"),
    Event(
        "bottom_out",
        -1,
        "mass reaches roller-centre height: L1 cos(theta1) falls to 0",
        "bottom_out",
    ),
)


#: Flight: no limb on the ground; the mass from the roller origin of the limb that took off.
FLIGHT_STATE: tuple[Quantity, ...] = (
    Quantity("x", "m", math.nan, "mass x from the take-off limb's roller origin c"),
    Quantity("y", "m", math.nan, "mass height"),
    Quantity("x_dot", "m/s", math.nan, "mass forward velocity"),
    Quantity("y_dot", "m/s", math.nan, "mass vertical velocity"),
)

#: Guards of flight.
FLIGHT_EVENTS: tuple[Event, ...] = (
    Event(
        "touchdown",
        -1,
        "swing roller reaches the ground: y - R - L0 cos(Theta - omega t) falls to 0",
    ),
    Event(
        "bottom_out",
        -1,
        "mass reaches roller-centre height before the swing roller touched down: y - R falls to 0",
        "bottom_out",
    ),
)


class Phase(NamedTuple):
    name: str  # code name (SS1, DS, SS2, FL)
    support: str  # "single", "double" or "flight": which state and kernels it integrates
    meaning: str


#: The phases of a half cycle (Fig. 2, and flight for running); which follows which is the
#: gait's (GAITS).  Phase codes are the positions in this table.
PHASES: tuple[Phase, ...] = (
    Phase("SS1", "single", "single support (limb 1)"),
    Phase("DS", "double", "double support"),
    Phase("SS2", "single", "single support (limb 2)"),
    Phase("FL", "flight", "flight"),
)


class Transition(NamedTuple):
    phase: str  # a PHASES name
    event: str  # a guard of that phase's support
    next: str  # the phase it starts, or "" when it ends the half cycle


class Gait(NamedTuple):
    name: str
    meaning: str
    transitions: tuple[Transition, ...]  # from the upright start of limb 1 to that of limb 2
    start_margins: tuple[str, ...]  # START_MARGINS an upright start must satisfy


#: Gait kinds of a symmetric half cycle.  In a phase, the guards armed are the gait's
#: transitions from it and every guard that reports a failure (an ``outcome``); the first
#: armed guard to cross decides.  A walking half cycle holds the swing limb at its touchdown
#: angle throughout single support (the paper's model); a running one places it there only
#: in flight (in running, the mass at mid-stance is lower than its touchdown height, so a
#: swing limb held at the touchdown angle would be in the ground).
GAITS: tuple[Gait, ...] = (
    Gait(
        "walk",
        "walking: single support, double support, single support (the paper's half cycle)",
        (
            Transition("SS1", "touchdown", "DS"),
            Transition("DS", "liftoff", "SS2"),
            Transition("SS2", "upright", ""),
        ),
        ("compressed", "below_slack", "swing_clearance"),
    ),
    Gait(
        "run",
        "running: single support, take-off into flight, touchdown, single support",
        (
            Transition("SS1", "takeoff", "FL"),
            Transition("FL", "touchdown", "SS2"),
            Transition("SS2", "upright", ""),
        ),
        ("compressed", "below_slack"),
    ),
)


class Named(NamedTuple):
    name: str
    meaning: str


#: The integrators of a phase, by the name users give (``integrator=``, ``--integrator``):
#: the compiled DOP853 (the default and the cross-check) and the Taylor series generated
#: from each phase's right-hand side (derive/taylor.py).
INTEGRATORS: tuple[Named, ...] = (
    Named("dop853", "adaptive Dormand-Prince 8(5,3) with dense output (core/integrator.py)"),
    Named(
        "taylor", "Taylor series of the generated recurrences, Jorba & Zou's steps (core/taylor.py)"
    ),
)


#: How a simulation ends: a run that is not gait-like stops with a reason, never a number.
OUTCOMES: tuple[Named, ...] = (
    Named("ok", "half cycle completed"),
    Named(
        "takeoff",
        "take-off in single support: the stance spring reached its slack length "
        "before the step was done",
    ),
    Named(
        "falling_backward",
        "falling backward: the stance limb's angular velocity reached zero "
        "before the half cycle ended",
    ),
    Named("bottom_out", "bottoming out: the mass reached roller-centre height"),
    Named(
        "leading_unload",
        "leading limb unloaded in double support: its spring reached slack "
        "length before the trailing one",
    ),
    Named("time_limit", "no event before the time limit"),
    Named("integration_failure", "integration failed (step size underflow or non-finite state)"),
    Named(
        "invalid_start",
        "invalid start: the stance spring must be compressed (0 < L < L0) and "
        "the swing roller above the ground (L cos(theta) > L0 cos(Theta))",
    ),
    Named(
        "not_converged",
        "no periodic gait: the shooter's residual stalled above tolerance from every start",
    ),
    Named(
        "step_limit",
        "work limit: the integration took more steps than any gait needs (per phase or per "
        "solve); the input is far outside walking and running",
    ),
)

#: Margins of a valid upright start (the ``ss_start_margins`` kernel): all must be > 0.
START_MARGINS: tuple[Quantity, ...] = (
    Quantity("compressed", "m", math.nan, "L > 0: the spring has not collapsed"),
    Quantity("below_slack", "m", math.nan, "L0 - L > 0: the spring is compressed"),
    Quantity(
        "swing_clearance",
        "m",
        math.nan,
        "L cos(theta) - L0 cos(Theta) > 0: swing roller above ground",
    ),
)

#: Unknowns of the shooter: the upright start of limb 1 is (theta = 0, L, theta_dot, L_dot = 0).
UNKNOWNS: tuple[Quantity, ...] = (
    Quantity("L", "m", math.nan, "stance spring length at the upright start"),
    Quantity("theta_dot", "rad/s", math.nan, "stance limb angular velocity at the upright start"),
)

#: Residual of the half-cycle map for a symmetric period-one gait at mean speed v.
RESIDUALS: tuple[Quantity, ...] = (
    Quantity("L", "m", math.nan, "L2(tf) - L1(0)"),
    Quantity("theta_dot", "rad/s", math.nan, "theta2_dot(tf) - theta1_dot(0)"),
    Quantity("L_dot", "m/s", math.nan, "L2_dot(tf) (the apex of the next half cycle)"),
    Quantity("speed", "m/s", math.nan, "step length / tf - v"),
)

#: What one compiled half cycle reports besides its final state (the ``summary`` array).
SUMMARY: tuple[Quantity, ...] = (
    Quantity("t_touchdown", "s", math.nan, "touchdown of limb 2"),
    Quantity(
        "t_liftoff",
        "s",
        math.nan,
        "limb 1 leaves the ground (lift-off ending double support, or take-off into flight)",
    ),
    Quantity("t_final", "s", math.nan, "limb 2 upright: the half period tf"),
    Quantity("step_length", "m", math.nan, "c2 - c1, fixed at limb 2's touchdown"),
    Quantity("rhs_evaluations", "1", math.nan, "right-hand-side evaluations"),
    Quantity("theta1_liftoff", "rad", math.nan, "limb 1 angle when it leaves the ground"),
)

#: Outputs through one limb in contact (the ``limb_outputs`` kernel), origin at its roller's c.
LIMB_OUTPUTS: tuple[Quantity, ...] = (
    Quantity("x", "m", math.nan, "mass x from the roller origin c"),
    Quantity("y", "m", math.nan, "mass height"),
    Quantity("x_dot", "m/s", math.nan, "mass forward velocity"),
    Quantity("y_dot", "m/s", math.nan, "mass vertical velocity"),
    Quantity("fx", "N", math.nan, "ground reaction, forward"),
    Quantity("fy", "N", math.nan, "ground reaction, vertical"),
    Quantity("x_cop", "m", math.nan, "centre of pressure from the roller origin c"),
)

#: Energy partition of Eq. 4 (the ``*_energy_parts`` kernels), summing to the total energy.
ENERGY_PARTS: tuple[Quantity, ...] = (
    Quantity("kinetic", "J", math.nan, "kinetic energy of the mass"),
    Quantity("spring", "J", math.nan, "elastic energy of both springs"),
    Quantity("gravitational", "J", math.nan, "M g y"),
)

#: Columns of a sampled trajectory (rollerwalk's ``Trajectory.data``), in order.  Ground x is
#: measured from roller 1's origin c1 = 0; roller 2's origin is at the step length.
TRAJECTORY_COLUMNS: tuple[Quantity, ...] = (
    Quantity("t", "s", math.nan, "time from the upright start"),
    Quantity("phase", "1", math.nan, "phase code: 0 SS1, 1 DS, 2 SS2, 3 FL"),
    Quantity("theta1", "rad", math.nan, "limb 1 angle"),
    Quantity("L1", "m", math.nan, "limb 1 spring length"),
    Quantity("theta1_dot", "rad/s", math.nan, "limb 1 angular velocity"),
    Quantity("L1_dot", "m/s", math.nan, "limb 1 lengthening rate"),
    Quantity("theta2", "rad", math.nan, "limb 2 angle"),
    Quantity("L2", "m", math.nan, "limb 2 spring length"),
    Quantity("theta2_dot", "rad/s", math.nan, "limb 2 angular velocity"),
    Quantity("L2_dot", "m/s", math.nan, "limb 2 lengthening rate"),
    Quantity("x", "m", math.nan, "mass x"),
    Quantity("y", "m", math.nan, "mass height"),
    Quantity("x_dot", "m/s", math.nan, "mass forward velocity"),
    Quantity("y_dot", "m/s", math.nan, "mass vertical velocity"),
    Quantity("fx1", "N", math.nan, "limb 1 ground reaction, forward"),
    Quantity("fy1", "N", math.nan, "limb 1 ground reaction, vertical"),
    Quantity("fx2", "N", math.nan, "limb 2 ground reaction, forward"),
    Quantity("fy2", "N", math.nan, "limb 2 ground reaction, vertical"),
    Quantity("cop1", "m", math.nan, "limb 1 centre of pressure (NaN off the ground)"),
    Quantity("cop2", "m", math.nan, "limb 2 centre of pressure (NaN off the ground)"),
    Quantity("kinetic_energy", "J", math.nan, "kinetic energy"),
    Quantity("spring_energy", "J", math.nan, "elastic energy of both springs"),
    Quantity("gravitational_energy", "J", math.nan, "M g y"),
    Quantity("total_energy", "J", math.nan, "Eq. 4, from the phase's energy kernel"),
    Quantity("constraint_x", "m", math.nan, "closed-loop residual in x (double support)"),
    Quantity("constraint_y", "m", math.nan, "closed-loop residual in y (double support)"),
)
