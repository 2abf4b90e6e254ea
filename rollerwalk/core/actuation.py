"""The damped, actuated leg in the compiled core: its generated terms, added where they act.

The variant's damper, hip torque and push-off (derive/actuation.py) add generalized forces to
the paper's equations of motion.  Their generated kernels *add* into the paper's outputs (the
rates and their Jacobians, the parameter Jacobians, the ground reactions), and are evaluated
only when one of b, tau, dL is set (:func:`is_actuated`): at their defaults every number is the
paper model's to the last bit, because nothing is added at all.  The parameter columns of the
variant's own parameters are the exception: d/db, d/dtau, d/ddL are nonzero at b = tau = dL = 0,
so the parameter Jacobians always include these terms (they add exact zeros to the others).
"""

from __future__ import annotations

from numba import njit

from ..generated import layout as lay
from ..generated.double_support import (
    ds_actuation_parameter_jacobian,
    ds_actuation_rhs,
    ds_actuation_rhs_jacobian,
)
from ..generated.limb import (
    limb_actuation_outputs,
    limb_actuation_outputs_jacobian,
    limb_actuation_outputs_parameter_jacobian,
    limb_trailing_offset_parameter_jacobian,
)
from ..generated.single_support import (
    ss_actuation_parameter_jacobian,
    ss_actuation_rhs,
    ss_actuation_rhs_jacobian,
)


@njit(cache=True, error_model="numpy", inline="always")
def is_actuated(p):
    """Whether any of damping, hip torque, push-off is off its default 0."""
    return p[lay.P_DAMPING] != 0.0 or p[lay.P_HIP_TORQUE] != 0.0 or p[lay.P_PUSH_OFF] != 0.0


@njit(cache=True, error_model="numpy", _nrt=False)
def add_rates(phase, x, p, out):
    """Add the variant's terms to the rates ``out`` of ``phase`` (flight has none)."""
    if phase == lay.PHASE_DS:
        ds_actuation_rhs(x, p, out)
    elif phase != lay.PHASE_FL:
        ss_actuation_rhs(x, p, out)


@njit(cache=True, error_model="numpy", _nrt=False)
def add_rates_and_jacobian(phase, y, p, out, jac):
    """Add the variant's terms to the rates ``out`` and to their state Jacobian ``jac``."""
    if phase == lay.PHASE_DS:
        ds_actuation_rhs_jacobian(y, p, out, jac)
    elif phase != lay.PHASE_FL:
        ss_actuation_rhs_jacobian(y, p, out, jac)


@njit(cache=True, error_model="numpy", _nrt=False)
def add_parameter_rates(phase, y, p, pjac):
    """Add the variant's terms to the rates' parameter Jacobian ``pjac`` (n, N_SENS)."""
    if phase == lay.PHASE_DS:
        ds_actuation_parameter_jacobian(y, p, pjac)
    elif phase != lay.PHASE_FL:
        ss_actuation_parameter_jacobian(y, p, pjac)


@njit(cache=True, error_model="numpy", _nrt=False)
def rest_offset(p, trailing_in_double_support):
    """A limb's rest length less L0 (m): the push-off for the trailing limb in double support."""
    return p[lay.P_PUSH_OFF] if trailing_in_double_support else 0.0


@njit(cache=True, error_model="numpy", _nrt=False)
def add_limb_outputs(limb, p, offset, out):
    """Add the variant's share of a limb's ground reaction to ``limb_outputs``' ``out``."""
    if is_actuated(p):
        limb_actuation_outputs(limb, p, offset, out)


@njit(cache=True, error_model="numpy", _nrt=False)
def add_limb_output_derivatives(limb, p, trailing_in_double_support, jac, jac_p):
    """Add the variant's terms to limb_outputs' state Jacobian ``jac`` (only when actuated)
    and parameter Jacobian ``jac_p`` (always: its own columns are nonzero at zero); for the
    trailing limb in double support, whose rest-length offset is the push-off, also that
    offset's share of the push-off column."""
    offset = rest_offset(p, trailing_in_double_support)
    if is_actuated(p):
        limb_actuation_outputs_jacobian(limb, p, offset, jac)
    limb_actuation_outputs_parameter_jacobian(limb, p, offset, jac_p)
    if trailing_in_double_support:
        limb_trailing_offset_parameter_jacobian(limb, p, offset, jac_p)
