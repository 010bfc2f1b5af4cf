"""Coverage of a stored route by a flight's camera footprints: which stretches were seen, and when.

The route is sampled every ``step_m`` metres along each of its lines (local ENU tangent plane at
its first vertex, :func:`gcs.geo.store.enu_lines`); a sample is covered when it lies inside the
footprint disc of at least one track point (:mod:`gcs.geo.record`: centre where the optical axis
meets the ground, radius from the height and the camera's smallest half field of view). Each
sample stands for ``step_m`` of route (half a step either side, clipped to its line), so
``covered_m`` and the stretch and gap ends are exact to ``step_m / 2``. Positions along the route
(``from_m``, ``to_m``) run over the lines in their stored order, line after line.

The disc query is shapely's STRtree ``dwithin`` (GEOS), vectorised over all track points: a 50 km
route at 1 m against 10 000 track points is a few hundred milliseconds.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import numpy as np

from gcs.geo.store import enu_lines

__all__ = ["Coverage", "Footprints", "compute_coverage"]


@dataclass
class Footprints:
    """Footprint discs: times (Unix s), centres lat/lon (degrees) and radii (metres), each ``(N,)``."""

    t: np.ndarray
    lat: np.ndarray
    lon: np.ndarray
    radius: np.ndarray

    def usable(self) -> Footprints:
        ok = np.isfinite(self.lat) & np.isfinite(self.lon) & np.isfinite(self.radius) & (self.radius > 0)
        return Footprints(self.t[ok], self.lat[ok], self.lon[ok], self.radius[ok])


@dataclass
class Coverage:
    """The ``/flights/{id}/coverage`` answer (without ids): metres along the route and times."""

    route_length_m: float
    covered_m: float
    stretches: list[dict[str, Any]] = field(default_factory=list)
    gaps: list[dict[str, float]] = field(default_factory=list)


@dataclass
class _Samples:
    line: np.ndarray  # (M,) index of the line
    s: np.ndarray  # (M,) metres along the whole route (cumulative over lines)
    lo: np.ndarray  # (M,) start of the route span the sample stands for, m
    hi: np.ndarray  # (M,) its end, m
    en: np.ndarray  # (M, 2) east/north, m


def _sample_route(metric: list[np.ndarray], step_m: float) -> tuple[_Samples, list[np.ndarray], list[float]]:
    """Samples every ``step_m`` along each line (ends included); cumulative vertex distances per line."""
    parts, cums, offsets, base = [], [], [], 0.0
    for i, a in enumerate(metric):
        cum = np.r_[0.0, np.cumsum(np.hypot(*np.diff(a, axis=0).T))]
        n = max(int(np.ceil(cum[-1] / step_m)), 1)
        s = np.linspace(0.0, cum[-1], n + 1)
        en = np.column_stack([np.interp(s, cum, a[:, 0]), np.interp(s, cum, a[:, 1])])
        half = np.diff(s) / 2.0
        lo = s - np.r_[0.0, half]
        hi = s + np.r_[half, 0.0]
        parts.append((np.full(len(s), i), s + base, lo + base, hi + base, en))
        cums.append(cum)
        offsets.append(base)
        base += float(cum[-1])
    cat = [np.concatenate([p[k] for p in parts]) for k in range(5)]
    return _Samples(*cat), cums, offsets


def _covering_times(samples: _Samples, fp_en: np.ndarray, fp: Footprints) -> tuple[np.ndarray, np.ndarray]:
    """Earliest and latest time each sample was inside a footprint (NaN: never)."""
    import shapely

    t_first = np.full(len(samples.s), np.nan)
    t_last = np.full(len(samples.s), np.nan)
    if not len(fp.t):
        return t_first, t_last
    tree = shapely.STRtree(shapely.points(samples.en))
    disc_idx, sample_idx = tree.query(shapely.points(fp_en), predicate="dwithin", distance=fp.radius)
    if len(sample_idx):
        t = fp.t[disc_idx]
        np.fmin.at(t_first, sample_idx, t)
        np.fmax.at(t_last, sample_idx, t)
    return t_first, t_last


def _runs(mask: np.ndarray, line: np.ndarray) -> list[tuple[int, int]]:
    """Inclusive index ranges of consecutive True in ``mask`` that stay within one line."""
    edges = np.diff(np.r_[0, mask.astype(np.int8), 0])
    starts, ends = np.flatnonzero(edges == 1), np.flatnonzero(edges == -1) - 1
    out = []
    for a, b in zip(starts, ends, strict=True):
        cuts = np.flatnonzero(np.diff(line[a:b + 1])) + a
        for lo, hi in zip(np.r_[a, cuts + 1], np.r_[cuts, b], strict=True):
            out.append((int(lo), int(hi)))
    return out


def _sub_line(lonlat: np.ndarray, cum: np.ndarray, a: float, b: float) -> list[list[float]]:
    """``[lon, lat]`` positions of the line between ``a`` and ``b`` metres along it."""
    inner = np.flatnonzero((cum > a) & (cum < b))
    s = np.r_[a, cum[inner], b]
    lon, lat = np.interp(s, cum, lonlat[:, 0]), np.interp(s, cum, lonlat[:, 1])
    return np.round(np.column_stack([lon, lat]), 8).tolist()


def compute_coverage(lines: list[np.ndarray], fp: Footprints, step_m: float = 1.0) -> Coverage:
    """Coverage of the route ``lines`` (``(N, 2)`` lon/lat) by the footprints ``fp`` (module doc)."""
    metric, ref = enu_lines(lines)
    samples, cums, offsets = _sample_route(metric, step_m)
    usable = fp.usable()
    if len(usable.t):
        (fp_en,), _ = enu_lines([np.column_stack([usable.lon, usable.lat])], ref)
    else:
        fp_en = np.zeros((0, 2))
    t_first, t_last = _covering_times(samples, fp_en, usable)
    covered = np.isfinite(t_first)
    total = float(sum(c[-1] for c in cums))
    stretches = []
    for a, b in _runs(covered, samples.line):
        i = int(samples.line[a])
        lo, hi = float(samples.lo[a]), float(samples.hi[b])
        geom = _sub_line(lines[i], cums[i], lo - offsets[i], hi - offsets[i])
        stretches.append({"from_m": round(lo, 2), "to_m": round(hi, 2), "t_start": float(np.min(t_first[a:b + 1])),
                          "t_end": float(np.max(t_last[a:b + 1])),
                          "geometry": {"type": "LineString", "coordinates": geom}})
    gaps = [{"from_m": round(float(samples.lo[a]), 2), "to_m": round(float(samples.hi[b]), 2)}
            for a, b in _runs(~covered, samples.line)]
    covered_m = float(np.sum((samples.hi - samples.lo)[covered]))
    return Coverage(round(total, 2), round(covered_m, 2), stretches, gaps)
