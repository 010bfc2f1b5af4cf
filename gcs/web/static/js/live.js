// Live view: the latest frame of the selected vehicle with overlays drawn from the `frame` event.
//
// Every `frame` event (<= 10 Hz per vehicle) asks for /ui/live/{id}/rgb.jpg (or depth.jpg);
// one request is in flight at a time and the newest event wins, so a slow browser never
// builds a backlog. Overlays (pipe centre line, right-of-way band, intruder boxes) come in RGB
// pixel coordinates with the event and are scaled to the image actually shown.

import { apiBlob } from './api.js';
import { $, fmt, setText } from './util.js';

const STALE_MS = 2000;

export class LiveView {
  constructor() {
    this.canvas = $('#live-canvas');
    this.ctx = this.canvas.getContext('2d');
    this.wrap = this.canvas.parentElement;
    this.vehicle = null;
    this.mode = 'rgb';
    this.overlays = true;
    this.pending = null;
    this.inflight = false;
    this.recent = new Map();       // frame number -> event data (for header-matched overlays)
    this.drawTimes = [];
    this.lastDrawWall = 0;
    this.lastMeta = null;
    this.lastBitmap = null;
    this.framesDrawn = 0;
    this.firstFrameAt = null;
    this.bindControls();
    new ResizeObserver(() => this.redraw()).observe(this.wrap);
    setInterval(() => this.tick(), 500);
  }

  bindControls() {
    const rgb = $('#view-rgb');
    const depth = $('#view-depth');
    const setMode = (mode) => {
      this.mode = mode;
      rgb.setAttribute('aria-pressed', String(mode === 'rgb'));
      depth.setAttribute('aria-pressed', String(mode === 'depth'));
      document.querySelector('#live-panel .legend').hidden = mode === 'depth';
      this.refresh();
    };
    rgb.addEventListener('click', () => setMode('rgb'));
    depth.addEventListener('click', () => setMode('depth'));
    this.toggleDepth = () => setMode(this.mode === 'rgb' ? 'depth' : 'rgb');
    const ov = $('#toggle-overlays');
    this.toggleOverlays = () => {
      this.overlays = !this.overlays;
      ov.setAttribute('aria-pressed', String(this.overlays));
      this.redraw();
    };
    ov.addEventListener('click', this.toggleOverlays);
  }

  setVehicle(id) {
    if (id === this.vehicle) return;
    this.vehicle = id;
    this.recent.clear();
    this.lastMeta = null;
    this.lastBitmap = null;
    this.drawTimes = [];
    this.wrap.classList.remove('has-frame', 'is-stale');
    this.ctx.clearRect(0, 0, this.canvas.width, this.canvas.height);
    this.refresh();
  }

  /** Fetch the current image once (vehicle or mode changed) even without a new event. */
  refresh() {
    if (!this.vehicle) return;
    this.pending = this.lastMeta || { frame: null, vehicle_id: this.vehicle, _refresh: true };
    this.pull();
  }

  onFrame(data) {
    if (!data || data.vehicle_id !== this.vehicle) return;
    this.recent.set(data.frame, data);
    if (data.image === null && this.mode === 'rgb') {
      // metadata-only frame (images shed by the bandwidth cap or lost): keep the last image
      this.lastMetaOnly = performance.now();
      return;
    }
    if (this.recent.size > 40) this.recent.delete(this.recent.keys().next().value);
    this.pending = data;
    this.pull();
  }

  async pull() {
    if (this.inflight || !this.pending || !this.vehicle) return;
    const meta = this.pending;
    this.pending = null;
    this.inflight = true;
    try {
      const kind = this.mode === 'depth' ? 'depth' : 'rgb';
      const bust = meta.frame ?? Date.now();
      const got = await apiBlob(`/ui/live/${encodeURIComponent(this.vehicle)}/${kind}.jpg?f=${bust}`);
      if (got) {
        const bitmap = await createImageBitmap(got.blob);
        const hdr = got.headers.get('x-frame');
        const matched = hdr !== null && this.recent.has(Number(hdr)) ? this.recent.get(Number(hdr)) : meta;
        this.show(bitmap, matched._refresh ? this.lastMeta : matched, !meta._refresh);
      }
    } catch (err) {
      console.warn('live frame fetch failed', err);
    } finally {
      this.inflight = false;
      if (this.pending) this.pull();
    }
  }

  show(bitmap, meta, fresh) {
    if (this.lastBitmap && this.lastBitmap !== bitmap && this.lastBitmap.close) this.lastBitmap.close();
    this.lastBitmap = bitmap;
    if (meta) this.lastMeta = meta;
    if (fresh) {
      const now = performance.now();
      this.drawTimes.push(now);
      this.lastDrawWall = now;
      this.framesDrawn += 1;
      if (this.firstFrameAt === null) {
        this.firstFrameAt = now;
        window.__gcsFirstFrameMs = now;  // read by the tests / demo timing
      }
    }
    this.redraw();
    this.wrap.classList.add('has-frame');
    this.canvas.dataset.frame = meta && meta.frame != null ? String(meta.frame) : '';
    this.canvas.dataset.framesDrawn = String(this.framesDrawn);
    if (meta) {
      setText('live-frame', meta.frame != null ? String(meta.frame) : '—');
      setText('live-latency', fmt(meta.latency_ms, 0, 'ms'));
      setText('live-detect', fmt(meta.detect_ms, 1, 'ms'));
    }
    this.tick();
  }

  /** The canvas fills the panel (aspect kept) at the screen's own pixel density: the image is
   * scaled once, smoothly, and the overlays are drawn at that resolution (crisp lines and labels),
   * instead of a 320x240 bitmap stretched by CSS. */
  redraw() {
    const bmp = this.lastBitmap;
    if (!bmp) return;
    const box = this.wrap.getBoundingClientRect();
    const fit = box.width > 0 && box.height > 0 ? Math.min(box.width / bmp.width, box.height / bmp.height) : 1;
    const dpr = window.devicePixelRatio || 1;
    const w = Math.max(1, Math.round(bmp.width * fit * dpr));
    const h = Math.max(1, Math.round(bmp.height * fit * dpr));
    if (this.canvas.width !== w || this.canvas.height !== h) {
      this.canvas.width = w;
      this.canvas.height = h;
      this.canvas.style.width = `${w / dpr}px`;
      this.canvas.style.height = `${h / dpr}px`;
    }
    this.canvas.dataset.image = `${bmp.width}x${bmp.height}`;
    const ctx = this.ctx;
    ctx.imageSmoothingEnabled = true;
    ctx.imageSmoothingQuality = 'high';
    ctx.drawImage(bmp, 0, 0, w, h);
    // Overlays are in RGB pixels: on the depth image (another camera) they would sit off by the
    // depth-RGB baseline and focal length, so the depth view shows the image alone.
    if (this.overlays && this.lastMeta && this.mode === 'rgb') drawOverlays(ctx, this.lastMeta, w, h);
  }

  tick() {
    const now = performance.now();
    this.drawTimes = this.drawTimes.filter((t) => now - t < 5000);
    const fps = this.drawTimes.length >= 2 ? (this.drawTimes.length - 1) / ((this.drawTimes.at(-1) - this.drawTimes[0]) / 1000) : 0;
    setText('live-fps', fps.toFixed(1));
    const badge = $('#live-stale');
    const hasFrame = this.lastBitmap !== null;
    const silentMs = now - this.lastDrawWall;
    const stale = hasFrame && (silentMs > STALE_MS || (this.lastMeta && this.lastMeta.stale));
    badge.hidden = !stale;
    this.wrap.classList.toggle('is-stale', Boolean(stale));
    const age = `last frame ${Math.round(silentMs / 1000)} s ago`;
    if (stale) badge.textContent = this.online === false ? `vehicle offline · ${age}` : `STALE · ${age}`;
    badge.classList.toggle('is-offline', this.online === false);
  }

  /** Online / offline (main.js): an offline vehicle's last image is labelled as such, not STALE. */
  setOnline(online) {
    this.online = online;
    this.tick();
  }
}

/** Draw the right-of-way band, the pipe centre line and intruder boxes (RGB pixel coords). */
export function drawOverlays(ctx, meta, width, height) {
  const img = meta.image || {};
  const sx = img.width ? width / img.width : 1;
  const sy = img.height ? height / img.height : 1;
  const k = Math.max(1, width / 640);
  ctx.save();
  ctx.lineJoin = 'round';
  ctx.lineCap = 'round';
  for (const poly of meta.row_px || []) {
    if (!poly || poly.length < 3) continue;
    ctx.beginPath();
    poly.forEach(([u, v], i) => (i ? ctx.lineTo(u * sx, v * sy) : ctx.moveTo(u * sx, v * sy)));
    ctx.closePath();
    ctx.fillStyle = 'rgba(34, 211, 238, 0.14)';
    ctx.fill();
    ctx.setLineDash([8 * k, 6 * k]);
    ctx.lineWidth = 1.5 * k;
    ctx.strokeStyle = 'rgba(34, 211, 238, 0.85)';
    ctx.stroke();
    ctx.setLineDash([]);
  }
  for (const seg of meta.segments_px || []) {
    if (!seg || seg.length < 2) continue;
    for (const [w, c] of [[6 * k, 'rgba(0,0,0,0.55)'], [3 * k, '#ffd60a']]) {
      ctx.beginPath();
      seg.forEach(([u, v], i) => (i ? ctx.lineTo(u * sx, v * sy) : ctx.moveTo(u * sx, v * sy)));
      ctx.lineWidth = w;
      ctx.strokeStyle = c;
      ctx.stroke();
    }
    for (const [u, v] of [seg[0], seg.at(-1)]) {
      ctx.beginPath();
      ctx.arc(u * sx, v * sy, 4 * k, 0, 2 * Math.PI);
      ctx.fillStyle = '#ffd60a';
      ctx.fill();
      ctx.lineWidth = 1.5 * k;
      ctx.strokeStyle = '#000';
      ctx.stroke();
    }
  }
  ctx.font = `600 ${Math.round(12 * k)}px system-ui, sans-serif`;
  ctx.textBaseline = 'top';
  for (const it of meta.intruders || []) {
    if (!it.bbox) continue;
    const [u, v, w, h] = it.bbox;
    const inRow = it.in_row !== false;
    const colour = inRow ? '#f05252' : '#f5a524';
    ctx.lineWidth = 2 * k;
    ctx.strokeStyle = colour;
    ctx.strokeRect(u * sx, v * sy, w * sx, h * sy);
    const dist = typeof it.distance_to_pipeline === 'number' ? ` · ${it.distance_to_pipeline.toFixed(2)} m` : '';
    const id = it.alert_id != null ? `#${it.alert_id} ` : '';
    const score = typeof it.score === 'number' ? ` ${it.score.toFixed(2)}` : '';
    const label = `${id}${it.class || 'object'}${score}${dist}`;
    const tw = ctx.measureText(label).width + 8 * k;
    const th = 17 * k;
    const ly = v * sy - th >= 0 ? v * sy - th : v * sy + h * sy;
    ctx.fillStyle = colour;
    ctx.fillRect(u * sx - k, ly, tw, th);
    ctx.fillStyle = inRow ? '#fff' : '#1f1400';
    ctx.fillText(label, u * sx + 3 * k, ly + 2 * k);
  }
  ctx.restore();
}
