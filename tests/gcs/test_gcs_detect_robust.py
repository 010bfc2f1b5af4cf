"""The ground station's detector on sensors it was not tuned on: measured noise, dropouts, pipe ends,
and the fast paths (look-up depth conversion, 2D ground geometry, partition percentiles) against
the plain computations they replace."""

from __future__ import annotations

import numpy as np
import pytest
from gcs_synthetic import Box, SyntheticWorld

from gcs.classify.fusion import SizeClassifier
from gcs.classify.stats import percentiles
from gcs.detect.detector import InterferenceDetector, _line_distance_2d, _segment_distance_2d
from gcs.detect.ground import measured_noise_k, plane_basis
from gcs.detect.row import segment_distances
from onboard.perception.types import PipelineDetection, PipeSegment

PERSON = dict(length=0.011, width=0.0064, height=0.035)  # 1:50 person (0.55 x 0.32 x 1.75 m)


def _detector(world: SyntheticWorld) -> InterferenceDetector:
    return InterferenceDetector(world.camera, world.mission, SizeClassifier())


@pytest.mark.parametrize("k_true", [1.0e-3, 3.0e-3, 6.0e-3])
def test_measured_noise_follows_the_sensor_and_ignores_objects(k_true: float) -> None:
    rng = np.random.default_rng(1)
    z = rng.uniform(0.9, 1.4, size=(240, 320)).astype(np.float32)
    h = (rng.normal(0.0, 1.0, z.shape) * k_true * z * z).astype(np.float32)
    h[60:140, 80:200] += 0.05  # 12 % of the view is an object 5 cm tall
    valid = np.ones(z.shape, bool)
    valid[::7, ::5] = False  # holes do not count
    k = measured_noise_k(h, z, valid)
    assert k == pytest.approx(k_true, rel=0.15)
    assert measured_noise_k(h, z, np.zeros_like(valid)) == 0.0  # no depth: nothing measured


def _noisy(world: SyntheticWorld, depth: np.ndarray, k: float, seed: int = 0) -> np.ndarray:
    """Structured-light-like noise on a rendered frame: sigma = k z^2, 1 mm steps."""
    cam = world.camera
    z = cam.depth_to_metres(depth).astype(np.float64)
    rng = np.random.default_rng(seed)
    noisy = np.where(z > 0, z + rng.normal(0.0, 1.0, z.shape) * k * z * z, 0.0)
    return cam.metres_to_depth(noisy)


def test_a_noisier_sensor_than_the_model_gives_no_noise_objects() -> None:
    """3x the Kinect model's noise: the margin follows the measured noise, so the ground's noise
    outliers are not objects; a car in the right-of-way still is."""
    w = SyntheticWorld(boxes=[Box(0.0, 0.08, 0.09, 0.036, 0.029)], noise=0.0)
    depth, rgb, det, pose = w.render(0.0)
    res = _detector(w).detect(_noisy(w, depth, 4.5e-3), rgb, det, pose=pose)
    assert [o.class_name for o in res.intruders] == ["car"], [o.to_json() for o in res.objects]
    assert not res.outside_row and not res.undecided, [o.to_json() for o in res.objects]


def test_small_person_riddled_with_dropouts_is_still_found() -> None:
    """A person whose depth has lost every other pixel (dark clothes, edge dropout) survives the
    speckle filter: pixels without depth neither confirm nor contradict their neighbours."""
    w = SyntheticWorld(boxes=[Box(0.0, 0.06, **PERSON)])
    depth, rgb, det, pose = w.render(0.0)
    ref = _detector(w).detect(depth, rgb, det, pose=pose)
    assert [o.class_name for o in ref.intruders] == ["person"]
    cam = w.camera
    z = cam.depth_to_metres(depth)
    h_above = np.zeros_like(z, dtype=bool)
    x0, y0, bw, bh = ref.intruders[0].bbox_depth
    h_above[y0:y0 + bh, x0:x0 + bw] = True
    holes = h_above & ((np.add.outer(np.arange(z.shape[0]), np.arange(z.shape[1])) % 2) == 0)
    depth2 = depth.copy()
    depth2[holes] = 0  # a checkerboard of dropouts over the person
    res = _detector(w).detect(depth2, rgb, det, pose=pose)
    assert [o.class_name for o in res.intruders] == ["person"], [o.to_json() for o in res.objects]


def test_person_beside_a_pipe_end_is_not_taken_for_pipe() -> None:
    """A pipe-wide object near a reported segment's end is pipe only when it borders the strip
    removed around the centre line; a person standing 3 cm (1.5 m) beside the end is an intruder."""
    w = SyntheticWorld(boxes=[Box(0.0, 0.03 + 0.0032, **PERSON)])
    depth, rgb, det, pose = w.render(0.0)
    inv = pose.inverse()
    h = w.pipe_height
    # the aircraft reports the pipe up to just past the person (its end 1 cm north of it)
    seg = PipeSegment(inv.apply(np.array([[-0.4, 0.0, -h], [0.016, 0.0, -h]])), h, 0.9)
    short = PipelineDetection(frame=0, pipeline=True, plane=det.plane, segments=[seg])
    res = _detector(w).detect(depth, rgb, short, pose=None)
    people = [o for o in res.objects if o.class_name == "person"]
    assert len(people) == 1 and people[0].in_row is True, [o.to_json() for o in res.objects]


def test_depth_look_up_equals_the_camera_conversion() -> None:
    w = SyntheticWorld(boxes=[])
    d = _detector(w)
    raw = np.random.default_rng(3).integers(0, 65536, size=(w.camera.depth.height, w.camera.depth.width),
                                            dtype=np.uint16)
    assert np.array_equal(np.take(d._metres, raw), w.camera.depth_to_metres(raw))


def test_ground_plane_distances_equal_the_3d_horizontal_ones() -> None:
    rng = np.random.default_rng(5)
    n = np.array([0.1, -0.2, -0.97])
    n /= np.linalg.norm(n)
    basis = plane_basis(n)
    pts = rng.normal(0.0, 0.3, (400, 3)) + [0, 0, 1.1]
    seg = rng.normal(0.0, 0.3, (3, 2, 3)) + [0, 0, 1.1]
    seg2 = seg @ basis[:2].T
    xy = pts @ basis[:2].T
    want = segment_distances(pts, seg, n).min(axis=1)
    assert np.allclose(_segment_distance_2d(xy, seg2), want, atol=1e-12)
    # infinite lines: the distance to a segment's line is at most the distance to the segment
    line = _line_distance_2d(xy, seg2)
    assert np.all(line <= want + 1e-12)
    far = segment_distances(pts, np.stack([seg[:, 0] - 50 * (seg[:, 1] - seg[:, 0]),
                                           seg[:, 1] + 50 * (seg[:, 1] - seg[:, 0])], axis=1), n).min(axis=1)
    assert np.allclose(line, far, atol=1e-9)


@pytest.mark.parametrize("n", [1, 2, 3, 19, 20, 257, 1500])
def test_partition_percentiles_equal_numpy(n: int) -> None:
    x = np.random.default_rng(n).normal(size=(n, 2)).astype(np.float32)
    qs = (0.5, 1.0, 50.0, 98.0, 99.0, 99.5)
    assert np.allclose(percentiles(x, qs), np.percentile(x, qs, axis=0), rtol=0, atol=1e-6)
    assert np.allclose(percentiles(x[:, 0], qs), np.percentile(x[:, 0], qs), rtol=0, atol=1e-6)


def test_labelled_object_outside_the_rgb_view_matches_nothing() -> None:
    """A label with ``bbox: null`` (in the depth view only, e.g. the second renderer's) is skipped."""
    from gcs.detect.evaluate import match_objects

    dets = [{"bbox": [10, 10, 20, 20]}]
    truth = [{"bbox": None, "class": "car"}, {"bbox": [12, 12, 18, 18], "class": "truck"}]
    assert match_objects(dets, truth) == [1]


@pytest.mark.parametrize("height", [1.0, 1.4, 1.75, 2.0])
def test_people_of_any_measured_height_stay_people_next_to_the_post_class(height: float) -> None:
    """The post prototype (0.3 m across, metres tall) takes what no third-party class is -- a 4 m
    spike of 0.35 m footprint -- but not a person measured between 1 and 2 m."""
    from gcs.classify.fusion import CLUTTER_CLASSES, ObjectCandidate

    c = SizeClassifier()
    person = c.classify(ObjectCandidate(size=(0.55 * 0.02, 0.33 * 0.02, height * 0.02), scale=0.02, fill=0.9,
                                        height_ratio=0.75))
    assert person[0][0] in ("person", "unknown"), person
    spike = c.classify(ObjectCandidate(size=(0.35 * 0.02, 0.32 * 0.02, 4.0 * 0.02), scale=0.02, fill=1.0,
                                       height_ratio=0.95))
    assert spike[0][0] == "post" and "post" in CLUTTER_CLASSES, spike
