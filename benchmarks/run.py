"""``make bench`` / ``python -m benchmarks.run``: run the benchmark studies (benchmarks/measure.py)
and write ``benchmarks/results.json`` and ``docs/benchmarks.md`` (benchmarks/report.py).

Times are medians of repeated runs after a warm-up; what matters is the ratio, measured in the
same run on the same (noisy, shared) machine.  Takes a few minutes.
"""

from __future__ import annotations

import argparse
import json
import math
import os
import platform
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
#: Result key -> the study that computes it (a function of benchmarks/measure.py, or
#: "module.function" of another benchmarks module), in run order.
STUDIES = {
    "half_cycle": "bench_half_cycle",
    "limit_cycle": "bench_limit_cycles",
    "map": "bench_map",
    "retraction": "bench_retraction",
    "peers": "peers.bench_peers",
    "integrators": "integrators.bench_integrators",
    "fit": "fits.bench_fit",
    "startup": "bench_startup",
    "profile": "bench_profile",
}


def study(name: str):
    """The function that computes result ``name`` (STUDIES)."""
    import importlib

    module, _, function = STUDIES[name].rpartition(".")
    return getattr(importlib.import_module(f"benchmarks.{module or 'measure'}"), function)


def measure_all(names=STUDIES) -> dict:
    """Run the named studies; the results with the host's state beside each."""
    from . import measure

    results = dict(
        machine=f"{platform.machine()}, {os.cpu_count()} cores, Python {platform.python_version()}",
        rtol=measure.RTOL,
        targets=measure.TARGETS,
        host={},
    )
    for name in names:
        print(f"benchmark: {name} ...", file=sys.stderr, flush=True)
        results[name], results["host"][name] = measure.host_state(study(name))
    return results


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(
        prog="python -m benchmarks.run",
        description=__doc__,
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    parser.add_argument(
        "--json",
        type=Path,
        default=ROOT / "benchmarks" / "results.json",
        help="where to write the results (default: benchmarks/results.json)",
    )
    parser.add_argument(
        "--markdown",
        type=Path,
        default=ROOT / "docs" / "benchmarks.md",
        help="where to write the report (default: docs/benchmarks.md)",
    )
    parser.add_argument(
        "--only",
        nargs="+",
        choices=list(STUDIES),
        help="re-run only these studies, keeping the others' results from --json",
    )
    args = parser.parse_args(argv)
    from .report import markdown

    if args.only:
        results = json.loads(args.json.read_text())
        fresh = measure_all(args.only)
        for name in args.only:
            results[name] = fresh[name]
            results["host"][name] = fresh["host"][name]
    else:
        results = measure_all()
    args.json.write_text(json.dumps(results, indent=2) + "\n")
    args.markdown.write_text(markdown(results))
    print(markdown(results))
    return 0 if math.isfinite(results["half_cycle"]["speedup_core"]) else 1


if __name__ == "__main__":
    sys.exit(main())
