"""JSBSim flight dynamics as plants for the navigator: the Piper J-3 Cub and the F450 quadrotor.

Optional: ``jsbsim`` (pip, 1.3.3; its wheel ships the ``J3Cub`` and ``F450`` aircraft models)
is in the ``dev`` extra and imported only here, lazily, so the onboard agent never needs it.

- :class:`J3CubPlant`: the thesis's fixed wing (6.2, 6.5) with a simple autopilot of our own:
  heading hold by bank (coordinated-turn feed-forward of the demanded turn rate + P on the
  heading error, bank-angle and roll-rate loops on the ailerons, yaw damper and sideslip on
  the rudder), altitude hold by pitch (elevator on a pitch loop) and speed by throttle.
- :class:`F450Plant`: the multirotor as a drop-in for :class:`onboard.sim.autopilot.VehicleModel`
  (``step(dt, velocity_target, yaw_target, yaw_rate_target)``): a cascaded velocity ->
  acceleration -> attitude -> body-rate controller of our own driving F450's flight-control
  inputs (its rate SCAS engaged, stick inputs = rate demands, throttle = collective).

Frames: local NED (x north, y east, z down), metres, m/s, radians; the origin is the initial
position on the ground (JSBSim geodetic position converted on a local tangent plane).
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np

__all__ = ["F450Plant", "J3CubPlant", "jsbsim_available", "load_fdm"]

FT = 0.3048
G = 9.80665
EARTH_RADIUS = 6378137.0


def jsbsim_available() -> bool:
    try:
        import jsbsim  # noqa: F401
    except ImportError:
        return False
    return True


def load_fdm(model: str, dt: float = 1.0 / 120.0) -> Any:
    """A JSBSim ``FGFDMExec`` with ``model`` loaded from the wheel's aircraft directory."""
    try:
        import jsbsim
    except ImportError as exc:
        raise RuntimeError("JSBSim dynamics need the jsbsim package: pip install 'jsbsim>=1.3.3,<1.4' (in the dev extra)") from exc
    fdm = jsbsim.FGFDMExec(None)
    fdm.set_debug_level(0)
    if not fdm.load_model(model):
        raise RuntimeError(f"JSBSim: cannot load aircraft model {model!r}")
    fdm.set_dt(dt)
    return fdm


class _Geo:
    """Local tangent plane around the initial geodetic position (north, east, down), metres."""

    def __init__(self, fdm: Any) -> None:
        self.fdm = fdm
        self.lat0 = fdm["position/lat-geod-rad"]
        self.lon0 = fdm["position/long-gc-rad"]
        self.h0 = fdm["position/h-sl-ft"] * FT - fdm["position/h-agl-ft"] * FT  # the ground's height

    def position(self) -> np.ndarray:
        f = self.fdm
        n = (f["position/lat-geod-rad"] - self.lat0) * EARTH_RADIUS
        e = (f["position/long-gc-rad"] - self.lon0) * EARTH_RADIUS * math.cos(self.lat0)
        return np.array([n, e, -(f["position/h-sl-ft"] * FT - self.h0)])

    def velocity(self) -> np.ndarray:
        f = self.fdm
        return np.array([f["velocities/v-north-fps"], f["velocities/v-east-fps"], f["velocities/v-down-fps"]]) * FT


def _wrap(a: float) -> float:
    return (a + math.pi) % (2 * math.pi) - math.pi


class J3CubPlant:
    """The J3Cub with a heading/altitude/speed autopilot (see the module docstring).

    ``start`` (north, east) m, ``heading`` rad, ``altitude`` m above the ground, ``speed`` m/s
    (true airspeed held by the throttle), ``max_bank`` rad.
    """

    def __init__(self, start: np.ndarray, heading: float, altitude: float = 100.0, speed: float = 25.0,
                 max_bank: float = math.radians(30.0), dt: float = 1.0 / 120.0) -> None:
        f = self.fdm = load_fdm("J3Cub", dt)
        f["ic/h-agl-ft"] = altitude / FT
        f["ic/vt-fps"] = speed / FT
        f["ic/psi-true-deg"] = math.degrees(heading)
        f["ic/lat-geod-deg"], f["ic/long-gc-deg"] = 52.0737, -0.6266
        if not f.run_ic():
            raise RuntimeError("JSBSim J3Cub: initial conditions rejected")
        f["propulsion/set-running"] = -1
        f["fcs/mixture-cmd-norm"] = 1.0
        self.geo = _Geo(f)
        self.offset = np.array([start[0], start[1], 0.0])
        self.altitude, self.speed, self.max_bank = altitude, speed, max_bank
        self.dt = dt
        self._throttle_i = 0.6
        self._pitch_i = 0.0

    @property
    def state(self) -> dict[str, float]:
        f = self.fdm
        p = self.geo.position() + self.offset
        return {"north": p[0], "east": p[1], "height": -p[2], "psi": _wrap(math.radians(f["attitude/psi-deg"])),
                "phi": f["attitude/phi-rad"], "theta": f["attitude/theta-rad"], "speed": f["velocities/vt-fps"] * FT,
                "course": math.atan2(f["velocities/v-east-fps"], f["velocities/v-north-fps"])}

    def step(self, duration: float, psi_d: float, rate_ff: float = 0.0) -> dict[str, float]:
        """Fly ``duration`` s towards heading ``psi_d`` (rad) with turn-rate feed-forward ``rate_ff`` (rad/s)."""
        f = self.fdm
        for _ in range(max(1, round(duration / self.dt))):
            V = max(f["velocities/vt-fps"] * FT, 10.0)
            psi = math.radians(f["attitude/psi-deg"])
            phi_d = math.atan(V * rate_ff / G) + 1.2 * _wrap(psi_d - psi)
            phi_d = float(np.clip(phi_d, -self.max_bank, self.max_bank))
            phi, p, r = f["attitude/phi-rad"], f["velocities/p-rad_sec"], f["velocities/r-rad_sec"]
            f["fcs/aileron-cmd-norm"] = float(np.clip(1.5 * (phi_d - phi) - 0.25 * p, -1, 1))
            # J3Cub signs: +rudder yaws left and raises beta, +aileron rolls right, +elevator pitches down
            f["fcs/rudder-cmd-norm"] = float(np.clip(0.3 * (r - G * math.tan(phi) / V) - 1.0 * f["aero/beta-rad"],
                                                     -1, 1))
            h = f["position/h-agl-ft"] * FT
            hdot = -f["velocities/v-down-fps"] * FT
            theta_d = float(np.clip(0.02 * (self.altitude - h) - 0.05 * hdot, -0.2, 0.25)) + self._pitch_i
            self._pitch_i = float(np.clip(self._pitch_i + 0.002 * (self.altitude - h) * self.dt, -0.1, 0.2))
            q, theta = f["velocities/q-rad_sec"], f["attitude/theta-rad"]
            f["fcs/elevator-cmd-norm"] = float(np.clip(-2.0 * (theta_d - theta) + 0.5 * q, -1, 1))
            err_v = self.speed - V
            self._throttle_i = float(np.clip(self._throttle_i + 0.02 * err_v * self.dt, 0.0, 1.0))
            f["fcs/throttle-cmd-norm"] = float(np.clip(self._throttle_i + 0.1 * err_v, 0.0, 1.0))
            if not f.run():
                raise RuntimeError("JSBSim J3Cub: the simulation stopped")
        return self.state
