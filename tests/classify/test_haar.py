"""Haar features and normalisation against an explicit formula and against OpenCV."""

from __future__ import annotations

import cv2
import numpy as np
import pytest

from gcs.classify.cascade import Cascade, Stage, Stump
from gcs.classify.haar import KINDS, HaarFeature, WindowSet, enumerate_features, feature_corners, feature_values


def test_feature_counts():
    # Viola-Jones' five upright types over 24x24: 162,336 features
    assert len(enumerate_features(24, 24, "BASIC")) == 162336
    core = enumerate_features(24, 24, "CORE")
    assert len(core) > 162336
    assert {KINDS[k] for k in np.unique(core.kinds)} == {"x2", "y2", "x3", "y3", "x4", "y4", "x2_y2", "point"}
    f = core[int(np.flatnonzero(core.kinds == KINDS.index("point"))[0])]
    assert f.kind == "point" and [r[4] for r in f.rects] == [-1.0, 9.0]
    with pytest.raises(ValueError):
        enumerate_features(2, 24)


def test_values_match_explicit_formula():
    rng = np.random.default_rng(1)
    W, H = 20, 12
    wins = rng.integers(0, 256, (50, H, W)).astype(np.uint8)
    feats = enumerate_features(W, H)
    sel = [feats[i] for i in rng.choice(len(feats), 200, replace=False)]
    idx, coef = feature_corners(sel, W)
    got = feature_values(WindowSet.from_windows(wins), idx, coef)
    inner = wins[:, 1 : H - 1, 1 : W - 1].astype(np.float64)
    A = inner[0].size
    nf = np.sqrt(A * (inner**2).sum(axis=(1, 2)) - inner.sum(axis=(1, 2)) ** 2)
    for f, feat in enumerate(sel):
        raw = sum(wt * wins[:, y : y + h, x : x + w].astype(np.float64).sum(axis=(1, 2)) for x, y, w, h, wt in feat.rects)
        np.testing.assert_allclose(got[f], raw / nf, rtol=1e-6, atol=1e-7)


def _window_with_std(std: float) -> np.ndarray:
    img = np.full((24, 24), 100.0)
    img[::2, :] += std
    img[1::2, :] -= std
    return np.round(img).astype(np.uint8)


def test_flat_windows_rejected_like_opencv(tmp_path):
    """OpenCV evaluates a window only when its inner std exceeds 10 grey levels."""
    feats = [HaarFeature(((0, 0, 24, 24, -1.0), (12, 0, 12, 24, 2.0)))]
    c = Cascade(24, 24, feats, [Stage([Stump(0, 0.0, 1.0, 1.0)], -1e9)])
    cc = cv2.CascadeClassifier(str(c.write_xml(tmp_path / "allpass.xml")))
    for std in (9.0, 10.0, 11.0, 30.0):
        win = _window_with_std(std)
        ws = WindowSet.from_windows(win[None])
        r = cc.detectMultiScale(win, scaleFactor=1.1, minNeighbors=0)
        assert bool(ws.valid[0]) == (len(r) == 1) == (std > 10.0), std
