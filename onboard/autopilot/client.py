"""The companion computer's MAVLink link to an ArduCopter autopilot (pymavlink).

Identity: system id = the vehicle's (learnt from its HEARTBEAT), component 191
(MAV_COMP_ID_ONBOARD_COMPUTER). :meth:`AutopilotClient.heartbeat` sends HEARTBEAT as
MAV_TYPE_ONBOARD_CONTROLLER / MAV_AUTOPILOT_INVALID; it is *not* sent from a thread of its
own: the control loop calls :meth:`AutopilotClient.service` every cycle, which sends it at
1 Hz, so the heartbeat stops when the loop dies and the autopilot can tell.

Guidance is ArduCopter GUIDED: SET_POSITION_TARGET_LOCAL_NED in MAV_FRAME_LOCAL_NED with
velocity and absolute yaw (type_mask 2503); the caller resends at >= 5 Hz because the
autopilot brakes when no target has arrived for GUID_TIMEOUT (3 s). Mode changes go by
MAV_CMD_DO_SET_MODE with the COMMAND_ACK checked and retried.

Connection strings are pymavlink's: ``udpin:0.0.0.0:14550`` (the autopilot or a router
sends to us), ``udpout:127.0.0.1:14550`` (we send first), ``tcp:127.0.0.1:5760`` (SITL),
``/dev/ttyACM0`` or ``/dev/serial0`` with ``baud``.
"""

from __future__ import annotations

import contextlib
import logging
import math
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

import numpy as np
from pymavlink import mavutil

__all__ = [
    "COPTER_MODES",
    "MODE_NUMBERS",
    "TYPE_MASK_VELOCITY_YAW",
    "AutopilotClient",
    "AutopilotError",
    "Telemetry",
]

log = logging.getLogger(__name__)
mavlink = mavutil.mavlink

#: ArduCopter custom_mode numbers.
COPTER_MODES: dict[int, str] = {0: "STABILIZE", 2: "ALT_HOLD", 3: "AUTO", 4: "GUIDED", 5: "LOITER", 6: "RTL",
                                9: "LAND", 16: "POSHOLD", 17: "BRAKE"}
MODE_NUMBERS: dict[str, int] = {v: k for k, v in COPTER_MODES.items()}

#: Use vx, vy, vz and yaw; ignore position, acceleration and yaw rate (= 2503).
TYPE_MASK_VELOCITY_YAW = (
    mavlink.POSITION_TARGET_TYPEMASK_X_IGNORE | mavlink.POSITION_TARGET_TYPEMASK_Y_IGNORE
    | mavlink.POSITION_TARGET_TYPEMASK_Z_IGNORE | mavlink.POSITION_TARGET_TYPEMASK_AX_IGNORE
    | mavlink.POSITION_TARGET_TYPEMASK_AY_IGNORE | mavlink.POSITION_TARGET_TYPEMASK_AZ_IGNORE
    | mavlink.POSITION_TARGET_TYPEMASK_YAW_RATE_IGNORE
)
assert TYPE_MASK_VELOCITY_YAW == 2503

#: Telemetry requested by :meth:`AutopilotClient.request_telemetry`, Hz.
DEFAULT_STREAMS: dict[int, float] = {
    mavlink.MAVLINK_MSG_ID_LOCAL_POSITION_NED: 20.0,
    mavlink.MAVLINK_MSG_ID_ATTITUDE: 20.0,
    mavlink.MAVLINK_MSG_ID_GLOBAL_POSITION_INT: 5.0,
    mavlink.MAVLINK_MSG_ID_SYS_STATUS: 1.0,
}


class AutopilotError(RuntimeError):
    """The autopilot did not answer or refused (one line: what and why)."""


@dataclass
class Telemetry:
    """Latest vehicle state heard from the autopilot. Times are this process's ``time.monotonic()``."""

    mode: int | None = None
    armed: bool = False
    system_status: int | None = None
    heartbeat_t: float | None = None
    position: np.ndarray | None = None  # local NED, m
    velocity: np.ndarray = field(default_factory=lambda: np.zeros(3))  # NED, m/s
    position_t: float | None = None
    position_boot_ms: int | None = None
    roll: float = 0.0
    pitch: float = 0.0
    yaw: float = 0.0
    yaw_rate: float = 0.0
    attitude_t: float | None = None
    lat: float | None = None  # deg
    lon: float | None = None
    alt_amsl: float | None = None  # m
    relative_alt: float | None = None  # m above home
    battery_voltage: float | None = None  # V
    battery_remaining: int | None = None  # %
    statustexts: list[str] = field(default_factory=list)

    @property
    def mode_name(self) -> str:
        return "UNKNOWN" if self.mode is None else COPTER_MODES.get(self.mode, str(self.mode))


class AutopilotClient:
    """A MAVLink companion-computer client for ArduCopter (see the module docstring)."""

    def __init__(self, connection: str, baud: int = 57600, source_component: int = mavlink.MAV_COMP_ID_ONBOARD_COMPUTER,
                 signing_key: bytes | None = None, heartbeat_period: float = 1.0,
                 clock: Callable[[], float] = time.monotonic) -> None:
        self.connection = connection
        try:
            self.master = mavutil.mavlink_connection(connection, baud=baud, source_system=255,
                                                     source_component=source_component, dialect="ardupilotmega",
                                                     autoreconnect=True)
        except Exception as exc:  # noqa: BLE001 - pymavlink raises many kinds
            raise AutopilotError(f"{connection}: cannot open MAVLink connection ({exc})") from exc
        self.master.mav.robust_parsing = True
        self.signing_key = signing_key
        if signing_key is not None:
            self.master.setup_signing(signing_key, sign_outgoing=True, allow_unsigned_callback=None)
        self.clock = clock
        self.heartbeat_period = heartbeat_period
        self.last_heartbeat_sent: float | None = None
        self.heartbeats_sent = 0
        self.target_system = 0
        self.target_component = 0
        self.telemetry = Telemetry()
        self.acks: dict[int, tuple[int, float]] = {}  # command -> (result, time)
        self.listeners: list[Callable[[Any], None]] = []

    # --------------------------------------------------------------- plumbing
    def close(self) -> None:
        with contextlib.suppress(Exception):
            self.master.close()

    def heartbeat(self) -> None:
        """Send one companion HEARTBEAT (MAV_TYPE_ONBOARD_CONTROLLER, MAV_AUTOPILOT_INVALID)."""
        self.master.mav.heartbeat_send(mavlink.MAV_TYPE_ONBOARD_CONTROLLER, mavlink.MAV_AUTOPILOT_INVALID, 0, 0,
                                       mavlink.MAV_STATE_ACTIVE)
        self.last_heartbeat_sent = self.clock()
        self.heartbeats_sent += 1

    def service(self) -> None:
        """Call once per control-loop cycle: heartbeat when due, then read everything pending."""
        now = self.clock()
        if self.last_heartbeat_sent is None or now - self.last_heartbeat_sent >= self.heartbeat_period:
            self.heartbeat()
        self.poll()

    def poll(self, timeout: float = 0.0) -> int:
        """Handle every message waiting (blocking up to ``timeout`` s for the first). Returns the count."""
        n = 0
        while True:
            try:
                if n == 0 and timeout > 0:
                    msg = self.master.recv_match(blocking=True, timeout=timeout)
                else:
                    msg = self.master.recv_msg()
            except (OSError, ConnectionError) as exc:
                log.warning("MAVLink receive error on %s: %s", self.connection, exc)
                return n
            if msg is None:
                return n
            n += 1
            self._handle(msg)

    def _handle(self, msg: Any) -> None:
        t = msg.get_type()
        if t == "BAD_DATA":
            return
        now = self.clock()
        tel = self.telemetry
        src_sys = msg.get_srcSystem()
        if t == "HEARTBEAT":
            if msg.autopilot == mavlink.MAV_AUTOPILOT_INVALID or msg.type in (mavlink.MAV_TYPE_GCS,
                                                                             mavlink.MAV_TYPE_ONBOARD_CONTROLLER):
                return
            if self.target_system == 0:
                self.target_system, self.target_component = src_sys, msg.get_srcComponent()
                self.master.mav.srcSystem = src_sys  # companion identity: the vehicle's system id
                self.master.target_system, self.master.target_component = self.target_system, self.target_component
                log.info("autopilot found: system %d component %d", src_sys, self.target_component)
            if src_sys != self.target_system:
                return
            tel.mode = int(msg.custom_mode)
            tel.armed = bool(msg.base_mode & mavlink.MAV_MODE_FLAG_SAFETY_ARMED)
            tel.system_status = int(msg.system_status)
            tel.heartbeat_t = now
        elif self.target_system and src_sys != self.target_system:
            return
        elif t == "LOCAL_POSITION_NED":
            tel.position = np.array([msg.x, msg.y, msg.z], dtype=np.float64)
            tel.velocity = np.array([msg.vx, msg.vy, msg.vz], dtype=np.float64)
            tel.position_t = now
            tel.position_boot_ms = int(msg.time_boot_ms)
        elif t == "ATTITUDE":
            tel.roll, tel.pitch, tel.yaw, tel.yaw_rate = float(msg.roll), float(msg.pitch), float(msg.yaw), \
                float(msg.yawspeed)
            tel.attitude_t = now
        elif t == "GLOBAL_POSITION_INT":
            tel.lat, tel.lon = msg.lat / 1e7, msg.lon / 1e7
            tel.alt_amsl, tel.relative_alt = msg.alt / 1000.0, msg.relative_alt / 1000.0
        elif t == "SYS_STATUS":
            tel.battery_voltage = msg.voltage_battery / 1000.0
            tel.battery_remaining = int(msg.battery_remaining)
        elif t == "COMMAND_ACK":
            self.acks[int(msg.command)] = (int(msg.result), now)
        elif t == "STATUSTEXT":
            text = msg.text if isinstance(msg.text, str) else msg.text.decode(errors="replace")
            tel.statustexts.append(text.rstrip("\x00"))
            del tel.statustexts[:-50]
            log.info("autopilot: %s", text.rstrip("\x00"))
        for cb in self.listeners:
            cb(msg)

    # ------------------------------------------------------------- handshake
    def connect(self, timeout: float = 10.0) -> None:
        """Wait for the autopilot's HEARTBEAT (sending ours meanwhile, so ``udpout`` peers learn us)."""
        deadline = self.clock() + timeout
        while self.clock() < deadline:
            self.service()
            if self.target_system:
                return
            self.poll(timeout=0.2)
        raise AutopilotError(f"{self.connection}: no autopilot HEARTBEAT within {timeout:.0f} s")

    def command(self, command: int, *params: float, retries: int = 3, timeout: float = 1.0,
                accept_in_progress: bool = False) -> int:
        """COMMAND_LONG with up to 7 params; waits for its COMMAND_ACK, retrying (confirmation++).

        Returns the MAV_RESULT; raises :class:`AutopilotError` when no ACK came after ``retries``.
        Heartbeats keep going while waiting.
        """
        p = list(params) + [0.0] * (7 - len(params))
        for attempt in range(retries):
            self.acks.pop(command, None)
            self.master.mav.command_long_send(self.target_system, self.target_component, command, attempt, *p[:7])
            deadline = self.clock() + timeout
            while self.clock() < deadline:
                self.service()
                self.poll(timeout=0.02)
                if command in self.acks:
                    result = self.acks[command][0]
                    if result == mavlink.MAV_RESULT_IN_PROGRESS and not accept_in_progress:
                        continue
                    return result
            log.warning("no COMMAND_ACK for command %d (attempt %d/%d)", command, attempt + 1, retries)
        raise AutopilotError(f"{self.connection}: no COMMAND_ACK for command {command} after {retries} tries")

    def request_message_interval(self, message_id: int, rate_hz: float) -> bool:
        """MAV_CMD_SET_MESSAGE_INTERVAL: stream ``message_id`` at ``rate_hz`` (<= 0 disables)."""
        interval = -1 if rate_hz <= 0 else int(1e6 / rate_hz)
        return self.command(mavlink.MAV_CMD_SET_MESSAGE_INTERVAL, message_id, interval) == mavlink.MAV_RESULT_ACCEPTED

    def request_telemetry(self, streams: dict[int, float] | None = None) -> dict[int, bool]:
        """Ask for LOCAL_POSITION_NED, ATTITUDE, GLOBAL_POSITION_INT and SYS_STATUS (or ``streams``)."""
        return {mid: self.request_message_interval(mid, hz) for mid, hz in (streams or DEFAULT_STREAMS).items()}

    # ------------------------------------------------------------------ modes
    def set_mode(self, mode: int | str, retries: int = 3, timeout: float = 1.0) -> None:
        """MAV_CMD_DO_SET_MODE (custom mode) with the ACK checked; raises AutopilotError if refused."""
        number = MODE_NUMBERS[mode.upper()] if isinstance(mode, str) else int(mode)
        result = self.command(mavlink.MAV_CMD_DO_SET_MODE, mavlink.MAV_MODE_FLAG_CUSTOM_MODE_ENABLED, number,
                              retries=retries, timeout=timeout)
        if result != mavlink.MAV_RESULT_ACCEPTED:
            raise AutopilotError(f"mode {COPTER_MODES.get(number, number)} refused (MAV_RESULT {result})")
        self.telemetry.mode = number

    def wait(self, predicate: Callable[[Telemetry], bool], timeout: float, what: str) -> None:
        """Service the link until ``predicate(telemetry)`` holds; AutopilotError after ``timeout`` s."""
        deadline = self.clock() + timeout
        while self.clock() < deadline:
            self.service()
            if predicate(self.telemetry):
                return
            self.poll(timeout=0.05)
        raise AutopilotError(f"timed out after {timeout:.0f} s waiting for {what}")

    def arm(self) -> None:
        """MAV_CMD_COMPONENT_ARM_DISARM; ArduPilot ACKs ACCEPTED only once the motors are armed."""
        result = self.command(mavlink.MAV_CMD_COMPONENT_ARM_DISARM, 1)
        if result != mavlink.MAV_RESULT_ACCEPTED:
            raise AutopilotError(f"arming refused (MAV_RESULT {result})")
        self.telemetry.armed = True

    def disarm(self, force: bool = False) -> None:
        result = self.command(mavlink.MAV_CMD_COMPONENT_ARM_DISARM, 0, 21196 if force else 0)
        if result != mavlink.MAV_RESULT_ACCEPTED:
            raise AutopilotError(f"disarming refused (MAV_RESULT {result})")

    def takeoff(self, altitude: float, timeout: float = 30.0, tolerance: float = 0.05) -> None:
        """GUIDED, arm, MAV_CMD_NAV_TAKEOFF to ``altitude`` m above home, wait until reached."""
        self.wait(lambda t: t.position is not None, 5.0, "LOCAL_POSITION_NED")
        assert self.telemetry.position is not None
        z0 = float(self.telemetry.position[2])
        self.set_mode("GUIDED")
        self.arm()
        result = self.command(mavlink.MAV_CMD_NAV_TAKEOFF, 0, 0, 0, math.nan, 0, 0, altitude)
        if result != mavlink.MAV_RESULT_ACCEPTED:
            raise AutopilotError(f"takeoff refused (MAV_RESULT {result})")
        self.wait(lambda t: t.position is not None and -(t.position[2] - z0) >= altitude - tolerance, timeout,
                  f"take-off to {altitude:.2f} m")

    # --------------------------------------------------------------- guidance
    def send_velocity_yaw(self, velocity_ned: np.ndarray, yaw: float) -> None:
        """SET_POSITION_TARGET_LOCAL_NED, MAV_FRAME_LOCAL_NED, velocity (m/s) + absolute yaw (rad)."""
        v = np.asarray(velocity_ned, dtype=np.float64).reshape(3)
        boot_ms = int(self.clock() * 1000) & 0xFFFFFFFF
        self.master.mav.set_position_target_local_ned_send(
            boot_ms, self.target_system, self.target_component, mavlink.MAV_FRAME_LOCAL_NED, TYPE_MASK_VELOCITY_YAW,
            0.0, 0.0, 0.0, float(v[0]), float(v[1]), float(v[2]), 0.0, 0.0, 0.0, float(yaw), 0.0)
