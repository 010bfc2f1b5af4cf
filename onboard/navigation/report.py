"""Flight metrics and the course plot of a pipeline-following flight (thesis Fig. 6-5 / 7-16).

Cross-track error is measured from the vehicle to the *desired* course (the pipe route offset
``R`` to the right, :func:`~onboard.navigation.course.offset_course`), on straight phases
only: a sample counts when its nearest course leg is followed more than ``TAD + settle``
metres away from an interior corner (the turn arc and its settling are not "straight").
The plot is drawn with OpenCV (no matplotlib in ``onboard``).
"""

from __future__ import annotations

import math
from pathlib import Path

import cv2
import numpy as np

from onboard.navigation.course import course_angle_change, offset_course, turn_anticipation_distance

__all__ = ["corner_tads", "course_errors", "draw_course_plot", "write_follow_plot"]


def corner_tads(course: np.ndarray, speed: float, rate_of_turn: float) -> np.ndarray:
    """TAD (Eq. 6-5) at every vertex of a course polyline ``(N, 2)``; 0 at both ends."""
    tads = np.zeros(len(course))
    for i in range(1, len(course) - 1):
        tads[i] = turn_anticipation_distance(speed, rate_of_turn,
                                             course_angle_change(course[i - 1], course[i], course[i + 1]))
    return tads


def course_errors(points: np.ndarray, course: np.ndarray, tads: np.ndarray | None = None,
                  settle: float = 0.0, end_margin: float = 0.0) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Distance of ``points`` ``(M, 2)`` to the course polyline, their nearest leg, and a straight-phase mask.

    Returns ``(distance (M,), leg (M,) int, straight (M,) bool)``. ``straight`` is False within
    ``tads[i] + settle`` of interior vertex ``i`` (measured along the nearest leg) and within
    ``end_margin`` of the course's last vertex.
    """
    P = np.asarray(points, dtype=np.float64).reshape(-1, 2)
    C = np.asarray(course, dtype=np.float64).reshape(-1, 2)
    a, b = C[:-1], C[1:]
    ab = b - a
    L = np.linalg.norm(ab, axis=1)
    u = ab / np.maximum(L, 1e-12)[:, None]
    w = P[:, None, :] - a[None, :, :]  # (M, K, 2)
    s = np.einsum("mkj,kj->mk", w, u)
    sc = np.clip(s, 0.0, L[None, :])
    foot = a[None, :, :] + sc[..., None] * u[None, :, :]
    d = np.linalg.norm(P[:, None, :] - foot, axis=2)
    leg = np.argmin(d, axis=1)
    idx = np.arange(len(P))
    dist = d[idx, leg]
    s_leg = s[idx, leg]
    tads = np.zeros(len(C)) if tads is None else np.asarray(tads, dtype=np.float64)
    start_margin = np.where(leg > 0, tads[leg] + settle, 0.0)
    end_m = np.where(leg + 1 < len(C) - 1, tads[np.minimum(leg + 1, len(C) - 1)] + settle, end_margin)
    straight = (s_leg >= start_margin) & (s_leg <= L[leg] - end_m)
    return dist, leg, straight


def draw_course_plot(path: str | Path, route: np.ndarray, cross_follow: float, track: np.ndarray,
                     loiters: list[tuple[float, float, str]] | None = None, title: str = "",
                     size: int = 900) -> None:
    """PNG: pipe route (grey), desired course (green), flown track (blue), loiter points (red).

    All inputs (north, east) metres; north is up, east to the right. ``loiters`` holds
    ``(north, east, label)``.
    """
    route = np.asarray(route, dtype=np.float64).reshape(-1, 2)
    course = offset_course(route, cross_follow)
    track = np.asarray(track, dtype=np.float64).reshape(-1, 2)
    allp = np.concatenate([route, course, track]) if len(track) else np.concatenate([route, course])
    lo, hi = allp.min(axis=0), allp.max(axis=0)
    span = float(max(hi - lo)) * 1.1 + 1e-6
    centre = 0.5 * (lo + hi)
    margin = 60
    scale = (size - 2 * margin) / span

    def px(p: np.ndarray) -> np.ndarray:
        p = np.asarray(p, dtype=np.float64).reshape(-1, 2)
        x = (p[:, 1] - centre[1]) * scale + size / 2
        y = size / 2 - (p[:, 0] - centre[0]) * scale
        return np.round(np.column_stack([x, y])).astype(np.int32)

    img = np.full((size, size, 3), 255, np.uint8)
    step = _draw_grid(img, centre, span, scale)
    cv2.polylines(img, [px(route)], False, (150, 150, 150), max(3, int(0.012 * scale)), cv2.LINE_AA)
    c = px(course)
    for p, q in zip(c[:-1], c[1:], strict=True):  # dashed desired course
        n = max(int(np.linalg.norm(q - p) / 12), 1)
        for j in range(0, n, 2):
            a = p + (q - p) * j / n
            b = p + (q - p) * min(j + 1, n) / n
            cv2.line(img, tuple(map(int, a)), tuple(map(int, b)), (60, 170, 60), 2, cv2.LINE_AA)
    if len(track) > 1:
        cv2.polylines(img, [px(track)], False, (200, 90, 20), 2, cv2.LINE_AA)
        cv2.circle(img, tuple(map(int, px(track[0])[0])), 6, (200, 90, 20), -1)
    for n_, e_, label in loiters or []:
        q = px(np.array([n_, e_]))[0]
        cv2.circle(img, (int(q[0]), int(q[1])), 8, (30, 30, 220), 2, cv2.LINE_AA)
        cv2.putText(img, label, (int(q[0]) + 10, int(q[1]) - 6), cv2.FONT_HERSHEY_SIMPLEX, 0.45, (30, 30, 220), 1,
                    cv2.LINE_AA)
    for i, p in enumerate(px(route)):
        cv2.putText(img, chr(ord("A") + i) if len(route) <= 26 else str(i), (int(p[0]) - 18, int(p[1]) + 18),
                    cv2.FONT_HERSHEY_SIMPLEX, 0.5, (90, 90, 90), 1, cv2.LINE_AA)
    _draw_legend(img, cross_follow, step, title)
    Path(path).parent.mkdir(parents=True, exist_ok=True)
    if not cv2.imwrite(str(path), img):
        raise OSError(f"{path}: cannot write PNG")


def _draw_grid(img: np.ndarray, centre: np.ndarray, span: float, scale: float) -> float:
    """Light grid lines on ``img`` at a 1-2-5 step giving about eight lines over ``span`` m; the step, m."""
    size = img.shape[0]
    raw = span / 8.0
    mag = 10 ** math.floor(math.log10(raw)) if raw > 0 else 1.0
    step = next(m * mag for m in (1, 2, 5, 10) if m * mag >= raw)
    for k in range(int(np.floor((centre[0] - span) / step)), int(np.ceil((centre[0] + span) / step)) + 1):
        y = int(size / 2 - (k * step - centre[0]) * scale)
        if 0 <= y < size:
            cv2.line(img, (0, y), (size - 1, y), (235, 235, 235), 1)
    for k in range(int(np.floor((centre[1] - span) / step)), int(np.ceil((centre[1] + span) / step)) + 1):
        x = int((k * step - centre[1]) * scale + size / 2)
        if 0 <= x < size:
            cv2.line(img, (x, 0), (x, size - 1), (235, 235, 235), 1)
    return step


def _draw_legend(img: np.ndarray, cross_follow: float, step: float, title: str) -> None:
    """The colour legend (top left), the grid note (bottom left) and the title (top centre)."""
    size = img.shape[0]
    legend = [((150, 150, 150), "pipeline"), ((60, 170, 60), f"desired course (R = {cross_follow:g} m)"),
              ((200, 90, 20), "flown"), ((30, 30, 220), "loiter")]
    for i, (col, text) in enumerate(legend):
        y = 22 + 20 * i
        cv2.line(img, (12, y - 5), (40, y - 5), col, 3)
        cv2.putText(img, text, (48, y), cv2.FONT_HERSHEY_SIMPLEX, 0.5, (40, 40, 40), 1, cv2.LINE_AA)
    cv2.putText(img, f"grid {step:g} m, north up", (12, size - 14), cv2.FONT_HERSHEY_SIMPLEX, 0.45, (90, 90, 90), 1,
                cv2.LINE_AA)
    if title:
        cv2.putText(img, title, (size // 2 - 4 * len(title), 22), cv2.FONT_HERSHEY_SIMPLEX, 0.55, (20, 20, 20), 1,
                    cv2.LINE_AA)


def write_follow_plot(path: str | Path, t: np.ndarray, est: np.ndarray, truth: np.ndarray, desired_cf: float,
                      title: str = "", width: int = 990, panel: int = 270) -> bool:
    """Figure 7-16: forward-follow ``d_ff`` and cross-follow ``d_cf`` distances over time (PNG).

    ``est`` / ``truth`` ``(M, 2)`` columns (d_ff, d_cf) in metres, NaN where no pipe segment was
    scored; ``t`` seconds since take-off. Two panels sharing the time axis: truth as a grey line,
    the vision estimate as blue dots, the desired cross-follow distance dashed green. Drawn with
    OpenCV like :func:`draw_course_plot` (the agent never imports matplotlib: it cost the agent
    ~45 MB at the end of every flight). Returns False when there is nothing to draw.
    """
    t = np.asarray(t, dtype=np.float64).reshape(-1)
    est, truth = (np.asarray(a, dtype=np.float64).reshape(-1, 2) for a in (est, truth))
    if len(t) < 2 or not np.isfinite(truth).any():
        return False
    left, top, gap = 80, 34, 40
    img = np.full((top + 2 * panel + gap + 40, width, 3), 255, np.uint8)
    t0, t1 = float(t.min()), float(max(t.max(), t.min() + 1e-6))
    xs = left + (t - t0) / (t1 - t0) * (width - left - 20)
    names = ("forward-follow d_ff", "cross-follow d_cf")
    for k in range(2):
        y0 = top + k * (panel + gap)
        vals = np.concatenate([100 * est[:, k], 100 * truth[:, k], [100 * desired_cf] if k == 1 else []])
        vals = vals[np.isfinite(vals)]
        lo, hi = (float(vals.min()), float(vals.max())) if len(vals) else (0.0, 1.0)
        pad = 0.08 * (hi - lo) + 1e-3
        lo, hi = lo - pad, hi + pad

        def py(v_cm: np.ndarray, y0: int = y0, lo: float = lo, hi: float = hi) -> np.ndarray:
            return y0 + panel - (v_cm - lo) / (hi - lo) * panel

        cv2.rectangle(img, (left, y0), (width - 20, y0 + panel), (200, 200, 200), 1)
        for frac in (0.0, 0.5, 1.0):
            v = lo + frac * (hi - lo)
            cv2.putText(img, f"{v:.1f}", (8, int(py(np.array(v)) + 4)), cv2.FONT_HERSHEY_SIMPLEX, 0.4, (90, 90, 90), 1,
                        cv2.LINE_AA)
        cv2.putText(img, f"{names[k]}, cm", (left + 6, y0 + 16), cv2.FONT_HERSHEY_SIMPLEX, 0.5, (40, 40, 40), 1,
                    cv2.LINE_AA)
        ok = np.isfinite(truth[:, k])
        pts = np.column_stack([xs[ok], py(100 * truth[ok, k])]).round().astype(np.int32)
        if len(pts) > 1:
            cv2.polylines(img, [pts], False, (150, 150, 150), 3, cv2.LINE_AA)
        if k == 1:
            yd = int(py(np.array(100 * desired_cf)))
            for x in range(left, width - 20, 14):
                cv2.line(img, (x, yd), (min(x + 7, width - 20), yd), (60, 170, 60), 1)
        ok = np.isfinite(est[:, k])
        for x, y in np.column_stack([xs[ok], py(100 * est[ok, k])]).round().astype(int):
            cv2.circle(img, (int(x), int(y)), 2, (200, 90, 20), -1)
    yb = top + 2 * panel + gap + 22
    cv2.putText(img, f"time since take-off, s: {t0:.1f} .. {t1:.1f}   grey: truth (labels)   blue: vision estimate"
                     f"   green: desired {100 * desired_cf:g} cm", (left, yb), cv2.FONT_HERSHEY_SIMPLEX, 0.45,
                (40, 40, 40), 1, cv2.LINE_AA)
    if title:
        cv2.putText(img, title, (left, 22), cv2.FONT_HERSHEY_SIMPLEX, 0.55, (20, 20, 20), 1, cv2.LINE_AA)
    Path(path).parent.mkdir(parents=True, exist_ok=True)
    if not cv2.imwrite(str(path), img):
        raise OSError(f"{path}: cannot write PNG")
    return True
