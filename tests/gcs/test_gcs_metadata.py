"""Frame metadata is validated once at ingest against the contract (gcs/metadata.py): a part
that does not match is left out, logged once per vehicle and field, counted; the frame is still
processed."""

from __future__ import annotations

import logging
import time
from pathlib import Path

from gcs.config import GCSSettings
from gcs.db.engine import make_engine, upgrade
from gcs.metadata import MetadataIngest, home_of, pose_of
from gcs.metrics import Registry
from gcs.station import GroundStation
from tests.gcs.gcs_synthetic import Box, SyntheticWorld

BAD = {"index": 3, "pose": [0.0, 0.0, 1.5, 0.0, 0.0, 0.0, 0.0],
       "telemetry": {"mode": "GUIDED", "battery_pct": 300, "home": {"lat": 95.0, "lon": 8.0}},
       "navigator": "not an object", "flight": 7}


def test_malformed_parts_are_left_out_logged_once_and_counted(caplog) -> None:
    reg = Registry()
    ingest = MetadataIngest(reg)
    with caplog.at_level(logging.WARNING, logger="gcs.metadata"):
        for _ in range(5):
            meta = ingest.parse("uav1", BAD)
    assert meta.telemetry is not None and meta.telemetry.mode == "GUIDED" and meta.telemetry.battery_pct is None
    assert meta.navigator is None and pose_of(meta) is None and home_of(meta) is None and meta.flight == "7"
    counter = reg.get("gcs_metadata_invalid_total")
    assert counter is not None and counter.value(vehicle="uav1", field="telemetry") == 10  # battery_pct, home
    assert counter.value(vehicle="uav1", field="pose") == 5 and counter.value(vehicle="uav1", field="navigator") == 5
    lines = [r for r in caplog.records if "does not match the contract" in r.getMessage()]
    assert 3 <= len(lines) <= 5  # once per field, not once per frame
    assert ingest.parse("uav1", "garbage").model_dump() == {}


def test_unknown_keys_are_kept_and_counted() -> None:
    reg = Registry()
    ingest = MetadataIngest(reg)
    for _ in range(3):
        meta = ingest.parse("uav1", {"index": 1, "wind": 3, "telemetry": {"mode": "AUTO", "battery": 0.9}})
    assert meta.telemetry is not None and meta.telemetry.wire() == {"mode": "AUTO", "battery": 0.9}
    counter = reg.get("gcs_metadata_unknown_total")
    assert counter is not None and counter.value(vehicle="uav1", field="wind") == 3
    assert counter.value(vehicle="uav1", field="telemetry.battery") == 3


def test_a_frame_with_malformed_metadata_is_still_processed(tmp_path: Path) -> None:
    world = SyntheticWorld(boxes=[Box(1.0, 0.09)])
    engine = make_engine(f"sqlite:///{tmp_path / 'gcs.db'}")
    upgrade(engine)
    st = GroundStation(GCSSettings(data_dir=tmp_path / "var"), engine)
    f = world.frame("uav1", 0, 1.0, t0=time.time())
    pose = f.metadata["pose"]
    f.metadata.update(telemetry={"mode": "GUIDED", "armed": "perhaps"}, navigator=[1, 2])
    result = st.process(f)
    assert result is not None and len(result.intruders) == 1  # detection ran, with the (valid) pose
    v = st.vehicle("uav1")
    assert v is not None and v.telemetry == {"mode": "GUIDED"} and v.track and list(v.track[-1][1:]) == pose[:3]
    assert st.metrics.get("gcs_metadata_invalid_total").value(vehicle="uav1", field="telemetry") == 1
