"""Record a simulated flight to disk in the spec layout (``docs/rgbd-dataset.md``)."""

from __future__ import annotations

import json
import logging
import time
from pathlib import Path

from onboard.dataset import FlightWriter
from onboard.sim.scenarios import Scenario
from onboard.sim.source import SimSource

__all__ = ["record_flight"]

log = logging.getLogger(__name__)


def record_flight(scenario: str | Scenario, out: str | Path, frames: int | None = None, seed: int = 0,
                  stride: int | None = None, log_every: int = 50, rgb_ext: str = ".png", **opts) -> Path:
    """Render ``scenario`` into ``out`` (camera.json, mission.json, rgb/, depth/, labels.jsonl...).

    Also writes ``scenario.json`` (the full scenario, reloadable with
    ``python -m onboard.sim record --scenario out/scenario.json``). Returns ``out``.
    """
    out = Path(out)
    src = SimSource(scenario, seed=seed, frames=frames, stride=stride, **opts)
    out.mkdir(parents=True, exist_ok=True)
    (out / "scenario.json").write_text(json.dumps(src.scenario.model_dump(mode="json"), indent=1) + "\n")
    n = src.frames or 0
    t0 = time.perf_counter()
    with FlightWriter(out, src.camera, src.mission, rgb_ext=rgb_ext) as writer:
        for f in src:
            writer.write(f, f.truth)
            if log_every and (f.index + 1) % log_every == 0:
                el = time.perf_counter() - t0
                log.info("%s: %d/%d frames (%.1f frames/s)", src.scenario.name, f.index + 1, n, (f.index + 1) / el)
        count = writer.count
    el = time.perf_counter() - t0
    log.info("%s: wrote %d frames to %s in %.1f s (%.1f frames/s)", src.scenario.name, count, out, el, count / max(el, 1e-9))
    return out
