"""Which URLs a webhook may target (server-side request forgery).

An admin enters the URL, but the station makes the request from inside its network, so:

- only ``http`` and ``https`` URLs with a host name (no ``file:``, ``gopher:``, ...), no
  user:password part (it would be sent to every redirect target's logs), at most 2048 chars;
- at every attempt the host is resolved and **every** address must be public unless
  ``webhooks.allow_private_targets``: loopback, private (RFC 1918, ULA), link-local (the
  169.254.169.254 cloud metadata service), multicast, reserved and unspecified addresses are
  refused -- a receiver on the LAN needs the setting (the tests enable it for 127.0.0.1);
- redirects are not followed (a 3xx is a failed attempt: the target could redirect inward).

Known limit: the host is resolved here and again by the HTTP client, so a DNS server the
attacker controls can answer differently the second time (rebinding); run the station with a
resolver you trust, or behind an egress proxy, when admins are not trusted.
"""

from __future__ import annotations

import ipaddress
import socket
from urllib.parse import urlsplit

__all__ = ["TargetError", "check_url", "check_resolved"]


class TargetError(ValueError):
    """The URL may not be used as a webhook target (the message says why, in one line)."""


def check_url(url: str) -> str:
    """``url`` when its form is acceptable (see the module doc); raises TargetError."""
    if len(url) > 2048:
        raise TargetError("URL longer than 2048 characters")
    parts = urlsplit(url)
    if parts.scheme not in ("http", "https"):
        raise TargetError(f"only http and https URLs are allowed, not {parts.scheme or 'none'!r}")
    if not parts.hostname:
        raise TargetError("the URL has no host")
    if parts.username or parts.password:
        raise TargetError("the URL must not contain a user name or password (use the secret)")
    try:
        parts.port  # noqa: B018 - raises on a bad port
    except ValueError as exc:
        raise TargetError(f"bad port ({exc})") from exc
    return url


def _is_public(addr: str) -> bool:
    ip = ipaddress.ip_address(addr.split("%", 1)[0])
    if isinstance(ip, ipaddress.IPv6Address) and ip.ipv4_mapped is not None:
        ip = ip.ipv4_mapped
    return ip.is_global and not (ip.is_multicast or ip.is_reserved or ip.is_unspecified)


def check_resolved(url: str, allow_private: bool) -> None:
    """Resolve ``url``'s host; raises TargetError when it does not resolve or, unless
    ``allow_private``, when any of its addresses is not public."""
    parts = urlsplit(check_url(url))
    host = parts.hostname or ""
    port = parts.port or (443 if parts.scheme == "https" else 80)
    try:
        infos = socket.getaddrinfo(host, port, type=socket.SOCK_STREAM)
    except OSError as exc:
        raise TargetError(f"{host}: does not resolve ({exc})") from exc
    if allow_private:
        return
    bad = sorted({str(i[4][0]) for i in infos if not _is_public(str(i[4][0]))})
    if bad:
        raise TargetError(f"{host} resolves to a non-public address ({', '.join(bad)}); "
                          "set webhooks.allow_private_targets to allow it")
