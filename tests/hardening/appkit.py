"""The ground station app in this process (FastAPI TestClient), with accounts, for API tests."""

from __future__ import annotations

import time
from collections.abc import Iterator
from pathlib import Path
from typing import Any

from fastapi.testclient import TestClient

from gcs.app import create_app
from gcs.auth import AuthSettings
from gcs.config import GCSSettings
from gcs.ingest.types import ReceivedFrame
from gcs.loadgen import Box, SyntheticScene

#: fast hashing for tests (production: argon2id t=3, 64 MiB)
FAST = AuthSettings(argon2_time_cost=1, argon2_memory_kib=1024, argon2_parallelism=1, bootstrap_admin=False)
PASSWORDS = {"vera": "viewer-pass-0001", "otto": "operator-pass-01", "ada": "admin-pass-00001"}
ROLE_OF = {"vera": "viewer", "otto": "operator", "ada": "admin"}


def make_app(tmp: Path, db_url: str | None = None, open_mode: bool = False, auth: AuthSettings = FAST,
             **settings: Any) -> Any:
    s = GCSSettings(**{"data_dir": tmp / "var", "database_url": db_url, "open": open_mode, "dashboard": False,
                       "auth": auth, **settings})
    return create_app(s, receiver_factory=None)


def add_people(app: Any) -> None:
    store = app.state.auth_store
    for name, pw in PASSWORDS.items():
        store.add_user(name, ROLE_OF[name], pw, by="test")


def login(app: Any, name: str) -> TestClient:
    c = TestClient(app, base_url="http://testserver")
    r = c.post("/api/v1/auth/login", json={"username": name, "password": PASSWORDS[name]})
    assert r.status_code == 200, r.text
    return c


def frames(scene: SyntheticScene, vehicle: str, n: int, start: float = 0.3, step: float = 0.02,
           flight: str | None = None) -> list[ReceivedFrame]:
    """``n`` frames flying north over ``scene`` (one ReceivedFrame each, as the receiver delivers)."""
    out = []
    t0 = time.time()
    for i in range(n):
        depth, rgb, det, pose = scene.render(start + i * step)
        det.frame = i
        meta: dict[str, Any] = {"index": i, "pose": pose.to_list(), "telemetry": {"mode": "GUIDED"}}
        if flight:
            meta["flight"] = flight
        t = t0 + i / 15
        out.append(ReceivedFrame(vehicle_id=vehicle, frame=i, t_sensor=t, t_sent=t, t_received=time.time(),
                                 metadata=meta, detection=det, depth=depth, rgb=rgb, camera=scene.camera,
                                 mission=scene.mission, complete=True))
    return out


def fly(app: Any, vehicle: str = "uav1", boxes: list[Box] | None = None, n: int = 60, **kw: Any) -> None:
    """Feed a short pass over ``boxes`` into the app's station and wait until it is stored."""
    scene = SyntheticScene(boxes=boxes if boxes is not None else [Box(0.9, 0.10)])
    st = app.state.station
    for f in frames(scene, vehicle, n, **kw):
        st.process(f)  # in order, none dropped (submit() would drop all but the newest few)
    assert st.idle(60), "station did not drain"


def flown_app(tmp: Path, **kw: Any) -> Iterator[Any]:
    """An app (``make_app(tmp, **kw)``) with the standard operators, started, after one synthetic
    flight of ``uav1`` (so alerts exist); stopped when the generator closes. For module fixtures."""
    app = make_app(tmp, **kw)
    add_people(app)
    with TestClient(app):
        fly(app)
        yield app
