"""numba cache configuration: a read-only install falls back to a per-user cache directory,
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


def test_writable_install_keeps_numba_default(clean_cache_env):
    clean_cache_env.setattr(numba_cache, "_writable", lambda d: True)
    assert numba_cache.configure() is None


def test_read_only_install_uses_user_cache(clean_cache_env, tmp_path):
    clean_cache_env.setenv("XDG_CACHE_HOME", str(tmp_path))
    clean_cache_env.setattr(numba_cache, "_writable", lambda d: False)
    chosen = numba_cache.configure()
    assert chosen == str(tmp_path / "rollerwalk" / "numba")
    assert os.environ["NUMBA_CACHE_DIR"] == chosen and config.CACHE_DIR == chosen


def test_user_choice_is_respected(clean_cache_env, tmp_path):
    clean_cache_env.setenv("NUMBA_CACHE_DIR", str(tmp_path))
    clean_cache_env.setattr(numba_cache, "_writable", lambda d: False)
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
