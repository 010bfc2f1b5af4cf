"""``python -m onboard stream``: stream a frame source to the ground station over the link.

    python -m onboard stream --source dataset:FLIGHT --gcs 127.0.0.1:14600 --key-file uav1.key \
        [--max-kbps N] [--fps N] [--realtime] [--detect] [--impair loss=0.05,reorder=0.02] [--insecure]

Without a navigator this command answers ``set_stream`` itself and every other command
``unsupported`` (logged). Exits 0 at the end of a ``dataset:`` source or on SIGINT/SIGTERM,
1 on a runtime error, 2 on bad arguments or an unusable source/key.
"""

from __future__ import annotations

import argparse
import json
import logging
import signal
import sys
import time
from collections.abc import Callable
from pathlib import Path
from typing import Any

from onboard.link.address import parse_hostport
from onboard.link.auth import KeyFileError, load_key_file
from onboard.link.codecs import DepthCodec, available_depth_codecs
from onboard.link.fec import CODE_NAMES, available_codes
from onboard.link.impair import parse_impair
from onboard.link.messages import Command
from onboard.link.sender import LinkConfig, LinkSender, StreamSettings
from onboard.perception.types import PipelineDetection
from onboard.sources import SourceError, open_source
from onboard.sources.base import Frame

__all__ = ["load_detector", "parse_hostport", "stream_main"]

log = logging.getLogger("onboard.stream")




def load_detector(camera: Any, mission: Any) -> Callable[[Frame], PipelineDetection] | None:
    """The onboard pipeline detector as ``frame -> PipelineDetection``, or None if not installed.

    This is the one hook between perception and the link: ``onboard.perception.detector.
    PipelineDetector(camera, mission).detect(frame)``.
    """
    try:
        from onboard.perception.detector import PipelineDetector
    except ImportError as exc:
        log.warning("--detect: no pipeline detector available (%s); streaming without detections", exc)
        return None
    det = PipelineDetector(camera, mission)
    return det.detect


def _parser(defaults: Any) -> argparse.ArgumentParser:
    link = defaults.link
    p = argparse.ArgumentParser(prog="python -m onboard stream", description=__doc__.split("\n\n")[0])
    p.add_argument("--source", default=defaults.source, help="frame source: dataset:DIR, sim[:NAME], realsense, openni2")
    p.add_argument("--gcs", default=link.gcs, help="ground station HOST:PORT (default %(default)s)")
    p.add_argument("--key-file", default=str(link.key_file) if link.key_file else None, help="this vehicle's key file")
    p.add_argument("--insecure", action="store_true", default=link.insecure,
                   help="no authentication (lab use only; logs a warning)")
    p.add_argument("--vehicle", default=None, help="vehicle id with --insecure (default: the config's)")
    p.add_argument("--max-kbps", type=float, default=link.max_kbps, help="bandwidth cap, kbit/s (default %(default)s)")
    p.add_argument("--fps", type=float, default=link.fps,
                   help="image frames per second at most; also the replay rate of recorded sources (default %(default)s)")
    p.add_argument("--realtime", action="store_true", help="replay recorded sources at their own timestamps")
    p.add_argument("--frames", type=int, default=None, help="stop after N frames")
    p.add_argument("--jpeg-quality", type=int, default=None, help="fixed JPEG quality (default: adaptive to the cap)")
    p.add_argument("--depth-codec", default=None, choices=[c.name.lower() for c in DepthCodec],
                   help="depth codec (default: best available)")
    p.add_argument("--no-fec", action="store_true", help="send no repair fragments")
    p.add_argument("--fec", default=None, choices=[n for n in CODE_NAMES.values() if n != "none"],
                   help="erasure code (default: raptorq when installed, else xor2d)")
    p.add_argument("--no-adapt", action="store_true",
                   help="fixed repair overhead and rate (ignore the ground station's REPORTs)")
    p.add_argument("--no-rgb", action="store_true", help="do not send colour images")
    p.add_argument("--no-depth", action="store_true", help="do not send depth images")
    p.add_argument("--impair", default=None,
                   help="inject loss/bursts/bottleneck/jitter, e.g. loss=0.1,burst=5,rate=4000,jitter=10,seed=1")
    p.add_argument("--detect", action="store_true", help="run the onboard pipeline detector on every frame")
    p.add_argument("--mission", default=None, help="mission.json to send (default: the flight's, else test-rig values)")
    p.add_argument("--stats-json", default=None, help="write the sender statistics here at the end")
    p.add_argument("--linger", type=float, default=0.5, help="seconds to keep answering commands after the last frame")
    p.add_argument("--config", default=None, help="onboard config file (JSON, see onboard/config.py)")
    return p


def stream_main(argv: list[str]) -> int:
    from onboard.config import load_settings

    pre = argparse.ArgumentParser(add_help=False)
    pre.add_argument("--config", default=None)
    known, _ = pre.parse_known_args(argv)
    try:
        defaults = load_settings(known.config)
    except ValueError as exc:
        print(f"onboard stream: {exc}", file=sys.stderr)
        return 2
    p = _parser(defaults)
    args = p.parse_args(argv)
    setup = _link_config(args, p)
    if isinstance(setup, int):
        return setup
    config, key = setup
    try:
        source = open_source(args.source)
    except (SourceError, ImportError, OSError, ValueError) as exc:
        print(f"onboard stream: {exc}", file=sys.stderr)
        return 2
    mission = _mission(args, source)
    if mission is None:
        return 2
    detector = load_detector(source.camera, mission) if args.detect else None
    stop = {"now": False}

    def _on_signal(signum: int, _frame: object) -> None:
        stop["now"] = True

    old = {s: signal.signal(s, _on_signal) for s in (signal.SIGINT, signal.SIGTERM)}
    try:
        link = LinkSender(config, key, vehicle_id=args.vehicle or (None if key else defaults.vehicle_id),
                          camera=source.camera, mission=mission, on_command=_no_navigator)
    except (OSError, ValueError) as exc:
        print(f"onboard stream: {exc}", file=sys.stderr)
        return 2
    link.start()
    code = 0
    try:
        _stream_frames(args, source, link, detector, stop)
    except SourceError as exc:
        print(f"onboard stream: {exc}", file=sys.stderr)
        code = 1
    finally:
        stats = link.stats()
        link.close()
        source.close()
        for s, h in old.items():
            signal.signal(s, h)
    log.info("done: %d frames, %d with images, %d datagrams, %.1f MB", stats["frames_submitted"],
             stats["images_sent"], stats["datagrams_sent"], stats["bytes_sent"] / 1e6)
    if args.stats_json:
        Path(args.stats_json).write_text(json.dumps(stats, indent=2) + "\n")
    return code


def _no_navigator(cmd: Command) -> tuple[int, str]:
    """The command handler of 'onboard stream': only set_stream (applied by the link) is supported."""
    from onboard.link.messages import CommandResult

    log.info("command %s %s received: no navigator in 'onboard stream', answered unsupported", cmd.kind, cmd.params)
    return CommandResult.UNSUPPORTED, "no navigator in 'onboard stream' (only set_stream is applied)"


def _link_config(args: argparse.Namespace, p: argparse.ArgumentParser) -> tuple[LinkConfig, Any] | int:
    """``(LinkConfig, key or None)`` from the arguments, or an exit code (one-line error printed)."""
    try:
        gcs = parse_hostport(args.gcs)
        impair = parse_impair(args.impair)
    except ValueError as exc:
        p.error(str(exc))
    key = None
    if not args.insecure:
        if not args.key_file:
            p.error("--key-file is required (or --insecure for lab use)")
        try:
            key = load_key_file(args.key_file)
        except KeyFileError as exc:
            print(f"onboard stream: {exc}", file=sys.stderr)
            return 2
    codec = None
    if args.depth_codec:
        codec = DepthCodec[args.depth_codec.upper()]
        if codec not in available_depth_codecs():
            print(f"onboard stream: depth codec {args.depth_codec} needs a package that is not installed",
                  file=sys.stderr)
            return 2
    fec: bool | int = True if args.fec is None else {v: k for k, v in CODE_NAMES.items()}[args.fec]
    if args.no_fec:
        fec = False
    if not isinstance(fec, bool) and fec not in available_codes():
        print(f"onboard stream: FEC code {args.fec} needs a package that is not installed", file=sys.stderr)
        return 2
    settings = StreamSettings(fps=args.fps, jpeg_quality=args.jpeg_quality, max_kbps=args.max_kbps,
                              rgb=not args.no_rgb, depth=not args.no_depth)
    return LinkConfig(gcs=gcs, settings=settings, depth_codec=codec, fec=fec, impair=impair,
                      adaptive=not args.no_adapt), key


def _stream_frames(args: argparse.Namespace, source: Any, link: LinkSender,
                   detector: Callable[[Frame], PipelineDetection] | None, stop: dict[str, bool]) -> None:
    """Submit the source's frames at their pace until it ends, ``--frames`` or a signal; then flush and linger."""
    n = 0
    t_start = time.monotonic()
    t_last_log = t_start
    first_stamp = None
    for frame in source:
        if stop["now"]:
            break
        if args.realtime:
            first_stamp = frame.timestamp if first_stamp is None else first_stamp
            due = t_start + (frame.timestamp - first_stamp)
        else:
            due = t_start + n / args.fps if args.fps > 0 else 0.0
        wait = due - time.monotonic()
        if wait > 0:
            time.sleep(wait)
        det = detector(frame) if detector is not None else None
        telemetry = frame.meta.get("telemetry") if isinstance(frame.meta.get("telemetry"), dict) else {}
        link.submit(frame, detection=det, telemetry=telemetry, navigator={})
        n += 1  # noqa: SIM113 - counts submitted frames (the loop may stop early), not source items
        now = time.monotonic()
        if now - t_last_log >= 5.0:
            t_last_log = now
            s = link.stats()
            log.info("%d frames, %d with images, %.0f kbps, JPEG q%s, FEC +%.0f %%", n, s["images_sent"], s["kbps"],
                     s["jpeg_quality"], 100 * s["adaptation"]["fec_overhead"])
        if args.frames is not None and n >= args.frames:
            break
    link.flush(timeout=10.0)
    end = time.monotonic() + args.linger
    while time.monotonic() < end and not stop["now"]:
        time.sleep(0.05)


def _mission(args: argparse.Namespace, source: Any) -> Any:
    from onboard.mission import MissionError, mission_for_flight

    flight_dir = getattr(source, "dir", None)
    try:
        m = mission_for_flight(flight_dir, args.mission)
    except MissionError as exc:
        print(f"onboard stream: {exc}", file=sys.stderr)
        return None
    sim_mission = getattr(source, "mission", None)
    if args.mission is None and flight_dir is None and sim_mission is not None:
        return sim_mission
    return m
