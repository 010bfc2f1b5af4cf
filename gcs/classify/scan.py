"""Which windows ``cv2.CascadeClassifier.detectMultiScale`` evaluates, emulated in numpy.

``detectMultiScaleNoGrouping`` (OpenCV 3.x-5.x, CPU path): scales ``1, f, f^2, ...`` (the
factor accumulated in double, stored as float) while the scaled window fits both the image
and ``maxSize`` (those below ``minSize`` are skipped); each level is the image resized to
``cvRound(size / (float)scale)`` -- bilinearly, bit-exactly as ``INTER_LINEAR_EXACT`` (found
empirically on OpenCV 5.1: plain ``INTER_LINEAR`` differs in a few pixels); windows on a grid
of step 2 (step 1 from scale 2 up) with ``x <= level_width - W`` and the rows of OpenCV's
parallel stripes (:func:`scan_levels`); when a window is rejected by stage 0 the next one in
the row is skipped. A detection is reported as ``(cvRound(x * s), cvRound(y * s),
cvRound(W * s), cvRound(H * s))`` clipped to the image.

:func:`emulate_detect` reproduces the raw (ungrouped) detections with the Python evaluator;
the tests compare it with OpenCV window for window.
"""

from __future__ import annotations

import cv2
import numpy as np

from gcs.classify.cascade import Cascade
from gcs.classify.haar import WindowSet

__all__ = ["opencv_scales", "opencv_level_size", "scan_levels", "emulate_detect"]


def opencv_scales(width: int, height: int, win_w: int, win_h: int, scale_factor: float,
                  min_size: tuple[int, int] = (0, 0), max_size: tuple[int, int] | None = None) -> list[float]:
    """The pyramid scales ``detectMultiScale`` scans for an image of ``width x height``."""
    if scale_factor <= 1.0:
        raise ValueError("scale_factor must be > 1")
    mw, mh = max_size if max_size and max_size[0] and max_size[1] else (width, height)
    out, f = [], 1.0
    while True:
        ww, wh = int(np.rint(win_w * f)), int(np.rint(win_h * f))
        if ww > mw or wh > mh or ww > width or wh > height:
            break
        if ww >= min_size[0] and wh >= min_size[1]:
            out.append(float(np.float32(f)))
        f *= scale_factor
    return out


def opencv_level_size(width: int, height: int, scale: float) -> tuple[int, int]:
    """Size of the pyramid level OpenCV scans at ``scale`` (``cvRound(width / (float)scale)``)."""
    s = np.float32(scale)
    return int(np.rint(np.float32(width) / s)), int(np.rint(np.float32(height) / s))


def scan_levels(width: int, height: int, win_w: int, win_h: int, scales: list[float]
                ) -> list[tuple[float, tuple[int, int], np.ndarray, np.ndarray]]:
    """``(scale, level (w, h), xs, ys)`` of every level OpenCV scans, with its window grid.

    The rows are cut as OpenCV's parallel stripes cut them: ``nstripes = ceil(wsw0 / 32)``
    from the first level's working width ``wsw0``, ``stripe = max((wsh // step + nstripes - 1)
    // nstripes, 1) * step`` and only ``y < nstripes * stripe`` are scanned -- the integer
    division drops the last row(s) of some levels.
    """
    out = []
    nstripes = None
    for f in scales:
        lw, lh = opencv_level_size(width, height, f)
        wsw, wsh = max(lw + 1 - win_w, 0), max(lh + 1 - win_h, 0)
        if nstripes is None:
            nstripes = max(1, int(np.ceil(wsw / 32.0)))
        step = 1 if np.float32(f) >= 2 else 2
        stripe = max((wsh // step + nstripes - 1) // nstripes, 1) * step
        xs = np.arange(0, wsw, step)
        ys = np.arange(0, min(wsh, nstripes * stripe), step)
        out.append((f, (lw, lh), xs, ys))
    return out


def emulate_detect(cascade: Cascade, gray: np.ndarray, scale_factor: float = 1.1,
                   min_size: tuple[int, int] = (0, 0), max_size: tuple[int, int] | None = None
                   ) -> tuple[np.ndarray, np.ndarray]:
    """Raw detections ``(N, 4)`` of ``detectMultiScale(..., minNeighbors=0)`` and the last
    stage's sum of each (``levelWeights`` of ``detectMultiScale3(outputRejectLevels=True)``)."""
    W, H = cascade.width, cascade.height
    h, w = gray.shape
    rects, weights = [], []
    n = len(cascade.stages)
    scales = opencv_scales(w, h, W, H, scale_factor, min_size, max_size)
    for f, sz, xs, ys in scan_levels(w, h, W, H, scales):
        if len(xs) == 0 or len(ys) == 0:
            continue
        lvl = gray if sz == (w, h) else cv2.resize(gray, sz, interpolation=cv2.INTER_LINEAR_EXACT)
        yy, xx = np.meshgrid(ys, xs, indexing="ij")
        wins = np.stack([lvl[y : y + H, x : x + W] for y, x in zip(yy.ravel(), xx.ravel(), strict=True)])
        level, weight = cascade.evaluate(WindowSet.from_windows(wins))
        level = level.reshape(yy.shape)
        weight = weight.reshape(yy.shape)
        # the row loop skips the window after a stage-0 rejection
        evaluated = np.ones(yy.shape, bool)
        for r in range(yy.shape[0]):
            c = 0
            while c < yy.shape[1]:
                if level[r, c] == 0:
                    if c + 1 < yy.shape[1]:
                        evaluated[r, c + 1] = False
                    c += 2
                else:
                    c += 1
        acc = evaluated & (level == n)
        f32 = np.float32(f)
        ww, wh = int(np.rint(np.float32(W) * f32)), int(np.rint(np.float32(H) * f32))
        for y, x, wt in zip(yy[acc], xx[acc], weight[acc], strict=True):
            rx, ry = int(np.rint(np.float32(x) * f32)), int(np.rint(np.float32(y) * f32))
            # clipObjects: the rectangle is cut to the image
            cw, ch = min(rx + ww, w) - rx, min(ry + wh, h) - ry
            if cw > 0 and ch > 0:
                rects.append((rx, ry, cw, ch))
                weights.append(float(wt))
    return np.asarray(rects, np.int64).reshape(-1, 4), np.asarray(weights, np.float64)
