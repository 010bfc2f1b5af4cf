"""The REST API under ``/api/v1`` (docs/api.md): one router per resource, each route with its
``response_model`` (:mod:`gcs.api.schemas`).

- :mod:`gcs.api.alerts`, :mod:`gcs.api.vehicles`, :mod:`gcs.api.flights`, :mod:`gcs.api.events`,
  :mod:`gcs.api.ops` (health, metrics), :mod:`gcs.api.auth` (login, me, tokens),
  :mod:`gcs.api.admin` (users, audit, vehicle keys, retention);
- :mod:`gcs.api.deps`: who is calling (``Viewer``/``Operator``/``Admin``), the database session,
  the station, the alert filter; :mod:`gcs.api.problems`: RFC 7807 errors;
- :mod:`gcs.api.lifecycle`: the app's ordered start-up / shutdown steps.
"""
