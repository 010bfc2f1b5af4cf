"""Stage 3, intruder detection: the frame's :class:`~gcs.detect.types.FrameInterference`.

In: the :class:`~gcs.stages.assemble.FrameContext` and the :class:`~gcs.stages.row.PipelineView`.
Runs the vehicle's :class:`~gcs.detect.detector.InterferenceDetector` (depth + RGB + pipe + pose),
records ``detect_ms`` on the vehicle (ms, the ground-side pipe detection included) and the
metrics ``gcs_detect_seconds``, ``gcs_frames_processed_total``, ``gcs_intruder_observations_total``,
or ``gcs_frames_skipped_total`` for a frame without depth or calibration, or whose detection
failed. Out: a :class:`DetectOutcome`.
"""

from __future__ import annotations

import logging
import time
from dataclasses import dataclass

import cv2

from gcs.detect.types import FrameInterference
from gcs.stages.assemble import FrameContext
from gcs.stages.row import PipelineView
from gcs.stages.state import StationMetrics

__all__ = ["DetectOutcome", "IntruderDetection"]

log = logging.getLogger(__name__)


@dataclass
class DetectOutcome:
    """``result``: the frame's interference (None when skipped or failed); ``failed``: the detector
    refused the frame (logged; the frame publishes no ``frame`` event)."""

    result: FrameInterference | None = None
    failed: bool = False


class IntruderDetection:
    """Stage 3 (module doc)."""

    def __init__(self, metrics: StationMetrics) -> None:
        self.metrics = metrics

    def detect(self, ctx: FrameContext, view: PipelineView) -> DetectOutcome:
        """Detect the frame's intruders in the right-of-way."""
        st, frame = ctx.vehicle, ctx.frame
        if not view.ready or view.depth is None:
            self.metrics.skipped.inc(vehicle=st.vehicle_id)
            return DetectOutcome()
        assert st.detector is not None and st.tracker is not None
        t0 = time.perf_counter()
        try:
            result = st.detector.detect(view.depth, getattr(frame, "rgb", None), view.detection,
                                        pose=ctx.pose, t=ctx.t_sensor, frame=int(frame.frame))
        except (ValueError, cv2.error) as exc:
            log.error("vehicle %s frame %s: detection failed (%s)", st.vehicle_id, frame.frame, exc)
            self.metrics.skipped.inc(vehicle=st.vehicle_id)
            return DetectOutcome(failed=True)
        st.detect_ms = (view.pipeline_s + time.perf_counter() - t0) * 1e3
        self.metrics.detect.observe(st.detect_ms / 1e3)
        self.metrics.processed.inc(vehicle=st.vehicle_id)
        self.metrics.intruders.inc(len(result.intruders), vehicle=st.vehicle_id)
        return DetectOutcome(result)
