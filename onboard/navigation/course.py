"""The equations of thesis section 6.3: course waypoints, course-angle change, TAD, proximity.

Everything here is pure 2D geometry in a *navigation frame* whose first axis is "north" and
second "east" (a right-handed frame seen from below, as NED without the down axis): either
the local NED frame of the autopilot (world mode) or a vehicle-centred frame rotated by the
vehicle's yaw (body mode, no GPS). Points are ``(2,)`` or ``(N, 2)`` float64 arrays, metres;
angles are radians, course angles measured from north towards east.

Where the thesis is unsound this module says so and does better:

- Eq. 6-1 as printed, ``WP = EP - R (-dy, dx) / |d|`` with ``dx`` north and ``dy`` east,
  puts the course on the *left* of the pipe ((-dy, dx) is the right normal in a
  north-east frame). The text asks for the right side, so :func:`offset_point` adds it.
- Eq. 6-3/6-4 use ``arctan`` of a ratio, which loses the quadrant (a course to the south
  comes out as one to the north) and divides by zero for an eastward course; the numerator
  of Eq. 6-3 also mixes ``WPt_north`` and ``WPc_east`` (a typo). :func:`course_angle` uses
  ``atan2(dE, dN)`` and :func:`course_angle_change` wraps the difference to (-pi, pi].
- Eq. 6-5 grows without bound as the course reverses (``tan(90 deg)``): the turn angle is
  clamped at :data:`MAX_TURN_ANGLE` before it enters the tangent.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

__all__ = [
    "MAX_TURN_ANGLE",
    "CourseEndpoints",
    "course_angle",
    "course_angle_change",
    "cross_track",
    "line_intersection",
    "offset_course",
    "offset_point",
    "proximity_distance",
    "right_normal",
    "select_endpoints",
    "turn_anticipation_distance",
    "turn_radius_limit",
    "wrap_angle",
]

MAX_TURN_ANGLE = np.deg2rad(150.0)
"""Largest course change fed to the tangent of Eq. 6-5 (tan(75 deg) = 3.7 turn radii)."""


def wrap_angle(a: float | np.ndarray) -> float | np.ndarray:
    """Wrap an angle (radians) to (-pi, pi]."""
    w = np.pi - np.mod(np.pi - np.asarray(a, dtype=np.float64), 2.0 * np.pi)
    return float(w) if np.ndim(w) == 0 else w


def right_normal(d: np.ndarray) -> np.ndarray:
    """Unit normal on the right of direction ``d = (dN, dE)``: ``(-dE, dN) / |d|``.

    Facing north (1, 0) the right is east (0, 1). Raises ValueError for a zero direction.
    """
    d = np.asarray(d, dtype=np.float64).reshape(2)
    n = float(np.hypot(d[0], d[1]))
    if n <= 1e-12:
        raise ValueError("right_normal: zero-length direction")
    return np.array([-d[1], d[0]]) / n


def offset_point(ep: np.ndarray, d: np.ndarray, R: float) -> np.ndarray:  # noqa: N803
    """Eq. 6-1 (sign corrected): course waypoint ``R`` metres to the right of pipe endpoint ``ep``.

    ``d`` is the direction of the pipe segment the endpoint belongs to (from the current to
    the next endpoint). Returns ``ep + R * right_normal(d)``.
    """
    return np.asarray(ep, dtype=np.float64).reshape(2) + float(R) * right_normal(d)


def course_angle(p_from: np.ndarray, p_to: np.ndarray) -> float:
    """Eq. 6-3 / 6-4 with atan2: course angle of the leg ``p_from -> p_to``, radians in (-pi, pi].

    0 is north, +pi/2 east. Raises ValueError for coincident points.
    """
    d = np.asarray(p_to, dtype=np.float64).reshape(2) - np.asarray(p_from, dtype=np.float64).reshape(2)
    if float(np.hypot(d[0], d[1])) <= 1e-12:
        raise ValueError("course_angle: coincident waypoints")
    return float(np.arctan2(d[1], d[0]))


def course_angle_change(wp_c: np.ndarray, wp_t: np.ndarray, wp_f: np.ndarray) -> float:
    """Eq. 6-2: ``dChi = Chi_n - Chi_c`` wrapped to (-pi, pi]; positive = turn right.

    ``Chi_c`` is the course of ``wp_c -> wp_t`` (Eq. 6-3), ``Chi_n`` of ``wp_t -> wp_f``
    (Eq. 6-4). When ``wp_f`` coincides with ``wp_t`` (single segment) the change is 0.
    """
    chi_c = course_angle(wp_c, wp_t)
    if float(np.linalg.norm(np.asarray(wp_f, dtype=np.float64) - np.asarray(wp_t, dtype=np.float64))) <= 1e-9:
        return 0.0
    return float(wrap_angle(course_angle(wp_t, wp_f) - chi_c))


def turn_anticipation_distance(speed: float, rate_of_turn: float, d_chi: float) -> float:
    """Eq. 6-5: ``TAD = V / rate * tan(|dChi| / 2)``, metres.

    ``speed`` m/s, ``rate_of_turn`` rad/s (> 0), ``d_chi`` radians. ``V / rate`` is the turn
    radius; TAD is the distance before the corner at which a circular arc of that radius,
    tangent to both legs, begins. ``|dChi|`` is clamped to :data:`MAX_TURN_ANGLE`.
    """
    if rate_of_turn <= 0:
        raise ValueError("turn_anticipation_distance: rate_of_turn must be > 0")
    a = min(abs(float(d_chi)), float(MAX_TURN_ANGLE))
    return float(speed) / float(rate_of_turn) * float(np.tan(a / 2.0))


def proximity_distance(pa: np.ndarray, wp_t: np.ndarray) -> float:
    """Eq. 6-6: horizontal distance from the vehicle ``pa`` to the target waypoint, metres."""
    pa = np.asarray(pa, dtype=np.float64).reshape(-1)[:2]
    wp = np.asarray(wp_t, dtype=np.float64).reshape(-1)[:2]
    return float(np.hypot(pa[0] - wp[0], pa[1] - wp[1]))


def turn_radius_limit(R: float, d_chi: float, clearance: float) -> float:  # noqa: N803
    """Largest turn radius whose TAD arc stays ``clearance`` metres off the pipe at a bend.

    The course runs ``R`` to the right of the pipe. At a right bend (``d_chi > 0``) the
    course corner is on the inside and the arc cuts further inside, away from the pipe: no
    limit (inf). At a left bend the course corner lies ``R / cos(|dChi|/2)`` outside the pipe
    corner and the arc's midpoint comes ``r (sec(|dChi|/2) - 1)`` back towards it, so the
    arc keeps ``clearance`` while ``r <= (R sec - clearance) / (sec - 1)``.
    """
    a = min(abs(float(d_chi)), float(MAX_TURN_ANGLE))
    if d_chi >= 0 or a < 1e-6:
        return float("inf")
    sec = 1.0 / np.cos(a / 2.0)
    return float(max(R * sec - clearance, 0.0) / (sec - 1.0))


def line_intersection(p1: np.ndarray, d1: np.ndarray, p2: np.ndarray, d2: np.ndarray,
                      min_sin: float = 1e-3) -> np.ndarray | None:
    """Intersection of the lines ``p1 + s d1`` and ``p2 + u d2``; None when near-parallel."""
    d1 = np.asarray(d1, dtype=np.float64)
    d2 = np.asarray(d2, dtype=np.float64)
    cross = d1[0] * d2[1] - d1[1] * d2[0]
    if abs(cross) <= min_sin * np.linalg.norm(d1) * np.linalg.norm(d2):
        return None
    w = np.asarray(p2, dtype=np.float64) - np.asarray(p1, dtype=np.float64)
    s = (w[0] * d2[1] - w[1] * d2[0]) / cross
    return np.asarray(p1, dtype=np.float64) + s * d1


def offset_course(polyline: np.ndarray, R: float) -> np.ndarray:  # noqa: N803
    """Course waypoints ``R`` to the right of a pipe polyline ``(N, 2)`` -> ``(N, 2)``.

    The first and last waypoints are Eq. 6-1 applied to the end points with their own
    segment's normal; every interior waypoint is the intersection of the two neighbouring
    offset course segments (thesis 6.3.1), so both legs stay exactly ``R`` from the pipe.
    Collinear neighbours fall back to Eq. 6-1. A turn sharper than :data:`MAX_TURN_ANGLE`
    is clamped so the corner stays within ``R / cos(75 deg)`` of the pipe corner.
    """
    P = np.asarray(polyline, dtype=np.float64).reshape(-1, 2)
    if len(P) < 2:
        raise ValueError("offset_course: need at least two points")
    d = np.diff(P, axis=0)
    out = np.empty_like(P)
    out[0] = offset_point(P[0], d[0], R)
    out[-1] = offset_point(P[-1], d[-1], R)
    for i in range(1, len(P) - 1):
        n1, n2 = right_normal(d[i - 1]), right_normal(d[i])
        x = line_intersection(P[i] + R * n1, d[i - 1], P[i] + R * n2, d[i])
        bisector = n1 + n2
        if x is None or np.linalg.norm(bisector) < 1e-9:
            out[i] = P[i] + R * n2
            continue
        reach = float(np.linalg.norm(x - P[i]))
        cap = R / np.cos(MAX_TURN_ANGLE / 2.0)
        out[i] = x if reach <= cap else P[i] + cap * (x - P[i]) / reach
    return out


def cross_track(p: np.ndarray, a: np.ndarray, b: np.ndarray) -> tuple[float, float]:
    """Signed cross-track and along-track position of ``p`` relative to the leg ``a -> b``.

    Returns ``(e, s)``: ``e`` metres, positive when ``p`` is to the right of the leg; ``s``
    metres along the leg from ``a`` (may be < 0 or > length).
    """
    a = np.asarray(a, dtype=np.float64).reshape(2)
    d = np.asarray(b, dtype=np.float64).reshape(2) - a
    L = float(np.hypot(d[0], d[1]))
    if L <= 1e-12:
        raise ValueError("cross_track: zero-length leg")
    u = d / L
    w = np.asarray(p, dtype=np.float64).reshape(-1)[:2] - a
    return float(-u[1] * w[0] + u[0] * w[1]), float(u @ w)


@dataclass(frozen=True)
class CourseEndpoints:
    """Thesis 6.3.1 selection: current, target and future pipe endpoints and the course waypoints.

    All ``(2,)`` in the navigation frame. ``segment`` is the index (in the chain given to
    :func:`select_endpoints`) of the current segment; ``single`` is True when there is no
    next segment (then ``ep_f == ep_t`` and ``wp_f == wp_t``).
    """

    ep_c: np.ndarray
    ep_t: np.ndarray
    ep_f: np.ndarray
    wp_c: np.ndarray
    wp_t: np.ndarray
    wp_f: np.ndarray
    segment: int
    single: bool


def select_endpoints(chain: np.ndarray, position: np.ndarray, R: float,  # noqa: N803
                     segment: int | None = None) -> CourseEndpoints:
    """Current / target / future endpoints and course waypoints from an ordered pipe polyline.

    ``chain`` ``(N, 2)`` is the pipe centre line ordered along the direction of travel
    (N >= 2). The current segment is ``segment`` when given (world mode keeps it from one
    update to the next) or else the segment nearest to ``position``: the thesis picks the
    *nearest endpoint*, which flips to the forward end half way along every segment, so the
    nearest segment with the travel direction decides instead. ``ep_c`` is its back end,
    ``ep_t`` its front end, ``ep_f`` the front end of the next segment (or ``ep_t``).
    Waypoints are Eq. 6-1 at the ends and offset-course intersections at the corners.
    """
    P = np.asarray(chain, dtype=np.float64).reshape(-1, 2)
    if len(P) < 2:
        raise ValueError("select_endpoints: need a polyline of at least two points")
    if segment is None:
        pos = np.asarray(position, dtype=np.float64).reshape(-1)[:2]
        a, b = P[:-1], P[1:]
        ab = b - a
        L2 = np.maximum((ab * ab).sum(axis=1), 1e-18)
        s = np.clip(((pos - a) * ab).sum(axis=1) / L2, 0.0, 1.0)
        dist = np.linalg.norm(a + s[:, None] * ab - pos, axis=1)
        segment = int(np.argmin(dist))
    segment = int(np.clip(segment, 0, len(P) - 2))
    lo, hi = max(segment - 1, 0), min(segment + 4, len(P))  # the corners needed, and their neighbours
    wps = offset_course(P[lo:hi], R)
    single = segment + 2 >= len(P)
    f = segment + 1 if single else segment + 2
    return CourseEndpoints(ep_c=P[segment], ep_t=P[segment + 1], ep_f=P[f],
                           wp_c=wps[segment - lo], wp_t=wps[segment + 1 - lo], wp_f=wps[f - lo],
                           segment=segment, single=single)
