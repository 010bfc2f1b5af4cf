from __future__ import annotations

import numpy as np
import pytest

from onboard.link.bundle import FRAG, BundleAssembler, fragment_bundle, parse_frag
from onboard.link.protocol import ProtocolError

S = 1128


def _bundle(depth_len: int, rgb_len: int, seed: int = 0, fec: bool = True) -> tuple[bytes, bytes, list[bytes]]:
    rng = np.random.default_rng(seed)
    d = rng.integers(0, 256, depth_len, dtype=np.uint8).tobytes()
    r = rng.integers(0, 256, rgb_len, dtype=np.uint8).tobytes()
    return d, r, fragment_bundle(9, 123.5, 8 if d else 0, d, 1 if r else 0, r, S, fec)


def _assemble(bodies: list[bytes]) -> BundleAssembler:
    a = None
    for b in bodies:
        h, p = parse_frag(memoryview(b))
        if a is None:
            a = BundleAssembler(h)
        a.add(h, p)
        a.try_repair()
    assert a is not None
    return a


def test_layout_sizes_and_overhead() -> None:
    _, _, bodies = _bundle(170_000, 50_000)
    n = -(-220_000 // S)
    assert all(len(b) <= FRAG.size + S for b in bodies)
    parity = len(bodies) - n
    assert n == 196 and parity == 14 + 14  # a 14 x 14 grid: 14 column + 14 row parities
    assert parity / n < 0.16


def test_any_single_loss_and_a_burst_of_one_row_are_repaired() -> None:
    d, r, bodies = _bundle(50_000, 20_000)
    n = -(-70_000 // S)
    for lost in range(n):
        a = _assemble(bodies[:lost] + bodies[lost + 1:])
        assert a.complete and a.parts() == (d, r)
    cols = parse_frag(memoryview(bodies[0]))[0].cols
    burst = bodies[:5] + bodies[5 + cols:]  # cols consecutive data fragments: one per column
    a = _assemble(burst)
    assert a.complete and a.recovered == cols and a.parts() == (d, r)


def test_iterative_repair_of_a_cross_pattern_and_detection_of_a_rectangle() -> None:
    d, r, bodies = _bundle(60_000, 0)
    cols = parse_frag(memoryview(bodies[0]))[0].cols
    # two losses in one row and one in each of their columns: needs rows and columns in turn
    lost = {0, 1, cols, 2 * cols + 1}
    a = _assemble([b for i, b in enumerate(bodies) if i not in lost])
    assert a.complete and a.parts() == (d, None)
    # four losses on a rectangle defeat a product code: reported incomplete, never wrong
    rect = {0, 1, cols, cols + 1}
    a = _assemble([b for i, b in enumerate(bodies) if i not in rect])
    assert not a.complete
    assert a.parts() == (None, None)


def test_parts_decode_independently_when_the_other_is_lost() -> None:
    d, r, bodies = _bundle(30_000, 30_000, fec=False)
    n_d = -(-30_000 // S)
    a = _assemble(bodies[: n_d - 1] + bodies[n_d + 1:])  # lose fragments of both parts' middle
    assert not a.complete
    first_rgb = 30_000 // S  # the fragment where depth ends and RGB begins
    a = _assemble(bodies[:3] + bodies[first_rgb:])  # depth fragments missing, RGB complete
    assert a.parts()[0] is None and a.parts()[1] == r
    a = _assemble(bodies[:first_rgb + 1] + bodies[first_rgb + 3:])  # the reverse
    assert a.parts()[0] == d and a.parts()[1] is None


@pytest.mark.parametrize("loss,min_rate", [(0.01, 0.97), (0.05, 0.8)])
def test_completion_rate_under_random_loss(loss: float, min_rate: float) -> None:
    d, r, bodies = _bundle(170_000, 50_000)  # a VGA RGB-D frame's size
    rng = np.random.default_rng(7)
    ok = 0
    trials = 150
    for _ in range(trials):
        keep = [b for b in bodies if rng.random() >= loss]
        a = _assemble(keep)
        if a.complete:
            assert a.parts() == (d, r)
            ok += 1
    assert ok / trials >= min_rate


def test_inconsistent_fragments_are_rejected() -> None:
    _, _, bodies = _bundle(20_000, 5_000)
    h, p = parse_frag(memoryview(bodies[0]))
    a = BundleAssembler(h)
    other = bytearray(bodies[1])
    other[24:28] = (20_001).to_bytes(4, "big")  # depth_len changed: layout mismatch
    with pytest.raises(ProtocolError):
        h2, p2 = parse_frag(memoryview(bytes(other)))
        a.add(h2, p2)
    with pytest.raises(ProtocolError):
        parse_frag(memoryview(bodies[0][:-1]))  # wrong payload length
    assert a.add(h, p) is True and a.add(h, p) is False  # duplicate
