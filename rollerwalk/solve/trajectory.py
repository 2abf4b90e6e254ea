"""Sampled half-cycle trajectories as a record: one row per sample, columns
:data:`rollerwalk.core.samples.COLUMNS` (SI units; forces in N, also in body weights on export).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..core.phases import PHASE_NAMES
from ..core.samples import COLUMNS
from ..generated import layout as lay
from ..generated.limb import limb_roller_centre

_COL = {name: i for i, name in enumerate(COLUMNS)}
_FORCES = [lay.COL_FX1, lay.COL_FY1, lay.COL_FX2, lay.COL_FY2]
_LIMB_STATES = {1: lay.COL_THETA1, 2: lay.COL_THETA2}  # first column of each limb's state


@dataclass(frozen=True)
class Trajectory:
    """A sampled half cycle.  ``data[:, k]`` is column ``COLUMNS[k]``; forces in N."""

    data: np.ndarray
    body_weight: float

    def __getitem__(self, name: str) -> np.ndarray:
        return self.data[:, _COL[name]]

    @property
    def columns(self) -> tuple[str, ...]:
        return COLUMNS

    def roller_centres(self, limb: int, rows=slice(None)) -> np.ndarray:
        """(len(rows), 2): x, y (m) of limb ``limb``'s (1 or 2) roller centre at the samples
        ``rows``, on the ground or swinging: the mass position plus the generated
        limb_roller_centre offset of the limb's state."""
        first = _LIMB_STATES[limb]
        data = self.data[rows]
        out = np.empty((len(data), 2))
        offset = np.empty(2)
        for i, row in enumerate(data):
            limb_roller_centre(np.ascontiguousarray(row[first : first + lay.N_SS]), offset)
            out[i, 0] = row[lay.COL_X] + offset[0]
            out[i, 1] = row[lay.COL_Y] + offset[1]
        return out

    def to_dataframe(self):
        """pandas DataFrame with one column per quantity plus forces in body weights."""
        import pandas as pd

        frame = pd.DataFrame(self.data, columns=list(COLUMNS))
        frame["phase"] = frame["phase"].astype(int)
        frame["phase_name"] = [PHASE_NAMES[k] for k in frame["phase"]]
        for name in ("fx1", "fy1", "fx2", "fy2"):
            frame[f"{name}_bw"] = frame[name] / self.body_weight
        return frame

    def to_csv(self, path) -> None:
        """Write the table as CSV (header row; units in the module's UNITS)."""
        header = ",".join(COLUMNS) + ",fx1_bw,fy1_bw,fx2_bw,fy2_bw"
        forces = self.data[:, _FORCES] / self.body_weight
        np.savetxt(
            path,
            np.hstack([self.data, forces]),
            delimiter=",",
            header=header,
            comments="",
            fmt="%.10g",
        )
