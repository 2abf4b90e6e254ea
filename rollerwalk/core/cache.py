"""Where numba caches the compiled kernels: a directory named by a digest of their sources.

numba keys each cached function on its own source file only, so a cached caller keeps the old
machine code of anything it calls or inlines from another file (numba issue #1833): after an
edit to, say, ``phases.py``, the cached half cycle would silently run the old guards.  Here the
cache lives in ``<base>/<digest>``, the digest covering every ``.py`` file of the compiled core
(``rollerwalk/core/``, sub-folders included) and of ``generated/``: everything numba compiles
lives there and imports nothing else of ours (tests/test_numba_cache.py checks both), so any
edit to compiled code starts a fresh cache (one full compile) while the front ends (solve/,
data/, report/, cli/) change freely.

``<base>`` is ``__pycache__/numba`` inside the generated kernels' folder (machine code beside the
code it was compiled from; older digests there are removed), or, when the package is not
writable, a per-user ``~/.cache/rollerwalk/numba``, or, when that cannot be created either (a
service account without a home), a per-user folder in the temporary directory (said once on
stderr).  A ``NUMBA_CACHE_DIR`` chosen by the user is left alone.

The cache heals itself: a damaged or unreadable entry (a truncated or garbage ``.nbi`` index or
``.nbc`` data file) is discarded with one warning line and the function is compiled again,
instead of failing every later run, and a cache that cannot be written (a full disk) is
skipped for the rest of the run with one notice (:func:`install_self_healing`).
"""

from __future__ import annotations

import hashlib
import importlib.util
import os
import shutil
import sys
import tempfile
from pathlib import Path

PACKAGE = Path(__file__).resolve().parent.parent
CORE = Path(__file__).resolve().parent


def generated_dir() -> Path:
    """The folder of ``rollerwalk.generated`` (``generated/`` in a checkout)."""
    import importlib.util

    spec = importlib.util.find_spec("rollerwalk.generated")
    return Path(next(iter(spec.submodule_search_locations)))


def compiled_sources(core: Path = CORE, generated: Path | None = None) -> list[Path]:
    """Every Python file of the compiled core and of the generated kernels, sorted."""
    generated = generated_dir() if generated is None else generated
    return sorted(
        path
        for folder in (core, generated)
        for path in folder.rglob("*.py")
        if "__pycache__" not in path.parts
    )


def source_digest(core: Path = CORE, generated: Path | None = None) -> str:
    """16 hex digits of SHA-256 over the compiled sources (relative names and contents)."""
    generated = generated_dir() if generated is None else generated
    digest = hashlib.sha256()
    for path in compiled_sources(core, generated):
        root = core if path.is_relative_to(core) else generated
        digest.update(f"{root.name}/{path.relative_to(root).as_posix()}\0".encode())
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


def configure(package: Path = PACKAGE, generated: Path | None = None) -> str | None:
    """Point numba at the cache directory of the current sources; return it (None when the
    user chose ``NUMBA_CACHE_DIR``).  Installs the self-healing cache loader either way, when
    numba's caching module is imported (so that importing rollerwalk does not import numba)."""
    _when_imported("numba.core.caching", install_self_healing)
    if os.environ.get("NUMBA_CACHE_DIR"):
        _announce_first_compile(Path(os.environ["NUMBA_CACHE_DIR"]))
        return None
    generated = generated_dir() if generated is None else generated
    digest = source_digest(package / "core", generated)
    if _writable(package) and _writable(generated):
        base = generated / "__pycache__" / "numba"
        _remove_older(base, digest)
    else:
        base = (
            Path(os.environ.get("XDG_CACHE_HOME", Path.home() / ".cache")) / "rollerwalk" / "numba"
        )
    cache_dir = _usable(base / digest)
    _announce_first_compile(Path(cache_dir))
    os.environ["NUMBA_CACHE_DIR"] = cache_dir
    config = sys.modules.get("numba.core.config")
    if config is not None:  # numba already imported by the caller: update its live config too
        config.CACHE_DIR = cache_dir
    return cache_dir


def _usable(directory: Path) -> str:
    """``directory`` if it can be created and written, else a per-user temporary one."""
    try:
        directory.mkdir(parents=True, exist_ok=True)
        if os.access(directory, os.W_OK):
            return str(directory)
    except OSError:
        pass
    fallback = Path(tempfile.gettempdir()) / f"rollerwalk-numba-{os.getuid()}" / directory.name
    try:
        fallback.mkdir(parents=True, exist_ok=True)
    except OSError:  # neither can be created (a full disk): numba's caches run uncached
        return str(directory)
    print(
        f"rollerwalk: {directory.parent} is not writable; caching compiled kernels in "
        f"{fallback.parent} instead",
        file=sys.stderr,
    )
    return str(fallback)


_warned = False


def _discard(path: str, error: BaseException) -> None:
    """Remove a damaged cache file, saying so once per process."""
    global _warned
    try:
        os.unlink(path)
    except OSError:
        pass
    if not _warned:
        _warned = True
        print(
            f"rollerwalk: discarded a damaged compiled-kernel cache entry ({Path(path).name}: "
            f"{type(error).__name__}); compiling it again",
            file=sys.stderr,
        )


def _when_imported(name: str, callback) -> None:
    """Call ``callback()`` now if module ``name`` is imported, else right after its import."""
    if name in sys.modules:
        callback()
        return
    if any(getattr(finder, "module", None) == name for finder in sys.meta_path):
        return

    class AfterImport:  # a meta path finder (importlib.abc would cost an import)
        module = name

        def find_spec(self, fullname, path=None, target=None):
            if fullname != name:
                return None
            sys.meta_path.remove(self)
            spec = importlib.util.find_spec(fullname)
            execute = spec.loader.exec_module

            def exec_module(module):
                execute(module)
                callback()

            spec.loader.exec_module = exec_module
            return spec

    sys.meta_path.insert(0, AfterImport())


#: Set when the cache folder cannot be created or a compiled kernel cannot be saved in it (a
#: full disk, a folder gone read-only): the rest of the run compiles without saving, said once.
_uncached = False


def _run_uncached(folder, reason) -> None:
    """From now on compile without saving; say so once per process."""
    global _uncached
    if not _uncached:
        _uncached = True
        print(
            f"rollerwalk: cannot save compiled kernels in {folder} ({reason}); running "
            "uncached (compiled again next run)",
            file=sys.stderr,
        )


def _folder_problem(folder: str) -> str:
    """Why numba cannot cache in ``folder`` (as its locators test it: create it, write a
    file in it)."""
    try:
        os.makedirs(folder, exist_ok=True)
        tempfile.TemporaryFile(dir=folder).close()
    except OSError as error:
        return error.strerror or str(error)
    return "not usable"


def install_self_healing() -> None:
    """Make numba treat a damaged cache entry as a cache miss (discarded, then recompiled and
    saved anew) instead of raising UnpicklingError / EOFError on every later run, and a cache
    that cannot be created or written (ENOSPC, EACCES, EROFS) as no cache: the run goes on
    uncached with one notice instead of an OSError traceback, or (a ``NUMBA_CACHE_DIR`` that
    cannot be created) instead of numba's RuntimeError or its silent fallback to a cache beside
    the sources, which would miss edits to called files (module docstring)."""
    try:
        from numba.core import caching, config
    except ImportError:  # pragma: no cover - numba is a hard dependency
        return
    files, cache = caching.IndexDataCacheFile, caching.Cache
    if getattr(files, "_rollerwalk_heals", False):
        return
    load_index, load_data, load_overload = files._load_index, files._load_data, cache._load_overload
    save_overload, init = cache._save_overload, cache.__init__

    def __init__(self, py_func):
        try:
            init(self, py_func)
            if not config.CACHE_DIR or Path(self._cache_path).is_relative_to(config.CACHE_DIR):
                return
        except RuntimeError:  # numba found no folder it can create and write
            pass
        folder = config.CACHE_DIR
        _run_uncached(
            folder or "any folder", _folder_problem(folder) if folder else "none writable"
        )
        self.__class__ = caching.NullCache  # loads nothing, saves nothing

    def _load_index(self):
        try:
            return load_index(self)
        except Exception as error:
            _discard(self._index_path, error)
            return {}

    def _load_data(self, name):
        try:
            return load_data(self, name)
        except OSError:
            raise
        except Exception as error:
            _discard(self._data_path(name), error)
            raise OSError("damaged cache data") from error  # numba's load() treats as a miss

    def _load_overload(self, sig, target_context):
        try:
            return load_overload(self, sig, target_context)
        except Exception as error:
            _discard(self._cache_file._index_path, error)
            return None

    def _save_overload(self, sig, data):
        if _uncached:
            return
        try:
            save_overload(self, sig, data)
        except OSError as error:
            _run_uncached(self._cache_path, error.strerror or error)

    files._load_index, files._load_data = _load_index, _load_data
    cache._load_overload, cache._save_overload = _load_overload, _save_overload
    cache.__init__ = __init__
    files._rollerwalk_heals = True


#: What a first run costs, measured on this project's 2-core machines (docs/benchmarks.md).
FIRST_COMPILE = "about two minutes on 2 cores"


def _announce_first_compile(directory: Path) -> None:
    """One line on stderr when no compiled kernel is cached yet, so a first run does not sit
    silent while numba compiles."""
    if directory.is_dir() and next(directory.rglob("*.nbi"), None) is not None:
        return
    print(
        f"rollerwalk: compiling the numerical kernels for these sources, once "
        f"({FIRST_COMPILE}; `rollerwalk compile` does it up front); later runs load them from "
        f"{directory}",
        file=sys.stderr,
    )
