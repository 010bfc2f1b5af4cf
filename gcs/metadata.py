"""Frame metadata at ingest: the link's JSON object validated once against the contract.

Every frame's metadata (docs/protocol.md §4) becomes one :class:`onboard.contract.FrameMetadata`
here, before the station reads anything from it. What does not validate (a malformed pose, a
``battery_pct`` of 300, telemetry that is not an object) is left out of the model, logged once
per vehicle and field, and counted in ``gcs_metadata_invalid_total{vehicle, field}``; the rest
of the frame is still processed.
"""

from __future__ import annotations

import logging
import threading
from typing import Any

import numpy as np

from gcs.detect.detector import Home
from gcs.metrics import Registry
from onboard.contract import FrameMetadata, validate_lenient
from onboard.geometry import Pose

__all__ = ["MetadataIngest", "home_of", "pose_of"]

log = logging.getLogger(__name__)

#: distinct (vehicle, field) pairs logged at most; later ones are only counted
MAX_LOGGED = 1024


class MetadataIngest:
    """Validates metadata objects (thread-safe); one per ground station."""

    def __init__(self, metrics: Registry) -> None:
        self.m_invalid = metrics.counter("gcs_metadata_invalid_total",
                                         "metadata parts left out because they do not match the contract")
        self._logged: set[tuple[str, str]] = set()
        self._lock = threading.Lock()

    def parse(self, vehicle_id: str, raw: Any) -> FrameMetadata:
        """The contract model of ``raw`` (a frame's ``metadata``); never raises."""
        if not raw:
            return FrameMetadata()
        meta, dropped = validate_lenient(FrameMetadata, raw)
        for name in dropped:
            self.m_invalid.inc(vehicle=vehicle_id, field=name.split(".", 2)[0] if name != "<root>" else name)
            self._log_once(vehicle_id, name, raw)
        return meta

    def _log_once(self, vehicle_id: str, name: str, raw: Any) -> None:
        with self._lock:
            key = (vehicle_id, name)
            if key in self._logged or len(self._logged) >= MAX_LOGGED:
                return
            self._logged.add(key)
        log.warning("vehicle %s: metadata %s does not match the contract (left out; counted in "
                    "gcs_metadata_invalid_total): %.200r", vehicle_id, name, _at(raw, name))


def _at(raw: Any, dotted: str) -> Any:
    node = raw
    for part in dotted.split("."):
        if isinstance(node, dict) and part in node:
            node = node[part]
        elif isinstance(node, list) and part.isdigit() and int(part) < len(node):
            node = node[int(part)]
        else:
            return node
    return node


def pose_of(meta: FrameMetadata) -> Pose | None:
    """The depth camera's pose in the navigation (local NED) frame, or None when not sent."""
    if meta.pose is None:
        return None
    v = np.asarray(meta.pose, dtype=np.float64)
    return Pose(t=v[:3], q=v[3:])


def home_of(meta: FrameMetadata) -> Home | None:
    """The navigation frame's geodetic origin (``telemetry.home``), or None when not sent."""
    h = meta.telemetry.home if meta.telemetry is not None else None
    return None if h is None else Home(h.lat, h.lon, h.alt)
