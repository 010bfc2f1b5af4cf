// Flight history on the course map (issue #16): pick a past flight, then a time slider replays
// its stored track (GET /flights/{id}/track.geojson, one Unix time per vertex), its alerts (by
// first_seen) and its patrolled stretches (GET /flights/{id}/coverage, by t_start).
// "Live" in the flight picker gives the map back to the live aircraft.

import * as L from '../vendor/leaflet/leaflet-src.esm.js';
import { api } from './api.js';
import { readHome } from './geo.js';
import { $, el, parseTime } from './util.js';

const PLAY_RATE = 30;      // replay speed, flight seconds per wall second
const TICK_MS = 100;

/** Index of the last element of the ascending ``times`` not after ``t`` (-1 when none). */
export function lastAtOrBefore(times, t) {
  let lo = 0;
  let hi = times.length - 1;
  if (!times.length || t < times[0]) return -1;
  while (lo < hi) {
    const mid = (lo + hi + 1) >> 1;
    if (times[mid] <= t) lo = mid; else hi = mid - 1;
  }
  return lo;
}

export class FlightHistory {
  constructor(map) {
    this.map = map;
    this.select = $('#map-flight');
    this.slider = $('#map-time');
    this.bar = $('#map-history');
    this.label = $('#map-time-label');
    this.play = $('#map-play');
    this.flight = null;
    this.timer = null;
    this.select.addEventListener('focus', () => this.loadFlights());
    this.select.addEventListener('change', () => this.choose(this.select.value));
    this.slider.addEventListener('input', () => this.show(Number(this.slider.value)));
    this.play.addEventListener('click', () => this.togglePlay());
    this.loadFlights();
  }

  async loadFlights() {
    try {
      const res = await api('/flights?limit=50');
      const keep = this.select.value;
      const opts = [el('option', { value: '', text: 'Live' })];
      for (const f of res.items || []) {
        const when = f.started_at ? f.started_at.slice(0, 16).replace('T', ' ') : '';
        opts.push(el('option', { value: String(f.id), text: `#${f.id} ${f.vehicle_id} ${when}` }));
      }
      this.select.replaceChildren(...opts);
      this.select.value = [...this.select.options].some((o) => o.value === keep) ? keep : '';
    } catch (err) {
      console.warn('flights load failed', err);
    }
  }

  async choose(id) {
    this.stop();
    if (!id) { this.leave(); return; }
    if (!this.map.basemaps.flight_records) {
      this.label.textContent = 'this ground station keeps no flight tracks';
      this.bar.hidden = false;
      return;
    }
    try {
      const [flight, track, alerts] = await Promise.all([
        api(`/flights/${id}`), api(`/flights/${id}/track.geojson`), api(`/alerts?flight=${id}&limit=1000&sort=first_seen`),
      ]);
      const coverage = await api(`/flights/${id}/coverage`).catch(() => null);
      this.enter(flight, track, alerts.items || [], coverage);
    } catch (err) {
      console.warn('flight history load failed', err);
      this.label.textContent = err.status === 404 ? 'no stored track for this flight' : `failed: ${err.message}`;
      this.bar.hidden = false;
    }
  }

  enter(flight, trackFc, alerts, coverage) {
    const f = (trackFc.features || [])[0];
    const coords = (f && f.geometry && f.geometry.coordinates) || [];
    const times = ((f && f.properties && f.properties.times) || []).map(Number);
    const m = this.map;
    m.frozen = true;
    m.home = readHome(flight.home) || m.home;
    m.localOnly = false;
    m.ensureMode();
    this.flight = {
      id: flight.id, times, alerts,
      latlngs: coords.map((c) => L.latLng(Number(c[1]), Number(c[0]))),
      alertT: alerts.map((a) => parseTime(a.first_seen) / 1000),
    };
    m.setCoverage(coverage);
    m.setTrack(this.flight.latlngs);
    m.fit();
    const [t0, t1] = times.length ? [times[0], times.at(-1)] : [0, 0];
    Object.assign(this.slider, { min: String(t0), max: String(t1), step: '0.1', value: String(t1), disabled: times.length < 2 });
    this.bar.hidden = false;
    m.el.dataset.history = String(flight.id);
    this.show(t1);
  }

  /** The flight as it was at Unix time ``t``: track so far, aircraft, alerts and stretches seen. */
  show(t) {
    const fl = this.flight;
    if (!fl) return;
    const i = lastAtOrBefore(fl.times, t);
    const m = this.map;
    m.setTrack(fl.latlngs.slice(0, i + 1));
    if (i >= 0) m.moveUav(fl.latlngs[i], headingAt(fl.latlngs, i));
    m.drawAlerts(fl.alerts.filter((a, k) => fl.alertT[k] <= t));
    m.drawCoverage(t);
    this.label.textContent = fl.times.length ? `${new Date(t * 1000).toISOString().slice(11, 19)} UTC · ${Math.max(0, t - fl.times[0]).toFixed(0)} s` : 'empty track';
    this.slider.value = String(t);
    m.el.dataset.historyT = String(t);
  }

  togglePlay() {
    if (this.timer) { this.stop(); return; }
    const fl = this.flight;
    if (!fl || fl.times.length < 2) return;
    if (Number(this.slider.value) >= fl.times.at(-1)) this.show(fl.times[0]);
    this.play.setAttribute('aria-pressed', 'true');
    this.timer = setInterval(() => {
      const t = Math.min(Number(this.slider.value) + (PLAY_RATE * TICK_MS) / 1000, fl.times.at(-1));
      this.show(t);
      if (t >= fl.times.at(-1)) this.stop();
    }, TICK_MS);
  }

  stop() {
    clearInterval(this.timer);
    this.timer = null;
    this.play.setAttribute('aria-pressed', 'false');
  }

  leave() {
    this.flight = null;
    this.bar.hidden = true;
    const m = this.map;
    delete m.el.dataset.history;
    m.frozen = false;
    m.uav = null;
    m.home = null;
    m.flightId = null;
    m.setCoverage(null);
    m.setTrack([]);
    m.poll();
  }
}

function headingAt(latlngs, i) {
  const a = latlngs[Math.max(0, i - 1)];
  const b = latlngs[Math.min(latlngs.length - 1, Math.max(i, 1))];
  if (!a || !b || a.equals(b)) return null;
  const dn = b.lat - a.lat;
  const de = (b.lng - a.lng) * Math.cos((a.lat * Math.PI) / 180);
  return ((Math.atan2(de, dn) * 180) / Math.PI + 360) % 360;
}
