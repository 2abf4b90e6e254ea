"""The fit's time: exact-gradient Gauss-Newton on the coarse default grid against the first
version's 25 x 25 grid + Nelder-Mead (target: >= 5x faster at equal or lower objective), on
the shipped trials, interleaved, without intervals; and Nelder-Mead on the coarse grid, to
show how much of the gain is the grid's."""

from __future__ import annotations

from pathlib import Path

from rollerwalk.data.shipped import BY_LABEL

from .measure import _interleaved

ROOT = Path(__file__).resolve().parent.parent
#: The shipped trials (rollerwalk.data.shipped) by the names results.json keeps: (file, mass, speed)
TRIALS = {
    name: (BY_LABEL[label].path, BY_LABEL[label].mass, BY_LABEL[label].speed)
    for name, label in (
        ("C3D (gaitalytics SI02)", "gaitalytics-SI02"),
        ("GATK subject 7", "gatk-subject7"),
    )
}
#: name -> (grid points per axis, refinement)
CONFIGURATIONS = {
    "first version: 25 x 25 grid + Nelder-Mead": (25, "nelder-mead"),
    "default: 9 x 9 grid + Gauss-Newton": (9, "gauss-newton"),
    "9 x 9 grid + Nelder-Mead": (9, "nelder-mead"),
}
BASELINE, DEFAULT = list(CONFIGURATIONS)[:2]


def _fit_call(data, name, found):
    """One fit of ``data`` by configuration ``name``, its result kept in ``found[name]``."""
    from rollerwalk.data import objective
    from rollerwalk.data.fit import fit

    grid, method = CONFIGURATIONS[name]

    def call():
        objective._grid_cache.clear()  # every fit solves its grid
        found[name] = fit(data, grid_points=grid, method=method, intervals=False)

    return call


def bench_fit(repeats=3):
    from rollerwalk.data.loader import load

    results = {}
    for trial, (path, mass, speed) in TRIALS.items():
        data = load(ROOT / path, body_mass=mass, speed=speed)
        found = {}
        calls = {name: _fit_call(data, name, found) for name in CONFIGURATIONS}
        times = _interleaved(calls, repeats, warmup=1)
        rows = {
            name: dict(
                **times[name],
                cost=found[name].cost,
                stiffness=found[name].params.stiffness,
                angle=found[name].params.angle,
            )
            for name in CONFIGURATIONS
        }
        results[trial] = dict(
            configurations=rows,
            speedup=rows[BASELINE]["median_s"] / rows[DEFAULT]["median_s"],
            cost_change=rows[DEFAULT]["cost"] - rows[BASELINE]["cost"],
        )
    return results
