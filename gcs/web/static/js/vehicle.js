// Vehicle panel: telemetry, navigator state, link statistics and the link's commands with acks.

import { api } from './api.js';
import { $, el, fmt, num, pick, setText } from './util.js';

const ACK_TIMEOUT_MS = 12000;  // the receiver retries for a few seconds before it reports a timeout

/** Telemetry values under the names the aircraft may use (docs/protocol.md, MAVLink). */
export function readTelemetry(t) {
  t = t || {};
  let heading = num(pick(t, 'heading_deg', 'heading', 'hdg'));
  if (heading === null) {
    const yaw = num(pick(t, 'yaw_deg'));
    const yawRad = num(pick(t, 'yaw', 'attitude.yaw'));
    heading = yaw !== null ? yaw : yawRad !== null ? (yawRad * 180) / Math.PI : null;
  }
  if (heading !== null) heading = ((heading % 360) + 360) % 360;
  let alt = num(pick(t, 'altitude_m', 'altitude', 'relative_alt_m', 'relative_alt', 'alt', 'alt_m'));
  if (alt === null) {
    const ned = pick(t, 'local_ned', 'position_ned', 'ned');
    if (Array.isArray(ned) && ned.length >= 3) alt = -Number(ned[2]);
  }
  let speed = num(pick(t, 'ground_speed_mps', 'ground_speed', 'groundspeed', 'speed'));
  if (speed === null) {
    const vel = pick(t, 'velocity_ned', 'vel_ned', 'velocity');
    if (Array.isArray(vel) && vel.length >= 2) speed = Math.hypot(Number(vel[0]), Number(vel[1]));
  }
  let battery = num(pick(t, 'battery_pct', 'battery_remaining', 'battery.remaining', 'battery.percent', 'battery'));
  if (battery !== null && battery >= 0 && battery <= 1 && pick(t, 'battery_pct') === undefined) battery *= 100;
  const voltage = num(pick(t, 'battery_v', 'voltage', 'battery.voltage'));
  const armedRaw = pick(t, 'armed', 'is_armed');
  return {
    mode: pick(t, 'mode', 'flight_mode', 'mode_name') ?? null,
    armed: armedRaw === undefined ? null : Boolean(armedRaw),
    alt, heading, speed, battery, voltage,
  };
}

export function readLink(s) {
  s = s || {};
  let loss = num(pick(s, 'loss_pct', 'loss_percent'));
  if (loss === null) {
    const f = num(pick(s, 'loss'));
    if (f !== null) loss = f <= 1 ? f * 100 : f;
  }
  if (loss === null) {
    const lost = num(pick(s, 'datagrams_lost'));
    const got = num(pick(s, 'datagrams_received', 'datagrams'));
    if (lost !== null && got !== null && lost + got > 0) loss = (100 * lost) / (lost + got);
  }
  return {
    fps: num(pick(s, 'fps', 'frames_per_s')),
    loss,
    latency: num(pick(s, 'latency_ms', 'latency_ms_p50', 'latency_ms_p95')),
    kbps: num(pick(s, 'kbps', 'bitrate_kbps')),
  };
}

/** Issue 22: loss bursts, the erasure code and repair overhead in use, frames rescued by FEC (gcs.ingest stats). */
export function readLinkProtection(s) {
  s = s || {};
  const code = typeof s.fec_code === 'string' ? s.fec_code : null;
  const ovh = num(pick(s, 'repair_overhead_pct'));
  return {
    burst: num(pick(s, 'mean_burst')),
    fec: code === null ? null : code === 'none' ? 'none' : `${code}${ovh === null ? '' : ` +${ovh.toFixed(0)} %`}`,
    rescued: num(pick(s, 'frames_rescued')),
  };
}

/** Adds its rows to the link panel's list (after Loss) once, then fills them. */
function renderLinkProtection(s) {
  const loss = document.getElementById('link-loss');
  if (!loss || !loss.parentElement) return;
  const rows = [['link-burst', 'Mean burst'], ['link-fec', 'FEC'], ['link-rescued', 'Rescued by FEC']];
  let after = loss;
  for (const [id, label] of rows) {
    let dd = document.getElementById(id);
    if (!dd) {
      dd = el('dd', { id, class: 'mono', text: '—' });
      after.after(el('dt', { text: label }), dd);
    }
    after = dd;
  }
  const p = readLinkProtection(s);
  setText('link-burst', fmt(p.burst, 1, 'pkts'));
  setText('link-fec', p.fec ?? '—');
  setText('link-rescued', p.rescued === null ? '—' : `${p.rescued} frames`);
}

const NAV_PILL = { following: 'pill-ok', turning: 'pill-info', loitering: 'pill-warn', loiter: 'pill-warn', lost: 'pill-danger', searching: 'pill-warn' };

export class VehiclePanel {
  constructor() {
    this.vehicle = null;
    this.pendingCommands = new Map();
    this.recentAcks = new Map();
    for (const btn of document.querySelectorAll('.cmd-grid [data-command]')) {
      btn.addEventListener('click', () => this.send(btn.dataset.command));
    }
    $('#offset-form').addEventListener('submit', (ev) => {
      ev.preventDefault();
      const metres = Number($('#offset-m').value);
      if (!Number.isFinite(metres)) return;
      this.send('offset', { metres });
    });
    this.setEnabled(false);
  }

  setEnabled(on) {
    for (const b of document.querySelectorAll('#vehicle-panel [data-command]')) b.disabled = !on;
  }

  async setVehicle(id) {
    this.vehicle = id;
    this.derived = null;
    this.hasTelemetry = false;
    setText('vehicle-id', id || '');
    this.setEnabled(Boolean(id));
    if (!id) return;
    try {
      const v = await api(`/vehicles/${encodeURIComponent(id)}`);
      this.renderTelemetry(v.telemetry, v.navigator);
      this.renderLink({ ...(v.link || {}), fps: v.link?.fps ?? v.fps, latency_ms: v.link?.latency_ms ?? v.latency_ms });
    } catch (err) {
      console.warn('vehicle load failed', err);
    }
  }

  /** The UAV track of the route endpoint ([t, n, e, d] in local NED): altitude, heading and
   * ground speed from the pose when the aircraft sends no MAVLink telemetry (e.g. a sensor stream). */
  onTrack(id, track) {
    if (id !== this.vehicle || !Array.isArray(track) || track.length < 1) return;
    const last = track.at(-1);
    let prev = null;
    for (let i = track.length - 2; i >= 0; i--) {
      if (Math.hypot(last[1] - track[i][1], last[2] - track[i][2]) > 0.005 || last[0] - track[i][0] > 3) { prev = track[i]; break; }
    }
    const derived = { altitude_m: -Number(last[3]) };
    if (prev && last[0] > prev[0]) {
      const dn = last[1] - prev[1];
      const de = last[2] - prev[2];
      derived.ground_speed_mps = Math.hypot(dn, de) / (last[0] - prev[0]);
      if (Math.hypot(dn, de) > 0.005) derived.heading_deg = (Math.atan2(de, dn) * 180) / Math.PI;
    }
    this.derived = derived;
    if (!this.hasTelemetry) this.renderTelemetry(this.lastTelemetry, this.lastNav);
  }

  onTelemetry(d) {
    if (!d || d.vehicle_id !== this.vehicle) return;
    this.renderTelemetry(d.telemetry, d.navigator);
  }

  onLink(d) {
    if (!d || d.vehicle_id !== this.vehicle) return;
    this.renderLink(d.stats);
  }

  renderTelemetry(t, nav) {
    this.lastTelemetry = t;
    this.lastNav = nav;
    const own = readTelemetry(t);
    this.hasTelemetry = own.alt !== null || own.heading !== null;
    // Missing values come from the pose track (marked with a title so the operator knows).
    const v = { ...readTelemetry({ ...(this.derived || {}) }), ...Object.fromEntries(Object.entries(own).filter(([, x]) => x !== null)) };
    for (const [id, key] of [['tm-alt', 'alt'], ['tm-heading', 'heading'], ['tm-speed', 'speed']]) {
      const node = document.getElementById(id);
      if (node) node.title = own[key] === null && v[key] !== null ? 'from the camera pose (no autopilot telemetry)' : '';
    }
    setText('tm-mode', v.mode ? String(v.mode).toUpperCase() : '—');
    const armed = $('#tm-armed');
    armed.textContent = v.armed === null ? '—' : v.armed ? 'ARMED' : 'disarmed';
    armed.style.color = v.armed ? 'var(--danger)' : '';
    setText('tm-alt', fmt(v.alt, 2, 'm'));
    setText('tm-heading', v.heading === null ? '—' : `${v.heading.toFixed(0).padStart(3, '0')}°`);
    const arrow = $('#tm-heading-arrow');
    arrow.style.transform = v.heading === null ? '' : `rotate(${v.heading}deg)`;
    setText('tm-speed', fmt(v.speed, 2, 'm/s'));
    const batt = v.battery !== null ? `${v.battery.toFixed(0)} %` : v.voltage !== null ? `${v.voltage.toFixed(1)} V` : '—';
    setText('tm-battery', batt);
    setText('tm-voltage', v.battery !== null && v.voltage !== null ? `${v.voltage.toFixed(1)} V` : '');
    $('#tm-battery-meter').value = v.battery ?? 0;
    if (nav) {
      const state = String(pick(nav, 'state', 'mode', 'phase') ?? '—');
      const pill = $('#nav-state');
      pill.textContent = state;
      pill.className = `pill ${NAV_PILL[state.toLowerCase()] || 'pill-muted'}`;
      setText('nav-reason', String(pick(nav, 'reason', 'why', 'detail') ?? '—'));
      const seen = pick(nav, 'pipeline', 'pipeline_visible', 'pipe_in_view');
      setText('nav-pipeline', seen === undefined ? '—' : seen ? 'in view' : 'not in view');
    }
  }

  renderLink(s) {
    const l = readLink(s);
    setText('link-fps', fmt(l.fps, 1));
    setText('link-loss', fmt(l.loss, 1, '%'));
    setText('link-latency', fmt(l.latency, 0, 'ms'));
    setText('link-kbps', fmt(l.kbps, 0, 'kbit/s'));
    renderLinkProtection(s);
  }

  async send(command, args = {}) {
    if (!this.vehicle) return;
    const label = command === 'offset' ? `offset ${args.metres} m` : command.toUpperCase();
    const item = el('li', { class: 'ack-wait' }, el('span', { text: label }), el('span', { class: 'mono', text: 'sending…' }));
    const log = $('#cmd-log');
    log.prepend(item);
    while (log.children.length > 6) log.lastElementChild.remove();
    try {
      const res = await api(`/vehicles/${encodeURIComponent(this.vehicle)}/commands`, {
        method: 'POST', body: { command, args },
      });
      // docs/api.md: the ack event carries the POST's request_id (older servers: command_id)
      const id = res ? res.request_id ?? res.command_id : undefined;
      item.lastElementChild.textContent = 'sent, waiting for ack…';
      item.dataset.requestId = String(id);
      if (id !== undefined && id !== null) {
        this.pendingCommands.set(String(id), item);
        // the ack can be faster than the POST's answer (loopback, ~1 ms round trip)
        const early = this.recentAcks.get(String(id));
        if (early) { this.onAck(early); return; }
        setTimeout(() => {
          if (this.pendingCommands.get(String(id)) === item) {
            this.pendingCommands.delete(String(id));
            item.className = 'ack-fail';
            item.lastElementChild.textContent = 'no ack';
          }
        }, ACK_TIMEOUT_MS);
      }
    } catch (err) {
      item.className = 'ack-fail';
      item.lastElementChild.textContent = err.status ? `${err.status}: ${err.message}` : 'failed';
    }
  }

  onAck(d) {
    if (!d) return;
    for (const k of [d.request_id, d.command_id]) if (k !== undefined && k !== null) this.recentAcks.set(String(k), d);
    while (this.recentAcks.size > 50) this.recentAcks.delete(this.recentAcks.keys().next().value);
    const key = [d.request_id, d.command_id].map(String).find((k) => this.pendingCommands.has(k));
    if (key === undefined) return;
    const item = this.pendingCommands.get(key);
    this.pendingCommands.delete(key);
    const result = String(d.result ?? 'ack');
    const ok = /^(ok|accepted|ack|done|success|applied)/i.test(result);
    item.className = ok ? 'ack-ok' : 'ack-fail';
    item.lastElementChild.textContent = `ack: ${result}${typeof d.rtt_ms === 'number' ? ` (${Math.round(d.rtt_ms)} ms)` : ''}`;
    if (d.message) item.title = String(d.message);
  }
}
