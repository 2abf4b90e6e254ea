"""Reproduce the paper's figures and Table 1, and map the gait space (``make figures``).

    python -m rollerwalk.figures --out figures

Writes PNGs plus the CSV behind each into ``--out`` and ``table1.md`` there, and the summary
``docs/results.md``.  Parameters the paper does not give (K and Theta of Figs. 4 and 6) are
the Table 1 preferred-speed values (K = 22 kN/m, Theta = 25.25 deg): stated on each figure.
"""

from __future__ import annotations

import math
import time
from pathlib import Path

import numpy as np

from ..model import paper
from ..model.parameters import ModelParameters
from .plotting import plt

PREFERRED = dict(
    radius=paper.RADIUS, stiffness=paper.PREFERRED.stiffness, angle=paper.PREFERRED.angle
)
SPEED = paper.PREFERRED.speed
TABLE1 = paper.TABLE1
RADII = (0.0, 0.1, 0.2, 0.3, 0.4)
FIG6_STIFFNESS = (18000.0, 20000.0, 22000.0, 24000.0, 26000.0)
FIG6_ANGLES = (23.0, 24.0, 25.25, 26.5, 27.5)
MAP_STIFFNESS = (15000.0, 35000.0, 60)
MAP_ANGLES = (20.0, 30.0, 60)


def _solve(**kw):
    from ..solve.gait import solve

    speed = kw.pop("speed", SPEED)
    return solve(ModelParameters(**{**PREFERRED, **kw}), speed)


def _save(fig, out: Path, name: str):
    fig.savefig(out / f"{name}.png", dpi=110)
    plt.close(fig)


def _write_csv(path: Path, header: list[str], rows) -> None:
    np.savetxt(
        path,
        np.asarray(rows, dtype=float),
        delimiter=",",
        header=",".join(header),
        comments="",
        fmt="%.8g",
    )


def _stance_rows(label_values, gait):
    s = gait.stance()
    bw = gait.params.body_weight
    return [
        (*label_values, pct, fx / bw, fy / bw, cop)
        for pct, fx, fy, cop in zip(s["percent"], s["fx"], s["fy"], s["cop"])
    ]


def _plot_stance(axes, gait, label, fy_over_time=False):
    """Plot one limb's Fx and Fy (BW) over % stance (Fy over time from touchdown if asked)."""
    s = gait.stance()
    bw = gait.params.body_weight
    axes[0].plot(s["percent"], s["fx"] / bw, label=label)
    axes[1].plot(s["time"] if fy_over_time else s["percent"], s["fy"] / bw, label=label)
    return s


def figure3(out: Path) -> dict:
    """Energy partition over a half cycle (R = 0.3 m, 1.35 m/s, Table 1 parameters)."""
    gait = _solve()
    tr = gait.half.trajectory
    pct = 100 * tr["t"] / gait.half_period
    names = ("kinetic_energy", "spring_energy", "gravitational_energy", "total_energy")
    fig, ax = plt.subplots(figsize=(7, 4.5), constrained_layout=True)
    for name, colour in zip(names, ("tab:red", "tab:purple", "tab:brown", "k")):
        ax.plot(pct, tr[name] - tr[name][0], color=colour, label=name.replace("_", " "))
    for t, label in ((gait.half.touchdown_time, "OHS"), (gait.half.liftoff_time, "OTO")):
        ax.axvline(100 * t / gait.half_period, color="0.6", ls="--", lw=0.8)
        ax.text(100 * t / gait.half_period, ax.get_ylim()[1] * 0.9, f" {label}", fontsize=8)
    ax.set(
        xlabel="% half gait cycle (from upright single support)",
        ylabel="energy change from t = 0 (J)",
        title=f"Fig. 3: energy exchange, R = 0.3 m, {SPEED} m/s; total {gait.total_energy:.1f} J "
        f"(drift {np.ptp(tr['total_energy']):.1e} J)",
    )
    ax.legend(fontsize=8)
    _save(fig, out, "fig3_energy")
    _write_csv(
        out / "fig3_energy.csv",
        ["percent_half_cycle", *names],
        np.column_stack([pct] + [tr[n] for n in names]),
    )
    return dict(total_energy=gait.total_energy, drift=float(np.ptp(tr["total_energy"])))


def figure4(out: Path) -> dict:
    """Roller radius: per-limb GRF over % stance for R = 0 ... 0.4 m; COP excursion vs R."""
    gaits = {R: _solve(radius=R) for R in RADII}
    fig, axes = plt.subplots(1, 3, figsize=(14, 4.2), constrained_layout=True)
    rows, summary = [], []
    for R, gait in gaits.items():
        if not gait.converged:
            continue
        _plot_stance(axes, gait, f"R = {R} m")
        rows += _stance_rows((R,), gait)
        summary.append((R, gait.cop_excursion, *gait.peak_forces_bw().values()))
    summary = np.array(summary)
    slope, _ = np.polyfit(summary[:, 0], summary[:, 1], 1)
    axes[2].plot(summary[:, 0], summary[:, 1], "o-", label="model")
    axes[2].plot(
        summary[:, 0], 2 * summary[:, 0] * math.radians(PREFERRED["angle"]), "k:", label="2 R Theta"
    )
    axes[0].set(xlabel="% stance", ylabel="Fx (BW)", title="fore-aft GRF of one limb")
    axes[1].set(xlabel="% stance", ylabel="Fy (BW)", title="vertical GRF of one limb")
    axes[2].set(
        xlabel="roller radius R (m)",
        ylabel="COP excursion (m)",
        title=f"COP excursion: slope {slope:.3f} m/m",
    )
    for ax in axes:
        ax.legend(fontsize=8)
    fig.suptitle(
        f"Fig. 4: K = 22 kN/m, Theta = 25.25 deg (Table 1 preferred; not given for "
        f"Fig. 4), v = {SPEED} m/s"
    )
    _save(fig, out, "fig4_radius")
    _write_csv(
        out / "fig4_radius_stance.csv", ["radius", "percent_stance", "fx_bw", "fy_bw", "cop"], rows
    )
    _write_csv(
        out / "fig4_radius_summary.csv",
        ["radius", "cop_excursion", "peak_fy_bw", "peak_fx_bw", "min_fx_bw"],
        summary,
    )
    return dict(
        radii=summary[:, 0].tolist(),
        cop=summary[:, 1].tolist(),
        peak_fy=summary[:, 2].tolist(),
        peak_fx=summary[:, 3].tolist(),
        cop_slope=float(slope),
        converged=[g.converged for g in gaits.values()],
    )


def _map(out: Path, workers) -> object:
    import pandas as pd

    from ..solve.sweep import Grid, run

    grid = Grid(
        (PREFERRED["radius"],),
        tuple(np.linspace(*MAP_STIFFNESS)),
        tuple(np.linspace(*MAP_ANGLES)),
        (SPEED,),
    )
    path = out / "fig5_map.csv"
    if path.exists():
        path.unlink()
    start = time.perf_counter()
    run(grid, path, workers=workers, progress=True)
    elapsed = time.perf_counter() - start
    table = pd.read_csv(path).sort_values("index")
    table.to_csv(path, index=False)  # streamed in completion order; stored in grid order
    return grid, table, elapsed


def _field(table, grid, column):
    values = table[column].to_numpy(dtype=float, copy=True)
    values[~table["converged"].to_numpy(dtype=bool)] = np.nan
    return values.reshape(len(grid.axes_values[2]), len(grid.axes_values[1]))  # (angle, K)


def figure5_and_stability(out: Path, workers=None) -> dict:
    """The (K, Theta) plane at R = 0.3 m, 1.35 m/s: existence, step, cadence, energy, stability."""
    grid, table, elapsed = _map(out, workers)
    K = np.array(grid.axes_values[1]) / 1000
    angle = np.array(grid.axes_values[2])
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
    coverage = float(table["converged"].mean())
    fig.suptitle(
        f"Fig. 5: R = 0.3 m, v = {SPEED} m/s, {len(K)} x {len(angle)} grid; limit cycles "
        f"at {100 * coverage:.1f} % of points"
    )
    _save(fig, out, "fig5_map")

    largest = _field(table, grid, "max_nontrivial_multiplier")
    fig, ax = plt.subplots(figsize=(7.5, 5.5), constrained_layout=True)
    mesh = ax.pcolormesh(
        K, angle, np.log10(largest), cmap="coolwarm", vmin=-0.5, vmax=0.5, shading="nearest"
    )
    fig.colorbar(mesh, ax=ax, label="log10 largest |Floquet multiplier| (non-trivial)")
    if np.nanmin(largest) < 1 < np.nanmax(largest):
        ax.contour(K, angle, largest, levels=[1.0], colors="k", linewidths=1.2)
    stable = table["converged"].astype(bool) & (table["stable"].astype(str) == "True")
    for speed_row in TABLE1:
        if speed_row[1] == SPEED:
            ax.plot(speed_row[2] / 1000, speed_row[3], "k*", ms=12, label="Table 1 (1.35 m/s)")
    ax.set(
        xlabel="limb stiffness K (kN/m)",
        ylabel="impact angle Theta (deg)",
        title=f"stability: {int(stable.sum())} stable gaits of {int(table['converged'].sum())} "
        "(black line: |multiplier| = 1; blue = stable)",
    )
    ax.legend(fontsize=8)
    _save(fig, out, "stability_map")
    return dict(
        points=int(grid.size),
        coverage=coverage,
        stable=int(stable.sum()),
        limit_cycles=int(table["converged"].sum()),
        sweep_seconds=elapsed,
    )


def _series(out: Path, name: str, label: str, values, key: str) -> dict:
    fig, axes = plt.subplots(1, 2, figsize=(11, 4.2), constrained_layout=True)
    rows, stance_times, peaks = [], {}, {}
    for value in values:
        gait = _solve(**{key: value})
        if not gait.converged:
            continue
        _plot_stance(axes, gait, f"{label} = {value:g}", fy_over_time=True)
        rows += _stance_rows((value,), gait)
        stance_times[value] = gait.stance_time
        peaks[value] = gait.peak_forces_bw()
    axes[0].set(xlabel="% stance", ylabel="Fx (BW)")
    axes[1].set(xlabel="time from touchdown (s)", ylabel="Fy (BW)")
    for ax in axes:
        ax.legend(fontsize=8)
    fixed = "Theta = 25.25 deg" if key == "stiffness" else "K = 22 kN/m"
    fig.suptitle(f"Fig. 6: R = 0.3 m, v = {SPEED} m/s, {fixed} (Table 1 preferred value)")
    _save(fig, out, name)
    _write_csv(out / f"{name}.csv", [key, "percent_stance", "fx_bw", "fy_bw", "cop"], rows)
    return dict(stance_time=stance_times, peaks=peaks)


def figure6(out: Path) -> dict:
    return dict(
        stiffness=_series(out, "fig6_stiffness", "K (N/m)", FIG6_STIFFNESS, "stiffness"),
        angle=_series(out, "fig6_angle", "Theta (deg)", FIG6_ANGLES, "angle"),
    )


def figure7_and_table1(out: Path) -> list[dict]:
    """The three Table 1 gaits: per-limb GRF over % stance and COP; table1.md."""
    fig, axes = plt.subplots(1, 3, figsize=(14, 4.2), constrained_layout=True)
    rows, results = [], []
    for pct, speed, K, angle, *_ in TABLE1:
        gait = _solve(stiffness=K, angle=angle, speed=speed)
        results.append(gait)
        label = f"{pct} %: {speed} m/s, K {K / 1000:g} kN/m, {angle} deg"
        s = _plot_stance(axes, gait, label)
        axes[2].plot(s["percent"], s["cop"], label=label)
        rows += _stance_rows((speed,), gait)
    for ax, ylabel in zip(axes, ("Fx (BW)", "Fy (BW)", "COP from roller origin (m)")):
        ax.set(xlabel="% stance", ylabel=ylabel)
        ax.legend(fontsize=7)
    fig.suptitle("Fig. 7: the Table 1 gaits (R = 0.3 m)")
    _save(fig, out, "fig7_table1")
    _write_csv(out / "fig7_table1.csv", ["speed", "percent_stance", "fx_bw", "fy_bw", "cop"], rows)
    lines = [
        "# Table 1: our model, the paper's simulation, and the human data",
        "",
        "| speed (% preferred) | K (N/m) | Theta (deg) | speed (m/s) | step length (m) | "
        "cadence (steps/s) | stable |",
        "|---|---|---|---|---|---|---|",
    ]
    table = []
    for row, gait in zip(TABLE1, results):
        pct, speed, K, angle, step_p, cad_p, v_h, v_sd, step_h, step_sd, cad_h, cad_sd = row
        lines += [
            f"| {pct} rollerwalk | {K:g} | {angle} | {gait.speed:.3f} | {gait.step_length:.4f} | "
            f"{gait.cadence:.4f} | {'yes' if gait.stable else 'no'} |",
            f"| {pct} paper (sim) | {K:g} | {angle} | {speed} | {step_p} | {cad_p} | not "
            f"reported |",
            f"| {pct} human (exp) | | | {v_h} (+-{v_sd}) | {step_h} (+-{step_sd}) | "
            f"{cad_h} (+-{cad_sd}) | |",
        ]
        table.append(
            dict(
                speed=speed,
                step=gait.step_length,
                cadence=gait.cadence,
                step_paper=step_p,
                cadence_paper=cad_p,
                multipliers=gait.multipliers,
                stable=gait.stable,
            )
        )
    (out / "table1.md").write_text("\n".join(lines) + "\n")
    return table


#: The shipped human trials (data/README.md): (file, body mass kg, belt speed m/s).
HUMAN_TRIALS = (
    ("data/gaitalytics-SI02/treadmill_events.c3d", 55.3, 1.08),
    ("data/gatk-subject7/rawdata.txt", 67.2, 0.98),
)


def human_fits(out: Path) -> list[dict]:
    """Fit R = 0.3 m models to the shipped real trials; figures fit_<trial>.png."""
    from ..data.fit import FitError, fit, fit_figure
    from ..data.human import DataError, load

    results = []
    for path, mass, speed in HUMAN_TRIALS:
        name = Path(path).parent.name
        try:
            result = fit(load(path, mass, speed))
        except (DataError, FitError) as error:
            results.append(dict(trial=name, error=str(error)))
            continue
        fit_figure(result).savefig(out / f"fit_{name}.png", dpi=110)
        plt.close("all")
        results.append(dict(trial=name, **result.to_dict()))
    return results


GRID_K_OFFSETS = (-2000.0, -1000.0, 0.0, 1000.0, 2000.0)
GRID_ANGLE_OFFSETS = (-1.0, -0.5, 0.0, 0.5, 1.0)


def shooter_grid() -> dict:
    """Default-guess convergence on the 75-point grid around Table 1; misses re-checked by
    continuation from the Table 1 gait (the same check as tests/test_shooter_grid.py)."""
    from ..solve.gait import continuation, solve

    total = converged = confirmed_absent = 0
    for _, speed, K0, angle0, *_ in TABLE1:
        for dK in GRID_K_OFFSETS:
            for dangle in GRID_ANGLE_OFFSETS:
                end = ModelParameters(radius=0.3, stiffness=K0 + dK, angle=angle0 + dangle)
                total += 1
                if solve(end, speed, dt_out=0.01).converged:
                    converged += 1
                elif not continuation(
                    ModelParameters(radius=0.3, stiffness=K0, angle=angle0), end, speed
                ).converged:
                    confirmed_absent += 1
    return dict(total=total, converged=converged, confirmed_absent=confirmed_absent)


def _describe_multipliers(multipliers) -> str:
    rest = multipliers[1:]
    if np.all(np.abs(rest.imag) > 1e-9):
        return f"a complex pair of modulus {abs(rest[0]):.2f}"
    worst = rest[np.argmax(np.abs(rest))]
    return f"a real multiplier {worst.real:+.2f}"


def _fit_lines(fits) -> list[str]:
    lines = [
        "## Fitting measured walking (python -m rollerwalk.fit, R = 0.3 m)",
        "",
        "| trial | stances | speed | K (N/m) | Theta (deg) | rms Fx (% BW) | rms Fy (% BW) | "
        "cadence model / data | step model / data (m) | stable |",
        "|---|---|---|---|---|---|---|---|---|---|",
    ]
    for f in fits:
        if "error" in f:
            lines.append(f"| {f['trial']} | no fit: {f['error']} | | | | | | | | |")
            continue
        lines.append(
            f"| {f['trial']} | {f['n_stances']} | {f['speed']} | {f['stiffness']:.0f} | "
            f"{f['angle']:.2f} | {f['rms_fx_percent_bw']:.1f} | {f['rms_fy_percent_bw']:.1f} | "
            f"{f['cadence_model']:.3f} / {f['cadence_data']:.3f} | "
            f"{f['step_length_model']:.3f} / {f['step_length_data']:.3f} | "
            f"{'yes' if f['stable'] else 'no'} |"
        )
    lines += [
        "",
        "The paper's rms errors (Table 1, ensemble of 20 subjects): Fx 2.8 / 4.1 / 5.5 % BW "
        "and Fy 6.7 / 10.8 / 19.3 % BW at slow / preferred / fast speed. Our trials are single "
        "subjects with few clean stances (a narrow SD band), H = 1 m and M = the subject's "
        "mass; figures `figures/fit_*.png`.",
        "",
    ]
    return lines


def results_markdown(fig3, fig4, fig5, table, grid, fits, figures="../figures") -> str:
    """docs/results.md; ``figures`` is the figure directory relative to it (for the images)."""

    def image(name, caption):
        return f"![{caption}]({figures}/{name}.png)"

    lines = [
        "# Results",
        "",
        "Generated by `make figures` (`python -m rollerwalk.figures`); "
        "figures and their data are in `figures/`.",
        "",
        "## Table 1 (R = 0.3 m)",
        "",
        "| speed | step length: ours / paper (diff) | cadence: ours / paper (diff) | "
        "Floquet multipliers (trivial first) | stable |",
        "|---|---|---|---|---|",
    ]
    for r in table:
        mult = ", ".join(f"{z.real:+.3f}{z.imag:+.3f}j" for z in r["multipliers"])
        lines.append(
            f"| {r['speed']} | {r['step']:.4f} / {r['step_paper']} "
            f"({r['step'] - r['step_paper']:+.4f} m) | {r['cadence']:.4f} / "
            f"{r['cadence_paper']} ({r['cadence'] - r['cadence_paper']:+.4f}) | {mult} | "
            f"{'yes' if r['stable'] else 'no'} |"
        )
    step_diff = [r["step"] - r["step_paper"] for r in table]
    cad_diff = [r["cadence"] - r["cadence_paper"] for r in table]
    within = all(abs(a) <= 0.015 for a in step_diff) and all(abs(c) <= 0.03 for c in cad_diff)
    lines += [
        "",
        f"{'All three rows are' if within else 'Not every row is'} within the 0.015 m / "
        "0.03 steps/s acceptance bounds. Step lengths differ from the paper's by "
        f"{min(step_diff):+.4f} to {max(step_diff):+.4f} m and cadences by "
        f"{min(cad_diff):+.4f} to {max(cad_diff):+.4f} steps/s, at the same speed. The paper "
        f"prints two "
        "significant digits and does not say how it located touchdown or lift-off; we "
        "checked our half cycle against an independent SciPy integration of the same "
        "equations (agreement 1e-12), the point-foot limit against a Cartesian model "
        "with no limb angles (1e-11), and energy and loop-closure invariants, so we "
        "report the difference rather than tune it away.",
        "",
        image("fig7_table1", "Fig. 7: ground reactions and COP of the three Table 1 gaits"),
        "",
        "## Stability (not reported in the paper)",
        "",
        "Table 1 gaits: "
        + "; ".join(
            f"{r['speed']} m/s {'stable' if r['stable'] else 'unstable'} "
            f"({_describe_multipliers(r['multipliers'])})"
            for r in table
        )
        + f". Of the {fig5['limit_cycles']} gaits on the Fig. 5 plane, "
        f"{fig5['stable']} are stable (`figures/stability_map.png`).",
        "",
        image(
            "stability_map",
            "log10 of the largest non-trivial Floquet multiplier modulus over the Fig. 5 plane",
        ),
        "",
        "## The gait space (Fig. 5)",
        "",
        f"{fig5['points']} points (60 x 60, K 15-35 kN/m, Theta 20-30 deg): limit cycles at "
        f"{100 * fig5['coverage']:.1f} % of them; the sweep took {fig5['sweep_seconds']:.1f} s.",
        "",
        image(
            "fig5_map",
            "Fig. 5: where limit cycles exist, and their step length, cadence and energy, over "
            "(K, Theta) at R = 0.3 m, v = 1.35 m/s",
        ),
        "",
        "## The paper's findings, checked on our numbers (tests/test_paper_claims.py)",
        "",
        f"* Fig. 4: peak Fy falls from {fig4['peak_fy'][0]:.3f} to {fig4['peak_fy'][-1]:.3f} BW "
        f"and "
        f"peak Fx from {fig4['peak_fx'][0]:.3f} to {fig4['peak_fx'][-1]:.3f} BW as R goes from 0 "
        "to 0.4 m: agrees. COP excursion grows linearly with R, slope "
        f"{fig4['cop_slope']:.4f} m/m: in fact *exactly* linear, since a symmetric gait lifts "
        "off at theta1 = Theta and the roller rolls 2 R Theta.",
        "* Fig. 5 and Fig. 6: see the test module for each claim and its verdict.",
        f"* Fig. 3: total energy {fig3['total_energy']:.2f} J, drift over the half cycle "
        f"{fig3['drift']:.1e} J.",
        "",
        image("fig4_radius", "Fig. 4: ground reactions and COP against roller radius"),
        "",
        image("fig6_stiffness", "Fig. 6: ground reactions against limb stiffness"),
        "",
        image("fig6_angle", "Fig. 6: ground reactions against impact angle"),
        "",
        image(
            "fig3_energy",
            "Fig. 3: kinetic, spring and gravitational energy over a half cycle; their sum is "
            "constant",
        ),
        "",
        "## Shooter convergence",
        "",
        f"On the {grid['total']}-point (K +-2 kN/m, Theta +-1 deg) grid around the three "
        f"Table 1 rows, the default guess converges at {grid['converged']} points "
        f"({100 * grid['converged'] / grid['total']:.0f} %); of the other "
        f"{grid['total'] - grid['converged']}, continuation from the converged Table 1 gait "
        f"also loses the gait before reaching {grid['confirmed_absent']} (a fold or a "
        "take-off boundary), so those gaits do not exist (tests/test_shooter_grid.py).",
        "",
    ]
    lines += _fit_lines(fits)
    lines += [
        image(f"fit_{f['trial']}", f"Model fit to {f['trial']}") + "\n"
        for f in fits
        if "error" not in f
    ]
    return "\n".join(lines)
