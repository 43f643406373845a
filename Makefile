# Two commands on a fresh machine: `make demo` (set up, train, log) and `make test`.
PYTHON ?= python3
VENV ?= .venv
BIN := $(VENV)/bin
STAMP := $(VENV)/.installed-stamp

.PHONY: setup demo test test-fast lint format bench clean

setup: $(STAMP)

$(STAMP): pyproject.toml
	test -x $(BIN)/python || $(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install --quiet --upgrade pip
	$(BIN)/python -m pip install --quiet -e '.[dev]'
	touch $(STAMP)

# Run again to continue an interrupted demo (or re-evaluate a finished one: --force replaces
# logs/demo/eval-test-medium/metrics.json and logs/demo/eval.mcap).
demo: $(STAMP)
	if [ -f logs/demo/last.pt ]; then $(BIN)/p3at train --out logs/demo --resume; \
	else $(BIN)/p3at train --out logs/demo; fi
	$(BIN)/p3at eval logs/demo --suite test-medium --mcap logs/demo/eval.mcap --force
	$(BIN)/p3at log episodes logs/demo/eval.mcap

test: lint
	$(BIN)/pytest -q

test-fast: $(STAMP)
	$(BIN)/pytest -q -m "not slow"

# mypy checks train/ under its installed name p3at_mj_train, through a link in build/typing.
lint: $(STAMP)
	$(BIN)/ruff check .
	$(BIN)/ruff format --check .
	mkdir -p build/typing && ln -sfn ../../train build/typing/p3at_mj_train
	$(BIN)/mypy

format: $(STAMP)
	$(BIN)/ruff format .
	$(BIN)/ruff check --fix .

clean:
	rm -rf $(VENV) build *.egg-info .pytest_cache .ruff_cache
