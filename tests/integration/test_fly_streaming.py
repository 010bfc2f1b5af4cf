"""``python -m onboard fly --sim --gcs ...``: the flying agent streams to a ground receiver and obeys it.

Real UDP on 127.0.0.1: the closed loop (simulated autopilot over MAVLink, fast "truth"
renderer) streams to an in-test :mod:`gcs.ingest` receiver, which sends the link's commands.
"""

from __future__ import annotations

import json
import math
import os
import signal
import socket
import subprocess
import sys
import threading
import time
from collections.abc import Callable
from pathlib import Path
from typing import Any

import numpy as np
import pytest

from gcs.ingest import ReceivedFrame, start_receiver_thread
from onboard.agent import (
    CommandBridge,
    GroundControl,
    LocalOrigin,
    max_cross_follow,
    navigator_snapshot,
    telemetry_snapshot,
)
from onboard.autopilot.client import AutopilotError, Telemetry
from onboard.link import Command, CommandResult, Keyring, generate_key, write_key_file
from onboard.navigation.navigator import LoiterReason, Navigator, NavigatorConfig, NavState

ROOT = Path(__file__).resolve().parents[2]
FAST = ["--sim", "--render", "truth", "--speed", "0.4", "--rate-of-turn", "1.2", "--end-hold", "0.5",
        "--max-duration", "60"]


def _free_port() -> int:
    with socket.socket(socket.AF_INET, socket.SOCK_DGRAM) as s:
        s.bind(("127.0.0.1", 0))
        return int(s.getsockname()[1])


class _Frames:
    """Thread-safe record of the frames a receiver delivers."""

    def __init__(self) -> None:
        self.lock = threading.Lock()
        self.items: list[tuple[float, ReceivedFrame]] = []

    def __call__(self, f: ReceivedFrame) -> None:
        with self.lock:
            self.items.append((time.monotonic(), f))

    def since(self, t: float) -> list[ReceivedFrame]:
        with self.lock:
            return [f for ti, f in self.items if ti >= t]

    def wait(self, pred: Callable[[ReceivedFrame], bool], timeout: float, since: float = 0.0) -> ReceivedFrame:
        deadline = time.monotonic() + timeout
        while time.monotonic() < deadline:
            for f in self.since(since):
                if pred(f):
                    return f
            time.sleep(0.05)
        last = self.since(0.0)[-1:]
        raise AssertionError(f"no such frame within {timeout} s; last: {last[0].metadata if last else None}")


def _fly(args: list[str], log: Path) -> subprocess.Popen[bytes]:
    out = log.open("wb")
    return subprocess.Popen([sys.executable, "-m", "onboard", "fly", *args], cwd=ROOT, stdout=out,
                            stderr=subprocess.STDOUT)


def _finish(p: subprocess.Popen[bytes], timeout: float) -> int:
    try:
        return p.wait(timeout=timeout)
    except subprocess.TimeoutExpired:
        p.send_signal(signal.SIGTERM)
        try:
            p.wait(timeout=10)
        except subprocess.TimeoutExpired:
            p.kill()
        raise


# --------------------------------------------------------------------------- end to end
def test_fly_streams_and_obeys_the_ground_station(tmp_path: Path) -> None:
    entry = generate_key("t1")
    key = write_key_file(entry, tmp_path / "t1.key")
    frames = _Frames()
    rx = start_receiver_thread("127.0.0.1", 0, Keyring([entry]), on_frame=frames)
    report = tmp_path / "flight.json"
    log = tmp_path / "fly.log"
    p = _fly([*FAST, "--gcs", f"127.0.0.1:{rx.address[1]}", "--key-file", str(key), "--report", str(report)], log)
    try:
        # --- metadata: telemetry, detection, navigator state and the camera pose
        f = frames.wait(lambda f: f.navigator.get("state") == "following" and f.detection is not None
                        and f.detection.pipeline, 60.0)
        tel, nav, meta = f.telemetry, f.navigator, f.metadata
        assert f.vehicle_id == "t1" and f.camera is not None
        assert tel["mode"] == "GUIDED" and tel["armed"] is True
        assert abs(tel["altitude_m"] - 1.0) < 0.1 and abs(tel["rel_alt"] - 1.0) < 0.1
        assert 0.0 <= tel["heading_deg"] < 360.0 and tel["ground_speed_mps"] >= 0.0
        assert len(tel["local_ned"]) == 3 and abs(tel["local_ned"][2] + 1.0) < 0.1
        assert tel["battery_v"] > 10 and 0 <= tel["battery_pct"] <= 100
        assert abs(tel["lat"] - 52.0737) < 1e-3 and abs(tel["lon"] + 0.6266) < 1e-3  # the sim's default origin
        assert tel["home"] == pytest.approx({"lat": 52.0737, "lon": -0.6266, "alt": 110.0}, abs=2e-7)
        assert {"roll", "pitch", "yaw"} <= set(tel)
        assert len(f.detection.segments) >= 1 and f.detection.plane is not None
        assert nav["offset_m"] == pytest.approx(0.20) and nav["pipeline"] is True and len(nav["target"]) == 2
        pose = np.asarray(meta["pose"])
        assert pose.shape == (7,) and np.linalg.norm(pose[:3] - np.asarray(tel["local_ned"])) < 0.15
        assert meta["flight"].startswith("t1-rig-3seg-")

        # --- loiter: accepted, the navigator holds and the autopilot is in LOITER
        ack = rx.send_command("t1", "loiter")
        assert ack.result is CommandResult.ACCEPTED, ack
        assert "LOITER" in ack.message
        t_ack = time.monotonic()
        held = frames.wait(lambda f: f.navigator.get("state") == "loitering" and f.telemetry.get("mode") == "LOITER",
                           3.0, since=t_ack)
        assert held.navigator["reason"] == "threat"
        time.sleep(1.5)
        still = frames.since(time.monotonic() - 0.6)
        assert still and all(s.telemetry["ground_speed_mps"] < 0.05 for s in still)
        assert all(s.navigator["state"] == "loitering" for s in still)

        # --- resume: following again in GUIDED
        ack = rx.send_command("t1", "resume")
        assert ack.result is CommandResult.ACCEPTED and "resuming" in ack.message, ack
        frames.wait(lambda f: f.navigator.get("state") in ("following", "turning")
                    and f.telemetry.get("mode") == "GUIDED", 3.0, since=time.monotonic())

        # --- set_offset: out of range rejected, in range applied; set_stream by the link
        bad = rx.send_command("t1", "set_offset", {"offset_m": 5.0})
        assert bad.result is CommandResult.REJECTED and "outside" in bad.message
        ok = rx.send_command("t1", "set_offset", {"offset_m": 0.22})
        assert ok.result is CommandResult.ACCEPTED, ok
        frames.wait(lambda f: f.navigator.get("offset_m") == pytest.approx(0.22), 3.0, since=time.monotonic())
        st = rx.send_command("t1", "set_stream", {"fps": 5})
        assert st.result is CommandResult.ACCEPTED

        # --- rtl: the autopilot returns and lands; the agent stops guiding and ends the flight
        ack = rx.send_command("t1", "rtl")
        assert ack.result is CommandResult.ACCEPTED and "RTL" in ack.message, ack
        frames.wait(lambda f: f.telemetry.get("mode") == "RTL" and f.navigator.get("state") == "rtl", 3.0,
                    since=time.monotonic())
        rc = _finish(p, 60)
        assert rc == 0, log.read_text()[-3000:]
        late = rx.send_command("t1", "loiter", timeout=1.5)
        assert late.result is not CommandResult.ACCEPTED  # nobody flies any more
        stats = rx.stats()["vehicles"]["t1"]
    finally:
        if p.poll() is None:
            p.kill()
            p.wait()
        rx.stop()

    r = json.loads(report.read_text())
    assert r["ended"] == "rtl" and r["completed"] is False
    cmds = [(c["command"], c["result"]) for c in r["ground_commands"]]
    assert cmds == [("loiter", "accepted"), ("resume", "accepted"), ("set_offset", "rejected"),
                    ("set_offset", "accepted"), ("rtl", "accepted")]
    assert r["loiter_events"][0]["reason"] == "threat"
    assert [(c["from"], c["to"]) for c in r["offset_changes"]] == [(0.2, 0.22)]
    modes = [m["mode"] for m in r["mode_changes"]]
    assert "LOITER" in modes and "GUIDED" in modes
    link = r["link"]
    assert link["secure"] is True and link["vehicle_id"] == "t1"
    assert link["commands_received"] == 6 and link["rx_auth_failures"] == 0
    assert abs(link["frames_submitted"] - r["frames"]) <= 3
    assert stats["auth_failures"] == 0 and stats["metadata_received"] >= 0.98 * link["frames_submitted"]


def test_fly_keeps_flying_without_a_ground_station(tmp_path: Path) -> None:
    """Nobody listens on the ground port and the cap is tight: the flight completes, the link queue is bounded."""
    report = tmp_path / "flight.json"
    log = tmp_path / "fly.log"
    p = _fly([*FAST, "--gcs", f"127.0.0.1:{_free_port()}", "--insecure", "--vehicle-id", "lost1", "--max-kbps", "64",
              "--report", str(report)], log)
    rc = _finish(p, 90)
    assert rc == 0, log.read_text()[-3000:]
    r = json.loads(report.read_text())
    assert r["completed"] is True and r["ended"] == "completed"
    assert r["cross_track_rms_m"] <= 0.02 and r["cross_track_max_m"] <= 0.06
    link = r["link"]
    assert link["secure"] is False and link["vehicle_id"] == "lost1"
    assert abs(link["frames_submitted"] - r["frames"]) <= 3  # every perception frame was handed to the link
    # bounded: at most LinkConfig.metadata_queue (256) records + the image slot wait; all are accounted for
    assert 0 <= link["pending_max"] <= 257 and 0 <= link["pending_end"] <= 257
    assert link["metadata_records"] + link["metadata_dropped"] + link["pending_end"] == link["frames_submitted"]
    assert link["images_sent"] < link["frames_submitted"]  # 64 kbit/s cannot carry the images: dropped, not queued


def test_fly_rejects_bad_link_options(tmp_path: Path) -> None:
    run = subprocess.run([sys.executable, "-m", "onboard", "fly", *FAST, "--gcs", "127.0.0.1:9"], cwd=ROOT,
                         capture_output=True, text=True, timeout=60)
    assert run.returncode == 2 and "--key-file" in run.stderr
    bad = tmp_path / "bad.key"
    bad.write_text("{not json")
    run = subprocess.run([sys.executable, "-m", "onboard", "fly", *FAST, "--gcs", "127.0.0.1:9", "--key-file", str(bad)],
                         cwd=ROOT, capture_output=True, text=True, timeout=60)
    assert run.returncode == 2 and "bad.key" in run.stderr
    run = subprocess.run([sys.executable, "-m", "onboard", "fly", *FAST, "--gcs", "nohost", "--insecure"], cwd=ROOT,
                         capture_output=True, text=True, timeout=60)
    assert run.returncode == 2 and "HOST:PORT" in run.stderr
    # the ground station address comes from the onboard settings too (ONBOARD_LINK__GCS)
    env = {**os.environ, "ONBOARD_LINK__GCS": "127.0.0.1:9", "ONBOARD_LINK__KEY_FILE": str(bad)}
    run = subprocess.run([sys.executable, "-m", "onboard", "fly", *FAST], cwd=ROOT, capture_output=True, text=True,
                         timeout=60, env=env)
    assert run.returncode == 2 and "bad.key" in run.stderr


# ------------------------------------------------------------------------------- units
class _FakeAutopilot:
    def __init__(self, refuse: bool = False) -> None:
        self.telemetry = Telemetry(mode=4, armed=True)
        self.modes: list[str] = []
        self.refuse = refuse

    def set_mode(self, mode: int | str, retries: int = 3, timeout: float = 1.0) -> None:
        if self.refuse:
            raise AutopilotError(f"mode {mode} refused (MAV_RESULT 4)")
        self.modes.append(str(mode))


def _cmd(kind: str, **params: Any) -> Command:
    return Command(1, kind, params)


def test_ground_control_policy() -> None:
    nav = Navigator(NavigatorConfig(cross_follow=0.2))
    ap = _FakeAutopilot()
    gc = GroundControl(nav, ap, max_offset=0.3, clock=lambda: 12.0)
    assert gc.apply(_cmd("loiter"))[0] is CommandResult.ACCEPTED and nav.holds == {"threat"}
    res, msg = gc.apply(_cmd("resume"))
    assert res is CommandResult.ACCEPTED and "resuming" in msg and not nav.holds
    assert "nothing to resume" in gc.apply(_cmd("resume"))[1]
    assert gc.apply(_cmd("set_offset", offset_m=0.31))[0] is CommandResult.REJECTED
    assert gc.apply(_cmd("set_offset", offset_m=-0.1))[0] is CommandResult.REJECTED
    assert nav.config.cross_follow == 0.2
    assert gc.apply(_cmd("set_offset", offset_m=0.25))[0] is CommandResult.ACCEPTED and nav.config.cross_follow == 0.25
    assert gc.apply(_cmd("rtl"))[0] is CommandResult.ACCEPTED and ap.modes == ["RTL"] and gc.override == "rtl"
    res, msg = gc.apply(_cmd("loiter"))  # takes the vehicle back from the RTL
    assert res is CommandResult.ACCEPTED and "RTL cancelled" in msg and gc.override is None
    gc.apply(_cmd("rtl"))
    assert gc.apply(_cmd("resume"))[0] is CommandResult.ACCEPTED and gc.override is None
    # at the end of the pipeline there is nothing to resume
    nav.state, nav.reason = NavState.LOITERING, LoiterReason.END_OF_PIPELINE.value
    assert gc.apply(_cmd("resume"))[0] is CommandResult.REJECTED
    # disarmed: navigation commands are refused; an autopilot refusal is reported
    ap.telemetry.armed = False
    assert gc.apply(_cmd("loiter"))[0] is CommandResult.REJECTED
    gc2 = GroundControl(Navigator(), _FakeAutopilot(refuse=True), 0.3)
    res, msg = gc2.apply(_cmd("rtl"))
    assert res is CommandResult.REJECTED and "refused" in msg and gc2.override is None
    assert [e["result"] for e in gc.log][:3] == ["accepted", "accepted", "accepted"] and gc.log[0]["t"] == 12.0


def test_command_bridge_hands_over_and_times_out() -> None:
    bridge = CommandBridge(wait_s=0.3, run_s=1.0)
    res, msg = bridge.on_command(_cmd("loiter"))
    assert res is CommandResult.REJECTED and "starting" in msg
    bridge.set_phase("flying", True)
    out: dict[str, Any] = {}
    th = threading.Thread(target=lambda: out.setdefault("ack", bridge.on_command(_cmd("loiter"))))
    th.start()
    deadline = time.monotonic() + 2.0
    pending = []
    while not pending and time.monotonic() < deadline:
        pending = bridge.take()
        time.sleep(0.01)
    assert len(pending) == 1
    bridge.complete(pending[0], CommandResult.ACCEPTED, "done")
    th.join(2.0)
    assert out["ack"] == (CommandResult.ACCEPTED, "done")
    t0 = time.monotonic()
    res, msg = bridge.on_command(_cmd("rtl"))  # nobody takes it
    assert res is CommandResult.FAILED and 0.25 <= time.monotonic() - t0 < 1.0
    assert bridge.take() == []  # a timed-out command is never applied later
    bridge.set_phase("finished", False)
    assert bridge.on_command(_cmd("resume"))[0] is CommandResult.REJECTED


def test_snapshots_use_the_dashboard_keys() -> None:
    tel = Telemetry(mode=4, armed=True, position=np.array([1.0, 2.0, -1.0]), velocity=np.array([0.3, 0.4, 0.0]),
                    yaw=-math.pi / 2, lat=52.0, lon=-0.6, alt_amsl=111.0, relative_alt=1.02, battery_voltage=16.1,
                    battery_remaining=77)
    origin = LocalOrigin()
    assert origin.from_reference(52.0, -0.6, 111.0, tel.position, np.zeros(3), "global_position")
    d = telemetry_snapshot(tel, np.array([0.5, 0.0, 0.0]), origin)
    assert d["mode"] == "GUIDED" and d["armed"] is True and d["altitude_m"] == 1.02
    assert d["heading_deg"] == 270.0 and d["ground_speed_mps"] == 0.5
    assert d["local_ned"] == [1.5, 2.0, -1.0] and d["battery_v"] == 16.1 and d["battery_pct"] == 77
    # the origin is 1 m south, 2 m west and 1 m below the reference point
    h = d["home"]
    assert h["lat"] == pytest.approx(52.0 - math.degrees(1.0 / 6378137.0), abs=1e-8)
    assert h["lon"] == pytest.approx(-0.6 - math.degrees(2.0 / (6378137.0 * math.cos(math.radians(52.0)))), abs=1e-8)
    assert h["alt"] == pytest.approx(110.0)
    assert not origin.from_reference(0.0, 0.0, 0.0, np.zeros(3), np.zeros(3), "global_position")  # frozen
    assert origin.from_reference(52.0, -0.6, 110.0, np.zeros(3), np.zeros(3), "home_position")  # better source
    nav = Navigator(NavigatorConfig(cross_follow=0.2))
    nd = navigator_snapshot(nav, None)
    assert nd == {"state": "searching", "reason": "", "offset_m": 0.2, "frame": "world"}
    assert navigator_snapshot(nav, None, "rtl")["state"] == "rtl"


def test_max_cross_follow_keeps_the_pipe_in_view(vga_camera: Any) -> None:
    # 640 px wide, fx 570.3: the footprint half-width at 1 m is 0.561 m; half of it
    assert max_cross_follow(vga_camera, 1.0) == pytest.approx(0.5 * 320 / 570.3)
