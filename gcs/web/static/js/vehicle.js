// Vehicle panel: telemetry, navigator state, link statistics and the link's commands with acks.

import { api } from './api.js';
import { $, el, fmt, num, pick, setText } from './util.js';

const ACK_TIMEOUT_MS = 12000;  // the receiver retries for a few seconds before it reports a timeout
const RTL_CONFIRM_MS = 5000;  // RTL needs a second press within this time

/** Why an offset field value must not be sent (null: send it). ``max``: the aircraft's limit, m. */
export function offsetProblem(raw, max) {
  const text = String(raw ?? '').trim();
  if (text === '') return 'Enter an offset in metres (nothing was sent).';
  const metres = Number(text);
  if (!Number.isFinite(metres)) return `"${text}" is not a number of metres (nothing was sent).`;
  const range = max ? `0 < offset ≤ ${max.toFixed(3)} m` : 'offset > 0 m';
  if (metres <= 0 || (max && metres > max)) return `The aircraft accepts ${range}, right of the pipe (nothing was sent).`;
  return null;
}

/**
 * The panel's values from a `telemetry` object: one shape, the contract's Telemetry
 * (onboard/contract/frame.py; typedef in ./types/contract.js, generated from the model).
 * Heading falls back to `yaw` (rad), altitude to `-local_ned[2]`, speed to `|velocity_ned|`
 * (north, east): the same object's other fields, not other names.
 * @param {import('./types/contract.js').Telemetry | null | undefined} t
 */
export function readTelemetry(t) {
  t = t || {};
  let heading = num(t.heading_deg);
  if (heading === null && num(t.yaw) !== null) heading = (num(t.yaw) * 180) / Math.PI;
  if (heading !== null) heading = ((heading % 360) + 360) % 360;
  let alt = num(t.altitude_m);
  if (alt === null && Array.isArray(t.local_ned) && t.local_ned.length === 3) alt = -Number(t.local_ned[2]);
  let speed = num(t.ground_speed_mps);
  if (speed === null && Array.isArray(t.velocity_ned) && t.velocity_ned.length === 3) {
    speed = Math.hypot(Number(t.velocity_ned[0]), Number(t.velocity_ned[1]));
  }
  return {
    mode: t.mode ?? null,
    armed: t.armed === undefined || t.armed === null ? null : Boolean(t.armed),
    alt, heading, speed, battery: num(t.battery_pct), voltage: num(t.battery_v),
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

/** A recording replayed into the station (gcs replay): telemetry source "replay" or mode REPLAY. */
function isReplay(t, mode) {
  return Boolean((t && t.source === 'replay') || String(mode ?? '').toUpperCase() === 'REPLAY');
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
    this.online = false;
    this.replay = false;
    this.offsetMax = null;
    this.rtlConfirmUntil = 0;
    for (const btn of document.querySelectorAll('.cmd-grid [data-command]')) {
      btn.addEventListener('click', () => this.command(btn.dataset.command));
    }
    $('#offset-form').addEventListener('submit', (ev) => {
      ev.preventDefault();
      this.submitOffset();
    });
    $('#offset-m').addEventListener('input', () => { this.offsetTouched = true; this.showCommandError(''); });
    this.setEnabled(false);
  }

  /** A command button or shortcut: RTL needs a second press within RTL_CONFIRM_MS. */
  command(kind) {
    if (!this.vehicle || this.replay) return;
    const rtl = $('#cmd-rtl');
    if (kind === 'rtl' && performance.now() > this.rtlConfirmUntil) {
      this.rtlConfirmUntil = performance.now() + RTL_CONFIRM_MS;
      rtl.textContent = 'Confirm RTL';
      rtl.classList.add('confirming');
      this.showCommandError(`Return to launch? Press RTL again within ${RTL_CONFIRM_MS / 1000} s to confirm.`, 'confirm');
      setTimeout(() => this.resetRtl(), RTL_CONFIRM_MS);
      return;
    }
    if (kind === 'rtl') this.resetRtl();
    this.send(kind);
  }

  resetRtl() {
    this.rtlConfirmUntil = 0;
    const rtl = $('#cmd-rtl');
    rtl.textContent = 'RTL';
    rtl.classList.remove('confirming');
    if ($('#cmd-error').dataset.kind === 'confirm') this.showCommandError('');
  }

  /** The offset field: only what the aircraft accepts (its offset_max_m), nothing sent when empty. */
  submitOffset() {
    const input = $('#offset-m');
    const problem = offsetProblem(input.value, this.offsetMax);
    input.setAttribute('aria-invalid', String(Boolean(problem)));
    if (problem) { this.showCommandError(problem); return; }
    this.showCommandError('');
    this.send('offset', { metres: Number(input.value.trim()) });
  }

  showCommandError(text, kind = 'error') {
    const node = $('#cmd-error');
    node.textContent = text;
    node.dataset.kind = text ? kind : '';
    node.hidden = !text;
  }

  setOffsetLimit(max, current) {
    const input = $('#offset-m');
    if (max !== null && max > 0 && max !== this.offsetMax) {
      this.offsetMax = max;
      input.max = String(max);
      input.min = '0.001';
      input.step = '0.001';
      setText('offset-range', `the aircraft accepts 0 < offset ≤ ${max.toFixed(3)} m (right of the pipe)`);
      if (current !== null && document.activeElement !== input && !this.offsetTouched) input.value = current.toFixed(3);
    }
  }

  setEnabled(on) {
    this.enabled = on;
    const why = this.replay ? 'a replay: there is no aircraft to command' : !this.online ? 'the vehicle is offline' : '';
    for (const b of document.querySelectorAll('#vehicle-panel [data-command]')) {
      b.disabled = !on || Boolean(why);
      b.dataset.why = why;
      if (why) b.setAttribute('aria-description', why); else b.removeAttribute('aria-description');
    }
    setText('cmd-why', on && why ? `Commands off: ${why}.` : '');
  }

  /** Online / offline (main.js): an offline vehicle shows no live link figures. */
  setOnline(online) {
    if (online === this.online) return;
    this.online = online;
    this.setEnabled(Boolean(this.vehicle));
    if (!online) {
      for (const id of ['link-fps', 'link-loss', 'link-latency', 'link-kbps']) setText(id, '—');
      setText('nav-reason', this.lastNav ? `${String(pick(this.lastNav, 'reason') ?? '') || '—'} (last heard)` : '—');
    }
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
    const replay = isReplay(t, v.mode);
    if (replay !== this.replay) { this.replay = replay; this.setEnabled(Boolean(this.vehicle)); }
    const mode = $('#tm-mode');
    mode.textContent = v.mode ? String(v.mode).toUpperCase() : '—';
    mode.classList.toggle('is-replay', replay);
    const armed = $('#tm-armed');
    armed.textContent = replay ? 'n/a (replay)' : v.armed === null ? '—' : v.armed ? 'ARMED' : 'disarmed';
    armed.style.color = v.armed && !replay ? 'var(--danger)' : '';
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
      const state = String(nav.state ?? '—');
      const pill = $('#nav-state');
      pill.textContent = state;
      pill.className = `pill ${NAV_PILL[state.toLowerCase()] || 'pill-muted'}`;
      setText('nav-reason', String(nav.reason ?? '—'));
      const seen = nav.pipeline;
      setText('nav-pipeline', seen === undefined || seen === null ? '—' : seen ? 'in view' : 'not in view');
      this.setOffsetLimit(num(nav.offset_max_m), num(nav.offset_m));
    }
  }

  renderLink(s) {
    renderLinkProtection(s);
    // the station keeps sending link statistics of a vehicle it no longer hears (fps 0.0 ...):
    // an offline vehicle shows no live figures (setOnline), whichever of the two events comes last
    if (this.online === false) return;
    const l = readLink(s);
    setText('link-fps', fmt(l.fps, 1));
    setText('link-loss', fmt(l.loss, 1, '%'));
    setText('link-latency', fmt(l.latency, 0, 'ms'));
    setText('link-kbps', fmt(l.kbps, 0, 'kbit/s'));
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
      item.children[1].textContent = 'sent, waiting for ack…';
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
            item.children[1].textContent = 'no ack';
          }
        }, ACK_TIMEOUT_MS);
      }
    } catch (err) {
      item.className = 'ack-fail';
      item.children[1].textContent = err.status ? `${err.status}: ${err.message}` : 'failed';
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
    item.children[1].textContent = `ack: ${result}${typeof d.rtt_ms === 'number' ? ` (${Math.round(d.rtt_ms)} ms)` : ''}`;
    if (d.message) {
      item.title = String(d.message);
      item.append(el('span', { class: 'ack-reason', text: String(d.message) }));  // the reason, shown
    }
  }
}
