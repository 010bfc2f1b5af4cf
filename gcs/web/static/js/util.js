// Small DOM and formatting helpers shared by the dashboard modules.

export const $ = (sel, root = document) => root.querySelector(sel);

/** Create an element: el('li', {class: 'x', dataset: {id: 1}}, child, 'text'). */
export function el(tag, attrs = {}, ...children) {
  const node = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs)) {
    if (v === undefined || v === null || v === false) continue;
    if (k === 'class') node.className = v;
    else if (k === 'dataset') Object.assign(node.dataset, v);
    else if (k === 'text') node.textContent = v;
    else if (k.startsWith('on') && typeof v === 'function') node.addEventListener(k.slice(2), v);
    else node.setAttribute(k, v === true ? '' : String(v));
  }
  for (const c of children.flat()) {
    if (c === undefined || c === null || c === false) continue;
    node.append(c instanceof Node ? c : document.createTextNode(String(c)));
  }
  return node;
}

export function setText(id, text) {
  const node = document.getElementById(id);
  if (node && node.textContent !== text) node.textContent = text;
}

export function num(v) {
  const n = typeof v === 'string' ? Number(v) : v;
  return typeof n === 'number' && Number.isFinite(n) ? n : null;
}

export function fmt(v, digits = 1, unit = '') {
  const n = num(v);
  return n === null ? '—' : `${n.toFixed(digits)}${unit ? ' ' + unit : ''}`;
}

/** Pick the first present, non-null key among alternatives (telemetry field names vary). */
export function pick(obj, ...keys) {
  if (!obj) return undefined;
  for (const k of keys) {
    const parts = k.split('.');
    let v = obj;
    for (const p of parts) v = v == null ? undefined : v[p];
    if (v !== undefined && v !== null) return v;
  }
  return undefined;
}

export function parseTime(v) {
  if (v === null || v === undefined) return null;
  if (typeof v === 'number') return v > 1e12 ? v : v * 1000;
  const t = Date.parse(v);
  return Number.isNaN(t) ? null : t;
}

export function timeOfDay(v) {
  const t = parseTime(v);
  if (t === null) return '—';
  return new Date(t).toISOString().slice(11, 19) + 'Z';
}

export function ago(v) {
  const t = parseTime(v);
  if (t === null) return '—';
  const s = Math.max(0, (Date.now() - t) / 1000);
  if (s < 60) return `${Math.round(s)} s ago`;
  if (s < 3600) return `${Math.round(s / 60)} min ago`;
  return `${(s / 3600).toFixed(1)} h ago`;
}

export function debounce(fn, ms) {
  let timer = null;
  return (...args) => { clearTimeout(timer); timer = setTimeout(() => fn(...args), ms); };
}

export const STATUS_PILL = {
  new: 'pill-danger', acknowledged: 'pill-warn', dismissed: 'pill-muted', resolved: 'pill-ok',
};

/** Local wall-clock time of day (the operator's time zone), beside the UTC of timeOfDay. */
export function localTime(v) {
  const t = parseTime(v);
  if (t === null) return '—';
  return new Date(t).toLocaleTimeString([], { hour: '2-digit', minute: '2-digit', second: '2-digit', hour12: false });
}
