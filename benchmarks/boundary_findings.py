"""``make boundaries`` / ``python -m benchmarks.boundary_findings``: docs/results.md's findings
on traced boundaries, written to figures/boundaries.json (rollerwalk/report/boundary_study.py;
the figures and docs/results.md read it).

The running stability boundaries of the four walk / run map panels (a flip and a +1 curve
each), the retraction families' stability onset (1.07 and 1.59 m/s), and the Fig. 5 plane's
walks continued in the angle at each of its 60 stiffnesses (the existence boundary and the
crack), compared with the committed Fig. 5 grid (figures/fig5_map.csv), the crack's two
edges traced as curves, and the stability boundary of the plane's stable walks.  A minute or two on
one core.
"""

from __future__ import annotations

import argparse
import json
import time
from pathlib import Path

import numpy as np
import pandas as pd

from rollerwalk.model import paper
from rollerwalk.report import boundary_study as study
from rollerwalk.report.studies import MAP_STIFFNESS

ROOT = Path(__file__).resolve().parent.parent
COMMANDS = {
    "running": "rollerwalk boundary --gait run --radius {radius:g} --angle {angle:g} "
    "--stiffness {stiffness:g} --speed 5 --vary speed,{second} --range 2.5 10 {lo:g} {hi:g}",
    "fig5": "rollerwalk continue --stiffness {stiffness:g} --angle {angle:g} --vary angle "
    "--range 20 30{down}",
}


def findings() -> dict:
    """Every traced finding, with the command that reproduces each."""
    started = time.perf_counter()
    running = []
    for radius, second, angle, stiffness in study.RUNNING_PANELS:
        panel = study.running_panel(radius, second, angle, stiffness)
        lo, hi = study.RUN_RANGES[second]
        panel["command"] = COMMANDS["running"].format(
            radius=radius, angle=angle, stiffness=stiffness, second=second, lo=lo, hi=hi
        )
        running.append(panel)
    retraction = [
        study.retraction_onset(r) for r in paper.TABLE1 if r.speed in study.RETRACTION_STARTS
    ]
    columns = [study.fig5_column(float(k)) for k in np.linspace(*MAP_STIFFNESS)]
    grid = pd.read_csv(ROOT / "figures" / "fig5_map.csv")
    return dict(
        running=running,
        retraction=retraction,
        fig5=dict(
            columns=columns,
            cells=study.fig5_cells(columns, grid),
            crack=study.crack_edges(),
            stability=study.fig5_stability(),
        ),
        seconds=time.perf_counter() - started,
    )


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--out", default=str(ROOT / "figures" / "boundaries.json"))
    args = parser.parse_args(argv)
    result = findings()
    Path(args.out).write_text(json.dumps(result, indent=1) + "\n")
    print(f"wrote {args.out} ({result['seconds']:.0f} s)")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
