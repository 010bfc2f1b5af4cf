"""Orientation canonicalisation (shared by training and run time)."""

from __future__ import annotations

import math

import cv2
import numpy as np

from gcs.classify.canonical import (
    CropSpec,
    axes_from_image,
    canonical_crop,
    detector_pad,
    inner_box,
    object_axes,
)


def _scene(angle_deg: float, L: float = 40, Wd: float = 16, seed: int = 0) -> tuple[np.ndarray, np.ndarray]:
    """A detector region: textured green ground, a red rectangle of L x Wd at angle, padded box."""
    rng = np.random.default_rng(seed)
    big = np.zeros((120, 120, 3), np.float32)
    big[:] = (60, 130, 70)
    big += rng.normal(0, 8, big.shape)
    box = cv2.boxPoints(((60, 60), (L, Wd), angle_deg))
    m = np.zeros((120, 120), np.uint8)
    cv2.fillPoly(m, [np.round(box).astype(np.int32)], 1)
    big[m.astype(bool)] = (40, 40, 200)
    big[m.astype(bool)] += rng.normal(0, 8, (int(m.sum()), 3))
    ys, xs = np.nonzero(m)
    u0, u1, v0, v1 = xs.min(), xs.max(), ys.min(), ys.max()
    pu, pv = detector_pad(u1 - u0 + 1), detector_pad(v1 - v0 + 1)
    sl = slice(v0 - pv, v1 + pv + 1), slice(u0 - pu, u1 + pu + 1)
    return np.clip(big, 0, 255).astype(np.uint8)[sl], m.astype(bool)[sl]


def _angle_err(a: float, b: float) -> float:
    return abs((math.degrees(a - b) + 90) % 180 - 90)


def test_axes_from_mask_and_from_image():
    for ang in (0, 17, 33, 45, 62, 90, 121, 158):
        roi, mask = _scene(ang)
        truth = math.radians(ang)
        am = object_axes(mask)
        ai = axes_from_image(roi)
        assert _angle_err(am.angle, truth) < 2.0, ang
        assert _angle_err(ai.angle, truth) < 6.0, ang
        assert abs(am.length - 40) < 3 and abs(am.width - 16) < 3
        assert abs(ai.length - 40) < 5 and abs(ai.width - 16) < 5


def test_inner_box_inverts_the_detector_padding():
    for bw, bh in ((6, 4), (17, 9), (40, 16), (97, 27)):
        shape = (bh + 2 * detector_pad(bh), bw + 2 * detector_pad(bw), 3)
        x, y, w, h = inner_box(shape)
        assert (w, h) == (bw, bh) and (x, y) == (detector_pad(bw), detector_pad(bh))


def test_canonical_crop_turns_the_object_horizontal():
    spec = CropSpec(36, 16)
    roi, mask = _scene(57)
    crop = canonical_crop(cv2.cvtColor(roi, cv2.COLOR_BGR2GRAY), object_axes(mask), spec)
    assert crop.shape == (16, 36)
    dark = crop < 90  # the red rectangle is darker than the green ground in grey
    rows, cols = dark.any(axis=1), dark.any(axis=0)
    assert cols.sum() >= 28 and rows.sum() <= 14  # long side horizontal, filling the window
    flipped = canonical_crop(cv2.cvtColor(roi, cv2.COLOR_BGR2GRAY), object_axes(mask), spec, flip=True)
    assert np.abs(flipped.astype(int) - crop[::-1, ::-1].astype(int)).mean() < 12
