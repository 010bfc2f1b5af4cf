"""Geo-referencing error of alerts: how far an alert's position is from the object it reports.

Truth: each labelled object's centre (``labels.jsonl`` ``center``, depth camera frame) carried into
the world frame of the poses by that frame's pose (``groundtruth.txt``, the depth camera's pose
in local NED), averaged over every frame that labels it (the objects stand still). Measured: the
alert's world position as the ground station keeps it (:class:`gcs.alerts.tracker.Track`
``world_pos``, local NED; the station turns it into WGS84 with the home by an exact pymap3d
conversion, so the horizontal error in NED is the error on the map). Horizontal = north/east.

What this measures: the detector's localisation of an object from depth plus the pose; it uses the
recording's pose, so the aircraft's own navigation error (GNSS, a few metres without RTK) adds to
it in the field. Full-scale figures are in full-size metres; rig figures in rig metres and also
scaled to full size (divided by the mission scale) for comparison.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np

from onboard.dataset import read_groundtruth, read_list

__all__ = ["alert_position_errors", "error_summary", "truth_world_positions"]


def _poses_by_frame(flight: Path, n_frames: int) -> list[Any]:
    """The groundtruth pose nearest in time to each depth frame (None when none within 20 ms)."""
    gt_path = flight / "groundtruth.txt"
    if not gt_path.is_file():
        return [None] * n_frames
    gt = read_groundtruth(gt_path)
    stamps = np.array([t for t, _ in read_list(flight / "depth.txt")], dtype=np.float64)
    gts = np.array([t for t, _ in gt], dtype=np.float64)
    out = []
    for t in stamps[:n_frames]:
        i = int(np.clip(np.searchsorted(gts, t), 1, len(gts) - 1)) if len(gts) > 1 else 0
        j = i - 1 if len(gts) > 1 and abs(gts[i - 1] - t) < abs(gts[i] - t) else i
        out.append(gt[j][1] if len(gts) and abs(gts[j] - t) <= 0.02 else None)
    return out + [None] * (n_frames - len(out))


def truth_world_positions(flight: str | Path, labels: list[dict[str, Any]]) -> dict[int, np.ndarray]:
    """Labelled object id -> its centre in the world frame of the poses (module doc), metres."""
    flight = Path(flight)
    n = max((int(lab["frame"]) for lab in labels), default=-1) + 1
    poses = _poses_by_frame(flight, n)
    acc: dict[int, list[np.ndarray]] = {}
    for lab in labels:
        pose = poses[int(lab["frame"])]
        if pose is None:
            continue
        for o in lab.get("intruders", []):
            c = np.asarray(o.get("center", ()), dtype=np.float64)
            if c.shape == (3,) and np.all(np.isfinite(c)):
                acc.setdefault(int(o["id"]), []).append(pose.R @ c + pose.t)
    return {k: np.mean(v, axis=0) for k, v in acc.items()}


def alert_position_errors(positions: dict[str, np.ndarray], truth_of: dict[str, int],
                          truth: dict[int, np.ndarray]) -> list[float]:
    """Horizontal error (m) of each alert ``key`` whose position and labelled object are known."""
    out = []
    for key, p in positions.items():
        tid = truth_of.get(key)
        if tid is None or tid not in truth or p is None:
            continue
        out.append(float(np.hypot(*(np.asarray(p, dtype=np.float64)[:2] - truth[tid][:2]))))
    return out


def error_summary(errors: list[float], scale: float = 1.0) -> dict[str, Any]:
    """``n``, mean, p95 and max of ``errors`` (m), and the same divided by ``scale`` (full size)."""
    if not errors:
        return {"n": 0, "mean_m": None, "p95_m": None, "max_m": None, "scale": scale}
    e = np.asarray(errors, dtype=np.float64)
    out: dict[str, Any] = {"n": int(len(e)), "mean_m": float(e.mean()), "p95_m": float(np.percentile(e, 95)),
                           "max_m": float(e.max()), "scale": scale}
    if scale != 1.0:
        out.update(mean_full_m=out["mean_m"] / scale, p95_full_m=out["p95_m"] / scale)
    return out
