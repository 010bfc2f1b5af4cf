"""Image codecs of the link: lossless 16-bit depth (several, negotiated by id) and JPEG colour.

Depth is always bit-exact. Every depth blob on the wire is ``u16 width, u16 height`` (big
endian) followed by the codec's payload; the codec id travels in the fragment header
(``docs/protocol.md``). The aircraft may only rely on numpy/OpenCV/stdlib, so the zstd and lz4
codecs are used only when ``zstandard`` / ``lz4`` import; :func:`best_depth_codec` picks the
fastest-smallest codec that is available (order chosen by ``bench/bench_link.py``) and the
ground station decodes whatever id arrives.

RVL (A. D. Wilson, "Fast lossless depth image compression", ISS 2017) is implemented
bit-compatibly with the reference code (and ROS ``compressed_depth_image_transport``'s
``RvlCodec``, unsigned 16-bit input): zero runs and non-zero runs alternate, non-zero pixels
are coded as zig-zag deltas from the previous non-zero pixel, every integer in 3-bit groups
with a continuation bit (a nibble), eight nibbles per little-endian 32-bit word, first nibble
in the most significant position. The reference is a serial loop; here the encoder is fully
vectorised (run detection, zig-zag, nibble counts and placement are whole-array numpy
operations) and so is the decoder's nibble -> integer step. The one serial part left is
finding where each (zeros, non-zeros) run header sits in the integer stream: the position of
run ``k + 1`` depends on the length of run ``k`` (a linked list), which no prefix sum can
resolve. That walk is a Python loop over *runs* (not pixels) reading a memoryview, about
0.15 us per run -- a few hundred microseconds for a typical depth image with a few thousand
holes. (Pointer-jumping would vectorise it but costs O(n log n) gathers, which measured slower.)
"""

from __future__ import annotations

import struct
import threading
import zlib
from enum import IntEnum

import cv2
import numpy as np

try:  # optional on the aircraft, always installed on the ground station
    import zstandard as _zstd
except ImportError:  # pragma: no cover - exercised only on minimal installs
    _zstd = None  # type: ignore[assignment]
try:
    import lz4.block as _lz4
except ImportError:  # pragma: no cover
    _lz4 = None

__all__ = [
    "CodecError",
    "DepthCodec",
    "ImageTooLargeError",
    "RgbCodec",
    "available_depth_codecs",
    "best_depth_codec",
    "decode_depth",
    "decode_rgb",
    "encode_depth",
    "encode_rgb",
    "jpeg_size",
    "rvl_decode",
    "rvl_encode",
]

MAX_PIXELS = 4096 * 4096  # refuse absurd sizes before allocating anything
_DIMS = struct.Struct(">HH")


class CodecError(ValueError):
    """A blob cannot be encoded/decoded: corrupt payload, unknown or unavailable codec."""


class ImageTooLargeError(CodecError):
    """A blob claims more than :data:`MAX_PIXELS` pixels (refused before anything is allocated)."""


class DepthCodec(IntEnum):
    """Depth codec ids (wire values, never reuse a number)."""

    RAW = 1  # little-endian uint16, uncompressed
    PNG16 = 2  # 16-bit PNG through OpenCV (compression level 1)
    RVL = 3  # Wilson 2017 run-length + variable-length deltas
    DELTA_ZLIB = 4  # row-major left-neighbour delta, zig-zag, byte planes split, zlib level 1
    ZSTD = 5  # zstd level 1 of the raw little-endian bytes
    LZ4 = 6  # lz4 block of the raw little-endian bytes
    RVL_ZSTD = 7  # zstd level 1 of the RVL stream
    DELTA_ZSTD = 8  # delta + byte planes (as DELTA_ZLIB), zstd level 1
    DELTA_LZ4 = 9  # delta + byte planes, lz4 block


class RgbCodec(IntEnum):
    """Colour codec ids (wire values)."""

    JPEG = 1


# Preference order of the sender's automatic choice, from bench/bench_link.py (see
# docs/protocol.md): the first available one wins. RVL is the numpy-only fallback.
DEPTH_PREFERENCE: tuple[DepthCodec, ...] = (
    DepthCodec.DELTA_ZSTD,
    DepthCodec.RVL_ZSTD,
    DepthCodec.RVL,
    DepthCodec.DELTA_ZLIB,
    DepthCodec.PNG16,
    DepthCodec.RAW,
)

_NEEDS = {
    DepthCodec.ZSTD: "zstandard",
    DepthCodec.RVL_ZSTD: "zstandard",
    DepthCodec.DELTA_ZSTD: "zstandard",
    DepthCodec.LZ4: "lz4",
    DepthCodec.DELTA_LZ4: "lz4",
}


def available_depth_codecs() -> list[DepthCodec]:
    """Codecs this interpreter can encode and decode (zstd/lz4 ones need their package)."""
    out = []
    for c in DepthCodec:
        need = _NEEDS.get(c)
        if need == "zstandard" and _zstd is None:
            continue
        if need == "lz4" and _lz4 is None:
            continue
        out.append(c)
    return out


def best_depth_codec() -> DepthCodec:
    """The preferred codec among the available ones (:data:`DEPTH_PREFERENCE`)."""
    avail = set(available_depth_codecs())
    return next(c for c in DEPTH_PREFERENCE if c in avail)


# --------------------------------------------------------------------------- RVL
_NIB_LUT_BITS = 18
_nib_lut: np.ndarray | None = None


def _nibble_counts(v: np.ndarray) -> np.ndarray:
    """Number of 3-bit groups RVL needs for each non-negative integer (at least one), int32."""
    global _nib_lut
    if _nib_lut is None:
        bits = np.zeros(1 << _NIB_LUT_BITS, dtype=np.int32)
        bits[1:] = np.floor(np.log2(np.arange(1, 1 << _NIB_LUT_BITS))).astype(np.int32) + 1
        _nib_lut = np.maximum((bits + 2) // 3, 1).astype(np.int32)
    c = np.take(_nib_lut, v, mode="clip")
    big = v >= (1 << _NIB_LUT_BITS)
    if big.any():  # only run lengths of huge images get here
        _, e = np.frexp(v[big].astype(np.float64))
        c[big] = (e + 2) // 3
    return c


def rvl_encode(depth: np.ndarray) -> bytes:
    """RVL-compress a uint16 image (row-major order), bit-exact with Wilson's reference."""
    x = np.ascontiguousarray(depth, dtype=np.uint16).reshape(-1)
    n = x.size
    if n == 0:
        return b""
    nz = x != 0
    # run boundaries: runs alternate zero / non-zero, starting with a (possibly empty) zero run
    change = np.flatnonzero(nz[1:] != nz[:-1]) + 1
    bounds = np.concatenate(([0], change, [n])).astype(np.int32)
    runs = np.diff(bounds)
    if nz[0]:
        runs = np.concatenate(([0], runs))
    if runs.size % 2:
        runs = np.concatenate((runs, [0]))
    runs = runs.astype(np.int32)
    zeros = runs[0::2]
    nonzeros = runs[1::2]
    k = zeros.size
    vals_nz = x[nz].astype(np.int32)
    delta = np.empty_like(vals_nz)
    if vals_nz.size:
        delta[0] = vals_nz[0]
        np.subtract(vals_nz[1:], vals_nz[:-1], out=delta[1:])
    zig = (delta << 1) ^ (delta >> 31)
    m = 2 * k + vals_nz.size
    hdr = 2 * np.arange(k, dtype=np.int32)
    hdr[1:] += np.cumsum(nonzeros[:-1], dtype=np.int32)
    stream = np.empty(m, dtype=np.int32)
    is_val = np.ones(m, dtype=bool)
    is_val[hdr] = False
    is_val[hdr + 1] = False
    stream[is_val] = zig
    stream[hdr] = zeros
    stream[hdr + 1] = nonzeros
    return _vle_pack(stream)


def _vle_pack(stream: np.ndarray) -> bytes:
    """Integers -> RVL nibble words (little-endian int32, first nibble most significant)."""
    c = _nibble_counts(stream)
    ends = np.cumsum(c, dtype=np.int32 if c.size < (1 << 28) else np.int64)
    total = int(ends[-1])
    off = ends - c
    words = (total + 7) // 8
    nib = np.zeros(words * 8, dtype=np.uint8)
    # first nibble of every integer, then the second of those that need one, and so on
    nib[off] = (stream & 7).astype(np.uint8) | ((c > 1).astype(np.uint8) << 3)
    idx = np.flatnonzero(c > 1)
    k = 1
    while idx.size:
        ci = c[idx]
        more = ci > k + 1
        nib[off[idx] + k] = ((stream[idx] >> (3 * k)) & 7).astype(np.uint8) | (more.astype(np.uint8) << 3)
        idx = idx[more]
        k += 1
    pairs = nib.reshape(words, 4, 2)
    byts = ((pairs[:, :, 0] << 4) | pairs[:, :, 1])[:, ::-1]
    return byts.tobytes()


def _vle_unpack(data: bytes) -> np.ndarray:
    """RVL nibble words -> all integers they hold (int32), trailing padding included."""
    if len(data) % 4:
        raise CodecError("RVL stream length is not a multiple of 4 bytes")
    b = np.frombuffer(data, dtype=np.uint8).reshape(-1, 4)[:, ::-1]
    nib = np.empty((b.shape[0], 4, 2), dtype=np.uint8)
    np.right_shift(b, 4, out=nib[:, :, 0])
    np.bitwise_and(b, 15, out=nib[:, :, 1])
    nib = nib.reshape(-1)  # type: ignore[assignment]
    ends = np.flatnonzero(nib < 8)
    if ends.size == 0:
        return np.zeros(0, dtype=np.int32)
    lengths = np.diff(ends, prepend=-1)
    low = nib & 7
    # Horner from each integer's last (most significant) nibble back to its first
    vals = np.take(low, ends).astype(np.int32)
    idx = np.flatnonzero(lengths > 1)
    j = 1
    while idx.size:
        if j > 7:
            raise CodecError("RVL integer longer than 24 bits")
        vals[idx] = (vals[idx] << 3) | np.take(low, ends[idx] - j)
        idx = idx[lengths[idx] > j + 1]
        j += 1
    return vals


def rvl_decode(data: bytes, num_pixels: int) -> np.ndarray:
    """Inverse of :func:`rvl_encode`: flat uint16 array of ``num_pixels``; raises :class:`CodecError`."""
    out = np.zeros(num_pixels, dtype=np.uint16)
    if num_pixels == 0:
        return out
    vals = _vle_unpack(data)
    mv = memoryview(vals)  # type: ignore[arg-type]
    size = vals.size
    hdr: list[int] = []
    p = 0
    done = 0
    try:  # walk the run headers: the only serial step (a loop over runs, not pixels)
        while done < num_pixels:
            z = mv[p]
            nzc = mv[p + 1]
            hdr.append(p)
            done += z + nzc
            p += 2 + nzc
    except IndexError as exc:
        raise CodecError("RVL stream ends before the image is complete") from exc
    if done != num_pixels or p > size:
        raise CodecError("RVL runs do not add up to the image size")
    h = np.asarray(hdr, dtype=np.intp)
    zeros = vals[h]
    nonzeros = vals[h + 1]
    is_val = np.ones(p, dtype=bool)
    is_val[h] = False
    is_val[h + 1] = False
    zig = vals[:p][is_val]
    delta = (zig >> 1) ^ -(zig & 1)
    values = np.cumsum(delta, dtype=np.int32)
    if values.size and (values.min() < 1 or values.max() > 65535):
        raise CodecError("RVL values outside 1..65535")
    mask = np.repeat(np.tile(np.array([False, True]), zeros.size), np.stack([zeros, nonzeros], 1).reshape(-1))
    out[mask] = values.astype(np.uint16)
    return out


# ------------------------------------------------------------- delta + planes
def _delta_planes(x: np.ndarray) -> bytes:
    """Row-major left-neighbour delta (mod 2^16), zig-zagged, low-byte plane then high-byte plane.

    Zig-zag maps the small signed residuals of a smooth, noisy surface to small unsigned
    numbers, so the high-byte plane is almost all zeros and the entropy coder behind gets
    ~30 % more out of it than from two's complement residuals (measured: 3.65 vs 2.73 with zstd).
    """
    flat = x.reshape(-1)
    d = np.empty(flat.size, dtype=np.uint16)
    d[0] = flat[0]
    np.subtract(flat[1:], flat[:-1], out=d[1:])
    s = d.view(np.int16)
    zz = ((s << 1) ^ (s >> 15)).view(np.uint16)
    out = np.empty((2, flat.size), dtype=np.uint8)
    np.bitwise_and(zz, 0xFF, out=out[0], casting="unsafe")
    np.right_shift(zz, 8, out=out[1], casting="unsafe")
    return out.tobytes()


def _undelta_planes(data: bytes, n: int) -> np.ndarray:
    if len(data) != 2 * n:
        raise CodecError(f"delta stream has {len(data)} bytes, expected {2 * n}")
    planes = np.frombuffer(data, dtype=np.uint8).reshape(2, n)
    zz = planes[1].astype(np.uint16) << 8
    zz |= planes[0]
    d = (zz >> 1) ^ (np.uint16(0) - (zz & 1))
    return np.cumsum(d, dtype=np.uint16)


# ----------------------------------------------------------- compressors
_local = threading.local()


def _zc():
    c = getattr(_local, "zc", None)
    if c is None:
        c = _local.zc = _zstd.ZstdCompressor(level=1)
        _local.zd = _zstd.ZstdDecompressor()
    return c


def _zstd_compress(b: bytes) -> bytes:
    if _zstd is None:
        raise CodecError("zstd codec unavailable (install zstandard)")
    return _zc().compress(b)


def _zstd_decompress(b: bytes, size: int) -> bytes:
    if _zstd is None:
        raise CodecError("zstd codec unavailable (install zstandard)")
    _zc()
    try:
        out = _local.zd.decompress(b, max_output_size=size)
    except _zstd.ZstdError as exc:
        raise CodecError(f"corrupt zstd payload ({exc})") from exc
    return out


def _lz4_compress(b: bytes) -> bytes:
    if _lz4 is None:
        raise CodecError("lz4 codec unavailable (install lz4)")
    return _lz4.compress(b, store_size=False)


def _lz4_decompress(b: bytes, size: int) -> bytes:
    if _lz4 is None:
        raise CodecError("lz4 codec unavailable (install lz4)")
    try:
        return _lz4.decompress(b, uncompressed_size=size)
    except _lz4.LZ4BlockError as exc:
        raise CodecError(f"corrupt lz4 payload ({exc})") from exc


def _zlib_decompress(b: bytes, size: int) -> bytes:
    d = zlib.decompressobj()
    try:
        out = d.decompress(b, size + 1)
    except zlib.error as exc:
        raise CodecError(f"corrupt zlib payload ({exc})") from exc
    if len(out) > size:
        raise CodecError("zlib payload larger than the image")
    return out


# RVL's worst case is 1.5 nibble-words per pixel; bound the zstd output of RVL_ZSTD by it.
def _rvl_bound(n: int) -> int:
    return 4 * ((6 * n + 2 * (n + 1) * 8 + 7) // 8) + 16


# -------------------------------------------------------------- public depth API
def encode_depth(depth: np.ndarray, codec: DepthCodec) -> bytes:
    """Encode a ``(H, W)`` uint16 image into a depth blob (``u16 W, u16 H`` + payload)."""
    if depth.dtype != np.uint16 or depth.ndim != 2:
        raise CodecError(f"depth must be a 2-D uint16 image, got {depth.dtype} with shape {depth.shape}")
    h, w = depth.shape
    if not (0 < w <= 65535 and 0 < h <= 65535) or w * h > MAX_PIXELS:
        raise CodecError(f"depth image size {w}x{h} not supported")
    x = np.ascontiguousarray(depth)
    codec = DepthCodec(codec)
    if codec is DepthCodec.RAW:
        payload = x.astype("<u2", copy=False).tobytes()
    elif codec is DepthCodec.PNG16:
        ok, buf = cv2.imencode(".png", x, [cv2.IMWRITE_PNG_COMPRESSION, 1])
        if not ok:
            raise CodecError("OpenCV could not PNG-encode the depth image")
        payload = buf.tobytes()
    elif codec is DepthCodec.RVL:
        payload = rvl_encode(x)
    elif codec is DepthCodec.RVL_ZSTD:
        payload = _zstd_compress(rvl_encode(x))
    elif codec is DepthCodec.DELTA_ZLIB:
        payload = zlib.compress(_delta_planes(x), 1)
    elif codec is DepthCodec.DELTA_ZSTD:
        payload = _zstd_compress(_delta_planes(x))
    elif codec is DepthCodec.DELTA_LZ4:
        payload = _lz4_compress(_delta_planes(x))
    elif codec is DepthCodec.ZSTD:
        payload = _zstd_compress(x.astype("<u2", copy=False).tobytes())
    elif codec is DepthCodec.LZ4:
        payload = _lz4_compress(x.astype("<u2", copy=False).tobytes())
    else:  # pragma: no cover - IntEnum exhausts the cases
        raise CodecError(f"unknown depth codec {codec}")
    return _DIMS.pack(w, h) + payload


def decode_depth(blob: bytes | memoryview, codec: int) -> np.ndarray:
    """Decode a depth blob to a ``(H, W)`` uint16 image; raises :class:`CodecError` on any problem."""
    blob = bytes(blob)
    if len(blob) < _DIMS.size:
        raise CodecError("depth blob shorter than its size header")
    w, h = _DIMS.unpack_from(blob)
    n = w * h
    if n == 0:
        raise CodecError(f"depth blob claims an image of {w}x{h}")
    if n > MAX_PIXELS:
        raise ImageTooLargeError(f"depth blob claims {w}x{h} pixels, more than the {MAX_PIXELS} cap")
    try:
        codec = DepthCodec(codec)
    except ValueError as exc:
        raise CodecError(f"unknown depth codec id {codec}") from exc
    payload = blob[_DIMS.size:]
    if codec is DepthCodec.RAW:
        if len(payload) != 2 * n:
            raise CodecError("raw depth payload has the wrong size")
        flat = np.frombuffer(payload, dtype="<u2").astype(np.uint16)
    elif codec is DepthCodec.PNG16:
        img = cv2.imdecode(np.frombuffer(payload, dtype=np.uint8), cv2.IMREAD_UNCHANGED)
        if img is None or img.dtype != np.uint16 or img.shape != (h, w):
            raise CodecError("corrupt PNG-16 depth payload")
        return img
    elif codec is DepthCodec.RVL:
        flat = rvl_decode(payload, n)
    elif codec is DepthCodec.RVL_ZSTD:
        flat = rvl_decode(_zstd_decompress(payload, _rvl_bound(n)), n)
    elif codec is DepthCodec.DELTA_ZLIB:
        flat = _undelta_planes(_zlib_decompress(payload, 2 * n), n)
    elif codec is DepthCodec.DELTA_ZSTD:
        flat = _undelta_planes(_zstd_decompress(payload, 2 * n), n)
    elif codec is DepthCodec.DELTA_LZ4:
        flat = _undelta_planes(_lz4_decompress(payload, 2 * n), n)
    elif codec is DepthCodec.ZSTD:
        raw = _zstd_decompress(payload, 2 * n)
        if len(raw) != 2 * n:
            raise CodecError("zstd depth payload has the wrong size")
        flat = np.frombuffer(raw, dtype="<u2").astype(np.uint16)
    elif codec is DepthCodec.LZ4:
        raw = _lz4_decompress(payload, 2 * n)
        if len(raw) != 2 * n:
            raise CodecError("lz4 depth payload has the wrong size")
        flat = np.frombuffer(raw, dtype="<u2").astype(np.uint16)
    else:  # pragma: no cover
        raise CodecError(f"unknown depth codec {codec}")
    return flat.reshape(h, w)


# ---------------------------------------------------------------------- colour
def encode_rgb(rgb: np.ndarray, quality: int) -> bytes:
    """JPEG-encode a BGR uint8 image (libjpeg-turbo through OpenCV), quality 1..100."""
    if rgb.dtype != np.uint8 or rgb.ndim not in (2, 3):
        raise CodecError(f"rgb must be a uint8 image, got {rgb.dtype} with shape {rgb.shape}")
    q = int(min(100, max(1, quality)))
    ok, buf = cv2.imencode(".jpg", rgb, [cv2.IMWRITE_JPEG_QUALITY, q])
    if not ok:
        raise CodecError("OpenCV could not JPEG-encode the colour image")
    return buf.tobytes()


# SOFn markers (frame headers) of ITU-T T.81 B.2.2; C4 (DHT), C8 (JPG), CC (DAC) share the range
_SOF = frozenset(range(0xC0, 0xD0)) - {0xC4, 0xC8, 0xCC}


def jpeg_size(blob: bytes | memoryview) -> tuple[int, int]:
    """``(width, height)`` from a JPEG's frame header, read without decoding; raises :class:`CodecError`.

    Walks the marker segments after SOI (T.81 B.1.1.4: ``FF xx`` + big-endian length) up to the
    first SOFn; a stream that reaches its scan (SOS) or its end first, or whose frame header
    says height 0 (size given later by DNL), is refused.
    """
    b = blob if isinstance(blob, bytes) else bytes(blob)
    if len(b) < 4 or b[0] != 0xFF or b[1] != 0xD8:
        raise CodecError("colour payload is not a JPEG")
    pos = 2
    while pos + 4 <= len(b):
        if b[pos] != 0xFF:
            raise CodecError("corrupt JPEG header (marker expected)")
        marker = b[pos + 1]
        if marker == 0xFF:  # fill byte
            pos += 1
            continue
        (length,) = struct.unpack_from(">H", b, pos + 2)
        if marker in _SOF:
            if length < 8 or pos + 9 > len(b):
                raise CodecError("truncated JPEG frame header")
            h, w = struct.unpack_from(">HH", b, pos + 5)
            if w == 0 or h == 0:
                raise CodecError(f"JPEG frame header claims {w}x{h} pixels")
            return w, h
        if marker in (0xDA, 0xD9) or length < 2:
            break
        pos += 2 + length
    raise CodecError("JPEG without a frame header before its scan")


def decode_rgb(blob: bytes | memoryview, codec: int = RgbCodec.JPEG) -> np.ndarray:
    """JPEG blob -> ``(H, W, 3)`` BGR uint8; raises :class:`CodecError`.

    The size in the JPEG's frame header is checked against :data:`MAX_PIXELS` (the depth cap,
    16.8 Mpx: a 4096x4096 image, 50 MB decoded) before decoding, so a 600-byte JPEG claiming
    5000x5000 costs nothing (:class:`ImageTooLargeError`).
    """
    if codec != RgbCodec.JPEG:
        raise CodecError(f"unknown colour codec id {codec}")
    w, h = jpeg_size(blob)
    if w * h > MAX_PIXELS:
        raise ImageTooLargeError(f"JPEG claims {w}x{h} pixels, more than the {MAX_PIXELS} cap")
    arr = np.frombuffer(blob, dtype=np.uint8)
    img = cv2.imdecode(arr, cv2.IMREAD_COLOR)
    if img is None:
        raise CodecError("corrupt JPEG payload")
    if img.shape[0] != h or img.shape[1] != w:
        raise CodecError(f"JPEG decoded to {img.shape[1]}x{img.shape[0]}, its header said {w}x{h}")
    return img
