"""Scoring the vision-only state estimate against ground truth (thesis Tables 7-5, 7-6, 7-7).

Per frame, :func:`~onboard.navigation.vision_state.vision_state` is computed twice with the
same construction: from the **detection** (estimate) and from the **label** (truth: the
simulator's exact ground plane and visible centre-line segments of ``labels.jsonl``). The
truth segment is the label segment matched to the detection's chosen segment (direction
within 20 deg, the detected ends nearest to it, within ``match_distance``); a frame whose
detection has no plane is not scored, one without a matched pipe segment is scored for
height, roll and pitch only. The level attitude (``groundtruth.txt`` camera pose composed
with camera_to_body, or the closed loop's true vehicle state) is a second reference for roll
and pitch: its mean difference is the ground slope under the vehicle, which vision cannot
see.

- Table 7-5 (position): ``along`` (forward-follow ``d_ff``), ``cross`` (``d_cf``), ``height``;
- Table 7-6 (displacement): the frame-to-frame change of the same three, estimate against
  truth, over consecutive scored frames that follow the same pipe segment with its forward
  end of the same kind (image border or a real end/bend) -- the thesis's 7.5.2.3 test of
  vibration, plane accuracy and acceleration;
- Table 7-7 (attitude): roll, pitch relative to the ground plane, yaw relative to the pipe,
  and roll/pitch relative to level.

Every statistic is ``truth mean, estimate mean, estimate std, error mean, error std, error rms``
(error = estimate - truth) in cm or degrees, ``n`` frames.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from onboard.camera import CameraModel
from onboard.geometry import Pose
from onboard.navigation.vision_state import VisionState, euler_zyx, vision_state
from onboard.perception.types import PipelineDetection

__all__ = ["FrameState", "StateScore", "body_attitude", "score_frames", "score_to_dict", "state_rows"]

POSITION = ("along", "cross", "height")
ATTITUDE = ("roll", "pitch", "yaw", "roll_level", "pitch_level")


@dataclass
class FrameState:
    """One scored frame: estimate, truth and the level attitude (rad) when known."""

    frame: int
    t: float
    est: VisionState
    truth: VisionState
    level: tuple[float, float] | None = None  # (roll, pitch) of the body relative to level, rad
    truth_segment: int | None = None
    forward_border: bool | None = None  # the truth forward end lies on the image border


@dataclass
class StateScore:
    """Per-quantity statistics (see the module docstring) and the per-frame states."""

    frames: int = 0
    scored: int = 0
    with_pipe: int = 0
    position: dict[str, list[float]] = field(default_factory=dict)
    displacement: dict[str, list[float]] = field(default_factory=dict)
    attitude: dict[str, list[float]] = field(default_factory=dict)
    rows: list[FrameState] = field(default_factory=list)


def body_attitude(camera_pose: Pose, camera: CameraModel) -> tuple[float, float, float]:
    """(roll, pitch, yaw) rad of the body in the world (NED) from the depth camera's world pose."""
    c2b = camera.camera_to_body
    R_wb = camera_pose.R @ c2b.R.T
    return euler_zyx(R_wb)


def _stats(est: np.ndarray, truth: np.ndarray) -> list[float]:
    ok = np.isfinite(est) & np.isfinite(truth)
    e, t = est[ok], truth[ok]
    if e.size == 0:
        return [0, *([math.nan] * 6)]
    err = e - t
    return [int(e.size), float(t.mean()), float(e.mean()), float(e.std()), float(err.mean()), float(err.std()),
            float(np.sqrt(np.mean(err ** 2)))]


def _match_truth(est: VisionState, det_ends: np.ndarray, label_segs: list[np.ndarray], match_distance: float
                 ) -> int | None:
    """Index of the label segment that the estimate's pipe segment is, or None.

    Gate: direction within 20 deg; score: the mean distance of the detected segment's two
    ends (depth camera frame, m) from the label segment, at most ``match_distance`` -- a
    detection that ends short of the truth still lies on it, one of the other leg of a bend
    does not.
    """
    if est.direction_body is None or not label_segs:
        return None
    d = det_ends[1] - det_ends[0]
    d = d / max(float(np.linalg.norm(d)), 1e-12)
    best, best_d = None, match_distance
    for j, s in enumerate(label_segs):
        ab = s[1] - s[0]
        L2 = float(ab @ ab)
        if L2 < 1e-12 or abs(float(ab @ d)) / math.sqrt(L2) < math.cos(math.radians(20.0)):
            continue
        u = np.clip(((det_ends - s[0]) @ ab) / L2, 0.0, 1.0)
        dist = float(np.linalg.norm(s[0] + u[:, None] * ab - det_ends, axis=1).mean())
        if dist < best_d:
            best, best_d = j, dist
    return best


def _on_border(p_cam: np.ndarray, camera: CameraModel, margin_px: float = 1.5) -> bool:
    uv = camera.project_depth(p_cam[None])[0]
    d = camera.depth
    return bool(not np.all(np.isfinite(uv)) or uv[0] <= -0.5 + margin_px or uv[0] >= d.width - 0.5 - margin_px
                or uv[1] <= -0.5 + margin_px or uv[1] >= d.height - 0.5 - margin_px)


def frame_state(det: PipelineDetection, label: dict[str, Any], camera: CameraModel, t: float = math.nan,
                level: tuple[float, float] | None = None, match_distance: float = 0.05) -> FrameState | None:
    """Estimate and truth of one frame (None when the detection or the label has no plane)."""
    if det.plane is None or label.get("plane") is None:
        return None
    c2b = camera.camera_to_body
    segs = [s.endpoints for s in det.segments] if det.pipeline else []
    est = vision_state(det.plane, segs, c2b)
    tplane = np.asarray(label["plane"], dtype=np.float64)
    if est is None:
        return None
    tsegs = [np.asarray(s["endpoints"], dtype=np.float64).reshape(2, 3) for s in label.get("segments", [])]
    j = _match_truth(est, np.asarray(segs[est.segment], dtype=np.float64).reshape(2, 3), tsegs, match_distance) \
        if est.segment is not None else None
    if j is None:
        truth = vision_state(tplane, [], c2b)
        est = VisionState(est.height, est.roll, est.pitch)  # pipe-relative fields not scored
        border = None
    else:
        truth = vision_state(tplane, tsegs, c2b, segment=j)
        e = tsegs[j] @ c2b.R.T + c2b.t
        fwd = int(np.argmax(e @ truth.direction_body)) if truth is not None and truth.direction_body is not None else 0
        border = _on_border(tsegs[j][fwd], camera)
    assert truth is not None
    return FrameState(int(det.frame), float(t), est, truth, level, j, border)


def score_frames(rows: Sequence[FrameState], frames: int | None = None) -> StateScore:
    """Tables 7-5/7-6/7-7 statistics of scored frames (cm and degrees)."""
    sc = StateScore(frames=len(rows) if frames is None else frames, scored=len(rows), rows=list(rows))
    if not rows:
        return sc
    est = {k: np.array([getattr(r.est, k) for r in rows]) for k in ("along", "cross", "height", "roll", "pitch", "yaw")}
    tru = {k: np.array([getattr(r.truth, k) for r in rows]) for k in est}
    sc.with_pipe = int(np.isfinite(est["yaw"]).sum())
    sc.position = {k: _scaled(_stats(est[k], tru[k]), 100.0) for k in POSITION}
    deg = math.degrees(1.0)
    sc.attitude = {k: _scaled(_stats(est[k], tru[k]), deg) for k in ("roll", "pitch", "yaw")}
    lv = np.array([r.level if r.level is not None else (math.nan, math.nan) for r in rows])
    sc.attitude["roll_level"] = _scaled(_stats(est["roll"], lv[:, 0]), deg)
    sc.attitude["pitch_level"] = _scaled(_stats(est["pitch"], lv[:, 1]), deg)
    sc.displacement = _displacements(rows, est, tru)
    return sc


def _displacements(rows: Sequence[FrameState], est: dict[str, np.ndarray], tru: dict[str, np.ndarray]
                   ) -> dict[str, list[float]]:
    """Frame-to-frame changes of along/cross/height (see the module docstring), cm."""
    seg = np.array([-1 if r.truth_segment is None else r.truth_segment for r in rows])
    border = np.array([r.forward_border is True for r in rows])
    frame = np.array([r.frame for r in rows])
    same = (seg[1:] == seg[:-1]) & (border[1:] == border[:-1]) & (frame[1:] - frame[:-1] == 1)
    out = {}
    for k in POSITION:
        ok = same.copy() if k != "height" else (frame[1:] - frame[:-1] == 1)
        de, dt = np.diff(est[k]), np.diff(tru[k])
        out[k] = _scaled(_stats(np.where(ok, de, np.nan), np.where(ok, dt, np.nan)), 100.0)
    return out


def _scaled(s: list[float], k: float) -> list[float]:
    return [s[0], *[v * k for v in s[1:]]]


def state_rows(detections: Sequence[PipelineDetection], labels: Sequence[dict[str, Any]], camera: CameraModel,
               camera_poses: Sequence[Pose | None] | None = None, times: Sequence[float] | None = None,
               match_distance: float = 0.05) -> tuple[list[FrameState], int]:
    """Per-frame states of a recorded flight (detections matched to labels by ``frame``); (rows, labelled frames).

    ``camera_poses[i]`` is the depth camera's world pose of label ``i`` (``groundtruth.txt``),
    which gives the level attitude; ``times[i]`` its timestamp (s).
    """
    dets = {d.frame: d for d in detections}
    rows: list[FrameState] = []
    for i, lab in enumerate(labels):
        det = dets.get(int(lab["frame"]))
        if det is None:
            continue
        pose = camera_poses[i] if camera_poses is not None and i < len(camera_poses) else None
        level = body_attitude(pose, camera)[:2] if pose is not None else None
        t = times[i] if times is not None and i < len(times) else float(lab.get("t", math.nan))
        fs = frame_state(det, lab, camera, t, level, match_distance)
        if fs is not None:
            rows.append(fs)
    return rows, len(labels)


def score_to_dict(sc: StateScore) -> dict[str, Any]:
    """JSON-ready tables (NaN -> None), without the per-frame rows."""
    keys = ["n", "truth_mean", "est_mean", "est_std", "err_mean", "err_std", "err_rms"]

    def table(d: dict[str, list[float]]) -> dict[str, Any]:
        return {k: {kk: (None if isinstance(v, float) and not math.isfinite(v) else round(v, 4) if isinstance(v, float)
                         else v) for kk, v in zip(keys, s, strict=True)} for k, s in d.items()}

    return {"frames": sc.frames, "scored": sc.scored, "with_pipe": sc.with_pipe,
            "table_7_5_position_cm": table(sc.position), "table_7_6_displacement_cm": table(sc.displacement),
            "table_7_7_attitude_deg": table(sc.attitude)}
