"""Size of one frame's metadata record on the link, by encoding (docs/protocol.md §4).

    .venv/bin/python bench/bench_metadata.py

A realistic record in the contract's shape (onboard.contract.FrameMetadata: a 3-segment
detection, the 18 telemetry fields the agent sends, 14 navigator fields, pose, link), 200 of
them with random segments: mean bytes as plain JSON, zlib, DEFLATE with the first preset
dictionary (encoding 2) and with the contract's dictionary (encoding 3, what senders use).
Then the ground station's contract check of one record (``gcs.metadata.MetadataIngest.parse``),
microseconds per record (median of 5 runs of 2000; pin with ``taskset -c 1``).
"""

from __future__ import annotations

import json
import logging
import statistics
import timeit
import zlib

import numpy as np

from onboard.contract import FrameMetadata
from onboard.link.messages import META_ZDICT, META_ZDICT_V1
from onboard.perception.types import PipelineDetection, PipeSegment

log = logging.getLogger("bench_metadata")


def realistic_record(i: int) -> dict:
    """One frame's metadata as the agent sends it (validated against the contract)."""
    rng = np.random.default_rng(i)
    det = PipelineDetection(frame=i, pipeline=True, plane=np.array([0.01234, -0.0456, 0.99887, 1.48213]),
                            segments=[PipeSegment(rng.normal(0, 1, (2, 3)), 0.0512, 0.9734) for _ in range(3)],
                            ms=7.93)
    tel = {"mode": "GUIDED", "armed": True, "altitude_m": 1.503, "heading_deg": 89.97, "ground_speed_mps": 0.291,
           "local_ned": [12.3412, -1.2034, -1.5011], "velocity_ned": [0.291, -0.012, 0.003], "roll": 0.0213,
           "pitch": -0.0412, "yaw": 1.5702, "battery_v": 15.21, "battery_pct": 78, "lat": 47.3977419,
           "lon": 8.5455938, "alt": 488.231, "rel_alt": 1.503, "home": {"lat": 47.39773, "lon": 8.54558, "alt": 486.7},
           "heartbeat_age_s": 0.12}
    nav = {"state": "following", "reason": "target ahead", "offset_m": 0.2, "frame": "world", "agl_m": 1.49,
           "current": [0.1, 0.2], "target": [1.2, 0.3], "future": [2.1, 0.9], "heading_deg": 12.4,
           "cross_track_m": 0.013, "tad_m": 0.182, "proximity_m": 0.4, "leg": 0, "pipeline": True}
    rec = {"index": i, "stamp": i / 30, "telemetry": tel, "detection": det.to_json(), "navigator": nav,
           "pose": [1.0, 2.0, 1.5, 0.0, 0.0, 0.7071, 0.7071], "link": {"q": 80, "kbps": 19876.5}}
    return FrameMetadata.model_validate(rec).wire()


def deflate(raw: bytes, zdict: bytes) -> int:
    co = zlib.compressobj(9, zlib.DEFLATED, -15, 9, zlib.Z_DEFAULT_STRATEGY, zdict)
    return len(co.compress(raw) + co.flush())


def main() -> None:
    logging.basicConfig(level=logging.INFO, format="%(message)s")
    raws = [json.dumps(realistic_record(i), separators=(",", ":")).encode() for i in range(200)]
    rows = {"json": [len(r) for r in raws], "zlib": [len(zlib.compress(r, 6)) for r in raws],
            "dictionary v1 (encoding 2)": [deflate(r, META_ZDICT_V1) for r in raws],
            "dictionary v2 (encoding 3, sent)": [deflate(r, META_ZDICT) for r in raws]}
    for name, sizes in rows.items():
        log.info("%-34s mean %6.1f bytes  max %4d", name, float(np.mean(sizes)), max(sizes))
    from gcs.metadata import MetadataIngest
    from gcs.metrics import Registry

    ingest, rec = MetadataIngest(Registry()), realistic_record(1)
    runs = [timeit.timeit(lambda: ingest.parse("uav1", rec), number=2000) / 2000 * 1e6 for _ in range(5)]
    log.info("contract check at ingest            median %6.1f us per record", statistics.median(runs))


if __name__ == "__main__":
    main()
