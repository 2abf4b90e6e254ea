"""Fits a lab can trust on its own files (issue 14, item 1): up and forward read from the
forces, an OpenSim ground-reaction file, and what each loader assumed.

The shipped C3D (forward = -y, up = +z) is the reference: its lab frame rotated, or its forces
written as an OpenSim .mot in another frame (forward = +x, y up, two plates), must give the
same ensemble, sample for sample (rotations by axis permutations and sign flips are exact).
"""

import numpy as np
import pytest

from rollerwalk.data.c3d import _c3d_events
from rollerwalk.data.frames import FrameError, detect_frame, parse_direction
from rollerwalk.data.inputs import DataError
from rollerwalk.data.loader import load
from rollerwalk.data.shipped import BY_LABEL
from rollerwalk.data.stances import oriented

SI02 = BY_LABEL["gaitalytics-SI02"]  # a shipped trial
C3D = SI02.file
MASS, SPEED = SI02.mass, SI02.speed


@pytest.fixture(scope="module")
def raw():
    """(rate, per-plate (3, n) forces in N, COPs in m, events) of the shipped C3D."""
    ezc3d = pytest.importorskip("ezc3d")
    c3d = ezc3d.c3d(str(C3D), extract_forceplat_data=True)
    plates = c3d["data"]["platform"]
    rate = float(c3d["header"]["analogs"]["frame_rate"])
    forces = [np.asarray(p["force"], dtype=float) for p in plates]
    cops = [np.asarray(p["center_of_pressure"], dtype=float) * 1e-3 for p in plates]
    start = c3d["header"]["points"]["first_frame"] / float(c3d["header"]["points"]["frame_rate"])
    events = [(t - start, side, kind) for t, side, kind in _c3d_events(c3d)]
    return rate, forces, cops, events


def _to_opensim(vectors):
    """Lab vectors of the C3D (forward -y, up +z) in a frame with forward +x, up +y."""
    x, y, z = vectors
    return np.array([-y, z, x])


def _rotated(raw, rotation):
    """The shipped trial's ensemble with every lab vector rotated by ``rotation``."""
    rate, forces, cops, events = raw
    return oriented(
        "rotated",
        rate,
        [rotation(f) for f in forces],
        [rotation(c) for c in cops],
        events,
        MASS,
        SPEED,
        None,
        "units: N, m",
    )


def test_the_shipped_frame_is_found():
    data = load(C3D, MASS, SPEED)
    assert data.notes[0] == "frame: up = +z, forward = -y (detected)"
    assert any(n.startswith("5 stances kept") for n in data.notes)


@pytest.mark.parametrize(
    "rotation",
    [
        lambda v: np.array([v[1], v[0], v[2]]),  # x <-> y: forward = -x
        lambda v: np.array([-v[0], -v[1], v[2]]),  # half turn about the vertical: forward = +y
        _to_opensim,  # forward = +x, y up
        lambda v: np.array([v[0], -v[2], -v[1]]),  # up = -y, forward = +z
    ],
)
def test_a_rotated_lab_frame_gives_the_same_ensemble(raw, rotation):
    want = load(C3D, MASS, SPEED)
    got = _rotated(raw, rotation)
    for name in ("fx_mean", "fx_sd", "fy_mean", "fy_sd"):
        assert np.array_equal(getattr(got, name), getattr(want, name)), name
    assert (got.cadence, got.step_length, got.cop_excursion) == (
        want.cadence,
        want.step_length,
        want.cop_excursion,
    )


def _write_mot(path, rate, forces, cops):
    n = forces[0].shape[1]
    names = ["time"]
    columns = [np.arange(n) / rate]
    for k, (f, c) in enumerate(zip(forces, cops), start=1):
        f, c = _to_opensim(f), _to_opensim(c)
        names += [f"{k}_ground_force_v{a}" for a in "xyz"] + [
            f"{k}_ground_force_p{a}" for a in "xyz"
        ]
        columns += [*f, *c]
    header = (
        f"ground reactions\nversion=1\nnRows={n}\nnColumns={len(names)}\ninDegrees=yes\nendheader\n"
    )
    body = "\n".join("\t".join(f"{v:.17g}" for v in row) for row in np.array(columns).T)
    path.write_text(header + "\t".join(names) + "\n" + body + "\n")


def test_an_opensim_mot_in_another_frame_gives_the_same_ensemble(raw, tmp_path):
    rate, forces, cops, _ = raw
    mot = tmp_path / "trial.mot"
    _write_mot(mot, rate, forces, cops)
    got = load(mot, MASS, SPEED)
    # a .mot has no foot events: compare with the C3D's forces read without them
    want = oriented("c3d", rate, forces, cops, [], MASS, SPEED, None, "units: N, m")
    np.testing.assert_allclose(got.fy_mean, want.fy_mean, rtol=0, atol=1e-12)
    np.testing.assert_allclose(got.fx_mean, want.fx_mean, rtol=0, atol=1e-12)
    assert got.n_stances == want.n_stances > 0
    assert got.notes[0] == "frame: up = +y, forward = +x (detected)"
    assert "plates used" in got.notes[2]


def test_forward_override_and_its_mistakes(raw, tmp_path):
    assert load(C3D, MASS, SPEED, forward="-y").notes[0] == "frame: up = +z, forward = -y (given)"
    with pytest.raises(DataError, match="looks flipped"):
        load(C3D, MASS, SPEED, forward="+y")
    with pytest.raises(DataError, match="is the vertical axis"):
        load(C3D, MASS, SPEED, forward="z")
    with pytest.raises(FrameError, match="a direction is"):
        parse_direction("north")


def test_bad_opensim_files_are_refused(tmp_path):
    no_header = tmp_path / "a.mot"
    no_header.write_text("time\tground_force_vx\n0\t1\n")
    with pytest.raises(DataError, match="no 'endheader' line"):
        load(no_header, MASS, SPEED)
    no_forces = tmp_path / "b.sto"
    no_forces.write_text("x\nendheader\ntime\tknee_angle\n" + "0\t1\n" * 20)
    with pytest.raises(DataError, match="ground_force_vx/vy/vz"):
        load(no_forces, MASS, SPEED)
    with pytest.raises(DataError, match="needs --mass"):
        load(no_forces)


def test_the_frame_of_synthetic_forces():
    """Up carries the weight; forward brakes then propels; the lateral force is smaller."""
    t = np.linspace(0, 1, 500)
    stance = np.sin(np.pi * t)
    fore_aft = -0.2 * np.sin(2 * np.pi * t)  # braking first, forward positive
    lateral = 0.05 * np.sin(np.pi * t)
    forces = [np.array([lateral, -fore_aft, 800 * stance])]  # forward = -y, up = +z
    frame = detect_frame(forces)
    assert (frame.up.name, frame.forward.name) == ("+z", "-y")


def test_cli_fit_says_what_it_assumed(tmp_path):
    import subprocess
    import sys

    def fit_c3d(*more):
        command = [sys.executable, "-m", "rollerwalk.fit", str(C3D), "--mass", str(MASS)]
        command += ["--speed", str(SPEED), *more]
        return subprocess.run(command, capture_output=True, text=True)

    plot = str(tmp_path / "f.png")
    out = fit_c3d("--grid", "3", "--refinement", "nelder-mead", "--height", "1", "--plot", plot)
    assert out.returncode == 1  # no 3 x 3 grid gait in the band: what was read is still said
    assert "input: frame: up = +z, forward = -y (detected)" in out.stderr
    bad = fit_c3d("--forward", "+y")
    assert bad.returncode == 2 and "looks flipped" in bad.stderr.strip().splitlines()[-1]


def test_without_events_the_force_rules_keep_the_events_stances(raw):
    """Read without its foot events, the trial's contacts are judged by the forces alone
    (duration like the median contact, no other plate loaded mid-stance): every stance the
    events keep is kept, and the contacts where two feet merged on one plate or a foot
    crossed plates are rejected with their reason."""
    rate, forces, cops, events = raw
    with_events = oriented("c3d", rate, forces, cops, events, MASS, SPEED, None, "units")
    without = oriented("c3d", rate, forces, cops, [], MASS, SPEED, None, "units")
    kept = lambda d: {tuple(c) for c in np.round(d.fy_stances, 12)}  # noqa: E731
    assert kept(with_events) <= kept(without)
    assert without.n_stances <= with_events.n_stances + 2
    assert "lasted unlike a stance" in without.notes[-1]
    assert "crossed onto another plate" in without.notes[-1]
    assert without.cadence == pytest.approx(with_events.cadence, rel=0.01)


def test_a_rotated_lab_frame_gets_the_same_fit(raw):
    """The issue's check end to end: the shipped trial with its lab frame turned (forward = +x,
    y up) is fitted to the same parameters and rms errors as the file itself."""
    from rollerwalk.data.fit import fit

    want = fit(load(C3D, MASS, SPEED), intervals=False)
    got = fit(_rotated(raw, _to_opensim), intervals=False)
    assert (got.params.stiffness, got.params.angle) == (want.params.stiffness, want.params.angle)
    assert got.rms_fy_percent_bw == want.rms_fy_percent_bw
