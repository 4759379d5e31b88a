# nflag: two commands on a fresh machine -- `make book` and `make test`.
# Both first check .venv (cheaply, every time) and make or repair it from
# environment.lock when it is missing, broken or older than the lock or
# pyproject.toml.  `make help` lists the rest.

SHELL := /bin/bash
.SHELLFLAGS := -eu -o pipefail -c
.DEFAULT_GOAL := help
MAKEFLAGS += --no-print-directory

PYTHON      ?= python3
VENV        := .venv
PY          := $(VENV)/bin/python
STAMP       := $(VENV)/.nflag-env
LOCK        := environment.lock
LOCK_PYTHON := 3.11.7
# The cores this process may use (as the runner counts them; nproc would count
# OMP_NUM_THREADS instead).
CORES = $(PY) -c 'import os; print(len(os.sched_getaffinity(0)))'
# Chapters executed at once; empty: the runner's default (one more than the cores) for
# `make book`, one a core for `make test`, whose other step fills a kernel's idle start.
JOBS        ?=
# What must import for .venv to count as whole (a package deleted behind uv's back
# leaves its metadata, so neither the stamp nor `uv pip sync` would notice).
ENV_IMPORTS ?= nflag, nflag_book, numpy

# Byte-compile at install time: this machine sets PYTHONDONTWRITEBYTECODE=1, so
# nothing would ever be cached and every import would be 2-3x slower.
export UV_COMPILE_BYTECODE := 1
# Python itself must come from the machine; uv may not fetch one.
export UV_PYTHON_DOWNLOADS := never

# uv from PATH, else as a module of $(PYTHON) (installed with pip on first use).
UV = $(shell command -v uv 2>/dev/null || echo "$(PYTHON) -m uv")

.PHONY: help env env-locked book test test-package test-units test-pipeline test-quick-book \
  test-site lock clean _test-all _test-units-a _test-units-b _test-site-on-book \
  _test-cache-on-book

help:
	@echo "make book   execute the chapters (cached) and build the site -> book/_build/html"
	@echo "make test   quick build of every chapter, package tests, browser checks of that site"
	@echo "make env    create, refresh or repair .venv from $(LOCK) (both targets above do this)"
	@echo "make lock   re-resolve $(LOCK) from pyproject.toml (needs network to PyPI)"
	@echo "make clean  remove everything the builds generated (keeps .venv)"

# The check every target runs first: the interpreter is there, the stamp is newer
# than what it was made from, and the packages import (~0.2 s in all).  -P: not from
# the project directory, where `import nflag` succeeds without the editable install.
ENV_OK = [ -x $(PY) ] && [ $(STAMP) -nt $(LOCK) ] && [ $(STAMP) -nt pyproject.toml ] \
  && $(PY) -P -c 'import $(ENV_IMPORTS)' >/dev/null 2>&1

# Making the environment is serialised with flock(1) on the project directory (a
# lock file would be one more untracked file), so that two makes started together
# do not both delete and re-create .venv; the second waits, then finds it made.
env:
	@if ! { $(ENV_OK); }; then \
	  if command -v flock >/dev/null 2>&1; then \
	    flock -n "$(CURDIR)" true || echo "env: waiting for another make to finish $(VENV)..."; \
	    flock "$(CURDIR)" $(MAKE) env-locked; \
	  else \
	    $(MAKE) env-locked; \
	  fi; \
	fi

# Only under the lock (via `make env`).
env-locked:
	@if $(ENV_OK); then exit 0; fi; \
	start=$$(date +%s); \
	if ! command -v uv >/dev/null 2>&1 && ! $(PYTHON) -m uv --version >/dev/null 2>&1; then \
	  echo "env: uv not found; installing it with pip"; \
	  $(PYTHON) -m pip install --quiet uv; \
	fi; \
	uv_cmd="$$(command -v uv 2>/dev/null || echo '$(PYTHON) -m uv')"; \
	if ! $(PY) -c 'import sys; sys.exit(sys.version_info[:2] != (3, 11))' 2>/dev/null; then \
	  if [ -e $(VENV) ]; then echo "env: $(VENV) has no working Python 3.11 ($(PY)); re-creating it"; fi; \
	  rm -rf $(VENV); \
	  echo "env: creating $(VENV) with Python $(LOCK_PYTHON) (else $(PYTHON), which must be 3.11)"; \
	  $$uv_cmd venv --quiet --python $(LOCK_PYTHON) $(VENV) 2>/dev/null \
	    || $$uv_cmd venv --quiet --python "$$(command -v $(PYTHON) || echo $(PYTHON))" $(VENV); \
	  $(PY) -c 'import sys; print("env: Python", sys.version.split()[0])'; \
	elif [ $(STAMP) -nt $(LOCK) ] && [ $(STAMP) -nt pyproject.toml ]; then \
	  echo "env: 'import $(ENV_IMPORTS)' fails in $(VENV); repairing it"; \
	fi; \
	install() { \
	  $$uv_cmd pip sync --quiet "$$@" --python $(PY) $(LOCK); \
	  $$uv_cmd pip install --quiet --python $(PY) --no-deps -e .; \
	  site=$$($(PY) -c 'import sysconfig; print(sysconfig.get_paths()["purelib"])'); \
	  echo "$(CURDIR)/book/_tools" > "$$site/nflag_book_tools.pth"; \
	}; \
	echo "env: syncing $(VENV) with $(LOCK)"; \
	install; \
	if ! $(PY) -P -c 'import $(ENV_IMPORTS)' >/dev/null 2>&1; then \
	  echo "env: a package is damaged (its files gone, its metadata left); reinstalling all"; \
	  install --reinstall; \
	fi; \
	if ! $(PY) -P -c 'import $(ENV_IMPORTS)'; then \
	  echo "env: FAILED: 'import $(ENV_IMPORTS)' still fails; delete $(VENV) and run make again"; \
	  exit 1; \
	fi; \
	touch $(STAMP); \
	echo "env: ready in $$(( $$(date +%s) - start )) s"

book: env
	@$(PY) -m nflag_book build --profile full $(if $(JOBS),--jobs $(JOBS))

# Five steps on two job slots, each started as soon as a slot is free and what it reads
# exists, so that neither core idles while work remains.  The slots start with the quick
# build of every chapter and the first half of the package tests; the first to finish
# takes the second half, with the tests of the book's tooling that need no book (all of
# tests/book but the cache tests and the parallel-Sphinx test); once the quick tree is built, the next free slot
# takes the browser checks of its site and the one after the cache tests (which compare
# a clean build of real chapters with that tree, byte for byte).  Measured here, the two
# slots end within seconds of each other.  Make starts a ready step that comes later in
# this list before one that waited for the quick tree, so only steps that read the tree
# come after it.  -k runs every step even when another fails, so one run shows every
# problem, except the two that read the quick tree when its build failed (that failure
# names the chapter and cell); the target still fails.  pytest's exit status 5 ("no tests
# collected") is reported and fails rather than passing unnoticed.  --output-sync prints
# each step's output whole, as it finishes.
test: env
	@$(MAKE) -k -j2 --output-sync=target _test-all

_test-all: test-quick-book _test-units-a _test-site-on-book _test-units-b _test-cache-on-book

_test-site-on-book: test-quick-book
	@$(MAKE) test-site

test-package: env
	@$(MAKE) -k -j2 --output-sync=target test-units test-pipeline

# After a pytest command: its status, with status 5 ("no tests collected") named
# rather than passing unnoticed; $(1) says what was expected.
PYTEST_STATUS = || { rc=$$?; [ $$rc -eq 5 ] && echo "ERROR: pytest collected no $(1)"; exit $$rc; }

# One BLAS thread in the test processes, as in the chapters' kernels: `make test` runs
# two steps at once on two cores, and a BLAS thread per core in each would oversubscribe
# them, its idle threads spinning (measured here: the package tests took 129 core-s with
# the default threads, 90 with one, and less wall time too).  Only the thread count: the
# BLAS kernel (OPENBLAS_CORETYPE) is the machine's, and the tests hold for any count.
SERIAL_BLAS = OMP_NUM_THREADS=1 OPENBLAS_NUM_THREADS=1 MKL_NUM_THREADS=1

# The package tests but the book tooling's (tests/book, below); `make test` runs them
# as two halves, UNITS_A and the rest (with the tooling tests that need no book).
UNITS_A := tests/stokeslets tests/model tests/plot tests/physical
PYTEST_UNITS = $(SERIAL_BLAS) $(PY) -m pytest -m "not site" --ignore=tests/book

test-units: env
	@echo "== package tests"
	@$(PYTEST_UNITS) $(call PYTEST_STATUS,tests)

# The halves run at the same time: each keeps its own pytest cache (its last failures).
_test-units-a: env
	@echo "== package tests, first half ($(UNITS_A))"
	@$(PYTEST_UNITS) -o cache_dir=.pytest_cache/units-a $(UNITS_A) $(call PYTEST_STATUS,tests)

_test-units-b: env
	@echo "== package tests, second half (all but $(UNITS_A)), and the book tooling's but $(BOOK_CACHE)"
	@$(PYTEST_BOOK) -o cache_dir=.pytest_cache/units-b $(addprefix --ignore=,$(UNITS_A) $(BOOK_CACHE)) \
	  $(call PYTEST_STATUS,tests)

# The tests of the book's tooling (tests/book): all of them, or in `make test` the cache
# tests, which read the quick tree, apart from the rest (with the second half above).
# The test that Sphinx builds the same site on two cores as on one reads no tree; it
# runs beside the cache tests, in the slot that would otherwise end first (and like
# them is skipped when the quick build fails).
# The tests of interruption keep a TMPDIR of their own: a build beside them sweeps a
# killed build's kernel directories from the shared one.
PYTEST_BOOK = $(SERIAL_BLAS) $(PY) -m pytest -m "not site"
BOOK_CACHE := tests/book/test_cache.py tests/book/test_sphinx_jobs.py

test-pipeline: env
	@echo "== tests of the book's tooling (runner, cache, failures, determinism)"
	@$(PYTEST_BOOK) tests/book $(call PYTEST_STATUS,tests)

_test-cache-on-book: test-quick-book
	@echo "== tests of the book's tooling: building and caching, determinism, parallel Sphinx"
	@$(PYTEST_BOOK) -o cache_dir=.pytest_cache/book-cache $(BOOK_CACHE) $(call PYTEST_STATUS,tests)

test-quick-book: env
	@echo "== every chapter with its quick parameters, and the site from them"
	@$(PY) -m nflag_book build --profile quick --jobs $(if $(JOBS),$(JOBS),$$($(CORES)))

test-site: env
	@echo "== the built site, in headless chromium"
	@$(PY) -m pytest -m site tests/test_site.py tests/test_site_pages.py tests/test_site_figures.py $(call PYTEST_STATUS,site tests)

lock:
	$(UV) pip compile pyproject.toml --extra book --extra test --generate-hashes \
	  --python-version $(LOCK_PYTHON) --python-platform x86_64-manylinux_2_28 -o $(LOCK)

clean:
	rm -rf book/_build book/chapters book/figures book/_generated book/_toc.yml \
	  book/figure-index.md book/execution-report.md
