"""Scoring interference detections against ``labels.jsonl`` (thesis 7.4, Table 7-4).

Per frame (the thesis's unit):

- a frame is **present** when a third-party intruder (``third_party: true``) lies in the
  right-of-way (``in_row: true``) and is visible enough: by default at least a quarter of it
  inside the *depth* image (``--min-depth-visible``; the RGB camera sees more than the depth
  camera, and a depth-based detector cannot see what is outside the depth image), optionally
  ``--min-visible``/``--min-pixels``; frames whose only in-ROW intruders are less visible are
  left out of the table (the count is printed);
- it is **detected** when the detector reported at least one intruder (``intruders`` non-empty).

Sensitivity = TP / (TP + FN), specificity = TN / (TN + FP), and the thesis's error ratios
"false positive" = FP / (FP + TP) and "false negative" = FN / (FN + TN) (its Table 7-4 numbers
satisfy exactly these: 22 / (22 + 177) = 11.06 %). Processing rate = 1000 / mean ms.

Class accuracy: detected intruders are matched to labelled objects by RGB box overlap; among
those matched to a third-party object, the fraction whose class is right (``unknown`` is wrong).

Phases: a recording of a flight phase (``python -m onboard.sim record --phase``: take-off,
loiter, RTL, landing, hover at the end) labels each frame with its ``phase`` (frames without
one are ``follow``); every figure is also counted per phase (a frame's counts go to its phase,
an alert to the phase of the frame that confirmed it) and the report ends with a per-phase table.

Alerts: the detections are replayed through :class:`gcs.alerts.tracker.AlertTracker` (world
positions from ``local_ned``), each alert is attributed to the labelled object most of its
observations matched, and we count alerts per in-ROW intruder (the simulated flights pass over
each once, so the target is exactly one).

Alert positions (issue #16): the horizontal distance from each attributed alert's world position to
its object's labelled centre carried into the world by the recorded pose
(:mod:`gcs.geo.georef`): mean and p95, in the recording's metres and at full size.
"""

from __future__ import annotations

import collections
import json
import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from gcs.alerts.tracker import AlertTracker
from gcs.config import AlertSettings
from gcs.detect.ground import mission_scale
from gcs.detect.types import Intruder
from gcs.geo.georef import alert_position_errors, error_summary, truth_world_positions
from onboard.camera import CameraModel, load_camera
from onboard.dataset import read_labels, read_list
from onboard.mission import mission_for_flight

__all__ = ["Evaluation", "evaluate_flight", "format_phases", "format_report", "merge"]


@dataclass
class Evaluation:
    name: str
    frames: int = 0
    tp: int = 0
    fn: int = 0
    fp: int = 0
    tn: int = 0
    ignored: int = 0
    ms: list[float] = field(default_factory=list)
    class_correct: int = 0
    class_total: int = 0
    confusion: collections.Counter = field(default_factory=collections.Counter)
    intruders: int = 0
    alerts: int = 0
    exactly_one: int = 0
    missed: int = 0
    duplicated: int = 0
    false_alerts: int = 0
    fp_frames: list[int] = field(default_factory=list)
    fn_frames: list[int] = field(default_factory=list)
    phases: dict[str, Evaluation] = field(default_factory=dict)  # the same figures per flight phase
    geo_errors: list[float] = field(default_factory=list)  # alert position errors, recording metres
    geo_errors_full: list[float] = field(default_factory=list)  # the same at full size (/ mission scale)
    scale: float = 1.0

    def count_frame(self, present: bool, ignored: bool, detected: bool, frame: int, ms: float) -> None:
        """Count one frame: present / left out / absent, detected or not (module doc)."""
        self.frames += 1
        self.ms.append(ms)
        if present:
            if detected:
                self.tp += 1
            else:
                self.fn += 1
                self.fn_frames.append(frame)
        elif ignored:
            self.ignored += 1
        elif detected:
            self.fp += 1
            self.fp_frames.append(frame)
        else:
            self.tn += 1

    def phase(self, name: str) -> Evaluation:
        ev = self.phases.get(name)
        if ev is None:
            ev = self.phases[name] = Evaluation(name)
        return ev

    @staticmethod
    def _ratio(a: int, b: int) -> float:
        return a / b if b else math.nan

    @property
    def sensitivity(self) -> float:
        return self._ratio(self.tp, self.tp + self.fn)

    @property
    def specificity(self) -> float:
        return self._ratio(self.tn, self.tn + self.fp)

    @property
    def fp_ratio(self) -> float:
        return self._ratio(self.fp, self.fp + self.tp)

    @property
    def fn_ratio(self) -> float:
        return self._ratio(self.fn, self.fn + self.tn)

    @property
    def class_accuracy(self) -> float:
        return self._ratio(self.class_correct, self.class_total)

    @property
    def median_ms(self) -> float:
        return float(np.median(self.ms)) if self.ms else math.nan

    @property
    def fps(self) -> float:
        return 1000.0 / float(np.mean(self.ms)) if self.ms else math.nan

    def to_json(self) -> dict[str, Any]:
        return {
            "name": self.name, "frames": self.frames, "tp": self.tp, "fn": self.fn, "fp": self.fp, "tn": self.tn,
            "ignored": self.ignored, "sensitivity": self.sensitivity, "specificity": self.specificity,
            "false_positive": self.fp_ratio, "false_negative": self.fn_ratio, "median_ms": self.median_ms,
            "fps": self.fps, "class_accuracy": self.class_accuracy, "class_total": self.class_total,
            "confusion": {f"{t}->{p}": n for (t, p), n in sorted(self.confusion.items())},
            "intruders": self.intruders, "alerts": self.alerts, "exactly_one": self.exactly_one,
            "missed": self.missed, "duplicated": self.duplicated, "false_alerts": self.false_alerts,
            "fp_frames": self.fp_frames[:50], "fn_frames": self.fn_frames[:50],
            "alert_position": error_summary(self.geo_errors, self.scale),
            "alert_position_full_scale": error_summary(self.geo_errors_full),
            **({"phases": {k: v.to_json() for k, v in self.phases.items()}} if self.phases else {}),
        }


def _iou(a: list[float], b: list[float]) -> float:
    ax0, ay0, aw, ah = a
    bx0, by0, bw, bh = b
    ix = max(0.0, min(ax0 + aw, bx0 + bw) - max(ax0, bx0))
    iy = max(0.0, min(ay0 + ah, by0 + bh) - max(ay0, by0))
    inter = ix * iy
    union = aw * ah + bw * bh - inter
    return inter / union if union > 0 else 0.0


def _inside(p: tuple[float, float], b: list[float]) -> bool:
    return b[0] <= p[0] <= b[0] + b[2] and b[1] <= p[1] <= b[1] + b[3]


def match_objects(dets: list[dict[str, Any]], truth: list[dict[str, Any]]) -> list[int | None]:
    """Index into ``truth`` (or None) for each detection: greedy by box IoU, else box containment.
    Labelled objects without an RGB box (outside the RGB view) match nothing."""
    pairs = []
    for i, d in enumerate(dets):
        for j, t in enumerate(truth):
            if not t.get("bbox"):
                continue
            iou = _iou(d["bbox"], t["bbox"])
            c = (d["bbox"][0] + d["bbox"][2] / 2, d["bbox"][1] + d["bbox"][3] / 2)
            if iou >= 0.1 or _inside(c, t["bbox"]):
                pairs.append((iou, i, j))
    pairs.sort(reverse=True)
    out: list[int | None] = [None] * len(dets)
    used: set[int] = set()
    for _, i, j in pairs:
        if out[i] is None and j not in used:
            out[i] = j
            used.add(j)
    # a second detection inside an already matched object (one object split in two) still belongs to it
    for i in range(len(dets)):
        if out[i] is None:
            for _, ii, j in pairs:
                if ii == i:
                    out[i] = j
                    break
    return out


def _intruder_from_json(d: dict[str, Any]) -> Intruder:
    ned = d.get("local_ned")
    return Intruder(
        class_name=d["class"], score=float(d["score"]), bbox=tuple(d["bbox"]),  # type: ignore[arg-type]
        position=np.asarray(d["position"], dtype=np.float64), distance_to_pipeline=d.get("distance_to_pipeline"),
        in_row=d.get("in_row", True), size=tuple(d.get("size", (0.0, 0.0, 0.0))),  # type: ignore[arg-type]
        touches_border=bool(d.get("touches_border", False)),
        world_position=None if ned is None else np.asarray(ned, dtype=np.float64),
        local_ned=None if ned is None else np.asarray(ned, dtype=np.float64),
    )


def depth_visible(obj: dict[str, Any], camera: CameraModel) -> float:
    """Rough fraction of a labelled object that is inside the *depth* image (0..1).

    Labels give ``visible`` for the RGB image, whose field of view can be wider than the depth
    camera's; an object entering the RGB view may not be in the depth image at all. This is
    the depth box's area over the area the whole object would cover in depth (RGB box area /
    RGB visible fraction, scaled by the focal lengths).
    """
    bd = obj.get("bbox_depth")
    if not bd:
        return 0.0
    b = obj.get("bbox") or bd
    vis = max(float(obj.get("visible", 1.0)), 1e-3)
    full_rgb = b[2] * b[3] / vis
    k = (camera.depth.fx * camera.depth.fy) / (camera.rgb.fx * camera.rgb.fy)
    return float(min(1.0, bd[2] * bd[3] / max(full_rgb * k, 1.0)))


def _read_detection_lines(detections: str | Path) -> dict[int, dict[str, Any]]:
    """``gcs detect`` output lines by frame; ValueError on an invalid line."""
    try:
        lines = [json.loads(x) for x in Path(detections).read_text().splitlines() if x.strip()]
    except json.JSONDecodeError as exc:
        raise ValueError(f"{detections}: invalid JSON line ({exc.msg})") from exc
    return {int(d["frame"]): d for d in lines}


def _score_classes(ev: Evaluation, dets: list[dict[str, Any]], objs: list[dict[str, Any]],
                   match: list[int | None]) -> None:
    """Class accuracy and confusion over the detections matched to third-party objects."""
    for d, j in zip(dets, match, strict=True):
        if j is None:
            continue
        t = objs[j]
        if t.get("third_party", True):
            ev.class_total += 1
            ev.class_correct += int(d["class"] == t["class"])
            ev.confusion[(t["class"], d["class"])] += 1


@dataclass
class _AlertReplay:
    """The frames' detections replayed through the alert tracker: the phase of the frame that
    confirmed each alert (by track key) and, per track, the labelled object ids it was matched to
    (None: no object) frame by frame."""

    tracker: AlertTracker
    confirmed: dict[str, str] = field(default_factory=dict)
    track_truth: dict[str, collections.Counter] = field(
        default_factory=lambda: collections.defaultdict(collections.Counter))

    def update(self, dets: list[dict[str, Any]], objs: list[dict[str, Any]], match: list[int | None], t_frame: float,
               f: int, phase: str) -> None:
        intr = [_intruder_from_json(d) for d in dets]
        for tev in self.tracker.update(intr, t_frame, t_frame, f):
            if tev.kind == "new":
                self.confirmed[tev.track.key] = phase
        for obj, j in zip(intr, match, strict=True):
            for tr in self.tracker.tracks:
                if tr.last_intruder is obj:
                    self.track_truth[tr.key][None if j is None else int(objs[j]["id"])] += 1

    def score(self, ev: Evaluation, in_row_ids: set[int]) -> None:
        """Alerts, false alerts (clutter, an out-of-ROW object or nothing at all: by the track's
        majority of matched ids) and, per in-ROW intruder, exactly one / missed / duplicated."""
        alerts_per_id: collections.Counter = collections.Counter()
        for k, phase in self.confirmed.items():
            votes = self.track_truth.get(k)
            truth_id = votes.most_common(1)[0][0] if votes else None
            ev.phase(phase).alerts += 1
            if truth_id is None or truth_id not in in_row_ids:
                ev.false_alerts += 1
                ev.phase(phase).false_alerts += 1
                continue
            alerts_per_id[truth_id] += 1
        ev.alerts = len(self.confirmed)
        ev.intruders = len(in_row_ids)
        for i in in_row_ids:
            n = alerts_per_id.get(i, 0)
            ev.exactly_one += int(n == 1)
            ev.missed += int(n == 0)
            ev.duplicated += int(n > 1)


def evaluate_flight(flight: str | Path, detections: str | Path, min_visible: float = 0.0, min_pixels: int = 0,
                    min_depth_visible: float = 0.25, alert_settings: AlertSettings | None = None) -> Evaluation:
    """Score one flight's detection lines against its labels.

    An in-ROW third-party object makes its frame "present" when its ``visible`` fraction is at
    least ``min_visible``, it has ``min_pixels`` RGB pixels and at least ``min_depth_visible``
    of it is inside the depth image (:func:`depth_visible`); frames with only less visible
    in-ROW objects are left out of the table (neither present nor absent).
    """
    flight = Path(flight)
    camera = load_camera(flight / "camera.json")
    labels = read_labels(flight)
    if not labels:
        raise ValueError(f"{flight}: no labels.jsonl (a simulator recording is needed)")
    by_frame = _read_detection_lines(detections)
    stamps = [t for t, _ in read_list(flight / "depth.txt")]
    mission = mission_for_flight(flight)
    replay = _AlertReplay(AlertTracker(alert_settings or AlertSettings(), scale=mission_scale(mission),
                                       row_distance=mission.row_distance))
    ev = Evaluation(flight.name)
    in_row_ids: set[int] = set()
    positions: dict[str, np.ndarray] = {}  # alert (track key) -> its latest world position
    for lab in labels:
        f = int(lab["frame"])
        det = by_frame.get(f)
        if det is None:
            continue
        phase = str(lab.get("phase") or "follow")
        objs = [o for o in lab.get("intruders", [])]
        present_any = [o for o in objs if o.get("third_party", True) and o.get("in_row")]
        present = [o for o in present_any if o.get("visible", 1.0) >= min_visible and o.get("pixels", 1e9) >= min_pixels
                   and depth_visible(o, camera) >= min_depth_visible]
        in_row_ids.update(int(o["id"]) for o in present)
        detected = bool(det.get("intruders"))
        for e in (ev, ev.phase(phase)):
            e.count_frame(bool(present), bool(present_any), detected, f, float(det.get("ms", 0.0)))
        dets = det.get("intruders", [])
        match = match_objects(dets, objs)
        _score_classes(ev, dets, objs, match)
        t_frame = stamps[f] if f < len(stamps) else float(lab.get("t", f / 15.0))
        replay.update(dets, objs, match, t_frame, f, phase)
        _note_positions(replay.tracker, positions)
    _score_positions(ev, flight, labels, positions, replay.track_truth, mission_scale(mission))
    replay.score(ev, in_row_ids)
    return ev


def _note_positions(tracker: AlertTracker, positions: dict[str, np.ndarray]) -> None:
    for tr in tracker.tracks:
        if tr.confirmed and tr.world_pos is not None:
            positions[tr.key] = np.array(tr.world_pos, dtype=np.float64)


def _score_positions(ev: Evaluation, flight: Path, labels: list[dict[str, Any]], positions: dict[str, np.ndarray],
                     track_truth: dict[str, collections.Counter], scale: float) -> None:
    """Alert position errors against the labelled objects (module doc, :mod:`gcs.geo.georef`)."""
    truth_of = {}
    for k in positions:
        votes = track_truth.get(k)
        tid = votes.most_common(1)[0][0] if votes else None
        if tid is not None:
            truth_of[k] = int(tid)
    ev.scale = scale
    ev.geo_errors = alert_position_errors(positions, truth_of, truth_world_positions(flight, labels))
    ev.geo_errors_full = [e / scale for e in ev.geo_errors]


def merge(results: list[Evaluation]) -> Evaluation:
    out = Evaluation("all")
    for r in results:
        for k in ("frames", "tp", "fn", "fp", "tn", "ignored", "class_correct", "class_total", "intruders", "alerts",
                  "exactly_one", "missed", "duplicated", "false_alerts"):
            setattr(out, k, getattr(out, k) + getattr(r, k))
        out.ms.extend(r.ms)
        out.geo_errors_full.extend(r.geo_errors_full)
        out.confusion.update(r.confusion)
        for name, pe in r.phases.items():
            mine = out.phase(name)
            for k in ("frames", "tp", "fn", "fp", "tn", "ignored", "alerts", "false_alerts"):
                setattr(mine, k, getattr(mine, k) + getattr(pe, k))
            mine.ms.extend(pe.ms)
    return out


#: the order phases are reported in
PHASE_ORDER = ("takeoff", "follow", "loiter", "rtl", "land", "hover-end")


def format_phases(ev: Evaluation) -> str:
    """Per-phase table: frames, per-frame sensitivity and specificity, alerts and false alerts."""
    names = sorted(ev.phases, key=lambda n: (PHASE_ORDER.index(n) if n in PHASE_ORDER else len(PHASE_ORDER), n))
    lines = ["per phase        frames   TP   FN   FP    TN  sensitivity  specificity  alerts  false alerts"]
    for n in names:
        p = ev.phases[n]
        lines.append(f"{n:<15}{p.frames:>8}{p.tp:>5}{p.fn:>5}{p.fp:>5}{p.tn:>6}{_pct(p.sensitivity):>13}"
                     f"{_pct(p.specificity):>13}{p.alerts:>8}{p.false_alerts:>14}")
    return "\n".join(lines)


def _pct(v: float) -> str:
    return "   n/a" if math.isnan(v) else f"{100 * v:6.2f}%"


def _geo(summary: dict[str, Any]) -> str:
    """``mean / p95`` horizontal alert position error, full-size metres (``-`` without alerts)."""
    if not summary["n"]:
        return "-"
    return f"{summary['mean_m']:.2f} / {summary['p95_m']:.2f}"


def format_report(ev: Evaluation, parts: list[Evaluation] | None = None) -> str:
    rows = parts + [ev] if parts else [ev]
    w = max(12, *(len(r.name) + 2 for r in rows))
    names = "".join(f"{r.name:>{w}}" for r in rows)
    lines = [f"Third-party interference detection (thesis Table 7-4){'':4}", f"{'':26}{names}"]

    def row(label: str, fn: Any) -> None:
        lines.append(f"{label:<26}" + "".join(f"{fn(r):>{w}}" for r in rows))

    row("frames", lambda r: str(r.frames))
    row("presence: detected", lambda r: str(r.tp))
    row("presence: undetected", lambda r: str(r.fn))
    row("absence: detected", lambda r: str(r.fp))
    row("absence: undetected", lambda r: str(r.tn))
    row("left out (barely visible)", lambda r: str(r.ignored))
    row("sensitivity", lambda r: _pct(r.sensitivity))
    row("specificity", lambda r: _pct(r.specificity))
    row("false positive FP/(FP+TP)", lambda r: _pct(r.fp_ratio))
    row("false negative FN/(FN+TN)", lambda r: _pct(r.fn_ratio))
    row("processing median ms", lambda r: f"{r.median_ms:.1f}")
    row("processing rate (fps)", lambda r: f"{r.fps:.1f}")
    row("class accuracy (detected)", lambda r: _pct(r.class_accuracy) + f" ({r.class_correct}/{r.class_total})")
    row("in-ROW intruders", lambda r: str(r.intruders))
    row("alerts", lambda r: str(r.alerts))
    row("intruders with 1 alert", lambda r: str(r.exactly_one))
    row("  missed / duplicated", lambda r: f"{r.missed} / {r.duplicated}")
    row("false alerts", lambda r: str(r.false_alerts))
    row("alert pos. err mean/p95 m", lambda r: _geo(error_summary(r.geo_errors_full)))
    if ev.confusion:
        classes = sorted({t for t, _ in ev.confusion} | {p for _, p in ev.confusion})
        lines.append("")
        lines.append("per-class (rows: truth, columns: detected)")
        lines.append(f"{'':12}" + "".join(f"{c:>11}" for c in classes) + "   accuracy")
        for t in classes:
            total = sum(ev.confusion[(t, p)] for p in classes)
            if not total:
                continue
            acc = ev.confusion[(t, t)] / total
            lines.append(f"{t:<12}" + "".join(f"{ev.confusion[(t, p)]:>11}" for p in classes) + f"   {100 * acc:6.1f}%")
    if len(ev.phases) > 1 or any(n != "follow" for n in ev.phases):
        lines += ["", format_phases(ev)]
    return "\n".join(lines)
