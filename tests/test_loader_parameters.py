"""What a file says about itself, read right or refused in one line (issue 31, item 3, and
issue 30, case 14): rates from the whole time span (a rounded time column misread a 600 Hz
.mot as 588.2 Hz), the .mot header's nRows / time range against its table, and malformed C3D
parameters (a text body mass, a one-row event table) named instead of a traceback."""

import numpy as np
import pytest
from test_fit import _cli

from rollerwalk import ModelParameters, solve
from rollerwalk.data import synthetic
from rollerwalk.data.inputs import DataError, sample_rate
from rollerwalk.data.loader import load
from rollerwalk.model import paper

MASS, SPEED = 80.0, 1.35


@pytest.fixture(scope="module")
def made():
    gait = solve(ModelParameters(**paper.PREFERRED_PARAMETERS), SPEED)
    return synthetic.trial(gait, 5, seed=2, rate=600.0)


def test_a_rounded_time_column_gives_the_true_rate_and_a_note(made, tmp_path):
    """600 Hz written with 3 decimals: steps of 1 and 2 ms (their median's reciprocal was
    588.2 Hz); the span gives 600 Hz, the notes say the column was rounded, and the ensemble
    is that of the unrounded file."""
    exact, rounded = tmp_path / "exact.mot", tmp_path / "rounded.mot"
    synthetic.write_mot(exact, made)
    synthetic.write_mot(rounded, made, decimals=3)
    t = np.round(made.time, 3)
    assert 1.0 / np.median(np.diff(t)) != pytest.approx(600.0, rel=1e-2)  # the old reading
    rate, notes = sample_rate("x", t, "time")
    assert rate == pytest.approx(600.0, rel=1e-6)
    assert notes and notes[0].startswith("time column rounded")
    want, got = load(exact, MASS, SPEED), load(rounded, MASS, SPEED)
    assert not any("rounded" in n for n in want.notes)
    assert any("time column rounded" in n for n in got.notes)
    np.testing.assert_allclose(got.fy_mean, want.fy_mean, atol=1e-6)
    assert got.cadence == pytest.approx(want.cadence, rel=1e-6)


def _edited_mot(tmp_path, made, edit):
    path = tmp_path / "edited.mot"
    synthetic.write_mot(path, made)
    path.write_text(edit(path.read_text()))
    return path


@pytest.mark.parametrize(
    "edit, fragment",
    [
        (lambda text: text.replace("nRows=", "nRows=1"), "declares nRows="),
        (lambda text: text.replace("nColumns=", "nColumns=9"), "declares nColumns="),
        (lambda text: text.replace("endheader", "range 0 99.0\nendheader"), "time range"),
        (lambda text: text.replace("nRows=", "nRows=x"), "is not 'key=integer'"),
    ],
)
def test_a_mot_header_that_contradicts_its_table_is_refused(made, tmp_path, edit, fragment):
    with pytest.raises(DataError, match=fragment):
        load(_edited_mot(tmp_path, made, edit), MASS, SPEED)


def test_a_time_column_with_a_gap_is_refused(made, tmp_path):
    def drop_rows(text):
        lines = text.splitlines()
        return "\n".join(lines[:50] + lines[60:]).replace(
            f"nRows={len(made.time)}", f"nRows={len(made.time) - 10}"
        )

    with pytest.raises(DataError, match="not evenly sampled"):
        load(_edited_mot(tmp_path, made, drop_rows), MASS, SPEED)


def _rewritten_c3d(tmp_path, made, change):
    """A synthetic C3D whose parameters ``change`` edits (on ezc3d's read of the file)."""
    ezc3d = pytest.importorskip("ezc3d")
    path = tmp_path / "trial.c3d"
    synthetic.write_c3d(path, made)
    c3d = ezc3d.c3d(str(path))
    change(c3d)
    c3d.write(str(path))
    return path


def _text_mass(c3d):
    c3d.add_parameter("SUBJECTS", "MASS", "heavy")


def _one_row_events(c3d):
    times = np.asarray(c3d["parameters"]["EVENT"]["TIMES"]["value"])
    c3d["parameters"]["EVENT"]["TIMES"]["value"] = times[1:]


@pytest.mark.parametrize(
    "change, more, fragment",
    [
        (_text_mass, [], "SUBJECTS:MASS"),
        (_one_row_events, ["--mass", MASS], "EVENT:TIMES has shape"),
    ],
)
def test_malformed_c3d_parameters_are_one_line_errors(made, tmp_path, change, more, fragment):
    path = _rewritten_c3d(tmp_path, made, change)
    out = _cli(path, "--speed", SPEED, "--plot", tmp_path / "f.png", *more)
    assert out.returncode == 2 and "Traceback" not in out.stderr, out.stderr
    lines = out.stderr.strip().splitlines()
    assert len(lines) == 1 and fragment in lines[0], lines


def _schreiber_layout(c3d):
    """The events and subject of Schreiber & Moissenet's files: numbered strikes per side
    ("Foot Strike1", "Foot Strike2"), foot-offs marked 33 ms after the plate's 5 % BW edge
    (kinematic events on a 100 Hz clock), and a SUBJECT group of LABELS / VALUES."""
    events = c3d["parameters"]["EVENT"]
    labels, sides = list(events["LABELS"]["value"]), list(events["CONTEXTS"]["value"])
    times = np.asarray(events["TIMES"]["value"], dtype=float)
    count = {}
    for k, (label, side) in enumerate(zip(labels, sides)):
        if label == "Foot Strike":
            count[side] = count.get(side, 0) + 1
            labels[k] = f"Foot Strike{count[side]}"
        else:
            times[1, k] += 0.033
    events["LABELS"]["value"] = labels
    events["TIMES"]["value"] = times
    c3d.add_parameter("SUBJECT", "LABELS", ["age", "weight", "R_legLength", "L_legLength"])
    c3d.add_parameter("SUBJECT", "VALUES", [31.0, MASS, 0.731, 0.735])


def test_numbered_events_late_foot_offs_and_a_subject_group(made, tmp_path):
    path = _rewritten_c3d(tmp_path, made, _schreiber_layout)
    data = load(path, None, SPEED)
    assert data.n_stances == 5  # every stance, with no --mass
    assert data.body_mass == MASS
    notes = " ".join(data.notes)
    assert f"body mass {MASS:g} kg from the file" in notes
    assert "leg length 0.733 m, the mean of SUBJECT:L_legLength 0.735 m and R_legLength" in notes
    assert data.leg_length == 0.733


def test_the_walking_speed_from_pelvis_markers(made, tmp_path):
    """Overground C3D with pelvis markers walking at the trial's speed (swaying and bobbing):
    the speed over whole strides is the trial's, said in the notes, and --speed overrides it;
    a C3D without them still asks for --speed."""
    with_markers, without = tmp_path / "pelvis.c3d", tmp_path / "plain.c3d"
    synthetic.write_c3d(with_markers, made, pelvis=True)
    synthetic.write_c3d(without, made)
    data = load(with_markers, MASS, None)
    assert data.speed == pytest.approx(made.speed, rel=2e-3)  # markers on a 100 Hz clock
    note = next(n for n in data.notes if "from the pelvis markers" in n)
    assert "(L_IAS, R_IAS, L_IPS, R_IPS) over 3 strides, SD" in note
    assert load(with_markers, MASS, 1.2).speed == 1.2
    with pytest.raises(DataError, match="no pelvis markers over whole strides"):
        load(without, MASS, None)
