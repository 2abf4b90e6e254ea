"""How often the fit's 95 % intervals hold the truth, on every interval path.

Synthetic trials of a known gait (rollerwalk.data.synthetic: per-step timing, smooth
per-stance deviations, white noise) are written in each input format, loaded and fitted as a
user's file would be; a trial counts as covered for a parameter when its 95 % interval holds
the gait's value.  Paths: the bootstrap on a C3D (foot events), an OpenSim .mot (no events, two
plates) and a force table (one plate, one foot), and the profile on the averaged CSV of a trial.

    python -m benchmarks.fit_coverage [--trials 20] [--stances 3 8] [--out FILE.json]

docs/fitting.md states the result (its last run: benchmarks/fit_coverage.json);
tests/test_fit_coverage.py runs a small version.
"""

from __future__ import annotations

import argparse
import json
import math
import tempfile
import time
from pathlib import Path

from rollerwalk import ModelParameters, solve
from rollerwalk.data import synthetic
from rollerwalk.data.fit import FitError, fit
from rollerwalk.data.loader import load
from rollerwalk.model import paper

#: The known gait: the paper's preferred-speed fit (Table 1).
TRUTH = ModelParameters(**paper.PREFERRED_PARAMETERS)
SPEED = paper.PREFERRED_SPEED
PATHS = ("c3d", "mot", "table", "csv")
#: Plates of each path's trials (the force table has one plate under one foot).
PLATES = dict(c3d=2, mot=2, table=1, csv=2)


def trial_file(path: str, gait, stances: int, seed: int, folder: Path) -> Path:
    """One synthetic trial of ``gait`` written in ``path``'s format."""
    made = synthetic.trial(
        gait, stances if path != "table" else 2 * stances, seed, plates=PLATES[path]
    )
    if path == "table":
        out = folder / f"trial{seed}.txt"
        synthetic.write_force_table(out, made)
    elif path == "mot":
        out = folder / f"trial{seed}.mot"
        synthetic.write_mot(out, made)
    else:
        out = folder / f"trial{seed}.c3d"
        synthetic.write_c3d(out, made)
    if path != "csv":
        return out
    averaged = folder / f"trial{seed}.csv"
    load(out, made.body_mass, made.speed).to_csv(averaged)
    return averaged


def coverage(
    path: str, stances: int, trials: int, *, bootstrap: int = 100, seed0: int = 0, workers=None
) -> dict:
    """Fit ``trials`` synthetic trials of ``stances`` stances through ``path``: the count of
    95 % intervals holding the true K and Theta, the fits that failed, the method."""
    gait = solve(TRUTH, SPEED)
    hits = dict(stiffness=0, angle=0)
    failed, method, estimates = 0, "", []
    with tempfile.TemporaryDirectory() as tmp:
        for seed in range(seed0, seed0 + trials):
            file = trial_file(path, gait, stances, seed, Path(tmp))
            data = load(file, TRUTH.mass, None if path == "csv" else SPEED)
            try:
                result = fit(data, bootstrap=bootstrap, workers=workers)
            except FitError:
                failed += 1
                continue
            method = result.interval_method.split(",")[0]
            truth = dict(stiffness=TRUTH.stiffness, angle=TRUTH.angle)
            for name in hits:
                low, high = result.intervals[name]
                hits[name] += low <= truth[name] <= high
            estimates.append((result.params.stiffness, result.params.angle))
    fitted = trials - failed
    bias = (sum(k for k, _ in estimates) / max(len(estimates), 1)) / TRUTH.stiffness - 1
    return dict(
        path=path,
        stances=stances,
        trials=trials,
        failed=failed,
        method=method,
        covered_stiffness=hits["stiffness"],
        covered_angle=hits["angle"],
        share_stiffness=hits["stiffness"] / fitted if fitted else math.nan,
        share_angle=hits["angle"] / fitted if fitted else math.nan,
        mean_stiffness_bias=bias,
    )


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--trials", type=int, default=20)
    parser.add_argument("--stances", type=int, nargs="+", default=[3, 8])
    parser.add_argument("--paths", nargs="+", default=list(PATHS), choices=PATHS)
    parser.add_argument("--bootstrap", type=int, default=100)
    parser.add_argument("--out", default=None, help="also write the rows as JSON here")
    args = parser.parse_args(argv)
    rows = []
    for stances in args.stances:
        for path in args.paths:
            start = time.perf_counter()
            row = coverage(path, stances, args.trials, bootstrap=args.bootstrap)
            row["seconds"] = time.perf_counter() - start
            rows.append(row)
            print(
                f"{path:5s} {stances} stances ({row['method']}): K {row['covered_stiffness']}"
                f"/{args.trials - row['failed']}, Theta {row['covered_angle']}"
                f"/{args.trials - row['failed']} intervals hold the truth; mean K bias "
                f"{100 * row['mean_stiffness_bias']:+.1f} %; {row['failed']} no fit; "
                f"{row['seconds']:.0f} s",
                flush=True,
            )
    if args.out:
        Path(args.out).write_text(json.dumps(rows, indent=1) + "\n")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
