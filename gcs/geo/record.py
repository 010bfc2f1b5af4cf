"""The lasting patrol record of a flight: one track point per period, made from a frame's pose and
telemetry, for the database writer (``Op("track", ...)``, table ``track_points``).

Frames (all metres): the pose is the depth camera's in the world frame of the poses (local NED
around home, or ENU: ``world_frame``); it is turned into local NED, then into WGS84 with the
flight's home (pymap3d ``ned2geodetic``). Without a home, the autopilot's own ``lat``/``lon`` of
the telemetry are used, and without either only the local position is kept.

Camera footprint (what coverage is computed from): the ground is taken as the horizontal plane
through home (``down = 0``; the simulator's and a flat site's ground). The footprint is the disc
around the point where the optical axis meets the ground, of radius ``h * tan(half-FOV)`` with
``h`` the camera's height above that plane and the *smallest* half field of view of the depth
camera (``min(cx, W - cx) / fx``, ``min(cy, H - cy) / fy``): the disc inscribed in the image's
footprint whatever the heading, so coverage is never over-stated. A camera looking more than 60
degrees off nadir, or farther from the ground along its axis than the depth sensor's
``max_depth``, sees nothing usable: footprint 0.
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np

__all__ = ["footprint", "track_point_data"]

_ENU_TO_NED = np.array([[0.0, 1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, -1.0]])
#: the optical axis may be this far off nadir (cos 60 deg = 0.5) for a footprint to count
_MIN_AXIS_DOWN = 0.5


def footprint(camera: Any, R_ned: np.ndarray, p_ned: np.ndarray) -> tuple[float, float, float]:
    """``(north, east, radius)`` of the ground footprint disc, metres (module doc); radius 0 when
    the camera cannot see the ground usefully."""
    axis = np.asarray(R_ned, dtype=np.float64) @ np.array([0.0, 0.0, 1.0])  # camera +z, world NED
    h = -float(p_ned[2])
    if h <= 0 or axis[2] < _MIN_AXIS_DOWN:
        return float(p_ned[0]), float(p_ned[1]), 0.0
    reach = h / axis[2]  # along the axis to the ground
    north, east = float(p_ned[0] + axis[0] * reach), float(p_ned[1] + axis[1] * reach)
    d = getattr(camera, "depth", None)
    if d is None:
        return north, east, 0.0
    if reach > float(getattr(d, "max_depth", math.inf)):
        return north, east, 0.0
    tan_half = min(d.cx / d.fx, (d.width - d.cx) / d.fx, d.cy / d.fy, (d.height - d.cy) / d.fy)
    return north, east, float(max(tan_half, 0.0) * h)


def _num(v: Any) -> float | None:
    try:
        f = float(v)
    except (TypeError, ValueError):
        return None
    return f if math.isfinite(f) else None


def _telemetry_fields(tel: dict[str, Any], link: dict[str, Any] | None) -> dict[str, Any]:
    """Mode, ground speed (m/s), heading (deg), battery and link quality (0..100) of a frame."""
    mode = tel.get("mode")
    q = _num((link or {}).get("q"))
    if q is None and isinstance(link, dict) and _num(link.get("loss_pct")) is not None:
        q = max(0.0, 100.0 - float(link["loss_pct"]))
    return {"mode": str(mode)[:32] if mode is not None else None, "speed_mps": _num(tel.get("ground_speed_mps")),
            "heading_deg": _num(tel.get("heading_deg")), "battery_pct": _num(tel.get("battery_pct")),
            "battery_v": _num(tel.get("battery_v")), "link_q": q}


def _geodetic(ned: np.ndarray, home: Any, tel: dict[str, Any]) -> tuple[float | None, float | None, float | None]:
    if home is not None:
        import pymap3d

        lat, lon, alt = pymap3d.ned2geodetic(float(ned[0]), float(ned[1]), float(ned[2]), home.lat, home.lon,
                                             home.alt)
        return float(lat), float(lon), float(alt)
    return _num(tel.get("lat")), _num(tel.get("lon")), _num(tel.get("alt"))


def track_point_data(vehicle_id: str, flight_key: str, t_wall: float, t_sensor: float, pose: Any,
                     world_frame: str, home: Any, camera: Any, telemetry: dict[str, Any] | None,
                     link: dict[str, Any] | None) -> dict[str, Any] | None:
    """The ``track`` writer op's data for one frame (module doc); None without any position."""
    tel = telemetry if isinstance(telemetry, dict) else {}
    if pose is not None:
        M = _ENU_TO_NED if world_frame == "enu" else np.eye(3)
        ned, R = M @ np.asarray(pose.t, dtype=np.float64), M @ pose.R
    elif isinstance(tel.get("local_ned"), list | tuple) and len(tel["local_ned"]) == 3:
        ned, R = np.asarray(tel["local_ned"], dtype=np.float64), np.eye(3)
    else:
        return None
    if not np.all(np.isfinite(ned)):
        return None
    lat, lon, alt = _geodetic(ned, home, tel)
    fn, fe, radius = footprint(camera, R, ned) if pose is not None else (float(ned[0]), float(ned[1]), 0.0)
    fp_lat, fp_lon, _ = _geodetic(np.array([fn, fe, 0.0]), home, {}) if home is not None else (lat, lon, None)
    return {"vehicle_id": vehicle_id, "flight_key": flight_key, "t": float(t_wall), "t_sensor": float(t_sensor),
            "north": float(ned[0]), "east": float(ned[1]), "down": float(ned[2]), "lat": lat, "lon": lon, "alt": alt,
            "height_m": -float(ned[2]), "footprint_m": radius, "fp_north": fn, "fp_east": fe, "fp_lat": fp_lat,
            "fp_lon": fp_lon, **_telemetry_fields(tel, link)}
