"""Several ground station processes against one PostgreSQL server: four aircraft split across two
processes, one of them handed over from one process to the other mid-flight (as after a
failover): no duplicate alert, one flight per aircraft, every alert present in both APIs."""

from __future__ import annotations

import time
from pathlib import Path

import pytest
from harness import GcsProcess, UdpImpairer, keyring_dir, wait_until

from gcs.loadgen import CAR, Box, SimulatedAircraft, SyntheticScene


@pytest.mark.slow
def test_two_processes_one_database_no_duplicates(pg_url: str, tmp_path: Path) -> None:
    vehicles = ["uav1", "uav2", "uav3", "uav4"]
    keys = keyring_dir(tmp_path / "keys", vehicles)
    boxes = [Box(0.8, 0.09), Box(1.7, -0.08, **CAR)]
    a = GcsProcess(tmp_path / "a", database_url=pg_url, key_file=tmp_path / "keys")
    b = GcsProcess(tmp_path / "b", database_url=pg_url, key_file=tmp_path / "keys")
    a.start()
    b.start()
    relay = UdpImpairer(a.udp)  # uav2 reaches its ground station through this (switchable) address
    air = []
    try:
        for v in vehicles:
            target = relay.address if v == "uav2" else (a.udp if v == "uav1" else b.udp)
            air.append(SimulatedAircraft(target, keys[v], scene=SyntheticScene(boxes=boxes, seed=len(air)), fps=10,
                                         speed=0.35, length=2.3, flight=f"{v}-mission").start())
        # the first pass: every aircraft's two intruders, on its own ground station
        # (both APIs show the one database: wait per vehicle)
        wait_until(lambda: all(len(a.alerts(vehicle=v)) >= 2 for v in vehicles), 60, 0.5, "first-pass alerts")
        before = {x["key"] for x in a.alerts(vehicle="uav2")}
        assert len(before) == 2
        relay.target = b.udp  # failover: uav2 now streams to the other process
        uav2 = air[1]
        n0 = uav2.sent
        wait_until(lambda: uav2.sent >= n0 + uav2.frames_per_pass + 10, 60, 0.5, "a pass of uav2 on the other GCS")
        for x in air:
            x.stop()
        time.sleep(2.0)
        for g in (a, b):
            wait_until(lambda g=g: g.metric("gcs_spool_pending") == 0 and g.metric("gcs_db_queue_depth") == 0, 20,
                       0.5, "writers idle")
        alerts_a, alerts_b = a.alerts(), b.alerts()
        assert sorted(x["id"] for x in alerts_a) == sorted(x["id"] for x in alerts_b)  # one database
        by_vehicle: dict[str, list[dict]] = {}
        for x in alerts_a:
            by_vehicle.setdefault(x["vehicle_id"], []).append(x)
        assert {v: len(xs) for v, xs in by_vehicle.items()} == dict.fromkeys(vehicles, 2), by_vehicle
        assert len({x["key"] for x in alerts_a}) == 8
        assert {x["key"] for x in by_vehicle["uav2"]} == before  # re-sighted on B: the same alerts
        flights = a.get("/api/v1/flights").json()
        assert flights["total"] == 4 and {f["vehicle_id"] for f in flights["items"]} == set(vehicles)
        assert b.metric("gcs_frames_processed_total", vehicle="uav2") > 0
    finally:
        for x in air:
            x.stop()
        relay.close()
        a.stop()
        b.stop()
