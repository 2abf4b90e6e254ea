"""Each verdict of the audit (docs/audit.md), asserted with the reason it holds."""

import json
import subprocess
import sys

import pytest
import sympy as sp

from derive import printed as P
from derive.audit import PROSE_ERRORS, audit_markdown, run_audit
from derive.dimensions import DimensionMismatch, consistent, dimension
from derive.kinematics import lagrangian, potential_energy
from derive.symbols import M, R, g

EQUATIONS = (["Eq. 1", "Eq. 2", "Eq. 3", "Eq. 4"] + [f"A.{i}" for i in range(1, 11)]
             + [f"B.{i}" for i in range(1, 6)])

#: Why each printed equation matches the derivation.
MATCH_REASONS = {
    "Eq. 1": "mass-matrix form of the Euler-Lagrange equations A.9/A.10",
    "Eq. 2": "Jacobian of the differentiated position constraint",
    "Eq. 4": "kinetic + spring + gravitational energy",
    "A.1": "potential of two springs and gravity",
    "A.2": "mass velocity resolved along the limb frame",
    "A.3": "kinetic energy of the point mass",
    "A.5": "dL2/dL1 from the closed loop",
    "A.6": "dL2/dtheta1 from the closed loop",
    "A.7": "chain-rule Euler-Lagrange = Newton projected on dr/dL1",
    "A.8": "chain-rule Euler-Lagrange = Newton projected on dr/dtheta1",
    "A.9": "L1 equation of motion",
    "A.10": "theta1 equation of motion",
    "B.1": "reaction along COP -> mass",
    "B.2": "axial spring force",
    "B.3": "perpendicular component of the two-force-member reaction",
    "B.4": "fore-aft reaction for a compressed spring",
    "B.5": "vertical reaction for a compressed spring",
}


@pytest.fixture(scope="module")
def findings():
    return {f.equation: f for f in run_audit()}


def test_every_numbered_equation_is_audited(findings):
    assert list(findings) == EQUATIONS


@pytest.mark.parametrize("equation", sorted(MATCH_REASONS))
def test_matching_equations(findings, equation):
    f = findings[equation]
    assert f.verdict == "matches", (equation, MATCH_REASONS[equation], f.evidence)
    assert f.dimensionally_consistent and f.difference == ""


def test_eq3_differs_and_is_dimensionally_inconsistent(findings):
    """Eq. 3's (1, 2) entry times theta1'' has units m^3/s^2 where L2'' has m/s^2, and the
    printed matrix has no R although Eq. 2 does: it cannot be the derivative of Eq. 2."""
    f = findings["Eq. 3"]
    assert f.verdict == "differs" and not f.dimensionally_consistent
    assert tuple(dimension(P.EQ3_MATRIX[0, 1] * P.th1dd)) == (0, 3, -2)
    assert R not in P.EQ3_MATRIX.free_symbols
    assert "velocity-product" in f.note and f.impact


def test_a4_sign_error_is_exactly_twice_the_potential(findings):
    """Printed A.4 - (T - V) = 2 (V - M g R): every potential term but -M g R has its sign flipped."""
    f = findings["A.4"]
    assert f.verdict == "differs" and f.dimensionally_consistent
    assert sp.expand(P.A4_RHS - lagrangian() - 2 * (potential_energy() - M * g * R)) == 0
    assert "does not propagate" in f.note


def test_dimension_checker_rejects_and_accepts():
    with pytest.raises(DimensionMismatch):
        dimension(P.L1 + P.th1d)
    with pytest.raises(DimensionMismatch):
        dimension(sp.sin(P.L1))
    assert consistent(P.A1_RHS) == (True, "")


def test_json_command_output():
    out = subprocess.run([sys.executable, "-m", "derive", "audit", "--json"], capture_output=True,
                         text=True, check=True, timeout=300)
    records = json.loads(out.stdout)
    assert [r["equation"] for r in records] == EQUATIONS
    for r in records:
        assert set(r) == {"equation", "verdict", "dimensionally_consistent", "difference", "note"}
        assert r["verdict"] in ("matches", "differs")
        assert isinstance(r["dimensionally_consistent"], bool)
        assert (r["difference"] == "") == (r["verdict"] == "matches")


def test_report_lists_prose_errors(findings):
    report = audit_markdown(list(findings.values()))
    for where, _, _ in PROSE_ERRORS:
        assert where in report
    assert "theta1_dot(0)" in report     # the missing dots in the limit-cycle conditions
