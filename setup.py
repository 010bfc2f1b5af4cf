"""Packaging shim: everything is declared in pyproject.toml except one mapping pyproject cannot say.

The Alembic migrations live at the repository root (``migrations/``, where ``alembic.ini`` and
developers expect them) but must ship inside the wheel, so that ``pip install .`` followed by
``gcs serve`` creates and migrates its database. They are installed as the package
``gcs.migrations`` (``gcs.db.engine`` finds them there); an editable install maps the same name
onto the source directory.
"""

from setuptools import find_packages, setup

MIGRATION_PACKAGES = ["gcs.migrations", "gcs.migrations.versions"]

setup(
    packages=find_packages(include=["onboard*", "gcs*"]) + MIGRATION_PACKAGES,
    package_dir={"gcs.migrations": "migrations", "gcs.migrations.versions": "migrations/versions"},
)
