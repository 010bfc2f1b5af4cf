"""Training end to end on the bright-square problem, resuming, and bad input."""

from __future__ import annotations

import json

import cv2
import numpy as np
import pytest

from gcs.classify.cascade import Cascade, CascadeFormatError
from gcs.classify.cli import train_main
from gcs.classify.train import SampleError, TrainParams, load_negative_images, load_positives, train_cascade

from .conftest import H, W, clutter_images, noise, square_windows


def test_trained_xml_detects_the_square(square_cascade):
    path, report = square_cascade
    assert report.stages and len(report.cascade.stages) >= 2
    assert all(s.hit_rate >= 0.995 for s in report.stages)
    assert all(s.false_alarm <= 0.5 or s.weak == 100 for s in report.stages)
    cc = cv2.CascadeClassifier(str(path))
    assert not cc.empty() and tuple(cc.getOriginalWindowSize()) == (W, H)
    rng = np.random.default_rng(11)
    found = fp = 0
    for _ in range(10):
        img = clutter_images(rng, 1, 80, 100)[0].astype(np.int32)
        x, y = int(rng.integers(10, 70)), int(rng.integers(10, 50))
        img[y : y + 9, x : x + 9] += 100
        img = np.clip(img, 0, 255).astype(np.uint8)
        dets = cc.detectMultiScale(img, scaleFactor=1.1, minNeighbors=2)
        hit = [d for d in dets if d[0] <= x + 4.5 <= d[0] + d[2] and d[1] <= y + 4.5 <= d[1] + d[3]]
        found += bool(hit)
        fp += len(dets) - len(hit)
    assert found >= 9
    assert fp <= 30  # under 3 false detections per cluttered 100x80 image


def test_resume_gives_the_same_cascade(tmp_path):
    rng = np.random.default_rng(2)
    pos, neg = square_windows(rng, 200), clutter_images(rng, 8)
    params = TrainParams(width=W, height=H, num_stages=3, num_pos=150, num_neg=150, max_features=800, seed=1,
                         min_acceptance=1e-9)
    full = train_cascade(pos, neg, params, work_dir=tmp_path / "a", out=tmp_path / "a.xml", progress=False)
    # interrupted after stage 1: drop the later stage files and resume
    wd = tmp_path / "b"
    train_cascade(pos, neg, params, work_dir=wd, progress=False)
    for p in sorted(wd.glob("stage_*.json"))[1:]:
        p.unlink()
    (wd / "done.json").unlink()
    resumed = train_cascade(pos, neg, params, work_dir=wd, out=tmp_path / "b.xml", progress=False)
    assert (tmp_path / "a.xml").read_text() == (tmp_path / "b.xml").read_text()
    assert len(resumed.cascade.stages) == len(full.cascade.stages) == 3
    # another training in the same work dir is refused
    other = TrainParams(width=W, height=H, num_stages=4, num_pos=150, num_neg=150, max_features=800, seed=1)
    with pytest.raises(SampleError, match="other parameters"):
        train_cascade(pos, neg, other, work_dir=wd, progress=False)
    assert json.loads((wd / "params.json").read_text())["params"]["num_stages"] == 3


def test_bad_inputs_give_clear_errors(tmp_path, capsys):
    rng = np.random.default_rng(3)
    empty = tmp_path / "empty"
    empty.mkdir()
    with pytest.raises(SampleError, match="no positive samples"):
        load_positives(empty, W, H)
    with pytest.raises(SampleError, match="not found"):
        load_positives(tmp_path / "missing", W, H)
    bad = tmp_path / "bad"
    bad.mkdir()
    (bad / "a.png").write_bytes(b"not an image")
    with pytest.raises(SampleError, match=r"a\.png: not a readable image"):
        load_positives(bad, W, H)
    small = tmp_path / "small"
    small.mkdir()
    cv2.imwrite(str(small / "s.png"), noise(rng, 10, 10))
    with pytest.raises(SampleError, match="smaller than the 16x16 window"):
        load_negative_images(small, W, H)
    with pytest.raises(SampleError, match="no positive samples"):
        train_cascade(np.zeros((0, H, W), np.uint8), [noise(rng, 40, 40)], TrainParams(width=W, height=H))
    with pytest.raises(SampleError, match="too flat"):
        train_cascade(np.full((5, H, W), 128, np.uint8), [noise(rng, 40, 40)], TrainParams(width=W, height=H))
    with pytest.raises(SampleError, match="larger than the"):
        train_cascade(square_windows(rng, 20), [noise(rng, 8, 8)], TrainParams(width=W, height=H))
    # the command line reports one line and exits 1
    pos = tmp_path / "pos"
    pos.mkdir()
    for i, w in enumerate(square_windows(rng, 5)):
        cv2.imwrite(str(pos / f"{i}.png"), w)
    rc = train_main(["--pos", str(pos), "--neg", str(small), "--out", str(tmp_path / "m.xml"), "--size", "16x16"])
    err = capsys.readouterr().err
    assert rc == 1 and "smaller than the 16x16 window" in err and "Traceback" not in err
    rc = train_main(["--pos", str(empty), "--neg", str(small), "--out", str(tmp_path / "m.xml"), "--size", "16x16"])
    assert rc == 1 and "no positive samples" in capsys.readouterr().err
    (tmp_path / "x.xml").write_text("<opencv_storage><cascade><stageType>BOOST</stageType></cascade>")
    with pytest.raises(CascadeFormatError):
        Cascade.read_xml(tmp_path / "x.xml")
    with pytest.raises(CascadeFormatError, match="not found"):
        Cascade.read_xml(tmp_path / "nope.xml")


def test_cli_trains_from_image_dirs(tmp_path, capsys):
    rng = np.random.default_rng(4)
    pos, neg = tmp_path / "pos", tmp_path / "neg"
    pos.mkdir()
    neg.mkdir()
    for i, w in enumerate(square_windows(rng, 120)):
        cv2.imwrite(str(pos / f"{i:03d}.png"), w)
    for i, img in enumerate(clutter_images(rng, 6)):
        cv2.imwrite(str(neg / f"{i}.png"), img)
    out = tmp_path / "cli.xml"
    rc = train_main(["--pos", str(pos), "--neg", str(neg), "--out", str(out), "--size", "16x16", "--stages", "2",
                     "--num-pos", "100", "--num-neg", "100", "--max-features", "500", "--min-acceptance", "1e-9",
                     "--quiet"])
    assert rc == 0, capsys.readouterr().err
    assert "2 stages" in capsys.readouterr().out
    assert not cv2.CascadeClassifier(str(out)).empty()
