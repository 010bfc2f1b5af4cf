"""Alert tracking: one alert per intruder per pass, however many frames it is seen in.

Each in-right-of-way object of a frame (:class:`~gcs.detect.types.Intruder`) is associated
with a track by greedy nearest-neighbour assignment inside a gate:

- **world mode** (the frame has a pose): horizontal distance between the object's footprint
  centre in the world frame and the track's -- the nearer of its position estimate and its
  last observation (frame-to-frame continuity); the gate is ``0.75 x`` the larger footprint
  length (an object coming into view grows from the border, its centre moves by up to half
  its length) plus an allowance for moving objects;
- **camera mode** (no pose): 3D distance of the centroids in the camera frame, with a gate
  that also grows with the time since the track was last seen (the aircraft moves).

A track becomes an alert once it has ``confirm_frames`` observations within
``confirm_window_s``, seen in consecutive processed frames with at most
:data:`TENTATIVE_MAX_MISSES` frame missed in between (single-frame noise never raises an alert,
nor does a blob that the detector reports now and then at one place: see the constant). It *ends* when unseen for
``end_after_s``; an ended track that is seen again within ``reassociate_s`` and
``reassociate_m`` (world mode) re-opens the same alert.

The position estimate weighs each footprint centre by how much of the object it saw: a
footprint cut by the image border is biased towards the visible part by up to half the
object's length, a whole one only by depth noise, so border-cut centres count
:data:`BORDER_WEIGHT` of a whole one and the first whole view replaces an estimate made of
cut ones. (A plain running mean let the cut views of one pass -- an object leaving the image
-- and of the next -- the object entering it from the other side -- differ by up to the
object's length: the second frame of the new pass then fell outside the gate and made a
second alert, as after a ground-station restart with an intruder half in view.)
The tracker is pure: it returns
:class:`TrackEvent` s and does no I/O; :mod:`gcs.alerts.service` stores and publishes them.
"""

from __future__ import annotations

import uuid
from dataclasses import dataclass, field
from typing import Any, Literal

import numpy as np

from gcs.config import AlertSettings
from gcs.detect.types import Intruder

__all__ = ["AlertTracker", "Track", "TrackEvent"]

#: Objects may move (a car driving through the right-of-way): allowance in full-scale m/s.
MOVING_OBJECT_MPS = 3.0
#: Processed frames a tentative track may go unseen before it is dropped. An intruder in view is
#: detected in nearly every frame (per-frame sensitivity 94-99 % on the simulated flights, all
#: phases), so two misses in a row are rare (< 1 %); the false alerts of RTL (issue 20: hoses seen
#: from 1.58 m, where the depth noise reaches the smallest intruder height and blobs are 1-2 px)
#: came from blobs reported in one frame of 5-12 at the same place, and confirmed because two such
#: frames fell within ``confirm_window_s``.
TENTATIVE_MAX_MISSES = 1
#: Weight of a border-cut footprint centre in the position estimate, relative to a whole one:
#: its bias is up to half the object's length (9 cm for a 1:50 truck) against a few mm of depth
#: noise for a whole footprint, so ten cut views count as one whole view.
BORDER_WEIGHT = 0.1
#: Cap of the position estimate's weight (in whole views): the newest ~20 views dominate, so a
#: slowly moving object stays followed.
MAX_POSITION_WEIGHT = 20.0


@dataclass
class Track:
    """One intruder followed over frames (becomes an alert when confirmed).

    Times: ``first_t``/``last_t`` sensor seconds (for the tracking logic), ``first_wall``/
    ``last_wall`` Unix seconds of reception (what operators see).
    """

    key: str
    first_t: float
    last_t: float
    first_wall: float
    last_wall: float
    camera_pos: np.ndarray
    world_pos: np.ndarray | None
    length: float
    hits: int = 1
    confirmed: bool = False
    ended: bool = False
    alert_id: int | None = None
    class_votes: dict[str, float] = field(default_factory=dict)
    score_max: float = 0.0
    score_sum: float = 0.0
    best_quality: float = -1.0
    best_t: float = -np.inf
    last_intruder: Intruder | None = None
    best_intruder: Intruder | None = None
    best_frame: int = -1
    last_frame: int = -1
    last_update_t: float = -np.inf
    last_obs_t: float = -np.inf
    distance_min: float | None = None
    recent_hits: list[float] = field(default_factory=list)
    last_world: np.ndarray | None = None  # footprint centre of the last observation, world frame
    misses: int = 0  # processed frames in a row without an observation (tentative tracks)
    position_weight: float = 0.0  # weight of ``world_pos`` in whole views (see the module doc)
    whole_seen: bool = False  # has ``world_pos`` a view of the whole object in it
    #: the evidence of ``best_intruder``: the image its box was measured on and the pipe /
    #: right-of-way overlay of that frame (set by the station, which owns the frames; the
    #: tracker never reads it). Dropped once the snapshot is handed to the writer.
    best_image: Any = None
    best_image_of: Intruder | None = None  # the observation ``best_image`` belongs to

    @property
    def class_name(self) -> str:
        if not self.class_votes:
            return "unknown"
        return max(self.class_votes.items(), key=lambda kv: kv[1])[0]

    @property
    def score_mean(self) -> float:
        return self.score_sum / max(self.hits, 1)


@dataclass
class TrackEvent:
    """What happened to a track in a frame: ``new`` (confirmed: create the alert), ``update``
    (observed again; ``observe``/``snapshot`` say whether to sample an observation row and
    replace the best snapshot), ``end`` (unseen for ``end_after_s``), ``reopen`` (an ended
    alert seen again)."""

    kind: Literal["new", "update", "end", "reopen"]
    track: Track
    intruder: Intruder | None = None
    observe: bool = False
    snapshot: bool = False
    publish: bool = True


def snapshot_quality(obj: Intruder) -> float:
    """Best-snapshot score: confidence x sqrt(box area); objects cut by the border rank below."""
    q = float(obj.score) * float(np.sqrt(max(obj.bbox[2] * obj.bbox[3], 1)))
    return q if not obj.touches_border else 0.01 * q


class AlertTracker:
    """Tracks of one vehicle's flight. ``scale`` (model/full) scales the moving allowance;
    ``row_distance`` gives the default re-association gate."""

    def __init__(self, settings: AlertSettings | None = None, key_prefix: str = "", scale: float = 1.0,
                 row_distance: float = 0.15):
        self.settings = settings or AlertSettings()
        self.key_prefix = key_prefix
        self.scale = scale
        self.reassociate_m = self.settings.reassociate_m or 2.0 * row_distance
        self.tracks: list[Track] = []

    # -------------------------------------------------------------- restore
    def restore(self, track: Track) -> None:
        """Add a track loaded from storage (after a restart): confirmed, ended until seen again."""
        track.confirmed = True
        track.ended = True
        if track.world_pos is not None:
            track.last_world = track.world_pos
            track.position_weight = max(track.position_weight, min(float(track.hits), MAX_POSITION_WEIGHT))
            track.whole_seen = True  # what was reported: a later whole view refines it, never replaces it
        self.tracks.append(track)

    # --------------------------------------------------------------- update
    def _gate(self, tr: Track, obj: Intruder, dt: float, world: bool) -> float:
        length = max(tr.length, float(max(obj.size[0], obj.size[1])))
        moving = MOVING_OBJECT_MPS * self.scale * max(dt, 0.0)
        if world:
            return 0.75 * length + moving
        # camera frame: the aircraft moves too; allow the right-of-way width per second
        return 0.75 * length + moving + self.reassociate_m * 0.5 * max(dt, 0.0)

    @staticmethod
    def _distance(tr: Track, obj: Intruder, world: bool) -> float:
        """World mode: horizontal metres from the object's footprint centre to the nearer of the
        track's position estimate and its last observation; camera mode: 3D centroid distance."""
        if world and tr.world_pos is not None and obj.world_position is not None:
            refs = [tr.world_pos] if tr.last_world is None else [tr.world_pos, tr.last_world]
            return min(float(np.hypot(*(r[:2] - obj.world_position[:2]))) for r in refs)
        return float(np.linalg.norm(tr.camera_pos - obj.position))

    @staticmethod
    def _update_position(tr: Track, obj: Intruder) -> None:
        """Fold the object's footprint centre into the track's weighted estimate (module doc)."""
        if obj.world_position is None:
            return
        w_pos = np.asarray(obj.world_position, dtype=np.float64)
        tr.last_world = w_pos
        whole = not obj.touches_border
        if tr.world_pos is None or (whole and not tr.whole_seen):
            tr.world_pos, tr.position_weight, tr.whole_seen = w_pos, (1.0 if whole else BORDER_WEIGHT), whole
            return
        w = 1.0 if whole else BORDER_WEIGHT
        tr.position_weight = min(tr.position_weight + w, MAX_POSITION_WEIGHT)
        tr.world_pos = tr.world_pos + (w_pos - tr.world_pos) * (w / tr.position_weight)

    def update(self, objects: list[Intruder], t: float, wall: float, frame: int) -> list[TrackEvent]:
        """Associate this frame's intruders (in the right-of-way); returns the track events."""
        s = self.settings
        events: list[TrackEvent] = []
        live = [tr for tr in self.tracks if not tr.ended]
        ended = [tr for tr in self.tracks if tr.ended and t - tr.last_t <= s.reassociate_s]
        pairs: list[tuple[float, int, int]] = []
        for j, obj in enumerate(objects):
            world = obj.world_position is not None
            for i, tr in enumerate(live):
                w = world and tr.world_pos is not None
                d = self._distance(tr, obj, w)
                if d <= self._gate(tr, obj, t - tr.last_t, w):
                    pairs.append((d, i, j))
        pairs.sort()
        used_t: set[int] = set()
        used_o: set[int] = set()
        for _, i, j in pairs:
            if i in used_t or j in used_o:
                continue
            used_t.add(i)
            used_o.add(j)
            events.extend(self._observe(live[i], objects[j], t, wall, frame))
        for i, tr in enumerate(live):
            if i not in used_t and not tr.confirmed:
                tr.misses += 1
        for j, obj in enumerate(objects):
            if j in used_o:
                continue
            # an ended alert seen again (world frame only: camera positions of the past mean nothing)
            best: tuple[float, Track] | None = None
            if obj.world_position is not None:
                for tr in ended:
                    if tr.world_pos is None:
                        continue
                    d = self._distance(tr, obj, True)
                    gate = max(self.reassociate_m, self._gate(tr, obj, 0.0, True))
                    if d <= gate and (best is None or d < best[0]):
                        best = (d, tr)
            if best is not None:
                tr = best[1]
                tr.ended = False
                ended.remove(tr)
                events.append(TrackEvent("reopen", tr, obj))
                events.extend(self._observe(tr, obj, t, wall, frame))
                continue
            tr = Track(
                key=f"{self.key_prefix}{uuid.uuid4().hex[:16]}",
                first_t=t, last_t=t, first_wall=wall, last_wall=wall,
                camera_pos=np.asarray(obj.position, dtype=np.float64), world_pos=None,
                length=float(max(obj.size[0], obj.size[1])), hits=0,
            )
            self.tracks.append(tr)
            events.extend(self._observe(tr, obj, t, wall, frame))
        events.extend(self._expire(t))
        return events

    def _observe(self, tr: Track, obj: Intruder, t: float, wall: float, frame: int) -> list[TrackEvent]:
        s = self.settings
        tr.hits += 1
        tr.misses = 0
        tr.last_t, tr.last_wall, tr.last_frame = t, wall, frame
        tr.camera_pos = np.asarray(obj.position, dtype=np.float64)
        self._update_position(tr, obj)
        tr.length = max(tr.length, float(max(obj.size[0], obj.size[1])))
        tr.class_votes[obj.class_name] = tr.class_votes.get(obj.class_name, 0.0) + float(obj.score)
        tr.score_max = max(tr.score_max, float(obj.score))
        tr.score_sum += float(obj.score)
        if obj.distance_to_pipeline is not None:
            tr.distance_min = (obj.distance_to_pipeline if tr.distance_min is None
                               else min(tr.distance_min, obj.distance_to_pipeline))
        tr.last_intruder = obj
        q = snapshot_quality(obj)
        better = q > tr.best_quality * 1.1
        if better and (t - tr.best_t >= s.snapshot_every_s or tr.best_intruder is None
                       or (tr.best_intruder.touches_border and not obj.touches_border)):
            tr.best_quality, tr.best_t, tr.best_intruder, tr.best_frame = q, t, obj, frame
            snap = True
        else:
            snap = False
        if not tr.confirmed:
            tr.recent_hits = [h for h in tr.recent_hits if t - h <= s.confirm_window_s] + [t]
            if len(tr.recent_hits) >= s.confirm_frames:
                tr.confirmed = True
                tr.last_update_t = t
                tr.last_obs_t = t
                return [TrackEvent("new", tr, obj, observe=True, snapshot=tr.best_intruder is not None)]
            return []
        observe = t - tr.last_obs_t >= s.observation_every_s
        if observe:
            tr.last_obs_t = t
        publish = t - tr.last_update_t >= s.update_every_s or snap
        if publish:
            tr.last_update_t = t
        if not (observe or publish or snap):
            return []
        return [TrackEvent("update", tr, obj, observe=observe, snapshot=snap, publish=publish)]

    def _expire(self, t: float) -> list[TrackEvent]:
        s = self.settings
        out: list[TrackEvent] = []
        keep: list[Track] = []
        for tr in self.tracks:
            age = t - tr.last_t
            if not tr.confirmed:
                if age <= s.confirm_window_s and tr.misses <= TENTATIVE_MAX_MISSES:
                    keep.append(tr)
                continue
            if not tr.ended and age > s.end_after_s:
                tr.ended = True
                out.append(TrackEvent("end", tr))
            if tr.ended and age > s.reassociate_s:
                continue
            keep.append(tr)
        self.tracks = keep
        return out

    def tick(self, t: float) -> list[TrackEvent]:
        """Expire tracks without a new frame (the vehicle went silent)."""
        return self._expire(t)

    def end_all(self) -> list[TrackEvent]:
        """End every live confirmed track (flight over / shutdown)."""
        out = []
        for tr in self.tracks:
            if tr.confirmed and not tr.ended:
                tr.ended = True
                out.append(TrackEvent("end", tr))
        return out

    @property
    def active(self) -> list[Track]:
        return [tr for tr in self.tracks if tr.confirmed and not tr.ended]
