"""Onboard agent of the aerial pipeline surveillance system.

Runs on the aircraft's companion computer: frame sources, depth-based pipeline endpoint
identification, the waypoint navigator, MAVLink to the autopilot and the UDP link to the
ground station. Depends only on numpy, OpenCV, pymavlink and pydantic; it never imports
the ground station (``gcs``).
"""

__version__ = "0.1.0"
