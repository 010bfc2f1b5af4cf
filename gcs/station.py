"""The ground station's core, independent of HTTP: frames in, alerts out.

:class:`GroundStation` receives :class:`gcs.ingest.types.ReceivedFrame` objects (from the UDP
receiver's callback, from a replay, or built directly in tests), and for each vehicle:

1. queues the frame (bounded per vehicle; when detection falls behind, the *oldest* frame is
   dropped and counted: the newest view matters most);
2. on a detection worker thread (each vehicle pinned to one worker, so its frames stay in
   order): walks the frame through the stages of :mod:`gcs.stages`, each once -- frame assembly
   (contract check, vehicle and flight), pipeline / right-of-way, intruder detection
   (:class:`~gcs.detect.detector.InterferenceDetector`), tracking
   (:class:`~gcs.alerts.tracker.AlertTracker`), storage (:class:`~gcs.db.writer.Op` s for the
   database writer, whose commit callback publishes ``alert.new`` / ``alert.update`` /
   ``alert.end`` on the :class:`~gcs.events.EventBus` and records the datagram-to-commit
   latency), publication (throttled ``frame`` and ``telemetry`` events, with in-process payloads
   for the 3D view);
3. on its ticker (4 Hz): ends the tracks of silent vehicles, publishes ``vehicle.offline`` and
   the receiver's ``link`` statistics.

Restarts: a vehicle whose frames carry no flight id resumes its most recent flight when that
flight saw a frame less than ``resume_flight_s`` ago; that flight's recent alerts are loaded
back into the tracker, so an intruder still in view keeps its alert (no duplicate).
"""

from __future__ import annotations

import collections
import logging
import threading
import time
from typing import Any

import cv2
import numpy as np
from sqlalchemy import Engine

from gcs.classify.fusion import Classifier, default_classifier
from gcs.config import GCSSettings
from gcs.db.writer import DBWriter
from gcs.detect.types import FrameInterference
from gcs.events import EventBus
from gcs.metadata import MetadataIngest
from gcs.metrics import Registry
from gcs.stages.assemble import FrameAssembly
from gcs.stages.detect import IntruderDetection
from gcs.stages.flights import FlightBook
from gcs.stages.overlay import overlay_px
from gcs.stages.publish import Publication, alert_event_type, frame_event_data
from gcs.stages.row import RowStage
from gcs.stages.state import DETECT_BUCKETS, LATENCY_BUCKETS, FrameLike, StationMetrics, VehicleState, jsonable
from gcs.stages.store import Storage
from gcs.stages.track import Tracking
from onboard.camera import CameraModel
from onboard.mission import Mission

__all__ = ["DETECT_BUCKETS", "LATENCY_BUCKETS", "FrameLike", "GroundStation", "VehicleState", "alert_event_type",
           "frame_event_data", "overlay_px"]

log = logging.getLogger(__name__)

#: the JSON conversion of telemetry values, under its old name (gcs.api.vehicles)
_jsonable = jsonable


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
        self._classifier_lock = threading.Lock()
        self._init_metrics()
        self.publication = Publication(settings, self.bus, engine)
        self._init_evidence()
        self._init_stages()

    def _init_metrics(self) -> None:
        """The station's metrics (:class:`gcs.stages.state.StationMetrics`) and its gauges."""
        m = self.metrics
        c = self.counters = StationMetrics.register(m)
        # the old attribute names (bench/bench_gcs.py reads m_commit, m_dropped, m_detect)
        self.m_received, self.m_processed, self.m_dropped, self.m_skipped = c.received, c.processed, c.dropped, c.skipped
        self.m_detect, self.m_commit, self.m_alerts, self.m_intruders = c.detect, c.commit, c.alerts, c.intruders
        self.m_link = c.link
        m.gauge("gcs_alerts_active", "alerts currently in view", lambda: float(
            sum(len(v.tracker.active) for v in list(self.vehicles.values()) if v.tracker is not None)))
        m.gauge("gcs_events_subscribers", "event stream subscribers", lambda: float(self.bus.subscribers))
        m.gauge("gcs_vehicles_online", "vehicles heard from recently",
                lambda: float(sum(1 for v in list(self.vehicles.values()) if v.online)))
        m.gauge("gcs_link_rejected_datagrams", "datagrams refused per source address and reason since the start "
                "(unknown_key, wrong_key, unauthenticated; gcs/ingest/rejected.py)", self._rejected_samples)

    def _init_evidence(self) -> None:
        """The clip recorder (:mod:`gcs.clips`), the permitted-works zones (:mod:`gcs.zones`) and
        the loiter-on-threat policy (:mod:`gcs.zones.loiter`)."""
        from gcs.clips.recorder import ClipRecorder
        from gcs.clips.retention import prune_clips
        from gcs.zones.loiter import ThreatLoiter
        from gcs.zones.store import ZoneSet

        self.clips = ClipRecorder(self.settings.clips, self.settings.data_dir, self.engine, self.metrics,
                                  on_written=self.publication.clip_written,
                                  retention=(lambda: prune_clips(self.engine, self.settings.data_dir,
                                                                 self.settings.retention, self.settings.clips))
                                  if self.settings.retention.enabled else None,
                                  retention_interval_s=self.settings.retention.interval_s)
        self.zones = ZoneSet(self.engine)
        self.threat_loiter = ThreatLoiter(self, self.settings.loiter_on_threat)

    def _init_stages(self) -> None:
        """The per-frame stages of :mod:`gcs.stages`, wired (their order is :meth:`process`)."""
        s = self.settings
        self.storage = Storage(s, self.writer, self.counters, self.publication, self.clips, self.zones,
                               self.threat_loiter)
        self.flights = FlightBook(s, self.engine, self.storage, self.publication, self.vehicles, self._vlock)
        self.assembly = FrameAssembly(s, self.metadata, self.flights, self.publication, self.clips,
                                      lambda: self.fallback_camera)
        self.row = RowStage(s, self.engine, self._get_classifier, lambda: self.fallback_camera,
                            lambda: self.fallback_mission)
        self.detection = IntruderDetection(self.counters)
        self.tracking = Tracking()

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
            self.storage.submit_flight(st, force=True)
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

    # ------------------------------------------------------------- per frame
    def process(self, frame: FrameLike) -> FrameInterference | None:
        """Walk one frame through the stages, each once (worker thread; also usable directly)."""
        ctx = self.assembly.assemble(frame)             # contract check, vehicle, flight, pose
        view = self.row.prepare(ctx)                     # detector + tracker ready, the pipe
        outcome = self.detection.detect(ctx, view)       # intruders in the right-of-way
        with ctx.vehicle.track_lock:                     # the ticker ends tracks of this tracker too
            events = self.tracking.update(ctx, view, outcome)
            self.storage.store(ctx, view, events)        # flight, track point, alert rows
        self.publication.publish(ctx, outcome)           # telemetry, frame events
        return outcome.result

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
                        self.storage.alert_event(st, ev, None)
            if st.online and silent > self.settings.offline_after_s:
                st.online = False
                self.publication.vehicle_offline(st)
            s = stats.get(st.vehicle_id)
            if s is not None:
                self._link_stats(st, s, now)

    def _link_stats(self, st: VehicleState, s: dict[str, Any], now: float) -> None:
        """One vehicle's receiver statistics: the ``gcs_link_*`` gauges; every 5 s a ``link`` row and event."""
        st.link = s
        for k, g in self.counters.link.items():
            v = s.get(k)
            if isinstance(v, int | float):
                g.set(float(v), vehicle=st.vehicle_id)
        if self.storage.link_row(st, s, now):
            self.publication.link(st, s)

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
        per: dict[str, Any] = s["vehicles"] if isinstance(s.get("vehicles"), dict) else s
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

