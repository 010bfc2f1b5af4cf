"""Ray-caster geometry, sensor model and camera pose conventions."""

from __future__ import annotations

import numpy as np
import pytest
from simhelpers import nadir_pose

from onboard.camera import CameraModel, DepthIntrinsics, Intrinsics
from onboard.geometry import Pose
from onboard.sim.primitives import BOX, CONE, CYLINDER, ELLIPSOID, Primitive
from onboard.sim.render import Renderer
from onboard.sim.scenarios import make_scenario
from onboard.sim.scene import Bump, Ground, Scene
from onboard.sim.sensor import DepthSensor, apply_depth_sensor, projector_shadow
from onboard.sim.source import Simulator
from onboard.sim.trajectory import Trajectory, camera_pose_from_vehicle
from onboard.sim.world import compile_scene


def _cam(w=160, h=120, f=142.5, scale=1000.0, lo=0.3, hi=8.0) -> CameraModel:
    return CameraModel(depth=DepthIntrinsics(w, h, f, f, (w - 1) / 2, (h - 1) / 2, scale, lo, hi),
                       rgb=Intrinsics(w, h, f, f, (w - 1) / 2, (h - 1) / 2))


def test_camera_pose_from_vehicle_looks_down_with_image_top_forward() -> None:
    cam = _cam()
    pose = camera_pose_from_vehicle([1.0, 2.0, -1.5], 0.0, 0.0, 0.0, cam)
    R = pose.R
    assert np.allclose(pose.t, [1, 2, -1.5])
    assert np.allclose(R[:, 2], [0, 0, 1])   # optical axis = down
    assert np.allclose(-R[:, 1], [1, 0, 0])  # image up = north (vehicle forward)
    assert np.allclose(R[:, 0], [0, 1, 0])   # image right = east
    pose = camera_pose_from_vehicle([0, 0, -1], 0.0, 0.0, np.pi / 2, cam)
    assert np.allclose(-pose.R[:, 1], [0, 1, 0], atol=1e-12)  # heading east: image up = east
    # pitch nose-up turns the belly, and the optical axis, forward
    pose = camera_pose_from_vehicle([0, 0, -1], 0.0, 0.1, 0.0, cam)
    assert pose.R[0, 2] == pytest.approx(np.sin(0.1)) and pose.R[2, 2] > 0.99


@pytest.mark.parametrize("kind,size,top", [
    (BOX, [0.1, 0.2, 0.15], 0.15), (CYLINDER, [0.1, 0.1, 0.2], 0.2),
    (ELLIPSOID, [0.2, 0.1, 0.12], 0.12), (CONE, [0.1, 0.1, 0.3], 0.15),
])
def test_primitive_depth_at_the_image_centre_is_exact(kind: int, size, top: float) -> None:
    w = compile_scene(Scene(bounds=(-1, 1, -1, 1)))
    w.prims.append(Primitive(kind, [0.0, 0.0, -0.5], np.eye(3), size, [0.5, 0.5, 0.5], entity=0))
    w.__post_init__()
    cam = _cam(161, 121)
    res = Renderer(w).render(camera_pose_from_vehicle([0, 0, -2.0], 0, 0, 0, cam), cam.depth)
    # centre pixel ray is the vertical through the primitive's axis: top at z = -0.5 - top
    assert res.depth[60, 80] == pytest.approx(2.0 - 0.5 - top, abs=1e-6)
    assert res.prim[60, 80] == 1
    # the ground is at z = 0 everywhere else
    assert res.depth[0, 0] == pytest.approx(2.0, rel=1e-6) and res.prim[0, 0] == 0


def test_bumpy_ground_hits_lie_on_the_surface() -> None:
    ground = Ground(slope_north=0.03, bumps=[Bump(x=0.3, y=-0.2, sigma=0.25, amplitude=0.04),
                                             Bump(x=-0.4, y=0.3, sigma=0.15, amplitude=-0.02)])
    w = compile_scene(Scene(ground=ground, bounds=(-2, 2, -2, 2)))
    cam = _cam(320, 240, 285.0)
    pose = camera_pose_from_vehicle([0.1, 0.0, -1.0], 0.1, -0.08, 0.3, cam)
    res = Renderer(w).render(pose, cam.depth)
    pts = cam.organized_points(res.depth).reshape(-1, 3)
    pw = pose.apply(pts)
    err = pw[:, 2] + w.ground.height(pw[:, 0], pw[:, 1])
    assert np.abs(err).max() < 1e-4  # gridded bumps + coarse Newton: < 0.1 mm (noise is 1.4 mm)


def test_projector_shadow_is_beside_the_near_object_away_from_the_projector() -> None:
    z = np.full((10, 200), 2.0, np.float32)
    z[:, 100:150] = 1.0
    fx, b = 570.0, 0.075
    sh = projector_shadow(z, fx, b)
    width = fx * b * (1 / 1.0 - 1 / 2.0)  # ~21 px
    cols = np.flatnonzero(sh[5])
    assert cols.min() >= 100 - int(np.ceil(width)) - 1 and cols.max() == 99
    assert abs(len(cols) - width) <= 1.0
    sh2 = projector_shadow(z, fx, -b)  # projector on the other side: shadow on the right
    cols2 = np.flatnonzero(sh2[5])
    assert cols2.min() == 150 and abs(len(cols2) - width) <= 1.0


def test_noise_quantisation_holes_and_range() -> None:
    cam = _cam(320, 240, 285.0, lo=0.5, hi=4.0)
    z = np.full((240, 320), 2.0, np.float32)
    z[:, :20] = 0.3   # too near
    z[:, -20:] = 5.0  # too far
    rng = np.random.default_rng(0)
    raw = apply_depth_sensor(z, cam, DepthSensor(hole_fraction=0.04, projector_offset=0.0), rng)
    m = cam.depth_to_metres(raw)
    assert np.all(raw[:, :20] == 0) and np.all(raw[:, -20:] == 0)
    mid = m[:, 20:-20]
    valid = mid > 0
    assert 0.02 < 1 - valid.mean() < 0.06  # holes
    vals = mid[valid]
    assert abs(vals.std() - np.hypot(1.425e-3 * 4, 2.85e-3 * 4 / np.sqrt(12))) < 1.5e-3
    assert abs(vals.mean() - 2.0) < 1e-3
    # disparity quantisation: 1/z takes few distinct levels 2.85e-3 apart
    inv = np.unique(np.round(1.0 / np.unique(vals), 4))
    steps = np.diff(inv)
    assert np.all(np.abs(steps / 2.85e-3 - np.round(steps / 2.85e-3)) < 0.15)


def test_noise_off_gives_exact_depth() -> None:
    cam = _cam()
    z = np.random.default_rng(1).uniform(0.6, 3.0, (120, 160)).astype(np.float32)
    raw = apply_depth_sensor(z, cam, DepthSensor(enabled=False), np.random.default_rng(0))
    assert np.abs(cam.depth_to_metres(raw) - z).max() <= 0.5e-3 + 1e-6


def test_trajectory_follows_route_at_offset_and_altitude() -> None:
    ground = Ground(slope_east=0.05)
    w = compile_scene(Scene(ground=ground, bounds=(-1, 4, -1, 1)))
    tr = Trajectory(route=[(0.0, 0.0), (3.0, 0.0)], offset=0.2, altitude=1.0, speed=0.1, corner_smoothing=0.0,
                    roll_deg=8.0, pitch_deg=8.0)
    st = tr.states(w.ground.height)
    assert len(st) == tr.full_rate_frames() and abs(st[-1].t - 30.0) < 0.05
    pos = np.array([s.position for s in st])
    assert np.allclose(pos[:, 1], 0.2, atol=1e-9)                        # right of travel (north) = east
    assert np.allclose(-pos[:, 2] - w.ground.height(pos[:, 0], pos[:, 1]), 1.0, atol=1e-9)
    rolls = np.degrees([s.roll for s in st])
    assert np.abs(rolls).max() <= 8.0 + 1e-9 and np.abs(rolls).max() > 3.0
    st2 = tr.states(w.ground.height, n_frames=10, stride=30)
    assert np.allclose([s.t for s in st2], np.arange(10))


def test_render_is_deterministic_for_a_seed() -> None:
    scen = make_scenario(Scene(objects=[], bounds=(-1.5, 2.5, -1, 1)))
    a = Simulator(scen, seed=5, resolution=0.25)
    b = Simulator(scen, seed=5, resolution=0.25)
    c = Simulator(scen, seed=6, resolution=0.25)
    pose = nadir_pose(a, 0.3, 0.0, 1.0)
    fa, fb, fc = a.render(pose, 3), b.render(pose, 3), c.render(pose, 3)
    assert np.array_equal(fa.depth, fb.depth) and np.array_equal(fa.rgb, fb.rgb)
    assert not np.array_equal(fa.depth, fc.depth)
    assert fa.truth == fb.truth


def test_pose_is_identity_composition_for_external_pose() -> None:
    scen = make_scenario(Scene(bounds=(-1, 1, -1, 1)))
    sim = Simulator(scen, resolution=0.25, noise=False)
    pose = Pose(t=[0.0, 0.0, -1.5], q=[0.0, 0.0, 0.0, 1.0])  # optical axis = world z (down)
    f = sim.render(pose)
    assert f.pose is pose
    assert np.allclose(sim.camera.depth_to_metres(f.depth)[30, 40], 1.5, atol=1e-3)
