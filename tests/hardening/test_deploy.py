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
    assert {"postgres", "gcs", "aircraft"} <= set(svc)
    assert set(doc["volumes"]) >= {"pgdata", "gcsdata", "keys"}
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
    assert "14600:14600/udp" in svc["gcs"]["ports"]
    assert "--gcs" in svc["aircraft"]["command"] and "--key-file" in svc["aircraft"]["command"]


def test_compose_config_validates(tmp_path: Path, system_dep) -> None:
    cmd = _compose_cmd()
    if cmd is None:  # skipped by a bare pytest without a client; make test installs one and fails here
        system_dep(Path("/usr/bin/docker-compose"), "Debian's docker-compose (no daemon needed): make system-deps")
        cmd = ["/usr/bin/docker-compose"]
    env = {**os.environ, "POSTGRES_PASSWORD": "validation-only"}
    r = subprocess.run([*cmd, "-f", str(COMPOSE), "config", "-q"], capture_output=True, text=True, env=env,
                       cwd=ROOT, timeout=60)
    assert r.returncode == 0, r.stderr
    # without the database password it refuses to start (no default password)
    env.pop("POSTGRES_PASSWORD")
    r = subprocess.run([*cmd, "-f", str(COMPOSE), "config", "-q"], capture_output=True, text=True, env=env,
                       cwd=tmp_path, timeout=60)
    assert r.returncode != 0 and "POSTGRES_PASSWORD" in (r.stderr + r.stdout)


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
