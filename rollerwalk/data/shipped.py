"""The human trials shipped in the repository's data/ (data/README.md), declared once: the
file, the subject's body mass and treadmill speed its fits use, and the label tables and
figures give it."""

from __future__ import annotations

from pathlib import Path
from typing import NamedTuple

#: The repository's root (in a clone; an installed package has no data/).
ROOT = Path(__file__).resolve().parents[2]


class ShippedTrial(NamedTuple):
    path: str  # from the repository's root
    mass: float  # kg
    speed: float  # m/s
    label: str

    @property
    def file(self) -> Path:
        """The trial's file in this clone (it may be absent from an installed package)."""
        return ROOT / self.path


#: The shipped trials, in the order of the figures' and docs/results.md's tables.
TRIALS = (
    ShippedTrial("data/gaitalytics-SI02/treadmill_events.c3d", 55.3, 1.08, "gaitalytics-SI02"),
    ShippedTrial("data/gatk-subject7/rawdata.txt", 67.2, 0.98, "gatk-subject7"),
)
#: By label.
BY_LABEL = {trial.label: trial for trial in TRIALS}
#: The trial the explorer shows beside the model's forces by default.
EXPLORER_DEFAULT = BY_LABEL["gatk-subject7"]
