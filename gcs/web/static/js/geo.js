// Geodesy for the dashboard map: local NED (metres, about a home point) to WGS84 latitude /
// longitude, exactly as the ground station does it (pymap3d.ned2geodetic: NED -> ECEF ->
// geodetic, WGS84 ellipsoid), so a point drawn here sits where the server put the alert.

const A = 6378137.0;                 // WGS84 semi-major axis, m
const F = 1 / 298.257223563;         // flattening
const E2 = F * (2 - F);              // first eccentricity squared
const RAD = Math.PI / 180;

/** Geodetic (deg, deg, m) -> ECEF (m). */
function toEcef(lat, lon, alt) {
  const [sl, cl, so, co] = [Math.sin(lat * RAD), Math.cos(lat * RAD), Math.sin(lon * RAD), Math.cos(lon * RAD)];
  const n = A / Math.sqrt(1 - E2 * sl * sl);
  return [(n + alt) * cl * co, (n + alt) * cl * so, (n * (1 - E2) + alt) * sl];
}

/** ECEF (m) -> geodetic [lat deg, lon deg, alt m] (Bowring's closed form, sub-mm near the surface). */
function fromEcef(x, y, z) {
  const b = A * (1 - F);
  const ep2 = (A * A - b * b) / (b * b);
  const p = Math.hypot(x, y);
  const th = Math.atan2(z * A, p * b);
  const lat = Math.atan2(z + ep2 * b * Math.sin(th) ** 3, p - E2 * A * Math.cos(th) ** 3);
  const n = A / Math.sqrt(1 - E2 * Math.sin(lat) ** 2);
  return [lat / RAD, Math.atan2(y, x) / RAD, p / Math.cos(lat) - n];
}

/** Local NED offset (m) about ``home`` {lat, lon, alt} -> [lat, lon, alt] (deg, deg, m). */
export function nedToGeodetic(home, n, e, d = 0) {
  const [x0, y0, z0] = toEcef(home.lat, home.lon, home.alt || 0);
  const [sl, cl, so, co] = [Math.sin(home.lat * RAD), Math.cos(home.lat * RAD), Math.sin(home.lon * RAD), Math.cos(home.lon * RAD)];
  const u = -d;
  // ENU -> ECEF rotation
  const dx = -so * e - sl * co * n + cl * co * u;
  const dy = co * e - sl * so * n + cl * so * u;
  const dz = cl * n + sl * u;
  return fromEcef(x0 + dx, y0 + dy, z0 + dz);
}

/** A home point from the shapes the API uses ({lat, lon, alt} or home_lat/home_lon), else null. */
export function readHome(obj) {
  if (!obj) return null;
  const h = obj.home && typeof obj.home === 'object' ? obj.home : obj;
  const lat = Number(h.lat ?? h.home_lat);
  const lon = Number(h.lon ?? h.home_lon);
  if (!Number.isFinite(lat) || !Number.isFinite(lon) || Math.abs(lat) > 90 || Math.abs(lon) > 180) return null;
  if (h.lat === undefined && h.home_lat === undefined) return null;
  return { lat, lon, alt: Number(h.alt ?? h.home_alt) || 0 };
}

/** Degrees as 8.12345° N, 53.54321° E. */
export function fmtLatLon(lat, lon) {
  return `${Math.abs(lat).toFixed(5)}° ${lat >= 0 ? 'N' : 'S'}, ${Math.abs(lon).toFixed(5)}° ${lon >= 0 ? 'E' : 'W'}`;
}

/** Round numbers for grids and scale bars: 1, 2, 5 x 10^k not smaller than ``x``. */
export function niceStep(x) {
  const p = 10 ** Math.floor(Math.log10(Math.max(x, 1e-9)));
  for (const m of [1, 2, 5, 10]) if (m * p >= x) return m * p;
  return 10 * p;
}
