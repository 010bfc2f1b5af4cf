"""Score the project's detectors on second-renderer flights.

    python -m tests.render2 score FLIGHT [FLIGHT ...] [--truth-pipeline]

- pipeline (onboard): :class:`onboard.perception.PipelineDetector` over every frame read through
  the dataset source (:class:`onboard.dataset.FlightReader`), scored by
  :func:`onboard.perception.evaluate`; flights of one sensor profile are pooled (frames
  renumbered) so the figures are per profile;
- third party (ground station): ``python -m gcs detect FLIGHT --out D.jsonl`` (it runs the
  onboard detector itself, as the aircraft would; ``--truth-pipeline`` gives it the labelled
  pipeline instead) and ``python -m gcs evaluate F1 D1 F2 D2 ... --json``.
"""

from __future__ import annotations

import dataclasses
import json
import logging
import subprocess
import sys
from pathlib import Path
from typing import Any

log = logging.getLogger("tests.render2")

__all__ = ["gcs_scores", "onboard_scores", "profile_of"]


def profile_of(flight: Path) -> str:
    """The sensor profile a flight was rendered with (its render2.json)."""
    return json.loads((Path(flight) / "render2.json").read_text())["profile"]


def onboard_scores(flights: list[Path]) -> dict[str, Any]:
    """``{profile: onboard.perception.Evaluation}`` over the pooled frames of each profile."""
    from onboard.dataset import FlightReader, read_labels
    from onboard.mission import mission_for_flight
    from onboard.perception import PipelineDetector, evaluate

    pooled: dict[str, tuple[list, list, Any, Any]] = {}
    for k, flight in enumerate(flights):
        reader = FlightReader(flight)
        mission = mission_for_flight(flight)
        det = PipelineDetector(reader.camera, mission)
        offset = 100_000 * k
        dets = [dataclasses.replace(det.detect(reader.read_frame(i)), frame=offset + i) for i in range(len(reader))]
        labels = [dict(lab, frame=offset + int(lab["frame"])) for lab in read_labels(flight)]
        entry = pooled.setdefault(profile_of(flight), ([], [], mission, reader.camera))
        entry[0].extend(dets)
        entry[1].extend(labels)
    return {p: evaluate(d, lab, mission, camera) for p, (d, lab, mission, camera) in pooled.items()}


def _run(cmd: list[str]) -> str:
    """Run a project CLI; its stderr tail becomes the error when it fails."""
    res = subprocess.run(cmd, capture_output=True, text=True)
    if res.returncode != 0:
        tail = " | ".join(res.stderr.strip().splitlines()[-3:])
        raise RuntimeError(f"{' '.join(cmd[2:5])} ... exited {res.returncode}: {tail}")
    return res.stdout


def gcs_scores(flights: list[Path], workdir: Path, truth_pipeline: bool = False) -> dict[str, dict[str, Any]]:
    """``{profile: gcs evaluate --json figures}`` from the ground station's CLI."""
    workdir.mkdir(parents=True, exist_ok=True)
    by_profile: dict[str, list[str]] = {}
    for flight in flights:
        out = workdir / f"{Path(flight).name}.gcs.jsonl"
        cmd = [sys.executable, "-m", "gcs", "detect", str(flight), "--out", str(out), "-q"]
        _run(cmd + (["--truth-pipeline"] if truth_pipeline else []))
        by_profile.setdefault(profile_of(flight), []).extend([str(flight), str(out)])
    scores = {}
    for profile, args in by_profile.items():
        scores[profile] = json.loads(_run([sys.executable, "-m", "gcs", "evaluate", *args, "--json"]))
    return scores


def _cm(v: float) -> str:
    return f"{100 * v:.2f}"


def main(flights: list[Path], truth_pipeline: bool, workdir: Path) -> int:
    for profile, ev in onboard_scores(flights).items():
        sx, sy, _ = ev.endpoints.std
        _, _, rh = ev.endpoints.rms
        print(f"onboard [{profile}] sensitivity {100 * ev.sensitivity:.2f}% specificity {100 * ev.specificity:.2f}% "
              f"(tp {ev.tp} fn {ev.fn} fp {ev.fp} tn {ev.tn}); endpoint std x {_cm(sx)} cm, y {_cm(sy)} cm, "
              f"height rms {_cm(rh)} cm; matched {ev.matched_segments}/{ev.truth_segments}, "
              f"spurious {ev.spurious_segments}")
    for profile, s in gcs_scores(flights, workdir, truth_pipeline).items():
        total = s  # the flights' sum (gcs evaluate merges the pairs)
        print(f"gcs [{profile}]{' (truth pipeline)' if truth_pipeline else ''} "
              f"sensitivity {100 * total['sensitivity']:.2f}% specificity {100 * total['specificity']:.2f}% "
              f"class accuracy {100 * total['class_accuracy']:.2f}% (tp {total['tp']} fn {total['fn']} "
              f"fp {total['fp']} tn {total['tn']}, classified {total['class_total']}); "
              f"median {total['median_ms']:.1f} ms")
    return 0
