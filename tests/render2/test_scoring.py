"""The detectors scored on the second renderer's flights against issue #14's acceptance figures.

Pipeline (onboard): sensitivity >= 99 %, specificity >= 99 %, endpoint x / y standard deviation
<= 1 cm and height RMS <= 0.5 cm at rig scale -- per sensor profile (Kinect-like VGA with
1/5000 m depth and structured-light noise; D435-like 848x480, millimetres, active stereo).
Third party (ground station, ``gcs detect`` + ``gcs evaluate``): sensitivity and specificity
>= 98 %, class accuracy >= 95 %.
"""

from __future__ import annotations

import math

import pytest

from tests.render2.score import gcs_scores, onboard_scores

# The first test to ask for the flights renders them (~100 frames): a longer timeout than the suite's 300 s.
pytestmark = [pytest.mark.slow, pytest.mark.timeout(1800)]


@pytest.fixture(scope="module")
def onboard_figures(render2_suite):  # noqa: ANN001, ANN201 - fixture
    return onboard_scores(sorted(render2_suite.values()))


@pytest.mark.parametrize("profile", [
    "kinect",  # met since the issue-#14 work: a regression fails here
    pytest.param("d435", marks=pytest.mark.xfail(strict=False, reason="issue #14: active-stereo profile not met yet")),
])
def test_onboard_pipeline_detector_meets_issue_14_on_render2(onboard_figures, profile) -> None:  # noqa: ANN001
    ev = onboard_figures[profile]
    assert ev.tp + ev.fn >= 25 and ev.tn + ev.fp >= 10, "the scoring set must have pipe and no-pipe frames"
    assert ev.sensitivity >= 0.99, f"sensitivity {ev.sensitivity:.3f} (tp {ev.tp}, fn {ev.fn})"
    assert ev.specificity >= 0.99, f"specificity {ev.specificity:.3f} (tn {ev.tn}, fp {ev.fp})"
    sx, sy, _ = ev.endpoints.std
    assert ev.endpoints.n >= 2 * ev.tp * 0.9
    assert sx <= 0.01 and sy <= 0.01, f"endpoint std x {sx * 100:.2f} cm, y {sy * 100:.2f} cm"
    assert ev.endpoints.rms[2] <= 0.005, f"height rms {ev.endpoints.rms[2] * 100:.2f} cm"


def test_onboard_scoring_can_fail(onboard_figures) -> None:  # noqa: ANN001
    """The figures the xfail test judges are real numbers over the whole set (not NaN / empty)."""
    for profile in ("kinect", "d435"):
        ev = onboard_figures[profile]
        assert ev.frames >= 30
        assert math.isfinite(ev.sensitivity) and math.isfinite(ev.specificity)


@pytest.fixture(scope="module")
def gcs_figures(render2_suite, tmp_path_factory):  # noqa: ANN001, ANN201 - fixture
    """``gcs detect`` (which runs the onboard detector, as the aircraft does) + ``gcs evaluate``
    on the flights with intruders and baits, per profile."""
    flights = sorted(f for (_, kind), f in render2_suite.items() if kind in ("intruders", "nopipe"))
    return gcs_scores(flights, tmp_path_factory.mktemp("gcs"))


@pytest.mark.xfail(strict=False, reason="issue #14 item 6: ground-station detector fix pending")
@pytest.mark.parametrize("profile", ["kinect", "d435"])
def test_gcs_intruder_detector_meets_issue_14_on_render2(gcs_figures, profile) -> None:  # noqa: ANN001
    s = gcs_figures[profile]
    assert s["sensitivity"] >= 0.98, f"sensitivity {s['sensitivity']:.3f} (tp {s['tp']}, fn {s['fn']})"
    assert s["specificity"] >= 0.98, f"specificity {s['specificity']:.3f} (tn {s['tn']}, fp {s['fp']})"
    assert s["class_accuracy"] >= 0.95, f"class accuracy {s['class_accuracy']:.3f}: {s['confusion']}"


def test_gcs_scoring_can_fail(gcs_figures) -> None:  # noqa: ANN001
    """The xfail test above judges real figures: both profiles have present and absent frames."""
    for profile in ("kinect", "d435"):
        s = gcs_figures[profile]
        assert s["tp"] + s["fn"] >= 8 and s["tn"] + s["fp"] >= 5, (profile, s)
        assert math.isfinite(s["sensitivity"]) and math.isfinite(s["specificity"]), profile
