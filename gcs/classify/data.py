"""Training and test data for the class cascades, rendered by the simulator (``onboard.sim``).

``python -m gcs.classify.data --out DIR [--class car ...] --n 1500 --seed 1 [--test 400]``

renders object regions the way the ground station sees them and writes

- ``DIR/train/`` the rendered regions (``rois.jsonl`` + PNGs, reusable), ``DIR/train-person/``
  extra person views (``--extra-person``), ``DIR/test/`` held-back regions from disjoint seeds
  (``--test`` per intruder class, plus the same share of others);
- ``DIR/<class>/pos.npy``: canonical positive windows ``(N, H, W)`` uint8 of that class;
- ``DIR/<class>/neg.npy``: run-time search images ``(M, h, w)`` of every other region (other
  intruder classes, clutter, pipe, bare ground), both 180-degree orientations, for mining.

A region is what ``gcs.detect`` hands the classifier: the object's RGB box (from its pixels,
0.5-99.5 percentiles) padded by ``max(2, size // 8)`` each side. Views vary as the flights do:
1:50 rig objects at 0.9-1.35 m or full-size objects at 42-62 m (same pixel sizes), camera
roll/pitch up to ~9 degrees, any heading, the object anywhere in the 640x480 frame, random
sun, exposure and sensor noise, grass/dirt/gravel ground, neighbouring objects and pipeline.
Each positive region gives crops through both orientation paths of the run time (the depth
mask's moments, and the rectangle fit without a mask) with small angle/shift/scale jitter.
"""

from __future__ import annotations

import argparse
import json
import logging
import math
import sys
import time
from collections.abc import Sequence
from concurrent.futures import ProcessPoolExecutor
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import cv2
import numpy as np

from gcs.classify.canonical import (
    Axes,
    axes_from_image,
    canonical_crop,
    detector_pad,
    mask_axes,
    search_images,
    to_gray,
)
from gcs.classify.classes import CLASS_NAMES, ClassSpec, class_spec

__all__ = [
    "RoiSample",
    "render_scene_rois",
    "render_rois",
    "write_roi_set",
    "read_roi_set",
    "positive_windows",
    "negative_images",
    "main",
]

log = logging.getLogger(__name__)

INTRUDERS: tuple[str, ...] = ("excavator", "truck", "car", "person")
CLUTTER: tuple[str, ...] = ("building", "tree", "wall", "hose")
#: typical full-size length of each kind (metres): sets the rendered sub-window
_LENGTH = {"excavator": 9.5, "truck": 10.0, "car": 4.6, "person": 0.7, "building": 14.0, "tree": 8.0,
           "wall": 8.0, "hose": 12.0}
_R_CAM_BODY = np.array([[0.0, -1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0]])
_RGB = (640, 480, 525.0, 525.0, 319.5, 239.5)


@dataclass
class RoiSample:
    """One object region as the ground station crops it.

    ``bgr``: the padded box (uint8 BGR); ``mask``: the object's own pixels in it (bool);
    ``forward``: image angle (radians, x towards y) of the object's front, None when it has
    none (clutter, pipe, ground); ``meta``: how it was rendered.
    """

    kind: str
    bgr: np.ndarray
    mask: np.ndarray
    forward: float | None = None
    meta: dict = field(default_factory=dict)


# ------------------------------------------------------------------ rendering
def _camera_pose(target: np.ndarray, uv: tuple[float, float], alt: float, roll: float, pitch: float, yaw: float):
    from onboard.geometry import Pose, rotation_rpy

    R = rotation_rpy(roll, pitch, yaw) @ _R_CAM_BODY
    fx, fy, cx, cy = _RGB[2:]
    d = R @ np.array([(uv[0] - cx) / fx, (uv[1] - cy) / fy, 1.0])
    t = alt / d[2]
    return Pose.from_matrix(R, target - t * d)


def _roi_box(mask: np.ndarray) -> tuple[int, int, int, int] | None:
    ys, xs = np.nonzero(mask)
    if len(xs) == 0:
        return None
    u0, u1 = np.percentile(xs, [0.5, 99.5])
    v0, v1 = np.percentile(ys, [0.5, 99.5])
    u0, v0 = int(math.floor(u0)), int(math.floor(v0))
    u1, v1 = int(math.ceil(u1)), int(math.ceil(v1))
    bw, bh = u1 - u0 + 1, v1 - v0 + 1
    pu, pv = detector_pad(bw), detector_pad(bh)
    h, w = mask.shape
    return max(0, u0 - pu), max(0, v0 - pv), min(w, u1 + pu + 1), min(h, v1 + pv + 1)


def render_scene_rois(seed: int, index: int, per_kind: int = 3, n_clutter: int = 6, n_extra: int = 3,
                      focus: str | None = None) -> list[RoiSample]:
    """All regions of one random scene: ``per_kind`` objects of every intruder class,
    ``n_clutter`` clutter objects, and ``n_extra`` pipe or bare-ground regions. With
    ``focus`` (an intruder class) the scene holds ``3 * per_kind`` objects of that class
    instead of all four, plus the clutter (its own random stream: extra training views).

    Deterministic in ``(seed, index, focus)`` up to the renderer's floating-point round-off
    (the helpers draw from the one ``rng`` in a fixed order).
    """
    from onboard.sim.render import Renderer
    from onboard.sim.world import compile_scene

    rng = np.random.default_rng([seed, index, 31337] + ([] if focus is None else [1 + INTRUDERS.index(focus)]))
    full = rng.random() < 0.25
    scale = 1.0 if full else 0.02
    intruders = INTRUDERS if focus is None else (focus,) * 3
    scene, extent = _random_scene(rng, index, seed, scale, intruders, per_kind, n_clutter)
    world = compile_scene(scene)
    viewer = _SceneViewer(Renderer(world), rng, (42.0, 62.0) if full else (0.9, 1.35))
    out = [r for j, obj in enumerate(scene.objects) if (r := _object_sample(viewer, world, obj, j, index, scale))]
    for _ in range(n_extra):
        extra = _extra_sample(viewer, world, scene.pipelines, extent, index, scale)
        if extra is not None:
            out.append(extra)
    return out


def _random_scene(rng: np.random.Generator, index: int, seed: int, scale: float, intruders: Sequence[str],
                  per_kind: int, n_clutter: int) -> tuple[Any, float]:
    """The scene (objects on a jittered grid 16 full-size metres apart, maybe a pipe) and its extent, m."""
    from onboard.sim.objects import make_object
    from onboard.sim.scene import Ground, Lighting, Pipeline, Scene

    kinds = [k for k in intruders for _ in range(per_kind)] + list(rng.choice(CLUTTER, n_clutter))
    rng.shuffle(kinds)
    spacing = 16.0 * scale
    ncol = int(math.ceil(math.sqrt(len(kinds))))
    objs = []
    for i, k in enumerate(kinds):
        r, c = divmod(i, ncol)
        x = (r + rng.uniform(-0.2, 0.2)) * spacing
        y = (c + rng.uniform(-0.2, 0.2)) * spacing
        objs.append(make_object(str(k), x, y, scale=scale, rng=rng, scale_jitter=0.08))
        objs[-1].id = i
    extent = ncol * spacing
    pipes = []
    if rng.random() < 0.6:
        a = rng.uniform(0, math.pi)
        half = 0.7 * extent * np.array([math.cos(a), math.sin(a)])
        centre = np.array([extent / 2, extent / 2])
        pipes.append(Pipeline(route=[tuple(centre + half), tuple(centre - half)], diameter=0.6 * scale,
                              height=2.5 * scale, post_spacing=12.5 * scale, post_diameter=0.3 * scale))
    margin = 1.0 * spacing
    full = scale == 1.0
    ground = Ground(texture=str(rng.choice(["grass", "dirt", "gravel", "mixed"])), seed=int(rng.integers(1 << 30)),
                    texel=0.06 if full else 0.002, patch_size=float(rng.uniform(15, 35) if full else rng.uniform(0.3, 0.8)),
                    slope_north=float(rng.normal(0, 0.02)), slope_east=float(rng.normal(0, 0.02)))
    light = Lighting(sun_azimuth_deg=float(rng.uniform(0, 360)), sun_elevation_deg=float(rng.uniform(35, 75)),
                     ambient=float(rng.uniform(0.3, 0.5)), diffuse=float(rng.uniform(0.55, 0.85)),
                     exposure=float(rng.uniform(0.85, 1.12)), rgb_noise=float(rng.uniform(1.0, 3.0)))
    scene = Scene(name=f"cascade-{seed}-{index}", ground=ground, pipelines=pipes, objects=objs, lighting=light,
                  bounds=(-margin, extent + margin, -margin, extent + margin))
    return scene, extent


@dataclass
class _SceneViewer:
    """Renders square RGB views of a scene point from random altitudes, attitudes and image positions."""

    renderer: Any
    rng: np.random.Generator
    alt_range: tuple[float, float]

    def view(self, target: np.ndarray, size_px: float) -> tuple[Any, Any, Any, float]:
        """``(render result, camera pose, intrinsics, altitude m)`` of a view centred near ``target``."""
        rng, fx = self.rng, _RGB[2]
        alt = float(rng.uniform(*self.alt_range))
        roll, pitch = (float(np.clip(rng.normal(0, 0.07), -0.16, 0.16)) for _ in range(2))
        yaw = float(rng.uniform(-math.pi, math.pi))
        S = int(np.clip(2.0 * size_px + 24, 40, 420))
        u = float(rng.uniform(S / 2, _RGB[0] - S / 2)) if _RGB[0] > S else _RGB[0] / 2
        v = float(rng.uniform(S / 2, _RGB[1] - S / 2)) if _RGB[1] > S else _RGB[1] / 2
        pose = _camera_pose(target, (u, v), alt, roll, pitch, yaw)
        u0, v0 = int(round(u - S / 2)), int(round(v - S / 2))
        from onboard.camera import Intrinsics

        intr = Intrinsics(S, S, fx, fx, _RGB[4] - u0, _RGB[5] - v0)
        res = self.renderer.render(pose, intr, shade=True, rng=rng, exposure=float(rng.uniform(0.95, 1.05)))
        return res, pose, intr, alt


def _object_sample(viewer: _SceneViewer, world: Any, obj: Any, j: int, index: int, scale: float) -> RoiSample | None:
    """The region of object ``j`` in a random view; None when cut by the border or mostly hidden."""
    e = 1 + len(world.pipes) + j
    size_px = _LENGTH[obj.kind] * obj.scale * _RGB[2] / (viewer.alt_range[0] * 0.95)
    res, pose, intr, alt = viewer.view(world.entities[e].center, size_px)
    mask = res.entity == e
    box = _roi_box(mask)
    if box is None:
        return None
    x0, y0, x1, y1 = box
    intruder = obj.kind in INTRUDERS
    touches = mask[0].any() or mask[-1].any() or mask[:, 0].any() or mask[:, -1].any()
    if intruder and touches:
        return None
    meta: dict[str, Any] = {"scene": index, "alt": round(alt, 3), "scale": scale, "pixels": int(mask.sum())}
    forward = None
    if intruder:
        sil = viewer.renderer.silhouette_pixels(e, pose, intr)
        vis = float(mask.sum() / sil) if np.isfinite(sil) and sil > 0 else 1.0
        if vis < 0.85:
            return None
        meta["visible"] = round(vis, 3)
        psi = math.radians(obj.yaw_deg + (obj.params.get("swing_deg", 0.0) if obj.kind == "excavator" else 0.0))
        fw = pose.R.T @ np.array([math.cos(psi), math.sin(psi), 0.0])
        forward = math.atan2(fw[1], fw[0])
    return RoiSample(obj.kind, res.bgr[y0:y1, x0:x1].copy(), mask[y0:y1, x0:x1].copy(), forward, meta)


def _extra_sample(viewer: _SceneViewer, world: Any, pipes: list, extent: float, index: int,
                  scale: float) -> RoiSample | None:
    """A region of pipe with its posts (60 % when there is a pipe) or of bare ground, padded as the detector pads."""
    rng = viewer.rng
    size = float(rng.uniform(10, 70))
    if pipes and rng.random() < 0.6:
        f = rng.uniform(0.15, 0.85)
        pt = np.array([*(np.asarray(pipes[0].route[0]) * (1 - f) + np.asarray(pipes[0].route[1]) * f), 0.0])
        pt[2] = -float(world.ground.height(pt[0], pt[1])) - 2.5 * scale
        res, _, _, alt = viewer.view(pt, size)
        kind, m = "pipe", res.entity == 1
    else:
        pt = np.array([rng.uniform(0, extent), rng.uniform(0, extent), 0.0])
        pt[2] = -float(world.ground.height(pt[0], pt[1]))
        res, _, _, alt = viewer.view(pt, size)
        kind, m = "ground", np.zeros(res.entity.shape, bool)
    S = res.entity.shape[0]
    bw, bh = int(size * rng.uniform(0.6, 1.0)), int(size * rng.uniform(0.3, 1.0))
    bw, bh = max(4, min(bw, S - 8)), max(4, min(bh, S - 8))
    x0, y0 = (S - bw) // 2 + int(rng.integers(-3, 4)), (S - bh) // 2 + int(rng.integers(-3, 4))
    sub = m[y0 : y0 + bh, x0 : x0 + bw]
    if kind == "pipe" and not sub.any():
        return None
    if kind == "ground":
        yy, xx = np.mgrid[0:bh, 0:bw]
        sub = ((xx + 0.5 - bw / 2) / (bw / 2)) ** 2 + ((yy + 0.5 - bh / 2) / (bh / 2)) ** 2 <= 1.0
    pu, pv = detector_pad(bw), detector_pad(bh)
    X0, Y0, X1, Y1 = max(0, x0 - pu), max(0, y0 - pv), min(S, x0 + bw + pu), min(S, y0 + bh + pv)
    full_mask = np.zeros(res.entity.shape, bool)
    full_mask[y0 : y0 + bh, x0 : x0 + bw] = sub
    return RoiSample(kind, res.bgr[Y0:Y1, X0:X1].copy(), full_mask[Y0:Y1, X0:X1].copy(), None,
                     {"scene": index, "alt": round(alt, 3), "scale": scale})


def _render_job(args: tuple[int, int, str | None]) -> list[RoiSample]:
    seed, index, focus = args
    if focus is None:
        return render_scene_rois(seed, index)
    return render_scene_rois(seed, index, n_clutter=4, n_extra=0, focus=focus)


def render_rois(n_per_class: int, seed: int, *, jobs: int = 2, progress: bool = True,
                focus: str | None = None) -> list[RoiSample]:
    """Regions of ``n_per_class / 3`` scenes: ~``n_per_class`` per intruder class (three per
    scene, a few lost to occlusion), twice as many clutter, and pipe or ground regions; with
    ``focus``, ~``n_per_class`` regions of that class from ``n_per_class / 9`` scenes."""
    n_scenes = int(math.ceil(n_per_class / (3 if focus is None else 9)))
    tasks = [(seed, i, focus) for i in range(n_scenes)]
    out: list[RoiSample] = []
    bar = None
    if progress:
        try:
            from tqdm import tqdm

            bar = tqdm(total=n_scenes, desc="rendering scenes", leave=False, dynamic_ncols=True)
        except ImportError:  # pragma: no cover
            bar = None
    t0 = time.perf_counter()
    if jobs > 1:
        with ProcessPoolExecutor(jobs) as ex:
            for rois in ex.map(_render_job, tasks, chunksize=4):
                out += rois
                if bar:
                    bar.update(1)
    else:
        for t in tasks:
            out += _render_job(t)
            if bar:
                bar.update(1)
    if bar:
        bar.close()
    log.info("rendered %d regions from %d scenes in %.0f s", len(out), n_scenes, time.perf_counter() - t0)
    return out


# ------------------------------------------------------------------ storage
def write_roi_set(directory: str | Path, rois: list[RoiSample]) -> Path:
    """``DIR/rois.jsonl`` + ``DIR/rois/NNNNNN.png`` (BGR) and ``NNNNNN_mask.png`` (0/255)."""
    d = Path(directory)
    (d / "rois").mkdir(parents=True, exist_ok=True)
    lines = []
    for i, r in enumerate(rois):
        f, fm = f"rois/{i:06d}.png", f"rois/{i:06d}_mask.png"
        cv2.imwrite(str(d / f), r.bgr)
        cv2.imwrite(str(d / fm), r.mask.astype(np.uint8) * 255)
        lines.append(json.dumps({"file": f, "mask": fm, "kind": r.kind,
                                 "forward": None if r.forward is None else round(r.forward, 5), "meta": r.meta}))
    (d / "rois.jsonl").write_text("\n".join(lines) + "\n")
    return d


def read_roi_set(directory: str | Path) -> list[RoiSample]:
    """Read a region set written by :func:`write_roi_set`; raises ValueError naming the file."""
    d = Path(directory)
    index = d / "rois.jsonl"
    try:
        text = index.read_text()
    except OSError as exc:
        raise ValueError(f"{index}: cannot read region index ({exc.strerror or exc})") from exc
    out = []
    for lineno, line in enumerate(text.splitlines(), 1):
        if not line.strip():
            continue
        try:
            rec = json.loads(line)
            kind, f, fm = rec["kind"], rec["file"], rec["mask"]
        except (ValueError, KeyError) as exc:
            raise ValueError(f"{index}:{lineno}: malformed region record") from exc
        bgr = cv2.imread(str(d / f), cv2.IMREAD_COLOR)
        m = cv2.imread(str(d / fm), cv2.IMREAD_GRAYSCALE)
        if bgr is None or m is None or m.shape != bgr.shape[:2]:
            raise ValueError(f"{d / f}: missing or unreadable region image or mask")
        out.append(RoiSample(kind, bgr, m > 127, rec.get("forward"), rec.get("meta", {})))
    return out


# ------------------------------------------------------------------ crops
def _flip_for(axes: Axes, forward: float, spec: ClassSpec) -> bool:
    """Whether the canonical crop must be turned 180 degrees to put the front at ``spec.forward``."""
    d = forward - axes.angle
    fx, fy = math.cos(d), math.sin(d)
    return fx * spec.forward[0] + fy * spec.forward[1] < 0


def _jitter_mask(mask: np.ndarray, rng: np.random.Generator) -> np.ndarray:
    """A depth blob is not the exact silhouette: grow or shrink it by a pixel at random."""
    r = rng.random()
    if r < 0.4 or mask.sum() < 30:
        return mask
    op = cv2.dilate if r < 0.7 else cv2.erode
    return op(mask.astype(np.uint8), np.ones((3, 3), np.uint8)).astype(bool)


def _roi_axes(roi: RoiSample, use_mask: bool, rng: np.random.Generator) -> Axes | None:
    try:
        if use_mask:
            m = _jitter_mask(roi.mask, rng)
            return mask_axes(m if m.any() else roi.mask)
        return axes_from_image(roi.bgr)
    except ValueError:
        return None


def positive_windows(rois: list[RoiSample], spec: ClassSpec, rng: np.random.Generator, *, per_path: int = 2) -> np.ndarray:
    """Canonical training windows ``(N, H, W)`` uint8 of the regions of ``spec``'s class."""
    crop = spec.crop
    out = []
    for roi in rois:
        if roi.kind != spec.name or roi.forward is None:
            continue
        gray = to_gray(roi.bgr)
        for use_mask in (True, False):
            axes = _roi_axes(roi, use_mask, rng)
            if axes is None:
                continue
            flip = _flip_for(axes, roi.forward, spec)
            for _ in range(per_path):
                out.append(canonical_crop(
                    gray, axes, crop, flip=flip,
                    box_scale=float(rng.uniform(0.93, 1.07)),
                    d_angle=float(rng.normal(0, math.radians(3.0))),
                    d_shift=(float(rng.normal(0, 0.025)), float(rng.normal(0, 0.04))),
                ))
    if not out:
        raise ValueError(f"no regions of class {spec.name!r}")
    return np.stack(out).astype(np.uint8)


def negative_images(rois: list[RoiSample], spec: ClassSpec, rng: np.random.Generator) -> np.ndarray:
    """Run-time search images ``(M, h, w)`` of every region not of ``spec``'s class:
    both orientations through both orientation paths (mask and rectangle fit), for the
    regions the class is consulted on at all (its size prior, ``ClassSpec.size_px``)."""
    out = []
    for roi in rois:
        if roi.kind == spec.name:
            continue
        gray = to_gray(roi.bgr)
        for use_mask in (True, False):
            axes = _roi_axes(roi, use_mask, rng)
            if axes is None or not spec.in_range(axes.length):
                continue
            out += search_images(gray, axes, spec.crop)
    if not out:
        raise ValueError(f"no negative regions for class {spec.name!r}")
    return np.stack(out).astype(np.uint8)


# ------------------------------------------------------------------ command line
def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog="python -m gcs.classify.data",
                                 description="render training/test data for the class cascades")
    ap.add_argument("--out", required=True, type=Path, help="output directory")
    ap.add_argument("--class", dest="classes", action="append", choices=CLASS_NAMES,
                    help="class to write a training set for (repeatable; default: all four)")
    ap.add_argument("--n", type=int, default=1500, help="regions per intruder class (training)")
    ap.add_argument("--test", type=int, default=0, help="held-back regions per intruder class (0 = none)")
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--extra-person", type=int, default=3000,
                    help="extra person views for the person positives (tiny objects need more samples)")
    ap.add_argument("--jobs", type=int, default=2, help="rendering processes")
    ap.add_argument("--reuse", action="store_true", help="reuse OUT/train and OUT/test when present")
    a = ap.parse_args(argv)
    logging.basicConfig(level=logging.INFO, format="%(asctime)s %(levelname)s %(name)s: %(message)s")
    if a.n <= 0 or a.test < 0:
        ap.error("--n must be > 0 and --test >= 0")
    classes = a.classes or list(CLASS_NAMES)
    try:
        train_dir = a.out / "train"
        if a.reuse and (train_dir / "rois.jsonl").exists():
            rois = read_roi_set(train_dir)
        else:
            rois = render_rois(a.n, a.seed, jobs=a.jobs)
            write_roi_set(train_dir, rois)
        counts: dict[str, int] = {}
        for r in rois:
            counts[r.kind] = counts.get(r.kind, 0) + 1
        log.info("training regions: %s", ", ".join(f"{k} {v}" for k, v in sorted(counts.items())))
        extra: list[RoiSample] = []
        if "person" in classes and a.extra_person > 0:
            extra_dir = a.out / "train-person"
            if a.reuse and (extra_dir / "rois.jsonl").exists():
                extra = read_roi_set(extra_dir)
            else:
                extra = render_rois(a.extra_person, a.seed, jobs=a.jobs, focus="person")
                write_roi_set(extra_dir, extra)
        for cls in classes:
            spec = class_spec(cls)
            rng = np.random.default_rng([a.seed, CLASS_NAMES.index(cls), 99])
            d = a.out / cls
            d.mkdir(parents=True, exist_ok=True)
            pos = positive_windows(rois + (extra if cls == "person" else []), spec, rng)
            neg = negative_images(rois, spec, rng)
            np.save(d / "pos.npy", pos)
            np.save(d / "neg.npy", neg)
            log.info("%s: %d positive windows %dx%d, %d negative search images %dx%d", cls, len(pos),
                     spec.crop.width, spec.crop.height, len(neg), neg.shape[2], neg.shape[1])
        if a.test:
            test_dir = a.out / "test"
            if not (a.reuse and (test_dir / "rois.jsonl").exists()):
                test = render_rois(a.test, a.seed + 10_007, jobs=a.jobs)
                write_roi_set(test_dir, test)
    except (ValueError, OSError) as exc:
        print(f"gcs.classify.data: {exc}", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
