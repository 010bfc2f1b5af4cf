"""Regenerate ``tests/data/sim-rig-mix`` (the small recorded flight of the perception tests).

    .venv/bin/python tests/perception/make_test_flight.py [OUT_DIR]

20 depth frames (no RGB, to stay under 3 MB) in the spec layout with ``labels.jsonl``: 14 spread
over simulated thesis flight 6 (pipe, bends, third-party vehicles over and beside the pipe,
walls, hoses, trees, 1.2 m altitude, +-9 deg jitter) and 6 from flight 2 (no pipe: slope,
bumps, buildings, walls, hoses). Both flights share the rig camera and mission. Not collected by
pytest (the name does not start with ``test_``); needs ``onboard.sim``.
"""

from __future__ import annotations

import sys
from pathlib import Path

import cv2
import numpy as np

from onboard.dataset import FlightWriter
from onboard.sources import Frame

OUT = Path(__file__).resolve().parents[1] / "data" / "sim-rig-mix"
PICKS = {"flight6": np.linspace(8, 190, 14).astype(int).tolist(), "flight2": [20, 60, 95, 130, 160, 185]}


def main(out: Path = OUT) -> int:
    from onboard.sim.source import SimSource

    out.mkdir(parents=True, exist_ok=True)
    writer = None
    k = 0
    for name, picks in PICKS.items():
        src = SimSource(name, frames=200)
        states = src.states()
        if writer is None:
            writer = FlightWriter(out, src.camera, src.mission)
        for i in picks:
            f = src.sim.render_vehicle(states[i], k)
            frame = Frame(index=k, timestamp=k / 3.0, depth=f.depth, rgb=None, pose=f.pose, truth=f.truth)
            writer.write(frame)
            k += 1
    assert writer is not None
    writer.close()
    for png in (out / "depth").glob("*.png"):  # maximum PNG compression (lossless)
        img = cv2.imread(str(png), cv2.IMREAD_UNCHANGED)
        cv2.imwrite(str(png), img, [cv2.IMWRITE_PNG_COMPRESSION, 9])
    size = sum(p.stat().st_size for p in out.rglob("*") if p.is_file())
    print(f"{out}: {k} frames, {size / 1e6:.2f} MB")
    return 0


if __name__ == "__main__":
    sys.exit(main(Path(sys.argv[1]) if len(sys.argv) > 1 else OUT))
