// REST client and the live event stream (docs/api.md). Same origin only: nothing leaves the GCS.

export const API = '/api/v1';

// Credentials: the session cookie the login sets (HttpOnly: this script never sees it; the
// browser sends it with every same-origin request). Nothing here reads, stores or forwards a
// token: a ?token= in the page's address is dropped, never kept (docs/security.md).

/** Remove a ?token= from the address bar (and so from history and bookmarks); it is never used. */
export function dropUrlToken() {
  const url = new URL(location.href);
  if (!url.searchParams.has('token')) return;
  url.searchParams.delete('token');
  history.replaceState(null, '', url.pathname + url.search + url.hash);
}

/** Where the login form sends the browser back to: this page. */
export function loginUrl() {
  return `/login?next=${encodeURIComponent(location.pathname + location.search + location.hash)}`;
}

export class ApiError extends Error {
  constructor(status, problem) {
    super(problem && (problem.detail || problem.title) ? (problem.detail || problem.title) : `HTTP ${status}`);
    this.status = status;
    this.problem = problem;
  }
}

let onUnauthorized = () => {};
export function setUnauthorizedHandler(fn) { onUnauthorized = fn; }

/** JSON request against /api/v1; throws ApiError carrying the RFC 7807 problem. */
export async function api(path, { method = 'GET', body, signal } = {}) {
  const headers = { Accept: 'application/json' };
  if (body !== undefined) headers['Content-Type'] = 'application/json';
  const res = await fetch(API + path, {
    method, headers, signal, credentials: 'same-origin',
    body: body === undefined ? undefined : JSON.stringify(body),
  });
  if (res.status === 401) onUnauthorized();
  const type = res.headers.get('content-type') || '';
  const data = type.includes('json') ? await res.json().catch(() => null) : null;
  if (!res.ok) throw new ApiError(res.status, data);
  return data;
}

/** Binary GET (images) as a Blob, with the same auth. Returns null on 204/404. ``path`` under
 * /api/v1 unless it starts with /ui/. */
export async function apiBlob(path, { signal } = {}) {
  const headers = {};
  const url = path.startsWith('/ui/') ? path : API + path;
  const res = await fetch(url, { headers, signal, cache: 'no-store', credentials: 'same-origin' });
  if (res.status === 404 || res.status === 204) return null;
  if (res.status === 401) onUnauthorized();
  if (!res.ok) throw new ApiError(res.status, null);
  return { blob: await res.blob(), headers: res.headers };
}

export const EVENT_TYPES = [
  'alert.new', 'alert.update', 'alert.end', 'alert.status', 'frame', 'telemetry', 'link',
  'vehicle.online', 'vehicle.offline', 'command.ack',
];

/**
 * Server-Sent Events from /api/v1/events with automatic reconnect (the browser resends
 * Last-Event-ID, the server replays what was missed). Listeners: on(type, fn(data, id)).
 */
export class EventStream {
  constructor() {
    this.listeners = new Map();
    this.state = 'connecting';
    this.lastEventAt = 0;
    this.es = null;
  }

  on(type, fn) {
    if (!this.listeners.has(type)) this.listeners.set(type, []);
    this.listeners.get(type).push(fn);
    return this;
  }

  emit(type, data, id) {
    for (const fn of this.listeners.get(type) || []) {
      try { fn(data, id); } catch (err) { console.warn('event handler failed', type, err); }
    }
  }

  setState(state) {
    if (state === this.state) return;
    this.state = state;
    this.emit('_state', state);
  }

  connect() {
    this.open();
    // A stream the browser gave up on (e.g. 401 then signed in) is reopened.
    setInterval(() => {
      if (this.es && this.es.readyState === EventSource.CLOSED) {
        this.es.close();
        this.open();
        this.emit('_reopen', null);  // events may have been missed: views reload from REST
      }
    }, 5000);
  }

  open() {
    const q = new URLSearchParams({ types: 'alert,frame,telemetry,link,vehicle,command' });
    this.es = new EventSource(`${API}/events?${q}`);
    this.es.onopen = () => this.setState('live');
    this.es.onerror = () => this.setState(this.es.readyState === EventSource.CLOSED ? 'down' : 'reconnecting');
    for (const type of EVENT_TYPES) {
      this.es.addEventListener(type, (ev) => {
        this.lastEventAt = performance.now();
        let data = null;
        try { data = JSON.parse(ev.data); } catch { return; }
        this.setState('live');
        this.emit(type, data, ev.lastEventId);
      });
    }
  }
}
