"""The layer table of docs/architecture.md is the code (issue 26, item 1): every module of
rollerwalk/ and derive/, read with ``ast``, imports of ours only what its layer's row allows,
no import circle joins our modules, and imports sit at the top of a module except the lazy ones
listed here, each with its reason."""

import ast
import re
from fnmatch import fnmatch
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
ARCHITECTURE = ROOT / "docs" / "architecture.md"
OURS = ("rollerwalk", "derive")

#: Imports inside a function or class (importer, imported: fnmatch patterns of module names)
#: and why each may wait.
LAZY = {
    ("rollerwalk.cli.*", "*"): "a command loads its heavy work (the compiled core, "
    "matplotlib, Panel) once cli.process handles signals and stdout and its options are "
    "checked",
    ("derive.__main__", "*"): "a derive subcommand loads only what it runs (SymPy derivations "
    "take seconds)",
    ("rollerwalk.model.parameters", "rollerwalk.generated.limb"): "validating parameters "
    "loads no numba: a refused command stays light",
    ("rollerwalk.core.cache", "*"): "importing rollerwalk loads no numba: the cache's "
    "self-healing is installed when numba's caching module is imported",
    ("rollerwalk.explore.view", "rollerwalk.solve.*"): "the page's process starts without "
    "the compiled core (view.py's inputs and bounds need none); the solves run in the worker "
    "processes of explore/work.py",
    ("rollerwalk.explore.work", "rollerwalk.explore.view"): "as above: a worker imports the "
    "solver when it starts",
    ("rollerwalk.explore.upload", "rollerwalk.*"): "as above: an uploaded trial's loader, "
    "fit and the command's parser load in the fit worker (explore/work.py), not the page",
    ("rollerwalk.explore.fit_page", "rollerwalk.data.fit"): "as above: the page names a "
    "FitError without loading the fit",
    ("*", "pandas"): "pandas where a table is made: importing solve/ or data/ does not load it",
    ("*", "matplotlib*"): "matplotlib where a figure is drawn",
    ("*", "rollerwalk.report.plotting"): "matplotlib where a figure is drawn",
    ("*", "scipy.*"): "SciPy where a statistic, optimiser, LAPACK call or reference tableau "
    "is used",
    ("*", "tqdm"): "a progress bar only when one is shown",
    ("*", "ezc3d"): "the optional c3d extra: only a C3D file needs it",
    ("*", "pyarrow*"): "the optional parquet extra: only a .parquet sweep and an atlas need it",
    ("*", "dask.*"): "the optional dask extra: only a sweep on a cluster needs it",
    ("rollerwalk.solve.processes", "ctypes"): "Linux's prctl in a forked worker only",
}
#: Imports our layers' rows do not allow, each with its reason.
ACROSS: dict = {}
#: Import circles (sets of modules) that are known, with their reason.
CIRCLES: dict = {}


def _layers():
    """The table's rows as (layer, [paths], [allowed paths], everything above)."""
    rows = []
    for line in ARCHITECTURE.read_text().splitlines():
        cells = [c.strip() for c in line.strip().strip("|").split("|")]
        if (
            not line.startswith("|")
            or len(cells) != 4
            or set(cells[0]) <= set("-")
            or (cells[0] == "layer")
        ):
            continue
        paths = [p for p in re.findall(r"`([^`]+)`", cells[1]) if "/" in p]
        allowed = [p for p in re.findall(r"`([^`]+)`", cells[3]) if "/" in p]
        rows.append((cells[0], paths, allowed, cells[3] == "everything above"))
    return rows


LAYERS = _layers()


def _path(module: str) -> str | None:
    """The repository path of one of our modules (rollerwalk.generated is generated/), None
    when there is none (a name imported from a package, not a module)."""
    parts = module.split(".")
    if parts[:2] == ["rollerwalk", "generated"]:
        parts = ["generated", *parts[2:]]
    base = "/".join(parts)
    for candidate in (f"{base}.py", f"{base}/__init__.py"):
        if (ROOT / candidate).is_file():
            return candidate
    return None


def _layer(path: str) -> int:
    """Index in LAYERS of the row whose path holds ``path`` most closely."""
    best = max(
        (
            (len(p), k)
            for k, (_, paths, _, _) in enumerate(LAYERS)
            for p in paths
            if _holds(p, path)
        ),
        default=None,
    )
    assert best is not None, f"{path} is in no row of {ARCHITECTURE.name}'s layer table"
    return best[1]


def _holds(entry: str, path: str) -> bool:
    return path.startswith(entry) if entry.endswith("/") else path == entry


def _modules():
    for base in OURS:
        for path in sorted((ROOT / base).rglob("*.py")):
            relative = path.relative_to(ROOT).as_posix()
            name = relative[: -len(".py")].replace("/", ".").removesuffix(".__init__")
            yield name, relative, ast.parse(path.read_text(), relative)


def _imports(name: str, relative: str, tree):
    """(line, imported module, at the top) for every import of the module; ``from X import
    y`` names X.y when that is a module of ours."""
    package = name if relative.endswith("__init__.py") else name.rpartition(".")[0]
    lazy = set()
    for node in ast.walk(tree):
        if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef, ast.ClassDef)):
            lazy.update(id(n) for n in ast.walk(node) if n is not node)
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            targets = [alias.name for alias in node.names]
        elif isinstance(node, ast.ImportFrom):
            if node.level:
                base = package.split(".")[: len(package.split(".")) - node.level + 1]
                module = ".".join(base + ([node.module] if node.module else []))
            else:
                module = node.module
            subs = [f"{module}.{alias.name}" for alias in node.names]
            targets = [s for s in subs if _path(s)] or [module]
        else:
            continue
        for target in targets:
            yield node.lineno, target, id(node) not in lazy


MODULES = {
    name: (relative, list(_imports(name, relative, tree))) for name, relative, tree in _modules()
}


def _ours(module: str) -> bool:
    return module.split(".")[0] in OURS


def test_the_table_has_every_layer_and_every_module_a_row():
    names = [row[0] for row in LAYERS]
    for layer in ("declaration", "physics", "compiled core", "solve", "data", "report", "commands"):
        assert layer in names, f"no {layer!r} row in {ARCHITECTURE.name}"
    for relative, _ in MODULES.values():
        _layer(relative)
    for _, paths, allowed, _ in LAYERS:
        for path in paths + allowed:
            if "*" not in path:
                assert (ROOT / path).exists(), f"{ARCHITECTURE.name} names {path}: not there"


def test_each_layer_imports_only_what_its_row_allows():
    wrong = []
    for name, (relative, imports) in MODULES.items():
        mine = _layer(relative)
        _, _, allowed, above = LAYERS[mine]
        for line, target, _ in imports:
            path = _path(target) if _ours(target) else None
            if path is None:
                continue
            theirs = _layer(path)
            if theirs == mine or any(_holds(a, path) for a in allowed) or (above and theirs < mine):
                continue
            if (name, target) not in ACROSS:
                wrong.append(
                    f"{relative}:{line} ({LAYERS[mine][0]}) imports {target} ({LAYERS[theirs][0]})"
                )
    assert not wrong, "imports the layer table does not allow:\n" + "\n".join(wrong)


def test_imports_are_at_the_top_but_the_listed_lazy_ones():
    wrong = [
        f"{relative}:{line} imports {target} inside a function"
        for name, (relative, imports) in MODULES.items()
        for line, target, top in imports
        if not top and not any(fnmatch(name, a) and fnmatch(target, b) for a, b in LAZY)
    ]
    assert not wrong, "lazy imports without a reason in LAZY:\n" + "\n".join(wrong)


@pytest.mark.parametrize("entry", sorted(LAZY), ids=lambda e: f"{e[0]}->{e[1]}")
def test_every_lazy_entry_is_still_used(entry):
    """An entry no import needs any more is removed (the list stays the code's)."""
    assert any(
        fnmatch(name, entry[0]) and fnmatch(target, entry[1])
        for name, (_, imports) in MODULES.items()
        for _, target, top in imports
        if not top
    ), f"no lazy import matches {entry}: remove it"


def _circles():
    """Strongly connected sets of more than one module in the graph of all our imports."""
    graph = {
        name: {t for _, t, _ in imports if t in MODULES and t != name}
        for name, (_, imports) in MODULES.items()
    }
    index, low, stack, on, found = {}, {}, [], set(), []

    def visit(v):  # Tarjan
        index[v] = low[v] = len(index)
        stack.append(v)
        on.add(v)
        for w in graph[v]:
            if w not in index:
                visit(w)
                low[v] = min(low[v], low[w])
            elif w in on:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            group = set()
            while True:
                w = stack.pop()
                on.discard(w)
                group.add(w)
                if w == v:
                    break
            if len(group) > 1:
                found.append(frozenset(group))

    for v in graph:
        if v not in index:
            visit(v)
    return found


def test_no_import_circle_but_the_listed_ones():
    circles = _circles()
    assert not [sorted(c) for c in circles if c not in CIRCLES], "import circles"
    assert set(CIRCLES) <= set(circles), "a listed circle is gone: remove it from CIRCLES"


def test_the_checks_see_a_wrong_import(monkeypatch):
    """The layer check fails on an inversion: core importing solve, as if it were written."""
    relative, imports = MODULES["rollerwalk.core.outcomes"]
    monkeypatch.setitem(
        MODULES,
        "rollerwalk.core.outcomes",
        (relative, [*imports, (1, "rollerwalk.solve.periodic", True)]),
    )
    with pytest.raises(
        AssertionError, match="outcomes.py:1 .compiled core. imports rollerwalk.solve.periodic"
    ):
        test_each_layer_imports_only_what_its_row_allows()
