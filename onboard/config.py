"""The onboard agent's configuration: one pydantic-settings model.

Precedence (highest first): command-line options, ``ONBOARD_*`` environment variables
(nested with ``__``, e.g. ``ONBOARD_LINK__MAX_KBPS=800``), the config file named by
``ONBOARD_CONFIG`` or ``--config`` (JSON), then the defaults below, which run the
simulator against the simulated autopilot and a ground station on this machine.
"""

from __future__ import annotations

import json
import os
from pathlib import Path
from typing import Any

from pydantic import BaseModel, Field
from pydantic_settings import BaseSettings, SettingsConfigDict

__all__ = ["LinkSettings", "deep_merge", "MavlinkSettings", "NavigationSettings", "OnboardSettings", "load_settings"]


class LinkSettings(BaseModel):
    """UDP link to the ground station."""

    gcs: str = Field("127.0.0.1:14600", description="ground station HOST:PORT")
    key_file: Path | None = Field(None, description="pre-shared vehicle key file; None needs insecure")
    insecure: bool = False
    max_kbps: float = Field(4000.0, gt=0, description="bandwidth cap, kbit/s")
    fps: float = Field(15.0, gt=0, description="frames per second sent with images")


class MavlinkSettings(BaseModel):
    """Connection to the autopilot."""

    connection: str = Field("udpin:127.0.0.1:14551", description="pymavlink connection string")
    system_id: int = Field(1, ge=1, le=255, description="the vehicle's MAVLink system id")
    signing_key_file: Path | None = None


class NavigationSettings(BaseModel):
    """Pipeline following (thesis ch. 6)."""

    cross_follow_m: float = Field(0.20, description="offset R of the course to the right of the pipe, m")
    speed_mps: float = Field(0.05, gt=0, description="ground speed along the course, m/s")
    altitude_m: float = Field(1.0, gt=0, description="height above ground, m")
    lost_timeout_s: float = Field(0.5, gt=0, description="loiter when endpoints are lost this long, s")


class OnboardSettings(BaseSettings):
    """Everything the onboard agent needs to run."""

    model_config = SettingsConfigDict(env_prefix="ONBOARD_", env_nested_delimiter="__", extra="ignore")

    vehicle_id: str = "uav1"
    source: str = Field("sim:flight5", description="frame source spec (sim[:NAME], dataset:DIR, realsense, openni2)")
    mission_file: Path | None = None
    link: LinkSettings = Field(default_factory=LinkSettings)
    mavlink: MavlinkSettings = Field(default_factory=MavlinkSettings)
    navigation: NavigationSettings = Field(default_factory=NavigationSettings)


def load_settings(config_file: str | Path | None = None, **overrides: Any) -> OnboardSettings:
    """Defaults < config file (JSON) < environment < ``overrides`` (command-line values that are not None)."""
    config_file = config_file or os.environ.get("ONBOARD_CONFIG")
    file_values: dict[str, Any] = {}
    if config_file:
        path = Path(config_file)
        try:
            file_values = json.loads(path.read_text())
        except (OSError, json.JSONDecodeError) as exc:
            raise ValueError(f"{path}: cannot read onboard config ({exc})") from exc
    env = OnboardSettings().model_dump(exclude_unset=True)
    merged = deep_merge(file_values, env)
    merged = deep_merge(merged, {k: v for k, v in overrides.items() if v is not None})
    return OnboardSettings.model_validate(merged)


def deep_merge(base: dict[str, Any], top: dict[str, Any]) -> dict[str, Any]:
    """``base`` updated by ``top``, recursing into nested dicts (used by the GCS settings too)."""
    out = dict(base)
    for k, v in top.items():
        out[k] = deep_merge(out[k], v) if isinstance(v, dict) and isinstance(out.get(k), dict) else v
    return out
