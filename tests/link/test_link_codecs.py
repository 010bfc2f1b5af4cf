from __future__ import annotations

import struct

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from hypothesis.extra.numpy import arrays

from onboard.link.codecs import (
    CodecError,
    DepthCodec,
    available_depth_codecs,
    best_depth_codec,
    decode_depth,
    decode_rgb,
    encode_depth,
    encode_rgb,
    rvl_decode,
    rvl_encode,
)


def reference_rvl(values: np.ndarray) -> bytes:
    """Wilson's CompressRVL, transcribed literally (unsigned 16-bit input, as ROS's RvlCodec)."""
    out = bytearray()
    state = {"word": 0, "n": 0}

    def vle(value: int) -> None:
        while True:
            nibble = value & 7
            value >>= 3
            if value:
                nibble |= 8
            state["word"] = ((state["word"] << 4) | nibble) & 0xFFFFFFFF
            state["n"] += 1
            if state["n"] == 8:
                out.extend(struct.pack("<I", state["word"]))
                state["word"] = state["n"] = 0
            if not value:
                break

    x = [int(v) for v in values.reshape(-1)]
    i, prev = 0, 0
    while i < len(x):
        zeros = 0
        while i < len(x) and x[i] == 0:
            zeros += 1
            i += 1
        vle(zeros)
        nonzeros = 0
        j = i
        while j < len(x) and x[j] != 0:
            nonzeros += 1
            j += 1
        vle(nonzeros)
        for _ in range(nonzeros):
            delta = x[i] - prev
            vle((delta << 1) ^ (delta >> 31) if delta >= 0 else ((delta << 1) ^ -1) & 0xFFFFFFFF)
            prev = x[i]
            i += 1
    if state["n"]:
        out.extend(struct.pack("<I", (state["word"] << (4 * (8 - state["n"]))) & 0xFFFFFFFF))
    return bytes(out)


def test_rvl_matches_the_reference_bitstream() -> None:
    rng = np.random.default_rng(5)
    img = (1500 + rng.normal(0, 4, (37, 53))).astype(np.uint16)
    img[rng.random(img.shape) < 0.08] = 0
    img[0, :5] = 0
    img[-1, -7:] = 0
    img[10, 10] = 65535  # large jump both ways
    assert rvl_encode(img) == reference_rvl(img)
    starts_nonzero = img.copy()
    starts_nonzero[0, 0] = 1234
    assert rvl_encode(starts_nonzero) == reference_rvl(starts_nonzero)


@settings(max_examples=60, deadline=None)
@given(arrays(np.uint16, st.tuples(st.integers(1, 12), st.integers(1, 12)),
              elements=st.one_of(st.just(0), st.integers(0, 65535), st.integers(1000, 1010))))
def test_rvl_round_trip_and_reference_property(img: np.ndarray) -> None:
    enc = rvl_encode(img)
    assert enc == reference_rvl(img)
    assert np.array_equal(rvl_decode(enc, img.size).reshape(img.shape), img)


@pytest.mark.parametrize("codec", available_depth_codecs())
def test_every_codec_is_bit_exact_on_realistic_and_edge_images(codec: DepthCodec, qvga_frames) -> None:
    rng = np.random.default_rng(0)
    cases = [f.depth for f in qvga_frames[:3]] + [
        np.zeros((48, 64), np.uint16),
        np.full((48, 64), 65535, np.uint16),
        rng.integers(0, 65536, (31, 17), dtype=np.uint16),
        np.array([[7]], np.uint16),
    ]
    for img in cases:
        blob = encode_depth(img, codec)
        out = decode_depth(blob, codec)
        assert out.dtype == np.uint16 and out.shape == img.shape
        assert np.array_equal(out, img), codec.name


def test_the_chosen_codec_beats_png16_on_size(qvga_frames) -> None:
    d = qvga_frames[0].depth
    best = best_depth_codec()
    assert len(encode_depth(d, best)) < len(encode_depth(d, DepthCodec.PNG16))
    # numpy/stdlib-only fallbacks exist for an aircraft without zstandard/lz4
    assert {DepthCodec.RVL, DepthCodec.DELTA_ZLIB, DepthCodec.PNG16} <= set(available_depth_codecs())


@pytest.mark.parametrize("codec", available_depth_codecs())
def test_corrupt_depth_blobs_raise_codec_error_only(codec: DepthCodec, qvga_frames) -> None:
    blob = bytearray(encode_depth(qvga_frames[1].depth, codec))
    rng = np.random.default_rng(int(codec))
    for trial in range(30):
        b = bytearray(blob)
        if trial % 3 == 0:
            b = b[: rng.integers(0, len(b))]
        else:
            for _ in range(rng.integers(1, 8)):
                b[rng.integers(0, len(b))] ^= 1 << rng.integers(0, 8)
        try:
            out = decode_depth(bytes(b), codec)
        except CodecError:
            continue
        assert out.dtype == np.uint16  # a flip may still decode (no checksum inside codecs)
    with pytest.raises(CodecError):
        decode_depth(struct.pack(">HH", 60000, 60000) + b"x", codec)
    with pytest.raises(CodecError):
        decode_depth(b"\x00", codec)


def test_decode_depth_rejects_unknown_codec_ids() -> None:
    with pytest.raises(CodecError, match="unknown depth codec"):
        decode_depth(struct.pack(">HH", 2, 2) + b"\0" * 8, 99)


def test_jpeg_quality_changes_size_and_stays_close(qvga_frames) -> None:
    rgb = qvga_frames[0].rgb
    small, large = encode_rgb(rgb, 30), encode_rgb(rgb, 90)
    assert len(small) < 0.7 * len(large)
    out = decode_rgb(large)
    assert out.shape == rgb.shape
    mse = np.mean((out.astype(float) - rgb.astype(float)) ** 2)
    assert 10 * np.log10(255**2 / mse) > 30.0
    with pytest.raises(CodecError):
        decode_rgb(b"not a jpeg")
    with pytest.raises(CodecError):
        decode_rgb(large[:20])
