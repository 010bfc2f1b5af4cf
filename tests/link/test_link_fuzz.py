from __future__ import annotations

from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from gcs.ingest.fuzz import fuzz_receiver
from gcs.ingest.receiver import Receiver
from onboard.link import Keyring, generate_key
from onboard.link.protocol import AIR_TYPES, MsgType, PacketWriter


def test_mutation_fuzz_secure_receiver() -> None:
    r = fuzz_receiver(6000, seed=1)
    assert r["escaped_exceptions"] == 0 and r["internal_errors"] == 0
    assert r["unaccounted"] == 0
    assert r["max_pending_bytes"] <= r["pending_cap_bytes"] and r["max_pending_frames"] <= 6
    v = r["stats"]["vehicles"]["uav1"]
    g = r["stats"]["global"]
    # every kind of rejection was exercised
    assert v["auth_failures"] > 0 and v["replayed"] > 0 and v["malformed"] > 0 and g["malformed"] > 0
    assert v["stale_session"] > 0 and v["hellos"] > 0
    assert v["datagrams_received"] > 0 and r["frames_decoded"] > 0
    assert r["vehicles"] == 1  # only keyring vehicles can exist


def test_mutation_fuzz_insecure_receiver_caps_vehicles() -> None:
    r = fuzz_receiver(4000, seed=2, insecure=True)
    assert r["escaped_exceptions"] == 0 and r["internal_errors"] == 0 and r["unaccounted"] == 0
    assert r["vehicles"] <= 8 and r["stats"]["global"]["too_many_vehicles"] > 0
    assert r["max_pending_bytes"] <= r["pending_cap_bytes"]


@settings(max_examples=300, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(st.binary(max_size=1300))
def test_random_bytes_never_raise(data: bytes) -> None:
    rx = Receiver(Keyring([generate_key("uav1")]))
    rx._on_datagram(data, ("127.0.0.1", 1))
    assert rx.global_counts["internal_errors"] == 0 and rx.unaccounted() == 0


KEY = generate_key("uav1")


@settings(max_examples=300, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(st.sampled_from(sorted(AIR_TYPES)), st.binary(max_size=1100))
def test_authentic_garbage_bodies_never_raise(mtype: MsgType, body: bytes) -> None:
    rx = Receiver(Keyring([KEY]))
    w = PacketWriter("uav1", KEY.key_id, KEY.key, session=7)
    w.peer = rx.cookies.issue("uav1", 7)  # a session this receiver opened: the body reaches the parsers
    rx._on_datagram(w.pack(mtype, body), ("127.0.0.1", 1))
    v = rx.stats()["vehicles"]["uav1"]
    assert rx.global_counts["internal_errors"] == 0 and rx.unaccounted() == 0
    assert v["datagrams_received"] + v["malformed"] + v["hellos"] == 1
