"""The deployment's TLS front (issue 15, row 20) for real: Debian's Caddy with its local CA
(``tls internal``, what docker-compose.yml's ``caddy reverse-proxy --internal-certs`` does) in front
of ``python -m gcs serve``, all on loopback ports. Checks what the proxy must preserve: the
session cookie becomes ``Secure`` (X-Forwarded-Proto from a trusted proxy), the Origin check
still matches (Host passed through), and the client address is the caller's, not the proxy's.
"""

from __future__ import annotations

import socket
import ssl
import subprocess
import sys
import time
from pathlib import Path
from typing import Any

import httpx
import pytest

from gcs.demo import ProcessGroup, wait_for_http

CADDY = Path("/usr/bin/caddy")

pytestmark = pytest.mark.slow


def _port(kind: int = socket.SOCK_STREAM) -> int:
    with socket.socket(socket.AF_INET, kind) as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def _wait_file(path: Path, proc: subprocess.Popen[bytes], timeout: float) -> bool:
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline and proc.poll() is None:
        if path.is_file() and path.stat().st_size > 0:
            return True
        time.sleep(0.1)
    return path.is_file()


@pytest.fixture(scope="module")
def front(tmp_path_factory: pytest.TempPathFactory, system_dep: Any) -> Any:
    system_dep(CADDY, "Debian's caddy: scripts/apt-install.sh /usr/bin/caddy caddy")
    tmp = tmp_path_factory.mktemp("tls")
    gcs_http, https, http = _port(), _port(), _port()
    group = ProcessGroup(grace_s=8.0)
    child = group.start("gcs", [sys.executable, "-m", "gcs", "serve", "--http", f"127.0.0.1:{gcs_http}",
                                "--udp", f"127.0.0.1:{_port(socket.SOCK_DGRAM)}", "--data-dir", str(tmp / "var"),
                                "--no-dashboard"], tmp / "logs", env={"GCS_TRUSTED_PROXIES": "127.0.0.1"})
    caddyfile = tmp / "Caddyfile"
    caddyfile.write_text(f"""{{
\tadmin off
\tskip_install_trust
\tauto_https disable_redirects
\tstorage file_system {tmp / 'caddy'}
\thttp_port {http}
\thttps_port {https}
}}
https://localhost:{https} {{
\ttls internal
\treverse_proxy 127.0.0.1:{gcs_http}
}}
""")
    log = open(tmp / "caddy.log", "wb")  # noqa: SIM115 - handed to the child
    caddy = subprocess.Popen([str(CADDY), "run", "--config", str(caddyfile), "--adapter", "caddyfile"],  # noqa: S603
                             stdout=log, stderr=subprocess.STDOUT, env={"HOME": str(tmp), "PATH": "/usr/bin:/bin"})
    try:
        assert wait_for_http(f"http://127.0.0.1:{gcs_http}/healthz", 60.0, ok=(200, 503), alive=child)
        root = tmp / "caddy" / "pki" / "authorities" / "local" / "root.crt"
        assert _wait_file(root, caddy, 30.0), (tmp / "caddy.log").read_text()[-2000:]
        base = f"https://localhost:{https}"
        deadline = time.monotonic() + 30
        while True:  # the site certificate is issued just after start
            try:
                httpx.get(base + "/healthz", verify=ssl.create_default_context(cafile=str(root)), timeout=5)
                break
            except httpx.HTTPError:
                if time.monotonic() > deadline or caddy.poll() is not None:
                    raise
                time.sleep(0.2)
        password = (tmp / "var" / "initial-admin-password").read_text().strip()
        yield {"base": base, "ca": str(root), "password": password, "direct": f"http://127.0.0.1:{gcs_http}"}
    finally:
        caddy.terminate()
        try:
            caddy.wait(10)
        except subprocess.TimeoutExpired:
            caddy.kill()
        log.close()
        group.stop()


def test_row20_behind_caddy_the_session_cookie_is_secure_and_origin_checks_hold(front: dict[str, str]) -> None:
    ca = ssl.create_default_context(cafile=front["ca"])
    with httpx.Client(base_url=front["base"], verify=ca, timeout=10) as c:
        assert c.get("/healthz").status_code == 200
        r = c.post("/api/v1/auth/login", json={"username": "admin", "password": front["password"]},
                   headers={"origin": front["base"]})
        assert r.status_code == 200, r.text
        cookie = r.headers["set-cookie"].lower()
        assert "secure" in cookie and "httponly" in cookie and "samesite=strict" in cookie
        assert c.get("/api/v1/auth/me").json()["name"] == "admin"
        r = c.post("/api/v1/admin/retention/run", headers={"origin": front["base"]})
        assert r.status_code == 200, r.text  # same origin through the proxy (Host passed through)
        r = c.post("/api/v1/admin/retention/run", headers={"origin": "https://evil.example"})
        assert r.status_code == 403
        audit = c.get("/api/v1/admin/audit", params={"action": "auth.login"}).json()["items"]
        assert audit and audit[0]["client"] == "127.0.0.1"  # X-Forwarded-For of the trusted proxy
