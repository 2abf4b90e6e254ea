"""numba cache configuration: one cache per version of the compiled sources (numba itself
misses edits to called functions in other files), a per-user directory for read-only installs,
and a second process loads the compiled kernels from disk instead of recompiling."""

import os
import subprocess
import sys

import pytest
from numba.core import config

from rollerwalk import numba_cache


@pytest.fixture
def clean_cache_env(monkeypatch):
    """No user choice of cache dir; configure()'s writes are undone after the test."""
    monkeypatch.setenv("NUMBA_CACHE_DIR", "")
    monkeypatch.setattr(config, "CACHE_DIR", config.CACHE_DIR)
    return monkeypatch


@pytest.fixture
def fake_package(tmp_path, clean_cache_env):
    """A package with a jitted module importing a constant module, a pure-Python front end,
    and a generated directory; configure() looks at it instead of rollerwalk."""
    package, generated = tmp_path / "pkg", tmp_path / "gen"
    package.mkdir()
    generated.mkdir()
    (package / "kernels.py").write_text("from .consts import A\nfrom .generated.k import k\n\n"
                                        "@njit\ndef f():\n    return A\n")
    (package / "consts.py").write_text("A = 1\n")
    (package / "front.py").write_text("from .kernels import f\nprint(f())\n")
    (generated / "k.py").write_text("@njit\ndef k():\n    return 0\n")
    clean_cache_env.setattr(numba_cache, "_PACKAGE", package)
    clean_cache_env.setattr(numba_cache, "_source_dirs", lambda: [package, generated])
    return package, generated


def test_compiled_sources_follow_imports_of_jitted_modules(fake_package):
    package, generated = fake_package
    names = {p.name for p in numba_cache.compiled_sources(package, generated)}
    assert names == {"kernels.py", "consts.py", "k.py"}


def test_rollerwalk_compiled_sources():
    package, generated = numba_cache._source_dirs()
    names = {p.name for p in numba_cache.compiled_sources(package, generated)}
    # phases.py is inlined into the integrator, outcomes.py's codes are frozen into hybrid.py
    assert {"integrator.py", "phases.py", "hybrid.py", "outcomes.py", "layout.py",
            "single_support.py"} <= names
    assert not names & {"figures.py", "shoot.py", "gait.py", "sweep.py"}


def test_digest_changes_with_compiled_code_only(fake_package):
    package, generated = fake_package
    before = numba_cache.source_digest(package, generated)
    (package / "front.py").write_text("print('a different front end')\n")
    assert numba_cache.source_digest(package, generated) == before
    (package / "consts.py").write_text("A = 2\n")
    assert numba_cache.source_digest(package, generated) != before


def test_writable_install_caches_by_digest_inside_package(fake_package, clean_cache_env):
    package, generated = fake_package
    older = package / "__pycache__" / "numba" / "0123456789abcdef"
    older.mkdir(parents=True)
    clean_cache_env.setattr(numba_cache, "_writable", lambda d: True)
    chosen = numba_cache.configure()
    digest = numba_cache.source_digest(package, generated)
    assert chosen == str(package / "__pycache__" / "numba" / digest)
    assert os.environ["NUMBA_CACHE_DIR"] == chosen and config.CACHE_DIR == chosen
    assert not older.exists()


def test_read_only_install_uses_user_cache(fake_package, clean_cache_env, tmp_path):
    package, generated = fake_package
    clean_cache_env.setenv("XDG_CACHE_HOME", str(tmp_path / "home"))
    clean_cache_env.setattr(numba_cache, "_writable", lambda d: False)
    chosen = numba_cache.configure()
    digest = numba_cache.source_digest(package, generated)
    assert chosen == str(tmp_path / "home" / "rollerwalk" / "numba" / digest)
    assert os.environ["NUMBA_CACHE_DIR"] == chosen and config.CACHE_DIR == chosen


def test_user_choice_is_respected(clean_cache_env, tmp_path):
    clean_cache_env.setenv("NUMBA_CACHE_DIR", str(tmp_path))
    assert numba_cache.configure() is None


CACHE_PROBE = """
import sys
from numba.core.registry import CPUDispatcher
import rollerwalk
rollerwalk.solve(rollerwalk.ModelParameters(), 1.35)
used = [f.stats for m in list(sys.modules.values()) if m and m.__name__.startswith("rollerwalk")
        for f in vars(m).values() if isinstance(f, CPUDispatcher) and f.stats.cache_path]
used = [s for s in used if s.cache_hits or s.cache_misses]
print(len(used) >= 3 and all(s.cache_hits and not s.cache_misses for s in used))
"""


def test_second_start_does_not_compile():
    env = {k: v for k, v in os.environ.items() if k != "NUMBA_CACHE_DIR"}
    subprocess.run([sys.executable, "-c", CACHE_PROBE], check=True, capture_output=True,
                   timeout=600, env=env)
    out = subprocess.run([sys.executable, "-c", CACHE_PROBE], capture_output=True, text=True,
                         timeout=600, env=env)
    assert out.stdout.strip() == "True", out.stderr
