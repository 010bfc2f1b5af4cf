"""One HOST:PORT parser for both programs (issue #18): the station and the aircraft read the same forms."""

from __future__ import annotations

import pytest

from gcs.config import parse_hostport as station_parse
from onboard.link.address import parse_hostport
from onboard.link.cli import parse_hostport as aircraft_parse


@pytest.mark.parametrize(("text", "expected"), [
    ("10.0.0.2:14600", ("10.0.0.2", 14600)),
    ("[::1]:14600", ("::1", 14600)),
    (":14600", ("127.0.0.1", 14600)),
    ("14600", ("127.0.0.1", 14600)),
    (" gcs.local:1 ", ("gcs.local", 1)),
])
def test_forms(text: str, expected: tuple[str, int]) -> None:
    assert parse_hostport(text) == expected


@pytest.mark.parametrize("text", ["", "host:", "host:http", "host:70000", "14600x", "host:-1"])
def test_errors_name_the_text(text: str) -> None:
    with pytest.raises(ValueError, match="expected HOST:PORT|out of range"):
        parse_hostport(text)


def test_same_function_everywhere() -> None:
    assert station_parse is parse_hostport is aircraft_parse
