"""Stage 3 of MQTT publishing: the broker connection (paho-mqtt 2.x), fed from the outbox.

Topics (``PREFIX`` = ``mqtt.topic_prefix``, default ``pipewatch``):

- ``PREFIX/alerts``: every alert's ``new`` / ``update`` / ``end`` with ``before``/``after``
  (:mod:`gcs.publish.messages`, like Frigate's ``frigate/events``), QoS ``mqtt.qos``, not retained;
- ``PREFIX/<vehicle>/state``: retained JSON ``{"vehicle_id", "online", "flight_id", "time",
  "telemetry", "navigator"}`` on online/offline and at most every ``state_every_s`` with telemetry;
- ``PREFIX/availability``: retained ``online`` on every connection, ``offline`` on a clean stop
  and as the last will (the broker sends it when the station vanishes).

Threads: a *reader* takes the station's bus events (after the alert was committed to the
database: the station publishes them from the writer's commit callback) and puts messages in
the :class:`~gcs.publish.outbox.Outbox`; a *sender* sends the outbox's head and removes it
once the broker acknowledged it (PUBACK at QoS 1), one at a time, so that order holds across a
reconnection; paho's own network thread connects and reconnects (``reconnect_max_s`` backoff).
Nothing here runs on, or waits for, the frame path: the bus never blocks a publisher.

A message in flight when the connection drops is re-sent by paho on reconnection (with the
DUP flag) before the sender moves on, so a consumer may see it twice (QoS 1 is at-least-once):
``id`` + ``seq`` of an alert message identify it.
"""

from __future__ import annotations

import contextlib
import json
import logging
import re
import socket
import ssl
import threading
import time
from typing import Any

import paho.mqtt.client as paho

from gcs.config import MQTTSettings
from gcs.events import Event, EventBus, _json_default
from gcs.metrics import Registry
from gcs.publish.messages import AlertMessages
from gcs.publish.outbox import Message, Outbox

__all__ = ["MQTTPublisher", "topic_level"]

log = logging.getLogger(__name__)

LATENCY_BUCKETS = (0.001, 0.002, 0.005, 0.01, 0.02, 0.05, 0.1, 0.2, 0.5, 1, 2, 5, 30, 300)


def topic_level(name: str) -> str:
    """``name`` as one MQTT topic level: ``/``, ``+``, ``#``, NUL and spaces become ``_``."""
    return re.sub(r"[/+#\x00\s]", "_", str(name))[:128] or "_"


class MQTTPublisher:
    """Alerts and vehicle state to an MQTT broker. ``start()`` / ``stop()``; never raises on
    broker trouble (logged, retried, counted)."""

    def __init__(self, settings: MQTTSettings, bus: EventBus, metrics: Registry | None = None):
        self.settings = settings
        self.bus = bus
        self.prefix = settings.topic_prefix.strip("/")
        self.outbox = Outbox(settings.queue_max, on_drop=lambda m: self.m_dropped.inc())
        self.messages = AlertMessages()
        self.connected = threading.Event()
        self._stop = threading.Event()
        self._threads: list[threading.Thread] = []
        self._ack_cond = threading.Condition()
        self._acked: set[int] = set()  # mids of the sender's messages the broker acknowledged
        self._not_waited: set[int] = set()  # mids nobody waits for (availability)
        self._states: dict[str, dict[str, Any]] = {}
        self._state_sent: dict[str, float] = {}
        # the reader only moves events to the outbox: its bus queue is a burst buffer, the outbox the bound
        self._sub = bus.subscribe(("alert", "vehicle", "telemetry"), maxsize=max(settings.queue_max, 10000))
        self._unreachable_logged = False
        self.last_error: str | None = None  # why the last connection attempt failed (None: connected)
        m = metrics or Registry()
        self.m_dropped = m.counter("gcs_mqtt_dropped_total", "MQTT messages dropped: outbox full while the "
                                   "broker was unreachable (oldest first)")
        self.m_sent = m.counter("gcs_mqtt_published_total", "MQTT messages acknowledged by the broker, by topic kind")
        self.m_latency = m.histogram("gcs_mqtt_publish_seconds", "alert committed (bus event) -> broker's "
                                     "acknowledgement, s", LATENCY_BUCKETS)
        m.gauge("gcs_mqtt_queue_depth", "MQTT messages waiting for the broker", lambda: float(len(self.outbox)))
        m.gauge("gcs_mqtt_connected", "1 while connected to the MQTT broker", lambda: float(self.connected.is_set()))
        self.client = self._make_client()

    # ------------------------------------------------------------ client
    def _make_client(self) -> paho.Client:
        s = self.settings
        cid = s.client_id or f"pipewatch-gcs-{socket.gethostname()}"[:64]
        c = paho.Client(paho.CallbackAPIVersion.VERSION2, client_id=cid, protocol=paho.MQTTv311,
                        clean_session=True)
        c.will_set(self.topic("availability"), b"offline", qos=max(s.qos, 1), retain=True)
        if s.username:
            c.username_pw_set(s.username, s.read_password())
        if s.tls or s.ca_file or s.cert_file:
            c.tls_set(ca_certs=str(s.ca_file) if s.ca_file else None,
                      certfile=str(s.cert_file) if s.cert_file else None,
                      keyfile=str(s.key_file) if s.key_file else None,
                      cert_reqs=ssl.CERT_REQUIRED, tls_version=ssl.PROTOCOL_TLS_CLIENT)
            if s.tls_insecure:
                log.warning("MQTT: tls_insecure -- the broker's certificate host name is not checked (lab use)")
                c.tls_insecure_set(True)
        c.reconnect_delay_set(min_delay=1, max_delay=max(1, round(s.reconnect_max_s)))
        c.max_inflight_messages_set(1)
        c.on_connect = self._on_connect
        c.on_disconnect = self._on_disconnect
        c.on_publish = self._on_publish
        c.on_connect_fail = self._on_connect_fail
        return c

    def topic(self, *levels: str) -> str:
        return "/".join((self.prefix, *levels))

    def _on_connect(self, client: paho.Client, _userdata: Any, _flags: Any, reason: Any, _props: Any) -> None:
        if getattr(reason, "is_failure", False):
            self.last_error = f"refused: {reason}"
            log.error("MQTT broker %s:%d refused the connection: %s", self.settings.host, self.settings.port, reason)
            return
        log.info("MQTT connected to %s:%d (%d messages waiting)", self.settings.host, self.settings.port,
                 len(self.outbox))
        info = client.publish(self.topic("availability"), b"online", qos=max(self.settings.qos, 1), retain=True)
        with self._ack_cond:
            self._not_waited.add(info.mid)
        self._unreachable_logged = False
        self.last_error = None
        self.connected.set()
        self.outbox.wake()

    def _on_connect_fail(self, _client: paho.Client, _userdata: Any) -> None:
        self.last_error = "unreachable (connection or TLS handshake failed)"
        if not self._unreachable_logged:
            self._unreachable_logged = True
            log.warning("MQTT broker %s:%d unreachable; queueing (at most %d messages), retrying",
                        self.settings.host, self.settings.port, self.settings.queue_max)

    def _on_disconnect(self, _client: paho.Client, _userdata: Any, _flags: Any, reason: Any, _props: Any) -> None:
        if self.connected.is_set() and not self._stop.is_set():
            log.warning("MQTT connection to %s:%d lost (%s); queueing, reconnecting", self.settings.host,
                        self.settings.port, reason)
        self.connected.clear()

    # ---------------------------------------------------------- lifecycle
    def start(self) -> None:
        s = self.settings
        self.client.connect_async(s.host, s.port, keepalive=s.keepalive_s)
        self.client.loop_start()
        for name, fn in (("gcs-mqtt-reader", self._read_loop), ("gcs-mqtt-sender", self._send_loop)):
            t = threading.Thread(target=fn, name=name, daemon=True)
            t.start()
            self._threads.append(t)

    def stop(self, timeout: float = 5.0) -> None:
        """Send what is queued (up to ``timeout`` s while connected), ``offline``, disconnect."""
        deadline = time.monotonic() + timeout
        while self.connected.is_set() and time.monotonic() < deadline and (len(self.outbox) or self._sub_pending()):
            self.outbox.wait_empty(min(0.1, max(0.0, deadline - time.monotonic())))
        if len(self.outbox):
            log.warning("MQTT: %d messages not sent at stop", len(self.outbox))
        self._stop.set()
        self._sub.close()
        self.outbox.wake()
        for t in self._threads:
            t.join(timeout)
        if self.connected.is_set():
            info = self.client.publish(self.topic("availability"), b"offline", qos=max(self.settings.qos, 1),
                                       retain=True)
            with contextlib.suppress(RuntimeError, ValueError):
                info.wait_for_publish(max(0.1, deadline - time.monotonic()))
        self.client.disconnect()
        self.client.loop_stop()

    def _sub_pending(self) -> bool:
        return bool(len(self._sub._items))

    # ------------------------------------------------------------- reader
    def _read_loop(self) -> None:
        while not self._stop.is_set():
            ev = self._sub.get(timeout=0.5)
            if ev is None:
                continue
            try:
                self._on_event(ev)
            except Exception:  # noqa: BLE001 - the reader must not die on one odd event
                log.exception("MQTT: event %s not published", ev.type)

    def _on_event(self, ev: Event) -> None:
        if ev.type.startswith("alert."):
            msg = self.messages.convert(ev)
            if msg is not None:
                self.outbox.put(Message(self.topic("alerts"), msg.to_json(), self.settings.qos, t_event=ev.time))
            return
        vid = ev.data.get("vehicle_id")
        if not isinstance(vid, str):
            return
        st = self._states.setdefault(vid, {"vehicle_id": vid, "online": False, "flight_id": None})
        if ev.type == "vehicle.online":
            st.update(online=True, flight_id=ev.data.get("flight_id"))
        elif ev.type == "vehicle.offline":
            st["online"] = False
        elif ev.type == "telemetry":
            st.update(online=True, telemetry=ev.data.get("telemetry"), navigator=ev.data.get("navigator"))
            if ev.time - self._state_sent.get(vid, -1e18) < self.settings.state_every_s:
                return
        else:
            return
        self._state_sent[vid] = ev.time
        st["time"] = ev.time
        payload = json.dumps(st, separators=(",", ":"), default=_json_default).encode()
        self.outbox.put(Message(self.topic(topic_level(vid), "state"), payload, self.settings.qos, retain=True,
                                coalesce=True, t_event=ev.time))

    # ------------------------------------------------------------- sender
    def _send_loop(self) -> None:
        while not self._stop.is_set():
            msg = self.outbox.peek(timeout=0.5)
            if msg is None or not self.connected.wait(0.5) or not self.outbox.is_head(msg):
                continue  # (re-peek: the outbox may have dropped it while the broker was away)
            if self._send(msg):
                self.outbox.pop(msg)
                kind = "alerts" if msg.topic.endswith("/alerts") else "state"
                self.m_sent.inc(kind=kind)
                self.m_latency.observe(max(0.0, time.time() - msg.t_event), kind=kind)

    def _send(self, msg: Message) -> bool:
        """Publish ``msg`` and wait for the broker's acknowledgement; False to try again later.

        A QoS >= 1 message that paho accepted stays in its session store and is re-sent on
        reconnection (even when accepted just as the connection dropped), so the wait goes on
        across an outage (until stop) instead of publishing it a second time. (No lock of ours
        is held while calling paho: its network thread calls :meth:`_on_publish` holding its own.)
        """
        info = self.client.publish(msg.topic, msg.payload, qos=msg.qos, retain=msg.retain)
        if info.rc != paho.MQTT_ERR_SUCCESS and not (info.rc == paho.MQTT_ERR_NO_CONN and msg.qos > 0):
            log.debug("MQTT publish to %s not accepted (rc %s); retrying", msg.topic, info.rc)
            self._stop.wait(0.05)
            return False
        if msg.qos == 0:
            return True  # written to the socket (or lost with it: what QoS 0 means)
        with self._ack_cond:
            while info.mid not in self._acked and not self._stop.is_set():
                self._ack_cond.wait(0.5)
            if info.mid in self._acked:
                self._acked.discard(info.mid)
                return True
            return False

    def _on_publish(self, _client: paho.Client, _userdata: Any, mid: int, _reason: Any, _props: Any) -> None:
        with self._ack_cond:
            if mid in self._not_waited:
                self._not_waited.discard(mid)
                return
            self._acked.add(mid)
            self._ack_cond.notify_all()
