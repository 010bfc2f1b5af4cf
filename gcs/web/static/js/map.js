// Course map: tile-free SVG plot of the accumulated pipeline route, the UAV track and the alerts
// in the flight's local NED frame (north up, east right, metres). Drag to pan, wheel to zoom,
// "Fit" (or f) to frame all data. Nothing is loaded from outside the GCS.

import { api } from './api.js';
import { $, num, pick } from './util.js';

const SVG_NS = 'http://www.w3.org/2000/svg';

function s(tag, attrs = {}, text) {
  const n = document.createElementNS(SVG_NS, tag);
  for (const [k, v] of Object.entries(attrs)) if (v !== undefined && v !== null) n.setAttribute(k, String(v));
  if (text !== undefined) n.textContent = text;
  return n;
}

function niceStep(span) {
  const raw = span / 5;
  const p = 10 ** Math.floor(Math.log10(raw));
  for (const m of [1, 2, 5, 10]) if (m * p >= raw) return m * p;
  return 10 * p;
}

function fmtLen(m) {
  if (m >= 1000) return `${(m / 1000).toFixed(m >= 10000 ? 0 : 1)} km`;
  if (m >= 1) return `${m.toFixed(m >= 10 ? 0 : 1)} m`;
  return `${(m * 100).toFixed(m >= 0.1 ? 0 : 1)} cm`;
}

export function alertNed(a) {
  const p = pick(a, 'position.local_ned', 'local_ned', 'ned');
  return Array.isArray(p) && p.length >= 2 ? p.map(Number) : null;
}

export class CourseMap {
  constructor({ onAlertClick, onRoute } = {}) {
    this.svg = $('#map-svg');
    this.onAlertClick = onAlertClick || (() => {});
    this.onRoute = onRoute || (() => {});
    this.vehicle = null;
    this.data = { pipeline: [], track: [], alerts: [] };
    this.extraAlerts = new Map();
    this.uav = null;             // [n, e, d] from telemetry
    this.heading = null;
    this.view = null;            // {cx, cy, scale}: centre in (east, north), pixels per metre
    this.userMoved = false;
    this.bind();
    new ResizeObserver(() => this.render()).observe(this.svg);
    setInterval(() => this.poll(), 2000);
  }

  bind() {
    $('#map-fit').addEventListener('click', () => this.fit());
    let drag = null;
    this.svg.addEventListener('pointerdown', (ev) => {
      if (ev.target.closest('.map-alert')) return;
      drag = { x: ev.clientX, y: ev.clientY };
      this.svg.setPointerCapture(ev.pointerId);
    });
    this.svg.addEventListener('pointermove', (ev) => {
      if (!drag || !this.view) return;
      this.view.cx -= (ev.clientX - drag.x) / this.view.scale;
      this.view.cy += (ev.clientY - drag.y) / this.view.scale;
      drag = { x: ev.clientX, y: ev.clientY };
      this.userMoved = true;
      this.render();
    });
    this.svg.addEventListener('pointerup', () => { drag = null; });
    this.svg.addEventListener('wheel', (ev) => {
      if (!this.view) return;
      ev.preventDefault();
      const f = Math.exp(-ev.deltaY * 0.0015);
      const r = this.svg.getBoundingClientRect();
      const [e, n] = this.toWorld(ev.clientX - r.left, ev.clientY - r.top);
      this.view.scale *= f;
      const [e2, n2] = this.toWorld(ev.clientX - r.left, ev.clientY - r.top);
      this.view.cx += e - e2;
      this.view.cy += n - n2;
      this.userMoved = true;
      this.render();
    }, { passive: false });
  }

  setVehicle(id) {
    this.vehicle = id;
    this.data = { pipeline: [], track: [], alerts: [] };
    this.uav = null;
    this.userMoved = false;
    this.view = null;
    this.poll();
  }

  async poll() {
    if (!this.vehicle) { this.render(); return; }
    try {
      const r = await api(`/vehicles/${encodeURIComponent(this.vehicle)}/route`);
      this.data = { pipeline: r.pipeline || [], track: r.track || [], alerts: r.alerts || [] };
      this.onRoute(this.vehicle, this.data);
      $('#map-frame').textContent = r.frame === 'local_ned' || !r.frame ? 'local NED · north up' : String(r.frame);
    } catch (err) {
      if (err.status !== 404) console.warn('route load failed', err);
    }
    if (!this.userMoved) this.fit(false);
    this.render();
  }

  onTelemetry(d) {
    if (!d || d.vehicle_id !== this.vehicle) return;
    const t = d.telemetry || {};
    const ned = pick(t, 'local_ned', 'position_ned', 'ned');
    if (Array.isArray(ned) && ned.length >= 2) this.uav = ned.map(Number);
    const h = num(pick(t, 'heading_deg', 'heading', 'hdg'));
    const yaw = num(pick(t, 'yaw'));
    this.heading = h !== null ? h : yaw !== null ? (yaw * 180) / Math.PI : this.heading;
  }

  /** Alerts from the alerts panel (positions may arrive before the route endpoint has them). */
  setAlerts(alerts) {
    this.extraAlerts = new Map(alerts.filter((a) => alertNed(a)).map((a) => [String(a.id), a]));
    this.render();
  }

  points() {
    const pts = [];
    for (const seg of this.data.pipeline) for (const p of seg) pts.push([Number(p[1]), Number(p[0])]);
    for (const t of this.data.track) pts.push([Number(t[2]), Number(t[1])]);
    for (const a of this.allAlerts()) { const p = alertNed(a); pts.push([p[1], p[0]]); }
    if (this.uav) pts.push([this.uav[1], this.uav[0]]);
    return pts.filter(([e, n]) => Number.isFinite(e) && Number.isFinite(n));
  }

  allAlerts() {
    // The panel's alerts (full records) win over the route endpoint's short ones ({alert_id, ...}).
    const m = new Map();
    for (const a of this.data.alerts) {
      const id = a.id ?? a.alert_id;
      if (id !== undefined && id !== null && alertNed(a)) m.set(String(id), { ...a, id });
    }
    for (const [id, a] of this.extraAlerts) m.set(id, { ...m.get(id), ...a });
    return [...m.values()];
  }

  fit(render = true) {
    const pts = this.points();
    const r = this.svg.getBoundingClientRect();
    if (!pts.length || !r.width) return;
    let [minE, minN, maxE, maxN] = [Infinity, Infinity, -Infinity, -Infinity];
    for (const [e, n] of pts) { minE = Math.min(minE, e); maxE = Math.max(maxE, e); minN = Math.min(minN, n); maxN = Math.max(maxN, n); }
    const span = Math.max(maxE - minE, maxN - minN, 0.5);
    const scale = Math.min((r.width - 60) / Math.max(maxE - minE, span * 0.2), (r.height - 60) / Math.max(maxN - minN, span * 0.2));
    this.view = { cx: (minE + maxE) / 2, cy: (minN + maxN) / 2, scale: Math.max(scale, 1e-6) };
    if (render) { this.userMoved = false; this.render(); }
  }

  toScreen(e, n) {
    const r = this.svg.getBoundingClientRect();
    return [r.width / 2 + (e - this.view.cx) * this.view.scale, r.height / 2 - (n - this.view.cy) * this.view.scale];
  }

  toWorld(x, y) {
    const r = this.svg.getBoundingClientRect();
    return [this.view.cx + (x - r.width / 2) / this.view.scale, this.view.cy - (y - r.height / 2) / this.view.scale];
  }

  render() {
    const svg = this.svg;
    const r = svg.getBoundingClientRect();
    if (!r.width || !r.height) return;
    svg.setAttribute('viewBox', `0 0 ${r.width} ${r.height}`);
    const kids = [];
    if (!this.view) {
      kids.push(s('text', { x: r.width / 2, y: r.height / 2, 'text-anchor': 'middle', fill: '#9fb0c2', 'font-size': 13 },
        this.vehicle ? 'No course yet' : 'No vehicle'));
      svg.replaceChildren(...kids);
      svg.dataset.routeSegments = '0';
      return;
    }
    // grid
    const [e0, n1] = this.toWorld(0, 0);
    const [e1, n0] = this.toWorld(r.width, r.height);
    const step = niceStep(Math.max(e1 - e0, 1e-6));
    const g = s('g', { class: 'map-grid', stroke: '#1c2635', 'stroke-width': 1 });
    for (let e = Math.ceil(e0 / step) * step; e <= e1; e += step) { const [x] = this.toScreen(e, 0); g.append(s('line', { x1: x, y1: 0, x2: x, y2: r.height })); }
    for (let n = Math.ceil(n0 / step) * step; n <= n1; n += step) { const [, y] = this.toScreen(0, n); g.append(s('line', { x1: 0, y1: y, x2: r.width, y2: y })); }
    kids.push(g);
    // pipeline route
    const route = s('g', { class: 'map-route', stroke: '#38bdf8', 'stroke-width': 3.5, 'stroke-linecap': 'round' });
    for (const seg of this.data.pipeline) {
      const [a, b] = seg;
      const [x1, y1] = this.toScreen(Number(a[1]), Number(a[0]));
      const [x2, y2] = this.toScreen(Number(b[1]), Number(b[0]));
      route.append(s('line', { x1, y1, x2, y2 }));
    }
    kids.push(route);
    // track
    if (this.data.track.length > 1) {
      const d = this.data.track.map((t, i) => { const [x, y] = this.toScreen(Number(t[2]), Number(t[1])); return `${i ? 'L' : 'M'}${x.toFixed(1)},${y.toFixed(1)}`; }).join('');
      kids.push(s('path', { class: 'map-track', d, fill: 'none', stroke: '#4ade80', 'stroke-width': 2, 'stroke-opacity': 0.9, 'stroke-linejoin': 'round' }));
    }
    // alerts
    const ag = s('g', { class: 'map-alerts' });
    for (const a of this.allAlerts()) {
      const p = alertNed(a);
      const [x, y] = this.toScreen(p[1], p[0]);
      const open = a.status === 'new' || a.status === 'acknowledged' || a.status === undefined;
      const colour = a.status === 'acknowledged' ? '#f5a524' : open ? '#f05252' : '#64748b';
      const m = s('g', { class: 'map-alert', transform: `translate(${x.toFixed(1)},${y.toFixed(1)})`, tabindex: 0, role: 'button', 'aria-label': `Alert ${a.id} ${a.class || ''}`, 'data-alert-id': a.id, cursor: 'pointer' });
      m.append(s('circle', { r: 7, fill: colour, stroke: '#0b0f14', 'stroke-width': 2 }));
      m.append(s('text', { x: 10, y: 4, fill: '#e6edf3', 'font-size': 11.5, 'font-weight': 600, 'paint-order': 'stroke', stroke: '#0b0f14', 'stroke-width': 3 }, `#${a.id} ${a.class || ''}`));
      m.addEventListener('click', () => this.onAlertClick(String(a.id)));
      m.addEventListener('keydown', (ev) => { if (ev.key === 'Enter') this.onAlertClick(String(a.id)); });
      ag.append(m);
    }
    kids.push(ag);
    // UAV
    const last = this.uav || (this.data.track.length ? this.data.track.at(-1).slice(1) : null);
    if (last) {
      const [x, y] = this.toScreen(Number(last[1]), Number(last[0]));
      const hdg = this.heading ?? 0;
      const u = s('g', { class: 'map-uav', transform: `translate(${x.toFixed(1)},${y.toFixed(1)}) rotate(${hdg})` });
      u.append(s('path', { d: 'M0,-11 L7,8 L0,4 L-7,8 Z', fill: '#e6edf3', stroke: '#0b0f14', 'stroke-width': 1.5 }));
      kids.push(u);
    }
    // scale bar + north arrow
    const barM = niceStep((e1 - e0) * 0.9) ;
    const barPx = barM * this.view.scale;
    const sb = s('g', { transform: `translate(${r.width - barPx - 16},${r.height - 18})`, fill: '#cfd9e3', 'font-size': 11 });
    sb.append(s('rect', { x: 0, y: 0, width: barPx, height: 4, fill: '#cfd9e3' }));
    sb.append(s('text', { x: barPx / 2, y: -5, 'text-anchor': 'middle' }, fmtLen(barM)));
    kids.push(sb);
    const na = s('g', { transform: `translate(${r.width - 22},28)`, fill: '#cfd9e3', 'font-size': 11, 'font-weight': 700 });
    na.append(s('path', { d: 'M0,-14 L5,0 L0,-3 L-5,0 Z' }));
    na.append(s('text', { x: 0, y: 13, 'text-anchor': 'middle' }, 'N'));
    kids.push(na);
    svg.replaceChildren(...kids);
    svg.dataset.routeSegments = String(this.data.pipeline.length);
    svg.dataset.trackPoints = String(this.data.track.length);
    svg.dataset.alerts = String(ag.childElementCount);
  }
}
