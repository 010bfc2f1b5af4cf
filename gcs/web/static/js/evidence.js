// Alert dialog extras (issue 17): the evidence clip player and the "Loiter over it" action.
// Called by alerts.js when the dialog shows an alert; builds its own elements next to the
// snapshot, so the dialog's markup stays alerts.js/index.html's.

import { api } from './api.js';
import { el } from './util.js';

let shown = null;  // alert id whose extras are on screen

function slot() {
  const fig = document.querySelector('#alert-dialog .ad-figure');
  if (!fig) return null;
  let box = document.getElementById('ad-evidence');
  if (!box) {
    box = el('div', { id: 'ad-evidence', class: 'ad-evidence' });
    fig.append(box);
  }
  return box;
}

/** The clip of alert ``a`` in a <video> (hidden while there is none: 404 until its window has passed). */
export async function showClip(a) {
  const box = slot();
  if (!box || !a || a.id === undefined) return;
  let video = document.getElementById('ad-clip');
  if (shown !== String(a.id) && video) { video.remove(); video = null; }
  shown = String(a.id);
  let info = null;
  try { info = await api(`/alerts/${encodeURIComponent(a.id)}/clip`); } catch { info = null; }
  if (shown !== String(a.id) || !info || !info.available) return;
  if (!video) {
    video = el('video', { id: 'ad-clip', controls: true, muted: true, playsinline: true, preload: 'metadata',
                          width: String(info.width), height: String(info.height),
                          'aria-label': `Evidence clip of alert ${a.id}` });
    video.style.width = '100%';
    video.style.height = 'auto';
    box.prepend(video);
  }
  const src = info.url;
  if (video.getAttribute('src') !== src) video.src = src;
  video.dataset.frames = String(info.frames);
}

/** "Loiter over it" for a new alert when the station's policy is ``confirm`` (POST .../loiter).
 * Offered once per alert shown (the dialog refills on every alert.update: the row and its
 * message stay), withdrawn when the alert is no longer new. */
export async function showLoiter(a) {
  const box = slot();
  if (!box || !a || a.id === undefined) return;
  const id = String(a.id);
  let row = document.getElementById('ad-loiter-row');
  if (row && (row.dataset.alertId !== id || a.status !== 'new')) { row.remove(); row = null; }
  if (row || a.status !== 'new' || !a.active) return;
  let offer = null;
  try { offer = await api(`/alerts/${encodeURIComponent(a.id)}/loiter`); } catch { offer = null; }
  if (!offer || offer.policy !== 'confirm' || !offer.available || shown !== id) return;
  if (document.getElementById('ad-loiter-row')) return;  // a concurrent call offered it already
  const msg = el('span', { class: 'muted small', id: 'ad-loiter-msg' });
  const btn = el('button', {
    id: 'ad-loiter', class: 'btn', type: 'button', text: 'Loiter over it',
    title: `Hold the aircraft over the intruder for ${offer.hold_s} s, then resume the course`,
    onclick: async () => {
      btn.disabled = true;
      try {
        const r = await api(`/alerts/${encodeURIComponent(a.id)}/loiter`, { method: 'POST', body: {} });
        msg.textContent = `loiter sent to ${r.vehicle_id}`;
      } catch (err) {
        msg.textContent = `loiter not sent: ${err.message}`;
        btn.disabled = false;
      }
    },
  });
  box.append(el('p', { id: 'ad-loiter-row', dataset: { alertId: id } }, btn, ' ', msg));
}
