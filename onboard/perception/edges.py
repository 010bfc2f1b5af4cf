"""Object boundaries on the metric height map (thesis 4.3.2.3 and Algorithm 2, corrected).

The thesis runs Canny on the depth image; an 8-bit rescale of a 0.5-4 m depth range has 14 mm
steps and can lose the ~5 cm pipe step at the far end of the range next to noise. Here Canny
runs on the Sobel derivatives of the height-above-ground map in metres: the derivatives are
converted to int16 with a fixed metric unit, and the hysteresis thresholds are height steps
in metres derived from the measured depth noise and the pipe diameter (``cv2.Canny(dx, dy,
...)`` accepts precomputed derivatives), so nothing depends on the image's dynamic range.

Boundary height filtration (Algorithm 2): its listing appends the kept points to the inlier
list twice and never fills the outlier list; what its text asks for is done here -- a boundary
point is kept when its height above the ground lies in ``[low, high]`` (a small margin above
the ground noise, ``pipe_max_height`` plus a margin). Canny's non-maximum suppression may
place a step edge on the ground side of the step, which that filter would then drop; the
kept boundary is therefore the inner rim of the in-band region next to a Canny edge, i.e. the
object-side pixel of every strong step.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import cv2
import numpy as np

__all__ = ["EdgeMaps", "height_edges"]

_CROSS = cv2.getStructuringElement(cv2.MORPH_CROSS, (3, 3))
_SQUARE = np.ones((3, 3), np.uint8)


@dataclass
class EdgeMaps:
    """``edges``: kept boundary pixels (uint8 0/255); ``band``: in-band foreground (uint8 0/255);
    ``canny``: raw Canny output on the height map (uint8 0/255); ``height8``: the height map in
    its metric 8-bit unit (for the grey-level line detectors); ``steps``: the Canny edges on or
    next to the in-band region (the second pass's boundaries: a blurred step's edge lies inside
    the band, more than a pixel from its rim, where ``edges`` loses it)."""

    edges: np.ndarray
    band: np.ndarray
    canny: np.ndarray
    height8: np.ndarray | None = None
    steps: np.ndarray | None = None


def height_edges(
    h: np.ndarray,
    valid8: np.ndarray,
    band: tuple[float, float],
    step_low: float,
    step_high: float,
    clip: tuple[float, float],
    scratch: dict[str, np.ndarray] | None = None,
) -> EdgeMaps:
    """Boundaries of the in-band objects of the height map ``h`` (metres; invalid pixels are 0).

    ``valid8`` (uint8 0/255) marks valid depth. ``band`` = ``(low, high)`` height limits of
    Algorithm 2, metres. ``step_low`` / ``step_high`` are Canny's hysteresis thresholds as
    height steps, metres. The map is encoded in a fixed metric unit, ``(clip[1] - clip[0]) /
    255`` metres per level (0.7 mm at rig scale, finer than the sensor's own depth quantisation),
    saturating outside ``clip`` (a building is just "tall"); Canny's Sobel of a sharp step of
    ``s`` metres is then ``4 s / unit``, which is how the metric thresholds are converted. This is
    a metric quantisation of the height above ground, not a rescale of the image's depth range.
    """
    lo_clip, hi_clip = clip
    unit = (hi_clip - lo_clip) / 255.0

    def buf(name: str, dtype: type = np.uint8) -> np.ndarray | None:  # reused frame buffers (see height_map_masked)
        if scratch is None:
            return None
        b = scratch.get(name)
        if b is None or b.shape != h.shape or b.dtype != dtype:
            b = scratch[name] = np.empty(h.shape, dtype)
        return b

    h8 = cv2.addWeighted(h, 1.0 / unit, h, 0.0, -lo_clip / unit, dst=buf("h8"), dtype=cv2.CV_8U)  # saturating
    # Canny's own 3x3 Sobel (replicated border), computed outside it: the same edges, and on one
    # core cv2.Canny(dx, dy) plus two Sobel passes take 60 % of cv2.Canny(image)
    dx = cv2.Sobel(h8, cv2.CV_16S, 1, 0, dst=buf("dx", np.int16), borderType=cv2.BORDER_REPLICATE)
    dy = cv2.Sobel(h8, cv2.CV_16S, 0, 1, dst=buf("dy", np.int16), borderType=cv2.BORDER_REPLICATE)
    canny = cv2.Canny(dx, dy, 4.0 * step_low / unit, 4.0 * step_high / unit, edges=buf("canny"), L2gradient=True)
    lo8 = min(max(math.ceil((band[0] - lo_clip) / unit), 0), 255)
    hi8 = min(max(math.floor((band[1] - lo_clip) / unit), 0), 255)
    inband = cv2.inRange(h8, lo8, hi8, dst=buf("band"))
    cv2.bitwise_and(inband, valid8, dst=inband)
    rim = cv2.erode(inband, _CROSS, dst=buf("rim"))
    cv2.subtract(inband, rim, dst=rim)
    near = cv2.dilate(canny, _SQUARE, dst=buf("near"))
    edges = cv2.bitwise_and(rim, near, dst=buf("edges"))
    # Canny edges on or next to the in-band region: a sharp step's edge may sit on the ground
    # side, a blurred one's (mixed readings) inside the band, more than a pixel from its rim
    grown = cv2.dilate(inband, _SQUARE, dst=buf("grown"))
    steps = cv2.bitwise_and(canny, grown, dst=buf("steps"))
    return EdgeMaps(edges=edges, band=inband, canny=canny, height8=h8, steps=steps)
