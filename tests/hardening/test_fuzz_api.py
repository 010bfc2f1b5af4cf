"""schemathesis (property-based requests generated from the OpenAPI spec) against every operation of
the REST API, as an admin and as an anonymous caller: no request ever gets a 5xx.

Driven through hypothesis directly (one strategy per operation) rather than schemathesis's pytest
plugin, which does not load under pytest 9 here. ``HARDENING_FUZZ_EXAMPLES`` sets the examples
per operation (default 12; the operations are about 35).
"""

from __future__ import annotations

import os
from pathlib import Path
from typing import Any

import pytest
import schemathesis
from appkit import add_people, fly, make_app
from fastapi.testclient import TestClient
from hypothesis import HealthCheck, given, settings

EXAMPLES = int(os.environ.get("HARDENING_FUZZ_EXAMPLES", "12"))
PUBLIC = {("POST", "/api/v1/auth/login"), ("GET", "/api/v1/healthz")}


@pytest.fixture(scope="module")
def api(tmp_path_factory: pytest.TempPathFactory) -> Any:
    tmp: Path = tmp_path_factory.mktemp("fuzz")
    app = make_app(tmp)
    add_people(app)
    with TestClient(app) as client:
        fly(app)
        token = (tmp / "var" / "api-token").read_text().split()[0]
        headers = {"Authorization": f"Bearer {token}"}
        schema = schemathesis.openapi.from_asgi("/api/v1/openapi.json", app, headers=headers)
        # the event stream and the WebSocket never end: not for a request/response fuzzer
        schema = schema.exclude(path_regex=r"/api/v1/(events|ws)$")
        ops = [r.ok() for r in schema.get_all_operations()]
        yield app, client, headers, ops


def _fuzz(client: TestClient, op: Any, headers: dict[str, str], n: int, seen: list[tuple[str, str, int]]) -> None:
    @given(op.as_strategy())
    @settings(max_examples=n, deadline=None, suppress_health_check=list(HealthCheck), derandomize=True,
              database=None)
    def run(case: Any) -> None:
        # our own client (app started once); schemathesis's own ASGI client would run the lifespan per call
        kw = case.as_transport_kwargs(base_url="http://testserver", headers=headers)
        if not headers:
            kw["headers"].pop("Authorization", None)
        if not kw.get("cookies"):
            kw.pop("cookies", None)
        r = client.request(**kw)
        client.cookies.clear()  # a fuzzed login must not authenticate the next case
        seen.append((case.method.upper(), op.path, r.status_code))
        assert r.status_code < 500, (case.method, case.formatted_path, case.query, case.body, r.status_code,
                                     r.text[:500])
        if r.status_code >= 400:
            ct = r.headers.get("content-type", "")
            assert ct.startswith("application/problem+json"), (op.path, r.status_code, r.headers)
        if not headers and (case.method.upper(), op.path) not in PUBLIC:
            assert r.status_code == 401, (case.method, case.formatted_path, r.status_code)

    run()


def test_no_5xx_as_admin(api: Any) -> None:
    app, client, headers, ops = api
    assert len(ops) >= 25
    seen: list[tuple[str, str, int]] = []
    for op in ops:
        _fuzz(client, op, headers, EXAMPLES, seen)
    codes = {c for _, _, c in seen}
    assert {200, 422} <= codes, codes  # both accepted and refused inputs were generated
    print(f"schemathesis: {len(seen)} requests over {len(ops)} operations, status codes {sorted(codes)}")


def test_anonymous_gets_401_never_5xx(api: Any) -> None:
    app, client, _, ops = api
    app.state.login_limiter._fail.clear()
    client.cookies.clear()
    seen: list[tuple[str, str, int]] = []
    for op in ops:
        _fuzz(client, op, {}, 3, seen)
    assert {c for m, p, c in seen if (m, p) not in PUBLIC} == {401}
