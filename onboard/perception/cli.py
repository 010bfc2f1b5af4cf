"""``python -m onboard detect`` and ``python -m onboard evaluate`` (argv-taking entry points).

``detect FLIGHT --out P.jsonl [--method depth|rgb] [--mission M.json]`` runs a detector over a
recorded flight (or any frame source spec, e.g. ``sim:flight3``) and writes one spec
"Pipeline endpoints" line per depth frame (``--out -`` for stdout). ``evaluate FLIGHT P.jsonl
[--json OUT]`` prints Tables 7-2 / 7-3 and the time per frame (:mod:`.evaluate`).
"""

from __future__ import annotations

import argparse
import json
import logging
import sys
import time
from collections.abc import Iterable, Iterator
from contextlib import nullcontext
from pathlib import Path
from typing import Any, TextIO

from onboard.mission import MissionError, mission_for_flight

__all__ = ["detect_main", "evaluate_main", "run_detection"]

log = logging.getLogger(__name__)


def _progress(it: Iterable[Any], total: int | None, desc: str, quiet: bool) -> Iterator[Any]:
    if quiet:
        yield from it
        return
    try:
        from tqdm import tqdm  # optional convenience, not an onboard dependency
    except ImportError:
        tqdm = None
    if tqdm is not None and sys.stderr.isatty():
        yield from tqdm(it, total=total, desc=desc, unit="frame")
        return
    t0 = time.perf_counter()
    n = 0
    for n, x in enumerate(it, 1):
        yield x
        if n % 100 == 0:
            log.info("%s: %d%s frames, %.1f frames/s", desc, n, f"/{total}" if total else "", n / (time.perf_counter() - t0))
    log.info("%s: %d frames in %.1f s", desc, n, time.perf_counter() - t0)


def _parse_params(items: list[str]) -> dict[str, Any]:
    out: dict[str, Any] = {}
    for it in items:
        key, sep, val = it.partition("=")
        if not sep:
            raise ValueError(f"--param expects KEY=VALUE, got {it!r}")
        try:
            out[key] = json.loads(val)
        except json.JSONDecodeError:
            out[key] = val
    return out


def run_detection(source: Any, detector: Any, out: TextIO, with_reason: bool = False, quiet: bool = True,
                  limit: int | None = None) -> int:
    """Run ``detector.detect`` on every frame of ``source``, write spec lines to ``out``; returns frames."""
    total = len(source) if hasattr(source, "__len__") else None
    if limit is not None:
        total = min(total, limit) if total is not None else limit
    n = 0
    for frame in _progress(source, total, "detect", quiet):
        if limit is not None and n >= limit:
            break
        res = detector.detect(frame)
        d = res.to_json()
        if not with_reason:
            d.pop("reason", None)
        out.write(json.dumps(d) + "\n")
        n += 1
    return n


def _detect_args(argv: list[str]) -> argparse.Namespace:
    ap = argparse.ArgumentParser(prog="python -m onboard detect", description="Pipeline endpoint detection over a flight.")
    ap.add_argument("flight", help="recorded flight directory (or a frame source: dataset:DIR, sim:SCENARIO)")
    ap.add_argument("--out", required=True, help="output .jsonl ('-' for stdout)")
    ap.add_argument("--method", choices=("depth", "rgb"), default="depth", help="depth (thesis 4.3, default) or rgb (4.2)")
    ap.add_argument("--mission", help="mission.json overriding FLIGHT/mission.json")
    ap.add_argument("--route", help="rgb method: pipeline route JSON (default: mission.json 'route')")
    ap.add_argument("--param", action="append", default=[], metavar="KEY=VALUE", help="detector parameter override")
    ap.add_argument("--limit", type=int, help="stop after N frames")
    ap.add_argument("--with-reason", action="store_true", help="add each negative frame's 'reason' to its line")
    ap.add_argument("-q", "--quiet", action="store_true", help="no progress output")
    return ap.parse_args(argv)


def _make_detector(args: argparse.Namespace, source: Any, mission: Any) -> Any:
    """The ``--method`` detector for ``source``'s camera; raises ValueError / TypeError on bad
    ``--param`` or ``--route``."""
    params = _parse_params(args.param)
    if args.method == "depth":
        from onboard.perception.detector import PipelineDetector

        return PipelineDetector(source.camera, mission, **params)
    from onboard.perception.rgb_method import RgbPipelineDetector, load_route

    route = load_route(args.route, mission)
    return RgbPipelineDetector(source.camera, mission, route=route, **params)


def _write_detections(args: argparse.Namespace, source: Any, detector: Any) -> int:
    """Run the detector into ``--out``; exit status (2 with a one-line error on a source or
    output failure); the source is closed."""
    from onboard.sources import SourceError

    try:
        ctx = nullcontext(sys.stdout) if args.out == "-" else open(args.out, "w")  # noqa: SIM115
        with ctx as out:
            n = run_detection(source, detector, out, with_reason=args.with_reason, quiet=args.quiet, limit=args.limit)
    except SourceError as exc:
        print(f"detect: {exc}", file=sys.stderr)
        return 2
    except BrokenPipeError:  # the reader of --out - went away (e.g. | head): not an error
        sys.stdout = None  # type: ignore[assignment]  # no flush of the dead pipe at exit
        return 0
    except OSError as exc:
        print(f"detect: {args.out}: {exc.strerror or exc}", file=sys.stderr)
        return 2
    finally:
        source.close()
    if args.out != "-":
        log.info("wrote %d detections to %s", n, args.out)
    return 0


def detect_main(argv: list[str]) -> int:
    """``python -m onboard detect``: one spec line per depth frame of FLIGHT into ``--out``."""
    args = _detect_args(argv)
    from onboard.sources import SourceError, open_source

    flight_dir = Path(args.flight) if Path(args.flight).is_dir() else None
    try:
        mission = mission_for_flight(flight_dir, args.mission)
        source = open_source(args.flight if flight_dir is None else f"dataset:{args.flight}")
    except (MissionError, SourceError) as exc:
        print(f"detect: {exc}", file=sys.stderr)
        return 2
    if flight_dir is None and args.mission is None and getattr(source, "mission", None) is not None:
        mission = source.mission  # a live source (sim:SCENARIO) knows its own mission
    if args.method == "rgb" and flight_dir is not None and not getattr(source, "groundtruth", None):
        print(f"detect: {flight_dir / 'groundtruth.txt'}: missing -- the rgb method geo-references through "
              "the camera pose of every frame", file=sys.stderr)
        source.close()
        return 2
    try:
        detector = _make_detector(args, source, mission)
    except (ValueError, TypeError) as exc:
        print(f"detect: {exc}", file=sys.stderr)
        source.close()
        return 2
    return _write_detections(args, source, detector)


def evaluate_main(argv: list[str]) -> int:
    ap = argparse.ArgumentParser(prog="python -m onboard evaluate",
                                 description="Score detections against FLIGHT/labels.jsonl (thesis Tables 7-2, 7-3).")
    ap.add_argument("flight", help="recorded flight directory with labels.jsonl")
    ap.add_argument("detections", help="detector output .jsonl")
    ap.add_argument("--json", help="also write the figures as JSON to this file")
    ap.add_argument("--mission", help="mission.json overriding FLIGHT/mission.json")
    args = ap.parse_args(argv)

    from onboard.camera import CalibrationError, load_camera
    from onboard.dataset import read_labels
    from onboard.perception.evaluate import evaluate, format_report, load_detections
    from onboard.sources import SourceError

    flight = Path(args.flight)
    try:
        mission = mission_for_flight(flight, args.mission)
        labels = read_labels(flight)
        if not labels:
            raise ValueError(f"{flight / 'labels.jsonl'}: no ground truth labels")
        camera = load_camera(flight / "camera.json") if (flight / "camera.json").is_file() else None
        dets = load_detections(args.detections)
    except (MissionError, SourceError, CalibrationError, ValueError) as exc:
        print(f"evaluate: {exc}", file=sys.stderr)
        return 2
    ev = evaluate(dets, labels, mission, camera)
    try:
        print(format_report(ev, title=f"{flight.name}: {args.detections}"), flush=True)
    except BrokenPipeError:
        sys.stdout = None  # type: ignore[assignment]
    if args.json:
        try:
            Path(args.json).write_text(json.dumps(ev.to_dict(), indent=2) + "\n")
        except OSError as exc:
            print(f"evaluate: {args.json}: {exc.strerror or exc}", file=sys.stderr)
            return 2
    return 0
