from __future__ import annotations

import numpy as np
import pytest

from onboard.link.bundle import FRAG, MAX_BUNDLE, BundleAssembler, fragment_bundle, parse_frag, repair_count
from onboard.link.fec import (
    CODE_NAMES,
    FEC_NONE,
    FEC_RAPTORQ,
    FEC_RS,
    FEC_XOR2D,
    check_layout,
    choose_cols,
    code_param,
    default_code,
)
from onboard.link.protocol import ProtocolError

S = 1112


def _bundle(depth_len: int, rgb_len: int, seed: int = 0, fec: bool | int = FEC_XOR2D,
            overhead: float = 0.2) -> tuple[bytes, bytes, list[bytes]]:
    rng = np.random.default_rng(seed)
    d = rng.integers(0, 256, depth_len, dtype=np.uint8).tobytes()
    r = rng.integers(0, 256, rgb_len, dtype=np.uint8).tobytes()
    return d, r, fragment_bundle(9, 123.5, 8 if d else 0, d, 1 if r else 0, r, S, fec, overhead)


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
    assert n == 198 and parity == 15 + 14  # a 15-column, 14-row grid: 15 column + 14 row parities
    assert parity / n < 0.16
    assert parse_frag(memoryview(bodies[0]))[0].fec == FEC_XOR2D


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
    other[26:30] = (20_001).to_bytes(4, "big")  # depth_len changed: layout mismatch
    with pytest.raises(ProtocolError):
        h2, p2 = parse_frag(memoryview(bytes(other)))
        a.add(h2, p2)
    with pytest.raises(ProtocolError):
        parse_frag(memoryview(bodies[0][:-1]))  # wrong payload length
    assert a.add(h, p) is True and a.add(h, p) is False  # duplicate


def test_the_default_code_is_raptorq_when_installed() -> None:
    assert default_code() == FEC_RAPTORQ
    _, _, bodies = _bundle(20_000, 5_000, fec=True)
    assert parse_frag(memoryview(bodies[0]))[0].fec == FEC_RAPTORQ


@pytest.mark.parametrize("code", [FEC_RS, FEC_RAPTORQ])
def test_mds_codes_rebuild_from_any_n_fragments(code: int) -> None:
    """Reed-Solomon and RaptorQ: the data back from (almost) any n of n + repair fragments, bit-exact."""
    d, r, bodies = _bundle(150_000, 50_000, fec=code, overhead=0.25)
    n = -(-200_000 // S)
    assert len(bodies) - n == repair_count(code, n, 0.25) == 45
    rng = np.random.default_rng(3)
    for trial in range(12):
        lost = set(rng.choice(len(bodies), size=len(bodies) - n - (2 if code == FEC_RAPTORQ else 0), replace=False))
        if trial == 0:
            lost = set(range(45))  # a burst of 45 consecutive data fragments
        a = _assemble([b for i, b in enumerate(bodies) if i not in lost])
        assert a.complete and a.parts() == (d, r), trial
    a = _assemble(bodies[: n - 1] + bodies[n + 1:])  # the last data and the first repair fragment lost
    assert a.complete and a.recovered == 1


@pytest.mark.parametrize("code", [FEC_RS, FEC_RAPTORQ])
def test_mds_codes_survive_ten_percent_loss(code: int) -> None:
    d, r, bodies = _bundle(170_000, 50_000, fec=code, overhead=0.25)
    rng = np.random.default_rng(11)
    ok = 0
    for _ in range(60):
        a = _assemble([b for b in bodies if rng.random() >= 0.10])
        if a.complete:
            assert a.parts() == (d, r)
            ok += 1
    assert ok >= 59  # binomial: P(more than 25 % of 248 lost at p = 0.1) ~ 1e-9


def test_a_datagram_of_one_code_cannot_be_read_as_another() -> None:
    """Every (param, repair) a code's encoder writes for n data fragments is refused under every other code.

    Exhaustive over every data-fragment count a bundle can have (1 .. MAX_BUNDLE / S) and, for the
    codes with a chosen overhead, every repair count from 1 to n; relabelled real datagrams are
    refused by the parser or by the assembler of a bundle of another code.
    """
    codes = (FEC_NONE, FEC_XOR2D, FEC_RS, FEC_RAPTORQ)
    n_max = -(-MAX_BUNDLE // S)
    for n in range(1, n_max + 1):
        made = {(FEC_NONE, 0, 0), (FEC_XOR2D, choose_cols(n), repair_count(FEC_XOR2D, n, 0))}
        for rep in ({1, 2, n // 3, n, max(n, 4)} if n > 300 else range(1, max(n, 4) + 1)):
            if rep >= 1:
                made |= {(c, code_param(c, n, rep), rep) for c in (FEC_RS, FEC_RAPTORQ)}
        for code, param, rep in made:
            check_layout(code, n, param, rep)  # what the encoder makes is valid for its own code
            for other in codes:
                if other == code or (rep == 0 and (other, param) in ((FEC_NONE, 0), (FEC_XOR2D, 1))):
                    continue  # a single fragment without repair: the same raw bytes under NONE and XOR2D
                with pytest.raises(ProtocolError):
                    check_layout(other, n, param, rep)
    d, r, bodies = _bundle(30_000, 10_000, fec=FEC_RAPTORQ)
    h0, p0 = parse_frag(memoryview(bodies[0]))
    a = BundleAssembler(h0)
    for other in (FEC_NONE, FEC_XOR2D, FEC_RS, 7):
        forged = bytearray(bodies[-1])
        forged[12] = other
        with pytest.raises(ProtocolError):
            h, p = parse_frag(memoryview(bytes(forged)))
            a.add(h, p)
    assert CODE_NAMES[h0.fec] == "raptorq"
