"""Values printed in the paper (Table 1), the reference the CLI defaults, figures and
benchmarks use.  The tests keep their own transcription (tests/conftest.py) on purpose."""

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


#: Roller radius of every Table 1 row (m).
RADIUS = 0.3
TABLE1 = (
    Table1Row(80, 1.07, 21000.0, 23.5, 0.64, 1.66, 1.06, 0.11, 0.66, 0.05, 1.62, 0.16),
    Table1Row(100, 1.35, 22000.0, 25.25, 0.70, 1.94, 1.35, 0.13, 0.74, 0.07, 1.83, 0.14),
    Table1Row(120, 1.59, 24000.0, 27.5, 0.77, 2.06, 1.59, 0.14, 0.81, 0.06, 1.96, 0.16),
)
#: The preferred-speed row.
PREFERRED = TABLE1[1]
