// Building blocks of the course map (map.js): the plain metric grid, the cursor read-out and
// follow-aircraft controls, the aircraft icon, alert styles and pop-ups, right-of-way widths.
// Everything is drawn by Leaflet's canvas renderer or plain DOM; no inline style attributes
// (the page's CSP has no 'unsafe-inline'), styles are set through the CSSOM.

import * as L from '../vendor/leaflet/leaflet-src.esm.js';
import { fmtLatLon, niceStep } from './geo.js';
import { el, timeOfDay } from './util.js';

const EARTH_M = 40075016.686;   // equatorial circumference, m (Web Mercator scale at zoom 0 x 256)

/** Ground metres per screen pixel at the map's current zoom (at ``lat`` for Web Mercator). */
export function metresPerPixel(map, lat) {
  const z = map.getZoom();
  if (map.options.crs === L.CRS.Simple) return 1 / 2 ** z;
  return (EARTH_M * Math.cos((lat * Math.PI) / 180)) / (256 * 2 ** z);
}

/** Stroke width in pixels of a band ``width_m`` wide on the ground (at least 1 px). */
export function bandPixels(map, width_m, lat) {
  return Math.max(1, width_m / metresPerPixel(map, lat));
}

/** Plain grid (no basemap): lines every 1/2/5 x 10^k ground metres, ~4 per 256 px tile.
 * ``k`` = Web Mercator metres per ground metre (1/cos(lat) about the area shown; 1 locally). */
export function gridLayer(k) {
  const Grid = L.GridLayer.extend({
    createTile(coords) {
      const tile = document.createElement('canvas');
      const size = this.getTileSize();
      tile.width = size.x;
      tile.height = size.y;
      drawGridTile(this._map, tile, coords, k);
      return tile;
    },
  });
  return new Grid({ className: 'map-grid', zIndex: 0, noWrap: true });
}

function drawGridTile(map, canvas, coords, k) {
  const ctx = canvas.getContext('2d');
  ctx.fillStyle = '#0d131b';
  ctx.fillRect(0, 0, canvas.width, canvas.height);
  const crs = map.options.crs;
  const nwPx = coords.scaleBy(L.point(canvas.width, canvas.height));
  const p0 = crs.project(map.unproject(nwPx, coords.z));
  const p1 = crs.project(map.unproject(nwPx.add([canvas.width, canvas.height]), coords.z));
  const stepProj = niceStep(Math.abs(p1.x - p0.x) / k / 4) * k;
  if (!(stepProj > 0) || !Number.isFinite(p0.x + p0.y + p1.x + p1.y)) return;
  ctx.strokeStyle = '#1f2a3a';
  ctx.lineWidth = 1;
  ctx.beginPath();
  for (const [a, b, len, vertical] of [[p0.x, p1.x, canvas.width, true], [p0.y, p1.y, canvas.height, false]]) {
    if (a === b) continue;
    const first = Math.ceil(Math.min(a, b) / stepProj);
    const last = Math.floor(Math.max(a, b) / stepProj);
    for (let i = first; i <= last && i - first < 64; i++) {
      const w = Math.round(((i * stepProj - a) / (b - a)) * len) + 0.5;
      if (vertical) { ctx.moveTo(w, 0); ctx.lineTo(w, canvas.height); } else { ctx.moveTo(0, w); ctx.lineTo(canvas.width, w); }
    }
  }
  ctx.stroke();
}

/** Bottom-left read-out of the cursor: latitude/longitude, or north/east metres locally. */
export function cursorControl(local) {
  const Ctl = L.Control.extend({
    onAdd(map) {
      const div = el('div', { class: 'map-cursor mono small', id: 'map-cursor', text: '—' });
      map.on('mousemove', (ev) => {
        const { lat, lng } = ev.latlng;
        div.textContent = local ? `N ${lat.toFixed(2)} m · E ${lng.toFixed(2)} m` : fmtLatLon(lat, lng);
      });
      map.on('mouseout', () => { div.textContent = '—'; });
      L.DomEvent.disableClickPropagation(div);
      return div;
    },
  });
  return new Ctl({ position: 'bottomleft' });
}

/** A toggle button on the map (follow aircraft): ``onChange(pressed)``. */
export function toggleControl({ id, text, title, pressed, onChange }) {
  const Ctl = L.Control.extend({
    onAdd() {
      const btn = el('button', { type: 'button', id, class: 'map-toggle btn btn-small', title, 'aria-pressed': String(pressed), text });
      L.DomEvent.disableClickPropagation(btn);
      btn.addEventListener('click', () => {
        const now = btn.getAttribute('aria-pressed') !== 'true';
        btn.setAttribute('aria-pressed', String(now));
        onChange(now);
      });
      return btn;
    },
  });
  return new Ctl({ position: 'topright' });
}

const UAV_SVG = '<svg class="map-uav-svg" viewBox="-12 -12 24 24" width="24" height="24" aria-hidden="true">'
  + '<path d="M0,-11 L7,8 L0,4 L-7,8 Z" fill="#e6edf3" stroke="#0b0f14" stroke-width="1.5"/></svg>';

/** The aircraft: a marker whose arrow turns with the heading (degrees from north, clockwise). */
export function uavMarker(latlng) {
  const icon = L.divIcon({ className: 'map-uav', html: UAV_SVG, iconSize: [24, 24], iconAnchor: [12, 12] });
  return L.marker(latlng, { icon, keyboard: false, interactive: false, zIndexOffset: 1000 });
}

export function setUavHeading(marker, heading) {
  const svg = marker.getElement() && marker.getElement().querySelector('svg');
  if (svg) svg.style.transform = `rotate(${Number(heading) || 0}deg)`;
}

export const STATUS_COLOUR = { new: '#f05252', acknowledged: '#f5a524', dismissed: '#64748b', resolved: '#4ade80' };

/** Marker radius (px) for a zoom level: full size close up, small dots over a long route, so
 * that a thousand alerts along 50 km do not merge into one black band. */
export function alertRadius(zoom, local) {
  const z = local ? zoom + 16 : zoom;  // local grid: zoom 0 = 1 px/m, about Web Mercator 16-17
  return z >= 14 ? 7 : z >= 11 ? 5 : 3;
}

export function alertStyle(a, radius = 7) {
  return { radius, color: '#0b0f14', weight: radius >= 5 ? 2 : 0, stroke: radius >= 5, fillOpacity: 0.95, fillColor: STATUS_COLOUR[a.status] || '#f05252' };
}

/** Pop-up of an alert: thumbnail (snapshot when no thumbnail), class, status, time, "Open". */
export function alertPopup(a, onOpen) {
  const src = a.thumbnail_url || a.snapshot_url;
  const img = src ? el('img', { class: 'map-pop-img', src, alt: `snapshot of alert ${a.id}`, width: 160, height: 120 }) : null;
  const cls = a.class || a.class_name || 'intruder';
  return el('div', { class: 'map-pop', dataset: { alertId: a.id } },
    img,
    el('div', { class: 'map-pop-title', text: `#${a.id} ${cls}` }),
    el('div', { class: 'small muted', text: `${a.status || 'new'} · ${timeOfDay(a.first_seen)}` }),
    el('button', { type: 'button', class: 'btn btn-small map-pop-open', text: 'Details', onclick: () => onOpen(String(a.id)) }));
}
