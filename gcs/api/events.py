"""``/api/v1/events`` (Server-Sent Events) and ``/api/v1/ws`` (WebSocket): the live event stream."""

from __future__ import annotations

import asyncio
import contextlib
import threading
import time
from collections.abc import AsyncIterator
from typing import Annotated

from fastapi import APIRouter, Query, Request, WebSocket, WebSocketDisconnect
from fastapi.responses import StreamingResponse

from gcs.api.deps import MAX_ID, Viewer
from gcs.api.problems import Problem
from gcs.events import EventBus

__all__ = ["last_event_id", "router"]

router = APIRouter(prefix="/api/v1", tags=["events"])

#: seconds between SSE keep-alive comments when no event flows
KEEP_ALIVE_S = 15.0


def last_event_id(value: str | None) -> int | None:
    """``Last-Event-ID`` as an event id: ASCII digits, at most 19 (a signed 64-bit id); 400 otherwise
    (a Unicode digit such as "²" or a 5,000-digit number is refused, not a 500)."""
    if value is None or value.strip() == "":
        return None
    v = value.strip()
    if not (v.isascii() and v.isdigit() and len(v) <= 19) or int(v) > MAX_ID:
        raise Problem(400, "Last-Event-ID: expected an event id (decimal, at most 19 digits)")
    return int(v)


def _prefixes(types: str | None) -> list[str] | None:
    return [t.strip() for t in types.split(",") if t.strip()] if types else None


@router.get("/events", summary="Server-Sent Events stream (docs/api.md)", response_class=StreamingResponse)
async def events(request: Request, _: Viewer, types: Annotated[str | None, Query(max_length=500)] = None) \
        -> StreamingResponse:
    bus: EventBus = request.app.state.bus
    after = last_event_id(request.headers.get("last-event-id"))
    sub = bus.subscribe(_prefixes(types), loop=asyncio.get_running_loop(), after_id=after)
    stopping: threading.Event = request.app.state.stopping

    async def stream() -> AsyncIterator[str]:
        try:
            yield "retry: 2000\n\n"
            last_beat = time.monotonic()
            while not stopping.is_set():
                ev = await sub.aget(timeout=1.0)
                if ev is not None:
                    yield ev.sse()
                    continue
                if await request.is_disconnected():
                    break
                if time.monotonic() - last_beat >= KEEP_ALIVE_S:
                    last_beat = time.monotonic()
                    yield ": keep-alive\n\n"
        finally:
            sub.close()

    return StreamingResponse(stream(), media_type="text/event-stream",
                             headers={"Cache-Control": "no-cache", "X-Accel-Buffering": "no"})


@router.websocket("/ws")
async def ws_events(websocket: WebSocket) -> None:
    principal = websocket.app.state.auth.authenticate(websocket)
    if principal is None:
        await websocket.close(code=4401, reason="authentication required")
        return
    await websocket.accept()
    sub = websocket.app.state.bus.subscribe(_prefixes(websocket.query_params.get("types")),
                                            loop=asyncio.get_running_loop())
    stopping: threading.Event = websocket.app.state.stopping
    try:
        while not stopping.is_set():
            ev = await sub.aget(timeout=1.0)
            if ev is not None:
                await websocket.send_text(ev.to_json())
    except (WebSocketDisconnect, RuntimeError):
        pass
    finally:
        sub.close()
        with contextlib.suppress(RuntimeError):
            await websocket.close()
