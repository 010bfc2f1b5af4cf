"""Ground station faults, each with a real ``gcs serve`` process and simulated aircraft streaming
over the authenticated UDP link (:mod:`gcs.loadgen`):

- the database unreachable (PostgreSQL behind a cut connection) or locked (SQLite, an
  exclusive lock held by another process) for 30 s mid-flight: detection goes on, alerts spool
  to the journal and are written when the database returns; none lost, none duplicated;
- the ground station SIGKILLed and restarted mid-flight: accepted alerts survive, the aircraft
  keeps streaming, the flight continues in the same flight record, no duplicate on re-sighting;
- 30 % datagram loss plus reordering (20 s here; ``bench/bench_load.py --impair`` runs the minute):
  no crash, alerts still raised;
- the snapshot disk full (a real 64 KiB tmpfs mounted over ``DATA_DIR/snapshots`` when root can
  mount, else the snapshot write made to fail with ENOSPC inside the server process): alerts
  stored without snapshot and flagged, one clear log line.

The longest ones (about 45 s each) are marked ``slow``.
"""

from __future__ import annotations

import os
import subprocess
import sys
import textwrap
import time
from pathlib import Path
from typing import Any

import pytest
from harness import PG_STATE, ROOT, GcsProcess, TcpProxy, UdpImpairer, make_key, wait_until

from gcs.loadgen import CAR, Box, SimulatedAircraft, SyntheticScene

OUTAGE_S = float(os.environ.get("HARDENING_OUTAGE_S", "30"))


def _per_box(alerts: list[dict[str, Any]], boxes: list[Box]) -> dict[int, int]:
    """Number of alerts at each box (matched by local NED position within 0.3 m)."""
    counts = dict.fromkeys(range(len(boxes)), 0)
    for a in alerts:
        ned = (a.get("position") or {}).get("local_ned")
        assert ned is not None, a
        j = min(range(len(boxes)), key=lambda i: (boxes[i].north - ned[0]) ** 2 + (boxes[i].east - ned[1]) ** 2)
        assert abs(boxes[j].north - ned[0]) < 0.3, (a, boxes[j])
        counts[j] += 1
    return counts


def _scrape(gcs: GcsProcess, *names: str) -> list[float]:
    """Several metrics from one /metrics response (one instant: sequential scrapes of a server
    slowed by CPU load spanned more than a second, and the outage ended between two of them)."""
    text = gcs.get("/metrics").text
    out = []
    for name in names:
        out.append(sum(float(line.rsplit(" ", 1)[1]) for line in text.splitlines()
                       if line.startswith(name) and line[len(name)] in " {"))
    return out


def _quiet(gcs: GcsProcess, timeout: float = 30.0) -> None:
    """Until the processed-frames counter stops moving and the journal is empty."""
    last = -1.0
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        n = gcs.metric("gcs_frames_processed_total")
        if n == last and gcs.metric("gcs_spool_pending") == 0 and gcs.metric("gcs_db_queue_depth") == 0:
            return
        last = n
        time.sleep(0.7)
    raise AssertionError("ground station did not settle")


@pytest.fixture
def uav1(tmp_path: Path) -> tuple[Path, Any]:
    key_path = tmp_path / "uav1.key"
    return key_path, make_key(key_path, "uav1")


# ============================================================== restart
@pytest.mark.slow
def test_sigkill_and_restart_mid_flight(tmp_path: Path, uav1: tuple[Path, Any]) -> None:
    key_path, key = uav1
    boxes = [Box(0.9, 0.09), Box(2.0, -0.08, **CAR), Box(3.1, 0.09)]
    gcs = GcsProcess(tmp_path / "var", key_file=key_path).start()
    air = SimulatedAircraft(gcs.udp, key, scene=SyntheticScene(boxes=boxes), fps=15, speed=0.35, length=3.8)
    try:
        air.start()
        wait_until(lambda: len(gcs.alerts()) >= 2, 40, 0.2, "two alerts before the kill")
        accepted = {a["id"]: a["key"] for a in gcs.alerts()}
        flight_before = gcs.get("/api/v1/flights").json()["items"][0]["id"]
        sent_at_kill = air.sent
        gcs.kill()  # SIGKILL: no shutdown code runs
        time.sleep(1.0)
        gcs.start()  # same ports, same data directory; the aircraft never stopped
        sent_at_restart = air.sent
        assert sent_at_restart > sent_at_kill, "the aircraft stopped streaming"
        # one more whole pass with the server up: every box seen again, the third for the first time
        wait_until(lambda: air.sent >= sent_at_restart + air.frames_per_pass + 20, 60, 0.5, "a pass after the restart")
        assert air._thread is not None and air._thread.is_alive()
        air.stop()
        _quiet(gcs)
        alerts = gcs.alerts()
        after = {a["id"]: a["key"] for a in alerts}
        assert all(after.get(i) == k for i, k in accepted.items()), (accepted, after)  # none lost
        assert _per_box(alerts, boxes) == {0: 1, 1: 1, 2: 1}, alerts  # none duplicated
        flights = gcs.get("/api/v1/flights").json()
        assert flights["total"] == 1 and flights["items"][0]["id"] == flight_before
        assert all(a["flight_id"] == flight_before for a in alerts)
        assert gcs.get("/api/v1/vehicles/uav1").json()["frames"] > 0
    finally:
        air.stop()
        gcs.stop()


# ============================================================== outages
class _SqliteLock:
    """An exclusive lock on the SQLite database held by another process for ``seconds``."""

    def __init__(self, db: Path, seconds: float):
        code = textwrap.dedent(f"""
            import sqlite3, sys, time
            c = sqlite3.connect({str(db)!r}, timeout=30, isolation_level=None)
            c.execute("BEGIN EXCLUSIVE")
            print("locked", flush=True)
            time.sleep({seconds})
            c.execute("ROLLBACK")
        """)
        self.proc = subprocess.Popen([sys.executable, "-c", code], stdout=subprocess.PIPE, text=True)
        assert self.proc.stdout is not None
        assert self.proc.stdout.readline().strip() == "locked"

    def wait(self) -> None:
        self.proc.wait(120)


def _outage_seconds(kind: str) -> float:
    """30 s for PostgreSQL; the SQLite lock is shorter when PostgreSQL ran (time budget), else 30 s too."""
    if kind.startswith("postgresql"):
        return OUTAGE_S
    pg_ran = bool(PG_STATE.get("url"))
    return float(os.environ.get("HARDENING_SQLITE_LOCK_S", "15")) if pg_ran else OUTAGE_S


@pytest.mark.slow
@pytest.mark.parametrize("kind", ["postgresql-unreachable", "sqlite-locked"])
def test_database_outage_mid_flight(kind: str, tmp_path: Path, uav1: tuple[Path, Any],
                                    request: pytest.FixtureRequest) -> None:
    key_path, key = uav1
    proxy = None
    if kind.startswith("postgresql"):
        from sqlalchemy.engine import make_url

        url = request.getfixturevalue("pg_url")
        u = make_url(url)
        proxy = TcpProxy((u.host, u.port))
        db = u.set(host="127.0.0.1", port=proxy.port).render_as_string(hide_password=False)
        gcs = GcsProcess(tmp_path / "var", database_url=db, key_file=key_path)
    else:
        gcs = GcsProcess(tmp_path / "var", key_file=key_path)
    outage_s = _outage_seconds(kind)
    speed = 0.15
    t_cut = 5.0
    t_back = t_cut + outage_s
    # one intruder before the outage, two during it, one after it (flight times at 0.15 m/s)
    norths = [0.5, speed * (t_cut + 0.3 * outage_s), speed * (t_cut + 0.7 * outage_s), speed * (t_back + 3.0)]
    boxes = [Box(n, 0.09 if i % 2 == 0 else -0.08, **({} if i % 2 == 0 else CAR)) for i, n in enumerate(norths)]
    gcs.start()
    air = SimulatedAircraft(gcs.udp, key, scene=SyntheticScene(boxes=boxes), fps=15, speed=speed,
                            length=norths[-1] + 0.5)
    lock = None
    try:
        air.start()
        wait_until(lambda: len(gcs.alerts()) >= 1, 30, 0.3, "the first alert before the outage")
        time.sleep(max(0.0, t_cut - (time.monotonic() - air.started_at)))  # type: ignore[operator]
        processed_before = gcs.metric("gcs_frames_processed_total")
        t0 = time.monotonic()
        if proxy is not None:
            proxy.cut()
        else:
            lock = _SqliteLock(tmp_path / "var" / "gcs.db", outage_s)
        wait_until(lambda: gcs.metric("gcs_spool_pending") > 0, outage_s, 0.5, "writes going to the journal")
        degraded = gcs.get("/healthz")
        # measured 2 s before the database returns: a server slowed by CPU load may take a second
        # to answer, and the journal is replayed within a second of the database coming back
        time.sleep(max(0.0, outage_s - 2.0 - (time.monotonic() - t0)))
        # detection went on all along, and the journal holds the intruders seen meanwhile
        processed, created, pending = _scrape(gcs, "gcs_frames_processed_total", "gcs_alerts_created_total",
                                              "gcs_spool_pending")
        processed -= processed_before
        held = lock is None or lock.proc.poll() is None  # the measurement was taken during the outage
        if proxy is not None:
            time.sleep(max(0.0, outage_s - 0.5 - (time.monotonic() - t0)))  # the outage lasts outage_s
            proxy.restore()
        else:
            assert lock is not None
            lock.wait()
        outage = time.monotonic() - t0
        assert held, "the SQLite lock ended before the outage was measured"
        assert processed > 5 * (outage_s - 2.0), processed  # about 15 per second unless the machine is swamped
        # PostgreSQL refuses at once; a locked SQLite makes each write wait its busy timeout (5 s) first,
        # so the newest alert may still be queued in the writer when the lock goes
        assert created >= (3 if proxy is not None else 2) and pending > 0, (created, pending)
        assert degraded.status_code == 503 and degraded.json()["status"] == "degraded"
        t_r = time.monotonic()
        wait_until(lambda: gcs.metric("gcs_spool_pending") == 0, 60, 0.5, "the journal replayed")
        replay_s = time.monotonic() - t_r
        wait_until(lambda: air.position >= norths[-1] + 0.35, 60, 0.5, "the last intruder passed")
        air.stop()
        _quiet(gcs)
        alerts = gcs.alerts()
        assert _per_box(alerts, boxes) == {0: 1, 1: 1, 2: 1, 3: 1}, alerts  # none lost, none duplicated
        assert len({a["key"] for a in alerts}) == len(alerts) == gcs.metric("gcs_alerts_created_total") == 4
        assert gcs.get("/healthz").status_code == 200
        assert "database unavailable" in gcs.log() and "journaled ops" in gcs.log()
        assert outage >= outage_s - 0.5
        print(f"{kind}: outage {outage:.1f} s, {processed:.0f} frames processed meanwhile, "
              f"{pending:.0f} batches journaled, journal replayed in {replay_s:.1f} s, 4/4 alerts stored once")
    finally:
        air.stop()
        gcs.stop()
        if proxy is not None:
            proxy.close()
        if lock is not None and lock.proc.poll() is None:
            lock.proc.kill()


# ============================================================ loss/reorder
@pytest.mark.slow
def test_30pct_loss_and_reordering(tmp_path: Path, uav1: tuple[Path, Any]) -> None:
    key_path, key = uav1
    boxes = [Box(0.9, 0.09), Box(2.2, -0.08, **CAR)]
    gcs = GcsProcess(tmp_path / "var", key_file=key_path).start()
    relay = UdpImpairer(gcs.udp, loss=0.30, reorder=0.15, seed=7)
    air = SimulatedAircraft(relay.address, key, scene=SyntheticScene(boxes=boxes), fps=15, speed=0.15, length=3.0)
    try:
        air.start()
        time.sleep(20.0)
        air.stop()
        assert gcs.alive() and gcs.get("/healthz").status_code == 200
        _quiet(gcs)
        c = relay.counts
        assert 0.25 < c["dropped"] / c["in"] < 0.35 and c["delayed"] > 100, c
        alerts = gcs.alerts()
        per = _per_box(alerts, boxes)
        assert per[0] >= 1 and per[1] >= 1, (per, alerts)  # raised despite the loss
        assert sum(per.values()) <= len(boxes) + 1, per
        st = gcs.get("/api/v1/vehicles/uav1").json()
        assert st["link"] is not None and gcs.metric("gcs_frames_received_total") > 0
    finally:
        air.stop()
        relay.close()
        gcs.stop()


# ============================================================= disk full
def _mount_tiny_tmpfs(path: Path) -> bool:
    path.mkdir(parents=True, exist_ok=True)
    if os.geteuid() != 0:
        return False
    r = subprocess.run(["mount", "-t", "tmpfs", "-o", "size=64k,mode=0755", "tmpfs", str(path)], capture_output=True)
    if r.returncode != 0:
        return False
    try:
        with open(path / "filler", "wb") as f:
            while True:
                f.write(b"\0" * 4096)
                f.flush()
    except OSError:
        pass  # full: that is the point
    return True


def test_snapshot_disk_full(tmp_path: Path, uav1: tuple[Path, Any], request: pytest.FixtureRequest) -> None:
    key_path, key = uav1
    data = tmp_path / "var"
    snaps = data / "snapshots"
    mounted = _mount_tiny_tmpfs(snaps)
    request.addfinalizer(lambda: mounted and subprocess.run(["umount", "-l", str(snaps)], check=False))
    env: dict[str, str] = {}
    extra: tuple[str, ...] = ()
    if not mounted:  # no mount privilege: the write itself fails with ENOSPC inside the server process
        hook = tmp_path / "hook"
        hook.mkdir()
        (hook / "sitecustomize.py").write_text(textwrap.dedent("""
            import errno, gcs.db.writer as w
            def _full(data_dir, snap):
                raise OSError(errno.ENOSPC, "No space left on device", str(data_dir / (snap.relpath + ".jpg")))
            w.write_snapshot = _full
        """))
        env["PYTHONPATH"] = f"{hook}:{ROOT}"
    boxes = [Box(0.8, 0.09), Box(1.8, -0.08, **CAR)]
    gcs = GcsProcess(data, key_file=key_path, env=env, extra=extra).start()
    air = SimulatedAircraft(gcs.udp, key, scene=SyntheticScene(boxes=boxes), fps=15, speed=0.3, length=2.4)
    try:
        air.start()
        wait_until(lambda: air.position >= 2.3, 30, 0.3, "the pass")
        air.stop()
        _quiet(gcs)
        alerts = gcs.alerts()
        assert _per_box(alerts, boxes) == {0: 1, 1: 1}, alerts
        for a in alerts:
            assert a["snapshot_missing"] is True, a
            assert gcs.get(f"/api/v1/alerts/{a['id']}/snapshot.jpg").status_code == 404
        log = gcs.log()
        assert "snapshot not stored" in log and "No space left on device" in log
        assert "Traceback" not in log
    finally:
        air.stop()
        gcs.stop()
    print(f"disk full simulated with {'a real 64 KiB tmpfs' if mounted else 'ENOSPC injected into the write'}")

