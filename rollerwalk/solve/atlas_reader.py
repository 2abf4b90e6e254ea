"""Reading an atlas (:mod:`rollerwalk.solve.atlas`) into pandas: a (K, Theta) plane from its
own file, or any selection (another plane, a range) through pyarrow's dataset filters over
the finished planes.  The folder's layout is declared here; reading loads no compiled code.

::

    atlas = open_atlas("atlas")
    atlas.plane(radius=0.3, speed=1.35)                  # one file: a (K, Theta) plane
    atlas.select(radius=0.3, stiffness=22000)            # the (Theta, v) plane at K = 22 kN/m
    atlas.select(speed=(1.0, 1.4), columns=["cadence"])  # a range, some columns

A value given for an axis is matched to the nearest value of that axis (within a millionth of
the axis's span), so 0.3 finds the 0.30000000000000004 of a ``0:0.4:5`` axis.
"""

from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np

from ..model.parameters import ParameterError

FORMAT = "rollerwalk atlas"
#: The axes of one plane (one file), and those that number the planes (the first slowest).
PLANE_AXES = ("stiffness", "angle")
PARTITION_AXES = ("radius", "speed", "retraction")
RECORD_NAME = "atlas.json"
PLANES_FOLDER = "planes"


def plane_file(root, number: int) -> Path:
    """The Parquet file of plane ``number`` of the atlas in ``root``."""
    return Path(root) / PLANES_FOLDER / f"{number:05d}.parquet"


class Atlas:
    """An atlas folder, read: ``axes`` (axis -> its values), ``parameters`` (mass, height,
    gravity, rtol, gait), ``columns``, the ``planes`` table and the readers below.  Only the
    finished planes are read (``complete``: all of them are)."""

    def __init__(self, path):
        self.path = Path(path)
        try:
            record = json.loads((self.path / RECORD_NAME).read_text())
        except (OSError, UnicodeDecodeError, ValueError):
            record = None
        if not isinstance(record, dict) or record.get("format") != FORMAT:
            raise ParameterError(
                f"{self.path} is not a rollerwalk atlas (no readable {RECORD_NAME})"
            )
        self.record = record
        grid = record["grid"]
        self.axes = {axis: np.array(values, float) for axis, values in grid["axes"].items()}
        self.parameters = dict(grid["parameters"])
        self.columns = list(grid["columns"])

    @property
    def planes(self):
        """One row per plane: its number, (radius, speed, retraction), file and whether it is
        finished (its file is there)."""
        import pandas as pd

        values = np.array(
            np.meshgrid(*(self.axes[a] for a in PARTITION_AXES), indexing="ij")
        ).reshape(len(PARTITION_AXES), -1)
        frame = pd.DataFrame(dict(zip(PARTITION_AXES, values)))
        frame.insert(0, "number", np.arange(len(frame)))
        frame["file"] = [self._file(n) for n in frame["number"]]
        frame["finished"] = [f.exists() for f in frame["file"]]
        return frame

    @property
    def complete(self) -> bool:
        return bool(self.planes["finished"].all())

    def _file(self, number: int) -> Path:
        return plane_file(self.path, number)

    def position(self, axis: str, value: float) -> int:
        """Where on ``axis`` the value nearest ``value`` is; a ParameterError if none is
        within a millionth of the axis's span (or of the value, for a one-value axis)."""
        if axis not in self.axes:
            raise ParameterError(
                f"the atlas has no axis {axis!r} (its axes: {', '.join(self.axes)})"
            )
        values = self.axes[axis]
        nearest = int(np.argmin(np.abs(values - value)))
        span = float(np.ptp(values)) or max(abs(float(value)), 1.0)
        if not abs(values[nearest] - value) <= 1e-6 * span:
            shown = ", ".join(f"{v:g}" for v in values[:6]) + (", ..." if len(values) > 6 else "")
            raise ParameterError(f"the atlas has no {axis} {value:g} (its values: {shown})")
        return nearest

    def value(self, axis: str, value: float) -> float:
        """The value of ``axis`` nearest ``value`` (:meth:`position`)."""
        position = self.position(axis, value)
        return float(self.axes[axis][position])

    def plane(self, radius: float, speed: float, retraction: float = 0.0, columns=None):
        """The (K, Theta) plane at (radius, speed, retraction) from its own file, in grid
        order (K slowest), as a pandas DataFrame."""
        import pyarrow.parquet as pq

        wanted = (radius, speed, retraction)
        positions = [self.position(a, v) for a, v in zip(PARTITION_AXES, wanted)]
        sizes = [len(self.axes[a]) for a in PARTITION_AXES]
        file = self._file(int(np.ravel_multi_index(positions, sizes)))
        if not file.exists():
            raise ParameterError(
                f"the plane at radius {radius:g}, speed {speed:g}, retraction {retraction:g} "
                f"is not finished in {self.path}: run the atlas command again to finish it"
            )
        return pq.read_table(file, columns=columns).to_pandas()

    def select(self, columns=None, **where):
        """The rows of the finished planes where each ``axis=value`` holds (a number: that
        axis value; a (low, high) pair: the values between, inclusive), sorted by index."""
        import pyarrow.dataset as ds

        condition = None
        for axis, wanted in where.items():
            if isinstance(wanted, tuple | list):
                low, high = wanted
                term = (ds.field(axis) >= low) & (ds.field(axis) <= high)
            else:
                term = ds.field(axis) == self.value(axis, wanted)
            condition = term if condition is None else condition & term
        files = [str(f) for f in self.planes["file"] if f.exists()]
        if not files:
            raise ParameterError(f"{self.path} has no finished plane yet")
        table = ds.dataset(files, format="parquet").to_table(columns=columns, filter=condition)
        frame = table.to_pandas()
        if "index" in frame:
            frame = frame.sort_values("index", ignore_index=True)
        return frame

    def stability_map(self, radius: float, speed: float, retraction: float = 0.0) -> dict:
        """The plane as the explorer's map draws it: K (N/m) and Theta (deg) axes and the
        largest non-trivial |multiplier|, shape (Theta, K), NaN where no limit cycle."""
        frame = self.plane(radius, speed, retraction, ["converged", "max_nontrivial_multiplier"])
        largest = frame["max_nontrivial_multiplier"].to_numpy(float, na_value=math.nan)
        largest = np.where(frame["converged"].to_numpy(bool), largest, math.nan)
        K, theta = (self.axes[a] for a in PLANE_AXES)
        return dict(stiffness=K, angle=theta, largest=largest.reshape(len(K), len(theta)).T)

    def stability_map_at(self, params, speed: float, gait: str) -> dict | None:
        """:meth:`stability_map` of the finished plane at ``params``' radius and retraction
        and ``speed`` when the atlas was made with ``params``' mass, height and gravity and
        for the ``gait`` kind; None when it holds no such plane."""
        made = self.parameters
        if made["gait"] != gait or any(
            not math.isclose(made[name], getattr(params, name), rel_tol=1e-12)
            for name in ("mass", "height", "gravity")
        ):
            return None
        try:
            return self.stability_map(params.radius, speed, params.retraction)
        except ParameterError:  # off the atlas's axes, or a plane not finished
            return None


def open_atlas(path) -> Atlas:
    """The atlas in the folder ``path`` (what ``rollerwalk atlas --out`` wrote)."""
    return Atlas(path)
