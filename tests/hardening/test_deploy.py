"""Deployment files: docker-compose.yml (ground station + PostgreSQL + simulated aircraft, volumes,
health checks) validated by ``docker compose config`` where a Compose client exists (no engine
needed), the Dockerfile and the systemd unit example."""

from __future__ import annotations

import configparser
import os
import shutil
import subprocess
from pathlib import Path

import yaml
from harness import ROOT

COMPOSE = ROOT / "docker-compose.yml"


def _compose_cmd() -> list[str] | None:
    if shutil.which("docker"):
        r = subprocess.run(["docker", "compose", "version"], capture_output=True, text=True)
        if r.returncode == 0:
            return ["docker", "compose"]
    if shutil.which("docker-compose"):
        return ["docker-compose"]
    return None


def test_compose_structure() -> None:
    doc = yaml.safe_load(COMPOSE.read_text())
    svc = doc["services"]
    assert {"postgres", "gcs", "aircraft", "proxy"} <= set(svc)
    assert set(doc["volumes"]) >= {"pgdata", "gcsdata", "keys", "caddydata"}
    for name in ("postgres", "gcs", "aircraft"):
        assert svc[name].get("healthcheck", {}).get("test"), name
    assert "pg_isready" in " ".join(svc["postgres"]["healthcheck"]["test"])
    assert "/healthz" in " ".join(svc["gcs"]["healthcheck"]["test"])
    assert svc["gcs"]["depends_on"]["postgres"]["condition"] == "service_healthy"
    assert svc["aircraft"]["depends_on"]["gcs"]["condition"] == "service_healthy"
    assert any(v.startswith("pgdata:") for v in svc["postgres"]["volumes"])
    assert any(v.startswith("gcsdata:") for v in svc["gcs"]["volumes"])
    env = svc["gcs"]["environment"]
    assert env["GCS_DATABASE_URL"].startswith("postgresql+psycopg://")
    assert env["GCS_VIZ3D"] == "off"  # viser has no auth: never published
    assert "--open" not in svc["gcs"]["command"]  # authentication on
    assert "--gcs" in svc["aircraft"]["command"] and "--key-file" in svc["aircraft"]["command"]


def test_compose_puts_tls_in_front_and_keeps_secrets_out_of_the_environment() -> None:
    """Issue 15 row 20: HTTP only through the TLS proxy, the GCS port not published, the database
    password a compose secret (a file), in no environment variable."""
    doc = yaml.safe_load(COMPOSE.read_text())
    svc = doc["services"]
    gcs, proxy = svc["gcs"], svc["proxy"]
    assert gcs["ports"] == ["14600:14600/udp"]  # the link only; HTTP 8000 is not published
    assert "8000" in [str(p) for p in gcs.get("expose", [])]
    assert proxy["image"].split(":")[0] == "caddy"
    cmd = " ".join(proxy["command"])
    assert "reverse-proxy" in cmd and "--to gcs:8000" in cmd and "--internal-certs" in cmd
    assert "443:443/tcp" in proxy["ports"]
    assert doc["secrets"]["postgres_password"]["file"].startswith("./secrets/")
    for name in ("postgres", "gcs"):
        assert "postgres_password" in svc[name]["secrets"], name
    assert svc["postgres"]["environment"]["POSTGRES_PASSWORD_FILE"] == "/run/secrets/postgres_password"
    assert gcs["environment"]["GCS_DATABASE_PASSWORD_FILE"] == "/run/secrets/postgres_password"
    text = COMPOSE.read_text()
    assert "POSTGRES_PASSWORD:" not in text and "${POSTGRES_PASSWORD" not in text
    for name, s in svc.items():
        for k, v in (s.get("environment") or {}).items():
            assert "PASSWORD" not in k or k.endswith("_FILE"), (name, k)
            assert "@" not in str(v) or str(v).split("://", 1)[-1].split("@", 1)[0].count(":") == 0, (name, k)
    assert gcs["environment"]["GCS_TRUSTED_PROXIES"] == proxy["networks"]["backend"]["ipv4_address"]
    assert gcs["environment"]["GCS_AUTH__COOKIE_SECURE"] == "always"


def test_compose_config_validates(tmp_path: Path, system_dep) -> None:
    cmd = _compose_cmd()
    if cmd is None:  # skipped by a bare pytest without a client; make test installs one and fails here
        system_dep(Path("/usr/bin/docker-compose"), "Debian's docker-compose (no daemon needed): make system-deps")
        cmd = ["/usr/bin/docker-compose"]
    env = {k: v for k, v in os.environ.items() if not k.startswith(("POSTGRES_", "GCS_"))}
    r = subprocess.run([*cmd, "-f", str(COMPOSE), "config", "-q"], capture_output=True, text=True, env=env,
                       cwd=ROOT, timeout=60)
    assert r.returncode == 0, r.stderr
    r = subprocess.run([*cmd, "-f", str(COMPOSE), "config"], capture_output=True, text=True, env=env,
                       cwd=ROOT, timeout=60)
    assert r.returncode == 0 and "https://localhost" in r.stdout, r.stderr


def test_dockerfile_and_systemd_unit() -> None:
    df = (ROOT / "Dockerfile").read_text()
    assert "HEALTHCHECK" in df and "USER gcs" in df and "\".[gcs]\"" in df and "setup.py" in df  # migrations ship in the wheel
    assert "EXPOSE 8000/tcp 14600/udp" in df
    unit = configparser.ConfigParser(strict=False, interpolation=None)
    unit.optionxform = str  # type: ignore[assignment,method-assign]
    unit.read_string((ROOT / "docs" / "gcs.service").read_text())
    s = unit["Service"]
    assert "-m gcs serve" in s["ExecStart"] and s["User"] == "gcs"
    assert s["NoNewPrivileges"] == "yes" and s["ProtectSystem"] == "strict" and s["KillSignal"] == "SIGTERM"
    assert unit["Install"]["WantedBy"] == "multi-user.target"
    if shutil.which("systemd-analyze"):
        r = subprocess.run(["systemd-analyze", "verify", str(ROOT / "docs" / "gcs.service")], capture_output=True,
                           text=True)
        assert "Invalid" not in r.stderr and "Unknown" not in r.stderr, r.stderr
