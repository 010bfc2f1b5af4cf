"""Fixtures of the second-renderer tests: flights rendered once per source version.

Rendering is deterministic for a seed, so the scoring flights are cached under
``var/render2-cache/<key>/`` where the key hashes the renderer's sources and the versions of
Open3D, NumPy and OpenCV: a change to any of them renders anew (~1-2 s per frame on a busy
2-core machine; the whole scoring set is 124 frames). Open3D needs the Debian package
libusb-1.0-0 (``make test`` installs it); without it these tests skip under a bare ``pytest``
and fail under ``make test``.
"""

from __future__ import annotations

import hashlib
import os
import shutil
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
CHECKED_IN = ROOT / "tests" / "data" / "render2-kinect-mix"

#: (profile, flight kind, frames): the scoring set. Seeds differ per entry.
SCORING_SET: list[tuple[str, str, int]] = [
    ("kinect", "bend", 16), ("kinect", "bumpy", 16), ("kinect", "sharp", 12), ("kinect", "intruders", 20),
    ("kinect", "nopipe", 12), ("d435", "bend", 12), ("d435", "sharp", 10), ("d435", "intruders", 16),
    ("d435", "nopipe", 10),
]
SCORING_SEED = 101


def _open3d_or_skip() -> None:
    try:
        import open3d  # noqa: F401
    except (ImportError, OSError) as exc:
        reason = f"open3d cannot be loaded ({exc}); make test installs it (pip extra [dev], apt libusb-1.0-0)"
        if os.environ.get("PIPEWATCH_REQUIRE_SYSTEM_DEPS"):
            pytest.fail(reason + "; this is a set-up failure")
        pytest.skip(reason)


def _cache_key() -> str:
    import cv2
    import numpy as np
    import open3d as o3d

    h = hashlib.sha256()
    for path in sorted((ROOT / "tests" / "render2").glob("*.py")):
        if not path.name.startswith(("test_", "conftest", "score")):  # what renders, not what scores
            h.update(path.name.encode() + path.read_bytes())
    h.update(f"{o3d.__version__} {np.__version__} {cv2.__version__} {SCORING_SET} {SCORING_SEED}".encode())
    return h.hexdigest()[:16]


@pytest.fixture(scope="session")
def render2_suite() -> dict[tuple[str, str], Path]:
    """The scoring flights, ``{(profile, kind): flight directory}`` (rendered or from the cache)."""
    _open3d_or_skip()
    from tests.render2.record import record

    cache = ROOT / "var" / "render2-cache" / _cache_key()
    out = {}
    for i, (profile, kind, frames) in enumerate(SCORING_SET):
        flight = cache / f"render2-{profile}-{kind}"
        if not (flight / "labels.jsonl").is_file():
            tmp = cache / f".tmp-{os.getpid()}-{profile}-{kind}"
            shutil.rmtree(tmp, ignore_errors=True)
            record(kind, SCORING_SEED + i, tmp, frames, profile)
            shutil.rmtree(flight, ignore_errors=True)
            tmp.rename(flight)
        out[(profile, kind)] = flight
    return out


@pytest.fixture(scope="session")
def render2_checked_in() -> Path:
    """The small checked-in second-renderer flight (tests/data/render2-kinect-mix)."""
    assert (CHECKED_IN / "labels.jsonl").is_file(), f"{CHECKED_IN} is missing"
    return CHECKED_IN
