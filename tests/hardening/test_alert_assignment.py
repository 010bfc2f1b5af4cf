"""Alert assignment (issue 20 item 8): ``PATCH /alerts/{id}`` with ``assigned_to``, the
``assigned_to`` / ``unassigned`` filters, the history rows and the exports, on SQLite and on a
real PostgreSQL server (``db_url``), with real accounts (viewer vera, operator otto, admin ada)."""

from __future__ import annotations

import csv
import io
from pathlib import Path
from typing import Any

import pytest
from appkit import FAST, add_people, fly, login, make_app
from fastapi.testclient import TestClient
from sqlalchemy import select
from sqlalchemy.orm import Session

from gcs.db.models import Alert, AlertStatusChange
from gcs.loadgen import CAR, Box


@pytest.fixture
def flown(db_url: str, tmp_path: Path) -> Any:
    """An app on ``db_url`` after one pass over a truck and a car (two alerts), with the accounts."""
    app = make_app(tmp_path, db_url, auth=FAST)
    add_people(app)
    app.state.auth_store.add_user("olga", "operator", "operator-pass-02", by="test")
    app.state.auth_store.add_user("gone", "operator", "operator-pass-03", by="test")
    app.state.auth_store.update_user("gone", disabled=True)
    with TestClient(app):
        fly(app, boxes=[Box(0.7, 0.09), Box(1.3, -0.08, **CAR)], n=70, flight="f-1")
        yield app


def _ids(client: TestClient, **params: Any) -> list[int]:
    r = client.get("/api/v1/alerts", params={"sort": "id", **params})
    assert r.status_code == 200, r.text
    return [a["id"] for a in r.json()["items"]]


def test_assign_unassign_filters_history_and_audit(flown: Any) -> None:
    otto, ada = login(flown, "otto"), login(flown, "ada")
    first, second = _ids(otto)
    assert otto.get(f"/api/v1/alerts/{first}").json()["assigned_to"] is None
    r = otto.patch(f"/api/v1/alerts/{first}", json={"assigned_to": "me"})
    assert r.status_code == 200, r.text
    assert r.json()["assigned_to"] == "otto" and r.json()["status"] == "new" and r.json()["status_by"] is None
    assert otto.patch(f"/api/v1/alerts/{second}", json={"assigned_to": "olga"}).json()["assigned_to"] == "olga"
    # filters: a user, "me" (the caller), nobody's / somebody's
    assert _ids(otto, assigned_to="me") == [first] and _ids(ada, assigned_to="otto") == [first]
    assert _ids(ada, assigned_to="me") == [] and _ids(otto, assigned_to="olga") == [second]
    assert _ids(otto, unassigned="false") == [first, second] and _ids(otto, unassigned="true") == []
    assert otto.get("/api/v1/alerts", params={"assigned_to": "otto", "unassigned": "true"}).status_code == 422
    # a status change keeps the assignee; unassigning is null
    assert otto.patch(f"/api/v1/alerts/{first}", json={"status": "acknowledged"}).json()["assigned_to"] == "otto"
    r = otto.patch(f"/api/v1/alerts/{first}", json={"assigned_to": None, "note": "back to the pool"})
    assert r.status_code == 200 and r.json()["assigned_to"] is None and r.json()["status"] == "acknowledged"
    assert _ids(otto, unassigned="true") == [first] and _ids(otto, assigned_to="me") == []
    changes = otto.get(f"/api/v1/alerts/{first}/history").json()["status_changes"]
    assert [(c["from"], c["to"], c["assigned_from"], c["assigned_to"], c["operator"]) for c in changes] == [
        ("new", "new", None, "otto", "otto"),
        ("new", "acknowledged", "otto", "otto", "otto"),
        ("acknowledged", "acknowledged", "otto", None, "otto"),
    ]
    assert changes[-1]["note"] == "back to the pool"
    # an assignment is not a status change: undo still returns to the status before the last one
    assert otto.patch(f"/api/v1/alerts/{first}", json={"status": "new"}).status_code == 200
    audit = ada.get("/api/v1/admin/audit", params={"actor": "otto"}).json()["items"]
    patches = [e for e in audit if e["action"] == "http.PATCH" and e["target"] == f"/api/v1/alerts/{first}"]
    assert len(patches) == 4 and all(e["status"] == 200 for e in patches)
    with Session(flown.state.engine) as s:
        assert s.get(Alert, second).assigned_to == "olga"
        rows = s.execute(select(AlertStatusChange).where(AlertStatusChange.alert_id == second)).scalars().all()
        assert [(c.old_assigned_to, c.new_assigned_to) for c in rows] == [(None, "olga")]


@pytest.mark.parametrize("who, why", [("nobody-here", "no operator"), ("vera", "viewer"), ("gone", "disabled"),
                                      ("Not A Name!", "no operator")])
def test_unassignable_names_are_422_and_change_nothing(flown: Any, who: str, why: str) -> None:
    otto = login(flown, "otto")
    aid = _ids(otto)[0]
    r = otto.patch(f"/api/v1/alerts/{aid}", json={"assigned_to": who, "status": "acknowledged"})
    assert r.status_code == 422 and r.headers["content-type"].startswith("application/problem+json")
    assert why in r.json()["detail"] and r.json()["errors"][0]["loc"] == ["body", "assigned_to"]
    a = otto.get(f"/api/v1/alerts/{aid}").json()
    assert a["assigned_to"] is None and a["status"] == "new"
    assert otto.get(f"/api/v1/alerts/{aid}/history").json()["status_changes"] == []
    for bad in ("", "x" * 65, 42):
        assert otto.patch(f"/api/v1/alerts/{aid}", json={"assigned_to": bad}).status_code == 422


def test_viewer_cannot_assign_and_admin_assigns_anyone(flown: Any) -> None:
    vera, ada = login(flown, "vera"), login(flown, "ada")
    aid = _ids(vera)[0]
    r = vera.patch(f"/api/v1/alerts/{aid}", json={"assigned_to": "me"})
    assert r.status_code == 403
    assert vera.get(f"/api/v1/alerts/{aid}").json()["assigned_to"] is None
    assert _ids(vera, assigned_to="me") == []  # a viewer may still filter
    assert ada.patch(f"/api/v1/alerts/{aid}", json={"assigned_to": "otto"}).json()["assigned_to"] == "otto"
    assert ada.patch(f"/api/v1/alerts/{aid}", json={"assigned_to": "ada"}).json()["assigned_to"] == "ada"
    assert ada.patch("/api/v1/alerts/999999", json={"assigned_to": "me"}).status_code == 404


def test_exports_carry_the_assignee(flown: Any) -> None:
    otto = login(flown, "otto")
    first, second = _ids(otto)
    otto.patch(f"/api/v1/alerts/{first}", json={"assigned_to": "me"})
    rows = list(csv.DictReader(io.StringIO(otto.get("/api/v1/alerts/export", params={"format": "csv"}).text)))
    assert {int(r["id"]): r["assigned_to"] for r in rows} == {first: "otto", second: ""}
    mine = list(csv.DictReader(io.StringIO(otto.get("/api/v1/alerts/export",
                                                    params={"format": "csv", "assigned_to": "me"}).text)))
    assert [int(r["id"]) for r in mine] == [first]
    with Session(flown.state.engine) as s:  # this synthetic flight has no home: give the alerts a position
        for a in s.execute(select(Alert)).scalars():
            a.lat, a.lon = 52.0, -0.6
        s.commit()
    fc = otto.get("/api/v1/alerts/export", params={"format": "geojson"}).json()
    assert {f["id"]: f["properties"]["assigned_to"] for f in fc["features"]} == {first: "otto", second: None}
    js = otto.get("/api/v1/alerts/export", params={"format": "json", "unassigned": "true"}).json()
    assert [a["id"] for a in js] == [second] and js[0]["assigned_to"] is None


def test_an_api_token_assigns_to_its_owner(flown: Any) -> None:
    otto = login(flown, "otto")
    token = otto.post("/api/v1/auth/tokens", json={"name": "triage-bot"}).json()["token"]
    bot = TestClient(flown, headers={"Authorization": f"Bearer {token}"})
    aid = _ids(otto)[0]
    r = bot.patch(f"/api/v1/alerts/{aid}", json={"assigned_to": "me"})
    assert r.status_code == 200 and r.json()["assigned_to"] == "otto", r.text
    assert _ids(bot, assigned_to="me") == [aid]
