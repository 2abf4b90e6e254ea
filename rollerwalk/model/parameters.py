"""Model parameters as users give them (SI units, impact angle in degrees), validated.

Defaults come from the generated layout (derive/layout.py, docs/conventions.md); the flat array
handed to the compiled kernels is built with the generated index constants.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, fields

import numpy as np

from ..generated import layout as lay
from ..generated.limb import slack_length


class ParameterError(ValueError):
    """A user-supplied value is outside the model's domain; the message says which and why."""


_DEFAULTS = dict(zip(lay.PARAM_NAMES, lay.PARAM_DEFAULTS))


@dataclass(frozen=True)
class ModelParameters:
    """Roller-foot spring-mass walker.

    radius R (m), stiffness K (N/m), angle Theta (degrees from vertical), mass M (kg),
    height H (m, upright unstretched; the spring slack length L0 is the height less the
    radius), gravity g (m/s^2), retraction omega (rad/s, >= 0: the swing limb's angle from the
    vertical is Theta - omega t from the upright start of each half cycle; 0 is the paper's
    fixed swing limb); the damped, actuated leg (derive/actuation.py, all 0 in the paper's
    model): damping b (N s/m^2, >= 0: an axial damper force -b (L0 - L) dL/dt on each stance
    limb), hip_torque tau (N m, a constant torque on each stance limb's angle, + forward) and
    push_off dL (m, the trailing limb's rest length is L0 + dL in double support).
    """

    radius: float = _DEFAULTS["R"]
    stiffness: float = _DEFAULTS["K"]
    angle: float = math.degrees(_DEFAULTS["Theta"])
    mass: float = _DEFAULTS["M"]
    height: float = _DEFAULTS["H"]
    gravity: float = _DEFAULTS["g"]
    retraction: float = _DEFAULTS["omega"]
    damping: float = _DEFAULTS["damping"]
    hip_torque: float = _DEFAULTS["hip_torque"]
    push_off: float = _DEFAULTS["push_off"]

    def __post_init__(self):
        for name in (f.name for f in fields(self)):
            value = getattr(self, name)
            if isinstance(value, bool) or not isinstance(
                value, (int, float, np.floating, np.integer)
            ):
                raise ParameterError(f"{name} must be a number, got {value!r}")
            if not math.isfinite(value):
                raise ParameterError(f"{name} must be finite, got {value!r}")
        positive = {"stiffness": "N/m", "mass": "kg", "height": "m", "gravity": "m/s^2"}
        for name, unit in positive.items():
            if getattr(self, name) <= 0:
                raise ParameterError(f"{name} must be > 0 {unit}, got {getattr(self, name)!r}")
        if self.radius < 0:
            raise ParameterError(f"radius must be >= 0 m, got {self.radius!r}")
        if self.radius >= self.height:
            raise ParameterError(
                f"radius ({self.radius} m) must be smaller than height "
                f"({self.height} m): the spring slack length (height less radius) must be > 0"
            )
        if not 0 < self.angle < 90:
            raise ParameterError(f"angle must be in (0, 90) degrees, got {self.angle!r}")
        if self.retraction < 0:
            raise ParameterError(f"retraction must be >= 0 rad/s, got {self.retraction!r}")
        if self.damping < 0:
            raise ParameterError(f"damping must be >= 0 N s/m^2, got {self.damping!r}")
        slack = self.height - self.radius
        if not -slack < self.push_off < slack:
            raise ParameterError(
                f"push_off must lie within +-{slack:g} m (the slack length, height less "
                f"radius), got {self.push_off!r}"
            )

    @property
    def variant(self) -> str:
        """The model variant these parameters select (derive/variants.py): the last declared
        one with a parameter off its default, else the paper's fixed-leg model."""
        p, chosen = self.to_array(), lay.VARIANT_NAMES[0]
        for name, indices in zip(lay.VARIANT_NAMES[1:], lay.VARIANT_PARAMETERS[1:]):
            if any(p[i] != lay.PARAM_DEFAULTS[i] for i in indices):
                chosen = name
        return chosen

    @property
    def slack_length(self) -> float:
        """L0 in m (the generated ``slack_length`` kernel, evaluated in Python)."""
        return float(slack_length.py_func(self.to_array()))

    @property
    def body_weight(self) -> float:
        """M g in N."""
        return self.mass * self.gravity

    def to_array(self) -> np.ndarray:
        """Flat float64 parameter array in generated layout order (Theta in radians)."""
        p = np.empty(lay.N_PARAMS)
        p[lay.P_M] = self.mass
        p[lay.P_G] = self.gravity
        p[lay.P_H] = self.height
        p[lay.P_R] = self.radius
        p[lay.P_K] = self.stiffness
        p[lay.P_THETA] = math.radians(self.angle)
        p[lay.P_OMEGA] = self.retraction
        p[lay.P_DAMPING] = self.damping
        p[lay.P_HIP_TORQUE] = self.hip_torque
        p[lay.P_PUSH_OFF] = self.push_off
        return p


def check_speed(speed) -> float:
    """A walking speed in m/s: finite and > 0."""
    if isinstance(speed, bool) or not isinstance(speed, (int, float, np.floating, np.integer)):
        raise ParameterError(f"speed must be a number, got {speed!r}")
    if not math.isfinite(speed) or speed <= 0:
        raise ParameterError(f"speed must be > 0 m/s, got {speed!r}")
    return float(speed)


def check_rtol(rtol) -> float:
    """Relative integration tolerance in [1e-14, 1e-3]."""
    if (
        isinstance(rtol, bool)
        or not isinstance(rtol, (int, float, np.floating))
        or not (1e-14 <= rtol <= 1e-3)
    ):
        raise ParameterError(f"rtol must be a number in [1e-14, 1e-3], got {rtol!r}")
    return float(rtol)
