"""Database engine and schema migrations.

SQLite by default (``DATA_DIR/gcs.db``): WAL journal (readers never block the writer), a busy
timeout (a locked database waits rather than fails), ``synchronous`` FULL by default (a
committed alert survives a crash *and* a power cut), foreign keys on. Any other SQLAlchemy URL
(``GCS_DATABASE_URL``, e.g. ``postgresql+psycopg://gcs@localhost/gcs``) works unchanged.

:func:`upgrade` runs ``alembic upgrade head`` programmatically at start-up, from the
``migrations/`` directory of the repository, which the wheel ships as the package
``gcs.migrations`` (``setup.py``), so a plain ``pip install .`` migrates too; ``alembic.ini`` at
the repository root points at the same directory for command-line use.
"""

from __future__ import annotations

import importlib.util
import logging
from pathlib import Path

from sqlalchemy import Engine, create_engine, event
from sqlalchemy.engine import make_url

__all__ = ["MIGRATIONS_DIR", "alembic_config", "make_engine", "upgrade"]

log = logging.getLogger(__name__)



def _migrations_dir() -> Path:
    """Where the Alembic scripts are: the installed ``gcs.migrations`` package (the repository's
    ``migrations/`` under an editable install), else ``migrations/`` beside the source tree."""
    spec = importlib.util.find_spec("gcs.migrations")
    if spec is not None and spec.submodule_search_locations:
        return Path(next(iter(spec.submodule_search_locations))).resolve()
    return Path(__file__).resolve().parents[2] / "migrations"


MIGRATIONS_DIR = _migrations_dir()


def make_engine(url: str, busy_timeout_ms: int = 5000, synchronous: str = "FULL", echo: bool = False) -> Engine:
    """An engine for ``url``; SQLite files get their directory created and the pragmas above."""
    u = make_url(url)
    kwargs: dict = {"echo": echo, "future": True}
    if u.get_backend_name() == "sqlite":
        db = u.database
        if db and db != ":memory:":
            Path(db).parent.mkdir(parents=True, exist_ok=True)
        kwargs["connect_args"] = {"timeout": busy_timeout_ms / 1000.0, "check_same_thread": False}
    else:
        kwargs["pool_pre_ping"] = True
    engine = create_engine(u, **kwargs)
    if u.get_backend_name() == "sqlite":
        sync = synchronous.upper()
        if sync not in ("OFF", "NORMAL", "FULL", "EXTRA"):
            raise ValueError(f"sqlite synchronous must be OFF, NORMAL, FULL or EXTRA, got {synchronous!r}")

        @event.listens_for(engine, "connect")
        def _pragmas(dbapi_conn, _record) -> None:  # noqa: ANN001 - DB-API connection
            cur = dbapi_conn.cursor()
            cur.execute("PRAGMA journal_mode=WAL")
            cur.execute(f"PRAGMA busy_timeout={int(busy_timeout_ms)}")
            cur.execute(f"PRAGMA synchronous={sync}")
            cur.execute("PRAGMA foreign_keys=ON")
            cur.close()

    return engine


def alembic_config(url: str | None = None):  # noqa: ANN201 - alembic.config.Config
    """An Alembic ``Config`` for our ``migrations/`` (no ini file needed)."""
    from alembic.config import Config

    cfg = Config()
    cfg.set_main_option("script_location", str(MIGRATIONS_DIR))
    if url is not None:
        cfg.set_main_option("sqlalchemy.url", url.replace("%", "%%"))
    return cfg


def upgrade(engine: Engine, revision: str = "head") -> None:
    """``alembic upgrade head`` on ``engine`` (idempotent)."""
    from alembic import command

    if not (MIGRATIONS_DIR / "env.py").is_file():
        raise RuntimeError(f"{MIGRATIONS_DIR}: Alembic migrations not found")
    cfg = alembic_config()
    alembic_log = logging.getLogger("alembic")
    level = alembic_log.level
    alembic_log.setLevel(max(logging.WARNING, level))  # its per-plugin INFO lines are noise at start-up
    try:
        with engine.begin() as conn:
            cfg.attributes["connection"] = conn
            command.upgrade(cfg, revision)
    finally:
        alembic_log.setLevel(level)
    log.debug("database at %s upgraded to %s", engine.url.render_as_string(hide_password=True), revision)
