"""Interference detection on analytic frames: foreground, pipe removal, ROW by segment, sizes."""

from __future__ import annotations

import numpy as np
import pytest
from gcs_synthetic import Box, SyntheticWorld

from gcs.classify.fusion import ObjectCandidate, SizeClassifier
from gcs.detect.detector import InterferenceDetector
from gcs.detect.ground import DepthNoise, local_ground, mission_scale
from gcs.detect.row import RouteMemory, horizontal_segment_distance
from onboard.mission import Mission
from onboard.perception.types import PipelineDetection, PipeSegment

CAR = dict(length=0.09, width=0.036, height=0.029)  # 1:50 car (4.5 x 1.8 x 1.45 m)


def _detector(world: SyntheticWorld) -> InterferenceDetector:
    return InterferenceDetector(world.camera, world.mission, SizeClassifier())


def test_car_in_row_is_an_intruder_with_size_class_and_distance() -> None:
    w = SyntheticWorld(boxes=[Box(0.0, 0.08, **CAR)])
    depth, rgb, det, pose = w.render(0.0)
    res = _detector(w).detect(depth, rgb, det, pose=pose, t=0.0, frame=0)
    assert len(res.intruders) == 1, res.to_json()
    obj = res.intruders[0]
    assert obj.class_name == "car"
    # footprint edge is 0.08 - 0.018 = 0.062 m from the centre line (horizontal distance)
    assert obj.distance_to_pipeline == pytest.approx(0.062, abs=0.006)
    length, width, height = obj.size
    assert max(length, width) == pytest.approx(0.09, rel=0.12)
    assert min(length, width) == pytest.approx(0.036, rel=0.2)
    assert height == pytest.approx(0.029, abs=0.004)
    # world position of the footprint centre (local NED, ground at 0)
    assert obj.local_ned is not None
    assert obj.local_ned[0] == pytest.approx(0.0, abs=0.01)
    assert obj.local_ned[1] == pytest.approx(0.08, abs=0.01)
    # the pipe itself is not an object
    assert not res.outside_row and not res.undecided


def test_outside_row_and_no_pipe_means_no_decision() -> None:
    w = SyntheticWorld(boxes=[Box(0.0, 0.25, **CAR)])
    depth, rgb, det, pose = w.render(0.0)
    res = _detector(w).detect(depth, rgb, det, pose=pose)
    assert not res.intruders
    assert len(res.outside_row) == 1 and res.outside_row[0].distance_to_pipeline > 0.15
    # same frame, the aircraft reports no pipeline and there is no pose: no right-of-way decision
    empty = PipelineDetection(frame=0, pipeline=False, plane=det.plane, segments=[])
    res2 = _detector(w).detect(depth, rgb, empty, pose=None)
    assert not res2.intruders and len(res2.undecided) == 1 and res2.undecided[0].in_row is None


def test_distance_is_to_the_segment_not_the_infinite_line() -> None:
    """An object past the end of a pipeline is not in its right-of-way (thesis Eq. 5-1 fixed)."""
    w = SyntheticWorld(boxes=[Box(0.0, 0.05, **CAR)])
    depth, rgb, det, pose = w.render(0.0)
    inv = pose.inverse()
    # the pipeline ends 0.3 m south of the car
    seg = PipeSegment(inv.apply(np.array([[-0.5, 0.0, -0.05], [-0.3, 0.0, -0.05]])), 0.05, 0.9)
    short = PipelineDetection(frame=0, pipeline=True, plane=det.plane, segments=[seg])
    res = _detector(w).detect(depth, rgb, short, pose=None)
    objs = res.objects  # the unreported rest of the pipe is recognised as pipe, not as an object
    assert len(objs) == 1 and objs[0].in_row is False, [o.to_json() for o in objs]
    assert objs[0].distance_to_pipeline == pytest.approx(np.hypot(0.3 - 0.045, 0.032), abs=0.01)


def test_route_memory_decides_when_the_pipe_is_not_reported() -> None:
    w = SyntheticWorld(boxes=[Box(0.3, 0.08, **CAR)])
    d = _detector(w)
    for north in (0.0, 0.05, 0.1):  # pipe seen, no car yet in view... car at 0.3 is in view too
        depth, rgb, det, pose = w.render(north)
        d.detect(depth, rgb, det, pose=pose, t=north)
    depth, rgb, det, pose = w.render(0.3)
    lost = PipelineDetection(frame=1, pipeline=False, plane=det.plane, segments=[])
    res = d.detect(depth, rgb, lost, pose=pose, t=1.0)
    assert res.row_source == "route"
    assert len(res.intruders) == 1 and res.intruders[0].distance_to_pipeline == pytest.approx(0.062, abs=0.01)


def test_ground_mound_is_not_an_object() -> None:
    """A terrain undulation broader than any vehicle stays ground (the opening keeps it)."""
    w = SyntheticWorld(boxes=[])
    depth, rgb, det, pose = w.render(0.0)
    cam = w.camera
    z = cam.depth_to_metres(depth)
    v, u = np.mgrid[0:z.shape[0], 0:z.shape[1]]
    x = (u - cam.depth.cx) / cam.depth.fx * z
    mound = 0.02 * np.exp(-0.5 * (x - 0.1) ** 2 / 0.2**2)  # 2 cm, sigma 20 cm (1 m, 10 m full scale)
    depth2 = cam.metres_to_depth(np.where(z > 0, z - mound, 0))
    res = _detector(w).detect(depth2, rgb, det, pose=pose)
    assert not res.objects, [o.to_json() for o in res.objects]


def test_local_ground_follows_terrain_and_ignores_objects() -> None:
    h = np.zeros((120, 160), np.float32)
    h[:, :] = np.linspace(0, 0.01, 160)[None, :]
    h[50:60, 70:90] += 0.03  # an object 10 x 20 px
    g = local_ground(h, np.ones_like(h, bool), window_px=40)
    slope = np.linspace(0, 0.01, 160)[None, :]
    assert np.abs(g[:, 16:144] - slope[:, 16:144]).max() < 0.003  # the tilt is ground, the box is not
    assert g[55, 80] < 0.012


def test_size_classifier_full_scale_prototypes() -> None:
    clf = SizeClassifier()
    s = 0.02
    cases = {
        "person": ((0.5 * s, 0.25 * s, 1.85 * s), 0.9, 0.8),
        "car": ((4.6 * s, 1.8 * s, 1.55 * s), 0.97, 0.72),
        "truck": ((9.5 * s, 2.6 * s, 3.5 * s), 0.97, 0.75),
        "excavator": ((9.0 * s, 3.8 * s, 3.5 * s), 0.42, 0.6),
        "tree": ((6.0 * s, 5.5 * s, 8.0 * s), 0.85, 0.8),
    }
    for name, (size, fill, ratio) in cases.items():
        out = clf.classify(ObjectCandidate(size=size, scale=s, fill=fill, height_ratio=ratio))
        assert out[0][0] == name, (name, out)
    # the same car at full scale (scale 1) is still a car: thresholds follow the mission scale
    out = clf.classify(ObjectCandidate(size=(4.6, 1.8, 1.55), scale=1.0, fill=0.97, height_ratio=0.72))
    assert out[0][0] == "car"
    # nothing like any class: unknown (still reported)
    out = clf.classify(ObjectCandidate(size=(0.02 * s, 0.02 * s, 6.0 * s), scale=s, fill=1.0, height_ratio=0.9))
    assert out[0][0] == "unknown"


def test_mission_scale_and_noise_model() -> None:
    assert mission_scale(Mission()) == pytest.approx(0.02)
    assert mission_scale(Mission(scale="full size 1:1")) == 1.0
    assert mission_scale(Mission(scale="whatever")) == 1.0
    n = DepthNoise.for_depth_scale(1000.0)
    assert float(n.sigma(1.0)) == pytest.approx(1.5e-3, rel=0.1)
    assert float(n.sigma(2.0)) > 3.9 * float(n.sigma(1.0))


def test_segment_distance_and_route_memory_merge() -> None:
    seg = np.array([[[0.0, 0.0, 0.0], [1.0, 0.0, 0.0]]])
    pts = np.array([[0.5, 0.2, 0.0], [1.5, 0.0, 0.0], [-0.3, 0.4, 0.0], [0.5, 0.0, 0.7]])
    d = horizontal_segment_distance(pts, seg, np.array([0.0, 0.0, 1.0]))
    assert d == pytest.approx([0.2, 0.5, 0.5, 0.0])
    mem = RouteMemory(merge_tol=0.01)
    from onboard.geometry import Pose

    for i in range(50):
        mem.add(seg, float(i), Pose())  # the same segment again and again
    assert mem.world_segments().shape[0] == 1


def test_two_intruders_on_a_vga_frame() -> None:
    """A VGA frame with two intruders in the right-of-way gives both, and the same result twice
    (the time per frame is a benchmark figure: bench/bench_gcs.py, not asserted here)."""
    from gcs_synthetic import small_camera

    w = SyntheticWorld(camera=small_camera(640, 480), boxes=[Box(0.0, 0.08, **CAR), Box(0.2, -0.05, 0.18, 0.05, 0.07)])
    depth, rgb, det, pose = w.render(0.0)
    d = _detector(w)
    first = d.detect(depth, rgb, det, pose=pose)
    res = d.detect(depth, rgb, det, pose=pose)
    assert len(res.intruders) == 2
    assert [o.to_json() for o in res.intruders] == [o.to_json() for o in first.intruders]


def test_cascades_decide_between_sizes_but_cannot_overrule_them() -> None:
    from gcs.classify.fusion import CascadeClassifier, FusedClassifier

    consulted: list[tuple[str, ...] | None] = []

    def fake(label: str):  # noqa: ANN202 - a stand-in for gcs.classify.runtime.classify_roi
        def fn(roi, mask=None, classes=None):  # noqa: ANN001, ANN202
            consulted.append(None if classes is None else tuple(classes))
            return [(label, 0.9)] if classes is None or label in classes else []
        return CascadeClassifier(fn)

    roi = np.zeros((20, 40, 3), np.uint8)
    s = 0.02
    tree = ObjectCandidate(size=(6.0 * s, 5.5 * s, 8.0 * s), scale=s, fill=0.85, height_ratio=0.8, roi=roi)
    assert FusedClassifier(SizeClassifier(), fake("excavator")).classify(tree)[0][0] == "tree"
    # a partly visible heavy vehicle: its size allows a truck or an excavator; the cascade decides
    cut = ObjectCandidate(size=(3.0 * s, 2.7 * s, 3.6 * s), scale=s, fill=0.8, roi=roi, touches_border=True)
    assert FusedClassifier(SizeClassifier(), fake("truck")).classify(cut)[0][0] == "truck"
    assert FusedClassifier(SizeClassifier(), fake("excavator")).classify(cut)[0][0] == "excavator"
    # only the cascades that could change the decision run: none for a tree, truck and excavator for the cut one
    consulted.clear()
    FusedClassifier(SizeClassifier(), fake("excavator")).classify(tree)
    assert consulted == []  # no intruder class is close enough in size to a tree to be worth asking
    FusedClassifier(SizeClassifier(), fake("excavator")).classify(cut)
    assert len(consulted) == 1 and {"truck", "excavator"} <= set(consulted[0]) and "person" not in consulted[0]
    # a cascade that does not fire is no evidence
    silent = CascadeClassifier(lambda roi, mask=None, classes=None: [])
    car = ObjectCandidate(size=(4.6 * s, 1.8 * s, 1.55 * s), scale=s, fill=0.97, height_ratio=0.72, roi=roi)
    assert FusedClassifier(SizeClassifier(), silent).classify(car)[0][0] == "car"


def test_cascade_size_prior_follows_the_camera_and_range() -> None:
    """The cascades' pixel size priors are rescaled by the object's pixels per full-size metre."""
    from gcs.classify.classes import NOMINAL_PX_PER_M
    from gcs.classify.fusion import CascadeClassifier

    seen: list[float | None] = []

    def fn(roi, mask=None, classes=None, size_scale=None):  # noqa: ANN001, ANN202
        seen.append(size_scale)
        return []

    roi = np.zeros((20, 40, 3), np.uint8)
    clf = CascadeClassifier(fn)
    clf.classify(ObjectCandidate(size=(0.09, 0.036, 0.03), scale=0.02, roi=roi))  # range unknown: the default
    clf.classify(ObjectCandidate(size=(0.09, 0.036, 0.03), scale=0.02, roi=roi, px_per_m=525.0 / 1.1))
    clf.classify(ObjectCandidate(size=(4.5, 1.8, 1.5), scale=1.0, roi=roi, px_per_m=1050.0 / 27.5))  # 2x fx, half range
    assert seen[0] is None
    assert seen[1] == pytest.approx(525.0 / 1.1 * 0.02 / NOMINAL_PX_PER_M) == pytest.approx(1.0)
    assert seen[2] == pytest.approx(4.0)
