"""Alert tracking (one alert per intruder per pass), the event bus and the metrics registry."""

from __future__ import annotations

import asyncio
import threading

import numpy as np

from gcs.alerts.tracker import AlertTracker
from gcs.config import AlertSettings
from gcs.detect.types import Intruder
from gcs.events import EventBus
from gcs.metrics import Registry


def _obj(north: float, east: float, cls: str = "car", score: float = 0.9, world: bool = True,
         border: bool = False, bbox: tuple[int, int, int, int] = (10, 10, 40, 20)) -> Intruder:
    w = np.array([north, east, 0.0])
    return Intruder(class_name=cls, score=score, bbox=bbox, position=np.array([east, -north, 1.0]),
                    distance_to_pipeline=0.05, in_row=True, size=(0.09, 0.036, 0.03), touches_border=border,
                    world_position=w if world else None, local_ned=w if world else None)


def test_one_intruder_in_view_for_minutes_is_one_alert() -> None:
    tr = AlertTracker(AlertSettings(), scale=0.02, row_distance=0.15)
    rng = np.random.default_rng(0)
    kinds: list[str] = []
    for i in range(15 * 180):  # three minutes at 15 fps, position jitter of a few mm
        t = i / 15
        n, e = 1.0 + rng.normal(0, 0.003), 0.08 + rng.normal(0, 0.003)
        cls = "car" if i % 10 else "truck"  # the odd wrong class
        kinds += [ev.kind for ev in tr.update([_obj(n, e, cls)], t, 1000 + t, i)]
    assert kinds.count("new") == 1
    assert "end" not in kinds
    (track,) = tr.active
    assert track.class_name == "car"  # per-class votes
    assert track.hits == 15 * 180
    # updates are throttled (about one per second), not one per frame
    assert 150 <= kinds.count("update") <= 400


def test_single_frame_noise_raises_no_alert_and_leaving_ends_the_alert() -> None:
    s = AlertSettings(end_after_s=2.0, reassociate_s=10.0)
    tr = AlertTracker(s, scale=0.02, row_distance=0.15)
    assert tr.update([_obj(5.0, 0.0)], 0.0, 0.0, 0) == []  # tentative only
    events = [ev.kind for t in np.arange(0.1, 5.0, 0.1) for ev in tr.update([], t, t, 0)]
    assert events == []  # never confirmed: no alert, no end
    kinds = []
    for i, t in enumerate(np.arange(10.0, 12.0, 0.1)):
        kinds += [ev.kind for ev in tr.update([_obj(1.0, 0.08)], t, t, i)]
    for t in np.arange(12.0, 15.0, 0.1):
        kinds += [ev.kind for ev in tr.update([], t, t, 0)]
    assert kinds.count("new") == 1 and kinds.count("end") == 1


def test_return_within_window_reopens_the_same_alert_and_later_makes_a_new_one() -> None:
    s = AlertSettings(end_after_s=2.0, reassociate_s=30.0)
    tr = AlertTracker(s, scale=0.02, row_distance=0.15)
    keys = []

    def pass_over(t0: float) -> list[str]:
        kinds = []
        for i, t in enumerate(np.arange(t0, t0 + 3.0, 0.1)):
            for ev in tr.update([_obj(1.0, 0.08)], t, t, i):
                kinds.append(ev.kind)
                if ev.kind in ("new", "reopen"):
                    keys.append(ev.track.key)
        for t in np.arange(t0 + 3.0, t0 + 6.0, 0.1):
            kinds += [ev.kind for ev in tr.update([], t, t, 0)]
        return kinds

    assert "new" in pass_over(0.0)
    second = pass_over(10.0)  # back after 7 s < 30 s: same alert
    assert "reopen" in second and "new" not in second
    third = pass_over(100.0)  # after the window: a new pass, a new alert
    assert "new" in third
    assert keys[0] == keys[1] != keys[2]


def test_two_intruders_side_by_side_are_two_alerts_and_camera_mode_works() -> None:
    tr = AlertTracker(AlertSettings(), scale=0.02, row_distance=0.15)
    new = 0
    for i in range(60):
        t = i / 15
        objs = [_obj(1.0, 0.08, world=False), _obj(1.0, -0.08, world=False)]
        objs[1].position = np.array([-0.08, -1.0, 1.0])
        new += sum(ev.kind == "new" for ev in tr.update(objs, t, t, i))
    assert new == 2


def test_best_snapshot_prefers_objects_clear_of_the_border() -> None:
    tr = AlertTracker(AlertSettings(snapshot_every_s=0.0), scale=0.02, row_distance=0.15)
    tr.update([_obj(1.0, 0.08, border=True, bbox=(0, 0, 80, 40), score=0.99)], 0.0, 0.0, 0)
    tr.update([_obj(1.0, 0.08, border=True, bbox=(0, 0, 80, 40), score=0.99)], 0.1, 0.1, 1)
    tr.update([_obj(1.0, 0.08, border=False, bbox=(50, 50, 30, 15), score=0.8)], 0.2, 0.2, 2)
    (track,) = tr.active
    assert track.best_frame == 2 and not track.best_intruder.touches_border


def test_event_bus_threads_async_replay_and_slow_subscribers() -> None:
    bus = EventBus(ring=50, subscriber_queue=5)
    slow = bus.subscribe(["alert"])
    frames = bus.subscribe(["frame"])
    for i in range(20):
        bus.publish("alert.new", {"i": i})
    bus.publish("frame", {"f": 1}, replay=False)
    got = slow.drain()
    assert [e.data["i"] for e in got] == [15, 16, 17, 18, 19] and slow.dropped == 15  # oldest dropped
    assert [e.type for e in frames.drain()] == ["frame"]
    late = bus.subscribe(["alert"], after_id=got[-2].id)
    assert [e.data["i"] for e in late.drain()] == [19]  # Last-Event-ID replay from the ring
    assert all(e.type != "frame" for e in bus.recent())  # frames are not kept for replay

    async def consume() -> list[int]:
        sub = bus.subscribe(["alert.update"], loop=asyncio.get_running_loop())
        threading.Thread(target=lambda: [bus.publish("alert.update", {"i": k}) for k in range(3)]).start()
        out = []
        while len(out) < 3:
            ev = await sub.aget(timeout=5)
            assert ev is not None
            out.append(ev.data["i"])
        sub.close()
        return out

    assert asyncio.run(consume()) == [0, 1, 2]
    for s in (slow, frames, late):
        s.close()
    assert bus.subscribers == 0


def test_metrics_render_prometheus_text() -> None:
    m = Registry()
    c = m.counter("gcs_test_total", "a counter")
    h = m.histogram("gcs_test_seconds", "a histogram", (0.01, 0.1))
    m.gauge("gcs_test_gauge", "computed", lambda: 3.0)
    c.inc(vehicle="uav1")
    c.inc(2, vehicle="uav1")
    for v in (0.005, 0.05, 0.5):
        h.observe(v)
    text = m.render()
    assert 'gcs_test_total{vehicle="uav1"} 3' in text
    assert 'gcs_test_seconds_bucket{le="0.01"} 1' in text and 'gcs_test_seconds_bucket{le="+Inf"} 3' in text
    assert "gcs_test_seconds_count 3" in text and "gcs_test_gauge 3" in text
    assert h.quantile(0.5) == 0.05


def test_seen_leaving_then_entering_cut_by_the_border_is_one_alert() -> None:
    """The SIGKILL-restart duplicate (issue 15): a truck first seen only as it leaves the image
    (cut by the border: centres biased towards its far end), then, on the next pass, entering
    from the other side (biased the other way, up to its length apart) -- one alert."""
    tr = AlertTracker(AlertSettings(end_after_s=5.0), scale=0.02, row_distance=0.15)
    kinds: list[str] = []
    t = 0.0
    for i, n in enumerate(np.linspace(3.15, 3.19, 6)):  # leaving: the visible part shrinks to its north end
        t = i / 15
        kinds += [ev.kind for ev in tr.update([_obj(n, 0.09, "truck", border=True)], t, t, i)]
    for k in range(1, 120):  # 8 s out of view
        kinds += [ev.kind for ev in tr.update([], t + k / 15, t + k / 15, 0)]
    t0 = t + 8.0
    entering = [*np.linspace(3.02, 3.07, 8), *[3.1] * 10]  # cut by the top border, then whole
    for i, n in enumerate(entering):
        obj = _obj(float(n), 0.09, "truck", border=i < 8)
        kinds += [ev.kind for ev in tr.update([obj], t0 + i / 15, t0 + i / 15, 200 + i)]
    assert kinds.count("new") == 1 and kinds.count("reopen") == 1, kinds
    (track,) = tr.active
    assert abs(track.world_pos[0] - 3.1) < 0.01  # the whole view replaced the cut ones


def test_a_blob_reported_now_and_then_at_one_place_is_no_alert() -> None:
    """The RTL false alerts (issue 20): a hose seen from 1.58 m makes a 1-2 px blob in one frame
    of 5-12 at the same place; two such frames within confirm_window_s made an alert. A real
    intruder, detected in consecutive frames with a frame missed now and then, still does."""
    tr = AlertTracker(AlertSettings(), scale=0.02, row_distance=0.15)
    kinds = []
    for i in range(60):  # 4 s at 15 fps: a blob every 6th frame
        objs = [_obj(1.78, 0.45, "person")] if i % 6 == 0 else []
        kinds += [ev.kind for ev in tr.update(objs, i / 15, i / 15, i)]
    assert "new" not in kinds
    kinds = []
    for i in range(60, 75):  # a person in view: missed in one frame of three
        objs = [_obj(2.15, 0.49, "person")] if i % 3 else []
        kinds += [ev.kind for ev in tr.update(objs, i / 15, i / 15, i)]
    assert kinds.count("new") == 1
