"""Synthetic RGB-D frames for the ground station's tests: flat ground, a pipe, box intruders.

The analytic world is the load generator's (:class:`gcs.loadgen.SyntheticScene`: a depth camera
looking straight down from ``altitude`` over local NED, the pipe running north along east = 0,
boxes on the ground); here it starts empty and also hands frames out as
:class:`gcs.ingest.types.ReceivedFrame` objects, as the UDP receiver delivers them.
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field

from gcs.ingest.types import ReceivedFrame
from gcs.loadgen import Box, SyntheticScene, small_camera

__all__ = ["Box", "SyntheticWorld", "small_camera"]


@dataclass
class SyntheticWorld(SyntheticScene):
    boxes: list[Box] = field(default_factory=list)

    def frame(self, vehicle: str, index: int, north: float, east: float = 0.0, t0: float | None = None,
              dt: float = 1 / 15, flight: str | None = None, send_camera: bool = True) -> ReceivedFrame:
        depth, rgb, det, pose = self.render(north, east)
        det.frame = index
        now = time.time()
        t_sensor = t0 + index * dt if t0 is not None else now
        meta = {"index": index, "pose": pose.to_list(), "telemetry": {"mode": "GUIDED", "battery": 0.9}}
        if flight is not None:
            meta["flight"] = flight
        return ReceivedFrame(vehicle_id=vehicle, frame=index, t_sensor=t_sensor, t_sent=t_sensor, t_received=now,
                             metadata=meta, detection=det, depth=depth, rgb=rgb,
                             camera=self.camera if send_camera else None, mission=self.mission, complete=True)
