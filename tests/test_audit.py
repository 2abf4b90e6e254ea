"""Each verdict of the audit (docs/audit.md), asserted with the reason it holds."""

import json
import sys

import pytest
import sympy as sp
from conftest import run_together

from derive import printed as P
from derive.audit import PROSE_ERRORS, audit_markdown
from derive.dimensions import DimensionMismatch, consistent, dimension
from derive.kinematics import lagrangian, potential_energy
from derive.symbols import M, R, g

EQUATIONS = (
    ["Eq. 1", "Eq. 2", "Eq. 3", "Eq. 4"]
    + [f"A.{i}" for i in range(1, 11)]
    + [f"B.{i}" for i in range(1, 6)]
)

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
def findings(audit_findings):
    return audit_findings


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
    """Printed A.4 - (T - V) = 2 (V - M g R): every potential term but -M g R flips its sign."""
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


@pytest.mark.slow
@run_together("audit-json")
def _audit_json(folder):
    args = [sys.executable, "-m", "derive", "audit", "--json"]
    return dict(args=args, capture_output=True, text=True, timeout=300)


@pytest.mark.together("audit-json")
def test_json_command_output(together):
    out = together.done
    out.check_returncode()
    records = json.loads(out.stdout)
    assert [r["equation"] for r in records] == EQUATIONS
    for r in records:
        assert set(r) == {"equation", "verdict", "dimensionally_consistent", "difference", "note"}
        assert r["verdict"] in ("matches", "differs")
        assert isinstance(r["dimensionally_consistent"], bool)
        assert (r["difference"] == "") == (r["verdict"] == "matches")


def test_each_prose_error_is_backed_by_the_model(findings):
    """Every listed prose error states a fact of the model; each is checked here against the
    derivation itself, not against the report's own strings."""
    import sympy as sp

    from derive import kernels, layout
    from derive.kinematics import mass_position
    from derive.symbols import TRAILING

    checks = {
        # theta1 is an angle, its rate is the angular velocity
        "After Eq. A.2": lambda: dimension(TRAILING.theta) != dimension(TRAILING.theta_dot),
        # theta(0) = 0 is fixed by the upright start; the matched states are the rates
        "Methods, limit-cycle conditions": lambda: (
            kernels.upright_start()[0] == 0
            and [q.name for q in layout.UNKNOWNS] == ["L", "theta_dot"]
            and "theta" not in [q.name for q in layout.RESIDUALS]
        ),
        # d/dt of Eq. 2 has a velocity-product term: q2'' - J q1'' is not identically zero
        "Before Eq. 3": lambda: findings["Eq. 3"].verdict == "differs",
        # at fixed speed and stiffness a larger impact angle lowers cadence (the Discussion
        # says it raises it)
        "Discussion, speed modulation": lambda: _cadence(26.0) < _cadence(24.0),
        # L_i is the spring length: the upright mass height is L + R, not L
        "Nomenclature": lambda: (
            sp.simplify(mass_position(TRAILING)[1].subs(TRAILING.theta, 0) - (TRAILING.L + R)) == 0
        ),
    }
    assert sorted(checks) == sorted(where for where, _, _ in PROSE_ERRORS)
    failed = [where for where, check in checks.items() if not check()]
    assert not failed, failed
    report = audit_markdown(list(findings.values()))
    assert all(f"| {where} |" in report for where in checks)


def _cadence(angle: float) -> float:
    from rollerwalk import ModelParameters, solve

    gait = solve(ModelParameters(radius=0.3, stiffness=22000.0, angle=angle), 1.35, dt_out=0)
    assert gait.converged, gait.failure_message
    return gait.cadence
