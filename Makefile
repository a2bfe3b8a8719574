SHELL := /bin/bash
# specloco: the two user commands are `make demo` and `make test`.
# .venv is built from requirements.txt (exact versions of everything, made by `make lock`), so a
# fresh clone installs today what it installed the day the lock was made.
PYTHON ?= python3
VENV   ?= .venv
BIN    := $(VENV)/bin
LOCK   := requirements.txt
STAMP  := $(VENV)/.installed-$(notdir $(LOCK))
UV_VERSION := 0.13.15
TOOLS  := .venv-tools
export JAX_COMPILATION_CACHE_DIR ?= $(CURDIR)/.cache/jax
export JAX_PLATFORMS ?= cpu

.PHONY: demo test test-slow test-latest bench lock clean wheelhouse browser docs

# --no-deps + `pip check`: the lock is the whole set; anything it lacks fails here, not at run time.
$(STAMP): $(LOCK) pyproject.toml
	test -x $(BIN)/python || $(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install --quiet --no-deps -r $(LOCK)
	$(BIN)/python -m pip install --quiet --no-deps --no-build-isolation -e .
	$(BIN)/python -m pip check
	touch $(STAMP)

demo: $(STAMP)
	$(BIN)/specloco run --preset smoke --setting mg --methods gpt55,qwen,oracle,distilled --out runs/demo

# The fast suite; `make test-slow` runs the few long tests (training, collection end to end). Both on
# TEST_WORKERS xdist workers, a test module per worker (tests/conftest.py): compiling is single-threaded,
# and the suites' budgets (pyproject.toml, suite_budgets) are for the 2-core CI machine. TEST_WORKERS=0
# runs in this process.
TEST_WORKERS ?= 2
test: $(STAMP)
	$(BIN)/python -m pytest -q -m "not slow" -n $(TEST_WORKERS) --durations=10 tests

# The browser test of report.html needs Chromium: installed here where possible (root + apt), else
# that one test skips and says so.
test-slow: $(STAMP)
	-@$(MAKE) --no-print-directory browser
	$(BIN)/python -m pytest -q -m slow -n $(TEST_WORKERS) --durations=10 tests

# The documentation site (mkdocs.yml, docs/) into the ignored site/; `--strict` fails on a broken link
# or a missing API reference, as tests/test_docs.py does.
docs: $(STAMP)
	NO_MKDOCS_2_WARNING=1 $(BIN)/mkdocs build --strict --site-dir site

bench: $(STAMP)
	@for b in benchmarks/[!_]*.py; do [ $$b = benchmarks/render.py ] && continue; echo "== $$b"; $(BIN)/python $$b || exit 1; done
	$(BIN)/python benchmarks/render.py

# Regenerate the lock from pyproject.toml's ranges. Versions already in the lock are kept where the
# ranges still allow them, so an unchanged pyproject gives an unchanged lock; `make lock UPGRADE=1`
# moves every package to the newest version the ranges allow.
$(TOOLS)/bin/uv:
	$(PYTHON) -m venv $(TOOLS)
	$(TOOLS)/bin/python -m pip install --quiet uv==$(UV_VERSION)

# requirements/lock-cuda12.txt is the same set plus the CUDA 12 jax plugin, for Linux GPU machines.
LOCK_FLAGS = requirements/build.in --universal --python-version 3.11 --custom-compile-command "make lock" \
	--quiet $(if $(UPGRADE),--upgrade)
lock: $(TOOLS)/bin/uv
	$(TOOLS)/bin/uv pip compile pyproject.toml --extra test --extra bench --extra tune --extra ray --extra docs $(LOCK_FLAGS) -o requirements.txt
	$(TOOLS)/bin/uv pip compile pyproject.toml --extra test --extra bench --extra tune --extra ray --extra docs --extra cuda12 $(LOCK_FLAGS) -o requirements/lock-cuda12.txt

# The GPU campaign's offline install (docs/gpu.md): the locked wheels a GPU image with its own CUDA jax
# lacks (brax, MuJoCo, MJX, flax, optax, orbax, ...; no jax, no CUDA), for Python $(WHEEL_PYTHONS), into
# the ignored wheelhouse/, to copy to an air-gapped GPU node. Fails if it would exceed 64 MiB (a sanity
# check: the set is about 33 MiB).
WHEEL_PYTHONS ?= 3.12 3.11
wheelhouse: $(STAMP)
	$(BIN)/python -m specloco.campaign.wheelhouse --lock requirements/lock-cuda12.txt --out wheelhouse \
	  $(foreach v,$(WHEEL_PYTHONS),--python $(v))

# The upgrade path (not CI): a separate venv with the newest versions the ranges allow, no lock.
test-latest:
	rm -rf .venv-latest
	$(PYTHON) -m venv .venv-latest
	.venv-latest/bin/python -m pip install --quiet --upgrade pip
	.venv-latest/bin/python -m pip install --quiet --upgrade -r requirements/build.in -e '.[test,bench,tune,ray,docs]'
	@echo "differences from $(LOCK):"
	@.venv-latest/bin/python -c "from specloco.versions import lock_differences as d; \
	  print('\n'.join(d('$(LOCK)')) or '  none')"
	.venv-latest/bin/python -m pytest -q -m "not slow" -n $(TEST_WORKERS) tests

# Headless Chromium for the browser test of report.html (tests/eval/test_html_browser.py, in
# `make test-slow`): Debian's package, installed only where no chromium is on PATH (~60 s, ~480 MB).
browser:
	@if command -v chromium >/dev/null 2>&1 || command -v chromium-browser >/dev/null 2>&1; then \
	  echo "chromium: $$(command -v chromium || command -v chromium-browser) is installed"; \
	elif ! command -v apt-get >/dev/null 2>&1; then \
	  echo "make browser: no apt-get here; install Chromium with your package manager (the test looks for chromium on PATH)" >&2; exit 1; \
	elif [ "$$(id -u)" != 0 ]; then \
	  echo "make browser: installing Chromium needs root; run: sudo apt-get install -y chromium" >&2; exit 1; \
	else \
	  apt-get update -q && DEBIAN_FRONTEND=noninteractive apt-get install -y -q chromium && chromium --version; \
	fi

clean:
	rm -rf $(VENV) .venv-latest $(TOOLS) .cache runs site
