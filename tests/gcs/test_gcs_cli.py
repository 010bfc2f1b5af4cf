"""``python -m gcs detect`` / ``evaluate`` on a simulated flight, ``serve`` options and settings."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from gcs.config import load_settings
from gcs.detect.cli import detect_main, evaluate_main
from gcs.detect.evaluate import evaluate_flight


def test_detect_then_evaluate_a_simulated_flight(sim_flight: Path, tmp_path: Path, capsys) -> None:  # noqa: ANN001
    out = tmp_path / "i.jsonl"
    assert detect_main([str(sim_flight), "--out", str(out), "-q"]) == 0  # onboard perception, then ours
    lines = [json.loads(x) for x in out.read_text().splitlines()]
    assert len(lines) == 60
    for d in lines:  # the spec's line
        assert set(d) >= {"frame", "ms", "intruders"}
        for o in d["intruders"]:
            assert set(o) >= {"class", "score", "bbox", "position", "distance_to_pipeline"}
            assert len(o["bbox"]) == 4 and len(o["position"]) == 3 and o["in_row"] is True
    ev = evaluate_flight(sim_flight, out)
    assert ev.tp + ev.fn >= 20 and ev.tn + ev.fp >= 15
    assert ev.sensitivity >= 0.9 and ev.specificity >= 0.9, ev.to_json()
    assert ev.class_accuracy >= 0.85, ev.to_json()
    assert ev.duplicated == 0 and ev.exactly_one >= ev.intruders - 1
    assert evaluate_main([str(sim_flight), str(out)]) == 0
    report = capsys.readouterr().out
    assert "sensitivity" in report and "specificity" in report and "per-class" in report
    assert evaluate_main([str(sim_flight), str(out), "--json"]) == 0
    assert json.loads(capsys.readouterr().out)["frames"] == 60


def test_cli_errors_are_one_line(tmp_path: Path, capsys) -> None:  # noqa: ANN001
    assert detect_main([str(tmp_path / "missing"), "--out", str(tmp_path / "o.jsonl"), "-q"]) == 2
    assert "not found" in capsys.readouterr().err
    from gcs.app import serve_main

    assert serve_main(["--http", "nonsense"]) == 2
    assert "HOST:PORT" in capsys.readouterr().err
    bad = tmp_path / "bad.json"
    bad.write_text("{oops")
    assert serve_main(["--config", str(bad)]) == 2
    assert "bad.json" in capsys.readouterr().err


def test_settings_precedence(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    cfg = tmp_path / "gcs.json"
    cfg.write_text(json.dumps({"http": "127.0.0.1:9001", "udp": "127.0.0.1:9002", "alerts": {"end_after_s": 9}}))
    monkeypatch.setenv("GCS_UDP", "127.0.0.1:9003")
    monkeypatch.setenv("GCS_ALERTS__REASSOCIATE_S", "33")
    s = load_settings(cfg, data_dir=str(tmp_path / "d"))
    assert s.http == "127.0.0.1:9001"  # file
    assert s.udp == "127.0.0.1:9003"  # environment beats file
    assert s.alerts.end_after_s == 9 and s.alerts.reassociate_s == 33  # nested, merged
    assert s.db_url.startswith("sqlite:///") and s.db_url.endswith("d/gcs.db")
    assert load_settings(cfg, udp="127.0.0.1:9004").udp == "127.0.0.1:9004"  # command line beats both
    monkeypatch.setenv("GCS_DATABASE_URL", "postgresql+psycopg://gcs@localhost/gcs")
    assert load_settings().db_url == "postgresql+psycopg://gcs@localhost/gcs"
