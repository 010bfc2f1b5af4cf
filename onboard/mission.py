"""What the operator knows before a flight (``mission.json``): pipe size and right-of-way.

When no mission file is given, the thesis test-rig values apply (1.2 cm pipe about 5 cm above
the ground, 15 cm right-of-way each side), as the dataset spec says.
"""

from __future__ import annotations

import json
from pathlib import Path

from pydantic import BaseModel, ConfigDict, Field, ValidationError

__all__ = ["Mission", "MissionError", "load_mission", "mission_for_flight"]


class MissionError(ValueError):
    """A mission file is missing or malformed."""


class Mission(BaseModel):
    """Pipeline and right-of-way dimensions, metres."""

    model_config = ConfigDict(extra="allow", frozen=True)

    pipe_diameter: float = Field(0.012, gt=0, description="outer diameter of the pipe, m")
    pipe_max_height: float = Field(0.08, gt=0, description="highest top of pipe above ground, m")
    row_distance: float = Field(0.15, gt=0, description="right-of-way half-width from the centre line, m")
    min_visible_length: float = Field(0.3, gt=0, description="shortest visible pipe stretch that counts, m")
    scale: str = "test-rig 1:50"

    @property
    def pipe_radius(self) -> float:
        return self.pipe_diameter / 2.0


def load_mission(path: str | Path) -> Mission:
    """Read a ``mission.json``; raises :class:`MissionError` naming the file."""
    path = Path(path)
    try:
        return Mission.model_validate(json.loads(path.read_text()))
    except FileNotFoundError as exc:
        raise MissionError(f"{path}: mission file not found") from exc
    except (OSError, json.JSONDecodeError, ValidationError) as exc:
        raise MissionError(f"{path}: invalid mission file ({exc})") from exc


def mission_for_flight(flight_dir: str | Path | None, override: str | Path | None = None) -> Mission:
    """The spec's rule: ``--mission FILE`` wins, then ``FLIGHT/mission.json``, then test-rig defaults."""
    if override is not None:
        return load_mission(override)
    if flight_dir is not None and (Path(flight_dir) / "mission.json").is_file():
        return load_mission(Path(flight_dir) / "mission.json")
    return Mission()
