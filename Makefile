# The two commands README promises: `make test` and `make demo`.
PY ?= python3
VENV := .venv
BIN := $(VENV)/bin
STAMP := $(VENV)/.installed

.PHONY: test demo install bench clean

$(BIN)/python:
	$(PY) -m venv $(VENV)

$(STAMP): $(BIN)/python pyproject.toml $(wildcard tests/js/package.json)
	$(BIN)/python -m pip install --quiet --upgrade pip
	$(BIN)/python -m pip install --quiet -e '.[test]'
	@if [ -f tests/js/package.json ]; then (cd tests/js && npm install --no-audit --no-fund --silent); fi
	touch $(STAMP)

install: $(STAMP)

test: $(STAMP)
	$(BIN)/python -m pytest -q

demo: $(STAMP)
	$(BIN)/slingdrone demo --config configs/demo.toml

bench: $(STAMP)
	$(BIN)/slingdrone bench

clean:
	rm -rf $(VENV) .pytest_cache build *.egg-info
