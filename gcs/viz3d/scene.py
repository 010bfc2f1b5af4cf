"""The live 3D view: one viser scene per ground station, fed from the frame pipeline.

Scene tree (names are stable; tests and the dashboard rely on them):

- ``/ground``            grid on the fitted ground plane under the aircraft;
- ``/cloud``             current point cloud, stride-downsampled to at most ``max_points``,
                         coloured by height above the ground plane (turbo) or by RGB;
- ``/pipeline/current``  pipe centre-line segments detected in the current frame;
- ``/pipeline/route``    accumulated pipeline route (union of detected segments, world frame);
- ``/course``            the UAV's flown track (camera positions, decimated);
- ``/uav``               current pose of the depth camera, with ``/uav/camera``, a frustum
                         carrying the latest RGB image (downscaled);
- ``/alerts/<id>``       one marker per open alert, with ``/alerts/<id>/label``.

Frames: every node is in the *world* frame of the frame poses (the depth camera's pose in
the world, as :class:`onboard.sources.Frame` carries it). Without a pose the scene is drawn
in the depth camera frame (camera at the origin). The up direction is taken from the ground
plane normal, so the view is upright whatever the world convention (NED, ENU, sim frame).

Bounded traffic: a frame update is sent at most ``max_rate_hz`` times a second (calls in
between only accumulate the route and course), the cloud is capped at ``max_points`` points
sent as float16 relative to the camera position (so full-scale coordinates keep millimetre
precision), the frustum image at ``image_width`` pixels, and the course/route at fixed
sizes. :attr:`Scene3D.last_update_bytes` reports the payload of the last update.

The class is thread-safe: the frame pipeline may call :meth:`Scene3D.update_frame` from a
worker thread while the alert tracker calls :meth:`Scene3D.update_alerts` from another.
"""

from __future__ import annotations

import contextlib
import logging
import math
import threading
import time
from collections.abc import Callable, Iterable, Sequence
from dataclasses import dataclass, field
from typing import Any

import cv2
import numpy as np

from onboard.camera import CameraModel
from onboard.geometry import Pose, point_segment_distance

__all__ = ["AlertMarker", "Scene3D", "SceneSummary"]

log = logging.getLogger(__name__)

OPEN_STATUSES = frozenset({"new", "acknowledged", "active", "open"})
ALERT_COLOURS: dict[str, tuple[int, int, int]] = {
    "new": (235, 64, 52),
    "active": (235, 64, 52),
    "open": (235, 64, 52),
    "acknowledged": (245, 166, 35),
}
CURRENT_SEGMENT_COLOUR = (255, 215, 0)
ROUTE_COLOUR = (0, 180, 255)
COURSE_COLOUR = (80, 230, 120)
FRUSTUM_COLOUR = (240, 240, 240)


@dataclass(frozen=True)
class AlertMarker:
    """One alert as the 3D view shows it.

    ``position`` is in the scene's world frame (the frame of the frame poses: the local NED
    frame of the ground station's alerts), metres.
    ``last_seen`` is a wall-clock time (``time.time()`` seconds) or None when unknown.
    """

    id: str
    position: tuple[float, float, float]
    cls: str = "unknown"
    status: str = "new"
    score: float = 0.0
    distance_to_pipeline: float | None = None
    last_seen: float | None = None
    active: bool = True

    @classmethod
    def from_mapping(cls, d: dict[str, Any], position_key: str = "position") -> AlertMarker | None:
        """Build from an alert dict (REST/event shape); None when it carries no usable position."""
        pos = d.get(position_key)
        if isinstance(pos, dict):  # the REST/event shape: {"camera": [...], "local_ned": [...], ...}
            pos = pos.get("local_ned") or pos.get("world")
        if pos is None:
            return None
        try:
            p = tuple(float(v) for v in list(pos)[:3])
        except (TypeError, ValueError):
            return None
        if len(p) != 3 or not all(math.isfinite(v) for v in p):
            return None
        dist = d.get("distance_to_pipeline", d.get("distance_to_pipe"))
        return cls(
            id=str(d.get("id")),
            position=p,  # type: ignore[arg-type]
            cls=str(d.get("class", d.get("cls", "unknown"))),
            status=str(d.get("status", "new")),
            score=float(d.get("score", d.get("score_max", 0.0)) or 0.0),
            distance_to_pipeline=None if dist is None else float(dist),
            last_seen=_as_epoch(d.get("last_seen")),
            active=bool(d.get("active", True)),
        )


@dataclass
class SceneSummary:
    """What the scene holds, for tests and the dashboard's status line."""

    nodes: list[str]
    cloud_points: int
    current_segments: int
    route_segments: int
    course_points: int
    alert_ids: list[str]
    updates_sent: int
    frames_seen: int
    last_update_bytes: int
    extra: dict[str, Any] = field(default_factory=dict)


def _as_epoch(v: Any) -> float | None:
    if v is None:
        return None
    if isinstance(v, (int, float)):
        return float(v)
    try:
        from datetime import datetime

        return datetime.fromisoformat(str(v).replace("Z", "+00:00")).timestamp()
    except ValueError:
        return None


def _wxyz(q_xyzw: np.ndarray) -> tuple[float, float, float, float]:
    x, y, z, w = (float(v) for v in q_xyzw)
    return (w, x, y, z)


def _rotation_z_to(n: np.ndarray) -> np.ndarray:
    """Rotation matrix taking +z to the unit vector ``n`` (shortest arc)."""
    n = np.asarray(n, dtype=np.float64)
    n = n / np.linalg.norm(n)
    z = np.array([0.0, 0.0, 1.0])
    v = np.cross(z, n)
    c = float(z @ n)
    if np.linalg.norm(v) < 1e-9:
        return np.eye(3) if c > 0 else np.diag([1.0, -1.0, -1.0])
    vx = np.array([[0, -v[2], v[1]], [v[2], 0, -v[0]], [-v[1], v[0], 0]])
    return np.eye(3) + vx + vx @ vx * (1.0 / (1.0 + c))


def height_colours(h: np.ndarray, top: float, bottom: float = 0.0) -> np.ndarray:
    """Heights above the ground ``(N,)`` metres -> ``(N, 3)`` uint8 RGB (turbo, bottom..top)."""
    span = max(float(top) - float(bottom), 1e-6)
    t = np.clip((np.asarray(h, dtype=np.float32) - np.float32(bottom)) / np.float32(span), 0.0, 1.0)
    lut = cv2.applyColorMap(np.arange(256, dtype=np.uint8).reshape(-1, 1), cv2.COLORMAP_TURBO)[:, 0, ::-1]
    return lut[(t * 255).astype(np.uint8)]


class RouteAccumulator:
    """Union of detected pipe centre-line segments in the world frame, bounded in size.

    Each new segment is sampled every ``step`` metres; samples within ``tol`` of the route
    already held are covered, and only the uncovered stretch (first to last uncovered sample)
    is added. So a pipe seen in hundreds of overlapping frames becomes a handful of segments.
    """

    def __init__(self, max_segments: int = 400) -> None:
        self.max_segments = max_segments
        self._segs = np.zeros((0, 2, 3), dtype=np.float64)

    @property
    def segments(self) -> np.ndarray:
        """``(M, 2, 3)`` float64 world-frame segments."""
        return self._segs

    def clear(self) -> None:
        self._segs = np.zeros((0, 2, 3), dtype=np.float64)

    def set(self, segments: np.ndarray) -> None:
        s = np.asarray(segments, dtype=np.float64).reshape(-1, 2, 3)
        self._segs = s[-self.max_segments :]

    def add(self, a: np.ndarray, b: np.ndarray, tol: float) -> bool:
        """Add segment ``a``-``b`` (world, metres); returns True when the route grew."""
        a = np.asarray(a, dtype=np.float64)
        b = np.asarray(b, dtype=np.float64)
        length = float(np.linalg.norm(b - a))
        if not np.isfinite(length) or length < 1e-9:
            return False
        n = int(min(200, max(2, math.ceil(length / max(tol, 1e-6)) + 1)))
        s = np.linspace(0.0, 1.0, n)
        samples = a[None, :] + s[:, None] * (b - a)[None, :]
        if len(self._segs):
            d = np.min(
                np.stack([point_segment_distance(samples, p, q) for p, q in self._segs[-self.max_segments :]]), axis=0
            )
            uncovered = d > tol
        else:
            uncovered = np.ones(n, dtype=bool)
        if not uncovered.any():
            return False
        idx = np.flatnonzero(uncovered)
        i0, i1 = max(idx[0] - 1, 0), min(idx[-1] + 1, n - 1)
        p0, p1 = samples[i0], samples[i1]
        if not self._extend_collinear(p0, p1, tol):
            self._segs = np.concatenate([self._segs, np.stack([p0, p1])[None]])[-self.max_segments :]
        return True

    def _extend_collinear(self, p0: np.ndarray, p1: np.ndarray, tol: float) -> bool:
        """Grow a held segment that ``p0``-``p1`` continues (touching, within ~3 degrees)."""
        if not len(self._segs):
            return False
        d_new = (p1 - p0) / max(float(np.linalg.norm(p1 - p0)), 1e-12)
        for k in range(len(self._segs) - 1, max(len(self._segs) - 20, 0) - 1, -1):
            a, b = self._segs[k]
            ab = b - a
            lab = float(np.linalg.norm(ab))
            if lab < 1e-12:
                continue
            d = ab / lab
            if abs(float(d @ d_new)) < 0.9986:
                continue
            touch = min(float(np.linalg.norm(p - q)) for p in (p0, p1) for q in (a, b))
            off = point_segment_distance(np.stack([p0, p1]), a + d * -1e6, a + d * 1e6).max()
            if touch > 2 * tol or off > tol:
                continue
            s = [0.0, lab, float((p0 - a) @ d), float((p1 - a) @ d)]
            self._segs[k] = np.stack([a + d * min(s), a + d * max(s)])
            return True
        return False


class CourseTrack:
    """The UAV's track, decimated by distance and halved when it reaches ``max_points``."""

    def __init__(self, max_points: int = 3000) -> None:
        self.max_points = max_points
        self._pts: list[np.ndarray] = []

    @property
    def points(self) -> np.ndarray:
        return np.array(self._pts, dtype=np.float64).reshape(-1, 3)

    def add(self, p: np.ndarray, min_step: float) -> bool:
        p = np.asarray(p, dtype=np.float64).reshape(3)
        if not np.all(np.isfinite(p)):
            return False
        if self._pts and float(np.linalg.norm(p - self._pts[-1])) < min_step:
            return False
        self._pts.append(p)
        if len(self._pts) > self.max_points:
            self._pts = self._pts[::2] if len(self._pts) % 2 else [*self._pts[:-1:2], self._pts[-1]]
        return True

    def clear(self) -> None:
        self._pts = []


class Scene3D:
    """Drives one :class:`viser.ViserServer` scene from frames and alerts (see module doc).

    ``max_rate_hz`` caps frame updates (default 10 Hz, never below 5 Hz so the view stays
    live); ``max_points`` caps the cloud; ``image_width`` the frustum image; alerts not in
    an open status, or not seen for ``alert_ttl_s`` seconds, are removed.
    """

    def __init__(
        self,
        server: Any,
        *,
        max_rate_hz: float = 10.0,
        max_points: int = 8000,
        image_width: int = 192,
        colour_by: str = "height",
        alert_ttl_s: float = 900.0,
        route_max_segments: int = 400,
        course_max_points: int = 3000,
        clock: Callable[[], float] = time.monotonic,
        gui: bool = True,
    ) -> None:
        if max_rate_hz < 5.0:
            raise ValueError(f"max_rate_hz must be >= 5 (got {max_rate_hz}): the 3D view must update at 5 Hz or more")
        if colour_by not in ("height", "rgb"):
            raise ValueError(f"colour_by must be 'height' or 'rgb', got {colour_by!r}")
        self.server = server
        self.max_rate_hz = float(max_rate_hz)
        self.max_points = int(max_points)
        self.image_width = int(image_width)
        self.colour_by = colour_by
        self.alert_ttl_s = float(alert_ttl_s)
        self._clock = clock
        self._lock = threading.RLock()
        self._nodes: dict[str, Any] = {}
        self._route = RouteAccumulator(route_max_segments)
        self._route_external = False
        self._route_dirty = False
        self._course = CourseTrack(course_max_points)
        self._course_dirty = False
        self._last_course_send = -math.inf
        self._last_send = -math.inf
        self._alerts: dict[str, AlertMarker] = {}
        self._up_set = False
        self._scale = 1.0  # typical camera height above ground, metres (sizes of markers)
        self._last_cam_world: np.ndarray | None = None
        self._last_up = np.array([0.0, 0.0, 1.0])
        self._follow = True
        self._placed: set[int] = set()
        self.updates_sent = 0
        self.frames_seen = 0
        self.last_update_bytes = 0
        self._counts = {"cloud": 0, "current": 0}
        self._setup_scene()
        if gui:
            self._setup_gui()
        with contextlib.suppress(AttributeError):  # a stand-in server without client callbacks
            server.on_client_connect(self._on_client_connect)

    # ------------------------------------------------------------------ setup
    def _setup_scene(self) -> None:
        sc = self.server.scene
        with contextlib.suppress(AttributeError):
            sc.world_axes.visible = False
        self._nodes["/ground"] = sc.add_grid(
            "/ground",
            width=4.0,
            height=4.0,
            cell_size=0.1,
            section_size=0.5,
            cell_color=(52, 60, 72),
            section_color=(86, 98, 116),
            plane_color=(22, 27, 34),
            plane_opacity=0.5,
            visible=False,
        )
        self._nodes["/uav"] = sc.add_frame("/uav", axes_length=0.1, axes_radius=0.004, visible=False)

    def _setup_gui(self) -> None:
        gui = self.server.gui
        try:
            gui.configure_theme(dark_mode=True, show_logo=False, show_share_button=False, brand_color=(14, 165, 233))
        except TypeError:
            gui.configure_theme(dark_mode=True)
        with contextlib.suppress(AttributeError):  # start with the controls folded away
            gui.main_panel.minimize()
        colour = gui.add_dropdown("Colour cloud by", ("height", "rgb"), initial_value=self.colour_by)
        follow = gui.add_checkbox("Follow UAV", initial_value=True)
        show_cloud = gui.add_checkbox("Show point cloud", initial_value=True)

        @colour.on_update
        def _(_: Any) -> None:
            self.colour_by = str(colour.value)

        @follow.on_update
        def _(_: Any) -> None:
            self._follow = bool(follow.value)

        @show_cloud.on_update
        def _(_: Any) -> None:
            with self._lock:
                node = self._nodes.get("/cloud")
                if node is not None:
                    node.visible = bool(show_cloud.value)

        self._show_cloud = show_cloud

    def _on_client_connect(self, client: Any) -> None:
        with self._lock:
            if self._last_cam_world is not None:
                self._place_client(client)

    def _place_client(self, client: Any) -> None:
        """Standard view of a viewer: above and to the side of the aircraft, looking at the ground under it."""
        assert self._last_cam_world is not None
        up, scale = self._last_up, max(self._scale, 1e-3)
        ground = self._last_cam_world - up * scale
        try:
            with client.atomic():
                client.camera.up_direction = tuple(float(v) for v in up)
                client.camera.position = tuple(ground + up * scale * 1.4 + self._side_vector(up) * scale * 1.1)
                client.camera.look_at = tuple(ground)
            self._placed.add(client.client_id)
        except Exception:  # noqa: BLE001 - a client that left in between
            log.debug("could not position a 3D client's camera", exc_info=True)

    @staticmethod
    def _side_vector(up: np.ndarray) -> np.ndarray:
        ref = np.array([1.0, 0.0, 0.0]) if abs(up[0]) < 0.9 else np.array([0.0, 1.0, 0.0])
        s = np.cross(up, ref)
        return s / np.linalg.norm(s)

    # ------------------------------------------------------------- frame path
    def update_frame(
        self,
        *,
        camera: CameraModel,
        depth: np.ndarray | None = None,
        rgb: np.ndarray | None = None,
        pose: Pose | None = None,
        plane: Sequence[float] | np.ndarray | None = None,
        segments: Iterable[Any] = (),
        route: np.ndarray | None = None,
        pipe_diameter: float = 0.012,
        force: bool = False,
    ) -> bool:
        """Show one frame; returns True when the scene was updated, False when throttled.

        ``depth`` is the raw uint16 image (``camera.depth.depth_scale`` units per metre);
        ``rgb`` BGR uint8; ``pose`` the depth camera in the world; ``plane`` ``[A, B, C, D]``
        and ``segments`` (objects with ``endpoints`` (2, 3), dicts with ``"endpoints"``, or
        (2, 3) arrays) in the depth camera frame, metres. ``route`` (M, 2, 3), world frame,
        replaces the internally accumulated route when the aircraft reports its own.
        Route and course accumulate on every call; the heavy nodes only at ``max_rate_hz``.
        """
        seg_cam = _segments_array(segments)
        world = pose if pose is not None else Pose()
        plane_arr = None if plane is None else np.asarray(plane, dtype=np.float64).reshape(4)
        if plane_arr is not None and not np.all(np.isfinite(plane_arr)):
            plane_arr = None
        with self._lock:
            self._accumulate(seg_cam, world, pose, plane_arr, route, pipe_diameter)
            now = self._clock()
            if not force and now - self._last_send < 1.0 / self.max_rate_hz:
                return False
            self._last_send = now
            with self._atomic():
                nbytes = self._send_ground(world, plane_arr)  # first: sets the up direction
                nbytes += self._send_pose(camera, world, rgb, pose is not None)
                nbytes += self._send_cloud(camera, depth, rgb, world, plane_arr)
                nbytes += self._send_current_segments(seg_cam, world)
                if self._route_dirty:
                    nbytes += self._send_route()
                if self._course_dirty and now - self._last_course_send >= 0.5:
                    sent = self._send_course()
                    if sent:
                        nbytes += sent
                        self._last_course_send = now
            self.last_update_bytes = nbytes
            self.updates_sent += 1
            return True

    def _accumulate(self, seg_cam: np.ndarray, world: Pose, pose: Pose | None, plane_arr: np.ndarray | None,
                    route: np.ndarray | None, pipe_diameter: float) -> None:
        """Every frame, throttled or not: the scene scale (m, from the plane's distance), route and course."""
        self.frames_seen += 1
        if plane_arr is not None and plane_arr[3] > 0:
            self._scale = 0.8 * self._scale + 0.2 * float(plane_arr[3]) if self.frames_seen > 1 else float(plane_arr[3])
        tol = max(2.0 * pipe_diameter, 0.01 * self._scale)
        if route is not None:
            self._route.set(route)
            self._route_external = True
            self._route_dirty = True
        elif not self._route_external and len(seg_cam):
            seg_world = world.apply(seg_cam.reshape(-1, 3)).reshape(-1, 2, 3)
            for a, b in seg_world:
                self._route_dirty |= self._route.add(a, b, tol)
        if pose is not None:
            self._course_dirty |= self._course.add(pose.t, min_step=0.005 * self._scale)

    def _atomic(self) -> Any:
        atomic = getattr(self.server, "atomic", None)
        if atomic is None:
            from contextlib import nullcontext

            return nullcontext()
        return atomic()

    def _send_pose(self, camera: CameraModel, world: Pose, rgb: np.ndarray | None, posed: bool) -> int:
        sc = self.server.scene
        uav = self._nodes["/uav"]
        uav.position = tuple(float(v) for v in world.t)
        uav.wxyz = _wxyz(world.q)
        uav.visible = True
        scale = max(self._scale, 0.05)
        uav.axes_length = 0.12 * scale
        uav.axes_radius = 0.005 * scale
        self._last_cam_world = world.t.copy()
        intr = camera.rgb
        fov = 2.0 * math.atan2(intr.height / 2.0, intr.fy)
        image = None
        nbytes = 0
        if rgb is not None and rgb.ndim == 3 and rgb.shape[0] > 0:
            h, w = rgb.shape[:2]
            tw = min(self.image_width, w)
            th = max(1, int(round(h * tw / w)))
            image = cv2.resize(rgb, (tw, th), interpolation=cv2.INTER_AREA)[:, :, ::-1].copy()
            nbytes += tw * th // 8  # JPEG at quality 70 is about 1 bit/pixel at this size
        self._nodes["/uav/camera"] = sc.add_camera_frustum(
            "/uav/camera",
            fov=fov,
            aspect=intr.width / intr.height,
            scale=0.14 * scale,
            thickness=0.004 * scale,
            color=FRUSTUM_COLOUR,
            image=image,
            format="jpeg",
            jpeg_quality=70,
        )
        if posed:
            self._retarget_clients(world.t)
        return nbytes + 200

    def _retarget_clients(self, cam: np.ndarray) -> None:
        """Place new viewers; with "Follow UAV", move each viewer's look-at under the aircraft (orbit kept)."""
        up = self._last_up
        target = cam - up * self._scale
        try:
            clients = self.server.get_clients()
        except AttributeError:
            return
        for cid, client in clients.items():
            if cid not in self._placed:
                self._place_client(client)
                continue
            if not self._follow:
                continue
            try:
                old_target = np.asarray(client.camera.look_at, dtype=np.float64)
                old_pos = np.asarray(client.camera.position, dtype=np.float64)
                delta = target - old_target
                if float(np.linalg.norm(delta)) < 0.02 * self._scale:
                    continue
                with client.atomic():
                    client.camera.position = tuple(old_pos + delta)
                    client.camera.look_at = tuple(target)
            except Exception:  # noqa: BLE001 - clients come and go
                log.debug("could not retarget a 3D client", exc_info=True)

    def _send_cloud(
        self,
        camera: CameraModel,
        depth: np.ndarray | None,
        rgb: np.ndarray | None,
        world: Pose,
        plane: np.ndarray | None,
    ) -> int:
        if depth is None:
            return 0
        d = camera.depth
        if depth.shape != (d.height, d.width):
            log.warning("3D view: depth image is %s, camera says %dx%d; cloud skipped", depth.shape, d.width, d.height)
            return 0
        stride = max(1, math.ceil(math.sqrt(d.width * d.height / max(self.max_points, 1))))
        raw = depth[::stride, ::stride]
        z = raw.astype(np.float32) * np.float32(1.0 / d.depth_scale)
        valid = (z >= d.min_depth) & (z <= d.max_depth) & (raw > 0)
        rays = camera.pixel_rays[::stride, ::stride]
        pts_cam = (rays * z[..., None])[valid]
        if len(pts_cam) > self.max_points:
            pts_cam = pts_cam[:: math.ceil(len(pts_cam) / self.max_points)]
        if self.colour_by == "rgb" and rgb is not None:
            uv = camera.project_to_rgb(pts_cam)
            u = np.nan_to_num(uv[:, 0], nan=-1).round().astype(np.int64)
            v = np.nan_to_num(uv[:, 1], nan=-1).round().astype(np.int64)
            ok = (u >= 0) & (u < rgb.shape[1]) & (v >= 0) & (v < rgb.shape[0])
            colours = np.full((len(pts_cam), 3), 128, dtype=np.uint8)
            colours[ok] = rgb[v[ok], u[ok], ::-1]
        elif plane is not None:
            h = pts_cam.astype(np.float64) @ plane[:3] + plane[3]
            # Ground lands in the blue-cyan part of turbo, a rig pipe (5 cm at 1 m) in green-yellow,
            # vehicles and people in orange-red.
            colours = height_colours(h, top=0.12 * max(self._scale, 1e-3), bottom=-0.05 * max(self._scale, 1e-3))
        else:
            zc = pts_cam[:, 2]
            span = float(np.ptp(zc)) if len(zc) else 1.0
            colours = height_colours(float(zc.max(initial=0.0)) - zc, top=max(span, 1e-3))
        # Relative to the camera position: float16 keeps ~1e-3 relative precision.
        pts_rel = (pts_cam.astype(np.float64) @ world.R.T).astype(np.float32)
        footprint = self._scale * stride / d.fx
        visible = bool(getattr(getattr(self, "_show_cloud", None), "value", True))
        self._nodes["/cloud"] = self.server.scene.add_point_cloud(
            "/cloud",
            points=pts_rel,
            colors=colours,
            point_size=float(max(footprint * 1.3, 1e-4)),
            point_shape="square",
            precision="float16",
            point_shading="flat",
            position=tuple(float(v) for v in world.t),
            visible=visible,
        )
        self._counts["cloud"] = len(pts_rel)
        return len(pts_rel) * (6 + 3) + 100

    def _send_ground(self, world: Pose, plane: np.ndarray | None) -> int:
        grid = self._nodes["/ground"]
        if plane is None:
            return 0
        n_cam = plane[:3] / np.linalg.norm(plane[:3])
        n_world = world.R @ n_cam
        foot = world.apply((-plane[3] * n_cam)[None])[0]
        self._last_up = n_world
        if not self._up_set:
            self.server.scene.set_up_direction(tuple(float(v) for v in n_world))
            self._up_set = True
        size = 3.0 * max(self._scale, 0.05)
        cell = 10 ** math.floor(math.log10(size / 10.0))
        grid.position = tuple(float(v) for v in foot)
        grid.wxyz = _wxyz(Pose.from_matrix(_rotation_z_to(n_world), np.zeros(3)).q)
        grid.width = size
        grid.height = size
        grid.cell_size = cell
        grid.section_size = cell * 5
        grid.visible = True
        return 150

    def _send_current_segments(self, seg_cam: np.ndarray, world: Pose) -> int:
        name = "/pipeline/current"
        self._counts["current"] = len(seg_cam)
        if not len(seg_cam):
            node = self._nodes.pop(name, None)
            if node is not None:
                node.remove()
            return 0
        segw = world.apply(seg_cam.reshape(-1, 3)).reshape(-1, 2, 3).astype(np.float32)
        self._nodes[name] = self.server.scene.add_line_segments(
            name, segw, CURRENT_SEGMENT_COLOUR, thickness=max(0.012 * self._scale, 0.004)
        )
        return segw.nbytes + 50

    def _send_route(self) -> int:
        segs = self._route.segments.astype(np.float32)
        self._route_dirty = False
        if not len(segs):
            return 0
        self._nodes["/pipeline/route"] = self.server.scene.add_line_segments(
            "/pipeline/route", segs, ROUTE_COLOUR, thickness=max(0.008 * self._scale, 0.003)
        )
        return segs.nbytes + 50

    def _send_course(self) -> int:
        pts = self._course.points
        if len(pts) < 2:
            return 0
        self._course_dirty = False
        segs = np.stack([pts[:-1], pts[1:]], axis=1).astype(np.float32)
        self._nodes["/course"] = self.server.scene.add_line_segments(
            "/course", segs, COURSE_COLOUR, thickness=max(0.006 * self._scale, 0.002)
        )
        return segs.nbytes + 50

    def reset(self) -> None:
        """Forget route, course and alerts (a new flight)."""
        with self._lock:
            self._route.clear()
            self._route_external = False
            self._course.clear()
            for name in [n for n in self._nodes if n in ("/pipeline/route", "/course", "/pipeline/current", "/cloud")]:
                self._nodes.pop(name).remove()
            self._drop_alert_nodes(set(self._alerts))
            self._alerts.clear()

    # ------------------------------------------------------------------ alerts
    def update_alerts(self, alerts: Iterable[AlertMarker | dict[str, Any]], now: float | None = None) -> None:
        """Show exactly the open, recently seen alerts among ``alerts`` (the full current set).

        Markers of alerts not in ``alerts``, not in an open status (dismissed, resolved) or
        last seen more than ``alert_ttl_s`` ago are removed.
        """
        markers = [m for m in (_as_marker(a) for a in alerts) if m is not None]
        now = time.time() if now is None else now
        keep = {m.id: m for m in markers if self._is_live(m, now)}
        with self._lock:
            self._drop_alert_nodes(set(self._alerts) - set(keep))
            with self._atomic():
                for m in keep.values():
                    if self._alerts.get(m.id) != m:
                        self._draw_alert(m)
            self._alerts = keep

    def upsert_alert(self, alert: AlertMarker | dict[str, Any], now: float | None = None) -> None:
        """Add or update one alert (an event from the tracker); removes it when it is closed."""
        m = _as_marker(alert)
        if m is None:
            return
        now = time.time() if now is None else now
        with self._lock:
            if not self._is_live(m, now):
                self.remove_alert(m.id)
                return
            if self._alerts.get(m.id) != m:
                self._draw_alert(m)
            self._alerts[m.id] = m

    def remove_alert(self, alert_id: str | int) -> None:
        with self._lock:
            aid = str(alert_id)
            self._drop_alert_nodes({aid})
            self._alerts.pop(aid, None)

    def prune_alerts(self, now: float | None = None) -> list[str]:
        """Remove markers whose alert was last seen more than ``alert_ttl_s`` ago; returns their ids."""
        now = time.time() if now is None else now
        with self._lock:
            stale = [aid for aid, m in self._alerts.items() if not self._is_live(m, now)]
            for aid in stale:
                self.remove_alert(aid)
            return stale

    def _is_live(self, m: AlertMarker, now: float) -> bool:
        if m.status.lower() not in OPEN_STATUSES:
            return False
        return m.last_seen is None or now - m.last_seen <= self.alert_ttl_s

    def _draw_alert(self, m: AlertMarker) -> None:
        sc = self.server.scene
        base = f"/alerts/{_safe(m.id)}"
        colour = ALERT_COLOURS.get(m.status.lower(), (235, 64, 52))
        if not m.active:  # ended (out of view) but not yet handled: dimmer
            colour = tuple(int(c * 0.55) for c in colour)
        r = max(0.03 * self._scale, 0.005)
        self._nodes[base] = sc.add_icosphere(base, radius=r, color=colour, subdivisions=2, position=m.position)
        dist = "" if m.distance_to_pipeline is None else f" {m.distance_to_pipeline:.2f} m"
        text = f"#{m.id} {m.cls}{dist}"
        self._nodes[base + "/label"] = sc.add_label(
            base + "/label", text, position=tuple(float(v) for v in self._last_up * r * 1.6), anchor="bottom-center",
            font_screen_scale=0.8,
        )

    def _drop_alert_nodes(self, ids: set[str]) -> None:
        for aid in ids:
            base = f"/alerts/{_safe(aid)}"
            self._nodes.pop(base + "/label", None)
            node = self._nodes.pop(base, None)
            if node is not None:
                node.remove()

    # --------------------------------------------------------------- inspect
    def node_names(self) -> list[str]:
        """Names of the scene nodes this view currently holds, sorted."""
        with self._lock:
            return sorted(self._nodes)

    def summary(self) -> SceneSummary:
        with self._lock:
            return SceneSummary(
                nodes=sorted(self._nodes),
                cloud_points=self._counts["cloud"] if "/cloud" in self._nodes else 0,
                current_segments=self._counts["current"],
                route_segments=len(self._route.segments),
                course_points=len(self._course.points),
                alert_ids=sorted(self._alerts),
                updates_sent=self.updates_sent,
                frames_seen=self.frames_seen,
                last_update_bytes=self.last_update_bytes,
                extra={"scale_m": round(self._scale, 4), "colour_by": self.colour_by},
            )

    @property
    def route_segments(self) -> np.ndarray:
        with self._lock:
            return self._route.segments.copy()

    @property
    def course_points(self) -> np.ndarray:
        with self._lock:
            return self._course.points


def _safe(aid: str) -> str:
    return "".join(c if c.isalnum() or c in "-_" else "_" for c in str(aid))


def _as_marker(a: AlertMarker | dict[str, Any]) -> AlertMarker | None:
    if isinstance(a, AlertMarker):
        return a
    if isinstance(a, dict):
        return AlertMarker.from_mapping(a)
    return None


def _segments_array(segments: Iterable[Any]) -> np.ndarray:
    """Segments as objects with ``endpoints``, dicts or (2, 3) arrays -> ``(K, 2, 3)`` float64."""
    out = []
    for s in segments or ():
        ep = getattr(s, "endpoints", None)
        if ep is None and isinstance(s, dict):
            ep = s.get("endpoints")
        if ep is None:
            ep = s
        try:
            arr = np.asarray(ep, dtype=np.float64).reshape(2, 3)
        except (TypeError, ValueError):
            continue
        if np.all(np.isfinite(arr)):
            out.append(arr)
    return np.array(out, dtype=np.float64).reshape(-1, 2, 3)
