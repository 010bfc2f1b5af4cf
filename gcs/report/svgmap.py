"""The flight's map in a patrol report, as an SVG string: route with its right-of-way band, the
covered stretches, the track, the alerts (numbered, coloured by status), a scale bar and north.

Projection: a local ENU tangent plane (metres, pymap3d) at the centre of everything drawn, north
up, one scale for both axes (the map is to scale; the band is the right-of-way width at that
scale, at least one pixel). Every text is escaped; nothing is fetched.
"""

from __future__ import annotations

import math
from html import escape
from typing import Any

import numpy as np
import pymap3d

__all__ = ["STATUS_COLOURS", "flight_map_svg"]

#: alert marker colours by status (the dashboard's)
STATUS_COLOURS = {"new": "#d7301f", "acknowledged": "#f0a500", "dismissed": "#7f7f7f", "resolved": "#2b8cbe"}
ROUTE, BAND, COVERED, TRACK = "#444444", "#f6d58e", "#1a9850", "#3060e0"


def _to_px(lonlat: np.ndarray, ref: tuple[float, float], scale: float, origin: tuple[float, float],
           height: float) -> np.ndarray:
    e, n, _ = pymap3d.geodetic2enu(lonlat[:, 1], lonlat[:, 0], np.zeros(len(lonlat)), ref[0], ref[1], 0.0)
    return np.column_stack([(np.asarray(e) - origin[0]) * scale, height - (np.asarray(n) - origin[1]) * scale])


def _path(px: np.ndarray) -> str:
    return " ".join(f"{x:.1f},{y:.1f}" for x, y in px)


def _scale_bar(scale: float, width: float, height: float) -> str:
    target = width * 0.25 / scale  # metres for a quarter of the width
    nice = 10 ** math.floor(math.log10(max(target, 1e-6)))
    for k in (5, 2, 1):
        if k * nice <= target:
            nice *= k
            break
    px = nice * scale
    label = f"{nice / 1000:g} km" if nice >= 1000 else f"{nice:g} m"
    x0, y0 = 12.0, height - 14.0
    return (f'<g id="scale-bar"><rect x="{x0}" y="{y0}" width="{px:.1f}" height="4" fill="#000"/>'
            f'<text x="{x0}" y="{y0 - 4}" font-size="10">{escape(label)}</text></g>'
            f'<g id="north"><path d="M {width - 20} 30 l 6 -16 l 6 16 z" fill="#000"/>'
            f'<text x="{width - 18}" y="42" font-size="10">N</text></g>')


def _extent(groups: list[np.ndarray], ref: tuple[float, float]) -> tuple[np.ndarray, np.ndarray]:
    allpts = np.concatenate([g for g in groups if len(g)])
    e, n, _ = pymap3d.geodetic2enu(allpts[:, 1], allpts[:, 0], np.zeros(len(allpts)), ref[0], ref[1], 0.0)
    en = np.column_stack([e, n])
    return en.min(axis=0), en.max(axis=0)


def flight_map_svg(route_lines: list[np.ndarray], row_width_m: float, track: np.ndarray,
                   stretches: list[np.ndarray], alerts: list[dict[str, Any]], width: float = 680.0,
                   height: float = 440.0) -> str:
    """The SVG (module doc). ``route_lines`` / ``stretches`` / ``track``: ``(N, 2)`` lon/lat arrays;
    ``alerts``: dicts with ``n`` (label), ``lon``, ``lat``, ``status``."""
    apts = np.array([[a["lon"], a["lat"]] for a in alerts if a.get("lat") is not None], dtype=np.float64).reshape(-1, 2)
    groups = [*route_lines, track.reshape(-1, 2), apts]
    if not any(len(g) for g in groups):
        return (f'<svg xmlns="http://www.w3.org/2000/svg" id="flight-map" width="{width}" height="{height}">'
                f'<text x="20" y="40">no geographic position in this flight (no home, no GPS)</text></svg>')
    allpts = np.concatenate([g for g in groups if len(g)])
    ref = (float(np.mean(allpts[:, 1])), float(np.mean(allpts[:, 0])))
    lo, hi = _extent(groups, ref)
    margin = 24.0
    span = np.maximum(hi - lo, 1e-3)
    scale = float(min((width - 2 * margin) / span[0], (height - 2 * margin) / span[1]))
    origin = (float(lo[0] - (width / scale - span[0]) / 2), float(lo[1] - (height / scale - span[1]) / 2))

    def px(a: np.ndarray) -> np.ndarray:
        return _to_px(a, ref, scale, origin, height)

    band = max(row_width_m * scale, 1.0)
    out = [f'<svg xmlns="http://www.w3.org/2000/svg" id="flight-map" viewBox="0 0 {width} {height}" '
           f'width="{width}" height="{height}" font-family="sans-serif">',
           f'<rect width="{width}" height="{height}" fill="#fbfbf7" stroke="#999"/>']
    out += [f'<polyline class="row-band" points="{_path(px(a))}" fill="none" stroke="{BAND}" '
            f'stroke-width="{band:.1f}" stroke-linecap="round" stroke-linejoin="round"/>' for a in route_lines]
    out += [f'<polyline class="route" points="{_path(px(a))}" fill="none" stroke="{ROUTE}" stroke-width="2"/>'
            for a in route_lines]
    out += [f'<polyline class="covered" points="{_path(px(a))}" fill="none" stroke="{COVERED}" stroke-width="5" '
            'stroke-opacity="0.8"/>' for a in stretches if len(a) >= 2]
    if len(track) >= 2:
        out.append(f'<polyline id="track" points="{_path(px(track))}" fill="none" stroke="{TRACK}" '
                   'stroke-width="1.5" stroke-dasharray="4 2"/>')
    for a, (x, y) in zip([a for a in alerts if a.get("lat") is not None], px(apts) if len(apts) else [], strict=True):
        colour = STATUS_COLOURS.get(str(a.get("status")), "#000")
        out.append(f'<g class="alert-marker"><circle cx="{x:.1f}" cy="{y:.1f}" r="7" fill="{colour}" stroke="#fff" '
                   f'stroke-width="1.5"/><text x="{x + 9:.1f}" y="{y + 4:.1f}" font-size="11" '
                   f'font-weight="bold">{escape(str(a["n"]))}</text></g>')
    out.append(_scale_bar(scale, width, height))
    out.append("</svg>")
    return "".join(out)
