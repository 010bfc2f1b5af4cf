"""The simulator's ground truth is right: segments, plane, intruder boxes, ROW, visibility."""

from __future__ import annotations

import numpy as np
import pytest
from simhelpers import S, nadir_pose, straight_pipe_scene

from onboard.sim.objects import make_object
from onboard.sim.scenarios import get_scenario, make_scenario
from onboard.sim.scene import Bump, Ground, Pipeline, Scene
from onboard.sim.source import SimSource, Simulator


def _pipe_checks(sim: Simulator, frame) -> int:
    """Assert every truth segment reprojects onto pipe pixels of matching depth; returns points checked."""
    dres = sim.last[0]
    cam = sim.camera
    z = cam.depth_to_metres(frame.depth)
    r = sim.world.pipes[0].radius
    checked = 0
    for seg in frame.truth["segments"]:
        a, b = (np.asarray(p) for p in seg["endpoints"])
        # interior points: the ray through the centre line meets the pipe's near surface one
        # radius before the axis (at a route end it may meet the end cap at the centre: endpoints
        # are checked below with that tolerance)
        pts = a + np.linspace(0.05, 0.95, 19)[:, None] * (b - a)
        uv = cam.project_depth(pts)
        u = np.clip(np.rint(uv[:, 0]), 0, cam.depth.width - 1).astype(int)
        v = np.clip(np.rint(uv[:, 1]), 0, cam.depth.height - 1).astype(int)
        on_pipe = dres.entity[v, u] == sim.world.pipes[0].entity
        assert on_pipe.mean() >= 0.95, f"only {on_pipe.mean():.2f} of the segment lands on the pipe"
        # true depth at those pixels is the pipe's top surface: centre depth minus about a radius
        true = dres.depth[v, u][on_pipe]
        assert np.all(np.abs(true - (pts[on_pipe, 2] - r)) < 0.6 * r + 1e-3)
        # measured (noisy) depth matches where the sensor has a reading
        meas = z[v, u][on_pipe]
        ok = meas > 0
        if ok.sum() >= 5:
            err = meas[ok] - (pts[on_pipe, 2][ok] - r)
            assert abs(np.median(err)) < 0.004
            assert np.all(np.abs(err) < 0.015)
        # endpoints are centre-line points inside the image, on the pipe
        for p in (a, b):
            q = cam.project_depth(p[None])[0]
            assert -0.51 <= q[0] <= cam.depth.width - 0.49 and -0.51 <= q[1] <= cam.depth.height - 0.49
            uq, vq = (int(np.clip(np.rint(c), 0, n - 1)) for c, n in zip(q, (cam.depth.width, cam.depth.height), strict=True))
            assert dres.entity[vq, uq] == sim.world.pipes[0].entity
            assert abs(dres.depth[vq, uq] - (p[2] - r)) <= r + 1e-3
        checked += int(on_pipe.sum())
    return checked


def test_segments_reproject_onto_pipe_pixels_with_matching_depth() -> None:
    src = SimSource("flight4", frames=6, resolution=0.5, seed=2)
    total = 0
    n_true = 0
    for f in src:
        total += _pipe_checks(src.sim, f)
        n_true += f.truth["pipeline"]
    assert total > 100
    assert n_true >= 3


def test_straight_pipe_crossing_the_image_is_one_segment_clipped_at_the_border() -> None:
    sim = Simulator(make_scenario(straight_pipe_scene()), resolution=0.5, noise=False)
    pose = nadir_pose(sim, -1.0, 0.0, 1.0)
    f = sim.render(pose)
    segs = f.truth["segments"]
    assert f.truth["pipeline"] is True
    assert len(segs) == 1
    a, b = (np.asarray(p) for p in segs[0]["endpoints"])
    uv = sim.camera.project_depth(np.stack([a, b]))
    # the run is along north = image up: it leaves the image at the top and bottom rows
    assert sorted(np.round(uv[:, 1], 1).tolist()) == [-0.5, sim.camera.depth.height - 0.5]
    assert abs(segs[0]["height"] - 0.05) < 1e-3
    # visible length equals the along-track footprint at the pipe's depth
    zc = a[2]
    expect = sim.camera.depth.height / sim.camera.depth.fy * zc
    assert abs(np.linalg.norm(b - a) - expect) < 0.005


def test_occluder_splits_the_segment() -> None:
    wall = make_object("wall", -1.0, 0.0, yaw_deg=90.0, scale=S, rng=0, length=10.0, height=5.0, thickness=2.0)
    sim = Simulator(make_scenario(straight_pipe_scene([wall])), resolution=0.5, noise=False)
    f = sim.render(nadir_pose(sim, -1.0, 0.0, 1.0))
    assert len(f.truth["segments"]) == 2
    ends = sorted(np.asarray(s["endpoints"])[:, 1].min() for s in f.truth["segments"])
    # the gap is where the 4 cm thick wall crosses (y in the camera frame is along-track)
    gaps = [np.asarray(s["endpoints"]) for s in f.truth["segments"]]
    inner = sorted([g[:, 1].max() for g in gaps] + [g[:, 1].min() for g in gaps])[1:3]
    assert 0.02 < inner[1] - inner[0] < 0.08
    assert ends


def test_no_pipeline_flights_have_no_segments() -> None:
    src = SimSource("flight2", frames=3, resolution=0.25)
    for f in src:
        assert f.truth["pipeline"] is False
        assert f.truth["segments"] == []


def test_plane_fits_flat_and_sloped_ground_within_the_noise() -> None:
    slope = Ground(slope_north=0.05, slope_east=-0.03, texture="gravel", texel=0.004)
    for ground in (Ground(texture="grass", texel=0.004), slope):
        sim = Simulator(make_scenario(straight_pipe_scene(ground=ground)), resolution=0.5)
        pose = nadir_pose(sim, 1.0, 0.5, 1.2, roll=0.08, pitch=-0.05)
        f = sim.render(pose)
        A, B, C, D = f.truth["plane"]
        n = np.array([A, B, C])
        assert abs(np.linalg.norm(n) - 1) < 1e-6 and D > 0
        ground_px = sim.last[0].entity == 0
        z = sim.camera.depth_to_metres(f.depth)
        pts = sim.camera.backproject(z, mask=ground_px)
        resid = pts @ n + D
        zm = float(np.median(pts[:, 2]))
        sigma = 1.425e-3 * zm**2
        quant = 2.85e-3 * zm**2 / np.sqrt(12)
        assert abs(resid.mean()) < 0.5e-3
        assert resid.std() < 1.3 * np.hypot(sigma, quant)
        assert resid.std() > 0.7 * sigma  # the noise is really there
        # and it is the true ground: the normal matches the analytic slope
        nw = np.array([-0.05, 0.03, -1.0]) if ground is slope else np.array([0.0, 0.0, -1.0])
        nw /= np.linalg.norm(nw)
        nc = pose.R.T @ nw
        assert np.degrees(np.arccos(min(1.0, abs(nc @ n)))) < 0.1


def test_plane_on_bumpy_ground_is_the_best_fit_of_the_ground_in_view() -> None:
    ground = Ground(bumps=[Bump(x=0.2, y=0.1, sigma=0.3, amplitude=0.03)], texture="dirt", texel=0.004)
    sim = Simulator(make_scenario(straight_pipe_scene(ground=ground)), resolution=0.5, noise=False)
    f = sim.render(nadir_pose(sim, 0.0, 0.0, 1.0))
    n, D = np.array(f.truth["plane"][:3]), f.truth["plane"][3]
    pts = sim.camera.backproject(sim.last[0].depth, mask=sim.last[0].entity == 0)
    resid = pts @ n + D
    assert abs(resid.mean()) < 2e-4
    assert 0.002 < resid.std() < 0.03  # bumps are there, the plane is their least-squares fit


def test_intruder_bbox_covers_its_rendered_pixels(intruder_sim: Simulator) -> None:
    sim = intruder_sim
    f = sim.render(nadir_pose(sim, 0.05, 0.0, 1.0))
    rres = sim.last[1]
    labels = {o["id"]: o for o in f.truth["intruders"]}
    assert {o["class"] for o in labels.values()} >= {"car", "truck", "excavator", "person", "tree", "hose"}
    for obj in labels.values():
        ent = sim.world.entity_of_label(obj["id"])
        vs, us = np.nonzero(rres.entity == ent.index)
        u, v, w, h = obj["bbox"]
        assert len(us) == obj["pixels"] > 0
        assert us.min() == u and vs.min() == v and us.max() == u + w - 1 and vs.max() == v + h - 1
        assert obj["third_party"] == (obj["class"] in ("excavator", "truck", "car", "person"))


def test_in_row_and_distance_to_pipeline(intruder_sim: Simulator) -> None:
    f = intruder_sim.render(nadir_pose(intruder_sim, 0.05, 0.0, 1.0))
    by_class = {o["class"]: o for o in f.truth["intruders"]}
    car, truck = by_class["car"], by_class["truck"]
    assert car["in_row"] is True and car["distance_to_pipeline"] < 0.15
    assert truck["in_row"] is False and truck["distance_to_pipeline"] > 0.15
    # truck: 0.40 m from the centre line, half its width (1.25 m * 0.02) and wheels closer
    assert 0.33 < truck["distance_to_pipeline"] < 0.39
    assert by_class["person"]["in_row"] is True


def test_visible_fraction_unoccluded_half_out_and_hidden() -> None:
    car = make_object("car", 0.0, 0.0, yaw_deg=0.0, scale=S, rng=1)
    tree = make_object("tree", 0.5, 0.0, scale=S, rng=2, height=10.0, crown=3.0, conifer=False)
    car2 = make_object("car", 0.5, 0.0, yaw_deg=0.0, scale=S, rng=1)
    scene = Scene(objects=[car, tree, car2], bounds=(-1.5, 1.5, -1.5, 1.5))
    sim = Simulator(make_scenario(scene), resolution=0.5, noise=False)
    f = sim.render(nadir_pose(sim, 0.0, 0.0, 1.0))
    cars = [o for o in f.truth["intruders"] if o["class"] == "car"]
    assert len(cars) == 1 and cars[0]["visible"] > 0.97 and cars[0]["in_row"] is False
    assert cars[0]["distance_to_pipeline"] is None
    # move the camera so the first car sits on the image's bottom edge: about half is out
    vfov_half = sim.camera.rgb.height / 2 / sim.camera.rgb.fy  # visible is measured in the RGB image
    f = sim.render(nadir_pose(sim, vfov_half * 0.98, 0.0, 1.0))
    first = [o for o in f.truth["intruders"] if o["id"] == 0][0]
    assert 0.2 < first["visible"] < 0.8
    # the second car is under the tree's crown: mostly hidden
    f = sim.render(nadir_pose(sim, 0.5, 0.0, 1.0))
    hidden = [o for o in f.truth["intruders"] if o["id"] == 2]
    assert not hidden or hidden[0]["visible"] < 0.5


@pytest.mark.parametrize("name", ["flight5", "flight6"])
def test_intruder_flights_have_intruders_in_and_out_of_the_row(name: str) -> None:
    src = SimSource(name, frames=12, resolution=0.25)
    inside = outside = clutter = 0
    for f in src:
        for o in f.truth["intruders"]:
            if o["third_party"]:
                inside += o["in_row"]
                outside += not o["in_row"]
            else:
                clutter += 1
    assert inside > 0 and outside > 0 and clutter > 0


def test_pipe_on_posts_is_labelled_at_its_height() -> None:
    scene = Scene(pipelines=[Pipeline(route=[(-1.0, 0.0), (1.0, 0.0)], height=[0.04, 0.07])], bounds=(-1.5, 1.5, -1, 1))
    sim = Simulator(make_scenario(scene), resolution=0.5, noise=False)
    f = sim.render(nadir_pose(sim, 0.0, 0.0, 1.0))
    (seg,) = f.truth["segments"]
    assert abs(seg["height"] - 0.055) < 0.003
    assert get_scenario("flight3").mission_model().row_distance == 0.15
