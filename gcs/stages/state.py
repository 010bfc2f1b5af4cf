"""What the stages share: the received frame's shape, one vehicle's state, the station's metrics."""

from __future__ import annotations

import collections
import threading
from dataclasses import dataclass, field
from typing import Any, Protocol

import numpy as np

from gcs.alerts.tracker import AlertTracker
from gcs.detect.detector import Home, InterferenceDetector
from gcs.detect.types import FrameInterference
from gcs.metrics import Counter, Gauge, Histogram, Registry
from onboard.camera import CameraModel
from onboard.geometry import Pose
from onboard.mission import Mission
from onboard.perception.types import PipelineDetection

__all__ = ["DETECT_BUCKETS", "LATENCY_BUCKETS", "FrameLike", "StationMetrics", "VehicleState", "jsonable",
           "num", "safe_name"]

LATENCY_BUCKETS = (0.005, 0.01, 0.02, 0.03, 0.05, 0.075, 0.1, 0.15, 0.25, 0.5, 1.0, 2.5)
DETECT_BUCKETS = (0.002, 0.005, 0.0075, 0.01, 0.015, 0.02, 0.03, 0.05, 0.1, 0.25)
LINK_STATS = ("fps", "loss_pct", "latency_ms_p50", "latency_ms_p95", "kbps")


class FrameLike(Protocol):
    """What the station reads from a received frame (``gcs.ingest.types.ReceivedFrame``)."""

    vehicle_id: str
    frame: int
    t_sensor: float
    t_sent: float
    t_received: float
    metadata: dict[str, Any]
    detection: PipelineDetection | None
    depth: np.ndarray | None
    rgb: np.ndarray | None
    camera: CameraModel | None
    mission: Mission | None
    complete: bool


@dataclass
class VehicleState:
    """Everything the station knows about one vehicle (and its current flight)."""

    vehicle_id: str
    flight_key: str
    flight_id: int | None = None
    flight_started: float = 0.0
    frames: int = 0
    camera: CameraModel | None = None
    mission: Mission | None = None
    home: Home | None = None
    detector: InterferenceDetector | None = None
    tracker: AlertTracker | None = None
    telemetry: dict[str, Any] = field(default_factory=dict)
    navigator: dict[str, Any] = field(default_factory=dict)
    link: dict[str, Any] = field(default_factory=dict)
    last_frame: Any = None
    last_result: FrameInterference | None = None
    last_seen_wall: float = 0.0
    last_t_sensor: float = 0.0
    online: bool = True
    track: collections.deque = field(default_factory=lambda: collections.deque(maxlen=20000))
    latency_ms: float | None = None
    detect_ms: float | None = None
    fps: float = 0.0
    _fps_times: collections.deque = field(default_factory=lambda: collections.deque(maxlen=64))
    _last_flight_op: float = -1e9
    _last_vehicle_op: float = -1e9
    _last_link_op: float = -1e9
    _last_frame_event: float = -1e9
    _last_telemetry_event: float = -1e9
    _last_track_t: float = -1e9
    _last_patrol_t: float = -1e9  # sensor time of the last stored track point (patrol record, issue #16)
    _jpeg_cache: tuple[int, bytes] | None = None
    pipeline_detector: Any = None  # ground-side fallback when the aircraft sends no detection
    restored: list = field(default_factory=list)  # alerts of a resumed flight, loaded into the tracker
    lock: threading.Lock = field(default_factory=threading.Lock)
    track_lock: threading.Lock = field(default_factory=threading.Lock)  # worker vs. ticker on the tracker


@dataclass
class StationMetrics:
    """The station's own counters and histograms (names unchanged since they were in station.py)."""

    received: Counter
    processed: Counter
    dropped: Counter
    skipped: Counter
    detect: Histogram
    commit: Histogram
    alerts: Counter
    intruders: Counter
    link: dict[str, Gauge]

    @classmethod
    def register(cls, m: Registry) -> StationMetrics:
        """Register the metrics in ``m`` (once per registry)."""
        return cls(
            received=m.counter("gcs_frames_received_total", "frames delivered by the receiver"),
            processed=m.counter("gcs_frames_processed_total", "frames run through detection"),
            dropped=m.counter("gcs_frames_dropped_total", "frames dropped because detection fell behind"),
            skipped=m.counter("gcs_frames_skipped_total", "frames without depth or calibration"),
            detect=m.histogram("gcs_detect_seconds", "interference detection time per frame, s", DETECT_BUCKETS),
            commit=m.histogram("gcs_alert_commit_seconds",
                               "frame's last datagram received -> new alert committed, s", LATENCY_BUCKETS),
            alerts=m.counter("gcs_alerts_created_total", "alerts created, by class"),
            intruders=m.counter("gcs_intruder_observations_total", "in-right-of-way objects seen in frames"),
            link={k: m.gauge(f"gcs_link_{k}", f"link statistic {k} per vehicle (gcs.ingest)") for k in LINK_STATS},
        )


def safe_name(s: str) -> str:
    """``s`` as one path component: alphanumerics and ``-_.`` kept, the rest ``_``, <= 64 characters."""
    return "".join(c if c.isalnum() or c in "-_." else "_" for c in str(s))[:64] or "_"


def num(v: Any) -> float | None:
    """A finite number as float, else None."""
    return float(v) if isinstance(v, int | float) and np.isfinite(v) else None


def jsonable(obj: Any) -> Any:
    """Best-effort conversion of telemetry values (numpy, Pose, dataclasses) to JSON types."""
    if obj is None or isinstance(obj, str | bool | int):
        return obj
    if isinstance(obj, float):
        return obj if np.isfinite(obj) else None
    if isinstance(obj, dict):
        return {str(k): jsonable(v) for k, v in obj.items()}
    if isinstance(obj, list | tuple):
        return [jsonable(v) for v in obj]
    if isinstance(obj, np.ndarray):
        return jsonable(obj.tolist())
    if isinstance(obj, np.generic):
        return jsonable(obj.item())
    if isinstance(obj, Pose):
        return {"t": obj.t.tolist(), "q": obj.q.tolist()}
    if hasattr(obj, "model_dump"):
        return jsonable(obj.model_dump())
    return str(obj)
