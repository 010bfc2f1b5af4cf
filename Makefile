# Everything a fresh machine needs is installed from here (CI runs `make test` on a clean clone).
SHELL := /bin/bash
PYTHON ?= python3
VENV := .venv
PY := $(VENV)/bin/python
PIP := $(PY) -m pip
STAMP := $(VENV)/.installed

.PHONY: setup test demo bench lint models clean system-deps

$(STAMP): pyproject.toml constraints.txt
	@test -x $(PY) || $(PYTHON) -m venv $(VENV)
	$(PIP) install -q --upgrade pip
	$(PIP) install -q -c constraints.txt -e ".[gcs,dev]"
	@touch $(STAMP)

setup: $(STAMP)

test: setup
	$(PY) -m pytest -q

demo: setup
	$(PY) -m onboard.demo

bench: setup
	$(PIP) install -q -c constraints.txt -e ".[bench]"
	@for b in bench/bench_*.py; do echo "== $$b"; $(PY) $$b || exit 1; done

lint: setup
	$(PY) -m ruff check onboard gcs tests bench

clean:
	rm -rf $(VENV) .pytest_cache .ruff_cache var out
