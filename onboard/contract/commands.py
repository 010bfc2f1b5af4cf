"""Operator commands over the link and their acknowledgements (docs/protocol.md §7).

The ground station's REST API accepts :class:`CommandRequest`, sends ``{"cmd", "params"}``
(:class:`CommandMessage`) and publishes a :class:`CommandAckEvent` (event ``command.ack``) when
the aircraft answers.
"""

from __future__ import annotations

from typing import Any, Literal

from pydantic import ConfigDict, Field

from onboard.contract.base import WireModel

__all__ = ["AckResult", "CommandAckEvent", "CommandMessage", "CommandName", "SetOffsetParams", "SetStreamParams"]

#: the ``cmd`` strings of the wire
CommandName = Literal["loiter", "resume", "rtl", "set_offset", "set_stream"]
#: an ack's result as the ground station reports it (CommandResult names, lower case)
AckResult = Literal["accepted", "rejected", "unsupported", "failed", "no_route", "timeout"]


class SetOffsetParams(WireModel):
    """``set_offset``: the cross-follow offset, metres, + = right of the pipe."""

    model_config = ConfigDict(extra="forbid", strict=True)
    offset_m: float = Field(ge=-1000, le=1000)


class SetStreamParams(WireModel):
    """``set_stream``: any of these (applied by the link itself)."""

    model_config = ConfigDict(extra="forbid", strict=True)
    fps: float | None = Field(None, ge=0.1, le=120)
    jpeg_quality: int | None = Field(None, ge=1, le=100, description="null = adaptive")
    max_kbps: float | None = Field(None, ge=8, le=1e7)
    rgb: bool | None = None
    depth: bool | None = None


class CommandMessage(WireModel):
    """The JSON body of a COMMAND datagram."""

    cmd: str = Field(max_length=32)
    params: dict[str, Any] = Field(default_factory=dict)


class CommandAckEvent(WireModel):
    """The data of a ``command.ack`` event (the aircraft's answer to a REST command)."""

    vehicle_id: str
    request_id: str
    command_id: int | None = None
    command: str
    result: str = Field(description="accepted, rejected, unsupported, failed, no_route or timeout")
    message: str | None = None
    rtt_ms: float | None = None
