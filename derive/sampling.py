"""Random admissible states and parameters for numeric cross-checks (seeded, reproducible).

Admissible: a walking-like stance, 0 <= R <= 0.4 m, springs compressed (L < L0 = H - R),
trailing limb ahead of its roller (theta1 > 0), leading limb behind (theta2 < 0) and the
closed loop satisfied in height (L1 cos theta1 = L2 cos theta2); in flight, the mass above
its roller-centre height.
"""

from __future__ import annotations

import numpy as np
import sympy as sp

from . import flight
from .actuation import rest_offset
from .symbols import (
    L0,
    LEADING,
    STANCE,
    TRAILING,
    H,
    K,
    M,
    R,
    Theta,
    damping,
    g,
    hip_torque,
    omega,
    push_off,
    t,
)


def random_values(n: int, seed: int = 2009) -> dict[sp.Symbol, np.ndarray]:
    """``n`` admissible samples of every model symbol (both limbs, the stance limb, params)."""
    rng = np.random.default_rng(seed)
    u = lambda lo, hi: rng.uniform(lo, hi, n)  # noqa: E731
    values = {
        M: u(50, 100),
        g: np.full(n, 9.81),
        H: u(0.9, 1.1),
        R: u(0.0, 0.4),
        K: u(1.0e4, 4.0e4),
        Theta: u(0.2, 0.6),
    }
    values[L0] = values[H] - values[R]
    theta1, theta2 = u(0.0, 0.5), u(-0.5, -0.05)
    L1 = values[L0] * u(0.85, 0.99)
    L2 = L1 * np.cos(theta1) / np.cos(theta2)
    for limb, th, L in (
        (TRAILING, theta1, L1),
        (LEADING, theta2, L2),
        (STANCE, u(-0.5, 0.5), values[L0] * u(0.85, 0.99)),
    ):
        values.update(
            {
                limb.theta: th,
                limb.L: L,
                limb.theta_dot: u(0.5, 2.5),
                limb.L_dot: u(-0.5, 0.5),
                limb.theta_ddot: u(-5, 5),
                limb.L_ddot: u(-5, 5),
            }
        )
    # drawn last, so the samples above do not depend on the retraction variant
    values[omega], values[t] = u(0.0, 2.0), u(0.0, 0.4)
    # flight (running), drawn after everything above for the same reason
    values[flight.x], values[flight.y] = u(-0.5, 1.5), values[R] + values[L0] * u(0.8, 1.0)
    values[flight.x_dot], values[flight.y_dot] = u(0.5, 6.0), u(-2.0, 2.0)
    # the damped, actuated leg (derive/actuation.py), drawn last for the same reason
    values[damping], values[hip_torque] = u(0.0, 1.0e4), u(-20.0, 20.0)
    values[push_off], values[rest_offset] = u(-0.02, 0.02), u(-0.02, 0.02)
    return values


def representative_state(seed: int = 2009) -> dict[sp.Symbol, float]:
    """One admissible sample of every model symbol, as plain floats (the first of
    :func:`random_values`)."""
    return {symbol: float(values[0]) for symbol, values in random_values(1, seed).items()}


def evaluate(expr, values: dict[sp.Symbol, np.ndarray]) -> np.ndarray:
    """Evaluate ``expr`` (scalar or matrix) at every sample; shape (n,) or (n, rows, cols)."""
    n = len(next(iter(values.values())))
    if isinstance(expr, sp.MatrixBase):
        out = np.empty((n, *expr.shape))
        for (i, j), element in np.ndenumerate(np.array(expr.tolist(), dtype=object)):
            out[:, i, j] = evaluate(element, values)
        return out
    expr = sp.sympify(expr)
    symbols = sorted(expr.free_symbols, key=sp.default_sort_key)
    function = sp.lambdify(symbols, expr, "numpy")
    return np.broadcast_to(np.asarray(function(*(values[s] for s in symbols)), dtype=float), (n,))


def max_relative_difference(a, b, values) -> float:
    """max |a - b| over the samples, relative to the largest |a| or |b| of the same element."""
    va, vb = evaluate(a, values), evaluate(b, values)
    scale = np.maximum(np.abs(va).max(axis=0), np.abs(vb).max(axis=0))
    error = np.abs(va - vb).max(axis=0)
    return float(np.max(np.where(scale > 0, error / np.where(scale > 0, scale, 1.0), error)))
