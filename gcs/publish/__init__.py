"""Alerts to people and systems beyond the dashboard: MQTT (:mod:`gcs.publish.mqtt`) and
webhooks (:mod:`gcs.publish.webhooks`); docs/integrations.md.

Data flows one way: station -> database commit -> event bus (``alert.*``, ``vehicle.*``,
``telemetry``) -> each publisher's own bus subscription -> message stage
(:mod:`gcs.publish.messages`) -> its queue -> the network. A publisher never calls back into
the station, and a broker or receiver that is down only fills that publisher's bounded queue.

:func:`install_publish` starts both with the app (before the station, so that no event of the
station's start is missed) and stops them after it (so that the station's last events go out).
"""

from __future__ import annotations

import asyncio
import logging
from typing import Any

from fastapi import FastAPI

__all__ = ["install_publish"]

log = logging.getLogger(__name__)


def install_publish(app: FastAPI, settings: Any) -> None:
    """``app.state.mqtt`` (None when ``mqtt.host`` is empty) and ``app.state.webhooks``, started
    and stopped with the app's lifespan."""
    mqtt = None
    if settings.mqtt.host:
        from gcs.publish.mqtt import MQTTPublisher

        try:
            mqtt = MQTTPublisher(settings.mqtt, app.state.bus, app.state.metrics)
        except (ValueError, OSError) as exc:  # unreadable password file, bad CA/cert file ...
            log.error("MQTT is off: %s", str(exc).splitlines()[0] if str(exc) else type(exc).__name__)
    from gcs.publish.webhooks import WebhookDispatcher

    hooks = WebhookDispatcher(app.state.engine, app.state.bus, settings.webhooks, app.state.metrics)
    app.state.mqtt, app.state.webhooks = mqtt, hooks
    from gcs.api.lifecycle import Lifecycle

    def start() -> None:
        if mqtt is not None:
            mqtt.start()
        if settings.webhooks.enabled:
            hooks.start()

    async def stop() -> None:
        await asyncio.to_thread(hooks.stop)
        if mqtt is not None:
            await asyncio.to_thread(mqtt.stop)

    # added before the station's steps: started before it, stopped after it (nothing it publishes is missed)
    Lifecycle.of(app).add("MQTT and webhook publishers", start, stop)
