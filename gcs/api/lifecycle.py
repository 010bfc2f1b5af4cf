"""The app's start-up and shutdown as one ordered list of steps (one lifespan).

``create_app`` adds the steps in the order they start (station, UDP receiver, 3D view,
retention, key chores); they stop in the reverse order. Modules that need a step (the
dashboard's 3D view, retention) add theirs through :meth:`Lifecycle.of`, which installs the
app's lifespan once.
"""

from __future__ import annotations

import inspect
import logging
from collections.abc import AsyncIterator, Awaitable, Callable
from contextlib import asynccontextmanager
from dataclasses import dataclass, field

from fastapi import FastAPI

__all__ = ["Lifecycle", "Step"]

log = logging.getLogger(__name__)

Action = Callable[[], Awaitable[None] | None]


@dataclass
class Step:
    """One named start-up action and its shutdown counterpart (either may be None)."""

    name: str
    start: Action | None = None
    stop: Action | None = None


async def _run(action: Action | None) -> None:
    if action is None:
        return
    result = action()
    if inspect.isawaitable(result):
        await result


@dataclass
class Lifecycle:
    """The ordered steps of an app; :meth:`lifespan` is the app's lifespan."""

    steps: list[Step] = field(default_factory=list)

    @classmethod
    def of(cls, app: FastAPI) -> Lifecycle:
        """The app's lifecycle, created (and set as the app's lifespan) on first use."""
        life = getattr(app.state, "lifecycle", None)
        if life is None:
            life = cls()
            app.state.lifecycle = life
            app.router.lifespan_context = life.lifespan
        return life

    def add(self, name: str, start: Action | None = None, stop: Action | None = None) -> None:
        self.steps.append(Step(name, start, stop))

    @asynccontextmanager
    async def lifespan(self, app: FastAPI) -> AsyncIterator[None]:
        """Start every step in order; on shutdown (or a failed start) stop the started ones in
        reverse order. A failing stop is logged and the others still run."""
        started: list[Step] = []
        try:
            for step in self.steps:
                await _run(step.start)
                started.append(step)
            yield
        finally:
            for step in reversed(started):
                try:
                    await _run(step.stop)
                except Exception:  # noqa: BLE001 - shutting down anyway
                    log.exception("shutdown step %s failed", step.name)
