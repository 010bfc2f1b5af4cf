"""A commandable aircraft for the dashboard's command tests: a recorded flight streamed over the
real authenticated link (onboard.link.LinkSender) with flight telemetry and a navigator state,
whose ``set_offset`` goes through the agent's own :class:`onboard.agent.GroundControl` (so the
rejection message is the aircraft's), with the aircraft's offset limit in ``offset_max_m``."""

from __future__ import annotations

import threading
import time
from dataclasses import dataclass, field
from pathlib import Path
from types import SimpleNamespace
from typing import Any

from onboard.agent import GroundControl, max_cross_follow, navigator_snapshot
from onboard.link.messages import Command, CommandResult

ALTITUDE_M = 1.0
ROLL_RAD, PITCH_RAD = 0.2, -0.05  # the attitude the aircraft reports (radians, as the agent's telemetry)


@dataclass
class _Navigator:
    """What GroundControl and navigator_snapshot read of onboard.navigation.navigator.Navigator."""

    state: Any
    reason: str = ""
    holds: set[str] = field(default_factory=set)
    agl: float = ALTITUDE_M
    config: Any = field(default_factory=lambda: SimpleNamespace(cross_follow=0.1, frame="world"))

    def request_loiter(self, reason: str, on: bool) -> None:
        (self.holds.add if on else self.holds.discard)(reason)


@dataclass
class Aircraft:
    flight: Path
    gcs: tuple[str, int]
    key_file: Path
    fps: float = 5.0
    mode: str = "GUIDED"
    commands: list[tuple[str, dict[str, Any]]] = field(default_factory=list)
    _stop: threading.Event = field(default_factory=threading.Event)
    _thread: threading.Thread | None = None

    def start(self) -> Aircraft:
        self._thread = threading.Thread(target=self._run, name="test-aircraft", daemon=True)
        self._thread.start()
        return self

    def stop(self) -> None:
        self._stop.set()
        if self._thread is not None:
            self._thread.join(15)

    def _on_command(self, cmd: Command) -> tuple[CommandResult, str]:
        self.commands.append((str(cmd.kind), dict(cmd.params)))
        return self.ground.apply(cmd)

    def at_end_of_pipe(self) -> None:
        """The navigator holds at the end of the pipeline (where resume is rejected)."""
        from onboard.navigation.navigator import LoiterReason, NavState

        self.nav.state, self.nav.reason = NavState.LOITERING, LoiterReason.END_OF_PIPELINE.value

    def _set_mode(self, mode: str, *_: Any, **__: Any) -> None:
        self.mode = mode

    def _run(self) -> None:
        from onboard.dataset import FlightReader
        from onboard.link import LinkConfig, LinkSender, load_key_file
        from onboard.mission import mission_for_flight
        from onboard.navigation.navigator import NavState
        from onboard.perception.detector import PipelineDetector

        reader = FlightReader(self.flight, skip_bad=True)
        mission = mission_for_flight(self.flight)
        nav = self.nav = _Navigator(state=NavState.FOLLOWING)
        autopilot = SimpleNamespace(telemetry=SimpleNamespace(armed=True), set_mode=self._set_mode)
        self.ground = GroundControl(nav, autopilot, max_cross_follow(reader.camera, ALTITUDE_M))
        detector = PipelineDetector(reader.camera, mission)
        link = LinkSender(LinkConfig(gcs=self.gcs), key=load_key_file(self.key_file), camera=reader.camera,
                          mission=mission, on_command=self._on_command)
        with link:
            i = 0
            while not self._stop.is_set():
                frame = reader.read_frame(i % len(reader))
                det = detector.detect(frame)
                tel = {"mode": self.mode, "armed": True, "altitude_m": ALTITUDE_M, "battery_pct": 80,
                       "roll": ROLL_RAD, "pitch": PITCH_RAD, "yaw": 0.0}
                link.submit(frame, detection=det, telemetry=tel, t_sensor=time.time(),
                            navigator={**navigator_snapshot(nav, None, self.ground.override, self.ground.max_offset),
                                       "pipeline": bool(det.pipeline)}, extra={"flight": "commandable"})
                i += 1
                self._stop.wait(1.0 / self.fps)
