"""Which lab axis is up and which is the walking direction, read from the force data itself.

Labs differ: the shipped C3D has forward = -y and up = +z, OpenSim files have y up, other labs
walk along +x.  Up is the axis carrying most of the ground reaction, signed so the reaction
pushes up.  Forward is the horizontal axis with the larger force while loaded (fore-aft
forces in walking are several times the mediolateral ones), signed so that each stance brakes
first and propels last, as every walking stance does, overground or on a treadmill.  A user
who knows better says ``--forward`` (``+x``, ``-y``, ...).
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np

AXES = "xyz"
#: Samples loaded above this share of the largest vertical force count as stance.
LOADED_SHARE = 0.05
#: Fraction of each loaded run compared at its start and end for the braking-first test.
STANCE_ENDS = 0.3


class FrameError(ValueError):
    """The data do not say which way is up or forward (the message says what to give)."""


class Direction(NamedTuple):
    axis: int  # 0, 1, 2 = x, y, z
    sign: float  # +1 or -1

    @property
    def name(self) -> str:
        return f"{'+' if self.sign > 0 else '-'}{AXES[self.axis]}"

    def of(self, vectors: np.ndarray) -> np.ndarray:
        """The component along this direction of (3, n) lab vectors."""
        return self.sign * np.asarray(vectors[self.axis], dtype=float)


class Frame(NamedTuple):
    up: Direction
    forward: Direction
    how: str  # "detected" or "given"

    def describe(self) -> str:
        return f"frame: up = {self.up.name}, forward = {self.forward.name} ({self.how})"


def parse_direction(text: str) -> Direction:
    """``+x``, ``-y``, ``z`` ... as a Direction; FrameError for anything else."""
    text = text.strip().lower()
    sign = -1.0 if text.startswith("-") else 1.0
    axis = text.lstrip("+-")
    if axis not in ("x", "y", "z") or len(text) > 2:
        raise FrameError(f"a direction is +x, -x, +y, -y, +z or -z, got {text!r}")
    return Direction(AXES.index(axis), sign)


def _loaded_runs(mask: np.ndarray) -> list[tuple[int, int]]:
    edges = np.flatnonzero(np.diff(np.concatenate(([0], mask.astype(np.int8), [0]))))
    return list(zip(edges[::2], edges[1::2]))


def detect_frame(forces: list[np.ndarray], forward: str | None = None) -> Frame:
    """The frame of per-plate (3, n) ground reactions (any units); ``forward`` overrides the
    walking direction (up is still read from the data, and must differ from it)."""
    if not forces:
        raise FrameError("no force data")
    total = sum(np.nansum(np.abs(f), axis=1) for f in forces)
    up_axis = int(np.argmax(total))
    stacked = np.concatenate([f[up_axis] for f in forces])
    up = Direction(up_axis, 1.0 if np.nanmean(stacked) >= 0 else -1.0)
    if forward is not None:
        chosen = parse_direction(forward)
        if chosen.axis == up.axis:
            raise FrameError(
                f"--forward {forward} is the vertical axis of these data ({up.name} carries "
                "the body weight)"
            )
        return Frame(up, chosen, "given")
    peak = max(float(np.nanmax(up.of(f))) for f in forces)
    horizontal = [a for a in range(3) if a != up_axis]
    rms = {a: 0.0 for a in horizontal}
    early_minus_late = {a: 0.0 for a in horizontal}
    for f in forces:
        loaded = up.of(f) > LOADED_SHARE * peak
        for a in horizontal:
            rms[a] += float(np.nansum(np.asarray(f[a])[loaded] ** 2))
        for start, end in _loaded_runs(loaded):
            n = max(int(STANCE_ENDS * (end - start)), 1)
            for a in horizontal:
                component = np.asarray(f[a], dtype=float)
                early_minus_late[a] += np.mean(component[start : start + n]) - np.mean(
                    component[end - n : end]
                )
    axis = max(horizontal, key=lambda a: rms[a])
    if early_minus_late[axis] == 0.0:
        raise FrameError("cannot tell the walking direction from the forces: give --forward")
    # braking first: the forward component is lower early in stance than late
    sign = -1.0 if early_minus_late[axis] > 0 else 1.0
    return Frame(up, Direction(axis, sign), "detected")
