# Everything a fresh machine needs is installed from here (CI runs `make test` on a clean clone).
SHELL := /bin/bash
PYTHON ?= python3
VENV := .venv
PY := $(VENV)/bin/python
PIP := $(PY) -m pip
STAMP := $(VENV)/.installed

.PHONY: setup test demo bench lint models clean system-deps open3d-deps mavproxy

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

# System packages the tests use: Chromium for the dashboard's browser tests, docker-compose to
# validate docker-compose.yml (no daemon needed), Caddy for the TLS reverse-proxy test, poppler's
# pdftoppm to check the patrol report's PDF and Pango for WeasyPrint (gcs.report), Mosquitto for the
# MQTT tests (tests/publish starts its own broker on a free port; the package's service is not used).
# PostgreSQL comes from scripts/postgres.sh.
system-deps: open3d-deps
	@scripts/apt-install.sh /usr/bin/chromium chromium
	@scripts/apt-install.sh /usr/bin/docker-compose docker-compose
	@scripts/apt-install.sh /usr/bin/caddy caddy
	@scripts/apt-install.sh pdftoppm poppler-utils
	@ldconfig -p 2>/dev/null | grep -q 'libpango-1.0.so.0 ' || scripts/apt-install.sh libpango-1.0.so.0 libpango-1.0-0 libpangoft2-1.0-0
	@scripts/apt-install.sh /usr/sbin/mosquitto mosquitto

# Open3D (tests/render2's ray caster, the benchmark's plane peer) links libusb-1.0, which a fresh
# Debian does not have: without it `import open3d` fails ("libusb-1.0.so.0: cannot open shared object").
open3d-deps:
	@ldconfig -p 2>/dev/null | grep -q 'libusb-1.0.so.0 ' || scripts/apt-install.sh libusb-1.0.so.0 libusb-1.0-0

test: setup $(MAVPROXY) system-deps
	@PGURL=$$(bash scripts/postgres.sh 2>.postgres.log) || { echo "PostgreSQL unavailable (see .postgres.log): its tests will fail"; PGURL=; }; \
	GCS_TEST_POSTGRES_URL=$$PGURL PIPEWATCH_REQUIRE_SYSTEM_DEPS=1 $(PY) -m pytest -q

demo: setup
	$(PY) -m gcs demo

bench: setup open3d-deps
	$(PIP) install -q -c constraints.txt -e ".[bench]"
	@scripts/apt-install.sh /usr/sbin/mosquitto mosquitto
	@for b in bench/bench_*.py; do echo "== $$b"; $(PY) $$b || exit 1; done

# Retrain the shipped cascades from seeds (gcs/models/README.md: recipe, numbers, ~20 min of
# training plus ~20 min of rendering on 2 cores). Training data goes to var/ and is not committed.
CASCADE_DATA := var/cascade-data
CASCADE_TRAIN := --stages 20 --max-features 30000 --seed 1 --quiet
models: setup
	$(PY) -m gcs.classify.data --out $(CASCADE_DATA) --n 1500 --test 400 --extra-person 3000 --seed 1 --reuse
	@for c in excavator truck car; do \
	  $(PY) -m gcs train-cascade --class $$c --pos $(CASCADE_DATA)/$$c/pos.npy --neg $(CASCADE_DATA)/$$c/neg.npy \
	    --out gcs/models/$$c.xml --work var/cascade-work/$$c --num-pos 2000 --num-neg 2000 $(CASCADE_TRAIN) || exit 1; \
	done
	$(PY) -m gcs train-cascade --class person --pos $(CASCADE_DATA)/person/pos.npy --neg $(CASCADE_DATA)/person/neg.npy \
	  --out gcs/models/person.xml --work var/cascade-work/person --num-pos 4000 --num-neg 3000 $(CASCADE_TRAIN)
	$(PY) bench/bench_classify.py --no-kernels --json gcs/models/evaluation.json

lint: setup
	$(PY) -m ruff check onboard gcs tests bench
	$(VENV)/bin/lint-imports --no-cache
	$(PY) -m mypy
	$(PY) -m gcs.api.typegen --check

clean:
	rm -rf $(VENV) .pytest_cache .ruff_cache var out
