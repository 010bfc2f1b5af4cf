"""Self-tests of the second renderer: its noise models do to depth what they say, and its labels
agree with its own depth images (checked through the project's dataset reader, the way the
detectors see the files)."""

from __future__ import annotations

import ast
import json
import math
from pathlib import Path

import numpy as np
import pytest

from onboard.dataset import FlightReader, read_labels

ROOT = Path(__file__).resolve().parents[2]
PACKAGE = ROOT / "tests" / "render2"
# The first test to ask for the scoring flights renders them (~100 frames): longer than the suite's 300 s.
pytestmark = pytest.mark.timeout(1800)


@pytest.fixture(scope="module")
def o3d_ready(render2_suite):  # noqa: ANN001 - fixture
    return render2_suite


# ------------------------------------------------------------------------------- independence
def test_renderer_shares_no_code_with_the_simulator() -> None:
    """Nothing of onboard/ or gcs/ is imported by the renderer's modules (tests and scoring aside)."""
    for path in PACKAGE.glob("*.py"):
        if path.name.startswith(("test_", "conftest", "score")):
            continue
        for node in ast.walk(ast.parse(path.read_text())):
            names = [a.name for a in node.names] if isinstance(node, ast.Import) else (
                [node.module or ""] if isinstance(node, ast.ImportFrom) else [])
            for name in names:
                assert not name.startswith(("onboard", "gcs")), f"{path.name} imports {name}"


# ------------------------------------------------------------------------------- noise models
def _flat(z0: float, shape: tuple[int, int] = (120, 160)) -> np.ndarray:
    return np.full(shape, z0)


def _step_scene(shape: tuple[int, int] = (100, 100), z_far: float = 1.0, z_near: float = 0.9) -> np.ndarray:
    z = np.full(shape, z_far)
    z[:, shape[1] // 2:] = z_near
    return z


def _profile(name: str, **override: float):  # noqa: ANN202 - a Profile
    import dataclasses

    from tests.render2.camera import PROFILES

    p = PROFILES[name]
    return dataclasses.replace(p, params={**p.params, **override})


def test_structured_light_quantises_disparity_to_eighth_pixels() -> None:
    from tests.render2.noise import structured_light

    p = _profile("kinect")
    fb = p.depth.fx * p.baseline
    z = structured_light(_flat(1.1), np.ones((120, 160), bool), np.ones((120, 160)), p.depth.fx, p.baseline, p.params,
                         np.random.default_rng(1))
    disp = fb / z[z > 0]
    steps = disp / p.params["disp_step"]
    assert np.allclose(steps, np.round(steps), atol=1e-6)
    # the spread is the model's: sigma_z = z^2 / (f b) * sqrt(white^2 + correlated^2 + step^2 / 12)
    sd = math.hypot(p.params["sigma_disp"], p.params["sigma_disp_corr"], p.params["disp_step"] / math.sqrt(12))
    expected = 1.1**2 / fb * sd
    assert float(z[z > 0].std()) == pytest.approx(expected, rel=0.2)
    assert abs(float(z[z > 0].mean()) - 1.1) < 0.3 * expected


def test_structured_light_drops_the_far_side_of_an_edge_and_keeps_the_near_side() -> None:
    from tests.render2.noise import structured_light

    p = _profile("kinect", hole_rate=0.0, sigma_disp=0.0, sigma_disp_corr=0.0)
    z = structured_light(_step_scene(), np.ones((100, 100), bool), np.ones((100, 100)), p.depth.fx, p.baseline,
                         p.params, np.random.default_rng(2))
    far_edge, near_edge = z[:, 49], z[:, 50]  # columns either side of the jump (~4 px of disparity)
    assert (far_edge == 0).mean() == pytest.approx(p.params["edge_drop"], abs=0.15)
    assert (near_edge > 0).all()
    assert (z[:, :48] > 0).all() and (z[:, 51:] > 0).all()


def test_active_stereo_fattens_the_near_surface_into_the_background() -> None:
    from tests.render2.noise import active_stereo

    p = _profile("d435", hole_rate=0.0, sigma_disp=0.0, bias_disp=0.0)
    z = active_stereo(_step_scene(), np.ones((100, 100), bool), np.ones((100, 100)), p.depth.fx, p.baseline,
                      p.params, np.random.default_rng(3))
    fattened = np.abs(z[:, 49] - 0.9) < 0.002
    assert fattened.mean() == pytest.approx(p.params["edge_fatten"], abs=0.15)
    assert (z[:, 49] > 0).all()  # stereo keeps the pixel (with the wrong depth) instead of dropping it
    assert np.all(np.abs(z[:, :48] - 1.0) < 0.003)


def test_active_stereo_noise_grows_with_range_squared() -> None:
    from tests.render2.noise import active_stereo

    p = _profile("d435", hole_rate=0.0, bias_disp=0.0)
    rng = np.random.default_rng(4)
    spread = {}
    for z0 in (0.8, 1.6):
        z = active_stereo(_flat(z0), np.ones((120, 160), bool), np.ones((120, 160)), p.depth.fx, p.baseline,
                          p.params, rng)
        spread[z0] = float(z[z > 0].std())
        sd = math.hypot(p.params["sigma_disp"], p.params["disp_step"] / math.sqrt(12))
        assert spread[z0] == pytest.approx(z0**2 / (p.depth.fx * p.baseline) * sd, rel=0.2)
    assert spread[1.6] / spread[0.8] == pytest.approx(4.0, rel=0.25)


def test_occluded_and_grazing_pixels_are_invalid() -> None:
    from tests.render2.noise import active_stereo, structured_light

    seen = np.ones((40, 40), bool)
    seen[:, :10] = False
    cos_inc = np.ones((40, 40))
    cos_inc[:5] = math.cos(math.radians(85.0))
    for fn, name in ((structured_light, "kinect"), (active_stereo, "d435")):
        p = _profile(name, hole_rate=0.0)
        z = fn(_flat(1.0, (40, 40)), seen, cos_inc, p.depth.fx, p.baseline, p.params, np.random.default_rng(5))
        assert (z[:, :10] == 0).all(), name  # the shadow / occlusion band
        assert (z[:5] == 0).all(), name
        assert (z[5:, 12:] > 0).all(), name


# ------------------------------------------------------------------------------- labels vs depth
def _flights(suite: dict) -> list[Path]:
    return list(suite.values())


def _heights(reader: FlightReader, i: int, plane: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Points (camera frame) of frame ``i``'s valid pixels and their height above ``plane``."""
    frame = reader.read_frame(i)
    z = reader.camera.depth_to_metres(frame.depth)
    pts = reader.camera.organized_points(z).reshape(-1, 3)
    pts = pts[z.reshape(-1) > 0]
    return pts, pts @ plane[:3] + plane[3]


def _sigma_z(flight: Path, z: float) -> float:
    """Depth noise of the flight's profile at range z (white + correlated + quantisation), m."""
    meta = json.loads((flight / "render2.json").read_text())
    from tests.render2.camera import PROFILES

    p = PROFILES[meta["profile"]]
    prm = p.params
    sd = math.hypot(prm["sigma_disp"], prm.get("sigma_disp_corr", prm.get("bias_disp", 0.0)), prm["disp_step"] / 3.46)
    return z * z / (p.depth.fx * p.baseline) * sd


def test_pipe_top_pixels_stand_at_the_labelled_height(o3d_ready) -> None:  # noqa: ANN001
    """Pixels on each labelled centre line show the pipe's top at (label height + radius) above the
    labelled plane, within the profile's noise; and the ground around them at height ~0."""
    checked = 0
    for flight in _flights(o3d_ready):
        reader = FlightReader(flight)
        mission = json.loads((flight / "mission.json").read_text())
        radius = mission["pipe_diameter"] / 2
        for lab in read_labels(flight)[::3]:
            plane = np.asarray(lab["plane"])
            if not lab["segments"]:
                continue
            frame = reader.read_frame(int(lab["frame"]))
            z = reader.camera.depth_to_metres(frame.depth)
            for seg in lab["segments"]:
                a, b = np.asarray(seg["endpoints"])
                if np.linalg.norm(b - a) < 0.1:
                    continue
                s = np.linspace(0.05, 0.95, 200)
                line = a + s[:, None] * (b - a)
                uv = np.round(reader.camera.project_depth(line)).astype(int)
                zz = z[uv[:, 1], uv[:, 0]]
                ok = zz > 0
                assert ok.mean() > 0.5, f"{flight.name} frame {lab['frame']}: pipe pixels mostly invalid"
                rays = np.column_stack([(uv[:, 0] - reader.camera.depth.cx) / reader.camera.depth.fx,
                                        (uv[:, 1] - reader.camera.depth.cy) / reader.camera.depth.fy,
                                        np.ones(len(uv))])
                top = rays[ok] * zz[ok, None]
                measured = top @ plane[:3] + plane[3]
                expected = line[ok] @ plane[:3] + plane[3] + radius
                sigma = _sigma_z(flight, float(np.median(zz[ok])))
                assert abs(float(np.median(measured - expected))) < max(1.5 * sigma, 0.002), (flight.name, lab["frame"])
                assert abs(seg["height"] - float(((a + b) / 2) @ plane[:3] + plane[3])) < 1e-4
                checked += 1
    assert checked >= 20


def test_labelled_plane_fits_the_ground_pixels(o3d_ready) -> None:  # noqa: ANN001
    """Away from the pipe and objects the valid depth lies on the labelled plane: median height
    within noise, and (on bumpy ground) within the bumps' amplitude."""
    for flight in _flights(o3d_ready):
        reader = FlightReader(flight)
        for lab in read_labels(flight)[::4]:
            plane = np.asarray(lab["plane"])
            pts, h = _heights(reader, int(lab["frame"]), plane)
            keep = np.ones(len(pts), bool)
            for seg in lab["segments"]:
                a, b = np.asarray(seg["endpoints"])
                d = b - a
                t = np.clip((pts - a) @ d / (d @ d), 0, 1)
                keep &= np.linalg.norm(pts - (a + t[:, None] * d), axis=1) > 0.03
            for obj in lab["intruders"]:
                if obj["bbox_depth"]:
                    u0, v0, w, hh = obj["bbox_depth"]
                    uv = reader.camera.project_depth(pts)
                    inside = (uv[:, 0] >= u0 - 3) & (uv[:, 0] <= u0 + w + 3) & (uv[:, 1] >= v0 - 3) & (uv[:, 1] <= v0 + hh + 3)
                    keep &= ~inside
            ground = h[keep]
            assert len(ground) > 0.5 * len(h)
            assert abs(float(np.median(ground))) < 0.003, (flight.name, lab["frame"])
            assert float(np.percentile(np.abs(ground), 95)) < 0.03, (flight.name, lab["frame"])


def test_segments_lie_inside_the_image_and_pipeline_flags_follow_them(o3d_ready) -> None:  # noqa: ANN001
    for flight in _flights(o3d_ready):
        reader = FlightReader(flight)
        cam = reader.camera
        mission = json.loads((flight / "mission.json").read_text())
        kind = json.loads((flight / "render2.json").read_text())["flight"]
        labels = read_labels(flight)
        assert len(labels) == len(reader)
        for lab in labels:
            for seg in lab["segments"]:
                uv = cam.project_depth(np.asarray(seg["endpoints"]))
                assert np.all(uv >= -0.5 - 0.2) and np.all(uv[:, 0] <= cam.depth.width - 0.5 + 0.2)
                assert np.all(uv[:, 1] <= cam.depth.height - 0.5 + 0.2)
            longest = max((np.linalg.norm(np.subtract(*s["endpoints"])) for s in lab["segments"]), default=0.0)
            if longest >= mission["min_visible_length"]:
                assert lab["pipeline"]
            if kind == "nopipe":
                assert not lab["pipeline"] and not lab["segments"]
                assert all(o["distance_to_pipeline"] is None and not o["in_row"] for o in lab["intruders"])
        if kind != "nopipe":
            assert sum(lab["pipeline"] for lab in labels) >= 0.9 * len(labels)


def test_intruder_boxes_hold_raised_depth(o3d_ready) -> None:  # noqa: ANN001
    """A labelled, mostly visible vehicle or person shows in its depth box as points well above the
    labelled ground (at 1:50 the lowest class, a car, is 2.9 cm high)."""
    checked = 0
    for flight in _flights(o3d_ready):
        reader = FlightReader(flight)
        for lab in read_labels(flight):
            plane = np.asarray(lab["plane"])
            objs = [o for o in lab["intruders"] if o["third_party"] and o["bbox_depth"] and o["visible"] > 0.8
                    and o["bbox_depth"][2] * o["bbox_depth"][3] > 40]
            if not objs:
                continue
            z = reader.camera.depth_to_metres(reader.read_frame(int(lab["frame"])).depth)
            pts = reader.camera.organized_points(z)
            h = np.where(z > 0, pts @ plane[:3] + plane[3], np.nan)
            for o in objs:
                u0, v0, w, hh = o["bbox_depth"]
                box = h[v0:v0 + hh, u0:u0 + w]
                assert np.nanmax(box) > 0.015, (flight.name, lab["frame"], o["class"])
                checked += 1
    assert checked >= 10


def test_checked_in_flight_reads_through_the_dataset_source(render2_checked_in) -> None:  # noqa: ANN001
    reader = FlightReader(render2_checked_in)
    labels = read_labels(render2_checked_in)
    assert len(reader) == len(labels) >= 6
    frame = reader.read_frame(0)
    assert frame.depth.shape == (reader.camera.depth.height, reader.camera.depth.width)
    assert frame.rgb is not None and frame.rgb.shape[:2] == (reader.camera.rgb.height, reader.camera.rgb.width)
    assert any(lab["pipeline"] for lab in labels) and any(lab["intruders"] for lab in labels)


def test_groundtruth_poses_put_labelled_segments_on_the_route(o3d_ready) -> None:  # noqa: ANN001
    """groundtruth.txt (camera -> world, TUM order) read by the dataset source maps every labelled
    centre-line endpoint onto the flight's route (render2.json) to within a millimetre."""
    checked = 0
    for flight in _flights(o3d_ready):
        meta = json.loads((flight / "render2.json").read_text())
        if meta["flight"] == "nopipe":
            continue
        route = np.asarray(meta["route"])
        reader = FlightReader(flight)
        for lab in read_labels(flight)[::5]:
            pose = reader.read_frame(int(lab["frame"])).pose
            assert pose is not None
            for seg in lab["segments"]:
                world = pose.apply(np.asarray(seg["endpoints"]))[:, :2]
                a, b = route[:-1], route[1:]
                d = b - a
                t = np.clip(np.einsum("pk,sk->ps", world, d) - np.einsum("sk,sk->s", a, d), 0, None)
                t = np.minimum(t / np.einsum("sk,sk->s", d, d), 1.0)
                closest = a[None] + t[..., None] * d[None]
                gap = np.linalg.norm(world[:, None] - closest, axis=2).min(axis=1)
                assert gap.max() < 0.001, (flight.name, lab["frame"], gap)
                checked += 1
    assert checked >= 10
