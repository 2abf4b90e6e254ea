"""Generated code and the audit report are exactly what the symbolic model renders today.

`make check` runs this module; `make derive` rewrites generated/ and docs/audit.md on purpose.
"""

import os
import shutil
import sys

import pytest
from conftest import run_together

from derive.audit import audit_markdown
from derive.codegen import GENERATED, ROOT, clear_numba_caches, render_all, stale_diff, stale_files


@pytest.fixture(scope="module")
def rendered():
    """render_all() once for the module (each call re-prints every kernel)."""
    return render_all()


def test_generated_matches_symbolic_model(rendered):
    assert stale_files(GENERATED, rendered) == [], (
        "generated/ is stale: run `make derive`\n" + stale_diff(GENERATED, rendered)
    )


def test_audit_report_is_fresh(audit_findings):
    assert (ROOT / "docs" / "audit.md").read_text() == audit_markdown(
        list(audit_findings.values())
    ), "docs/audit.md is stale: run `make derive`"


def test_hand_edit_is_caught(tmp_path, rendered):
    copy = tmp_path / "generated"
    shutil.copytree(GENERATED, copy, ignore=shutil.ignore_patterns("__pycache__"))
    target = copy / "single_support.py"
    target.write_text(target.read_text().replace("out[0] = theta_dot", "out[0] = 1.01*theta_dot"))
    assert stale_files(copy, rendered) == ["single_support.py"]
    diff = stale_diff(copy, rendered)
    assert "-    out[0] = 1.01*theta_dot" in diff and "+    out[0] = theta_dot" in diff
    (copy / "extra.py").write_text("# not generated\n")
    assert "extra.py" in stale_files(copy, rendered)


def test_every_file_has_provenance_header(rendered):
    for name, text in rendered.items():
        head = text.splitlines()[:3]
        assert head[0].startswith("# Generated from templates/"), name
        assert "Do NOT edit by hand" in head[1], name
        assert "sympy" in head[2] and "sha256" in head[2], name


SEEDS = ["1", "4242"]


def _generate(seed):
    def generate(folder):
        env = dict(os.environ, PYTHONHASHSEED=seed, PYTHONPATH=str(ROOT))
        args = [sys.executable, "-m", "derive", "generate", "--out", str(folder)]
        return dict(args=args, env=env, cwd=ROOT, capture_output=True)

    return generate


for _seed in SEEDS:
    run_together(f"generate-seed-{_seed}")(_generate(_seed))


@pytest.mark.slow
@pytest.mark.parametrize(
    "seed", [pytest.param(s, marks=pytest.mark.together(f"generate-seed-{s}")) for s in SEEDS]
)
def test_generation_is_independent_of_hash_seed(together, seed):
    together.done.check_returncode()
    for path in GENERATED.glob("*.py"):
        assert (together.folder / path.name).read_bytes() == path.read_bytes(), path.name


def test_clear_numba_caches_removes_index_and_data(tmp_path):
    cache = tmp_path / "__pycache__"
    cache.mkdir()
    for name in ("m.ss_rhs-12.py311.nbi", "m.ss_rhs-12.py311.1.nbc", "m.cpython-311.pyc"):
        (cache / name).write_bytes(b"x")
    assert clear_numba_caches([tmp_path]) == 2
    assert [p.name for p in cache.iterdir()] == ["m.cpython-311.pyc"]


def test_writing_clears_runtime_caches(tmp_path, monkeypatch, rendered):
    """write_all into generated/ clears the numba caches of generated/ and rollerwalk/;
    writing to a scratch directory leaves them alone.  (The files are the module's
    render_all(): rendering is checked above, here only where they go.)"""
    import derive.codegen as codegen

    cleared = []
    monkeypatch.setattr(codegen, "clear_numba_caches", lambda: cleared.append(True))
    monkeypatch.setattr(codegen, "render_all", lambda: dict(rendered))
    codegen.write_all(tmp_path)
    assert cleared == [] and (tmp_path / "layout.py").exists()
    monkeypatch.setattr(codegen, "GENERATED", tmp_path)
    codegen.write_all(tmp_path)
    assert cleared == [True]
    assert set(codegen.NUMBA_CACHE_OWNERS) == {GENERATED, ROOT / "rollerwalk"}
