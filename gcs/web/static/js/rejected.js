// Link warnings: datagrams the ground station refused, per source address and reason
// (GET /api/v1/link/rejected; issue 20 item 4). An aircraft flown with the wrong key file never
// appears as a vehicle: this is where the operator sees that it is trying.

import { api } from './api.js';
import { ago, el } from './util.js';

const SHOW_FOR_S = 300;  // a source silent for 5 minutes is no longer shown

export class RejectedSources {
  constructor(node) {
    this.node = node;
  }

  async refresh() {
    let res;
    try {
      res = await api('/link/rejected');
    } catch (err) {
      console.warn('link warnings failed', err);
      return;
    }
    this.render(res && Array.isArray(res.items) ? res.items : []);
  }

  render(items) {
    const now = Date.now() / 1000;
    const recent = items.filter((r) => now - Number(r.last_seen) <= SHOW_FOR_S);
    this.node.replaceChildren(...recent.map((r) => el('li', { class: 'link-warn-item', dataset: { source: r.source, reason: r.reason } },
      el('span', { text: r.text }), el('span', { class: 'muted small', text: ` · last ${ago(r.last_seen)}` }))));
    this.node.hidden = recent.length === 0;
  }
}
