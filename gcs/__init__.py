"""Ground control station: ingest the aircraft's UDP stream, detect and classify intruders,
track them into alerts, store them, and serve the REST API, dashboard and 3D view.

``gcs`` may import ``onboard`` (protocol, geometry, camera); never the reverse.
"""

__version__ = "0.1.0"
