"""The shipped cascades at run time: loading, the blank-region probe, accuracy, the eval CLI."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from gcs.classify import classify_roi
from gcs.classify.classes import CLASS_NAMES, CLASS_SPECS
from gcs.classify.data import render_scene_rois
from gcs.classify.runtime import ClassModel, RoiClassifier, shipped_cascades

SHIPPED = [name for name in CLASS_NAMES if (Path(__file__).resolve().parents[2] / "gcs" / "models" / f"{name}.xml").is_file()]


def test_shipped_models_load_with_their_windows():
    assert set(SHIPPED) == set(CLASS_NAMES)  # all four ship (gcs/models/README.md)
    for name in SHIPPED:
        spec = CLASS_SPECS[name]
        m = ClassModel.load(spec)
        assert tuple(m.cascade.getOriginalWindowSize()) == (spec.crop.width, spec.crop.height), name
    assert set(shipped_cascades().models) == set(SHIPPED)


def test_blank_and_bad_regions():
    # gcs.detect probes the cascades with a black 24x24 region when it loads them
    assert classify_roi(np.zeros((24, 24, 3), np.uint8)) == []
    assert classify_roi(np.full((40, 70, 3), 128, np.uint8)) == []
    with pytest.raises(ValueError):
        classify_roi(np.zeros((24, 24, 3), np.float32))
    with pytest.raises(ValueError):
        classify_roi(np.zeros((20, 30, 3), np.uint8), mask=np.ones((5, 5), bool))


def test_missing_models_are_reported(tmp_path):
    with pytest.raises(FileNotFoundError, match="make models"):
        RoiClassifier.load(tmp_path)


@pytest.fixture(scope="module")
def regions():
    """Fresh renders (a seed the training data never used): two scenes, ~40 regions."""
    return [r for i in range(2) for r in render_scene_rois(987654, i)]


def test_rendered_regions_are_classified(regions):
    clf = shipped_cascades()
    right = wrong_fires = n_pos = n_neg = 0
    for r in regions:
        out = clf.classify(r.bgr, r.mask)
        fired = {c for c, _ in out}
        if r.kind in clf.models:
            n_pos += 1
            right += r.kind in fired
            wrong_fires += len(fired - {r.kind})
        elif r.kind not in CLASS_NAMES:
            n_neg += 1
            wrong_fires += len(fired)
        assert all(0.5 <= s <= 1.0 for _, s in out)
    assert n_pos >= 15 and n_neg >= 10
    assert right >= 0.9 * n_pos
    assert wrong_fires <= 0.1 * (n_pos + n_neg)


def test_eval_cli_region_and_detection_modes(regions, tmp_path, capsys):
    import json

    import cv2

    from gcs.classify.cli import eval_main
    from gcs.classify.data import write_roi_set

    d = write_roi_set(tmp_path / "test", regions)
    out = tmp_path / "car.json"
    assert eval_main([str(CLASS_SPECS["car"].model_path), "--test", str(d), "--json", str(out)]) == 0
    text = capsys.readouterr().out
    assert "sensitivity" in text and "ROC" in text
    res = json.loads(out.read_text())
    assert res["mode"] == "regions" and res["positives"] >= 4 and len(res["roc"]) == 10
    fullbody = Path(cv2.data.haarcascades) / "haarcascade_fullbody.xml"
    assert eval_main([str(fullbody), "--test", str(d), "--detect", "person"]) == 0
    assert "minNeighbors" in capsys.readouterr().out
    assert eval_main([str(tmp_path / "none.xml"), "--test", str(d)]) == 1
    assert "cascade not found" in capsys.readouterr().err


def test_size_prior_gates_the_classes(regions):
    """A class is consulted only for objects in its pixel size range (scaled with size_scale)."""
    clf = shipped_cascades()
    people = [r for r in regions if r.kind == "person"]
    assert people
    assert sum("person" in dict(clf.classify(r.bgr, r.mask)) for r in people) >= 0.9 * len(people)
    far = RoiClassifier(clf.models, clf.min_hits, size_scale=10.0)  # as if flown 10x lower
    assert not any("person" in dict(far.classify(r.bgr, r.mask)) for r in people)
