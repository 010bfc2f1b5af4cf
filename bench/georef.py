"""Alert geo-referencing error at rig and full scale (issue #16): mean and p95 horizontal metres.

    python bench/georef.py [--out var/georef] [--resolution 1.0] [--no-noise-floor]

Records the simulator's ``flight5`` (test rig 1:50) and ``fullscale`` scenarios (skipped when
already recorded in ``--out``), runs ``python -m gcs detect`` and ``python -m gcs evaluate`` on each
and prints the ``alert_position`` figures (rig metres, and full-size = rig / 0.02).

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


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--out", type=Path, default=ROOT / "var" / "georef")
    ap.add_argument("--resolution", type=float, default=1.0)
    ap.add_argument("--no-noise-floor", action="store_true", help="experiment: see the module doc")
    a = ap.parse_args()
    a.out.mkdir(parents=True, exist_ok=True)
    for scenario in ("flight5", "fullscale"):
        print(json.dumps(measure(scenario, a.out, a.resolution, a.no_noise_floor)), flush=True)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
