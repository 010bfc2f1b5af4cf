"""``GET /api/v1/link/rejected``: datagrams the link refused, per source address and reason.

The dashboard shows them as "datagrams from 127.0.0.1:50123 with an unknown key" (issue 20
item 4): an aircraft flown with the wrong key file otherwise simply never appears. The figures
are the receiver's (gcs/ingest/rejected.py), counted since the station started.
"""

from __future__ import annotations

from typing import Annotated, Any, Literal

from fastapi import APIRouter, Depends, Request
from pydantic import BaseModel

from gcs.auth.deps import require
from gcs.ingest.rejected import REASON_TEXT

__all__ = ["RejectedSource", "RejectedSources", "router"]

router = APIRouter(prefix="/api/v1", tags=["link"])


class RejectedSource(BaseModel):
    source: str
    reason: Literal["unknown_key", "wrong_key", "unauthenticated"]
    count: int
    vehicle_id: str | None = None
    first_seen: float
    last_seen: float
    text: str  # e.g. "1200 datagrams from 127.0.0.1:50123 with an unknown key"


class RejectedSources(BaseModel):
    items: list[RejectedSource]


def _text(row: dict[str, Any]) -> str:
    claim = f" (claiming vehicle {row['vehicle_id']})" if row.get("vehicle_id") else ""
    n = int(row["count"])
    return (f"{n} datagram{'s' if n != 1 else ''} from {row['source']} with "
            f"{REASON_TEXT.get(row['reason'], row['reason'])}{claim}")


@router.get("/link/rejected", response_model=RejectedSources, summary="Datagrams refused per source and reason")
def rejected_sources(request: Request, _: Annotated[Any, Depends(require("viewer"))]) -> RejectedSources:
    station = request.app.state.station
    rows = station.rejected_sources() if hasattr(station, "rejected_sources") else []
    items = [RejectedSource(**{k: r.get(k) for k in ("source", "reason", "count", "vehicle_id",
                                                       "first_seen", "last_seen")}, text=_text(r))
             for r in rows if r.get("reason") in REASON_TEXT]
    return RejectedSources(items=items)
