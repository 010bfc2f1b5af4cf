"""Pipeline endpoint identification (thesis chapter 4).

- :class:`PipelineDetector` -- the depth method (4.3), the one entry point of the agent;
- :class:`RgbPipelineDetector` -- the visible-light method (4.2), needs the route and the pose;
- :func:`evaluate` -- Tables 7-2 / 7-3 against ``labels.jsonl``.

Submodules: ``plane`` (RANSAC ground), ``height`` (height map, local ground), ``edges``
(metric Canny + Algorithm 2), ``lines`` (Hough / LSD / FLD / EDLines), ``verify`` (pairs, axis
fit, extension, bends), ``detector``, ``rgb_method``, ``evaluate``, ``cli``.
"""

from onboard.perception.detector import DetectorParams, PipelineDetector
from onboard.perception.evaluate import Evaluation, evaluate
from onboard.perception.rgb_method import RgbPipelineDetector, load_route
from onboard.perception.types import PipelineDetection, PipeSegment

__all__ = [
    "DetectorParams",
    "Evaluation",
    "PipeSegment",
    "PipelineDetection",
    "PipelineDetector",
    "RgbPipelineDetector",
    "evaluate",
    "load_route",
]
