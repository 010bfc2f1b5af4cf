"""Erasure codes over the fragments of an image bundle (docs/protocol.md §5).

A bundle is ``n`` data fragments of ``S`` bytes (the last one zero-padded for coding; data
fragments are always the raw bundle bytes, so a part whose fragments all arrived is usable
without decoding). A code adds ``repair`` repair fragments of ``S`` bytes. The FRAG header
names the code (``fec``), one code parameter (``param``) and ``repair``; :func:`check_layout`
accepts a triple only if it is exactly what that code's encoder produces for ``n`` data
fragments, so a fragment of one code can never be taken for another's (tested exhaustively
over every ``n`` a bundle can have, tests/link/test_link_fec.py).

Codes (ids on the wire; never reused):

* ``0`` NONE: ``param = 0``, ``repair = 0``.
* ``1`` XOR2D: the 2-D XOR product code of link v2: ``param = C = min(255, ceil(sqrt(n)))``
  columns, ``repair`` = C column parities (if there are >= 2 rows) + R row parities (if C >= 2).
  Needs only numpy; repairs one loss per row or column. Kept as the fallback of an aircraft
  without ``raptorq`` and for the comparison in bench/bench_link.py.
* ``2`` RS: Reed-Solomon (zfec, a Vandermonde MDS code over GF(2^8), at most 256 fragments per
  code block): ``param = B = ceil((n + repair) / 256)`` interleaved blocks; fragment ``j`` of the
  data (``j < n``) and repair ``t`` (index ``n + t``) belong to block ``j mod B`` / ``t mod B``
  (so a burst is spread over the blocks). Any ``k_b`` of a block's ``k_b + r_b`` fragments
  rebuild it. Measured too slow in Python bindings for 30 frames/s (§5 table): comparison only.
* ``3`` RAPTORQ: RFC 6330 (the ``raptorq`` Rust library) with one source block, symbol size
  ``T = S`` and alignment 8 (``ObjectTransmissionInformation`` of ``with_defaults(total, S + 4)``,
  reproduced by both ends from the header); ``param = 0``; repair fragment ``t`` is the
  encoding symbol with ESI ``n + t``. Any ``n`` received fragments decode with probability
  ~99 %, ``n + 2`` with ~99.9999 % (RFC 6330 §4.4). **The default.**
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np

from onboard.link.protocol import ProtocolError

try:  # the aircraft falls back to XOR2D without it (numpy only)
    import raptorq as _raptorq
except ImportError:  # pragma: no cover - exercised on an aircraft without the wheel
    _raptorq = None
try:  # only the comparison in bench/bench_link.py and the tests use Reed-Solomon
    import zfec as _zfec
except ImportError:  # pragma: no cover
    _zfec = None

__all__ = ["CODE_NAMES", "FEC_NONE", "FEC_RAPTORQ", "FEC_RS", "FEC_XOR2D", "available_codes", "check_layout",
           "choose_cols", "code_param", "default_code", "encode_repair", "rs_block_of", "xor_repair_count"]

FEC_NONE = 0
FEC_XOR2D = 1
FEC_RS = 2
FEC_RAPTORQ = 3
CODE_NAMES = {FEC_NONE: "none", FEC_XOR2D: "xor2d", FEC_RS: "rs", FEC_RAPTORQ: "raptorq"}
RS_MAX_BLOCK = 256  # zfec: at most 256 fragments (data + repair) per code block


def available_codes() -> list[int]:
    """Code ids this installation can encode and decode."""
    out = [FEC_NONE, FEC_XOR2D]
    if _zfec is not None:
        out.append(FEC_RS)
    if _raptorq is not None:
        out.append(FEC_RAPTORQ)
    return out


def default_code() -> int:
    """RaptorQ when installed (chosen by measurement, docs/protocol.md §5), else XOR2D."""
    return FEC_RAPTORQ if _raptorq is not None else FEC_XOR2D


def choose_cols(n_data: int) -> int:
    return int(min(255, max(1, math.ceil(math.sqrt(n_data)))))


def xor_grid(n: int, cols: int) -> tuple[int, int, int]:
    """``(rows, n_colpar, n_rowpar)`` of the XOR2D product code."""
    rows = -(-n // cols)
    return rows, (cols if rows >= 2 else 0), (rows if cols >= 2 else 0)


def xor_repair_count(n: int) -> int:
    _, n_col, n_row = xor_grid(n, choose_cols(n))
    return n_col + n_row


def code_param(fec: int, n: int, repair: int) -> int:
    """The header's ``param`` for a bundle of ``n`` data and ``repair`` repair fragments."""
    if fec == FEC_XOR2D:
        return choose_cols(n)
    if fec == FEC_RS:
        return -(-(n + repair) // RS_MAX_BLOCK)
    return 0


def check_layout(fec: int, n: int, param: int, repair: int) -> None:
    """Raise :class:`ProtocolError` unless ``(param, repair)`` is what code ``fec`` makes for ``n``."""
    if fec == FEC_NONE:
        ok = param == 0 and repair == 0
    elif fec == FEC_XOR2D:
        ok = param == choose_cols(n) and repair == xor_repair_count(n)
    elif fec in (FEC_RS, FEC_RAPTORQ):
        ok = 1 <= repair <= max(n, 4) and param == code_param(fec, n, repair)
    else:
        raise ProtocolError(f"FRAG with unknown FEC code {fec}")
    if not ok:
        raise ProtocolError(f"FRAG layout (param {param}, repair {repair}) is not {CODE_NAMES[fec]} of {n} fragments")


def rs_block_of(index: int, n: int, blocks: int) -> tuple[int, int]:
    """``(block, share number)`` of fragment ``index`` (data ``< n``, repair ``>= n``) in the RS code."""
    if index < n:
        return index % blocks, index // blocks
    t = index - n
    b = t % blocks
    return b, _rs_k(n, blocks, b) + t // blocks


def _rs_k(n: int, blocks: int, b: int) -> int:
    return (n - b + blocks - 1) // blocks


def encode_repair(fec: int, cells: np.ndarray, total: int, repair: int) -> list[bytes]:
    """The repair payloads (``S`` bytes each) of the ``(n, S)`` uint8 data cells (zero-padded)."""
    n, S = cells.shape
    if fec == FEC_RAPTORQ:
        return _raptorq_repair(cells, total, repair)
    if fec == FEC_RS:
        return _rs_repair(cells, n, repair)
    raise ValueError(f"encode_repair: code {fec} has no repair fragments of this kind")


def _raptorq_repair(cells: np.ndarray, total: int, repair: int) -> list[bytes]:
    if _raptorq is None:
        raise ValueError("RaptorQ needs the 'raptorq' package")
    n, S = cells.shape
    enc = _raptorq.Encoder.with_defaults(cells.reshape(-1)[:total].tobytes(), S + 4)
    packets = enc.get_encoded_packets(repair)
    if len(packets) != n + repair or len(packets[0]) != S + 4:
        raise ValueError(f"raptorq made {len(packets)} packets of {len(packets[0])} bytes, expected "
                         f"{n + repair} of {S + 4}")
    return [p[4:] for p in packets[n:]]


def _rs_repair(cells: np.ndarray, n: int, repair: int) -> list[bytes]:
    if _zfec is None:
        raise ValueError("Reed-Solomon needs the 'zfec' package")
    B = code_param(FEC_RS, n, repair)
    out: list[bytes] = [b""] * repair
    for b in range(B):
        k_b, r_b = _rs_k(n, B, b), _rs_k(repair, B, b)
        if r_b == 0:
            continue
        shares = [cells[i].tobytes() for i in range(b, n, B)]
        rep = _zfec.Encoder(k_b, k_b + r_b).encode(shares, list(range(k_b, k_b + r_b)))
        for q, payload in enumerate(rep):
            out[b + q * B] = bytes(payload)
    return out


def raptorq_decode(received: Sequence[tuple[int, bytes | memoryview]], total: int, S: int) -> bytes | None:
    """The bundle's ``total`` bytes from ``(ESI, S-byte payload)`` pairs, or None if not yet decodable."""
    if _raptorq is None:
        raise ProtocolError("RaptorQ FRAG received but the 'raptorq' package is not installed")
    dec = _raptorq.Decoder.with_defaults(total, S + 4)
    for esi, payload in received:
        out = dec.decode(b"\x00" + int(esi).to_bytes(3, "big") + bytes(payload))
        if out is not None:
            return bytes(out)
    return None


def rs_decode_block(shares: Sequence[bytes], nums: Sequence[int], k: int, m: int) -> list[bytes]:
    """The ``k`` data shares of one RS block from any ``k`` of its shares."""
    if _zfec is None:
        raise ProtocolError("Reed-Solomon FRAG received but the 'zfec' package is not installed")
    return [bytes(x) for x in _zfec.Decoder(k, m).decode(list(shares[:k]), list(nums[:k]))]


def rs_block_sizes(n: int, repair: int, blocks: int, b: int) -> tuple[int, int]:
    """``(k_b, m_b)``: data and total shares of RS block ``b``."""
    k = _rs_k(n, blocks, b)
    return k, k + _rs_k(repair, blocks, b)
