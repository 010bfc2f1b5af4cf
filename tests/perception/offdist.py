"""Off-distribution frames for the depth detector: other cameras, depth scales, edge models, baits.

Each seed draws, independently of the project's simulator (the scene comes from
:mod:`synthscene`, an analytic ray-caster of its own):

- camera: fx 450-650 px, 320x240 / 640x480 / 848x480 / 1280x720, principal point offset up to
  +-4 % of the image, depth scale 1000 or 5000 units/m;
- sensor: structured light or active stereo (correlated noise), edge shift -1..+2 px, edge blur
  0-1.5 px, half-pixel ray convention, holes;
- scene: altitude 0.8-1.3 m, attitude +-8 deg, ground slope 0-10 deg, bumps up to 2 cm, a pipe
  (axis 3-7 cm above the ground, within ``mission.json``'s 8 cm top) with a bend of 0-90 deg, or
  none (40 % of the frames), and baits: a hose lying on the ground, a curb, a low wall, a
  building edge, in any frame.

``python tests/perception/offdist.py --seeds 0:200 --out var/offdist`` renders and caches the
frames (``.npz``); ``--score`` runs the detector on the cache and prints sensitivity,
specificity and endpoint errors per factor bin (the rejection reasons of the misses with
``--reasons``).
"""

from __future__ import annotations

import argparse
import json
import logging
import math
import sys
from collections import Counter, defaultdict
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
from synthscene import Box, Bump, EdgeModel, Pipe, Scene, camera_pose, render  # noqa: E402

from onboard.camera import CameraModel, DepthIntrinsics, Intrinsics  # noqa: E402
from onboard.mission import Mission  # noqa: E402

log = logging.getLogger("offdist")

RESOLUTIONS = ((320, 240), (640, 480), (848, 480), (1280, 720))


def draw(seed: int) -> dict:
    """The factors of one frame (JSON-able)."""
    g = np.random.default_rng(1000 + seed)
    w, h = RESOLUTIONS[int(g.integers(len(RESOLUTIONS)))]
    f = dict(
        seed=seed, width=w, height=h, fx=float(g.uniform(450, 650)),
        cx_off=float(g.uniform(-0.04, 0.04)), cy_off=float(g.uniform(-0.04, 0.04)),
        depth_scale=float(g.choice([1000.0, 5000.0])), stereo=bool(g.random() < 0.5),
        subpixel=float(g.uniform(0.05, 0.1)), shift=int(g.integers(-1, 3)), blur=float(g.choice([0.0, 0.7, 1.5])),
        half_pixel=bool(g.random() < 0.3), holes=float(g.choice([0.0, 0.02, 0.05])),
        alt=float(g.uniform(0.8, 1.3)), roll=float(g.uniform(-8, 8)), pitch=float(g.uniform(-8, 8)),
        yaw=float(g.uniform(-math.pi, math.pi)), slope=float(g.uniform(0, 10)), bumps=float(g.uniform(0, 0.02)),
        pipe=bool(g.random() < 0.6), pipe_h=float(g.uniform(0.03, 0.07)), bend=float(g.uniform(0, 90)),
        bend_at=float(g.uniform(-0.15, 0.15)), offset=float(g.uniform(-0.08, 0.08)),
        baits=[str(b) for b in g.choice(["hose", "curb", "wall", "building", "hose2"], int(g.integers(0, 4)),
                                         replace=False)],
        bait_seed=int(g.integers(1 << 30)),
    )
    return f


def camera_of(f: dict) -> CameraModel:
    w, h = f["width"], f["height"]
    cx, cy = (w - 1) / 2 + f["cx_off"] * w, (h - 1) / 2 + f["cy_off"] * h
    return CameraModel(depth=DepthIntrinsics(w, h, f["fx"], f["fx"], cx, cy, f["depth_scale"], 0.2, 6.0),
                       rgb=Intrinsics(w, h, f["fx"], f["fx"], cx, cy))


def scene_of(f: dict) -> Scene:
    g = np.random.default_rng(f["bait_seed"])
    pipes, boxes = [], []
    if f["pipe"]:
        a = math.radians(f["bend"])
        k = f["bend_at"]
        pts = [(-1.5, f["offset"]), (k, f["offset"]), (k + 1.5 * math.cos(a), f["offset"] + 1.5 * math.sin(a))]
        pipes.append(Pipe(pts, height=f["pipe_h"]))
    for b in f["baits"]:
        yaw = float(g.uniform(-0.4, 0.4))
        y = float(g.choice([-1, 1]) * g.uniform(0.12, 0.3))
        x = float(g.uniform(-0.2, 0.2))
        c, s = math.cos(yaw), math.sin(yaw)
        if b in ("hose", "hose2"):
            dia = float(g.uniform(0.008, 0.016))
            pipes.append(Pipe([(x - 0.6 * c, y - 0.6 * s), (x + 0.6 * c, y + 0.6 * s)], diameter=dia, lying=True))
        elif b == "curb":
            boxes.append(Box((x, y), (1.2, float(g.uniform(0.008, 0.03)), float(g.uniform(0.01, 0.04))), yaw))
        elif b == "wall":
            boxes.append(Box((x, y), (1.0, float(g.uniform(0.02, 0.04)), float(g.uniform(0.03, 0.08))), yaw))
        else:
            boxes.append(Box((x, y + math.copysign(0.25, y)), (0.8, 0.5, float(g.uniform(0.1, 0.4))), yaw))
    bumps = [Bump((float(g.uniform(-0.5, 0.5)), float(g.uniform(-0.4, 0.4))), float(g.choice([-1, 1]) * f["bumps"]),
                  float(g.uniform(0.08, 0.2))) for _ in range(4)]
    return Scene(pipes=pipes, boxes=boxes, slope=math.radians(f["slope"]), bumps=bumps)


def render_frame(f: dict):
    cam = camera_of(f)
    em = EdgeModel(shift_px=f["shift"], blur_px=f["blur"], stereo=f["stereo"], subpixel=f["subpixel"],
                   half_pixel=f["half_pixel"])
    pose = camera_pose((0.0, 0.0, f["alt"]), yaw=f["yaw"], roll=math.radians(f["roll"]),
                       pitch=math.radians(f["pitch"]))
    return cam, render(scene_of(f), pose, cam, holes=f["holes"], seed=f["seed"], rgb=False, edges=em)


def bins(f: dict) -> list[str]:
    """The factor bins a frame falls in."""
    return [f"res={f['width']}x{f['height']}", f"fx={'450-550' if f['fx'] < 550 else '550-650'}",
            f"scale={int(f['depth_scale'])}", f"noise={'stereo' if f['stereo'] else 'sl'}", f"shift={f['shift']}",
            f"blur={f['blur']}", f"halfpx={f['half_pixel']}", f"holes={f['holes']}",
            f"slope={'0-5' if f['slope'] < 5 else '5-10'}", f"bend={'<30' if f['bend'] < 30 else '30-90'}",
            f"baits={len(f['baits'])}", f"alt={'<1.05' if f['alt'] < 1.05 else '>=1.05'}"]


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--seeds", default="0:100", help="A:B range of seeds")
    ap.add_argument("--out", type=Path, default=Path("var/offdist"))
    ap.add_argument("--score", action="store_true")
    ap.add_argument("--reasons", action="store_true")
    ap.add_argument("--param", action="append", default=[], help="detector parameter KEY=VALUE")
    args = ap.parse_args(argv)
    logging.basicConfig(level=logging.INFO, format="%(message)s")
    a, b = (int(v) for v in args.seeds.split(":"))
    args.out.mkdir(parents=True, exist_ok=True)
    if not args.score:
        for seed in range(a, b):
            p = args.out / f"{seed:05d}.npz"
            if p.exists():
                continue
            f = draw(seed)
            cam, r = render_frame(f)
            np.savez_compressed(p, depth=r.depth, label=json.dumps(r.label), factors=json.dumps(f))
        return 0
    return score(args.out, range(a, b), args.param, args.reasons)


def score(out: Path, seeds, params: list[str], reasons: bool) -> int:
    from onboard.perception import PipelineDetector
    from onboard.perception.evaluate import evaluate

    kw = {k: json.loads(v) for k, v in (p.split("=", 1) for p in params)}
    per_bin: dict[str, list] = defaultdict(list)
    why: Counter = Counter()
    fps: list = []
    ms = []
    for seed in seeds:
        p = out / f"{seed:05d}.npz"
        if not p.exists():
            continue
        d = np.load(p)
        f, label = json.loads(str(d["factors"])), json.loads(str(d["label"]))
        cam = camera_of(f)
        det = PipelineDetector(cam, Mission(), **kw)
        res = det.detect(d["depth"], index=0)
        ms.append(res.ms)
        ev = evaluate([res], [{"frame": 0, **label}], Mission(), cam)
        rec = (label["pipeline"], res.pipeline, ev)
        for bn in ["all", *bins(f)]:
            per_bin[bn].append(rec)
        if label["pipeline"] and not res.pipeline:
            why[(res.reason or "")[:40]] += 1
            if reasons:
                log.info("miss %d %s: %s", seed, bins(f), res.reason)
        if res.pipeline and not label["pipeline"]:
            fps.append(seed)
            log.info("false positive %d %s baits=%s", seed, bins(f), f["baits"])
    log.info("%-22s %5s %6s %6s %7s %7s %7s", "bin", "n", "sens", "spec", "x_std", "y_std", "h_rms")
    for bn in sorted(per_bin, key=lambda k: (k != "all", k)):
        recs = per_bin[bn]
        pos = [r for r in recs if r[0]]
        neg = [r for r in recs if not r[0]]
        sens = 100 * sum(r[1] for r in pos) / len(pos) if pos else math.nan
        spec = 100 * sum(not r[1] for r in neg) / len(neg) if neg else math.nan
        err = np.array([e for r in pos if r[1] for e in _endpoint_errors(r[2])]).reshape(-1, 3)
        hs = np.array([r[2].segment_height_error[0] for r in pos if r[1] and math.isfinite(r[2].segment_height_error[0])])
        xs, ys = (100 * np.std(err[:, k]) if len(err) else math.nan for k in (0, 1))
        hr = 100 * math.sqrt(np.mean(hs**2)) if hs.size else math.nan
        log.info("%-22s %5d %6.1f %6.1f %7.2f %7.2f %7.2f", bn, len(recs), sens, spec, xs, ys, hr)
    log.info("misses by reason: %s", dict(why.most_common()))
    log.info("false positives: %s", fps)
    log.info("time per frame: median %.1f ms, p95 %.1f ms", float(np.median(ms)), float(np.percentile(ms, 95)))
    return 0


def _endpoint_errors(ev) -> list:
    """Per-frame endpoint error summary: the mean error of the matched endpoints (x, y, z), cm-able."""
    if ev.endpoints.n == 0:
        return []
    return [ev.endpoints.mean]


if __name__ == "__main__":
    sys.exit(main())
