"""Helpers of the ground station tests: free ports, a server subprocess, an in-thread server."""

from __future__ import annotations

import contextlib
import os
import signal
import socket
import subprocess
import sys
import threading
import time
from collections.abc import Iterator
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import httpx

ROOT = Path(__file__).resolve().parents[2]
PY = sys.executable


def free_port(kind: int = socket.SOCK_STREAM) -> int:
    with socket.socket(socket.AF_INET, kind) as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


@dataclass
class ServerProcess:
    """``python -m gcs serve`` in a subprocess (kill it, restart it on the same data)."""

    data_dir: Path
    http_port: int
    udp_port: int
    extra: tuple[str, ...] = ()
    proc: subprocess.Popen | None = None
    log_path: Path | None = None

    @property
    def url(self) -> str:
        return f"http://127.0.0.1:{self.http_port}"

    def start(self, timeout: float = 30.0) -> ServerProcess:
        self.log_path = self.data_dir.parent / f"serve-{self.http_port}-{int(time.time() * 1000)}.log"
        env = {**os.environ, "PYTHONUNBUFFERED": "1"}
        cmd = [PY, "-m", "gcs", "serve", "--http", f"127.0.0.1:{self.http_port}", "--udp",
               f"127.0.0.1:{self.udp_port}", "--data-dir", str(self.data_dir), "--open", "--insecure",
               "--no-dashboard", "--log-level", "warning", *self.extra]
        self.proc = subprocess.Popen(cmd, cwd=ROOT, env=env, stdout=open(self.log_path, "w"),  # noqa: SIM115
                                     stderr=subprocess.STDOUT)
        deadline = time.monotonic() + timeout
        while time.monotonic() < deadline:
            if self.proc.poll() is not None:
                raise RuntimeError(f"gcs serve exited ({self.proc.returncode}): {self.log_path.read_text()[-2000:]}")
            try:
                if httpx.get(self.url + "/healthz", timeout=1.0).status_code == 200:
                    return self
            except httpx.HTTPError:
                pass
            time.sleep(0.2)
        self.kill()
        raise RuntimeError(f"gcs serve did not come up: {self.log_path.read_text()[-2000:]}")

    def kill(self) -> None:
        if self.proc is not None and self.proc.poll() is None:
            self.proc.kill()
            self.proc.wait(10)

    def stop(self, timeout: float = 20.0) -> int:
        """SIGTERM and wait (graceful shutdown); returns the exit code."""
        if self.proc is None:
            return 0
        if self.proc.poll() is None:
            self.proc.send_signal(signal.SIGTERM)
            try:
                self.proc.wait(timeout)
            except subprocess.TimeoutExpired:
                self.proc.kill()
                self.proc.wait(10)
        return int(self.proc.returncode or 0)

    def log(self) -> str:
        return self.log_path.read_text() if self.log_path and self.log_path.is_file() else ""


class ThreadServer:
    """The app in this process, served by uvicorn on a thread (for API tests)."""

    def __init__(self, app, port: int):  # noqa: ANN001 - FastAPI
        import uvicorn

        self.app = app
        self.port = port
        self.server = uvicorn.Server(uvicorn.Config(app, host="127.0.0.1", port=port, log_level="warning",
                                                    lifespan="on"))
        self.thread = threading.Thread(target=self.server.run, daemon=True)

    @property
    def url(self) -> str:
        return f"http://127.0.0.1:{self.port}"

    def __enter__(self) -> ThreadServer:
        self.thread.start()
        deadline = time.monotonic() + 20
        while not self.server.started:
            if time.monotonic() > deadline or not self.thread.is_alive():
                raise RuntimeError("uvicorn did not start")
            time.sleep(0.02)
        return self

    def __exit__(self, *exc: object) -> None:
        self.server.should_exit = True
        self.thread.join(15)


@contextlib.contextmanager
def alert_dialog(base: str, alert_id: int) -> Iterator[tuple[Any, list[str]]]:
    """Debian's headless Chromium (tests/web's settings) on the dashboard at ``base`` with the
    detail dialog of ``alert_id`` open: ``(page, page_errors)``."""
    from playwright import sync_api

    sys.path.insert(0, str(ROOT / "tests" / "web"))
    from webharness import CHROMIUM, CHROMIUM_ARGS

    with sync_api.sync_playwright() as p:
        browser = p.chromium.launch(executable_path=CHROMIUM, args=CHROMIUM_ARGS)
        try:
            page = browser.new_page(viewport={"width": 1600, "height": 1000})
            errors: list[str] = []
            page.on("pageerror", lambda e: errors.append(str(e)))
            page.goto(base + "/")
            item = page.locator(f"#alert-list .alert-item[data-alert-id='{alert_id}']")
            item.wait_for(timeout=15_000)
            item.click()
            yield page, errors
        finally:
            browser.close()
