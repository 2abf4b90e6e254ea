"""Values printed in the paper (Table 1: the simulated rows, the human rows and the rms errors
of the simulated forces), declared once: the CLI defaults, figures, docs/results.md, the fit's
report, the benchmarks and the tests read them here."""

from __future__ import annotations

from typing import NamedTuple


class Table1Row(NamedTuple):
    percent_preferred: int
    speed: float  # m/s, simulated row
    stiffness: float  # N/m
    angle: float  # deg
    step_length: float  # m, simulated
    cadence: float  # steps/s, simulated
    human_speed: float  # experimental mean and SD
    human_speed_sd: float
    human_step_length: float
    human_step_length_sd: float
    human_cadence: float
    human_cadence_sd: float
    rms_fx: float  # % body weight, simulated against the ensemble average over the gait cycle
    rms_fy: float


#: Roller radius of every Table 1 row (m).
RADIUS = 0.3
TABLE1 = (
    Table1Row(80, 1.07, 21000.0, 23.5, 0.64, 1.66, 1.06, 0.11, 0.66, 0.05, 1.62, 0.16, 2.8, 6.7),
    Table1Row(100, 1.35, 22000.0, 25.25, 0.70, 1.94, 1.35, 0.13, 0.74, 0.07, 1.83, 0.14, 4.1, 10.8),
    Table1Row(120, 1.59, 24000.0, 27.5, 0.77, 2.06, 1.59, 0.14, 0.81, 0.06, 1.96, 0.16, 5.5, 19.3),
)
#: The preferred-speed row.
PREFERRED = TABLE1[1]
#: The preferred gait's model parameters (ModelParameters fields) and speed (m/s).
PREFERRED_PARAMETERS = dict(radius=RADIUS, stiffness=PREFERRED.stiffness, angle=PREFERRED.angle)
PREFERRED_SPEED = PREFERRED.speed


def rms_text(component: str, separator: str = " / ") -> str:
    """The paper's rms errors of one force component ("fx" or "fy") at the three speeds,
    slow to fast, e.g. '2.8 / 4.1 / 5.5' (% BW)."""
    return separator.join(f"{getattr(row, 'rms_' + component):g}" for row in TABLE1)
