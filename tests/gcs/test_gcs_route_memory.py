"""RouteMemory (gcs/detect/row.py): a stretch becomes route only when a later frame's sighting
agrees with it (issue 20 item 1: a hose reported as pipe once became route)."""

from __future__ import annotations

import numpy as np
import pytest

from gcs.detect.row import RouteMemory, overlap_stretch
from onboard.geometry import Pose

PIPE = np.array([[[0.0, 0.0, 0.0], [1.0, 0.0, 0.0]]])
HOSE = np.array([[[0.2, 0.4, 0.0], [0.7, 0.45, 0.0]]])


def test_a_stretch_seen_once_is_not_route() -> None:
    mem = RouteMemory(merge_tol=0.02)
    mem.add(HOSE, 0.0, Pose())
    assert mem.world_segments().shape[0] == 0
    assert mem.in_camera(0.1, Pose()).shape[0] == 0
    mem.add(PIPE, 0.1, Pose())  # another place: does not confirm the hose, nor itself
    assert mem.world_segments().shape[0] == 0
    mem.add(PIPE, 5.0, Pose())  # too late to confirm the first pipe sighting (confirm_s = 2 s)
    assert mem.world_segments().shape[0] == 0


def test_a_second_consistent_sighting_confirms_only_the_common_stretch() -> None:
    mem = RouteMemory(merge_tol=0.02)
    mem.add(PIPE, 0.0, Pose())
    shifted = PIPE + np.array([0.4, 0.005, 0.0])  # the view moved 0.4 m along; 5 mm of noise across
    mem.add(shifted, 0.1, Pose())
    route = mem.world_segments()
    assert route.shape[0] == 1
    xs = np.sort(route[0, :, 0])
    assert xs == pytest.approx([0.4, 1.0], abs=1e-9)  # what both frames saw
    mem.add(shifted, 0.2, Pose())  # the rest of the second sighting, confirmed by itself next frame
    assert np.sort(mem.world_segments()[..., 0].ravel())[-1] == pytest.approx(1.4)


def test_same_frame_segments_do_not_confirm_each_other() -> None:
    mem = RouteMemory(merge_tol=0.02)
    mem.add(np.concatenate([PIPE, PIPE + 0.001]), 0.0, Pose())
    assert mem.world_segments().shape[0] == 0


def test_overlap_stretch_refuses_inconsistent_or_disjoint_sightings() -> None:
    seg = PIPE[0]
    earlier = np.array([[[0.0, 0.05, 0.0], [1.0, 0.05, 0.0]],    # 5 cm beside: another object
                        [[1.5, 0.0, 0.0], [2.0, 0.0, 0.0]],      # no overlap
                        [[0.0, 0.0, 0.0], [1.0, 0.2, 0.0]]])     # crossing at an angle
    _, length = overlap_stretch(seg, earlier, 0.02)
    assert length.tolist() == [0.0, 0.0, 0.0]  # a crossing line disagrees at the far end of the stretch
    _, length = overlap_stretch(seg, np.array([[[0.3, 0.01, 0.0], [3.0, 0.01, 0.0]]]), 0.02)
    assert length[0] == pytest.approx(0.7)


def test_the_pose_less_hold_needs_two_frames_too() -> None:
    mem = RouteMemory(merge_tol=0.02)
    mem.add(HOSE, 0.0, None)
    assert mem.in_camera(0.5, None).shape[0] == 0
    mem.add(HOSE + 0.003, 0.1, None)
    assert mem.in_camera(0.5, None).shape[0] == 1 and mem.in_camera(1.5, None).shape[0] == 0
