"""``python -m gcs replay FLIGHT``: stream a recorded flight into a ground station as if live.

The flight (docs/rgbd-dataset.md layout) goes through exactly the path of a live aircraft: the
onboard pipeline detector on every depth frame, then the onboard link's sender
(:class:`onboard.link.LinkSender`: authenticated UDP datagrams, bandwidth cap, FEC) to the
ground station's UDP port. Frames are paced by their recorded timestamps divided by
``--speed`` and stamped with the current time (``t_sensor`` = now), so the ground station
treats them as a live stream: latency, alerts and the dashboard behave as in flight.

Telemetry is synthesised from what a recording holds, and labelled as such
(``"source": "replay"``): the depth camera's pose from ``groundtruth.txt`` (sent as the
frame's ``pose``; the world frame of the recording is the local NED frame of the ground
station), altitude above the ground from the detected ground plane (or the pose), heading of
the body x axis (``camera_to_body`` of camera.json) and ground speed from successive poses.
The navigator state is ``replay``. ``labels.jsonl`` (ground truth) is never read.
"""

from __future__ import annotations

import argparse
import logging
import math
import signal
import sys
import time
import uuid
from pathlib import Path
from typing import Any

import numpy as np

from onboard.geometry import Pose

__all__ = ["ReplayTelemetry", "replay_flight", "replay_main"]

log = logging.getLogger(__name__)


class ReplayTelemetry:
    """Telemetry dicts for a recorded flight, from poses and detections (see module doc)."""

    def __init__(self, camera_to_body_R: np.ndarray, flight_name: str, speed: float) -> None:
        self.body_x_in_camera = np.asarray(camera_to_body_R, dtype=np.float64).T @ np.array([1.0, 0.0, 0.0])
        self.flight_name = flight_name
        self.speed = speed
        self._last: tuple[float, np.ndarray] | None = None
        self._ground_speed = 0.0

    def __call__(self, stamp: float, pose: Pose | None, plane: np.ndarray | None) -> dict[str, Any]:
        tel: dict[str, Any] = {"source": "replay", "mode": "REPLAY", "armed": True}
        if pose is None:
            return tel
        t = pose.t
        if self._last is not None and stamp > self._last[0]:
            v = (t - self._last[1]) / (stamp - self._last[0])
            self._ground_speed = float(np.hypot(v[0], v[1]))
            tel["velocity_ned"] = [round(float(x), 4) for x in v]
        self._last = (stamp, t.copy())
        fwd = pose.R @ self.body_x_in_camera
        heading = math.degrees(math.atan2(fwd[1], fwd[0])) % 360.0
        alt = float(plane[3]) if plane is not None and np.isfinite(plane[3]) and plane[3] > 0 else float(-t[2])
        tel.update(
            local_ned=[round(float(x), 4) for x in t],
            altitude_m=round(alt, 4),
            heading_deg=round(heading, 2),
            ground_speed_mps=round(self._ground_speed, 4),
        )
        return tel

    def navigator(self, pipeline: bool) -> dict[str, Any]:
        return {"state": "replay", "pipeline": pipeline,
                "reason": f"replay of {self.flight_name} at {self.speed:g}x"}


def replay_flight(
    flight: str | Path,
    gcs: tuple[str, int],
    *,
    key: Any = None,
    vehicle_id: str | None = None,
    speed: float = 1.0,
    max_kbps: float | None = None,
    fps: float | None = None,
    start: int = 0,
    frames: int | None = None,
    loop: bool = False,
    stop: Any = None,
    flight_key: str | None = None,
) -> dict[str, Any]:
    """Stream ``flight`` to ``gcs``; returns the sender's statistics plus ``frames_sent``.

    ``key``: the vehicle's :class:`onboard.link.KeyEntry` (None = insecure, needs
    ``vehicle_id``). ``stop``: an object with ``is_set()`` (e.g. ``threading.Event``) that
    ends the replay early. Raises ``SourceError``/``CalibrationError`` for a bad flight.
    """
    from onboard.dataset import FlightReader
    from onboard.link import LinkConfig, LinkSender, StreamSettings
    from onboard.mission import mission_for_flight
    from onboard.perception.detector import PipelineDetector
    from onboard.sources import SourceError

    if speed <= 0 or not math.isfinite(speed):
        raise ValueError(f"--speed must be > 0, got {speed}")
    flight = Path(flight)
    reader = FlightReader(flight, skip_bad=True)
    camera = reader.camera
    mission = mission_for_flight(flight)
    detector = PipelineDetector(camera, mission)
    telemetry = ReplayTelemetry(camera.camera_to_body.R, flight.name, speed)
    settings = StreamSettings()
    overrides: dict[str, Any] = {}
    if max_kbps is not None:
        overrides["max_kbps"] = float(max_kbps)
    if fps is not None:
        overrides["fps"] = float(fps)
    if overrides:
        import dataclasses

        settings = dataclasses.replace(settings, **overrides)
    key_name = flight_key or f"replay-{flight.name}-{uuid.uuid4().hex[:8]}"
    sent = 0
    link = LinkSender(LinkConfig(gcs=gcs, settings=settings), key=key, vehicle_id=vehicle_id,
                      camera=camera, mission=mission)
    with link:
        while True:
            t_wall0: float | None = None
            t_rec0 = 0.0
            for i in range(start, len(reader) if frames is None else min(len(reader), start + frames)):
                if stop is not None and stop.is_set():
                    break
                try:
                    frame = reader.read_frame(i)
                except SourceError as exc:  # a corrupt image: skip it as a live sensor would
                    log.warning("%s", exc)
                    continue
                if t_wall0 is None:
                    t_wall0, t_rec0 = time.monotonic(), frame.timestamp
                due = t_wall0 + (frame.timestamp - t_rec0) / speed
                delay = due - time.monotonic()
                if delay > 0:
                    time.sleep(delay)
                det = detector.detect(frame)
                tel = telemetry(frame.timestamp, frame.pose, det.plane)
                link.submit(frame, detection=det, telemetry=tel, navigator=telemetry.navigator(det.pipeline),
                            extra={"flight": key_name})
                sent += 1
            if not loop or (stop is not None and stop.is_set()):
                break
        link.flush(timeout=10.0)
        stats = dict(link.stats())
    stats["frames_sent"] = sent
    stats["flight_key"] = key_name
    return stats


def _parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="python -m gcs replay", description=__doc__.split("\n\n")[0])
    p.add_argument("flight", help="recorded flight directory (docs/rgbd-dataset.md)")
    p.add_argument("--speed", type=float, default=1.0, help="playback speed factor (default 1 = real time)")
    p.add_argument("--gcs", default="127.0.0.1:14600", help="ground station UDP HOST:PORT (default %(default)s)")
    p.add_argument("--key-file", help="vehicle key file of the link (see python -m onboard.link keygen)")
    p.add_argument("--insecure", action="store_true", help="send unauthenticated datagrams (lab use; needs --vehicle)")
    p.add_argument("--vehicle", help="vehicle id (default: the key file's; 'replay' with --insecure)")
    p.add_argument("--max-kbps", type=float, help="link bandwidth cap, kbit/s")
    p.add_argument("--fps", type=float, help="image frames per second at most")
    p.add_argument("--start", type=int, default=0, help="first frame index")
    p.add_argument("--frames", type=int, help="number of frames to send")
    p.add_argument("--loop", action="store_true", help="start over at the end until interrupted")
    p.add_argument("--flight-key", help="flight key sent to the ground station (default: replay-NAME-RANDOM)")
    return p


def replay_main(argv: list[str]) -> int:
    args = _parser().parse_args(argv)
    from onboard.camera import CalibrationError
    from onboard.link import KeyFileError, load_key_file
    from onboard.sources import SourceError

    try:
        host, _, port = args.gcs.rpartition(":")
        gcs = (host.strip("[]") or "127.0.0.1", int(port))
    except ValueError:
        print(f"gcs replay: --gcs {args.gcs!r}: expected HOST:PORT", file=sys.stderr)
        return 2
    key = None
    if args.key_file:
        try:
            key = load_key_file(args.key_file)
        except KeyFileError as exc:
            print(f"gcs replay: {exc}", file=sys.stderr)
            return 2
    elif not args.insecure:
        print("gcs replay: give --key-file K (or --insecure --vehicle ID for lab use)", file=sys.stderr)
        return 2
    vehicle = args.vehicle or (None if key is not None else "replay")
    if not Path(args.flight).is_dir():
        print(f"gcs replay: {args.flight}: not a directory", file=sys.stderr)
        return 2

    import threading

    stop = threading.Event()
    old = {s: signal.signal(s, lambda *_: stop.set()) for s in (signal.SIGINT, signal.SIGTERM)}
    t0 = time.monotonic()
    try:
        stats = replay_flight(args.flight, gcs, key=key, vehicle_id=vehicle, speed=args.speed,
                              max_kbps=args.max_kbps, fps=args.fps, start=args.start, frames=args.frames,
                              loop=args.loop, stop=stop, flight_key=args.flight_key)
    except (SourceError, CalibrationError, ValueError, OSError) as exc:
        print(f"gcs replay: {exc}", file=sys.stderr)
        return 1
    finally:
        for s, h in old.items():
            signal.signal(s, h)
    dt = time.monotonic() - t0
    if stats["frames_sent"] and not stats.get("handshakes"):
        print(f"gcs replay: the ground station at {gcs[0]}:{gcs[1]} accepted nothing of {stats['frames_sent']} "
              "frames: it never answered the link handshake (wrong or unknown key, or no station on that port)",
              file=sys.stderr)
        return 1
    print(f"replayed {stats['frames_sent']} frames of {args.flight} to {gcs[0]}:{gcs[1]} in {dt:.1f} s "
          f"(flight key {stats['flight_key']}; datagrams {stats.get('datagrams_sent', '?')}, "
          f"images {stats.get('images_sent', '?')})")
    return 0
