"""Evidence clips per alert: ring buffers on the frame path, encoding on a worker thread.

:class:`ClipRecorder` is fed by the ground station:

- :meth:`ClipRecorder.push` for every received frame (detection worker thread): appends the
  frame to its vehicle's :class:`~gcs.clips.ring.FrameRing` and to the clips still collecting
  their "after" part -- list appends, nothing is decoded or encoded here;
- :meth:`ClipRecorder.alert_started` when an alert is created: a clip job for the window
  ``[t_first - before_s, t_first + after_s]`` (aircraft sensor time of the alert's first
  observation), seeded with the ring's frames of the window;
- :meth:`ClipRecorder.alert_id_known` when the alert row is committed (its id names the clip's row).

A job is complete when a frame at or after the window's end arrives, or ``wait_s`` wall
seconds after the end was due (the vehicle went silent: the clip has the frames at hand).
The worker thread encodes it (:func:`~gcs.clips.encode.encode_clip`), writes
``DATA_DIR/clips/<vehicle>/<flight>/<alert key>.mp4`` and records an
:class:`~gcs.db.models.AlertClip` row. A full disk or any write error logs one line per clip
and counts ``gcs_clips_failed_total``; the alert itself is never touched (its row and
snapshot are the database writer's, committed long before).
"""

from __future__ import annotations

import collections
import logging
import os
import threading
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from sqlalchemy import Engine, select
from sqlalchemy.orm import Session

from gcs.clips.encode import CODECS, ClipInfo, encode_clip
from gcs.clips.ring import ClipFrame, FrameRing
from gcs.config import ClipSettings
from gcs.db.models import Alert, AlertClip
from gcs.metrics import Registry

__all__ = ["ClipJob", "ClipRecorder"]

log = logging.getLogger(__name__)

#: extra seconds the ring keeps beyond ``before_s``: an alert is created up to the tracker's
#: confirm window after its first observation (3 s by default), plus a margin for late frames
RING_EXTRA_S = 8.0
#: how much nicer than the process the encoder thread runs (nice values: 0 normal, 19 lowest)
ENCODER_NICENESS = 10
WRITE_BUCKETS = (0.05, 0.1, 0.2, 0.5, 1.0, 2.0, 5.0, 10.0)


@dataclass
class ClipJob:
    """One alert's clip being collected (times: aircraft sensor s; ``due_wall``: Unix s)."""

    key: str
    vehicle_id: str
    relpath: str
    t_start: float
    t_end: float
    due_wall: float
    frames: list[ClipFrame] = field(default_factory=list)
    alert_id: int | None = None
    nbytes: int = 0  # of ``frames``: bounded by ``clips.buffer_mb`` like a ring (a flood of frames)


def background_priority(niceness: int = ENCODER_NICENESS) -> None:
    """Lower the calling thread's CPU priority (Linux: a thread's own nice value): under
    contention the receiver and the detection workers run first, clips wait (they are evidence
    written seconds after the fact, not the alert itself)."""
    try:
        tid = threading.get_native_id()
        os.setpriority(os.PRIO_PROCESS, tid, min(19, os.getpriority(os.PRIO_PROCESS, tid) + niceness))
    except (AttributeError, OSError) as exc:  # not Linux, or refused: run at normal priority
        log.debug("clip encoder priority unchanged (%s)", exc)


def clip_frame(frame: Any) -> ClipFrame | None:
    """The colour image of a received frame as a ring entry (its JPEG bytes when it has them)."""
    jpeg = getattr(frame, "rgb_jpeg", None)
    rgb = getattr(frame, "rgb", None)
    if jpeg is None and rgb is None:
        return None
    return ClipFrame(float(frame.t_sensor), int(frame.frame), jpeg=bytes(jpeg) if jpeg is not None else None,
                     image=None if jpeg is not None else rgb)


class ClipRecorder:
    """Per-vehicle rings and per-alert clip jobs (module doc). ``start()`` / ``stop()``."""

    def __init__(self, settings: ClipSettings, data_dir: Path, engine: Engine, metrics: Registry | None = None,
                 on_written: Callable[[ClipJob, ClipInfo], None] | None = None,
                 retention: Callable[[], Any] | None = None, retention_interval_s: float = 3600.0) -> None:
        self.settings = settings
        self.data_dir = Path(data_dir)
        self.engine = engine
        self.on_written = on_written
        self.retention = retention
        self.retention_interval_s = float(retention_interval_s)
        self._pruned = time.monotonic() - self.retention_interval_s + min(5.0, self.retention_interval_s)
        self.rings: dict[str, FrameRing] = {}
        self._collecting: dict[str, list[ClipJob]] = collections.defaultdict(list)
        self._by_key: dict[str, ClipJob] = {}
        self._ids: dict[str, int] = {}
        self._ready: collections.deque[ClipJob] = collections.deque()
        self._cv = threading.Condition()
        self._busy = False
        self._running = False
        self._thread: threading.Thread | None = None
        m = metrics or Registry()
        self.m_written = m.counter("gcs_clips_written_total", "evidence clips written")
        self.m_failed = m.counter("gcs_clips_failed_total", "evidence clips not written, by reason")
        self.m_seconds = m.histogram("gcs_clip_write_seconds", "clip decode+encode+write time, s", WRITE_BUCKETS)
        self.m_bytes = m.counter("gcs_clip_bytes_total", "bytes of evidence clips written")
        self.last: list[ClipInfo] = []  # the most recent clips written (tests, bench)

    # ------------------------------------------------------------ lifecycle
    def start(self) -> None:
        if self._running or not self.settings.enabled:
            return
        self._running = True
        self._thread = threading.Thread(target=self._run, name="gcs-clips", daemon=True)
        self._thread.start()

    def stop(self, timeout: float = 30.0) -> None:
        """Write every clip still collecting with the frames at hand, then stop."""
        if not self._running:
            return
        self.flush_collecting()
        with self._cv:
            self._running = False
            self._cv.notify_all()
        if self._thread is not None:
            self._thread.join(timeout)
            self._thread = None

    def idle(self, timeout: float = 30.0) -> bool:
        """Wait until no clip is waiting for the encoder (tests); True on success."""
        deadline = time.monotonic() + timeout
        with self._cv:
            while self._ready or self._busy:
                left = deadline - time.monotonic()
                if left <= 0:
                    return False
                self._cv.wait(left)
        return True

    # ------------------------------------------------------------ frame path
    def push(self, vehicle_id: str, frame: Any) -> None:
        """A received frame (detection worker thread; list appends only)."""
        if not self.settings.enabled:
            return
        cf = clip_frame(frame)
        if cf is None:
            return
        ring = self.rings.get(vehicle_id)
        if ring is None:
            span = self.settings.before_s + RING_EXTRA_S
            ring = self.rings.setdefault(vehicle_id, FrameRing(int(self.settings.buffer_mb * 1e6), span))
        ring.push(cf)
        jobs = self._collecting.get(vehicle_id)
        if not jobs:
            return
        with self._cv:
            cap = self.settings.buffer_mb * 1e6
            for job in list(jobs):
                if job.t_start <= cf.t <= job.t_end and (not job.frames or cf.t > job.frames[-1].t) \
                        and job.nbytes + cf.nbytes <= cap:
                    job.frames.append(cf)
                    job.nbytes += cf.nbytes
                if cf.t >= job.t_end:
                    self._complete(job)

    def alert_started(self, vehicle_id: str, key: str, relpath: str, t_first: float) -> None:
        """An alert was created: collect its clip (``relpath`` without suffix, under the data dir)."""
        s = self.settings
        if not s.enabled or key in self._by_key:
            return
        t_start, t_end = t_first - s.before_s, t_first + s.after_s
        ring = self.rings.get(vehicle_id)
        seed = ring.since(t_start) if ring is not None else []
        seed = [f for f in seed if f.t <= t_end]
        job = ClipJob(key, vehicle_id, relpath + CODECS[s.codec][1], t_start, t_end,
                      due_wall=time.time() + max(0.0, t_end - (seed[-1].t if seed else t_first)) + s.wait_s,
                      frames=seed, alert_id=self._ids.pop(key, None), nbytes=sum(f.nbytes for f in seed))
        with self._cv:
            self._by_key[key] = job
            if seed and seed[-1].t >= t_end:
                self._complete(job)
            else:
                self._collecting[vehicle_id].append(job)

    def alert_id_known(self, key: str, alert_id: int) -> None:
        """The alert row was committed (writer thread)."""
        with self._cv:
            job = self._by_key.get(key)
            if job is not None:
                job.alert_id = alert_id
            elif len(self._ids) < 10000:
                self._ids[key] = alert_id

    def tick(self, now: float | None = None) -> None:
        """Complete the clips whose vehicle went silent (``wait_s`` after the window was due)."""
        now = time.time() if now is None else now
        with self._cv:
            for jobs in list(self._collecting.values()):
                for job in list(jobs):
                    if now >= job.due_wall:
                        self._complete(job)

    def flush_collecting(self) -> None:
        """Complete every clip still collecting (shutdown, end of a replay)."""
        with self._cv:
            for jobs in list(self._collecting.values()):
                for job in list(jobs):
                    self._complete(job)

    def _complete(self, job: ClipJob) -> None:
        """Hand a job to the encoder (caller holds ``_cv``)."""
        jobs = self._collecting.get(job.vehicle_id)
        if jobs is not None and job in jobs:
            jobs.remove(job)
        if len(self._ready) >= self.settings.queue:
            dropped = self._ready.popleft()
            self._by_key.pop(dropped.key, None)
            self.m_failed.inc(reason="queue")
            log.error("alert %s: clip skipped (%d clips waiting for the encoder)", dropped.key, len(self._ready))
        self._ready.append(job)
        self._cv.notify_all()

    # -------------------------------------------------------------- encoder
    def _run(self) -> None:
        background_priority()
        while True:
            with self._cv:
                while self._running and not self._ready:
                    self._cv.wait(0.5)
                    if not self._ready and self._running:
                        self._maybe_prune()
                if not self._ready:
                    return
                job = self._ready.popleft()
                self._busy = True
            try:
                self._write(job)
            except Exception:  # noqa: BLE001 - one bad clip never stops the recorder
                log.exception("alert %s: clip failed", job.key)
                self.m_failed.inc(reason="error")
            finally:
                with self._cv:
                    self._by_key.pop(job.key, None)
                    self._busy = False
                    self._cv.notify_all()

    def _maybe_prune(self) -> None:
        """Clip retention (:func:`gcs.clips.retention.prune_clips`) every ``retention_interval_s``
        (caller holds ``_cv``; the lock is released while it runs)."""
        if self.retention is None or time.monotonic() - self._pruned < self.retention_interval_s:
            return
        self._pruned = time.monotonic()
        self._cv.release()
        try:
            self.retention()
        except Exception as exc:  # noqa: BLE001 - retention must not stop the recorder
            log.error("clip retention failed: %s", str(exc).splitlines()[0][:200])
        finally:
            self._cv.acquire()

    def _write(self, job: ClipJob) -> None:
        path = self.data_dir / job.relpath
        try:
            info = encode_clip(job.frames, path, self.settings.codec, self.settings.crf, self.settings.preset)
        except ValueError as exc:
            self.m_failed.inc(reason="no_frames")
            log.warning("alert %s: no clip (%s)", job.key, exc)
            return
        except OSError as exc:
            self.m_failed.inc(reason="disk")
            log.error("alert %s: clip not stored (%s); the alert is kept without it", job.key, exc)
            return
        self.m_written.inc()
        self.m_seconds.observe(info.encode_ms / 1e3)
        self.m_bytes.inc(info.bytes)
        self.last = (self.last + [info])[-100:]
        self._record(job, info)
        log.info("alert %s: clip %s (%d frames, %.1f s, %.0f kB, %.0f ms)", job.key, job.relpath, info.frames,
                 info.t_end - info.t_start, info.bytes / 1e3, info.encode_ms)
        if self.on_written is not None:
            self.on_written(job, info)

    def _record(self, job: ClipJob, info: ClipInfo) -> None:
        """The clip's row; with the database down the file stays and the error is logged once."""
        row = {"path": job.relpath, "codec": info.codec, "frames": info.frames, "t_start": info.t_start,
               "t_end": info.t_end, "window_start": job.t_start, "window_end": job.t_end, "width": info.width,
               "height": info.height, "bytes": info.bytes, "encode_ms": info.encode_ms, "created_at": time.time()}
        try:
            with Session(self.engine) as s, s.begin():
                alert_id = job.alert_id
                if alert_id is None:
                    alert_id = s.execute(select(Alert.id).where(Alert.key == job.key)).scalar()
                if alert_id is None:
                    raise LookupError("its alert is not in the database yet")
                job.alert_id = alert_id
                existing = s.execute(select(AlertClip).where(AlertClip.alert_id == alert_id)).scalar()
                if existing is None:
                    s.add(AlertClip(alert_id=alert_id, **row))
                else:
                    for k, v in row.items():
                        setattr(existing, k, v)
        except Exception as exc:  # noqa: BLE001 - the file is kept; retention sweeps it if never named
            self.m_failed.inc(reason="db")
            log.error("alert %s: clip written but not recorded (%s)", job.key, str(exc).splitlines()[0][:200])
