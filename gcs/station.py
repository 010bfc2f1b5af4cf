"""The ground station's core, independent of HTTP: frames in, alerts out.

:class:`GroundStation` receives :class:`gcs.ingest.types.ReceivedFrame` objects (from the UDP
receiver's callback, from a replay, or built directly in tests), and for each vehicle:

1. queues the frame (bounded per vehicle; when detection falls behind, the *oldest* frame is
   dropped and counted: the newest view matters most);
2. on a detection worker thread (each vehicle pinned to one worker, so its frames stay in
   order): runs :class:`~gcs.detect.detector.InterferenceDetector`, then the
   :class:`~gcs.alerts.tracker.AlertTracker`;
3. turns track events into :class:`~gcs.db.writer.Op` s for the database writer; the writer's
   commit callback publishes ``alert.new`` / ``alert.update`` / ``alert.end`` on the
   :class:`~gcs.events.EventBus` and records the datagram-to-commit latency;
4. publishes throttled ``frame``, ``telemetry`` and ``link`` events (with in-process payloads
   for the 3D view).

Restarts: a vehicle whose frames carry no flight id resumes its most recent flight when that
flight saw a frame less than ``resume_flight_s`` ago; that flight's recent alerts are loaded
back into the tracker, so an intruder still in view keeps its alert (no duplicate).
"""

from __future__ import annotations

import collections
import logging
import threading
import time
import uuid
from dataclasses import dataclass, field
from typing import Any, Protocol

import cv2
import numpy as np
from sqlalchemy import Engine, select
from sqlalchemy.orm import Session

from gcs.alerts.tracker import AlertTracker, Track, TrackEvent
from gcs.classify.fusion import Classifier, default_classifier
from gcs.config import GCSSettings
from gcs.db.models import Alert, Flight
from gcs.db.queries import alert_to_dict
from gcs.db.writer import DBWriter, Op, OpResult, SnapshotImage
from gcs.detect.detector import Home, InterferenceDetector
from gcs.detect.ground import mission_scale
from gcs.detect.types import FrameInterference
from gcs.events import EventBus
from gcs.metadata import MetadataIngest, home_of, pose_of
from gcs.metrics import Registry
from onboard.camera import CameraModel
from onboard.contract import FrameMetadata
from onboard.geometry import Pose
from onboard.mission import Mission
from onboard.perception.types import PipelineDetection

__all__ = ["FrameLike", "GroundStation", "VehicleState"]

log = logging.getLogger(__name__)

LATENCY_BUCKETS = (0.005, 0.01, 0.02, 0.03, 0.05, 0.075, 0.1, 0.15, 0.25, 0.5, 1.0, 2.5)
DETECT_BUCKETS = (0.002, 0.005, 0.0075, 0.01, 0.015, 0.02, 0.03, 0.05, 0.1, 0.25)


class FrameLike(Protocol):
    """What the station reads from a received frame (``gcs.ingest.types.ReceivedFrame``)."""

    vehicle_id: str
    frame: int
    t_sensor: float
    t_sent: float
    t_received: float
    metadata: dict[str, Any]
    detection: PipelineDetection | None
    depth: np.ndarray | None
    rgb: np.ndarray | None
    camera: CameraModel | None
    mission: Mission | None
    complete: bool


# -------------------------------------------------------------------- state
@dataclass
class VehicleState:
    """Everything the station knows about one vehicle (and its current flight)."""

    vehicle_id: str
    flight_key: str
    flight_id: int | None = None
    flight_started: float = 0.0
    frames: int = 0
    camera: CameraModel | None = None
    mission: Mission | None = None
    home: Home | None = None
    detector: InterferenceDetector | None = None
    tracker: AlertTracker | None = None
    telemetry: dict[str, Any] = field(default_factory=dict)
    navigator: dict[str, Any] = field(default_factory=dict)
    link: dict[str, Any] = field(default_factory=dict)
    last_frame: Any = None
    last_result: FrameInterference | None = None
    last_seen_wall: float = 0.0
    last_t_sensor: float = 0.0
    online: bool = True
    track: collections.deque = field(default_factory=lambda: collections.deque(maxlen=20000))
    latency_ms: float | None = None
    detect_ms: float | None = None
    fps: float = 0.0
    _fps_times: collections.deque = field(default_factory=lambda: collections.deque(maxlen=64))
    _last_flight_op: float = -1e9
    _last_vehicle_op: float = -1e9
    _last_link_op: float = -1e9
    _last_frame_event: float = -1e9
    _last_telemetry_event: float = -1e9
    _last_track_t: float = -1e9
    _last_patrol_t: float = -1e9  # sensor time of the last stored track point (patrol record, issue #16)
    _jpeg_cache: tuple[int, bytes] | None = None
    pipeline_detector: Any = None  # ground-side fallback when the aircraft sends no detection
    restored: list = field(default_factory=list)  # alerts of a resumed flight, loaded into the tracker
    lock: threading.Lock = field(default_factory=threading.Lock)
    track_lock: threading.Lock = field(default_factory=threading.Lock)  # worker vs. ticker on the tracker


class _Worker:
    """One detection thread with its own queue of vehicles that have frames waiting."""

    def __init__(self, station: GroundStation, index: int):
        self.station = station
        self.cv = threading.Condition()
        self.pending: dict[str, collections.deque] = {}
        self.running = True
        self.busy = False
        self.thread = threading.Thread(target=self.run, name=f"gcs-detect-{index}", daemon=True)

    def put(self, frame: FrameLike, maxlen: int) -> bool:
        """Queue a frame; returns False when the oldest queued frame had to be dropped."""
        with self.cv:
            q = self.pending.setdefault(frame.vehicle_id, collections.deque())
            dropped = len(q) >= maxlen
            if dropped:
                q.popleft()
            q.append(frame)
            self.cv.notify()
            return not dropped

    def run(self) -> None:
        while True:
            with self.cv:
                while self.running and not any(self.pending.values()):
                    self.cv.wait(0.5)
                if not self.running and not any(self.pending.values()):
                    return
                # Oldest frame first across vehicles: serving the first vehicle with frames waiting
                # starved the others under load (8 aircraft: 0 drops for uav1, 1079 for uav7).
                ready = [q for q in self.pending.values() if q]
                item = min(ready, key=lambda q: getattr(q[0], "t_received", 0.0) or 0.0).popleft() if ready else None
                self.busy = True
            if item is not None:
                try:
                    self.station.process(item)
                except Exception:  # noqa: BLE001 - one bad frame never stops the station
                    log.exception("frame %s of %s: processing failed", getattr(item, "frame", "?"),
                                  getattr(item, "vehicle_id", "?"))
            with self.cv:
                self.busy = False
                self.cv.notify_all()

    def idle(self) -> bool:
        with self.cv:
            return not self.busy and not any(self.pending.values())


class GroundStation:
    """Detection, tracking, storage and events for every vehicle. ``start()``, feed
    :meth:`submit` (thread-safe, never blocks), ``stop()``."""

    def __init__(self, settings: GCSSettings, engine: Engine, bus: EventBus | None = None,
                 metrics: Registry | None = None, classifier: Classifier | None = None):
        self.settings = settings
        self.engine = engine
        self.bus = bus or EventBus(settings.events.ring, settings.events.subscriber_queue)
        self.metrics = metrics or Registry()
        self.metadata = MetadataIngest(self.metrics)  # the contract check of every frame's metadata
        self.writer = DBWriter(engine, settings.data_dir, settings.db, metrics=self.metrics)
        self.classifier = classifier
        self.vehicles: dict[str, VehicleState] = {}
        self._vlock = threading.Lock()
        self._workers = [_Worker(self, i) for i in range(settings.detect_workers)]
        self._assign: dict[str, _Worker] = {}
        self._ticker: threading.Thread | None = None
        self._running = False
        self.receiver: Any = None  # set by the app: has stats() and send_command()
        self.fallback_camera: CameraModel | None = None
        self.fallback_mission: Mission | None = None
        m = self.metrics
        self.m_received = m.counter("gcs_frames_received_total", "frames delivered by the receiver")
        self.m_processed = m.counter("gcs_frames_processed_total", "frames run through detection")
        self.m_dropped = m.counter("gcs_frames_dropped_total", "frames dropped because detection fell behind")
        self.m_skipped = m.counter("gcs_frames_skipped_total", "frames without depth or calibration")
        self.m_detect = m.histogram("gcs_detect_seconds", "interference detection time per frame, s", DETECT_BUCKETS)
        self.m_commit = m.histogram("gcs_alert_commit_seconds",
                                    "frame's last datagram received -> new alert committed, s", LATENCY_BUCKETS)
        self.m_alerts = m.counter("gcs_alerts_created_total", "alerts created, by class")
        self.m_intruders = m.counter("gcs_intruder_observations_total", "in-right-of-way objects seen in frames")
        m.gauge("gcs_alerts_active", "alerts currently in view", lambda: float(
            sum(len(v.tracker.active) for v in list(self.vehicles.values()) if v.tracker is not None)))
        m.gauge("gcs_events_subscribers", "event stream subscribers", lambda: float(self.bus.subscribers))
        m.gauge("gcs_vehicles_online", "vehicles heard from recently",
                lambda: float(sum(1 for v in list(self.vehicles.values()) if v.online)))
        self.m_link = {k: m.gauge(f"gcs_link_{k}", f"link statistic {k} per vehicle (gcs.ingest)") for k in
                       ("fps", "loss_pct", "latency_ms_p50", "latency_ms_p95", "kbps")}
        m.gauge("gcs_link_rejected_datagrams", "datagrams refused per source address and reason since the start "
                "(unknown_key, wrong_key, unauthenticated; gcs/ingest/rejected.py)", self._rejected_samples)
        self._classifier_lock = threading.Lock()
        self._init_evidence()

    # ------------------------------------------------------------ lifecycle
    def start(self) -> None:
        if self._running:
            return
        self._running = True
        self.writer.start()
        for w in self._workers:
            w.thread.start()
        self._ticker = threading.Thread(target=self._tick_loop, name="gcs-tick", daemon=True)
        self._ticker.start()
        self.clips.start()

    def stop(self, timeout: float = 10.0) -> None:
        """Process the queued frames, record each flight's frame count, flush the database.

        Live alerts stay ``active`` in the database: a restart resumes the flight and the
        tracker picks them up again (see the module doc).
        """
        if not self._running:
            return
        self._running = False
        for w in self._workers:
            with w.cv:
                w.running = False
                w.cv.notify_all()
        for w in self._workers:
            w.thread.join(timeout)
        if self._ticker is not None:
            self._ticker.join(timeout)
        for st in list(self.vehicles.values()):
            self._submit_flight(st, None, force=True)
        self.writer.stop(timeout)
        self.clips.stop(timeout)

    def idle(self, timeout: float = 10.0) -> bool:
        """Wait until every queued frame is processed and every write stored; True on success."""
        deadline = time.monotonic() + timeout
        while time.monotonic() < deadline:
            if all(w.idle() for w in self._workers):
                return self.writer.flush(max(0.1, deadline - time.monotonic()))
            time.sleep(0.005)
        return False

    def _get_classifier(self) -> Classifier:
        with self._classifier_lock:
            if self.classifier is None:
                self.classifier = default_classifier()
            return self.classifier

    # ---------------------------------------------------------------- input
    def submit(self, frame: FrameLike) -> None:
        """The receiver callback: queue a frame for its vehicle's worker (never blocks)."""
        vid = str(frame.vehicle_id)
        self.m_received.inc(vehicle=vid)
        w = self._assign.get(vid)
        if w is None:
            with self._vlock:
                w = self._assign.get(vid)
                if w is None:
                    loads = collections.Counter(id(x) for x in self._assign.values())
                    w = min(self._workers, key=lambda x: loads.get(id(x), 0))
                    self._assign[vid] = w
        if not w.put(frame, self.settings.frame_queue):
            self.m_dropped.inc(vehicle=vid)

    __call__ = submit

    # ------------------------------------------------------------- vehicles
    def _state(self, frame: FrameLike, meta: FrameMetadata) -> VehicleState:
        vid = str(frame.vehicle_id)
        key = meta.flight
        st = self.vehicles.get(vid)
        if st is not None and (key is None or key == st.flight_key):
            return st
        if st is not None:
            self._end_flight(st)
        st = self._open_flight(vid, key, frame)
        with self._vlock:
            self.vehicles[vid] = st
        self.bus.publish("vehicle.online", {"vehicle_id": vid, "flight_id": st.flight_id})
        return st

    def _open_flight(self, vid: str, key: str | None, frame: FrameLike) -> VehicleState:
        """Find the flight to continue (same key, or recent one) or start a new one."""
        now = time.time()
        restored: list[Alert] = []
        flight_row: Flight | None = None
        try:
            with Session(self.engine) as s:
                if key is not None:
                    flight_row = s.execute(select(Flight).where(Flight.vehicle_id == vid, Flight.key == key)).scalar()
                elif self.settings.resume_flight_s > 0:
                    flight_row = s.execute(select(Flight).where(Flight.vehicle_id == vid)
                                           .order_by(Flight.last_frame_at.desc()).limit(1)).scalar()
                    if flight_row is not None and now - flight_row.last_frame_at > self.settings.resume_flight_s:
                        flight_row = None
                if flight_row is not None:
                    since = now - max(self.settings.alerts.reassociate_s, self.settings.alerts.end_after_s)
                    restored = list(s.execute(select(Alert).where(Alert.flight_id == flight_row.id,
                                                                  Alert.last_seen >= since)).scalars())
                    s.expunge_all()
        except Exception as exc:  # noqa: BLE001 - database down: start a new flight, alerts still spool
            log.error("vehicle %s: cannot look up its flights (%s); starting a new flight", vid, exc)
            flight_row = None
        if flight_row is not None:
            st = VehicleState(vid, flight_row.key, flight_id=flight_row.id, flight_started=flight_row.started_at,
                              frames=flight_row.frames)
            log.info("vehicle %s: resuming flight %s (id %d, %d alerts to re-associate)", vid, st.flight_key,
                     flight_row.id, len(restored))
        else:
            new_key = key or time.strftime("%Y%m%dT%H%M%S", time.gmtime(now)) + "-" + uuid.uuid4().hex[:6]
            st = VehicleState(vid, new_key, flight_started=now)
            log.info("vehicle %s: new flight %s", vid, new_key)
        st.restored = restored
        self._submit_flight(st, frame, force=True)
        return st

    def _end_flight(self, st: VehicleState) -> None:
        if st.tracker is not None:
            with st.track_lock:
                for ev in st.tracker.end_all():
                    self._emit(st, ev, None)

    def _ensure_pipeline(self, st: VehicleState, frame: FrameLike, meta: FrameMetadata) -> bool:
        """Build the detector/tracker once camera and mission are known; False if not yet."""
        cam = getattr(frame, "camera", None) or st.camera or self.fallback_camera
        mission = getattr(frame, "mission", None) or st.mission or self.fallback_mission or Mission()
        home = home_of(meta) or st.home
        if home is None and self.settings.home_lat is not None and self.settings.home_lon is not None:
            home = Home(self.settings.home_lat, self.settings.home_lon, self.settings.home_alt)
        if cam is None:
            return False
        rebuild = st.detector is None or cam is not st.camera or mission != st.mission
        st.camera, st.mission = cam, mission
        if home != st.home:
            st.home = home
            if st.detector is not None:
                st.detector.home = home
            self._submit_flight(st, frame, force=True)
        if rebuild:
            st.pipeline_detector = None
            st.detector = InterferenceDetector(cam, mission, self._get_classifier(), self.settings.detect, home=home)
            self._seed_stored_routes(st)
            if st.tracker is None:
                st.tracker = AlertTracker(self.settings.alerts, key_prefix=f"{st.vehicle_id}:{st.flight_key}:",
                                          scale=mission_scale(mission), row_distance=mission.row_distance)
                self._restore_tracks(st, float(frame.t_sensor))
            self._submit_flight(st, frame, force=True)
        return True

    def _seed_stored_routes(self, st: VehicleState) -> None:
        """Stored pipeline routes near home into the new detector's route memory (issue #16,
        :func:`gcs.geo.mission.seed_route_memory`): the right-of-way where the pipe is out of view."""
        if st.home is None or st.detector is None or st.detector.world_frame != "ned":
            return
        try:
            from gcs.geo.mission import seed_route_memory
            from gcs.geo.store import list_routes

            with Session(self.engine) as s:
                routes = list_routes(s)
            n = seed_route_memory(st.detector.route, routes, (st.home.lat, st.home.lon, st.home.alt),
                                  st.last_t_sensor)
        except Exception as exc:  # noqa: BLE001 - a database hiccup must not stop detection
            log.warning("vehicle %s: stored routes not loaded (%s)", st.vehicle_id, exc)
            return
        if n:
            log.info("vehicle %s: %d stored route segments as the known right-of-way", st.vehicle_id, n)

    def _restore_tracks(self, st: VehicleState, t_now: float) -> None:
        restored: list[Alert] = st.restored
        st.restored = []
        assert st.tracker is not None
        for a in restored:
            world = None if a.world_x is None else np.array([a.world_x, a.world_y, a.world_z], dtype=np.float64)
            cam = np.array([a.cam_x or 0.0, a.cam_y or 0.0, a.cam_z or 0.0], dtype=np.float64)
            tr = Track(key=a.key, first_t=a.t_first, last_t=a.t_last, first_wall=a.first_seen,
                       last_wall=a.last_seen, camera_pos=cam, world_pos=world,
                       length=float(max(a.size_l or 0.0, a.size_w or 0.0)), hits=int(a.observations or 1),
                       alert_id=a.id, class_votes=dict(a.class_votes or {}), score_max=float(a.score_max or 0.0),
                       score_sum=float(a.score_mean or 0.0) * int(a.observations or 1),
                       best_quality=float(getattr(a, "snapshot_score", None) or 0.0),
                       distance_min=a.distance_to_pipeline)
            tr.best_t = a.t_last
            st.tracker.restore(tr)
            recent = 0.0 <= t_now - a.t_last <= self.settings.alerts.end_after_s
            if recent:
                tr.ended = False  # still in view a moment ago: keep it live for the gate
            elif a.active:
                self._emit(st, TrackEvent("end", tr), None)  # the crash left it marked active

    # ------------------------------------------------------------- per frame
    def process(self, frame: FrameLike) -> FrameInterference | None:
        """Run one frame through detection and tracking (worker thread; also usable directly)."""
        meta = self.metadata.parse(str(frame.vehicle_id), getattr(frame, "metadata", None))
        st = self._state(frame, meta)
        now = time.time()
        t_sensor = float(frame.t_sensor)
        with st.lock:
            st.frames += 1
            st.last_seen_wall = now
            st.last_t_sensor = t_sensor
            st.last_frame = frame
            st._fps_times.append(now)
            if len(st._fps_times) >= 2:
                span = st._fps_times[-1] - st._fps_times[0]
                st.fps = (len(st._fps_times) - 1) / span if span > 0 else 0.0
            if meta.telemetry is not None:
                st.telemetry = meta.telemetry.wire()
            if meta.navigator is not None:
                st.navigator = meta.navigator.wire()
            t_recv = float(getattr(frame, "t_received", now) or now)
            st.latency_ms = max(0.0, (t_recv - float(getattr(frame, "t_sent", t_recv) or t_recv)) * 1e3)
        if not st.online:
            st.online = True
            self.bus.publish("vehicle.online", {"vehicle_id": st.vehicle_id, "flight_id": st.flight_id})
        pose = pose_of(meta)
        if pose is not None and t_sensor - st._last_track_t >= 0.25:
            st._last_track_t = t_sensor
            st.track.append((now, *map(float, pose.t)))
        self._bookkeeping(st, frame, now)
        self._record_track(st, frame, pose, now)
        depth = getattr(frame, "depth", None)
        if depth is None or not self._ensure_pipeline(st, frame, meta):
            self.m_skipped.inc(vehicle=st.vehicle_id)
            self._maybe_publish_frame(st, frame, None, now, pose)
            return None
        assert st.detector is not None and st.tracker is not None
        t0 = time.perf_counter()
        detection = getattr(frame, "detection", None)
        if detection is None and self.settings.detect.pipeline_fallback:
            detection = self._ground_pipeline(st, frame, depth, pose)
        try:
            result = st.detector.detect(depth, getattr(frame, "rgb", None), detection,
                                        pose=pose, t=t_sensor, frame=int(frame.frame))
        except (ValueError, cv2.error) as exc:
            log.error("vehicle %s frame %s: detection failed (%s)", st.vehicle_id, frame.frame, exc)
            self.m_skipped.inc(vehicle=st.vehicle_id)
            return None
        st.detect_ms = (time.perf_counter() - t0) * 1e3
        self.m_detect.observe(st.detect_ms / 1e3)
        self.m_processed.inc(vehicle=st.vehicle_id)
        self.m_intruders.inc(len(result.intruders), vehicle=st.vehicle_id)
        with st.track_lock:
            events = st.tracker.update(result.intruders, t_sensor, now, int(frame.frame))
            self._keep_evidence(st, frame, result)
            for ev in events:
                self._emit(st, ev, frame)
        st.last_result = result
        self._maybe_publish_frame(st, frame, result, now, pose)
        return result

    def _bookkeeping(self, st: VehicleState, frame: FrameLike, now: float) -> None:
        """Per received frame, before detection: telemetry event, flight row, the clip ring."""
        self._maybe_publish_telemetry(st, now)
        self._submit_flight(st, frame)
        self.clips.push(st.vehicle_id, frame)

    def _ground_pipeline(self, st: VehicleState, frame: FrameLike, depth: np.ndarray,
                         pose: Pose | None) -> PipelineDetection | None:
        """The aircraft sent no pipeline detection: run the onboard detector here."""
        pd = st.pipeline_detector
        if pd is None:
            try:
                from onboard.perception.detector import PipelineDetector
            except ImportError:
                return None
            pd = PipelineDetector(st.camera, st.mission)
            st.pipeline_detector = pd
        from onboard.sources.base import Frame

        try:
            return pd.detect(Frame(int(frame.frame), float(frame.t_sensor), depth, getattr(frame, "rgb", None), pose))
        except (ValueError, cv2.error) as exc:
            log.debug("ground-side pipeline detection failed: %s", exc)
            return None

    # ---------------------------------------------------------------- alerts
    def _alert_data(self, st: VehicleState, tr: Track, active: bool) -> dict[str, Any]:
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

    def _keep_evidence(self, st: VehicleState, frame: FrameLike, result: FrameInterference) -> None:
        """Keep, with each track whose best observation is from this frame, this frame's image
        and its pipe / right-of-way overlay: the snapshot is drawn on the image the box was
        measured on, whenever it is written (an alert is confirmed frames after its best view).

        The image is the decoded array itself (no copy); the track drops it once the snapshot
        is handed to the writer, so only tentative tracks hold one for long (<= the confirm window).
        """
        rgb = getattr(frame, "rgb", None)
        if rgb is None or st.tracker is None or not result.intruders:
            return
        mine = {id(o) for o in result.intruders}
        overlay: tuple[list, list] | None = None
        for tr in st.tracker.tracks:
            best = tr.best_intruder
            if best is None or best is tr.best_image_of or id(best) not in mine:
                continue
            if overlay is None:
                overlay = overlay_px(st.camera, getattr(frame, "detection", None), st.mission)
            tr.best_image, tr.best_image_of = (rgb, *overlay), best

    def _emit(self, st: VehicleState, ev: TrackEvent, frame: FrameLike | None) -> None:
        tr = ev.track
        active = ev.kind != "end"
        data = self._alert_data(st, tr, active)
        image = None
        if ev.snapshot and tr.best_intruder is not None:
            if tr.best_image is not None and tr.best_image_of is tr.best_intruder:
                rgb, pipe_px, row_px = tr.best_image
                tr.best_image = None  # handed to the writer
                a = self.settings.alerts
                safe_key = tr.key.replace(":", "_").replace("/", "_")
                image = SnapshotImage(rgb=rgb, bbox=tr.best_intruder.bbox,
                                      relpath=f"snapshots/{_safe(st.vehicle_id)}/{_safe(st.flight_key)}/{safe_key}",
                                      quality=a.snapshot_quality, thumb_px=a.thumbnail_px,
                                      pipe_px=pipe_px, row_px=row_px)
                data.update(frame=tr.best_frame, bbox=[int(v) for v in tr.best_intruder.bbox],
                            snapshot_score=tr.best_quality)
            elif ev.kind == "new":
                data["snapshot_missing"] = True
        kind = ev.kind
        if kind == "new":
            data["_first"] = True
            self._alert_evidence(st, tr, data)
        t_recv = float(getattr(frame, "t_received", 0.0) or 0.0) if frame is not None else 0.0
        publish = ev.publish or kind in ("new", "end", "reopen")

        def done(res: OpResult, kind: str = kind, tr: Track = tr) -> None:
            if res.id is not None:
                tr.alert_id = res.id
                if kind == "new":
                    self._alert_committed(tr, res.id, data)
            if kind == "new":
                if res.stored in ("db", "spool"):
                    self.m_alerts.inc(**{"class": data["class_name"]})
                if res.stored == "db" and t_recv > 0:
                    self.m_commit.observe(max(0.0, res.committed_at - t_recv))
            if publish and res.stored == "db":
                self._publish_alert(alert_event_type(kind, data), res.id)

        if kind == "new" and image is not None:
            # commit the alert row first (the latency that matters), its snapshot right after
            self.writer.submit(Op("alert", {k: v for k, v in data.items()
                                            if k not in ("frame", "bbox", "snapshot_score")}, on_done=done))
            snap = {k: v for k, v in data.items() if k != "_first"}
            self.writer.submit(Op("alert", snap, image=image,
                                  on_done=lambda res: self._publish_alert("alert.update", res.id)
                                  if res.stored == "db" else None))
        else:
            self.writer.submit(Op("alert", data, on_done=done, image=image))
        if ev.observe and ev.intruder is not None:
            obj = ev.intruder
            obs = {"alert_key": tr.key, "seq": tr.hits, "t": tr.last_wall, "t_sensor": tr.last_t,
                   "frame": tr.last_frame, "class_name": obj.class_name, "score": float(obj.score),
                   "distance_to_pipeline": obj.distance_to_pipeline, "bbox": [int(v) for v in obj.bbox],
                   "cam_x": float(obj.position[0]), "cam_y": float(obj.position[1]), "cam_z": float(obj.position[2])}
            if obj.local_ned is not None:
                obs.update(north=float(obj.local_ned[0]), east=float(obj.local_ned[1]), down=float(obj.local_ned[2]))
            if obj.lat is not None:
                obs.update(lat=obj.lat, lon=obj.lon)
            self.writer.submit(Op("observation", obs))

    # ------------------------------------------- evidence clips, zones, loiter on threat (issue 17)
    def _init_evidence(self) -> None:
        """The clip recorder (:mod:`gcs.clips`), the permitted-works zones (:mod:`gcs.zones`) and
        the loiter-on-threat policy (:mod:`gcs.zones.loiter`)."""
        from gcs.clips.recorder import ClipRecorder
        from gcs.clips.retention import prune_clips
        from gcs.zones.loiter import ThreatLoiter
        from gcs.zones.store import ZoneSet

        self.clips = ClipRecorder(self.settings.clips, self.settings.data_dir, self.engine, self.metrics,
                                  on_written=lambda job, info: self.bus.publish(
                                      "alert.clip", {"alert_id": job.alert_id, "key": job.key, "codec": info.codec,
                                                     "frames": info.frames, "bytes": info.bytes}),
                                  retention=(lambda: prune_clips(self.engine, self.settings.data_dir,
                                                                 self.settings.retention, self.settings.clips))
                                  if self.settings.retention.enabled else None,
                                  retention_interval_s=self.settings.retention.interval_s)
        self.zones = ZoneSet(self.engine)
        self.threat_loiter = ThreatLoiter(self, self.settings.loiter_on_threat)

    def _alert_evidence(self, st: VehicleState, tr: Track, data: dict[str, Any]) -> None:
        """A new alert (worker thread): its zone status and its clip job."""
        zone = self.zones.match(data, float(data.get("first_seen") or time.time()))
        if zone is not None:
            data.update(status="permitted", status_by=f"zone:{zone.id}", status_at=time.time(),
                        status_note=f"inside permitted-works zone {zone.id} ({zone.name})"
                        + (f": {zone.note}" if zone.note else ""))
        safe_key = tr.key.replace(":", "_").replace("/", "_")
        self.clips.alert_started(st.vehicle_id, tr.key, f"clips/{_safe(st.vehicle_id)}/{_safe(st.flight_key)}/{safe_key}",
                                 float(tr.first_t))

    def _alert_committed(self, tr: Track, alert_id: int, data: dict[str, Any]) -> None:
        """A new alert's row is committed (writer thread): name its clip, apply the loiter policy."""
        self.clips.alert_id_known(tr.key, alert_id)
        if data.get("status", "new") == "new":
            self.threat_loiter.on_new_alert(alert_id, data)

    def _publish_alert(self, type_: str, alert_id: int | None) -> None:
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

    # ---------------------------------------------------------- bookkeeping
    def _submit_flight(self, st: VehicleState, frame: FrameLike | None, force: bool = False) -> None:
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
            self.writer.submit(Op("vehicle", {"id": st.vehicle_id, "last_seen": now, "last_telemetry": _jsonable(tel)}))

    def _record_track(self, st: VehicleState, frame: FrameLike, pose: Pose | None, now: float) -> None:
        """The patrol record (:mod:`gcs.geo.record`): one track point per ``geo.track_period_s`` of
        sensor time to the database writer, off the detection path (the writer's thread stores it)."""
        t_sensor = float(frame.t_sensor)
        if 0.0 <= t_sensor - st._last_patrol_t < self.settings.geo.track_period_s:
            return
        from gcs.geo.record import track_point_data

        meta = getattr(frame, "metadata", None) or {}
        world = st.detector.world_frame if st.detector is not None else "ned"
        link = meta.get("link") if isinstance(meta.get("link"), dict) else st.link
        home = st.home  # set from the validated metadata (gcs.metadata.home_of) by _ensure_pipeline
        if home is None and self.settings.home_lat is not None and self.settings.home_lon is not None:
            home = Home(self.settings.home_lat, self.settings.home_lon, self.settings.home_alt)
        try:
            data = track_point_data(st.vehicle_id, st.flight_key, now, t_sensor, pose, world, home,
                                    getattr(frame, "camera", None) or st.camera or self.fallback_camera,
                                    st.telemetry, link if isinstance(link, dict) else None)
        except (TypeError, ValueError, AttributeError) as exc:  # odd telemetry: no point, never a crash
            log.debug("vehicle %s: no track point (%s)", st.vehicle_id, exc)
            return
        if data is not None:
            st._last_patrol_t = t_sensor
            self.writer.submit(Op("track", data))

    def _maybe_publish_telemetry(self, st: VehicleState, now: float) -> None:
        if now - st._last_telemetry_event < 1.0 / self.settings.events.telemetry_hz:
            return
        st._last_telemetry_event = now
        self.bus.publish("telemetry", {"vehicle_id": st.vehicle_id, "telemetry": _jsonable(st.telemetry),
                                       "navigator": _jsonable(st.navigator)}, replay=False)

    def _maybe_publish_frame(self, st: VehicleState, frame: FrameLike, result: FrameInterference | None,
                             now: float, pose: Pose | None) -> None:
        if now - st._last_frame_event < 1.0 / self.settings.events.frame_hz:
            return
        st._last_frame_event = now
        payload = {"frame": frame, "interference": result, "pose": pose}
        self.bus.publish("frame", frame_event_data(st, frame, result), payload=payload, replay=False)

    # ----------------------------------------------------------------- tick
    def _tick_loop(self) -> None:
        while self._running:
            time.sleep(0.25)
            try:
                self.tick()
            except Exception:  # noqa: BLE001
                log.exception("station tick failed")

    def tick(self) -> None:
        """Expire tracks of silent vehicles, offline events, link statistics, clips of silent vehicles."""
        now = time.time()
        self.clips.tick(now)
        stats = self._receiver_stats()
        for st in list(self.vehicles.values()):
            silent = now - st.last_seen_wall
            if st.tracker is not None and silent > 0.5:
                t_est = st.last_t_sensor + silent
                with st.track_lock:
                    for ev in st.tracker.tick(t_est):
                        self._emit(st, ev, None)
            if st.online and silent > self.settings.offline_after_s:
                st.online = False
                self.bus.publish("vehicle.offline", {"vehicle_id": st.vehicle_id})
            s = stats.get(st.vehicle_id)
            if s is not None:
                st.link = s
                for k, g in self.m_link.items():
                    v = s.get(k)
                    if isinstance(v, int | float):
                        g.set(float(v), vehicle=st.vehicle_id)
                if now - st._last_link_op >= 5.0:
                    st._last_link_op = now
                    self.writer.submit(Op("link", {
                        "vehicle_id": st.vehicle_id, "flight_key": st.flight_key, "t": now,
                        "fps": _num(s.get("fps")), "loss": _num(s.get("loss_pct")),
                        "latency_ms": _num(s.get("latency_ms_p50")),
                        "kbps": _num(s.get("kbps")), "stats": _jsonable(s)}))
                    self.bus.publish("link", {"vehicle_id": st.vehicle_id, "stats": _jsonable(s)}, replay=False)

    def _receiver_stats(self) -> dict[str, dict[str, Any]]:
        rx = self.receiver
        if rx is None or not hasattr(rx, "stats"):
            return {}
        try:
            s = rx.stats()
        except Exception as exc:  # noqa: BLE001
            log.debug("receiver stats failed: %s", exc)
            return {}
        if hasattr(s, "model_dump"):
            s = s.model_dump()
        if not isinstance(s, dict):
            return {}
        per = s.get("vehicles") if isinstance(s.get("vehicles"), dict) else s
        out = {}
        for k, v in per.items():
            if hasattr(v, "model_dump"):
                v = v.model_dump()
            elif hasattr(v, "__dataclass_fields__"):
                from dataclasses import asdict

                v = asdict(v)
            if isinstance(v, dict):
                out[str(k)] = v
        return out

    def rejected_sources(self) -> list[dict[str, Any]]:
        """The receiver's refused datagrams per source and reason (``[]`` without a receiver)."""
        rx = self.receiver
        try:
            s = rx.stats() if rx is not None and hasattr(rx, "stats") else {}
        except Exception as exc:  # noqa: BLE001 - a stopped receiver answers nothing
            log.debug("receiver stats failed: %s", exc)
            return []
        rows = s.get("rejected_sources") if isinstance(s, dict) else None
        return [r for r in rows if isinstance(r, dict)] if isinstance(rows, list) else []

    def _rejected_samples(self) -> dict[tuple[tuple[str, str], ...], float]:
        """``gcs_link_rejected_datagrams{reason, source}`` at scrape time."""
        return {(("reason", str(r["reason"])), ("source", str(r["source"]))): float(r["count"])
                for r in self.rejected_sources()}

    # --------------------------------------------------------------- access
    def vehicle(self, vehicle_id: str) -> VehicleState | None:
        return self.vehicles.get(vehicle_id)

    def latest_jpeg(self, vehicle_id: str, quality: int = 80) -> bytes | None:
        st = self.vehicles.get(vehicle_id)
        if st is None or st.last_frame is None or getattr(st.last_frame, "rgb", None) is None:
            return None
        f = st.last_frame
        cache = st._jpeg_cache
        if cache is not None and cache[0] == int(f.frame):
            return cache[1]
        ok, buf = cv2.imencode(".jpg", f.rgb, [cv2.IMWRITE_JPEG_QUALITY, quality])
        if not ok:
            return None
        st._jpeg_cache = (int(f.frame), buf.tobytes())
        return st._jpeg_cache[1]

    def latest_depth_jpeg(self, vehicle_id: str) -> bytes | None:
        st = self.vehicles.get(vehicle_id)
        if st is None or st.last_frame is None or getattr(st.last_frame, "depth", None) is None:
            return None
        d = st.last_frame.depth.astype(np.float32)
        valid = d > 0
        if not valid.any():
            return None
        lo, hi = np.percentile(d[valid], [2, 98])
        norm = np.clip((hi - d) / max(hi - lo, 1.0), 0, 1)  # near = high = warm
        img = cv2.applyColorMap((norm * 255).astype(np.uint8), cv2.COLORMAP_TURBO)
        img[~valid] = 0
        ok, buf = cv2.imencode(".jpg", img, [cv2.IMWRITE_JPEG_QUALITY, 80])
        return buf.tobytes() if ok else None

    def route(self, vehicle_id: str) -> dict[str, Any] | None:
        st = self.vehicles.get(vehicle_id)
        if st is None:
            return None
        segs = st.detector.route.world_segments() if st.detector is not None else np.zeros((0, 2, 3))
        if st.detector is not None and st.detector.world_frame == "enu":
            segs = segs[..., [1, 0, 2]] * np.array([1.0, 1.0, -1.0])
        alerts = []
        if st.tracker is not None:
            for tr in st.tracker.tracks:
                if tr.confirmed and tr.world_pos is not None:
                    alerts.append({"alert_id": tr.alert_id, "key": tr.key, "class": tr.class_name,
                                   "active": not tr.ended, "local_ned": [round(float(v), 3) for v in tr.world_pos]})
        return {"vehicle_id": vehicle_id, "flight_id": st.flight_id, "frame": "local_ned",
                "pipeline": np.round(segs, 4).tolist(),
                "track": [[round(v, 3) for v in p] for p in list(st.track)], "alerts": alerts}


def overlay_px(cam: CameraModel | None, det: PipelineDetection | None,
               mission: Mission | None) -> tuple[list, list]:
    """``(pipe, row)`` overlay of a frame in RGB pixels: the visible pipe centre lines
    (``[[u, v], [u, v]]`` each) and, with a ground plane and a mission, the right-of-way
    quadrilateral of each (``row_distance`` either side of the centre line dropped onto the plane)."""
    pipe: list = []
    polys: list = []
    if cam is None or det is None or not det.segments:
        return pipe, polys
    segs = np.stack([s.endpoints for s in det.segments])
    uv = cam.project_to_rgb(segs.reshape(-1, 3)).reshape(-1, 2, 2)
    pipe = [[[round(float(a), 1) for a in p] for p in s] for s in uv if np.all(np.isfinite(s))]
    if det.plane is not None and mission is not None:
        n = np.asarray(det.plane[:3], dtype=np.float64)
        for s in segs:
            side = np.cross(n, s[1] - s[0])
            norm = np.linalg.norm(side)
            if norm <= 0:
                continue
            side = side / norm * mission.row_distance
            ground = s - (s @ n + det.plane[3])[:, None] * n  # centre line dropped onto the plane
            q = cam.project_to_rgb(np.array([ground[0] + side, ground[1] + side, ground[1] - side, ground[0] - side]))
            if np.all(np.isfinite(q)):
                polys.append([[round(float(a), 1) for a in p] for p in q])
    return pipe, polys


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


def _safe(s: str) -> str:
    return "".join(c if c.isalnum() or c in "-_." else "_" for c in str(s))[:64] or "_"


def _num(v: Any) -> float | None:
    return float(v) if isinstance(v, int | float) and np.isfinite(v) else None


def _jsonable(obj: Any) -> Any:
    """Best-effort conversion of telemetry values (numpy, Pose, dataclasses) to JSON types."""
    if obj is None or isinstance(obj, str | bool | int):
        return obj
    if isinstance(obj, float):
        return obj if np.isfinite(obj) else None
    if isinstance(obj, dict):
        return {str(k): _jsonable(v) for k, v in obj.items()}
    if isinstance(obj, list | tuple):
        return [_jsonable(v) for v in obj]
    if isinstance(obj, np.ndarray):
        return _jsonable(obj.tolist())
    if isinstance(obj, np.generic):
        return _jsonable(obj.item())
    if isinstance(obj, Pose):
        return {"t": obj.t.tolist(), "q": obj.q.tolist()}
    if hasattr(obj, "model_dump"):
        return _jsonable(obj.model_dump())
    return str(obj)
