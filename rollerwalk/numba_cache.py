"""Make numba's on-disk cache work for read-only installs.

numba caches compiled kernels next to their source (``__pycache__``).  When the installed
package is not writable and the user has not chosen ``NUMBA_CACHE_DIR``, point numba at a
per-user cache directory so that a second start still does not recompile.
"""

from __future__ import annotations

import os
from pathlib import Path

_PACKAGE = Path(__file__).resolve().parent


def _source_dirs() -> list[Path]:
    import importlib.util

    spec = importlib.util.find_spec("rollerwalk.generated")
    dirs = [_PACKAGE]
    if spec is not None and spec.submodule_search_locations:
        dirs += [Path(p) for p in spec.submodule_search_locations]
    return dirs


def _writable(directory: Path) -> bool:
    cache = directory / "__pycache__"
    target = cache if cache.exists() else directory
    return os.access(target, os.W_OK)


def configure() -> str | None:
    """Set a fallback cache directory if needed; return the directory chosen, if any."""
    if os.environ.get("NUMBA_CACHE_DIR"):
        return None
    if all(_writable(d) for d in _source_dirs()):
        return None
    base = Path(os.environ.get("XDG_CACHE_HOME", Path.home() / ".cache"))
    cache_dir = str(base / "rollerwalk" / "numba")
    os.environ["NUMBA_CACHE_DIR"] = cache_dir
    try:  # numba may already be imported by the caller: update its live config too
        from numba.core import config

        config.CACHE_DIR = cache_dir
    except ImportError:  # pragma: no cover - numba is a hard dependency
        pass
    return cache_dir
