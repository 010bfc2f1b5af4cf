"""Wire format of the link: one authenticated header per UDP datagram (``docs/protocol.md``).

Every datagram, in both directions, is::

    offset size  field
    0      2     magic  b"PW"
    2      1     version (3; v2 and v1 are refused)
    3      1     message type (:class:`MsgType`)
    4      1     flags: bit 0 = HMAC tag present (else CRC-32), bit 1 = sent by the ground
    5      1     vehicle id length n (1..32)
    6      4     key id (uint32, 0 when insecure)
    10     8     session: the sender's link-session nonce (uint64)
    18     8     peer: the receiver's link-session nonce as the sender knows it (0 in HELLO)
    26     8     sequence number (uint64, per link session, +1 per datagram)
    34     n     vehicle id (``[A-Za-z0-9][A-Za-z0-9_.-]*``, no "..")
    34+n   ...   body (per message type, see messages.py / bundle.py / session.py)
    end-16 16    HMAC-SHA256(key, everything before the tag) truncated to 16 bytes
                 (insecure mode: end-4, 4, CRC-32 of everything before it)

The tag covers both nonces and the sequence number, so a datagram made in an earlier session
of either end fails verification in the current one (``onboard.link.session``, docs/protocol.md
§2). Version 1 datagrams are refused (:class:`VersionError`): they carry no peer nonce, so a
recording would replay across a restart.

All integers are big-endian. A datagram never exceeds :data:`MAX_DATAGRAM` bytes of UDP
payload so that it is never IP-fragmented on a 1280-byte IPv6 / typical radio MTU.

Parsing never raises anything but :class:`ProtocolError`; the receive loops count and drop.
"""

from __future__ import annotations

import hmac
import itertools
import os
import re
import struct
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
    "VersionError",
    "check_vehicle_id",
    "valid_vehicle_id",
    "compute_tag",
    "new_nonce",
    "parse_header",
    "verify",
]

MAGIC = b"PW"
VERSION = 3  # v3: FRAG names its erasure code (RaptorQ, Reed-Solomon, XOR2D), REPORT feedback
MAX_DATAGRAM = 1200
TAG_LEN = 16
CRC_LEN = 4
MAX_VEHICLE_ID = 32
FLAG_AUTH = 0x01
FLAG_GROUND = 0x02
HEADER = struct.Struct(">2sBBBBIQQQ")  # 34 bytes
#: vehicle ids everywhere (wire, key files, key store file names, API paths): starts with a letter or
#: digit, then letters, digits, ``_ . -``; at most 32 characters; never ``..`` (no path can be formed)
VEHICLE_ID_RE = re.compile(r"[A-Za-z0-9][A-Za-z0-9_.-]{0,31}")
_CRC = struct.Struct(">I")
_VID_CACHE: dict[bytes, str] = {}


class ProtocolError(ValueError):
    """A datagram is truncated, malformed or of an unknown version/type."""


class VersionError(ProtocolError):
    """A datagram of another protocol version (v1 is refused: it cannot prove freshness)."""


class MsgType(IntEnum):
    """Message types (wire values). 1..15 aircraft -> ground, 16..31 ground -> aircraft."""

    META = 1  # per-frame metadata/telemetry record(s)
    FRAG = 2  # one fragment (data or parity) of a frame's image bundle
    CALIB = 3  # camera calibration (CameraModel.to_dict())
    MISSION = 4  # mission parameters (Mission)
    ACK = 5  # acknowledgement of a ground command
    HELLO = 6  # aircraft opens a link session (its nonce in the header's session field)
    COMMAND = 16  # operator command to the aircraft
    HELLO_ACK = 17  # ground answers a HELLO with its nonce for that session
    REPORT = 18  # ground reports measured loss, bursts, delivered rate, queueing delay (onboard.link.adapt)


_TYPES = {int(t): t for t in MsgType}
AIR_TYPES = frozenset({MsgType.META, MsgType.FRAG, MsgType.CALIB, MsgType.MISSION, MsgType.ACK, MsgType.HELLO})
GROUND_TYPES = frozenset({MsgType.COMMAND, MsgType.HELLO_ACK, MsgType.REPORT})


class Header(NamedTuple):
    """The parsed common header; ``body`` is the message body (tag/CRC removed)."""

    type: int
    flags: int
    key_id: int
    session: int  # the sender's link-session nonce
    peer: int  # the receiver's nonce as the sender knows it (0: none yet)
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


def valid_vehicle_id(vehicle_id: object) -> bool:
    """True for a vehicle id of the safe set (:data:`VEHICLE_ID_RE`, no ``..``)."""
    return (isinstance(vehicle_id, str) and VEHICLE_ID_RE.fullmatch(vehicle_id) is not None
            and ".." not in vehicle_id)


def check_vehicle_id(vehicle_id: str) -> bytes:
    """The ASCII bytes of a valid vehicle id; raises ValueError with a one-line reason.

    Valid: 1..32 characters, letters/digits first, then letters, digits, ``_``, ``.``, ``-``,
    never ``..`` -- so an id is always a safe file-name part and URL path segment.
    """
    if not valid_vehicle_id(vehicle_id):
        raise ValueError(f"invalid vehicle id {str(vehicle_id)[:40]!r}: use 1..32 of A-Z a-z 0-9 _ . - "
                         "(starting with a letter or digit, no '..')")
    return vehicle_id.encode("ascii")


def parse_header(data: bytes) -> Header:
    """Split a datagram into header fields and body; checks sizes, magic, version, CRC (insecure).

    The HMAC tag, when present, is NOT verified here (the key depends on the key id):
    call :func:`verify` next.
    """
    n = len(data)
    if n > MAX_DATAGRAM:
        raise ProtocolError(f"datagram of {n} bytes exceeds {MAX_DATAGRAM}")
    if n < 3 or data[:2] != MAGIC:
        raise ProtocolError("bad magic")
    if data[2] != VERSION:
        raise VersionError(f"unsupported protocol version {data[2]} (this end speaks {VERSION})")
    if n < HEADER.size + 1 + CRC_LEN:
        raise ProtocolError(f"datagram of {n} bytes is shorter than a header")
    _, _, mtype, flags, vlen, key_id, session, peer, seq = HEADER.unpack_from(data)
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
        vid = vid_b.decode("ascii", errors="replace")
        if not valid_vehicle_id(vid):
            raise ProtocolError("vehicle id outside the safe character set")
        if len(_VID_CACHE) < 256:
            _VID_CACHE[bytes(vid_b)] = vid
    if not flags & FLAG_AUTH:
        (crc,) = _CRC.unpack_from(data, signed_len)
        if zlib.crc32(memoryview(data)[:signed_len]) != crc:
            raise ProtocolError("CRC mismatch")
    mt = _TYPES.get(mtype)
    if mt is None:
        raise ProtocolError(f"unknown message type {mtype}")
    return Header(mt, flags, key_id, session, peer, seq, vid, memoryview(data)[body_start:signed_len], signed_len)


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
    """Builds the datagrams of one link session of one sender: header, sequence numbers, tag or CRC.

    ``key=None`` means insecure (CRC-32 trailer, key id 0). ``session`` is this sender's nonce
    (random when None), ``peer`` the receiver's nonce (0 before the handshake: HELLO only).
    Sequence numbers start at ``seq_start`` (1) and grow by one per datagram; freshness across
    restarts comes from the nonces, not from the numbers, so no clock is needed. Thread-safe:
    ``next()`` on an ``itertools.count`` is atomic under the GIL.
    """

    def __init__(self, vehicle_id: str, key_id: int = 0, key: bytes | None = None, from_ground: bool = False,
                 session: int | None = None, seq_start: int | None = None, peer: int = 0):
        self.vehicle_id = vehicle_id
        self._vid = check_vehicle_id(vehicle_id)
        self.key = key
        self.key_id = key_id if key is not None else 0
        self.flags = (FLAG_AUTH if key is not None else 0) | (FLAG_GROUND if from_ground else 0)
        self.session = session if session is not None else new_nonce()
        self.peer = peer
        self._seq = itertools.count(seq_start if seq_start is not None else 1)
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
                           self.peer, next(self._seq)) + self._vid + body
        if self.key is not None:
            return head + compute_tag(self.key, head)
        return head + _CRC.pack(zlib.crc32(head))


def new_nonce() -> int:
    """A random non-zero 64-bit link-session nonce."""
    return int.from_bytes(os.urandom(8), "big") or 1
