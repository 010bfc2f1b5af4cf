"""The aircraft agent's ground-station side: what the flying agent streams, and how it obeys.

``python -m onboard fly ... --gcs HOST:PORT`` (see :mod:`onboard.navigation.closed_loop`)
puts a :class:`~onboard.link.LinkSender` beside the closed loop. This module holds the
pieces between the two, none of which does I/O itself:

- :class:`GroundLinkOptions` and :func:`open_ground_link`: the link's configuration (key
  file or ``--insecure``, bandwidth cap, image rate, vehicle id) and its construction.
- :func:`telemetry_model` / :func:`navigator_model` (and their wire dicts
  :func:`telemetry_snapshot` / :func:`navigator_snapshot`): the per-frame ``telemetry`` and
  ``navigator`` objects of the link metadata (docs/protocol.md section 4), built as the
  contract's :class:`onboard.contract.Telemetry` / :class:`~onboard.contract.NavigatorState`
  (the ground station validates the same models; the dashboard's types are generated from
  them): ``mode``, ``armed``,
  ``altitude_m``, ``heading_deg``, ``ground_speed_mps``, ``battery_v``, ``battery_pct``,
  ``local_ned``, ``velocity_ned``, ``home``; plus MAVLink's ``roll``/``pitch``/``yaw`` (rad)
  and ``lat``/``lon``/``alt``/``rel_alt`` from GLOBAL_POSITION_INT. The navigator object
  has ``state``, ``reason``, ``pipeline`` (in view), ``offset_m`` (cross-follow R),
  ``current``/``target``/``future`` (course waypoints) and the diagnostics of Eq. 6-5/6-6.
- :class:`LocalOrigin`: the geodetic position of the local NED origin (what the ground
  station calls ``home``: it converts local alert positions to WGS84 with it), from
  HOME_POSITION (exact: it carries home in both frames) or else from one simultaneous
  GLOBAL_POSITION_INT + LOCAL_POSITION_NED pair.
- :class:`CommandBridge`: hands a ground command from the link's receive thread to the
  control loop and waits (bounded) for its outcome, so the ack says what really happened.
- :class:`GroundControl`: the policy, run on the control-loop thread: ``loiter`` ->
  :meth:`Navigator.request_loiter` (reason ``threat``; the loop then switches the autopilot
  to LOITER), ``resume`` -> releases that hold (and a ground RTL), ``rtl`` -> autopilot RTL
  (the loop stops sending guidance until ``resume``/``loiter``), ``set_offset`` -> the
  navigator's cross-follow distance. ``set_stream`` never gets here: the link applies it.
"""

from __future__ import annotations

import logging
import math
import threading
import time
from collections import deque
from dataclasses import dataclass, field
from typing import Any, Protocol

import numpy as np

from onboard.camera import CameraModel
from onboard.contract import NavigatorState, Telemetry, validate_lenient
from onboard.contract.base import M
from onboard.link.messages import Command, CommandResult, CommandType

__all__ = [
    "EARTH_RADIUS",
    "CommandBridge",
    "GroundControl",
    "GroundLinkOptions",
    "LocalOrigin",
    "link_pending",
    "max_cross_follow",
    "navigator_model",
    "navigator_snapshot",
    "open_ground_link",
    "telemetry_model",
    "telemetry_snapshot",
]

log = logging.getLogger(__name__)

#: Spherical earth radius used for the local <-> geodetic offsets, m (as onboard.sim.autopilot).
EARTH_RADIUS = 6378137.0


# ----------------------------------------------------------------------- link options
@dataclass
class GroundLinkOptions:
    """How the flying agent reaches the ground station (``fly --gcs ...``)."""

    gcs: tuple[str, int]
    key_file: str | None = None  # the vehicle's pre-shared key; None needs insecure
    insecure: bool = False
    max_kbps: float = 4000.0  # link budget, kbit/s of UDP payload
    stream_fps: float = 15.0  # images per second at most (metadata goes for every frame)
    vehicle_id: str | None = None  # default: the key file's (required with insecure)
    flight: str | None = None  # flight key sent with every frame (the ground station groups by it)


def open_ground_link(opts: GroundLinkOptions, camera: CameraModel, mission: Any, on_command: Any) -> Any:
    """A started :class:`~onboard.link.LinkSender` for ``opts``.

    Raises ValueError (vehicle id mismatch, insecure without an id), OSError (address) or
    :class:`~onboard.link.KeyFileError` (bad key file).
    """
    from onboard.link import LinkConfig, LinkSender, StreamSettings, load_key_file

    key = None
    if not opts.insecure:
        if not opts.key_file:
            raise ValueError("the ground link needs a key file (or insecure for lab use)")
        key = load_key_file(opts.key_file)
    settings = StreamSettings(fps=opts.stream_fps, max_kbps=opts.max_kbps)
    link = LinkSender(LinkConfig(gcs=opts.gcs, settings=settings), key, vehicle_id=opts.vehicle_id,
                      camera=camera, mission=mission, on_command=on_command)
    return link.start()


def link_pending(stats: dict[str, Any]) -> int:
    """Frames submitted to the link whose metadata is neither sent nor dropped yet (its queue)."""
    return int(stats.get("frames_submitted", 0)) - int(stats.get("metadata_records", 0)) \
        - int(stats.get("metadata_dropped", 0))


# ------------------------------------------------------------------------ snapshots
def _r(x: float | None, nd: int) -> float | None:
    if x is None or not math.isfinite(float(x)):
        return None
    return round(float(x), nd)


def _vec(v: Any, nd: int = 4) -> list[float] | None:
    if v is None:
        return None
    a = np.asarray(v, dtype=np.float64).reshape(-1)
    if not np.all(np.isfinite(a)):
        return None
    return [round(float(x), nd) for x in a]


@dataclass
class LocalOrigin:
    """Geodetic position (WGS84 deg, m AMSL) of the navigation frame's origin.

    The navigation ("scene") frame is the autopilot's local NED plus ``offset`` (m; zero for
    the simulated autopilot). ``source`` is ``"home_position"`` or ``"global_position"``.
    Once set from HOME_POSITION it no longer changes, so the ground station's geo-reference
    is stable.
    """

    lat: float | None = None
    lon: float | None = None
    alt: float | None = None
    source: str | None = None

    @staticmethod
    def _shift(lat: float, lon: float, alt: float, ned: np.ndarray) -> tuple[float, float, float]:
        """The geodetic point ``ned`` (m) away from (lat, lon, alt) (spherical, small offsets)."""
        lat2 = lat + math.degrees(ned[0] / EARTH_RADIUS)
        lon2 = lon + math.degrees(ned[1] / (EARTH_RADIUS * math.cos(math.radians(lat2))))
        return lat2, lon2, alt - float(ned[2])

    def from_reference(self, lat: float, lon: float, alt: float, local: np.ndarray, offset: np.ndarray,
                       source: str) -> bool:
        """Set from a point known in both frames: geodetic (lat, lon, alt) at autopilot-local ``local``.

        Returns True when the origin changed. A HOME_POSITION origin is never replaced.
        """
        if self.source == "home_position" or (self.source is not None and source != "home_position"):
            return False
        scene = np.asarray(local, dtype=np.float64).reshape(3) + np.asarray(offset, dtype=np.float64).reshape(3)
        self.lat, self.lon, self.alt = self._shift(lat, lon, alt, -scene)
        self.source = source
        return True

    def to_json(self) -> dict[str, float] | None:
        """The ``home`` object (:class:`onboard.contract.Home`), None until known."""
        if self.lat is None or self.lon is None:
            return None
        return {"lat": round(self.lat, 8), "lon": round(self.lon, 8), "alt": round(float(self.alt or 0.0), 3)}


def telemetry_snapshot(tel: Any, offset: np.ndarray | None = None, origin: LocalOrigin | None = None,
                       heartbeat_age: float | None = None) -> dict[str, Any]:
    """The ``telemetry`` object of the link metadata from an :class:`~onboard.autopilot.client.Telemetry`.

    Positions are in the navigation frame (autopilot local NED + ``offset``), m; velocity NED
    m/s; ``altitude_m`` is the height above home (GLOBAL_POSITION_INT ``relative_alt``, else
    ``-down``); ``heading_deg`` the yaw in [0, 360); roll/pitch/yaw in radians.
    """
    return telemetry_model(tel, offset, origin, heartbeat_age).wire()


def _built(cls: type[M], fields: dict[str, Any]) -> M:
    """``cls`` from the agent's own numbers; a value the contract refuses (a sensor glitch) is left
    out and logged, never raised: the flight must not depend on the link."""
    model, dropped = validate_lenient(cls, {k: v for k, v in fields.items() if v is not None})
    if dropped:
        log.warning("%s: left out invalid %s", cls.__name__, ", ".join(dropped))
    return model


def telemetry_model(tel: Any, offset: np.ndarray | None = None, origin: LocalOrigin | None = None,
                    heartbeat_age: float | None = None) -> Telemetry:
    """:class:`onboard.contract.Telemetry` from MAVLink telemetry (see :func:`telemetry_snapshot`)."""
    off = np.zeros(3) if offset is None else np.asarray(offset, dtype=np.float64)
    pos = None if tel.position is None else np.asarray(tel.position, dtype=np.float64) + off
    vel = np.asarray(tel.velocity, dtype=np.float64)
    alt = tel.relative_alt if tel.relative_alt is not None else (None if pos is None else -float(pos[2]))
    battery = tel.battery_remaining
    fields: dict[str, Any] = {
        "mode": tel.mode_name, "armed": bool(tel.armed), "altitude_m": _r(alt, 3),
        "heading_deg": _r(math.degrees(tel.yaw) % 360.0, 2),
        "ground_speed_mps": _r(float(np.hypot(vel[0], vel[1])), 3),
        "local_ned": _vec(pos), "velocity_ned": _vec(vel, 3),
        "roll": _r(tel.roll, 4), "pitch": _r(tel.pitch, 4), "yaw": _r(tel.yaw, 4),
        "battery_v": _r(tel.battery_voltage, 2),
        "battery_pct": battery if battery is None or battery >= 0 else None,
    }
    if tel.lat is not None and tel.lon is not None:
        fields.update(lat=round(float(tel.lat), 7), lon=round(float(tel.lon), 7), alt=_r(tel.alt_amsl, 3),
                      rel_alt=_r(tel.relative_alt, 3))
    home = origin.to_json() if origin is not None else None
    fields["home"] = home
    fields["heartbeat_age_s"] = None if heartbeat_age is None else round(float(heartbeat_age), 2)
    return _built(Telemetry, fields)


def navigator_snapshot(nav: Any, cmd: Any | None, override: str | None = None,
                       max_offset: float | None = None) -> dict[str, Any]:
    """The ``navigator`` object of the link metadata.

    ``nav`` a :class:`~onboard.navigation.navigator.Navigator`, ``cmd`` its last
    :class:`~onboard.navigation.navigator.NavCommand`. Waypoints are (north, east) in the
    navigation frame, m (``frame`` says which: ``world`` = local NED, ``body`` =
    vehicle-centred, north-aligned). While the ground station has the vehicle returning
    (``override="rtl"``) the state is ``rtl``: the navigator is then not in control.
    ``max_offset``: the largest cross-follow offset ``set_offset`` accepts (m, :func:`max_cross_follow`),
    sent as ``offset_max_m`` so that the ground station's offset field offers only what is accepted.
    """
    return navigator_model(nav, cmd, override, max_offset).wire()


def navigator_model(nav: Any, cmd: Any | None, override: str | None = None,
                    max_offset: float | None = None) -> NavigatorState:
    """:class:`onboard.contract.NavigatorState` of the navigator (see :func:`navigator_snapshot`)."""
    c = nav.config
    fields: dict[str, Any] = {
        "state": nav.state.value if override is None else override,
        "reason": (nav.reason or "") if override is None else "return to launch (ground station)",
        "offset_m": round(float(c.cross_follow), 4), "frame": c.frame,
        "navigator_state": nav.state.value if override is not None else None,
        "holds": sorted(nav.holds) if nav.holds else None,
        "agl_m": round(float(nav.agl), 3) if nav.agl is not None and math.isfinite(nav.agl) else None,
    }
    if max_offset is not None and math.isfinite(max_offset):
        fields["offset_max_m"] = round(float(max_offset), 4)
    if cmd is not None:
        for key, attr in (("current", "wp_c"), ("target", "wp_t"), ("future", "wp_f")):
            fields[key] = _vec(getattr(cmd, attr), 4)
        if cmd.course is not None:
            fields["heading_deg"] = round(math.degrees(cmd.course) % 360.0, 2)
        for key, attr in (("cross_track_m", "cross_track"), ("tad_m", "tad"), ("proximity_m", "proximity")):
            v = getattr(cmd, attr)
            fields[key] = round(float(v), 4) if v is not None and math.isfinite(v) else None
        fields["leg"] = None if cmd.leg is None else int(cmd.leg)
    return _built(NavigatorState, fields)


def max_cross_follow(camera: CameraModel, altitude: float, fraction: float = 0.5) -> float:
    """Largest cross-follow offset R that keeps the pipe in the central ``fraction`` of the image, m.

    The camera looks down with the image top forward, so the image width spans the cross
    track: the ground footprint's half-width at ``altitude`` m is ``altitude * (W/2) / fx``.
    """
    d = camera.depth
    return float(fraction * altitude * (d.width / 2.0) / d.fx)


# ------------------------------------------------------------------------- commands
@dataclass
class _Pending:
    cmd: Command
    done: threading.Event = field(default_factory=threading.Event)
    taken: bool = False
    cancelled: bool = False
    result: CommandResult = CommandResult.FAILED
    message: str = ""


class CommandBridge:
    """Ground commands from the link's receive thread to the control loop, answered after they ran.

    :meth:`on_command` is the :class:`~onboard.link.LinkSender` ``on_command`` callback: it
    queues the command and waits up to ``wait_s`` for the control loop to take it (the
    loop calls :meth:`take` every cycle and :meth:`complete` once the command is applied), so
    the ack carries the real outcome. Outside the control phase (taking off, landed,
    finished) commands are rejected at once, naming the phase. The link answers retries
    with the cached ack, so waiting here never applies a command twice.
    """

    def __init__(self, wait_s: float = 2.5, run_s: float = 5.0) -> None:
        self.wait_s = wait_s
        self.run_s = run_s
        self._lock = threading.Lock()
        self._queue: deque[_Pending] = deque()
        self._active = False
        self._phase = "starting"

    def set_phase(self, phase: str, active: bool) -> None:
        """``active``: the control loop is running and takes commands. Inactive rejects what is queued."""
        with self._lock:
            self._phase, self._active = phase, active
            left = list(self._queue) if not active else []
            if not active:
                self._queue.clear()
        for p in left:
            self.complete(p, CommandResult.REJECTED, f"{p.cmd.kind}: the agent is {phase}")

    def on_command(self, cmd: Command) -> tuple[CommandResult, str]:
        with self._lock:
            if not self._active:
                return CommandResult.REJECTED, f"{cmd.kind}: the agent is {self._phase}, not flying the route"
            p = _Pending(cmd)
            self._queue.append(p)
        if not p.done.wait(self.wait_s):
            with self._lock:
                if not p.taken:
                    p.cancelled = True
                    if p in self._queue:
                        self._queue.remove(p)
                    return CommandResult.FAILED, f"{cmd.kind}: the control loop did not take it within {self.wait_s:g} s"
            if not p.done.wait(self.run_s):
                return CommandResult.FAILED, f"{cmd.kind}: no outcome within {self.wait_s + self.run_s:g} s"
        return p.result, p.message

    def take(self) -> list[_Pending]:
        """The commands waiting (control-loop thread); each must be passed to :meth:`complete`."""
        with self._lock:
            out = [p for p in self._queue if not p.cancelled]
            self._queue.clear()
            for p in out:
                p.taken = True
        return out

    @staticmethod
    def complete(p: _Pending, result: CommandResult, message: str) -> None:
        p.result, p.message = result, message[:250]
        p.done.set()


class AutopilotLike(Protocol):
    """What :class:`GroundControl` needs of :class:`~onboard.autopilot.client.AutopilotClient`."""

    telemetry: Any

    def set_mode(self, mode: int | str, retries: int = 3, timeout: float = 1.0) -> None: ...


class GroundControl:
    """Applies ground commands to the navigator and the autopilot (control-loop thread only).

    ``override`` is ``"rtl"`` after an accepted ``rtl``: the closed loop then sends no
    guidance and no mode changes until ``resume`` or ``loiter`` hands control back.
    ``max_offset`` bounds ``set_offset`` (see :func:`max_cross_follow`); offsets must be
    positive (the course runs right of the pipe, thesis 6.3.1). ``log`` keeps every command
    with its outcome (time from ``clock``, s).
    """

    def __init__(self, navigator: Any, autopilot: AutopilotLike, max_offset: float,
                 clock: Any = time.monotonic) -> None:
        self.navigator = navigator
        self.autopilot = autopilot
        self.max_offset = float(max_offset)
        self.clock = clock
        self.override: str | None = None
        self.log: list[dict[str, Any]] = []

    def apply(self, cmd: Command) -> tuple[CommandResult, str]:
        try:
            result, message = self._apply(cmd)
        except Exception as exc:  # noqa: BLE001 - the ack reports it, the loop goes on
            log.exception("ground command %s failed", cmd.kind)
            result, message = CommandResult.FAILED, f"{cmd.kind}: {type(exc).__name__}: {exc}"
        self.log.append({"t": round(float(self.clock()), 3), "command": str(cmd.kind), "params": dict(cmd.params),
                         "result": result.name.lower(), "message": message})
        log.info("ground command %s %s -> %s: %s", cmd.kind, cmd.params or "", result.name, message)
        return result, message

    def _loiter_at(self, params: dict[str, Any], at_end: bool) -> tuple[CommandResult, str]:
        """``loiter`` with a target (the ground's loiter on threat, :mod:`gcs.zones.loiter`):
        ``north``, ``east`` (m, the local NED frame of the poses this agent sends), ``hold_s``
        (s, default 30); checked here -- the aircraft never trusts the ground's numbers blindly."""
        from onboard.navigation.navigator import LoiterReason

        try:
            n, e = float(params["north"]), float(params["east"])
            hold_s = float(params.get("hold_s", 30.0))
        except (KeyError, TypeError, ValueError):
            return CommandResult.REJECTED, "loiter target needs numbers north, east (m) and hold_s (s)"
        if not (math.isfinite(n) and math.isfinite(e) and abs(n) <= 1e5 and abs(e) <= 1e5):
            return CommandResult.REJECTED, "loiter target outside +-100 km of the origin"
        if not (math.isfinite(hold_s) and 0.0 < hold_s <= 3600.0):
            return CommandResult.REJECTED, "hold_s must be in (0, 3600] s"
        if at_end:
            return CommandResult.REJECTED, "end of the pipeline reached: not leaving it for a target"
        if self.override is not None:
            return CommandResult.REJECTED, f"{self.override} in progress: resume first"
        try:
            ahead = self.navigator.request_hold_at(np.array([n, e]), hold_s,
                                                   label=str(params.get("alert_id", "")) or None)
        except ValueError as exc:
            return CommandResult.REJECTED, str(exc)
        self.navigator.request_loiter(LoiterReason.THREAT.value, False)
        when = f" after {ahead} queued hold(s)" if ahead else ""
        return CommandResult.ACCEPTED, f"holding over ({n:.3f}, {e:.3f}) m for {hold_s:g} s{when}, then resuming"

    def _apply(self, cmd: Command) -> tuple[CommandResult, str]:
        from onboard.autopilot.client import AutopilotError
        from onboard.navigation.navigator import LoiterReason, NavState

        nav = self.navigator
        tel = self.autopilot.telemetry
        kind = str(cmd.kind)
        threat = LoiterReason.THREAT.value
        at_end = nav.state is NavState.LOITERING and nav.reason == LoiterReason.END_OF_PIPELINE.value
        if kind == CommandType.SET_OFFSET:
            r = float(cmd.params["offset_m"])
            if not 0.0 < r <= self.max_offset:
                return CommandResult.REJECTED, (f"offset {r:g} m outside (0, {self.max_offset:.3f}] m (right of the "
                                                "pipe, pipe kept in the central half of the image)")
            old = float(nav.config.cross_follow)
            nav.config.cross_follow = r
            return CommandResult.ACCEPTED, f"cross-follow offset {old:.3f} -> {r:.3f} m"
        if kind not in (CommandType.LOITER, CommandType.RESUME, CommandType.RTL):
            return CommandResult.UNSUPPORTED, f"{kind}: not a navigator command"
        if not tel.armed:
            return CommandResult.REJECTED, f"{kind}: the vehicle is disarmed (on the ground)"
        if kind == CommandType.LOITER:
            if "north" in cmd.params or "east" in cmd.params:
                return self._loiter_at(cmd.params, at_end)
            was_rtl = self.override == "rtl"
            self.override = None
            if at_end:
                return CommandResult.ACCEPTED, "already loitering at the end of the pipeline"
            nav.cancel_hold("loiter")
            nav.request_loiter(threat, True)
            return CommandResult.ACCEPTED, "loitering here until resume" + (" (RTL cancelled)" if was_rtl else "")
        if kind == CommandType.RESUME:
            if at_end:
                return CommandResult.REJECTED, "end of the pipeline reached: nothing to resume (rtl to return)"
            held = threat in nav.holds or self.override is not None
            held = nav.cancel_hold("resume") or held
            nav.request_loiter(threat, False)
            self.override = None
            if not held:
                return CommandResult.ACCEPTED, f"nothing to resume: navigator {nav.state.value}"
            if nav.state is NavState.LOITERING and nav.reason != threat:
                return CommandResult.ACCEPTED, f"hold released; still loitering ({nav.reason}) until the pipe is seen"
            return CommandResult.ACCEPTED, "resuming pipeline following"
        # RTL
        try:
            self.autopilot.set_mode("RTL")
        except AutopilotError as exc:
            return CommandResult.REJECTED, f"autopilot refused RTL: {exc}"
        self.override = "rtl"
        return CommandResult.ACCEPTED, "returning to launch; loiter or resume takes over again"
