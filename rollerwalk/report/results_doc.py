"""docs/results.md and table1.md from the studies' data (only numbers computed in the run)."""

from __future__ import annotations

from pathlib import Path

import jinja2
import numpy as np

from ..model import paper
from ..solve.stability import nontrivial
from . import actuated, table1_residual_doc
from .studies import TABLE1

#: Where the templates of docs/results.md and table1.md are (``results.md.jinja``,
#: ``table1.md.jinja`` beside this module: read at run time, they ship in the package by
#: MANIFEST.in; a folder of them would be taken for a package without ``__init__``).
TEMPLATES = Path(__file__).parent


def table1_markdown(gaits) -> str:
    """table1.md: our model, the paper's simulation, and the human data, row by row."""
    return _environment().get_template("table1.md.jinja").render(rows=list(zip(TABLE1, gaits)))


def _describe_multipliers(multipliers) -> str:
    rest = nontrivial(multipliers)
    if np.all(np.abs(rest.imag) > 1e-9):
        return f"a complex pair of modulus {abs(rest[0]):.2f}"
    worst = rest[np.argmax(np.abs(rest))]
    return f"a real multiplier {worst.real:+.2f}"


def _environment() -> jinja2.Environment:
    """The templates' environment: a missing name fails the render; ``x|fmt(".3f")`` is
    ``f"{x:.3f}"`` and ``multipliers|multipliers`` names a gait's non-trivial ones."""
    env = jinja2.Environment(
        loader=jinja2.FileSystemLoader(TEMPLATES),
        undefined=jinja2.StrictUndefined,
        trim_blocks=True,
        lstrip_blocks=True,
    )
    env.filters["fmt"] = format
    env.filters["multipliers"] = _describe_multipliers
    return env


def _families(families) -> list[dict]:
    """Each retraction family's row: the fixed leg's largest non-trivial multiplier, the
    smallest along the family and where, where it first is stable (None: never) and how far
    its orbit moved."""
    rows = []
    for family in families:
        modulus = np.array(family["modulus"])
        best = int(np.argmin(modulus))
        stable = [w for w, s in zip(family["omega"], family["stable"]) if s]
        rows.append(
            dict(
                row=family["row"],
                fixed=family["fixed"].largest_multiplier,
                smallest=modulus[best],
                smallest_omega=family["omega"][best],
                smallest_angle=family["angle"][best],
                stable_omega=stable[0] if stable else None,
                stable_angle=family["angle"][family["omega"].index(stable[0])] if stable else None,
                orbit=max(family["orbit"]),
            )
        )
    return rows


def _traced(boundaries) -> dict | None:
    """figures/boundaries.json arranged for the template: the running panels by
    "<radius>-<second>", the retraction onsets by speed, the Fig. 5 crack (the columns where
    both its edges lie in the plane) and its top's stops."""
    if boundaries is None:
        return None
    running = {f"{p['radius']:g}-{p['second']}": p for p in boundaries["running"]}
    columns = boundaries["fig5"]["columns"]
    crack = [
        dict(stiffness=c["stiffness"], bottom=c["crack_bottom"], top=c["crack_top"])
        for c in columns
        if c.get("crack_bottom") and c.get("crack_top")
    ]
    tops = [c["top"] for c in columns if c.get("top")]
    stops = {}
    for top in tops:
        stops[top["stop"]] = stops.get(top["stop"], 0) + 1
    inside = [t["angle"] for t in tops if t["stop"] != "bound"]
    no_crack = [c["stiffness"] for c in columns if not c.get("crack_top")]
    return dict(
        running=running,
        onsets={o["speed"]: o for o in boundaries["retraction"]},
        crack=crack,
        crack_leaves=min(no_crack) if no_crack else None,
        top_stops=stops,
        top_range=(min(inside), max(inside)) if inside else None,
        columns=len(columns),
        cells=boundaries["fig5"]["cells"],
        edges={c["kind"]: _ends_by_stiffness(c) for c in boundaries["fig5"]["crack"]},
        clearance=max(abs(t["clearance"]) for t in tops if t["stop"] != "bound"),
        graze_mu=[
            max(abs(complex(*m)) for m in t["multipliers"][1:])
            for t in tops
            if t["stop"] == "grazing"
        ],
        stability=_stability(boundaries["fig5"]["stability"]),
    )


def _stability(curve) -> dict:
    """The Fig. 5 walks' traced stability boundary: its kind, the angle at its start's
    stiffness and the stiffness where it crosses the plane's lowest angle (20 deg)."""
    points = np.array(curve["points"])
    start = curve["start"]
    at_start = points[np.argmin(np.abs(points[:, 1] - start["stiffness"])), 0]
    order = np.argsort(points[:, 0])
    return dict(
        kind=curve["kind"],
        stiffness=start["stiffness"],
        angle=float(at_start),
        at_20=float(np.interp(20.0, points[order, 0], points[order, 1])),
    )


def _ends_by_stiffness(curve) -> dict:
    """A traced (angle, stiffness) curve's points at its smallest and largest stiffness."""
    points = sorted(curve["points"], key=lambda p: p[1])
    return dict(low=points[0], high=points[-1])


def _refits(retraction_fits, fits) -> list[tuple]:
    """(trial, model, fit or None, largest non-trivial multiplier) for each trial's fixed-leg
    fit and its refit with retraction free."""
    refits = {f["trial"]: f for f in retraction_fits}
    rows = []
    for fixed in fits:
        for label, f in (("fixed leg", fixed), ("retraction", refits.get(fixed["trial"], {}))):
            if "error" in f or not f:
                rows.append((fixed["trial"], label, None, None))
                continue
            largest = max(abs(complex(*z)) for z in f["floquet_multipliers"][1:])
            rows.append((fixed["trial"], label, f, largest))
    return rows


def results_markdown(
    fig3,
    fig4,
    fig5,
    table,
    grid,
    fits,
    figures="../figures",
    retraction=None,
    running=None,
    actuation=None,
    boundaries=None,
    residual=None,
) -> str:
    """docs/results.md; ``figures`` is the figure directory relative to it (for the images);
    ``residual``: the Table 1 residual study (report/table1_residual.py), or None."""

    def image(name, caption):
        return f"![{caption}]({figures}/{name}.png)"

    step_diff = [r["step"] - r["step_paper"] for r in table]
    cadence_diff = [r["cadence"] - r["cadence_paper"] for r in table]
    within = all(abs(a) <= 0.015 for a in step_diff) and all(abs(c) <= 0.03 for c in cadence_diff)
    if retraction is not None:
        retraction = dict(
            families=_families(retraction["families"]),
            maps=retraction["maps"],
            refits=_refits(retraction["fits"], fits),
        )
    return (
        _environment()
        .get_template("results.md.jinja")
        .render(
            fig3=fig3,
            fig4=fig4,
            fig5=fig5,
            table=table,
            grid=grid,
            fits=fits,
            fitted=[f for f in fits if "error" not in f],
            step_diff=step_diff,
            cadence_diff=cadence_diff,
            within=within,
            retraction=retraction,
            running=running,
            traced=_traced(boundaries),
            actuation=None
            if actuation is None
            else "\n".join(actuated.markdown_lines(actuation, image)),
            residual=None
            if residual is None
            else "\n".join(table1_residual_doc.markdown_lines(residual, image)),
            image=image,
            paper=paper,
        )
    )
