"""Issue 20 item 6: a port another program holds gives one line naming the port, for ``gcs serve``
and ``gcs demo`` (HTTP and UDP); the demo never reports another server's URLs as its own."""

from __future__ import annotations

import http.server
import socket
import subprocess
import sys
import threading
from collections.abc import Iterator
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]


def _free(kind: int) -> int:
    with socket.socket(socket.AF_INET, kind) as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


@pytest.fixture
def other_http_server() -> Iterator[int]:
    """Another program's HTTP server that answers 200 on every path (also /healthz)."""

    class Handler(http.server.BaseHTTPRequestHandler):
        def do_GET(self) -> None:  # noqa: N802 - http.server's name
            self.send_response(200)
            self.end_headers()
            self.wfile.write(b"{}")

        def log_message(self, *args: object) -> None:
            pass

    srv = http.server.ThreadingHTTPServer(("127.0.0.1", 0), Handler)
    t = threading.Thread(target=srv.serve_forever, daemon=True)
    t.start()
    yield srv.server_address[1]
    srv.shutdown()
    srv.server_close()


@pytest.fixture
def busy_udp() -> Iterator[int]:
    with socket.socket(socket.AF_INET, socket.SOCK_DGRAM) as s:
        s.bind(("127.0.0.1", 0))
        yield s.getsockname()[1]


def _run(args: list[str], tmp: Path) -> subprocess.CompletedProcess[str]:
    return subprocess.run([sys.executable, "-m", "gcs", *args], cwd=ROOT, capture_output=True, text=True, timeout=120,
                          env={"PATH": "/usr/bin:/bin", "HOME": str(tmp), "GCS_DATA_DIR": str(tmp / "var")})


def _one_line(r: subprocess.CompletedProcess[str]) -> str:
    lines = [x for x in r.stderr.splitlines() if x.strip()]
    assert r.returncode == 1 and len(lines) == 1, r.stderr[-3000:]
    assert "Traceback" not in r.stderr
    return lines[0]


def test_serve_names_a_taken_http_port(other_http_server: int, tmp_path: Path) -> None:
    udp = _free(socket.SOCK_DGRAM)
    line = _one_line(_run(["serve", "--open", "--http", f"127.0.0.1:{other_http_server}", "--udp", f"127.0.0.1:{udp}",
                           "--data-dir", str(tmp_path / "var")], tmp_path))
    assert line == (f"gcs serve: port {other_http_server} (HTTP, 127.0.0.1:{other_http_server}) is already in use by "
                    "another program; stop it or choose another with --http HOST:PORT")


def test_serve_names_a_taken_udp_port(busy_udp: int, tmp_path: Path) -> None:
    line = _one_line(_run(["serve", "--open", "--http", f"127.0.0.1:{_free(socket.SOCK_STREAM)}",
                           "--udp", f"127.0.0.1:{busy_udp}", "--data-dir", str(tmp_path / "var")], tmp_path))
    assert f"port {busy_udp} (UDP, 127.0.0.1:{busy_udp}) is already in use" in line and "--udp HOST:PORT" in line


def test_demo_never_reports_another_servers_urls(other_http_server: int, busy_udp: int, tmp_path: Path) -> None:
    free_udp = f"127.0.0.1:{_free(socket.SOCK_DGRAM)}"
    r = _run(["demo", "--http", f"127.0.0.1:{other_http_server}", "--udp", free_udp, "--viz3d", "off",
              "--data-dir", str(tmp_path / "d1")], tmp_path)
    line = _one_line(r)
    assert line.startswith(f"demo: port {other_http_server} (HTTP") and "--http HOST:PORT" in line
    assert "dashboard" not in r.stdout and "http://" not in r.stdout  # no URLs printed, nothing started
    assert not (tmp_path / "d1" / "logs").exists()
    r = _run(["demo", "--http", f"127.0.0.1:{_free(socket.SOCK_STREAM)}", "--udp", f"127.0.0.1:{busy_udp}",
              "--viz3d", "off", "--data-dir", str(tmp_path / "d2")], tmp_path)
    assert f"demo: port {busy_udp} (UDP" in _one_line(r)
