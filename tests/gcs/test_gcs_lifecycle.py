"""One lifespan: the app's start-up steps run in the order listed, shutdown in reverse
(gcs/api/lifecycle.py); a failing start stops what had started."""

from __future__ import annotations

import asyncio
from pathlib import Path

import pytest
from fastapi import FastAPI
from fastapi.testclient import TestClient

from gcs.api.lifecycle import Lifecycle
from gcs.app import create_app
from gcs.config import GCSSettings


def test_create_app_lists_its_steps_in_order(tmp_path: Path) -> None:
    app = create_app(GCSSettings(data_dir=tmp_path / "var", viz3d="off"), receiver_factory=None)
    names = [s.name for s in app.state.lifecycle.steps]
    assert names == ["MQTT and webhook publishers", "station workers and event bus", "UDP receiver", "ready; streams stop first on shutdown",
                     "retention job", "vehicle key directory watch", "key retirement and session purge (hourly)"]
    with TestClient(app):
        assert app.state.retention is not None and not app.state.stopping.is_set()
    assert app.state.stopping.is_set()


def test_steps_start_in_order_stop_in_reverse_and_a_failed_start_unwinds() -> None:
    log: list[str] = []
    app = FastAPI()
    life = Lifecycle.of(app)
    assert Lifecycle.of(app) is life

    async def start_b() -> None:
        await asyncio.sleep(0)
        log.append("start b")

    life.add("a", lambda: log.append("start a"), lambda: log.append("stop a"))
    life.add("b", start_b, lambda: log.append("stop b"))
    with TestClient(app):
        assert log == ["start a", "start b"]
    assert log == ["start a", "start b", "stop b", "stop a"]

    log.clear()

    def boom() -> None:
        raise RuntimeError("c cannot start")

    life.add("c", boom, lambda: log.append("stop c"))
    with pytest.raises(RuntimeError), TestClient(app):
        pass
    assert log == ["start a", "start b", "stop b", "stop a"]  # c never started, so it is not stopped
