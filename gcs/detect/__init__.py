"""Third-party interference detection per frame (thesis chapter 5): foreground above the local
ground, pipe removal, right-of-way by point-to-segment distance, objects, RGB alignment,
classification and localisation. Entry point: :class:`InterferenceDetector`."""

from gcs.detect.detector import Home, InterferenceDetector
from gcs.detect.types import CLASSES, FrameInterference, Intruder

__all__ = ["CLASSES", "FrameInterference", "Home", "InterferenceDetector", "Intruder"]
