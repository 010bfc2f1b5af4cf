"""The events the station publishes have the shapes of their models (gcs/api/schemas.py), the
ones the dashboard's generated types describe."""

from __future__ import annotations

import time
from pathlib import Path

from gcs_synthetic import Box, SyntheticWorld

from gcs.api import schemas
from gcs.config import AlertSettings, GCSSettings
from gcs.db.engine import make_engine, upgrade
from gcs.station import GroundStation

MODELS = {"vehicle.online": schemas.VehicleEvent, "vehicle.offline": schemas.VehicleEvent,
          "telemetry": schemas.TelemetryEvent, "frame": schemas.FrameEvent, "link": schemas.LinkEvent,
          "alert.new": schemas.AlertOut, "alert.update": schemas.AlertOut, "alert.end": schemas.AlertOut,
          "alert.clip": schemas.AlertClipEvent, "alert.loiter_offer": schemas.LoiterOfferEvent}


def test_published_events_validate_against_their_models(tmp_path: Path) -> None:
    engine = make_engine(f"sqlite:///{tmp_path / 'gcs.db'}")
    upgrade(engine)
    settings = GCSSettings(data_dir=tmp_path / "var", alerts=AlertSettings(confirm_frames=2))
    st = GroundStation(settings, engine)
    sub = st.bus.subscribe(None)
    st.writer.start()
    world = SyntheticWorld(boxes=[Box(0.6, 0.08, 0.09, 0.036, 0.029)])
    t0 = time.time()
    for i in range(30):
        f = world.frame("uav1", i, i * 0.03, t0=t0)
        f.metadata["telemetry"]["home"] = {"lat": 52.0, "lon": -0.6, "alt": 100.0}
        st.process(f)
        time.sleep(0.02)  # the frame and telemetry events are rate-limited by wall time
    assert st.writer.flush()
    st.writer.stop()
    seen: dict[str, int] = {}
    while (ev := sub.get(timeout=0.2)) is not None:
        model = MODELS.get(ev.type)
        assert model is not None, ev.type
        out = model.model_validate(ev.data)
        assert not out.model_extra, (ev.type, out.model_extra)  # every key it sends is declared
        seen[ev.type] = seen.get(ev.type, 0) + 1
    assert {"vehicle.online", "telemetry", "frame", "alert.new"} <= set(seen), seen
