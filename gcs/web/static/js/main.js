// Dashboard entry point: wires the REST API and the event stream to the panels.

import { AlertsPanel } from './alerts.js';
import { EventStream, api, dropUrlToken, loginUrl, setUnauthorizedHandler } from './api.js';
import { FlightHistory } from './history.js';
import { LiveView } from './live.js';
import { CourseMap } from './map.js';
import { $, el, localTime, setText, timeOfDay } from './util.js';
import { VehiclePanel } from './vehicle.js';
import { RejectedSources } from './rejected.js';
import { FlightPanel } from './flightpanel.js';

dropUrlToken();

const live = new LiveView();
const vehicle = new VehiclePanel();
const alerts = new AlertsPanel({ onSelect: () => {} });
const map = new CourseMap({ onAlertClick: (id) => alerts.openDetail(id), onRoute: (id, data) => vehicle.onTrack(id, data.track) });
const flightHistory = new FlightHistory(map);
const stream = new EventStream();
const rejected = new RejectedSources($('#link-rejected'));
const flight = new FlightPanel({ onSelect: (id) => selectVehicle(id) });
const vehicles = new Map();
let current = null;

window.gcs = { live, vehicle, alerts, map, flightHistory, stream, vehicles, rejected, flight };  // for the console and the tests

// -------------------------------------------------------------------- auth
// Not logged in (or the session ended): the server's login form, which comes back here.
let leaving = false;
setUnauthorizedHandler(() => {
  if (leaving) return;
  leaving = true;
  location.assign(loginUrl());
});

/** Who is logged in (GET /auth/me), shown in the top bar with a logout button. */
async function showUser() {
  try {
    const me = await api('/auth/me');
    const open = me.kind === 'open';
    setText('user-name', open ? 'no login (--open)' : me.name);
    setText('user-role', open ? '' : me.role);
    $('#user-box').dataset.kind = me.kind;
    $('#logout').hidden = open;
  } catch (err) {
    console.warn('who am I failed', err);
  }
}
$('#logout').addEventListener('click', async () => {
  leaving = true;  // requests refused from now on must not race the redirect below
  try { await api('/auth/logout', { method: 'POST' }); } catch (err) { console.warn('logout failed', err); }
  location.assign('/login');
});

// ---------------------------------------------------------------- vehicles
function selectVehicle(id) {
  current = id || null;
  if (current) localStorage.setItem('gcs.vehicle', current);
  $('#vehicle-select').value = current || '';
  live.setVehicle(current);
  vehicle.setVehicle(current);
  alerts.setVehicle(current);
  map.setVehicle(current);
  renderOnline();
}

function renderOnline() {
  const v = current ? vehicles.get(current) : null;
  const pill = $('#vehicle-online');
  const online = Boolean(v && v.online);
  pill.textContent = current ? (online ? 'online' : v && v.last_seen ? `offline · last heard ${timeOfDay(v.last_seen)}` : 'offline') : 'no vehicle';
  pill.className = `pill ${online ? 'pill-ok' : 'pill-muted'}`;
  vehicle.setOnline(online);
  live.setOnline(online);
  flight.setVehicle(current, v ? v.flight_id : null, online);
  flight.renderFleet(vehicles, current);
  setText('flight-label', v && v.flight_id != null ? `flight ${v.flight_id}` : '');
}

function upsertVehicle(id, patch = {}) {
  if (!id) return;
  const known = vehicles.get(id);
  vehicles.set(id, { ...(known || { id }), ...patch });
  const sel = $('#vehicle-select');
  if (!known) {
    const placeholder = sel.querySelector('option[value=""]');
    if (placeholder) placeholder.remove();
    sel.append(el('option', { value: id, text: id }));
  }
  if (!current) selectVehicle(id);
  else if (id === current) renderOnline();
  else flight.renderFleet(vehicles, current);
}

async function loadVehicles() {
  try {
    const res = await api('/vehicles');
    const list = Array.isArray(res) ? res : res.items || [];
    for (const v of list) upsertVehicle(v.id, v);
    const stored = localStorage.getItem('gcs.vehicle');
    if (!current) {
      const pickId = (stored && vehicles.has(stored) && stored) || (list.find((v) => v.online) || list[0] || {}).id;
      if (pickId) selectVehicle(pickId);
    }
  } catch (err) {
    console.warn('vehicles load failed', err);
  }
}

$('#vehicle-select').addEventListener('change', (ev) => selectVehicle(ev.target.value));

// ---------------------------------------------------------------- activity
function activity(text, kind = '') {
  const log = $('#activity-log');
  log.prepend(el('li', { class: kind ? `ev-${kind}` : '' },
    el('time', { text: new Date().toISOString().slice(11, 19) }), el('span', { text })));
  while (log.children.length > 40) log.lastElementChild.remove();
}

// ------------------------------------------------------------------ events
const CONN = { live: ['live', 'pill-ok'], connecting: ['connecting…', 'pill-muted'], reconnecting: ['reconnecting…', 'pill-warn'], down: ['disconnected', 'pill-danger'] };
stream
  .on('_state', (state) => {
    const [text, cls] = CONN[state] || [state, 'pill-muted'];
    const pill = $('#conn-status');
    pill.textContent = `events ${text}`;
    pill.className = `pill ${cls}`;
  })
  .on('_reopen', () => alerts.reload())
  .on('frame', (d) => {
    if (d.vehicle_id && !vehicles.has(d.vehicle_id)) upsertVehicle(d.vehicle_id, { online: true, flight_id: d.flight_id });
    const v = vehicles.get(d.vehicle_id);
    if (v && (!v.online || v.flight_id !== d.flight_id)) upsertVehicle(d.vehicle_id, { online: true, flight_id: d.flight_id });
    live.onFrame(d);
  })
  .on('telemetry', (d) => { vehicle.onTelemetry(d); map.onTelemetry(d); flight.onTelemetry(d); })
  .on('link', (d) => { vehicle.onLink(d); flight.onLink(d); })
  .on('command.ack', (d) => { vehicle.onAck(d); activity(`${d.vehicle_id}: ${d.command} ${d.result}`, /accepted|ok/i.test(String(d.result)) ? 'ok' : 'warn'); })
  .on('vehicle.online', (d) => { upsertVehicle(d.vehicle_id, { online: true }); activity(`${d.vehicle_id} online`, 'ok'); })
  .on('vehicle.offline', (d) => { upsertVehicle(d.vehicle_id, { online: false }); activity(`${d.vehicle_id} offline`, 'warn'); });
stream.on('alert.new', (d) => activity(`new alert #${d.id}: ${d.class}${typeof d.distance_to_pipeline === 'number' ? `, ${d.distance_to_pipeline.toFixed(2)} m from the pipe` : ''}`, 'alert'));
stream.on('alert.status', (d) => d.alert && d.change && activity(`alert #${d.alert.id} ${d.change.from} → ${d.change.to} by ${d.change.operator}`));
stream.on('_state', (state) => activity(`event stream ${state}`, state === 'live' ? 'ok' : 'warn'));
for (const t of ['alert.new', 'alert.update', 'alert.end', 'alert.status']) {
  stream.on(t, (d) => {
    alerts.onEvent(t, d);
    map.setAlerts([...alerts.alerts.values()]);
  });
}

// -------------------------------------------------------------------- 3D view
// The 3D view is loaded from a different *site* than the page when one is known (127.0.0.1 <->
// localhost): browsers with site isolation then render it in its own process, so a busy WebGL
// canvas (software rendering on a machine without GPU) cannot stall the live view and alerts.
function viz3dHost(cfg) {
  if (cfg.viz3d_host) return cfg.viz3d_host;
  const h = location.hostname;
  if (h === '127.0.0.1') return 'localhost';
  if (h === 'localhost') return '127.0.0.1';
  return h;
}

async function setup3d() {
  const frame = $('#viz3d-frame');
  try {
    const res = await fetch('/ui/config.json', { cache: 'no-store' });
    const cfg = await res.json();
    if (!cfg.viz3d_port) throw new Error('off');
    const url = `${location.protocol}//${viz3dHost(cfg)}:${cfg.viz3d_port}/`;
    frame.src = url;
    const open = $('#viz-open');
    open.href = url;
    open.hidden = false;
    setText('viz-status', `port ${cfg.viz3d_port}`);
  } catch {
    frame.hidden = true;
    $('#viz-off').hidden = false;
  }
}

// ---------------------------------------------------------------- keyboard
// Triage at keyboard speed (the `?` overlay lists every key). Keys typed into a field are the field's.
const TRIAGE_KEYS = {
  j: () => alerts.move(1),
  k: () => alerts.move(-1),
  ArrowDown: () => alerts.move(1),
  ArrowUp: () => alerts.move(-1),
  a: () => alerts.act('acknowledged'),
  A: () => alerts.markAllReviewed(),
  r: () => alerts.act('resolved'),
  d: () => alerts.askReason(),
  u: () => alerts.undoLast(),
  n: () => alerts.askNote(),
  x: () => alerts.toggleChecked(alerts.selected),
  t: () => alerts.assign('me'),
  T: () => alerts.assign(null),
  Enter: () => alerts.selected && alerts.openDetail(alerts.selected),
  '?': () => $('#help-dialog').showModal(),
  v: () => live.toggleDepth(),
  o: () => live.toggleOverlays(),
  f: () => map.fit(),
  m: () => alerts.toggleSound(),
  l: () => vehicle.command('loiter'),
  '/': () => $('#alert-list').focus(),
};
const DETAIL_KEYS = { a: '#ad-ack', r: '#ad-resolve', d: '#ad-dismiss', u: '#ad-undo', t: '#ad-assign-me' };

document.addEventListener('keydown', (ev) => {
  if (ev.ctrlKey || ev.metaKey || ev.altKey || ev.defaultPrevented) return;
  const tag = (ev.target && ev.target.tagName) || '';
  if (['INPUT', 'TEXTAREA', 'SELECT'].includes(tag)) return;
  if (document.querySelector('#reason-dialog[open], #note-dialog[open], #help-dialog[open]')) return;
  const dlg = $('#alert-dialog');
  if (dlg.open) {
    const btn = DETAIL_KEYS[ev.key];
    if (btn && !$(btn).disabled) { $(btn).click(); ev.preventDefault(); }
    return;
  }
  const action = TRIAGE_KEYS[ev.key];
  if (action) { action(); ev.preventDefault(); }
});
$('#help-open').addEventListener('click', () => $('#help-dialog').showModal());

// -------------------------------------------------------------------- clock
const clockText = () => `${new Date().toISOString().slice(11, 19)} UTC · ${localTime(Date.now())} local`;
setInterval(() => setText('clock', clockText()), 1000);
setText('clock', clockText());
setInterval(loadVehicles, 5000);
setInterval(() => rejected.refresh(), 5000);
rejected.refresh();

stream.connect();
loadVehicles().then(() => { if (!current) alerts.reload(); });
setup3d();
showUser();
