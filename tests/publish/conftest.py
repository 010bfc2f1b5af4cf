"""Fixtures of the publication tests; the helpers live in pubkit.py (importable as ``pubkit``)."""

from __future__ import annotations

from collections.abc import Callable, Iterator
from pathlib import Path

import pytest
from pubkit import MOSQUITTO, Broker, Receiver, Recorder


@pytest.fixture
def broker(tmp_path: Path, system_dep: Callable[[Path, str], None]) -> Iterator[Broker]:
    system_dep(MOSQUITTO, "make system-deps installs the Debian package mosquitto")
    d = tmp_path / "mosquitto"
    d.mkdir()
    b = Broker(d)
    b.start()
    yield b
    b.stop()


@pytest.fixture
def recorder(broker: Broker) -> Iterator[Recorder]:
    r = Recorder(broker.port, "pipewatch/#")
    r.start()
    yield r
    r.stop()


@pytest.fixture
def receiver() -> Iterator[Receiver]:
    r = Receiver()
    r.start()
    yield r
    r.stop()
