"""Evidence clips (issue 17 item 3): a real ground station fed with analytic frames writes, per
alert, an H.264 MP4 that PyAV decodes, that covers [first observation - before_s, + after_s]
to within one frame, that the REST API serves with range requests, and that Debian's headless
Chromium plays in the dashboard's alert dialog (``<video>`` reaches ``canplay``)."""

from __future__ import annotations

import logging
import time
from pathlib import Path
from types import SimpleNamespace

import av
import cv2
import httpx
import numpy as np
import pytest
from gcs_synthetic import SyntheticWorld
from gcs_testutil import ThreadServer, alert_dialog, free_port
from sqlalchemy import select
from sqlalchemy.orm import Session

from gcs.app import create_app
from gcs.clips.ring import ClipFrame, FrameRing
from gcs.config import AlertSettings, ClipSettings, GCSSettings
from gcs.db.engine import make_engine, upgrade
from gcs.db.models import Alert, AlertClip
from gcs.loadgen import Box
from gcs.station import GroundStation

CHROMIUM = "/usr/bin/chromium"

FPS = 15.0
DT = 1.0 / FPS


def _fly(st: GroundStation, n: int = 200, t0: float = 1000.0) -> list:
    """A pass north over one truck at north 1.0 m: 0.01 m per frame at 15 fps (0.15 m/s); each
    frame carries its JPEG bytes, as the UDP receiver delivers them (the ring keeps those)."""
    world = SyntheticWorld(boxes=[Box(1.0, 0.09)])
    frames = []
    for i in range(n):
        f = world.frame("uav1", i, -0.6 + 0.01 * i, t0=t0, dt=DT, flight="clip-test")
        ok, buf = cv2.imencode(".jpg", f.rgb, [cv2.IMWRITE_JPEG_QUALITY, 90])
        assert ok
        f.rgb_jpeg = buf.tobytes()
        f.rgb = cv2.imdecode(buf, cv2.IMREAD_COLOR)  # what the receiver decodes from those bytes
        st.process(f)
        frames.append(f)
    return frames


def _station(tmp: Path, **clip_kw: object) -> GroundStation:
    settings = GCSSettings(data_dir=tmp / "var", alerts=AlertSettings(confirm_frames=2),
                           clips=ClipSettings(**clip_kw))
    engine = make_engine(f"sqlite:///{tmp / 'gcs.db'}")
    upgrade(engine)
    return GroundStation(settings, engine)


@pytest.fixture(scope="module")
def clip_station(tmp_path_factory: pytest.TempPathFactory):  # noqa: ANN201
    tmp = tmp_path_factory.mktemp("clips")
    st = _station(tmp)
    st.writer.start()
    st.clips.start()
    frames = _fly(st)
    assert st.writer.flush(10)
    assert st.clips.idle(60)
    yield st, frames
    st.clips.stop()
    st.writer.stop()


def test_ring_is_bounded_by_bytes_and_time() -> None:
    ring = FrameRing(max_bytes=10_000, span_s=2.0)
    for i in range(100):
        ring.push(ClipFrame(i * 0.1, i, jpeg=bytes(500)))
    assert ring.bytes <= 10_000 and len(ring) == 20  # 20 x 500 B
    ring = FrameRing(max_bytes=10**9, span_s=2.0)
    for i in range(100):
        ring.push(ClipFrame(i * 0.1, i, jpeg=bytes(10)))
    assert min(f.t for f in ring.since(-1)) >= 9.9 - 2.0 - 1e-9
    ring.push(ClipFrame(5.0, 999, jpeg=bytes(10)))  # out of order: dropped
    assert ring.since(-1)[-1].index == 99



def test_a_clip_being_collected_is_bounded_like_the_ring(tmp_path: Path) -> None:
    """A flood of frames (forged sensor times 1 ms apart) cannot grow a clip job beyond buffer_mb."""
    st = _station(tmp_path, buffer_mb=0.05)  # 50 kB
    rec = st.clips
    rec.alert_started("uav1", "k1", "clips/x/k1", 10.0)
    for i in range(5000):
        rec.push("uav1", SimpleNamespace(t_sensor=9.0 + i * 1e-3, frame=i, rgb_jpeg=bytes(1000), rgb=None))
    job = rec._by_key["k1"]
    assert job.nbytes <= 50_000 and len(job.frames) == 50
    assert rec.rings["uav1"].bytes <= 50_000


def test_clip_decodes_and_covers_the_window(clip_station) -> None:  # noqa: ANN001
    st, frames = clip_station
    s = st.settings.clips
    with Session(st.engine) as db:
        (alert,) = db.execute(select(Alert)).scalars().all()
        clip = db.execute(select(AlertClip).where(AlertClip.alert_id == alert.id)).scalar_one()
    assert clip.codec == "h264" and clip.path.endswith(".mp4")
    assert clip.window_start == pytest.approx(alert.t_first - s.before_s)
    assert clip.window_end == pytest.approx(alert.t_first + s.after_s)
    expected = [f for f in frames if clip.window_start <= f.t_sensor <= clip.window_end]
    path = st.settings.data_dir / clip.path
    with av.open(str(path)) as c:
        vs = c.streams.video[0]
        assert vs.codec_context.name == "h264"
        decoded = [(fr.time, fr.width, fr.height, fr.format.name) for fr in c.decode(vs)]
    assert abs(len(decoded) - len(expected)) <= 1, (len(decoded), len(expected))
    assert clip.frames == len(decoded)
    span = decoded[-1][0] - decoded[0][0]
    assert abs(span - (s.before_s + s.after_s)) <= DT + 1e-3, span  # the window, +-1 frame
    assert abs(clip.t_start - clip.window_start) <= DT + 1e-6 and abs(clip.t_end - clip.window_end) <= DT + 1e-6
    assert {d[3] for d in decoded} == {"yuv420p"} and decoded[0][1:3] == (320, 240)
    # faststart: the index (moov) precedes the media data (mdat)
    head = path.read_bytes()[:4096]
    assert 0 <= head.find(b"moov") < (head.find(b"mdat") if b"mdat" in head else 10**9)
    # frame content: the first decoded frame is the first frame of the window (not a later one)
    with av.open(str(path)) as c:
        first = next(c.decode(c.streams.video[0])).to_ndarray(format="bgr24").astype(int)
    diffs = [float(np.abs(first - f.rgb.astype(int)).mean()) for f in expected[:3]]
    assert int(np.argmin(diffs)) == 0, diffs
    print(f"clip: {clip.frames} frames, {clip.bytes / 1e3:.1f} kB, written in {clip.encode_ms:.0f} ms")


def test_disk_error_logs_one_line_and_keeps_the_alert(tmp_path: Path, caplog: pytest.LogCaptureFixture) -> None:
    """``DATA_DIR/clips`` cannot be written (a file in its place: ENOTDIR, as ENOSPC the same
    OSError path): one error line per clip, the alert row and its snapshot are stored."""
    st = _station(tmp_path)
    (tmp_path / "var").mkdir(parents=True, exist_ok=True)
    (tmp_path / "var" / "clips").write_text("not a directory")
    st.writer.start()
    st.clips.start()
    with caplog.at_level(logging.ERROR, logger="gcs.clips.recorder"):
        _fly(st, n=160)
        assert st.writer.flush(10)
        st.clips.flush_collecting()
        assert st.clips.idle(60)
    st.clips.stop()
    st.writer.stop()
    lines = [r for r in caplog.records if "clip not stored" in r.getMessage()]
    assert len(lines) == 1, [r.getMessage() for r in caplog.records]
    with Session(st.engine) as db:
        (alert,) = db.execute(select(Alert)).scalars().all()
        assert alert.snapshot_path and not db.execute(select(AlertClip)).scalars().all()


def test_clip_served_with_ranges_and_plays_in_chromium(clip_station, system_dep) -> None:  # noqa: ANN001
    system_dep(Path(CHROMIUM), "Debian's chromium: make system-deps")
    st, _ = clip_station
    settings = st.settings.model_copy(update={"open": True})
    st.settings = settings
    app = create_app(settings, receiver_factory=None, station=st)
    with ThreadServer(app, free_port()) as srv:
        with Session(st.engine) as db:
            aid = db.execute(select(Alert.id)).scalar_one()
        info = httpx.get(f"{srv.url}/api/v1/alerts/{aid}/clip").json()
        assert info["available"] and info["url"] == f"/api/v1/alerts/{aid}/clip.mp4"
        full = httpx.get(srv.url + info["url"])
        assert full.status_code == 200 and full.headers["content-type"] == "video/mp4"
        assert full.headers.get("accept-ranges") == "bytes" and len(full.content) == info["bytes"]
        part = httpx.get(srv.url + info["url"], headers={"Range": "bytes=100-199"})
        assert part.status_code == 206 and part.content == full.content[100:200]
        assert httpx.get(f"{srv.url}/api/v1/alerts/{aid}/clip.webm").status_code == 404
        _play_in_dashboard(srv.url, aid)


def _play_in_dashboard(base: str, alert_id: int) -> None:
    with alert_dialog(base, alert_id) as (page, errors):
        page.locator("#ad-clip").wait_for(state="attached", timeout=15_000)
        t0 = time.monotonic()
        state = page.evaluate("""() => new Promise((res) => {
            const v = document.getElementById('ad-clip');
            if (v.readyState >= 3) return res('canplay ' + v.duration);
            v.addEventListener('canplay', () => res('canplay ' + v.duration));
            v.addEventListener('error', () => res('error ' + (v.error && v.error.code)));
        })""")
        assert state.startswith("canplay"), state
        assert float(state.split()[1]) == pytest.approx(8.0, abs=0.2)
        assert errors == []
        print(f"canplay after {time.monotonic() - t0:.2f} s: {state}")


def test_retention_keeps_open_alerts_clips_and_ages_closed_ones(clip_station) -> None:  # noqa: ANN001
    from gcs.clips.retention import prune_clips
    from gcs.retention import RetentionSettings

    st, _ = clip_station
    with Session(st.engine) as db:
        alert = db.execute(select(Alert)).scalar_one()
        clip = db.execute(select(AlertClip)).scalar_one()
        aid, rel, last = alert.id, clip.path, alert.last_seen
    path = st.settings.data_dir / rel
    later = last + 40 * 86400.0
    budget = ClipSettings(max_mb=0.001)  # 1 kB: less than the clip
    rep = prune_clips(st.engine, st.settings.data_dir, RetentionSettings(snapshot_days=30), budget, now=later)
    assert path.is_file() and rep.deleted == 0 and rep.over_budget  # unresolved: never deleted
    with Session(st.engine) as db, db.begin():
        a = db.get(Alert, aid)
        a.status, a.active, a.status_at = "resolved", False, last
    rep = prune_clips(st.engine, st.settings.data_dir, RetentionSettings(snapshot_days=30), ClipSettings(), now=later)
    assert rep.deleted == 1 and not path.exists()
    with Session(st.engine) as db:
        assert db.execute(select(AlertClip)).scalars().all() == []
