# Everything a fresh machine needs is installed from here (CI runs `make test` on a clean clone).
SHELL := /bin/bash
PYTHON ?= python3
VENV := .venv
PY := $(VENV)/bin/python
PIP := $(PY) -m pip
STAMP := $(VENV)/.installed

.PHONY: setup test demo bench lint models clean system-deps mavproxy

$(STAMP): pyproject.toml constraints.txt
	@test -x $(PY) || $(PYTHON) -m venv $(VENV)
	$(PIP) install -q --upgrade pip
	$(PIP) install -q -c constraints.txt -e ".[gcs,dev]"
	@touch $(STAMP)

setup: $(STAMP)

# MAVProxy (a real MAVLink ground station, for the autopilot interoperability test) lives in its
# own venv: its opencv-python dependency would shadow opencv-contrib's cv2 in ours. It needs only
# pymavlink and a few small packages for what the test drives, hence --no-deps.
MAVPROXY_VENV := .venv-mavproxy
MAVPROXY := $(MAVPROXY_VENV)/bin/mavproxy.py
$(MAVPROXY):
	$(PYTHON) -m venv $(MAVPROXY_VENV)
	$(MAVPROXY_VENV)/bin/pip install -q --no-deps mavproxy
	$(MAVPROXY_VENV)/bin/pip install -q pymavlink pyserial pynmeagps defusedxml numpy

# System packages the tests use: Chromium for the dashboard's browser tests.
system-deps:
	@scripts/apt-install.sh /usr/bin/chromium chromium

test: setup $(MAVPROXY) system-deps
	@PGURL=$$(bash scripts/postgres.sh 2>.postgres.log) || { echo "PostgreSQL unavailable (see .postgres.log): its tests are skipped"; PGURL=; }; \
	GCS_TEST_POSTGRES_URL=$$PGURL $(PY) -m pytest -q

demo: setup
	$(PY) -m gcs demo

bench: setup
	$(PIP) install -q -c constraints.txt -e ".[bench]"
	@for b in bench/bench_*.py; do echo "== $$b"; $(PY) $$b || exit 1; done

lint: setup
	$(PY) -m ruff check onboard gcs tests bench

clean:
	rm -rf $(VENV) .pytest_cache .ruff_cache var out
