"""Message bodies other than image fragments: metadata, calibration, mission, commands, acks.

Layouts (big-endian; the common header of protocol.py comes first):

- ``META``: ``u8 count`` then ``count`` records; record = ``u32 frame, f64 t_sensor,
  f64 t_sent, u8 parts, u8 encoding, u16 length`` + ``length`` bytes of JSON (encoding 0),
  zlib-compressed JSON (encoding 1) or raw DEFLATE with the preset dictionary
  :data:`META_ZDICT` (encoding 2, RFC 1951 + zlib's ``zdict``; what the sender uses: it
  halves a realistic record, 585 -> 336 bytes, so two records fit one datagram). ``parts`` bit 0 = depth, bit 1 = RGB will follow for
  this frame (0 = metadata only). The first record is the datagram's own frame; a second one,
  when present, repeats the previous frame's record (piggy-backed redundancy).
- ``CALIB`` / ``MISSION``: ``u8 encoding`` + JSON of ``CameraModel.to_dict()`` /
  ``Mission.model_dump()``.
- ``COMMAND``: ``u32 command_id, f64 t_issued, u8 encoding`` + JSON ``{"cmd": str, "params": {}}``.
- ``ACK``: ``u32 command_id, u8 result`` + UTF-8 message (at most 256 bytes).
"""

from __future__ import annotations

import json
import math
import struct
import zlib
from dataclasses import dataclass, field
from enum import IntEnum, StrEnum
from typing import Any

from onboard.link.protocol import ProtocolError

__all__ = [
    "META_ZDICT",
    "PART_DEPTH",
    "PART_RGB",
    "Command",
    "CommandAck",
    "CommandResult",
    "CommandType",
    "FrameMeta",
    "decode_ack",
    "decode_command",
    "decode_json_body",
    "decode_meta",
    "encode_ack",
    "encode_command",
    "encode_json_body",
    "encode_meta",
    "encode_meta_record",
    "validate_command",
]

PART_DEPTH = 0x01
PART_RGB = 0x02
ENC_JSON = 0
ENC_ZLIB_JSON = 1
ENC_DICT_JSON = 2

ENC_DICT_V2_JSON = 3

# Preset DEFLATE dictionaries (never change one once published): the compact JSON of a typical
# metadata object, so that key names and common values cost a back-reference instead of
# literals. docs/protocol.md reproduces both byte for byte. Encoding 2 (META_ZDICT_V1) is the
# first one, whose telemetry keys (vx, vy, vz, rssi, gps_fix, local) nothing sends; encoding 3
# (META_ZDICT) has exactly the keys of the contract (onboard.contract.FrameMetadata; checked by
# tests/test_api_schemas.py). Senders use encoding 3; receivers read both.
META_ZDICT_V1 = (
    b'{"index":0,"stamp":0.0,"telemetry":{"lat":0.0,"lon":0.0,"alt":0.0,"rel_alt":0.0,"roll":0.0,'
    b'"pitch":0.0,"yaw":0.0,"vx":0.0,"vy":0.0,"vz":0.0,"mode":"GUIDED","armed":true,"battery_v":0.0,'
    b'"battery_pct":0,"rssi":0,"gps_fix":3,"local":[0.0,0.0,0.0]},"detection":{"frame":0,"pipeline":true,'
    b'"ms":0.0,"plane":[0.0,0.0,0.0,0.0],"segments":[{"endpoints":[[0.0,0.0,0.0],[0.0,0.0,0.0]],'
    b'"height":0.0,"score":0.0}],"reason":"no valid depth"},"navigator":{"state":"following","reason":"",'
    b'"current":[0.0,0.0,0.0],"target":[0.0,0.0,0.0],"future":[0.0,0.0,0.0],"heading_deg":0.0,'
    b'"cross_track_m":0.0,"offset_m":0.0},"pose":[0.0,0.0,0.0,0.0,0.0,0.0,1.0],"link":{"q":80,"kbps":0.0},'
    b'"truncated":false}'
)
META_ZDICT = (
    b'{"index":0,"stamp":0.0,"telemetry":{"mode":"GUIDED","armed":true,"altitude_m":0.0,"heading_deg":0.0,'
    b'"ground_speed_mps":0.0,"local_ned":[0.0,0.0,0.0],"velocity_ned":[0.0,0.0,0.0],"roll":0.0,"pitch":0.0,'
    b'"yaw":0.0,"battery_v":0.0,"battery_pct":0,"lat":0.0,"lon":0.0,"alt":0.0,"rel_alt":0.0,'
    b'"home":{"lat":0.0,"lon":0.0,"alt":0.0},"heartbeat_age_s":0.0},"detection":{"frame":0,"pipeline":true,'
    b'"ms":0.0,"plane":[0.0,0.0,0.0,0.0],"segments":[{"endpoints":[[0.0,0.0,0.0],[0.0,0.0,0.0]],'
    b'"height":0.0,"score":0.0}],"reason":"no valid depth"},"navigator":{"state":"following","reason":"",'
    b'"offset_m":0.0,"frame":"world","agl_m":0.0,"current":[0.0,0.0],"target":[0.0,0.0],"future":[0.0,0.0],'
    b'"heading_deg":0.0,"cross_track_m":0.0,"tad_m":0.0,"proximity_m":0.0,"leg":0,"pipeline":true},'
    b'"pose":[0.0,0.0,0.0,0.0,0.0,0.0,1.0],"link":{"q":80,"kbps":0.0},"truncated":false,"flight":""}'
)
_ZDICTS = {ENC_DICT_JSON: META_ZDICT_V1, ENC_DICT_V2_JSON: META_ZDICT}
MAX_JSON = 64 * 1024  # decompressed size limit of any JSON body
_REC = struct.Struct(">IddBBH")  # 24 bytes
_CMD = struct.Struct(">IdB")
_ACK = struct.Struct(">IB")


def _dumps(obj: Any) -> bytes:
    return json.dumps(obj, separators=(",", ":"), allow_nan=False, default=_json_default).encode()


def _json_default(o: Any) -> Any:
    """numpy scalars/arrays and other simple objects in telemetry dicts."""
    if hasattr(o, "tolist"):
        return o.tolist()
    if hasattr(o, "item"):
        return o.item()
    if hasattr(o, "to_json"):
        return o.to_json()
    raise TypeError(f"{type(o).__name__} is not JSON serialisable")


def encode_json_body(obj: Any, dictionary: bool = False) -> tuple[int, bytes]:
    """``(encoding, bytes)``: the smallest of plain JSON and compressed JSON.

    ``dictionary``: compress with the metadata preset dictionary (encoding 3) instead of
    plain zlib (encoding 1).
    """
    raw = _dumps(obj)
    if len(raw) > 64:
        if dictionary:
            co = zlib.compressobj(9, zlib.DEFLATED, -15, 9, zlib.Z_DEFAULT_STRATEGY, META_ZDICT)
            comp, enc = co.compress(raw) + co.flush(), ENC_DICT_V2_JSON
        else:
            comp, enc = zlib.compress(raw, 6), ENC_ZLIB_JSON
        if len(comp) < len(raw):
            return enc, comp
    return ENC_JSON, raw


def decode_json_body(encoding: int, data: bytes | memoryview) -> Any:
    """Inverse of :func:`encode_json_body`; raises :class:`ProtocolError`."""
    if encoding in (ENC_ZLIB_JSON, ENC_DICT_JSON, ENC_DICT_V2_JSON):
        d = zlib.decompressobj() if encoding == ENC_ZLIB_JSON else zlib.decompressobj(-15, zdict=_ZDICTS[encoding])
        try:
            raw = d.decompress(bytes(data), MAX_JSON + 1)
        except zlib.error as exc:
            raise ProtocolError(f"corrupt compressed JSON ({exc})") from exc
        if len(raw) > MAX_JSON or d.unconsumed_tail:
            raise ProtocolError("compressed JSON too large")
    elif encoding == ENC_JSON:
        raw = bytes(data)
    else:
        raise ProtocolError(f"unknown body encoding {encoding}")
    try:
        return json.loads(raw)
    except (ValueError, UnicodeDecodeError, RecursionError) as exc:
        raise ProtocolError(f"invalid JSON body ({exc})") from exc


# ------------------------------------------------------------------ metadata
@dataclass
class FrameMeta:
    """Per-frame metadata record. ``info`` is the JSON object (telemetry, detection, ...);
    on the receive side ``payload``/``encoding`` hold it undecoded until needed."""

    frame: int
    t_sensor: float
    t_sent: float
    parts: int
    info: dict[str, Any] | None = None
    encoding: int = ENC_JSON
    payload: bytes = b""

    def decoded(self) -> dict[str, Any]:
        """The JSON object (decoded lazily on the receive side); raises :class:`ProtocolError`."""
        if self.info is None:
            obj = decode_json_body(self.encoding, self.payload)
            if not isinstance(obj, dict):
                raise ProtocolError("metadata body is not a JSON object")
            self.info = obj
        return self.info


def encode_meta_record(frame: int, t_sensor: float, t_sent: float, parts: int, info: dict[str, Any]) -> bytes:
    enc, body = encode_json_body(info, dictionary=True)
    if len(body) > 0xFFFF:
        raise ValueError("metadata record too large")
    return _REC.pack(frame & 0xFFFFFFFF, t_sensor, t_sent, parts, enc, len(body)) + body


def encode_meta(records: list[bytes]) -> bytes:
    """A META body from already encoded records (first = this datagram's frame)."""
    if not 1 <= len(records) <= 255:
        raise ValueError("a META datagram holds 1..255 records")
    return bytes([len(records)]) + b"".join(records)


def decode_meta(body: memoryview) -> list[FrameMeta]:
    """Records of a META body (JSON left undecoded); raises :class:`ProtocolError`."""
    if len(body) < 1:
        raise ProtocolError("empty META body")
    count = body[0]
    if count == 0:
        raise ProtocolError("META without records")
    pos = 1
    out = []
    for _ in range(count):
        if pos + _REC.size > len(body):
            raise ProtocolError("META record truncated")
        frame, t_sensor, t_sent, parts, enc, length = _REC.unpack_from(body, pos)
        pos += _REC.size
        if pos + length > len(body):
            raise ProtocolError("META payload truncated")
        if enc not in (ENC_JSON, ENC_ZLIB_JSON, ENC_DICT_JSON, ENC_DICT_V2_JSON) or parts & ~(PART_DEPTH | PART_RGB):
            raise ProtocolError("META record with unknown encoding or parts")
        if not (math.isfinite(t_sensor) and math.isfinite(t_sent)):
            raise ProtocolError("META record with non-finite timestamps")
        out.append(FrameMeta(frame, t_sensor, t_sent, parts, None, enc, bytes(body[pos:pos + length])))
        pos += length
    if pos != len(body):
        raise ProtocolError("trailing bytes after META records")
    return out


# ------------------------------------------------------------------ commands
class CommandType(StrEnum):
    """Operator commands (the ``cmd`` string on the wire)."""

    LOITER = "loiter"  # loiter here (hold position over the current point)
    RESUME = "resume"  # resume following the pipeline
    RTL = "rtl"  # return to launch
    SET_OFFSET = "set_offset"  # params: offset_m (cross-follow offset, m, + = right of the pipe)
    SET_STREAM = "set_stream"  # params: any of fps, jpeg_quality (null = adaptive), max_kbps, rgb, depth


class CommandResult(IntEnum):
    """Ack results. 0..3 travel on the wire; TIMEOUT/NO_ROUTE are produced by the ground only."""

    ACCEPTED = 0
    REJECTED = 1
    UNSUPPORTED = 2
    FAILED = 3
    NO_ROUTE = 253  # ground: no datagram from that vehicle yet, address unknown
    TIMEOUT = 254  # ground: no ack before the deadline


@dataclass
class Command:
    """A ground command. ``command_id`` identifies it across retries (the aircraft applies it once)."""

    command_id: int
    kind: str
    params: dict[str, Any] = field(default_factory=dict)
    t_issued: float = 0.0


@dataclass
class CommandAck:
    command_id: int
    result: CommandResult
    message: str = ""
    attempts: int = 0  # ground side: how many times the command was sent
    rtt_ms: float | None = None  # ground side: first send -> ack

    @property
    def ok(self) -> bool:
        return self.result is CommandResult.ACCEPTED


_STREAM_KEYS = {"fps", "jpeg_quality", "max_kbps", "rgb", "depth"}


def validate_command(kind: str, params: dict[str, Any]) -> str | None:
    """None when ``kind``/``params`` are a well-formed command, else the reason (one line).

    Unknown kinds are not an error here (the aircraft answers ``unsupported``).
    """
    if not isinstance(params, dict):
        return "params must be an object"

    def num(name: str, lo: float, hi: float, allow_none: bool = False) -> str | None:
        v = params.get(name)
        if v is None and allow_none:
            return None
        if isinstance(v, bool) or not isinstance(v, int | float) or not math.isfinite(v) or not lo <= v <= hi:
            return f"{name} must be a number in [{lo}, {hi}]"
        return None

    if kind == CommandType.SET_OFFSET:
        return num("offset_m", -1000.0, 1000.0)
    if kind == CommandType.SET_STREAM:
        unknown = set(params) - _STREAM_KEYS
        if unknown:
            return f"unknown set_stream parameter(s): {', '.join(sorted(unknown))}"
        if not params:
            return "set_stream needs at least one of " + ", ".join(sorted(_STREAM_KEYS))
        for name, lo, hi, none_ok in (("fps", 0.1, 120.0, False), ("jpeg_quality", 1, 100, True),
                                      ("max_kbps", 8.0, 1e7, False)):
            if name in params:
                err = num(name, lo, hi, none_ok)
                if err:
                    return err
        for name in ("rgb", "depth"):
            if name in params and not isinstance(params[name], bool):
                return f"{name} must be true or false"
        return None
    if kind in (CommandType.LOITER, CommandType.RESUME, CommandType.RTL):
        return None
    return None


def encode_command(cmd: Command) -> bytes:
    enc, body = encode_json_body({"cmd": str(cmd.kind), "params": cmd.params})
    return _CMD.pack(cmd.command_id & 0xFFFFFFFF, cmd.t_issued, enc) + body


def decode_command(body: memoryview) -> Command:
    if len(body) < _CMD.size:
        raise ProtocolError("COMMAND truncated")
    cid, t_issued, enc = _CMD.unpack_from(body)
    obj = decode_json_body(enc, body[_CMD.size:])
    if not isinstance(obj, dict) or not isinstance(obj.get("cmd"), str) or not isinstance(obj.get("params", {}), dict):
        raise ProtocolError("COMMAND body must be {\"cmd\": str, \"params\": object}")
    return Command(cid, obj["cmd"], dict(obj.get("params", {})), t_issued if math.isfinite(t_issued) else 0.0)


def encode_ack(ack: CommandAck) -> bytes:
    result = int(ack.result)
    if result > 3:
        raise ValueError("only ACCEPTED/REJECTED/UNSUPPORTED/FAILED travel on the wire")
    msg = ack.message.encode("utf-8")[:256]
    return _ACK.pack(ack.command_id & 0xFFFFFFFF, result) + msg


def decode_ack(body: memoryview) -> CommandAck:
    if len(body) < _ACK.size or len(body) > _ACK.size + 256:
        raise ProtocolError("ACK of wrong size")
    cid, result = _ACK.unpack_from(body)
    if result > 3:
        raise ProtocolError(f"ACK with unknown result {result}")
    msg = bytes(body[_ACK.size:]).decode("utf-8", errors="replace")
    return CommandAck(cid, CommandResult(result), msg)
