"""The leg length a file states is the model's H unless one is given (issue 31, items 4 and 5):
a C3D's SUBJECT (Schreiber & Moissenet: m, in the group's UNITS) or PROCESSING (Vicon: mm)
leg lengths, their left / right mean, said in the notes; ``--height`` and a batch manifest's
``height`` come first, 1 m last, and the batch table records the H used.  A fixed radius
outside the search box's 0-0.4 H is noted."""

import csv
import json
import math
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from rollerwalk import ModelParameters, solve
from rollerwalk.cli.fit import main
from rollerwalk.data import synthetic
from rollerwalk.data.averaged_csv import load_averaged_csv
from rollerwalk.data.c3d import _c3d_leg_length
from rollerwalk.data.inputs import DataError
from rollerwalk.data.loader import load
from rollerwalk.data.subject import DEFAULT_HEIGHT, sized

ezc3d = pytest.importorskip("ezc3d")

ROOT = Path(__file__).resolve().parents[1]
SHARED = Path("/work/shared/data/schreiber-moissenet-2019")
#: A 0.733 m leg (left 0.735, right 0.731 m) walking the paper's gait scaled to it: K H / (M g)
#: and Theta as the paper's preferred gait, R = 0.3 H, speed by Froude, 1.35 sqrt(H / 1 m).
LEFT, RIGHT, LEG, MASS = 0.735, 0.731, 0.733, 70.0
TRUTH = ModelParameters(radius=0.22, stiffness=26200.0, angle=25.25, mass=MASS, height=LEG)
SPEED = 1.156


@pytest.fixture(scope="module")
def made():
    """The scaled gait's noise-free trial: a fit at the right H finds the truth."""
    return synthetic.trial(
        solve(TRUTH, SPEED), 5, seed=3, rate=600.0, noise=synthetic.Noise(0, 0, 0, 0)
    )


def _c3d(path, made, group=None, values=None, units=None):
    """``made`` as a C3D with ``group`` (SUBJECT: LABELS / VALUES / UNITS lists; PROCESSING:
    one parameter per label) holding the subject's weight and leg lengths."""
    synthetic.write_c3d(path, made)
    if group:
        c3d = ezc3d.c3d(str(path))
        labels = ["weight", "R_legLength", "L_legLength"]
        if group == "SUBJECT":
            c3d.add_parameter("SUBJECT", "LABELS", labels)
            c3d.add_parameter("SUBJECT", "VALUES", values)
            if units:
                c3d.add_parameter("SUBJECT", "UNITS", units)
        else:
            c3d.add_parameter("PROCESSING", "Bodymass", [values[0]])
            c3d.add_parameter("PROCESSING", "RLegLength", [values[1]])
            c3d.add_parameter("PROCESSING", "LLegLength", [values[2]])
        c3d.write(str(path))
    return path


@pytest.mark.parametrize(
    "group, values, units, shown",
    [
        ("SUBJECT", [MASS, RIGHT, LEFT], ["kg", "m", "m"], "SUBJECT:L_legLength 0.735 m"),
        ("SUBJECT", [MASS, RIGHT, LEFT], None, "and R_legLength 0.731 m"),  # m without UNITS
        ("SUBJECT", [MASS, 1e3 * RIGHT, 1e3 * LEFT], ["kg", "mm", "mm"], "L_legLength 735 mm"),
        ("PROCESSING", [MASS, 1e3 * RIGHT, 1e3 * LEFT], None, "PROCESSING:LLegLength 735 mm"),
    ],
)
def test_the_leg_length_of_the_file_in_its_units(made, tmp_path, group, values, units, shown):
    data = load(_c3d(tmp_path / "t.c3d", made, group, values, units), None, SPEED)
    assert data.leg_length == LEG == round((LEFT + RIGHT) / 2, 3)
    note = next(n for n in "; ".join(data.notes).split("; ") if n.startswith("leg length"))
    assert note.startswith("leg length 0.733 m, the mean of ") and shown in note
    assert note.endswith("the model's H (--height overrides)")
    assert sized(data, None, 0.22, False) == (data, LEG)
    assert sized(data, 0.9, 0.22, False)[1] == 0.9


def test_no_leg_length_or_an_unknown_unit_gives_the_default(made, tmp_path):
    for path in (
        _c3d(tmp_path / "plain.c3d", made),
        _c3d(tmp_path / "inch.c3d", made, "SUBJECT", [MASS, 28.8, 28.9], ["kg", "in", "in"]),
        _c3d(tmp_path / "huge.c3d", made, "SUBJECT", [MASS, RIGHT, 1e3 * LEFT]),  # m and mm
    ):
        data = load(path, MASS, SPEED)
        assert math.isnan(data.leg_length) and not any("leg length" in n for n in data.notes)
        assert sized(data, None, 0.22, False)[1] == DEFAULT_HEIGHT == 1.0


def test_a_fit_without_height_uses_the_files_and_finds_the_truth(made, tmp_path, capsys):
    """Fitted at the file's 0.733 m the noise-free trial gives back its gait's K and Theta
    (at H = 1 m the same trial fits K = 30.4 kN/m, Theta = 18.9 deg, Fy rms 4.9 % BW)."""
    path = _c3d(tmp_path / "t.c3d", made, "SUBJECT", [MASS, RIGHT, LEFT], ["kg", "m", "m"])
    plot = tmp_path / "f.png"
    argv = [str(path), "--speed", str(SPEED), "--radius", "0.22", "--no-intervals"]
    assert main([*argv, "--json", "--plot", str(plot), "--no-progress"]) == 0
    result = json.loads(capsys.readouterr().out)
    assert result["height"] == LEG
    assert result["stiffness"] == pytest.approx(TRUTH.stiffness, rel=1e-3)
    assert result["angle"] == pytest.approx(TRUTH.angle, abs=0.01)
    assert result["rms_fy_percent_bw"] < 0.05
    assert "; leg length 0.733 m, the mean of SUBJECT:" in " ".join(result["input_notes"])


def test_the_leg_length_survives_the_averaged_csv(made, tmp_path):
    data = load(_c3d(tmp_path / "t.c3d", made, "SUBJECT", [MASS, RIGHT, LEFT]), None, SPEED)
    data.to_csv(tmp_path / "avg.csv")
    again = load_averaged_csv(tmp_path / "avg.csv")
    assert again.leg_length == LEG
    assert again.notes == ("leg length 0.733 m from the header (--height overrides)",)
    text = (tmp_path / "avg.csv").read_text().replace("leg_length = 0.733", "leg_length = 1.8")
    (tmp_path / "tall.csv").write_text(text)
    with pytest.raises(DataError, match="header leg_length must lie in 0.2-1.5 m .* got 1.8"):
        load_averaged_csv(tmp_path / "tall.csv")


def test_the_shipped_trials_leg_lengths():
    """The Vicon trial's PROCESSING leg lengths (mm; data/README.md: 0.90 m) and, where the
    shared set is here, Schreiber & Moissenet's SUBJECT ones against their anthropometrics."""
    raw = ezc3d.c3d(str(ROOT / "data/gaitalytics-SI02/treadmill_events.c3d"))["parameters"]
    legs = [float(raw["PROCESSING"][k]["value"][0]) for k in ("LLegLength", "RLegLength")]
    data = load(ROOT / "data/gaitalytics-SI02/treadmill_events.c3d", 55.3, 1.08)
    assert data.leg_length == round(np.mean(legs) / 1e3, 3) == pytest.approx(0.90, abs=0.005)
    if not SHARED.is_dir():
        return
    with open(SHARED / "anthropometrics.csv") as table:
        subjects = {row["subjectID"]: row for row in csv.DictReader(table)}
    for path in sorted(SHARED.glob("*_C4_*.c3d")):
        row = subjects[path.name.split("_")[0]]
        stated = (float(row["leftLegLength"]) + float(row["rightLegLength"])) / 2
        leg, _ = _c3d_leg_length(ezc3d.c3d(str(path)))  # the parameters only: no plates read
        assert leg == pytest.approx(stated, abs=1e-3), path.name


def test_a_fixed_radius_outside_the_box_is_noted(made, tmp_path):
    data = load(_c3d(tmp_path / "t.c3d", made, "SUBJECT", [MASS, RIGHT, LEFT]), None, SPEED)
    assert sized(data, None, 0.22, False)[0].notes == data.notes  # 0.30 H: inside
    assert sized(data, None, 0.5, True)[0].notes == data.notes  # R is fitted in the box
    noted, height = sized(data, None, 0.3, False)  # the default R on a 0.733 m leg
    assert height == LEG and noted.notes[:-1] == data.notes
    assert noted.notes[-1] == (
        "R = 0.3 m is R / H = 0.41 at H = 0.733 m, outside the search box's 0-0.4 (the "
        "paper's adults); the spring's slack length H - R is 0.433 m"
    )


def test_a_batch_takes_the_manifest_then_the_command_line_then_the_file(made, tmp_path):
    """Heights per row: the manifest's, else --height, else the file's leg length, else 1 m,
    whatever the fit's status (a 3-point grid: most trials find no gait)."""
    folder = tmp_path / "trials"
    folder.mkdir()
    for name in ("a_listed", "b_legs"):
        _c3d(folder / f"{name}.c3d", made, "SUBJECT", [MASS, RIGHT, LEFT])
    _c3d(folder / "c_plain.c3d", made)
    (folder / "trials.csv").write_text(
        f"file,mass,height\na_listed.c3d,,0.95\nc_plain.c3d,{MASS},\n"
    )
    quick = ["--speed", str(SPEED), "--grid", "3", "--no-intervals", "--no-progress"]
    heights = {}
    for extra in ([], ["--height", "0.9"]):
        out = tmp_path / f"r{len(extra)}.csv"
        assert main([str(folder), "--out", str(out), *quick, *extra]) == 0
        table = pd.read_csv(out)
        heights[len(extra)] = dict(zip(table["file"].map(lambda f: Path(f).stem), table["height"]))
        notes = dict(zip(table["file"].map(lambda f: Path(f).stem), table["input_notes"]))
        assert "leg length 0.733 m" in notes["b_legs"]  # rows come in the order fits end
    assert heights[0] == {"a_listed": 0.95, "b_legs": LEG, "c_plain": 1.0}
    assert heights[2] == {"a_listed": 0.95, "b_legs": 0.9, "c_plain": 0.9}
