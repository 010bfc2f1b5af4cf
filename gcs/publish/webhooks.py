from typing import Any
class WebhookDispatcher:
    def __init__(self, *a: Any) -> None: pass
    def start(self) -> None: pass
    def stop(self) -> None: pass
