"""``python -m onboard fly``: follow the pipeline, closed loop in simulation with ``--sim``.

With ``--gcs HOST:PORT`` the agent also streams every perception frame (images, detection,
MAVLink telemetry, navigator state) to the ground station and obeys its commands (loiter,
resume, rtl, set_offset; set_stream is applied by the link), e.g.::

    python -m onboard fly --sim --scenario flight5 --gcs 127.0.0.1:14600 --key-file uav1.key

The link options default to the onboard settings (``ONBOARD_LINK__GCS``, ``..__KEY_FILE``,
``..__INSECURE``, ``..__MAX_KBPS``, ``..__FPS``, ``ONBOARD_VEHICLE_ID`` or ``--config``); the
agent streams only when a ground station address is given there or by ``--gcs``. SIGINT /
SIGTERM end the flight cleanly (report written, simulated autopilot stopped).
"""

from __future__ import annotations

import argparse
import json
import logging
import math
import signal
import sys
import time
from pathlib import Path
from typing import Any

import numpy as np

__all__ = ["evaluate_main", "fixed_wing_main", "fly_main", "flight_state_score"]

log = logging.getLogger(__name__)


def _windows(text: str, what: str) -> tuple[float, float]:
    try:
        a, b = (float(x) for x in text.split(":"))
    except ValueError as exc:
        raise argparse.ArgumentTypeError(f"{what}: expected START:DURATION seconds, got {text!r}") from exc
    if b <= 0 or a < 0:
        raise argparse.ArgumentTypeError(f"{what}: START must be >= 0 and DURATION > 0")
    return a, b


def _link_defaults(config: str | None) -> Any:
    from onboard.config import load_settings

    return load_settings(config)


def _ground_options(ap: argparse.ArgumentParser, args: argparse.Namespace, settings: Any) -> Any:
    """The ground link options from the command line and settings, or None (no ``--gcs``); exits on bad ones."""
    from onboard.agent import GroundLinkOptions
    from onboard.link.address import parse_hostport
    from onboard.link.auth import KeyFileError, load_key_file

    if not args.gcs:
        return None
    try:
        gcs = parse_hostport(args.gcs)
    except ValueError as exc:
        ap.error(f"--gcs: {exc}")
    if args.max_kbps <= 0 or args.stream_fps <= 0:
        ap.error("--max-kbps and --stream-fps must be > 0")
    vehicle = args.vehicle_id
    if args.insecure:
        vehicle = vehicle or settings.vehicle_id
    else:
        if not args.key_file:
            ap.error("--gcs needs --key-file K (or --insecure for lab use)")
        try:
            key = load_key_file(args.key_file)
        except KeyFileError as exc:
            ap.error(str(exc))
        if vehicle and vehicle != key.vehicle_id:
            ap.error(f"--vehicle-id {vehicle} does not match the key file's vehicle {key.vehicle_id}")
        vehicle = key.vehicle_id
    where = Path(args.scenario).stem if args.sim else "live"
    flight = f"{vehicle}-{where}-{time.strftime('%Y%m%dT%H%M%S', time.gmtime())}"
    return GroundLinkOptions(gcs=gcs, key_file=None if args.insecure else str(args.key_file), insecure=args.insecure,
                             max_kbps=args.max_kbps, stream_fps=args.stream_fps, vehicle_id=vehicle,
                             flight=flight[:64])


def fly_main(argv: list[str]) -> int:
    pre = argparse.ArgumentParser(add_help=False)
    pre.add_argument("--config", default=None)
    known, _ = pre.parse_known_args(argv)
    try:
        settings = _link_defaults(known.config)
    except ValueError as exc:
        print(f"fly: {exc}", file=sys.stderr)
        return 2
    ap = _fly_parser(settings.link)
    args = ap.parse_args(argv)
    blackouts, threats = _check_fly_args(ap, args)
    cfg = _flight_config(args, blackouts, threats, _ground_options(ap, args, settings))
    frames, camera = None, None
    if args.connect and not args.sim:
        try:
            frames, camera = _live_source(ap, args, cfg.perception)
        except OSError as exc:
            print(f"fly: {exc}", file=sys.stderr)
            return 2
    from onboard.navigation.closed_loop import ClosedLoop

    try:
        loop = ClosedLoop(cfg, frames=frames, camera=camera) if frames is not None else ClosedLoop(cfg)
    except (ValueError, OSError) as exc:
        print(f"fly: {exc}", file=sys.stderr)
        return 1
    report = _run_with_signals(loop)
    if isinstance(report, int):
        return report
    _print_report(args, loop, report)
    return 0 if report["completed"] or report.get("ended") == "rtl" else 3


def _fly_parser(link: Any) -> argparse.ArgumentParser:
    """``fly``'s options; the link group's defaults come from the onboard settings ``link``."""
    ap = argparse.ArgumentParser(prog="python -m onboard fly", description=__doc__.split("\n\n")[0])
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
    ap.add_argument("--dynamics", choices=("kinematic", "jsbsim"), default="kinematic",
                    help="the simulated autopilot's plant: point-mass model or JSBSim's F450 quadrotor (needs jsbsim)")
    ap.add_argument("--max-duration", type=float, default=150.0,
                    help="give up after this many seconds of flight (inf: no limit)")
    ap.add_argument("--end-hold", type=float, default=2.0,
                    help="loiter this long at the end before finishing, s (inf: until stopped or a ground RTL)")
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--connect", default=None, metavar="CONN",
                    help="fly a real autopilot or ArduPilot SITL (pymavlink connection string); with --sim the "
                         "frames are still rendered from its reported pose, without --sim they come from --source")
    ap.add_argument("--source", default=None, help="frame source with --connect (e.g. realsense)")
    ap.add_argument("--signing-key", default=None, help="MAVLink2 signing key file (hex key or passphrase)")
    ap.add_argument("--sim-log", default=None, help="write the simulated autopilot's log here")
    _add_weather_options(ap)
    _add_link_options(ap, link)
    return ap


def _add_weather_options(ap: argparse.ArgumentParser) -> None:
    w = ap.add_argument_group("weather and lag (simulated autopilot; onboard.navigation.weather)")
    w.add_argument("--wind", type=float, default=0.0, help="steady wind, m/s")
    w.add_argument("--wind-from", type=float, default=270.0, help="direction the wind blows from, deg (default west)")
    w.add_argument("--gust", type=float, default=0.0, help="Dryden turbulence sigma_u = sigma_v, m/s (MIL-F-8785C)")
    w.add_argument("--latency", type=float, default=0.0, help="camera latency, capture -> navigator, s")
    w.add_argument("--autopilot-lag", type=float, default=0.0,
                   help="first-order time constant of the autopilot's velocity response, s")
    w.add_argument("--frame-drop", type=float, default=0.0, help="probability of losing a frame, 0..1")
    w.add_argument("--no-latency-compensation", action="store_true",
                   help="pair each detection with the vehicle state at its delivery, not at its capture")


def _add_link_options(ap: argparse.ArgumentParser, link: Any) -> None:
    g = ap.add_argument_group("ground station link (stream frames and telemetry, obey commands)")
    g.add_argument("--gcs", default=link.gcs if "gcs" in link.model_fields_set else None, metavar="HOST:PORT",
                   help="stream to this ground station (default: ONBOARD_LINK__GCS / the config's link.gcs; "
                        "none = no streaming)")
    g.add_argument("--key-file", default=str(link.key_file) if link.key_file else None, metavar="K",
                   help="this vehicle's pre-shared key file (python -m onboard.link keygen)")
    g.add_argument("--insecure", action="store_true", default=link.insecure,
                   help="no authentication (lab use only; logs a warning)")
    g.add_argument("--max-kbps", type=float, default=link.max_kbps, metavar="N",
                   help="link bandwidth cap, kbit/s (default %(default)s)")
    g.add_argument("--stream-fps", type=float, default=link.fps, metavar="N",
                   help="images per second sent at most; metadata goes with every frame (default %(default)s)")
    g.add_argument("--vehicle-id", "--vehicle", dest="vehicle_id", default=None, metavar="ID",
                   help="vehicle id (default: the key file's; with --insecure the config's vehicle_id)")
    g.add_argument("--config", default=None, help="onboard config file (JSON, see onboard/config.py)")


def _check_fly_args(ap: argparse.ArgumentParser, args: argparse.Namespace) -> tuple[list, list]:
    """Blackout and threat windows; exits with a usage error on any inconsistent option."""
    try:
        blackouts = [_windows(b, "--blackout") for b in args.blackout]
        threats = [_windows(b, "--threat") for b in args.threat]
    except argparse.ArgumentTypeError as exc:
        ap.error(str(exc))
    if not args.sim and not args.connect:
        ap.error("give --sim (simulated closed loop) or --connect CONN (a real autopilot or SITL)")
    for name in ("wind", "gust", "latency", "autopilot_lag"):
        v = getattr(args, name)
        if not math.isfinite(v) or v < 0:
            ap.error(f"--{name.replace('_', '-')} must be a finite number >= 0")
    if not 0.0 <= args.frame_drop < 1.0:
        ap.error("--frame-drop must be in [0, 1)")
    if math.isnan(args.end_hold) or math.isnan(args.max_duration) or args.max_duration <= 0:
        ap.error("--end-hold and --max-duration must be numbers (inf allowed), --max-duration > 0")
    if args.connect and not args.sim:
        if not args.source:
            ap.error("--connect needs --source SPEC (the depth sensor), e.g. --source realsense")
        if (args.perception or ("detector" if args.render == "sim" else "truth")) == "truth":
            ap.error("--perception truth needs --sim")
    return blackouts, threats


def _flight_config(args: argparse.Namespace, blackouts: list, threats: list, ground: Any) -> Any:
    """The closed loop's :class:`~onboard.navigation.closed_loop.FlightConfig` from the options."""
    from onboard.navigation.closed_loop import FlightConfig

    perception = args.perception or ("detector" if args.render == "sim" else "truth")
    return FlightConfig(scenario=args.scenario, render=args.render, perception=perception,
                        resolution=args.resolution, seed=args.seed, fps=args.fps, altitude=args.altitude,
                        cross_follow=args.cross_follow, speed=args.speed, rate_of_turn=args.rate_of_turn,
                        frame=args.frame, blackouts=blackouts, threats=threats, max_duration=args.max_duration,
                        end_hold=args.end_hold, wind=args.wind, wind_from=args.wind_from, gust=args.gust,
                        latency=args.latency, response_tau=args.autopilot_lag, frame_drop=args.frame_drop,
                        latency_compensation=not args.no_latency_compensation, dynamics=args.dynamics,
                        connection=args.connect, signing_key=args.signing_key,
                        sim_log=args.sim_log, ground=ground)


def _live_source(ap: argparse.ArgumentParser, args: argparse.Namespace, perception: str) -> tuple[Any, Any]:
    """Frames and camera of ``--source`` (flying a real autopilot); OSError with the source's reason."""
    from onboard.sources import SourceError, open_source

    try:
        src = open_source(args.source)
    except SourceError as exc:
        raise OSError(str(exc)) from exc
    return iter(src), src.camera


def _run_with_signals(loop: Any) -> dict[str, Any] | int:
    """Fly ``loop`` with SIGINT/SIGTERM ending it cleanly; its report, or the exit status on failure."""
    from onboard.autopilot.client import AutopilotError
    from onboard.link.auth import KeyFileError

    def _on_signal(signum: int, _frame: object) -> None:
        log.warning("%s: ending the flight", signal.Signals(signum).name)
        loop.request_stop()
        if loop.phase in ("starting", "taking off"):
            raise KeyboardInterrupt  # leave the take-off wait; run() cleans up

    old = {s: signal.signal(s, _on_signal) for s in (signal.SIGINT, signal.SIGTERM)}
    try:
        return loop.run()
    except KeyboardInterrupt:
        print("fly: interrupted before the flight started", file=sys.stderr)
        return 130
    except (AutopilotError, KeyFileError, ValueError, OSError) as exc:
        print(f"fly: {exc}", file=sys.stderr)
        return 1
    finally:
        for s, h in old.items():
            signal.signal(s, h)


def _print_report(args: argparse.Namespace, loop: Any, report: dict[str, Any]) -> None:
    """Write ``--report`` (JSON, CSV, PNG) and print the paths, the state tables and the summary JSON."""
    if args.report:
        paths = loop.write(report, args.report)
        print(f"report: {paths['report']}\nframes: {paths['csv']}\nplot:   {paths['png']}")
        if "state_csv" in paths:
            print(f"state:  {paths['state_csv']}" + (f"\nfollow: {paths['follow_png']}" if "follow_png" in paths else
                                                     " (no follow plot: no pipe was scored)"))
        if report.get("vision_state"):
            from onboard.perception.evaluate import format_state_tables

            print(format_state_tables([(f"{args.scenario} closed loop", report["vision_state"])]))
    print(json.dumps({k: v for k, v in report.items() if k != "vision_state" and (not isinstance(v, list) or k.endswith("events")
                      or k in ("blackouts", "ground_commands", "holds"))}, indent=2))
    for h in report.get("holds", []):
        print(format_hold(h))


def format_hold(h: dict[str, Any]) -> str:
    """One line per hold over a target (``fly --report``): where, how long, its errors (m)."""
    err = "" if h.get("error_m") is None else (
        f", {h['error_m']:.3f} m from the {h['intruder']['kind']} (estimate {h['target_error_m']:.3f} m off, "
        f"control {h['control_error_m']:.3f} m)")
    held = " never started" if h.get("start") is None else (
        " never arrived" if h.get("held_s") is None else f" held {h['held_s']:.1f} s")
    return f"hold over alert {h.get('alert') or '-'} at {h['target']}:{held}, ended by {h['ended_by']}{err}"


def flight_state_score(flight: Path, detections: list[Any]) -> dict[str, Any] | None:
    """Tables 7-5/7-6/7-7 of a recorded flight (labels.jsonl + groundtruth.txt), or None without labels."""
    from onboard.camera import load_camera
    from onboard.dataset import read_groundtruth, read_labels, read_list
    from onboard.navigation.state_eval import score_frames, score_to_dict, state_rows

    labels = read_labels(flight)
    if not labels:
        return None
    camera = load_camera(flight / "camera.json")
    stamps = [t for t, _ in read_list(flight / "depth.txt")] if (flight / "depth.txt").is_file() else []
    poses = None
    if (flight / "groundtruth.txt").is_file() and stamps:
        gt = read_groundtruth(flight / "groundtruth.txt")
        gt_t = np.array([t for t, _ in gt])
        poses = []
        for t in stamps[:len(labels)]:
            k = int(np.argmin(np.abs(gt_t - t))) if len(gt_t) else -1
            poses.append(gt[k][1] if k >= 0 and abs(gt_t[k] - t) <= 0.02 else None)
    rows, n = state_rows(detections, labels, camera, poses, stamps or None)
    return score_to_dict(score_frames(rows, n))


def evaluate_main(argv: list[str]) -> int:
    """``python -m onboard evaluate FLIGHT DETECTIONS``: Tables 7-2/7-3 (perception), then 7-5/7-6/7-7.

    The vision-only state estimate (:mod:`onboard.navigation.vision_state`) of every frame
    is scored against labels.jsonl and groundtruth.txt (:mod:`onboard.navigation.state_eval`);
    ``--state-json OUT`` writes those tables as JSON.
    """
    from onboard.perception.cli import evaluate_main as perception_evaluate

    if "-h" in argv or "--help" in argv:
        print("also: --state-json OUT  write Tables 7-5/7-6/7-7 (vision state estimate) as JSON\n")
        return perception_evaluate(argv)
    ap = argparse.ArgumentParser(prog="python -m onboard evaluate", add_help=False)
    ap.add_argument("flight")
    ap.add_argument("detections")
    ap.add_argument("--state-json", default=None)
    known, _ = ap.parse_known_args(argv)
    pass_on = [a for a in argv if a not in ("--state-json", known.state_json)] if known.state_json else argv
    rc = perception_evaluate(pass_on)
    if rc != 0:
        return rc
    from onboard.perception.evaluate import format_state_tables, load_detections

    flight = Path(known.flight)
    try:
        score = flight_state_score(flight, load_detections(known.detections))
    except (ValueError, OSError, RuntimeError) as exc:  # SourceError is a RuntimeError
        print(f"evaluate: {exc}", file=sys.stderr)
        return 2
    if score is None:
        return 0
    print("\n" + format_state_tables([(flight.name, score)]), flush=True)
    if known.state_json:
        try:
            Path(known.state_json).write_text(json.dumps(score, indent=2) + "\n")
        except OSError as exc:
            print(f"evaluate: {known.state_json}: {exc.strerror or exc}", file=sys.stderr)
            return 2
    return 0


def fixed_wing_main(argv: list[str]) -> int:
    """The thesis 6.5 fixed-wing check (same as ``python -m onboard.navigation.fixed_wing``)."""
    from onboard.navigation.fixed_wing import main

    return main(argv)


if __name__ == "__main__":
    logging.basicConfig(level=logging.INFO)
    sys.exit(fly_main(sys.argv[1:]))
