"""Child processes that do not outlive their parent (the demo's programs, the simulator's autopilot)."""

from __future__ import annotations

import signal
import sys
from collections.abc import Callable

__all__ = ["die_with_parent"]


def die_with_parent() -> Callable[[], None] | None:
    """A ``preexec_fn`` (Linux) that has the child SIGTERMed when this process dies, even by SIGKILL.

    libc is loaded here, in the parent, so that the child (forked while other threads run)
    only makes the one ``prctl(PR_SET_PDEATHSIG)`` system call before exec.
    """
    if not sys.platform.startswith("linux"):
        return None
    import ctypes

    try:
        prctl = ctypes.CDLL("libc.so.6", use_errno=True).prctl
    except (OSError, AttributeError):
        return None

    def preexec() -> None:
        prctl(1, int(signal.SIGTERM))

    return preexec
