"""numba cache configuration: one cache per version of the compiled core (numba itself misses
edits to called functions in other files), a per-user directory for read-only installs, and a
second process loads the compiled kernels from disk instead of recompiling.

The digest covers rollerwalk/core/ and generated/; that is enough only while every jitted
function lives there and the core imports nothing else of ours: both are checked here."""

import ast
import json
import os
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

import pytest
from conftest import AS_SERVICE, SERVICE_SCRATCH
from numba.core import config

import rollerwalk
from rollerwalk.core import cache

PACKAGE = Path(rollerwalk.__file__).resolve().parent
ROOT = PACKAGE.parent


@pytest.fixture
def clean_cache_env(monkeypatch):
    """No user choice of cache dir; configure()'s writes are undone after the test."""
    monkeypatch.setenv("NUMBA_CACHE_DIR", "")
    monkeypatch.setattr(config, "CACHE_DIR", config.CACHE_DIR)
    return monkeypatch


@pytest.fixture
def fake_package(tmp_path):
    """A package with a core (one sub-package deep), a front end, and a generated folder."""
    package, generated = tmp_path / "pkg", tmp_path / "gen"
    (package / "core" / "deep").mkdir(parents=True)
    generated.mkdir()
    (package / "core" / "kernels.py").write_text(
        "from .consts import A\n\n@njit\ndef f():\n    return A\n"
    )
    (package / "core" / "consts.py").write_text("A = 1\n")
    (package / "core" / "deep" / "inner.py").write_text("B = 1\n")
    (package / "front.py").write_text("from .core.kernels import f\nprint(f())\n")
    (generated / "k.py").write_text("@njit\ndef k():\n    return 0\n")
    return package, generated


def _modules(folder: Path):
    for path in sorted(folder.rglob("*.py")):
        if "__pycache__" not in path.parts:
            yield path, ast.parse(path.read_text())


def _jitted(tree) -> list[str]:
    names = []
    for node in ast.walk(tree):
        if isinstance(node, ast.FunctionDef):
            for deco in node.decorator_list:
                target = deco.func if isinstance(deco, ast.Call) else deco
                if getattr(target, "id", getattr(target, "attr", "")) in (
                    "njit",
                    "jit",
                    "vectorize",
                    "guvectorize",
                    "cfunc",
                ):
                    names.append(node.name)
    return names


def test_every_jitted_function_lives_in_core_or_generated():
    outside = [
        f"{path.relative_to(ROOT)}:{name}"
        for path, tree in _modules(PACKAGE)
        if not path.is_relative_to(PACKAGE / "core")
        for name in _jitted(tree)
    ]
    assert not outside, f"jitted outside rollerwalk/core/: {outside}"
    assert sum(len(_jitted(tree)) for _, tree in _modules(PACKAGE / "core")) >= 20


def test_core_imports_only_core_generated_numpy_numba():
    """A core module that imported a front-end module would freeze its constants into machine
    code that the digest does not cover."""
    allowed_absolute = set(sys.stdlib_module_names) | {"numpy", "numba"}
    bad = []
    for path, tree in _modules(PACKAGE / "core"):
        for node in ast.walk(tree):
            if isinstance(node, ast.ImportFrom) and node.level:
                target = "." * node.level + (node.module or "")
                if node.level > 2 or (
                    node.level == 2 and not (node.module or "").startswith("generated")
                ):
                    bad.append(f"{path.name}: from {target}")
            elif isinstance(node, (ast.Import, ast.ImportFrom)):
                names = (
                    [a.name for a in node.names] if isinstance(node, ast.Import) else [node.module]
                )
                bad += [
                    f"{path.name}: {n}" for n in names if n.split(".")[0] not in allowed_absolute
                ]
    assert not bad, bad


def test_compiled_sources_cover_core_subfolders_and_generated(fake_package):
    package, generated = fake_package
    names = {p.name for p in cache.compiled_sources(package / "core", generated)}
    assert names == {"kernels.py", "consts.py", "inner.py", "k.py"}


def test_rollerwalk_compiled_sources():
    names = {p.relative_to(ROOT).as_posix() for p in cache.compiled_sources()}
    assert {
        "rollerwalk/core/integrator.py",
        "rollerwalk/core/phases.py",
        "rollerwalk/core/hybrid.py",
        "generated/layout.py",
        "generated/single_support.py",
    } <= names
    assert not [n for n in names if n.startswith("rollerwalk/") and "/core/" not in n]


def test_digest_changes_with_compiled_code_only(fake_package):
    package, generated = fake_package
    before = cache.source_digest(package / "core", generated)
    (package / "front.py").write_text("print('a different front end')\n")
    assert cache.source_digest(package / "core", generated) == before
    (package / "core" / "deep" / "inner.py").write_text("B = 2\n")
    changed = cache.source_digest(package / "core", generated)
    assert changed != before
    (generated / "k.py").write_text("@njit\ndef k():\n    return 1\n")
    assert cache.source_digest(package / "core", generated) not in (before, changed)


def test_writable_install_caches_by_digest_beside_generated_code(fake_package, clean_cache_env):
    package, generated = fake_package
    older = generated / "__pycache__" / "numba" / "0123456789abcdef"
    older.mkdir(parents=True)
    chosen = cache.configure(package, generated)
    digest = cache.source_digest(package / "core", generated)
    assert chosen == str(generated / "__pycache__" / "numba" / digest)
    assert os.environ["NUMBA_CACHE_DIR"] == chosen and config.CACHE_DIR == chosen
    assert not older.exists()


def test_read_only_install_uses_user_cache(fake_package, clean_cache_env, tmp_path):
    package, generated = fake_package
    clean_cache_env.setenv("XDG_CACHE_HOME", str(tmp_path / "home"))
    clean_cache_env.setattr(cache, "_writable", lambda d: False)
    chosen = cache.configure(package, generated)
    digest = cache.source_digest(package / "core", generated)
    assert chosen == str(tmp_path / "home" / "rollerwalk" / "numba" / digest)
    assert os.environ["NUMBA_CACHE_DIR"] == chosen and config.CACHE_DIR == chosen


def test_user_choice_is_respected(clean_cache_env, tmp_path):
    clean_cache_env.setenv("NUMBA_CACHE_DIR", str(tmp_path))
    assert cache.configure() is None


CACHE_PROBE = """
import sys
from numba.core.registry import CPUDispatcher
import rollerwalk
gait = rollerwalk.solve(rollerwalk.ModelParameters(), 1.35)
rollerwalk.simulate(gait.params, gait.initial_L, gait.initial_theta_dot)
used = [f.stats for m in list(sys.modules.values()) if m and m.__name__.startswith("rollerwalk")
        for f in vars(m).values() if isinstance(f, CPUDispatcher) and f.stats.cache_path]
used = [s for s in used if s.cache_hits or s.cache_misses]
print(sum(bool(s.cache_hits) for s in used), sum(bool(s.cache_misses) for s in used),
      __import__("os").environ["NUMBA_CACHE_DIR"])
"""


def _python(script: str, *args, env: dict, cwd=None, check=False, timeout=300):
    """``python -c script args...`` in a fresh interpreter (output as text)."""
    return subprocess.run(
        [sys.executable, "-c", script, *map(str, args)],
        capture_output=True,
        text=True,
        timeout=timeout,
        env=env,
        cwd=cwd,
        check=check,
    )


def _probe(root: Path) -> tuple[int, int, str]:
    env = {k: v for k, v in os.environ.items() if k != "NUMBA_CACHE_DIR"}
    env["PYTHONPATH"] = str(root)
    out = _python(CACHE_PROBE, env=env, cwd=root, check=True, timeout=900)
    hits, misses, directory = out.stdout.split()
    return int(hits), int(misses), directory


@pytest.mark.slow
def test_second_start_does_not_compile():
    _probe(ROOT)
    hits, misses, _ = _probe(ROOT)
    assert hits >= 3 and misses == 0


RECOMPILE_PROBE = """
import sys
from pathlib import Path
import os
from rollerwalk.core import cache  # configures rollerwalk's own cache: undo that for pkg
os.environ.pop("NUMBA_CACHE_DIR")
root = Path(sys.argv[1])
directory = cache.configure(root / "pkg", root / "gen")
from pkg.core.kernel import f
print(f(), sum(f.stats.cache_hits.values()), sum(f.stats.cache_misses.values()), directory)
"""


def test_editing_a_core_file_recompiles(tmp_path):
    """numba issue #1833 with real numba: a cached function inlines a constant from another core
    module; after an edit of that module alone, numba by itself would run the stale cached
    code.  The digest moves the cache to a new directory, so the edit takes effect."""
    package, generated = tmp_path / "pkg", tmp_path / "gen"
    (package / "core").mkdir(parents=True)
    generated.mkdir()
    for folder in (package, package / "core", generated):
        (folder / "__init__.py").write_text("")
    (package / "core" / "constants.py").write_text("SCALE = 1.0\n")
    (package / "core" / "kernel.py").write_text(
        "from numba import njit\n\nfrom .constants import SCALE\n\n\n"
        "@njit(cache=True)\ndef f():\n    return 2.0 * SCALE\n"
    )

    def probe():
        env = {k: v for k, v in os.environ.items() if k != "NUMBA_CACHE_DIR"}
        env["PYTHONPATH"] = os.pathsep.join([str(tmp_path), str(ROOT)])
        out = _python(RECOMPILE_PROBE, tmp_path, env=env, check=True)
        value, hit, miss, directory = out.stdout.split()
        return float(value), int(hit), int(miss), directory

    value, hit, miss, first = probe()
    assert (value, hit, miss) == (2.0, 0, 1)
    assert probe() == (2.0, 1, 0, first)  # a second start loads the cached machine code
    (package / "core" / "constants.py").write_text("SCALE = 3.0\n")
    value, hit, miss, moved = probe()
    assert moved != first and (value, hit, miss) == (6.0, 0, 1)


DAMAGE = {
    "data truncated to half": (".nbc", lambda b: b[: len(b) // 2]),
    "data garbage": (".nbc", lambda b: bytes(range(256)) * 4),
    "data empty": (".nbc", lambda b: b""),
    "index truncated to half": (".nbi", lambda b: b[: len(b) // 2]),
    "index garbage": (".nbi", lambda b: b"\x80\x04garbage" * 10),
    "index empty": (".nbi", lambda b: b""),
}


@pytest.fixture(scope="module")
def warm_cache(tmp_path_factory):
    """A copy of the warm cache of the current sources (so damaging it costs one small
    recompile, not a full one)."""
    _probe(ROOT)
    source = cache.generated_dir() / "__pycache__" / "numba"
    digest = cache.source_digest()
    copy = tmp_path_factory.mktemp("cache") / digest
    shutil.copytree(source / digest, copy)
    return copy


@pytest.mark.parametrize("damage", sorted(DAMAGE))
def test_a_damaged_cache_entry_is_discarded_and_recompiled(warm_cache, tmp_path, damage):
    suffix, corrupt = DAMAGE[damage]
    cache_dir = tmp_path / "cache"
    shutil.copytree(warm_cache, cache_dir)
    # the energy kernel: called from Python for every gait's total energy, cheap to recompile
    victims = sorted(cache_dir.rglob(f"single_support.ss_energy-*{suffix}"))
    assert victims, sorted(p.name for p in cache_dir.rglob("*"))[:20]
    for victim in victims:
        victim.write_bytes(corrupt(victim.read_bytes()))
    env = {k: v for k, v in os.environ.items()}
    env["NUMBA_CACHE_DIR"] = str(cache_dir)
    run = lambda: subprocess.run(  # noqa: E731
        [sys.executable, "-m", "rollerwalk.shoot", "--json"],
        capture_output=True,
        text=True,
        timeout=600,
        env=env,
        cwd=ROOT,
    )
    first = run()
    assert first.returncode == 0, first.stderr
    assert json.loads(first.stdout)["converged"] is True
    if first.stderr:  # data that happens to be a valid empty pickle may just miss silently
        assert first.stderr.count("\n") == 1 and "damaged compiled-kernel cache" in first.stderr
    second = run()  # healed: no warning, same answer
    assert second.returncode == 0 and not second.stderr
    assert json.loads(second.stdout) == json.loads(first.stdout)


def test_unwritable_cache_home_falls_back_to_a_temporary_folder(
    fake_package, clean_cache_env, capsys, tmp_path
):
    """A read-only package and a home that cannot hold a cache (here its parent is a file,
    which stops even root) fall back to a per-user temporary folder, said once."""
    package, generated = fake_package
    blocker = tmp_path / "not-a-folder"
    blocker.write_text("")
    clean_cache_env.setenv("XDG_CACHE_HOME", str(blocker / "cache"))
    clean_cache_env.setattr(cache, "_writable", lambda d: False)
    chosen = cache.configure(package, generated)
    assert chosen.startswith(tempfile.gettempdir()) and os.access(chosen, os.W_OK)
    err = capsys.readouterr().err.splitlines()
    assert [line for line in err if "not writable" in line] and len(err) == 2  # + first compile


@pytest.mark.slow
@pytest.mark.skipif(
    not AS_SERVICE, reason="needs root (to switch to uid 65534) and a system Python 3.11"
)
@pytest.mark.together("cold-start")
def test_read_only_install_as_a_service_account_without_home(together):
    """The package installed read-only, run as a service account without a home (the cold
    start of tests/conftest.py): the gait is found; the compiled kernels go to a per-user
    temporary folder, said in one line."""
    out, top = together.done, together.context["top"]
    assert out.returncode == 0, out.stderr
    assert json.loads(out.stdout)["converged"] is True
    # one line for the fallback folder, one announcing the first compile
    assert out.stderr.count("\n") == 2 and "not writable" in out.stderr, out.stderr
    assert "compiling the numerical kernels" in out.stderr
    assert list(SERVICE_SCRATCH.rglob("*.nbi"))
    shutil.rmtree(SERVICE_SCRATCH, ignore_errors=True)
    for path in [top, *top.rglob("*")]:
        path.chmod(0o755)
    shutil.rmtree(top, ignore_errors=True)


def test_a_first_run_says_it_compiles(tmp_path):
    """An empty cache: one line on stderr before numba's silent minute; a warm one: none."""
    probe = "import rollerwalk"
    env = {k: v for k, v in os.environ.items()}
    env["NUMBA_CACHE_DIR"] = str(tmp_path / "empty")
    cold = subprocess.run(
        [sys.executable, "-c", probe],
        capture_output=True,
        text=True,
        timeout=120,
        env=env,
        cwd=ROOT,
    )
    assert cold.returncode == 0 and "compiling the numerical kernels" in cold.stderr
    assert cold.stderr.count("\n") == 1
    env.pop("NUMBA_CACHE_DIR")
    _probe(ROOT)
    warm = subprocess.run(
        [sys.executable, "-c", probe],
        capture_output=True,
        text=True,
        timeout=120,
        env=env,
        cwd=ROOT,
    )
    assert warm.returncode == 0 and not warm.stderr


FULL_DISK_PROBE = """
import errno, sys
import rollerwalk  # installs the cache handling (numba not imported yet)
from numba.core import caching

def full_disk(self, path):  # every cache write fails as on a full disk
    raise OSError(errno.ENOSPC, "No space left on device")

caching.IndexDataCacheFile._open_for_write = full_disk
sys.path.insert(0, sys.argv[1])
import kernels
print(kernels.twice(21), kernels.halve(3.0))
"""


def test_a_full_disk_under_the_cache_runs_uncached_with_one_notice(tmp_path):
    """Saving a compiled kernel fails with ENOSPC (injected at numba's file writes): the run
    goes on, compiling without saving, and says so once, instead of an OSError traceback."""
    (tmp_path / "kernels.py").write_text(
        "from numba import njit\n\n\n@njit(cache=True)\ndef twice(x):\n    return 2 * x\n\n\n"
        "@njit(cache=True)\ndef halve(x):\n    return x / 2\n"
    )
    env = {**os.environ, "NUMBA_CACHE_DIR": str(tmp_path / "cache")}
    out = _python(FULL_DISK_PROBE, tmp_path, env=env, cwd=ROOT)
    assert out.returncode == 0, out.stderr
    assert out.stdout.split() == ["42", "1.5"]
    notices = [line for line in out.stderr.splitlines() if "cannot save compiled kernels" in line]
    assert len(notices) == 1 and "No space left on device" in notices[0], out.stderr
    assert "Traceback" not in out.stderr
    assert not list((tmp_path / "cache").rglob("*.nbc"))


UNCREATABLE_PROBE = """
import errno, os, sys
import rollerwalk  # installs the cache handling (numba not imported yet)

make_folders = os.makedirs


def full_disk(path, *args, **kwargs):  # no folder can be created under the test's tmp_path
    if os.path.abspath(path).startswith(sys.argv[2]):
        raise OSError(errno.ENOSPC, "No space left on device", str(path))
    return make_folders(path, *args, **kwargs)


os.makedirs = full_disk
sys.path.insert(0, sys.argv[1])
import kernels
print(kernels.twice(21), kernels.halve(3.0))
"""


def test_a_cache_folder_that_cannot_be_created_runs_uncached_with_one_notice(tmp_path):
    """Case 11, the folder itself: creating the cache folder fails with ENOSPC.  numba then
    tried its other folders (beside the sources, the user's cache: either would miss edits to
    called files) and, when none could be created, raised RuntimeError at the first jitted
    function's definition; now the run goes on uncached and says so once."""
    (tmp_path / "kernels.py").write_text(
        "from numba import njit\n\n\n@njit(cache=True)\ndef twice(x):\n    return 2 * x\n\n\n"
        "@njit(cache=True)\ndef halve(x):\n    return x / 2\n"
    )
    env = {
        **os.environ,
        "NUMBA_CACHE_DIR": str(tmp_path / "cache"),
        "XDG_CACHE_HOME": str(tmp_path / "home-cache"),
    }
    for _ in range(2):  # and again: nothing was cached anywhere
        out = _python(UNCREATABLE_PROBE, tmp_path, tmp_path, env=env, cwd=ROOT)
        assert out.returncode == 0, out.stderr
        assert out.stdout.split() == ["42", "1.5"]
        notices = [n for n in out.stderr.splitlines() if "compiling the numerical" not in n]
        assert len(notices) == 1 and "Traceback" not in out.stderr, out.stderr
        assert "cannot save compiled kernels" in notices[0]
        assert "No space left on device" in notices[0]
    assert not list(tmp_path.rglob("*.nbi"))


def test_no_writable_cache_folder_at_all_is_not_a_traceback(
    fake_package, clean_cache_env, capsys, tmp_path
):
    """Neither the package, the user's cache nor the temporary folder can hold the cache (a
    full disk): configure() no longer raises; numba's caches then run uncached (above)."""
    package, generated = fake_package
    clean_cache_env.setattr(cache, "_writable", lambda d: False)
    clean_cache_env.setenv("XDG_CACHE_HOME", str(tmp_path / "home-cache"))

    def full_disk(self, *args, **kwargs):
        raise OSError(28, "No space left on device")

    clean_cache_env.setattr(Path, "mkdir", full_disk)
    chosen = cache.configure(package, generated)
    assert chosen.startswith(str(tmp_path / "home-cache"))
    assert "not writable" not in capsys.readouterr().err
