"""Scoring pipeline detections against ``labels.jsonl`` (thesis Tables 7-2 and 7-3).

Table 7-2 (capability), per frame, "present" = the label's ``pipeline`` flag:

- sensitivity ``TP / (TP + FN)``, specificity ``TN / (TN + FP)``;
- the thesis's "false positive" ``FP / (FP + TP)`` (share of the detections that are wrong, a
  false discovery rate) and "false negative" ``FN / (FN + TN)`` (share of the non-detections
  that are wrong, a false omission rate), exactly as 4.3.3 / 7.3.1 define them;
- the usual rates ``FPR = FP / (FP + TN)`` and ``FNR = FN / (FN + TP)`` beside them.

Table 7-3 (accuracy), on frames where both the label and the detection have segments:
detected segments are matched one-to-one to label segments (greedy on lateral offset, gated
by direction within 20 deg, lateral offset within half the right-of-way and overlapping
extents -- the gate never looks at where the ends are, so along-axis errors are measured,
not hidden); the two ends of a matched pair are paired the way that minimises the total
distance. For every matched endpoint the error ``detected - truth`` in x and y (depth camera
frame) and in height (each end's distance to its own plane: detected plane for the detection,
label plane for the truth) is accumulated; mean, standard deviation, RMS and p95 are reported
for all endpoints, for "border" ends (the truth end lies on the image border, where the visible
pipe is clipped) and "interior" ends (pipe end, bend, occlusion), and for the thesis's
forward / backward ends (forward = smaller camera y, the image top with the standard mount).
Unmatched label segments (missed) and unmatched detections (spurious) are counted.
"""

from __future__ import annotations

import json
import math
from collections.abc import Iterable, Sequence
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from onboard.camera import CameraModel
from onboard.mission import Mission
from onboard.perception.types import PipelineDetection

__all__ = ["EndpointStats", "Evaluation", "evaluate", "format_report", "load_detections"]


@dataclass
class EndpointStats:
    """Errors (detected - truth) of ``n`` endpoints, metres: x, y (camera frame), height."""

    n: int = 0
    mean: list[float] = field(default_factory=lambda: [math.nan] * 3)
    std: list[float] = field(default_factory=lambda: [math.nan] * 3)
    rms: list[float] = field(default_factory=lambda: [math.nan] * 3)
    p95_abs: list[float] = field(default_factory=lambda: [math.nan] * 3)
    truth_mean: list[float] = field(default_factory=lambda: [math.nan] * 3)
    det_mean: list[float] = field(default_factory=lambda: [math.nan] * 3)

    @classmethod
    def of(cls, err: np.ndarray, truth: np.ndarray, det: np.ndarray) -> EndpointStats:
        if err.shape[0] == 0:
            return cls()
        return cls(
            n=int(err.shape[0]),
            mean=err.mean(axis=0).tolist(),
            std=err.std(axis=0).tolist(),
            rms=np.sqrt((err**2).mean(axis=0)).tolist(),
            p95_abs=np.percentile(np.abs(err), 95, axis=0).tolist(),
            truth_mean=truth.mean(axis=0).tolist(),
            det_mean=det.mean(axis=0).tolist(),
        )


@dataclass
class Evaluation:
    """Everything ``python -m onboard evaluate`` prints; ``to_dict()`` is its ``--json``."""

    frames: int = 0
    missing_detections: int = 0
    tp: int = 0
    fp: int = 0
    tn: int = 0
    fn: int = 0
    sensitivity: float = math.nan
    specificity: float = math.nan
    false_positive: float = math.nan  # thesis: FP / (FP + TP)
    false_negative: float = math.nan  # thesis: FN / (FN + TN)
    fpr: float = math.nan
    fnr: float = math.nan
    endpoints: EndpointStats = field(default_factory=EndpointStats)
    border: EndpointStats = field(default_factory=EndpointStats)
    interior: EndpointStats = field(default_factory=EndpointStats)
    forward: EndpointStats = field(default_factory=EndpointStats)
    backward: EndpointStats = field(default_factory=EndpointStats)
    segment_height_error: list[float] = field(default_factory=lambda: [math.nan, math.nan])  # mean, std
    truth_segments: int = 0
    matched_segments: int = 0
    missed_segments: int = 0
    spurious_segments: int = 0
    plane_angle_deg: list[float] = field(default_factory=lambda: [math.nan, math.nan])  # median, p95
    ms_median: float = math.nan
    ms_p95: float = math.nan
    ms_mean: float = math.nan

    def to_dict(self) -> dict[str, Any]:
        def clean(v: Any) -> Any:
            if isinstance(v, float):
                return None if not math.isfinite(v) else round(v, 6)
            if isinstance(v, list):
                return [clean(x) for x in v]
            if isinstance(v, dict):
                return {k: clean(x) for k, x in v.items()}
            return v

        return clean(asdict(self))


def _ratio(a: int, b: int) -> float:
    return a / b if b > 0 else math.nan


def load_detections(path: str | Path) -> list[PipelineDetection]:
    """Read a detector output ``.jsonl`` (one spec line per frame); raises ValueError naming the line."""
    out = []
    path = Path(path)
    try:
        text = path.read_text()
    except OSError as exc:
        raise ValueError(f"{path}: cannot read detections ({exc.strerror or exc})") from exc
    for lineno, line in enumerate(text.splitlines(), 1):
        if not line.strip():
            continue
        try:
            out.append(PipelineDetection.from_json(json.loads(line)))
        except (ValueError, KeyError, TypeError) as exc:
            raise ValueError(f"{path}:{lineno}: not a detector output line ({exc})") from exc
    return out


def _on_border(p: np.ndarray, camera: CameraModel | None, margin_px: float = 1.5) -> bool:
    if camera is None:
        return False
    uv = camera.project_depth(p[None])[0]
    d = camera.depth
    if not np.all(np.isfinite(uv)):
        return True
    return bool(uv[0] <= -0.5 + margin_px or uv[0] >= d.width - 0.5 - margin_px
                or uv[1] <= -0.5 + margin_px or uv[1] >= d.height - 0.5 - margin_px)


def _match(det: list[np.ndarray], truth: list[np.ndarray], max_lateral: float, max_angle: float) -> list[tuple[int, int]]:
    cands = []
    for i, a in enumerate(det):
        da = a[1] - a[0]
        la = np.linalg.norm(da)
        for j, b in enumerate(truth):
            db = b[1] - b[0]
            lb = np.linalg.norm(db)
            if la < 1e-9 or lb < 1e-9:
                continue
            ua, ub = da / la, db / lb
            if abs(float(ua @ ub)) < math.cos(max_angle):
                continue
            # lateral offset: midpoints to the other line, both ways
            ma, mb = a.mean(axis=0), b.mean(axis=0)
            lat = 0.5 * (np.linalg.norm(np.cross(ub, ma - b[0])) + np.linalg.norm(np.cross(ua, mb - a[0])))
            if lat > max_lateral:
                continue
            t = (a - b[0]) @ ub
            if min(t.max(), lb) - max(t.min(), 0.0) <= 0:
                continue
            cands.append((lat, i, j))
    cands.sort()
    used_d, used_t, pairs = set(), set(), []
    for _, i, j in cands:
        if i in used_d or j in used_t:
            continue
        used_d.add(i)
        used_t.add(j)
        pairs.append((i, j))
    return pairs


class _EndpointPools:
    """Endpoint errors, truths and estimates ``(x, y, h)`` (metres) pooled by kind of end: all,
    border / interior (on the image border or not), forward / backward (the truth end of smaller
    or larger image ``y``)."""

    KINDS = ("all", "border", "interior", "forward", "backward")

    def __init__(self) -> None:
        self.errs: dict[str, list[np.ndarray]] = {k: [] for k in self.KINDS}
        self.tru: dict[str, list[np.ndarray]] = {k: [] for k in self.KINDS}
        self.est: dict[str, list[np.ndarray]] = {k: [] for k in self.KINDS}

    def add(self, kinds: list[str], err: np.ndarray, truth: np.ndarray, estimate: np.ndarray) -> None:
        for k in kinds:
            self.errs[k].append(err)
            self.tru[k].append(truth)
            self.est[k].append(estimate)

    def stats(self, k: str) -> EndpointStats:
        if not self.errs[k]:
            return EndpointStats()
        return EndpointStats.of(np.array(self.errs[k]), np.array(self.tru[k]), np.array(self.est[k]))


def _count_presence(ev: Evaluation, truth_present: bool, reported: bool) -> None:
    """Table 7-2's four counts."""
    if truth_present and reported:
        ev.tp += 1
    elif truth_present:
        ev.fn += 1
    elif reported:
        ev.fp += 1
    else:
        ev.tn += 1


def _pool_pair(a: np.ndarray, b: np.ndarray, dseg: Any, det: PipelineDetection, lab: dict[str, Any], j: int,
               tplane: np.ndarray | None, camera: CameraModel | None, pools: _EndpointPools,
               seg_h: list[float]) -> None:
    """Errors of one matched pair: detected ends ``a`` and truth ends ``b`` ``(2, 3)`` (camera
    frame, metres; ``j`` the truth segment's index in ``lab``), heights against each side's own
    plane; the segment height error against the truth plane."""
    if np.linalg.norm(a - b).sum() > np.linalg.norm(a[::-1] - b).sum():
        a = a[::-1]
    if tplane is not None:
        seg_h.append(dseg.height - float(tplane[:3] @ b.mean(axis=0) + tplane[3]))
    fwd = int(np.argmin(b[:, 1]))
    for k in range(2):
        hd = float(det.plane[:3] @ a[k] + det.plane[3]) if det.plane is not None else dseg.height
        ht = float(tplane[:3] @ b[k] + tplane[3]) if tplane is not None else float(lab["segments"][j].get("height", 0))
        e = np.array([a[k][0] - b[k][0], a[k][1] - b[k][1], hd - ht])
        tv = np.array([b[k][0], b[k][1], ht])
        dv = np.array([a[k][0], a[k][1], hd])
        kinds = ["all", "border" if _on_border(b[k], camera) else "interior", "forward" if k == fwd else "backward"]
        pools.add(kinds, e, tv, dv)


def _score_segments(ev: Evaluation, lab: dict[str, Any], det: PipelineDetection, tplane: np.ndarray | None,
                    mission: Mission, camera: CameraModel | None, pools: _EndpointPools, seg_h: list[float]) -> None:
    """Table 7-3 for one frame: match the detected to the truth segments (lateral gate half the
    right-of-way, 20 degrees) and pool the matched pairs' endpoint errors."""
    truth_present = bool(lab.get("pipeline", False))
    tsegs = [np.asarray(s["endpoints"], dtype=np.float64).reshape(2, 3) for s in lab.get("segments", [])]
    dsegs = [s.endpoints for s in det.segments] if det.pipeline else []
    if not (tsegs and dsegs):
        if det.pipeline and truth_present:
            ev.truth_segments += len(tsegs)
            ev.missed_segments += len(tsegs)
            ev.spurious_segments += len(dsegs)
        return
    if truth_present:
        ev.truth_segments += len(tsegs)
    pairs = _match(dsegs, tsegs, 0.5 * mission.row_distance, math.radians(20.0))
    ev.matched_segments += len(pairs)
    if truth_present:
        ev.missed_segments += len(tsegs) - len(pairs)
    ev.spurious_segments += len(dsegs) - len(pairs)
    for i, j in pairs:
        _pool_pair(dsegs[i], tsegs[j], det.segments[i], det, lab, j, tplane, camera, pools, seg_h)


def _summarise(ev: Evaluation, pools: _EndpointPools, seg_h: list[float], angles: list[float],
               ms: list[float]) -> Evaluation:
    """The rates of Table 7-2, the endpoint statistics, segment height, plane angle and time figures."""
    ev.sensitivity = _ratio(ev.tp, ev.tp + ev.fn)
    ev.specificity = _ratio(ev.tn, ev.tn + ev.fp)
    ev.false_positive = _ratio(ev.fp, ev.fp + ev.tp)
    ev.false_negative = _ratio(ev.fn, ev.fn + ev.tn)
    ev.fpr = _ratio(ev.fp, ev.fp + ev.tn)
    ev.fnr = _ratio(ev.fn, ev.fn + ev.tp)
    ev.endpoints, ev.border, ev.interior = pools.stats("all"), pools.stats("border"), pools.stats("interior")
    ev.forward, ev.backward = pools.stats("forward"), pools.stats("backward")
    if seg_h:
        ev.segment_height_error = [float(np.mean(seg_h)), float(np.std(seg_h))]
    if angles:
        ev.plane_angle_deg = [float(np.median(angles)), float(np.percentile(angles, 95))]
    if ms:
        ev.ms_median, ev.ms_p95, ev.ms_mean = float(np.median(ms)), float(np.percentile(ms, 95)), float(np.mean(ms))
    return ev


def evaluate(
    detections: Iterable[PipelineDetection | dict[str, Any]],
    labels: Sequence[dict[str, Any]],
    mission: Mission | None = None,
    camera: CameraModel | None = None,
) -> Evaluation:
    """Score ``detections`` against ``labels`` (spec ``labels.jsonl`` objects), matched by ``frame``.

    ``mission.row_distance`` gates the segment matching (default: test rig); ``camera`` tells
    which truth ends lie on the image border (without it every end counts as interior). A
    labelled frame without a detection counts as "no pipeline reported".
    """
    mission = mission or Mission()
    dets: dict[int, PipelineDetection] = {}
    for d in detections:
        dd = d if isinstance(d, PipelineDetection) else PipelineDetection.from_json(d)
        dets[dd.frame] = dd
    ev = Evaluation()
    pools = _EndpointPools()
    seg_h: list[float] = []
    angles: list[float] = []
    ms: list[float] = []
    for lab in labels:
        fi = int(lab["frame"])
        ev.frames += 1
        det = dets.get(fi)
        if det is None:
            ev.missing_detections += 1
            det = PipelineDetection(fi, False)
        else:
            ms.append(det.ms)
        _count_presence(ev, bool(lab.get("pipeline", False)), det.pipeline)
        tplane = np.asarray(lab["plane"], dtype=np.float64) if lab.get("plane") is not None else None
        if det.plane is not None and tplane is not None:
            c = abs(float(np.asarray(det.plane[:3]) @ tplane[:3]))
            angles.append(math.degrees(math.acos(min(1.0, c))))
        _score_segments(ev, lab, det, tplane, mission, camera, pools, seg_h)
    return _summarise(ev, pools, seg_h, angles, ms)


def _pct(v: float) -> str:
    return "   n/a" if not math.isfinite(v) else f"{100 * v:6.2f}%"


def _cm(v: float) -> str:
    return "   n/a" if not math.isfinite(v) else f"{100 * v:6.2f}"


def format_report(ev: Evaluation, title: str = "") -> str:
    """Tables 7-2 and 7-3 and the timing as plain text (what ``evaluate`` prints)."""
    lines = []
    if title:
        lines.append(title)
    lines.append(f"Table 7-2  pipeline endpoints identification ({ev.frames} frames"
                 + (f", {ev.missing_detections} without detection" if ev.missing_detections else "") + ")")
    lines.append(f"  presence  detected {ev.tp:6d}  missed   {ev.fn:6d}")
    lines.append(f"  absence   reported {ev.fp:6d}  rejected {ev.tn:6d}")
    lines.append(f"  sensitivity    {_pct(ev.sensitivity)}    specificity    {_pct(ev.specificity)}")
    lines.append(f"  false positive {_pct(ev.false_positive)}    false negative {_pct(ev.false_negative)}"
                 "   (thesis: FP/(FP+TP), FN/(FN+TN))")
    lines.append(f"  FPR            {_pct(ev.fpr)}    FNR            {_pct(ev.fnr)}")
    lines.append("")
    lines.append(f"Table 7-3  endpoint position error, cm (detected - truth; segments: {ev.matched_segments} matched, "
                 f"{ev.missed_segments} missed of {ev.truth_segments}, {ev.spurious_segments} spurious)")
    lines.append("  endpoints       n |  truth x  truth y  truth h |  mean x  mean y  mean h |   std x   std y   std h"
                 " |   rms x   rms y   rms h")
    for name, st in (("all", ev.endpoints), ("border", ev.border), ("interior", ev.interior),
                     ("forward", ev.forward), ("backward", ev.backward)):
        lines.append(f"  {name:<10} {st.n:6d} | " + " ".join(f"{_cm(v):>8}" for v in st.truth_mean) + " | "
                     + " ".join(f"{_cm(v):>7}" for v in st.mean) + " | " + " ".join(f"{_cm(v):>7}" for v in st.std)
                     + " | " + " ".join(f"{_cm(v):>7}" for v in st.rms))
    sh = ev.segment_height_error
    lines.append(f"  segment height error: mean {_cm(sh[0])} cm, std {_cm(sh[1])} cm;   plane normal error: median "
                 f"{ev.plane_angle_deg[0]:.2f} deg, p95 {ev.plane_angle_deg[1]:.2f} deg")
    lines.append("")
    lines.append(f"time per frame: median {ev.ms_median:.2f} ms, p95 {ev.ms_p95:.2f} ms, mean {ev.ms_mean:.2f} ms")
    return "\n".join(lines)


def format_state_tables(results: Sequence[tuple[str, dict[str, Any]]]) -> str:
    """Tables 7-5, 7-6 and 7-7 (vision-only state estimate) as plain text, one row per flight.

    ``results``: ``(label, tables)`` pairs, ``tables`` as
    :func:`onboard.navigation.state_eval.score_to_dict` returns them (cm and degrees; each
    quantity ``n, truth_mean, est_mean, est_std, err_mean, err_std, err_rms``).
    """
    def f(v: Any) -> str:
        return "    n/a" if v is None or (isinstance(v, float) and not math.isfinite(v)) else f"{v:7.2f}"

    specs = [("table_7_5_position_cm", "Table 7-5  position of the air-vehicle relative to the pipe, cm "
              "(along = forward-follow d_ff, cross = cross-follow d_cf, height above the ground plane)",
              ("along", "cross", "height")),
             ("table_7_6_displacement_cm", "Table 7-6  frame-to-frame displacement, cm (estimate vs truth)",
              ("along", "cross", "height")),
             ("table_7_7_attitude_deg", "Table 7-7  attitude, deg (roll/pitch relative to the ground plane, yaw "
              "relative to the pipeline; *_level: relative to level, the mean includes the ground slope)",
              ("roll", "pitch", "yaw", "roll_level", "pitch_level"))]
    lines: list[str] = []
    for key, title, quantities in specs:
        lines.append(title)
        lines.append(f"  {'flight':<24} {'qty':<11} {'n':>5} | {'truth':>7} {'mean':>7} {'std':>7} | "
                     f"{'err':>7} {'err std':>7} {'err rms':>7}")
        for name, res in results:
            for q in quantities:
                s = res.get(key, {}).get(q)
                if not s:
                    continue
                lines.append(f"  {name[:24]:<24} {q:<11} {s['n']:>5} | {f(s['truth_mean'])} {f(s['est_mean'])} "
                             f"{f(s['est_std'])} | {f(s['err_mean'])} {f(s['err_std'])} {f(s['err_rms'])}")
        lines.append("")
    return "\n".join(lines).rstrip() + "\n"
