"""``python -m onboard.sim record|preview|list ...``: the simulator's command line."""

from __future__ import annotations

import argparse
import logging
import sys
from pathlib import Path

from onboard.sim.phases import PHASES, split_phase
from onboard.sim.scenarios import SCENARIOS

FLIGHTS = [f"flight{i}" for i in range(1, 7)]


def record_main(argv: list[str]) -> int:
    from onboard.sim.phases import record_phase
    from onboard.sim.record import record_flight

    ap = argparse.ArgumentParser(prog="python -m onboard.sim record", description="render a simulated flight to disk")
    g = ap.add_mutually_exclusive_group(required=True)
    g.add_argument("--scenario", help=f"scenario name ({', '.join(SCENARIOS)}) or scenario .json file")
    g.add_argument("--all", action="store_true", help="record the six thesis flights into OUT/flight1..6")
    g.add_argument("--randomize", type=int, metavar="SEED",
                   help="a randomised sensor + scene drawn from SEED (writes OUT/randomization.json; default 20 frames; "
                        "--seed and --resolution do not apply)")
    ap.add_argument("--out", required=True, type=Path, help="output flight directory (with --all: parent directory)")
    ap.add_argument("--frames", type=int, default=None, help="frames per flight (default: the scenario's, 240)")
    ap.add_argument("--stride", type=int, default=None, help="30-fps ticks between frames (default: cover the route)")
    ap.add_argument("--seed", type=int, default=0, help="seed of placements, colours and noise")
    ap.add_argument("--resolution", type=float, default=1.0, help="image scale factor (e.g. 0.5 for 320x240)")
    ap.add_argument("--jpeg", action="store_true", help="write RGB as JPEG instead of PNG")
    ap.add_argument("--log-every", type=int, default=50, help="progress line every N frames")
    ap.add_argument("--phase", choices=PHASES, default=None,
                    help="record a flight phase instead of following (onboard.sim.phases; also --scenario NAME-PHASE)")
    a = ap.parse_args(argv)
    if a.frames is not None and a.frames <= 0:
        ap.error("--frames must be > 0")
    if a.randomize is not None:
        return _record_randomized(a, ap)
    names = FLIGHTS if a.all else [a.scenario]
    for name in names:
        out = a.out / name if a.all else a.out
        base, phase = split_phase(name) if not a.all else (name, None)
        try:
            if a.phase or phase:
                record_phase(base, a.phase or phase, out, seed=a.seed, log_every=a.log_every,
                             rgb_ext=".jpg" if a.jpeg else ".png", resolution=a.resolution)
            else:
                record_flight(name, out, frames=a.frames, seed=a.seed, stride=a.stride, log_every=a.log_every,
                              rgb_ext=".jpg" if a.jpeg else ".png", resolution=a.resolution)
        except (ValueError, OSError) as exc:
            print(f"onboard.sim record: {exc}", file=sys.stderr)
            return 1
        print(out)
    return 0


def _record_randomized(a: argparse.Namespace, ap: argparse.ArgumentParser) -> int:
    from onboard.sim.randomize import record_randomized

    if a.resolution != 1.0:
        ap.error("--resolution does not apply to --randomize (the resolution is one of the drawn factors)")
    if a.randomize < 0:
        ap.error("--randomize SEED must be >= 0")
    try:
        record_randomized(a.randomize, a.out, frames=a.frames or 20, stride=a.stride, log_every=a.log_every,
                          rgb_ext=".jpg" if a.jpeg else ".png")
    except (ValueError, OSError) as exc:
        print(f"onboard.sim record: {exc}", file=sys.stderr)
        return 1
    print(a.out)
    return 0


def preview_main(argv: list[str]) -> int:
    from onboard.sim.preview import write_preview

    ap = argparse.ArgumentParser(prog="python -m onboard.sim preview", description="PNG montage of a recorded flight with labels")
    ap.add_argument("flight", type=Path, help="recorded flight directory")
    ap.add_argument("--out", type=Path, default=None, help="output PNG (default FLIGHT/preview.png)")
    ap.add_argument("--frames", type=int, default=4, help="how many frames (spread over the flight)")
    a = ap.parse_args(argv)
    try:
        path = write_preview(a.flight, a.out, n=a.frames)
    except (ValueError, OSError) as exc:
        print(f"onboard.sim preview: {exc}", file=sys.stderr)
        return 1
    print(path)
    return 0


def list_main(argv: list[str]) -> int:
    for name, desc in SCENARIOS.items():
        print(f"{name:<10} {desc}")
    return 0


COMMANDS = {"record": record_main, "preview": preview_main, "list": list_main}


def main(argv: list[str] | None = None) -> int:
    argv = list(sys.argv[1:] if argv is None else argv)
    logging.basicConfig(level=logging.INFO, format="%(asctime)s %(levelname)s %(name)s: %(message)s")
    if not argv or argv[0] not in COMMANDS:
        print("usage: python -m onboard.sim {record,preview,list} ...", file=sys.stderr if argv else sys.stdout)
        return 0 if not argv else 2
    try:
        return COMMANDS[argv[0]](argv[1:])
    except Exception as exc:  # one clear line for the operator; the traceback with -v logging
        from onboard.sources.base import SourceError

        if isinstance(exc, SourceError):
            print(f"onboard.sim: {exc}", file=sys.stderr)
            return 1
        raise


if __name__ == "__main__":
    sys.exit(main())
