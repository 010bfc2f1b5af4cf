"""The dashboard's generated types (gcs/web/static/js/types/contract.js) match the models."""

from __future__ import annotations

from pydantic import create_model

from gcs.api import typegen
from onboard.contract import Telemetry


def test_checked_in_types_are_up_to_date() -> None:
    assert typegen.main(["--check"]) == 0, "run: python -m gcs.api.typegen"


def test_a_renamed_field_in_a_copy_of_a_model_fails_the_check(tmp_path, monkeypatch) -> None:
    """Drift: Telemetry with ``altitude_m`` renamed is no longer what the checked-in file says."""
    fields = {name: (f.annotation, f) for name, f in Telemetry.model_fields.items()}
    fields["altitude_agl_m"] = fields.pop("altitude_m")
    drifted = create_model("Telemetry", __base__=Telemetry.__base__, __doc__=Telemetry.__doc__, **fields)
    # the drifted copy is generated first, so its definition is the one the file gets
    monkeypatch.setattr(typegen, "MODELS", [drifted, *typegen.MODELS])
    out = tmp_path / "contract.js"
    out.write_text(typegen.OUTPUT.read_text())
    assert typegen.main(["--check", "--out", str(out)]) == 1
    assert "altitude_agl_m" in typegen.render()
