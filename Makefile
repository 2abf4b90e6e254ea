# rollerwalk: every target sets up .venv itself on a fresh machine (Python 3.11, pip, gcc).
PYTHON ?= python3
VENV   := .venv
PY     := $(VENV)/bin/python
STAMP  := $(VENV)/.installed-stamp
# derivation output must not depend on Python's hash seed
DERIVE := PYTHONHASHSEED=0 $(PY) -m derive

.PHONY: run test test-fast derive check lint bench atlas-bench boundaries figures clean-cache

$(STAMP): pyproject.toml
	$(PYTHON) -m venv $(VENV)
	$(PY) -m pip install --quiet --upgrade pip
	$(PY) -m pip install --quiet -e ".[dev]"
	touch $(STAMP)

## solve and print the paper's preferred-speed gait (Table 1: R 0.3 m, K 22 kN/m, 25.25 deg, 1.35 m/s)
run: $(STAMP)
	$(PY) -m rollerwalk compile
	$(PY) -m rollerwalk.shoot

## the whole test suite (what CI runs), one pytest-xdist worker per core; the 25 slowest listed
test: $(STAMP)
	$(PY) -m pytest -n auto --durations=25

## the suite without the tests marked slow (pipelines, cold compiles, long symbolic checks)
test-fast: $(STAMP)
	$(PY) -m pytest -n auto -m "not slow"

## ruff lint and format check (what pre-commit runs, with make check)
lint: $(STAMP)
	$(PY) -m ruff check .
	$(PY) -m ruff format --check .

## regenerate generated/ and docs/audit.md from the symbolic model (on purpose)
derive: $(STAMP)
	$(DERIVE) generate
	$(DERIVE) audit --markdown docs/audit.md

## fail (with a unified diff) when generated/ or docs/audit.md no longer match the symbolic model
check: $(STAMP)
	$(DERIVE) check

## the peer integrators of make bench, installed where they can be (a missing one is skipped:
## numbalsoda needs gfortran; heyoka takes the newest release with a binary wheel)
BENCH_STAMP := $(VENV)/.bench-stamp
$(BENCH_STAMP): $(STAMP)
	-$(PY) -m pip install --quiet "cyrk>=0.20"
	-$(PY) -m pip install --quiet --only-binary heyoka "heyoka>=7.13"
	-$(PY) -m pip install --quiet "numbalsoda>=0.3"
	touch $(BENCH_STAMP)

## the benchmark studies side by side with the peers: benchmarks/results.json, docs/benchmarks.md
bench: $(BENCH_STAMP)
	$(PY) -m benchmarks.run

## time a 10^6-gait atlas on all cores and draw one plane (minutes; docs/atlas.md)
atlas-bench: $(STAMP)
	$(PY) -m benchmarks.atlas_million

## trace the boundaries docs/results.md states into figures/boundaries.json (a minute; then make figures)
boundaries: $(STAMP)
	$(PY) -m benchmarks.boundary_findings

figures: $(STAMP)
	$(PY) -m rollerwalk.figures --out figures

## remove numba's on-disk caches (they rebuild on the next run)
clean-cache:
	find . -name '*.nb[ic]' -not -path './$(VENV)/*' -delete
