"""The one-page summary figure of a batch fit's table (``rollerwalk fit DIR --out OUT``)."""

from __future__ import annotations

from pathlib import Path

import pandas as pd

from ..data.batch import STATUSES
from .plotting import plt


def summary_figure(out: Path, figure_path: Path) -> None:
    """One page across the trials of a batch table: K and Theta against speed (bars: the 95 %
    intervals), the rms errors, and how many trials were fitted / not fitted / unusable."""
    table = pd.read_csv(out)
    fitted = table[table["status"] == "fitted"]
    fig, axes = plt.subplots(2, 2, figsize=(10, 7), constrained_layout=True)
    for ax, column, label in (
        (axes[0, 0], "stiffness", "K (N/m)"),
        (axes[0, 1], "angle", "Theta (deg)"),
    ):
        low, high = fitted[f"{column}_low"], fitted[f"{column}_high"]
        bars = [(fitted[column] - low).fillna(0), (high - fitted[column]).fillna(0)]
        ax.errorbar(fitted["speed"], fitted[column], yerr=bars, fmt="o", capsize=3)
        ax.set(xlabel="speed (m/s)", ylabel=label)
    axes[1, 0].plot(fitted["speed"], fitted["rms_fx_percent_bw"], "o", label="Fx")
    axes[1, 0].plot(fitted["speed"], fitted["rms_fy_percent_bw"], "s", label="Fy")
    axes[1, 0].set(xlabel="speed (m/s)", ylabel="rms error (% BW)")
    axes[1, 0].legend()
    counts = table["status"].value_counts().reindex(STATUSES, fill_value=0)
    axes[1, 1].bar(counts.index, counts.values)
    axes[1, 1].set(ylabel="trials", title=f"{len(table)} trials")
    fig.suptitle(f"rollerwalk batch fit: {out.name}")
    fig.savefig(figure_path, dpi=110)
    plt.close(fig)
