"""Cascade training (thesis 5.2.2.2.3): stages of boosted stumps with negative mining.

``train_cascade`` follows ``opencv_traincascade``'s outer loop:

1. the positives for stage ``k`` are those the first ``k`` stages accept (at most
   ``num_pos``, drawn at random; positives the detector cannot see at all, inner standard
   deviation <= 10 grey levels, are dropped once with a warning);
2. the negatives are ``num_neg`` background windows the first ``k`` stages accept, mined from
   the negative images (:class:`~gcs.classify.train.samples.NegativeMiner`); their
   acceptance ratio estimates the cascade's false-alarm rate so far;
3. training stops after ``num_stages`` stages, when the acceptance ratio falls below
   ``min_acceptance`` (traincascade's "required leaf false alarm rate achieved"), or when the
   negative images are exhausted (fewer than 10 % of ``num_neg`` found).

Each finished stage is saved in the work directory (``stage_NNN.json``) together with the
parameters and a fingerprint of the data; a re-run with the same work directory, parameters
and data resumes after the last saved stage and ends with the same cascade as an
uninterrupted run (stage ``k`` draws its random numbers from ``seed`` and ``k`` only). After
every stage the cascade so far is written to ``out`` (loadable by ``cv2.CascadeClassifier``).
"""

from __future__ import annotations

import dataclasses
import hashlib
import json
import logging
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from gcs.classify.cascade import Cascade, Stage, Stump
from gcs.classify.haar import FeatureMode, FeatureSet, HaarFeature, WindowSet, enumerate_features, feature_corners
from gcs.classify.train.boost import BoostParams, SortedFeatures, train_stage
from gcs.classify.train.samples import NegativeMiner, SampleError

__all__ = ["TrainParams", "StageReport", "TrainReport", "train_cascade", "feature_pool"]

log = logging.getLogger(__name__)

try:  # tqdm is a gcs dependency; keep the trainer importable without it
    from tqdm import tqdm
except ImportError:  # pragma: no cover
    tqdm = None


@dataclass(frozen=True)
class TrainParams:
    """Cascade training parameters (traincascade's names in brackets)."""

    width: int = 24  # [-w]
    height: int = 24  # [-h]
    mode: FeatureMode = "BASIC"  # [-mode]
    num_stages: int = 20  # [-numStages]
    num_pos: int = 2000  # [-numPos], 0 = every positive
    num_neg: int = 2000  # [-numNeg]
    min_hit_rate: float = 0.995  # [-minHitRate]
    max_false_alarm: float = 0.5  # [-maxFalseAlarmRate]
    weight_trim_rate: float = 0.95  # [-weightTrimRate]
    max_weak_count: int = 100  # [-maxWeakCount]
    min_acceptance: float = 0.0  # stop below this; 0 = max_false_alarm ** num_stages
    max_features: int = 0  # random subset of the feature pool (0 = all of them)
    max_mem_mb: int = 1500  # bound on the per-stage sorted-feature cache
    neg_scale_factor: float = 1.25  # pyramid step for negative mining
    seed: int = 0
    n_jobs: int = 2

    def boost(self) -> BoostParams:
        return BoostParams(self.min_hit_rate, self.max_false_alarm, self.weight_trim_rate, self.max_weak_count)

    def xml_params(self) -> dict:
        return {
            "boostType": "GAB",
            "minHitRate": self.min_hit_rate,
            "maxFalseAlarm": self.max_false_alarm,
            "weightTrimRate": self.weight_trim_rate,
            "maxDepth": 1,
            "maxWeakCount": self.max_weak_count,
            "mode": self.mode,
        }

    def validate(self) -> None:
        if self.width < 3 or self.height < 3:
            raise ValueError(f"window {self.width}x{self.height} too small")
        if not 0 < self.min_hit_rate <= 1 or not 0 < self.max_false_alarm < 1:
            raise ValueError("min_hit_rate must be in (0, 1], max_false_alarm in (0, 1)")
        if self.num_stages < 1 or self.num_neg < 1 or self.max_weak_count < 1:
            raise ValueError("num_stages, num_neg and max_weak_count must be >= 1")


@dataclass
class StageReport:
    index: int
    weak: int
    hit_rate: float
    false_alarm: float
    n_pos: int
    n_neg: int
    acceptance_ratio: float
    seconds: float


@dataclass
class TrainReport:
    cascade: Cascade
    stages: list[StageReport] = field(default_factory=list)
    stop_reason: str = ""
    seconds: float = 0.0
    dropped_flat_positives: int = 0


def feature_pool(params: TrainParams) -> FeatureSet:
    """The candidate features: all of the mode, or a seeded random subset of ``max_features``."""
    feats = enumerate_features(params.width, params.height, params.mode)
    if 0 < params.max_features < len(feats):
        rng = np.random.default_rng([params.seed, 7919])
        keep = np.sort(rng.choice(len(feats), params.max_features, replace=False))
        feats = feats[keep]
    return feats


def _fingerprint(positives: np.ndarray, negatives: list[np.ndarray]) -> str:
    h = hashlib.sha256()
    h.update(np.ascontiguousarray(positives).tobytes())
    for img in negatives:
        h.update(str(img.shape).encode())
        h.update(np.ascontiguousarray(img).tobytes())
    return h.hexdigest()[:24]


def _bar(total: int | None, desc: str, enabled: bool):
    if enabled and tqdm is not None:
        return tqdm(total=total, desc=desc, leave=False, dynamic_ncols=True)
    return None


def _stage_to_json(stage: Stage, pool: FeatureSet, report: StageReport) -> dict:
    return {
        "threshold": stage.threshold,
        "stumps": [
            {"feature": s.feature, "rects": pool[s.feature].to_json()["rects"], "threshold": s.threshold,
             "left": s.left, "right": s.right}
            for s in stage.stumps
        ],
        "report": dataclasses.asdict(report),
    }


def _stage_from_json(obj: dict, pool: FeatureSet, path: Path) -> tuple[Stage, StageReport]:
    stumps = []
    for s in obj["stumps"]:
        f = int(s["feature"])
        rects = HaarFeature.from_json({"rects": s["rects"]}).rects
        if not 0 <= f < len(pool) or pool[f].rects != rects:
            raise SampleError(f"{path}: stage refers to a feature that is not in this feature pool")
        stumps.append(Stump(f, s["threshold"], s["left"], s["right"]))
    return Stage(stumps, obj["threshold"]), StageReport(**obj["report"])


def train_cascade(
    positives: np.ndarray,
    negatives: list[np.ndarray],
    params: TrainParams,
    *,
    work_dir: str | Path | None = None,
    out: str | Path | None = None,
    progress: bool = True,
) -> TrainReport:
    """Train a cascade on ``positives`` ``(N, H, W)`` uint8 windows and negative images.

    Stages are trained one after the other (:func:`_train_next_stage`) until ``num_stages``
    are done or a stop condition holds; with ``work_dir`` every finished stage is saved and a
    rerun resumes after the saved ones (:func:`_resume`). Raises :class:`SampleError` for
    unusable data (no positives, every positive flat, window larger than every negative image,
    a work dir holding another training).
    """
    t_start = time.perf_counter()
    params.validate()
    pos_ws, flat = _positive_windows(positives, params)
    if not negatives:
        raise SampleError("no negative images")
    miner = NegativeMiner(negatives, params.width, params.height, scale_factor=params.neg_scale_factor)
    pool = feature_pool(params)
    corners = feature_corners(pool, params.width)
    cascade = Cascade(params.width, params.height, pool, [], params.xml_params())
    report = TrainReport(cascade, dropped_flat_positives=flat)
    wd = Path(work_dir) if work_dir is not None else None
    if wd is not None and _resume(wd, params, np.asarray(positives), negatives, report):
        report.seconds = time.perf_counter() - t_start
        if out is not None:
            cascade.write_xml(out)
        return report
    while len(cascade.stages) < params.num_stages:
        stop = _train_next_stage(cascade, report, pos_ws, miner, corners, params, progress)
        if stop is not None:
            report.stop_reason = stop
            break
        if wd is not None:
            _save_stage(wd, len(cascade.stages) - 1, cascade, report.stages[-1])
        if out is not None:
            cascade.write_xml(out)
    else:
        report.stop_reason = f"{params.num_stages} stages trained"
    if not cascade.stages:
        raise SampleError(f"no stage could be trained: {report.stop_reason}")
    if wd is not None:
        (wd / "done.json").write_text(json.dumps({"stop_reason": report.stop_reason}))
    if out is not None:
        cascade.write_xml(out)
    report.seconds = time.perf_counter() - t_start
    log.info("cascade of %d stages: %s (%.1f s)", len(cascade.stages), report.stop_reason, report.seconds)
    return report


def _positive_windows(positives: np.ndarray, params: TrainParams) -> tuple[WindowSet, int]:
    """The positives as a :class:`WindowSet` without the flat ones, and how many were flat."""
    W, H = params.width, params.height
    pos = np.asarray(positives)
    if pos.ndim != 3 or len(pos) == 0:
        raise SampleError("no positive samples")
    if pos.shape[1:] != (H, W) or pos.dtype != np.uint8:
        raise SampleError(f"positives are {pos.shape[1:][::-1]} {pos.dtype}, expected {W}x{H} uint8 windows")
    pos_ws = WindowSet.from_windows(pos)
    flat = int((~pos_ws.valid).sum())
    if flat == len(pos):
        raise SampleError(f"all {len(pos)} positives are too flat for the detector (inner std <= 10 grey levels)")
    if flat:
        log.warning("%d of %d positives are too flat for the detector (inner std <= 10) and are dropped", flat, len(pos))
        pos_ws = pos_ws.subset(pos_ws.valid)
    return pos_ws, flat


def _resume(wd: Path, params: TrainParams, pos: np.ndarray, negatives: list[np.ndarray], report: TrainReport) -> bool:
    """Load the stages saved in ``wd`` into ``report.cascade``; True when that training had finished.

    ``wd/params.json`` fingerprints the parameters and data: a work directory of another
    training raises :class:`SampleError` rather than mixing stages.
    """
    wd.mkdir(parents=True, exist_ok=True)
    meta = {"params": dataclasses.asdict(params), "data": _fingerprint(pos, negatives)}
    meta_path = wd / "params.json"
    if meta_path.exists():
        if json.loads(meta_path.read_text()) != meta:
            raise SampleError(f"{wd}: work directory holds a training with other parameters or data")
    else:
        meta_path.write_text(json.dumps(meta, indent=1))
    cascade = report.cascade
    for k in range(params.num_stages):
        sp = wd / f"stage_{k:03d}.json"
        if not sp.exists():
            break
        stage, srep = _stage_from_json(json.loads(sp.read_text()), cascade.features, sp)
        cascade.stages.append(stage)
        report.stages.append(srep)
    if cascade.stages:
        log.info("resuming after %d saved stages in %s", len(cascade.stages), wd)
    done = wd / "done.json"
    if not done.exists():
        return False
    report.stop_reason = json.loads(done.read_text())["stop_reason"]
    return True


def _save_stage(wd: Path, k: int, cascade: Cascade, srep: StageReport) -> None:
    """Write stage ``k`` atomically to ``wd/stage_kkk.json`` (a crash leaves the old file or none)."""
    tmp = wd / f"stage_{k:03d}.json.tmp"
    tmp.write_text(json.dumps(_stage_to_json(cascade.stages[k], cascade.features, srep)))
    tmp.replace(wd / f"stage_{k:03d}.json")


def _stage_positives(cascade: Cascade, pos_ws: WindowSet, params: TrainParams,
                     rng: np.random.Generator) -> tuple[WindowSet | None, int]:
    """The positives the cascade so far accepts (at most ``num_pos``; None when < 10 are left), and their count."""
    ok = cascade.accepts(pos_ws) if cascade.stages else np.ones(pos_ws.n, bool)
    sel = np.flatnonzero(ok)
    if params.num_pos and len(sel) > params.num_pos:
        sel = np.sort(rng.choice(sel, params.num_pos, replace=False))
    return (pos_ws.subset(sel) if len(sel) >= 10 else None), len(sel)


def _stage_negatives(cascade: Cascade, miner: NegativeMiner, params: TrainParams, rng: np.random.Generator,
                     progress: bool) -> tuple[WindowSet | None, float, int, str | None]:
    """Negatives the cascade so far accepts: ``(windows, acceptance ratio, scanned, stop reason)``."""
    k = len(cascade.stages)
    bar = _bar(params.num_neg, f"stage {k} negatives", progress)
    mined = miner.mine(cascade, params.num_neg, rng, progress=bar.update if bar else None)
    if bar:
        bar.close()
    acc = mined.acceptance_ratio
    min_acc = params.min_acceptance or params.max_false_alarm**params.num_stages
    if k > 0 and acc < min_acc:
        return None, acc, mined.tried, f"acceptance ratio {acc:.3g} below {min_acc:.3g}"
    if len(mined.windows) < max(10, params.num_neg // 10):
        return None, acc, mined.tried, (f"negatives exhausted ({len(mined.windows)} found, "
                                        f"{mined.tried} windows scanned)")
    return WindowSet.from_windows(mined.windows), acc, mined.tried, None


def _candidate_features(ws: WindowSet, n_pool: int, params: TrainParams, rng: np.random.Generator,
                        k: int) -> np.ndarray:
    """Indices of the pool's features this stage may use, bounded by the memory budget ``max_mem_mb``.

    Sorting costs 3 bytes per sample and feature (5 beyond 2**15 samples: wider indices).
    """
    per_feature = ws.n * (3 if ws.n < 2**15 else 5)
    cap = max(1000, int(params.max_mem_mb * 2**20 // per_feature))
    cand = np.arange(n_pool)
    if len(cand) > cap:
        cand = np.sort(rng.choice(n_pool, cap, replace=False))
        log.info("stage %d: memory budget allows %d of %d candidate features", k, cap, n_pool)
    return cand


def _train_next_stage(cascade: Cascade, report: TrainReport, pos_ws: WindowSet, miner: NegativeMiner,
                      corners: tuple[np.ndarray, np.ndarray], params: TrainParams, progress: bool) -> str | None:
    """Train stage ``len(cascade.stages)`` and append it to ``cascade``/``report``; a stop reason or None."""
    k = len(cascade.stages)
    rng = np.random.default_rng([params.seed, k])
    t0 = time.perf_counter()
    stage_pos, n_pos = _stage_positives(cascade, pos_ws, params, rng)
    if stage_pos is None:
        return f"only {n_pos} positives left"
    neg_ws, acc, tried, stop = _stage_negatives(cascade, miner, params, rng, progress)
    if neg_ws is None:
        return stop
    ws = WindowSet.concat([stage_pos, neg_ws])
    y = np.concatenate([np.ones(stage_pos.n), -np.ones(neg_ws.n)])
    log.info("stage %d: %d positives, %d negatives (acceptance ratio %.3g, %d windows scanned)",
             k, stage_pos.n, neg_ws.n, acc, tried)
    cand = _candidate_features(ws, len(cascade.features), params, rng, k)
    res = _boost_stage(ws, y, cand, corners, params, k, progress)
    if not res.stage.stumps:
        return f"stage {k}: no stump separates the samples"
    srep = StageReport(k, len(res.stage.stumps), res.hit_rate, res.false_alarm, stage_pos.n, neg_ws.n, acc,
                       time.perf_counter() - t0)
    cascade.stages.append(res.stage)
    report.stages.append(srep)
    log.info("stage %d: %d stumps, hit rate %.4f, false alarm %.4f, %.1f s",
             k, srep.weak, srep.hit_rate, srep.false_alarm, srep.seconds)
    return None


def _boost_stage(ws: WindowSet, y: np.ndarray, cand: np.ndarray, corners: tuple[np.ndarray, np.ndarray],
                 params: TrainParams, k: int, progress: bool) -> Any:
    """Sort the candidate features' responses and boost one stage on them (progress bars optional)."""
    index, coef = corners
    bar = _bar(len(cand), f"stage {k} features", progress)
    sf = SortedFeatures(ws, index[cand], coef[cand], n_jobs=params.n_jobs, progress=bar.update if bar else None)
    if bar:
        bar.close()
    bar = _bar(params.max_weak_count, f"stage {k} boosting", progress)

    def on_weak(n: int, hit: float, fa: float) -> None:
        if bar:
            bar.update(1)
            bar.set_postfix(hit=f"{hit:.4f}", fa=f"{fa:.3f}")

    res = train_stage(ws, y, sf, cand, params.boost(), on_weak=on_weak)
    if bar:
        bar.close()
    return res
