"""Issue 20 demo check: after ``gcs demo`` has run, does the REST API list any alert that is not a
labelled intruder in the right-of-way? The demo scenario's own labels are the truth: the scene's
third-party objects (excavator, truck, car, person) whose footprint lies within ``row_distance``
of the pipeline (onboard.sim.world, as labels.jsonl). An alert is true when its local NED position
is within ``--tol`` metres of such an object's footprint (hull), false otherwise.

    python bench/demo_check.py --url http://127.0.0.1:8000 [--scenario flight5] [--tol 0.06]

``--tol`` (0.06 m = 3 m full scale at 1:50): the ground station's position error (depth noise and
pose, a few cm at the rig) plus half a vehicle's width. Exit status 1 when any alert is false.
"""

from __future__ import annotations

import argparse
import json
import sys
import urllib.request

import numpy as np


def _truth(scenario: str) -> tuple[list[dict], float]:
    from onboard.sim.scenarios import get_scenario
    from onboard.sim.world import compile_scene

    sc = get_scenario(scenario)
    world = compile_scene(sc.scene)
    row = float(sc.mission["row_distance"] if isinstance(sc.mission, dict) else sc.mission.row_distance)
    objs = [{"kind": e.kind, "hull": e.hull, "in_row": e.distance_to_pipeline <= row, "id": e.label_id}
            for e in world.entities if e.third_party and e.hull.shape[0]]
    return objs, row


def _hull_distance(p: np.ndarray, hull: np.ndarray) -> float:
    import cv2

    d = cv2.pointPolygonTest(hull.astype(np.float32).reshape(-1, 1, 2), (float(p[0]), float(p[1])), True)
    return max(0.0, -float(d))  # inside: 0


def check(url: str, scenario: str, tol: float) -> dict:
    with urllib.request.urlopen(f"{url}/api/v1/alerts?limit=1000", timeout=10) as r:  # noqa: S310 - loopback
        alerts = json.loads(r.read())["items"]
    objs, _ = _truth(scenario)
    rows = []
    for a in alerts:
        ned = (a.get("position") or {}).get("local_ned")
        if not ned:
            rows.append({"id": a["id"], "class": a["class"], "verdict": "no position"})
            continue
        p = np.array(ned[:2], dtype=np.float64)
        best = min(objs, key=lambda o: _hull_distance(p, o["hull"]))
        d = _hull_distance(p, best["hull"])
        ok = d <= tol and best["in_row"]
        rows.append({"id": a["id"], "class": a["class"], "status": a["status"], "near": best["kind"],
                     "near_in_row": best["in_row"], "distance_m": round(d, 3), "class_ok": best["kind"] == a["class"],
                     "verdict": "true" if ok else "FALSE"})
    truth_in_row = sorted({o["id"] for o in objs if o["in_row"]})
    found = sorted({r_["near"] + str(r_["distance_m"]) for r_ in rows if r_.get("verdict") == "true"})
    return {"alerts": len(rows), "false": sum(r_["verdict"] != "true" for r_ in rows),
            "labelled_in_row_intruders": len(truth_in_row), "rows": rows, "true_detail": found}


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--url", default="http://127.0.0.1:8000")
    ap.add_argument("--scenario", default="flight5")
    ap.add_argument("--tol", type=float, default=0.06)
    a = ap.parse_args(argv)
    res = check(a.url.rstrip("/"), a.scenario, a.tol)
    for r_ in res["rows"]:
        print(json.dumps(r_))
    print(f"{res['alerts']} alerts, {res['false']} not a labelled intruder in the right-of-way "
          f"({res['labelled_in_row_intruders']} labelled in-ROW intruders in {a.scenario})")
    return 1 if res["false"] else 0


if __name__ == "__main__":
    sys.exit(main())
