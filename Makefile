# specloco: the two user commands are `make demo` and `make test`.
PYTHON ?= python3
VENV   := .venv
BIN    := $(VENV)/bin
STAMP  := $(VENV)/.installed-test
export JAX_COMPILATION_CACHE_DIR ?= $(CURDIR)/.cache/jax
export JAX_PLATFORMS ?= cpu

.PHONY: demo test test-slow bench clean

$(STAMP): pyproject.toml
	test -x $(BIN)/python || $(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install --quiet --upgrade pip
	$(BIN)/python -m pip install --quiet -e '.[test]'
	touch $(STAMP)

demo: $(STAMP)
	$(BIN)/specloco run --preset smoke --setting mg --methods gpt55,qwen,oracle --out runs/demo

# The fast suite; `make test-slow` runs the few long tests (training, collection end to end).
test: $(STAMP)
	$(BIN)/python -m pytest -q -m "not slow" --durations=10 tests

test-slow: $(STAMP)
	$(BIN)/python -m pytest -q -m slow --durations=10 tests

bench: $(STAMP)
	@for b in benchmarks/[!_]*.py; do echo "== $$b"; $(BIN)/python $$b || exit 1; done

clean:
	rm -rf $(VENV) .cache runs
