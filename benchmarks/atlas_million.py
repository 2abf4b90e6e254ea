"""``make atlas-bench`` / ``python -m benchmarks.atlas_million``: time a million-gait atlas and
draw one of its planes.

The grid (``--size 1e6``): R 0-0.45 m (10 values, 0.3 among them) x K 10-40 kN/m (100) x
Theta 12-34 deg (100, the explorer's map) x v 0.45-1.8 m/s (10, 1.35 among them): 100 (K,
Theta) planes of 10^4 gaits, each with its measures and Floquet multipliers.  ``--size 1e4``
is the one plane at R 0.3 m, v 1.35 m/s (a check that takes a minute or two).  The atlas is
written to a temporary folder (``--out`` to keep it), timed wall-clock from the call to
:func:`rollerwalk.atlas.run` to its return (worker start-up and every Parquet file included),
and the plane at R 0.3 m, v 1.35 m/s is drawn from it (``--figure``).  The numbers go to
``--results`` (JSON) with the host's load; not part of ``make bench`` (minutes of both cores).
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import shutil
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

from benchmarks.measure import host_state
from rollerwalk.atlas import Grid, open, run
from rollerwalk.report.atlas_figure import plane_figure

ROOT = Path(__file__).resolve().parent.parent
#: The plane drawn (and the whole grid at --size 1e4): the paper's R and preferred speed.
PLANE = dict(radius=0.3, speed=1.35)
PLANE_AXES = dict(stiffness=(10000.0, 40000.0, 100), angle=(12.0, 34.0, 100))
#: The other axes of the million-gait grid; both hold PLANE's values.
MILLION_AXES = dict(radius=(0.0, 0.45, 10), speed=(0.45, 1.8, 10))


def _shown(path: Path) -> str:
    """``path`` relative to the repository when inside it (as results files name files)."""
    path = path.resolve()
    return str(path.relative_to(ROOT)) if path.is_relative_to(ROOT) else str(path)


def grid(size: int) -> Grid:
    """The benchmark's grid of ``size`` gaits (10^6, or 10^4: one plane)."""
    axes = {a: tuple(float(v) for v in np.linspace(*spec)) for a, spec in PLANE_AXES.items()}
    if size == 10**6:
        axes.update({a: tuple(float(v) for v in np.linspace(*s)) for a, s in MILLION_AXES.items()})
    elif size == 10**4:
        axes.update({a: (v,) for a, v in PLANE.items()})
    else:
        raise SystemExit(f"--size must be 1e6 or 1e4, got {size:g}")
    return Grid(**axes)


def timed_run(the_grid: Grid, out: Path, workers, scheduler) -> dict:
    """Wall time (s) of the atlas run and what it found."""
    start = time.perf_counter()
    run(the_grid, out, workers=workers, scheduler=scheduler, progress=True)
    wall = time.perf_counter() - start
    table = open(out).select(columns=["converged", "stable"])
    return dict(
        gaits=the_grid.size,
        planes=len(open(out).planes),
        wall_s=wall,
        gaits_per_s=the_grid.size / wall,
        ms_per_gait_per_core=1000 * wall * (workers or os.cpu_count() or 1) / the_grid.size,
        limit_cycles=int(table["converged"].sum()),
        stable=int(table["stable"].fillna(False).astype(bool).sum()),
        bytes_on_disk=sum(p.stat().st_size for p in out.rglob("*") if p.is_file()),
    )


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(prog="python -m benchmarks.atlas_million", description=__doc__)
    parser.add_argument("--size", type=float, default=1e6, help="1e6 (default) or 1e4")
    parser.add_argument("--workers", type=int, default=None, help="processes (default: all)")
    parser.add_argument("--scheduler", default=None, help="a Dask scheduler instead")
    parser.add_argument("--out", type=Path, default=None, help="keep the atlas in this folder")
    parser.add_argument(
        "--figure", type=Path, default=ROOT / "figures" / "atlas_plane.png", help="the plane"
    )
    parser.add_argument("--results", type=Path, default=ROOT / "benchmarks" / "atlas_million.json")
    args = parser.parse_args(argv)
    the_grid = grid(int(args.size))
    out = args.out or Path(tempfile.mkdtemp(prefix="atlas-bench-")) / "atlas"
    if out.exists():
        raise SystemExit(f"{out} exists: a timed run starts from an empty folder")
    try:
        result, host = host_state(lambda: timed_run(the_grid, out, args.workers, args.scheduler))
        plane_figure(open(out), **PLANE, path=args.figure)
    finally:
        if args.out is None:
            shutil.rmtree(out.parent, ignore_errors=True)
    result.update(
        host=host,
        workers=args.workers or (None if args.scheduler else os.cpu_count()),
        scheduler=args.scheduler,
        machine=f"{platform.machine()}, {os.cpu_count()} cores, Python {platform.python_version()}",
        figure=_shown(args.figure),
    )
    args.results.write_text(json.dumps(result, indent=1) + "\n")
    print(json.dumps(result, indent=1))
    return 0


if __name__ == "__main__":
    sys.exit(main())
