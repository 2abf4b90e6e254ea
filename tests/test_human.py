"""Loading measured walking: the two shipped real trials, the averaged CSV, and bad files."""

import math

import numpy as np
import pytest

from rollerwalk.data.averaged_csv import load_averaged_csv
from rollerwalk.data.force_table import load_force_table
from rollerwalk.data.gait_data import CSV_MAGIC, PERCENT
from rollerwalk.data.inputs import DataError
from rollerwalk.data.loader import load
from rollerwalk.data.shipped import BY_LABEL

SI02, GATK7 = BY_LABEL["gaitalytics-SI02"], BY_LABEL["gatk-subject7"]  # the shipped trials
C3D = SI02.file
GATK = GATK7.file


@pytest.fixture(scope="module")
def c3d_data():
    pytest.importorskip("ezc3d")
    return load(C3D, body_mass=SI02.mass, speed=SI02.speed)


def test_c3d_keeps_only_stances_wholly_on_one_plate(c3d_data):
    """The file has 20 complete stances by its events; most cross onto the other belt."""
    assert 3 <= c3d_data.n_stances < 20


def test_c3d_forces_look_like_walking(c3d_data):
    """Normalised to body weight: double-hump Fy near 1.1 BW, braking then propulsion."""
    assert 0.9 < c3d_data.fy_mean.max() < 1.4
    early, late = c3d_data.fx_mean[5:20].mean(), c3d_data.fx_mean[80:95].mean()
    assert early < 0 < late
    assert c3d_data.fy_mean[0] < 0.2 and c3d_data.fy_mean[-1] < 0.2


def test_c3d_gait_measures(c3d_data):
    """Cadence and stance time from the foot events; step length = speed / cadence (treadmill)."""
    assert 1.5 < c3d_data.cadence < 2.1 and c3d_data.cadence_sd > 0
    assert c3d_data.step_length == pytest.approx(1.08 / c3d_data.cadence, rel=0.02)
    assert 0.55 < c3d_data.stance_time < 0.9
    assert 0.1 < c3d_data.cop_excursion < 0.4


def test_force_table_gatk():
    data = load(GATK, body_mass=GATK7.mass, speed=GATK7.speed)
    assert data.n_stances == 2
    assert 0.9 < data.fy_mean.max() < 1.4 and data.fx_mean[5:20].mean() < 0
    assert math.isnan(data.cadence_sd)  # one step time: no spread to estimate


def test_averaged_csv_round_trip(tmp_path):
    data = load(GATK, body_mass=GATK7.mass, speed=GATK7.speed)
    data.to_csv(tmp_path / "avg.csv")
    back = load(tmp_path / "avg.csv")
    assert (tmp_path / "avg.csv").read_text().startswith(CSV_MAGIC)
    np.testing.assert_allclose(back.fy_mean, data.fy_mean, atol=1e-5)
    assert back.speed == data.speed and back.cadence == pytest.approx(data.cadence)


def test_missing_plates(tmp_path):
    ezc3d = pytest.importorskip("ezc3d")
    markers_only = ezc3d.c3d()
    markers_only["parameters"]["POINT"]["RATE"]["value"] = [100]
    markers_only["parameters"]["POINT"]["LABELS"]["value"] = ("marker",)
    markers_only["data"]["points"] = np.ones((4, 1, 50))
    path = tmp_path / "noplates.c3d"
    markers_only.write(str(path))
    with pytest.raises(DataError, match="no force plates"):
        load(path, 60, 1.0)


def test_wrong_units_force_table(tmp_path):
    """Forces in kN (or a wrong body mass) are caught by the body-weight plausibility check."""
    lines = GATK.read_text().splitlines()
    header, rows = lines[0], [line.split("\t") for line in lines[1:]]
    scaled = [
        "\t".join(r[:13] + [f"{float(r[13]) / 1000}", f"{float(r[14]) / 1000}", r[15]])
        for r in rows
    ]
    path = tmp_path / "kN.txt"
    path.write_text("\n".join([header] + scaled))
    with pytest.raises(DataError, match="wrong units"):
        load_force_table(path, GATK7.mass, GATK7.speed)


def test_no_stances_found(tmp_path):
    """A plate loaded the whole time (standing) has no complete stance."""
    t = np.arange(0, 3, 0.01)
    path = tmp_path / "standing.txt"
    path.write_text(
        "TimeStamp FP2.ForX FP2.ForY\n" + "\n".join(f"{a} 0 {600 + 10 * np.sin(a)}" for a in t)
    )
    with pytest.raises(DataError, match="no usable stance"):
        load_force_table(path, 61, 1.0)


def test_averaged_csv_in_newtons_is_refused(tmp_path):
    path = tmp_path / "newtons.csv"
    rows = "\n".join(f"{p},0,0.02,{700 * np.sin(np.pi * p / 100)},20" for p in PERCENT)
    path.write_text(
        f"{CSV_MAGIC}\n# speed = 1.3\n# cadence = 1.8\n# cadence_sd = 0.1\n"
        f"# step_length = 0.7\n# step_length_sd = 0.05\n"
        f"percent_stance,fx_mean_bw,fx_sd_bw,fy_mean_bw,fy_sd_bw\n{rows}\n"
    )
    with pytest.raises(DataError, match="body weights, not newtons"):
        load_averaged_csv(path)


@pytest.mark.parametrize(
    "text, fragment",
    [
        ("", "the file is empty"),
        ("a,b\n1,2\n", "not a rollerwalk gait CSV"),
        (f"{CSV_MAGIC}\n# speed = 1.3\n", "header lacks"),
    ],
)
def test_malformed_csv(tmp_path, text, fragment):
    path = tmp_path / "bad.csv"
    path.write_text(text)
    with pytest.raises(DataError, match=fragment):
        load_averaged_csv(path)
