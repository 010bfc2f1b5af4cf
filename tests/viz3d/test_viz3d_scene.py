"""The 3D view's scene: nodes, throttling, bounded updates, route/course accumulation, alerts.

A real viser server on loopback (no browser); frames come from an analytic scene: flat
ground in a z-up world, a pipe 5 cm above it along the x axis, the camera 1 m up looking down
and flying along the pipe.
"""

from __future__ import annotations

import numpy as np
import pytest

from gcs.viz3d import AlertMarker, Scene3D, start_viz3d  # noqa: E402
from gcs.viz3d.scene import RouteAccumulator  # noqa: E402
from onboard.camera import CameraModel, DepthIntrinsics, Extrinsics, Intrinsics
from onboard.geometry import Pose

CAM = CameraModel(
    depth=DepthIntrinsics(320, 240, 285.0, 285.0, 159.5, 119.5, 1000.0, 0.3, 4.0),
    rgb=Intrinsics(320, 240, 262.5, 262.5, 159.5, 119.5),
    depth_to_rgb=Extrinsics(np.eye(3), [0.025, 0.0, 0.0]),
)
DOWN = np.array([[0.0, -1.0, 0.0], [-1.0, 0.0, 0.0], [0.0, 0.0, -1.0]])  # optical axis -z, image top = +x


def make_frame(i: int, speed: float = 0.02, altitude: float = 1.0):
    """Depth (uint16 mm), BGR, pose, plane and the visible pipe segment of frame ``i``."""
    pose = Pose.from_matrix(DOWN, [speed * i, -0.15, altitude])
    d = CAM.depth
    u, v = np.meshgrid(np.arange(d.width), np.arange(d.height))
    rays = np.stack([(u - d.cx) / d.fx, (v - d.cy) / d.fy, np.ones(u.shape)], -1) @ pose.R.T
    t = pose.t[2] / -rays[..., 2]
    y = pose.t[1] + t * rays[..., 1]
    on_pipe = np.abs(y) < 0.006
    t = np.where(on_pipe, (pose.t[2] - 0.05) / -rays[..., 2], t)
    depth = np.round(t * 1000).astype(np.uint16)
    rgb = np.full((d.height, d.width, 3), (60, 120, 80), np.uint8)
    rgb[on_pipe] = (200, 200, 200)
    inv = pose.inverse()
    plane = np.r_[inv.R @ np.array([0.0, 0.0, 1.0]), altitude]  # z = 0 in the camera frame, D > 0
    half = 0.45
    ends = inv.apply(np.array([[pose.t[0] - half, 0.0, 0.05], [pose.t[0] + half, 0.0, 0.05]]))
    return depth, rgb, pose, plane, [{"endpoints": ends.tolist(), "height": 0.05, "score": 0.9}]


class FakeClock:
    def __init__(self) -> None:
        self.t = 0.0

    def __call__(self) -> float:
        return self.t


@pytest.fixture()
def scene():
    sc = start_viz3d("127.0.0.1", 18461, max_points=5000, gui=True)
    yield sc
    sc.server.stop()


def test_scene_nodes_after_a_flight(scene: Scene3D) -> None:
    for i in range(40):
        depth, rgb, pose, plane, segs = make_frame(i)
        assert scene.update_frame(camera=CAM, depth=depth, rgb=rgb, pose=pose, plane=plane, segments=segs, force=True)
    s = scene.summary()
    for name in ("/cloud", "/ground", "/pipeline/current", "/pipeline/route", "/course", "/uav", "/uav/camera"):
        assert name in s.nodes, name
    assert 1000 < s.cloud_points <= 5000
    assert s.course_points == 40
    # The pipe seen in 40 overlapping frames is one straight route, covering the flown stretch.
    route = scene.route_segments
    assert 1 <= len(route) <= 3
    xs = route[..., 0]
    assert xs.min() == pytest.approx(-0.45, abs=0.03) and xs.max() == pytest.approx(0.02 * 39 + 0.45, abs=0.03)
    assert np.allclose(route[..., 1], 0.0, atol=0.01) and np.allclose(route[..., 2], 0.05, atol=0.01)
    # Up direction = ground normal in the world (z up here).
    assert np.allclose(scene._last_up, [0, 0, 1], atol=1e-6)
    # Payload of one update is bounded (float16 cloud + small JPEG + lines).
    assert s.last_update_bytes < 80_000


def test_cloud_in_world_frame_lies_on_the_ground(scene: Scene3D) -> None:
    depth, rgb, pose, plane, segs = make_frame(5)
    scene.update_frame(camera=CAM, depth=depth, rgb=rgb, pose=pose, plane=plane, segments=segs, force=True)
    node = scene._nodes["/cloud"]
    pts = np.asarray(node.points, dtype=np.float64) + np.asarray(node.position)
    z = pts[:, 2]
    ground = z < 0.02
    assert ground.mean() > 0.9
    assert np.abs(z[ground]).max() < 0.01  # float16 relative coordinates keep ~mm precision
    assert np.any((z > 0.04) & (z < 0.06))  # the pipe


def test_rgb_colouring(scene: Scene3D) -> None:
    scene.colour_by = "rgb"
    depth, rgb, pose, plane, segs = make_frame(3)
    scene.update_frame(camera=CAM, depth=depth, rgb=rgb, pose=pose, plane=plane, segments=segs, force=True)
    colours = np.asarray(scene._nodes["/cloud"].colors)
    # BGR (60, 120, 80) ground -> RGB (80, 120, 60)
    assert (np.all(colours == [80, 120, 60], axis=1)).mean() > 0.8


def test_updates_are_throttled_but_route_and_course_accumulate() -> None:
    clock = FakeClock()
    sc = start_viz3d("127.0.0.1", 18462, max_rate_hz=10.0, clock=clock, gui=False)
    try:
        sent = 0
        for i in range(100):  # 100 frames at 100 Hz = 1 s
            clock.t = i * 0.01
            depth, rgb, pose, plane, segs = make_frame(i, speed=0.006)
            sent += sc.update_frame(camera=CAM, depth=depth, rgb=rgb, pose=pose, plane=plane, segments=segs)
        assert 9 <= sent <= 11
        assert sc.summary().frames_seen == 100
        assert sc.summary().course_points >= 90  # every pose (6 mm apart), decimated only below 5 mm
        with pytest.raises(ValueError, match="5 Hz"):
            Scene3D(sc.server, max_rate_hz=2.0)
    finally:
        sc.server.stop()


def test_serialised_scene_stays_bounded(scene: Scene3D) -> None:
    frames = [make_frame(i) for i in range(0, 200, 5)]
    for depth, rgb, pose, plane, segs in frames[:20]:
        scene.update_frame(camera=CAM, depth=depth, rgb=rgb, pose=pose, plane=plane, segments=segs, force=True)
    size_a = len(scene.server.get_scene_serializer().serialize())
    for depth, rgb, pose, plane, segs in frames[20:]:
        scene.update_frame(camera=CAM, depth=depth, rgb=rgb, pose=pose, plane=plane, segments=segs, force=True)
    size_b = len(scene.server.get_scene_serializer().serialize())
    # Replaced nodes do not pile up: what a late-joining browser receives does not grow with the
    # number of updates, only with the (bounded) course and route.
    assert size_b < 1.3 * size_a + 10_000
    assert size_b < 300_000


def test_alert_markers_added_updated_and_removed(scene: Scene3D) -> None:
    now = 1_000_000.0
    alerts = [
        {"id": 1, "class": "excavator", "status": "new", "score_max": 0.9, "last_seen": now,
         "position": {"camera": [0, 0, 1], "local_ned": [0.3, 0.2, -0.03]}, "distance_to_pipeline": 0.05},
        {"id": 2, "class": "car", "status": "acknowledged", "score_max": 0.7, "last_seen": now,
         "position": {"camera": [0, 0, 1], "local_ned": [0.6, -0.2, -0.02]}},
        {"id": 3, "class": "person", "status": "new", "position": {"camera": [0, 0, 1], "local_ned": None}},
    ]
    scene.update_alerts(alerts, now=now)
    assert scene.summary().alert_ids == ["1", "2"]  # no position -> no marker
    assert {"/alerts/1", "/alerts/1/label", "/alerts/2", "/alerts/2/label"} <= set(scene.node_names())
    assert np.allclose(scene._nodes["/alerts/1"].position, [0.3, 0.2, -0.03])
    assert "excavator" in scene._nodes["/alerts/1/label"].text
    # 1 resolved, 2 gone from the set -> both removed
    scene.update_alerts([{**alerts[0], "status": "resolved"}], now=now)
    assert scene.summary().alert_ids == []
    assert not [n for n in scene.node_names() if n.startswith("/alerts")]
    # event-style upsert, then stale (not seen for longer than the TTL) -> pruned
    scene.upsert_alert(AlertMarker(id="7", position=(1.0, 0.0, 0.0), cls="truck", last_seen=now), now=now)
    assert "/alerts/7" in scene.node_names()
    assert scene.prune_alerts(now=now + scene.alert_ttl_s + 1) == ["7"]
    assert "/alerts/7" not in scene.node_names()


def test_route_accumulator_merges_collinear_overlaps() -> None:
    r = RouteAccumulator()
    for k in range(50):
        x0 = 0.02 * k
        assert r.add(np.array([x0, 0, 0]), np.array([x0 + 0.5, 0, 0]), tol=0.01)
    assert len(r.segments) == 1
    assert r.segments[0, 0, 0] == pytest.approx(0.0, abs=1e-9)
    assert r.segments[0, 1, 0] == pytest.approx(1.48, abs=1e-6)
    # the same stretch again adds nothing; a bend adds one segment
    assert not r.add(np.array([0.2, 0, 0]), np.array([0.6, 0, 0]), tol=0.01)
    assert r.add(np.array([1.48, 0, 0]), np.array([1.8, 0.3, 0]), tol=0.01)
    assert len(r.segments) == 2
