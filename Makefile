# README's commands: `make test`, `make demo`; the rest are for maintainers and CI.
PY ?= python3
VENV := .venv
BIN := $(VENV)/bin
STAMP := $(VENV)/.installed

.PHONY: test demo install bench wheel wheel-smoke test-pythons vendor-js clean

$(BIN)/python:
	$(PY) -m venv $(VENV)

$(STAMP): $(BIN)/python pyproject.toml tests/js/package.json tests/js/package-lock.json
	$(BIN)/python -m pip install --quiet --upgrade pip
	$(BIN)/python -m pip install --quiet -e '.[test]'
	cd tests/js && npm ci --no-audit --no-fund --silent
	touch $(STAMP)

install: $(STAMP)

test: $(STAMP)
	$(BIN)/python -m pytest -q -n 3 --dist loadfile --durations=25

demo: $(STAMP)
	$(BIN)/slingdrone demo

bench: $(STAMP)
	$(BIN)/slingdrone bench

# The wheel (web_assets/ and configs/ inside) into dist/.
wheel: $(STAMP)
	$(BIN)/python -m pip wheel --quiet --no-deps --wheel-dir dist .

# Build the wheel, install it non-editable into a fresh venv and run the demo and pages from it.
wheel-smoke:
	PY=$(PY) scripts/wheel_smoke.sh

# The suite once per installed Python that requires-python admits (3.11, 3.12, 3.13).
test-pythons:
	scripts/test_pythons.sh

# Re-vendor the browser JS (needs npm and the registry; the result is committed).
vendor-js:
	node scripts/vendor_js.mjs

clean:
	rm -rf $(VENV) .venv-py* .pytest_cache build dist *.egg-info
