"""Alert tracking: one alert per intruder per pass (:class:`AlertTracker`)."""

from gcs.alerts.tracker import AlertTracker, Track, TrackEvent

__all__ = ["AlertTracker", "Track", "TrackEvent"]
