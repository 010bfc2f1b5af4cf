"""``GET /api/v1/alerts/{id}/clip`` (metadata), ``clip.mp4`` / ``clip.webm`` (the evidence clip).

The video is served by Starlette's :class:`~starlette.responses.FileResponse`, which answers
``Range`` requests (206, ``Accept-Ranges: bytes``): browsers seek in a ``<video>`` with them.
A clip exists once its window has passed (``clips.after_s`` after the alert's first
observation) and the encoder has written it; before, and for alerts whose clip was not
written (disk full) or was deleted by retention, the answer is 404.
"""

from __future__ import annotations

from pathlib import Path
from typing import Annotated, Any

from fastapi import APIRouter, Depends, HTTPException, Request
from fastapi import Path as FastAPIPath
from fastapi.responses import FileResponse
from pydantic import BaseModel
from sqlalchemy import select
from sqlalchemy.orm import Session

from gcs.auth.deps import require
from gcs.clips.encode import CODECS
from gcs.db.models import Alert, AlertClip

__all__ = ["ClipOut", "clip_file", "router"]

router = APIRouter(prefix="/api/v1", tags=["alerts"])
Viewer = Annotated[Any, Depends(require("viewer"))]
AlertId = Annotated[int, FastAPIPath(ge=1, le=2**63 - 1)]


class ClipOut(BaseModel):
    """An alert's clip: times are aircraft sensor seconds; ``url`` the video's address.
    ``available`` False (and the rest null) while there is none (not written yet, not written
    because the disk was full, or deleted by retention): a 200, so a page polling it logs no error."""

    alert_id: int
    available: bool
    codec: str | None = None
    mime: str | None = None
    url: str | None = None
    frames: int | None = None
    t_start: float | None = None
    t_end: float | None = None
    window_start: float | None = None
    window_end: float | None = None
    width: int | None = None
    height: int | None = None
    bytes: int | None = None
    encode_ms: float | None = None


def clip_file(data_dir: Path, rel: str) -> Path | None:
    """The clip file a row names, only when it is a regular file inside ``DATA_DIR/clips``."""
    root = (Path(data_dir) / "clips").resolve()
    try:
        path = (Path(data_dir) / rel).resolve()
    except (OSError, ValueError, RuntimeError):
        return None
    if not path.is_relative_to(root) or path == root or not path.is_file():
        return None
    return path


def _clip(request: Request, alert_id: int, required: bool = True) -> AlertClip | None:
    with Session(request.app.state.engine) as s:
        if s.get(Alert, alert_id) is None:
            raise HTTPException(404, f"alert {alert_id} not found")
        row = s.execute(select(AlertClip).where(AlertClip.alert_id == alert_id)).scalar()
        if row is None:
            if required:
                raise HTTPException(404, f"alert {alert_id} has no clip (yet)")
            return None
        s.expunge(row)
        return row


@router.get("/alerts/{alert_id}/clip", summary="The alert's evidence clip: metadata", response_model=ClipOut)
def clip_info(request: Request, alert_id: AlertId, _: Viewer) -> ClipOut:
    c = _clip(request, alert_id, required=False)
    if c is None or clip_file(request.app.state.settings.data_dir, c.path) is None:
        return ClipOut(alert_id=alert_id, available=False)
    suffix = CODECS[c.codec][1] if c.codec in CODECS else ".mp4"
    return ClipOut(alert_id=alert_id, available=True, codec=c.codec, mime=CODECS.get(c.codec, CODECS["h264"])[3],
                   url=f"/api/v1/alerts/{alert_id}/clip{suffix}", frames=c.frames, t_start=c.t_start,
                   t_end=c.t_end, window_start=c.window_start, window_end=c.window_end, width=c.width,
                   height=c.height, bytes=c.bytes, encode_ms=c.encode_ms)


def _video(request: Request, alert_id: int, codec: str) -> FileResponse:
    c = _clip(request, alert_id)
    assert c is not None
    if c.codec != codec:
        raise HTTPException(404, f"alert {alert_id}: the clip is {c.codec} ({CODECS[c.codec][1] if c.codec in CODECS else '?'})")
    path = clip_file(request.app.state.settings.data_dir, c.path)
    if path is None:
        raise HTTPException(404, f"alert {alert_id}: clip file missing")
    return FileResponse(path, media_type=CODECS[codec][3], headers={"Cache-Control": "no-cache"})


@router.get("/alerts/{alert_id}/clip.mp4", summary="The alert's evidence clip (H.264 MP4, range requests)",
            response_class=FileResponse)
def clip_mp4(request: Request, alert_id: AlertId, _: Viewer) -> FileResponse:
    return _video(request, alert_id, "h264")


@router.get("/alerts/{alert_id}/clip.webm", summary="The alert's evidence clip (VP9 WebM, range requests)",
            response_class=FileResponse)
def clip_webm(request: Request, alert_id: AlertId, _: Viewer) -> FileResponse:
    return _video(request, alert_id, "vp9")
