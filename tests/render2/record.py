"""Write a second-renderer flight in the dataset format of ``docs/rgbd-dataset.md``.

    python -m tests.render2 record --seed S --out DIR [--flight KIND] [--frames N] [--profile NAME]
    python -m tests.render2 suite --out DIR [--seed S] [--frames N]
    python -m tests.render2 score FLIGHT [FLIGHT ...] [--truth-pipeline]

``suite`` records every flight kind with every profile into ``DIR/render2-PROFILE-KIND``.
Besides the spec's files each flight has ``render2.json``: the generator, flight kind, seed,
profile and noise parameters (what was drawn, for a reader who wants to bin results).
"""

from __future__ import annotations

import argparse
import json
import logging
import time
from pathlib import Path
from typing import Any

import cv2
import numpy as np

from tests.render2 import labels, noise
from tests.render2.camera import PROFILES, Profile, quaternion_xyzw
from tests.render2.render import GroundTexture, camera_pose, render_depth, render_rgb
from tests.render2.scene import FLIGHTS, Flight, flight_scene

__all__ = ["MISSION", "main", "record", "record_flight"]

log = logging.getLogger("tests.render2")

#: The thesis test rig (docs/rgbd-dataset.md defaults).
MISSION: dict[str, Any] = {"pipe_diameter": 0.012, "pipe_max_height": 0.08, "row_distance": 0.15,
                           "min_visible_length": 0.3, "scale": "test-rig 1:50"}
RGB_DELAY = 0.004  # the colour frame is stamped 4 ms after the depth frame (associated within 0.02 s)


def _write_json(path: Path, obj: Any) -> None:
    path.write_text(json.dumps(obj, indent=2) + "\n")


def record_flight(flight: Flight, profile: Profile, out: Path, seed: int, jpeg: bool = False) -> Path:
    """Render every frame of ``flight`` with ``profile`` into the flight directory ``out``
    (colour as JPEG, quality 92, with ``jpeg``: a tenth of the PNG's size, for checked-in data)."""
    out.mkdir(parents=True, exist_ok=True)
    (out / "depth").mkdir(exist_ok=True)
    (out / "rgb").mkdir(exist_ok=True)
    _write_json(out / "camera.json", profile.camera_json())
    _write_json(out / "mission.json", MISSION)
    _write_json(out / "render2.json", {"generator": "tests.render2", "flight": flight.name, "seed": seed,
                                       "profile": profile.name, "noise": profile.noise, "params": profile.params,
                                       "frames": len(flight.positions), **flight.notes})
    rng = np.random.default_rng([seed, 7])
    texture = GroundTexture(np.random.default_rng([seed, 11]))
    distances = {o.id: labels.footprint_distance(o, flight.scene) for o in flight.scene.objects}
    depth_lines, rgb_lines, gt_lines, label_lines = [], [], [], []
    t0 = time.perf_counter()
    for i, (pos, rpy) in enumerate(zip(flight.positions, flight.rpy, strict=True)):
        t = i / flight.fps
        pose = camera_pose(pos, rpy)
        clean = render_depth(flight.scene, pose, profile)
        z = noise.apply(profile, clean.z, clean.emitter_visible, clean.cos_incidence, rng)
        name = f"{t:.6f}.png"
        cv2.imwrite(str(out / "depth" / name), noise.encode(z, profile.depth_scale))
        bgr, rgb_ids = render_rgb(flight.scene, pose, profile, rng, texture)
        rgb_name = f"{t + RGB_DELAY:.6f}.{'jpg' if jpeg else 'png'}"
        cv2.imwrite(str(out / "rgb" / rgb_name), bgr, [cv2.IMWRITE_JPEG_QUALITY, 92] if jpeg else [])
        depth_lines.append(f"{t:.6f} depth/{name}")
        rgb_lines.append(f"{t + RGB_DELAY:.6f} rgb/{rgb_name}")
        q = quaternion_xyzw(pose.R)
        gt_lines.append(" ".join(f"{v:.6f}" for v in (t, *pose.t, *q)))
        lab = labels.frame_labels(flight, i, t, pose, profile, clean, rgb_ids, MISSION, distances)
        lab["vehicle"] = {"position": np.round(pos, 5).tolist(), "rpy_deg": np.round(np.degrees(rpy), 3).tolist()}
        label_lines.append(json.dumps(lab))
    (out / "depth.txt").write_text("# depth maps\n# timestamp filename\n" + "\n".join(depth_lines) + "\n")
    (out / "rgb.txt").write_text("# color images\n# timestamp filename\n" + "\n".join(rgb_lines) + "\n")
    (out / "groundtruth.txt").write_text("# ground truth trajectory of the depth camera (world NED)\n"
                                         "# timestamp tx ty tz qx qy qz qw\n" + "\n".join(gt_lines) + "\n")
    (out / "labels.jsonl").write_text("\n".join(label_lines) + "\n")
    log.info("%s: %d frames (%s, %s) in %.1f s", out, len(flight.positions), flight.name, profile.name,
             time.perf_counter() - t0)
    return out


def record(kind: str, seed: int, out: Path, frames: int, profile: str, jpeg: bool = False) -> Path:
    """Build flight ``kind`` with ``seed`` and record it with sensor ``profile`` into ``out``."""
    if profile not in PROFILES:
        raise ValueError(f"unknown profile {profile!r} (one of {', '.join(PROFILES)})")
    return record_flight(flight_scene(kind, seed, frames), PROFILES[profile], Path(out), seed, jpeg)


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog="python -m tests.render2",
                                 description="Second, independent RGB-D renderer (Open3D ray casting) for tests.")
    sub = ap.add_subparsers(dest="cmd", required=True)
    rec = sub.add_parser("record", help="record one flight")
    rec.add_argument("--out", type=Path, required=True, help="flight directory to write")
    rec.add_argument("--flight", default="bend", choices=sorted(FLIGHTS), help="flight kind (default bend)")
    rec.add_argument("--profile", default="kinect", choices=sorted(PROFILES), help="sensor profile (default kinect)")
    suite = sub.add_parser("suite", help="record every flight kind with every profile")
    suite.add_argument("--out", type=Path, required=True, help="directory for the render2-PROFILE-KIND flights")
    suite.add_argument("--profile", action="append", choices=sorted(PROFILES), help="profiles (default: all)")
    score = sub.add_parser("score", help="score the onboard and ground-station detectors on recorded flights")
    score.add_argument("flights", nargs="+", type=Path, help="flight directories (pooled per sensor profile)")
    score.add_argument("--truth-pipeline", action="store_true", help="gcs detect gets the labelled pipeline")
    score.add_argument("--workdir", type=Path, default=Path("var/render2-score"), help="detections go here")
    for p in (rec, suite):
        p.add_argument("--seed", type=int, default=1, help="scene / trajectory / noise seed (default 1)")
        p.add_argument("--frames", type=int, default=30, help="frames per flight (default 30)")
        p.add_argument("--jpeg", action="store_true", help="colour images as JPEG (default PNG)")
        p.add_argument("-q", "--quiet", action="store_true")
    args = ap.parse_args(argv)
    logging.basicConfig(level=logging.WARNING if getattr(args, "quiet", False) else logging.INFO, format="%(message)s")
    if args.cmd == "score":
        from tests.render2.score import main as score_main

        return score_main(args.flights, args.truth_pipeline, args.workdir)
    if args.frames < 1:
        ap.error("--frames must be at least 1")
    if args.cmd == "record":
        record(args.flight, args.seed, args.out, args.frames, args.profile, args.jpeg)
    else:
        for prof in args.profile or sorted(PROFILES):
            for kind in FLIGHTS:
                record(kind, args.seed, args.out / f"render2-{prof}-{kind}", args.frames, prof, args.jpeg)
    return 0
