"""Stage 6, publication: what the dashboard, the 3D view and the publishers hear of a frame.

In: the :class:`~gcs.stages.assemble.FrameContext` and the frame's
:class:`~gcs.stages.detect.DetectOutcome`. Out: events on the :class:`~gcs.events.EventBus`:
``telemetry`` (at most ``events.telemetry_hz``),
``frame`` (at most ``events.frame_hz``, with the in-process payload for the 3D view). Alert
events (``alert.new`` / ``alert.update`` / ``alert.end``) are published by
:meth:`Publication.alert` once the storage stage's row is committed (the row is read back); ``vehicle.online`` /
``vehicle.offline`` by frame assembly and the station's ticker; ``alert.clip`` when the clip
recorder has stored an alert's clip.
"""

from __future__ import annotations

import logging
from typing import TYPE_CHECKING, Any

from sqlalchemy import Engine
from sqlalchemy.orm import Session

from gcs.alerts.tracker import AlertTracker, Track
from gcs.config import GCSSettings
from gcs.db.models import Alert
from gcs.db.queries import alert_to_dict
from gcs.detect.types import FrameInterference
from gcs.events import EventBus
from gcs.stages.overlay import overlay_px
from gcs.stages.state import FrameLike, VehicleState, jsonable

if TYPE_CHECKING:
    from gcs.clips.encode import ClipInfo
    from gcs.clips.recorder import ClipJob
    from gcs.stages.assemble import FrameContext
    from gcs.stages.detect import DetectOutcome

__all__ = ["Publication", "alert_event_type", "frame_event_data"]

log = logging.getLogger(__name__)


class Publication:
    """Publishes a frame's events (detection worker thread) and committed alerts (writer thread)."""

    def __init__(self, settings: GCSSettings, bus: EventBus, engine: Engine) -> None:
        self.settings = settings
        self.bus = bus
        self.engine = engine

    def publish(self, ctx: FrameContext, outcome: DetectOutcome) -> None:
        """The frame's events: ``telemetry``, ``frame`` (both throttled; no ``frame`` event when
        detection failed on this frame). ``vehicle.online`` is published by frame assembly, when
        the vehicle joins or comes back."""
        st = ctx.vehicle
        self.telemetry(st, ctx.now)
        if not outcome.failed:
            self.frame(st, ctx, outcome.result)

    def vehicle_online(self, st: VehicleState) -> None:
        self.bus.publish("vehicle.online", {"vehicle_id": st.vehicle_id, "flight_id": st.flight_id})

    def vehicle_offline(self, st: VehicleState) -> None:
        self.bus.publish("vehicle.offline", {"vehicle_id": st.vehicle_id})

    def link(self, st: VehicleState, stats: dict[str, Any]) -> None:
        """The receiver's link statistics of one vehicle (the ticker, every 5 s)."""
        self.bus.publish("link", {"vehicle_id": st.vehicle_id, "stats": jsonable(stats)}, replay=False)

    def telemetry(self, st: VehicleState, now: float) -> None:
        """``telemetry`` at most ``events.telemetry_hz`` (``now``: wall clock, s)."""
        if now - st._last_telemetry_event < 1.0 / self.settings.events.telemetry_hz:
            return
        st._last_telemetry_event = now
        self.bus.publish("telemetry", {"vehicle_id": st.vehicle_id, "telemetry": jsonable(st.telemetry),
                                       "navigator": jsonable(st.navigator)}, replay=False)

    def frame(self, st: VehicleState, ctx: FrameContext, result: FrameInterference | None) -> None:
        """``frame`` at most ``events.frame_hz``, with ``{"frame", "interference", "pose"}`` in process."""
        if ctx.now - st._last_frame_event < 1.0 / self.settings.events.frame_hz:
            return
        st._last_frame_event = ctx.now
        payload = {"frame": ctx.frame, "interference": result, "pose": ctx.pose}
        self.bus.publish("frame", frame_event_data(st, ctx.frame, result), payload=payload, replay=False)

    def clip_written(self, job: ClipJob, info: ClipInfo) -> None:
        """``alert.clip``: an alert's evidence clip is stored (the clip recorder's thread)."""
        self.bus.publish("alert.clip", {"alert_id": job.alert_id, "key": job.key, "codec": info.codec,
                                        "frames": info.frames, "bytes": info.bytes})

    def alert(self, type_: str, alert_id: int | None) -> None:
        """Read the committed alert row back and publish it as ``type_`` (writer thread)."""
        if alert_id is None:
            return
        try:
            with Session(self.engine) as s:
                a = s.get(Alert, alert_id)
                if a is None:
                    return
                data = alert_to_dict(a)
        except Exception as exc:  # noqa: BLE001 - the event is a convenience; the row is stored
            log.warning("alert %s: event not published (%s)", alert_id, exc)
            return
        self.bus.publish(type_, data)


def frame_event_data(st: VehicleState, frame: FrameLike, result: FrameInterference | None) -> dict[str, Any]:
    """The ``frame`` event: overlay geometry in RGB pixels (docs/api.md)."""
    det = getattr(frame, "detection", None)
    rgb = getattr(frame, "rgb", None)
    d: dict[str, Any] = {
        "vehicle_id": st.vehicle_id, "flight_id": st.flight_id, "frame": int(frame.frame),
        "t_sensor": float(frame.t_sensor), "latency_ms": None if st.latency_ms is None else round(st.latency_ms, 1),
        "detect_ms": None if result is None else round(result.ms, 2),
        "image": None if rgb is None else {"width": int(rgb.shape[1]), "height": int(rgb.shape[0])},
        "pipeline": bool(det.pipeline) if det is not None else False, "segments_px": [], "row_px": [],
        "intruders": [], "stale": False, "complete": bool(getattr(frame, "complete", True)),
    }
    d["segments_px"], d["row_px"] = overlay_px(st.camera, det, st.mission)
    if result is not None and st.tracker is not None:
        for obj in result.intruders:
            tr = _track_of(st.tracker, obj)
            d["intruders"].append({
                "track": None if tr is None else tr.key, "alert_id": None if tr is None else tr.alert_id,
                "class": obj.class_name, "score": round(float(obj.score), 3), "bbox": [int(v) for v in obj.bbox],
                "in_row": obj.in_row, "distance_to_pipeline": None if obj.distance_to_pipeline is None
                else round(float(obj.distance_to_pipeline), 4)})
    return d


def alert_event_type(kind: str, data: dict[str, Any]) -> str:
    """The event a track event publishes: ``alert.new`` / ``alert.update`` / ``alert.end``; the
    creation of a ``permitted`` alert (in a works zone) is an ``alert.update``, so that nothing
    that pages on ``alert.new`` hears of it (:mod:`gcs.zones.store`)."""
    if kind == "new":
        return "alert.update" if data.get("status") == "permitted" else "alert.new"
    return "alert.end" if kind == "end" else "alert.update"


def _track_of(tracker: AlertTracker, obj: Any) -> Track | None:
    for tr in tracker.tracks:
        if tr.last_intruder is obj:
            return tr if tr.confirmed else None
    return None
