"""A frame's images as one bundle split into fragments, with 2-D XOR parity (FEC).

The bundle of a frame is ``depth blob || RGB blob`` (either may be empty). It is cut into
``n`` data fragments of ``S`` bytes (the last one shorter), laid out row-major on a grid of
``cols`` columns and ``rows = ceil(n / cols)`` rows (cells past ``n`` are virtual zeros and
never sent). With FEC on, the sender adds one XOR parity fragment per column (covering the
fragments ``c, c + cols, c + 2 cols, ...``) and one per row (``r cols .. r cols + cols - 1``):
a product code. The receiver repeatedly repairs any row or column that misses exactly one
fragment, so every pattern of isolated losses is repaired, as is a burst of up to ``cols``
consecutive datagrams (one row, one per column). ``cols = ceil(sqrt(n))`` gives an overhead of
about ``2 / sqrt(n)`` (15 % for a 180-fragment frame). A frame fails only when losses form a
closed pattern (e.g. four in a rectangle), which at 1 % random loss happens to well under
1 % of VGA RGB-D frames; see bench/bench_link.py. XOR runs on uint64 words in numpy.

FRAG body (big-endian, 28-byte header then the payload)::

    u32 frame, f64 t_sensor, u8 fec (0 none, 1 xor-2d), u8 cols, u16 frag_size S,
    u16 index (data 0..n-1, then column parities n..n+cols-1, then row parities),
    u8 depth_codec (0 = no depth), u8 rgb_codec (0 = no RGB), u32 depth_len, u32 rgb_len
"""

from __future__ import annotations

import math
import struct
from typing import NamedTuple

import numpy as np

from onboard.link.protocol import ProtocolError

__all__ = ["FRAG", "MAX_BUNDLE", "BundleAssembler", "FragHeader", "fragment_bundle", "frag_payload_size", "parse_frag"]

FRAG = struct.Struct(">IdBBHHBBII")  # 28 bytes
MAX_BUNDLE = 8 * 1024 * 1024  # bytes; refuse larger bundles before allocating
FEC_NONE = 0
FEC_XOR2D = 1


def frag_payload_size(max_body: int) -> int:
    """Largest multiple of 8 that fits a fragment payload in a body of ``max_body`` bytes."""
    return (max_body - FRAG.size) // 8 * 8


class FragHeader(NamedTuple):
    frame: int
    t_sensor: float
    fec: int
    cols: int
    frag_size: int
    index: int  # type: ignore[assignment]  # a field named like tuple.index
    depth_codec: int
    rgb_codec: int
    depth_len: int
    rgb_len: int

    @property
    def total(self) -> int:
        return self.depth_len + self.rgb_len

    def layout_key(self) -> tuple[int, ...]:
        """Fields every fragment of one bundle must agree on."""
        return self[2:5] + self[6:]


def _layout(total: int, frag_size: int, cols: int, fec: int) -> tuple[int, int, int, int]:
    """``(n_data, rows, n_colpar, n_rowpar)`` of a bundle."""
    n = -(-total // frag_size)
    rows = -(-n // cols)
    n_col = cols if fec and rows >= 2 else 0
    n_row = rows if fec and cols >= 2 else 0
    return n, rows, n_col, n_row


def choose_cols(n_data: int) -> int:
    return int(min(255, max(1, math.ceil(math.sqrt(n_data)))))


def fragment_bundle(frame: int, t_sensor: float, depth_codec: int, depth_blob: bytes, rgb_codec: int, rgb_blob: bytes,
                    frag_size: int, fec: bool = True) -> list[bytes]:
    """FRAG bodies of one frame: data fragments in order, then column and row parities."""
    total = len(depth_blob) + len(rgb_blob)
    if total == 0 or total > MAX_BUNDLE:
        raise ValueError(f"bundle of {total} bytes (limit {MAX_BUNDLE})")
    if frag_size % 8 or frag_size < 8:
        raise ValueError("frag_size must be a positive multiple of 8")
    n = -(-total // frag_size)
    cols = choose_cols(n)
    fec_id = FEC_XOR2D if fec else FEC_NONE
    n, rows, n_col, n_row = _layout(total, frag_size, cols, fec_id)
    if n + n_col + n_row > 0xFFFF:
        raise ValueError("bundle needs more than 65535 fragments")
    buf = np.zeros(rows * cols * frag_size, dtype=np.uint8)
    buf[: len(depth_blob)] = np.frombuffer(depth_blob, dtype=np.uint8)
    buf[len(depth_blob): total] = np.frombuffer(rgb_blob, dtype=np.uint8)
    raw = buf.tobytes()

    def head(i: int) -> bytes:
        return FRAG.pack(frame & 0xFFFFFFFF, t_sensor, fec_id, cols, frag_size, i, depth_codec, rgb_codec,
                         len(depth_blob), len(rgb_blob))

    out = [head(i) + raw[i * frag_size: min((i + 1) * frag_size, total)] for i in range(n)]
    if n_col or n_row:
        words = buf.view(np.uint64).reshape(rows, cols, frag_size // 8)
        if n_col:
            colpar = np.bitwise_xor.reduce(words, axis=0).tobytes()
            out += [head(n + c) + colpar[c * frag_size:(c + 1) * frag_size] for c in range(n_col)]
        if n_row:
            rowpar = np.bitwise_xor.reduce(words, axis=1).tobytes()
            out += [head(n + n_col + r) + rowpar[r * frag_size:(r + 1) * frag_size] for r in range(n_row)]
    return out


def parse_frag(body: memoryview) -> tuple[FragHeader, memoryview]:
    """Header and payload of a FRAG body; checks the layout fields; raises :class:`ProtocolError`."""
    if len(body) < FRAG.size:
        raise ProtocolError("FRAG truncated")
    h = FragHeader._make(FRAG.unpack_from(body))
    if h.fec not in (FEC_NONE, FEC_XOR2D) or h.cols == 0:
        raise ProtocolError("FRAG with unknown FEC or zero columns")
    if h.frag_size < 8 or h.frag_size % 8:
        raise ProtocolError("FRAG size must be a positive multiple of 8")
    if not 0 < h.total <= MAX_BUNDLE:
        raise ProtocolError(f"FRAG bundle size {h.total} out of range")
    if (h.depth_len > 0) != (h.depth_codec != 0) or (h.rgb_len > 0) != (h.rgb_codec != 0):
        raise ProtocolError("FRAG codec ids disagree with part lengths")
    n, rows, n_col, n_row = _layout(h.total, h.frag_size, h.cols, h.fec)
    if h.index >= n + n_col + n_row:
        raise ProtocolError("FRAG index out of range")
    payload = body[FRAG.size:]
    want = h.frag_size if h.index != n - 1 else h.total - (n - 1) * h.frag_size
    if len(payload) != want:
        raise ProtocolError(f"FRAG payload of {len(payload)} bytes, expected {want}")
    return h, payload


class BundleAssembler:
    """Collects the fragments of one bundle and repairs missing ones from the parities."""

    def __init__(self, first: FragHeader):
        self.key = first.layout_key()
        self.frame = first.frame
        self.t_sensor = first.t_sensor
        self.depth_codec, self.rgb_codec = first.depth_codec, first.rgb_codec
        self.depth_len, self.rgb_len = first.depth_len, first.rgb_len
        self.total = first.total
        self.S = first.frag_size
        self.cols = first.cols
        self.n, self.rows, self.n_col, self.n_row = _layout(self.total, self.S, self.cols, first.fec)
        cells = self.rows * self.cols
        self._buf = bytearray(cells * self.S)  # data cells, row-major; memcpy target of add()
        self._mv = memoryview(self._buf)
        self.grid = np.frombuffer(self._buf, dtype=np.uint8).reshape(cells, self.S)
        self.have = np.zeros(cells, dtype=bool)
        self.have[self.n:] = True  # virtual zero cells
        self.colpar = np.zeros((self.n_col, self.S), dtype=np.uint8)
        self.have_col = np.zeros(self.n_col, dtype=bool)
        self.rowpar = np.zeros((self.n_row, self.S), dtype=np.uint8)
        self.have_row = np.zeros(self.n_row, dtype=bool)
        self.data_count = 0
        self.parity_count = 0
        self.recovered = 0
        self._stuck_at = -1  # received count at the last fruitless repair attempt

    @property
    def nbytes(self) -> int:
        return self.grid.nbytes + self.colpar.nbytes + self.rowpar.nbytes

    @property
    def complete(self) -> bool:
        return self.data_count + self.recovered >= self.n

    def add(self, h: FragHeader, payload: memoryview) -> bool:
        """Store one fragment (False for a duplicate); raises :class:`ProtocolError` on a layout mismatch."""
        if h.layout_key() != self.key:
            raise ProtocolError("fragment disagrees with the bundle layout")
        i = h.index
        if i < self.n:
            if self.have[i]:
                return False
            off = i * self.S
            self._mv[off:off + len(payload)] = payload
            self.have[i] = True
            self.data_count += 1
            return True
        j = i - self.n
        if j < self.n_col:
            if self.have_col[j]:
                return False
            self.colpar[j] = np.frombuffer(payload, dtype=np.uint8)
            self.have_col[j] = True
        else:
            j -= self.n_col
            if self.have_row[j]:
                return False
            self.rowpar[j] = np.frombuffer(payload, dtype=np.uint8)
            self.have_row[j] = True
        self.parity_count += 1
        return True

    def try_repair(self) -> int:
        """Rebuild whatever missing data fragments the parities allow; returns how many."""
        if self.complete or self.data_count + self.parity_count < self.n:
            return 0
        received = self.data_count + self.parity_count
        if received == self._stuck_at:
            return 0
        fixed = 0
        words = self.grid.view(np.uint64)
        have2 = self.have.reshape(self.rows, self.cols)
        progress = True
        while progress and not self.complete:
            progress = False
            if self.n_row:
                miss = self.cols - have2.sum(axis=1)
                for r in np.flatnonzero((miss == 1) & self.have_row):
                    c = int(np.argmin(have2[r]))
                    cell = r * self.cols + c
                    block = words[r * self.cols:(r + 1) * self.cols]
                    words[cell] = np.bitwise_xor.reduce(block, axis=0) ^ self.rowpar[r].view(np.uint64)
                    self.have[cell] = True
                    fixed += 1
                    self.recovered += 1
                    progress = True
            if self.n_col:
                miss = self.rows - have2.sum(axis=0)
                for c in np.flatnonzero((miss == 1) & self.have_col):  # type: ignore[assignment]
                    r = int(np.argmin(have2[:, c]))  # type: ignore[assignment]
                    cell = r * self.cols + c
                    block = words.reshape(self.rows, self.cols, -1)[:, c]
                    words[cell] = np.bitwise_xor.reduce(block, axis=0) ^ self.colpar[c].view(np.uint64)
                    self.have[cell] = True
                    fixed += 1
                    self.recovered += 1
                    progress = True
        if not self.complete:
            self._stuck_at = received
        return fixed

    def _range_present(self, start: int, end: int) -> bool:
        if end <= start:
            return False
        return bool(self.have[start // self.S:(end - 1) // self.S + 1].all())

    def parts(self) -> tuple[bytes | None, bytes | None]:
        """``(depth_blob, rgb_blob)``: each part whose bytes are all present, else None."""
        dl, tl = self.depth_len, self.total
        depth = bytes(self._mv[:dl]) if self._range_present(0, dl) else None
        rgb = bytes(self._mv[dl:tl]) if self._range_present(dl, tl) else None
        return depth, rgb
