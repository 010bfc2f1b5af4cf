"""Helpers of the dashboard's and 3D view's end-to-end tests: a real ground station
(``python -m gcs serve --open``) on loopback ports, a flight with intruders replayed into it over
UDP (``python -m gcs replay``), and what a Playwright page said and asked for."""

from __future__ import annotations

import json
import os
import signal
import socket
import subprocess
import sys
import time
import urllib.request
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import pytest

from gcs.demo import ProcessGroup, wait_for_http

CHROMIUM = "/usr/bin/chromium"
CHROMIUM_ARGS = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
                 "--disable-background-networking", "--disable-component-update", "--disable-sync"]
SCREENSHOTS = Path(__file__).resolve().parents[2] / "artifacts" / "screenshots"
LOCAL_HOSTS = ("127.0.0.1", "localhost", "[::1]")


def free_port(kind: int = socket.SOCK_STREAM) -> int:
    with socket.socket(socket.AF_INET, kind) as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


@dataclass
class Station:
    """A running ``python -m gcs serve --open`` on loopback."""

    http: str
    udp: str
    viz3d_port: int
    key_file: Path
    data_dir: Path
    group: ProcessGroup
    log_path: Path

    @property
    def base(self) -> str:
        return f"http://{self.http}"

    def get(self, path: str) -> Any:
        with urllib.request.urlopen(self.base + path, timeout=5) as r:  # noqa: S310 - loopback
            return json.loads(r.read())


def start_station(tmp: Path, env: dict[str, str] | None = None, open_auth: bool = True) -> Station:
    """``open_auth=False``: logins on; the admin API token is ``data_dir/api-token``."""
    from onboard.link.auth import generate_key, write_key_file

    key = tmp / "uav1.key"
    write_key_file(generate_key("uav1"), key)
    http = f"127.0.0.1:{free_port()}"
    udp = f"127.0.0.1:{free_port(socket.SOCK_DGRAM)}"
    viz = free_port()
    group = ProcessGroup(grace_s=8.0)
    child = group.start(
        "gcs", [sys.executable, "-m", "gcs", "serve", *(["--open"] if open_auth else []), "--http", http, "--udp", udp,
                "--data-dir", str(tmp / "var"), "--key-file", str(key)],
        tmp / "logs", env={"GCS_VIZ3D": f"127.0.0.1:{viz}", **(env or {})},
    )
    if not wait_for_http(f"http://{http}/healthz", 60.0, ok=(200, 503), alive=child):
        group.stop()
        log = child.log_path.read_text()[-3000:] if child.log_path else ""
        pytest.fail(f"ground station did not start:\n{log}")
    assert child.log_path is not None
    return Station(http, udp, viz, key, tmp / "var", group, child.log_path)


def replay_argv(station: Station, flight: Path, speed: float) -> list[str]:
    return [sys.executable, "-m", "gcs", "replay", str(flight), "--speed", str(speed), "--gcs", station.udp,
            "--key-file", str(station.key_file)]


@dataclass
class PageLog:
    """Everything the page said and asked for."""

    requests: list[str] = field(default_factory=list)
    console: list[tuple[str, str, str]] = field(default_factory=list)  # (type, text, frame url)
    page_errors: list[str] = field(default_factory=list)

    def errors(self) -> list[str]:
        return [f"{t}: {x} ({u})" for t, x, u in self.console if t == "error"] + self.page_errors

    def external(self) -> list[str]:
        out = []
        for url in self.requests:
            if url.startswith(("data:", "blob:", "about:")):
                continue
            host = url.split("://", 1)[-1].split("/", 1)[0].rsplit(":", 1)[0]
            if host not in LOCAL_HOSTS:
                out.append(url)
        return out


def stop_process(proc: subprocess.Popen[bytes], timeout: float = 10.0) -> None:
    if proc.poll() is None:
        os.killpg(proc.pid, signal.SIGTERM)
        try:
            proc.wait(timeout)
        except subprocess.TimeoutExpired:
            os.killpg(proc.pid, signal.SIGKILL)
            proc.wait(5)


def shot(page: Any, name: str, **kw: Any) -> Path:
    path = SCREENSHOTS / name
    page.screenshot(path=str(path), **kw)
    return path


def wait_until(pred: Any, timeout: float, interval: float = 0.2, what: str = "condition") -> Any:
    deadline = time.monotonic() + timeout
    last = None
    while time.monotonic() < deadline:
        last = pred()
        if last:
            return last
        time.sleep(interval)
    raise AssertionError(f"timed out after {timeout:.0f} s waiting for {what} (last: {last!r})")


def record_intruder_flight(base: Path) -> Path:
    """flight5 (thesis scenario with intruders), 24 frames 1.2 s apart: the excavator enters the
    right-of-way in frame 7. JPEG RGB keeps the recording small and quick. Cached under ``base``."""
    from onboard.sim.record import record_flight

    out = base / "flight5-24"
    if not (out / "depth.txt").is_file():
        record_flight("flight5", out, frames=24, stride=36, rgb_ext=".jpg", log_every=0)
    return out
