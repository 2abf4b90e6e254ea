"""docs/equations.md stays true: every name in its equation trail exists, every numbered
equation of the paper has a row, and the verdict column equals the audit's."""

import importlib
import re
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
DOC = (ROOT / "docs" / "equations.md").read_text()
NAME = re.compile(r"`((?:derive|generated|rollerwalk)\.[\w.]+|tests/\w+\.py::\w+)`")
NUMBERED = re.compile(r"^\| (Eq\. \d|[AB]\.\d+) \|", re.M)


def _resolve(dotted: str):
    if dotted.startswith("generated."):
        dotted = "rollerwalk." + dotted
    parts = dotted.split(".")
    for split in range(len(parts), 0, -1):
        try:
            obj = importlib.import_module(".".join(parts[:split]))
        except ModuleNotFoundError:
            continue
        for attribute in parts[split:]:
            obj = getattr(obj, attribute)
        return obj
    raise ModuleNotFoundError(dotted)


NAMES = sorted(set(NAME.findall(DOC)))


def test_the_table_names_code_and_tests():
    assert len(NAMES) > 60
    assert any(n.startswith("generated.") for n in NAMES)
    assert any(n.startswith("tests/") for n in NAMES)


@pytest.mark.parametrize("name", NAMES)
def test_every_name_exists(name):
    if "::" in name:
        path, test = name.split("::")
        assert re.search(rf"^def {test}\(", (ROOT / path).read_text(), re.M), name
    else:
        _resolve(name)


def test_every_printed_equation_has_a_row_with_the_audit_verdict(audit_findings):
    rows = {
        m.group(1): line
        for m in NUMBERED.finditer(DOC)
        for line in [DOC[m.start() : DOC.index("\n", m.start())]]
    }
    verdicts = {equation: f.verdict for equation, f in audit_findings.items()}
    assert sorted(rows) == sorted(verdicts)
    for equation, line in rows.items():
        assert line.rstrip().endswith(f"| {verdicts[equation]} |"), equation
