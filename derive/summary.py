"""``python -m derive summary``: the derived equations of motion and every generated kernel."""

from __future__ import annotations

import sympy as sp

from . import layout
from .kernels import modules
from .lagrange import single_support_accelerations
from .symbols import STANCE


def summary_text() -> str:
    """Single-support accelerations (Eq. 1 with L2 = L0) in full, then one line per kernel."""
    theta_ddot, L_ddot = single_support_accelerations()
    lines = [
        "roller-foot spring-mass walker: derived equations of motion",
        f"parameters: {', '.join(f'{q.name} ({q.unit})' for q in layout.PARAMETERS)}",
        "",
        "single support (one stance limb; Eq. 1 with L2 = L0, A.9, A.10):",
        f"  {STANCE.theta.name}'' = {sp.sstr(sp.factor(theta_ddot))}",
        f"  {STANCE.L.name}'' = {sp.sstr(sp.factor(L_ddot))}",
        "",
        "double support: Eq. 1 (A.7-A.10) with the leading limb's rates from the closed loop",
        "(Eq. 2); the full expressions are in generated/double_support.py (ds_rhs).",
        "",
        "generated kernels (module.kernel: paper equation; derived by):",
    ]
    for module, (_, kernels) in modules().items():
        lines += [f"  {module}.{k.name}: {k.equation}; {k.derived_by}" for k in kernels]
    return "\n".join(lines)
