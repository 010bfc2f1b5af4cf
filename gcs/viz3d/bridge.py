"""Feeds :class:`gcs.viz3d.Scene3D` from the ground station's event bus (``gcs.events.EventBus``).

One worker thread subscribes to ``frame`` and ``alert`` events. Frame events carry an
in-process payload with the received frame (depth, RGB, pose, camera, pipeline detection)
and its interference result (docs/api.md "Event stream"); only the newest pending frame is
drawn (the scene throttles itself to ``max_rate_hz``), so a burst never queues up, and the
publisher is never blocked (the bus drops the oldest events of a slow subscriber).

The view follows one vehicle: the first that sends frames, or the one given as ``vehicle``;
it switches to another vehicle only after the followed one has been silent for
``switch_after_s``. A new flight of the followed vehicle clears route, course and alerts.
"""

from __future__ import annotations

import logging
import threading
import time
from dataclasses import dataclass
from typing import Any

import numpy as np

from gcs.viz3d.scene import Scene3D
from onboard.geometry import Pose

__all__ = ["FrameInputs", "Viz3DBridge", "frame_inputs"]

log = logging.getLogger(__name__)


@dataclass
class FrameInputs:
    """What :meth:`Scene3D.update_frame` needs, pulled out of a frame event's payload."""

    vehicle_id: str | None
    flight_id: Any
    camera: Any
    depth: np.ndarray | None
    rgb: np.ndarray | None
    pose: Any
    plane: Any
    segments: list[Any]
    pipe_diameter: float


def _get(obj: Any, *names: str, default: Any = None) -> Any:
    """First attribute or key among ``names`` that is present and not None."""
    for name in names:
        v = obj.get(name) if isinstance(obj, dict) else getattr(obj, name, None)
        if v is not None:
            return v
    return default


def frame_inputs(data: dict[str, Any], payload: Any) -> FrameInputs | None:
    """Unpack a ``frame`` event (JSON ``data`` + in-process ``payload``); None if unusable.

    The payload is the station's ``{"frame": ReceivedFrame, "interference": FrameInterference,
    "pose": Pose | None}`` (a ``(received_frame, interference)`` tuple is accepted too). The received frame carries the camera
    model, raw depth, BGR image, the depth camera's pose in the local NED world frame and the
    aircraft's pipeline detection (plane + segments, depth camera frame).
    """
    if payload is None:
        return None
    pose = None
    if isinstance(payload, dict):
        rf = _get(payload, "frame", "received", "received_frame")
        fi = _get(payload, "interference", "result")
        pose = _get(payload, "pose")
    elif isinstance(payload, (tuple, list)):
        rf = payload[0] if payload else None
        fi = payload[1] if len(payload) > 1 else None
    else:
        rf, fi = payload, None
    if rf is None:
        return None
    camera = _get(rf, "camera")
    if camera is None:
        return None
    detection = _get(rf, "detection", "pipeline")
    plane = _get(detection, "plane") if detection is not None and not isinstance(detection, bool) else None
    if plane is None:
        plane = _get(rf, "plane")
    if plane is None and fi is not None:
        plane = _get(fi, "plane")
    segments = _get(detection, "segments", default=None) if detection is not None and not isinstance(detection, bool) else None
    if segments is None:
        segments = _get(rf, "segments", default=[])
    mission = _get(rf, "mission")
    pipe_d = float(_get(mission, "pipe_diameter", default=0.012)) if mission is not None else 0.012
    frame = _get(rf, "frame")  # a nested onboard Frame, when the receiver keeps one
    src = frame if frame is not None and hasattr(frame, "depth") else rf
    if pose is None:
        pose = _get(src, "pose")
    if pose is None:
        pose = _pose_from_list(_get(_get(rf, "metadata", default={}), "pose"))
    return FrameInputs(
        vehicle_id=data.get("vehicle_id", _get(rf, "vehicle_id", "vehicle")),
        flight_id=data.get("flight_id", _get(rf, "flight_id")),
        camera=camera,
        depth=_get(src, "depth"),
        rgb=_get(src, "rgb", "bgr", "image"),
        pose=pose,
        plane=plane,
        segments=list(segments or []),
        pipe_diameter=pipe_d,
    )


def _pose_from_list(v: Any) -> Pose | None:
    """TUM ``[tx, ty, tz, qx, qy, qz, qw]`` (the link's metadata ``pose``) -> Pose, else None."""
    if isinstance(v, Pose):
        return v
    try:
        a = np.asarray(v, dtype=np.float64).reshape(7)
    except (TypeError, ValueError):
        return None
    if not np.all(np.isfinite(a)) or np.linalg.norm(a[3:]) < 0.5:
        return None
    return Pose(t=a[:3], q=a[3:])


class Viz3DBridge:
    """Worker thread: bus events -> :class:`Scene3D` (see module doc)."""

    def __init__(self, bus: Any, scene: Scene3D, *, vehicle: str | None = None, switch_after_s: float = 10.0,
                 prune_every_s: float = 5.0) -> None:
        self.bus = bus
        self.scene = scene
        self.vehicle = vehicle
        self._pinned = vehicle is not None
        self.switch_after_s = switch_after_s
        self.prune_every_s = prune_every_s
        self._flight: Any = None
        self._last_frame_wall = 0.0
        self._stop = threading.Event()
        self._thread: threading.Thread | None = None
        self._sub: Any = None
        self.frames_drawn = 0
        self.errors = 0

    def start(self) -> None:
        self._sub = self.bus.subscribe(types=("frame", "alert"), maxsize=200)
        self._thread = threading.Thread(target=self._run, name="viz3d-bridge", daemon=True)
        self._thread.start()

    def stop(self, timeout: float = 3.0) -> None:
        self._stop.set()
        if self._sub is not None:
            self._sub.close()
        if self._thread is not None:
            self._thread.join(timeout)

    def _run(self) -> None:
        last_prune = time.monotonic()
        while not self._stop.is_set():
            ev = self._sub.get(timeout=0.5)
            events = [] if ev is None else [ev, *self._sub.drain()]
            newest_frame = None
            for e in events:
                if e.type == "frame":
                    newest_frame = e
                else:
                    self._safe(self._on_alert, e)
            if newest_frame is not None:
                self._safe(self._on_frame, newest_frame)
            if time.monotonic() - last_prune >= self.prune_every_s:
                last_prune = time.monotonic()
                self._safe(lambda _e: self.scene.prune_alerts(), None)

    def _safe(self, fn: Any, ev: Any) -> None:
        try:
            fn(ev)
        except Exception:  # noqa: BLE001 - one bad event must not stop the 3D view
            self.errors += 1
            log.warning("3D view: event %s not shown", getattr(ev, "type", "?"), exc_info=self.errors <= 3)

    def _on_frame(self, ev: Any) -> None:
        inputs = frame_inputs(ev.data or {}, ev.payload)
        if inputs is None:
            return
        now = time.monotonic()
        vid = inputs.vehicle_id
        if self.vehicle is None or (
            vid != self.vehicle and not self._pinned and now - self._last_frame_wall > self.switch_after_s
        ):
            if self.vehicle is not None:
                log.info("3D view now follows vehicle %s", vid)
            self.vehicle = vid
            self._flight = None
        if vid != self.vehicle:
            return
        if self._flight is not None and inputs.flight_id != self._flight:
            self.scene.reset()
        self._flight = inputs.flight_id
        self._last_frame_wall = now
        if self.scene.update_frame(
            camera=inputs.camera,
            depth=inputs.depth,
            rgb=inputs.rgb,
            pose=inputs.pose,
            plane=inputs.plane,
            segments=inputs.segments,
            pipe_diameter=inputs.pipe_diameter,
        ):
            self.frames_drawn += 1

    def _on_alert(self, ev: Any) -> None:
        data = ev.data or {}
        alert = data.get("alert") if ev.type == "alert.status" else data
        if not isinstance(alert, dict):
            return
        if self.vehicle is not None and alert.get("vehicle_id") not in (None, self.vehicle):
            return
        if self._flight is not None and alert.get("flight_id") not in (None, self._flight):
            return
        self.scene.upsert_alert(alert)
