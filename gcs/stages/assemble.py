"""Stage 1, frame assembly: a received frame becomes a :class:`FrameContext`.

In: a received frame (:class:`gcs.stages.state.FrameLike`). Its metadata is validated once
against the contract (:class:`gcs.metadata.MetadataIngest` -> :class:`onboard.contract.FrameMetadata`),
the frame joins its vehicle and flight (:mod:`gcs.stages.flights`), the vehicle's state takes the
frame's telemetry, navigator state, latency and frame rate, the frame's pose joins the vehicle's
recent track (the 3D view; 4 Hz of sensor time), the frame joins the clip ring (:mod:`gcs.clips`)
and the patrol record's track point is made (:mod:`gcs.geo.record`). Out: the
:class:`FrameContext` the later stages read.
"""

from __future__ import annotations

import logging
import time
from collections.abc import Callable
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

from gcs.config import GCSSettings
from gcs.detect.detector import Home
from gcs.metadata import MetadataIngest, pose_of
from gcs.stages.flights import FlightBook
from gcs.stages.publish import Publication
from gcs.stages.state import FrameLike, VehicleState
from onboard.camera import CameraModel
from onboard.contract import FrameMetadata
from onboard.geometry import Pose

if TYPE_CHECKING:
    from gcs.clips.recorder import ClipRecorder

__all__ = ["FrameAssembly", "FrameContext"]

log = logging.getLogger(__name__)

#: sensor-time spacing of the in-memory track of a vehicle (the 3D view's trail), s
TRAIL_PERIOD_S = 0.25


@dataclass
class FrameContext:
    """One frame on its walk through the stages.

    ``now`` is the ground's wall clock when the frame was assembled (Unix s), ``t_sensor`` the
    aircraft's capture time (Unix s, its clock); ``pose`` the depth camera's pose in the world
    frame of the poses (local NED around home, or ENU), None when not sent; ``track_point`` the
    patrol record's row (:func:`gcs.geo.record.track_point_data`) when one is due.
    """

    frame: FrameLike
    meta: FrameMetadata
    vehicle: VehicleState
    now: float
    t_sensor: float
    pose: Pose | None
    track_point: dict[str, Any] | None = None


class FrameAssembly:
    """Stage 1 (module doc); one per station, called on the detection workers."""

    def __init__(self, settings: GCSSettings, metadata: MetadataIngest, flights: FlightBook,
                 publication: Publication, clips: ClipRecorder,
                 fallback_camera: Callable[[], CameraModel | None]) -> None:
        self.settings = settings
        self.metadata = metadata
        self.flights = flights
        self.publication = publication
        self.clips = clips
        self.fallback_camera = fallback_camera

    def assemble(self, frame: FrameLike) -> FrameContext:
        """The frame's :class:`FrameContext`; the vehicle's state updated with it."""
        meta = self.metadata.parse(str(frame.vehicle_id), getattr(frame, "metadata", None))
        st = self.flights.vehicle_for(frame, meta)
        now = time.time()
        ctx = FrameContext(frame, meta, st, now, float(frame.t_sensor), pose_of(meta))
        self._update_vehicle(ctx)
        if not st.online:
            st.online = True
            self.publication.vehicle_online(st)
        if ctx.pose is not None and ctx.t_sensor - st._last_track_t >= TRAIL_PERIOD_S:
            st._last_track_t = ctx.t_sensor
            st.track.append((now, *map(float, ctx.pose.t)))
        self.clips.push(st.vehicle_id, frame)
        ctx.track_point = self._track_point(ctx)
        return ctx

    @staticmethod
    def _update_vehicle(ctx: FrameContext) -> None:
        """Frame count, last frame, frame rate (Hz, last 64 frames), telemetry, navigator state and
        the link latency (ms: first metadata datagram sent -> frame received, two clocks)."""
        st, frame, meta, now = ctx.vehicle, ctx.frame, ctx.meta, ctx.now
        with st.lock:
            st.frames += 1
            st.last_seen_wall = now
            st.last_t_sensor = ctx.t_sensor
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

    def _track_point(self, ctx: FrameContext) -> dict[str, Any] | None:
        """The patrol record (:mod:`gcs.geo.record`): one track point per ``geo.track_period_s`` of
        sensor time (stored by :class:`gcs.stages.store.Storage`), or None."""
        st, frame, t_sensor = ctx.vehicle, ctx.frame, ctx.t_sensor
        if 0.0 <= t_sensor - st._last_patrol_t < self.settings.geo.track_period_s:
            return None
        from gcs.geo.record import track_point_data

        meta = getattr(frame, "metadata", None) or {}
        world = st.detector.world_frame if st.detector is not None else "ned"
        link = meta.get("link") if isinstance(meta.get("link"), dict) else st.link
        home = st.home  # set from the validated metadata (gcs.metadata.home_of) by gcs.stages.row
        if home is None and self.settings.home_lat is not None and self.settings.home_lon is not None:
            home = Home(self.settings.home_lat, self.settings.home_lon, self.settings.home_alt)
        try:
            data = track_point_data(st.vehicle_id, st.flight_key, ctx.now, t_sensor, ctx.pose, world, home,
                                    getattr(frame, "camera", None) or st.camera or self.fallback_camera(),
                                    st.telemetry, link if isinstance(link, dict) else None)
        except (TypeError, ValueError, AttributeError) as exc:  # odd telemetry: no point, never a crash
            log.debug("vehicle %s: no track point (%s)", st.vehicle_id, exc)
            return None
        if data is not None:
            st._last_patrol_t = t_sensor
        return data
