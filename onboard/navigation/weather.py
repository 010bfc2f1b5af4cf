"""Wind for the simulated vehicle: a steady wind plus Dryden turbulence (MIL-F-8785C / MIL-HDBK-1797).

Dryden forming filters (frozen turbulence, airspeed ``V``, scale lengths ``L``, intensities
``sigma``), the spectra as MIL-HDBK-1797 writes them (one-sided, rad/s)::

    Phi_u(w) = sigma_u^2 (2 L_u / (pi V)) / (1 + (L_u w / V)^2)
    Phi_w(w) = sigma_w^2 (L_w / (pi V)) (1 + 3 (L_w w / V)^2) / (1 + (L_w w / V)^2)^2

i.e. ``H_u(s) = sigma_u sqrt(2 L_u / (pi V)) / (1 + (L_u / V) s)`` (``v`` the same as ``u`` in
this first-order form) and ``H_w(s) = sigma_w sqrt(L_w / (pi V)) (1 + sqrt(3) (L_w / V) s) /
(1 + (L_w / V) s)^2``. Low-altitude scales and intensities (MIL-F-8785C, h in feet below
1000 ft): ``L_w = h``, ``L_u = L_v = h / (0.177 + 0.000823 h)^1.2``, ``sigma_u / sigma_w = 1 /
(0.177 + 0.000823 h)^0.4``. ``gust`` below is ``sigma_u = sigma_v`` in m/s.

Discretisation (step ``dt``, time constant ``T = L / V``): ``u`` and ``v`` are the exact
discrete Ornstein-Uhlenbeck process ``x' = a x + sigma sqrt(1 - a^2) n``, ``a = exp(-dt/T)``,
whose spectrum is ``Phi_u`` exactly at the sample times. ``w`` is two such unit lags in
cascade, ``z1`` (exact) and ``z2 = a z2 + (1 - a) z1``, output ``sqrt(3) z1 + (1 - sqrt(3))
z2`` = ``(1 + sqrt(3) T s) / (1 + T s)^2`` applied to ``z1``'s white input, scaled by
``sigma_w / sqrt(2)`` (the filter doubles the unit variance of ``z1``; derivation in the
docstring of :meth:`DrydenGust.step`). ``V`` is the airspeed, floored at ``min_airspeed``: the
frozen-turbulence hypothesis needs a moving vehicle, and a hovering multicopter sees the
turbulence convected past it by the mean wind, hence the floor at the mean wind speed.

The wind vector is in local NED (m/s): ``speed`` blowing *from* ``from_deg`` (meteorological,
0 = from the north, 90 = from the east).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any

import numpy as np

__all__ = ["DrydenGust", "Wind", "dryden_psd", "low_altitude_scales", "vehicle_wind"]

FT = 0.3048


def low_altitude_scales(altitude_m: float) -> tuple[float, float, float]:
    """MIL-F-8785C low-altitude ``(L_u = L_v, L_w, sigma_w / sigma_u)`` for an altitude in metres.

    The altitude is floored at 1 ft (the formulas are for h > 0).
    """
    h = max(altitude_m / FT, 1.0)
    k = 0.177 + 0.000823 * h
    return h / k ** 1.2 * FT, h * FT, k ** 0.4


def dryden_psd(omega: np.ndarray, sigma: float, length: float, airspeed: float, component: str = "u") -> np.ndarray:
    """One-sided Dryden spectrum (m^2/s^2 per rad/s) of component ``u`` (= ``v`` here) or ``w``."""
    x = length * np.asarray(omega, dtype=np.float64) / airspeed
    if component == "w":
        return sigma ** 2 * length / (math.pi * airspeed) * (1 + 3 * x ** 2) / (1 + x ** 2) ** 2
    return sigma ** 2 * 2 * length / (math.pi * airspeed) / (1 + x ** 2)


@dataclass
class DrydenGust:
    """Dryden turbulence (u, v, w) along NED axes, m/s (see the module docstring)."""

    sigma_u: float
    length_u: float
    sigma_w: float
    length_w: float
    min_airspeed: float = 0.1
    seed: int = 0
    state: np.ndarray = field(default_factory=lambda: np.zeros(4))  # u, v, z1, z2 (z unit variance)

    def __post_init__(self) -> None:
        self._rng = np.random.default_rng(self.seed)
        self.state = np.array([self._rng.standard_normal() * self.sigma_u, self._rng.standard_normal() * self.sigma_u,
                               self._rng.standard_normal(), 0.0])
        self.state[3] = self.state[2]

    @classmethod
    def low_altitude(cls, sigma_u: float, altitude_m: float, min_airspeed: float = 0.1, seed: int = 0) -> DrydenGust:
        """MIL-F-8785C scales and vertical intensity for ``altitude_m`` (metres)."""
        lu, lw, ratio = low_altitude_scales(altitude_m)
        return cls(sigma_u, lu, sigma_u * ratio, lw, min_airspeed, seed)

    def step(self, dt: float, airspeed: float) -> np.ndarray:
        """Advance ``dt`` s at ``airspeed`` (m/s); returns the gust (north, east, down), m/s.

        Variance of the w output: with ``n`` white of two-sided PSD ``S``, ``z1 = n / (1 + T s)``
        has variance ``S / (2 T)``; ``y = n (1 + sqrt(3) T s) / (1 + T s)^2`` has ``S / (2 pi) *
        (2 / T) * int_0^inf (1 + 3 x^2) / (1 + x^2)^2 dx = S / T`` (the integral is pi), twice
        ``z1``'s: a unit-variance ``z1`` gives ``var y = 2``.
        """
        V = max(float(airspeed), self.min_airspeed)
        s = self.state
        a_u = math.exp(-dt * V / self.length_u)
        a_w = math.exp(-dt * V / self.length_w)
        n = self._rng.standard_normal(3)
        s[0] = a_u * s[0] + self.sigma_u * math.sqrt(1 - a_u * a_u) * n[0]
        s[1] = a_u * s[1] + self.sigma_u * math.sqrt(1 - a_u * a_u) * n[1]
        s[3] = a_w * s[3] + (1 - a_w) * s[2]
        s[2] = a_w * s[2] + math.sqrt(1 - a_w * a_w) * n[2]
        w = self.sigma_w / math.sqrt(2.0) * (math.sqrt(3.0) * s[2] + (1 - math.sqrt(3.0)) * s[3])
        return np.array([s[0], s[1], w])


@dataclass
class Wind:
    """Steady wind ``speed`` (m/s) from ``from_deg`` plus optional Dryden gusts of ``gust`` m/s (sigma_u).

    ``altitude`` (m) sets the Dryden scales; ``vehicle_speed`` adds to the mean wind for the
    frozen-turbulence airspeed.
    """

    speed: float = 0.0
    from_deg: float = 270.0
    gust: float = 0.0
    altitude: float = 1.0
    seed: int = 0
    gust_model: DrydenGust | None = None
    pulses: tuple[tuple[float, float, float, float], ...] = ()  # discrete gusts (t0 s, length s, north, east m/s)
    t: float = 0.0  # time since the wind started, s

    def __post_init__(self) -> None:
        if self.speed < 0 or self.gust < 0 or not (math.isfinite(self.speed) and math.isfinite(self.gust)):
            raise ValueError("wind speed and gust must be finite and >= 0 m/s")
        if self.gust > 0 and self.gust_model is None:
            self.gust_model = DrydenGust.low_altitude(self.gust, self.altitude, max(self.speed, 0.05), self.seed)

    @property
    def mean(self) -> np.ndarray:
        """The steady wind vector (NED, m/s): blowing towards ``from_deg + 180``."""
        a = math.radians(self.from_deg)
        return -self.speed * np.array([math.cos(a), math.sin(a), 0.0])

    def step(self, dt: float, vehicle_speed: float = 0.0) -> np.ndarray:
        """Wind vector (NED, m/s) after ``dt`` s.

        ``pulses`` add MIL-F-8785C "1 - cosine" discrete gusts in time: ``A / 2 (1 - cos(2 pi
        (t - t0) / length))`` for ``t0 <= t <= t0 + length``, peak ``A = (north, east)``.
        """
        self.t += dt
        w = self.mean
        if self.gust_model is not None:
            w = w + self.gust_model.step(dt, self.speed + vehicle_speed)
        for t0, length, gn, ge in self.pulses:
            if t0 <= self.t <= t0 + length:
                k = 0.5 * (1.0 - math.cos(2.0 * math.pi * (self.t - t0) / length))
                w = w + k * np.array([gn, ge, 0.0])
        return w


def vehicle_wind(params: Any) -> Wind | None:
    """The wind of a :class:`onboard.sim.autopilot.VehicleParams` (speed, direction, gusts, 1-cos pulses), or None in calm air."""
    p = params
    if not p.has_wind:
        return None
    return Wind(p.wind_speed, p.wind_from_deg, p.gust, p.gust_altitude, p.seed + 7919, pulses=tuple(p.gust_pulses))
