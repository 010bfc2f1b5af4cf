// Admin panel: webhook receivers, a "Send test" button per receiver, and its delivery log
// (/api/v1/admin/webhooks, admin role; docs/integrations.md). Self-contained: the integrator
// mounts it where admin tools live, e.g.
//   import { mountWebhooksPanel } from './webhooks.js';
//   mountWebhooksPanel(document.getElementById('admin-webhooks'));
// Every value from the server is put in the page as text (el(..., {text})), never as HTML.

import { api } from './api.js';
import { el, timeOfDay } from './util.js';

const EVENTS = ['new', 'update', 'end', 'status'];

function deliveryRow(d) {
  const why = d.error || (d.http_status ? `HTTP ${d.http_status}` : '');
  return el('tr', { class: `delivery ${d.status}` },
    el('td', { text: timeOfDay(d.created_at) }), el('td', { text: d.event }),
    el('td', { text: d.alert_id ?? '' }), el('td', { class: 'status', text: d.status }),
    el('td', { text: String(d.attempts) }),
    el('td', { text: d.latency_ms == null ? '' : `${d.latency_ms.toFixed(0)} ms` }), el('td', { text: why }));
}

async function showDeliveries(hook, box) {
  const { items } = await api(`/admin/webhooks/${hook.id}/deliveries?limit=20`);
  box.replaceChildren(el('table', { class: 'deliveries' },
    el('thead', {}, el('tr', {}, ...['time', 'event', 'alert', 'status', 'attempts', 'latency', 'result']
      .map((h) => el('th', { text: h })))),
    el('tbody', {}, ...items.map(deliveryRow))));
}

function hookItem(hook, refresh, note) {
  const log = el('div', { class: 'webhook-log' });
  const test = async () => {
    note('sending a test delivery ...');
    try {
      const d = await api(`/admin/webhooks/${hook.id}/test`, { method: 'POST' });
      note(d.status === 'delivered' ? `test delivered (HTTP ${d.http_status}, ${d.latency_ms.toFixed(0)} ms)`
        : `test failed: ${d.error}`);
    } catch (e) { note(`test failed: ${e.message}`); }
    await showDeliveries(hook, log);
  };
  const remove = async () => {
    if (!confirm(`Remove webhook "${hook.name}" and its log?`)) return;
    await api(`/admin/webhooks/${hook.id}`, { method: 'DELETE' });
    refresh();
  };
  const filters = [hook.events.join('/'), hook.classes && hook.classes.join(','),
    hook.min_score != null && `score>=${hook.min_score}`, hook.vehicle_id, hook.route].filter(Boolean).join(' · ');
  return el('li', { class: 'webhook', dataset: { id: hook.id } },
    el('strong', { text: hook.name }), ' ', el('code', { text: hook.url }), ' ', el('span', { text: filters }),
    hook.enabled ? '' : el('em', { text: ' (disabled)' }), ' ',
    el('button', { type: 'button', class: 'webhook-test', onclick: test, text: 'Send test' }), ' ',
    el('button', { type: 'button', onclick: () => showDeliveries(hook, log), text: 'Log' }), ' ',
    el('button', { type: 'button', onclick: remove, text: 'Remove' }), log);
}

function addForm(refresh, note) {
  const name = el('input', { name: 'name', required: true, maxlength: 128, placeholder: 'name' });
  const url = el('input', { name: 'url', type: 'url', required: true, placeholder: 'receiver URL (http or https)' });
  const boxes = EVENTS.map((e) => el('input', { type: 'checkbox', value: e, checked: e === 'new' }));
  const submit = async (ev) => {
    ev.preventDefault();
    const events = boxes.filter((b) => b.checked).map((b) => b.value);
    try {
      const h = await api('/admin/webhooks', { method: 'POST', body: { name: name.value, url: url.value, events } });
      note(`added; its secret (shown once, copy it now): ${h.secret}`);
      refresh();
    } catch (e) { note(`not added: ${e.message}`); }
  };
  return el('form', { class: 'webhook-add', onsubmit: submit }, name, url,
    ...EVENTS.map((e, i) => el('label', {}, boxes[i], e)), el('button', { type: 'submit', text: 'Add webhook' }));
}

/** Render the panel into ``container`` (replaces its content); returns a refresh function. */
export function mountWebhooksPanel(container) {
  const list = el('ul', { class: 'webhooks' });
  const status = el('p', { class: 'webhook-note', role: 'status' });
  const note = (t) => { status.textContent = t; };
  const refresh = async () => {
    try {
      const { items } = await api('/admin/webhooks');
      list.replaceChildren(...items.map((h) => hookItem(h, refresh, note)));
    } catch (e) { note(e.status === 403 ? 'webhooks: admins only' : `webhooks: ${e.message}`); }
  };
  container.replaceChildren(el('h2', { text: 'Webhooks' }), list, addForm(refresh, note), status);
  refresh();
  return refresh;
}
