"""Figure 7-16 (forward/cross-follow over time) is drawn with OpenCV and says when it cannot be."""

from __future__ import annotations

from pathlib import Path

import cv2
import numpy as np

from onboard.navigation.report import write_follow_plot


def test_follow_plot_draws_both_panels(tmp_path: Path) -> None:
    t = np.linspace(0.0, 20.0, 200)
    truth = np.column_stack([0.2 + 0.01 * np.sin(t), 0.1 + 0.005 * np.cos(t)])
    est = truth + 0.002
    est[40:60] = np.nan  # frames with no scored segment are gaps, not zeros
    png = tmp_path / "follow.png"
    assert write_follow_plot(png, t, est, truth, desired_cf=0.1, title="Figure 7-16")
    img = cv2.imread(str(png))
    assert img is not None and img.shape[1] == 990
    blue = (img[:, :, 0] > 150) & (img[:, :, 2] < 80)  # the estimate's dots, BGR
    grey = (np.abs(img.astype(int) - 150).max(axis=2) < 8)  # the truth line
    assert blue.sum() > 200 and grey.sum() > 500


def test_follow_plot_refuses_when_nothing_was_scored(tmp_path: Path) -> None:
    nan = np.full((5, 2), np.nan)
    assert not write_follow_plot(tmp_path / "f.png", np.arange(5.0), nan, nan, desired_cf=0.1)
    assert not (tmp_path / "f.png").exists()
