"""``python -m onboard fly``: follow the pipeline, closed loop in simulation with ``--sim``."""

from __future__ import annotations

import argparse
import json
import logging
import sys

__all__ = ["fly_main", "fixed_wing_main"]

log = logging.getLogger(__name__)


def _windows(text: str, what: str) -> tuple[float, float]:
    try:
        a, b = (float(x) for x in text.split(":"))
    except ValueError as exc:
        raise argparse.ArgumentTypeError(f"{what}: expected START:DURATION seconds, got {text!r}") from exc
    if b <= 0 or a < 0:
        raise argparse.ArgumentTypeError(f"{what}: START must be >= 0 and DURATION > 0")
    return a, b


def fly_main(argv: list[str]) -> int:
    ap = argparse.ArgumentParser(prog="python -m onboard fly", description=__doc__)
    ap.add_argument("--sim", action="store_true", help="start the simulated autopilot and render the scenario")
    ap.add_argument("--scenario", default="rig-3seg", help="simulator scenario (default rig-3seg)")
    ap.add_argument("--report", default=None, help="write the report JSON here (CSV and PNG beside it)")
    ap.add_argument("--render", choices=("sim", "truth"), default="sim",
                    help="sim: ray-casting simulator; truth: flat ground + route geometry (fast)")
    ap.add_argument("--perception", choices=("detector", "truth"), default=None,
                    help="detector (default with --render sim) or truth (route geometry, default with --render truth)")
    ap.add_argument("--resolution", type=float, default=0.5, help="simulated image scale (0.5 = 320x240)")
    ap.add_argument("--fps", type=float, default=15.0, help="perception rate cap, Hz")
    ap.add_argument("--speed", type=float, default=0.10, help="cruise speed, m/s")
    ap.add_argument("--rate-of-turn", type=float, default=0.5, help="rate of turn for TAD and turns, rad/s")
    ap.add_argument("--cross-follow", type=float, default=None, help="course offset R right of the pipe, m")
    ap.add_argument("--altitude", type=float, default=None, help="altitude above ground, m")
    ap.add_argument("--frame", choices=("world", "body"), default="world",
                    help="world: route map in local NED; body: per-frame course, no position (thesis)")
    ap.add_argument("--blackout", action="append", default=[], metavar="START:DUR",
                    help="inject a sensor blackout START s after take-off for DUR s (repeatable)")
    ap.add_argument("--threat", action="append", default=[], metavar="START:DUR",
                    help="inject a ground-station loiter request (threat) START s after take-off for DUR s")
    ap.add_argument("--wind", type=float, default=0.0, help="gust acceleration sigma, m/s^2")
    ap.add_argument("--max-duration", type=float, default=150.0, help="give up after this many seconds of flight")
    ap.add_argument("--end-hold", type=float, default=2.0, help="loiter this long at the end before finishing, s")
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--connect", default=None, metavar="CONN",
                    help="fly a real autopilot or ArduPilot SITL (pymavlink connection string); with --sim the "
                         "frames are still rendered from its reported pose, without --sim they come from --source")
    ap.add_argument("--source", default=None, help="frame source with --connect (e.g. realsense)")
    ap.add_argument("--signing-key", default=None, help="MAVLink2 signing key file (hex key or passphrase)")
    ap.add_argument("--sim-log", default=None, help="write the simulated autopilot's log here")
    args = ap.parse_args(argv)
    try:
        blackouts = [_windows(b, "--blackout") for b in args.blackout]
        threats = [_windows(b, "--threat") for b in args.threat]
    except argparse.ArgumentTypeError as exc:
        ap.error(str(exc))
    if not args.sim and not args.connect:
        ap.error("give --sim (simulated closed loop) or --connect CONN (a real autopilot or SITL)")

    from onboard.autopilot.client import AutopilotError
    from onboard.navigation.closed_loop import ClosedLoop, FlightConfig

    perception = args.perception or ("detector" if args.render == "sim" else "truth")
    cfg = FlightConfig(scenario=args.scenario, render=args.render, perception=perception,
                       resolution=args.resolution, seed=args.seed, fps=args.fps, altitude=args.altitude,
                       cross_follow=args.cross_follow, speed=args.speed, rate_of_turn=args.rate_of_turn,
                       frame=args.frame, blackouts=blackouts, threats=threats, max_duration=args.max_duration,
                       end_hold=args.end_hold, wind=args.wind, connection=args.connect, signing_key=args.signing_key,
                       sim_log=args.sim_log)
    frames = None
    camera = None
    if args.connect and not args.sim:
        if not args.source:
            ap.error("--connect needs --source SPEC (the depth sensor), e.g. --source realsense")
        from onboard.sources import SourceError, open_source

        try:
            src = open_source(args.source)
        except SourceError as exc:
            print(f"fly: {exc}", file=sys.stderr)
            return 2
        frames, camera = iter(src), src.camera
        if perception == "truth":
            ap.error("--perception truth needs --sim")
    try:
        loop = ClosedLoop(cfg, frames=frames, camera=camera) if frames is not None else ClosedLoop(cfg)
        report = loop.run()
    except (AutopilotError, ValueError, OSError) as exc:
        print(f"fly: {exc}", file=sys.stderr)
        return 1
    if args.report:
        paths = loop.write(report, args.report)
        print(f"report: {paths['report']}\nframes: {paths['csv']}\nplot:   {paths['png']}")
    print(json.dumps({k: v for k, v in report.items() if not isinstance(v, list) or k.endswith("events")
                      or k == "blackouts"}, indent=2))
    return 0 if report["completed"] else 3


def fixed_wing_main(argv: list[str]) -> int:
    """The thesis 6.5 fixed-wing check (same as ``python -m onboard.navigation.fixed_wing``)."""
    from onboard.navigation.fixed_wing import main

    return main(argv)


if __name__ == "__main__":
    logging.basicConfig(level=logging.INFO)
    sys.exit(fly_main(sys.argv[1:]))
