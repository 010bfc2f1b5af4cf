"""Stage 5, storage: a frame's rows as :class:`~gcs.db.writer.Op` s for the database writer.

In: the :class:`~gcs.stages.assemble.FrameContext` and the frame's
:class:`~gcs.alerts.tracker.TrackEvent` s. Out: writer ops (the writer's thread stores them):

- ``flight`` (at most once a second, or forced when the flight opens or its camera, mission or
  home change) and ``vehicle`` (at most once a second, with the last telemetry);
- ``track``: the patrol record's point that frame assembly made (:mod:`gcs.geo.record`, one per
  ``geo.track_period_s`` of sensor time);
- ``alert`` (with its snapshot image) and ``observation`` per track event; a new alert's zone
  status (:mod:`gcs.zones`) and clip job (:mod:`gcs.clips`) are set here. The writer's commit
  callback publishes the alert (:meth:`gcs.stages.publish.Publication.alert`), counts it in
  ``gcs_alerts_created_total`` and records the datagram-to-commit latency
  (``gcs_alert_commit_seconds``, s), and applies loiter on threat (:mod:`gcs.zones.loiter`);
- ``link`` (the ticker): the receiver's link statistics every 5 s.
"""

from __future__ import annotations

import logging
import time
from collections.abc import Callable
from typing import TYPE_CHECKING, Any

from gcs.alerts.tracker import Track, TrackEvent
from gcs.config import GCSSettings
from gcs.db.writer import DBWriter, Op, OpResult, SnapshotImage
from gcs.stages.publish import Publication, alert_event_type
from gcs.stages.state import FrameLike, StationMetrics, VehicleState, jsonable, num, safe_name

if TYPE_CHECKING:
    from gcs.clips.recorder import ClipRecorder
    from gcs.stages.assemble import FrameContext
    from gcs.stages.row import PipelineView
    from gcs.zones.loiter import ThreatLoiter
    from gcs.zones.store import ZoneSet

__all__ = ["Storage"]

log = logging.getLogger(__name__)


class Storage:
    """Turns a frame's state and track events into writer ops (detection worker, ticker)."""

    def __init__(self, settings: GCSSettings, writer: DBWriter, metrics: StationMetrics, publication: Publication,
                 clips: ClipRecorder, zones: ZoneSet, threat_loiter: ThreatLoiter) -> None:
        self.settings = settings
        self.writer = writer
        self.metrics = metrics
        self.publication = publication
        self.clips = clips
        self.zones = zones
        self.threat_loiter = threat_loiter

    # ------------------------------------------------------------- per frame
    def store(self, ctx: FrameContext, view: PipelineView, events: list[TrackEvent]) -> None:
        """The frame's rows, in this order: flight and vehicle (throttled), the patrol track point,
        the flight again for each change of its camera, mission or home, the alerts.

        Call with ``ctx.vehicle.track_lock`` held (the ticker ends tracks of the same tracker)."""
        st = ctx.vehicle
        self.submit_flight(st)
        if ctx.track_point is not None:
            self.writer.submit(Op("track", ctx.track_point))
        for _ in range(view.flight_changes):
            self.submit_flight(st, force=True)
        for ev in events:
            self.alert_event(st, ev, ctx.frame)

    def submit_flight(self, st: VehicleState, force: bool = False) -> None:
        """The ``flight`` row (at most 1/s unless ``force``) and the ``vehicle`` row (at most 1/s)."""
        now = time.time()
        if not force and now - st._last_flight_op < 1.0:
            return
        st._last_flight_op = now
        data: dict[str, Any] = {"vehicle_id": st.vehicle_id, "key": st.flight_key,
                                "started_at": st.flight_started or now, "last_frame_at": now, "frames": st.frames}
        if st.mission is not None:
            data["mission"] = st.mission.model_dump(mode="json")
        if st.camera is not None:
            data["camera"] = st.camera.to_dict()
        if st.home is not None:
            data.update(home_lat=st.home.lat, home_lon=st.home.lon, home_alt=st.home.alt)

        def done(res: OpResult) -> None:
            if res.id is not None:
                st.flight_id = res.id

        self.writer.submit(Op("flight", data, on_done=done))
        if now - st._last_vehicle_op >= 1.0:
            st._last_vehicle_op = now
            tel = dict(st.telemetry) if st.telemetry else None
            self.writer.submit(Op("vehicle", {"id": st.vehicle_id, "last_seen": now, "last_telemetry": jsonable(tel)}))

    def link_row(self, st: VehicleState, stats: dict[str, Any], now: float) -> bool:
        """The ``link`` row of one vehicle's receiver statistics, at most every 5 s; True when stored."""
        if now - st._last_link_op < 5.0:
            return False
        st._last_link_op = now
        self.writer.submit(Op("link", {
            "vehicle_id": st.vehicle_id, "flight_key": st.flight_key, "t": now,
            "fps": num(stats.get("fps")), "loss": num(stats.get("loss_pct")),
            "latency_ms": num(stats.get("latency_ms_p50")),
            "kbps": num(stats.get("kbps")), "stats": jsonable(stats)}))
        return True

    # ---------------------------------------------------------------- alerts
    def alert_event(self, st: VehicleState, ev: TrackEvent, frame: FrameLike | None) -> None:
        """One track event: the ``alert`` op (and its snapshot), the ``observation`` op.

        Call with ``st.track_lock`` held (the track's evidence image is handed over here)."""
        tr = ev.track
        kind = ev.kind
        data = self.alert_data(st, tr, kind != "end")
        image = self._snapshot(st, ev, data)
        if kind == "new":
            data["_first"] = True
            self._alert_evidence(st, tr, data)
        t_recv = float(getattr(frame, "t_received", 0.0) or 0.0) if frame is not None else 0.0
        publish = ev.publish or kind in ("new", "end", "reopen")
        done = self._on_alert_stored(tr, kind, data, t_recv, publish)
        if kind == "new" and image is not None:
            # commit the alert row first (the latency that matters), its snapshot right after
            self.writer.submit(Op("alert", {k: v for k, v in data.items()
                                            if k not in ("frame", "bbox", "snapshot_score")}, on_done=done))
            snap = {k: v for k, v in data.items() if k != "_first"}
            self.writer.submit(Op("alert", snap, image=image,
                                  on_done=lambda res: self.publication.alert("alert.update", res.id)
                                  if res.stored == "db" else None))
        else:
            self.writer.submit(Op("alert", data, on_done=done, image=image))
        if ev.observe and ev.intruder is not None:
            self.writer.submit(Op("observation", _observation_data(tr, ev.intruder)))

    def _on_alert_stored(self, tr: Track, kind: str, data: dict[str, Any], t_recv: float,
                         publish: bool) -> Callable[[OpResult], None]:
        """The writer's commit callback of an alert op (writer thread)."""

        def done(res: OpResult) -> None:
            if res.id is not None:
                tr.alert_id = res.id
                if kind == "new":
                    self._alert_committed(tr, res.id, data)
            if kind == "new":
                if res.stored in ("db", "spool"):
                    self.metrics.alerts.inc(**{"class": data["class_name"]})
                if res.stored == "db" and t_recv > 0:
                    self.metrics.commit.observe(max(0.0, res.committed_at - t_recv))
            if publish and res.stored == "db":
                self.publication.alert(alert_event_type(kind, data), res.id)

        return done

    def _snapshot(self, st: VehicleState, ev: TrackEvent, data: dict[str, Any]) -> SnapshotImage | None:
        """The snapshot of a track event that asks for one, from the image kept with the track
        (:meth:`gcs.stages.track.Tracking.keep_evidence`); ``data`` gains its frame and box."""
        tr = ev.track
        if not (ev.snapshot and tr.best_intruder is not None):
            return None
        if tr.best_image is not None and tr.best_image_of is tr.best_intruder:
            rgb, pipe_px, row_px = tr.best_image
            tr.best_image = None  # handed to the writer
            a = self.settings.alerts
            safe_key = tr.key.replace(":", "_").replace("/", "_")
            data.update(frame=tr.best_frame, bbox=[int(v) for v in tr.best_intruder.bbox],
                        snapshot_score=tr.best_quality)
            return SnapshotImage(rgb=rgb, bbox=tr.best_intruder.bbox,
                                 relpath=f"snapshots/{safe_name(st.vehicle_id)}/{safe_name(st.flight_key)}/{safe_key}",
                                 quality=a.snapshot_quality, thumb_px=a.thumbnail_px,
                                 pipe_px=pipe_px, row_px=row_px)
        if ev.kind == "new":
            data["snapshot_missing"] = True
        return None

    def alert_data(self, st: VehicleState, tr: Track, active: bool) -> dict[str, Any]:
        """The ``alert`` row of a track: class, scores, size (m), camera / world / local NED (m)
        and, with a home, WGS84 position."""
        obj = tr.best_intruder or tr.last_intruder
        now = time.time()
        d: dict[str, Any] = {
            "key": tr.key, "vehicle_id": st.vehicle_id, "flight_key": st.flight_key, "class_name": tr.class_name,
            "class_votes": {k: round(v, 4) for k, v in tr.class_votes.items()}, "score_max": tr.score_max,
            "score_mean": tr.score_mean, "observations": tr.hits, "first_seen": tr.first_wall,
            "last_seen": tr.last_wall, "t_first": tr.first_t, "t_last": tr.last_t, "active": active,
            "in_row": True, "distance_to_pipeline": tr.distance_min, "updated_at": now,
        }
        if obj is not None:
            d.update(size_l=float(obj.size[0]), size_w=float(obj.size[1]), size_h=float(obj.size[2]),
                     cam_x=float(obj.position[0]), cam_y=float(obj.position[1]), cam_z=float(obj.position[2]))
        if tr.world_pos is not None and st.detector is not None:
            w = tr.world_pos
            ned = st.detector._local_ned(w)
            d.update(world_x=float(w[0]), world_y=float(w[1]), world_z=float(w[2]),
                     north=float(ned[0]), east=float(ned[1]), down=float(ned[2]))
            if st.home is not None:
                import pymap3d

                lat, lon, alt = pymap3d.ned2geodetic(float(ned[0]), float(ned[1]), float(ned[2]),
                                                     st.home.lat, st.home.lon, st.home.alt)
                d.update(lat=float(lat), lon=float(lon), alt=float(alt))
        return d

    def _alert_evidence(self, st: VehicleState, tr: Track, data: dict[str, Any]) -> None:
        """A new alert (worker thread): its zone status and its clip job."""
        zone = self.zones.match(data, float(data.get("first_seen") or time.time()))
        if zone is not None:
            data.update(status="permitted", status_by=f"zone:{zone.id}", status_at=time.time(),
                        status_note=f"inside permitted-works zone {zone.id} ({zone.name})"
                        + (f": {zone.note}" if zone.note else ""))
        safe_key = tr.key.replace(":", "_").replace("/", "_")
        self.clips.alert_started(st.vehicle_id, tr.key,
                                 f"clips/{safe_name(st.vehicle_id)}/{safe_name(st.flight_key)}/{safe_key}",
                                 float(tr.first_t))

    def _alert_committed(self, tr: Track, alert_id: int, data: dict[str, Any]) -> None:
        """A new alert's row is committed (writer thread): name its clip, apply the loiter policy."""
        self.clips.alert_id_known(tr.key, alert_id)
        if data.get("status", "new") == "new":
            self.threat_loiter.on_new_alert(alert_id, data)


def _observation_data(tr: Track, obj: Any) -> dict[str, Any]:
    """The ``observation`` row of an intruder seen by track ``tr``: box (px), camera position and
    local NED (m), WGS84 when known."""
    obs = {"alert_key": tr.key, "seq": tr.hits, "t": tr.last_wall, "t_sensor": tr.last_t,
           "frame": tr.last_frame, "class_name": obj.class_name, "score": float(obj.score),
           "distance_to_pipeline": obj.distance_to_pipeline, "bbox": [int(v) for v in obj.bbox],
           "cam_x": float(obj.position[0]), "cam_y": float(obj.position[1]), "cam_z": float(obj.position[2])}
    if obj.local_ned is not None:
        obs.update(north=float(obj.local_ned[0]), east=float(obj.local_ned[1]), down=float(obj.local_ned[2]))
    if obj.lat is not None:
        obs.update(lat=obj.lat, lon=obj.lon)
    return obs
