"""Evidence clip benchmark: write time and size of one alert's clip (issue 17 item 3).

    .venv/bin/python bench/bench_clips.py [--flight DIR] [--scenario flight5 --seed S] [--fps 15]
        [--window 8] [--quality 80] [--repeat 3] [--cpu CORE]

The frames are a simulated flight's colour images (``onboard.sim record``, 640x480, recorded now
unless ``--flight``), JPEG-encoded at ``--quality`` as the link sends them; one clip is the
configured window (``clips.before_s + clips.after_s`` = 8 s) at the link's ``--fps`` (15):
120 frames. :func:`gcs.clips.encode.encode_clip` decodes the JPEGs and encodes H.264 MP4
(libx264 at the presets veryfast -- the default --, superfast and ultrafast, crf 28, one thread) and VP9 WebM (libvpx realtime, crf 34, one thread),
``--repeat`` times each, pinned to one core (the station encodes on one worker thread). Printed:
median write time per clip and per frame, file size, the bit rate; the machine reference workload
(``bench_perception.machine_reference``) before and after. No target in the issue: the figure
says what a burst of alerts costs (the encoder's queue is ``clips.queue``).
"""

from __future__ import annotations

import argparse
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))
sys.path.insert(0, str(ROOT / "bench"))


def jpeg_frames(flight: Path, n: int, fps: float, quality: int) -> list:
    import cv2

    from gcs.clips.ring import ClipFrame
    from onboard.dataset import FlightReader

    imgs = []
    for f in FlightReader(flight):
        if f.rgb is not None:
            ok, buf = cv2.imencode(".jpg", f.rgb, [cv2.IMWRITE_JPEG_QUALITY, quality])
            if ok:
                imgs.append(buf.tobytes())
        if len(imgs) >= n:
            break
    if not imgs:
        raise SystemExit(f"{flight}: no colour frames")
    return [ClipFrame(1000.0 + i / fps, i, jpeg=imgs[i % len(imgs)]) for i in range(n)]


def bench(frames: list, codec: str, repeat: int, preset: str = "veryfast") -> dict[str, float]:
    from gcs.clips.encode import encode_clip

    ms, size = [], 0
    with tempfile.TemporaryDirectory() as d:
        for k in range(repeat):
            info = encode_clip(frames, Path(d) / f"c{k}{'.mp4' if codec == 'h264' else '.webm'}", codec,
                               preset=preset)
            ms.append(info.encode_ms)
            size = info.bytes
            dur = info.t_end - info.t_start
    return {"frames": len(frames), "median_ms": float(np.median(ms)), "min_ms": float(min(ms)),
            "per_frame_ms": float(np.median(ms)) / len(frames), "kB": size / 1e3, "kbps": size * 8 / 1e3 / max(dur, 1e-9)}


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--flight", type=Path)
    ap.add_argument("--scenario", default="flight5")
    ap.add_argument("--seed", type=int, default=3)
    ap.add_argument("--fps", type=float, default=15.0)
    ap.add_argument("--window", type=float, default=8.0, help="clip length, s (before_s + after_s)")
    ap.add_argument("--quality", type=int, default=80, help="JPEG quality of the link's frames")
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--cpu", type=int)
    args = ap.parse_args()
    from bench_gcs import pin_to_one_core, record_flight
    from bench_perception import machine_reference

    n = int(round(args.window * args.fps))
    with tempfile.TemporaryDirectory() as d:
        flight = args.flight
        if flight is None:
            flight = Path(d) / args.scenario
            t0 = time.perf_counter()
            record_flight(flight, args.scenario, args.seed, n, stride=max(1, round(30 / args.fps)))
            print(f"recorded {args.scenario} seed {args.seed} in {time.perf_counter() - t0:.0f} s")
        frames = jpeg_frames(flight, n, args.fps, args.quality)
        core = pin_to_one_core(args.cpu)
        ref0 = machine_reference()
        print(f"clip of {args.window:g} s at {args.fps:g} fps = {n} frames, JPEG q{args.quality} "
              f"({np.mean([len(f.jpeg) for f in frames]) / 1e3:.1f} kB/frame), pinned to core {core}")
        for codec, preset in (("h264", "veryfast"), ("h264", "superfast"), ("h264", "ultrafast"), ("vp9", "")):
            r = bench(frames, codec, args.repeat, preset or "veryfast")
            print(f"  {codec:4s} {preset:9s}: write {r['median_ms']:.0f} ms median (min {r['min_ms']:.0f}) = "
                  f"{r['per_frame_ms']:.1f} ms/frame, {r['kB']:.0f} kB ({r['kbps']:.0f} kbit/s)")
        print(f"  machine reference workload before {ref0:.2f} ms, after {machine_reference():.2f} ms")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
