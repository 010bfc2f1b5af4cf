"""The one ``HOST:PORT`` parser of both programs (aircraft ``--gcs``, station ``--udp``/``--listen``/``--http``).

Accepted forms: ``"HOST:PORT"``, ``"[v6addr]:PORT"``, ``":PORT"`` and a bare ``"PORT"``; the last two
mean ``default_host`` (127.0.0.1 unless the caller says otherwise), so ``gcs serve --udp 14600`` and
``gcs ingest --listen 14600`` read the same.
"""

from __future__ import annotations

__all__ = ["parse_hostport"]


def parse_hostport(value: str, default_host: str = "127.0.0.1") -> tuple[str, int]:
    """``"HOST:PORT"``, ``"[v6]:PORT"``, ``":PORT"`` or ``"PORT"`` -> ``(host, port)``; raises ValueError.

    The error message is one line naming the offending text, for the command lines' usage errors.
    """
    text = str(value).strip()
    host, sep, port = text.rpartition(":")
    if not sep:
        host, port = default_host, text
    host = host.strip("[]") or default_host
    if not port.isdigit():
        raise ValueError(f"{value!r}: expected HOST:PORT or PORT")
    number = int(port)
    if not 0 <= number <= 65535:
        raise ValueError(f"{value!r}: port {number} out of range 0-65535")
    return host, number
