"""Issue 20 item 4: a stream with the wrong or an unknown key is logged (rate-limited), counted per
source in /metrics and on the dashboard, and ``gcs replay`` fails when nothing was accepted."""

from __future__ import annotations

import re
import subprocess
import time
import urllib.request
from pathlib import Path

import pytest
from webharness import SCREENSHOTS, Station, replay_argv, shot, wait_until

from onboard.link.auth import KeyEntry, generate_key, load_key_file, write_key_file


def _replay(station: Station, flight: Path, key_file: Path) -> subprocess.CompletedProcess[str]:
    argv = replay_argv(station, flight, 20.0)
    argv[argv.index("--key-file") + 1] = str(key_file)
    return subprocess.run([*argv, "--frames", "4"], capture_output=True, text=True, timeout=120)


@pytest.fixture(scope="module")
def bad_keys(station: Station, tmp_path_factory: pytest.TempPathFactory) -> dict[str, Path]:
    """A key file with the station's vehicle id and key id but other key bytes, and an unknown key id."""
    good = load_key_file(station.key_file)
    tmp = tmp_path_factory.mktemp("keys")
    wrong = write_key_file(KeyEntry(good.vehicle_id, good.key_id, generate_key("uav1").key), tmp / "wrong.key")
    unknown = write_key_file(generate_key("uav9"), tmp / "unknown.key")
    return {"wrong_key": wrong, "unknown_key": unknown}


def test_replay_with_a_bad_key_fails_and_is_counted_per_source(station: Station, intruder_flight: Path,
                                                                bad_keys: dict[str, Path]) -> None:
    took = {}
    for reason, key_file in bad_keys.items():
        t0 = time.monotonic()
        r = _replay(station, intruder_flight, key_file)
        took[reason] = time.monotonic() - t0
        assert r.returncode == 1, (reason, r.stdout, r.stderr[-1500:])
        assert "accepted nothing" in r.stderr and station.udp in r.stderr
    rows = wait_until(lambda: {x["reason"]: x for x in station.get("/api/v1/link/rejected")["items"]}.keys()
                      >= {"wrong_key", "unknown_key"} and station.get("/api/v1/link/rejected")["items"], 10.0,
                      what="both refusals listed")
    by_reason = {x["reason"]: x for x in rows}
    assert re.fullmatch(r"\d+ datagrams from 127\.0\.0\.1:\d+ with an unknown key \(claiming vehicle uav9\)",
                        by_reason["unknown_key"]["text"])
    assert "with the wrong key" in by_reason["wrong_key"]["text"]
    with urllib.request.urlopen(station.base + "/metrics", timeout=5) as resp:  # noqa: S310 - loopback
        metrics = resp.read().decode()
    for reason, row in by_reason.items():
        assert f'gcs_link_rejected_datagrams{{reason="{reason}",source="{row["source"]}"}} {row["count"]}' in metrics
    # logged, at most once per source every 10 s (one replay = one source port)
    log = station.log_path.read_text()
    for reason, pattern in (("unknown_key", "with an unknown key claiming vehicle 'uav9'"),
                            ("wrong_key", "with the wrong key claiming vehicle 'uav1'")):
        lines = len(re.findall(pattern, log))
        assert 1 <= lines <= 1 + took[reason] / 10.0 < by_reason[reason]["count"], (reason, lines, took)


def test_dashboard_shows_the_refused_sources(page_and_log, station: Station, intruder_flight: Path,
                                            bad_keys: dict[str, Path]) -> None:
    page, _ = page_and_log
    if not station.get("/api/v1/link/rejected")["items"]:
        _replay(station, intruder_flight, bad_keys["unknown_key"])
    page.goto(station.base + "/")
    item = page.locator("#link-rejected li[data-reason=unknown_key]").first
    item.wait_for(timeout=15000)
    assert re.search(r"datagrams from 127\.0\.0\.1:\d+ with an unknown key", item.inner_text())
    shot(page, "link-rejected.png", clip=page.locator("#vehicle-panel").bounding_box())
    assert (SCREENSHOTS / "link-rejected.png").is_file()
