"""Every JSON operation of the OpenAPI document answers a typed schema (a model), and the
contract's models describe what the aircraft really sends (docs/protocol.md §4)."""

from __future__ import annotations

import json
import re
from pathlib import Path

import pytest
from fastapi import APIRouter

from gcs.app import create_app
from gcs.config import GCSSettings
from onboard.contract import FrameMetadata, Telemetry

ROOT = Path(__file__).resolve().parents[1]


def _typed(schema: dict) -> bool:
    if "$ref" in schema:
        return True
    if schema.get("type") == "array":
        return _typed(schema.get("items", {}))
    return False


def untyped_operations(doc: dict) -> list[str]:
    """``METHOD path status`` of every JSON response whose schema is not a model (or list of models)."""
    bad = []
    for path, ops in doc["paths"].items():
        for method, op in ops.items():
            for status, resp in op.get("responses", {}).items():
                schema = resp.get("content", {}).get("application/json", {}).get("schema")
                if status.startswith("2") and schema is not None and not _typed(schema):
                    bad.append(f"{method.upper()} {path} {status}")
    return bad


@pytest.fixture(scope="module")
def app(tmp_path_factory):
    return create_app(GCSSettings(data_dir=tmp_path_factory.mktemp("data"), open=True), receiver_factory=None,
                      dashboard=False)


def test_every_json_operation_has_a_typed_response(app) -> None:
    doc = app.openapi()
    ops = [(p, m) for p, o in doc["paths"].items() for m in o]
    assert len(ops) >= 30
    assert untyped_operations(doc) == []


def test_a_route_without_a_response_model_fails_the_check(app) -> None:
    r = APIRouter(prefix="/api/v1")

    @r.get("/untyped")
    def untyped() -> dict:
        return {}

    app.include_router(r)
    app.openapi_schema = None
    try:
        assert untyped_operations(app.openapi()) == ["GET /api/v1/untyped 200"]
    finally:
        app.router.routes = [x for x in app.router.routes if getattr(x, "path", "") != "/api/v1/untyped"]
        app.openapi_schema = None


def test_the_protocol_example_is_a_valid_frame_metadata() -> None:
    """docs/protocol.md §4's example object uses exactly the contract's keys."""
    text = (ROOT / "docs" / "protocol.md").read_text()
    block = text[text.index("## 4. META"):].split("```json", 1)[1].split("```", 1)[0]
    example = json.loads(re.sub(r"\b(A|B|C|D|x|y|z|tx|ty|tz|qx|qy|qz|qw)\b", "0.5", block))
    meta = FrameMetadata.model_validate(example)
    assert meta.model_extra == {}
    for section in ("telemetry", "navigator", "detection", "link"):
        sub = getattr(meta, section)
        assert sub is not None and not (sub.model_extra or {}), (section, sub.model_extra)


def test_the_preset_dictionary_names_only_contract_keys() -> None:
    """META_ZDICT (onboard/link/messages.py) is a metadata object of the contract: no key that
    nothing sends."""
    from onboard.link.messages import META_ZDICT

    meta = FrameMetadata.model_validate(json.loads(META_ZDICT))
    assert meta.model_extra == {}
    for section in ("telemetry", "navigator", "detection", "link"):
        assert not (getattr(meta, section).model_extra or {}), section


def test_the_agent_builds_contract_models() -> None:
    from types import SimpleNamespace

    import numpy as np

    from onboard.agent import LocalOrigin, telemetry_snapshot

    tel = SimpleNamespace(position=np.array([1.0, 2.0, -3.0]), velocity=np.array([0.3, 0.4, 0.0]), relative_alt=None,
                          mode_name="GUIDED", armed=True, yaw=0.5, roll=0.01, pitch=-0.02, battery_voltage=15.2,
                          battery_remaining=300, lat=None, lon=None, alt_amsl=None)
    d = telemetry_snapshot(tel, None, LocalOrigin(47.0, 8.0, 400.0, "home_position"), 0.25)
    assert "battery_pct" not in d  # 300 % is refused by the contract (and logged), the rest is sent
    assert Telemetry.model_validate(d).altitude_m == 3.0 and d["home"] == {"lat": 47.0, "lon": 8.0, "alt": 400.0}
    assert list(d)[:3] == ["mode", "armed", "altitude_m"]  # the wire order of the fields


def test_calibration_mission_and_commands_match_the_contract() -> None:
    from onboard.contract import CameraCalibration, CommandMessage, Mission, SetOffsetParams, SetStreamParams
    from onboard.link.messages import Command, decode_json_body, encode_command, validate_command
    from onboard.link.synthetic import synthetic_camera

    cam = synthetic_camera(64, 48).to_dict()
    assert CameraCalibration.model_validate(cam).model_extra == {}
    assert Mission.model_validate(Mission().model_dump(mode="json")) == Mission()
    body = encode_command(Command(5, "set_offset", {"offset_m": 0.3}, 1.0))
    msg = CommandMessage.model_validate(decode_json_body(body[12], body[13:]))
    assert msg.cmd == "set_offset" and SetOffsetParams.model_validate(msg.params).offset_m == 0.3
    # the link's own check and the contract agree on set_stream's parameters
    for params in ({"fps": 10}, {"jpeg_quality": None}, {"fps": 0}, {"bogus": 1}, {"rgb": "yes"}):
        link_ok = validate_command("set_stream", params) is None
        try:
            SetStreamParams.model_validate(params)
            model_ok = True
        except ValueError:
            model_ok = False
        assert link_ok == model_ok, params
