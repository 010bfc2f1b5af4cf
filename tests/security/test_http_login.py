"""Attacks on the login (issue 15, rows 7 and 15): concurrent guesses, a hashing flood, and an
attacker locking the real user out from another address. In-process (TestClient), loopback only.

Concurrency is made deterministic without sleeps: the password check is wrapped so that every
call blocks on an event until the test has seen each of the N requests either reach the check
or come back; only then is the check released.
"""

from __future__ import annotations

import sys
import threading
from pathlib import Path
from typing import Any

import pytest
from fastapi.testclient import TestClient

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "hardening"))
from appkit import FAST, PASSWORDS, add_people, make_app  # noqa: E402


class BlockedHashes:
    """Wraps ``store.passwords.verify``: counts calls and holds each until :meth:`release`."""

    def __init__(self, store: Any):
        self.store = store
        self.inner = store.passwords.verify
        self.calls = 0
        self.answers: list[Any] = []
        self.cond = threading.Condition()
        self.gate = threading.Event()
        store.passwords.verify = self.verify

    def verify(self, stored: str | None, password: str) -> tuple[bool, bool]:
        with self.cond:
            self.calls += 1
            self.cond.notify_all()
        self.gate.wait(60)
        return self.inner(stored, password)

    def answered(self, response: Any) -> None:
        with self.cond:
            self.answers.append(response)
            self.cond.notify_all()

    def wait_settled(self, n: int) -> bool:
        """Every one of ``n`` requests is either inside the check or answered."""
        with self.cond:
            return self.cond.wait_for(lambda: self.calls + len(self.answers) >= n, timeout=60)

    def release(self) -> None:
        self.gate.set()
        self.store.passwords.verify = self.inner


def _burst(app: Any, hashes: BlockedHashes, bodies: list[dict[str, str]], client: tuple[str, int]) -> list[Any]:
    threads = [threading.Thread(target=lambda b=b: hashes.answered(
        TestClient(app, client=client).post("/api/v1/auth/login", json=b))) for b in bodies]
    for t in threads:
        t.start()
    settled = hashes.wait_settled(len(bodies))
    in_check = hashes.calls
    hashes.release()
    for t in threads:
        t.join(60)
    assert settled, f"requests neither reached the check nor returned ({hashes.calls} in check)"
    assert len(hashes.answers) == len(bodies)
    hashes.calls = in_check
    return hashes.answers


def _app(tmp: Path, **auth: Any) -> Any:
    app = make_app(tmp, auth=FAST.model_copy(update=auth))
    add_people(app)
    return app


def test_row7_concurrent_wrong_passwords_are_counted_before_they_are_checked(tmp_path: Path) -> None:
    """8 concurrent wrong passwords for one user, limit 5: exactly 5 are checked."""
    app = _app(tmp_path, login_max_concurrent_hashes=16)
    hashes = BlockedHashes(app.state.auth_store)
    answers = _burst(app, hashes, [{"username": "otto", "password": f"guess-{i:04d}-xx"} for i in range(8)],
                     ("198.51.100.7", 40000))
    assert hashes.calls == 5, f"{hashes.calls} password checks for a limit of 5"
    codes = sorted(r.status_code for r in answers)
    assert codes == [401] * 5 + [429] * 3, codes
    assert all(int(r.headers["retry-after"]) >= 1 for r in answers if r.status_code == 429)


def test_row7_concurrent_hashes_are_capped_and_the_excess_is_not_hashed(tmp_path: Path) -> None:
    """8 concurrent logins (8 names, so no rate limit applies) with 2 hash slots: 2 are hashed,
    6 get 503 + Retry-After at once; none of them counts as a failure."""
    app = _app(tmp_path, login_max_concurrent_hashes=2)
    hashes = BlockedHashes(app.state.auth_store)
    answers = _burst(app, hashes, [{"username": f"user{i}", "password": "not-the-password"} for i in range(8)],
                     ("198.51.100.8", 40000))
    assert hashes.calls == 2, f"{hashes.calls} concurrent argon2 hashes with 2 slots"
    busy = [r for r in answers if r.status_code == 503]
    assert len(busy) == 6 and all(r.headers.get("retry-after") == "1" for r in busy), \
        [r.status_code for r in answers]
    # the slots are free again and the refused attempts cost the client nothing
    c = TestClient(app, client=("198.51.100.8", 40001))
    assert c.post("/api/v1/auth/login", json={"username": "otto", "password": PASSWORDS["otto"]}).status_code == 200


def test_row15_wrong_passwords_from_elsewhere_do_not_lock_the_real_user_out(tmp_path: Path) -> None:
    app = _app(tmp_path)
    attacker = TestClient(app, client=("203.0.113.66", 40000))
    for _ in range(5):
        assert attacker.post("/api/v1/auth/login", json={"username": "otto", "password": "wrong-password"}) \
            .status_code == 401
    r = attacker.post("/api/v1/auth/login", json={"username": "otto", "password": "wrong-password"})
    assert r.status_code == 429  # the attacker's address is locked out for this user
    real = TestClient(app, client=("192.0.2.10", 40000))
    r = real.post("/api/v1/auth/login", json={"username": "otto", "password": PASSWORDS["otto"]})
    assert r.status_code == 200, r.text  # e53d273: 429, the real user locked out


def test_row15_many_addresses_slow_a_name_down_but_not_its_known_browser(tmp_path: Path) -> None:
    """A distributed guess (over the global per-user threshold) slows the name down for unknown
    browsers; the user's own browser, with the device cookie of an earlier login, is not slowed."""
    app = _app(tmp_path, login_user_max_failures=12)
    real = TestClient(app, client=("192.0.2.10", 40000))
    assert real.post("/api/v1/auth/login", json={"username": "otto", "password": PASSWORDS["otto"]}).status_code == 200
    device = real.cookies.get("gcs_device")
    assert device
    for i in range(4):  # 4 addresses x 3 guesses: under the per-pair limit each, 12 for the name
        bot = TestClient(app, client=(f"203.0.113.{i}", 40000))
        for _ in range(3):
            assert bot.post("/api/v1/auth/login", json={"username": "otto", "password": "guess-guess"}) \
                .status_code == 401
    fresh = TestClient(app, client=("192.0.2.99", 40000))
    r = fresh.post("/api/v1/auth/login", json={"username": "otto", "password": PASSWORDS["otto"]})
    assert r.status_code == 429 and 1 <= int(r.headers["retry-after"]) <= 300  # slowed, for a few seconds
    travelling = TestClient(app, client=("192.0.2.200", 40000), cookies={"gcs_device": device})
    r = travelling.post("/api/v1/auth/login", json={"username": "otto", "password": PASSWORDS["otto"]})
    assert r.status_code == 200, r.text
    # a device cookie is bound to its user name: it does not exempt guesses at another name
    forged = TestClient(app, client=("203.0.113.9", 40000), cookies={"gcs_device": device})
    assert app.state.login_limiter.device_id(device, "ada") is None
    assert forged.post("/api/v1/auth/login", json={"username": "ada", "password": "guess-guess"}).status_code == 401


@pytest.mark.parametrize("path", ["/api/v1/auth/login", "/login"])
def test_row7_no_login_path_runs_more_hashes_than_the_cap(tmp_path: Path, path: str) -> None:
    app = _app(tmp_path, login_max_concurrent_hashes=1)
    hashes = BlockedHashes(app.state.auth_store)
    client = ("198.51.100.9", 40000)

    def post(i: int) -> Any:
        c = TestClient(app, client=client)
        if path == "/login":
            return c.post(path, content=f"username=u{i}&password=pw-pw-pw-pw",
                          headers={"content-type": "application/x-www-form-urlencoded"}, follow_redirects=False)
        return c.post(path, json={"username": f"u{i}", "password": "pw-pw-pw-pw"})

    threads = [threading.Thread(target=lambda i=i: hashes.answered(post(i))) for i in range(4)]
    for t in threads:
        t.start()
    settled = hashes.wait_settled(4)
    calls = hashes.calls
    hashes.release()
    for t in threads:
        t.join(60)
    assert settled and calls == 1, calls
    assert sorted(r.status_code for r in hashes.answers) == [401, 503, 503, 503]
