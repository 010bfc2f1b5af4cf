"""MAVLink link to the autopilot (pymavlink): the companion-computer client and signing keys.

See :mod:`onboard.autopilot.client` and ``docs/autopilot.md``.
"""

from onboard.autopilot.client import (
    COPTER_MODES,
    MODE_NUMBERS,
    TYPE_MASK_VELOCITY_YAW,
    AutopilotClient,
    AutopilotError,
    Telemetry,
)
from onboard.autopilot.signing import SigningKeyError, load_signing_key

__all__ = ["COPTER_MODES", "MODE_NUMBERS", "TYPE_MASK_VELOCITY_YAW", "AutopilotClient", "AutopilotError",
           "SigningKeyError", "Telemetry", "load_signing_key"]
