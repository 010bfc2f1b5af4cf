"""Helpers of the hardening tests: real ground station processes, PostgreSQL databases, proxies
that cut or impair traffic, and an in-process app with accounts."""

from __future__ import annotations

import contextlib
import os
import random
import selectors
import signal
import socket
import subprocess
import sys
import threading
import time
import uuid
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import httpx

ROOT = Path(__file__).resolve().parents[2]
PY = sys.executable
ADMIN_TOKEN = "hardening-admin-token-0123456789abcdef"

# Which PostgreSQL server the session uses: {"url": URL or None, "why": reason}, filled by conftest.
PG_STATE: dict[str, str | None] = {}


def free_port(kind: int = socket.SOCK_STREAM) -> int:
    with socket.socket(socket.AF_INET, kind) as s:
        s.bind(("127.0.0.1", 0))
        return int(s.getsockname()[1])


def wait_until(pred: Any, timeout: float, interval: float = 0.1, what: str = "condition") -> Any:
    deadline = time.monotonic() + timeout
    last = None
    while time.monotonic() < deadline:
        last = pred()
        if last:
            return last
        time.sleep(interval)
    raise AssertionError(f"timed out after {timeout:.0f} s waiting for {what} (last: {last!r})")


# ================================================================ PostgreSQL
def start_postgres() -> tuple[str | None, str]:
    """``(server URL or None, reason)``: $GCS_TEST_POSTGRES_URL, else ``scripts/postgres.sh``."""
    url = os.environ.get("GCS_TEST_POSTGRES_URL")
    if url:
        return url, "GCS_TEST_POSTGRES_URL"
    try:
        r = subprocess.run(["bash", str(ROOT / "scripts" / "postgres.sh")], capture_output=True, text=True,
                           timeout=600)
    except (OSError, subprocess.TimeoutExpired) as exc:
        return None, f"scripts/postgres.sh failed to run: {exc}"
    if r.returncode != 0 or not r.stdout.strip():
        return None, f"scripts/postgres.sh exit {r.returncode}: {r.stderr.strip().splitlines()[-1:] or ''}"
    return r.stdout.strip().splitlines()[-1], "scripts/postgres.sh"


def _admin_conninfo(server_url: str) -> str:
    from sqlalchemy.engine import make_url

    u = make_url(server_url)
    return f"host={u.host} port={u.port} user={u.username} dbname=postgres" + (
        f" password={u.password}" if u.password else "")


def create_database(server_url: str) -> str:
    """A new empty database on the server; returns its URL."""
    import psycopg
    from sqlalchemy.engine import make_url

    name = "t_" + uuid.uuid4().hex[:12]
    with psycopg.connect(_admin_conninfo(server_url), autocommit=True) as c:
        c.execute(f'CREATE DATABASE "{name}"')
    return make_url(server_url).set(database=name).render_as_string(hide_password=False)


def drop_database(url: str) -> None:
    import psycopg
    from sqlalchemy.engine import make_url

    name = make_url(url).database
    with contextlib.suppress(Exception), psycopg.connect(_admin_conninfo(url), autocommit=True) as c:
        c.execute(f'DROP DATABASE IF EXISTS "{name}" WITH (FORCE)')


# ================================================================== processes
@dataclass
class GcsProcess:
    """``python -m gcs serve`` (authentication on: API access with a static admin token)."""

    data_dir: Path
    database_url: str | None = None
    http_port: int = field(default_factory=free_port)
    udp_port: int = field(default_factory=lambda: free_port(socket.SOCK_DGRAM))
    key_file: Path | None = None
    extra: tuple[str, ...] = ()
    env: dict[str, str] = field(default_factory=dict)
    proc: subprocess.Popen | None = None
    logs: list[Path] = field(default_factory=list)

    @property
    def url(self) -> str:
        return f"http://127.0.0.1:{self.http_port}"

    @property
    def udp(self) -> tuple[str, int]:
        return ("127.0.0.1", self.udp_port)

    @property
    def headers(self) -> dict[str, str]:
        return {"Authorization": f"Bearer {ADMIN_TOKEN}"}

    def start(self, timeout: float = 60.0) -> GcsProcess:
        self.data_dir.mkdir(parents=True, exist_ok=True)
        tokens = self.data_dir.parent / f"tokens-{self.http_port}.txt"
        tokens.write_text(f"{ADMIN_TOKEN} admin tester\n")
        log = self.data_dir.parent / f"gcs-{self.http_port}-{len(self.logs)}.log"
        self.logs.append(log)
        cmd = [PY, "-m", "gcs", "serve", "--http", f"127.0.0.1:{self.http_port}", "--udp", f"127.0.0.1:{self.udp_port}",
               "--data-dir", str(self.data_dir), "--no-dashboard", "--log-level", "info", *self.extra]
        if self.database_url:
            cmd += ["--database-url", self.database_url]
        if self.key_file is not None:
            cmd += ["--key-file", str(self.key_file)]
        env = {**os.environ, "PYTHONUNBUFFERED": "1", "GCS_API_TOKENS_FILE": str(tokens),
               "GCS_AUTH__ARGON2_MEMORY_KIB": "1024", "GCS_AUTH__ARGON2_TIME_COST": "1", **self.env}
        with open(log, "w") as out:
            self.proc = subprocess.Popen(cmd, cwd=ROOT, env=env, stdout=out, stderr=subprocess.STDOUT,
                                         start_new_session=True)
        deadline = time.monotonic() + timeout
        while time.monotonic() < deadline:
            if self.proc.poll() is not None:
                raise RuntimeError(f"gcs serve exited ({self.proc.returncode}):\n{self.log()[-3000:]}")
            with contextlib.suppress(httpx.HTTPError):
                if httpx.get(self.url + "/healthz", timeout=1.0).status_code in (200, 503):
                    return self
            time.sleep(0.2)
        self.kill()
        raise RuntimeError(f"gcs serve did not come up:\n{self.log()[-3000:]}")

    def get(self, path: str, **kw: Any) -> httpx.Response:
        return httpx.get(self.url + path, headers=self.headers, timeout=10.0, **kw)

    def alerts(self, **params: Any) -> list[dict[str, Any]]:
        r = self.get("/api/v1/alerts", params={"limit": 1000, **params})
        r.raise_for_status()
        return r.json()["items"]

    def metric(self, name: str, **labels: str) -> float:
        """Sum of the samples of ``name`` (with these labels) in /metrics."""
        text = self.get("/metrics").text
        total = 0.0
        for line in text.splitlines():
            if (line.startswith(name) and line[len(name)] in " {"
                    and all(f'{k}="{v}"' in line for k, v in labels.items())):
                total += float(line.rsplit(" ", 1)[1])
        return total

    def alive(self) -> bool:
        return self.proc is not None and self.proc.poll() is None

    def kill(self, sig: int = signal.SIGKILL) -> None:
        if self.alive():
            assert self.proc is not None
            os.killpg(self.proc.pid, sig)
            self.proc.wait(20)

    def stop(self, timeout: float = 30.0) -> int:
        if self.proc is None:
            return 0
        if self.proc.poll() is None:
            os.killpg(self.proc.pid, signal.SIGTERM)
            try:
                self.proc.wait(timeout)
            except subprocess.TimeoutExpired:
                os.killpg(self.proc.pid, signal.SIGKILL)
                self.proc.wait(10)
        return int(self.proc.returncode or 0)

    def log(self) -> str:
        return "\n".join(p.read_text() for p in self.logs if p.is_file())


def make_key(path: Path, vehicle: str) -> Any:
    from onboard.link.auth import generate_key, write_key_file

    entry = generate_key(vehicle)
    write_key_file(entry, path)
    return entry


def keyring_dir(path: Path, vehicles: list[str]) -> dict[str, Any]:
    path.mkdir(parents=True, exist_ok=True)
    return {v: make_key(path / f"{v}.key", v) for v in vehicles}


# ==================================================================== proxies
class TcpProxy:
    """127.0.0.1:port -> target; :meth:`cut` drops every connection and refuses new ones until
    :meth:`restore` (a database that is unreachable, as after a network partition or a crash)."""

    def __init__(self, target: tuple[str, int]):
        self.target = target
        self.listener = socket.socket()
        self.listener.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)
        self.listener.bind(("127.0.0.1", 0))
        self.listener.listen(64)
        self.port = self.listener.getsockname()[1]
        self._conns: list[socket.socket] = []
        self._lock = threading.Lock()
        self._cut = threading.Event()
        self._stop = threading.Event()
        threading.Thread(target=self._accept, daemon=True).start()

    def _accept(self) -> None:
        self.listener.settimeout(0.2)
        while not self._stop.is_set():
            try:
                c, _ = self.listener.accept()
            except (TimeoutError, OSError):
                continue
            if self._cut.is_set():
                c.close()
                continue
            try:
                u = socket.create_connection(self.target, timeout=5)
            except OSError:
                c.close()
                continue
            with self._lock:
                self._conns += [c, u]
            threading.Thread(target=self._pump, args=(c, u), daemon=True).start()

    def _pump(self, a: socket.socket, b: socket.socket) -> None:
        sel = selectors.DefaultSelector()
        sel.register(a, selectors.EVENT_READ, b)
        sel.register(b, selectors.EVENT_READ, a)
        try:
            while not self._stop.is_set() and not self._cut.is_set():
                for key, _ in sel.select(0.2):
                    data = key.fileobj.recv(65536)  # type: ignore[union-attr]
                    if not data:
                        return
                    key.data.sendall(data)
        except OSError:
            return
        finally:
            for s in (a, b):
                with contextlib.suppress(OSError):
                    s.close()

    def cut(self) -> None:
        self._cut.set()
        with self._lock:
            for s in self._conns:
                with contextlib.suppress(OSError):
                    s.shutdown(socket.SHUT_RDWR)
                    s.close()
            self._conns.clear()

    def restore(self) -> None:
        self._cut.clear()

    def close(self) -> None:
        self._stop.set()
        self.cut()
        self.listener.close()


class UdpImpairer:
    """A UDP relay aircraft -> proxy -> ground station that drops ``loss`` of the datagrams and
    delays ``reorder`` of them by 5-60 ms (so they arrive after later ones); replies are relayed
    back unimpaired. ``cut`` drops everything in both directions."""

    def __init__(self, target: tuple[str, int], loss: float = 0.0, reorder: float = 0.0, seed: int = 1):
        self.target = target
        self.loss = loss
        self.reorder = reorder
        self.rng = random.Random(seed)
        self.sock = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
        self.sock.bind(("127.0.0.1", 0))
        self.sock.settimeout(0.05)
        self.up = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
        self.up.bind(("127.0.0.1", 0))
        self.up.settimeout(0.05)
        self.port = self.sock.getsockname()[1]
        self.client: tuple[str, int] | None = None
        self.counts = {"in": 0, "dropped": 0, "delayed": 0, "forwarded": 0, "replies": 0, "cut": 0}
        self.cutting = False
        self._delayed: list[tuple[float, bytes]] = []
        self._stop = threading.Event()
        self._threads = [threading.Thread(target=self._down, daemon=True), threading.Thread(target=self._back,
                                                                                            daemon=True)]
        for t in self._threads:
            t.start()

    @property
    def address(self) -> tuple[str, int]:
        return ("127.0.0.1", self.port)

    def _down(self) -> None:
        while not self._stop.is_set():
            now = time.monotonic()
            due = [d for d in self._delayed if d[0] <= now]
            if due:
                self._delayed = [d for d in self._delayed if d[0] > now]
                for _, data in due:
                    with contextlib.suppress(OSError):
                        self.up.sendto(data, self.target)
                    self.counts["forwarded"] += 1
            try:
                data, addr = self.sock.recvfrom(65536)
            except (TimeoutError, OSError):
                continue
            self.client = addr
            self.counts["in"] += 1
            if self.cutting:
                self.counts["cut"] += 1
                continue
            r = self.rng.random()
            if r < self.loss:
                self.counts["dropped"] += 1
                continue
            if self.rng.random() < self.reorder:
                self.counts["delayed"] += 1
                self._delayed.append((time.monotonic() + self.rng.uniform(0.005, 0.06), data))
                continue
            with contextlib.suppress(OSError):
                self.up.sendto(data, self.target)
            self.counts["forwarded"] += 1

    def _back(self) -> None:
        while not self._stop.is_set():
            try:
                data, _ = self.up.recvfrom(65536)
            except (TimeoutError, OSError):
                continue
            if self.client is not None and not self.cutting:
                with contextlib.suppress(OSError):
                    self.sock.sendto(data, self.client)
                self.counts["replies"] += 1

    def close(self) -> None:
        self._stop.set()
        for t in self._threads:
            t.join(2)
        self.sock.close()
        self.up.close()


def rss_kib(pid: int) -> int:
    with open(f"/proc/{pid}/status") as f:
        for line in f:
            if line.startswith("VmRSS:"):
                return int(line.split()[1])
    return 0
