"""Shared synthetic scenes (rendered once per session: the ray-caster takes about a second)."""

from __future__ import annotations

import numpy as np
import pytest
from synthscene import VGA, Box, Pipe, Scene, camera_pose, render, rig_scene


@pytest.fixture(scope="session")
def rig_render():
    """The rig scene (pipe with a bend, a hose, a low wall, a building) from 1 m, 5 % holes."""
    return render(rig_scene(), camera_pose((0.0, 0.0, 1.0)), holes=0.05, seed=3)


@pytest.fixture(scope="session")
def bait_render():
    """No pipe: a hose of the pipe's diameter, the simulator's low wall, a wide wall, a building edge."""
    scene = Scene(
        pipes=[Pipe([(-0.6, 0.05), (0.6, -0.02)], diameter=0.012, lying=True),
               Pipe([(-0.5, -0.2), (0.4, -0.3)], diameter=0.01, lying=True)],
        boxes=[Box((0.1, 0.25), (0.6, 0.0076, 0.022), 0.05), Box((-0.1, -0.35), (0.5, 0.03, 0.04), 0.3),
               Box((0.45, 0.55), (0.5, 0.5, 0.3), 0.2)],
        slope=np.radians(4.0),
    )
    return render(scene, camera_pose((0.0, 0.0, 1.1), roll=np.radians(3)), holes=0.02, seed=5)


@pytest.fixture
def camera():
    return VGA
