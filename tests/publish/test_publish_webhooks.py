"""Webhooks against a local HTTP receiver on 127.0.0.1: signature, retries, giving up, cooldown,
admin-only API, no secret after creation, refused targets (issue 17, item 2)."""

from __future__ import annotations

import json
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import pytest
from appkit import add_people, fly, login, make_app
from fastapi.testclient import TestClient
from pubkit import Receiver, wait_for

from gcs.publish.signing import verify

SECRET = "s3cret-of-at-least-16"
FAST = {"allow_private_targets": True, "backoff_s": 0.05, "backoff_max_s": 0.2, "max_attempts": 3, "cooldown_s": 60}


@pytest.fixture
def app(tmp_path: Path) -> Iterator[Any]:
    a = make_app(tmp_path, webhooks=FAST, alerts={"end_after_s": 0.5})
    add_people(a)
    with TestClient(a):
        yield a


def _add(admin: TestClient, url: str, **kw: Any) -> dict[str, Any]:
    r = admin.post("/api/v1/admin/webhooks", json={"name": "control room", "url": url, "secret": SECRET, **kw})
    assert r.status_code == 201, r.text
    return r.json()


def _log(admin: TestClient, hook: dict[str, Any]) -> list[dict[str, Any]]:
    return admin.get(f"/api/v1/admin/webhooks/{hook['id']}/deliveries").json()["items"]


def _alert(app: Any, kind: str, aid: int = 7, active: bool = True, **kw: Any) -> None:
    app.state.bus.publish(f"alert.{kind}", {"id": aid, "active": active, "class_name": "truck", "score_max": 0.8,
                                            "vehicle_id": "uav1", "status": "new", **kw})


def test_a_new_alert_is_delivered_signed(app: Any, receiver: Receiver) -> None:
    admin = login(app, "ada")
    hook = _add(admin, receiver.url, events=["new", "end"])
    fly(app)
    wait_for(lambda: len(receiver.requests) >= 2, 30, "the new and end deliveries")
    by_type = {json.loads(b)["type"]: (h, b) for h, b in receiver.requests}  # 2 workers: any order
    assert set(by_type) == {"new", "end"}, list(by_type)
    headers, body = by_type["new"]
    assert verify(SECRET, body, headers["x-pipewatch-signature-256"])
    assert not verify("another-secret-16chars", body, headers["x-pipewatch-signature-256"])
    msg = json.loads(body)
    assert msg["type"] == "new" and msg["after"]["id"] == msg["id"] and msg["before"] is None
    assert headers["x-pipewatch-delivery"] == msg["delivery_id"] and int(headers["x-pipewatch-timestamp"]) > 0
    assert verify(SECRET, by_type["end"][1], by_type["end"][0]["x-pipewatch-signature-256"])
    wait_for(lambda: all(d["status"] == "delivered" for d in _log(admin, hook)), 10, "the log to say delivered")
    d = _log(admin, hook)[-1]
    assert d["http_status"] == 200 and d["attempts"] == 1 and d["latency_ms"] > 0 and d["alert_id"] == msg["id"]


def test_retries_on_500_then_delivers(app: Any, receiver: Receiver) -> None:
    admin = login(app, "ada")
    hook = _add(admin, receiver.url)
    receiver.codes = [500, 503]
    _alert(app, "new")
    wait_for(lambda: _log(admin, hook) and _log(admin, hook)[0]["status"] == "delivered", 20, "delivery after retries")
    d = _log(admin, hook)[0]
    assert d["attempts"] == 3 and d["http_status"] == 200 and len(receiver.requests) == 3
    ids = {h["x-pipewatch-delivery"] for h, _ in receiver.requests}
    assert len(ids) == 1, "a retry is the same delivery (same id, same signed body)"
    assert len({b for _, b in receiver.requests}) == 1


def test_gives_up_after_the_limit_and_the_log_says_why(app: Any, receiver: Receiver) -> None:
    admin = login(app, "ada")
    hook = _add(admin, receiver.url)
    receiver.codes = [500] * 10
    _alert(app, "new")
    wait_for(lambda: _log(admin, hook) and _log(admin, hook)[0]["status"] == "failed", 20, "the delivery to fail")
    d = _log(admin, hook)[0]
    assert d["attempts"] == 3 and d["http_status"] == 500 and len(receiver.requests) == 3
    assert d["error"].startswith("gave up after 3 attempts: HTTP 500"), d["error"]


def test_a_4xx_is_not_retried(app: Any, receiver: Receiver) -> None:
    admin = login(app, "ada")
    hook = _add(admin, receiver.url)
    receiver.codes = [404]
    _alert(app, "new")
    wait_for(lambda: _log(admin, hook) and _log(admin, hook)[0]["status"] == "failed", 20, "the delivery to fail")
    assert _log(admin, hook)[0]["error"].startswith("not retried: HTTP 404") and len(receiver.requests) == 1


def test_cooldown_a_flickering_alert_pages_once(app: Any, receiver: Receiver) -> None:
    admin = login(app, "ada")
    hook = _add(admin, receiver.url, events=["new", "end"])
    _alert(app, "new")
    for _ in range(3):  # ends, is seen again (re-open = "new" for the filter), ends ...
        _alert(app, "end", active=False)
        _alert(app, "update", active=True)
    _alert(app, "end", active=False)
    _alert(app, "new", aid=8)  # another alert is not held back
    wait_for(lambda: "gcs_webhook_suppressed_total 6" in app.state.metrics.render(), 20, "6 held back")
    wait_for(lambda: len(_log(admin, hook)) == 3, 20, "3 deliveries")
    wait_for(lambda: all(d["status"] == "delivered" for d in _log(admin, hook)), 20, "the deliveries")
    got = sorted((json.loads(b)["id"], json.loads(b)["event"]) for _, b in receiver.requests)
    assert got == [(7, "end"), (7, "new"), (8, "new")]


def test_filters_class_score_vehicle_status(app: Any, receiver: Receiver) -> None:
    admin = login(app, "ada")
    hook = _add(admin, receiver.url, classes=["excavator"], min_score=0.5, vehicle_id="uav1")
    _alert(app, "new", aid=1, class_name="truck")
    _alert(app, "new", aid=2, class_name="excavator", score_max=0.4)
    _alert(app, "new", aid=3, class_name="excavator", vehicle_id="uav2")
    _alert(app, "new", aid=4, class_name="excavator", status="permitted")
    _alert(app, "new", aid=5, class_name="excavator")
    wait_for(lambda: len(receiver.requests) == 1, 20, "the one matching alert")  # the last: the rest came before
    assert len(_log(admin, hook)) == 1
    assert json.loads(receiver.requests[0][1])["id"] == 5


def test_admin_only_secret_never_returned_and_test_button(app: Any, receiver: Receiver) -> None:
    admin = login(app, "ada")
    created = _add(admin, receiver.url)
    assert created["secret"] == SECRET
    for who in ("vera", "otto"):
        c = login(app, who)
        assert c.get("/api/v1/admin/webhooks").status_code == 403
        assert c.post("/api/v1/admin/webhooks", json={"name": "x", "url": receiver.url}).status_code == 403
        assert c.post(f"/api/v1/admin/webhooks/{created['id']}/test").status_code == 403
        assert c.delete(f"/api/v1/admin/webhooks/{created['id']}").status_code == 403
    assert TestClient(app).get("/api/v1/admin/webhooks").status_code == 401
    listing = admin.get("/api/v1/admin/webhooks")
    assert SECRET not in listing.text and "secret" not in listing.json()["items"][0]
    r = admin.post(f"/api/v1/admin/webhooks/{created['id']}/test")
    assert r.status_code == 200 and r.json()["status"] == "delivered" and r.json()["event"] == "test"
    headers, body = receiver.requests[-1]
    assert verify(SECRET, body, headers["x-pipewatch-signature-256"]) and json.loads(body)["type"] == "test"
    gen = admin.post("/api/v1/admin/webhooks", json={"name": "gen", "url": receiver.url}).json()
    assert len(gen["secret"]) >= 32
    assert admin.delete(f"/api/v1/admin/webhooks/{created['id']}").json() == {"removed": created["id"]}
    assert admin.get(f"/api/v1/admin/webhooks/{created['id']}/deliveries").status_code == 404


@pytest.mark.parametrize("url", ["file:///etc/passwd", "gopher://127.0.0.1:70/", "ftp://example.org/x",
                                 "http://user:pw@example.org/", "http:///nohost"])
def test_non_http_urls_are_refused(app: Any, url: str) -> None:
    r = login(app, "ada").post("/api/v1/admin/webhooks", json={"name": "x", "url": url})
    assert r.status_code == 422, r.text


def test_private_targets_are_refused_unless_allowed(tmp_path: Path, receiver: Receiver) -> None:
    a = make_app(tmp_path, webhooks={**FAST, "allow_private_targets": False})
    add_people(a)
    with TestClient(a):
        admin = login(a, "ada")
        hook = _add(admin, receiver.url)
        d = admin.post(f"/api/v1/admin/webhooks/{hook['id']}/test").json()
        assert d["status"] == "failed" and "non-public address (127.0.0.1)" in d["error"], d
        assert receiver.requests == []


def test_a_pending_delivery_resumes_after_a_restart(tmp_path: Path, receiver: Receiver) -> None:
    slow = {**FAST, "backoff_s": 3600, "backoff_max_s": 3600, "max_attempts": 5}  # next try: after the restart
    a = make_app(tmp_path, webhooks=slow)
    add_people(a)
    receiver.codes = [500]
    with TestClient(a):
        admin = login(a, "ada")
        hook = _add(admin, receiver.url)
        _alert(a, "new")
        wait_for(lambda: _log(admin, hook) and _log(admin, hook)[0]["attempts"] == 1, 20, "the first attempt")
        assert _log(admin, hook)[0]["status"] == "pending"
    b = make_app(tmp_path, webhooks=slow)
    with TestClient(b):
        admin = login(b, "ada")
        wait_for(lambda: _log(admin, hook)[0]["status"] == "delivered", 20, "the resumed delivery")
        d = _log(admin, hook)[0]
        assert d["attempts"] == 2 and len(receiver.requests) == 2
        assert receiver.requests[0][1] == receiver.requests[1][1], "the same signed body"
