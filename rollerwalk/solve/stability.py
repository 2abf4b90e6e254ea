"""Floquet multipliers of the half-cycle return map on the upright section (theta = 0).

The map acts on (L, theta_dot, L_dot) of the stance limb at the upright; its Jacobian is the
projected sensitivity Phi(tf) of hybrid.py.  The model is conservative, so one multiplier is 1
(the direction along the one-parameter family of gaits at varying energy).  The other two are
not bound to the unit circle: the leading roller's ground position c2 is set by the state at
touchdown, so the switched flow is not symplectic and a conservative gait can be
asymptotically stable within its energy level (as spring-mass running is).  ``stable`` means
every non-trivial multiplier lies inside the unit circle.
"""

from __future__ import annotations

import numpy as np

from ..generated import layout as lay

#: How far outside the unit circle a non-trivial multiplier may lie and still count as stable.
STABILITY_TOL = 1e-6
_ROWS = [lay.SS_L, lay.SS_THETA_DOT, lay.SS_L_DOT]


def floquet_multipliers(phi_final: np.ndarray) -> np.ndarray:
    """Eigenvalues of d(L, theta_dot, L_dot)(tf) / d(L, theta_dot, L_dot)(0): the trivial one
    (closest to 1) first, then the others by decreasing modulus (ties: increasing imaginary
    part)."""
    values = np.linalg.eigvals(phi_final[_ROWS, :3]).astype(complex)
    trivial = int(np.argmin(np.abs(values - 1.0)))
    rest = sorted(
        (values[(trivial + 1) % 3], values[(trivial + 2) % 3]), key=lambda z: (-abs(z), z.imag)
    )
    return np.array([values[trivial], *rest])


def is_stable(multipliers: np.ndarray, tol: float = STABILITY_TOL) -> bool:
    """True when every non-trivial multiplier lies on or inside the unit circle (to ``tol``)."""
    return bool(np.all(np.abs(multipliers[1:]) <= 1.0 + tol))
