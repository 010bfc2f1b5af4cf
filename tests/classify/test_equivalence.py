"""The trained cascade's XML means to OpenCV exactly what the trainer computed.

Fails when a rectangle weight, a sign, the variance normalisation, the threshold convention
(``value < threshold`` goes left), the stage threshold epsilon or the scan geometry is off.
"""

from __future__ import annotations

import cv2
import numpy as np

from gcs.classify.cascade import Cascade, Stage
from gcs.classify.haar import WindowSet
from gcs.classify.scan import emulate_detect

from .conftest import H, W, clutter_images, square_windows


def _windows(rng, n_pos=150, n_neg=150):
    neg_imgs = clutter_images(rng, 10)
    negs = []
    for img in neg_imgs:
        for _ in range(n_neg // len(neg_imgs)):
            x, y = int(rng.integers(0, img.shape[1] - W)), int(rng.integers(0, img.shape[0] - H))
            negs.append(img[y : y + H, x : x + W])
    return np.concatenate([square_windows(rng, n_pos), np.stack(negs)])


def _opencv_single_windows(cc: cv2.CascadeClassifier, wins: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Accepted flag and level weight (last stage sum) of each W x H image = one window."""
    acc = np.zeros(len(wins), bool)
    wt = np.full(len(wins), np.nan)
    for i, w in enumerate(wins):
        r, _, lw = cc.detectMultiScale3(w, scaleFactor=1.1, minNeighbors=0, outputRejectLevels=True)
        if len(r):
            acc[i], wt[i] = True, float(np.asarray(lw).ravel()[0])
    return acc, wt


def test_every_stage_sum_equals_opencv(square_cascade, tmp_path):
    path, _ = square_cascade
    c = Cascade.read_xml(path)
    assert len(c.stages) >= 2
    wins = _windows(np.random.default_rng(5))
    ws = WindowSet.from_windows(wins)
    sums = c.stage_sums(ws)
    for k, st in enumerate(c.stages):
        # stage k alone with its threshold at -inf: OpenCV reports its sum for every window
        one = Cascade(c.width, c.height, c.features, [Stage(st.stumps, -1e30)])
        cc = cv2.CascadeClassifier(str(one.write_xml(tmp_path / f"stage{k}.xml")))
        acc, wt = _opencv_single_windows(cc, wins)
        np.testing.assert_array_equal(acc, ws.valid)
        np.testing.assert_array_equal(wt[acc], sums[k][acc])  # bit-identical


def test_cascade_decisions_equal_opencv(square_cascade, tmp_path):
    path, _ = square_cascade
    c = Cascade.read_xml(path)
    wins = _windows(np.random.default_rng(6))
    ws = WindowSet.from_windows(wins)
    for k in range(1, len(c.stages) + 1):
        ck = c.truncated(k)
        cc = cv2.CascadeClassifier(str(ck.write_xml(tmp_path / f"trunc{k}.xml")))
        acc, wt = _opencv_single_windows(cc, wins)
        level, weight = ck.evaluate(ws)
        np.testing.assert_array_equal(acc, level == k)
        np.testing.assert_array_equal(wt[acc], weight[acc])
    # the full cascade separates the problem: most squares in, most clutter out
    level, _ = c.evaluate(ws)
    assert (level[:150] == len(c.stages)).mean() > 0.85  # a sanity check of the tiny cascade; equivalence is above
    assert (level[150:] == len(c.stages)).mean() < 0.3


def test_multiscale_scan_equals_opencv(square_cascade):
    path, _ = square_cascade
    c = Cascade.read_xml(path)
    cc = cv2.CascadeClassifier(str(path))
    rng = np.random.default_rng(7)
    total = 0
    for i in range(12):
        img = clutter_images(rng, 1, int(rng.integers(20, 60)), int(rng.integers(20, 80)))[0]
        sq = square_windows(rng, 1)[0]
        y, x = int(rng.integers(0, img.shape[0] - H + 1)), int(rng.integers(0, img.shape[1] - W + 1))
        img[y : y + H, x : x + W] = sq
        sf = (1.06, 1.1, 1.25)[i % 3]
        r, _, lw = cc.detectMultiScale3(img, scaleFactor=sf, minNeighbors=0, outputRejectLevels=True)
        er, ew = emulate_detect(c, img, sf)
        got = {tuple(int(v) for v in q): float(w) for q, w in zip(np.asarray(r).reshape(-1, 4), np.asarray(lw).ravel(), strict=True)}
        exp = {tuple(int(v) for v in q): float(w) for q, w in zip(er, ew, strict=True)}
        assert got == exp
        total += len(got)
    assert total > 20


def test_broken_evaluators_would_fail(square_cascade, tmp_path):
    """Negative control: a sign or normalisation error is caught by the comparison above."""
    path, _ = square_cascade
    c = Cascade.read_xml(path)
    wins = _windows(np.random.default_rng(8))
    ws = WindowSet.from_windows(wins)
    one = Cascade(c.width, c.height, c.features, [Stage(c.stages[0].stumps, -1e30)])
    cc = cv2.CascadeClassifier(str(one.write_xml(tmp_path / "s0.xml")))
    acc, wt = _opencv_single_windows(cc, wins)
    good = one.stage_sums(ws)[0]
    assert np.array_equal(wt[acc], good[acc])
    # normalising by the whole window instead of the inner one
    full = wins.reshape(len(wins), -1).astype(np.float64)
    nf_full = np.sqrt(full.shape[1] * (full**2).sum(1) - full.sum(1) ** 2)
    bad_ws = WindowSet(ws.width, ws.height, ws.integral_t, (1.0 / nf_full).astype(np.float32), ws.valid)
    assert not np.array_equal(wt[acc], one.stage_sums(bad_ws)[0][acc])
    # a flipped rectangle weight sign
    f0 = one.stages[0].stumps[0].feature
    feats = list(one.features)
    r = feats[f0].rects
    feats[f0] = type(feats[f0])(tuple((x, y, w, h, -wt_) for x, y, w, h, wt_ in r))
    flipped = Cascade(one.width, one.height, feats, one.stages)
    assert not np.array_equal(wt[acc], flipped.stage_sums(ws)[0][acc])
