"""Seeded mutation fuzzer of the receive path (used by tests/link and bench/bench_link.py).

Feeds a :class:`Receiver` (no sockets: straight into its datagram handler) a mix of random
bytes, bit-flipped / truncated / extended / spliced real datagrams, exact replays, and --
the interesting part -- mutated headers and bodies *re-signed with the vehicle's key*, so
that garbage reaches the body parsers, the reassembly and the image decoders with a valid
tag and a fresh sequence number. Finished frames are decoded too. Reports whether any
exception escaped, whether every datagram landed in exactly one counter, and the largest
memory the reassembly held.
"""

from __future__ import annotations

import random
import struct
import time
import zlib
from typing import Any

import numpy as np

from gcs.ingest.receiver import Receiver, ReceiverConfig, _decode
from onboard.camera import CameraModel
from onboard.link.auth import KeyEntry, Keyring, generate_key
from onboard.link.bundle import frag_payload_size, fragment_bundle
from onboard.link.codecs import DepthCodec, encode_depth, encode_rgb
from onboard.link.messages import (
    CommandAck,
    CommandResult,
    encode_ack,
    encode_json_body,
    encode_meta,
    encode_meta_record,
)
from onboard.link.protocol import HEADER, MAGIC, VERSION, MsgType, PacketWriter, compute_tag
from onboard.link.session import encode_hello
from onboard.link.synthetic import synthetic_camera
from onboard.mission import Mission

__all__ = ["fuzz_receiver"]


def _corpus(rx: Receiver, key: KeyEntry | None, vid: str, camera: CameraModel,
            rng: np.random.Generator) -> list[bytes]:
    """Datagrams of one link session the receiver's cookies know (so they reach the parsers)."""
    air = 0x0123456789ABCDEF
    w = PacketWriter(vid, key.key_id if key else 0, key.key if key else None, session=air,
                     peer=rx.cookies.issue(vid, air))
    out = [w.pack(MsgType.HELLO, encode_hello(1.0))]
    depth = (1500 + rng.normal(0, 3, (48, 64))).astype(np.uint16)
    rgb = rng.integers(0, 255, (48, 64, 3), dtype=np.uint8)
    S = frag_payload_size(w.max_body)
    for frame in range(3):
        d = encode_depth(depth, DepthCodec.RVL if frame == 1 else DepthCodec.DELTA_ZLIB)
        r = encode_rgb(rgb, 70)
        rec = encode_meta_record(frame, time.time(), time.time(), 3, {"index": frame, "telemetry": {"mode": "AUTO"}})
        out.append(w.pack(MsgType.META, encode_meta([rec])))
        out += [w.pack(MsgType.FRAG, b) for b in fragment_bundle(frame, time.time(), int(DepthCodec.RVL if frame == 1
                                                                                           else DepthCodec.DELTA_ZLIB),
                                                                  d, 1, r, S)]
    enc, body = encode_json_body(camera.to_dict())
    out.append(w.pack(MsgType.CALIB, bytes([enc]) + body))
    enc, body = encode_json_body(Mission().model_dump(mode="json"))
    out.append(w.pack(MsgType.MISSION, bytes([enc]) + body))
    out.append(w.pack(MsgType.ACK, encode_ack(CommandAck(5, CommandResult.ACCEPTED, "ok"))))
    return out


def _resign(data: bytes, key: KeyEntry | None, seq: int, rnd: random.Random) -> bytes:
    """Rebuild a datagram's header with a fresh sequence number and a valid tag/CRC over a mutated body."""
    if len(data) < HEADER.size + 2:
        return data
    _, _, mtype, flags, vlen, key_id, session, peer, _ = HEADER.unpack_from(data)
    vlen = max(1, min(vlen, 32))
    vid = data[HEADER.size:HEADER.size + vlen]
    trailer = 16 if key is not None else 4
    body = bytearray(data[HEADER.size + vlen:len(data) - trailer])
    choice = rnd.random()
    if body and choice < 0.5:
        for _ in range(rnd.randint(1, 6)):
            body[rnd.randrange(len(body))] = rnd.randrange(256)
    elif choice < 0.7:
        body = body[: rnd.randrange(len(body) + 1)]
    elif choice < 0.8:
        body = bytearray(rnd.randbytes(rnd.randrange(0, 1100)))
    elif choice < 0.9:
        mtype = rnd.choice([1, 2, 3, 4, 5, 6, 16, 17, rnd.randrange(256)])
    else:
        body += rnd.randbytes(rnd.randrange(1, 64))
    if key is not None:
        flags, key_id = (flags | 1) & 0x03, key.key_id
    else:
        flags, key_id = flags & 0x02, 0
    if rnd.random() < 0.03:  # another (unknown) link session
        peer = rnd.getrandbits(64)
    head = HEADER.pack(MAGIC, VERSION, mtype, flags & 0x01, len(vid), key_id, session, peer, seq) + bytes(vid) \
        + bytes(body)
    head = head[:1200 - trailer]
    if key is not None:
        return head + compute_tag(key.key, head)
    return head + struct.pack(">I", zlib.crc32(head))


def fuzz_receiver(n: int = 10_000, seed: int = 0, insecure: bool = False, decode: bool = True) -> dict[str, Any]:
    """Run ``n`` fuzzed datagrams through a fresh receiver; returns the findings (see module doc)."""
    rnd = random.Random(seed)
    rng = np.random.default_rng(seed)
    key = None if insecure else generate_key("uav1")
    cfg = ReceiverConfig(max_vehicles=8, max_pending_frames=6, max_pending_bytes=4 << 20, frame_timeout_s=0.2)
    rx = Receiver(None if insecure else Keyring([key]), insecure=insecure, config=cfg)
    corpus = _corpus(rx, key, "uav1", synthetic_camera(64, 48), rng)
    seq = time.time_ns() // 1000 + 10_000_000
    escaped = 0
    decoded = 0
    decode_errors = 0
    max_pending = 0
    max_frames = 0
    t0 = time.perf_counter()
    for i in range(n):
        r = rnd.random()
        base = corpus[rnd.randrange(len(corpus))]
        if r < 0.12:
            d = rnd.randbytes(rnd.randrange(0, 1300))
        elif r < 0.30:
            b = bytearray(base)
            for _ in range(rnd.randint(1, 8)):
                b[rnd.randrange(len(b))] ^= 1 << rnd.randrange(8)
            d = bytes(b)
        elif r < 0.38:
            d = base[: rnd.randrange(len(base))]
        elif r < 0.42:
            d = base + rnd.randbytes(rnd.randrange(1, 200))
        elif r < 0.47:
            other = corpus[rnd.randrange(len(corpus))]
            cut = rnd.randrange(min(len(base), len(other)))
            d = base[:cut] + other[cut:]
        elif r < 0.52:
            d = base  # exact replay
        elif r < 0.60 and insecure:
            b = bytearray(base)  # other vehicle ids (the insecure vehicle cap)
            b[HEADER.size] = ord("a") + rnd.randrange(26)
            d = _resign(bytes(b), None, seq, rnd)
            seq += 1
        else:
            seq += rnd.choice([1, 1, 1, 2, 50, -3])
            d = _resign(base, key, seq, rnd)
        try:
            rx._on_datagram(d, ("127.0.0.1", 9))
            if i % 200 == 0:
                now = time.monotonic() + (1.0 if i % 1000 == 0 else 0.0)
                for v in rx._vehicles.values():
                    for ff in v.tracker.expire(now):
                        rx._enqueue(v, ff)
            for v in rx._vehicles.values():
                max_pending = max(max_pending, v.tracker.pending_bytes)
                max_frames = max(max_frames, v.tracker.pending_frames)
                while v.queue:
                    ff = v.queue.popleft()
                    if decode:
                        f = _decode(v.vehicle_id, ff, v.camera, v.mission, True)
                        decoded += 1
                        decode_errors += bool(f.errors)
        except Exception:  # the receive path must never raise; count it as a finding
            escaped += 1
    elapsed = time.perf_counter() - t0
    st = rx.stats()
    return {
        "datagrams": n,
        "escaped_exceptions": escaped,
        "internal_errors": rx.global_counts["internal_errors"],
        "unaccounted": rx.unaccounted(),
        "vehicles": len(rx._vehicles),
        "max_pending_bytes": max_pending,
        "pending_cap_bytes": cfg.max_pending_bytes,
        "max_pending_frames": max_frames,
        "frames_decoded": decoded,
        "frames_with_decode_errors": decode_errors,
        "us_per_datagram": round(elapsed / max(1, n) * 1e6, 1),
        "stats": st,
    }
