"""The demo's route: the scenario's pipeline in WGS84 around the simulator's home, importable."""

from __future__ import annotations

import numpy as np
import pytest

from gcs.demo import scenario_route_geojson
from gcs.geo.formats import parse_route_file
from gcs.geo.store import line_lengths
from onboard.sim.scenarios import get_scenario


@pytest.mark.parametrize("scenario", ["flight5", "fullscale"])
def test_scenario_route_is_a_valid_route_of_the_right_length(scenario: str) -> None:
    body, sizes = scenario_route_geojson(scenario)
    lines = parse_route_file(body, f"{scenario}.geojson").lines
    ne = np.asarray(get_scenario(scenario).scene.pipelines[0].route, dtype=np.float64)
    want = float(np.sum(np.hypot(*np.diff(ne, axis=0).T)))
    # lengths are taken on the ellipsoid (h = 0): the 110 m-high home makes them 1.7e-5 shorter
    assert line_lengths(lines)[0] == pytest.approx(want, rel=3e-5)
    assert sizes["row_width_m"] == pytest.approx(0.3 if scenario == "flight5" else 20.0)
