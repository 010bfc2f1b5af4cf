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


class F450Plant:
    """JSBSim's F450 behind the simulated ArduCopter: the :class:`onboard.sim.autopilot.VehicleModel` interface.

    Set ``position`` (NED, m; z = 0 on the ground) and ``yaw`` before the first :meth:`step`;
    the model is initialised there. Our controller, run every JSBSim step (1/240 s):

    - velocity (NED) PI -> horizontal acceleration demand, limited by ``params.max_accel``;
      vertical velocity PI -> collective (hover thrust feed-forward ``hover`` / (cos roll cos pitch));
    - acceleration -> roll/pitch demand in the heading frame (``pitch = -atan(a_fwd / g)``,
      ``roll = atan(a_right / g)``), tilt limited to 25 deg;
    - attitude P (6 rad/s) -> body-rate demand -> rate P (differential motor command, from the
      measured authority ~390 rad/s^2 per unit) -> the four ESCs through an X mixer
      (``fcs/cmd??_ext_nd``; F450's own rate SCAS stays disengaged);
    - yaw P (3 /s, limited by ``params.max_yaw_rate``) -> yaw rate -> differential torque.

    Wind: ``params.wind_speed``/``gust`` (:class:`onboard.navigation.weather.Wind`) are set as
    JSBSim's atmosphere wind, so the airframe's own drag model feels them.
    """

    MOTORS = ("FR", "AL", "FL", "AR")
    GEAR_HEIGHT = 0.1524  # m, F450's gear contacts below the CG (Gear.xml)
    IDLE = 0.1  # ESC command while armed on the ground (spinning, well below the ~0.42 hover)
    MIX = np.array([[-1, 1, 1], [1, -1, 1], [1, 1, -1], [-1, -1, -1]], dtype=np.float64)  # roll, pitch, yaw

    def __init__(self, params: Any = None, dt: float = 1.0 / 240.0) -> None:
        from onboard.sim.autopilot import VehicleParams

        self.params = params or VehicleParams()
        self.dt = dt
        self.fdm: Any = None
        self._pos0 = np.zeros(3)
        self._yaw0 = 0.0
        self.offset = np.zeros(3)
        self.hover = 0.42  # ESC command that holds the weight, refined by the vertical integrator
        self._vi = np.zeros(3)
        self.yaw_rate = 0.0
        self._wind = None
        if self.params.has_wind:  # the weather module only when needed (it imports the navigation package)
            from onboard.navigation.weather import vehicle_wind

            self._wind = vehicle_wind(self.params)

    # --------------------------------------------------------------- state
    @property
    def position(self) -> np.ndarray:
        if self.fdm is None:
            return self._pos0.copy()
        return self.geo.position() + self.offset

    @position.setter
    def position(self, value: np.ndarray) -> None:
        if self.fdm is not None:
            raise RuntimeError("F450Plant: the position is set before the first step only")
        self._pos0 = np.asarray(value, dtype=np.float64).copy()

    @property
    def yaw(self) -> float:
        return self._yaw0 if self.fdm is None else _wrap(self.fdm["attitude/psi-rad"])

    @yaw.setter
    def yaw(self, value: float) -> None:
        if self.fdm is not None:
            raise RuntimeError("F450Plant: the yaw is set before the first step only")
        self._yaw0 = float(value)

    @property
    def velocity(self) -> np.ndarray:
        return np.zeros(3) if self.fdm is None else self.geo.velocity()

    @property
    def roll_pitch(self) -> tuple[float, float]:
        if self.fdm is None:
            return 0.0, 0.0
        return float(self.fdm["attitude/phi-rad"]), float(self.fdm["attitude/theta-rad"])

    @property
    def on_ground(self) -> bool:
        return self.position[2] >= -0.02 and self.velocity[2] >= -0.02

    def _init(self) -> None:
        f = self.fdm = load_fdm("F450", self.dt)
        agl = max(-float(self._pos0[2]), 0.0)
        on_ground = agl < 0.05
        f["ic/h-agl-ft"] = (self.GEAR_HEIGHT + 0.005 if on_ground else agl) / FT
        f["ic/vt-fps"] = 0.0
        f["ic/psi-true-deg"] = math.degrees(self._yaw0)
        f["ic/lat-geod-deg"], f["ic/long-gc-deg"] = 52.0737, -0.6266
        if not f.run_ic():
            raise RuntimeError("JSBSim F450: initial conditions rejected")
        f["propulsion/set-running"] = -1
        f["fcs/throttle-cmd-norm"] = 0.0
        self.geo = _Geo(f)
        self.offset = np.array([self._pos0[0], self._pos0[1], 0.0])
        self.geo.h0 = f["position/h-sl-ft"] * FT - agl  # the ground below the start
        if on_ground:  # settle on the landing gear, and call the resting CG height z = 0
            for _ in range(round(1.0 / self.dt)):
                f.run()
            self.geo.h0 = f["position/h-sl-ft"] * FT
            self.offset = np.array([self._pos0[0], self._pos0[1], 0.0]) - np.append(self.geo.position()[:2], 0.0)

    # ------------------------------------------------------------- control
    def step(self, dt: float, velocity_target: np.ndarray, yaw_target: float | None = None,
             yaw_rate_target: float | None = None, armed: bool = True) -> None:
        """Advance ``dt`` s towards a NED velocity target (m/s) and a yaw (rad) or yaw-rate target."""
        if self.fdm is None:
            self._init()
        f, p = self.fdm, self.params
        vt = np.asarray(velocity_target, dtype=np.float64).copy()
        h = float(np.hypot(vt[0], vt[1]))
        if h > p.max_speed:
            vt[:2] *= p.max_speed / h
        vt[2] = float(np.clip(vt[2], -p.max_climb, p.max_climb))
        for _ in range(max(1, round(dt / self.dt))):
            if self._wind is not None and not self.on_ground:
                w = self._wind.step(self.dt, float(np.hypot(*self.velocity[:2])))
                f["atmosphere/wind-north-fps"], f["atmosphere/wind-east-fps"] = w[0] / FT, w[1] / FT
                f["atmosphere/wind-down-fps"] = w[2] / FT
            if not armed or (vt[2] >= 0.0 and self.on_ground):  # armed on the gear: idle until told to climb
                cmd = np.full(4, 0.0 if not armed else self.IDLE)
                self._vi[:] = 0.0
            else:
                cmd = self._control(vt, yaw_target, yaw_rate_target)
            for m, c in zip(self.MOTORS, cmd, strict=True):
                f[f"fcs/cmd{m}_ext_nd"] = float(c)
            if not f.run():
                raise RuntimeError("JSBSim F450: the simulation stopped")

    def _control(self, vt: np.ndarray, yaw_target: float | None, yaw_rate_target: float | None) -> np.ndarray:
        """The four ESC commands (0..1) for one JSBSim step (see the class docstring)."""
        f, p, dt = self.fdm, self.params, self.dt
        v = self.velocity
        err = vt - v
        self._vi = np.clip(self._vi + err * dt, -1.0, 1.0)
        a = 3.0 * err + 1.0 * self._vi  # m/s^2, NED
        ah = float(np.hypot(a[0], a[1]))
        if ah > p.max_accel:
            a[:2] *= p.max_accel / ah
        psi = float(f["attitude/psi-rad"])
        c, s = math.cos(psi), math.sin(psi)
        a_fwd, a_right = c * a[0] + s * a[1], -s * a[0] + c * a[1]
        tilt = math.radians(25.0)
        pitch_d = float(np.clip(-math.atan2(a_fwd, G), -tilt, tilt))
        roll_d = float(np.clip(math.atan2(a_right * math.cos(pitch_d), G), -tilt, tilt))
        phi, theta = float(f["attitude/phi-rad"]), float(f["attitude/theta-rad"])
        rates = np.array([f["velocities/p-rad_sec"], f["velocities/q-rad_sec"], f["velocities/r-rad_sec"]])
        if yaw_rate_target is None:
            yaw_rate_target = 3.0 * _wrap((yaw_target if yaw_target is not None else psi) - psi)
        self.yaw_rate = float(np.clip(yaw_rate_target, -p.max_yaw_rate, p.max_yaw_rate))
        rate_d = np.array([6.0 * (roll_d - phi), 6.0 * (pitch_d - theta), self.yaw_rate])
        torque = np.array([0.05, 0.05, 0.08]) * (rate_d - rates)
        collective = self.hover * (1.0 - a[2] / G) / max(math.cos(phi) * math.cos(theta), 0.5)
        return np.clip(collective + self.MIX @ torque, 0.0, 1.0)
