"""One plane of an atlas (:mod:`rollerwalk.solve.atlas_reader`) drawn as the stability map of
``figures/stability_map.png``: log10 of the largest non-trivial |multiplier| over (K, Theta),
the |multiplier| = 1 line, white where no limit cycle exists."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from .plotting import plt
from .render import stability_mesh


def plane_figure(atlas, radius: float, speed: float, retraction: float = 0.0, path=None):
    """The figure of the atlas plane at (radius m, speed m/s, retraction rad/s), read from
    its own file; saved at ``path`` (an image, by its extension) when given."""
    plane = atlas.stability_map(radius, speed, retraction)
    largest = plane["largest"]
    cycles = int(np.isfinite(largest).sum())
    stable = int((largest < 1).sum())
    fig, ax = plt.subplots(figsize=(7.5, 5.5), constrained_layout=True)
    stability_mesh(fig, ax, plane["stiffness"] / 1000, plane["angle"], largest)
    ax.set(
        xlabel="limb stiffness K (kN/m)",
        ylabel="impact angle Theta (deg)",
        title=f"atlas plane R = {radius:g} m, v = {speed:g} m/s, omega = {retraction:g} rad/s\n"
        f"{cycles} limit cycles of {largest.size}, {stable} stable (black line: |multiplier| = 1)",
    )
    if path is not None:
        fig.savefig(Path(path), dpi=110)
    return fig
