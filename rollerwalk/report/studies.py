"""The studies behind ``make figures``: what is solved for each figure, and the data it yields.

Each study returns plain data (gaits, rows, summaries) and writes the CSV behind its figure;
:mod:`rollerwalk.report.render` draws it and :mod:`rollerwalk.report.results_doc` describes it.
Parameters the paper does not give (K and Theta of Figs. 4 and 6) are the Table 1
preferred-speed values (K = 22 kN/m, Theta = 25.25 deg), stated on each figure.
"""

from __future__ import annotations

import math
import time
from pathlib import Path

import numpy as np

from ..data.fit import FitError, fit
from ..data.inputs import DataError
from ..data.loader import load
from ..data.shipped import TRIALS, ShippedTrial
from ..data.subject import sized
from ..model import paper
from ..model.parameters import ModelParameters
from ..solve.periodic import continuation, solve
from ..solve.sweep import Grid, run

PREFERRED = paper.PREFERRED_PARAMETERS
SPEED = paper.PREFERRED_SPEED
TABLE1 = paper.TABLE1
#: Fig. 4: roller radii (m).
RADII = (0.0, 0.1, 0.2, 0.3, 0.4)
#: Fig. 6: stiffness (N/m) and impact-angle (deg) series.
FIG6_STIFFNESS = (18000.0, 20000.0, 22000.0, 24000.0, 26000.0)
FIG6_ANGLES = (23.0, 24.0, 25.25, 26.5, 27.5)
#: Fig. 5 plane: (start, stop, count) of K (N/m) and Theta (deg).
MAP_STIFFNESS = (15000.0, 35000.0, 60)
MAP_ANGLES = (20.0, 30.0, 60)
#: Shooter-convergence grid around each Table 1 row: K (N/m) and Theta (deg) offsets.
GRID_K_OFFSETS = (-2000.0, -1000.0, 0.0, 1000.0, 2000.0)
GRID_ANGLE_OFFSETS = (-1.0, -0.5, 0.0, 0.5, 1.0)
STANCE_COLUMNS = ["percent_stance", "fx_bw", "fy_bw", "cop"]


def solve_preferred(**changes):
    """The Table 1 preferred gait with ``changes`` (any ModelParameters field, or speed)."""
    speed = changes.pop("speed", SPEED)
    return solve(ModelParameters(**{**PREFERRED, **changes}), speed)


def write_csv(path: Path, header: list[str], rows) -> None:
    np.savetxt(
        path,
        np.asarray(rows, dtype=float),
        delimiter=",",
        header=",".join(header),
        comments="",
        fmt="%.8g",
    )


def stance_rows(label_values, gait) -> list[tuple]:
    """(labels..., % stance, Fx BW, Fy BW, COP m) per sample of one stance."""
    s = gait.stance()
    bw = gait.params.body_weight
    return [
        (*label_values, pct, fx / bw, fy / bw, cop)
        for pct, fx, fy, cop in zip(s["percent"], s["fx"], s["fy"], s["cop"])
    ]


def energy_study(out: Path) -> dict:
    """Fig. 3: the energy partition over a half cycle of the preferred gait."""
    gait = solve_preferred()
    tr = gait.half.trajectory
    pct = 100 * tr["t"] / gait.half_period
    names = ("kinetic_energy", "spring_energy", "gravitational_energy", "total_energy")
    write_csv(
        out / "fig3_energy.csv",
        ["percent_half_cycle", *names],
        np.column_stack([pct] + [tr[n] for n in names]),
    )
    return dict(
        gait=gait,
        percent=pct,
        names=names,
        total_energy=gait.total_energy,
        drift=float(np.ptp(tr["total_energy"])),
    )


def radius_study(out: Path) -> dict:
    """Fig. 4: per-limb GRF over % stance for R = 0 ... 0.4 m; COP excursion against R."""
    gaits = {R: solve_preferred(radius=R) for R in RADII}
    rows, summary = [], []
    for R, gait in gaits.items():
        if not gait.converged:
            continue
        rows += stance_rows((R,), gait)
        summary.append((R, gait.cop_excursion, *gait.peak_forces_bw().values()))
    summary = np.array(summary)
    slope, _ = np.polyfit(summary[:, 0], summary[:, 1], 1)
    write_csv(out / "fig4_radius_stance.csv", ["radius", *STANCE_COLUMNS], rows)
    write_csv(
        out / "fig4_radius_summary.csv",
        ["radius", "cop_excursion", "peak_fy_bw", "peak_fx_bw", "min_fx_bw"],
        summary,
    )
    return dict(
        gaits=gaits,
        summary=summary,
        radii=summary[:, 0].tolist(),
        cop=summary[:, 1].tolist(),
        peak_fy=summary[:, 2].tolist(),
        peak_fx=summary[:, 3].tolist(),
        cop_slope=float(slope),
        converged=[g.converged for g in gaits.values()],
    )


def map_study(out: Path, workers=None) -> dict:
    """Fig. 5 and the stability map: a sweep of the (K, Theta) plane at R = 0.3 m, 1.35 m/s,
    stored in grid order as fig5_map.csv."""

    grid = Grid(
        (PREFERRED["radius"],),
        tuple(np.linspace(*MAP_STIFFNESS)),
        tuple(np.linspace(*MAP_ANGLES)),
        (SPEED,),
    )
    start = time.perf_counter()
    table = sweep_table(out / "fig5_map.csv", grid, workers, progress=True)
    elapsed = time.perf_counter() - start
    stable = table["converged"].astype(bool) & (table["stable"].astype(str) == "True")
    return dict(
        grid=grid,
        table=table,
        points=int(grid.size),
        coverage=float(table["converged"].mean()),
        stable=int(stable.sum()),
        limit_cycles=int(table["converged"].sum()),
        sweep_seconds=elapsed,
    )


def series_study(out: Path, name: str, key: str, values) -> dict:
    """Fig. 6: one limb's GRF for a series of one parameter (``key``) at the preferred gait."""
    gaits, rows = {}, []
    for value in values:
        gait = solve_preferred(**{key: value})
        if not gait.converged:
            continue
        gaits[value] = gait
        rows += stance_rows((value,), gait)
    write_csv(out / f"{name}.csv", [key, *STANCE_COLUMNS], rows)
    return dict(
        name=name,
        key=key,
        gaits=gaits,
        stance_time={v: g.stance_time for v, g in gaits.items()},
        peaks={v: g.peak_forces_bw() for v, g in gaits.items()},
    )


def table1_study(out: Path) -> dict:
    """Fig. 7 and Table 1: the three Table 1 gaits."""
    gaits = [
        solve_preferred(stiffness=row.stiffness, angle=row.angle, speed=row.speed) for row in TABLE1
    ]
    rows = []
    for row, gait in zip(TABLE1, gaits):
        rows += stance_rows((row.speed,), gait)
    write_csv(out / "fig7_table1.csv", ["speed", *STANCE_COLUMNS], rows)
    table = [
        dict(
            speed=row.speed,
            step=gait.step_length,
            cadence=gait.cadence,
            step_paper=row.step_length,
            cadence_paper=row.cadence,
            multipliers=gait.multipliers,
            stable=gait.stable,
        )
        for row, gait in zip(TABLE1, gaits)
    ]
    return dict(gaits=gaits, table=table)


def shipped_trial(trial: ShippedTrial):
    """A shipped trial's data (its path from the working folder, the repository's root) and
    the H it is fitted at, as ``rollerwalk fit`` does: the leg length the file states, else
    1 m (data/subject.py)."""
    return sized(load(trial.path, trial.mass, trial.speed), None, ModelParameters().radius, False)


def human_fit_study() -> list[dict]:
    """Fits of R = 0.3 m models to the shipped real trials (each a dict; ``result`` is the
    FitResult to draw, absent when the fit failed and ``error`` says why)."""
    results = []
    for trial in TRIALS:
        name = trial.label
        try:
            data, height = shipped_trial(trial)
            result = fit(data, height=height)
        except (DataError, FitError) as error:
            results.append(dict(trial=name, error=str(error)))
            continue
        results.append(dict(trial=name, result=result, **result.to_dict()))
    return results


def shooter_grid() -> dict:
    """Default-guess convergence on the 75-point grid around Table 1; misses re-checked by
    continuation from the Table 1 gait (the same check as tests/test_shooter_grid.py)."""
    total = converged = confirmed_absent = 0
    for row in TABLE1:
        for dK in GRID_K_OFFSETS:
            for dangle in GRID_ANGLE_OFFSETS:
                end = ModelParameters(
                    radius=0.3, stiffness=row.stiffness + dK, angle=row.angle + dangle
                )
                total += 1
                if solve(end, row.speed, dt_out=0.01).converged:
                    converged += 1
                elif not continuation(
                    ModelParameters(radius=0.3, stiffness=row.stiffness, angle=row.angle),
                    end,
                    row.speed,
                ).converged:
                    confirmed_absent += 1
    return dict(total=total, converged=converged, confirmed_absent=confirmed_absent)


#: Retraction family: omega values per Table 1 row, from 0 up to where Theta reaches 90 deg.
FAMILY_POINTS = 60
#: (Theta, omega) stability maps at each Table 1 row's R, K and speed: axes (start, stop, count).
RETRACTION_MAP_ANGLES = (15.0, 60.0, 46)
RETRACTION_MAP_RATES = (0.0, 6.0, 31)


def retraction_family_study(out: Path) -> dict:
    """For each Table 1 row, the retracting gaits that keep the fixed-leg gait's orbit:
    Theta = Theta_td + omega t_td (Theta_td, t_td of the fixed-angle gait), omega from 0 until
    Theta reaches 90 deg, with their non-trivial multipliers (fig_retraction_family.csv)."""
    rows, families = [], []
    for row in TABLE1:
        fixed = solve_preferred(stiffness=row.stiffness, angle=row.angle, speed=row.speed)
        t_td = fixed.half.touchdown_time
        omega_max = math.radians(90.0 - row.angle) / t_td
        family = dict(row=row, fixed=fixed, omega=[], angle=[], modulus=[], stable=[], orbit=[])
        for omega in np.linspace(0.0, omega_max, FAMILY_POINTS, endpoint=False):
            angle = row.angle + math.degrees(omega * t_td)
            gait = solve(
                ModelParameters(
                    **{
                        **PREFERRED,
                        "stiffness": row.stiffness,
                        "angle": angle,
                        "retraction": float(omega),
                    }
                ),
                row.speed,
                guess=(fixed.initial_L, fixed.initial_theta_dot),
                dt_out=0,
            )
            if not gait.converged:
                continue
            modulus = gait.largest_multiplier
            orbit = abs(gait.initial_L - fixed.initial_L) + abs(
                gait.initial_theta_dot - fixed.initial_theta_dot
            )
            for key, value in (
                ("omega", float(omega)),
                ("angle", angle),
                ("modulus", modulus),
                ("stable", bool(gait.stable)),
                ("orbit", orbit),
            ):
                family[key].append(value)
            rows.append((row.speed, omega, angle, modulus, float(gait.stable), orbit))
        families.append(family)
    write_csv(
        out / "fig_retraction_family.csv",
        ["speed", "retraction", "angle", "max_nontrivial_modulus", "stable", "orbit_difference"],
        rows,
    )
    return dict(families=families)


def retraction_map_study(out: Path, workers=None) -> dict:
    """For each Table 1 row: a sweep of (Theta, omega) at the row's R, K and speed
    (fig_retraction_map_<speed>.csv): where limit cycles exist and where they are stable."""

    maps = []
    for row in TABLE1:
        grid = Grid(
            (PREFERRED["radius"],),
            (row.stiffness,),
            tuple(np.linspace(*RETRACTION_MAP_ANGLES)),
            (row.speed,),
            retraction=tuple(np.linspace(*RETRACTION_MAP_RATES)),
        )
        table = sweep_table(out / f"fig_retraction_map_{row.speed}.csv", grid, workers)
        stable = table["converged"].astype(bool) & (table["stable"].astype(str) == "True")
        maps.append(
            dict(
                row=row,
                grid=grid,
                table=table,
                limit_cycles=int(table["converged"].sum()),
                stable=int(stable.sum()),
                points=grid.size,
            )
        )
    return dict(maps=maps)


def retraction_fit_study() -> list[dict]:
    """The shipped trials refitted with the retraction rate free (--fit-retraction)."""
    results = []
    for trial in TRIALS:
        name = trial.label
        try:
            data, height = shipped_trial(trial)
            result = fit(data, height=height, fit_retraction=True)
        except (DataError, FitError) as error:
            results.append(dict(trial=name, error=str(error)))
            continue
        results.append(dict(trial=name, **result.to_dict()))
    return results


#: The walk/run map: speeds (m/s), impact angles (deg) at GAIT_MAP_STIFFNESS, and
#: stiffnesses (N/m) at GAIT_MAP_ANGLE, each (start, stop, count), for each radius (m).
GAIT_MAP_SPEEDS = (0.5, 5.0, 19)
GAIT_MAP_ANGLES = (10.0, 34.0, 25)
GAIT_MAP_STIFFNESSES = (10000.0, 40000.0, 16)
GAIT_MAP_STIFFNESS = 20000.0
GAIT_MAP_ANGLE = 22.0
GAIT_MAP_RADII = (0.0, 0.3)
#: The human walk-run transition: Froude number v^2 / (g l) ~ 0.5 (Alexander 1989, Physiol
#: Rev 69:1199), 2.2 m/s for a 1 m leg; measured ~1.9-2.0 m/s (Thorstensson & Roberthson
#: 1987, Acta Physiol Scand 131:211).
HUMAN_TRANSITION_FROUDE = 0.5
#: Walks with a duty factor below this are human-like (humans walk at ~0.6; the model's
#: shuffle band of tiny fast steps is above 0.85, docs/results.md).
HUMAN_DUTY_FACTOR = 0.75
#: The running gait of the README and of the running-stance figure.
RUN_EXAMPLE = dict(radius=0.0, stiffness=20000.0, angle=22.0, speed=5.0)


def sweep_table(path: Path, grid, workers, progress=False):
    """A fresh sweep of ``grid`` into ``path``, stored in grid order (a sweep streams rows in
    completion order), as a DataFrame."""
    import pandas as pd

    if path.exists():
        path.unlink()
    run(grid, path, workers=workers, progress=progress)
    table = pd.read_csv(path).sort_values("index")
    table.to_csv(path, index=False)
    return table


def gait_map_study(out: Path, workers=None) -> dict:
    """Where walking and running limit cycles exist, both at once, and are stable, over speed
    x impact angle (K = GAIT_MAP_STIFFNESS) and speed x stiffness (Theta = GAIT_MAP_ANGLE) at
    each radius: one sweep per gait kind (fig_gait_map_<panel>_R<r>_<kind>.csv)."""
    speeds = tuple(np.linspace(*GAIT_MAP_SPEEDS))
    panels = []
    for radius in GAIT_MAP_RADII:
        for panel, stiffness, angle in (
            ("angle", (GAIT_MAP_STIFFNESS,), tuple(np.linspace(*GAIT_MAP_ANGLES))),
            ("stiffness", tuple(np.linspace(*GAIT_MAP_STIFFNESSES)), (GAIT_MAP_ANGLE,)),
        ):
            tables = {}
            for kind in ("walk", "run"):
                grid = Grid((radius,), stiffness, angle, speeds, gait=kind)
                name = f"fig_gait_map_{panel}_R{radius:g}_{kind}.csv"
                tables[kind] = sweep_table(out / name, grid, workers)
            panels.append(_gait_panel(radius, panel, grid, tables))
    froude_speed = math.sqrt(HUMAN_TRANSITION_FROUDE * ModelParameters().gravity * 1.0)
    return dict(
        panels=panels,
        human_transition_speed=froude_speed,
        stance=running_stance_study(out),
    )


def running_stance_study(out: Path) -> dict:
    """The Table 1 preferred walk and RUN_EXAMPLE's run, one stance each
    (fig_running_stance.csv)."""
    walk = solve_preferred()
    example = {k: v for k, v in RUN_EXAMPLE.items() if k != "speed"}
    run = solve(ModelParameters(**example), RUN_EXAMPLE["speed"], gait="run")
    if not run.converged:
        raise RuntimeError(f"the example run has no limit cycle: {run.failure_message}")
    rows = stance_rows((0, walk.speed), walk) + stance_rows((1, run.speed), run)
    write_csv(out / "fig_running_stance.csv", ["run", "speed", *STANCE_COLUMNS], rows)
    return dict(walk=walk, run=run)


def _gait_panel(radius, panel, grid, tables) -> dict:
    """Existence and stability of each kind on one plane, shaped (other axis, speed)."""
    import pandas as pd

    other, fixed = ("stiffness", "angle") if panel == "stiffness" else ("angle", "stiffness")
    speeds = np.array(grid.values("speed"))
    shape = (len(grid.values(other)), speeds.size)
    found = {}
    stable = {}
    for kind, table in tables.items():
        found[kind] = table["converged"].to_numpy(dtype=bool).reshape(shape)
        stable[kind] = (table["stable"].astype(str) == "True").to_numpy().reshape(shape)
    table = tables["walk"]
    human_like = found["walk"] & (
        pd.to_numeric(table["duty_factor"], errors="coerce").to_numpy() < HUMAN_DUTY_FACTOR
    ).reshape(shape)
    human_walk_speeds = speeds[human_like.any(axis=0)]
    walk_speeds = speeds[found["walk"].any(axis=0)]
    run_speeds = speeds[found["run"].any(axis=0)]
    stable_run_speeds = speeds[stable["run"].any(axis=0)]
    return dict(
        radius=radius,
        panel=panel,
        other=np.array(grid.values(other)),
        speeds=speeds,
        found=found,
        stable=stable,
        both=int((found["walk"] & found["run"]).sum()),
        counts={k: int(v.sum()) for k, v in found.items()},
        stable_counts={k: int(v.sum()) for k, v in stable.items()},
        fixed=float(grid.values(fixed)[0]),
        fastest_walk=float(walk_speeds.max()) if walk_speeds.size else math.nan,
        fastest_human_walk=float(human_walk_speeds.max()) if human_walk_speeds.size else math.nan,
        slowest_run=float(run_speeds.min()) if run_speeds.size else math.nan,
        slowest_stable_run=float(stable_run_speeds.min()) if stable_run_speeds.size else math.nan,
    )
