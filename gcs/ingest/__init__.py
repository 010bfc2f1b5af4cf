"""UDP ingest of the ground station: receives, authenticates and reassembles what aircraft send.

Public interface (stable; the ground station server builds on it)::

    from gcs.ingest import ReceivedFrame, Receiver, ReceiverConfig, start_receiver
    from onboard.link import CommandType, load_keyring

    async def on_frame(f: ReceivedFrame) -> None: ...      # or a plain function

    rx: Receiver = await start_receiver(host, port, load_keyring(path), on_frame=on_frame,
                                        insecure=False, config=ReceiverConfig())
    rx.stats()        -> {"vehicles": {vehicle_id: {counters, loss_pct, kbps, fps,
                          latency_ms_p50/p95, ...}}, "global": {...}}
    rx.latest(vid)    -> ReceivedFrame | None         (last delivered frame of a vehicle)
    rx.camera(vid)    -> CameraModel | None
    rx.vehicles()     -> list[str]
    await rx.send_command(vid, CommandType.LOITER, params={}, timeout=5.0, retry_interval=0.25)
                      -> CommandAck(command_id, result: CommandResult, message, attempts, rtt_ms)
    await rx.drain(timeout=10.0)  -> bool           (finish pending frames, empty the queues)
    await rx.close()

``ReceivedFrame`` (gcs/ingest/types.py) fields: ``vehicle_id, frame, t_sensor, t_sent,
t_received, metadata, detection, depth, rgb, camera, mission, complete, images_sent,
has_metadata, t_decoded, fec_recovered, depth_codec, errors`` plus ``latency_ms``,
``telemetry`` and ``navigator`` properties. Every frame the aircraft announced is delivered
at most once, whether or not its images made it (``complete``); frames of one vehicle arrive
in the order they finished, which is frame order except that a metadata-only frame can
overtake an older frame whose images are still in flight.

Synchronous callers: ``start_receiver_thread(host, port, keyring, on_frame=...)`` runs the same
receiver on its own event-loop thread (``stats()``, ``latest()``, ``send_command(...,
on_ack=..., wait=False)``, ``stop()``); see gcs/ingest/threaded.py.

The wire format is onboard.link's (docs/protocol.md); ``python -m gcs ingest`` is the CLI.
"""

from gcs.ingest.receiver import FrameCallback, Receiver, ReceiverConfig, start_receiver
from gcs.ingest.threaded import ThreadedReceiver, start_receiver_thread
from gcs.ingest.types import ReceivedFrame

__all__ = ["FrameCallback", "ReceivedFrame", "Receiver", "ReceiverConfig", "ThreadedReceiver", "start_receiver",
           "start_receiver_thread"]
