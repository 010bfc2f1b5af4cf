"""Geographic data of the ground station: pipeline routes from GIS files (:mod:`gcs.geo.formats`),
their storage (:mod:`gcs.geo.store`), the patrol record of a flight and its coverage of a route
(:mod:`gcs.geo.coverage`), and the local-frame mission built from a stored route
(:mod:`gcs.geo.mission`).

Every coordinate stored or served is WGS84 longitude/latitude in degrees (RFC 7946 order,
``[lon, lat]`` or ``[lon, lat, alt_m]``); metric work happens in a local tangent plane (ENU,
metres) around a reference point, through pymap3d.
"""
