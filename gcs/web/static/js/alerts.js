// Alerts: live list (REST + event stream), filters, detail dialog with status changes, export
// links, and the new-alert cue (WebAudio beep, flashing badge, screen-reader announcement).

import { API, api } from './api.js';
import { $, STATUS_PILL, ago, el, fmt, num, parseTime, setText, timeOfDay } from './util.js';
import { showClip, showLoiter } from './evidence.js';

const OPEN = ['new', 'acknowledged'];
const NEXT = { new: ['acknowledged', 'dismissed', 'resolved'], acknowledged: ['dismissed', 'resolved'] };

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
    this.pendingEvents = null;
    this.bind();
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
    this.updateExportLinks();
    setInterval(() => this.refreshTimes(), 10000);
  }

  filters() {
    const status = $('#f-status').value;
    const cls = $('#f-class').value;
    const minScore = Number($('#f-score').value) || 0;
    const active = $('#f-active').checked;
    return { status, cls, minScore, active };
  }

  query({ forExport = false } = {}) {
    const f = this.filters();
    const q = new URLSearchParams();
    const statuses = f.status === 'open' ? OPEN : f.status ? [f.status] : [];
    for (const s of statuses) q.append('status', s);
    if (f.cls) q.append('class', f.cls);
    if (f.minScore > 0) q.set('min_score', String(f.minScore));
    if (f.active) q.set('active', 'true');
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
      const version = `${a.updated_at}|${a.status}|${a.active}|${a.last_seen}`;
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
    const li = el('li', {
      class: `alert-item st-${a.status}${flash ? ' is-new' : ''}`, role: 'option', tabindex: '-1',
      'aria-selected': String(this.selected === id), dataset: { alertId: id, status: a.status },
      onclick: () => { this.select(id); this.openDetail(id); },
    },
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
        el('span', {}, el('b', { text: timeOfDay(a.first_seen) })),
        el('span', { class: 'ago', dataset: { t: a.last_seen || '' }, text: ago(a.last_seen) }))));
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
    const size = Array.isArray(a.size) ? a.size.map((v) => Number(v).toFixed(2)).join(' × ') + ' m' : '—';
    kv('#ad-info', [
      ['Class votes', votes],
      ['Score', `${fmt(a.score_max, 2)} max · ${fmt(a.score_mean, 2)} mean`],
      ['Distance to pipe', num(a.distance_to_pipeline) === null ? '—' : `${num(a.distance_to_pipeline).toFixed(3)} m${a.in_row ? ' (in ROW)' : ''}`],
      ['Size', size],
      ['Observations', String(a.observations ?? '—')],
      ['First seen', `${timeOfDay(a.first_seen)} (${ago(a.first_seen)})`],
      ['Last seen', `${timeOfDay(a.last_seen)} (${ago(a.last_seen)})${a.active ? ' · in view' : ''}`],
      ['Vehicle / flight', `${a.vehicle_id ?? '—'} / ${a.flight_id ?? '—'}`],
      ['Status by', a.status_by ? `${a.status_by} at ${timeOfDay(a.status_at)}` : '—'],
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
  }

  fillHistory(h) {
    const out = [];
    for (const c of (h && h.status_changes) || []) {
      out.push(el('li', {}, el('b', { text: `${c.from ?? c.old_status ?? '∅'} → ${c.to ?? c.new_status}` }),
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
    const note = $('#ad-note').value.trim();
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
}

function kv(sel, rows) {
  const dl = $(sel);
  dl.replaceChildren(...rows.flatMap(([k, v]) => [el('dt', { text: k }), el('dd', { class: 'wrap', text: v })]));
}
