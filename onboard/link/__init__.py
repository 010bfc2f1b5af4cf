"""The aircraft <-> ground station link over UDP (wire format: docs/protocol.md).

Aircraft side::

    from onboard.link import LinkConfig, LinkSender, load_key_file
    link = LinkSender(LinkConfig(gcs=("10.0.0.2", 14600)), key=load_key_file("uav1.key"),
                      camera=source.camera, mission=mission, on_command=handler).start()
    link.submit(frame, detection=det, telemetry={...}, navigator={...})   # never blocks
    link.close(flush_timeout=2.0)

``on_command(cmd: Command) -> (CommandResult, message)`` receives loiter / resume / rtl /
set_offset; ``set_stream`` is handled by the link. Keys: ``generate_key``,
``write_key_file``, ``load_key_file``, ``load_keyring``; or
``python -m onboard.link keygen --vehicle uav1 --out uav1.key``.

Shared with the ground station (gcs.ingest imports these): protocol (header, HMAC, replay
window), messages, bundle (fragmentation + 2-D XOR FEC) and codecs.
"""

from onboard.link.auth import (
    KeyEntry,
    KeyFileError,
    Keyring,
    ReplayWindow,
    generate_key,
    load_key_file,
    load_keyring,
    write_key_file,
)
from onboard.link.codecs import CodecError, DepthCodec, available_depth_codecs, best_depth_codec
from onboard.link.impair import Impairment, parse_impair
from onboard.link.messages import Command, CommandAck, CommandResult, CommandType
from onboard.link.protocol import MAX_DATAGRAM, VERSION, MsgType, ProtocolError
from onboard.link.sender import LinkConfig, LinkSender, StreamSettings

__all__ = [
    "MAX_DATAGRAM",
    "VERSION",
    "CodecError",
    "Command",
    "CommandAck",
    "CommandResult",
    "CommandType",
    "DepthCodec",
    "Impairment",
    "KeyEntry",
    "KeyFileError",
    "Keyring",
    "LinkConfig",
    "LinkSender",
    "MsgType",
    "ProtocolError",
    "ReplayWindow",
    "StreamSettings",
    "available_depth_codecs",
    "best_depth_codec",
    "generate_key",
    "load_key_file",
    "load_keyring",
    "parse_impair",
    "write_key_file",
]
