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
