"""The ground station's per-frame stages, one module each, data flowing one way.

A received frame (:class:`gcs.ingest.types.ReceivedFrame`, from the UDP receiver) walks, on its
vehicle's detection worker thread (:class:`gcs.station.GroundStation`, the orchestrator):

1. :mod:`gcs.stages.assemble` -- frame assembly: the metadata validated against the contract
   (:class:`onboard.contract.FrameMetadata`), the vehicle and its flight (:mod:`gcs.stages.flights`),
   the frame's pose; out: a :class:`~gcs.stages.assemble.FrameContext`;
2. :mod:`gcs.stages.row` -- pipeline / right-of-way: the vehicle's detector and tracker ready for
   this camera and mission, the aircraft's pipeline detection (or the ground's own); out: a
   :class:`~gcs.stages.row.PipelineView`;
3. :mod:`gcs.stages.detect` -- intruder detection; out: a :class:`~gcs.stages.detect.DetectOutcome`
   (the :class:`~gcs.detect.types.FrameInterference`);
4. :mod:`gcs.stages.track` -- tracking; out: the :class:`~gcs.alerts.tracker.TrackEvent` s;
5. :mod:`gcs.stages.store` -- storage: flight, vehicle, patrol-track and alert rows as
   :class:`~gcs.db.writer.Op` s for the database writer (whose commit callbacks publish alerts);
6. :mod:`gcs.stages.publish` -- publication on the :class:`~gcs.events.EventBus`: ``vehicle.online``,
   ``telemetry``, ``frame`` (throttled), ``alert.*`` once the row is committed.

Side paths that are not one frame's walk: a flight change ends the old flight's tracks, a
resumed flight's stale alerts are ended, and the station's ticker expires the tracks of silent
vehicles; all three go through the same storage and publication stages.
"""
