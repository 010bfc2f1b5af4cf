"""bench/bench_robustness.py pools per-flight figures exactly (as if all frames were one flight)."""

from __future__ import annotations

import importlib.util
import sys
from pathlib import Path

import numpy as np
import pytest

from gcs.detect.evaluate import Evaluation as GcsEvaluation
from onboard.perception.evaluate import EndpointStats, Evaluation

BENCH = Path(__file__).resolve().parents[2] / "bench" / "bench_robustness.py"


@pytest.fixture(scope="module")
def bench():
    spec = importlib.util.spec_from_file_location("bench_robustness", BENCH)
    mod = importlib.util.module_from_spec(spec)
    sys.modules["bench_robustness"] = mod  # dataclasses resolve annotations through sys.modules
    spec.loader.exec_module(mod)
    yield mod
    sys.modules.pop("bench_robustness", None)


def _flight(err: np.ndarray, tp: int, fn: int, tn: int, fp: int, bins: dict[str, str]) -> dict:
    ev = Evaluation(frames=tp + fn + tn + fp, tp=tp, fn=fn, tn=tn, fp=fp, endpoints=EndpointStats.of(err, err, err))
    g = GcsEvaluation("f", frames=ev.frames, tp=3, fn=1, tn=5, fp=1, class_correct=2, class_total=4)
    return {"key": "k", "bins": bins, "onboard": ev, "gcs": g}


def test_pooled_figures_equal_those_of_the_concatenated_frames(bench) -> None:
    rng = np.random.default_rng(0)
    e1 = rng.normal([0.01, -0.02, 0.001], [0.003, 0.02, 0.002], (40, 3))
    e2 = rng.normal([-0.005, 0.01, -0.002], [0.001, 0.05, 0.004], (25, 3))
    res = [_flight(e1, 18, 2, 0, 0, {"noise": "tof"}), _flight(e2, 9, 1, 10, 0, {"noise": "stereo"})]
    overall, bins = bench.pool_bins(res)
    allerr = np.concatenate([e1, e2])
    assert overall["x_std"] == pytest.approx(np.std(allerr[:, 0]), rel=1e-9)
    assert overall["y_std"] == pytest.approx(np.std(allerr[:, 1]), rel=1e-9)
    assert overall["height_rms"] == pytest.approx(np.sqrt(np.mean(allerr[:, 2] ** 2)), rel=1e-9)
    assert overall["sensitivity"] == pytest.approx(27 / 30) and overall["specificity"] == 1.0
    assert overall["tp_sensitivity"] == pytest.approx(6 / 8) and overall["class_accuracy"] == pytest.approx(4 / 8)
    assert bins["noise"]["tof"]["sensitivity"] == pytest.approx(0.9) and bins["noise"]["stereo"]["frames"] == 20
    worst = bench.worst_bins(bins)
    assert worst["y_std"]["bin"] == "stereo" and not worst["y_std"]["met"]
