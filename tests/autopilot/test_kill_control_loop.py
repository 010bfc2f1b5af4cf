"""Kill the real control loop (``python -m onboard fly``) mid-flight: the autopilot notices and brakes."""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
from aphelpers import running_sim, wait_until

ROOT = Path(__file__).resolve().parents[2]


def test_heartbeats_stop_and_vehicle_brakes_when_the_loop_dies() -> None:
    with running_sim(comp_timeout=1.5, guid_timeout=3.0) as sim:
        port = sim.address[1]
        proc = subprocess.Popen(
            [sys.executable, "-m", "onboard", "fly", "--sim", "--render", "truth", "--speed", "0.3",
             "--connect", f"udpout:127.0.0.1:{port}", "--max-duration", "60"],
            cwd=ROOT, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        try:
            # wait until the loop flies the route: GUIDED, airborne, moving at the cruise speed
            flying = wait_until(lambda: sim.mode == 4 and -sim.vehicle.position[2] > 0.9
                                and float(np.hypot(*sim.vehicle.velocity[:2])) > 0.25, 30.0)
            assert flying, "the control loop never reached cruise"
            seen_before = sim.companion_seen_t
            assert seen_before is not None and sim.now() - seen_before < 1.2  # 1 Hz heartbeats arriving
            os.kill(proc.pid, signal.SIGKILL)
            proc.wait(timeout=5)
            t_kill = sim.now()
        finally:
            if proc.poll() is None:
                proc.kill()
                proc.wait(timeout=5)
        # the heartbeats stop ...
        time.sleep(1.2)
        assert sim.companion_seen_t is not None and sim.companion_seen_t <= t_kill + 0.05
        # ... the autopilot declares the companion lost, switches to LOITER and brakes to a stop
        assert wait_until(lambda: sim.companion_lost and sim.mode == 5, 3.0)
        assert any("Companion heartbeat lost" in s for s in sim.statustexts)
        assert wait_until(lambda: float(np.linalg.norm(sim.vehicle.velocity)) < 0.02, 3.0)
        assert sim.now() - t_kill < 1.5 + 1.0 + 3.0
        assert sim.armed and -sim.vehicle.position[2] > 0.8  # holding in the air, not falling
