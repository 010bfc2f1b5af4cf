"""Tables of the geographic picture (issue #16): pipeline routes and the patrol record of flights.

- ``routes``: a pipeline centre line imported from a GIS file, stored as a GeoJSON geometry
  (LineString / MultiLineString, WGS84 ``[lon, lat]`` degrees, RFC 7946) with the pipe's
  diameter and height above ground and the right-of-way width (metres), and its length
  (metres, along the WGS84 ellipsoid through a local tangent plane: :mod:`gcs.geo.store`).
- ``track_points``: the flight's track, at most one point per ``GeoSettings.track_period_s``
  (0.5 s, 2 Hz): position (WGS84 and local NED around home), the key telemetry (mode, height
  above home, ground speed, battery, link quality) and the camera footprint's radius on the
  ground (metres) from which coverage is computed. Keyed by ``(flight_id, t)``: the writer's
  replayed journal never duplicates a point. Removed with their flight (retention).
"""

from __future__ import annotations

from typing import Any

from sqlalchemy import JSON, Double, ForeignKey, Index, Integer, String, UniqueConstraint
from sqlalchemy.orm import Mapped, mapped_column

from gcs.db.models import Base

__all__ = ["Route", "TrackPoint"]


class Route(Base):
    """A pipeline route (see module doc)."""

    __tablename__ = "routes"

    id: Mapped[int] = mapped_column(Integer, primary_key=True, autoincrement=True)
    name: Mapped[str] = mapped_column(String(200))
    geometry: Mapped[dict[str, Any]] = mapped_column(JSON)
    diameter_m: Mapped[float] = mapped_column(Double)
    height_m: Mapped[float] = mapped_column(Double)
    row_width_m: Mapped[float] = mapped_column(Double)
    length_m: Mapped[float] = mapped_column(Double)
    vertices: Mapped[int] = mapped_column(Integer)
    min_lon: Mapped[float] = mapped_column(Double)
    min_lat: Mapped[float] = mapped_column(Double)
    max_lon: Mapped[float] = mapped_column(Double)
    max_lat: Mapped[float] = mapped_column(Double)
    source_file: Mapped[str | None] = mapped_column(String(255))
    source_format: Mapped[str | None] = mapped_column(String(16))
    created_at: Mapped[float] = mapped_column(Double, index=True)
    created_by: Mapped[str | None] = mapped_column(String(128))


class TrackPoint(Base):
    """One sample of a flight's track and telemetry (see module doc)."""

    __tablename__ = "track_points"
    __table_args__ = (UniqueConstraint("flight_id", "t", name="uq_track_points_flight_t"),
                      Index("ix_track_points_t", "t"))

    id: Mapped[int] = mapped_column(Integer, primary_key=True, autoincrement=True)
    flight_id: Mapped[int] = mapped_column(ForeignKey("flights.id", ondelete="CASCADE"))
    t: Mapped[float] = mapped_column(Double, doc="wall time at the ground station, Unix s")
    t_sensor: Mapped[float | None] = mapped_column(Double, doc="sensor time of the frame, s")
    lat: Mapped[float | None] = mapped_column(Double)
    lon: Mapped[float | None] = mapped_column(Double)
    alt: Mapped[float | None] = mapped_column(Double, doc="WGS84 ellipsoid height, m")
    north: Mapped[float | None] = mapped_column(Double, doc="local NED around home, m")
    east: Mapped[float | None] = mapped_column(Double)
    down: Mapped[float | None] = mapped_column(Double)
    height_m: Mapped[float | None] = mapped_column(Double, doc="camera height above home, m")
    speed_mps: Mapped[float | None] = mapped_column(Double, doc="ground speed, m/s")
    heading_deg: Mapped[float | None] = mapped_column(Double)
    mode: Mapped[str | None] = mapped_column(String(32))
    battery_pct: Mapped[float | None] = mapped_column(Double)
    battery_v: Mapped[float | None] = mapped_column(Double)
    link_q: Mapped[float | None] = mapped_column(Double, doc="link quality 0..100 (the sender's q)")
    footprint_m: Mapped[float | None] = mapped_column(Double, doc="radius of the ground disc the camera sees, m")
    fp_north: Mapped[float | None] = mapped_column(Double, doc="centre of that disc, local NED, m")
    fp_east: Mapped[float | None] = mapped_column(Double)
    fp_lat: Mapped[float | None] = mapped_column(Double, doc="centre of that disc, WGS84 degrees")
    fp_lon: Mapped[float | None] = mapped_column(Double)
