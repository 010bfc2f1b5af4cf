"""Flight trajectories of the simulated vehicle and the vehicle -> depth-camera pose.

World frame NED (metres), vehicle body frame FRD, attitude as aerospace ZYX Euler angles
(roll, pitch, yaw, radians; yaw from north, clockwise). The depth camera's pose is the body
pose composed with ``camera.json``'s ``camera_to_body`` (default: looking straight down,
image top towards the front).

A :class:`Trajectory` flies along a route at a cross-track offset (positive = right of the
direction of travel), at an altitude above the local ground, at constant speed, with smooth
roll / pitch / yaw / altitude jitter (sums of three random sinusoids, peak bounded by the
given amplitudes). Corners are rounded by a moving average of ``corner_smoothing`` metres,
and the heading follows the smoothed path.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
from pydantic import BaseModel, ConfigDict, Field

from onboard.camera import CameraModel
from onboard.geometry import Pose, rotation_rpy

__all__ = ["Trajectory", "VehicleState", "camera_pose_from_vehicle", "PoseProvider"]


@dataclass(frozen=True)
class VehicleState:
    """Vehicle position (NED, metres) and attitude (radians) at time ``t`` (seconds)."""

    t: float
    position: np.ndarray
    roll: float = 0.0
    pitch: float = 0.0
    yaw: float = 0.0

    def body_pose(self) -> Pose:
        return Pose.from_matrix(rotation_rpy(self.roll, self.pitch, self.yaw), self.position)


#: An external pose source: ``f(t) -> VehicleState | Pose | None`` (Pose = depth camera in the
#: world; None = the flight is over).
PoseProvider = Callable[[float], "VehicleState | Pose | None"]


def camera_pose_from_vehicle(position_ned, roll: float, pitch: float, yaw: float, camera: CameraModel) -> Pose:
    """Pose of the depth camera in the world from the vehicle's NED position and attitude (radians)."""
    Rwb = rotation_rpy(roll, pitch, yaw)
    c2b = camera.camera_to_body
    return Pose.from_matrix(Rwb @ c2b.R, Rwb @ c2b.t + np.asarray(position_ned, dtype=np.float64))


def _jitter(rng: np.random.Generator, t: np.ndarray, amplitude: float, period: float) -> np.ndarray:
    if amplitude <= 0:
        return np.zeros_like(t)
    freqs = rng.uniform(0.5, 2.0, 3) / period
    phases = rng.uniform(0, 2 * np.pi, 3)
    weights = rng.uniform(0.5, 1.0, 3)
    s = sum(wt * np.sin(2 * np.pi * f * t + ph) for wt, f, ph in zip(weights, freqs, phases, strict=True))
    return amplitude * s / weights.sum()


class Trajectory(BaseModel):
    """Route following with jitter; see the module docstring. Angles in degrees, lengths in metres."""

    model_config = ConfigDict(extra="forbid")

    route: list[tuple[float, float]] | None = Field(None, description="(north, east) vertices; default the first pipeline's")
    offset: float = Field(0.0, description="cross-track offset, m, positive right of the direction of travel")
    altitude: float = Field(1.0, gt=0, description="height of the camera above the local ground, m")
    speed: float = Field(0.05, gt=0, description="ground speed, m/s")
    fps: float = Field(30.0, gt=0, description="sensor frame rate (timestamps), Hz")
    lead_in: float = Field(0.0, description="start this far before the route start (negative: after), m")
    lead_out: float = Field(0.0, description="end this far beyond the route end, m")
    corner_smoothing: float = Field(0.2, ge=0, description="moving-average window rounding the corners, m")
    roll_deg: float = Field(0.0, ge=0, le=30, description="roll jitter amplitude, degrees")
    pitch_deg: float = Field(0.0, ge=0, le=30, description="pitch jitter amplitude, degrees")
    yaw_deg: float = Field(0.0, ge=0, le=45, description="yaw jitter amplitude, degrees")
    altitude_jitter: float = Field(0.0, ge=0, description="altitude jitter amplitude, m")
    offset_jitter: float = Field(0.0, ge=0, description="cross-track wander amplitude, m")
    jitter_period: float = Field(4.0, gt=0, description="typical period of the jitter, s")
    seed: int = 0

    def path(self, default_route: list[tuple[float, float]] | None = None, step: float | None = None) -> np.ndarray:
        """Smoothed, offset path ``(N, 2)`` (north, east) sampled every ``step`` metres."""
        route = self.route or default_route
        if not route or len(route) < 2:
            raise ValueError("trajectory needs a route of at least two vertices (or a pipeline in the scene)")
        r = np.asarray(route, float)
        d0 = (r[1] - r[0]) / np.linalg.norm(r[1] - r[0])
        d1 = (r[-1] - r[-2]) / np.linalg.norm(r[-1] - r[-2])
        r = np.vstack([r[0] - d0 * self.lead_in, r[1:-1], r[-1] + d1 * self.lead_out]) if len(r) > 2 else np.vstack(
            [r[0] - d0 * self.lead_in, r[-1] + d1 * self.lead_out]
        )
        seg = np.linalg.norm(np.diff(r, axis=0), axis=1)
        total = float(seg.sum())
        step = step or max(total / 4000.0, 1e-4)
        s = np.arange(0.0, total + 1e-12, step)
        cum = np.concatenate([[0.0], np.cumsum(seg)])
        i = np.clip(np.searchsorted(cum, s, side="right") - 1, 0, len(seg) - 1)
        f = ((s - cum[i]) / seg[i])[:, None]
        pts = r[i] + f * (r[i + 1] - r[i])
        tang = (r[i + 1] - r[i]) / seg[i][:, None]
        normal = np.stack([-tang[:, 1], tang[:, 0]], axis=1)  # right of travel in NED: (-e, n)
        pts = pts + self.offset * normal
        pad = min(int(round(self.corner_smoothing / step / 2)), len(pts) - 1)
        if pad > 0:
            padded = np.pad(pts, ((pad, pad), (0, 0)), mode="reflect", reflect_type="odd")
            kern = np.ones(2 * pad + 1) / (2 * pad + 1)
            pts = np.stack([np.convolve(padded[:, k], kern, mode="valid") for k in range(2)], axis=1)
        return pts

    def states(self, ground_height: Callable[[np.ndarray, np.ndarray], np.ndarray], n_frames: int | None = None,
               stride: int = 1, default_route: list[tuple[float, float]] | None = None) -> list[VehicleState]:
        """Vehicle states at ``t = i * stride / fps``; ``n_frames`` None flies the whole path."""
        pts = self.path(default_route)
        seglen = np.linalg.norm(np.diff(pts, axis=0), axis=1)
        cum = np.concatenate([[0.0], np.cumsum(seglen)])
        total = float(cum[-1])
        duration = total / self.speed
        full = int(np.floor(duration * self.fps)) + 1
        if n_frames is None:
            n_frames = (full + stride - 1) // stride
        t = np.arange(n_frames) * stride / self.fps
        s = np.minimum(t * self.speed, total)
        rng = np.random.default_rng(self.seed)
        roll = np.radians(_jitter(rng, t, self.roll_deg, self.jitter_period))
        pitch = np.radians(_jitter(rng, t, self.pitch_deg, self.jitter_period))
        yaw_j = np.radians(_jitter(rng, t, self.yaw_deg, self.jitter_period * 1.5))
        alt_j = _jitter(rng, t, self.altitude_jitter, self.jitter_period * 1.3)
        off_j = _jitter(rng, t, self.offset_jitter, self.jitter_period * 3.0)
        x = np.interp(s, cum, pts[:, 0])
        y = np.interp(s, cum, pts[:, 1])
        lookahead = max(total / 400.0, 1e-3)
        xa = np.interp(np.minimum(s + lookahead, total), cum, pts[:, 0]) - np.interp(np.maximum(s - lookahead, 0), cum, pts[:, 0])
        ya = np.interp(np.minimum(s + lookahead, total), cum, pts[:, 1]) - np.interp(np.maximum(s - lookahead, 0), cum, pts[:, 1])
        yaw = np.arctan2(ya, xa)
        x = x - np.sin(yaw) * off_j
        y = y + np.cos(yaw) * off_j
        h = np.asarray(ground_height(x, y), float)
        z = -(h + self.altitude + alt_j)
        return [
            VehicleState(float(t[k]), np.array([x[k], y[k], z[k]]), float(roll[k]), float(pitch[k]), float(yaw[k] + yaw_j[k]))
            for k in range(n_frames)
        ]

    def full_rate_frames(self, default_route: list[tuple[float, float]] | None = None) -> int:
        """Frames the whole path takes at ``fps``."""
        pts = self.path(default_route)
        total = float(np.linalg.norm(np.diff(pts, axis=0), axis=1).sum())
        return int(np.floor(total / self.speed * self.fps)) + 1
