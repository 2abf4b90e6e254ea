"""Shared fixtures: the paper's Table 1 rows (docs/conventions.md) solved once per session."""

from __future__ import annotations

import pytest

from rollerwalk import ModelParameters, solve

#: Table 1 simulated rows, R = 0.3 m: (speed m/s, K N/m, Theta deg, step length m, cadence steps/s)
TABLE1 = (
    (1.07, 21000.0, 23.5, 0.64, 1.66),
    (1.35, 22000.0, 25.25, 0.70, 1.94),
    (1.59, 24000.0, 27.5, 0.77, 2.06),
)


@pytest.fixture(scope="session")
def table1_gaits():
    return [
        solve(ModelParameters(radius=0.3, stiffness=K, angle=angle), speed)
        for speed, K, angle, _, _ in TABLE1
    ]


@pytest.fixture(scope="session")
def preferred_gait(table1_gaits):
    return table1_gaits[1]


def residual_jacobians(gait, speed):
    """(exact, central-difference) 4x2 Jacobians of the shooter's residual near ``gait``'s
    start (its kind, walk or run): the variational route against residual-only half cycles
    at tighter tolerance."""
    import numpy as np

    from rollerwalk.core.shooting import residual
    from rollerwalk.solve.gait import gait_code

    kind = gait_code(gait.kind)
    p = gait.params.to_array()
    u = np.array([gait.initial_L, gait.initial_theta_dot]) * (1 + 1e-3)
    exact = residual(u, p, kind, speed, 1e-12, 1e-14, 10.0, 2).jac
    h = 1e-6
    fd = np.column_stack(
        [
            (
                residual(u + h * e, p, kind, speed, 1e-13, 1e-15, 10.0, 0).r
                - residual(u - h * e, p, kind, speed, 1e-13, 1e-15, 10.0, 0).r
            )
            / (2 * h)
            for e in np.eye(2)
        ]
    )
    return exact, fd
