"""Stage 4, tracking: the frame's intruders into the vehicle's alert tracks.

In: the :class:`~gcs.stages.assemble.FrameContext`, the :class:`~gcs.stages.row.PipelineView`
and the :class:`~gcs.stages.detect.DetectOutcome`. The vehicle's
:class:`~gcs.alerts.tracker.AlertTracker` takes the frame's intruders (sensor time ``t_sensor``,
s; wall clock ``now``, s); each track whose best observation is from this frame keeps this
frame's image and overlay for its snapshot. Out: the frame's
:class:`~gcs.alerts.tracker.TrackEvent` s (a resumed flight's ended alerts first).
"""

from __future__ import annotations

from gcs.alerts.tracker import TrackEvent
from gcs.detect.types import FrameInterference
from gcs.stages.assemble import FrameContext
from gcs.stages.detect import DetectOutcome
from gcs.stages.overlay import overlay_px
from gcs.stages.row import PipelineView

__all__ = ["Tracking"]


class Tracking:
    """Stage 4 (module doc). Call with ``ctx.vehicle.track_lock`` held (the ticker shares the tracker)."""

    def update(self, ctx: FrameContext, view: PipelineView, outcome: DetectOutcome) -> list[TrackEvent]:
        """The frame's track events."""
        events = list(view.ended)
        st, result = ctx.vehicle, outcome.result
        if result is None or st.tracker is None:
            return events
        events.extend(st.tracker.update(result.intruders, ctx.t_sensor, ctx.now, int(ctx.frame.frame)))
        self.keep_evidence(ctx, result)
        st.last_result = result
        return events

    @staticmethod
    def keep_evidence(ctx: FrameContext, result: FrameInterference) -> None:
        """Keep, with each track whose best observation is from this frame, this frame's image
        and its pipe / right-of-way overlay: the snapshot is drawn on the image the box was
        measured on, whenever it is written (an alert is confirmed frames after its best view).

        The image is the decoded array itself (no copy); the track drops it once the snapshot
        is handed to the writer, so only tentative tracks hold one for long (<= the confirm window).
        """
        st, frame = ctx.vehicle, ctx.frame
        rgb = getattr(frame, "rgb", None)
        if rgb is None or st.tracker is None or not result.intruders:
            return
        mine = {id(o) for o in result.intruders}
        overlay: tuple[list, list] | None = None
        for tr in st.tracker.tracks:
            best = tr.best_intruder
            if best is None or best is tr.best_image_of or id(best) not in mine:
                continue
            if overlay is None:
                overlay = overlay_px(st.camera, getattr(frame, "detection", None), st.mission)
            tr.best_image, tr.best_image_of = (rgb, *overlay), best
