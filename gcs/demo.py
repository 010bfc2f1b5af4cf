"""``python -m gcs demo``: the whole system on this machine, until Ctrl-C.

Starts, each in its own process group:

1. the ground station: ``python -m gcs serve --open`` (HTTP, UDP ingest, detection, alerts,
   dashboard and 3D view) with a fresh data directory;
2. the aircraft: the onboard agent flying the thesis scenario with intruders in closed loop
   (``python -m onboard fly --sim --scenario flight5 --gcs HOST:PORT --key-file K``): it
   starts the simulated autopilot (its own child), takes off, finds the pipe, follows it,
   holds ``--end-hold`` s at its end and lands there; the demo then flies it again, and again,
   until Ctrl-C (``--end-hold inf``: one flight that holds at the end until stopped), streaming every frame with its MAVLink telemetry and
   navigator state to the ground station over the authenticated UDP link and obeying the
   dashboard's commands (loiter, resume, RTL, offset); its report is written on exit to
   ``DATA_DIR/flight/report.json`` (CSV and plot beside it);

stores the scenario's pipeline route (WGS84 around the simulator's origin, the autopilot's home)
as a route of the ground station (``GET /api/v1/routes``: the map shows it, coverage is computed
against it), writes each completed flight's patrol report to ``DATA_DIR/flight/patrol-FLIGHT.pdf``,
prints the dashboard and 3D-view URLs, reports when the first live frame and the first alert
reach the ground station, and on Ctrl-C / SIGTERM stops every child: SIGTERM to each process
group (the agent then writes its report and stops its autopilot), then SIGKILL to whatever is
left after a grace period.
"""

from __future__ import annotations

import argparse
import contextlib
import json
import logging
import math
import os
import signal
import subprocess
import sys
import tempfile
import time
import urllib.error
import urllib.request
from dataclasses import dataclass, field
from pathlib import Path

from onboard.process import die_with_parent

__all__ = ["Child", "ProcessGroup", "demo_main", "wait_for_http"]

log = logging.getLogger(__name__)


@dataclass
class Child:
    """One child process started in its own session (= process group)."""

    name: str
    argv: list[str]
    proc: subprocess.Popen[bytes] | None = None
    log_path: Path | None = None
    started_at: float = 0.0


@dataclass
class ProcessGroup:
    """Starts children in their own process groups and stops all of them, always."""

    children: list[Child] = field(default_factory=list)
    grace_s: float = 6.0

    def start(self, name: str, argv: list[str], log_dir: Path, env: dict[str, str] | None = None) -> Child:
        log_dir.mkdir(parents=True, exist_ok=True)
        log_path = log_dir / f"{name}.log"
        out = open(log_path, "ab")  # noqa: SIM115 - owned by the child for its lifetime
        proc = subprocess.Popen(  # noqa: S603 - our own interpreter and modules
            argv, stdout=out, stderr=subprocess.STDOUT, stdin=subprocess.DEVNULL,
            start_new_session=True, env={**os.environ, **(env or {})}, preexec_fn=die_with_parent(),
        )
        out.close()
        child = Child(name, argv, proc, log_path, time.monotonic())
        self.children.append(child)
        log.info("started %s (pid %d), log %s", name, proc.pid, log_path)
        return child

    def stop(self) -> None:
        """SIGTERM every child's process group (last started first), then SIGKILL after the grace."""
        live = [c for c in reversed(self.children) if c.proc is not None and c.proc.poll() is None]
        for c in live:
            _signal_group(c, signal.SIGTERM)
        deadline = time.monotonic() + self.grace_s
        for c in live:
            assert c.proc is not None
            try:
                c.proc.wait(timeout=max(0.1, deadline - time.monotonic()))
            except subprocess.TimeoutExpired:
                log.warning("%s did not stop on SIGTERM; killing it", c.name)
        for c in self.children:
            # The whole group: grandchildren (e.g. the simulated autopilot) go too.
            _signal_group(c, signal.SIGKILL)
            if c.proc is not None:
                try:
                    c.proc.wait(timeout=2.0)
                except subprocess.TimeoutExpired:
                    log.error("%s (pid %d) survived SIGKILL", c.name, c.proc.pid)


def _signal_group(c: Child, sig: int) -> None:
    if c.proc is None:
        return
    with contextlib.suppress(ProcessLookupError, PermissionError):
        os.killpg(c.proc.pid, sig)  # pgid == pid: started with start_new_session


def wait_for_http(url: str, timeout: float, ok: tuple[int, ...] = (200,), alive: Child | None = None) -> bool:
    """Poll ``url`` until it answers with one of ``ok`` (True) or ``timeout`` passes (False)."""
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        if alive is not None and alive.proc is not None and alive.proc.poll() is not None:
            return False
        try:
            with urllib.request.urlopen(url, timeout=1.0) as r:  # noqa: S310 - loopback URL we built
                if r.status in ok:
                    return True
        except urllib.error.HTTPError as e:
            if e.code in ok:
                return True
        except (urllib.error.URLError, OSError, TimeoutError):
            pass
        time.sleep(0.1)
    return False


def _get_json(url: str) -> object | None:
    try:
        with urllib.request.urlopen(url, timeout=1.0) as r:  # noqa: S310
            return json.loads(r.read())
    except (urllib.error.URLError, OSError, ValueError, TimeoutError):
        return None


def first_frame_vehicle(http: str) -> str | None:
    """Id of a vehicle whose latest frame the ground station can serve, else None."""
    vehicles = _get_json(f"http://{http}/api/v1/vehicles")
    items = vehicles.get("items", []) if isinstance(vehicles, dict) else vehicles or []
    for v in items if isinstance(items, list) else []:
        vid = v.get("id") if isinstance(v, dict) else None
        if vid and wait_for_http(f"http://{http}/api/v1/vehicles/{vid}/frame.jpg", 0.2):
            return str(vid)
    return None


def first_alert(http: str) -> dict[str, object] | None:
    """The oldest alert the ground station has, else None."""
    data = _get_json(f"http://{http}/api/v1/alerts?sort=first_seen&limit=1")
    items = data.get("items") if isinstance(data, dict) else None
    return items[0] if isinstance(items, list) and items and isinstance(items[0], dict) else None


def aircraft_argv(py: str, scenario: str, udp: str, key_file: Path, data_dir: Path, extra: list[str],
                  end_hold: float = math.inf) -> list[str]:
    """The aircraft: ``onboard fly`` in closed loop on the simulator, streaming to ``udp``.

    It holds ``end_hold`` s at the end of the pipeline (``inf``: until stopped, so the operator
    can keep commanding it); ``extra`` (``--aircraft-arg``) comes last and so overrides.
    """
    return [py, "-m", "onboard", "fly", "--sim", "--scenario", scenario, "--gcs", udp, "--key-file", str(key_file),
            "--end-hold", str(end_hold), "--max-duration", "inf", "--report", str(data_dir / "flight" / "report.json"),
            "--sim-log", str(data_dir / "logs" / "autopilot.log"), *extra]


def _alive(child: Child) -> bool:
    return child.proc is not None and child.proc.poll() is None


def _last_error(child: Child) -> str:
    """The child's last 'gcs serve: ...' line (its one-line error), else its exit status."""
    try:
        lines = child.log_path.read_text(errors="replace").splitlines() if child.log_path else []
    except OSError:
        lines = []
    for line in reversed(lines):
        if line.startswith("gcs serve: "):
            return line[len("gcs serve: "):]
    code = child.proc.poll() if child.proc is not None else None
    return f"exit status {code}" if code is not None else "no answer on /healthz"


def flight_completed(report: Path) -> bool:
    """True when the aircraft's report says it flew the route to the end (not RTL, not stopped)."""
    try:
        return bool(json.loads(report.read_text()).get("completed"))
    except (OSError, ValueError, AttributeError):
        return False


def scenario_route_geojson(scenario: str) -> tuple[bytes, dict[str, float]]:
    """The scenario's pipeline centre lines as GeoJSON (WGS84 around the simulated autopilot's
    origin = home, :class:`onboard.sim.autopilot.SimAutopilot`) and its pipe sizes (metres, the
    scenario's own scale: the track and footprints are in the same metres)."""
    import inspect

    import numpy as np
    import pymap3d

    from onboard.sim.autopilot import SimAutopilot
    from onboard.sim.scenarios import get_scenario

    lat0, lon0, alt0 = inspect.signature(SimAutopilot.__init__).parameters["origin"].default
    sc = get_scenario(scenario)
    lines = []
    for pipe in sc.scene.pipelines:
        ne = np.asarray(pipe.route, dtype=np.float64)
        lat, lon, _ = pymap3d.ned2geodetic(ne[:, 0], ne[:, 1], np.zeros(len(ne)), lat0, lon0, alt0)
        lines.append(np.column_stack([lon, lat]).round(9).tolist())
    m = sc.mission or {}
    height = float(np.mean(np.atleast_1d(sc.scene.pipelines[0].height)))
    sizes = {"diameter_m": float(m.get("pipe_diameter", sc.scene.pipelines[0].diameter)), "height_m": height,
             "row_width_m": 2.0 * float(m.get("row_distance", 0.15))}
    geom = {"type": "MultiLineString", "coordinates": lines} if len(lines) > 1 else {"type": "LineString",
                                                                                       "coordinates": lines[0]}
    return json.dumps({"type": "Feature", "properties": {"name": f"{scenario} pipeline"}, "geometry": geom}).encode(), sizes


def store_scenario_route(http: str, scenario: str) -> int | None:
    """POST the scenario's route to the (``--open``) ground station; its id, None on failure."""
    import urllib.parse

    try:
        body, sizes = scenario_route_geojson(scenario)
    except (ValueError, KeyError, IndexError) as exc:
        log.warning("scenario %s: no route to store (%s)", scenario, exc)
        return None
    query = urllib.parse.urlencode({"format": "geojson", "name": f"{scenario} pipeline", **sizes})
    req = urllib.request.Request(f"http://{http}/api/v1/routes?{query}", data=body, method="POST",  # noqa: S310
                                 headers={"content-type": "application/geo+json"})
    try:
        with urllib.request.urlopen(req, timeout=10.0) as r:  # noqa: S310 - loopback URL we built
            return int(json.loads(r.read())["id"])
    except (urllib.error.URLError, OSError, ValueError, KeyError) as exc:
        log.warning("could not store the %s route: %s", scenario, exc)
        return None


def save_patrol_report(http: str, out_dir: Path) -> Path | None:
    """The newest flight's patrol report (PDF) into ``out_dir``; its path, None on failure."""
    flights = _get_json(f"http://{http}/api/v1/flights?limit=1")
    items = flights.get("items") if isinstance(flights, dict) else None
    if not items:
        return None
    fid = int(items[0]["id"])
    try:
        with urllib.request.urlopen(f"http://{http}/api/v1/flights/{fid}/report.pdf", timeout=60.0) as r:  # noqa: S310
            data = r.read()
    except (urllib.error.URLError, OSError, TimeoutError) as exc:
        log.warning("patrol report of flight %d failed: %s", fid, exc)
        return None
    out_dir.mkdir(parents=True, exist_ok=True)
    path = out_dir / f"patrol-{fid}.pdf"
    path.write_bytes(data)
    return path


def _make_key(path: Path, vehicle: str) -> Path:
    from onboard.link.auth import generate_key, write_key_file

    if not path.exists():
        write_key_file(generate_key(vehicle), path)
    return path


def _parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="python -m gcs demo", description=__doc__.split("\n\n")[0])
    p.add_argument("--http", default="127.0.0.1:8000", help="dashboard and REST address (default %(default)s)")
    p.add_argument("--udp", default="127.0.0.1:14600", help="link address of the ground station (default %(default)s)")
    p.add_argument("--viz3d", default="127.0.0.1:8081", help="3D view address, or 'off' (default %(default)s)")
    p.add_argument("--scenario", default="flight5", help="simulator scenario with intruders (default %(default)s)")
    p.add_argument("--vehicle", default="uav1", help="vehicle id (default %(default)s)")
    p.add_argument("--data-dir", type=Path, default=None, help="ground station data (default: a new temporary dir)")
    p.add_argument("--duration", type=float, default=0.0, help="stop after this many seconds (0 = until Ctrl-C)")
    p.add_argument("--aircraft-arg", action="append", default=[], help="extra argument for the aircraft command")
    p.add_argument("--end-hold", type=float, default=10.0,
                   help="seconds the aircraft holds at the end of the pipe before the demo flies it again "
                        "(default %(default)s; inf = one flight, holding until Ctrl-C)")
    return p


def _ports_problem(args: argparse.Namespace) -> str | None:
    """One line naming the first of the demo's ports another program holds (gcs/ports.py), or None."""
    from gcs.config import parse_hostport
    from gcs.ports import ports_problem

    try:
        ports = [("HTTP", *parse_hostport(args.http), "--http"), ("UDP", *parse_hostport(args.udp), "--udp")]
        if args.viz3d != "off":
            ports.append(("3D view", *parse_hostport(args.viz3d), "--viz3d"))
    except ValueError as exc:
        return f"demo: {exc}"
    return ports_problem("demo", ports)


def demo_main(argv: list[str]) -> int:
    args = _parser().parse_args(argv)
    problem = _ports_problem(args)
    if problem:
        print(problem, file=sys.stderr)
        return 1
    data_dir = args.data_dir or Path(tempfile.mkdtemp(prefix="pipewatch-demo-"))
    data_dir.mkdir(parents=True, exist_ok=True)
    logs = data_dir / "logs"
    key = _make_key(data_dir / f"{args.vehicle}.key", args.vehicle)
    group = ProcessGroup()
    stop = {"now": False}

    def _on_signal(signum: int, _frame: object) -> None:
        stop["now"] = True

    old = {s: signal.signal(s, _on_signal) for s in (signal.SIGINT, signal.SIGTERM)}
    t0 = time.monotonic()
    try:
        gcs = _start_station(group, args, data_dir, key, logs)
        if gcs is None:
            return 1
        watch = _Watch(args, data_dir, logs, group, gcs, t0, t_gcs=time.monotonic() - t0)
        route_id = store_scenario_route(args.http, args.scenario)
        watch.air_argv = aircraft_argv(sys.executable, args.scenario, args.udp, key, data_dir, args.aircraft_arg,
                                       args.end_hold)
        watch.air = group.start("aircraft", watch.air_argv, logs)
        _print_urls(args, data_dir, logs, route_id)
        while not stop["now"]:
            status = watch.step()
            if status is not None:
                return status
            if args.duration and time.monotonic() - t0 >= args.duration:
                break
            time.sleep(0.25 if watch.first is None else 1.0)
        return 0
    finally:
        print("demo: stopping…", flush=True)
        group.stop()
        for s, h in old.items():
            signal.signal(s, h)


def _start_station(group: ProcessGroup, args: argparse.Namespace, data_dir: Path, key: Path, logs: Path) -> Child | None:
    """``gcs serve`` for the demo, once it answers ``/healthz``; None (after one line) when it did not start."""
    gcs = group.start(
        "gcs",
        [sys.executable, "-m", "gcs", "serve", "--open", "--http", args.http, "--udp", args.udp, "--data-dir",
         str(data_dir), "--key-file", str(key)],
        logs, env={"GCS_VIZ3D": args.viz3d},
    )
    if not wait_for_http(f"http://{args.http}/healthz", 60.0, ok=(200, 503), alive=gcs) or not _alive(gcs):
        # (a server that answers while our child has exited is another program's: never report its URLs)
        print(f"demo: the ground station did not start: {_last_error(gcs)} (log {gcs.log_path})", file=sys.stderr)
        return None
    return gcs


def _print_urls(args: argparse.Namespace, data_dir: Path, logs: Path, route_id: int | None) -> None:
    """What the newcomer opens: the dashboard, the 3D view, the API reference, logs and the stored route."""
    cfg = _get_json(f"http://{args.http}/ui/config.json")
    port = cfg.get("viz3d_port") if isinstance(cfg, dict) else None
    host = args.http.rpartition(":")[0] or "127.0.0.1"
    print(f"PipeWatch demo: scenario {args.scenario}, vehicle {args.vehicle} flying in closed loop, data in {data_dir}")
    print(f"  dashboard  http://{args.http}/")
    print(f"  3D view    http://{host}:{port}/" if port else "  3D view    (off)")
    print(f"  REST API   http://{args.http}/api/v1/docs")
    print(f"  logs       {logs}/   -- Ctrl-C stops everything", flush=True)
    if route_id is not None:
        print(f"  route      http://{args.http}/api/v1/routes/{route_id} (the {args.scenario} pipeline, WGS84)")


@dataclass
class _Watch:
    """The demo's supervision loop state: re-flies the route after each flight, reports first frame and alert."""

    args: argparse.Namespace
    data_dir: Path
    logs: Path
    group: ProcessGroup
    gcs: Child
    t0: float
    t_gcs: float
    air_argv: list[str] = field(default_factory=list)
    air: Child | None = None
    air_done: bool = False
    flights: int = 1
    first: float | None = None
    alert_seen: bool = False

    def step(self) -> int | None:
        """One look at the children and the API; an exit status when the demo must stop."""
        air = self.air
        if not self.air_done and air is not None and air.proc is not None and air.proc.poll() is not None:
            self._flight_ended(air, air.proc.returncode)
        self._report_progress()
        if self.gcs.proc is not None and self.gcs.proc.poll() is not None:
            print(f"demo: the ground station exited ({self.gcs.proc.returncode}); see {self.gcs.log_path}",
                  file=sys.stderr)
            return 1
        return None

    def _flight_ended(self, air: Child, returncode: int) -> None:
        """Save the patrol report; fly again (finite end hold) or leave the station up for review."""
        report = save_patrol_report(self.args.http, self.data_dir / "flight")
        if report is not None:
            print(f"  patrol report {report}", flush=True)
        completed = flight_completed(self.data_dir / "flight" / "report.json")
        if math.isfinite(self.args.end_hold) and (completed or returncode == 0):
            self.flights += 1
            how = "completed" if completed else "ended (returned to launch or landed on command)"
            print(f"  flight {self.flights - 1} {how}; flying the route again (flight {self.flights})", flush=True)
            self.air = self.group.start("aircraft", self.air_argv, self.logs)
            return
        self.air_done = True
        print(f"  the aircraft finished (exit {returncode}, see {air.log_path}); the ground station "
              "keeps running for review -- Ctrl-C to stop", flush=True)

    def _report_progress(self) -> None:
        """The first live frame and the first alert, each once, in seconds since the demo started."""
        http = self.args.http
        if self.first is None and first_frame_vehicle(http):
            self.first = time.monotonic() - self.t0
            print(f"  first live frame at the ground station {self.first:.1f} s after start "
                  f"(ground station up after {self.t_gcs:.1f} s)", flush=True)
        if self.first is not None and not self.alert_seen:
            alert = first_alert(http)
            if alert is not None:
                self.alert_seen = True
                print(f"  first alert ({alert.get('class')}, in the right-of-way) "
                      f"{time.monotonic() - self.t0:.1f} s after start", flush=True)
