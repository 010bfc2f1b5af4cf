"""Reports of the ground station: the patrol report of a flight (:mod:`gcs.report.patrol`)."""
