"""Evidence clips (issue 17 item 3): a ring of recent frames per vehicle and, per alert, a video
from ``clips.before_s`` before its first observation to ``clips.after_s`` after it.

:mod:`gcs.clips.ring` (the bounded ring), :mod:`gcs.clips.encode` (PyAV: H.264 MP4 or VP9
WebM), :mod:`gcs.clips.recorder` (jobs, the encoder thread, the ``alert_clips`` rows),
:mod:`gcs.clips.retention` (age and disk budget, as for snapshots); the HTTP routes are in
:mod:`gcs.api.clips`.
"""
