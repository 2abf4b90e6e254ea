"""Figures of a solved gait: ground reactions per limb, centre of pressure, energy partition."""

from __future__ import annotations

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt

LIMB_COLOURS = {"1": "tab:blue", "2": "tab:orange"}


def _phase_marks(ax, gait):
    for t in (gait.half.touchdown_time, gait.half.liftoff_time):
        ax.axvline(t, color="0.6", lw=0.8, ls="--")


def gait_figure(gait):
    """2 x 2 figure: Fy and Fx of both limbs (BW) over the half cycle, COP over % stance,
    and the kinetic / spring / gravitational / total energy (J)."""
    tr = gait.half.trajectory
    t = tr["t"]
    bw = gait.params.body_weight
    fig, axes = plt.subplots(2, 2, figsize=(10, 7), constrained_layout=True)
    for ax, comp, label in (
        (axes[0, 0], "fy", "vertical GRF Fy (BW)"),
        (axes[0, 1], "fx", "fore-aft GRF Fx (BW)"),
    ):
        for limb in ("1", "2"):
            ax.plot(
                t,
                tr[f"{comp}{limb}"] / bw,
                color=LIMB_COLOURS[limb],
                label=f"limb {limb} ({'trailing' if limb == '1' else 'leading'})",
            )
        ax.plot(t, (tr[f"{comp}1"] + tr[f"{comp}2"]) / bw, color="k", lw=0.8, label="sum")
        _phase_marks(ax, gait)
        ax.set(xlabel="time in half cycle (s)", ylabel=label)
        ax.legend(fontsize=8)
    stance = gait.stance()
    axes[1, 0].plot(stance["percent"], stance["cop"], color="tab:green")
    axes[1, 0].set(
        xlabel="% stance",
        ylabel="COP from roller origin (m)",
        title=f"COP excursion {gait.cop_excursion:.3f} m",
    )
    for name, colour in (
        ("kinetic_energy", "tab:red"),
        ("spring_energy", "tab:purple"),
        ("gravitational_energy", "tab:brown"),
        ("total_energy", "k"),
    ):
        axes[1, 1].plot(t, tr[name] - tr[name][0], color=colour, label=name.replace("_", " "))
    _phase_marks(axes[1, 1], gait)
    axes[1, 1].set(
        xlabel="time in half cycle (s)",
        ylabel="energy change from t = 0 (J)",
        title=f"total energy {gait.total_energy:.2f} J (Eq. 4)",
    )
    axes[1, 1].legend(fontsize=8)
    prm = gait.params
    fig.suptitle(
        f"R = {prm.radius} m, K = {prm.stiffness:g} N/m, Theta = {prm.angle} deg, "
        f"v = {gait.speed:.3f} m/s\nstep {gait.step_length:.3f} m, "
        f"cadence {gait.cadence:.3f} steps/s; dashed lines: touchdown, lift-off"
    )
    return fig
