"""The atlas as an API: ``rollerwalk.atlas.open(path)`` reads one (:class:`Atlas`: a plane
from its own file, any selection to pandas), :func:`run` computes one (what ``rollerwalk
atlas`` does).  The layout and its contract: :mod:`rollerwalk.solve.atlas`."""

from .solve.atlas import MAX_PLANES, PARTITION_AXES, PLANE_AXES, Plane, planes, run
from .solve.atlas_reader import Atlas
from .solve.atlas_reader import open_atlas as open
from .solve.sweep import Grid

__all__ = [
    "MAX_PLANES",
    "PARTITION_AXES",
    "PLANE_AXES",
    "Atlas",
    "Grid",
    "Plane",
    "open",
    "planes",
    "run",
]
