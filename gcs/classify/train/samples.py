"""Training samples: positive windows and negative (background) images, and negative mining.

Inputs (the command line's ``--pos``/``--neg``):

- positives: a directory of images (each one a sample, resized to the window with
  ``INTER_AREA``), an OpenCV ``info`` list (``path n x y w h [x y w h ...]`` per line, paths
  relative to the list; a bare ``path`` line means the whole image), or a ``.npy`` array of
  ``(N, H, W)`` uint8 windows;
- negatives: a directory of images or a list file (one path per line) of images that contain
  no object of the class; background windows are cut from them at several scales.

Negative mining for stage ``k > 0`` (:class:`NegativeMiner`) keeps the background windows the
first ``k`` stages accept. Small negative images (e.g. the run-time search images of
non-class regions) are expanded once into every window ``detectMultiScale`` would scan on
them (exact emulation, :mod:`gcs.classify.scan`) and pruned one new stage at a time with the
Python evaluator. Large images (whole frames) are scanned through ``cv2.CascadeClassifier``
itself, one pyramid level at a time at scale 1, and every window it returns is re-checked
with the Python evaluator; a disagreement is logged as an error.
"""

from __future__ import annotations

import logging
import math
import tempfile
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

import cv2
import numpy as np

from gcs.classify.cascade import Cascade
from gcs.classify.haar import WindowSet, variance_norm
from gcs.classify.scan import opencv_scales, scan_levels

__all__ = [
    "SampleError",
    "IMAGE_SUFFIXES",
    "load_positives",
    "load_negative_images",
    "NegativeMiner",
    "MiningResult",
    "to_window",
]

log = logging.getLogger(__name__)

IMAGE_SUFFIXES = {".png", ".jpg", ".jpeg", ".bmp", ".pgm", ".ppm", ".tif", ".tiff"}


class SampleError(ValueError):
    """Training data is missing, unreadable or unusable; the message names the file."""


def _read_gray(path: Path) -> np.ndarray:
    img = cv2.imread(str(path), cv2.IMREAD_GRAYSCALE)
    if img is None:
        if not path.exists():
            raise SampleError(f"{path}: file not found")
        raise SampleError(f"{path}: not a readable image")
    return img


def to_window(gray: np.ndarray, width: int, height: int) -> np.ndarray:
    """Resize a grey crop to ``width x height`` (``INTER_AREA`` down, ``INTER_LINEAR`` up)."""
    h, w = gray.shape[:2]
    if (w, h) == (width, height):
        return gray
    interp = cv2.INTER_AREA if w >= width and h >= height else cv2.INTER_LINEAR
    return cv2.resize(gray, (width, height), interpolation=interp)


def _image_files(d: Path) -> list[Path]:
    return sorted(p for p in d.rglob("*") if p.suffix.lower() in IMAGE_SUFFIXES and p.is_file())


def load_positives(spec: str | Path, width: int, height: int) -> np.ndarray:
    """Positive windows ``(N, height, width)`` uint8 from a directory, info list or ``.npy``."""
    path = Path(spec)
    if not path.exists():
        raise SampleError(f"{path}: positive samples not found")
    crops: list[np.ndarray] = []
    if path.is_dir():
        for f in _image_files(path):
            crops.append(to_window(_read_gray(f), width, height))
    elif path.suffix == ".npy":
        try:
            arr = np.load(path, allow_pickle=False)
        except (OSError, ValueError) as exc:
            raise SampleError(f"{path}: not a readable .npy array ({exc})") from exc
        if arr.ndim != 3 or arr.dtype != np.uint8:
            raise SampleError(f"{path}: expected (N, H, W) uint8 windows, got {arr.shape} {arr.dtype}")
        crops = [to_window(a, width, height) for a in arr]
    else:
        try:
            text = path.read_text()
        except (OSError, UnicodeDecodeError) as exc:
            raise SampleError(f"{path}: cannot read positive list ({exc})") from exc
        for lineno, line in enumerate(text.splitlines(), 1):
            parts = line.split()
            if not parts or parts[0].startswith("#"):
                continue
            img = _read_gray((path.parent / parts[0]) if not Path(parts[0]).is_absolute() else Path(parts[0]))
            if len(parts) == 1:
                crops.append(to_window(img, width, height))
                continue
            try:
                n = int(parts[1])
                boxes = [tuple(int(v) for v in parts[2 + 4 * i : 6 + 4 * i]) for i in range(n)]
            except ValueError as exc:
                raise SampleError(f"{path}:{lineno}: expected 'path n x y w h ...'") from exc
            if any(len(b) != 4 for b in boxes):
                raise SampleError(f"{path}:{lineno}: {n} boxes announced, fewer given")
            for x, y, w, h in boxes:
                if w <= 0 or h <= 0 or x < 0 or y < 0 or x + w > img.shape[1] or y + h > img.shape[0]:
                    raise SampleError(f"{path}:{lineno}: box {x} {y} {w} {h} outside the {img.shape[1]}x{img.shape[0]} image")
                crops.append(to_window(img[y : y + h, x : x + w], width, height))
    if not crops:
        raise SampleError(f"{path}: no positive samples found")
    return np.stack(crops).astype(np.uint8)


def load_negative_images(spec: str | Path, width: int, height: int) -> list[np.ndarray]:
    """Grey negative images from a directory or list file; those smaller than the window are skipped."""
    path = Path(spec)
    if not path.exists():
        raise SampleError(f"{path}: negative images not found")
    if path.is_dir():
        files = _image_files(path)
    else:
        try:
            lines = path.read_text().splitlines()
        except (OSError, UnicodeDecodeError) as exc:
            raise SampleError(f"{path}: cannot read negative list ({exc})") from exc
        files = [
            (path.parent / ln.strip()) if not Path(ln.strip()).is_absolute() else Path(ln.strip())
            for ln in lines
            if ln.strip() and not ln.strip().startswith("#")
        ]
    if not files:
        raise SampleError(f"{path}: no negative images found")
    out, small = [], 0
    for f in files:
        img = _read_gray(f)
        if img.shape[1] < width or img.shape[0] < height:
            small += 1
            continue
        out.append(img)
    if not out:
        raise SampleError(f"{path}: all {len(files)} negative images are smaller than the {width}x{height} window")
    if small:
        log.warning("%s: %d negative images smaller than the %dx%d window skipped", path, small, width, height)
    return out


@dataclass
class MiningResult:
    windows: np.ndarray  # (n, H, W) uint8
    tried: int  # windows the detector would evaluate
    accepted: int  # of those, accepted by the cascade (an estimate for scanned images)
    disagreements: int  # windows OpenCV accepted and the Python evaluator did not

    @property
    def acceptance_ratio(self) -> float:
        return self.accepted / self.tried if self.tried else 0.0


class _WindowPool:
    """Every window ``detectMultiScale`` evaluates on a set of small images, and which of them
    the cascade so far accepts (exact emulation, :mod:`gcs.classify.scan`: OpenCV's scale list,
    bit-exact bilinear pyramid, step-2 grid and stripe rows; pruned one new stage at a time with the Python evaluator)."""

    def __init__(self, images: list[np.ndarray], W: int, H: int, scale_factor: float) -> None:
        self.W, self.H = W, H
        chunks, offs, strides, lv, xs, ys = [], [], [], [], [], []
        off = 0
        for img in images:
            h, w = img.shape
            for _f, sz, gx, gy in scan_levels(w, h, W, H, opencv_scales(w, h, W, H, scale_factor)):
                if len(gx) == 0 or len(gy) == 0:
                    continue
                lvl = img if sz == (w, h) else cv2.resize(img, sz, interpolation=cv2.INTER_LINEAR_EXACT)
                li = len(offs)
                offs.append(off)
                strides.append(lvl.shape[1])
                chunks.append(np.ascontiguousarray(lvl).ravel())
                off += lvl.size
                yy, xx = np.meshgrid(gy, gx, indexing="ij")
                xs.append(xx.ravel())
                ys.append(yy.ravel())
                lv.append(np.full(xx.size, li, np.int32))
        self.buf = np.concatenate(chunks) if chunks else np.zeros(0, np.uint8)
        self.offs = np.asarray(offs, np.int64)
        self.strides = np.asarray(strides, np.int64)
        self.level = np.concatenate(lv) if lv else np.zeros(0, np.int32)
        self.x = np.concatenate(xs).astype(np.int64) if xs else np.zeros(0, np.int64)
        self.y = np.concatenate(ys).astype(np.int64) if ys else np.zeros(0, np.int64)
        self.alive = np.ones(len(self.level), bool)
        self.applied = 0
        r = np.arange(H, dtype=np.int64)[:, None]
        c = np.arange(W, dtype=np.int64)[None, :]
        self._rc = (r, c)

    @property
    def total(self) -> int:
        return int(len(self.level))

    def windows(self, idx: np.ndarray) -> np.ndarray:
        """Pixels ``(n, H, W)`` of the windows ``idx``."""
        r, c = self._rc
        stride = self.strides[self.level[idx]][:, None, None]
        base = (self.offs[self.level[idx]] + self.y[idx] * self.strides[self.level[idx]] + self.x[idx])[:, None, None]
        return self.buf[base + r[None] * stride + c[None]]

    def update(self, cascade: Cascade | None, batch: int = 8192) -> None:
        """Prune the windows rejected by the stages added since the last update."""
        if cascade is None or len(cascade.stages) <= self.applied:
            if self.applied == 0:
                # before any stage the detector still drops flat windows
                for lo in range(0, self.total, batch):
                    idx = np.arange(lo, min(lo + batch, self.total))
                    self.alive[idx] = variance_norm(self.windows(idx))[1]
            return
        new = Cascade(cascade.width, cascade.height, cascade.features, cascade.stages[self.applied :])
        idx_all = np.flatnonzero(self.alive)
        for lo in range(0, len(idx_all), batch):
            idx = idx_all[lo : lo + batch]
            self.alive[idx] = new.accepts(WindowSet.from_windows(self.windows(idx)))
        self.applied = len(cascade.stages)


class NegativeMiner:
    """Background windows that the current cascade accepts, from negative images.

    Small images (at most ``pool_limit`` windows each, e.g. the run-time search images of
    non-class regions) go to an exact window pool (:class:`_WindowPool`) that is pruned one
    stage at a time. Larger images (whole frames) are scanned through ``cv2.CascadeClassifier``
    one pyramid level (``scale_factor`` apart, ``INTER_AREA``) at a time at scale 1 with a
    random one-pixel offset, and every returned window is re-checked with the Python
    evaluator. At most ``n / min_sources`` windows come from one level of one large image.
    Pool and scanned windows are drawn in proportion to their (estimated) accepted counts.
    """

    def __init__(
        self,
        images: list[np.ndarray],
        width: int,
        height: int,
        *,
        scale_factor: float = 1.25,
        min_sources: int = 25,
        pool_limit: int = 2000,
    ) -> None:
        if scale_factor <= 1.0:
            raise ValueError("scale_factor must be > 1")
        self.images, self.width, self.height = images, width, height
        small, large = [], []
        for img in images:
            n = sum(
                max(0, (round(img.shape[1] / f) + 2 - width) // 2) * max(0, (round(img.shape[0] / f) + 2 - height) // 2)
                for f in opencv_scales(img.shape[1], img.shape[0], width, height, scale_factor)
        )
            (small if n <= pool_limit else large).append(img)
        self.pool = _WindowPool(small, width, height, scale_factor) if small else None
        self.levels: list[tuple[int, float]] = []
        self.large = large
        for i, img in enumerate(large):
            s = 1.0
            while img.shape[1] / s >= width + 1 and img.shape[0] / s >= height + 1:
                self.levels.append((i, s))
                s *= scale_factor
        if (self.pool is None or self.pool.total == 0) and not self.levels:
            raise SampleError(f"no negative image is larger than the {width}x{height} window")
        self.min_sources = min_sources
        self._scan_ratio = 1.0
        self._scan_total = sum(
            len(np.arange(0, round(img.shape[0] / s) + 1 - height, 2)) * len(np.arange(0, round(img.shape[1] / s) + 1 - width, 2))
            for i, s in self.levels
            for img in (large[i],)
        )

    def _level_image(self, i: int, s: float, rng: np.random.Generator) -> np.ndarray:
        img = self.large[i]
        if s != 1.0:
            size = (max(self.width + 1, round(img.shape[1] / s)), max(self.height + 1, round(img.shape[0] / s)))
            img = cv2.resize(img, size, interpolation=cv2.INTER_AREA)
        ox, oy = (int(v) for v in rng.integers(0, 2, 2))
        return np.ascontiguousarray(img[oy:, ox:])

    def _grid(self, shape: tuple[int, int]) -> tuple[np.ndarray, np.ndarray]:
        ys = np.arange(0, shape[0] + 1 - self.height, 2)
        xs = np.arange(0, shape[1] + 1 - self.width, 2)
        return ys, xs

    def mine(
        self,
        cascade: Cascade | None,
        n: int,
        rng: np.random.Generator,
        *,
        progress: Callable[[int], None] | None = None,
    ) -> MiningResult:
        """Up to ``n`` windows accepted by ``cascade`` (any window that the detector evaluates
        when ``cascade`` is None or has no stage)."""
        got: list[np.ndarray] = []
        tried = accepted = disagreements = 0
        n_pool = 0
        if self.pool is not None and self.pool.total:
            self.pool.update(cascade)
            alive = np.flatnonzero(self.pool.alive)
            est_scan = self._scan_total * self._scan_ratio
            share = len(alive) / (len(alive) + est_scan) if len(alive) + est_scan > 0 else 0.0
            n_pool = min(len(alive), int(round(n * share)) if self.levels else n)
            sel = np.sort(rng.choice(alive, n_pool, replace=False)) if n_pool < len(alive) else alive
            if len(sel):
                got.append(self.pool.windows(sel))
            tried += self.pool.total
            accepted += len(alive)
            if progress is not None:
                progress(len(sel))
        if self.levels and n_pool < n:
            res = self._mine_scan(cascade, n - n_pool, rng, progress)
            got.append(res.windows)
            disagreements += res.disagreements
            if res.tried:
                self._scan_ratio = max(res.acceptance_ratio, 1e-9)
            tried += self._scan_total
            accepted += int(round(self._scan_total * self._scan_ratio))
        windows = np.concatenate(got) if got else np.zeros((0, self.height, self.width), np.uint8)
        return MiningResult(windows, tried, accepted, disagreements)

    def _mine_scan(
        self,
        cascade: Cascade | None,
        n: int,
        rng: np.random.Generator,
        progress: Callable[[int], None] | None,
    ) -> MiningResult:
        W, H = self.width, self.height
        per_source = max(1, math.ceil(n / self.min_sources))
        got: list[np.ndarray] = []
        count = tried = accepted = disagreements = 0
        detector = None
        if cascade is not None and cascade.stages:
            with tempfile.TemporaryDirectory() as d:
                p = cascade.write_xml(Path(d) / "partial.xml")
                detector = cv2.CascadeClassifier(str(p))
            if detector.empty():
                raise RuntimeError("OpenCV could not load the partial cascade (writer bug)")
        for li in rng.permutation(len(self.levels)):
            if count >= n:
                break
            i, s = self.levels[li]
            img = self._level_image(i, s, rng)
            ys, xs = self._grid(img.shape)
            if detector is None:
                # no stage yet: a random sample of the grid (every window the detector evaluates)
                m = min(len(ys) * len(xs), 2 * per_source)
                flat = rng.choice(len(ys) * len(xs), m, replace=False)
                pts = np.stack([xs[flat % len(xs)], ys[flat // len(xs)]], axis=1)
                tried += m
            else:
                tried += len(ys) * len(xs)
                rects = detector.detectMultiScale(img, scaleFactor=1.1, minNeighbors=0, minSize=(W, H), maxSize=(W, H))
                pts = np.asarray(rects, np.int64).reshape(-1, 4)[:, :2]
                # OpenCV's parallel stripes return windows in a thread-dependent order
                pts = pts[np.lexsort((pts[:, 0], pts[:, 1]))] if len(pts) else pts
            if len(pts) == 0:
                continue
            wins = np.stack([img[y : y + H, x : x + W] for x, y in pts])
            ws = WindowSet.from_windows(wins)
            ok = cascade.accepts(ws) if cascade is not None and cascade.stages else ws.valid
            if detector is not None:
                disagreements += int((~ok).sum())
            accepted += int(ok.sum())
            sel = np.flatnonzero(ok)
            if len(sel) > per_source:
                sel = rng.choice(sel, per_source, replace=False)
            sel = sel[: n - count]
            got.append(wins[sel])
            count += len(sel)
            if progress is not None:
                progress(len(sel))
        if disagreements:
            log.error("negative mining: %d windows accepted by OpenCV but not by the Python evaluator", disagreements)
        windows = np.concatenate(got) if got else np.zeros((0, H, W), np.uint8)
        return MiningResult(windows, tried, accepted, disagreements)
