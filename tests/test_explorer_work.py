"""The explorer's bounded work (issue 30 case 12) without a browser: inputs outside their
bounds refused before any solve, a job past its wall-time cap killed with its worker, a job
that holds its worker's GIL never stalling the server's process or the other lane, and the
command line's --data messages naming its own options."""

import math
import subprocess
import sys
import threading
import time

import pytest

from rollerwalk.explore.view import INPUTS, check_inputs, parse_number
from rollerwalk.explore.work import Lane, WorkTimeout
from rollerwalk.model.parameters import ParameterError


@pytest.mark.parametrize(
    "values, message",
    [
        ({"mass": 1e308}, "mass M must be in [10, 300] kg, got 1e+308"),
        ({"speed": "1e308"}, "speed v must be in [0.1, 12] m/s, got 1e+308"),
        ({"speed": "nan"}, "speed v must be in [0.1, 12] m/s, got nan"),
        ({"stiffness": "-inf"}, "stiffness K must be in [1000, 500000] N/m, got -inf"),
        ({"speed": "1,5"}, "speed v: write '1,5' with a decimal point, not a comma"),
        ({"angle": "25 deg"}, "impact angle Theta must be a number, got '25 deg'"),
        ({"radius": "0.9", "height": "0.8"}, "radius (0.9 m) must be smaller than height"),
    ],
)
def test_inputs_outside_their_bounds_are_refused_naming_the_field(values, message):
    with pytest.raises(ParameterError) as caught:
        check_inputs(values)
    assert message in str(caught.value)


def test_bounds_hold_the_defaults_and_sliders_and_text_reads_with_a_point():
    for name, spec in INPUTS.items():
        assert spec.low <= spec.start <= spec.default <= spec.end <= spec.high, name
    assert parse_number("speed", " 1.5 ") == 1.5
    assert parse_number("speed", "15e-1") == 1.5
    params, speed = check_inputs({"stiffness": "2.2e4", "speed": "1.35"})
    assert params.stiffness == 22000.0 and speed == 1.35


def test_a_job_past_its_cap_is_stopped_and_the_lane_recovers():
    lane = Lane(1)
    try:
        lane.call(math.sqrt, 4.0, seconds=300)  # started and warm
        start = time.monotonic()
        with pytest.raises(WorkTimeout, match="stopped after 1 s"):
            lane.call(time.sleep, 60, seconds=1.0)
        assert time.monotonic() - start < 5.0
        assert lane.call(math.sqrt, 9.0, seconds=300) == 3.0  # a new worker
        with pytest.raises(
            ParameterError, match=r"speed v must be in \[0.1, 12\]"
        ):  # errors come back
            lane.call(check_inputs, {"speed": 0.0}, seconds=300)
    finally:
        lane.close()


def test_a_job_holding_its_workers_gil_stalls_neither_the_server_nor_the_other_lane():
    """A C loop that never releases the GIL (as a numba solve does) runs in the busy lane
    while this process keeps ticking and the other lane answers."""
    busy, free = Lane(1), Lane(1)
    try:
        for lane in (busy, free):
            lane.call(math.sqrt, 1.0, seconds=300)
        outcome = {}

        def hostile():
            try:
                busy.call(sum, range(10**12), seconds=3.0)
            except WorkTimeout as error:
                outcome["hostile"] = error

        thread = threading.Thread(target=hostile)
        thread.start()
        time.sleep(0.5)
        ticks, start = 0, time.monotonic()
        while time.monotonic() - start < 1.0:  # this process's GIL is free
            ticks += 1
        assert ticks > 10_000
        start = time.monotonic()
        assert free.call(math.sqrt, 16.0, seconds=10) == 4.0
        assert time.monotonic() - start < 1.0
        thread.join(timeout=30)
        assert isinstance(outcome.get("hostile"), WorkTimeout)
    finally:
        busy.close()
        free.close()


def test_data_errors_name_the_explorers_options(tmp_path):
    """Issue 30 case 21: explore --data asked for --mass; its option is --data-mass."""
    trial = tmp_path / "trial.mot"
    trial.write_text("name\nendheader\n")
    out = subprocess.run(
        [sys.executable, "-m", "rollerwalk.explore", "--data", str(trial)],
        capture_output=True,
        text=True,
        timeout=120,
    )
    assert out.returncode == 2
    line = out.stderr.strip().splitlines()[-1]
    assert "needs --data-mass (kg) and --data-speed (m/s)" in line
    assert " --mass" not in line and " --speed" not in line
