"""Recorded flights on disk: the TUM RGB-D layout plus ``camera.json`` and ``labels.jsonl``.

The layout is specified in ``docs/rgbd-dataset.md`` (copied from the shared spec). Depth
frames are processed in ``depth.txt`` order; each is paired with the RGB frame of nearest
timestamp when it lies within 0.02 s (TUM ``associate.py``).
"""

from __future__ import annotations

import bisect
import json
import logging
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import cv2
import numpy as np

from onboard.camera import CalibrationError, CameraModel, load_camera
from onboard.geometry import Pose
from onboard.mission import Mission
from onboard.sources.base import Frame, SourceError

__all__ = ["FlightReader", "FlightWriter", "read_labels", "read_list"]

log = logging.getLogger(__name__)

MAX_ASSOCIATION_DT = 0.02


def read_list(path: Path) -> list[tuple[float, str]]:
    """Parse a TUM ``rgb.txt``/``depth.txt``: ``timestamp filename`` per line, ``#`` comments."""
    out: list[tuple[float, str]] = []
    try:
        text = path.read_text()
    except FileNotFoundError as exc:
        raise SourceError(f"{path}: file list not found") from exc
    except (OSError, UnicodeDecodeError) as exc:
        raise SourceError(f"{path}: cannot read file list ({exc})") from exc
    for lineno, line in enumerate(text.splitlines(), 1):
        line = line.strip()
        if not line or line.startswith("#"):
            continue
        parts = line.split()
        try:
            out.append((float(parts[0]), parts[1]))
        except (IndexError, ValueError) as exc:
            raise SourceError(f"{path}:{lineno}: expected 'timestamp filename', got {line!r}") from exc
    return out


def read_groundtruth(path: Path) -> list[tuple[float, Pose]]:
    """TUM ``groundtruth.txt``: ``timestamp tx ty tz qx qy qz qw`` per line, sorted by time."""
    out: list[tuple[float, Pose]] = []
    try:
        text = path.read_text()
    except (OSError, UnicodeDecodeError) as exc:
        raise SourceError(f"{path}: cannot read ground truth ({exc})") from exc
    for lineno, line in enumerate(text.splitlines(), 1):
        line = line.strip()
        if not line or line.startswith("#"):
            continue
        try:
            v = [float(x) for x in line.split()[:8]]
            out.append((v[0], Pose(t=v[1:4], q=v[4:8])))
        except (ValueError, IndexError) as exc:
            raise SourceError(f"{path}:{lineno}: expected 'timestamp tx ty tz qx qy qz qw'") from exc
    out.sort(key=lambda x: x[0])
    return out


def read_labels(flight_dir: str | Path) -> list[dict[str, Any]]:
    """All objects of ``labels.jsonl`` in order (empty list when the file is absent)."""
    path = Path(flight_dir) / "labels.jsonl"
    if not path.is_file():
        return []
    labels = []
    for lineno, line in enumerate(path.read_text().splitlines(), 1):
        if line.strip():
            try:
                labels.append(json.loads(line))
            except json.JSONDecodeError as exc:
                raise SourceError(f"{path}:{lineno}: invalid JSON ({exc.msg})") from exc
    return labels


def image_header_size(data: np.ndarray | bytes) -> tuple[int, int] | None:
    """``(width, height)`` from a PNG IHDR or a JPEG SOF header without decoding, else None.

    Lets the reader refuse an image whose header claims an absurd size before the decoder
    allocates memory for it (a 30000 x 30000 16-bit PNG would need 1.8 GB).
    """
    b = bytes(data[:65536])
    if b[:8] == b"\x89PNG\r\n\x1a\n" and len(b) >= 24 and b[12:16] == b"IHDR":
        return int.from_bytes(b[16:20], "big"), int.from_bytes(b[20:24], "big")
    if b[:2] == b"\xff\xd8":
        i = 2
        while i + 9 < len(b):
            if b[i] != 0xFF:
                return None
            marker = b[i + 1]
            if marker in (0xD8, 0x01) or 0xD0 <= marker <= 0xD7:
                i += 2
                continue
            seg = int.from_bytes(b[i + 2:i + 4], "big")
            if 0xC0 <= marker <= 0xCF and marker not in (0xC4, 0xC8, 0xCC):
                return int.from_bytes(b[i + 7:i + 9], "big"), int.from_bytes(b[i + 5:i + 7], "big")
            i += 2 + seg
    return None


def _nearest(stamps: list[float], t: float, max_dt: float) -> int | None:
    i = bisect.bisect_left(stamps, t)
    best = None
    for j in (i - 1, i):
        if (0 <= j < len(stamps) and abs(stamps[j] - t) <= max_dt
                and (best is None or abs(stamps[j] - t) < abs(stamps[best] - t))):
            best = j
    return best


class FlightReader:
    """Frame source over a recorded flight directory (``dataset:DIR``).

    Corrupt or wrong-sized images raise :class:`SourceError` naming the file when
    ``skip_bad=False``; with ``skip_bad=True`` (the agent's default) the frame is logged and
    skipped so that one bad PNG never stops a flight.
    """

    def __init__(self, flight_dir: str | Path, skip_bad: bool = False, with_truth: bool = False):
        self.dir = Path(flight_dir)
        if not self.dir.is_dir():
            raise SourceError(f"{self.dir}: recorded flight directory not found")
        try:
            self.camera: CameraModel = load_camera(self.dir / "camera.json")
        except CalibrationError as exc:
            raise SourceError(str(exc)) from exc
        self.skip_bad = skip_bad
        self.depth_list = read_list(self.dir / "depth.txt")
        rgb_path = self.dir / "rgb.txt"
        self.rgb_list = read_list(rgb_path) if rgb_path.is_file() else []
        self._rgb_stamps = [t for t, _ in self.rgb_list]
        gt = self.dir / "groundtruth.txt"
        self.groundtruth = read_groundtruth(gt) if gt.is_file() else []
        self._gt_stamps = [t for t, _ in self.groundtruth]
        self.labels = read_labels(self.dir) if with_truth else []
        self.bad_frames = 0

    def __len__(self) -> int:
        return len(self.depth_list)

    def close(self) -> None:
        pass

    def _load(self, rel: str, flags: int, kind: str, expect: tuple[int, int] | None = None) -> np.ndarray:
        path = self.dir / rel
        if not path.is_file():
            raise SourceError(f"{path}: {kind} image not found")
        data = np.fromfile(path, dtype=np.uint8)
        size = image_header_size(data) if expect is not None else None
        if size is not None and expect is not None and size != expect:
            raise SourceError(f"{path}: {kind} image is {size[0]}x{size[1]}, camera.json says {expect[0]}x{expect[1]}")
        img = cv2.imdecode(data, flags) if data.size else None
        if img is None:
            raise SourceError(f"{path}: corrupt or unreadable {kind} image")
        return img

    def read_frame(self, index: int) -> Frame:
        """Load frame ``index`` (0-based line of depth.txt); raises :class:`SourceError`."""
        t, rel = self.depth_list[index]
        d = self.camera.depth
        depth = self._load(rel, cv2.IMREAD_UNCHANGED, "depth", (d.width, d.height))
        path = self.dir / rel
        if depth.dtype != np.uint16 or depth.ndim != 2:
            raise SourceError(f"{path}: depth must be 16-bit single-channel, got {depth.dtype} x{depth.shape[2:] or 1}")
        if depth.shape != (d.height, d.width):
            raise SourceError(
                f"{path}: depth image is {depth.shape[1]}x{depth.shape[0]}, camera.json says {d.width}x{d.height}"
            )
        rgb = None
        j = _nearest(self._rgb_stamps, t, MAX_ASSOCIATION_DT)
        if j is not None:
            rgb_rel = self.rgb_list[j][1]
            r = self.camera.rgb
            rgb = self._load(rgb_rel, cv2.IMREAD_COLOR, "rgb", (r.width, r.height))
            if rgb.shape[:2] != (r.height, r.width):
                raise SourceError(
                    f"{self.dir / rgb_rel}: rgb image is {rgb.shape[1]}x{rgb.shape[0]}, "
                    f"camera.json says {r.width}x{r.height}"
                )
        pose = None
        if self.groundtruth:
            k = _nearest(self._gt_stamps, t, MAX_ASSOCIATION_DT)
            if k is not None:
                pose = self.groundtruth[k][1]
        truth = self.labels[index] if index < len(self.labels) else None
        return Frame(index=index, timestamp=t, depth=depth, rgb=rgb, pose=pose, truth=truth)

    def __iter__(self) -> Iterator[Frame]:
        for i in range(len(self.depth_list)):
            try:
                yield self.read_frame(i)
            except SourceError as exc:
                if not self.skip_bad:
                    raise
                self.bad_frames += 1
                log.error("skipping frame %d: %s", i, exc)


class FlightWriter:
    """Writes a recorded flight in the spec layout; use as a context manager."""

    def __init__(
        self,
        flight_dir: str | Path,
        camera: CameraModel,
        mission: Mission | None = None,
        rgb_ext: str = ".png",
    ):
        self.dir = Path(flight_dir)
        (self.dir / "rgb").mkdir(parents=True, exist_ok=True)
        (self.dir / "depth").mkdir(parents=True, exist_ok=True)
        self.camera = camera
        camera.save(self.dir / "camera.json")
        if mission is not None:
            (self.dir / "mission.json").write_text(mission.model_dump_json(indent=2) + "\n")
        self.rgb_ext = rgb_ext
        self._depth = open(self.dir / "depth.txt", "w")  # noqa: SIM115 - closed in close()
        self._rgb = open(self.dir / "rgb.txt", "w")  # noqa: SIM115
        self._gt = None
        self._labels = None
        for f, name in ((self._depth, "depth"), (self._rgb, "rgb")):
            f.write(f"# {name} maps\n# timestamp filename\n")
        self.count = 0

    def write(self, frame: Frame, labels: dict[str, Any] | None = None) -> None:
        """Append one frame (and its ground-truth label object, when given)."""
        stamp = f"{frame.timestamp:.6f}"
        d_rel = f"depth/{stamp}.png"
        if frame.depth.dtype != np.uint16:
            raise ValueError("depth must be uint16 raw units")
        if not cv2.imwrite(str(self.dir / d_rel), frame.depth):
            raise OSError(f"{self.dir / d_rel}: cannot write depth image")
        self._depth.write(f"{stamp} {d_rel}\n")
        if frame.rgb is not None:
            r_rel = f"rgb/{stamp}{self.rgb_ext}"
            if not cv2.imwrite(str(self.dir / r_rel), frame.rgb):
                raise OSError(f"{self.dir / r_rel}: cannot write rgb image")
            self._rgb.write(f"{stamp} {r_rel}\n")
        if frame.pose is not None:
            if self._gt is None:
                self._gt = open(self.dir / "groundtruth.txt", "w")  # noqa: SIM115
                self._gt.write("# ground truth trajectory of the depth camera\n# timestamp tx ty tz qx qy qz qw\n")
            self._gt.write(stamp + " " + " ".join(f"{v:.6f}" for v in frame.pose.to_list()) + "\n")
        labels = labels if labels is not None else frame.truth
        if labels is not None:
            if self._labels is None:
                self._labels = open(self.dir / "labels.jsonl", "w")  # noqa: SIM115
            self._labels.write(json.dumps({"frame": self.count, **{k: v for k, v in labels.items() if k != "frame"}}) + "\n")
        self.count += 1

    def close(self) -> None:
        for f in (self._depth, self._rgb, self._gt, self._labels):
            if f is not None:
                f.close()

    def __enter__(self) -> FlightWriter:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()
