"""Helpers for the MAVLink tests: a simulated autopilot served from a thread on a real UDP socket."""

from __future__ import annotations

import contextlib
import threading
import time
from collections.abc import Callable, Iterator
from typing import Any

from onboard.autopilot.client import AutopilotClient
from onboard.sim.autopilot import SimAutopilot


@contextlib.contextmanager
def running_sim(**kwargs: Any) -> Iterator[SimAutopilot]:
    """A :class:`SimAutopilot` on ``udpin:127.0.0.1:<free port>`` running in a daemon thread."""
    sim = SimAutopilot(listen=["udpin:127.0.0.1:0"], **kwargs)
    th = threading.Thread(target=sim.run, kwargs={"duration": 120.0}, daemon=True)
    th.start()
    try:
        yield sim
    finally:
        sim.stop()
        th.join(timeout=5)


def client_for(sim: SimAutopilot, **kwargs: Any) -> AutopilotClient:
    c = AutopilotClient(f"udpout:127.0.0.1:{sim.address[1]}", **kwargs)
    c.connect(timeout=10.0)
    return c


def spin(client: AutopilotClient, seconds: float, each: Callable[[], None] | None = None, period: float = 0.05) -> None:
    """Service the link for ``seconds`` (heartbeats + telemetry), calling ``each`` every ``period``."""
    end = time.monotonic() + seconds
    while time.monotonic() < end:
        client.service()
        if each is not None:
            each()
        client.poll(timeout=period)


def wait_until(pred: Callable[[], bool], timeout: float, client: AutopilotClient | None = None) -> bool:
    end = time.monotonic() + timeout
    while time.monotonic() < end:
        if client is not None:
            client.service()
            client.poll(timeout=0.05)
        else:
            time.sleep(0.05)
        if pred():
            return True
    return False
