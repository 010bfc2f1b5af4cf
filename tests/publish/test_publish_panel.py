"""The webhooks admin panel (gcs/web/static/js/webhooks.js) in headless Chromium against a real
``gcs serve``: add a receiver, press "Send test", the signed delivery arrives and the log shows it."""

from __future__ import annotations

import json
import socket
import sys
from collections.abc import Callable
from pathlib import Path

from pubkit import Receiver, wait_for

from gcs.demo import ProcessGroup, wait_for_http
from gcs.publish.signing import verify

CHROMIUM = "/usr/bin/chromium"
CHROMIUM_ARGS = ["--headless", "--no-sandbox", "--disable-gpu", "--no-first-run", "--disable-background-networking"]


def _port(kind: int = socket.SOCK_STREAM) -> int:
    with socket.socket(socket.AF_INET, kind) as s:
        s.bind(("127.0.0.1", 0))
        return int(s.getsockname()[1])


def test_send_test_button_delivers_and_logs(tmp_path: Path, receiver: Receiver,
                                            system_dep: Callable[[Path, str], None]) -> None:
    from playwright import sync_api

    system_dep(Path(CHROMIUM), "Debian's chromium: make system-deps")
    http = f"127.0.0.1:{_port()}"
    group = ProcessGroup(grace_s=8.0)
    child = group.start("gcs", [sys.executable, "-m", "gcs", "serve", "--open", "--http", http, "--udp",
                                f"127.0.0.1:{_port(socket.SOCK_DGRAM)}", "--data-dir", str(tmp_path / "var"),
                                "--insecure"], tmp_path / "logs",
                        env={"GCS_VIZ3D": "off", "GCS_WEBHOOKS__ALLOW_PRIVATE_TARGETS": "true"})
    try:
        assert wait_for_http(f"http://{http}/healthz", 60.0, ok=(200, 503), alive=child), "gcs serve did not start"
        with sync_api.sync_playwright() as p:
            browser = p.chromium.launch(executable_path=CHROMIUM, args=CHROMIUM_ARGS)
            page = browser.new_page()
            errors: list[str] = []
            page.on("pageerror", lambda e: errors.append(str(e)))
            page.goto(f"http://{http}/")
            page.evaluate("""async () => {
                const box = document.createElement('section'); box.id = 'admin-webhooks';
                document.body.prepend(box);
                const m = await import('/ui/js/webhooks.js'); m.mountWebhooksPanel(box);
            }""")
            page.fill("#admin-webhooks input[name=name]", "control room")
            page.fill("#admin-webhooks input[name=url]", receiver.url)
            page.click("#admin-webhooks form button[type=submit]")
            note = page.locator("#admin-webhooks .webhook-note")
            sync_api.expect(note).to_contain_text("secret (shown once", timeout=20_000)
            secret = note.inner_text().rsplit(": ", 1)[1].strip()
            page.click("#admin-webhooks button.webhook-test")
            sync_api.expect(note).to_contain_text("test delivered (HTTP 200", timeout=20_000)
            sync_api.expect(page.locator("#admin-webhooks tr.delivery.delivered")).to_have_count(1, timeout=10_000)
            browser.close()
        wait_for(lambda: len(receiver.requests) == 1, 5, "the test delivery")
        headers, body = receiver.requests[0]
        assert verify(secret, body, headers["x-pipewatch-signature-256"]) and json.loads(body)["type"] == "test"
        assert errors == []
    finally:
        group.stop()
