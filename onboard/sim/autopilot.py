"""A simulated ArduCopter-like autopilot: a real MAVLink vehicle on UDP for tests and the demo.

Run it as its own process::

    python -m onboard.sim.autopilot --listen udpin:127.0.0.1:14550 [--out udpout:127.0.0.1:14551]

Peers connect with ``udpout:127.0.0.1:14550`` (the companion computer, MAVProxy, a test
observer: every peer heard in the last 30 s gets all telemetry), or the vehicle pushes to
``--out`` addresses the way ArduPilot SITL does. It speaks MAVLink 2 (ardupilotmega
dialect) as system ``--sysid``, component 1:

- HEARTBEAT as MAV_TYPE_QUADROTOR / MAV_AUTOPILOT_ARDUPILOTMEGA, flight modes by
  ``custom_mode`` with ArduCopter numbers (STABILIZE 0, ALT_HOLD 2, GUIDED 4, LOITER 5,
  RTL 6, LAND 9, BRAKE 17), set by MAV_CMD_DO_SET_MODE or SET_MODE;
- arm/disarm (MAV_CMD_COMPONENT_ARM_DISARM), MAV_CMD_NAV_TAKEOFF in GUIDED, LAND, RTL;
- GUIDED SET_POSITION_TARGET_LOCAL_NED (LOCAL_NED, LOCAL_OFFSET_NED, BODY_NED or
  BODY_OFFSET_NED frame; position,
  velocity, yaw and yaw-rate fields by type_mask). A velocity target older than
  ``GUID_TIMEOUT`` (3 s) brakes the vehicle to zero velocity, as ArduCopter does. When a
  companion computer (component 191) has been heard and its HEARTBEAT stops for
  ``COMP_TIMEOUT`` seconds while flying in GUIDED, the vehicle brakes and switches to
  LOITER (this simulator's stand-in for a companion failsafe, e.g. an ArduPilot Lua script);
- a COMMAND_ACK for every COMMAND_LONG / COMMAND_INT (UNSUPPORTED for the rest);
- telemetry at the intervals asked with MAV_CMD_SET_MESSAGE_INTERVAL (or
  REQUEST_DATA_STREAM, which MAVProxy uses), MAV_CMD_REQUEST_MESSAGE for one-offs;
- PARAM_REQUEST_LIST / READ / SET over a small parameter table, MISSION_REQUEST_LIST with
  an empty mission, TIMESYNC: enough for a ground station such as MAVProxy;
- optional MAVLink2 signing (``--signing-key FILE``, see :mod:`onboard.autopilot.signing`).

Kinematics (:class:`VehicleModel`): the velocity follows its target with a time constant,
limited in acceleration and speed; yaw follows with a yaw-rate limit; roll and pitch follow
from the acceleration; optional wind gusts (an Ornstein-Uhlenbeck acceleration). The local
NED origin is on the ground at the scene origin (``--origin LAT,LON,ALT``); home is the
start position (``--start N,E``), so GLOBAL_POSITION_INT and HOME_POSITION are meaningful.
The reported state is the true state (no estimator error): the closed-loop runner renders
the camera from LOCAL_POSITION_NED + ATTITUDE.
"""

from __future__ import annotations

import argparse
import contextlib
import logging
import math
import select
import socket
import sys
import time
from dataclasses import dataclass, field
from typing import Any

import numpy as np
from pymavlink.dialects.v20 import ardupilotmega as mavlink

__all__ = ["COPTER_MODES", "SimAutopilot", "VehicleModel", "VehicleParams", "main"]

log = logging.getLogger(__name__)

COPTER_MODES: dict[int, str] = {0: "STABILIZE", 2: "ALT_HOLD", 4: "GUIDED", 5: "LOITER", 6: "RTL", 9: "LAND",
                                17: "BRAKE"}
GUIDED, LOITER, RTL, LAND, BRAKE = 4, 5, 6, 9, 17
ARMABLE_MODES = {0, 2, 4, 5}
EARTH_RADIUS = 6378137.0
COMP_ID_ONBOARD = mavlink.MAV_COMP_ID_ONBOARD_COMPUTER

#: Messages the simulator can stream, with their default intervals in seconds (0 = off).
DEFAULT_INTERVALS: dict[int, float] = {
    mavlink.MAVLINK_MSG_ID_HEARTBEAT: 1.0,
    mavlink.MAVLINK_MSG_ID_SYS_STATUS: 1.0,
    mavlink.MAVLINK_MSG_ID_GPS_RAW_INT: 1.0,
    mavlink.MAVLINK_MSG_ID_EXTENDED_SYS_STATE: 1.0,
    mavlink.MAVLINK_MSG_ID_ATTITUDE: 0.25,
    mavlink.MAVLINK_MSG_ID_GLOBAL_POSITION_INT: 0.25,
    mavlink.MAVLINK_MSG_ID_LOCAL_POSITION_NED: 0.25,
    mavlink.MAVLINK_MSG_ID_VFR_HUD: 0.25,
    mavlink.MAVLINK_MSG_ID_HOME_POSITION: 0.0,
    mavlink.MAVLINK_MSG_ID_SYSTEM_TIME: 0.0,
}
#: REQUEST_DATA_STREAM stream ids -> the messages they carry.
DATA_STREAMS: dict[int, tuple[int, ...]] = {
    mavlink.MAV_DATA_STREAM_EXTENDED_STATUS: (mavlink.MAVLINK_MSG_ID_SYS_STATUS, mavlink.MAVLINK_MSG_ID_GPS_RAW_INT,
                                              mavlink.MAVLINK_MSG_ID_EXTENDED_SYS_STATE),
    mavlink.MAV_DATA_STREAM_POSITION: (mavlink.MAVLINK_MSG_ID_GLOBAL_POSITION_INT,
                                       mavlink.MAVLINK_MSG_ID_LOCAL_POSITION_NED),
    mavlink.MAV_DATA_STREAM_EXTRA1: (mavlink.MAVLINK_MSG_ID_ATTITUDE,),
    mavlink.MAV_DATA_STREAM_EXTRA2: (mavlink.MAVLINK_MSG_ID_VFR_HUD,),
}


@dataclass
class VehicleParams:
    """Kinematic limits of the simulated multicopter (SI units, radians)."""

    max_speed: float = 2.0  # horizontal, m/s
    max_climb: float = 1.0  # m/s
    max_accel: float = 1.5  # m/s^2, horizontal and vertical
    velocity_tau: float = 0.25  # s, velocity loop time constant
    max_yaw_rate: float = math.radians(90.0)  # rad/s
    yaw_tau: float = 0.25  # s
    position_gain: float = 1.0  # 1/s, position hold P gain (LOITER, GUIDED hold, RTL)
    takeoff_speed: float = 1.0
    land_speed: float = 0.3
    rtl_speed: float = 0.5
    rtl_alt: float = 1.5  # m above home
    wind_sigma: float = 0.0  # gust acceleration standard deviation, m/s^2
    wind_tau: float = 2.0  # s, gust correlation time
    wind_speed: float = 0.0  # steady wind, m/s (onboard.navigation.weather.Wind)
    wind_from_deg: float = 270.0  # where it blows from, deg (0 = north, 90 = east)
    gust: float = 0.0  # Dryden turbulence intensity sigma_u = sigma_v, m/s (MIL-F-8785C low altitude)
    gust_altitude: float = 1.0  # m, sets the Dryden scale lengths
    drag_rate: float = 0.5  # 1/s: wind -> acceleration (linear rotor drag over mass); the thrust tilts against it
    response_tau: float = 0.0  # s, first-order lag of the autopilot's response to a new velocity target
    gust_pulses: tuple[tuple[float, float, float, float], ...] = ()  # 1-cos gusts (t0, length s, north, east m/s)
    seed: int = 0

    @property
    def has_wind(self) -> bool:
        return self.wind_speed > 0 or self.gust > 0 or bool(self.gust_pulses)


@dataclass
class VehicleModel:
    """Point-mass multicopter in local NED (x north, y east, z down), metres; ground at z = 0."""

    params: VehicleParams = field(default_factory=VehicleParams)
    position: np.ndarray = field(default_factory=lambda: np.zeros(3))
    velocity: np.ndarray = field(default_factory=lambda: np.zeros(3))
    yaw: float = 0.0
    yaw_rate: float = 0.0
    accel: np.ndarray = field(default_factory=lambda: np.zeros(3))
    gust: np.ndarray = field(default_factory=lambda: np.zeros(3))
    wind: np.ndarray = field(default_factory=lambda: np.zeros(3))  # current wind vector, NED m/s
    target: np.ndarray | None = None  # the lagged velocity target (response_tau)

    def __post_init__(self) -> None:
        self._rng = np.random.default_rng(self.params.seed)
        self._wind = None
        if self.params.has_wind:  # the weather module only when needed (it imports the navigation package)
            from onboard.navigation.weather import vehicle_wind

            self._wind = vehicle_wind(self.params)

    @property
    def on_ground(self) -> bool:
        return self.position[2] >= -0.01 and self.velocity[2] >= -1e-3

    @property
    def roll_pitch(self) -> tuple[float, float]:
        """Thrust tilt: the horizontal acceleration minus what the wind's drag supplies, radians."""
        c, s = math.cos(self.yaw), math.sin(self.yaw)
        a = self.accel - self.params.drag_rate * self.wind
        a_fwd = c * a[0] + s * a[1]
        a_right = -s * a[0] + c * a[1]
        return math.atan2(a_right, 9.80665), -math.atan2(a_fwd, 9.80665)

    def step(self, dt: float, velocity_target: np.ndarray, yaw_target: float | None = None,
             yaw_rate_target: float | None = None, armed: bool = True) -> None:
        """Advance ``dt`` seconds towards a NED velocity target (m/s) and a yaw or yaw-rate target."""
        p = self.params
        if not armed:
            velocity_target = np.zeros(3)
            yaw_target, yaw_rate_target = None, 0.0
        vt = np.asarray(velocity_target, dtype=np.float64).copy()
        if p.response_tau > 0:  # first-order response lag of the autopilot to a new target
            prev = self.velocity.copy() if self.target is None else self.target
            self.target = prev + (vt - prev) * min(dt / p.response_tau, 1.0)
            vt = self.target.copy()
        h = float(np.hypot(vt[0], vt[1]))
        if h > p.max_speed:
            vt[:2] *= p.max_speed / h
        vt[2] = float(np.clip(vt[2], -p.max_climb, p.max_climb))
        a = (vt - self.velocity) / max(p.velocity_tau, dt)
        ah = float(np.hypot(a[0], a[1]))
        if ah > p.max_accel:
            a[:2] *= p.max_accel / ah
        a[2] = float(np.clip(a[2], -p.max_accel, p.max_accel))
        if p.wind_sigma > 0 and armed and not self.on_ground:
            k = math.exp(-dt / p.wind_tau)
            self.gust = k * self.gust + math.sqrt(1 - k * k) * p.wind_sigma * self._rng.standard_normal(3)
            self.gust[2] *= 0.3
        else:
            self.gust = np.zeros(3)
        self.accel = a + self.gust
        if self._wind is not None and armed and not self.on_ground:
            # the autopilot flies ground velocity and compensates its own still-air drag, so the
            # disturbance is the wind's drag: drag_rate * wind (m/s^2), uncompensated by feed-forward
            self.wind = self._wind.step(dt, float(np.hypot(self.velocity[0], self.velocity[1])))
            self.accel = self.accel + p.drag_rate * self.wind
        else:
            self.wind = np.zeros(3)
        self.velocity = self.velocity + self.accel * dt
        self.position = self.position + self.velocity * dt
        if self.position[2] >= 0.0:  # on the ground: no sinking, no sliding unless climbing
            self.position[2] = 0.0
            self.velocity[2] = min(self.velocity[2], 0.0)
            if self.velocity[2] == 0.0 or not armed:
                self.velocity[:] = 0.0
                self.accel[:] = 0.0
        if yaw_rate_target is None:
            err = (yaw_target if yaw_target is not None else self.yaw) - self.yaw
            err = (err + math.pi) % (2 * math.pi) - math.pi
            yaw_rate_target = err / max(p.yaw_tau, dt)
        self.yaw_rate = float(np.clip(yaw_rate_target, -p.max_yaw_rate, p.max_yaw_rate))
        self.yaw = (self.yaw + self.yaw_rate * dt + math.pi) % (2 * math.pi) - math.pi


@dataclass
class _Peer:
    addr: tuple[str, int]
    sock: socket.socket
    parser: Any
    last_seen: float
    fixed: bool = False


class SimAutopilot:
    """The MAVLink side of the simulator (see the module docstring)."""

    PEER_TIMEOUT = 30.0

    def __init__(self, listen: list[str] | None = None, out: list[str] | None = None, sysid: int = 1,
                 origin: tuple[float, float, float] = (52.0737, -0.6266, 110.0),
                 start: tuple[float, float] = (0.0, 0.0), start_yaw: float = 0.0,
                 params: VehicleParams | None = None, guid_timeout: float = 3.0, comp_timeout: float = 3.0,
                 signing_key: bytes | None = None, rate_hz: float = 100.0, dynamics: str = "kinematic") -> None:
        self.sysid = sysid
        self.origin = origin
        if dynamics == "jsbsim":  # JSBSim's F450 multirotor behind the same MAVLink vehicle (lazy import)
            from onboard.navigation.jsbsim_plant import F450Plant

            self.vehicle: Any = F450Plant(params or VehicleParams())
        elif dynamics == "kinematic":
            self.vehicle = VehicleModel(params or VehicleParams())
        else:
            raise ValueError(f"dynamics must be kinematic or jsbsim, got {dynamics!r}")
        self.vehicle.position = np.array([start[0], start[1], 0.0])
        self.vehicle.yaw = float(start_yaw)
        self.home = self.vehicle.position.copy()
        self.mode = GUIDED
        self.armed = False
        self.rate_hz = rate_hz
        self.signing_key = signing_key
        self.params: dict[str, float] = {
            "SYSID_THISMAV": float(sysid), "GUID_TIMEOUT": guid_timeout, "COMP_TIMEOUT": comp_timeout,
            "WPNAV_SPEED": self.vehicle.params.max_speed * 100, "LAND_SPEED": self.vehicle.params.land_speed * 100,
            "RTL_ALT": self.vehicle.params.rtl_alt * 100, "PILOT_TKOFF_ALT": 100.0, "FRAME_CLASS": 1.0,
            "SIM_WIND_SPD": self.vehicle.params.wind_sigma,
        }
        self.mav = mavlink.MAVLink(None, srcSystem=sysid, srcComponent=1)
        self.mav.robust_parsing = True
        if signing_key is not None:
            self._apply_signing(self.mav)
        self.intervals = dict(DEFAULT_INTERVALS)
        self.next_send: dict[int, float] = {}
        self.peers: dict[tuple[str, int], _Peer] = {}
        self.sockets: list[socket.socket] = []
        self.t0 = time.monotonic()
        # guidance state
        self.vel_target = np.zeros(3)
        self.vel_target_t = -1e9
        self.pos_target: np.ndarray | None = None
        self.yaw_target: float | None = None
        self.yaw_rate_target: float | None = None
        self.takeoff_alt: float | None = None
        self.hold_point: np.ndarray | None = None
        self.companion_seen_t: float | None = None
        self.companion_lost = False
        self.braking = False
        self.rtl_phase = ""
        self.statustexts: list[str] = []
        self.companion_sysids: set[int] = set()
        self._running = False
        for spec in listen or []:
            self._open(spec, server=True)
        for spec in out or []:
            self._open(spec, server=False)

    # ----------------------------------------------------------------- sockets
    def _apply_signing(self, mav: Any) -> None:
        mav.signing.secret_key = self.signing_key
        mav.signing.sign_outgoing = True
        mav.signing.link_id = 0
        mav.signing.timestamp = int((time.time() - 1420070400) * 1e5)

    def _new_parser(self) -> Any:
        p = mavlink.MAVLink(None, srcSystem=self.sysid, srcComponent=1)
        p.robust_parsing = True
        if self.signing_key is not None:
            p.signing.secret_key = self.signing_key
            p.signing.sign_outgoing = False
            p.signing.allow_unsigned_callback = None
        return p

    @staticmethod
    def _parse_endpoint(spec: str) -> tuple[str, int]:
        body = spec.split(":", 1)[1] if spec.split(":", 1)[0] in ("udpin", "udpout", "udp") else spec
        host, _, port = body.rpartition(":")
        if not host or not port.isdigit():
            raise ValueError(f"{spec}: expected udpin:HOST:PORT or udpout:HOST:PORT")
        return host, int(port)

    def _open(self, spec: str, server: bool) -> None:
        host, port = self._parse_endpoint(spec)
        s = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
        s.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)
        if server:
            s.bind((host, port))
        else:
            s.bind(("127.0.0.1" if host.startswith("127.") else "0.0.0.0", 0))
            self.peers[(host, port)] = _Peer((host, port), s, self._new_parser(), time.monotonic(), fixed=True)
        s.setblocking(False)
        self.sockets.append(s)
        log.info("sim autopilot %s %s:%d", "listening on" if server else "sending to", *(s.getsockname() if server else (host, port)))

    @property
    def address(self) -> tuple[str, int]:
        """Address of the first listening socket (useful with port 0)."""
        return self.sockets[0].getsockname()

    def stop(self) -> None:
        """Make :meth:`run` return (from another thread)."""
        self._running = False

    def close(self) -> None:
        for s in self.sockets:
            s.close()
        self.sockets.clear()

    def send(self, msg: Any) -> None:
        """Pack once and send to every live peer."""
        try:
            buf = msg.pack(self.mav)
        except Exception as exc:  # noqa: BLE001 - a bad field must not stop the vehicle
            log.error("cannot pack %s: %s", msg.get_type(), exc)
            return
        now = time.monotonic()
        for key, peer in list(self.peers.items()):
            if not peer.fixed and now - peer.last_seen > self.PEER_TIMEOUT:
                del self.peers[key]
                continue
            with contextlib.suppress(OSError):
                peer.sock.sendto(buf, peer.addr)

    def statustext(self, text: str, severity: int = mavlink.MAV_SEVERITY_INFO) -> None:
        log.info("STATUSTEXT %s", text)
        self.statustexts.append(text)
        self.send(self.mav.statustext_encode(severity, text.encode()[:50]))

    # ------------------------------------------------------------------- time
    def now(self) -> float:
        return time.monotonic() - self.t0

    def boot_ms(self) -> int:
        return int(self.now() * 1000) & 0xFFFFFFFF

    # ------------------------------------------------------------------ modes
    def set_mode(self, mode: int) -> bool:
        if mode not in COPTER_MODES:
            return False
        if mode != self.mode:
            self.statustext(f"Mode {COPTER_MODES[mode]}")
        self.mode = mode
        v = self.vehicle
        self.braking = False
        self.takeoff_alt = None if mode != GUIDED else self.takeoff_alt
        if mode in (LOITER, BRAKE, GUIDED, 0, 2):
            a = max(v.params.max_accel, 1e-3)
            stop = v.velocity * np.abs(v.velocity) / (2 * a)
            self.hold_point = v.position + np.array([stop[0], stop[1], 0.0])
        if mode == GUIDED:
            self.vel_target_t = -1e9
            self.pos_target = None
        if mode == RTL:
            self.rtl_phase = "climb"
        if mode == GUIDED and self.companion_lost:
            self.companion_lost = False
        return True

    def arm(self, arm: bool, force: bool = False) -> int:
        if arm:
            if self.mode not in ARMABLE_MODES and not force:
                self.statustext(f"Arm: mode {COPTER_MODES[self.mode]} not armable", mavlink.MAV_SEVERITY_WARNING)
                return mavlink.MAV_RESULT_DENIED
            if not self.armed:
                self.statustext("Arming motors")
            self.armed = True
            self.hold_point = self.vehicle.position.copy()
            return mavlink.MAV_RESULT_ACCEPTED
        if not self.vehicle.on_ground and not force:
            self.statustext("Disarm denied: flying", mavlink.MAV_SEVERITY_WARNING)
            return mavlink.MAV_RESULT_DENIED
        if self.armed:
            self.statustext("Disarming motors")
        self.armed = False
        return mavlink.MAV_RESULT_ACCEPTED

    # --------------------------------------------------------------- handling
    def poll(self, timeout: float) -> None:
        """Wait up to ``timeout`` s for datagrams and handle every message received."""
        if not self.sockets:
            time.sleep(timeout)
            return
        ready, _, _ = select.select(self.sockets, [], [], max(timeout, 0.0))
        for s in ready:
            while True:
                try:
                    data, addr = s.recvfrom(65535)
                except (BlockingIOError, InterruptedError):
                    break
                except OSError:
                    break
                peer = self.peers.get(addr)
                if peer is None:
                    peer = _Peer(addr, s, self._new_parser(), time.monotonic())
                    self.peers[addr] = peer
                    log.info("new MAVLink peer %s:%d", *addr)
                peer.last_seen = time.monotonic()
                try:
                    msgs = peer.parser.parse_buffer(data) or []
                except Exception as exc:  # noqa: BLE001 - garbage on the wire
                    log.debug("bad datagram from %s: %s", addr, exc)
                    continue
                for m in msgs:
                    if m.get_type() == "BAD_DATA":
                        continue
                    try:
                        self.handle(m)
                    except Exception:  # noqa: BLE001 - one bad message must not stop the vehicle
                        log.exception("error handling %s", m.get_type())

    def _for_us(self, m: Any) -> bool:
        ts = getattr(m, "target_system", 0)
        return ts in (0, self.sysid)

    def _ack(self, m: Any, command: int, result: int) -> None:
        self.send(self.mav.command_ack_encode(command, result, 0, 0, m.get_srcSystem(), m.get_srcComponent()))

    def handle(self, m: Any) -> None:
        t = m.get_type()
        if t == "HEARTBEAT":
            if m.get_srcComponent() == COMP_ID_ONBOARD or m.type == mavlink.MAV_TYPE_ONBOARD_CONTROLLER:
                if self.companion_seen_t is None:
                    self.statustext("Companion computer connected")
                self.companion_seen_t = self.now()
                self.companion_sysids.add(m.get_srcSystem())
            return
        if not self._for_us(m):
            return
        if t in ("COMMAND_LONG", "COMMAND_INT"):
            self._ack(m, m.command, self.command(m))
        elif t == "SET_MODE":
            ok = self.set_mode(int(m.custom_mode))
            self._ack(m, mavlink.MAV_CMD_DO_SET_MODE, mavlink.MAV_RESULT_ACCEPTED if ok else mavlink.MAV_RESULT_DENIED)
        elif t == "SET_POSITION_TARGET_LOCAL_NED":
            self.position_target(m)
        elif t == "PARAM_REQUEST_LIST":
            for i, name in enumerate(self.params):
                self._param_value(name, i)
        elif t == "PARAM_REQUEST_READ":
            name = m.param_id if isinstance(m.param_id, str) else m.param_id.decode(errors="ignore")
            name = name.rstrip("\x00")
            names = list(self.params)
            if name in self.params:
                self._param_value(name, names.index(name))
            elif 0 <= m.param_index < len(names):
                self._param_value(names[m.param_index], m.param_index)
        elif t == "PARAM_SET":
            name = (m.param_id if isinstance(m.param_id, str) else m.param_id.decode(errors="ignore")).rstrip("\x00")
            if name in self.params:
                self.params[name] = float(m.param_value)
                self._apply_params()
                self._param_value(name, list(self.params).index(name))
        elif t == "MISSION_REQUEST_LIST":
            self.send(self.mav.mission_count_encode(m.get_srcSystem(), m.get_srcComponent(), 0,
                                                    getattr(m, "mission_type", 0)))
        elif t == "REQUEST_DATA_STREAM":
            ids = [i for s in DATA_STREAMS.values() for i in s] if m.req_stream_id == 0 else \
                list(DATA_STREAMS.get(m.req_stream_id, ()))
            for i in ids:
                self.intervals[i] = (1.0 / m.req_message_rate) if (m.start_stop and m.req_message_rate > 0) else 0.0
        elif t == "TIMESYNC" and m.tc1 == 0:
            self.send(self.mav.timesync_encode(time.monotonic_ns(), m.ts1))

    def _apply_params(self) -> None:
        """Parameters that map onto the vehicle model (ArduCopter units: cm, cm/s)."""
        p = self.vehicle.params
        p.max_speed = self.params["WPNAV_SPEED"] / 100.0
        p.land_speed = self.params["LAND_SPEED"] / 100.0
        p.rtl_alt = self.params["RTL_ALT"] / 100.0
        p.wind_sigma = self.params["SIM_WIND_SPD"]

    def _param_value(self, name: str, index: int) -> None:
        self.send(self.mav.param_value_encode(name.encode(), float(self.params[name]),
                                              mavlink.MAV_PARAM_TYPE_REAL32, len(self.params), index))

    def command(self, m: Any) -> int:
        c = m.command
        p1, p2, p7 = m.param1, m.param2, m.param7 if m.get_type() == "COMMAND_LONG" else float(m.z)
        if c == mavlink.MAV_CMD_SET_MESSAGE_INTERVAL:
            mid, us = int(p1), p2
            if mid not in DEFAULT_INTERVALS:
                return mavlink.MAV_RESULT_UNSUPPORTED
            self.intervals[mid] = DEFAULT_INTERVALS[mid] if us == 0 else (0.0 if us < 0 else us / 1e6)
            self.next_send.pop(mid, None)
            return mavlink.MAV_RESULT_ACCEPTED
        if c == mavlink.MAV_CMD_REQUEST_MESSAGE:
            return mavlink.MAV_RESULT_ACCEPTED if self.send_message(int(p1)) else mavlink.MAV_RESULT_UNSUPPORTED
        if c == mavlink.MAV_CMD_REQUEST_AUTOPILOT_CAPABILITIES:
            self.send_message(mavlink.MAVLINK_MSG_ID_AUTOPILOT_VERSION)
            return mavlink.MAV_RESULT_ACCEPTED
        if c == mavlink.MAV_CMD_DO_SET_MODE:
            return mavlink.MAV_RESULT_ACCEPTED if self.set_mode(int(p2)) else mavlink.MAV_RESULT_DENIED
        if c == mavlink.MAV_CMD_COMPONENT_ARM_DISARM:
            return self.arm(p1 >= 0.5, force=abs(p2 - 21196) < 0.5)
        if c == mavlink.MAV_CMD_NAV_TAKEOFF:
            if self.mode != GUIDED or not self.armed:
                return mavlink.MAV_RESULT_DENIED
            if not self.vehicle.on_ground:
                return mavlink.MAV_RESULT_FAILED
            self.takeoff_alt = max(float(p7), 0.2)
            self.statustext(f"Takeoff to {self.takeoff_alt:.2f} m")
            return mavlink.MAV_RESULT_ACCEPTED
        if c == mavlink.MAV_CMD_NAV_LAND:
            return mavlink.MAV_RESULT_ACCEPTED if self.set_mode(LAND) else mavlink.MAV_RESULT_FAILED
        if c == mavlink.MAV_CMD_NAV_RETURN_TO_LAUNCH:
            return mavlink.MAV_RESULT_ACCEPTED if self.set_mode(RTL) else mavlink.MAV_RESULT_FAILED
        if c == mavlink.MAV_CMD_DO_CHANGE_SPEED:
            if m.param2 > 0:
                self.params["WPNAV_SPEED"] = float(m.param2) * 100.0
                self._apply_params()
            return mavlink.MAV_RESULT_ACCEPTED
        return mavlink.MAV_RESULT_UNSUPPORTED

    def position_target(self, m: Any) -> None:
        if self.mode != GUIDED or not self.armed:
            return
        mask = int(m.type_mask)
        frame = int(m.coordinate_frame)
        body = frame in (mavlink.MAV_FRAME_BODY_NED, mavlink.MAV_FRAME_BODY_OFFSET_NED)
        if frame not in (mavlink.MAV_FRAME_LOCAL_NED, mavlink.MAV_FRAME_LOCAL_OFFSET_NED) and not body:
            self.statustext(f"Guided: frame {frame} unsupported", mavlink.MAV_SEVERITY_WARNING)
            return
        yaw0 = self.vehicle.yaw
        c, s = math.cos(yaw0), math.sin(yaw0)

        def rot(v: np.ndarray) -> np.ndarray:
            if body:
                return np.array([c * v[0] - s * v[1], s * v[0] + c * v[1], v[2]])
            return v

        use_pos = (mask & 0b111) != 0b111
        use_vel = (mask & 0b111000) != 0b111000
        if use_pos:
            p = rot(np.array([m.x, m.y, m.z], dtype=np.float64))
            if frame != mavlink.MAV_FRAME_LOCAL_NED:
                p = p + self.vehicle.position
            self.pos_target = p
        else:
            self.pos_target = None
        self.vel_target = rot(np.array([m.vx, m.vy, m.vz], dtype=np.float64)) if use_vel else np.zeros(3)
        self.vel_target_t = self.now()
        self.braking = False
        self.takeoff_alt = None
        if not mask & mavlink.POSITION_TARGET_TYPEMASK_YAW_IGNORE:
            self.yaw_target = float(m.yaw) + (yaw0 if body else 0.0)
            self.yaw_rate_target = None
        elif not mask & mavlink.POSITION_TARGET_TYPEMASK_YAW_RATE_IGNORE:
            self.yaw_rate_target = float(m.yaw_rate)
            self.yaw_target = None
        else:
            self.yaw_target, self.yaw_rate_target = None, None

    # ----------------------------------------------------------------- control
    def _hold_velocity(self) -> np.ndarray:
        v = self.vehicle
        if self.hold_point is None:
            self.hold_point = v.position.copy()
        cmd = v.params.position_gain * (self.hold_point - v.position)
        n = float(np.hypot(cmd[0], cmd[1]))
        if n > v.params.max_speed:
            cmd[:2] *= v.params.max_speed / n
        return cmd

    def _guidance(self) -> tuple[np.ndarray, float | None, float | None]:
        """Velocity target (NED), yaw target, yaw-rate target for the current mode."""
        v = self.vehicle
        now = self.now()
        if self.mode == GUIDED:
            if self.takeoff_alt is not None:
                climb = -(self.home[2] - self.takeoff_alt) + v.position[2]
                if abs(climb) < 0.02:
                    self.statustext("Takeoff complete")
                    self.hold_point = np.array([v.position[0], v.position[1], self.home[2] - self.takeoff_alt])
                    self.takeoff_alt = None
                else:
                    cmd = self._hold_velocity()
                    cmd[2] = -min(v.params.takeoff_speed, max(climb, 0.05) * 2.0)
                    return cmd, None, 0.0
            comp_timeout = self.params["COMP_TIMEOUT"]
            if (self.companion_seen_t is not None and comp_timeout > 0 and not v.on_ground
                    and now - self.companion_seen_t > comp_timeout and not self.companion_lost):
                self.companion_lost = True
                self.statustext("Companion heartbeat lost: braking, LOITER", mavlink.MAV_SEVERITY_CRITICAL)
                self.set_mode(LOITER)
                self.companion_lost = True
                return self._hold_velocity(), None, 0.0
            if now - self.vel_target_t > self.params["GUID_TIMEOUT"]:
                if not self.braking and self.vel_target_t > 0:
                    self.braking = True
                    self.statustext("Guided timeout: braking", mavlink.MAV_SEVERITY_WARNING)
                    a = max(v.params.max_accel, 1e-3)
                    stop = v.velocity * np.abs(v.velocity) / (2 * a)
                    self.hold_point = v.position + np.array([stop[0], stop[1], 0.0])
                    self.vel_target_t = -1e9
                return self._hold_velocity(), None, 0.0
            if self.pos_target is not None:
                cmd = v.params.position_gain * (self.pos_target - v.position) + self.vel_target
                return cmd, self.yaw_target, self.yaw_rate_target
            return self.vel_target.copy(), self.yaw_target, self.yaw_rate_target
        if self.mode in (LOITER, BRAKE, 0, 2):
            return self._hold_velocity(), None, 0.0
        if self.mode == LAND:
            cmd = self._hold_velocity()
            cmd[2] = v.params.land_speed
            return cmd, None, 0.0
        if self.mode == RTL:
            return self._rtl(), None, 0.0
        return np.zeros(3), None, 0.0

    def _rtl(self) -> np.ndarray:
        v = self.vehicle
        p = v.params
        alt_z = self.home[2] - max(p.rtl_alt, -v.position[2] + self.home[2])
        if self.rtl_phase == "climb":
            if v.position[2] <= alt_z + 0.05:
                self.rtl_phase = "return"
            return np.array([0.0, 0.0, -p.max_climb * 0.5])
        if self.rtl_phase == "return":
            d = self.home[:2] - v.position[:2]
            dist = float(np.hypot(*d))
            if dist < 0.05:
                self.rtl_phase = "land"
                self.hold_point = np.array([self.home[0], self.home[1], v.position[2]])
                return np.zeros(3)
            sp = min(p.rtl_speed, dist * p.position_gain)
            return np.array([d[0] / dist * sp, d[1] / dist * sp, 0.0])
        cmd = self._hold_velocity()
        cmd[2] = p.land_speed
        return cmd

    def step(self, dt: float) -> None:
        """Physics and mode logic for ``dt`` seconds."""
        cmd, yaw_t, yaw_rate_t = self._guidance() if self.armed else (np.zeros(3), None, 0.0)
        self.vehicle.step(dt, cmd, yaw_t, yaw_rate_t, armed=self.armed)
        if self.armed and self.mode in (LAND, RTL) and self.vehicle.on_ground and \
                (self.mode == LAND or self.rtl_phase == "land"):
            self.arm(False)
            self.statustext("Landed")

    # --------------------------------------------------------------- telemetry
    def _geodetic(self) -> tuple[int, int, int]:
        lat0, lon0, alt0 = self.origin
        p = self.vehicle.position
        lat = lat0 + math.degrees(p[0] / EARTH_RADIUS)
        lon = lon0 + math.degrees(p[1] / (EARTH_RADIUS * math.cos(math.radians(lat0))))
        return int(round(lat * 1e7)), int(round(lon * 1e7)), int(round((alt0 - p[2]) * 1000))

    def send_message(self, mid: int) -> bool:
        v = self.vehicle
        mav = self.mav
        tb = self.boot_ms()
        roll, pitch = v.roll_pitch
        if mid == mavlink.MAVLINK_MSG_ID_HEARTBEAT:
            base = mavlink.MAV_MODE_FLAG_CUSTOM_MODE_ENABLED | mavlink.MAV_MODE_FLAG_STABILIZE_ENABLED
            if self.mode == GUIDED:
                base |= mavlink.MAV_MODE_FLAG_GUIDED_ENABLED
            if self.armed:
                base |= mavlink.MAV_MODE_FLAG_SAFETY_ARMED
            status = mavlink.MAV_STATE_ACTIVE if self.armed else mavlink.MAV_STATE_STANDBY
            msg = mav.heartbeat_encode(mavlink.MAV_TYPE_QUADROTOR, mavlink.MAV_AUTOPILOT_ARDUPILOTMEGA, base,
                                       self.mode, status)
        elif mid == mavlink.MAVLINK_MSG_ID_SYS_STATUS:
            sensors = 0b1111111111  # gyro, accel, mag, baro, gps... present, enabled, healthy
            volt = int(16800 - 10 * self.now())
            msg = mav.sys_status_encode(sensors, sensors, sensors, 200, max(volt, 14000), 1000, 90, 0, 0, 0, 0, 0, 0)
        elif mid == mavlink.MAVLINK_MSG_ID_ATTITUDE:
            msg = mav.attitude_encode(tb, roll, pitch, v.yaw, 0.0, 0.0, v.yaw_rate)
        elif mid == mavlink.MAVLINK_MSG_ID_LOCAL_POSITION_NED:
            msg = mav.local_position_ned_encode(tb, *map(float, v.position), *map(float, v.velocity))
        elif mid == mavlink.MAVLINK_MSG_ID_GLOBAL_POSITION_INT:
            lat, lon, alt = self._geodetic()
            rel = int(round(-(v.position[2] - self.home[2]) * 1000))
            hdg = int(round(math.degrees(v.yaw) % 360 * 100))
            vel = [int(round(x * 100)) for x in v.velocity]
            msg = mav.global_position_int_encode(tb, lat, lon, alt, rel, *vel, hdg)
        elif mid == mavlink.MAVLINK_MSG_ID_GPS_RAW_INT:
            lat, lon, alt = self._geodetic()
            gs = float(np.hypot(v.velocity[0], v.velocity[1]))
            cog = int(round(math.degrees(math.atan2(v.velocity[1], v.velocity[0])) % 360 * 100)) if gs > 0.05 else 0
            msg = mav.gps_raw_int_encode(int(self.now() * 1e6), 3, lat, lon, alt, 80, 120, int(gs * 100), cog, 14)
        elif mid == mavlink.MAVLINK_MSG_ID_VFR_HUD:
            gs = float(np.hypot(v.velocity[0], v.velocity[1]))
            msg = mav.vfr_hud_encode(gs, gs, int(math.degrees(v.yaw) % 360), 50 if self.armed else 0,
                                     float(self.origin[2] - v.position[2]), float(-v.velocity[2]))
        elif mid == mavlink.MAVLINK_MSG_ID_EXTENDED_SYS_STATE:
            landed = (mavlink.MAV_LANDED_STATE_ON_GROUND if v.on_ground else mavlink.MAV_LANDED_STATE_IN_AIR)
            msg = mav.extended_sys_state_encode(mavlink.MAV_VTOL_STATE_MC, landed)
        elif mid == mavlink.MAVLINK_MSG_ID_HOME_POSITION:
            lat0, lon0, alt0 = self.origin
            h = self.home
            lat = int(round((lat0 + math.degrees(h[0] / EARTH_RADIUS)) * 1e7))
            lon = int(round((lon0 + math.degrees(h[1] / (EARTH_RADIUS * math.cos(math.radians(lat0))))) * 1e7))
            msg = mav.home_position_encode(lat, lon, int(round((alt0 - h[2]) * 1000)), *map(float, h),
                                           [1.0, 0.0, 0.0, 0.0], 0.0, 0.0, 0.0)
        elif mid == mavlink.MAVLINK_MSG_ID_SYSTEM_TIME:
            msg = mav.system_time_encode(int(time.time() * 1e6), tb)
        elif mid == mavlink.MAVLINK_MSG_ID_AUTOPILOT_VERSION:
            caps = (mavlink.MAV_PROTOCOL_CAPABILITY_MAVLINK2 | mavlink.MAV_PROTOCOL_CAPABILITY_SET_POSITION_TARGET_LOCAL_NED
                    | mavlink.MAV_PROTOCOL_CAPABILITY_COMMAND_INT | mavlink.MAV_PROTOCOL_CAPABILITY_PARAM_FLOAT)
            msg = mav.autopilot_version_encode(caps, (4 << 24) | (5 << 16), 0, 0, 0, [0] * 8, [0] * 8, [0] * 8, 0, 0,
                                               self.sysid)
        else:
            return False
        self.send(msg)
        return True

    def telemetry(self) -> None:
        now = self.now()
        for mid, interval in self.intervals.items():
            if interval <= 0:
                continue
            due = self.next_send.get(mid, 0.0)
            if now >= due:
                self.send_message(mid)
                self.next_send[mid] = max(due + interval, now) if now - due < interval else now + interval

    def run(self, duration: float | None = None) -> None:
        """Serve until ``duration`` s have passed (forever when None) or KeyboardInterrupt."""
        period = 1.0 / self.rate_hz
        last = time.monotonic()
        end = None if duration is None else last + duration
        self._running = True
        try:
            while self._running and (end is None or time.monotonic() < end):
                self.poll(max(0.0, last + period - time.monotonic()))
                now = time.monotonic()
                if now - last >= period:
                    self.step(min(now - last, 0.1))
                    last = now
                    self.telemetry()
        except KeyboardInterrupt:
            pass
        finally:
            self.close()


def _floats(text: str, n: int, what: str) -> tuple[float, ...]:
    try:
        vals = tuple(float(x) for x in text.split(","))
    except ValueError:
        vals = ()
    if len(vals) != n:
        raise argparse.ArgumentTypeError(f"{what}: expected {n} comma-separated numbers, got {text!r}")
    return vals


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog="python -m onboard.sim.autopilot", description=__doc__.split("\n")[0])
    ap.add_argument("--listen", action="append", default=[], metavar="udpin:HOST:PORT",
                    help="serve MAVLink peers on this UDP address (repeatable); default udpin:127.0.0.1:14550")
    ap.add_argument("--out", action="append", default=[], metavar="udpout:HOST:PORT",
                    help="also push MAVLink to this UDP address (repeatable), like SITL's --out")
    ap.add_argument("--sysid", type=int, default=1)
    ap.add_argument("--origin", default="52.0737,-0.6266,110", help="LAT,LON,ALT of the local NED origin")
    ap.add_argument("--start", default="0,0", help="N,E start (home) position on the ground, m")
    ap.add_argument("--yaw", type=float, default=0.0, help="initial heading, degrees")
    ap.add_argument("--wind", type=float, default=0.0, help="random acceleration sigma (Ornstein-Uhlenbeck), m/s^2")
    ap.add_argument("--wind-speed", type=float, default=0.0, help="steady wind, m/s")
    ap.add_argument("--wind-from", type=float, default=270.0, help="steady wind from this direction, deg (90 = east)")
    ap.add_argument("--gust", type=float, default=0.0, help="Dryden turbulence sigma_u, m/s (MIL-F-8785C)")
    ap.add_argument("--gust-altitude", type=float, default=1.0, help="altitude for the Dryden scale lengths, m")
    ap.add_argument("--drag-rate", type=float, default=0.5, help="wind drag, (m/s^2) per (m/s)")
    ap.add_argument("--response-tau", type=float, default=0.0, help="first-order lag of the velocity response, s")
    ap.add_argument("--dynamics", choices=("kinematic", "jsbsim"), default="kinematic",
                    help="vehicle dynamics: the point-mass model or JSBSim's F450 (needs jsbsim)")
    ap.add_argument("--max-speed", type=float, default=2.0)
    ap.add_argument("--guid-timeout", type=float, default=3.0)
    ap.add_argument("--comp-timeout", type=float, default=3.0,
                    help="brake and LOITER when the companion's heartbeat stops this long (0 = off)")
    ap.add_argument("--signing-key", default=None, help="MAVLink2 signing key file (hex key or passphrase)")
    ap.add_argument("--duration", type=float, default=None, help="exit after this many seconds")
    ap.add_argument("--rate", type=float, default=100.0, help="physics rate, Hz")
    ap.add_argument("--seed", type=int, default=0)
    args = ap.parse_args(argv)
    if not logging.getLogger().handlers:
        logging.basicConfig(level=logging.INFO, format="%(asctime)s %(levelname)s %(name)s: %(message)s")
    try:
        origin = _floats(args.origin, 3, "--origin")
        start = _floats(args.start, 2, "--start")
        key = None
        if args.signing_key:
            from onboard.autopilot.signing import load_signing_key

            key = load_signing_key(args.signing_key)
        sim = SimAutopilot(listen=args.listen or ([] if args.out else ["udpin:127.0.0.1:14550"]), out=args.out,
                           sysid=args.sysid, origin=origin, start=start, start_yaw=math.radians(args.yaw),  # type: ignore[arg-type]
                           params=VehicleParams(max_speed=args.max_speed, wind_sigma=args.wind, wind_speed=args.wind_speed,
                                                wind_from_deg=args.wind_from, gust=args.gust,
                                                gust_altitude=args.gust_altitude, drag_rate=args.drag_rate,
                                                response_tau=args.response_tau, seed=args.seed),
                           guid_timeout=args.guid_timeout, comp_timeout=args.comp_timeout, signing_key=key,
                           rate_hz=args.rate, dynamics=args.dynamics)
    except (ValueError, OSError, RuntimeError, argparse.ArgumentTypeError) as exc:
        print(f"onboard.sim.autopilot: {exc}", file=sys.stderr)
        return 2
    sim.run(args.duration)
    return 0


if __name__ == "__main__":
    sys.exit(main())
