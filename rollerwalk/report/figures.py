"""Reproduce the paper's figures and Table 1, and map the gait space (``make figures``).

    python -m rollerwalk.figures --out figures --results docs/results.md

Each study (:mod:`~rollerwalk.report.studies`) computes its data and writes the CSV behind its
figure into ``out``; :mod:`~rollerwalk.report.render` draws the PNGs;
:mod:`~rollerwalk.report.results_doc` writes ``table1.md`` there and the summary
``docs/results.md``.
"""

from __future__ import annotations

import os
from pathlib import Path

from . import actuated, boundary_study, render, studies, table1_residual, table1_residual_doc
from .results_doc import results_markdown, table1_markdown


def make_figures(
    out: Path, results: Path, workers: int | None = None, boundaries: Path | None = None
) -> None:
    """Every study, its figure and data in ``out``; the summary at ``results``; the traced
    boundaries of ``boundaries`` (figures/boundaries.json, ``make boundaries``) drawn over the
    grids and stated in the summary."""
    out.mkdir(parents=True, exist_ok=True)
    traced = None if boundaries is None else boundary_study.load(boundaries)
    energy = studies.energy_study(out)
    render.energy_figure(energy, out)
    radius = studies.radius_study(out)
    render.radius_figure(radius, out)
    plane = studies.map_study(out, workers)
    render.map_figures(plane, out, traced)
    for name, label, key, values in (
        ("fig6_stiffness", "K (N/m)", "stiffness", studies.FIG6_STIFFNESS),
        ("fig6_angle", "Theta (deg)", "angle", studies.FIG6_ANGLES),
    ):
        render.series_figure(studies.series_study(out, name, key, values), label, out)
    table1 = studies.table1_study(out)
    render.table1_figure(table1, out)
    (out / "table1.md").write_text(table1_markdown(table1["gaits"]))
    residual = table1_residual.residual_study()
    table1_residual.write_json(residual, out / f"{table1_residual_doc.NAME}.json")
    table1_residual_doc.figure(residual, out)
    table1_residual_doc.force_figure(residual, out)
    family = studies.retraction_family_study(out)
    render.retraction_family_figure(family, out, traced)
    maps = studies.retraction_map_study(out, workers)
    render.retraction_map_figure(maps, out, traced)
    running = studies.gait_map_study(out, workers)
    render.gait_map_figure(running, out, traced)
    render.running_stance_figure(running["stance"], out)
    grid = studies.shooter_grid()
    fits = studies.human_fit_study()
    render.fit_figures(fits, out)
    retraction = dict(
        families=family["families"], maps=maps["maps"], fits=studies.retraction_fit_study()
    )
    actuation = actuated.actuation_study(out)
    actuated.actuation_figure(actuation, out)
    results.parent.mkdir(parents=True, exist_ok=True)
    relative = Path(os.path.relpath(out.resolve(), results.resolve().parent)).as_posix()
    results.write_text(
        results_markdown(
            energy,
            radius,
            plane,
            table1["table"],
            grid,
            fits,
            relative,
            retraction,
            running,
            actuation,
            traced,
            residual,
        )
    )
