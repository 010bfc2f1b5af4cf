"""Route files for the tests, made here: a gently curving 2 km pipeline near a real place, in
each format (GeoJSON, KML, GPX, zipped shapefile), and the bad files the import must refuse."""

from __future__ import annotations

import io
import json
import zipfile

import numpy as np

#: a 2 km route starting near Rosenheim (47.85 N, 12.12 E), ~10 m vertex spacing, gently curving
LAT0, LON0 = 47.85, 12.12


def route_enu(n: int = 201, length_m: float = 2000.0) -> np.ndarray:
    """``(n, 2)`` east/north metres of a gently curving line heading north-east."""
    s = np.linspace(0.0, length_m, n)
    return np.column_stack([s * 0.6 + 30.0 * np.sin(s / 400.0), s * 0.8])


def enu_length(en: np.ndarray) -> float:
    return float(np.sum(np.hypot(*np.diff(en, axis=0).T)))


def route_lonlat(n: int = 201, length_m: float = 2000.0, lat0: float = LAT0, lon0: float = LON0) -> np.ndarray:
    """:func:`route_enu` as ``(n, 2)`` lon/lat degrees around (lat0, lon0) (pymap3d, WGS84)."""
    import pymap3d

    en = route_enu(n, length_m)
    lat, lon, _ = pymap3d.enu2geodetic(en[:, 0], en[:, 1], np.zeros(n), lat0, lon0, 0.0)
    return np.column_stack([lon, lat])


def geojson_bytes(pts: np.ndarray | None = None, name: str = "Test line", multi: bool = False, **extra: object) -> bytes:
    pts = route_lonlat() if pts is None else pts
    coords = pts.tolist()
    geom = ({"type": "MultiLineString", "coordinates": [coords[: len(coords) // 2 + 1], coords[len(coords) // 2:]]}
            if multi else {"type": "LineString", "coordinates": coords})
    doc = {"type": "FeatureCollection", "features": [
        {"type": "Feature", "properties": {"name": name}, "geometry": geom},
        {"type": "Feature", "properties": {"name": "valve"}, "geometry": {"type": "Point", "coordinates": coords[0]}}],
        **extra}
    return json.dumps(doc).encode()


def kml_bytes(pts: np.ndarray | None = None, name: str = "KML line") -> bytes:
    pts = route_lonlat() if pts is None else pts
    coords = " ".join(f"{lon:.8f},{lat:.8f},0" for lon, lat in pts)
    return (f'<?xml version="1.0" encoding="UTF-8"?>\n<kml xmlns="http://www.opengis.net/kml/2.2"><Document>'
            f"<name>{name}</name><Placemark><name>centre line</name><LineString><tessellate>1</tessellate>"
            f"<coordinates>{coords}</coordinates></LineString></Placemark></Document></kml>").encode()


def gpx_bytes(pts: np.ndarray | None = None, name: str = "GPX line") -> bytes:
    pts = route_lonlat() if pts is None else pts
    trkpts = "".join(f'<trkpt lat="{lat:.8f}" lon="{lon:.8f}"></trkpt>' for lon, lat in pts)
    return (f'<?xml version="1.0" encoding="UTF-8"?>\n<gpx version="1.1" creator="tests" '
            f'xmlns="http://www.topografix.com/GPX/1/1"><trk><name>{name}</name><trkseg>{trkpts}</trkseg></trk>'
            "</gpx>").encode()


WGS84_PRJ = ('GEOGCS["GCS_WGS_1984",DATUM["D_WGS_1984",SPHEROID["WGS_1984",6378137.0,298.257223563]],'
             'PRIMEM["Greenwich",0.0],UNIT["Degree",0.0174532925199433]]')
UTM_PRJ = ('PROJCS["WGS_1984_UTM_Zone_33N",GEOGCS["GCS_WGS_1984",DATUM["D_WGS_1984",SPHEROID["WGS_1984",'
           '6378137.0,298.257223563]]],PROJECTION["Transverse_Mercator"]]')


def shapefile_zip(pts: np.ndarray | None = None, prj: str | None = WGS84_PRJ, kind: str = "line") -> bytes:
    import shapefile

    pts = route_lonlat() if pts is None else pts
    shp, shx, dbf = io.BytesIO(), io.BytesIO(), io.BytesIO()
    w = shapefile.Writer(shp=shp, shx=shx, dbf=dbf, shapeType=shapefile.POLYLINE if kind == "line" else shapefile.POINT)
    w.field("name", "C")
    if kind == "line":
        w.line([pts.tolist()])
    else:
        w.point(float(pts[0, 0]), float(pts[0, 1]))
    w.record("pipeline")
    w.close()
    out = io.BytesIO()
    with zipfile.ZipFile(out, "w") as z:
        z.writestr("line.shp", shp.getvalue())
        z.writestr("line.shx", shx.getvalue())
        z.writestr("line.dbf", dbf.getvalue())
        if prj is not None:
            z.writestr("line.prj", prj)
    return out.getvalue()


BILLION_LAUGHS = b"""<?xml version="1.0"?>
<!DOCTYPE kml [<!ENTITY a "aaaaaaaaaa"><!ENTITY b "&a;&a;&a;&a;&a;&a;&a;&a;&a;&a;">
<!ENTITY c "&b;&b;&b;&b;&b;&b;&b;&b;&b;&b;"><!ENTITY d "&c;&c;&c;&c;&c;&c;&c;&c;&c;&c;">]>
<kml xmlns="http://www.opengis.net/kml/2.2"><Document><name>&d;</name></Document></kml>"""

EXTERNAL_ENTITY = b"""<?xml version="1.0"?>
<!DOCTYPE gpx [<!ENTITY x SYSTEM "file:///etc/passwd">]>
<gpx version="1.1" xmlns="http://www.topografix.com/GPX/1/1"><trk><name>&x;</name></trk></gpx>"""
