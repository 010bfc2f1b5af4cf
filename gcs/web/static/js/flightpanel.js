// Flight panel (issue 20 item 9, after QGroundControl / Mission Planner): attitude indicator,
// flight time, battery-remaining estimate, link signal and an overview of every vehicle.
// Values come from readTelemetry (vehicle.js) plus the attitude and RSSI fields it does not carry.

import { api } from './api.js';
import { el, fmt, num, parseTime, pick, setText } from './util.js';
import { readLink, readTelemetry } from './vehicle.js';

const RESERVE_PCT = 20;          // battery reserve the estimate counts down to
const BATTERY_WINDOW_MS = 300e3; // battery samples kept for the drain rate (5 min)
const MIN_SPAN_MS = 60e3;        // at least a minute of samples before estimating

/** Roll and pitch in degrees (the link's telemetry sends radians: docs/autopilot.md), RSSI if any. */
export function readAttitude(t) {
  const deg = (name) => {
    const d = num(pick(t || {}, `${name}_deg`));
    if (d !== null) return d;
    const r = num(pick(t || {}, name, `attitude.${name}`));
    return r === null ? null : (r * 180) / Math.PI;
  };
  return { roll: deg('roll'), pitch: deg('pitch'), rssi: num(pick(t || {}, 'rssi', 'radio.rssi')) };
}

/** Minutes until ``reserve`` % from ``[t_ms, pct]`` samples (least-squares drain rate), or null. */
export function batteryMinutesLeft(samples, reserve = RESERVE_PCT) {
  if (samples.length < 3 || samples.at(-1)[0] - samples[0][0] < MIN_SPAN_MS) return null;
  const n = samples.length;
  const mt = samples.reduce((s, [t]) => s + t, 0) / n;
  const mp = samples.reduce((s, [, p]) => s + p, 0) / n;
  let sxy = 0;
  let sxx = 0;
  for (const [t, p] of samples) { sxy += (t - mt) * (p - mp); sxx += (t - mt) ** 2; }
  const slope = sxx > 0 ? sxy / sxx : 0;  // % per ms
  if (!(slope < 0)) return null;
  const left = (samples.at(-1)[1] - reserve) / -slope / 60e3;
  return left > 0 ? left : 0;
}

/** 0-4 signal bars from what the ground station measures (loss, latency), or the RSSI when sent. */
export function signalBars(link, rssi, online) {
  if (!online) return 0;
  if (rssi !== null && rssi >= 0 && rssi <= 255) return Math.min(4, Math.round((rssi / 255) * 4));
  if (link.loss === null) return null;
  const byLoss = link.loss < 1 ? 4 : link.loss < 5 ? 3 : link.loss < 15 ? 2 : 1;
  return link.latency !== null && link.latency > 500 ? Math.min(byLoss, 2) : byLoss;
}

export function clock(seconds) {
  if (seconds === null || !Number.isFinite(seconds) || seconds < 0) return '—';
  const s = Math.floor(seconds);
  const h = Math.floor(s / 3600);
  const mm = String(Math.floor((s % 3600) / 60)).padStart(2, '0');
  const ss = String(s % 60).padStart(2, '0');
  return h ? `${h}:${mm}:${ss}` : `${mm}:${ss}`;
}

export class FlightPanel {
  constructor({ onSelect } = {}) {
    this.onSelect = onSelect || (() => {});
    this.vehicle = null;
    this.latest = new Map();     // vehicle id -> {tel, att, at}
    this.battery = new Map();    // vehicle id -> [[t_ms, pct]]
    this.flightStart = new Map(); // flight id -> started_at (ms)
    this.link = { fps: null, loss: null, latency: null, kbps: null };
    this.online = false;
    this.flightId = null;
    setInterval(() => this.renderClock(), 1000);
  }

  setVehicle(id, flightId, online) {
    if (id !== this.vehicle) this.link = { fps: null, loss: null, latency: null, kbps: null };
    this.vehicle = id;
    this.online = Boolean(online);
    this.setFlight(flightId);
    this.renderSelected();
  }

  setFlight(flightId) {
    if (flightId == null || flightId === this.flightId) return;
    this.flightId = flightId;
    if (!this.flightStart.has(flightId)) {
      this.flightStart.set(flightId, null);
      api(`/flights/${encodeURIComponent(flightId)}`)
        .then((f) => { this.flightStart.set(flightId, parseTime(f && f.started_at)); this.renderClock(); })
        .catch(() => {});
    }
  }

  onTelemetry(d) {
    if (!d || !d.vehicle_id) return;
    const tel = readTelemetry(d.telemetry);
    this.latest.set(d.vehicle_id, { tel, att: readAttitude(d.telemetry), at: Date.now() });
    if (tel.battery !== null) {
      const s = this.battery.get(d.vehicle_id) || [];
      s.push([Date.now(), tel.battery]);
      while (s.length && s[0][0] < Date.now() - BATTERY_WINDOW_MS) s.shift();
      this.battery.set(d.vehicle_id, s);
    }
    if (d.vehicle_id === this.vehicle) this.renderSelected();
  }

  onLink(d) {
    if (!d || d.vehicle_id !== this.vehicle) return;
    this.link = readLink(d.stats);
    this.renderSelected();
  }

  setOnline(online) {
    this.online = online;
    this.renderSelected();
  }

  renderSelected() {
    const cur = this.latest.get(this.vehicle) || { tel: {}, att: { roll: null, pitch: null, rssi: null } };
    this.renderAttitude(cur.att);
    const left = batteryMinutesLeft(this.battery.get(this.vehicle) || []);
    setText('fp-battery-left', left === null ? '—' : `≈ ${left.toFixed(0)} min to ${RESERVE_PCT} %`);
    const bars = signalBars(this.link, cur.att.rssi, this.online);
    const sig = document.getElementById('fp-signal');
    sig.dataset.bars = bars === null ? '' : String(bars);
    sig.setAttribute('aria-label', bars === null ? 'link signal unknown' : `link signal ${bars} of 4`);
    setText('fp-signal-text', bars === null ? '—' : cur.att.rssi !== null ? `RSSI ${cur.att.rssi}` : `${fmt(this.link.loss, 1, '%')} loss`);
    this.renderClock();
  }

  renderAttitude({ roll, pitch }) {
    const r = roll ?? 0;
    const p = Math.max(-30, Math.min(30, pitch ?? 0));
    document.getElementById('fp-horizon').setAttribute('transform', `rotate(${-r} 50 50) translate(0 ${p * 1.2})`);
    setText('fp-roll', roll === null ? '—' : `${roll.toFixed(1)}°`);
    setText('fp-pitch', pitch === null ? '—' : `${pitch.toFixed(1)}°`);
  }

  renderClock() {
    const t0 = this.flightStart.get(this.flightId);
    setText('fp-flight-time', t0 ? clock((Date.now() - t0) / 1000) : '—');
  }

  /** The overview: one row per vehicle; a click selects it. ``vehicles``: Map id -> {online, flight_id}. */
  renderFleet(vehicles, current) {
    const rows = [...vehicles.values()].map((v) => {
      const tel = (this.latest.get(v.id) || {}).tel || readTelemetry(v.telemetry);
      return el('tr', { class: v.id === current ? 'is-current' : '', dataset: { vehicle: v.id }, tabindex: '0',
        onclick: () => this.onSelect(v.id), onkeydown: (ev) => { if (ev.key === 'Enter') this.onSelect(v.id); } },
      el('td', { class: 'mono', text: v.id }),
      el('td', {}, el('span', { class: `pill ${v.online ? 'pill-ok' : 'pill-muted'}`, text: v.online ? 'online' : 'offline' })),
      el('td', { text: tel.mode ? String(tel.mode).toUpperCase() : '—' }),
      el('td', { class: 'mono', text: fmt(tel.alt, 2, 'm') }),
      el('td', { class: 'mono', text: tel.battery !== null && tel.battery !== undefined ? `${Number(tel.battery).toFixed(0)} %` : '—' }),
      el('td', { class: 'mono', text: v.flight_id != null ? String(v.flight_id) : '—' }));
    });
    document.getElementById('fleet-body').replaceChildren(...rows);
    setText('fleet-count', `(${vehicles.size})`);
  }
}
