"""hypothesis fuzz of the recorded-flight reader (:class:`onboard.dataset.FlightReader`): corrupt
PNGs, truncated files, absurd image sizes, garbage lists and calibrations. The reader either
yields well-formed frames or raises one :class:`SourceError` line naming the file; with
``skip_bad=True`` a bad frame is skipped and the rest still come; nothing else escapes, and no
input makes it allocate an absurd amount of memory."""

from __future__ import annotations

import json
import os
import resource
import shutil
import struct
import zlib
from pathlib import Path

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from onboard.camera import CameraModel, DepthIntrinsics, Intrinsics
from onboard.dataset import FlightReader, FlightWriter
from onboard.geometry import Pose
from onboard.mission import Mission
from onboard.sources import Frame, SourceError

EXAMPLES = int(os.environ.get("HARDENING_FUZZ_EXAMPLES", "12")) * 8
W, H = 64, 48
FILES = ["depth.txt", "rgb.txt", "groundtruth.txt", "camera.json", "depth/0.png", "depth/1.png", "rgb/0.png"]


@pytest.fixture(scope="module")
def base_flight(tmp_path_factory: pytest.TempPathFactory) -> Path:
    d = tmp_path_factory.mktemp("flight")
    cam = CameraModel(depth=DepthIntrinsics(W, H, 57.0, 57.0, 31.5, 23.5, 1000.0, 0.5, 4.0),
                      rgb=Intrinsics(W, H, 52.5, 52.5, 31.5, 23.5))
    rng = np.random.default_rng(0)
    with FlightWriter(d, cam, Mission()) as w:
        for i in range(3):
            raw = cam.metres_to_depth(rng.uniform(0.6, 3.9, (H, W)))
            rgb = rng.integers(0, 255, (H, W, 3), dtype=np.uint8)
            w.write(Frame(i, 10.0 + i / 30, raw, rgb, Pose(t=[i * 0.1, 0, -1.0], q=[0, 0, 0, 1])))
    return d


def _files(d: Path) -> dict[str, Path]:
    """Logical name -> the file of the recording (image names from the lists)."""
    out = {n: d / n for n in ("depth.txt", "rgb.txt", "groundtruth.txt", "camera.json")}
    for lst, kind in (("depth.txt", "depth"), ("rgb.txt", "rgb")):
        rels = [ln.split()[1] for ln in (d / lst).read_text().splitlines() if ln.strip() and not ln.startswith("#")]
        for i, rel in enumerate(rels):
            out[f"{kind}/{i}.png"] = d / rel
    return out


def _png_header(width: int, height: int, bit_depth: int = 16, colour: int = 0) -> bytes:
    """A PNG whose IHDR claims ``width`` x ``height`` (and whose data is a few bytes)."""
    def chunk(kind: bytes, data: bytes) -> bytes:
        return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data) & 0xFFFFFFFF)

    ihdr = struct.pack(">IIBBBBB", width, height, bit_depth, colour, 0, 0, 0)
    return b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", ihdr) + chunk(b"IDAT", zlib.compress(b"\0" * 64)) + chunk(b"IEND", b"")


mutation = st.one_of(
    st.tuples(st.just("flip"), st.sampled_from(FILES), st.lists(st.tuples(st.integers(0, 10_000), st.integers(0, 255)),
                                                               min_size=1, max_size=20)),
    st.tuples(st.just("truncate"), st.sampled_from(FILES), st.floats(0.0, 0.99)),
    st.tuples(st.just("huge"), st.sampled_from(["depth/0.png", "depth/1.png", "rgb/0.png"]),
              st.tuples(st.integers(1, 2**31 - 1), st.integers(1, 2**31 - 1))),
    st.tuples(st.just("garbage"), st.sampled_from(["depth.txt", "rgb.txt", "groundtruth.txt"]),
              st.text(max_size=200)),
    st.tuples(st.just("calib"), st.just("camera.json"),
              st.tuples(st.sampled_from(["width", "height", "fx", "depth_scale", "min_depth"]),
                        st.one_of(st.integers(-2**40, 2**40), st.floats(allow_nan=True, allow_infinity=True),
                                  st.text(max_size=5), st.none()))),
)


def _apply(d: Path, m: tuple, names: dict[str, Path]) -> None:
    kind, name, arg = m
    path = names.get(name)
    if path is None or not path.is_file():
        return
    if kind == "flip":
        data = bytearray(path.read_bytes())
        for pos, val in arg:
            if data:
                data[pos % len(data)] = val
        path.write_bytes(bytes(data))
    elif kind == "truncate":
        data = path.read_bytes()
        path.write_bytes(data[: int(len(data) * arg)])
    elif kind == "huge":
        w, h = arg
        path.write_bytes(_png_header(w, h, 16 if name.startswith("depth") else 8, 0 if name.startswith("depth") else 2))
    elif kind == "garbage":
        with open(path, "a", encoding="utf-8", errors="surrogatepass") as f:
            f.write(arg.replace("\x00", "") + "\n")
    elif kind == "calib":
        field, value = arg
        try:
            cal = json.loads(path.read_text())
            cal["depth"][field] = value
        except (ValueError, TypeError, KeyError):
            return  # already broken by an earlier mutation
        path.write_text(json.dumps(cal))


def _check_error(exc: SourceError, d: Path) -> None:
    msg = str(exc)
    assert "\n" not in msg and msg.strip(), msg
    assert str(d) in msg, msg  # names the flight's file (or the flight)


@given(mutations=st.lists(mutation, min_size=1, max_size=3), skip_bad=st.booleans())
@settings(max_examples=EXAMPLES, deadline=None, suppress_health_check=list(HealthCheck), derandomize=True,
          database=None)
def test_reader_yields_frames_or_one_clear_error(base_flight: Path, tmp_path_factory: pytest.TempPathFactory,
                                                 mutations: list[tuple], skip_bad: bool) -> None:
    d = tmp_path_factory.mktemp("mutant", numbered=True)
    shutil.rmtree(d)
    shutil.copytree(base_flight, d)
    names = {k: d / p.relative_to(base_flight) for k, p in _files(base_flight).items()}  # before any damage
    for m in mutations:
        _apply(d, m, names)
    rss0 = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
    frames = []
    try:
        reader = FlightReader(d, skip_bad=skip_bad)
        for f in reader:
            frames.append(f)
    except SourceError as exc:
        _check_error(exc, d)
    else:
        d_int = reader.camera.depth
        for f in frames:
            assert f.depth.dtype == np.uint16 and f.depth.shape == (d_int.height, d_int.width)
            assert f.rgb is None or f.rgb.shape[:2] == (reader.camera.rgb.height, reader.camera.rgb.width)
        if skip_bad:
            assert len(frames) + reader.bad_frames == len(reader)
    finally:
        shutil.rmtree(d, ignore_errors=True)
    grew_mb = (resource.getrusage(resource.RUSAGE_SELF).ru_maxrss - rss0) / 1024
    assert grew_mb < 300, f"{mutations}: the reader allocated {grew_mb:.0f} MB"


def test_a_png_claiming_a_huge_size_is_refused_before_decoding(base_flight: Path, tmp_path: Path) -> None:
    d = tmp_path / "f"
    shutil.copytree(base_flight, d)
    _files(d)["depth/0.png"].write_bytes(_png_header(30000, 30000))  # 1.8 GB if decoded
    rss0 = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
    with pytest.raises(SourceError, match="30000x30000"):
        FlightReader(d).read_frame(0)
    frames = list(FlightReader(d, skip_bad=True))
    assert len(frames) == 2
    assert (resource.getrusage(resource.RUSAGE_SELF).ru_maxrss - rss0) / 1024 < 100
