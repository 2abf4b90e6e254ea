"""The benchmark's time at equal accuracy (benchmarks/accuracy.py) and its report: a peer's
time at a target end-state error is interpolated in log-log between the rows that bracket it,
or is its cheapest row at least as accurate, and the report states the Taylor targets."""

import math

import pytest

from benchmarks.accuracy import equal_accuracy, time_at_error
from benchmarks.report import _peer_lines


def test_interpolates_in_log_log_between_the_bracketing_rows():
    rows = [(1e-8, 1e-9, 10e-6), (1e-10, 1e-11, 20e-6)]
    time, found = time_at_error(rows, 1e-10)
    assert time == pytest.approx(math.sqrt(10e-6 * 20e-6), rel=1e-12)
    assert found.startswith("interpolated")


def test_a_cheaper_row_at_least_as_accurate_wins():
    rows = [(1e-6, 1e-9, 10e-6), (1e-8, 1e-11, 5e-6), (1e-10, 1e-13, 7e-6)]
    assert time_at_error(rows, 1e-10) == (5e-6, "row tol 1e-08")


def test_no_row_as_accurate_is_none():
    assert time_at_error([(1e-6, 1e-9, 10e-6)], 1e-10) is None


def _entry(family, tol, error, time):
    return dict(
        family=family,
        tolerance=tol,
        end_state_error=error,
        min_s=time,
        median_s=time,
        rhs_evaluations=None,
        ns_per_rhs=None,
        steps=5,
        lanes=1,
        call_overhead_s=1e-6,
        end_state_difference=0.0,
        ratio_to_rollerwalk=1.0,
    )


def _peers():
    return {
        "rollerwalk": _entry("rollerwalk", 1e-10, 1e-10, 20e-6),
        "rollerwalk (rtol 1e-9)": _entry("rollerwalk", 1e-9, 1e-9, 15e-6),
        "rollerwalk Taylor (tol 1e-8)": _entry("rollerwalk Taylor", 1e-8, 4e-12, 8e-6),
        "heyoka scalar (tol 1e-8)": _entry("heyoka scalar", 1e-8, 4e-12, 9e-6),
    }


def test_the_reference_is_itself_and_the_others_are_ratios_to_it():
    eq = equal_accuracy(_peers(), "rollerwalk")
    assert eq["target_error"] == 1e-10
    assert eq["families"]["rollerwalk"]["ratio_to_reference"] == 1.0
    assert eq["families"]["rollerwalk Taylor"]["ratio_to_reference"] == pytest.approx(0.4)


def test_the_report_states_both_taylor_targets():
    peers = _peers()
    r = dict(
        peers=peers,
        skipped={},
        t_end=0.18,
        rtol=1e-10,
        atol=1e-12,
        matched_tolerance=None,
        equal_accuracy=equal_accuracy(peers, "rollerwalk"),
    )
    text = "\n".join(_peer_lines(r))
    assert "than our DOP853: 2.50x, **met**" in text
    assert "no slower than heyoka's scalar mode: 0.89x its time, **met**" in text


def test_a_results_file_without_accuracy_rows_still_renders():
    old = {k: v for k, v in _entry("x", 0, 0, 1e-6).items() if k not in ("family", "steps")}
    r = dict(peers={"rollerwalk": old}, skipped={}, t_end=0.18, rtol=1e-10, atol=1e-12)
    assert "At equal accuracy" not in "\n".join(_peer_lines(r))
