"""Alerts written straight into a ground station's database (the triage tests need many alerts
without flying for minutes): one vehicle, two flights, ``n`` alerts spread over the last hour."""

from __future__ import annotations

import time
from pathlib import Path

from sqlalchemy import create_engine
from sqlalchemy.orm import Session

from gcs.db.models import Alert, Flight, Vehicle

CLASSES = ("excavator", "truck", "car", "person")


def seed_alerts(db_url: str, n: int, vehicle: str = "uav1") -> list[int]:
    """``n`` new alerts (ids returned, newest first): the first half in flight 1 (an hour ago), the rest now."""
    engine = create_engine(db_url)
    now = time.time()
    with Session(engine) as s:
        v = s.get(Vehicle, vehicle) or Vehicle(id=vehicle, first_seen=now - 4000, last_seen=now)
        s.add(v)
        flights = [Flight(vehicle_id=vehicle, key=f"seed-{k}-{now:.0f}", started_at=now - 3700 + 3000 * k,
                          last_frame_at=now - 3000 + 3000 * k, mission={"scale": "test-rig 1:50"}) for k in (0, 1)]
        s.add_all(flights)
        s.flush()
        rows = []
        for i in range(n):
            old = i < n // 2
            t = now - (3600 if old else 300) + 10 * i
            rows.append(Alert(key=f"seed-{now:.0f}-{i}", vehicle_id=vehicle, flight_id=flights[0 if old else 1].id,
                              class_name=CLASSES[i % 4], class_votes={CLASSES[i % 4]: 3.0}, score_max=0.9,
                              score_mean=0.8, observations=5, first_seen=t, last_seen=t + 5, t_first=t, t_last=t + 5,
                              active=False, in_row=True, distance_to_pipeline=0.05 + 0.001 * i, size_l=0.18,
                              size_w=0.07, size_h=0.07, status="new", created_at=t, updated_at=t))
        s.add_all(rows)
        s.commit()
        ids = [r.id for r in rows]
    engine.dispose()
    return ids[::-1]


def station_db_url(data_dir: Path) -> str:
    return f"sqlite:///{data_dir / 'gcs.db'}"
