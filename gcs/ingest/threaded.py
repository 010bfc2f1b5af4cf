"""The asyncio :class:`Receiver` on its own event-loop thread, for synchronous callers.

For code that is not itself async (a sync FastAPI route, a worker-thread station, scripts)::

    rx = start_receiver_thread("0.0.0.0", 14600, keyring, on_frame=station.submit)
    rx.stats()
    fut = rx.send_command("uav1", "loiter", on_ack=print)   # returns at once; fut.command_id
    ack = rx.send_command("uav1", "rtl")                     # blocks until acked / timed out
    rx.stop()

``on_frame`` runs on the receiver thread: it must be thread-safe and quick (hand over to a
queue). Everything else is the same object as ``start_receiver`` returns (``rx.receiver``).
"""

from __future__ import annotations

import asyncio
import concurrent.futures
import threading
from collections.abc import Callable
from typing import Any

from gcs.ingest.receiver import FrameCallback, Receiver, ReceiverConfig
from gcs.ingest.types import ReceivedFrame
from onboard.link.auth import Keyring, load_keyring
from onboard.link.messages import CommandAck

__all__ = ["ThreadedReceiver", "start_receiver_thread"]


class ThreadedReceiver:
    """See the module docstring."""

    def __init__(self, host: str, port: int, keyring: Keyring | None = None, on_frame: FrameCallback | None = None,
                 *, key_file: str | None = None, insecure: bool = False, config: ReceiverConfig | None = None):
        if keyring is None and key_file:
            keyring = load_keyring(key_file)
        self.receiver = Receiver(keyring, on_frame, insecure=insecure, config=config)
        self._host, self._port = host, port
        self._loop = asyncio.new_event_loop()
        self._thread = threading.Thread(target=self._loop.run_forever, name="ingest-loop", daemon=True)
        self._stopped = False

    def start(self, timeout: float = 10.0) -> ThreadedReceiver:
        """Start the thread and bind the socket; raises OSError if the address is unusable."""
        self._thread.start()
        asyncio.run_coroutine_threadsafe(self.receiver.start(self._host, self._port), self._loop).result(timeout)
        return self

    def _call(self, fn: Callable[[], Any], timeout: float = 5.0) -> Any:
        async def run() -> Any:
            return fn()

        return asyncio.run_coroutine_threadsafe(run(), self._loop).result(timeout)

    @property
    def address(self) -> tuple[str, int]:
        return self._call(lambda: self.receiver.address)

    def stats(self) -> dict[str, Any]:
        return self._call(self.receiver.stats)

    def latest(self, vehicle_id: str) -> ReceivedFrame | None:
        return self._call(lambda: self.receiver.latest(vehicle_id))

    def vehicles(self) -> list[str]:
        return self._call(self.receiver.vehicles)

    def send_command(self, vehicle_id: str, kind: str, params: dict[str, Any] | None = None, *,
                     timeout: float | None = None, retry_interval: float | None = None,
                     on_ack: Callable[[CommandAck], Any] | None = None,
                     wait: bool | None = None) -> CommandAck | concurrent.futures.Future[CommandAck]:
        """Send with retries.

        ``wait=True`` blocks and returns the :class:`CommandAck`; ``wait=False`` returns at once
        a Future of it that also has a ``command_id`` attribute. The default waits unless
        ``on_ack`` is given: ``on_ack(ack)`` is then called on the receiver thread when the
        outcome is known (including TIMEOUT / NO_ROUTE). Raises ValueError for malformed
        parameters, before anything is sent.
        """
        from onboard.link.messages import validate_command

        err = validate_command(str(kind), dict(params or {}))
        if err:
            raise ValueError(err)
        if wait is None:
            wait = on_ack is None
        cid = self.receiver.new_command_id()

        async def run() -> CommandAck:
            ack = await self.receiver.send_command(vehicle_id, kind, params, timeout=timeout,
                                                   retry_interval=retry_interval, command_id=cid)
            if on_ack is not None:
                on_ack(ack)
            return ack

        fut = asyncio.run_coroutine_threadsafe(run(), self._loop)
        fut.command_id = cid  # type: ignore[attr-defined]
        if not wait:
            return fut
        budget = (timeout if timeout is not None else self.receiver.config.command_timeout_s) + 5.0
        return fut.result(budget)

    def stop(self, timeout: float = 5.0) -> None:
        """Close the receiver and end the thread (idempotent)."""
        if self._stopped:
            return
        self._stopped = True
        if self._thread.is_alive():
            try:
                asyncio.run_coroutine_threadsafe(self.receiver.close(), self._loop).result(timeout)
            finally:
                self._loop.call_soon_threadsafe(self._loop.stop)
                self._thread.join(timeout)
        self._loop.close()

    close = stop


def start_receiver_thread(host: str, port: int, keyring: Keyring | None = None, on_frame: FrameCallback | None = None,
                          **kwargs: Any) -> ThreadedReceiver:
    """Create and start a :class:`ThreadedReceiver` (kwargs: key_file, insecure, config)."""
    return ThreadedReceiver(host, port, keyring, on_frame, **kwargs).start()
