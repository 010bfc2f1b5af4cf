"""Frame metadata at ingest: the link's JSON object validated once against the contract.

Every frame's metadata (docs/protocol.md §4) becomes one :class:`onboard.contract.FrameMetadata`
here, before the station reads anything from it. What does not validate (a malformed pose, a
``battery_pct`` of 300, telemetry that is not an object) is left out of the model, logged once
per vehicle and field, and counted in ``gcs_metadata_invalid_total{vehicle, field}``; the rest
of the frame is still processed. Keys the contract does not know are kept (docs/protocol.md
§12: newer aircraft may add some), logged once per vehicle and key and counted in
``gcs_metadata_unknown_total{vehicle, field}``.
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

__all__ = ["MetadataIngest", "home_of", "pose_of", "unknown_keys"]

log = logging.getLogger(__name__)

#: distinct (vehicle, field) pairs logged at most; later ones are only counted
MAX_LOGGED = 1024


class MetadataIngest:
    """Validates metadata objects (thread-safe); one per ground station."""

    def __init__(self, metrics: Registry) -> None:
        self.m_invalid = metrics.counter("gcs_metadata_invalid_total",
                                         "metadata parts left out because they do not match the contract")
        self.m_unknown = metrics.counter("gcs_metadata_unknown_total",
                                         "metadata keys the contract does not know (kept)")
        self._logged: set[tuple[str, str]] = set()
        self._lock = threading.Lock()

    def parse(self, vehicle_id: str, raw: Any) -> FrameMetadata:
        """The contract model of ``raw`` (a frame's ``metadata``); never raises."""
        if not raw:
            return FrameMetadata()
        meta, dropped = validate_lenient(FrameMetadata, raw)
        for name in dropped:
            self.m_invalid.inc(vehicle=vehicle_id, field=name.split(".", 2)[0] if name != "<root>" else name)
            if self._first(vehicle_id, name):
                log.warning("vehicle %s: metadata %s does not match the contract (left out; counted in "
                            "gcs_metadata_invalid_total): %.200r", vehicle_id, name, _at(raw, name))
        for name in unknown_keys(meta):
            first = self._first(vehicle_id, "?" + name)
            with self._lock:  # bounded label set: a flood of made-up keys is counted as "other"
                label = name if (vehicle_id, "?" + name) in self._logged else "other"
            self.m_unknown.inc(vehicle=vehicle_id, field=label)
            if first:
                log.info("vehicle %s: metadata key %s is not in the contract (kept; counted in "
                         "gcs_metadata_unknown_total)", vehicle_id, name)
        return meta

    def _first(self, vehicle_id: str, name: str) -> bool:
        """True the first time (vehicle, name) is seen (bounded: later pairs are only counted)."""
        with self._lock:
            key = (vehicle_id, name)
            if key in self._logged or len(self._logged) >= MAX_LOGGED:
                return False
            self._logged.add(key)
            return True


def unknown_keys(meta: FrameMetadata) -> list[str]:
    """Dotted names of the keys the contract does not declare (top level and its objects)."""
    names = [str(k)[:64] for k in (meta.model_extra or {})]
    for section in ("telemetry", "navigator", "detection", "link"):
        sub = getattr(meta, section)
        if sub is not None and sub.model_extra:
            names += [f"{section}.{str(k)[:64]}" for k in sub.model_extra]
    return names[:32]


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
