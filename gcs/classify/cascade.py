"""A boosted Haar cascade: data model, a Python evaluator identical to OpenCV's, and its XML.

The evaluator reproduces ``cv2.CascadeClassifier`` (``predictOrderedStump``) on single
windows: for each stage, ``sum += value < stump.threshold ? left : right`` accumulated in
double in stump order from float32 leaves; the window is rejected at the first stage whose
sum is below ``float32(float32(stageThreshold) - 1e-5f)``. Windows that fail the detector's
flatness test (:data:`gcs.classify.haar.MIN_WINDOW_STD`) never reach stage 0.

The XML is what ``opencv_traincascade`` writes (``stageType BOOST``, ``featureType HAAR``,
stumps ``internalNodes = "0 -1 featureIdx threshold"``, ``leafValues = "left right"``) and
loads in ``cv2.CascadeClassifier`` (OpenCV 3.x .. 5.x).
"""

from __future__ import annotations

import math
import xml.etree.ElementTree as ET
from collections.abc import Sequence
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from gcs.classify.haar import HaarFeature, WindowSet, feature_corners, feature_values

__all__ = ["Stump", "Stage", "Cascade", "CascadeFormatError", "THRESHOLD_EPS", "opencv_stage_threshold"]

#: OpenCV subtracts this (as a float) from every stage threshold when it loads a cascade.
THRESHOLD_EPS = np.float32(1e-5)


class CascadeFormatError(ValueError):
    """A cascade XML file is missing, unreadable or not a HAAR/BOOST stump cascade."""


def opencv_stage_threshold(threshold: float) -> np.float64:
    """The threshold OpenCV compares a stage sum against: ``(float)t - 1e-5f`` in float."""
    return np.float64(np.float32(np.float32(threshold) - THRESHOLD_EPS))


def _f32(v: float) -> float:
    return float(np.float32(v))


def _fmt(v: float) -> str:
    """A float32 value with enough digits to round-trip (OpenCV reads doubles, casts to float)."""
    return format(_f32(v), ".9e")


@dataclass
class Stump:
    """A depth-1 regression tree: ``left`` when ``value < threshold`` else ``right``."""

    feature: int
    threshold: float
    left: float
    right: float

    def __post_init__(self) -> None:
        self.threshold, self.left, self.right = _f32(self.threshold), _f32(self.left), _f32(self.right)


@dataclass
class Stage:
    """A boosted stage: the window passes when ``sum(stump outputs) >= threshold - 1e-5``."""

    stumps: list[Stump]
    threshold: float

    def __post_init__(self) -> None:
        self.threshold = _f32(self.threshold)


def _stage_xml(index: int, st: Stage) -> list[str]:
    """The XML lines of one boosted stage of stumps (OpenCV's ``<stages>`` item)."""
    lines = [
        f"    <!-- stage {index} -->",
        "    <_>",
        f"      <maxWeakCount>{len(st.stumps)}</maxWeakCount>",
        f"      <stageThreshold>{_fmt(st.threshold)}</stageThreshold>",
        "      <weakClassifiers>",
    ]
    for s in st.stumps:
        lines += [
            "        <_>",
            "          <internalNodes>",
            f"            0 -1 {s.feature} {_fmt(s.threshold)}</internalNodes>",
            "          <leafValues>",
            f"            {_fmt(s.left)} {_fmt(s.right)}</leafValues></_>",
        ]
    lines.append("      </weakClassifiers></_>")
    return lines


def _feature_xml(f: HaarFeature) -> list[str]:
    """The XML lines of one Haar feature (OpenCV's ``<features>`` item)."""
    lines = ["    <_>", "      <rects>"]
    for x, y, w, h, wt in f.rects:
        lines += ["        <_>", f"          {x} {y} {w} {h} {wt:.1f}</_>"]
    lines[-1] += "</rects>"
    lines += ["      <tilted>0</tilted></_>"]
    return lines


@dataclass
class Cascade:
    """A cascade of stump stages over Haar features of a ``width x height`` window.

    ``params`` holds the training parameters echoed into ``stageParams``/``featureParams``
    (informational for OpenCV, which only reads ``maxCatCount``).
    """

    width: int
    height: int
    features: Sequence[HaarFeature]
    stages: list[Stage] = field(default_factory=list)
    params: dict = field(default_factory=dict)

    # ----------------------------------------------------------------- evaluation
    def used_features(self) -> list[int]:
        return sorted({s.feature for st in self.stages for s in st.stumps})

    def stage_sums(self, ws: WindowSet) -> np.ndarray:
        """Every stage's sum on every window, ``(n_stages, N)`` float64 (no early exit)."""
        if (ws.width, ws.height) != (self.width, self.height):
            raise ValueError(f"windows are {ws.width}x{ws.height}, cascade is {self.width}x{self.height}")
        used = self.used_features()
        index, coef = feature_corners([self.features[i] for i in used], self.width)
        vals = feature_values(ws, index, coef)
        row = {f: r for r, f in enumerate(used)}
        sums = np.zeros((len(self.stages), ws.n), np.float64)
        for si, stage in enumerate(self.stages):
            acc = np.zeros(ws.n, np.float64)
            for st in stage.stumps:
                v = vals[row[st.feature]]
                acc += np.where(v < np.float32(st.threshold), np.float64(st.left), np.float64(st.right))
            sums[si] = acc
        return sums

    def evaluate(self, ws: WindowSet) -> tuple[np.ndarray, np.ndarray]:
        """OpenCV's per-window outcome: ``(level, weight)``.

        ``level`` is the index of the rejecting stage, ``n_stages`` for an accepted window and
        -1 for a window the detector does not evaluate (too flat); ``weight`` is the sum of the
        last stage evaluated (what ``detectMultiScale3(..., outputRejectLevels=True)`` reports
        as the level weight of an accepted window), NaN for level -1.
        """
        sums = self.stage_sums(ws)
        n = len(self.stages)
        level = np.full(ws.n, n, np.int32)
        weight = np.full(ws.n, np.nan)
        alive = ws.valid.copy()
        level[~alive] = -1
        for si, stage in enumerate(self.stages):
            rej = alive & (sums[si] < opencv_stage_threshold(stage.threshold))
            level[rej] = si
            weight[rej] = sums[si, rej]
            alive &= ~rej
        if n:
            weight[alive] = sums[n - 1, alive]
        return level, weight

    def accepts(self, ws: WindowSet) -> np.ndarray:
        """Boolean ``(N,)``: the window passes every stage (and the flatness test)."""
        level, _ = self.evaluate(ws)
        return level == len(self.stages)

    # ----------------------------------------------------------------- editing
    def truncated(self, n_stages: int) -> Cascade:
        """The first ``n_stages`` stages (features compacted)."""
        return Cascade(self.width, self.height, self.features, self.stages[:n_stages], dict(self.params)).compacted()

    def compacted(self) -> Cascade:
        """The same cascade with only the features its stumps use, renumbered in order of use."""
        order: dict[int, int] = {}
        for st in self.stages:
            for s in st.stumps:
                order.setdefault(s.feature, len(order))
        feats = [self.features[i] for i in order]
        stages = [
            Stage([Stump(order[s.feature], s.threshold, s.left, s.right) for s in st.stumps], st.threshold)
            for st in self.stages
        ]
        return Cascade(self.width, self.height, feats, stages, dict(self.params))

    # ----------------------------------------------------------------- XML
    def to_xml(self) -> str:
        """The cascade as OpenCV cascade XML text (features compacted)."""
        c = self.compacted()
        p = {
            "boostType": "GAB",
            "minHitRate": 0.995,
            "maxFalseAlarm": 0.5,
            "weightTrimRate": 0.95,
            "maxDepth": 1,
            "maxWeakCount": 100,
            "mode": "BASIC",
        }
        p.update({k: v for k, v in c.params.items() if k in p})
        lines = [
            '<?xml version="1.0"?>',
            "<opencv_storage>",
            "<cascade>",
            "  <stageType>BOOST</stageType>",
            "  <featureType>HAAR</featureType>",
            f"  <height>{c.height}</height>",
            f"  <width>{c.width}</width>",
            "  <stageParams>",
            f"    <boostType>{p['boostType']}</boostType>",
            f"    <minHitRate>{float(p['minHitRate']):.16e}</minHitRate>",
            f"    <maxFalseAlarm>{float(p['maxFalseAlarm']):.16e}</maxFalseAlarm>",
            f"    <weightTrimRate>{float(p['weightTrimRate']):.16e}</weightTrimRate>",
            f"    <maxDepth>{int(p['maxDepth'])}</maxDepth>",
            f"    <maxWeakCount>{int(p['maxWeakCount'])}</maxWeakCount></stageParams>",
            "  <featureParams>",
            "    <maxCatCount>0</maxCatCount>",
            "    <featSize>1</featSize>",
            f"    <mode>{p['mode']}</mode></featureParams>",
            f"  <stageNum>{len(c.stages)}</stageNum>",
            "  <stages>",
        ]
        for si, st in enumerate(c.stages):
            lines += _stage_xml(si, st)
        lines += ["  </stages>", "  <features>"]
        for f in c.features:
            lines += _feature_xml(f)
        lines += ["  </features>", "</cascade>", "</opencv_storage>", ""]
        return "\n".join(lines)

    def write_xml(self, path: str | Path) -> Path:
        """Write the cascade XML atomically (tmp file + rename)."""
        path = Path(path)
        path.parent.mkdir(parents=True, exist_ok=True)
        tmp = path.with_name(path.name + ".tmp")
        tmp.write_text(self.to_xml())
        tmp.replace(path)
        return path

    @classmethod
    def read_xml(cls, path: str | Path) -> Cascade:
        """Read a HAAR/BOOST stump cascade written by this module or ``opencv_traincascade``."""
        path = Path(path)
        try:
            root = ET.parse(path).getroot()
        except FileNotFoundError as exc:
            raise CascadeFormatError(f"{path}: cascade file not found") from exc
        except (OSError, ET.ParseError) as exc:
            raise CascadeFormatError(f"{path}: not a readable XML file ({exc})") from exc
        node = root.find("cascade")
        if node is None:
            node = root[0] if len(root) else None
        if node is None or (node.findtext("stageType") or "").strip() != "BOOST":
            raise CascadeFormatError(f"{path}: not a new-format BOOST cascade")
        if (node.findtext("featureType") or "").strip() != "HAAR":
            raise CascadeFormatError(f"{path}: featureType is not HAAR")
        try:
            width, height = int(node.findtext("width")), int(node.findtext("height"))
            feats = []
            for fnode in node.find("features"):
                if int((fnode.findtext("tilted") or "0").strip()) != 0:
                    raise CascadeFormatError(f"{path}: tilted features are not supported")
                rects = []
                for r in fnode.find("rects"):
                    x, y, w, h, wt = r.text.split()
                    rects.append((int(x), int(y), int(w), int(h), float(wt)))
                feats.append(HaarFeature(tuple(rects)))
            stages = []
            for snode in node.find("stages"):
                stumps = []
                for wnode in snode.find("weakClassifiers"):
                    nodes = wnode.findtext("internalNodes").split()
                    leaves = wnode.findtext("leafValues").split()
                    if len(nodes) != 4 or len(leaves) != 2:
                        raise CascadeFormatError(f"{path}: only stump (maxDepth 1) cascades are supported")
                    stumps.append(Stump(int(nodes[2]), float(nodes[3]), float(leaves[0]), float(leaves[1])))
                stages.append(Stage(stumps, float(snode.findtext("stageThreshold"))))
        except (TypeError, ValueError, AttributeError) as exc:
            raise CascadeFormatError(f"{path}: malformed cascade ({exc})") from exc
        params = {}
        sp = node.find("stageParams")
        if sp is not None:
            for child in sp:
                params[child.tag] = child.text.strip() if child.text else ""
        fp = node.find("featureParams")
        if fp is not None and fp.findtext("mode"):
            params["mode"] = fp.findtext("mode").strip()
        for st in stages:
            for s in st.stumps:
                if not 0 <= s.feature < len(feats) or not math.isfinite(s.threshold):
                    raise CascadeFormatError(f"{path}: stump refers to feature {s.feature} of {len(feats)}")
        return cls(width, height, feats, stages, params)
