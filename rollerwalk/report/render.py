"""Draw the studies of :mod:`rollerwalk.report.studies` (one function per figure; each saves
``<out>/<name>.png``)."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np

from .fit_figure import fit_figure
from .plotting import plt
from .studies import GAIT_MAP_ANGLE, GAIT_MAP_STIFFNESS, PREFERRED, SPEED, TABLE1

#: The Table 1 preferred values the figures' titles state (rollerwalk.model.paper).
R_TEXT = f"R = {PREFERRED['radius']:g} m"
K_TEXT = f"K = {PREFERRED['stiffness'] / 1000:g} kN/m"
THETA_TEXT = f"Theta = {PREFERRED['angle']:g} deg"


def _save(fig, out: Path, name: str) -> None:
    fig.savefig(out / f"{name}.png", dpi=110)
    plt.close(fig)


#: Colours of the traced curves drawn over the grids, by boundary kind.
CURVE_COLOURS = dict(plus_one="tab:green", flip="tab:red", neimark_sacker="tab:cyan")
CURVE_LABELS = dict(plus_one="traced: multiplier +1", flip="traced: flip (-1)")
CURVE_LABELS["neimark_sacker"] = "traced: Neimark-Sacker"
CURVE_COLOURS.update(slack_length="tab:olive", swing_ground="tab:pink")
CURVE_LABELS["slack_length"] = "traced: start spring slack (L = L0)"
CURVE_LABELS["swing_ground"] = "traced: swing roller on the ground at the upright"


def _kept_limits(ax, draw) -> None:
    """Call ``draw()`` on ``ax`` without changing its axis limits (the grid's)."""
    limits = ax.get_xlim(), ax.get_ylim()
    draw()
    ax.set_xlim(*limits[0])
    ax.set_ylim(*limits[1])


def _plot_curve(ax, curve: dict, scale=(1.0, 1.0), **style) -> None:
    """A traced boundary (boundary_study's plain data) as a line, coloured by its kind."""
    points = np.array(curve["points"]) / np.array(scale)
    kind = curve["kind"]
    ax.plot(*points.T, color=CURVE_COLOURS[kind], lw=1.6, label=CURVE_LABELS[kind], **style)


def _plot_stance(axes, gait, label, fy_over_time=False):
    """Plot one limb's Fx and Fy (BW) over % stance (Fy over time from touchdown if asked)."""
    s = gait.stance()
    bw = gait.params.body_weight
    axes[0].plot(s["percent"], s["fx"] / bw, label=label)
    axes[1].plot(s["time"] if fy_over_time else s["percent"], s["fy"] / bw, label=label)
    return s


def energy_figure(study: dict, out: Path) -> None:
    gait, pct = study["gait"], study["percent"]
    tr = gait.half.trajectory
    fig, ax = plt.subplots(figsize=(7, 4.5), constrained_layout=True)
    for name, colour in zip(study["names"], ("tab:red", "tab:purple", "tab:brown", "k")):
        ax.plot(pct, tr[name] - tr[name][0], color=colour, label=name.replace("_", " "))
    for t, label in ((gait.half.touchdown_time, "OHS"), (gait.half.liftoff_time, "OTO")):
        ax.axvline(100 * t / gait.half_period, color="0.6", ls="--", lw=0.8)
        ax.text(100 * t / gait.half_period, ax.get_ylim()[1] * 0.9, f" {label}", fontsize=8)
    ax.set(
        xlabel="% half gait cycle (from upright single support)",
        ylabel="energy change from t = 0 (J)",
        title=f"Fig. 3: energy exchange, {R_TEXT}, {SPEED} m/s; total {gait.total_energy:.1f} J "
        f"(drift {study['drift']:.1e} J)",
    )
    ax.legend(fontsize=8)
    _save(fig, out, "fig3_energy")


def radius_figure(study: dict, out: Path) -> None:
    fig, axes = plt.subplots(1, 3, figsize=(14, 4.2), constrained_layout=True)
    for R, gait in study["gaits"].items():
        if gait.converged:
            _plot_stance(axes, gait, f"R = {R} m")
    summary = study["summary"]
    axes[2].plot(summary[:, 0], summary[:, 1], "o-", label="model")
    axes[2].plot(
        summary[:, 0], 2 * summary[:, 0] * math.radians(PREFERRED["angle"]), "k:", label="2 R Theta"
    )
    axes[0].set(xlabel="% stance", ylabel="Fx (BW)", title="fore-aft GRF of one limb")
    axes[1].set(xlabel="% stance", ylabel="Fy (BW)", title="vertical GRF of one limb")
    axes[2].set(
        xlabel="roller radius R (m)",
        ylabel="COP excursion (m)",
        title=f"COP excursion: slope {study['cop_slope']:.3f} m/m",
    )
    for ax in axes:
        ax.legend(fontsize=8)
    fig.suptitle(
        f"Fig. 4: {K_TEXT}, {THETA_TEXT} (Table 1 preferred; not given for Fig. 4), v = {SPEED} m/s"
    )
    _save(fig, out, "fig4_radius")


def _field(table, grid, column):
    values = table[column].to_numpy(dtype=float, copy=True)
    values[~table["converged"].to_numpy(dtype=bool)] = np.nan
    return values.reshape(len(grid.values("angle")), len(grid.values("stiffness")))


def stability_mesh(fig, ax, K, angle, largest) -> None:
    """log10 of the largest non-trivial |multiplier| (shape (angle, K); NaN: no limit cycle)
    over K (kN/m) and Theta (deg), blue below 0 (stable), with the |multiplier| = 1 line."""
    mesh = ax.pcolormesh(
        K, angle, np.log10(largest), cmap="coolwarm", vmin=-0.5, vmax=0.5, shading="nearest"
    )
    fig.colorbar(mesh, ax=ax, label="log10 largest |Floquet multiplier| (non-trivial)")
    if np.isfinite(largest).any() and np.nanmin(largest) < 1 < np.nanmax(largest):
        ax.contour(K, angle, largest, levels=[1.0], colors="k", linewidths=1.2)


def _fig5_edges(ax, boundaries: dict | None) -> None:
    """Over a (K kN/m, Theta) panel of the Fig. 5 plane: where the continued walks end at the
    top (not where they land on the plane's edge), and the crack's two edges, traced."""
    if boundaries is None:
        return
    fig5 = boundaries["fig5"]

    def draw():
        ends = [
            (c["stiffness"] / 1000, c["top"]["angle"])
            for c in fig5["columns"]
            if c.get("top") and c["top"]["stop"] != "bound"
        ]
        label = "continued walks end (graze / stall)"
        ax.plot(*np.array(ends).T, "-", color="tab:purple", lw=1.4, label=label)
        for curve in fig5["crack"]:
            _plot_curve(ax, dict(curve, points=np.array(curve["points"])[:, ::-1]), (1000, 1))

    _kept_limits(ax, draw)


def map_figures(study: dict, out: Path, boundaries: dict | None = None) -> None:
    """Fig. 5 (existence, step, cadence, energy) and the stability map of the same plane, with
    the continued walks' ends (``boundaries``: figures/boundaries.json) drawn over them."""
    grid, table = study["grid"], study["table"]
    K = np.array(grid.values("stiffness")) / 1000
    angle = np.array(grid.values("angle"))
    fig, axes = plt.subplots(2, 2, figsize=(11, 8.5), constrained_layout=True)
    panels = (
        ("converged", "limit cycle exists", "Greys"),
        ("step_length", "step length (m)", "viridis"),
        ("cadence", "cadence (steps/s)", "viridis"),
        ("total_energy", "total energy (J)", "magma"),
    )
    for ax, (column, label, cmap) in zip(axes.flat, panels):
        if column == "converged":
            data = table["converged"].to_numpy(dtype=float).reshape(len(angle), len(K))
        else:
            data = _field(table, grid, column)
        mesh = ax.pcolormesh(K, angle, data, cmap=cmap, shading="nearest")
        fig.colorbar(mesh, ax=ax, label=label)
        ax.set(xlabel="limb stiffness K (kN/m)", ylabel="impact angle Theta (deg)", title=label)
        _fig5_edges(ax, boundaries)
    if boundaries is not None:
        axes[0, 0].legend(fontsize=7, loc="upper right")
    fig.suptitle(
        f"Fig. 5: {R_TEXT}, v = {SPEED} m/s, {len(K)} x {len(angle)} grid; limit cycles "
        f"at {100 * study['coverage']:.1f} % of points"
    )
    _save(fig, out, "fig5_map")

    largest = _field(table, grid, "max_nontrivial_multiplier")
    fig, ax = plt.subplots(figsize=(7.5, 5.5), constrained_layout=True)
    stability_mesh(fig, ax, K, angle, largest)
    _fig5_edges(ax, boundaries)
    if boundaries is not None:
        curve = boundaries["fig5"]["stability"]
        flipped = dict(curve, points=np.array(curve["points"])[:, ::-1])
        _kept_limits(ax, lambda: _plot_curve(ax, flipped, (1000, 1), ls="--"))
    for row in TABLE1:
        if row.speed == SPEED:
            ax.plot(row.stiffness / 1000, row.angle, "k*", ms=12, label=f"Table 1 ({SPEED} m/s)")
    ax.set(
        xlabel="limb stiffness K (kN/m)",
        ylabel="impact angle Theta (deg)",
        title=f"stability: {study['stable']} stable gaits of {study['limit_cycles']} "
        "(black line: |multiplier| = 1; blue = stable)",
    )
    ax.legend(fontsize=8)
    _save(fig, out, "stability_map")


def series_figure(study: dict, label: str, out: Path) -> None:
    fig, axes = plt.subplots(1, 2, figsize=(11, 4.2), constrained_layout=True)
    for value, gait in study["gaits"].items():
        _plot_stance(axes, gait, f"{label} = {value:g}", fy_over_time=True)
    axes[0].set(xlabel="% stance", ylabel="Fx (BW)")
    axes[1].set(xlabel="time from touchdown (s)", ylabel="Fy (BW)")
    for ax in axes:
        ax.legend(fontsize=8)
    fixed = THETA_TEXT if study["key"] == "stiffness" else K_TEXT
    fig.suptitle(f"Fig. 6: {R_TEXT}, v = {SPEED} m/s, {fixed} (Table 1 preferred value)")
    _save(fig, out, study["name"])


def table1_figure(study: dict, out: Path) -> None:
    fig, axes = plt.subplots(1, 3, figsize=(14, 4.2), constrained_layout=True)
    for row, gait in zip(TABLE1, study["gaits"]):
        label = (
            f"{row.percent_preferred} %: {row.speed} m/s, K {row.stiffness / 1000:g} kN/m, "
            f"{row.angle} deg"
        )
        s = _plot_stance(axes, gait, label)
        axes[2].plot(s["percent"], s["cop"], label=label)
    for ax, ylabel in zip(axes, ("Fx (BW)", "Fy (BW)", "COP from roller origin (m)")):
        ax.set(xlabel="% stance", ylabel=ylabel)
        ax.legend(fontsize=7)
    fig.suptitle(f"Fig. 7: the Table 1 gaits ({R_TEXT})")
    _save(fig, out, "fig7_table1")


def fit_figures(fits: list[dict], out: Path) -> None:
    for f in fits:
        if "result" in f:
            fit_figure(f["result"]).savefig(out / f"fit_{f['trial']}.png", dpi=110)
            plt.close("all")


def retraction_family_figure(study: dict, out: Path, boundaries: dict | None = None) -> None:
    """Largest non-trivial multiplier modulus along each Table 1 row's retraction family, with
    the traced stability onsets of figures/boundaries.json (``boundaries``) as stars."""
    fig, axes = plt.subplots(1, 2, figsize=(12, 4.4), constrained_layout=True)
    onsets = {} if boundaries is None else {o["speed"]: o for o in boundaries["retraction"]}
    for family in study["families"]:
        row = family["row"]
        label = f"{row.speed} m/s (K {row.stiffness / 1000:g} kN/m, Theta_td {row.angle} deg)"
        (line,) = axes[0].plot(family["omega"], family["modulus"], label=label)
        axes[1].plot(family["angle"], family["modulus"], label=label)
        if row.speed in onsets:
            point = onsets[row.speed]["onset"]
            style = dict(marker="*", ms=12, color=line.get_color(), mec="k", ls="none")
            onset = f"stable from omega = {point['retraction']:.3f} rad/s (traced)"
            axes[0].plot(point["retraction"], 1.0, **style, label=onset)
            axes[1].plot(point["angle"], 1.0, **style)
    for ax, xlabel in zip(
        axes, ("retraction rate omega (rad/s)", "impact angle Theta at the upright start (deg)")
    ):
        ax.axhline(1.0, color="k", lw=0.8, ls="--")
        ax.set(xlabel=xlabel, ylabel="largest |non-trivial Floquet multiplier|")
        ax.legend(fontsize=8)
    fig.suptitle(
        "Retraction families: Theta = Theta_td + omega t_td keeps each Table 1 orbit "
        "(forces unchanged); below the dashed line the gait is stable"
    )
    _save(fig, out, "fig_retraction_family")


def _retraction_onset(ax, onsets: list[dict], speed: float) -> None:
    """The traced stability boundary of the row at ``speed`` over its (omega, Theta) map,
    the family's line Theta = Theta_td + omega t_td and the onset where they cross."""
    for onset in onsets:
        if onset["speed"] != speed:
            continue

        def draw(onset=onset):
            _plot_curve(ax, onset["curve"])
            omega = np.array(ax.get_xlim())
            line = onset["touchdown_angle"] + np.degrees(omega * onset["touchdown_time"])
            ax.plot(omega, line, "k--", lw=1, label="family: the fixed leg's orbit")
            point = onset["onset"]
            ax.plot(point["retraction"], point["angle"], "k*", ms=11, label="stable from")

        _kept_limits(ax, draw)
        ax.legend(fontsize=7, loc="lower right")


def retraction_map_figure(study: dict, out: Path, boundaries: dict | None = None) -> None:
    """(Theta, omega) maps at each Table 1 row's R, K and speed: existence and stability, with
    the traced onsets of figures/boundaries.json (``boundaries``) where there is one."""
    maps = study["maps"]
    fig, axes = plt.subplots(1, len(maps), figsize=(5.2 * len(maps), 4.6), constrained_layout=True)
    for ax, entry in zip(np.atleast_1d(axes), maps):
        grid, table, row = entry["grid"], entry["table"], entry["row"]
        angle = np.array(grid.values("angle"))
        omega = np.array(grid.values("retraction"))
        largest = table["max_nontrivial_multiplier"].to_numpy(dtype=float, copy=True)
        largest[~table["converged"].to_numpy(dtype=bool)] = np.nan
        largest = largest.reshape(len(angle), len(omega))  # (Theta, omega), omega fastest
        mesh = ax.pcolormesh(
            omega, angle, np.log10(largest), cmap="coolwarm", vmin=-0.5, vmax=0.5, shading="nearest"
        )
        if np.nanmin(largest) < 1 < np.nanmax(largest):
            ax.contour(omega, angle, largest, levels=[1.0], colors="k", linewidths=1.0)
        ax.set(
            xlabel="retraction rate omega (rad/s)",
            ylabel="impact angle Theta (deg)",
            title=f"{row.speed} m/s, K {row.stiffness / 1000:g} kN/m: {entry['stable']} stable "
            f"of {entry['limit_cycles']} gaits",
        )
        if boundaries is not None:
            _retraction_onset(ax, boundaries["retraction"], row.speed)
    fig.colorbar(mesh, ax=axes, label="log10 largest |non-trivial multiplier| (blue: stable)")
    fig.suptitle(f"Where limit cycles exist (coloured) and are stable (blue), {R_TEXT}")
    _save(fig, out, "fig_retraction_map")


def _running_curves(ax, boundaries: dict | None, radius: float, second: str) -> None:
    """The traced running stability boundaries of the panel (``radius``, ``second``) and the
    slowest stable run on them (a star)."""
    if boundaries is None:
        return
    scale = (1.0, 1000.0 if second == "stiffness" else 1.0)
    for panel in boundaries["running"]:
        if panel["radius"] != radius or panel["second"] != second:
            continue

        def draw(panel=panel):
            for curve in panel["curves"]:
                _plot_curve(ax, curve, scale)
            slowest = panel["slowest_stable"]
            ax.plot(
                slowest["speed"],
                slowest["value"] / scale[1],
                "*",
                color="tab:green",
                mec="k",
                ms=12,
                label=f"slowest stable run, traced: {slowest['speed']:.2f} m/s",
            )

        _kept_limits(ax, draw)


def gait_map_figure(study: dict, out: Path, boundaries: dict | None = None) -> None:
    """Walk / run / both over speed x impact angle and speed x stiffness, per radius; stable
    gaits marked (o: stable walk, x: stable run); the traced running stability boundaries of
    figures/boundaries.json (``boundaries``) over them."""
    from matplotlib.colors import ListedColormap

    panels = study["panels"]
    radii = sorted({p["radius"] for p in panels})
    fig, axes = plt.subplots(
        len(radii), 2, figsize=(12, 4.6 * len(radii)), constrained_layout=True, squeeze=False
    )
    colours = ListedColormap(["white", "tab:blue", "tab:orange", "tab:purple"])
    for panel in panels:
        ax = axes[radii.index(panel["radius"]), 0 if panel["panel"] == "angle" else 1]
        found, stable = panel["found"], panel["stable"]
        code = found["walk"] * 1 + found["run"] * 2
        other = panel["other"] / (1000 if panel["panel"] == "stiffness" else 1)
        speeds = panel["speeds"]
        ax.pcolormesh(speeds, other, code, cmap=colours, vmin=-0.5, vmax=3.5, shading="nearest")
        for kind, marker in (("walk", "o"), ("run", "x")):
            rows, cols = np.nonzero(stable[kind])
            ax.plot(speeds[cols], other[rows], "k" + marker, ms=3.5, label=f"stable {kind}")
        ax.axvline(study["human_transition_speed"], color="k", ls="--", lw=1)
        _running_curves(ax, boundaries, panel["radius"], panel["panel"])
        ax.set(
            xlabel="mean speed v (m/s)",
            ylabel="impact angle Theta (deg)"
            if panel["panel"] == "angle"
            else "limb stiffness K (kN/m)",
            title=f"R = {panel['radius']:g} m, "
            + (
                f"K = {GAIT_MAP_STIFFNESS / 1000:g} kN/m"
                if panel["panel"] == "angle"
                else f"Theta = {GAIT_MAP_ANGLE:g} deg"
            )
            + f": {panel['counts']['walk']} walks, {panel['counts']['run']} runs, "
            f"{panel['both']} both",
        )
    handles = [
        plt.Rectangle((0, 0), 1, 1, color=c) for c in ("tab:blue", "tab:orange", "tab:purple")
    ]
    lines = axes[0, 0].get_lines()
    traced = [line for line in lines if line.get_label().startswith(("traced", "slowest"))]
    axes[0, 0].legend(
        handles + lines[:2] + traced,
        ["walk only", "run only", "both", "stable walk", "stable run"]
        + [line.get_label() for line in traced],
        fontsize=7,
        loc="upper left",
    )
    for ax in axes.flat[1:]:
        stars = [line for line in ax.get_lines() if line.get_label().startswith("slowest")]
        if stars:
            ax.legend(stars, [line.get_label() for line in stars], fontsize=7, loc="upper left")
    fig.suptitle(
        "Walking and running limit cycles of the roller-foot spring-mass model "
        "(dashed: human walk-run transition, Froude 0.5)"
    )
    _save(fig, out, "fig_gait_map")


def running_stance_figure(study: dict, out: Path) -> None:
    """One stance of the preferred walk beside one of the example run: Fx, Fy over % stance."""
    fig, axes = plt.subplots(1, 2, figsize=(11, 4.2), constrained_layout=True)
    for gait in (study["walk"], study["run"]):
        p = gait.params
        label = (
            f"{gait.kind}: R {p.radius:g} m, K {p.stiffness / 1000:g} kN/m, Theta {p.angle:g} "
            f"deg, {gait.speed:.2f} m/s, duty factor {gait.duty_factor:.2f}"
        )
        _plot_stance(axes, gait, label)
    axes[0].set(xlabel="% stance", ylabel="Fx (BW)", title="fore-aft ground reaction")
    axes[1].set(xlabel="% stance", ylabel="Fy (BW)", title="vertical ground reaction")
    axes[1].legend(fontsize=8)
    fig.suptitle("A walking stance (double hump) and a running stance (single hump)")
    _save(fig, out, "fig_running_stance")
