"""`make figures` end to end: every figure, its data, table1.md and the results summary."""

import json
import sys
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
from conftest import run_together

EXPECTED = [
    "fig3_energy",
    "fig4_radius",
    "fig5_map",
    "stability_map",
    "fig6_stiffness",
    "fig6_angle",
    "fig7_table1",
    "fig_retraction_family",
    "fig_retraction_map",
    "table1_residual",
    "table1_residual_forces",
]
COMMITTED = Path(__file__).resolve().parent.parent / "figures"
#: Two correct solves of one gait agree to the shooter's tolerance (|r| < 1e-9): gait measures
#: and curves to far better than 1e-6 of their range, Floquet multipliers to ~3e-5 where the
#: family is sensitive (measured between solver versions).  The search path itself (iteration
#: counts, the closest attempt where there is no gait) may differ and is not compared.
MEASURE_TOL, MULTIPLIER_TOL = 1e-6, 1e-3
NOT_COMPARED = ["residual_norm", "iterations"]


@run_together("figures")
def _figures(folder):
    out, results = folder / "figures", folder / "results.md"
    args = [
        sys.executable,
        "-m",
        "rollerwalk.figures",
        "--out",
        str(out),
        "--results",
        str(results),
        "--boundaries",
        str(COMMITTED / "boundaries.json"),
    ]
    return dict(args=args, capture_output=True, timeout=900)


@pytest.mark.slow
@pytest.mark.together("figures")
def test_figures_pipeline(together):
    together.done.check_returncode()
    out, results = together.folder / "figures", together.folder / "results.md"
    for name in EXPECTED:
        assert (out / f"{name}.png").stat().st_size > 20_000, name
    table = pd.read_csv(out / "fig5_map.csv")
    assert len(table) == 3600 and table["index"].is_unique
    assert 0.3 < table["converged"].mean() < 1.0
    assert "rollerwalk" in (out / "table1.md").read_text()
    text = results.read_text()
    assert "Table 1" in text and "limit cycles at" in text
    assert "Swing-leg retraction" in text and "heel-strike hypothesis" in text
    assert "slowest stable run, traced" in text and "The low-K crack" in text
    assert "The residual: what could close it" in text
    family = pd.read_csv(out / "fig_retraction_family.csv")
    # every member of a family keeps its Table 1 orbit (massless limbs), to the shooter's tolerance
    assert family["orbit_difference"].max() < 1e-9
    assert_committed_data_current(out)
    assert_residual_study_current(out)


def assert_residual_study_current(fresh: Path):
    """The committed Table 1 residual study (figures/table1_residual.json) has the fresh
    run's fitted values, shared values and misfits, to MEASURE_TOL relative."""
    name = "table1_residual.json"
    old, new = (json.loads((folder / name).read_text()) for folder in (COMMITTED, fresh))
    for h_old, h_new in zip(old["hypotheses"], new["hypotheses"], strict=True):
        pairs = [(r["fit"], s["fit"]) for r, s in zip(h_old["rows"], h_new["rows"], strict=True)]
        if h_old["shared"]:
            pairs.append((h_old["shared_fit"], h_new["shared_fit"]))
        for a, b in pairs:
            assert (a is None) == (b is None), h_old["key"]
            for key in (
                () if a is None else ("value", "d_cadence" if "d_cadence" in a else "misfit")
            ):
                assert b[key] == pytest.approx(a[key], rel=MEASURE_TOL, abs=1e-9), (
                    h_old["key"],
                    key,
                )


def assert_committed_data_current(fresh: Path):
    """Every CSV in figures/ matches a fresh `make figures` (same points, same gaits found)."""
    committed = sorted(COMMITTED.glob("*.csv"))
    assert committed
    for path in committed:
        old, new = pd.read_csv(path), pd.read_csv(fresh / path.name)
        assert list(new.columns) == list(old.columns) and len(new) == len(old), path.name
        rows = np.ones(len(old), dtype=bool)
        if "converged" in old:
            assert (new["converged"] == old["converged"]).all(), path.name
            assert (new["failure"].fillna("") == old["failure"].fillna("")).all(), path.name
            rows = old["converged"].to_numpy(bool)
        for column in old.select_dtypes("number").columns.difference(NOT_COMPARED):
            a, b = old.loc[rows, column].to_numpy(float), new.loc[rows, column].to_numpy(float)
            tol = (
                MULTIPLIER_TOL
                if "multiplier" in column
                else MEASURE_TOL * max(np.nanmax(np.abs(a), initial=0.0), 1e-12)
            )
            np.testing.assert_allclose(
                b,
                a,
                rtol=0,
                atol=tol,
                err_msg=f"{path.name}: {column} "
                "differs from a fresh `make figures`; regenerate figures/",
            )
