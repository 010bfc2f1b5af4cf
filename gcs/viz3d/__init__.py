"""Live 3D view of the ground station (viser), embedded in the dashboard through an iframe.

:func:`start_viz3d` starts a viser server on its own port and returns the :class:`Scene3D`
that the frame pipeline and the alert tracker feed; :mod:`gcs.viz3d.bridge` connects it to
the ground station's events.
"""

from __future__ import annotations

from gcs.viz3d.scene import AlertMarker, Scene3D, SceneSummary

__all__ = ["AlertMarker", "Scene3D", "SceneSummary", "start_viz3d"]


def start_viz3d(host: str = "127.0.0.1", port: int = 8081, **options: object) -> Scene3D:
    """Start a viser server on ``host:port`` and return its :class:`Scene3D`.

    ``options`` go to :class:`Scene3D` (``max_rate_hz``, ``max_points``...). Stop it with
    ``scene.server.stop()``. Port 0 picks a free port (``scene.server.get_port()``).
    """
    import contextlib
    import io
    import logging

    import viser

    with contextlib.redirect_stdout(io.StringIO()):  # viser prints a banner; we log instead
        server = viser.ViserServer(host=host, port=port, label="Pipeline GCS 3D view", verbose=False)
    logging.getLogger(__name__).info("3D view at http://%s:%d/", host, server.get_port())
    return Scene3D(server, **options)  # type: ignore[arg-type]
