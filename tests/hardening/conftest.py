"""Fixtures of the hardening tests.

``db_url`` is parametrised over SQLite and a real PostgreSQL server: the one named by
``GCS_TEST_POSTGRES_URL`` (``make test`` starts it with ``scripts/postgres.sh``), else the one
``scripts/postgres.sh`` installs (Debian packages) and starts here. Each test gets a fresh
database. Without a server the PostgreSQL cases are skipped, with the reason, in a bare pytest
run, and fail under ``make test`` (``PIPEWATCH_REQUIRE_SYSTEM_DEPS=1``), which installs one.
"""

from __future__ import annotations

import os
import sys
from collections.abc import Iterator
from pathlib import Path

import pytest

sys.path.insert(0, str(Path(__file__).resolve().parent))

from harness import PG_STATE as _PG  # noqa: E402
from harness import create_database, drop_database, start_postgres  # noqa: E402


@pytest.fixture(scope="session")
def pg_server() -> str:
    """URL of a PostgreSQL server (its ``gcs`` database); skips when none can be had."""
    if "url" not in _PG:
        _PG["url"], _PG["why"] = start_postgres()
    if not _PG["url"]:
        reason = f"PostgreSQL unavailable ({_PG['why']})"
        if os.environ.get("PIPEWATCH_REQUIRE_SYSTEM_DEPS"):  # make test installs and starts it
            pytest.fail(reason + "; make test installs it (scripts/postgres.sh), so this is a set-up failure")
        pytest.skip(reason + "; the SQLite cases still ran")
    return str(_PG["url"])


@pytest.fixture
def pg_url(pg_server: str) -> Iterator[str]:
    """A fresh, empty PostgreSQL database for one test."""
    url = create_database(pg_server)
    yield url
    drop_database(url)


@pytest.fixture(params=["sqlite", "postgresql"])
def db_url(request: pytest.FixtureRequest, tmp_path: Path) -> Iterator[str]:
    """A fresh database URL: SQLite file, or a new PostgreSQL database."""
    if request.param == "sqlite":
        yield f"sqlite:///{tmp_path / 'gcs.db'}"
        return
    server = request.getfixturevalue("pg_server")
    url = create_database(server)
    yield url
    drop_database(url)
