"""Load benchmark of the ground station, loopback only, every phase bounded in time.

1. **Fleet**: ``--aircraft`` (8) simulated aircraft (:mod:`gcs.loadgen`: synthetic 320x240 RGB-D,
   the real authenticated UDP link) at 15 fps each into one ``gcs serve`` for ``--minutes`` (5),
   each aircraft looping a pass over two intruders. Reports the ground station's RSS over time,
   p95 frame-to-alert latency (the server's histogram: frame's last datagram received -> alert
   row committed; plus the commit -> SSE delivery lag measured by an event-stream client), lost
   and duplicated alerts (expected exactly two per aircraft), per-vehicle processed fps and
   dropped frames.
2. **Knee**: aircraft added in steps (1, 2, 4, 6, 8, 10, 12; ``--knee-stage-s`` each) until a
   vehicle's processed rate falls below 95 % of 15 fps: the knee is the largest count at full rate.
3. **Loss**: two aircraft through 30 % datagram loss + reordering (``onboard.link.Impairment``)
   for ``--loss-s`` (60) seconds: the server must stay up and the intruders still raise alerts.
4. **REST**: ``--alerts`` (100 000) alerts bulk-inserted, then ``GET /api/v1/alerts`` with typical
   filters (default, class, status, vehicle, time range, near a point, sort by score, deep page)
   timed from a client on loopback: p50 / p95 / max.

Figures on this shared 2-core machine are noisy; the run prints them and a JSON summary line.
``--quick`` shortens every phase (about 2 min in all) for a smoke run.
"""

from __future__ import annotations

import argparse
import contextlib
import json
import os
import random
import signal
import socket
import subprocess
import sys
import tempfile
import threading
import time
from pathlib import Path
from typing import Any

import httpx

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from gcs.loadgen import CAR, Box, SimulatedAircraft, SyntheticScene  # noqa: E402
from onboard.link.auth import generate_key, write_key_file  # noqa: E402
from onboard.link.impair import Impairment  # noqa: E402

TOKEN = "bench-admin-token-0123456789abcdef-xyz"
FPS = 15.0
BOXES = [Box(0.8, 0.09), Box(1.9, -0.08, **CAR)]


def free_port(kind: int = socket.SOCK_STREAM) -> int:
    with socket.socket(socket.AF_INET, kind) as s:
        s.bind(("127.0.0.1", 0))
        return int(s.getsockname()[1])


class Server:
    """``python -m gcs serve`` in its own process group (always stopped by :meth:`stop`)."""

    def __init__(self, data: Path, keys: Path, database_url: str | None, workers: int):
        self.data = data
        self.http = free_port()
        self.udp = free_port(socket.SOCK_DGRAM)
        tokens = data.parent / f"tokens-{self.http}"
        data.mkdir(parents=True, exist_ok=True)
        tokens.write_text(f"{TOKEN} admin bench\n")
        cmd = [sys.executable, "-m", "gcs", "serve", "--http", f"127.0.0.1:{self.http}", "--udp",
               f"127.0.0.1:{self.udp}", "--data-dir", str(data), "--key-file", str(keys), "--no-dashboard",
               "--log-level", "warning"]
        if database_url:
            cmd += ["--database-url", database_url]
        env = {**os.environ, "GCS_API_TOKENS_FILE": str(tokens), "GCS_DETECT_WORKERS": str(workers),
               "GCS_FRAME_QUEUE": "4", "PYTHONUNBUFFERED": "1"}
        self.log = open(data.parent / f"gcs-{self.http}.log", "w")  # noqa: SIM115
        self.proc = subprocess.Popen(cmd, cwd=ROOT, env=env, stdout=self.log, stderr=subprocess.STDOUT,
                                     start_new_session=True)
        self.client = httpx.Client(base_url=f"http://127.0.0.1:{self.http}",
                                   headers={"Authorization": f"Bearer {TOKEN}"}, timeout=30.0)
        deadline = time.monotonic() + 90
        while time.monotonic() < deadline:
            if self.proc.poll() is not None:
                raise RuntimeError(f"gcs serve exited: {(data.parent / f'gcs-{self.http}.log').read_text()[-2000:]}")
            with contextlib.suppress(httpx.HTTPError):
                if self.client.get("/healthz").status_code in (200, 503):
                    return
            time.sleep(0.3)
        self.stop()
        raise RuntimeError("gcs serve did not start within 90 s")

    def metrics(self) -> dict[str, float]:
        out: dict[str, float] = {}
        for line in self.client.get("/metrics").text.splitlines():
            if line and not line.startswith("#"):
                k, _, v = line.rpartition(" ")
                with contextlib.suppress(ValueError):
                    out[k] = float(v)
        return out

    def rss_mb(self) -> float:
        try:
            with open(f"/proc/{self.proc.pid}/status") as f:
                for line in f:
                    if line.startswith("VmRSS:"):
                        return int(line.split()[1]) / 1024
        except OSError:
            pass
        return float("nan")

    def alerts(self, **params: Any) -> list[dict[str, Any]]:
        items: list[dict[str, Any]] = []
        offset = 0
        while True:
            page = self.client.get("/api/v1/alerts", params={"limit": 1000, "offset": offset, **params}).json()
            items += page["items"]
            offset += 1000
            if offset >= page["total"]:
                return items

    def stop(self) -> None:
        with contextlib.suppress(ProcessLookupError):
            os.killpg(self.proc.pid, signal.SIGTERM)
        try:
            self.proc.wait(30)
        except subprocess.TimeoutExpired:
            os.killpg(self.proc.pid, signal.SIGKILL)
            self.proc.wait(10)
        self.client.close()
        self.log.close()


def histogram_quantile(m: dict[str, float], name: str, q: float) -> float | None:
    """Quantile from Prometheus buckets (linear inside the bucket), seconds."""
    buckets = sorted(((float(k.split('le="')[1].split('"')[0]) if "+Inf" not in k else float("inf")), v)
                     for k, v in m.items() if k.startswith(name + "_bucket"))
    if not buckets or buckets[-1][1] == 0:
        return None
    total = buckets[-1][1]
    target = q * total
    prev_le, prev_c = 0.0, 0.0
    for le, c in buckets:
        if c >= target:
            if le == float("inf"):
                return prev_le
            return prev_le + (le - prev_le) * ((target - prev_c) / max(c - prev_c, 1e-9))
        prev_le, prev_c = le, c
    return prev_le


class SseWatch:
    """Counts alert.new events and their commit -> delivery lag (the client's clock, same machine)."""

    def __init__(self, server: Server):
        self.server = server
        self.lags: list[float] = []
        self.ids: set[int] = set()
        self._stop = threading.Event()
        self.thread = threading.Thread(target=self._run, daemon=True)
        self.thread.start()

    def _run(self) -> None:
        from datetime import datetime

        with contextlib.suppress(httpx.HTTPError), httpx.Client(
                base_url=f"http://127.0.0.1:{self.server.http}", headers={"Authorization": f"Bearer {TOKEN}"},
                timeout=httpx.Timeout(10.0, read=None)) as c, \
                c.stream("GET", "/api/v1/events", params={"types": "alert.new"}) as r:
            data = None
            for line in r.iter_lines():
                if self._stop.is_set():
                    return
                if line.startswith("data:"):
                    data = json.loads(line[5:])
                elif not line and data is not None:
                    t = datetime.fromisoformat(data["created_at"].replace("Z", "+00:00")).timestamp()
                    self.lags.append(time.time() - t)
                    self.ids.add(int(data["id"]))
                    data = None

    def stop(self) -> None:
        self._stop.set()


def _pct(xs: list[float], q: float) -> float | None:
    if not xs:
        return None
    s = sorted(xs)
    return s[min(len(s) - 1, int(round(q * (len(s) - 1))))]


def make_keys(d: Path, n: int) -> dict[str, Any]:
    d.mkdir(parents=True, exist_ok=True)
    out = {}
    for i in range(n):
        vid = f"uav{i + 1}"
        out[vid] = generate_key(vid)
        write_key_file(out[vid], d / f"{vid}.key")
    return out


def fleet(server: Server, keys: dict[str, Any], n: int, impair: str | None = None) -> list[SimulatedAircraft]:
    air = []
    for i, (vid, key) in enumerate(list(keys.items())[:n]):
        imp = None
        if impair:
            imp = Impairment(loss=0.30, reorder=0.10, seed=i)
        air.append(SimulatedAircraft(("127.0.0.1", server.udp), key, scene=SyntheticScene(boxes=BOXES, seed=i),
                                     fps=FPS, speed=0.3, length=2.6, flight=f"{vid}-bench", impair=imp).start())
        time.sleep(0.05)
    return air


def processed_by_vehicle(m: dict[str, float], metric: str = "gcs_frames_processed_total") -> dict[str, float]:
    out = {}
    for k, v in m.items():
        if k.startswith(metric + "{") and 'vehicle="' in k:
            out[k.split('vehicle="')[1].split('"')[0]] = v
    return out


# ==================================================================== phases
def phase_fleet(tmp: Path, keys: dict[str, Any], n: int, seconds: float, db: str | None, workers: int) -> dict:
    print(f"\n== fleet: {n} aircraft x {FPS:g} fps for {seconds / 60:.1f} min", flush=True)
    server = Server(tmp / "fleet", tmp / "keys", db, workers)
    watch = SseWatch(server)
    air = fleet(server, keys, n)
    rss: list[tuple[float, float]] = []
    t0 = time.monotonic()
    m0 = server.metrics()
    p0 = processed_by_vehicle(m0)
    try:
        while time.monotonic() - t0 < seconds:
            time.sleep(min(10.0, seconds / 10))
            el = time.monotonic() - t0
            rss.append((round(el, 1), round(server.rss_mb(), 1)))
            m = server.metrics()
            fps = {v: (c - p0.get(v, 0.0)) / el for v, c in processed_by_vehicle(m).items()}
            print(f"  t={el:5.0f}s RSS {rss[-1][1]:7.1f} MB  processed fps/vehicle "
                  f"min {min(fps.values(), default=0):.1f} mean {sum(fps.values()) / max(len(fps), 1):.1f}", flush=True)
    finally:
        sent = {a.vehicle_id: a.stats() for a in air}
        for a in air:
            a.stop()
    time.sleep(3.0)
    m = server.metrics()
    el = time.monotonic() - t0
    proc = processed_by_vehicle(m)
    dropped = processed_by_vehicle(m, "gcs_frames_dropped_total")
    recv = processed_by_vehicle(m, "gcs_frames_received_total")
    alerts = server.alerts()
    watch.stop()
    per_vehicle: dict[str, int] = {}
    for a in alerts:
        per_vehicle[a["vehicle_id"]] = per_vehicle.get(a["vehicle_id"], 0) + 1
    expected = {vid: len(BOXES) for vid in list(keys)[:n]}
    lost = sum(max(0, expected[v] - per_vehicle.get(v, 0)) for v in expected)
    dup = sum(max(0, per_vehicle.get(v, 0) - expected[v]) for v in expected)
    created = sum(v for k, v in m.items() if k.startswith("gcs_alerts_created_total"))
    server.stop()
    first_rss = [r for t, r in rss if t >= min(60.0, seconds / 3)]
    out = {
        "aircraft": n, "seconds": round(el, 1), "rss_mb": rss,
        "rss_growth_mb": round(rss[-1][1] - first_rss[0], 1) if first_rss else None,
        "p95_datagram_to_commit_ms": _ms(histogram_quantile(m, "gcs_alert_commit_seconds", 0.95)),
        "p50_datagram_to_commit_ms": _ms(histogram_quantile(m, "gcs_alert_commit_seconds", 0.50)),
        "p95_commit_to_sse_ms": _ms(_pct(watch.lags, 0.95)),
        "alerts": len(alerts), "alerts_expected": sum(expected.values()), "lost_alerts": lost,
        "duplicate_alerts": dup, "alerts_created_metric": created, "sse_alert_new": len(watch.ids),
        "fps_processed": {v: round((proc.get(v, 0) - p0.get(v, 0)) / el, 2) for v in sorted(expected)},
        "fps_sent": {v: s["fps"] for v, s in sorted(sent.items())},
        "frames_dropped": {v: int(dropped.get(v, 0)) for v in sorted(expected)},
        "frames_received": {v: int(recv.get(v, 0)) for v in sorted(expected)},
        "detect_ms_p50": _ms(histogram_quantile(m, "gcs_detect_seconds", 0.5)),
    }
    print(f"  alerts {len(alerts)}/{sum(expected.values())} (lost {lost}, duplicated {dup}); p95 datagram->commit "
          f"{out['p95_datagram_to_commit_ms']} ms, p95 commit->SSE {out['p95_commit_to_sse_ms']} ms; "
          f"RSS growth after warm-up {out['rss_growth_mb']} MB", flush=True)
    print(f"  processed fps {out['fps_processed']}", flush=True)
    return out


def _ms(v: float | None) -> float | None:
    return None if v is None else round(v * 1000, 1)


def phase_knee(tmp: Path, keys: dict[str, Any], steps: list[int], stage_s: float, db: str | None,
               workers: int) -> dict:
    print(f"\n== knee: aircraft {steps}, {stage_s:g} s per step", flush=True)
    server = Server(tmp / "knee", tmp / "keys", db, workers)
    air: list[SimulatedAircraft] = []
    results = []
    knee = 0
    try:
        for n in steps:
            while len(air) < n:
                vid = list(keys)[len(air)]
                air.append(SimulatedAircraft(("127.0.0.1", server.udp), keys[vid],
                                             scene=SyntheticScene(boxes=BOXES, seed=len(air)), fps=FPS, speed=0.3,
                                             length=2.6, flight=f"{vid}-knee").start())
            time.sleep(min(5.0, stage_s / 4))  # settle
            m0 = processed_by_vehicle(server.metrics())
            t0 = time.monotonic()
            time.sleep(stage_s)
            el = time.monotonic() - t0
            m1 = processed_by_vehicle(server.metrics())
            fps = [(m1.get(a.vehicle_id, 0) - m0.get(a.vehicle_id, 0)) / el for a in air]
            sent = [a.stats()["fps"] for a in air]
            full = min(fps) >= 0.95 * FPS
            results.append({"aircraft": n, "fps_min": round(min(fps), 2), "fps_mean": round(sum(fps) / len(fps), 2),
                            "sender_fps_min": round(min(sent), 2), "full_rate": full})
            print(f"  {n:2d} aircraft: processed fps/vehicle min {min(fps):.1f} mean {sum(fps) / len(fps):.1f} "
                  f"(senders {min(sent):.1f}) -> {'full rate' if full else 'BELOW full rate'}", flush=True)
            if full:
                knee = n
            else:
                break
    finally:
        for a in air:
            a.stop()
        server.stop()
    print(f"  knee: {knee} aircraft at full rate", flush=True)
    return {"knee": knee, "steps": results}


def phase_loss(tmp: Path, keys: dict[str, Any], seconds: float, db: str | None, workers: int) -> dict:
    print(f"\n== loss: 2 aircraft, 30 % datagram loss + 10 % reordering for {seconds:g} s", flush=True)
    server = Server(tmp / "loss", tmp / "keys", db, workers)
    air = fleet(server, keys, 2, impair="loss")
    try:
        t0 = time.monotonic()
        while time.monotonic() - t0 < seconds:
            time.sleep(5)
            assert server.proc.poll() is None, "the ground station died"
        imp = [a.link.stats().get("impairment", {}) for a in air]
    finally:
        for a in air:
            a.stop()
    time.sleep(2)
    alive = server.proc.poll() is None and server.client.get("/healthz").status_code == 200
    alerts = server.alerts()
    m = server.metrics()
    server.stop()
    loss = [i.get("lost", 0) / max(i.get("in", 1), 1) for i in imp]
    out = {"seconds": seconds, "alive": alive, "alerts": len(alerts), "alerts_expected": 2 * len(BOXES),
           "datagram_loss": [round(x, 3) for x in loss],
           "frames_processed": int(sum(processed_by_vehicle(m).values()))}
    print(f"  server alive {alive}; alerts {len(alerts)} (expected {2 * len(BOXES)}); measured loss "
          f"{out['datagram_loss']}; frames processed {out['frames_processed']}", flush=True)
    return out


def _bulk_alerts(url: str, n: int) -> None:
    from sqlalchemy import insert

    from gcs.db.engine import make_engine, upgrade
    from gcs.db.models import Alert, Flight, Vehicle

    engine = make_engine(url, synchronous="OFF")
    upgrade(engine)
    rng = random.Random(1)
    now = time.time()
    classes = ["truck", "car", "excavator", "person", "unknown"]
    statuses = ["new", "acknowledged", "dismissed", "resolved"]
    with engine.begin() as c:
        for v in range(8):
            c.execute(insert(Vehicle).values(id=f"uav{v + 1}", first_seen=now, last_seen=now))
            c.execute(insert(Flight).values(vehicle_id=f"uav{v + 1}", key=f"f{v}", started_at=now - 86400 * 30,
                                            last_frame_at=now, frames=0))
    rows = []
    for i in range(n):
        t = now - rng.uniform(0, 30 * 86400)
        v = rng.randrange(8)
        lat, lon = 52.0 + rng.uniform(0, 0.2), -0.6 + rng.uniform(0, 0.2)
        rows.append({"key": f"uav{v + 1}:f{v}:{i:08x}", "vehicle_id": f"uav{v + 1}", "flight_id": v + 1,
                     "class_name": rng.choice(classes), "class_votes": {}, "score_max": rng.random(),
                     "score_mean": rng.random(), "observations": rng.randint(2, 500), "first_seen": t,
                     "last_seen": t + rng.uniform(1, 120), "t_first": t, "t_last": t + 1, "active": False,
                     "in_row": True, "distance_to_pipeline": rng.uniform(0, 20), "north": rng.uniform(0, 5000),
                     "east": rng.uniform(-20, 20), "down": 0.0, "lat": lat, "lon": lon, "alt": 90.0,
                     "status": rng.choice(statuses), "created_at": t, "updated_at": t,
                     "snapshot_missing": False})
        if len(rows) == 5000:
            with engine.begin() as c:
                c.execute(insert(Alert), rows)
            rows = []
    if rows:
        with engine.begin() as c:
            c.execute(insert(Alert), rows)
    with engine.begin() as c:  # planner statistics, as the retention job keeps them (PRAGMA optimize / autovacuum)
        c.exec_driver_sql("ANALYZE")
    engine.dispose()


def phase_rest(tmp: Path, n_alerts: int, requests: int, db: str | None, workers: int) -> dict:
    url = db or f"sqlite:///{tmp / 'rest' / 'gcs.db'}"
    (tmp / "rest").mkdir(parents=True, exist_ok=True)
    print(f"\n== REST: GET /api/v1/alerts with {n_alerts} alerts in {url.split(':')[0]}", flush=True)
    t0 = time.monotonic()
    _bulk_alerts(url, n_alerts)
    print(f"  inserted {n_alerts} alerts in {time.monotonic() - t0:.1f} s", flush=True)
    server = Server(tmp / "rest", tmp / "keys", url, workers)
    now = time.time()
    queries: list[dict[str, Any]] = [
        {}, {"class": "truck"}, {"status": "new"}, {"vehicle": "uav3"}, {"since": now - 86400},
        {"since": now - 7 * 86400, "until": now - 6 * 86400}, {"near": "52.1,-0.5", "radius_m": 500},
        {"sort": "-score_max", "min_score": 0.9}, {"offset": 5000}, {"status": "acknowledged", "class": "car"},
        {"bbox": "-0.55,52.05,-0.50,52.10"}, {"limit": 1000},
    ]
    times: dict[str, list[float]] = {}
    try:
        for q in queries:  # warm-up
            server.client.get("/api/v1/alerts", params=q).raise_for_status()
        for i in range(requests):
            q = queries[i % len(queries)]
            t = time.perf_counter()
            r = server.client.get("/api/v1/alerts", params=q)
            dt = time.perf_counter() - t
            r.raise_for_status()
            times.setdefault(json.dumps(q), []).append(dt)
    finally:
        server.stop()
    allt = [x for k, v in times.items() if '"limit"' not in k for x in v]  # the default page (100 alerts)
    big = [x for k, v in times.items() if '"limit"' in k for x in v]
    per = {k: round(_pct(v, 0.95) * 1000, 1) for k, v in times.items()}
    out = {"alerts": n_alerts, "requests": len(allt) + len(big), "p50_ms": round(_pct(allt, 0.5) * 1000, 1),
           "p95_ms": round(_pct(allt, 0.95) * 1000, 1), "max_ms": round(max(allt) * 1000, 1),
           "p95_1000_per_page_ms": round(_pct(big, 0.95) * 1000, 1) if big else None, "p95_by_query_ms": per}
    print(f"  {len(allt)} requests of the default page (100): p50 {out['p50_ms']} ms, p95 {out['p95_ms']} ms, "
          f"max {out['max_ms']} ms; pages of 1000: p95 {out['p95_1000_per_page_ms']} ms", flush=True)
    for k, v in per.items():
        print(f"    p95 {v:7.1f} ms  {k}", flush=True)
    return out


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--minutes", type=float, default=5.0, help="fleet phase length (default 5)")
    p.add_argument("--aircraft", type=int, default=8)
    p.add_argument("--knee-stage-s", type=float, default=30.0)
    p.add_argument("--knee-max", type=int, default=12)
    p.add_argument("--loss-s", type=float, default=60.0)
    p.add_argument("--alerts", type=int, default=100_000)
    p.add_argument("--requests", type=int, default=300)
    p.add_argument("--database-url", default=None, help="default: SQLite in a temporary directory")
    p.add_argument("--workers", type=int, default=2, help="detection threads of the ground station")
    p.add_argument("--phases", default="fleet,knee,loss,rest")
    p.add_argument("--quick", action="store_true", help="short phases (smoke run)")
    args = p.parse_args(argv)
    if args.quick:
        args.minutes, args.knee_stage_s, args.loss_s, args.alerts, args.requests = 0.5, 10.0, 20.0, 20_000, 120
    phases = {x.strip() for x in args.phases.split(",")}
    summary: dict[str, Any] = {"machine": f"{os.cpu_count()} cores, load {os.getloadavg()[0]:.1f} at start"}
    with tempfile.TemporaryDirectory(prefix="bench-load-") as d:
        tmp = Path(d)
        keys = make_keys(tmp / "keys", max(args.aircraft, args.knee_max))
        if "fleet" in phases:
            summary["fleet"] = phase_fleet(tmp, keys, args.aircraft, args.minutes * 60, args.database_url,
                                           args.workers)
        if "knee" in phases:
            steps = [n for n in (1, 2, 4, 6, 8, 10, 12, 16) if n <= args.knee_max]
            summary["knee"] = phase_knee(tmp, keys, steps, args.knee_stage_s, args.database_url, args.workers)
        if "loss" in phases:
            summary["loss"] = phase_loss(tmp, keys, args.loss_s, args.database_url, args.workers)
        if "rest" in phases:
            summary["rest"] = phase_rest(tmp, args.alerts, args.requests, args.database_url, args.workers)
    print("\nSUMMARY " + json.dumps(summary))
    return 0


if __name__ == "__main__":
    sys.exit(main())
