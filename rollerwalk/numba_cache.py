"""Where numba caches the compiled kernels: a directory named by a digest of their sources.

numba keys each cached function on its own source file only, so a cached caller keeps the old
machine code of anything it calls or inlines from another file (numba issue #1833): after an
edit to, say, ``phases.py``, the cached half cycle would silently run the old guards.  Here the
cache lives in ``<base>/<digest>``, the digest covering every module numba compiles code or
constants from (``compiled_sources``), so any such edit starts a fresh cache (one full compile,
about a minute) and pure-Python front ends (figures, CLIs) can change freely.

``<base>`` is ``__pycache__/numba`` inside the package (older digests there are removed), or,
when the package is not writable, a per-user ``~/.cache/rollerwalk/numba``.  A
``NUMBA_CACHE_DIR`` chosen by the user is left alone.
"""

from __future__ import annotations

import hashlib
import os
import re
import shutil
from pathlib import Path

_PACKAGE = Path(__file__).resolve().parent
#: ``from .module import names`` (also ``from . import x`` and multi-line ``(...)`` lists).
_RELATIVE_IMPORT = re.compile(r"^[ \t]*from \.([\w.]*) import \(?([\w\s,]+)", re.M)
_JITTED = re.compile(r"^@njit", re.M)


def _source_dirs() -> list[Path]:
    import importlib.util

    spec = importlib.util.find_spec("rollerwalk.generated")
    dirs = [_PACKAGE]
    if spec is not None and spec.submodule_search_locations:
        dirs += [Path(p) for p in spec.submodule_search_locations]
    return dirs


def _imported_files(module: str, names: list[str], package: Path, generated: Path) -> list[Path]:
    if module == "":
        return [package / f"{name}.py" for name in names]
    if module == "generated":
        return [generated / "__init__.py"] + [generated / f"{name}.py" for name in names]
    if module.startswith("generated."):
        return [generated / f"{module.split('.', 1)[1]}.py"]
    return [package / f"{module}.py"]


def compiled_sources(package: Path, generated: Path) -> list[Path]:
    """Modules that define jitted functions, and the package modules they import, transitively
    (their constants are frozen into the compiled code)."""
    todo = [path for folder in (package, generated) for path in sorted(folder.glob("*.py"))
            if _JITTED.search(path.read_text())]
    found: set[Path] = set()
    while todo:
        path = todo.pop()
        if path in found or not path.is_file():
            continue
        found.add(path)
        for module, names in _RELATIVE_IMPORT.findall(path.read_text()):
            imported = [name.split()[0] for name in names.split(",") if name.strip()]
            todo += _imported_files(module, imported, package, generated)
    return sorted(found)


def source_digest(package: Path, generated: Path) -> str:
    """16 hex digits of SHA-256 over the compiled sources (names and contents)."""
    digest = hashlib.sha256()
    for path in compiled_sources(package, generated):
        digest.update(f"{path.parent.name}/{path.name}\0".encode())
        digest.update(path.read_bytes())
    return digest.hexdigest()[:16]


def _writable(directory: Path) -> bool:
    cache = directory / "__pycache__"
    target = cache if cache.exists() else directory
    return os.access(target, os.W_OK)


def _remove_older(base: Path, keep: str) -> None:
    """Drop the caches of earlier sources (best effort: another process may hold them)."""
    if not base.is_dir():
        return
    for entry in base.iterdir():
        if entry.name != keep and entry.is_dir():
            shutil.rmtree(entry, ignore_errors=True)


def configure() -> str | None:
    """Point numba at the cache directory of the current sources; return it (None when the
    user chose ``NUMBA_CACHE_DIR``)."""
    if os.environ.get("NUMBA_CACHE_DIR"):
        return None
    dirs = _source_dirs()
    digest = source_digest(dirs[0], dirs[-1])
    if all(_writable(d) for d in dirs):
        base = _PACKAGE / "__pycache__" / "numba"
        _remove_older(base, digest)
    else:
        base = Path(os.environ.get("XDG_CACHE_HOME", Path.home() / ".cache")) / "rollerwalk" / "numba"
    cache_dir = str(base / digest)
    os.environ["NUMBA_CACHE_DIR"] = cache_dir
    try:  # numba may already be imported by the caller: update its live config too
        from numba.core import config

        config.CACHE_DIR = cache_dir
    except ImportError:  # pragma: no cover - numba is a hard dependency
        pass
    return cache_dir
