"""``python -m gcs ingest``: receive aircraft streams and print link statistics.

    python -m gcs ingest --listen 0.0.0.0:14600 --key-file keys/ [--stats-json stats.json]
        [--insecure] [--interval 2] [--duration S] [--record DIR]

``--key-file`` is one vehicle key file, a keyring file or a directory of key files. On
SIGINT/SIGTERM (or after ``--duration``) writes the statistics JSON
``{"vehicles": {ID: {...}}, "global": {...}}`` and exits 0. ``--record DIR`` writes every
complete frame to ``DIR/<vehicle>/`` in the recorded-flight layout (docs/rgbd-dataset.md).
"""

from __future__ import annotations

import argparse
import asyncio
import contextlib
import json
import logging
import signal
import sys
from pathlib import Path
from typing import Any

from gcs.ingest.receiver import Receiver, ReceiverConfig, start_receiver
from gcs.ingest.types import ReceivedFrame
from onboard.dataset import FlightWriter
from onboard.link.address import parse_hostport
from onboard.link.auth import KeyFileError, load_keyring
from onboard.sources.base import Frame

__all__ = ["ingest_main"]

log = logging.getLogger("gcs.ingest")


class _Recorder:
    """Writes complete received frames as recorded flights, one directory per vehicle."""

    def __init__(self, root: Path):
        self.root = root
        self.writers: dict[str, FlightWriter] = {}
        self.skipped_uncalibrated = 0

    def write(self, f: ReceivedFrame) -> None:
        if not f.complete or f.depth is None:
            return
        w = self.writers.get(f.vehicle_id)
        if w is None:
            if f.camera is None:
                self.skipped_uncalibrated += 1
                return
            w = self.writers[f.vehicle_id] = FlightWriter(self.root / f.vehicle_id, f.camera, f.mission)
        stamp = f.metadata.get("stamp")
        t = float(stamp) if isinstance(stamp, int | float) else f.t_sensor
        w.write(Frame(index=f.frame, timestamp=t, depth=f.depth, rgb=f.rgb))

    def close(self) -> None:
        for w in self.writers.values():
            w.close()


def _line(vid: str, s: dict[str, Any]) -> str:
    def f(v: Any, fmt: str = "{:.0f}") -> str:
        return "-" if v is None else fmt.format(v)

    return (f"{vid}: {s['fps']:.1f} fps, {s['kbps']:.0f} kbps, loss {s['loss_pct']:.2f} %, "
            f"complete {s['frames_complete']}/{s['frames_complete'] + s['frames_incomplete']}, "
            f"meta {s['metadata_received']}, FEC {s['fec_recovered']}, latency p50 {f(s['latency_ms_p50'])} "
            f"p95 {f(s['latency_ms_p95'])} ms, auth fail {s['auth_failures']}, replayed {s['replayed']}, "
            f"malformed {s['malformed']}")


async def _run(args: argparse.Namespace, host: str, port: int, keyring: Any) -> int:
    recorder = _Recorder(Path(args.record)) if args.record else None
    loop = asyncio.get_running_loop()

    async def on_frame(f: ReceivedFrame) -> None:
        if recorder is not None:
            await loop.run_in_executor(None, recorder.write, f)

    # a recorder wants every frame, a live view only the newest: size the delivery queue accordingly
    config = ReceiverConfig(queue_size=512 if recorder is not None else 2)
    rx: Receiver = await start_receiver(host, port, keyring, on_frame=on_frame, insecure=args.insecure,
                                        config=config)
    bound = rx.address
    print(f"ingest listening on {bound[0]}:{bound[1]}", flush=True)
    stop = asyncio.Event()
    for sig in (signal.SIGINT, signal.SIGTERM):
        with contextlib.suppress(NotImplementedError, RuntimeError):
            loop.add_signal_handler(sig, stop.set)
    if args.duration:
        loop.call_later(args.duration, stop.set)
    try:
        while not stop.is_set():
            with contextlib.suppress(TimeoutError):
                await asyncio.wait_for(stop.wait(), timeout=args.interval)
            if args.quiet:
                continue
            st = rx.stats()
            for vid, s in st["vehicles"].items():
                print(_line(vid, s), flush=True)
            g = st["global"]
            if g["malformed"] or g["unknown_key"] or g["unauthenticated"]:
                print(f"(global: malformed {g['malformed']}, unknown key {g['unknown_key']}, "
                      f"unauthenticated {g['unauthenticated']})", flush=True)
    finally:
        await rx.drain(timeout=10.0)  # deliver (and record) what has arrived
        stats = rx.stats()
        await rx.close()
        if recorder is not None:
            recorder.close()
            stats["global"]["recorded_skipped_uncalibrated"] = recorder.skipped_uncalibrated
        if args.stats_json:
            Path(args.stats_json).write_text(json.dumps(stats, indent=2) + "\n")
        for vid, s in stats["vehicles"].items():
            print("final " + _line(vid, s), flush=True)
    return 0


def ingest_main(argv: list[str]) -> int:
    p = argparse.ArgumentParser(prog="python -m gcs ingest", description=__doc__.split("\n\n")[0])
    p.add_argument("--listen", default="127.0.0.1:14600", help="HOST:PORT to listen on (default %(default)s)")
    p.add_argument("--key-file", default=None, help="vehicle key file, keyring file or directory of key files")
    p.add_argument("--insecure", action="store_true", help="accept unauthenticated datagrams (lab use only)")
    p.add_argument("--stats-json", default=None, help="write the statistics here on exit")
    p.add_argument("--interval", type=float, default=2.0, help="seconds between statistics lines")
    p.add_argument("--duration", type=float, default=0.0, help="exit after this many seconds (0 = until a signal)")
    p.add_argument("--record", default=None, help="write complete frames to DIR/<vehicle>/ (recorded-flight layout)")
    p.add_argument("--quiet", action="store_true", help="no periodic statistics lines")
    args = p.parse_args(argv)
    try:
        host, port = parse_hostport(args.listen)
    except ValueError as exc:
        p.error(str(exc))
    keyring = None
    if args.key_file:
        try:
            keyring = load_keyring(args.key_file)
        except KeyFileError as exc:
            print(f"gcs ingest: {exc}", file=sys.stderr)
            return 2
    elif not args.insecure:
        p.error("--key-file is required (or --insecure for lab use)")
    try:
        return asyncio.run(_run(args, host, port, keyring))
    except OSError as exc:
        print(f"gcs ingest: cannot listen on {args.listen}: {exc}", file=sys.stderr)
        return 2
