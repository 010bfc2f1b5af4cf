"""Part of frame assembly: which vehicle and which flight a frame belongs to.

A frame whose metadata names a flight (``flight``) joins that flight (a new key ends the
vehicle's current flight: its tracks end). A vehicle whose frames carry no flight id resumes its
most recent flight when that flight saw a frame less than ``resume_flight_s`` ago; that flight's
recent alerts are kept in :attr:`VehicleState.restored` for the tracker
(:meth:`gcs.stages.row.RowStage.restore_tracks`), so an intruder still in view keeps its alert.
"""

from __future__ import annotations

import logging
import threading
import time
import uuid

from sqlalchemy import Engine, select
from sqlalchemy.orm import Session

from gcs.config import GCSSettings
from gcs.db.models import Alert, Flight
from gcs.stages.publish import Publication
from gcs.stages.state import FrameLike, VehicleState
from gcs.stages.store import Storage
from onboard.contract import FrameMetadata

__all__ = ["FlightBook"]

log = logging.getLogger(__name__)


class FlightBook:
    """The station's vehicles (``vehicles``, by id) and the opening / resuming / ending of flights."""

    def __init__(self, settings: GCSSettings, engine: Engine, storage: Storage, publication: Publication,
                 vehicles: dict[str, VehicleState], vehicles_lock: threading.Lock) -> None:
        self.settings = settings
        self.engine = engine
        self.storage = storage
        self.publication = publication
        self.vehicles = vehicles
        self.vehicles_lock = vehicles_lock

    def vehicle_for(self, frame: FrameLike, meta: FrameMetadata) -> VehicleState:
        """The state of the frame's vehicle; a new flight key ends the current flight first."""
        vid = str(frame.vehicle_id)
        key = meta.flight
        st = self.vehicles.get(vid)
        if st is not None and (key is None or key == st.flight_key):
            return st
        if st is not None:
            self.end_flight(st)
        st = self.open_flight(vid, key)
        with self.vehicles_lock:
            self.vehicles[vid] = st
        self.publication.vehicle_online(st)
        return st

    def open_flight(self, vid: str, key: str | None) -> VehicleState:
        """Find the flight to continue (same key, or recent one) or start a new one."""
        now = time.time()
        flight_row, restored = self._find_flight(vid, key, now)
        if flight_row is not None:
            st = VehicleState(vid, flight_row.key, flight_id=flight_row.id, flight_started=flight_row.started_at,
                              frames=flight_row.frames)
            log.info("vehicle %s: resuming flight %s (id %d, %d alerts to re-associate)", vid, st.flight_key,
                     flight_row.id, len(restored))
        else:
            new_key = key or time.strftime("%Y%m%dT%H%M%S", time.gmtime(now)) + "-" + uuid.uuid4().hex[:6]
            st = VehicleState(vid, new_key, flight_started=now)
            log.info("vehicle %s: new flight %s", vid, new_key)
        st.restored = restored
        self.storage.submit_flight(st, force=True)
        return st

    def _find_flight(self, vid: str, key: str | None, now: float) -> tuple[Flight | None, list[Alert]]:
        """The stored flight to continue and its alerts seen within the re-association window."""
        restored: list[Alert] = []
        flight_row: Flight | None = None
        try:
            with Session(self.engine) as s:
                if key is not None:
                    flight_row = s.execute(select(Flight).where(Flight.vehicle_id == vid, Flight.key == key)).scalar()
                elif self.settings.resume_flight_s > 0:
                    flight_row = s.execute(select(Flight).where(Flight.vehicle_id == vid)
                                           .order_by(Flight.last_frame_at.desc()).limit(1)).scalar()
                    if flight_row is not None and now - flight_row.last_frame_at > self.settings.resume_flight_s:
                        flight_row = None
                if flight_row is not None:
                    since = now - max(self.settings.alerts.reassociate_s, self.settings.alerts.end_after_s)
                    restored = list(s.execute(select(Alert).where(Alert.flight_id == flight_row.id,
                                                                  Alert.last_seen >= since)).scalars())
                    s.expunge_all()
        except Exception as exc:  # noqa: BLE001 - database down: start a new flight, alerts still spool
            log.error("vehicle %s: cannot look up its flights (%s); starting a new flight", vid, exc)
            flight_row, restored = None, []
        return flight_row, restored

    def end_flight(self, st: VehicleState) -> None:
        """End every track of the vehicle's current flight (their alerts end)."""
        if st.tracker is not None:
            with st.track_lock:
                for ev in st.tracker.end_all():
                    self.storage.alert_event(st, ev, None)
