"""The companion client against the simulated ArduCopter over real UDP sockets on 127.0.0.1."""

from __future__ import annotations

import math
import time
from typing import Any

import numpy as np
import pytest
from aphelpers import client_for, running_sim, spin, wait_until
from pymavlink import mavutil

from onboard.autopilot.client import TYPE_MASK_VELOCITY_YAW, AutopilotError
from onboard.autopilot.signing import load_signing_key
from onboard.sim.autopilot import EARTH_RADIUS

mavlink = mavutil.mavlink


def test_type_mask_is_velocity_plus_yaw() -> None:
    assert TYPE_MASK_VELOCITY_YAW == 2503
    assert not TYPE_MASK_VELOCITY_YAW & mavlink.POSITION_TARGET_TYPEMASK_VX_IGNORE
    assert not TYPE_MASK_VELOCITY_YAW & mavlink.POSITION_TARGET_TYPEMASK_YAW_IGNORE


def test_companion_identity_heartbeat_and_mode_tracking() -> None:
    with running_sim(sysid=7) as sim:
        seen: list[Any] = []
        orig = sim.handle

        def spy(m: Any) -> None:
            if m.get_type() == "HEARTBEAT":
                seen.append((time.monotonic(), m))
            orig(m)

        sim.handle = spy  # type: ignore[method-assign]
        c = client_for(sim)
        spin(c, 3.2)  # service() every 50 ms: the heartbeat still goes at 1 Hz
        assert c.target_system == 7 and c.target_component == 1
        hb = [(t, m) for t, m in seen if m.get_srcComponent() == mavlink.MAV_COMP_ID_ONBOARD_COMPUTER]
        assert len(hb) >= 3
        assert all(m.get_srcSystem() == 7 for _, m in hb[1:])  # the vehicle's system id once known
        assert hb[-1][1].type == mavlink.MAV_TYPE_ONBOARD_CONTROLLER
        assert hb[-1][1].autopilot == mavlink.MAV_AUTOPILOT_INVALID
        gaps = np.diff([t for t, _ in hb[1:]])
        assert np.all((gaps > 0.8) & (gaps < 1.3)), gaps
        assert c.telemetry.mode == 4 and c.telemetry.mode_name == "GUIDED"  # from HEARTBEAT custom_mode
        c.set_mode("LOITER")
        assert wait_until(lambda: sim.mode == 5, 1.0)
        c.set_mode("GUIDED")
        c.close()


def test_message_intervals_follow_set_message_interval() -> None:
    with running_sim() as sim:
        c = client_for(sim)
        counts: dict[str, int] = {}
        assert c.request_message_interval(mavlink.MAVLINK_MSG_ID_LOCAL_POSITION_NED, 20.0)
        assert c.request_message_interval(mavlink.MAVLINK_MSG_ID_ATTITUDE, 0)  # disable
        assert c.request_telemetry({mavlink.MAVLINK_MSG_ID_SYS_STATUS: 2.0}) == {mavlink.MAVLINK_MSG_ID_SYS_STATUS: True}
        spin(c, 0.3)
        c.listeners.append(lambda m: counts.__setitem__(m.get_type(), counts.get(m.get_type(), 0) + 1))
        spin(c, 2.0)
        assert 30 <= counts.get("LOCAL_POSITION_NED", 0) <= 50
        assert counts.get("ATTITUDE", 0) == 0
        assert 3 <= counts.get("SYS_STATUS", 0) <= 6
        assert 1 <= counts.get("HEARTBEAT", 0) <= 3
        c.close()


def test_every_command_long_is_acknowledged() -> None:
    with running_sim() as sim:
        c = client_for(sim)
        assert c.command(mavlink.MAV_CMD_DO_SET_SERVO, 1, 1500) == mavlink.MAV_RESULT_UNSUPPORTED
        assert c.command(mavlink.MAV_CMD_NAV_TAKEOFF, 0, 0, 0, 0, 0, 0, 1.0) == mavlink.MAV_RESULT_DENIED  # disarmed
        assert c.command(mavlink.MAV_CMD_DO_SET_MODE, 1, 99) == mavlink.MAV_RESULT_DENIED
        with pytest.raises(AutopilotError):
            c.set_mode(99)
        # a ground station's start-up requests
        params: list[Any] = []
        mission: list[Any] = []
        c.listeners.append(lambda m: params.append(m) if m.get_type() == "PARAM_VALUE" else None)
        c.listeners.append(lambda m: mission.append(m) if m.get_type() == "MISSION_COUNT" else None)
        c.master.mav.param_request_list_send(c.target_system, c.target_component)
        c.master.mav.mission_request_list_send(c.target_system, c.target_component)
        spin(c, 0.5)
        assert params and len(params) == params[0].param_count
        assert "GUID_TIMEOUT" in {p.param_id for p in params}
        assert len(mission) == 1 and mission[0].count == 0
        c.close()


def test_takeoff_guided_velocity_yaw_and_global_position() -> None:
    with running_sim(start=(2.0, -1.0)) as sim:
        c = client_for(sim)
        c.request_telemetry()
        c.takeoff(1.0, tolerance=0.03)
        assert c.telemetry.armed and sim.armed
        p0 = c.telemetry.position.copy()
        yaw = math.radians(90)
        spin(c, 2.5, lambda: c.send_velocity_yaw(np.array([0.3, 0.1, 0.0]), yaw), period=0.1)
        tel = c.telemetry
        np.testing.assert_allclose(tel.velocity[:2], [0.3, 0.1], atol=0.02)
        assert abs(math.remainder(tel.yaw - yaw, 2 * math.pi)) < math.radians(2)
        moved = tel.position - p0
        assert 0.55 <= moved[0] <= 0.8 and abs(moved[1] - moved[0] / 3) < 0.03
        spin(c, 1.5, lambda: c.send_velocity_yaw(np.zeros(3), yaw), period=0.1)  # hover: both streams agree
        # GLOBAL_POSITION_INT from the NED origin's latitude/longitude
        lat0, lon0, _ = sim.origin
        assert tel.lat == pytest.approx(lat0 + math.degrees(tel.position[0] / EARTH_RADIUS), abs=3e-7)
        assert tel.lon == pytest.approx(
            lon0 + math.degrees(tel.position[1] / (EARTH_RADIUS * math.cos(math.radians(lat0)))), abs=3e-7)
        assert tel.relative_alt == pytest.approx(1.0, abs=0.05)
        c.close()


def test_guided_timeout_brakes_to_zero_velocity() -> None:
    with running_sim() as sim:
        c = client_for(sim)
        c.request_telemetry()
        c.master.mav.param_set_send(c.target_system, c.target_component, b"GUID_TIMEOUT", 1.0,
                                    mavlink.MAV_PARAM_TYPE_REAL32)
        c.takeoff(0.8)
        spin(c, 1.5, lambda: c.send_velocity_yaw(np.array([0.4, 0.0, 0.0]), 0.0), period=0.1)
        assert c.telemetry.velocity[0] == pytest.approx(0.4, abs=0.03)
        t_stop = time.monotonic()
        assert wait_until(lambda: abs(c.telemetry.velocity[0]) < 0.02, 4.0, c)  # heartbeats go on, targets stop
        assert time.monotonic() - t_stop >= 0.9  # not before GUID_TIMEOUT
        assert sim.mode == 4 and any("Guided timeout" in s for s in c.telemetry.statustexts)
        c.close()


def test_loiter_holds_rtl_returns_home_and_lands() -> None:
    with running_sim() as sim:
        c = client_for(sim)
        c.request_telemetry()
        for name, value in ((b"RTL_ALT", 70.0), (b"LAND_SPEED", 60.0)):
            c.master.mav.param_set_send(c.target_system, c.target_component, name, value,
                                        mavlink.MAV_PARAM_TYPE_REAL32)
        c.takeoff(0.6)
        spin(c, 1.0, lambda: c.send_velocity_yaw(np.array([0.5, 0.0, 0.0]), 0.0), period=0.1)
        c.set_mode("LOITER")
        spin(c, 1.5)
        held = c.telemetry.position.copy()
        spin(c, 1.0)
        assert np.linalg.norm(c.telemetry.position - held) < 0.03
        assert np.linalg.norm(c.telemetry.velocity) < 0.03
        c.set_mode("RTL")
        assert wait_until(lambda: sim.rtl_phase == "return", 3.0, c)
        assert -sim.vehicle.position[2] >= 0.65  # climbed to RTL_ALT first
        assert wait_until(lambda: not sim.armed, 12.0, c)
        assert np.linalg.norm(sim.vehicle.position[:2] - sim.home[:2]) < 0.08
        assert sim.vehicle.position[2] == pytest.approx(0.0, abs=0.01)
        c.close()


def test_signing_rejects_unsigned_commands(tmp_path) -> None:  # noqa: ANN001
    keyfile = tmp_path / "key.txt"
    keyfile.write_text("correct horse battery staple\n")
    key = load_signing_key(keyfile)
    assert len(key) == 32
    (tmp_path / "hex.txt").write_text(key.hex())
    assert load_signing_key(tmp_path / "hex.txt") == key
    with running_sim(signing_key=key) as sim:
        c = client_for(sim, signing_key=key)
        c.set_mode("LOITER")
        assert sim.mode == 5
        c.close()
        intruder = client_for(sim)  # the vehicle's (signed) heartbeats are readable ...
        with pytest.raises(AutopilotError):  # ... but unsigned commands are dropped
            intruder.command(mavlink.MAV_CMD_DO_SET_MODE, 1, 4, retries=1, timeout=0.5)
        assert sim.mode == 5
        intruder.close()
