"""The two commands end to end, as separate processes over loopback UDP."""

from __future__ import annotations

import json
import signal
import socket
import subprocess
import sys
import time
from pathlib import Path

import numpy as np

from onboard.dataset import FlightReader
from onboard.link import generate_key, write_key_file

ROOT = Path(__file__).resolve().parents[2]


def _free_port() -> int:
    s = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    s.bind(("127.0.0.1", 0))
    port = s.getsockname()[1]
    s.close()
    return port


def test_stream_into_ingest_then_sigint_writes_stats(tmp_path, vga_flight) -> None:
    key = write_key_file(generate_key("uav1"), tmp_path / "uav1.key")
    port = _free_port()
    stats_path = tmp_path / "stats.json"
    rec = tmp_path / "rec"
    ingest = subprocess.Popen(
        [sys.executable, "-m", "gcs", "ingest", "--listen", f"127.0.0.1:{port}", "--key-file", str(key),
         "--stats-json", str(stats_path), "--record", str(rec), "--interval", "0.5"],
        cwd=ROOT, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    try:
        line = ingest.stdout.readline()
        assert "listening" in line, line
        t0 = time.monotonic()
        out = subprocess.run(
            [sys.executable, "-m", "onboard", "stream", "--source", f"dataset:{vga_flight}", "--gcs",
             f"127.0.0.1:{port}", "--key-file", str(key), "--fps", "12", "--max-kbps", "100000",
             "--linger", "0.2"], cwd=ROOT, capture_output=True, text=True, timeout=60)
        assert out.returncode == 0, out.stderr
        assert time.monotonic() - t0 < 30
        time.sleep(0.8)
        ingest.send_signal(signal.SIGINT)
        rest, _ = ingest.communicate(timeout=15)
        assert ingest.returncode == 0, rest
    finally:
        if ingest.poll() is None:
            ingest.kill()
    assert "uav1:" in rest and "final uav1" in rest
    stats = json.loads(stats_path.read_text())
    v = stats["vehicles"]["uav1"]
    for k in ("frames_started", "frames_complete", "metadata_received", "datagrams_received", "datagrams_lost",
              "fec_recovered", "auth_failures", "malformed", "latency_ms_p50", "latency_ms_p95", "kbps"):
        assert k in v
    assert v["frames_complete"] == 6 and v["metadata_received"] == 6 and v["auth_failures"] == 0
    # the recording of what arrived is the original flight, bit for bit
    src, got = list(FlightReader(vga_flight)), list(FlightReader(rec / "uav1"))
    assert len(got) == len(src)
    for a, b in zip(src, got, strict=True):
        assert np.array_equal(a.depth, b.depth)


def test_commands_exit_2_on_bad_input(tmp_path) -> None:
    run = [sys.executable, "-m", "onboard", "stream", "--source", f"dataset:{tmp_path / 'nope'}", "--gcs",
           "127.0.0.1:9", "--insecure"]
    out = subprocess.run(run, cwd=ROOT, capture_output=True, text=True, timeout=60)
    assert out.returncode == 2 and "nope" in out.stderr
    out = subprocess.run([sys.executable, "-m", "gcs", "ingest", "--key-file", str(tmp_path / "missing.key")],
                         cwd=ROOT, capture_output=True, text=True, timeout=60)
    assert out.returncode == 2 and "missing.key" in out.stderr


def test_detect_hook_feeds_pipeline_detections(vga_flight) -> None:
    from onboard.link.cli import load_detector
    from onboard.mission import mission_for_flight
    from onboard.perception.types import PipelineDetection

    src = FlightReader(vga_flight)
    detect = load_detector(src.camera, mission_for_flight(vga_flight))
    assert detect is not None
    det = detect(next(iter(src)))
    assert isinstance(det, PipelineDetection) and det.frame == 0
    assert "pipeline" in det.to_json()
