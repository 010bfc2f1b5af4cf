from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from gcs.classify.train import TrainParams, train_cascade

W = H = 16


def noise(rng: np.random.Generator, h: int, w: int) -> np.ndarray:
    return np.clip(rng.normal(110, 30, (h, w)), 0, 255).astype(np.uint8)


def square_windows(rng: np.random.Generator, n: int) -> np.ndarray:
    """Positives: a bright, slightly jittered square in the middle of a noise window."""
    out = []
    for _ in range(n):
        img = noise(rng, H, W).astype(np.int32)
        s = int(rng.integers(7, 11))
        x0 = (W - s) // 2 + int(rng.integers(-1, 2))
        y0 = (H - s) // 2 + int(rng.integers(-1, 2))
        img[y0 : y0 + s, x0 : x0 + s] += int(rng.integers(50, 120))
        out.append(np.clip(img, 0, 255).astype(np.uint8))
    return np.stack(out)


def clutter_images(rng: np.random.Generator, n: int, h: int = 90, w: int = 120) -> list[np.ndarray]:
    """Negatives: noise with bright bars and rectangles, square outlines and dark squares."""
    out = []
    for _ in range(n):
        img = noise(rng, h, w).astype(np.int32)
        for _ in range(10):
            x, y = int(rng.integers(0, w - 6)), int(rng.integers(0, h - 6))
            kind = rng.integers(4)
            a, b = int(rng.integers(3, 7)), int(rng.integers(12, 30))
            if kind == 0:
                img[y : y + a, x : x + b] += int(rng.integers(50, 120))  # bright horizontal bar
            elif kind == 1:
                img[y : y + b, x : x + a] += int(rng.integers(50, 120))  # bright vertical bar
            elif kind == 2:
                s = int(rng.integers(8, 12))
                img[y : y + s, x : x + s] += 90
                img[y + 2 : y + s - 2, x + 2 : x + s - 2] -= 90  # outline of a square
            else:
                img[y : y + 10, x : x + 10] -= 70  # dark square
        out.append(np.clip(img, 0, 255).astype(np.uint8))
    return out


@pytest.fixture(scope="session")
def square_cascade(tmp_path_factory) -> tuple[Path, object]:
    """A small cascade trained on the bright-square problem (a few seconds)."""
    rng = np.random.default_rng(0)
    pos = square_windows(rng, 400)
    neg = clutter_images(rng, 30)
    d = tmp_path_factory.mktemp("square")
    params = TrainParams(width=W, height=H, num_stages=8, num_pos=300, num_neg=400, max_features=3000, seed=3,
                         min_acceptance=1e-9)
    report = train_cascade(pos, neg, params, work_dir=d / "work", out=d / "square.xml", progress=False)
    return d / "square.xml", report
