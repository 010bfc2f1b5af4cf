// Alerts: live list (REST + event stream), filters, detail dialog with status changes, export
// links, and the new-alert cue (WebAudio beep, flashing badge, screen-reader announcement).

import { API, api } from './api.js';
import { $, STATUS_PILL, ago, el, fmt, localTime, num, parseTime, setText, timeOfDay } from './util.js';
import { showClip, showLoiter } from './evidence.js';

const OPEN = ['new', 'acknowledged'];
const NEXT = { new: ['acknowledged', 'dismissed', 'resolved'], acknowledged: ['dismissed', 'resolved'] };
/** False-positive reason codes (keys 1-7 in the reason chooser), written as the note's first words. */
export const FP_REASONS = ['shadow or terrain', 'pipe or own equipment', 'animal', 'vegetation',
  'authorised work (permit)', 'duplicate', 'other'];

/** The note of a dismissal: "false positive: REASON" and the operator's words, if any. */
export function reasonNote(reason, text) {
  const head = reason ? `false positive: ${reason}` : '';
  return [head, text].filter(Boolean).join(' — ');
}

/** Two short tones through WebAudio (no sound files). */
export class Beeper {
  constructor() {
    this.enabled = localStorage.getItem('gcs.sound') !== 'off';
    this.ctx = null;
    const unlock = () => {
      if (!this.ctx) {
        try { this.ctx = new AudioContext(); } catch { this.ctx = null; }
      }
      if (this.ctx && this.ctx.state === 'suspended') this.ctx.resume();
    };
    window.addEventListener('pointerdown', unlock, { capture: true });
    window.addEventListener('keydown', unlock, { capture: true });
    this.beeps = 0;
  }

  setEnabled(on) {
    this.enabled = on;
    localStorage.setItem('gcs.sound', on ? 'on' : 'off');
  }

  beep() {
    if (!this.enabled) return;
    this.beeps += 1;
    document.body.dataset.beeps = String(this.beeps);
    if (!this.ctx) {
      try { this.ctx = new AudioContext(); } catch { return; }
    }
    const ctx = this.ctx;
    const t0 = ctx.currentTime + 0.01;
    for (const [i, f] of [[0, 880], [1, 660], [2, 880]]) {
      const osc = ctx.createOscillator();
      const gain = ctx.createGain();
      osc.type = 'sine';
      osc.frequency.value = f;
      const t = t0 + i * 0.16;
      gain.gain.setValueAtTime(0.0001, t);
      gain.gain.exponentialRampToValueAtTime(0.25, t + 0.02);
      gain.gain.exponentialRampToValueAtTime(0.0001, t + 0.14);
      osc.connect(gain).connect(ctx.destination);
      osc.start(t);
      osc.stop(t + 0.15);
    }
  }
}

export class AlertsPanel {
  constructor({ onSelect } = {}) {
    this.alerts = new Map();
    this.newIds = new Set();
    this.selected = null;
    this.vehicle = null;
    this.onSelect = onSelect || (() => {});
    this.beeper = new Beeper();
    this.list = $('#alert-list');
    this.dialog = $('#alert-dialog');
    this.detailId = null;
    this.versions = new Map();  // alert id -> newest updated_at seen (ms): older events are stale
    this.checked = new Set();   // multi-select (x, or the item's checkbox)
    this.busy = false;
    this.pendingEvents = null;
    this.me = null;            // the logged-in operator's username (GET /auth/me), for "assigned to me"
    this.assignees = [];       // other operators one may assign to (admins: GET /admin/users)
    this.bind();
    this.loadMe();
  }

  /** Who "me" is, and (for an admin, who may read the accounts) whom else alerts can go to. */
  async loadMe() {
    try {
      const me = await api('/auth/me');
      // an API token is named "owner/token name": its operator is the owner (as the server says)
      this.me = me.kind === 'token' ? String(me.name).split('/')[0] : me.name;
      this.canAssign = (me.roles || [me.role]).some((r) => r === 'operator' || r === 'admin');
      if (me.role === 'admin') {
        const users = await api('/admin/users');
        this.assignees = (users.items || []).filter((u) => !u.disabled && u.role !== 'viewer').map((u) => u.username);
      }
    } catch (err) {
      console.warn('who am I (assignment) failed', err);
    }
    if (this.detailId && this.alerts.get(this.detailId)) this.fillDetail(this.alerts.get(this.detailId));
    if (this.filters().assignee === 'me') this.reload();
  }

  bind() {
    const form = $('#alert-filters');
    form.addEventListener('change', () => { this.updateExportLinks(); this.reload(); });
    form.addEventListener('submit', (ev) => ev.preventDefault());
    this.list.addEventListener('keydown', (ev) => this.onListKey(ev));
    $('#alert-badge').addEventListener('click', () => {
      $('#f-status').value = 'new';
      this.updateExportLinks();
      this.reload();
      this.list.focus();
    });
    const sound = $('#sound-toggle');
    sound.setAttribute('aria-pressed', String(this.beeper.enabled));
    this.toggleSound = () => {
      this.beeper.setEnabled(!this.beeper.enabled);
      sound.setAttribute('aria-pressed', String(this.beeper.enabled));
    };
    sound.addEventListener('click', this.toggleSound);
    for (const btn of this.dialog.querySelectorAll('[data-status]')) {
      btn.addEventListener('click', () => this.changeStatus(btn.dataset.status));
    }
    this.dialog.addEventListener('close', () => { this.detailId = null; });
    $('#ad-save-note').addEventListener('click', () => this.saveDetailNote());
    $('#ad-undo').addEventListener('click', () => this.undo(this.detailId));
    $('#bulk-ack').addEventListener('click', () => this.act('acknowledged'));
    $('#bulk-dismiss').addEventListener('click', () => this.askReason());
    $('#mark-all').addEventListener('click', () => this.markAllReviewed());
    $('#bulk-clear').addEventListener('click', () => { this.checked.clear(); this.render(); });
    $('#bulk-assign').addEventListener('click', () => this.assign('me'));
    $('#ad-assign-me').addEventListener('click', () => this.assignDetail('me'));
    $('#ad-assignee').addEventListener('change', (ev) => this.assignDetail(ev.target.value || null));
    this.bindReasonAndNote();
    this.updateExportLinks();
    setInterval(() => this.refreshTimes(), 10000);
  }

  filters() {
    const status = $('#f-status').value;
    const cls = $('#f-class').value;
    const minScore = Number($('#f-score').value) || 0;
    const active = $('#f-active').checked;
    const sinceMin = Number($('#f-since').value) || 0;
    const flight = Number($('#f-flight').value) || null;
    const assignee = $('#f-assignee').value;  // '' anyone, 'me', 'none'
    return { status, cls, minScore, active, sinceMin, flight, assignee };
  }

  query({ forExport = false } = {}) {
    const f = this.filters();
    const q = new URLSearchParams();
    const statuses = f.status === 'open' ? OPEN : f.status ? [f.status] : [];
    for (const s of statuses) q.append('status', s);
    if (f.cls) q.append('class', f.cls);
    if (f.minScore > 0) q.set('min_score', String(f.minScore));
    if (f.active) q.set('active', 'true');
    if (f.sinceMin > 0) q.set('since', String(Math.floor(Date.now() / 1000 - f.sinceMin * 60)));
    if (f.flight) q.set('flight', String(f.flight));
    if (f.assignee === 'me') q.set('assigned_to', 'me');
    if (f.assignee === 'none') q.set('unassigned', 'true');
    if (this.vehicle) q.set('vehicle', this.vehicle);
    if (!forExport) { q.set('sort', '-first_seen'); q.set('limit', '200'); }
    return q;
  }

  matches(a) {
    const f = this.filters();
    if (f.status === 'open' && !OPEN.includes(a.status)) return false;
    if (f.status && f.status !== 'open' && a.status !== f.status) return false;
    if (f.cls && a.class !== f.cls) return false;
    if (f.minScore > 0 && (num(a.score_max) ?? 0) < f.minScore) return false;
    if (f.active && !a.active) return false;
    if (f.sinceMin > 0 && (parseTime(a.last_seen) ?? 0) < Date.now() - f.sinceMin * 60000) return false;
    if (f.flight && a.flight_id !== f.flight) return false;
    if (f.assignee === 'me' && (!a.assigned_to || a.assigned_to !== this.me)) return false;
    if (f.assignee === 'none' && a.assigned_to) return false;
    if (this.vehicle && a.vehicle_id && a.vehicle_id !== this.vehicle) return false;
    return true;
  }

  updateExportLinks() {
    const q = this.query({ forExport: true });
    const base = `${API}/alerts/export`;
    $('#export-csv').href = `${base}?${new URLSearchParams([...q, ['format', 'csv']])}`;
    $('#export-geojson').href = `${base}?${new URLSearchParams([...q, ['format', 'geojson']])}`;
  }

  setVehicle(id) {
    this.vehicle = id || null;
    this.updateExportLinks();
    this.reload();
  }

  async reload() {
    // Events that arrive while the REST answers are in flight are replayed on top of them, so a
    // new alert is never lost between the query and its answer.
    const pending = [];
    this.pendingEvents = pending;
    try {
      const res = await api(`/alerts?${this.query()}`);
      const news = await api('/alerts?status=new&limit=1000&sort=-first_seen');
      if (this.pendingEvents !== pending) return;  // a newer reload superseded this one
      this.alerts = new Map((res.items || []).map((a) => [String(a.id), a]));
      for (const [id, a] of this.alerts) {
        const v = parseTime(a.updated_at);
        if (v !== null && v > (this.versions.get(id) ?? -Infinity)) this.versions.set(id, v);
      }
      this.newIds = new Set((news.items || []).map((a) => String(a.id)));
      this.pendingEvents = null;
      for (const [type, data] of pending) this.onEvent(type, data);
      this.render();
    } catch (err) {
      if (this.pendingEvents === pending) this.pendingEvents = null;
      console.warn('alerts load failed', err);
    }
  }

  /** An alert.* event: upsert, cue on new. */
  onEvent(type, data) {
    if (this.pendingEvents) this.pendingEvents.push([type, data]);
    const a = type === 'alert.status' ? data && data.alert : data;
    if (!a || a.id === undefined) return;
    const id = String(a.id);
    // Events of one alert can arrive out of order (the station reads a row, an operator's change
    // commits, then the station's event goes out): the newest row version wins, never the last event.
    const version = parseTime(a.updated_at);
    if (version !== null && version < (this.versions.get(id) ?? -Infinity)) return;
    if (version !== null) this.versions.set(id, version);
    const isNew = type === 'alert.new' && !this.alerts.has(id);
    if (a.status === 'new') this.newIds.add(id); else this.newIds.delete(id);
    if (this.matches(a)) this.alerts.set(id, a); else this.alerts.delete(id);
    this.render(isNew ? id : null);
    if (isNew && a.status !== 'permitted') this.cue(a);  // permitted works page no one (issue 17)
    if (this.detailId === id) this.fillDetail(a);
  }

  cue(a) {
    this.beeper.beep();
    const badge = $('#alert-badge');
    badge.classList.remove('flash');
    void badge.offsetWidth;  // restart the animation
    badge.classList.add('flash');
    const dist = num(a.distance_to_pipeline);
    $('#sr-announce').textContent = `New alert: ${a.class}${dist !== null ? `, ${dist.toFixed(2)} metres from the pipeline` : ''}.`;
  }

  render(flashId = null) {
    const items = [...this.alerts.values()].sort((x, y) => (parseTime(y.first_seen) ?? 0) - (parseTime(x.first_seen) ?? 0));
    // Keyed rendering: an unchanged alert keeps its element (and its loaded thumbnail).
    const old = new Map([...this.list.children].map((li) => [li.dataset.alertId, li]));
    const nodes = items.map((a) => {
      const id = String(a.id);
      const version = `${a.updated_at}|${a.status}|${a.active}|${a.last_seen}|${a.assigned_to}`;
      const li = old.get(id);
      if (li && li.dataset.version === version && id !== flashId) return li;
      const fresh = this.item(a, id === flashId);
      fresh.dataset.version = version;
      return fresh;
    });
    const same = nodes.length === this.list.children.length && nodes.every((n, i) => this.list.children[i] === n);
    if (!same) this.list.replaceChildren(...nodes);
    setText('alerts-total', `${nodes.length} shown`);
    const n = this.newIds.size;
    setText('alert-count', String(n));
    const badge = $('#alert-badge');
    badge.classList.toggle('has-new', n > 0);
    badge.setAttribute('aria-label', `Open alerts: ${n} new`);
    document.title = `${n ? `(${n}) ` : ''}PipeWatch GCS — pipeline surveillance`;
    if (!this.alerts.has(this.selected)) this.selected = null;
    for (const id of [...this.checked]) if (!this.alerts.has(id)) this.checked.delete(id);
    this.renderBulk();
  }

  renderBulk() {
    const n = this.checked.size;
    $('#bulk-bar').dataset.count = String(n);
    setText('bulk-count', n ? `${n} selected` : 'none selected (x selects)');
    for (const id of ['bulk-ack', 'bulk-dismiss', 'bulk-clear', 'bulk-assign']) $(`#${id}`).disabled = n === 0;
    for (const li of this.list.children) {
      const on = this.checked.has(li.dataset.alertId);
      li.classList.toggle('is-checked', on);
      const box = li.querySelector('.alert-check');
      if (box) box.checked = on;
    }
  }

  item(a, flash) {
    const id = String(a.id);
    const dist = num(a.distance_to_pipeline);
    const thumb = a.thumbnail_url
      ? el('img', { class: 'alert-thumb', src: `${a.thumbnail_url}?v=${encodeURIComponent(a.updated_at || '')}`, alt: `${a.class} thumbnail`, loading: 'lazy', width: 84, height: 63 })
      : el('div', { class: 'alert-thumb', 'aria-hidden': 'true' });
    if (a.thumbnail_url) {
      // The thumbnail file may be written just after the alert event: retry a few times.
      let tries = 0;
      thumb.addEventListener('error', () => {
        if (++tries > 4) return;
        setTimeout(() => { thumb.src = `${a.thumbnail_url}?v=${encodeURIComponent(a.updated_at || '')}&r=${tries}`; }, 800 * tries);
      });
    }
    const box = el('input', { type: 'checkbox', class: 'alert-check', 'aria-label': `select alert #${id}`,
      onclick: (ev) => { ev.stopPropagation(); this.toggleChecked(id); } });
    const li = el('li', {
      class: `alert-item st-${a.status}${flash ? ' is-new' : ''}`, role: 'option', tabindex: '-1',
      'aria-selected': String(this.selected === id), dataset: { alertId: id, status: a.status },
      onclick: () => { this.select(id); this.openDetail(id); },
    },
    box,
    thumb,
    el('div', { class: 'alert-main' },
      el('div', { class: 'alert-top' },
        a.active ? el('span', { class: 'live-dot', title: 'in view now', 'aria-label': 'in view' }) : null,
        el('span', { class: 'alert-class', text: a.class || 'unknown' }),
        el('span', { class: 'alert-id', text: `#${id}` }),
        el('span', { class: `pill ${STATUS_PILL[a.status] || 'pill-muted'}`, text: a.status })),
      el('div', { class: 'alert-meta' },
        el('span', {}, 'pipe ', el('b', { text: dist === null ? '—' : `${dist.toFixed(2)} m` })),
        el('span', {}, 'score ', el('b', { text: fmt(a.score_max, 2) })),
        el('span', { title: `${localTime(a.first_seen)} local` }, el('b', { text: timeOfDay(a.first_seen) })),
        el('span', { class: 'ago', dataset: { t: a.last_seen || '' }, text: ago(a.last_seen) }),
        a.assigned_to ? el('span', { class: `alert-assignee${a.assigned_to === this.me ? ' is-me' : ''}`,
          title: `assigned to ${a.assigned_to}`, text: `@${a.assigned_to}` }) : null)));
    return li;
  }

  refreshTimes() {
    for (const node of this.list.querySelectorAll('.ago')) node.textContent = ago(node.dataset.t);
  }

  select(id) {
    this.selected = id;
    for (const li of this.list.children) li.setAttribute('aria-selected', String(li.dataset.alertId === id));
    const li = this.list.querySelector(`[data-alert-id="${CSS.escape(id)}"]`);
    if (li) li.scrollIntoView({ block: 'nearest' });
    this.onSelect(this.alerts.get(id));
  }

  onListKey(ev) {
    const ids = [...this.list.children].map((li) => li.dataset.alertId);
    if (!ids.length) return;
    let i = ids.indexOf(this.selected);
    if (ev.key === 'ArrowDown' || ev.key === 'j') i = Math.min(ids.length - 1, i + 1);
    else if (ev.key === 'ArrowUp' || ev.key === 'k') i = Math.max(0, i - 1);
    else if (ev.key === 'Home') i = 0;
    else if (ev.key === 'End') i = ids.length - 1;
    else if (ev.key === 'Enter' || ev.key === ' ') { if (i >= 0) this.openDetail(ids[i]); ev.preventDefault(); return; }
    else return;
    ev.preventDefault();
    this.select(ids[Math.max(i, 0)]);
  }

  async openDetail(id) {
    this.detailId = String(id);
    $('#ad-error').textContent = '';
    $('#ad-note').value = '';
    const known = this.alerts.get(String(id));
    if (known) this.fillDetail(known);
    if (!this.dialog.open) this.dialog.showModal();
    try {
      const a = await api(`/alerts/${encodeURIComponent(id)}`);
      this.fillDetail(a);
      const hist = await api(`/alerts/${encodeURIComponent(id)}/history`);
      this.fillHistory(hist);
    } catch (err) {
      $('#ad-error').textContent = `Could not load alert #${id}: ${err.message}`;
    }
  }

  fillDetail(a) {
    setText('ad-title', `${a.class || 'unknown'} #${a.id}`);
    const pill = $('#ad-status');
    pill.textContent = a.status;
    pill.className = `pill ${STATUS_PILL[a.status] || 'pill-muted'}`;
    const img = $('#ad-snapshot');
    if (a.snapshot_url && !a.snapshot_missing) {
      const src = `${a.snapshot_url}?v=${encodeURIComponent(a.updated_at || '')}`;
      if (img.getAttribute('src') !== src) img.src = src;
      img.hidden = false;
    } else {
      img.removeAttribute('src');
      img.hidden = true;
    }
    setText('ad-snap-caption', a.frame != null ? `Best snapshot, frame ${a.frame}` : '');
    showClip(a).then(() => showLoiter(a));  // evidence.js (issue 17)
    const votes = a.class_votes ? Object.entries(a.class_votes).sort((x, y) => y[1] - x[1]).map(([k, v]) => `${k} ${Number(v).toFixed(1)}`).join(', ') : '—';
    const size = Array.isArray(a.size) ? a.size.map((v) => Number(v).toFixed(2)).join(' × ') + ' m' + this.scaleNote(a) : '—';
    kv('#ad-info', [
      ['Class votes', votes],
      ['Score', `${fmt(a.score_max, 2)} max · ${fmt(a.score_mean, 2)} mean`],
      ['Distance to pipe', num(a.distance_to_pipeline) === null ? '—' : `${num(a.distance_to_pipeline).toFixed(3)} m${a.in_row ? ' (in ROW)' : ''}`],
      ['Size', size],
      ['Observations', String(a.observations ?? '—')],
      ['First seen', `${timeOfDay(a.first_seen)} · ${localTime(a.first_seen)} local (${ago(a.first_seen)})`],
      ['Last seen', `${timeOfDay(a.last_seen)} · ${localTime(a.last_seen)} local (${ago(a.last_seen)})${a.active ? ' · in view' : ''}`],
      ['Vehicle / flight', `${a.vehicle_id ?? '—'} / ${a.flight_id ?? '—'}`],
      ['Status by', a.status_by ? `${a.status_by} at ${timeOfDay(a.status_at)}` : '—'],
      ['Assigned to', a.assigned_to ? `${a.assigned_to}${a.assigned_to === this.me ? ' (me)' : ''}` : 'nobody'],
      ['Note', a.status_note || '—'],
    ]);
    const p = a.position || {};
    const v3 = (v) => (Array.isArray(v) ? v.map((x) => Number(x).toFixed(3)).join(', ') : '—');
    kv('#ad-position', [
      ['Local NED (m)', v3(p.local_ned)],
      ['Camera (m)', v3(p.camera)],
      ['Lat, lon', p.lat != null && p.lon != null ? `${Number(p.lat).toFixed(7)}, ${Number(p.lon).toFixed(7)}` : '—'],
      ['Altitude', p.alt != null ? `${Number(p.alt).toFixed(1)} m` : '—'],
    ]);
    const allowed = NEXT[a.status] || [];
    for (const btn of this.dialog.querySelectorAll('[data-status]')) btn.disabled = !allowed.includes(btn.dataset.status);
    $('#ad-undo').disabled = a.status === 'new' && !a.status_by;
    this.fillAssignee(a);
  }

  /** The dialog's assignee chooser: nobody, me, the operators an admin can see, and whoever has it now. */
  fillAssignee(a) {
    const names = [...new Set([this.me, ...this.assignees, a.assigned_to].filter(Boolean))];
    const select = $('#ad-assignee');
    select.replaceChildren(el('option', { value: '', text: 'nobody' }),
      ...names.map((n) => el('option', { value: n, text: n === this.me ? `me (${n})` : n })));
    select.value = a.assigned_to || '';
    select.disabled = this.canAssign === false;
    $('#ad-assign-me').disabled = this.canAssign === false || !this.me || a.assigned_to === this.me;
  }

  /** " (rig scale 1:50: 9.0 × 3.5 × 3.5 m full size)" for a scaled mission; loads the flight once. */
  scaleNote(a) {
    this.flightScales = this.flightScales || new Map();
    const known = this.flightScales.get(a.flight_id);
    if (known === undefined && a.flight_id != null) {
      this.flightScales.set(a.flight_id, null);
      api(`/flights/${encodeURIComponent(a.flight_id)}`).then((f) => {
        this.flightScales.set(a.flight_id, missionScale(f && f.mission));
        if (this.detailId === String(a.id)) this.fillDetail(this.alerts.get(String(a.id)) || a);
      }).catch(() => {});
      return '';
    }
    if (!known || !known.factor || known.factor === 1) return '';
    const full = a.size.map((v) => (Number(v) / known.factor).toFixed(1)).join(' × ');
    return ` (${known.label} scale: ${full} m full size)`;
  }

  fillHistory(h) {
    const out = [];
    for (const c of (h && h.status_changes) || []) {
      const from = c.from ?? c.old_status ?? '∅';
      const to = c.to ?? c.new_status;
      const reassigned = (c.assigned_from ?? null) !== (c.assigned_to ?? null);
      const head = [from !== to || !reassigned ? `${from} → ${to}` : '',
        reassigned ? `assigned ${c.assigned_from ?? 'nobody'} → ${c.assigned_to ?? 'nobody'}` : ''].filter(Boolean).join(' · ');
      out.push(el('li', {}, el('b', { text: head }),
        ` by ${c.operator ?? '—'} at ${timeOfDay(c.at ?? c.created_at)}`, c.note ? ` — “${c.note}”` : ''));
    }
    const obs = (h && h.observations) || [];
    if (obs.length) {
      const first = obs[0];
      const last = obs.at(-1);
      out.push(el('li', {}, `${obs.length} sampled observations, ${timeOfDay(first.t ?? first.time ?? first.seen_at)} – ${timeOfDay(last.t ?? last.time ?? last.seen_at)}`));
      for (const o of obs.slice(-8).reverse()) {
        const d = num(o.distance_to_pipeline);
        out.push(el('li', { class: 'mono small' }, `${timeOfDay(o.t ?? o.time ?? o.seen_at)}  ${o.class ?? ''} ${fmt(o.score, 2)}  pipe ${d === null ? '—' : d.toFixed(3) + ' m'}`));
      }
    }
    if (!out.length) out.push(el('li', { class: 'muted', text: 'No history yet.' }));
    $('#ad-history').replaceChildren(...out);
  }

  async changeStatus(status) {
    const id = this.detailId;
    if (!id) return;
    const text = $('#ad-note').value.trim();
    const note = status === 'dismissed' ? reasonNote($('#ad-reason').value, text) : text;
    const body = { status };
    if (note) body.note = note;
    $('#ad-error').textContent = '';
    for (const btn of this.dialog.querySelectorAll('[data-status]')) btn.disabled = true;
    try {
      const a = await api(`/alerts/${encodeURIComponent(id)}`, { method: 'PATCH', body });
      this.onEvent('alert.status', { alert: a });
      this.fillDetail(a);
      const hist = await api(`/alerts/${encodeURIComponent(id)}/history`).catch(() => null);
      if (hist) this.fillHistory(hist);
      $('#ad-note').value = '';
    } catch (err) {
      $('#ad-error').textContent = `${err.status || ''} ${err.message}`.trim();
      const a = this.alerts.get(id);
      if (a) this.fillDetail(a);
    }
  }

  // ------------------------------------------------------------------ triage (keyboard speed)
  /** Alert ids in list order. */
  ids() {
    return [...this.list.children].map((li) => li.dataset.alertId);
  }

  /** j / k: move the selection (the first j selects the top alert). */
  move(delta) {
    const ids = this.ids();
    if (!ids.length) return;
    const i = ids.indexOf(this.selected);
    this.select(ids[i < 0 ? 0 : Math.max(0, Math.min(ids.length - 1, i + delta))]);
  }

  toggleChecked(id) {
    if (!id) return;
    if (this.checked.has(id)) this.checked.delete(id); else this.checked.add(id);
    this.renderBulk();
  }

  /** The alerts an action applies to: the multi-selection, else the selected alert. */
  targets() {
    if (this.checked.size) return this.ids().filter((id) => this.checked.has(id));
    return this.selected ? [this.selected] : [];
  }

  /** The alert after ``ids`` in list order that is not one of them (auto-advance), else the one before. */
  nextAfter(ids) {
    const order = this.ids();
    const last = Math.max(...ids.map((id) => order.indexOf(id)));
    const after = order.slice(last + 1).find((id) => !ids.includes(id));
    return after ?? order.slice(0, last).reverse().find((id) => !ids.includes(id)) ?? null;
  }

  async patch(id, body) {
    const a = await api(`/alerts/${encodeURIComponent(id)}`, { method: 'PATCH', body });
    this.onEvent('alert.status', { alert: a });
    return a;
  }

  /** Run triage actions one after the other, in the order the keys were pressed (none is lost). */
  enqueue(fn) {
    this.queue = (this.queue || Promise.resolve()).then(fn).catch((err) => console.warn('triage action failed', err));
    return this.queue;
  }

  /** a / r / d (with a reason): change the targets' status, then move on to the next alert. */
  act(status, note = null) {
    return this.enqueue(() => this.runAct(status, note));
  }

  async runAct(status, note) {
    const ids = this.targets();
    if (!ids.length) return;
    const next = this.nextAfter(ids);
    const failed = [];
    for (const id of ids) {
      const a = this.alerts.get(id);
      if (a && a.status === status && !note) continue;
      try { await this.patch(id, note ? { status, note } : { status }); } catch (err) { failed.push(`#${id}: ${err.message}`); }
    }
    this.lastActed = ids;
    this.checked.clear();
    this.announce(failed.length ? `Not changed: ${failed.join('; ')}` : `${ids.length} alert${ids.length > 1 ? 's' : ''} ${status}.`, failed.length > 0);
    if (next && this.alerts.has(next)) this.select(next); else if (this.ids().length) this.move(0);
    this.render();
  }

  /** u: undo the last action (every alert it changed), else the selected alert's latest change. */
  undoLast() {
    return this.enqueue(async () => {
      const ids = this.lastActed && this.lastActed.length ? this.lastActed : [this.selected].filter(Boolean);
      this.lastActed = null;
      for (const id of ids) await this.runUndo(id);
    });
  }

  undo(id = this.selected) {
    return this.enqueue(() => this.runUndo(id));
  }

  /** Back to the status before the alert's latest change (the server's undo, in its history). */
  async runUndo(id) {
    if (!id) return;
    try {
      const h = await api(`/alerts/${encodeURIComponent(id)}/history`);
      const last = ((h && h.status_changes) || []).filter((c) => (c.from ?? c.old_status) !== (c.to ?? c.new_status)).at(-1);
      if (!last) { this.announce(`Alert #${id} has no change to undo.`, true); return; }
      const a = await this.patch(id, { status: last.from ?? last.old_status });
      this.select(String(a.id));
      this.announce(`Alert #${id} back to ${a.status}.`);
      if (this.detailId === String(id)) { this.fillDetail(a); this.openDetail(id); }
    } catch (err) {
      this.announce(`Undo of #${id} failed: ${err.message}`, true);
    }
  }

  /** t / Shift+T: assign the targets to me ('me') or to nobody (null); the selection stays. */
  assign(who) {
    return this.enqueue(() => this.runAssign(this.targets(), who));
  }

  async runAssign(ids, who) {
    if (!ids.length) return;
    const known = who !== 'me' || Boolean(this.me);  // before /auth/me answered, "me" is the server's to resolve
    const name = who === 'me' ? this.me : who;
    const failed = [];
    for (const id of ids) {
      const a = this.alerts.get(id);
      if (a && known && (a.assigned_to ?? null) === name) continue;
      try { await this.patch(id, { assigned_to: who }); } catch (err) { failed.push(`#${id}: ${err.message}`); }
    }
    this.checked.clear();
    const what = who === null ? 'unassigned' : `assigned to ${who === 'me' ? 'me' : who}`;
    this.announce(failed.length ? `Not changed: ${failed.join('; ')}` : `${ids.length} alert${ids.length > 1 ? 's' : ''} ${what}.`, failed.length > 0);
    this.render();
  }

  /** The dialog's assign controls: assign its alert, then show the new history. */
  async assignDetail(who) {
    const id = this.detailId;
    if (!id) return;
    $('#ad-error').textContent = '';
    try {
      this.fillDetail(await this.patch(id, { assigned_to: who }));
      const hist = await api(`/alerts/${encodeURIComponent(id)}/history`).catch(() => null);
      if (hist) this.fillHistory(hist);
    } catch (err) {
      $('#ad-error').textContent = `${err.status || ''} ${err.message}`.trim();
    }
  }

  /** Mark every shown new alert reviewed (acknowledged). */
  async markAllReviewed() {
    const ids = this.ids().filter((id) => (this.alerts.get(id) || {}).status === 'new');
    if (!ids.length) return;
    this.checked = new Set(ids);
    await this.act('acknowledged');
  }

  announce(text, error = false) {
    const node = $('#triage-status');
    node.textContent = text;
    node.classList.toggle('error', error);
  }

  bindReasonAndNote() {
    const reasons = $('#reason-list');
    reasons.replaceChildren(...FP_REASONS.map((r, i) => el('li', {},
      el('button', { type: 'button', class: 'btn', dataset: { reason: r }, onclick: () => this.chooseReason(r) },
        el('kbd', { text: String(i + 1) }), ` ${r}`))));
    $('#reason-dialog').addEventListener('keydown', (ev) => {
      const k = Number(ev.key);
      if (k >= 1 && k <= FP_REASONS.length) { ev.preventDefault(); this.chooseReason(FP_REASONS[k - 1]); }
    });
    $('#note-form').addEventListener('submit', (ev) => { ev.preventDefault(); this.saveNote(); });
    $('#note-text').addEventListener('keydown', (ev) => {
      if (ev.key === 'Enter' && !ev.shiftKey) { ev.preventDefault(); this.saveNote(); }
    });
  }

  /** d: ask why it is a false positive (1-7), then dismiss the targets with that reason. */
  askReason() {
    if (!this.targets().length) return;
    $('#reason-dialog').showModal();
    $('#reason-list button').focus();
  }

  chooseReason(reason) {
    $('#reason-dialog').close();
    this.act('dismissed', reasonNote(reason, ''));
  }

  /** n: a note on its own (no status change) for the selected alert. */
  askNote() {
    if (!this.selected) return;
    setText('note-title', `Note on alert #${this.selected}`);
    $('#note-text').value = (this.alerts.get(this.selected) || {}).status_note || '';
    $('#note-dialog').showModal();
    $('#note-text').focus();
  }

  async saveNote() {
    const id = this.selected;
    const text = $('#note-text').value.trim();
    $('#note-dialog').close();
    if (!id || !text) return;
    try { await this.patch(id, { note: text }); this.announce(`Note saved on #${id}.`); } catch (err) { this.announce(`Note on #${id} failed: ${err.message}`, true); }
  }

  async saveDetailNote() {
    const id = this.detailId;
    const text = $('#ad-note').value.trim();
    if (!id || !text) { $('#ad-error').textContent = 'Write a note first.'; return; }
    try {
      const a = await this.patch(id, { note: text });
      this.fillDetail(a);
      $('#ad-note').value = '';
      const hist = await api(`/alerts/${encodeURIComponent(id)}/history`).catch(() => null);
      if (hist) this.fillHistory(hist);
    } catch (err) {
      $('#ad-error').textContent = `${err.status || ''} ${err.message}`.trim();
    }
  }
}

/** Model-to-full-size ratio of a mission (as gcs.detect.ground.mission_scale): scale_factor, else "1:50" in scale. */
export function missionScale(mission) {
  if (!mission) return null;
  if (typeof mission.scale_factor === 'number' && mission.scale_factor > 0) return { factor: mission.scale_factor, label: `1:${(1 / mission.scale_factor).toFixed(0)}` };
  const m = /(\d+(?:\.\d+)?)\s*:\s*(\d+(?:\.\d+)?)/.exec(String(mission.scale || ''));
  if (!m || Number(m[2]) <= 0) return null;
  return { factor: Number(m[1]) / Number(m[2]), label: `${String(mission.scale).replace(m[0], '').trim() || 'model'} ${m[0]}`.trim() };
}

function kv(sel, rows) {
  const dl = $(sel);
  dl.replaceChildren(...rows.flatMap(([k, v]) => [el('dt', { text: k }), el('dd', { class: 'wrap', text: v })]));
}
