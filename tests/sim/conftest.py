from __future__ import annotations

import numpy as np
import pytest
from simhelpers import S, straight_pipe_scene

from onboard.sim.objects import make_object
from onboard.sim.scenarios import make_scenario
from onboard.sim.source import Simulator


@pytest.fixture(scope="module")
def intruder_sim() -> Simulator:
    rng = np.random.default_rng(3)
    objs = [
        make_object("car", 0.0, 0.10, yaw_deg=0.0, scale=S, rng=rng),        # in ROW
        make_object("truck", -0.2, -0.40, yaw_deg=10.0, scale=S, rng=rng),   # outside ROW
        make_object("excavator", 0.25, -0.2, yaw_deg=90.0, scale=S, rng=rng),
        make_object("person", 0.15, 0.05, scale=S, rng=rng),
        make_object("tree", -0.15, 0.02, scale=S, rng=rng, conifer=False, height=9.0, crown=3.0),
        make_object("hose", 0.3, 0.25, yaw_deg=0.0, scale=S, rng=rng),
    ]
    scen = make_scenario(straight_pipe_scene(objs, shadows=True), name="intruders")
    return Simulator(scen, seed=1, resolution=0.5)
