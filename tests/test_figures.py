"""`make figures` end to end: every figure, its data, table1.md and the results summary."""

import subprocess
import sys

import pandas as pd

EXPECTED = ["fig3_energy", "fig4_radius", "fig5_map", "stability_map", "fig6_stiffness",
            "fig6_angle", "fig7_table1"]


def test_figures_pipeline(tmp_path):
    out, results = tmp_path / "figures", tmp_path / "results.md"
    subprocess.run([sys.executable, "-m", "rollerwalk.figures", "--out", str(out), "--results",
                    str(results)], check=True, capture_output=True, timeout=900)
    for name in EXPECTED:
        assert (out / f"{name}.png").stat().st_size > 20_000, name
    table = pd.read_csv(out / "fig5_map.csv")
    assert len(table) == 3600 and table["index"].is_unique
    assert 0.3 < table["converged"].mean() < 1.0
    assert "rollerwalk" in (out / "table1.md").read_text()
    text = results.read_text()
    assert "Table 1" in text and "limit cycles at" in text
