from __future__ import annotations

import json
import math
import os
import stat

import numpy as np
import pytest

from onboard.link import __main__ as link_main
from onboard.link.auth import (
    KeyFileError,
    Keyring,
    ReplayWindow,
    generate_key,
    load_key_file,
    load_keyring,
    write_key_file,
)
from onboard.link.messages import (
    Command,
    CommandAck,
    CommandResult,
    decode_ack,
    decode_command,
    decode_meta,
    encode_ack,
    encode_command,
    encode_meta,
    encode_meta_record,
    validate_command,
)
from onboard.link.protocol import MAX_DATAGRAM, MsgType, PacketWriter, ProtocolError, parse_header, verify
from onboard.perception.types import PipelineDetection, PipeSegment


def test_header_round_trip_tag_and_limits(key1) -> None:
    w = PacketWriter("uav1", key1.key_id, key1.key, peer=0x1234_5678_9ABC_DEF0)
    d = w.pack(MsgType.META, b"\x01" + b"x" * 10)
    h = parse_header(d)
    assert (h.type, h.vehicle_id, h.key_id, h.session, h.peer) == (MsgType.META, "uav1", key1.key_id, w.session,
                                                                   0x1234_5678_9ABC_DEF0)
    assert d[2] == 3 and len(d) == 34 + 4 + 11 + 16  # version 3, 34-byte header
    assert h.authenticated and not h.from_ground and bytes(h.body) == b"\x01" + b"x" * 10
    assert verify(d, h, key1.key)
    assert not verify(d, h, generate_key("uav1").key)
    flipped = bytearray(d)
    flipped[30] ^= 4
    assert not verify(bytes(flipped), parse_header(bytes(flipped)), key1.key)
    assert len(w.pack(MsgType.FRAG, b"y" * w.max_body)) == MAX_DATAGRAM
    with pytest.raises(ValueError):
        w.pack(MsgType.FRAG, b"y" * (w.max_body + 1))
    seqs = [parse_header(w.pack(MsgType.META, b"\x01")).seq for _ in range(3)]
    assert seqs[1] == seqs[0] + 1 and seqs[2] == seqs[0] + 2
    assert seqs[0] == 3  # per link session from 1 (two datagrams packed above): freshness comes from the nonces, not from a clock
    for peer_or_session in (18, 12):  # either nonce is under the tag
        other = bytearray(d)
        other[peer_or_session] ^= 1
        assert not verify(bytes(other), parse_header(bytes(other)), key1.key)


def test_parse_header_rejects_bad_datagrams(key1) -> None:
    w = PacketWriter("uav1", key1.key_id, key1.key)
    good = w.pack(MsgType.META, b"\x01abc")
    bad = [b"", b"PW", good[:20], b"XX" + good[2:], good[:2] + b"\x09" + good[3:],
           good[:3] + b"\x63" + good[4:], good[:4] + b"\x80" + good[5:], good[:5] + b"\x00" + good[6:],
           good[:5] + b"\x60" + good[6:], good + b"z" * 1200]
    for d in bad:
        with pytest.raises(ProtocolError):
            parse_header(d)
    insecure = PacketWriter("lab", 0, None)
    d = insecure.pack(MsgType.META, b"\x01abc")
    assert not parse_header(d).authenticated
    corrupt = bytearray(d)
    corrupt[-6] ^= 1
    with pytest.raises(ProtocolError, match="CRC"):
        parse_header(bytes(corrupt))


def test_replay_window() -> None:
    w = ReplayWindow(size=64)
    assert w.accept(1000) and not w.accept(1000)
    assert w.accept(1003) and w.accept(1001) and not w.accept(1001)
    assert w.accept(1002) and w.accept(1100)
    assert not w.accept(1100 - 64) and w.accept(1100 - 63)
    assert w.check(5000) and w.accept(1 << 62) and not w.check(1100)


def test_key_files(tmp_path) -> None:
    e = generate_key("uav7")
    p = write_key_file(e, tmp_path / "uav7.key")
    assert stat.S_IMODE(os.stat(p).st_mode) == 0o600
    assert load_key_file(p) == e
    with pytest.raises(KeyFileError, match="already exists"):
        write_key_file(generate_key("uav7"), p)
    (tmp_path / "bad.json").write_text("{oops")
    with pytest.raises(KeyFileError, match="bad.json"):
        load_key_file(tmp_path / "bad.json")
    (tmp_path / "short.json").write_text(json.dumps({"vehicle_id": "x", "key_id": 1, "key": "00ff"}))
    with pytest.raises(KeyFileError, match="at least 16 bytes"):
        load_key_file(tmp_path / "short.json")
    with pytest.raises(KeyFileError, match="not found"):
        load_key_file(tmp_path / "missing.key")
    ring_dir = tmp_path / "ring"
    ring_dir.mkdir()
    e2 = generate_key("uav8")
    write_key_file(e, ring_dir / "a.key")
    write_key_file(e2, ring_dir / "b.key")
    ring = load_keyring(ring_dir)
    assert ring.vehicles == {"uav7", "uav8"} and ring.get(e2.key_id) == e2
    (tmp_path / "ring.json").write_text(json.dumps({"keys": [e.to_json(), e2.to_json()]}))
    assert len(load_keyring(tmp_path / "ring.json")) == 2
    assert load_keyring(p).get(e.key_id) == e
    clash = generate_key("uav9", key_id=e.key_id)
    with pytest.raises(KeyFileError, match="two different keys"):
        Keyring([e, clash])


def test_keygen_command(tmp_path, capsys) -> None:
    out = tmp_path / "uav3.key"
    assert link_main.main(["keygen", "--vehicle", "uav3", "--out", str(out)]) == 0
    assert load_key_file(out).vehicle_id == "uav3"
    assert link_main.main(["keygen", "--vehicle", "uav3", "--out", str(out)]) == 1
    assert link_main.main(["keygen", "--vehicle", "bad id", "--out", str(tmp_path / "x.key")]) == 1
    assert "keygen:" in capsys.readouterr().err


def realistic_metadata(i: int) -> dict:
    """What the agent sends per frame: a 3-segment detection, MAVLink telemetry, navigator state."""
    rng = np.random.default_rng(i)
    det = PipelineDetection(
        frame=i, pipeline=True, plane=np.array([0.01234, -0.0456, 0.99887, 1.48213]),
        segments=[PipeSegment(rng.normal(0, 1, (2, 3)), 0.0512, 0.9734) for _ in range(3)], ms=7.93)
    telemetry = {"lat": 47.3977419, "lon": 8.5455938, "alt": 488.231, "rel_alt": 1.503, "roll": 0.0213,
                 "pitch": -0.0412, "yaw": 1.5702, "vx": 0.291, "vy": -0.012, "vz": 0.003, "mode": "GUIDED",
                 "armed": True, "battery_v": 15.21, "battery_pct": 78, "rssi": -61, "gps_fix": 3,
                 "local": [12.3412, -1.2034, -1.5011], "t_boot_ms": 1234567}
    navigator = {"state": "following", "reason": "target ahead", "current": [0.1, 0.2, 1.5],
                 "target": [1.2, 0.3, 1.5], "future": [2.1, 0.9, 1.5], "tad_m": 0.182, "heading_deg": 12.4,
                 "cross_track_m": 0.013, "offset_m": 0.2, "lost_s": 0.0}
    return {"index": i, "stamp": i / 30, "telemetry": telemetry, "detection": det.to_json(),
            "navigator": navigator, "pose": [1.0, 2.0, 1.5, 0.0, 0.0, 0.7071, 0.7071],
            "link": {"q": 80, "kbps": 19876.5}}


def test_realistic_metadata_fits_one_datagram_with_a_piggy_back(key1) -> None:
    w = PacketWriter("uav1", key1.key_id, key1.key)
    a = encode_meta_record(11, 1.5, 1.6, 3, realistic_metadata(11))
    b = encode_meta_record(10, 1.4, 1.5, 0, realistic_metadata(10))
    raw = len(json.dumps(realistic_metadata(11), separators=(",", ":")))
    assert raw > 900  # realistic, uncompressed it alone would nearly fill a datagram
    assert 1 + len(a) + len(b) <= w.max_body, (len(a), len(b))
    d = w.pack(MsgType.META, encode_meta([a, b]))
    recs = decode_meta(parse_header(d).body)
    assert [r.frame for r in recs] == [11, 10] and recs[0].parts == 3
    info = recs[0].decoded()
    assert info["telemetry"]["mode"] == "GUIDED"
    det = PipelineDetection.from_json(info["detection"])
    assert len(det.segments) == 3 and det.plane is not None


def test_meta_decoder_rejects_garbage() -> None:
    rec = encode_meta_record(1, 2.0, 3.0, 0, {"a": 1})
    for body in (b"", b"\x00", b"\x02" + rec, b"\x01" + rec[:-1], b"\x01" + rec + b"x"):
        with pytest.raises(ProtocolError):
            decode_meta(memoryview(body))
    nan = bytearray(b"\x01" + rec)
    nan[5:13] = np.float64(math.nan).tobytes()[::-1]
    with pytest.raises(ProtocolError):
        decode_meta(memoryview(bytes(nan)))


def test_commands_and_acks() -> None:
    c = Command(77, "set_offset", {"offset_m": -0.25}, 1.5)
    back = decode_command(memoryview(encode_command(c)))
    assert (back.command_id, back.kind, back.params, back.t_issued) == (77, "set_offset", {"offset_m": -0.25}, 1.5)
    a = decode_ack(memoryview(encode_ack(CommandAck(77, CommandResult.REJECTED, "no"))))
    assert (a.command_id, a.result, a.message) == (77, CommandResult.REJECTED, "no")
    with pytest.raises(ValueError):
        encode_ack(CommandAck(1, CommandResult.TIMEOUT))
    assert validate_command("set_offset", {"offset_m": 0.3}) is None
    assert validate_command("set_offset", {}) is not None
    assert validate_command("set_offset", {"offset_m": math.inf}) is not None
    assert validate_command("set_stream", {"fps": 5, "jpeg_quality": None}) is None
    assert "unknown" in validate_command("set_stream", {"fps": 5, "colour": 1})
    assert validate_command("set_stream", {"rgb": "yes"}) is not None
    assert validate_command("loiter", {}) is None


def test_air_session_state_machine(key1) -> None:
    """HELLO retries answered twice are not a disowning; a foreign G opens a new session; replays do nothing."""
    import struct
    import time

    from onboard.link.session import AirSession, GroundCookies, encode_hello_ack

    def ack(cookies: GroundCookies, hello: bytes, echo: float | None = None, peer: int | None = None) -> object:
        h = parse_header(hello)
        w = PacketWriter("uav1", key1.key_id, key1.key, from_ground=True, session=cookies.issue("uav1", h.session),
                         peer=h.session if peer is None else peer)
        t_sent = float(struct.unpack(">d", bytes(h.body[:8]))[0])
        return parse_header(w.pack(MsgType.HELLO_ACK, encode_hello_ack(t_sent if echo is None else echo,
                                                                       time.time())))

    s = AirSession("uav1", key1)
    t = time.monotonic()
    h1 = s.due_hello(t)
    assert h1 is not None and s.due_hello(t + 0.1) is None and not s.established
    h2 = s.due_hello(t + 0.3)  # a retry: same nonce
    assert parse_header(h2).session == parse_header(h1).session
    g = GroundCookies()
    assert s.on_hello_ack(ack(g, h1), t + 0.31) == "established" and s.writer.peer != 0
    assert abs(s.clock_offset - (time.time() - (t + 0.155))) < 1.0
    assert s.on_hello_ack(ack(g, h2), t + 0.32) == "current"  # second answer to the retry
    old = s.nonce
    g2 = GroundCookies()  # the ground station restarted: its hint disowns our session
    assert s.on_hello_ack(ack(g2, h1, echo=0.0), t + 0.4) == "rehandshake"
    h3 = s.due_hello(t + 0.41)
    assert parse_header(h3).session != old and s.nonce == old  # the old session carries data meanwhile
    assert s.on_hello_ack(ack(g2, h1, echo=0.0), t + 0.42) == "rehandshake"  # no second handshake at once
    assert s.on_hello_ack(ack(g2, h3), t + 0.43) == "established" and s.nonce != old
    assert s.on_hello_ack(ack(g, h1), t + 0.5) == "stale"  # a replayed answer of the first session
    assert s.command_fresh(time.time(), t + 0.43) and not s.command_fresh(time.time() - 3.0, t + 0.43)
