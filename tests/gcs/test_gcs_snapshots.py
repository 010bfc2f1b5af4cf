"""Alert evidence (issue 20 item 2): the snapshot is the image the box was measured on, with the
pipe and right-of-way drawn; the thumbnail is cropped from the full-resolution frame."""

from __future__ import annotations

import time
from pathlib import Path

import cv2
import numpy as np
from gcs_synthetic import SyntheticWorld
from sqlalchemy import select
from sqlalchemy.orm import Session

from gcs.config import AlertSettings, GCSSettings
from gcs.db.engine import make_engine, upgrade
from gcs.db.models import Alert
from gcs.db.writer import PIPE_BGR, ROW_BGR
from gcs.loadgen import Box
from gcs.station import GroundStation

COLOUR = (30, 70, 200)  # the truck's BGR


def _colour_fraction(img: np.ndarray, box: tuple[int, int, int, int], colour: tuple[int, int, int],
                     inset: int = 3) -> float:
    u, v, w, h = box
    patch = img[v + inset: v + h - inset, u + inset: u + w - inset].reshape(-1, 3).astype(int)
    return float((np.abs(patch - np.array(colour)).max(axis=1) < 40).mean()) if patch.size else 0.0


def test_snapshot_box_covers_the_object_in_the_stored_image(tmp_path: Path) -> None:
    """A replay where the object moves across the image between frames (sparse frames: it moves
    ~120 px from its best view to the frame that confirms the alert). The stored snapshot is the
    best view's image: the object fills the stored box; on the confirming frame's image the box
    would sit on empty ground."""
    world = SyntheticWorld(boxes=[Box(1.0, 0.09)])
    settings = GCSSettings(data_dir=tmp_path / "var",
                           alerts=AlertSettings(confirm_frames=2, snapshot_every_s=100.0))
    engine = make_engine(f"sqlite:///{tmp_path / 'gcs.db'}")
    upgrade(engine)
    st = GroundStation(settings, engine)
    st.writer.start()
    t0 = time.time()
    norths = [0.5, 0.75, 1.2]  # nothing in view; the truck near the top of the image; near the bottom
    frames = [world.frame("uav1", i, n, t0=t0, dt=0.5) for i, n in enumerate(norths)]
    results = [st.process(f) for f in frames]
    assert st.writer.flush()
    st.writer.stop()
    assert not results[0].intruders and len(results[1].intruders) == 1 and len(results[2].intruders) == 1
    best, last = results[1].intruders[0].bbox, results[2].intruders[0].bbox
    assert abs(best[1] - last[1]) > 60  # it moved in the image
    with Session(engine) as s:
        (a,) = s.execute(select(Alert)).scalars().all()
    assert a.frame == 1 and tuple(a.bbox) == tuple(best)
    snap = cv2.imread(str(tmp_path / "var" / a.snapshot_path))
    assert snap.shape == frames[1].rgb.shape
    assert _colour_fraction(snap, tuple(a.bbox), COLOUR) > 0.8  # the box covers the truck
    assert _colour_fraction(frames[2].rgb, tuple(a.bbox), COLOUR) < 0.2  # (not on the later image)
    # the overlay: pipe centre line and right-of-way outline drawn on it
    for colour in (PIPE_BGR, ROW_BGR):
        assert (np.abs(snap.astype(int) - np.array(colour)).max(axis=2) < 50).sum() > 50, colour
    thumb = cv2.imread(str(tmp_path / "var" / a.thumbnail_path))
    assert thumb.shape[0] == settings.alerts.thumbnail_px == thumb.shape[1]
    u, v, w, h = a.bbox
    scale = thumb.shape[0] / (3 * max(w, h))  # a crop three times the box, at full resolution
    truck_px = (np.abs(thumb.astype(int) - np.array(COLOUR)).max(axis=2) < 40).sum()
    assert truck_px > 0.6 * w * h * scale ** 2, (truck_px, w * h * scale ** 2)  # the whole truck, enlarged
