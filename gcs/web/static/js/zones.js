// Permitted-works zones on the course map (issue #17 item 4; API: /api/v1/zones, gcs/api/zones.py).
//
// Shown: every zone not deleted, drawn by the map's canvas renderer (one canvas: the alerts and
// routes above stay clickable) — active zones green with a hatched fill, expired or not yet
// valid ones grey and dashed; hover = name, note and validity window (local time and UTC);
// click = a pop-up with, for operators, "Delete zone".
// Made by operators (the controls stay hidden for viewers; the server enforces the role anyway):
//   * Import: a GeoJSON file (FeatureCollection / Feature / bare geometry); each Polygon or
//     MultiPolygon becomes one zone, its properties name / note / valid_from / valid_to / frame
//     winning over the form's values.
//   * Draw: click the vertices, double-click or "Finish" closes the polygon, Esc cancels.
// Frames: on the geographic map a zone is WGS84 ([lon, lat] degrees); on the local grid (no home)
// a drawn zone is local NED ([east, north] metres). Local NED zones show on the geographic map
// when the home is known; WGS84 zones cannot be placed on the local grid and are not drawn there.
// Every server value goes into the page as text, never as HTML.

import * as L from '../vendor/leaflet/leaflet-src.esm.js';
import { api } from './api.js';
import { $, el, localTime, parseTime } from './util.js';

const RELOAD_MS = 30000;
const ROLE_RANK = { viewer: 0, operator: 1, admin: 2 };
const ACTIVE = '#4ade80';
const INACTIVE = '#94a3b8';
const MAX_IMPORT = 200;     // zones per file: one POST each; more is a mistake, not a permit list
const SAME_VERTEX_PX = 4;   // a double-click's two clicks land within a few pixels: one vertex

let hatchPattern = null;

/** Diagonal green hatching as a canvas pattern (the map draws on a canvas: no SVG <pattern>). */
function hatch() {
  if (hatchPattern) return hatchPattern;
  const c = document.createElement('canvas');
  c.width = 10;
  c.height = 10;
  const ctx = c.getContext('2d');
  ctx.strokeStyle = ACTIVE;
  ctx.lineWidth = 2;
  ctx.beginPath();
  for (const o of [-10, 0, 10]) { ctx.moveTo(o, 10); ctx.lineTo(o + 10, 0); }
  ctx.stroke();
  hatchPattern = ctx.createPattern(c, 'repeat');
  return hatchPattern;
}

/** 'active' | 'expired' | 'future' | 'inactive' at ``now`` (ms), from the server's fields. */
export function zoneState(z, now = Date.now()) {
  if (z.active) return 'active';
  const to = parseTime(z.valid_to);
  const from = parseTime(z.valid_from);
  if (to !== null && to <= now) return 'expired';
  if (from !== null && from > now) return 'future';
  return 'inactive';
}

export function zoneStyle(state) {
  if (state === 'active') return { color: ACTIVE, weight: 2.5, opacity: 1, fillColor: hatch(), fillOpacity: 0.6, dashArray: null };
  return { color: INACTIVE, weight: 2, opacity: 0.9, fillColor: INACTIVE, fillOpacity: 0.08, dashArray: '6 5' };
}

/** "2026-12-21 23:10 local (22:10 UTC)"; '…' for an open end. */
export function fmtWhen(v) {
  const t = parseTime(v);
  if (t === null) return '…';
  const d = new Date(t);
  const day = d.toLocaleDateString('sv-SE');  // ISO-like YYYY-MM-DD in the operator's time zone
  return `${day} ${localTime(t).slice(0, 5)} local (${d.toISOString().slice(0, 16).replace('T', ' ')} UTC)`;
}

export function validityText(z) {
  return `valid ${fmtWhen(z.valid_from)} – ${z.valid_to ? fmtWhen(z.valid_to) : 'open-ended'}`;
}

const STATE_TEXT = { active: 'active', expired: 'expired', future: 'not yet valid', inactive: 'inactive' };

function zoneTooltip(z, state) {
  return el('div', { class: 'zone-tip' },
    el('strong', { text: `Permitted works: ${z.name}` }), el('span', { class: 'muted', text: ` · ${STATE_TEXT[state]}` }),
    z.note ? el('div', { text: z.note }) : null,
    el('div', { class: 'small', text: validityText(z) }));
}

/** Polygons of a GeoJSON Polygon/MultiPolygon as lists of rings of positions. */
function polygonsOf(g) {
  if (!g) return [];
  if (g.type === 'Polygon') return [g.coordinates];
  if (g.type === 'MultiPolygon') return g.coordinates;
  return [];
}

/** Each Polygon/MultiPolygon of a parsed GeoJSON document as {geometry, properties}. */
export function zoneFeatures(doc) {
  if (!doc || typeof doc !== 'object') return [];
  if (doc.type === 'FeatureCollection') return (doc.features || []).flatMap((f) => zoneFeatures(f));
  if (doc.type === 'Feature') {
    const g = doc.geometry;
    if (g && g.type === 'GeometryCollection') return (g.geometries || []).flatMap((x) => zoneFeatures({ type: 'Feature', geometry: x, properties: doc.properties }));
    return g && (g.type === 'Polygon' || g.type === 'MultiPolygon') ? [{ geometry: g, properties: doc.properties || {} }] : [];
  }
  return doc.type === 'Polygon' || doc.type === 'MultiPolygon' ? [{ geometry: doc, properties: {} }] : [];
}

/** A datetime-local input's value (operator's time zone) as ISO 8601 UTC, or undefined. */
function inputTime(id) {
  const v = $(id).value;
  const t = v ? new Date(v).getTime() : NaN;
  return Number.isFinite(t) ? new Date(t).toISOString() : undefined;
}

export class ZoneLayer {
  /** ``course`` is the CourseMap (its map, renderer, frame and home). */
  constructor(course) {
    this.course = course;
    this.zones = [];
    this.shapes = new Map();   // id -> L.Polygon
    this.role = null;
    this.drawing = null;       // {points: LatLng[], preview: L.Polyline} while drawing
    this.bindControls();
    this.loadRole();
    this.load();
    setInterval(() => this.load(), RELOAD_MS);
  }

  get canEdit() { return (ROLE_RANK[this.role] ?? -1) >= ROLE_RANK.operator; }

  async loadRole() {
    try {
      const me = await api('/auth/me');
      this.role = me.role || null;
    } catch (err) { console.warn('who am I failed', err); }
    $('#zone-tools').hidden = !this.canEdit;
    this.course.el.dataset.zoneRole = this.role || 'unknown';
  }

  async load() {
    try { this.zones = await api('/zones'); } catch (err) {
      this.zones = [];
      if (err.status !== 404) this.message(`zones: ${err.message}`, true);
    }
    this.draw();
  }

  message(text, error = false) {
    const m = $('#zone-msg');
    m.textContent = String(text).split('\n')[0].slice(0, 300);
    m.classList.toggle('zone-error', error);
  }

  // -------------------------------------------------------------------- display
  /** Zone position -> the map's LatLng (null when this frame cannot place it). */
  toLatLng(z, c) {
    if (!Array.isArray(c) || c.length < 2) return null;
    const [x, y] = [Number(c[0]), Number(c[1])];
    if (z.frame === 'local_ned') return this.course.ned(y, x);
    return this.course.mode === 'local' ? null : L.latLng(y, x);
  }

  ringsOf(z) {
    return polygonsOf(z.geometry).map((poly) => poly.map((ring) => ring.map((c) => this.toLatLng(z, c)))
      .filter((r) => r.length >= 3 && r.every(Boolean)));
  }

  /** Draw the zones into the map's zone layer. A zone whose record, state and frame did not
   * change keeps its shape, so a reload (every RELOAD_MS) leaves open pop-ups and tooltips alone;
   * a new map (another frame) starts from scratch. */
  draw() {
    const layer = this.course.zoneLayer;
    if (!layer) return;
    if (layer !== this.drawnInto) { this.shapes.clear(); this.drawnInto = layer; }
    const keep = new Set();
    for (const z of this.zones) {
      const state = zoneState(z);
      const key = JSON.stringify([z, state, this.course.mode, this.course.home]);
      const id = String(z.id);
      const old = this.shapes.get(id);
      if (old && old.zoneKey === key) { keep.add(id); continue; }
      if (old) layer.removeLayer(old);
      this.shapes.delete(id);
      const shape = this.shape(z, state);
      if (!shape) continue;
      shape.zoneKey = key;
      layer.addLayer(shape);
      this.shapes.set(id, shape);
      keep.add(id);
    }
    for (const [id, s] of this.shapes) if (!keep.has(id)) { layer.removeLayer(s); this.shapes.delete(id); }
    const states = [...this.shapes.values()].map((s) => s.zoneState);
    this.course.el.dataset.zones = String(this.shapes.size);
    this.course.el.dataset.zonesActive = String(states.filter((s) => s === 'active').length);
  }

  /** One zone's polygon with its tooltip and pop-up, or null when this frame cannot place it. */
  shape(z, state) {
    const rings = this.ringsOf(z).filter((r) => r.length);
    if (!rings.length) return null;
    const shape = L.polygon(rings, { renderer: this.course.renderer, ...zoneStyle(state) });
    shape.zone = z;
    shape.zoneState = state;
    shape.bindTooltip(zoneTooltip(z, state), { sticky: true, direction: 'top', className: 'map-tip' });
    shape.on('click', () => !this.drawing && shape.bindPopup(this.popup(z, state), { maxWidth: 260 }).openPopup());
    return shape;
  }

  popup(z, state) {
    const del = this.canEdit ? el('button', { type: 'button', class: 'btn btn-small btn-danger zone-delete', text: 'Delete zone',
      onclick: () => this.remove(z.id) }) : null;
    return el('div', { class: 'map-pop zone-pop', dataset: { zoneId: z.id } },
      el('div', { class: 'map-pop-title', text: `Zone #${z.id} ${z.name}` }),
      el('div', { class: 'small', text: STATE_TEXT[state] }),
      z.note ? el('div', { class: 'small', text: z.note }) : null,
      el('div', { class: 'small muted', text: validityText(z) }),
      z.created_by ? el('div', { class: 'small muted', text: `by ${z.created_by}` }) : null,
      del);
  }

  /** Open zone ``id``'s pop-up (tests, links). False when it is not on the map. */
  openZone(id) {
    const s = this.shapes.get(String(id));
    if (!s) return false;
    s.fire('click');
    return true;
  }

  // -------------------------------------------------------------------- writes
  async remove(id) {
    try {
      await api(`/zones/${encodeURIComponent(id)}`, { method: 'DELETE' });
      this.course.map.closePopup();
      this.message(`zone #${id} deleted`);
    } catch (err) { this.message(`delete failed: ${err.message}`, true); }
    await this.load();
  }

  /** POST one zone; form values fill what ``props`` does not say. Returns the zone or null. */
  async create(geometry, frame, props = {}, fallbackName = 'zone') {
    const body = {
      name: String(props.name || $('#zone-name').value.trim() || fallbackName).slice(0, 128),
      note: props.note ?? ($('#zone-note').value.trim() || undefined),
      frame: props.frame || frame,
      geometry,
      valid_from: props.valid_from ?? inputTime('#zone-from'),
      valid_to: props.valid_to ?? inputTime('#zone-to'),
    };
    try { return await api('/zones', { method: 'POST', body }); } catch (err) {
      this.message(`zone "${body.name}" refused: ${err.message}`, true);
      return null;
    }
  }

  async importFile(file) {
    let doc;
    try { doc = JSON.parse(await file.text()); } catch (err) {
      this.message(`${file.name}: not JSON (${err.message})`, true);
      return;
    }
    const feats = zoneFeatures(doc);
    if (!feats.length) { this.message(`${file.name}: no Polygon or MultiPolygon in it`, true); return; }
    if (feats.length > MAX_IMPORT) { this.message(`${file.name}: ${feats.length} polygons, more than ${MAX_IMPORT} per file`, true); return; }
    let ok = 0;
    for (const [i, f] of feats.entries()) {
      if (await this.create(f.geometry, 'wgs84', f.properties, `${file.name.replace(/\.[^.]*$/, '')} ${i + 1}`)) ok += 1;
    }
    await this.load();
    if (ok === feats.length) this.message(`${file.name}: ${ok} zone${ok === 1 ? '' : 's'} imported`);
    else this.message(`${file.name}: ${ok} of ${feats.length} imported; ${$('#zone-msg').textContent}`, true);
  }

  // -------------------------------------------------------------------- drawing
  bindControls() {
    $('#zone-draw').addEventListener('click', () => this.startDrawing());
    $('#zone-finish').addEventListener('click', () => this.finishDrawing());
    $('#zone-cancel').addEventListener('click', () => this.cancelDrawing());
    $('#zone-details').addEventListener('click', (ev) => {
      const open = $('#zone-form').hidden;
      $('#zone-form').hidden = !open;
      ev.currentTarget.setAttribute('aria-expanded', String(open));
    });
    $('#zone-import').addEventListener('change', async (ev) => {
      const input = ev.target;
      for (const f of [...input.files]) await this.importFile(f);
      input.value = '';
    });
    document.addEventListener('keydown', (ev) => {
      if (ev.key === 'Escape' && this.drawing) { this.cancelDrawing(); ev.preventDefault(); }
    });
  }

  startDrawing() {
    if (this.drawing) return;
    const map = this.course.map;
    const preview = L.polyline([], { renderer: this.course.renderer, color: '#facc15', weight: 2, dashArray: '4 4', interactive: false }).addTo(map);
    this.drawing = { points: [], preview, map };
    this.onMapClick = (ev) => this.addVertex(ev.latlng);
    this.onMapDblClick = () => this.finishDrawing();
    map.doubleClickZoom.disable();
    map.on('click', this.onMapClick);
    map.on('dblclick', this.onMapDblClick);
    this.setDrawingUi(true);
    this.message('drawing: click the corners; double-click or Finish closes the zone, Esc cancels');
  }

  addVertex(latlng) {
    const d = this.drawing;
    if (!d) return;
    const last = d.points.at(-1);
    if (last && d.map.latLngToContainerPoint(last).distanceTo(d.map.latLngToContainerPoint(latlng)) < SAME_VERTEX_PX) return;
    d.points.push(latlng);
    d.preview.setLatLngs([...d.points, d.points[0]]);
    this.course.el.dataset.zoneVertices = String(d.points.length);
  }

  stopDrawing() {
    const d = this.drawing;
    if (!d) return null;
    d.map.off('click', this.onMapClick);
    d.map.off('dblclick', this.onMapDblClick);
    d.map.doubleClickZoom.enable();
    d.preview.remove();
    this.drawing = null;
    this.setDrawingUi(false);
    delete this.course.el.dataset.zoneVertices;
    return d;
  }

  cancelDrawing() {
    if (this.stopDrawing()) this.message('drawing cancelled');
  }

  async finishDrawing() {
    const d = this.drawing;
    if (!d) return;
    if (d.points.length < 3) { this.message('a zone needs at least 3 corners', true); return; }
    this.stopDrawing();
    const local = this.course.mode === 'local';  // local grid: lat = north, lng = east (metres)
    const ring = d.points.map((p) => [Number(p.lng.toFixed(local ? 3 : 7)), Number(p.lat.toFixed(local ? 3 : 7))]);
    ring.push([...ring[0]]);
    const z = await this.create({ type: 'Polygon', coordinates: [ring] }, local ? 'local_ned' : 'wgs84', {}, 'drawn zone');
    await this.load();
    if (z) this.message(`zone #${z.id} "${z.name}" saved`);
  }

  /** Buttons are enabled/disabled, never shown/hidden: the row (and so the map) keeps its size. */
  setDrawingUi(on) {
    $('#zone-draw').disabled = on;
    $('#zone-finish').disabled = !on;
    $('#zone-cancel').disabled = !on;
    this.course.el.classList.toggle('is-drawing', on);
    this.course.el.dataset.drawing = String(on);
  }
}
