"""Onboard faults with the real agent (``python -m onboard fly --sim``, closed loop over MAVLink):

- the ground station disappears (SIGKILLed, never restarted) mid-flight: the agent keeps
  following the pipeline to the end of the route, its link queue stays bounded and its memory flat;
- the autopilot link drops (a relay between agent and autopilot stops passing datagrams both ways):
  the agent stops commanding (its datagrams stop; it aborts with a clear message) and the
  simulated autopilot, no longer hearing the companion, switches to LOITER and brakes to a hover.
"""

from __future__ import annotations

import json
import subprocess
import threading
import time
from pathlib import Path

import numpy as np
import pytest
from harness import PY, ROOT, GcsProcess, UdpImpairer, make_key, rss_kib, wait_until

from onboard.link.sender import LinkConfig
from onboard.sim.autopilot import SimAutopilot

METADATA_QUEUE = LinkConfig(gcs=("127.0.0.1", 1)).metadata_queue


@pytest.mark.slow
def test_ground_station_disappears_agent_keeps_following(tmp_path: Path) -> None:
    key_path = tmp_path / "uav1.key"
    make_key(key_path, "uav1")
    gcs = GcsProcess(tmp_path / "var", key_file=key_path).start()
    report = tmp_path / "fly.json"
    fly = subprocess.Popen([PY, "-m", "onboard", "fly", "--sim", "--render", "truth", "--speed", "0.25",
                            "--gcs", f"127.0.0.1:{gcs.udp_port}", "--key-file", str(key_path),
                            "--report", str(report), "--max-duration", "80"],
                           cwd=ROOT, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    rss: list[tuple[float, int]] = []
    try:
        wait_until(lambda: (gcs.get("/api/v1/vehicles/uav1").json().get("frames") or 0) > 20
                   if gcs.get("/api/v1/vehicles/uav1").status_code == 200 else False, 60, 0.5,
                   "frames from the aircraft at the ground station")
        gcs.kill()  # the ground station is gone for good
        t_kill = time.monotonic()
        while fly.poll() is None and time.monotonic() - t_kill < 90:
            rss.append((time.monotonic() - t_kill, rss_kib(fly.pid)))
            time.sleep(0.5)
        out = fly.communicate(timeout=30)[0]
    finally:
        if fly.poll() is None:
            fly.kill()
            fly.wait(10)
        gcs.stop()
    assert fly.returncode == 0, out[-3000:]
    rep = json.loads(report.read_text())
    assert rep["completed"] and rep["ended"] == "completed", rep
    assert rep["cross_track_rms_m"] is not None and rep["cross_track_rms_m"] < 0.05
    link = rep["link"]
    # bounded: never more queued than the link's metadata queue, nothing left at the end
    assert link["pending_max"] <= METADATA_QUEUE + 2, link
    assert link["pending_end"] <= METADATA_QUEUE, link
    assert link["frames_submitted"] > 100
    # flat memory after the ground station vanished (first samples are the start-up)
    kib = np.array([k for t, k in rss if t >= 2.0 and k > 0])
    assert len(kib) >= 6, rss
    assert kib.max() - kib[:3].mean() < 40 * 1024, rss  # < 40 MB growth over the rest of the flight
    print(f"agent after the GCS vanished: RSS {kib[:3].mean() / 1024:.0f} -> {kib.max() / 1024:.0f} MB max, "
          f"link pending max {link['pending_max']}, send errors {link['send_errors']}")


def test_autopilot_link_drops_agent_stops_and_autopilot_brakes(tmp_path: Path) -> None:
    sim = SimAutopilot(listen=["udpin:127.0.0.1:0"], comp_timeout=1.5, guid_timeout=3.0)
    th = threading.Thread(target=sim.run, kwargs={"duration": 120.0}, daemon=True)
    th.start()
    relay = UdpImpairer(("127.0.0.1", sim.address[1]))
    fly = subprocess.Popen([PY, "-m", "onboard", "fly", "--sim", "--render", "truth", "--speed", "0.3",
                            "--connect", f"udpout:127.0.0.1:{relay.port}", "--max-duration", "60"],
                           cwd=ROOT, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    try:
        flying = wait_until(lambda: sim.mode == 4 and -sim.vehicle.position[2] > 0.9
                            and float(np.hypot(*sim.vehicle.velocity[:2])) > 0.2, 40, 0.1, "cruise under the agent")
        assert flying
        relay.cutting = True  # the link drops: nothing passes either way
        t_cut = time.monotonic()
        # the autopilot notices the silent companion and brakes to a hover, in the air
        wait_until(lambda: sim.companion_lost and sim.mode == 5, 1.5 + 2.0, 0.05, "LOITER on companion loss")
        wait_until(lambda: float(np.linalg.norm(sim.vehicle.velocity)) < 0.02, 4.0, 0.05, "braked to a stop")
        t_stopped = time.monotonic() - t_cut
        assert sim.armed and -sim.vehicle.position[2] > 0.8
        # the agent stops commanding: it gives up on the silent autopilot and sends nothing more
        out = fly.communicate(timeout=20)[0]
        t_exit = time.monotonic() - t_cut
        sent_after_exit = relay.counts["in"]
        time.sleep(1.0)
        assert relay.counts["in"] == sent_after_exit
        assert fly.returncode != 0 and "no autopilot HEARTBEAT" in out, out[-2000:]
        assert t_exit < 5.0 + 3.0, t_exit
        assert relay.counts["cut"] > 0
        print(f"link cut: autopilot braked to a hover in {t_stopped:.1f} s; agent stopped commanding and exited "
              f"after {t_exit:.1f} s")
    finally:
        if fly.poll() is None:
            fly.kill()
            fly.wait(10)
        relay.close()
        sim.stop()
        th.join(timeout=5)

