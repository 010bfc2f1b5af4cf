from __future__ import annotations

from pathlib import Path

import pytest

from onboard.dataset import FlightWriter
from onboard.link import KeyEntry, generate_key
from onboard.link.synthetic import SyntheticFlight, synthetic_camera
from onboard.mission import Mission
from onboard.sources.base import Frame


@pytest.fixture(scope="session")
def qvga_frames() -> list[Frame]:
    """24 realistic synthetic RGB-D frames at 320x240 (cheap enough for loss statistics)."""
    flight = SyntheticFlight(camera=synthetic_camera(320, 240), frames=24, seed=3)
    return list(flight)


@pytest.fixture(scope="session")
def vga_flight(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """A small recorded flight (6 VGA frames) in the dataset layout."""
    out = tmp_path_factory.mktemp("flight") / "f1"
    flight = SyntheticFlight(frames=6, seed=1)
    with FlightWriter(out, flight.camera, Mission(row_distance=0.2)) as w:
        for fr in flight:
            w.write(fr)
    return out


@pytest.fixture()
def key1() -> KeyEntry:
    return generate_key("uav1")


@pytest.fixture()
def key2() -> KeyEntry:
    return generate_key("uav2")
