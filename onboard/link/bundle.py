"""A frame's images as one bundle split into fragments, with erasure coding (FEC).

The bundle of a frame is ``depth blob || RGB blob`` (either may be empty). It is cut into
``n`` data fragments of ``S`` bytes (the last one shorter) followed by ``repair`` repair
fragments of the code named in the header (``onboard.link.fec``: none, the 2-D XOR product
code of link v2, Reed-Solomon, or RaptorQ -- the default). Data fragments are always the
raw bundle bytes, so a part whose fragments all arrived is usable without any decoding.

FRAG body (link v3, big-endian, 30-byte header then the payload)::

    u32 frame, f64 t_sensor, u8 fec (onboard.link.fec ids), u8 param (per code),
    u16 frag_size S, u16 index (data 0..n-1, then repair n..n+repair-1), u16 repair,
    u8 depth_codec (0 = no depth), u8 rgb_codec (0 = no RGB), u32 depth_len, u32 rgb_len
"""

from __future__ import annotations

import struct
from typing import NamedTuple

import numpy as np

from onboard.link import fec as fec_codes
from onboard.link.fec import FEC_NONE, FEC_RAPTORQ, FEC_RS, FEC_XOR2D, check_layout, choose_cols, xor_grid  # noqa: F401
from onboard.link.protocol import ProtocolError

__all__ = ["FRAG", "MAX_BUNDLE", "BundleAssembler", "FragHeader", "fragment_bundle", "frag_payload_size", "parse_frag"]

FRAG = struct.Struct(">IdBBHHHBBII")  # 30 bytes
MAX_BUNDLE = 8 * 1024 * 1024  # bytes; refuse larger bundles before allocating
MIN_REPAIR = 2  # repair fragments of an MDS code at least (RaptorQ decodes k + 2 with ~1e-6 failure)


def frag_payload_size(max_body: int) -> int:
    """Largest multiple of 8 that fits a fragment payload in a body of ``max_body`` bytes."""
    return (max_body - FRAG.size) // 8 * 8


class FragHeader(NamedTuple):
    frame: int
    t_sensor: float
    fec: int
    param: int
    frag_size: int
    index: int  # type: ignore[assignment]  # a field named like tuple.index
    repair: int
    depth_codec: int
    rgb_codec: int
    depth_len: int
    rgb_len: int

    @property
    def total(self) -> int:
        return self.depth_len + self.rgb_len

    @property
    def cols(self) -> int:
        """XOR2D: the grid's columns."""
        return self.param

    @property
    def n_data(self) -> int:
        return -(-self.total // self.frag_size)

    def layout_key(self) -> tuple[int, ...]:
        """Fields every fragment of one bundle must agree on."""
        return self[2:5] + self[6:]


def repair_count(fec: int, n: int, overhead: float) -> int:
    """Repair fragments of code ``fec`` for ``n`` data fragments at ``overhead`` (repair / data)."""
    if fec == FEC_NONE:
        return 0
    if fec == FEC_XOR2D:
        return fec_codes.xor_repair_count(n)
    return int(min(max(n, 4), max(MIN_REPAIR, int(overhead * n + 1e-9))))  # floor: never above ``overhead``


def _resolve_code(fec: bool | int) -> int:
    if fec is True:
        return fec_codes.default_code()
    if fec is False:
        return FEC_NONE
    if int(fec) not in fec_codes.available_codes():
        raise ValueError(f"FEC code {fec} is not available here")
    return int(fec)


def fragment_bundle(frame: int, t_sensor: float, depth_codec: int, depth_blob: bytes, rgb_codec: int, rgb_blob: bytes,
                    frag_size: int, fec: bool | int = True, overhead: float = 0.2) -> list[bytes]:
    """FRAG bodies of one frame: data fragments in order, then the repair fragments.

    ``fec``: a code id of :mod:`onboard.link.fec`, True for the default code, False for none;
    ``overhead``: repair fragments per data fragment for RS and RaptorQ (XOR2D's is fixed).
    """
    total = len(depth_blob) + len(rgb_blob)
    if total == 0 or total > MAX_BUNDLE:
        raise ValueError(f"bundle of {total} bytes (limit {MAX_BUNDLE})")
    if frag_size % 8 or frag_size < 8:
        raise ValueError("frag_size must be a positive multiple of 8")
    code = _resolve_code(fec)
    n = -(-total // frag_size)
    repair = repair_count(code, n, overhead)
    if n + repair > 0xFFFF:
        raise ValueError("bundle needs more than 65535 fragments")
    param = fec_codes.code_param(code, n, repair)
    rows = -(-n // param) if code == FEC_XOR2D else n
    cells_n = rows * param if code == FEC_XOR2D else n
    buf = np.zeros(cells_n * frag_size, dtype=np.uint8)
    buf[: len(depth_blob)] = np.frombuffer(depth_blob, dtype=np.uint8)
    buf[len(depth_blob): total] = np.frombuffer(rgb_blob, dtype=np.uint8)
    raw = buf.tobytes()
    head = FRAG.pack(frame & 0xFFFFFFFF, t_sensor, code, param, frag_size, 0, repair, depth_codec, rgb_codec,
                     len(depth_blob), len(rgb_blob))
    pre, post = head[:16], head[18:]  # everything but the u16 index at offset 16
    out = [pre + i.to_bytes(2, "big") + post + raw[i * frag_size: min((i + 1) * frag_size, total)] for i in range(n)]
    if code == FEC_XOR2D:
        payloads = _xor_parities(buf, rows, param, frag_size)
    elif repair:
        payloads = fec_codes.encode_repair(code, buf.reshape(n, frag_size), total, repair)
    else:
        payloads = []
    out += [pre + (n + t).to_bytes(2, "big") + post + p for t, p in enumerate(payloads)]
    return out


def _xor_parities(buf: np.ndarray, rows: int, cols: int, S: int) -> list[bytes]:
    """Column parities (if >= 2 rows), then row parities (if >= 2 columns) of the XOR2D grid."""
    words = buf.view(np.uint64).reshape(rows, cols, S // 8)
    out: list[bytes] = []
    if rows >= 2:
        colpar = np.bitwise_xor.reduce(words, axis=0).tobytes()
        out += [colpar[c * S:(c + 1) * S] for c in range(cols)]
    if cols >= 2:
        rowpar = np.bitwise_xor.reduce(words, axis=1).tobytes()
        out += [rowpar[r * S:(r + 1) * S] for r in range(rows)]
    return out


def parse_frag(body: memoryview) -> tuple[FragHeader, memoryview]:
    """Header and payload of a FRAG body; checks the layout fields; raises :class:`ProtocolError`."""
    if len(body) < FRAG.size:
        raise ProtocolError("FRAG truncated")
    h = FragHeader._make(FRAG.unpack_from(body))
    if h.frag_size < 8 or h.frag_size % 8:
        raise ProtocolError("FRAG size must be a positive multiple of 8")
    if not 0 < h.total <= MAX_BUNDLE:
        raise ProtocolError(f"FRAG bundle size {h.total} out of range")
    if (h.depth_len > 0) != (h.depth_codec != 0) or (h.rgb_len > 0) != (h.rgb_codec != 0):
        raise ProtocolError("FRAG codec ids disagree with part lengths")
    n = h.n_data
    check_layout(h.fec, n, h.param, h.repair)
    if h.index >= n + h.repair:
        raise ProtocolError("FRAG index out of range")
    payload = body[FRAG.size:]
    want = h.frag_size if h.index != n - 1 else h.total - (n - 1) * h.frag_size
    if len(payload) != want:
        raise ProtocolError(f"FRAG payload of {len(payload)} bytes, expected {want}")
    return h, payload


class BundleAssembler:
    """Collects the fragments of one bundle and rebuilds missing data fragments from repair ones."""

    def __init__(self, first: FragHeader):
        self.key = first.layout_key()
        self.frame = first.frame
        self.t_sensor = first.t_sensor
        self.fec = first.fec
        self.depth_codec, self.rgb_codec = first.depth_codec, first.rgb_codec
        self.depth_len, self.rgb_len = first.depth_len, first.rgb_len
        self.total = first.total
        self.S = first.frag_size
        self.n = first.n_data
        self.n_repair = first.repair
        if self.fec == FEC_XOR2D:
            self.cols = first.param
            self.rows, self.n_col, self.n_row = xor_grid(self.n, self.cols)
        else:
            self.cols, self.rows, self.n_col, self.n_row = 1, self.n, 0, 0
        cells = self.rows * self.cols
        self._buf = bytearray(cells * self.S)  # data cells, row-major; memcpy target of add()
        self._mv = memoryview(self._buf)
        self.grid = np.frombuffer(self._buf, dtype=np.uint8).reshape(cells, self.S)
        self.have = np.zeros(cells, dtype=bool)
        self.have[self.n:] = True  # XOR2D's virtual zero cells
        self.repair = np.zeros((self.n_repair, self.S), dtype=np.uint8)
        self.have_repair = np.zeros(self.n_repair, dtype=bool)
        self.data_count = 0
        self.parity_count = 0
        self.recovered = 0
        self._stuck_at = -1  # received count at the last fruitless repair attempt

    @property
    def nbytes(self) -> int:
        return self.grid.nbytes + self.repair.nbytes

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
        if self.have_repair[j]:
            return False
        self.repair[j] = np.frombuffer(payload, dtype=np.uint8)
        self.have_repair[j] = True
        self.parity_count += 1
        return True

    def try_repair(self) -> int:
        """Rebuild whatever missing data fragments the repair fragments allow; returns how many."""
        if self.complete or self.data_count + self.parity_count < self.n:
            return 0
        received = self.data_count + self.parity_count
        if received == self._stuck_at:
            return 0
        if self.fec == FEC_XOR2D:
            fixed = self._repair_xor()
        elif self.fec == FEC_RAPTORQ:
            fixed = self._repair_raptorq()
        elif self.fec == FEC_RS:
            fixed = self._repair_rs()
        else:
            fixed = 0
        self.recovered += fixed
        if not self.complete:
            self._stuck_at = received
        return fixed

    def _fill(self, cell: int, data: bytes | np.ndarray) -> None:
        self.grid[cell] = np.frombuffer(data, dtype=np.uint8) if isinstance(data, bytes) else data
        self.have[cell] = True

    def _repair_raptorq(self) -> int:
        S, n = self.S, self.n
        pad = self.grid.reshape(-1)
        last = self.total - (n - 1) * S
        if self.have[n - 1] and last < S:
            pad[(n - 1) * S + last:] = 0  # the coded last symbol is zero-padded
        got: list[tuple[int, bytes | memoryview]] = [(int(i), self._mv[i * S:(i + 1) * S])
                                                     for i in np.flatnonzero(self.have[:n])]
        got += [(n + int(j), self.repair[j].data) for j in np.flatnonzero(self.have_repair)]
        out = fec_codes.raptorq_decode(got, self.total, S)
        if out is None:
            return 0
        missing = np.flatnonzero(~self.have[:n])
        self._mv[:self.total] = out
        self.have[:n] = True
        return len(missing)

    def _repair_rs(self) -> int:
        n, r, S = self.n, self.n_repair, self.S
        B = fec_codes.code_param(FEC_RS, n, r)
        fixed = 0
        for b in range(B):
            data_idx = list(range(b, n, B))
            if all(self.have[i] for i in data_idx):
                continue
            k, m = fec_codes.rs_block_sizes(n, r, B, b)
            shares = [(q, self.grid[i].tobytes()) for q, i in enumerate(data_idx) if self.have[i]]
            shares += [(k + q, self.repair[j].tobytes()) for q, j in enumerate(range(b, r, B)) if self.have_repair[j]]
            if len(shares) < k:
                continue
            data = fec_codes.rs_decode_block([x for _, x in shares], [q for q, _ in shares], k, m)
            for q, i in enumerate(data_idx):
                if not self.have[i]:
                    self._fill(i, data[q])
                    fixed += 1
        if self.have[n - 1]:
            last = self.total - (n - 1) * S
            self.grid[n - 1, last:] = 0
        return fixed

    def _repair_xor(self) -> int:
        """Repeat "repair every row, then every column, that misses one cell and has its parity"."""
        fixed = 0
        words = self.grid.view(np.uint64)
        have2 = self.have.reshape(self.rows, self.cols)
        colpar, have_col = self.repair[:self.n_col], self.have_repair[:self.n_col]
        rowpar, have_row = self.repair[self.n_col:], self.have_repair[self.n_col:]
        progress = True
        while progress and self.data_count + self.recovered + fixed < self.n:
            progress = False
            if self.n_row:
                miss = self.cols - have2.sum(axis=1)
                for r in np.flatnonzero((miss == 1) & have_row):
                    cell = r * self.cols + int(np.argmin(have2[r]))
                    block = words[r * self.cols:(r + 1) * self.cols]
                    words[cell] = np.bitwise_xor.reduce(block, axis=0) ^ rowpar[r].view(np.uint64)
                    self.have[cell] = True
                    fixed += 1
                    progress = True
            if self.n_col:
                miss = self.rows - have2.sum(axis=0)
                for c in np.flatnonzero((miss == 1) & have_col):
                    cell = int(np.argmin(have2[:, c])) * self.cols + c
                    block = words.reshape(self.rows, self.cols, -1)[:, c]
                    words[cell] = np.bitwise_xor.reduce(block, axis=0) ^ colpar[c].view(np.uint64)
                    self.have[cell] = True
                    fixed += 1
                    progress = True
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
