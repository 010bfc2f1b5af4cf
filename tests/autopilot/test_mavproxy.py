"""A real ground station, MAVProxy, connects to the simulated autopilot, changes its mode and sees it move.

MAVProxy pulls in opencv-python, which would break our OpenCV, so it lives in its own venv:
``make mavproxy`` (``python3 -m venv .venv-mavproxy && .venv-mavproxy/bin/pip install mavproxy``).
"""

from __future__ import annotations

import os
import re
import subprocess
import threading
import time
from pathlib import Path

import pytest
from aphelpers import running_sim, wait_until

ROOT = Path(__file__).resolve().parents[2]
MAVPROXY = Path(os.environ.get("MAVPROXY", ROOT / ".venv-mavproxy" / "bin" / "mavproxy.py"))


def test_mavproxy_connects_changes_mode_and_sees_the_vehicle_move(system_dep) -> None:
    system_dep(MAVPROXY, "make mavproxy creates .venv-mavproxy")
    with running_sim() as sim:
        proc = subprocess.Popen(
            [str(MAVPROXY), f"--master=udpout:127.0.0.1:{sim.address[1]}", "--no-state", "--quadcopter",
             "--default-modules=cmdlong,arm,mode,param,wp,misc"],
            stdin=subprocess.PIPE, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, bufsize=1, cwd=ROOT)
        lines: list[str] = []
        threading.Thread(target=lambda: lines.extend(iter(proc.stdout.readline, "")), daemon=True).start()  # type: ignore[union-attr]

        def say(cmd: str) -> None:
            assert proc.stdin is not None
            proc.stdin.write(cmd + "\n")
            proc.stdin.flush()

        def printed(pattern: str, timeout: float) -> bool:
            return wait_until(lambda: any(re.search(pattern, ln) for ln in lines), timeout)

        try:
            assert printed(r"Detected vehicle 1:1", 20.0), "".join(lines)
            assert printed(r"Received \d+ parameters", 10.0), "".join(lines)  # PARAM_REQUEST_LIST answered
            say("mode loiter")
            assert printed(r"DO_SET_MODE: ACCEPTED", 5.0) and wait_until(lambda: sim.mode == 5, 2.0)
            say("mode guided")
            assert wait_until(lambda: sim.mode == 4, 5.0)
            say("arm throttle")
            assert printed(r"COMPONENT_ARM_DISARM: ACCEPTED", 5.0) and sim.armed
            say("takeoff 1")
            assert printed(r"NAV_TAKEOFF: ACCEPTED", 5.0)
            assert wait_until(lambda: -sim.vehicle.position[2] > 0.95, 10.0)
            say("velocity 0.4 0 0")  # SET_POSITION_TARGET_LOCAL_NED from the GCS
            time.sleep(1.5)
            n0 = float(sim.vehicle.position[0])
            lines.clear()
            say("status LOCAL_POSITION_NED")
            assert printed(r"LOCAL_POSITION_NED \{.*x : ", 5.0)
            seen = [ln for ln in lines if "LOCAL_POSITION_NED {" in ln][-1]
            x = float(re.search(r"x : (-?[\d.e+-]+)", seen).group(1))  # type: ignore[union-attr]
            z = float(re.search(r"z : (-?[\d.e+-]+)", seen).group(1))  # type: ignore[union-attr]
            assert x > 0.2 and abs(x - n0) < 0.3  # MAVProxy sees it moving north ...
            assert z == pytest.approx(-1.0, abs=0.08)  # ... at the take-off altitude
            say("mode loiter")
            assert wait_until(lambda: sim.mode == 5, 5.0)
        finally:
            proc.kill()
            proc.wait(timeout=5)
