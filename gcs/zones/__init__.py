"""Permitted-works zones (:mod:`gcs.zones.store`, :mod:`gcs.zones.geometry`) and loiter on threat
(:mod:`gcs.zones.loiter`): what the station does with a new alert besides storing it (issue 17
items 4 and 5). HTTP routes: :mod:`gcs.api.zones`, :mod:`gcs.api.loiter`."""
