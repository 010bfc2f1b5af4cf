"""Stage 2, pipeline / right-of-way: the vehicle's detector and tracker, the frame's pipe.

In: the :class:`~gcs.stages.assemble.FrameContext`. The vehicle's
:class:`~gcs.detect.detector.InterferenceDetector` is (re)built when the camera or the mission
changes (the frame's own, else the vehicle's last, else the station's fallbacks), its home (the
navigation frame's WGS84 origin: ``telemetry.home``, else the settings' ``home_lat/lon/alt``)
follows the metadata, stored pipeline routes near home seed its route memory, and the
:class:`~gcs.alerts.tracker.AlertTracker` is made once per flight with a resumed flight's alerts.
The pipe is the aircraft's :class:`~onboard.perception.types.PipelineDetection`, or, when it sent
none and ``detect.pipeline_fallback`` is on, the onboard detector run on the ground.
Out: a :class:`PipelineView`.
"""

from __future__ import annotations

import logging
import time
from collections.abc import Callable
from dataclasses import dataclass, field

import cv2
import numpy as np
from sqlalchemy import Engine
from sqlalchemy.orm import Session

from gcs.alerts.tracker import AlertTracker, Track, TrackEvent
from gcs.classify.fusion import Classifier
from gcs.config import GCSSettings
from gcs.db.models import Alert
from gcs.detect.detector import Home, InterferenceDetector
from gcs.detect.ground import mission_scale
from gcs.metadata import home_of
from gcs.stages.assemble import FrameContext
from gcs.stages.state import VehicleState
from onboard.camera import CameraModel
from onboard.mission import Mission
from onboard.perception.types import PipelineDetection

__all__ = ["PipelineView", "RowStage"]

log = logging.getLogger(__name__)


@dataclass
class PipelineView:
    """What stage 2 hands on.

    ``ready``: the frame has a depth image and the vehicle a detector and a tracker (a camera is
    known); ``detection``: the pipe in the depth camera's frame (m), or None; ``pipeline_s``: time
    spent detecting the pipe on the ground (s, counted in the frame's detection time);
    ``flight_changes``: how many times the flight row must be re-sent (home changed; detector
    rebuilt); ``ended``: the resumed flight's alerts that ended while the station was down.
    """

    ready: bool = False
    depth: np.ndarray | None = None
    detection: PipelineDetection | None = None
    pipeline_s: float = 0.0
    flight_changes: int = 0
    ended: list[TrackEvent] = field(default_factory=list)


class RowStage:
    """Stage 2 (module doc)."""

    def __init__(self, settings: GCSSettings, engine: Engine, classifier: Callable[[], Classifier],
                 fallback_camera: Callable[[], CameraModel | None],
                 fallback_mission: Callable[[], Mission | None]) -> None:
        self.settings = settings
        self.engine = engine
        self.classifier = classifier
        self.fallback_camera = fallback_camera
        self.fallback_mission = fallback_mission

    def prepare(self, ctx: FrameContext) -> PipelineView:
        """The frame's :class:`PipelineView` (not ready without depth or camera)."""
        view = PipelineView(depth=getattr(ctx.frame, "depth", None))
        if view.depth is None or not self.ensure_pipeline(ctx, view):
            return view
        view.ready = True
        t0 = time.perf_counter()
        view.detection = getattr(ctx.frame, "detection", None)
        if view.detection is None and self.settings.detect.pipeline_fallback:
            view.detection = self.ground_pipeline(ctx, view.depth)
        view.pipeline_s = time.perf_counter() - t0
        return view

    def ensure_pipeline(self, ctx: FrameContext, view: PipelineView) -> bool:
        """Build the detector/tracker once camera and mission are known; False if not yet."""
        st, frame = ctx.vehicle, ctx.frame
        cam = getattr(frame, "camera", None) or st.camera or self.fallback_camera()
        mission = getattr(frame, "mission", None) or st.mission or self.fallback_mission() or Mission()
        home = home_of(ctx.meta) or st.home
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
            view.flight_changes += 1
        if rebuild:
            st.pipeline_detector = None
            st.detector = InterferenceDetector(cam, mission, self.classifier(), self.settings.detect, home=home)
            self.seed_stored_routes(st)
            if st.tracker is None:
                st.tracker = AlertTracker(self.settings.alerts, key_prefix=f"{st.vehicle_id}:{st.flight_key}:",
                                          scale=mission_scale(mission), row_distance=mission.row_distance)
                view.ended.extend(self.restore_tracks(st, ctx.t_sensor))
            view.flight_changes += 1
        return True

    def seed_stored_routes(self, st: VehicleState) -> None:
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

    def restore_tracks(self, st: VehicleState, t_now: float) -> list[TrackEvent]:
        """A resumed flight's alerts into the new tracker; the ``end`` events of those a crash left
        marked active that are no longer recent (``t_now``: sensor time, s)."""
        restored: list[Alert] = st.restored
        st.restored = []
        assert st.tracker is not None
        ended: list[TrackEvent] = []
        for a in restored:
            tr = _track_of_alert(a)
            st.tracker.restore(tr)
            recent = 0.0 <= t_now - a.t_last <= self.settings.alerts.end_after_s
            if recent:
                tr.ended = False  # still in view a moment ago: keep it live for the gate
            elif a.active:
                ended.append(TrackEvent("end", tr))  # the crash left it marked active
        return ended

    def ground_pipeline(self, ctx: FrameContext, depth: np.ndarray) -> PipelineDetection | None:
        """The aircraft sent no pipeline detection: run the onboard detector here."""
        st, frame = ctx.vehicle, ctx.frame
        pd = st.pipeline_detector
        if pd is None:
            if st.camera is None or st.mission is None:  # never: ensure_pipeline set both
                return None
            try:
                from onboard.perception.detector import PipelineDetector
            except ImportError:
                return None
            pd = PipelineDetector(st.camera, st.mission)
            st.pipeline_detector = pd
        from onboard.sources.base import Frame

        try:
            return pd.detect(Frame(int(frame.frame), float(frame.t_sensor), depth, getattr(frame, "rgb", None),
                                   ctx.pose))
        except (ValueError, cv2.error) as exc:
            log.debug("ground-side pipeline detection failed: %s", exc)
            return None


def _track_of_alert(a: Alert) -> Track:
    """The tracker's :class:`Track` of a stored alert (camera / world positions in m)."""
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
    return tr
