"""Wire format of the link: one authenticated header per UDP datagram (``docs/protocol.md``).

Every datagram, in both directions, is::

    offset size  field
    0      2     magic  b"PW"
    2      1     version (1)
    3      1     message type (:class:`MsgType`)
    4      1     flags: bit 0 = HMAC tag present (else CRC-32), bit 1 = sent by the ground
    5      1     vehicle id length n (1..32)
    6      4     key id (uint32, 0 when insecure)
    10     4     session (uint32, random per sender start)
    14     8     sequence number (uint64, per sender, +1 per datagram)
    22     n     vehicle id (ASCII)
    22+n   ...   body (per message type, see messages.py / bundle.py)
    end-16 16    HMAC-SHA256(key, everything before the tag) truncated to 16 bytes
                 (insecure mode: end-4, 4, CRC-32 of everything before it)

All integers are big-endian. A datagram never exceeds :data:`MAX_DATAGRAM` bytes of UDP
payload so that it is never IP-fragmented on a 1280-byte IPv6 / typical radio MTU.

Parsing never raises anything but :class:`ProtocolError`; the receive loops count and drop.
"""

from __future__ import annotations

import hmac
import itertools
import os
import struct
import time
import zlib
from enum import IntEnum
from typing import NamedTuple

__all__ = [
    "FLAG_AUTH",
    "FLAG_GROUND",
    "HEADER",
    "MAGIC",
    "MAX_DATAGRAM",
    "TAG_LEN",
    "VERSION",
    "Header",
    "MsgType",
    "PacketWriter",
    "ProtocolError",
    "check_vehicle_id",
    "compute_tag",
    "parse_header",
    "verify",
]

MAGIC = b"PW"
VERSION = 1
MAX_DATAGRAM = 1200
TAG_LEN = 16
CRC_LEN = 4
MAX_VEHICLE_ID = 32
FLAG_AUTH = 0x01
FLAG_GROUND = 0x02
HEADER = struct.Struct(">2sBBBBIIQ")  # 22 bytes
_CRC = struct.Struct(">I")
_VID_CACHE: dict[bytes, str] = {}


class ProtocolError(ValueError):
    """A datagram is truncated, malformed or of an unknown version/type."""


class MsgType(IntEnum):
    """Message types (wire values). 1..15 aircraft -> ground, 16..31 ground -> aircraft."""

    META = 1  # per-frame metadata/telemetry record(s)
    FRAG = 2  # one fragment (data or parity) of a frame's image bundle
    CALIB = 3  # camera calibration (CameraModel.to_dict())
    MISSION = 4  # mission parameters (Mission)
    ACK = 5  # acknowledgement of a ground command
    COMMAND = 16  # operator command to the aircraft


_TYPES = {int(t): t for t in MsgType}
AIR_TYPES = frozenset({MsgType.META, MsgType.FRAG, MsgType.CALIB, MsgType.MISSION, MsgType.ACK})
GROUND_TYPES = frozenset({MsgType.COMMAND})


class Header(NamedTuple):
    """The parsed common header; ``body`` is the message body (tag/CRC removed)."""

    type: int
    flags: int
    key_id: int
    session: int
    seq: int
    vehicle_id: str
    body: memoryview
    signed_len: int  # bytes covered by the tag/CRC

    @property
    def authenticated(self) -> bool:
        return bool(self.flags & FLAG_AUTH)

    @property
    def from_ground(self) -> bool:
        return bool(self.flags & FLAG_GROUND)


def check_vehicle_id(vehicle_id: str) -> bytes:
    """The ASCII bytes of a valid vehicle id (1..32 printable ASCII, no spaces); raises ValueError."""
    b = vehicle_id.encode("ascii", errors="strict") if vehicle_id.isascii() else b""
    if not 1 <= len(b) <= MAX_VEHICLE_ID or not all(33 <= c < 127 for c in b):
        raise ValueError(f"invalid vehicle id {vehicle_id!r}: use 1..32 printable ASCII characters, no spaces")
    return b


def parse_header(data: bytes) -> Header:
    """Split a datagram into header fields and body; checks sizes, magic, version, CRC (insecure).

    The HMAC tag, when present, is NOT verified here (the key depends on the key id):
    call :func:`verify` next.
    """
    n = len(data)
    if n > MAX_DATAGRAM:
        raise ProtocolError(f"datagram of {n} bytes exceeds {MAX_DATAGRAM}")
    if n < HEADER.size + 1 + CRC_LEN:
        raise ProtocolError(f"datagram of {n} bytes is shorter than a header")
    magic, version, mtype, flags, vlen, key_id, session, seq = HEADER.unpack_from(data)
    if magic != MAGIC:
        raise ProtocolError("bad magic")
    if version != VERSION:
        raise ProtocolError(f"unsupported protocol version {version}")
    if flags & ~(FLAG_AUTH | FLAG_GROUND):
        raise ProtocolError(f"unknown flags 0x{flags:02x}")
    if not 1 <= vlen <= MAX_VEHICLE_ID:
        raise ProtocolError(f"vehicle id length {vlen} out of range")
    trailer = TAG_LEN if flags & FLAG_AUTH else CRC_LEN
    body_start = HEADER.size + vlen
    signed_len = n - trailer
    if signed_len < body_start:
        raise ProtocolError("datagram truncated inside its header")
    vid_b = data[HEADER.size:body_start]
    vid = _VID_CACHE.get(vid_b)
    if vid is None:
        if not all(33 <= c < 127 for c in vid_b):
            raise ProtocolError("vehicle id is not printable ASCII")
        vid = vid_b.decode("ascii")
        if len(_VID_CACHE) < 256:
            _VID_CACHE[bytes(vid_b)] = vid
    if not flags & FLAG_AUTH:
        (crc,) = _CRC.unpack_from(data, signed_len)
        if zlib.crc32(memoryview(data)[:signed_len]) != crc:
            raise ProtocolError("CRC mismatch")
    mt = _TYPES.get(mtype)
    if mt is None:
        raise ProtocolError(f"unknown message type {mtype}")
    return Header(mt, flags, key_id, session, seq, vid, memoryview(data)[body_start:signed_len], signed_len)


def compute_tag(key: bytes, signed: bytes | memoryview) -> bytes:
    """HMAC-SHA256 over ``signed`` truncated to :data:`TAG_LEN` bytes."""
    return hmac.digest(key, signed, "sha256")[:TAG_LEN]


def verify(data: bytes, header: Header, key: bytes) -> bool:
    """True when the datagram carries a tag and it matches ``key`` (constant-time compare)."""
    if not header.authenticated:
        return False
    mv = memoryview(data)
    return hmac.compare_digest(compute_tag(key, mv[: header.signed_len]), mv[header.signed_len:])


class PacketWriter:
    """Builds datagrams of one sender: header, sequence numbers, tag or CRC.

    ``key=None`` means insecure (CRC-32 trailer, key id 0). Sequence numbers start at the
    wall clock in microseconds (or ``seq_start``) so that a restarted sender continues above
    the values its previous run used and the receiver's replay window accepts it; +1 per
    datagram. Thread-safe: ``next()`` on an ``itertools.count`` is atomic under the GIL.
    """

    def __init__(self, vehicle_id: str, key_id: int = 0, key: bytes | None = None, from_ground: bool = False,
                 session: int | None = None, seq_start: int | None = None):
        self.vehicle_id = vehicle_id
        self._vid = check_vehicle_id(vehicle_id)
        self.key = key
        self.key_id = key_id if key is not None else 0
        self.flags = (FLAG_AUTH if key is not None else 0) | (FLAG_GROUND if from_ground else 0)
        self.session = session if session is not None else int.from_bytes(os.urandom(4), "big")
        start = seq_start if seq_start is not None else time.time_ns() // 1000
        self._seq = itertools.count(start)
        self.trailer = TAG_LEN if key is not None else CRC_LEN
        self.overhead = HEADER.size + len(self._vid) + self.trailer

    @property
    def max_body(self) -> int:
        """Largest body that keeps the datagram within :data:`MAX_DATAGRAM`."""
        return MAX_DATAGRAM - self.overhead

    def pack(self, mtype: MsgType, body: bytes) -> bytes:
        """One complete datagram; raises ValueError if it would exceed :data:`MAX_DATAGRAM`."""
        if len(body) > self.max_body:
            raise ValueError(f"{mtype.name} body of {len(body)} bytes exceeds {self.max_body}")
        head = HEADER.pack(MAGIC, VERSION, int(mtype), self.flags, len(self._vid), self.key_id, self.session,
                           next(self._seq)) + self._vid + body
        if self.key is not None:
            return head + compute_tag(self.key, head)
        return head + _CRC.pack(zlib.crc32(head))
