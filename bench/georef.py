"""Alert geo-referencing error at rig and full scale (issue #16): mean and p95 horizontal metres.

    python bench/georef.py [--out var/georef] [--resolution 1.0] [--no-noise-floor]

Records the simulator's ``flight5`` (test rig 1:50) and ``fullscale`` scenarios (skipped when
already recorded in ``--out``), runs ``python -m gcs detect`` and ``python -m gcs evaluate`` on each
and prints the ``alert_position`` figures (rig metres, and full-size = rig / 0.02); then runs the
RGB method on the rig flight with the known route taken from a stored WGS84 route
(:func:`rgb_with_stored_route`) and prints its Table 7-2 sensitivity / specificity.

``--no-noise-floor`` is an experiment, not the product: it runs the detection with the ground
station's depth-noise model floor removed (``DepthNoise`` k = 0, so each frame's *measured* noise
alone sets the foreground margin). The product's floor, k = 1.5e-3 1/m (Kinect), makes the margin
4 k z^2 = 15 m at the full-scale scenario's 50 m range: no object is found there at all. Not a
make-bench member (two recordings take minutes on 2 cores).
"""

from __future__ import annotations

import argparse
import json
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
PY = sys.executable
NO_FLOOR = ("import sys\nfrom gcs.detect.ground import DepthNoise\n"
            "DepthNoise.for_depth_scale = classmethod(lambda cls, s, k=0.0: cls(k=0.0, q=1.0 / float(s)))\n"
            "from gcs.detect.cli import detect_main\nsys.exit(detect_main(sys.argv[1:]))\n")


def _run(argv: list[str]) -> str:
    r = subprocess.run(argv, cwd=ROOT, capture_output=True, text=True, check=False)
    if r.returncode != 0:
        raise SystemExit(f"{' '.join(argv[:4])}...: exit {r.returncode}\n{r.stderr[-2000:]}")
    return r.stdout


def measure(scenario: str, out: Path, resolution: float, no_floor: bool) -> dict[str, object]:
    flight = out / scenario
    if not (flight / "labels.jsonl").is_file():
        _run([PY, "-m", "onboard.sim", "record", "--scenario", scenario, "--out", str(flight), "--resolution",
              str(resolution), "--jpeg", "--log-every", "1000"])
    dets = out / f"{scenario}{'-nofloor' if no_floor else ''}.jsonl"
    detect = [PY, "-c", NO_FLOOR] if no_floor else [PY, "-m", "gcs", "detect"]
    _run([*detect, str(flight), "--out", str(dets), "-q"])
    ev = json.loads(_run([PY, "-m", "gcs", "evaluate", str(flight), str(dets), "--json"]))
    return {"scenario": scenario, "alerts": ev["alerts"], "in_row_intruders": ev["intruders"],
            "alert_position": ev["alert_position"], "alert_position_full_scale": ev["alert_position_full_scale"]}


def rgb_with_stored_route(out: Path) -> str:
    """The RGB method (thesis 4.2) on the rig flight with its known route taken from a *stored* route:
    the scenario's route in WGS84 (as the demo stores it), brought back to local NED around the
    simulator's home by :func:`gcs.geo.mission.mission_from_route`. Returns Table 7-2's lines."""
    import inspect

    from gcs.db.geo import Route
    from gcs.demo import scenario_route_geojson
    from gcs.geo.formats import parse_route_file
    from gcs.geo.mission import mission_from_route
    from gcs.geo.store import line_geometry
    from onboard.sim.autopilot import SimAutopilot

    body, sizes = scenario_route_geojson("flight5")
    route = Route(id=1, name="flight5", geometry=line_geometry(parse_route_file(body, "flight5.geojson").lines),
                  length_m=0.0, **sizes)
    home = inspect.signature(SimAutopilot.__init__).parameters["origin"].default
    mission = mission_from_route(route, home)
    rig = json.loads((out / "flight5" / "mission.json").read_text())  # the rig's own sizes and scale
    mission.update({k: rig[k] for k in ("pipe_diameter", "pipe_max_height", "row_distance", "min_visible_length",
                                        "scale")})
    mfile, dets = out / "flight5-route-mission.json", out / "flight5-rgb.jsonl"
    mfile.write_text(json.dumps(mission))
    _run([PY, "-m", "onboard", "detect", str(out / "flight5"), "--method", "rgb", "--mission", str(mfile),
          "--out", str(dets)])
    table = _run([PY, "-m", "onboard", "evaluate", str(out / "flight5"), str(dets)]).splitlines()
    return "\n".join(line for line in table if "sensitivity" in line or "Table 7-2" in line)


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--out", type=Path, default=ROOT / "var" / "georef")
    ap.add_argument("--resolution", type=float, default=1.0)
    ap.add_argument("--no-noise-floor", action="store_true", help="experiment: see the module doc")
    a = ap.parse_args()
    a.out.mkdir(parents=True, exist_ok=True)
    for scenario in ("flight5", "fullscale"):
        print(json.dumps(measure(scenario, a.out, a.resolution, a.no_noise_floor)), flush=True)
    print(rgb_with_stored_route(a.out), flush=True)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
