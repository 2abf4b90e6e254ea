"""Model parameters as users give them (SI units, impact angle in degrees), validated.

Defaults and each parameter's own domain are declared once (derive/layout.py, read through
rollerwalk.model.declarations); the bounds relating parameters are checked here.  The flat
array handed to the compiled kernels is built with the generated index constants.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, fields

import numpy as np

from ..generated import layout as lay
from .declarations import PARAMETERS, SPEED, out_of_domain


class ParameterError(ValueError):
    """A user-supplied value is outside the model's domain; the message says which and why."""


_DEFAULTS = {name: declared.default for name, declared in PARAMETERS.items()}


#: Largest dimensionless stiffness K H / (M g) accepted (people walk at ~20-50; 1e5 is 7.8e7 N/m
#: for 80 kg and 1 m, whose stance oscillation of ~6 ms still takes ~10^3 steps per half cycle).
MAX_RELATIVE_STIFFNESS = 1e5


@dataclass(frozen=True)
class ModelParameters:
    """Roller-foot spring-mass walker: radius R, stiffness K, impact angle Theta (degrees),
    mass M, height H (upright, unstretched: the spring's slack length is H - R), gravity g,
    swing-leg retraction omega (0: the paper's fixed swing leg), and the damped, actuated leg's
    damping b, hip torque tau and push-off dL (all 0 in the paper's model).  Each field's unit,
    default, domain and meaning are its declaration, ``PARAMETERS[field]``
    (rollerwalk.model.declarations, from derive/layout.py).
    """

    radius: float = _DEFAULTS["radius"]
    stiffness: float = _DEFAULTS["stiffness"]
    angle: float = _DEFAULTS["angle"]
    mass: float = _DEFAULTS["mass"]
    height: float = _DEFAULTS["height"]
    gravity: float = _DEFAULTS["gravity"]
    retraction: float = _DEFAULTS["retraction"]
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
            if not PARAMETERS[name].contains(value):
                raise ParameterError(out_of_domain(PARAMETERS[name], value))
        self._check_relations()

    def _check_relations(self):
        """The bounds that relate parameters (each one's own domain is declared)."""
        if self.radius >= self.height:
            raise ParameterError(
                f"radius ({self.radius} m) must be smaller than height "
                f"({self.height} m): the spring slack length (height less radius) must be > 0"
            )
        relative = self.stiffness * self.height / (self.mass * self.gravity)
        if relative > MAX_RELATIVE_STIFFNESS:
            raise ParameterError(
                f"stiffness {self.stiffness:g} N/m is K H / (M g) = {relative:.3g}, above "
                f"{MAX_RELATIVE_STIFFNESS:g}: a leg that stiff is rigid (its stance oscillation "
                "would need millions of integration steps per half cycle)"
            )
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
        from ..generated.limb import slack_length  # imports numba: not needed to validate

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


#: Largest Froude number v^2 / (g H) a gait is solved at: 10 sqrt(g H) = 31 m/s at the default
#: 1 m and 9.81 m/s^2, 2.5 times the fastest human sprint (12.4 m/s, Froude ~16).  Beyond it
#: no start simulates and each solve spends seconds to minutes finding that out.
MAX_FROUDE = 100.0


def check_params(params, name: str = "params") -> ModelParameters:
    """``params`` must be a :class:`ModelParameters`."""
    if not isinstance(params, ModelParameters):
        raise ParameterError(f"{name} must be a ModelParameters, got {params!r}")
    return params


def check_speed(speed, params: ModelParameters | None = None) -> float:
    """A walking speed in m/s: finite and > 0 and, given the ``params`` it is walked with,
    physically plausible (Froude number at most :data:`MAX_FROUDE`)."""
    if isinstance(speed, bool) or not isinstance(speed, (int, float, np.floating, np.integer)):
        raise ParameterError(f"speed must be a number, got {speed!r}")
    if not math.isfinite(speed) or not SPEED.contains(speed):
        raise ParameterError(out_of_domain(SPEED, speed))
    if params is not None:
        limit = math.sqrt(MAX_FROUDE * params.gravity * params.height)
        if speed > limit:
            raise ParameterError(
                f"speed must be at most {limit:.3g} m/s, got {speed!r}: a Froude number "
                f"v^2 / (g H) above {MAX_FROUDE:g} (g = {params.gravity:g} m/s^2, "
                f"H = {params.height:g} m) is beyond any walking or running body"
            )
    return float(speed)


def check_number(value, name: str, unit: str) -> float:
    """A finite real number given in ``unit`` (a start state's L, theta_dot, L_dot ...)."""
    if isinstance(value, bool) or not isinstance(value, (int, float, np.floating, np.integer)):
        raise ParameterError(f"{name} must be a number ({unit}), got {value!r}")
    if not math.isfinite(value):
        raise ParameterError(f"{name} must be finite ({unit}), got {value!r}")
    return float(value)


def check_count(value, name: str, low: int, high: int) -> int:
    """An integer option (a count) in [low, high]."""
    if isinstance(value, bool) or not isinstance(value, (int, np.integer)):
        raise ParameterError(f"{name} must be an integer, got {value!r}")
    if not low <= value <= high:
        raise ParameterError(f"{name} must be in [{low}, {high:,}], got {value!r}")
    return int(value)


#: Most trajectory samples one half cycle records (t_max / dt_out; 8 doubles each plus a
#: phase: ~100 MB).  The default 10 s every 1 ms is 10^4.
MAX_SAMPLES = 10**6


def check_sampling(t_max, dt_out) -> tuple[float, float]:
    """Simulated-time limit ``t_max`` (s, finite, > 0) and sampling interval ``dt_out`` (s,
    finite, >= 0; 0: no samples), refused when the sample buffer they size would be absurd."""
    for name, value in (("t_max", t_max), ("dt_out", dt_out)):
        if isinstance(value, bool) or not isinstance(value, (int, float, np.floating, np.integer)):
            raise ParameterError(f"{name} must be a number of seconds, got {value!r}")
        if not math.isfinite(value) or value < 0 or (name == "t_max" and value == 0):
            sign = ">" if name == "t_max" else ">="
            raise ParameterError(f"{name} must be finite and {sign} 0 s, got {value!r}")
    if dt_out > 0 and t_max / dt_out > MAX_SAMPLES:
        raise ParameterError(
            f"t_max / dt_out = {t_max:g} s / {dt_out:g} s asks for {t_max / dt_out:.3g} trajectory "
            f"samples, more than {MAX_SAMPLES:,}: raise dt_out (or pass dt_out=0 for none)"
        )
    return float(t_max), float(dt_out)


def check_rtol(rtol) -> float:
    """Relative integration tolerance in [1e-14, 1e-3]."""
    if (
        isinstance(rtol, bool)
        or not isinstance(rtol, (int, float, np.floating))
        or not (1e-14 <= rtol <= 1e-3)
    ):
        raise ParameterError(f"rtol must be a number in [1e-14, 1e-3], got {rtol!r}")
    return float(rtol)
