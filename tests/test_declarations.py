"""The parameter declarations (derive/layout.py, read through rollerwalk.model.declarations)
are what the checks, defaults, the explorer and the CLI use: each declared bound holds at the
bound and one ulp either side with a one-line message naming the parameter, bound and unit;
the declared defaults are Table 1's preferred gait (Whittington & Thelen 2009, Table 1, 100 %
row: R 0.3 m, K 22 kN/m, Theta 25.25 deg, 1.35 m/s); and the shipped trials are files of
this clone."""

import dataclasses
import math
from pathlib import Path

import pytest

from derive import layout
from rollerwalk.cli.shoot import build_parser as shoot_parser
from rollerwalk.cli.sweep import build_parser as sweep_parser
from rollerwalk.data.shipped import TRIALS
from rollerwalk.explore.view import INPUTS as EXPLORER_INPUTS
from rollerwalk.generated import layout as lay
from rollerwalk.model import paper
from rollerwalk.model.declarations import INPUTS, PARAMETERS, SPEED
from rollerwalk.model.parameters import ModelParameters, ParameterError, check_speed

ROOT = Path(__file__).resolve().parents[1]


def test_every_field_is_declared_once_and_in_p_order():
    fields = {f.name for f in dataclasses.fields(ModelParameters)}
    assert fields == set(PARAMETERS)
    assert [d.index for d in PARAMETERS.values()] == list(range(lay.N_PARAMS))
    assert tuple(PARAMETERS) == tuple(q.field for q in layout.PARAMETERS)
    # the flat array puts each field at its declared place, the angle in radians
    values = {name: PARAMETERS[name].default + 0.001 * (i + 1) for i, name in enumerate(fields)}
    p = ModelParameters(**values).to_array()
    for name, declared in PARAMETERS.items():
        want = math.radians(values[name]) if declared.unit == "deg" else values[name]
        assert p[declared.index] == want, name


def test_defaults_are_table1_preferred_gait():
    """derive/layout.py (the physics layer cannot import the paper's table) and
    rollerwalk/model/paper.py must name the same preferred gait."""
    defaults = ModelParameters()
    for name, value in paper.PREFERRED_PARAMETERS.items():
        assert getattr(defaults, name) == value, name
    assert SPEED.default == paper.PREFERRED_SPEED == 1.35
    # the SI default of p is the shown default converted (radians for the angle)
    assert lay.PARAM_DEFAULTS[lay.P_THETA] == math.radians(PARAMETERS["angle"].default)
    assert PARAMETERS["angle"].default == 25.25


def _bounds():
    for declared in PARAMETERS.values():
        for bound, closed, side in (
            (declared.low, declared.low_closed, -1),
            (declared.high, declared.high_closed, +1),
        ):
            if bound is not None:
                yield pytest.param(declared, bound, closed, side, id=f"{declared.field}{side:+d}")


@pytest.mark.parametrize(("declared", "bound", "closed", "side"), list(_bounds()))
def test_each_declared_bound_is_the_checked_one(declared, bound, closed, side):
    """Inside by one ulp: accepted; the bound itself: as declared; outside by one ulp: one
    line naming the parameter, its domain and unit."""
    inside = math.nextafter(bound, -side * math.inf)
    outside = math.nextafter(bound, side * math.inf)
    # companions that keep the relations (R < H, K H / (M g) bounded) at a tiny M, g or H
    companions = {
        k: v for k, v in dict(radius=0.0, stiffness=5e-324).items() if k != declared.field
    }

    def made(value):
        return ModelParameters(**companions, **{declared.field: value})

    made(inside)
    for value, accepted in ((bound, closed), (outside, False)):
        if accepted:
            made(value)
            continue
        with pytest.raises(ParameterError) as refused:
            made(value)
        message = str(refused.value)
        assert "\n" not in message
        assert message == f"{declared.field} must be {declared.domain}, got {value!r}"
        assert f"{bound:g}" in message and f" {declared.unit}, got " in message


def test_speed_bound_is_declared():
    check_speed(math.nextafter(0.0, 1.0))
    with pytest.raises(ParameterError, match=r"^speed must be > 0 m/s, got 0\.0$"):
        check_speed(0.0)


def test_explorer_accepts_only_inside_the_declared_domain():
    """The explorer's own range (a solve under a second) lies inside the model's domain, and
    its labels, units and defaults are the declared ones."""
    assert set(EXPLORER_INPUTS) <= set(INPUTS)
    for name, spec in EXPLORER_INPUTS.items():
        declared = INPUTS[name]
        assert declared.contains(spec.low) and declared.contains(spec.high), name
        assert spec.start <= spec.default <= spec.end
        assert (spec.label, spec.unit, spec.default) == (
            declared.title,
            declared.unit,
            declared.default,
        )


@pytest.mark.parametrize("build", [shoot_parser, sweep_parser])
def test_cli_options_take_the_declared_defaults_and_say_the_unit(build):
    parser = build()
    actions = {a.dest: a for a in parser._actions}
    for name, declared in INPUTS.items():
        action = actions[name]
        default = action.default[0] if isinstance(action.default, tuple) else action.default
        assert default == declared.default, name
        assert declared.unit in action.help and declared.symbol in action.help, name


def test_shipped_trials_are_files_of_this_clone():
    assert len({t.label for t in TRIALS}) == len(TRIALS)
    for trial in TRIALS:
        assert trial.file.is_file() and trial.file == ROOT / trial.path
        assert trial.label == Path(trial.path).parent.name
        assert trial.mass > 0 and trial.speed > 0


def test_paper_rms_errors_read_as_printed():
    """Table 1's rms errors (% BW), slow / preferred / fast, as the paper's text gives the
    slow row (Fx 2.8, Fy 6.7)."""
    assert paper.rms_text("fx") == "2.8 / 4.1 / 5.5"
    assert paper.rms_text("fy") == "6.7 / 10.8 / 19.3"
