"""Intervals that cover (issue 31, item 2), on every interval path: the bootstrap on a C3D, an
OpenSim .mot and a force table, the profile on an averaged CSV, each fed synthetic trials of a
known gait with realistic noise (benchmarks/fit_coverage.py; its full study's result is in
docs/fitting.md).  A small version: TRIALS trials per path, and the least count of 95 %
intervals holding the truth that a calibrated interval reaches with probability >= 99 %."""

import pytest
from scipy.stats import binom

from benchmarks.fit_coverage import coverage

TRIALS = 6
STANCES = 5
LEVEL = 0.95
#: the largest count k with P(Binomial(TRIALS, 0.95) < k) <= 1 % (4 of 6: a calibrated
#: interval fails this one time in 500; one that covers 60 % fails it half the time)
LEAST = int(binom.ppf(0.01, TRIALS, LEVEL))


@pytest.mark.slow
@pytest.mark.parametrize("path", ["c3d", "mot", "table", "csv"])
def test_95_percent_intervals_hold_the_truth(path, capsys):
    pytest.importorskip("ezc3d")
    row = coverage(path, STANCES, TRIALS, bootstrap=20, seed0=1000)
    with capsys.disabled():  # reported in the test log, pass or fail
        print(f"\n{path}: {row}")
    assert row["failed"] == 0, row
    assert row["method"].startswith("profile" if path == "csv" else "bootstrap"), row
    assert row["covered_stiffness"] >= LEAST and row["covered_angle"] >= LEAST, row
