"""The 3D view follows the ground station's event bus: frame events (with the in-process
payload of the received frame) and alert lifecycle events, one vehicle at a time."""

from __future__ import annotations

import math
import time

import numpy as np
import pytest
from test_viz3d_scene import CAM, make_frame

from gcs.events import EventBus
from gcs.ingest.types import ReceivedFrame
from gcs.viz3d import start_viz3d
from gcs.viz3d.bridge import Viz3DBridge, frame_inputs
from onboard.perception.types import PipelineDetection, PipeSegment


def received(i: int, vehicle: str = "uav1", with_pose_in_payload: bool = True):
    depth, rgb, pose, plane, segs = make_frame(i)
    det = PipelineDetection(frame=i, pipeline=True, plane=np.asarray(plane),
                            segments=[PipeSegment(np.asarray(s["endpoints"]), 0.05, 0.9) for s in segs])
    rf = ReceivedFrame(vehicle_id=vehicle, frame=i, t_sensor=time.time(), t_sent=time.time(), t_received=time.time(),
                       metadata={"pose": pose.to_list()}, detection=det, depth=depth, rgb=rgb, camera=CAM,
                       mission=None, complete=True)
    data = {"vehicle_id": vehicle, "flight_id": 1, "frame": i}
    payload = {"frame": rf, "interference": None, "pose": pose if with_pose_in_payload else None}
    return data, payload, pose


def wait_for(pred, timeout: float = 10.0) -> None:
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        if pred():
            return
        time.sleep(0.05)
    raise AssertionError("timed out")


def test_frame_inputs_from_the_station_payload() -> None:
    data, payload, pose = received(3, with_pose_in_payload=False)  # pose from the link metadata
    fi = frame_inputs(data, payload)
    assert fi is not None
    assert fi.vehicle_id == "uav1" and fi.flight_id == 1
    assert fi.depth is payload["frame"].depth and fi.rgb is payload["frame"].rgb
    assert np.allclose(fi.pose.t, pose.t, atol=1e-6)
    assert len(fi.segments) == 1 and fi.plane is not None
    assert frame_inputs(data, None) is None
    assert frame_inputs(data, {"frame": None}) is None


@pytest.fixture()
def bus_scene():
    bus = EventBus()
    scene = start_viz3d("127.0.0.1", 18471, gui=False)
    bridge = Viz3DBridge(bus, scene, switch_after_s=0.5)
    bridge.start()
    yield bus, scene, bridge
    bridge.stop()
    scene.server.stop()


def test_bridge_draws_frames_and_alerts(bus_scene) -> None:
    bus, scene, bridge = bus_scene
    for i in range(12):
        data, payload, _ = received(i)
        bus.publish("frame", data, payload=payload, replay=False)
        time.sleep(0.03)
    wait_for(lambda: scene.summary().course_points >= 10)
    nodes = scene.node_names()
    for name in ("/cloud", "/ground", "/pipeline/current", "/pipeline/route", "/uav", "/uav/camera"):
        assert name in nodes
    assert bridge.vehicle == "uav1"
    alert = {"id": 5, "vehicle_id": "uav1", "flight_id": 1, "class": "excavator", "status": "new", "active": True,
             "score_max": 0.9, "position": {"camera": [0, 0, 1], "local_ned": [0.2, 0.1, 0.0]}}
    bus.publish("alert.new", alert)
    wait_for(lambda: "/alerts/5" in scene.node_names())
    bus.publish("alert.status", {"alert": {**alert, "status": "dismissed"}, "change": {"from": "new", "to": "dismissed"}})
    wait_for(lambda: "/alerts/5" not in scene.node_names())
    # another vehicle's alerts and frames are ignored while uav1 is live
    bus.publish("alert.new", {**alert, "id": 6, "vehicle_id": "uav2"})
    data, payload, _ = received(0, vehicle="uav2")
    bus.publish("frame", data, payload=payload, replay=False)
    time.sleep(0.3)
    assert "/alerts/6" not in scene.node_names()
    assert bridge.vehicle == "uav1"
    # a frame event that cannot be drawn does not stop the bridge
    bus.publish("frame", {"vehicle_id": "uav1"}, payload={"frame": object()}, replay=False)
    bus.publish("alert.new", {**alert, "id": 7})
    wait_for(lambda: "/alerts/7" in scene.node_names())
    assert math.isfinite(scene.summary().last_update_bytes)
