// Course map (issue #16): Leaflet (vendored, canvas renderer) with the operator's basemap — the
// ground station's offline MBTiles archive or a configured XYZ server, else a plain metric grid —
// the stored pipeline routes with their right-of-way band, the aircraft with its heading and
// track, the alerts coloured by status with snapshot pop-ups, and the patrolled stretches.
//
// Frames: with a home position (telemetry or flight) everything is WGS84 on Web Mercator; a
// vehicle without one (rig flights, local NED only) gets a plain grid in metres (L.CRS.Simple,
// lat = north, lng = east). Labels are tooltips on hover, never permanent: nothing overlaps.

import * as L from '../vendor/leaflet/leaflet-src.esm.js';
import { api } from './api.js';
import { nedToGeodetic, readHome } from './geo.js';
import {
  alertPopup, alertRadius, alertStyle, bandPixels, cursorControl, gridLayer, setUavHeading, toggleControl, uavMarker,
} from './maplayers.js';
import { $, num, pick } from './util.js';
import { readTelemetry } from './vehicle.js';
import { ZoneLayer } from './zones.js';

export function alertNed(a) {
  const p = pick(a, 'position.local_ned', 'local_ned', 'ned');
  return Array.isArray(p) && p.length >= 2 ? p.map(Number) : null;
}

const POLL_MS = 2000;
const ROUTES_MS = 30000;
const COVERAGE_MS = 10000;

export class CourseMap {
  constructor({ onAlertClick, onRoute } = {}) {
    this.el = $('#map-view');
    this.onAlertClick = onAlertClick || (() => {});
    this.onRoute = onRoute || (() => {});
    this.vehicle = null;
    this.home = null;
    this.flightId = null;
    this.follow = false;
    this.userMoved = false;
    this.basemaps = { online: null, offline: null };
    this.live = { pipeline: [], track: [], alerts: [] };
    this.routes = { type: 'FeatureCollection', features: [] };
    this.coverage = null;
    this.alerts = new Map();       // id -> alert (panel's full records win)
    this.markers = new Map();      // id -> circle marker
    this.uav = null;               // {latlng, heading}
    this.frozen = false;           // history replay owns the track, aircraft and alerts
    this.updates = [];             // [{t: ms epoch, lat, lng}] of aircraft marker moves (latency probe)
    window.__gcsMapUpdates = this.updates;
    $('#map-fit').addEventListener('click', () => this.fit());
    this.zones = new ZoneLayer(this);  // permitted-works zones (zones.js): drawn in makeLayers' zoneLayer
    // the panel's rows (zone tools, messages) can change the map's size: Leaflet must know
    new ResizeObserver(() => { if (this.map) this.map.invalidateSize({ animate: false }); }).observe(this.el);
    this.ready = this.loadConfig().then(() => this.build('geo'));
    setInterval(() => this.poll(), POLL_MS);
    setInterval(() => this.loadRoutes(), ROUTES_MS);
  }

  async loadConfig() {
    try { this.basemaps = await api('/map/config'); } catch (err) { console.warn('map config failed', err); }
    await this.loadRoutes();
  }

  // --------------------------------------------------------------- the map itself
  /** (Re)create the Leaflet map for frame ``mode`` ('geo' | 'local'), with every layer. */
  build(mode) {
    const prev = this.map && this.mode === 'geo' ? [this.map.getCenter(), this.map.getZoom()] : null;
    if (this.zones) this.zones.stopDrawing();  // vertices in the old frame mean nothing in the new one
    if (this.map) this.map.remove();
    if (mode !== this.mode) this.uav = null;  // a position in the other frame means nothing here
    this.mode = mode;
    const local = mode === 'local';
    this.map = L.map(this.el, {
      crs: local ? L.CRS.Simple : L.CRS.EPSG3857, preferCanvas: true, zoomSnap: 0.25, zoomControl: true,
      minZoom: local ? -12 : 2, maxZoom: local ? 9 : 22, attributionControl: true, worldCopyJump: false,
    });
    this.map.attributionControl.setPrefix('');
    this.renderer = L.canvas({ padding: 0.1, tolerance: 4 });  // small margin: less to paint per pan
    this.addBasemap(local);
    L.control.scale({ imperial: false, maxWidth: 140, position: 'bottomright' }).addTo(this.map);
    cursorControl(local).addTo(this.map);
    toggleControl({ id: 'map-follow', text: 'Follow', title: 'Keep the aircraft in view', pressed: this.follow,
      onChange: (on) => { this.follow = on; if (on) this.centreOnUav(); } }).addTo(this.map);
    this.makeLayers();
    this.map.on('zoomend', () => { this.restyleBands(); this.resizeAlerts(); });
    this.map.on('dragstart', () => { this.userMoved = true; if (this.follow) this.setFollow(false); });
    this.map.setView(...this.initialView(local, prev));
    $('#map-frame').textContent = local ? 'local NED · metres, north up' : this.basemapName();
    this.el.dataset.mode = mode;
    this.redrawAll();
    if (!this.userMoved) this.fit(false);
  }

  /** [centre, zoom] of a new map: home, else the previous geographic view, else the archive's centre. */
  initialView(local, prev) {
    const c = this.basemaps.offline && this.basemaps.offline.center;
    if (local) return [[0, 0], 0];
    if (this.home) return [[this.home.lat, this.home.lon], 15];
    if (prev) return prev;
    return c ? [[c[1], c[0]], c[2]] : [[0, 0], 3];
  }

  addBasemap(local) {
    const { online, offline } = this.basemaps || {};
    this.grid = gridLayer(local ? 1 : 1 / Math.cos(((this.home ? this.home.lat : 0) * Math.PI) / 180));
    this.grid.addTo(this.map);
    if (local) return;
    const layers = {};
    if (offline) {
      layers[`Offline: ${offline.name}`] = L.tileLayer(offline.url, {
        // below the archive's levels the grid shows (scaling z=min tiles down would ask for millions)
        minZoom: offline.min_zoom, maxNativeZoom: offline.max_zoom, maxZoom: 22, bounds: boundsOf(offline.bounds),
        attribution: offline.attribution, className: 'map-tiles-offline', crossOrigin: false,
      });
    }
    if (online) {
      layers.Online = L.tileLayer(online.url, {
        maxNativeZoom: online.max_zoom, maxZoom: 22, subdomains: online.subdomains, attribution: online.attribution,
        className: 'map-tiles-online', referrerPolicy: 'no-referrer',
      });
    }
    const names = Object.keys(layers);
    if (!names.length) return;
    layers[names[0]].addTo(this.map);
    if (names.length > 1) L.control.layers(layers, {}, { position: 'topleft' }).addTo(this.map);
  }

  basemapName() {
    const { online, offline } = this.basemaps || {};
    if (offline) return `WGS84 · offline tiles (${offline.name})`;
    if (online) return 'WGS84 · online tiles';
    return 'WGS84 · plain grid (no basemap configured)';
  }

  makeLayers() {
    const r = this.renderer;
    this.zoneLayer = L.layerGroup().addTo(this.map);  // first: under the routes, track and alerts
    this.bands = L.layerGroup().addTo(this.map);
    this.routeLines = L.layerGroup().addTo(this.map);
    this.coverageLayer = L.layerGroup().addTo(this.map);
    this.pipeline = L.layerGroup().addTo(this.map);
    this.trackLine = L.polyline([], { renderer: r, color: '#4ade80', weight: 2, opacity: 0.9, interactive: false, smoothFactor: 1.5 }).addTo(this.map);
    this.alertLayer = L.layerGroup().addTo(this.map);
    this.markers = new Map();
    this.uavLayer = null;
  }

  redrawAll() {
    if (this.zones) this.zones.draw();
    this.drawRoutes();
    this.drawCoverage();
    this.drawLive();
    this.drawAlerts();
    this.drawUav();
  }

  // ------------------------------------------------------------------ coordinates
  /** Local NED (m) -> the map's LatLng, or null when this frame cannot place it. */
  ned(n, e, d = 0) {
    if (![n, e].every(Number.isFinite)) return null;
    if (this.mode === 'local') return L.latLng(n, e);
    if (!this.home) return null;
    const [lat, lon] = nedToGeodetic(this.home, n, e, d);
    return L.latLng(lat, lon);
  }

  /** GeoJSON [lon, lat] -> LatLng (WGS84 only: nothing in the local frame). */
  lonlat(c) {
    return this.mode === 'local' || !Array.isArray(c) ? null : L.latLng(Number(c[1]), Number(c[0]));
  }

  alertLatLng(a) {
    const lat = num(pick(a, 'position.lat', 'lat'));
    const lon = num(pick(a, 'position.lon', 'lon'));
    if (this.mode !== 'local' && lat !== null && lon !== null) return L.latLng(lat, lon);
    const p = alertNed(a);
    return p ? this.ned(p[0], p[1], p[2] || 0) : null;
  }

  // ---------------------------------------------------------------------- routes
  async loadRoutes() {
    if (!this.basemaps.routes) return;
    try {
      const fc = await api('/routes');
      if (fc && Array.isArray(fc.features)) this.setRoutes(fc);
    } catch (err) {
      if (err.status !== 404) console.warn('routes load failed', err);
    }
  }

  /** Stored routes (GeoJSON FeatureCollection, WGS84): centre line, right-of-way band, tooltip. */
  setRoutes(fc) {
    this.routes = fc;
    if (this.map) this.drawRoutes();
  }

  drawRoutes() {
    this.bands.clearLayers();
    this.routeLines.clearLayers();
    let n = 0;
    for (const f of this.routes.features || []) {
      for (const line of lineParts(f.geometry)) {
        const pts = line.map((c) => this.lonlat(c)).filter(Boolean);
        if (pts.length < 2) continue;
        const p = f.properties || {};
        const width = Number(p.row_width_m) > 0 ? Number(p.row_width_m) : 0;  // full width, m
        if (width) {
          const band = L.polyline(pts, { renderer: this.renderer, color: '#22d3ee', opacity: 0.18, lineCap: 'butt', interactive: false });
          band.widthM = width;
          this.bands.addLayer(band);
        }
        const centre = L.polyline(pts, { renderer: this.renderer, color: '#38bdf8', weight: 3.5, opacity: 0.95 });
        centre.bindTooltip(routeLabel(p), { sticky: true, direction: 'top', className: 'map-tip' });
        this.routeLines.addLayer(centre);
        n += 1;
      }
    }
    this.el.dataset.routes = String(n);
    this.restyleBands();
  }

  /** Right-of-way bands are metres wide on the ground: their pixel width follows the zoom. */
  restyleBands() {
    if (!this.map || !this.bands) return;
    const lat = this.map.getCenter().lat;
    this.bands.eachLayer((b) => b.setStyle({ weight: bandPixels(this.map, b.widthM, lat) }));
  }

  // -------------------------------------------------------------------- coverage
  /** Patrolled stretches (GET /flights/{id}/coverage) drawn over the route. */
  setCoverage(cov) {
    this.coverage = cov;
    if (this.map) this.drawCoverage();
  }

  drawCoverage(untilT = Infinity) {
    this.coverageLayer.clearLayers();
    const stretches = (this.coverage && this.coverage.stretches) || [];
    let n = 0;
    for (const s of stretches) {
      if (!(Number(s.t_start) <= untilT)) continue;
      const pts = lineParts(s.geometry).flat().map((c) => this.lonlat(c)).filter(Boolean);
      if (pts.length < 2) continue;
      const line = L.polyline(pts, { renderer: this.renderer, color: '#a3e635', weight: 7, opacity: 0.55 });
      line.bindTooltip(`patrolled ${fmtKm(s.from_m)}–${fmtKm(s.to_m)}`, { sticky: true, className: 'map-tip' });
      this.coverageLayer.addLayer(line);
      n += 1;
    }
    this.el.dataset.stretches = String(n);
  }

  // ------------------------------------------------------------ live vehicle data
  setVehicle(id) {
    this.vehicle = id;
    this.live = { pipeline: [], track: [], alerts: [] };
    this.uav = null;
    this.userMoved = false;
    this.flightId = null;
    this.home = null;
    this.localOnly = false;
    this.geoLive = false;
    this.poll();
  }

  async poll() {
    if (!this.vehicle || !this.map || this.frozen) return;
    try {
      const r = await api(`/vehicles/${encodeURIComponent(this.vehicle)}/route`);
      this.live = { pipeline: r.pipeline || [], track: r.track || [], alerts: r.alerts || [] };
      this.onRoute(this.vehicle, this.live);
      if (r.flight_id != null && r.flight_id !== this.flightId) await this.loadFlight(r.flight_id);
    } catch (err) {
      if (err.status !== 404) console.warn('route load failed', err);
    }
    this.ensureMode();
    this.drawLive();
    this.drawAlerts();
    if (this.flightId != null) this.maybeLoadCoverage(this.flightId);
    if (!this.userMoved && !this.follow) this.fit(false);
  }

  async loadFlight(fid) {
    this.flightId = fid;
    try {
      const f = await api(`/flights/${fid}`);
      this.home = readHome(f.home) || this.home;
    } catch (err) {
      if (err.status !== 404) console.warn('flight load failed', err);
    }
  }

  /** Coverage is computed by the server against the stored routes: none without routes, and at
   * most every COVERAGE_MS (it changes as fast as the aircraft flies a footprint, not faster). */
  maybeLoadCoverage(fid) {
    const now = Date.now();
    if (!(this.routes.features || []).length || now - (this.coverageAt || 0) < COVERAGE_MS) return;
    this.coverageAt = now;
    this.loadCoverage(fid);
  }

  async loadCoverage(fid) {
    if (!this.basemaps.flight_records) return;
    try { this.setCoverage(await api(`/flights/${fid}/coverage`)); } catch (err) {
      if (err.status !== 404) console.warn('coverage load failed', err);
    }
  }

  /** Geo frame when a home position is known, else the local grid (only with a vehicle). */
  ensureMode() {
    if (!this.home && this.vehicle && this.live.track.length && !this.geoLive) this.localOnly = true;
    const want = this.home || !this.localOnly ? 'geo' : 'local';
    if (want !== this.mode) this.build(want);
    else if (this.home && !this.zoneHome && this.zones) this.zones.draw();  // local NED zones now placeable
    this.zoneHome = Boolean(this.home);
  }

  drawLive() {
    this.pipeline.clearLayers();
    for (const seg of this.live.pipeline) {
      const pts = seg.map((p) => this.ned(Number(p[0]), Number(p[1]), Number(p[2]) || 0)).filter(Boolean);
      if (pts.length === 2) this.pipeline.addLayer(L.polyline(pts, { renderer: this.renderer, color: '#ffd60a', weight: 2.5, dashArray: '6 4', interactive: false }));
    }
    if (this.frozen) return;
    const pts = this.live.track.map((t) => this.ned(Number(t[1]), Number(t[2]), Number(t[3]) || 0)).filter(Boolean);
    this.trackLine.setLatLngs(pts);
    this.el.dataset.trackPoints = String(pts.length);
    if (!this.uav && pts.length) this.moveUav(pts.at(-1), null);
  }

  onTelemetry(d) {
    if (!d || d.vehicle_id !== this.vehicle || this.frozen) return;
    const t = d.telemetry || {};
    const home = readHome(t.home);
    if (home && (!this.home || home.lat !== this.home.lat || home.lon !== this.home.lon)) { this.home = home; this.ensureMode(); }
    const { heading } = readTelemetry(t);
    let ll = null;
    const lat = num(t.lat);
    const lon = num(t.lon);
    if (lat !== null && lon !== null && (lat !== 0 || lon !== 0)) {
      this.geoLive = true;
      if (this.mode === 'geo') ll = L.latLng(lat, lon);
    }
    const ned = pick(t, 'local_ned', 'position_ned', 'ned');
    if (!ll && Array.isArray(ned) && ned.length >= 2) ll = this.ned(Number(ned[0]), Number(ned[1]), Number(ned[2]) || 0);
    if (!ll && !this.home && !this.geoLive && Array.isArray(ned) && ned.length >= 2) {  // no home: local grid
      this.localOnly = true;
      this.ensureMode();
      ll = this.ned(Number(ned[0]), Number(ned[1]));
    }
    if (ll) this.moveUav(ll, heading);
  }

  /** Put the aircraft at ``latlng`` (heading in degrees, null = keep). */
  moveUav(latlng, heading) {
    this.uav = { latlng, heading: heading ?? (this.uav ? this.uav.heading : 0) };
    this.drawUav();
    if (this.updates.length >= 2000) this.updates.splice(0, 1000);
    this.updates.push({ t: Date.now(), lat: latlng.lat, lng: latlng.lng });
    if (this.follow) this.centreOnUav();
  }

  drawUav() {
    if (!this.map) return;
    if (!this.uav) { if (this.uavLayer) this.uavLayer.remove(); this.uavLayer = null; return; }
    if (!this.uavLayer) this.uavLayer = uavMarker(this.uav.latlng).addTo(this.map);
    else this.uavLayer.setLatLng(this.uav.latlng);
    setUavHeading(this.uavLayer, this.uav.heading);
    this.el.dataset.uav = `${this.uav.latlng.lat.toFixed(7)},${this.uav.latlng.lng.toFixed(7)}`;
  }

  centreOnUav() {
    if (this.uav && this.map) this.map.panTo(this.uav.latlng, { animate: false });
  }

  setFollow(on) {
    this.follow = on;
    const btn = $('#map-follow');
    if (btn) btn.setAttribute('aria-pressed', String(on));
  }

  /** The aircraft's track as LatLngs (history replay, benchmarks). */
  setTrack(latlngs) {
    this.trackLine.setLatLngs(latlngs);
    this.el.dataset.trackPoints = String(latlngs.length);
  }

  // ---------------------------------------------------------------------- alerts
  /** Alerts from the alerts panel (full records); positions in WGS84 or local NED. */
  setAlerts(alerts) {
    this.alerts = new Map(alerts.map((a) => [String(a.id), a]));
    if (this.map && !this.frozen) this.drawAlerts();
  }

  allAlerts() {
    const m = new Map();
    for (const a of this.live.alerts) {
      const id = a.id ?? a.alert_id;
      if (id !== undefined && id !== null) m.set(String(id), { ...a, id });
    }
    for (const [id, a] of this.alerts) m.set(id, { ...m.get(id), ...a });
    return [...m.values()];
  }

  /** Markers are kept by id and restyled in place: 1 k alerts, updated every second, stay cheap. */
  drawAlerts(list = this.allAlerts()) {
    const seen = new Set();
    for (const a of list) {
      const ll = this.alertLatLng(a);
      if (!ll) continue;
      const id = String(a.id);
      seen.add(id);
      let m = this.markers.get(id);
      if (!m) {
        m = L.circleMarker(ll, { renderer: this.renderer, ...alertStyle(a, this.alertRadius()) });
        m.bindTooltip(`#${id} ${a.class || ''}`, { direction: 'top', offset: [0, -6], className: 'map-tip' });
        m.on('click', () => m.bindPopup(alertPopup(m.alert, this.onAlertClick), { maxWidth: 200 }).openPopup());
        this.alertLayer.addLayer(m);
        this.markers.set(id, m);
      } else {
        m.setLatLng(ll);
        if (m.alert.status !== a.status) m.setStyle(alertStyle(a, m.getRadius()));
      }
      m.alert = a;
    }
    for (const [id, m] of this.markers) if (!seen.has(id)) { this.alertLayer.removeLayer(m); this.markers.delete(id); }
    this.el.dataset.alerts = String(this.markers.size);
  }

  alertRadius() {
    return alertRadius(this.map.getZoom(), this.mode === 'local');
  }

  resizeAlerts() {
    const r = this.alertRadius();
    for (const m of this.markers.values()) if (m.getRadius() !== r) m.setStyle(alertStyle(m.alert, r));
  }

  /** Open the pop-up of alert ``id`` (tests, the alerts panel). Returns false when not on the map. */
  openAlert(id) {
    const m = this.markers.get(String(id));
    if (!m) return false;
    this.map.panTo(m.getLatLng(), { animate: false });
    m.fire('click');
    return true;
  }

  // ------------------------------------------------------------------------ view
  fit(reset = true) {
    if (!this.map) return;
    const b = L.latLngBounds([]);
    for (const g of [this.zoneLayer, this.routeLines, this.coverageLayer, this.pipeline, this.alertLayer]) {
      g.eachLayer((l) => b.extend(l.getBounds ? l.getBounds() : l.getLatLng()));
    }
    if (this.trackLine.getLatLngs().length) b.extend(this.trackLine.getBounds());
    if (this.uav) b.extend(this.uav.latlng);
    if (!b.isValid()) return;
    this.map.fitBounds(b.pad(0.08), { animate: false, maxZoom: this.mode === 'local' ? 9 : 18 });
    if (reset) this.userMoved = false;
  }
}

/** MBTiles bounds [west, south, east, north] -> LatLngBounds (no tile is asked for outside). */
function boundsOf(b) {
  return Array.isArray(b) && b.length === 4 ? L.latLngBounds([b[1], b[0]], [b[3], b[2]]) : undefined;
}

function lineParts(g) {
  if (!g) return [];
  if (g.type === 'LineString') return [g.coordinates];
  if (g.type === 'MultiLineString') return g.coordinates;
  return [];
}

function fmtKm(m) {
  const v = Number(m);
  return Number.isFinite(v) ? (v >= 1000 ? `${(v / 1000).toFixed(2)} km` : `${v.toFixed(0)} m`) : '?';
}

function routeLabel(p) {
  const parts = [p.name || `route ${p.id}`];
  if (Number(p.length_m) > 0) parts.push(fmtKm(p.length_m));
  if (Number(p.diameter_m) > 0) parts.push(`Ø ${Number(p.diameter_m).toFixed(2)} m`);
  if (Number(p.row_width_m) > 0) parts.push(`right-of-way ${Number(p.row_width_m).toFixed(0)} m`);
  return parts.join(' · ');
}
