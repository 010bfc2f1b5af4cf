"""Is a listen address free? One line naming the port when it is not (issue 20 item 6).

``gcs serve`` and ``gcs demo`` check their HTTP (TCP) and UDP ports before starting anything:
with port 8000 taken by another program the demo used to check *that* server's health, print
its URLs as its own and start the aircraft; a UDP port in use gave a 60-line traceback that never
named the port. The check binds and closes a socket the way the server will bind it (TCP with
``SO_REUSEADDR`` as uvicorn does, so a port in TIME_WAIT is free; UDP without, as the receiver
does). A program may still take the port between the check and the bind: the server then fails
on its bind, as before.
"""

from __future__ import annotations

import errno
import socket

__all__ = ["port_in_use", "ports_problem"]


def port_in_use(host: str, port: int, kind: str) -> str | None:
    """None when ``host:port`` can be bound for ``kind`` (``"http"``/``"tcp"`` or ``"udp"``), else why not."""
    sock_type = socket.SOCK_DGRAM if kind == "udp" else socket.SOCK_STREAM
    try:
        infos = socket.getaddrinfo(host, port, type=sock_type)
    except socket.gaierror as exc:
        return f"cannot resolve {host!r}: {exc.strerror}"
    fam, _, _, _, addr = infos[0]
    with socket.socket(fam, sock_type) as s:
        if sock_type == socket.SOCK_STREAM:
            s.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)
        try:
            s.bind(addr)
        except OSError as exc:
            if exc.errno == errno.EADDRINUSE:
                return "already in use by another program"
            return exc.strerror or str(exc)
    return None


def ports_problem(prog: str, ports: list[tuple[str, str, int, str]]) -> str | None:
    """The one-line error for the first ``(label, host, port, option)`` that cannot be bound, or None.

    e.g. ``gcs demo: port 8000 (HTTP, 127.0.0.1:8000) is already in use by another program; stop it or
    choose another with --http HOST:PORT``.
    """
    for label, host, port, option in ports:
        why = port_in_use(host, port, "udp" if label == "UDP" else "tcp")
        if why is not None:
            return (f"{prog}: port {port} ({label}, {host}:{port}) is {why}; stop it or choose another with "
                    f"{option} HOST:PORT")
    return None
