"""The one interface every frame source implements: an iterator of :class:`Frame`."""

from __future__ import annotations

from collections.abc import Iterator
from dataclasses import dataclass, field
from typing import Any, Protocol, runtime_checkable

import numpy as np

from onboard.camera import CameraModel
from onboard.geometry import Pose

__all__ = ["Frame", "FrameSource", "SourceError"]


class SourceError(RuntimeError):
    """A frame source cannot deliver: missing device/extra, corrupt file, wrong size.

    The message is one line that names the file or device and the problem.
    """


@dataclass
class Frame:
    """One RGB-D frame.

    ``depth`` is the raw ``(H, W)`` uint16 image (``camera.depth.depth_scale`` units per metre,
    0 = no reading); ``rgb`` is ``(H, W, 3)`` uint8 BGR or None; ``pose`` is the depth camera's
    pose in the world frame when known (ground truth for recorded flights, the autopilot's
    estimate live). ``truth`` carries a simulator's ground-truth label object (spec
    ``labels.jsonl``) for recorders and evaluators; detectors never read it.
    """

    index: int
    timestamp: float
    depth: np.ndarray
    rgb: np.ndarray | None = None
    pose: Pose | None = None
    truth: dict[str, Any] | None = None
    meta: dict[str, Any] = field(default_factory=dict)


@runtime_checkable
class FrameSource(Protocol):
    """Iterable of frames from one sensor, with its calibration."""

    camera: CameraModel

    def __iter__(self) -> Iterator[Frame]: ...

    def close(self) -> None: ...
