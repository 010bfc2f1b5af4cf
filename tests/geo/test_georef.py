"""Alert position error: truth carried into the world by the recorded pose; horizontal error stats."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from gcs.geo.georef import alert_position_errors, error_summary, truth_world_positions
from onboard.geometry import Pose


def _flight(tmp: Path) -> tuple[Path, list[dict]]:
    """Three frames flying north 1 m per frame, camera looking down (x east... any rotation)."""
    R = np.array([[0.0, -1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0]])  # camera x -> world east
    obj_world = np.array([5.0, 2.0, 0.0])
    labels, depth, gt = [], [], []
    for i in range(3):
        t = 0.1 * i
        pose = Pose.from_matrix(R, np.array([float(i), 0.0, -10.0]))
        c = pose.R.T @ (obj_world - pose.t)
        labels.append({"frame": i, "intruders": [{"id": 4, "center": c.tolist()}]})
        depth.append(f"{t:.6f} depth/{i}.png")
        q = pose.q
        gt.append(f"{t:.6f} {i} 0 -10 {q[0]} {q[1]} {q[2]} {q[3]}")
    (tmp / "depth.txt").write_text("\n".join(depth) + "\n")
    (tmp / "groundtruth.txt").write_text("\n".join(gt) + "\n")
    return tmp, labels


def test_truth_in_world_and_horizontal_errors(tmp_path: Path) -> None:
    flight, labels = _flight(tmp_path)
    truth = truth_world_positions(flight, labels)
    np.testing.assert_allclose(truth[4], [5.0, 2.0, 0.0], atol=1e-9)
    errs = alert_position_errors({"a": np.array([5.0, 5.0, -3.0]), "b": np.array([6.0, 2.0, 9.0]),
                                  "c": np.array([0.0, 0.0, 0.0])}, {"a": 4, "b": 4}, truth)
    assert errs == pytest.approx([3.0, 1.0])  # height differences do not count; "c" has no object
    s = error_summary(errs, scale=0.02)
    assert s["n"] == 2 and s["mean_m"] == pytest.approx(2.0) and s["p95_m"] == pytest.approx(2.9)
    assert s["mean_full_m"] == pytest.approx(100.0)
    assert error_summary([])["n"] == 0
