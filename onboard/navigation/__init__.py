"""Pipeline following (thesis chapter 6): course waypoints, turn anticipation, heading demand, loiter.

- :mod:`~onboard.navigation.course`: the equations (Eq. 6-1 offset waypoints, 6-2..6-4 course
  angle change with atan2, 6-5 TAD, 6-6 proximity) and the current/target/future selection.
- :mod:`~onboard.navigation.route`: detections -> navigation-frame segments, one frame's chain,
  the :class:`~onboard.navigation.route.RouteMap` accumulated in local NED.
- :mod:`~onboard.navigation.navigator`: :class:`~onboard.navigation.navigator.Navigator`, the pure
  state machine (SEARCHING / FOLLOWING / TURNING / LOITERING) that outputs a
  :class:`~onboard.navigation.navigator.NavCommand`.
- :mod:`~onboard.navigation.closed_loop`: perception -> navigator -> MAVLink in real time
  (``python -m onboard fly``); :mod:`~onboard.navigation.lockstep`: the same in simulated time.
- :mod:`~onboard.navigation.truth`: perfect detections from a known route (test double).
- :mod:`~onboard.navigation.report`: cross-track metrics and the course plot.
- :mod:`~onboard.navigation.fixed_wing`: the thesis 6.5 fixed-wing check.
"""

from onboard.navigation.navigator import (
    LoiterReason,
    NavCommand,
    Navigator,
    NavigatorConfig,
    NavState,
    VehicleState,
)

__all__ = ["LoiterReason", "NavCommand", "NavState", "Navigator", "NavigatorConfig", "VehicleState"]
