// Which requests the bridge answers. A request must be addressed to the bridge by one of its own
// names (the Host header: 127.0.0.1, localhost or [::1] with the bridge's port, the --host address,
// and with a wildcard --host such as 0.0.0.0 every address of this machine), so a web site whose
// name merely resolves to 127.0.0.1 (DNS rebinding) gets nothing. A WebSocket must also come from
// one of the bridge's own pages (the Origin header is http:// and an allowed host), so another web
// page open in the same browser cannot drive the board. Browsers always send Origin with a
// WebSocket; a client without one (a program) is accepted only when allowNoOrigin is set.

import os from 'node:os';

const WILDCARDS = new Set(['0.0.0.0', '::', '[::]']);
const LOOPBACK = ['127.0.0.1', 'localhost', '[::1]'];

/** An address as it appears in a Host header: IPv6 in brackets, lower case. */
export function hostName(address) {
  const a = String(address).toLowerCase();
  return a.includes(':') && !a.startsWith('[') ? `[${a}]` : a;
}

function machineAddresses() {
  const out = [];
  for (const list of Object.values(os.networkInterfaces())) {
    for (const i of list ?? []) out.push(hostName(i.address.replace(/%.*$/, '')));
  }
  return out;
}

export class AccessPolicy {
  /**
   * @param host           the address the bridge listens on (--host)
   * @param allowNoOrigin  accept WebSocket clients without an Origin header
   * @param addresses      this machine's addresses, used when host is a wildcard (for tests)
   */
  constructor({ host = '127.0.0.1', allowNoOrigin = false, addresses = machineAddresses } = {}) {
    this.host = host;
    this.allowNoOrigin = allowNoOrigin;
    this.addresses = addresses;
    this.hosts = new Set();
    this.origins = new Set();
  }

  /** Sets the port the bridge listens on (known once it listens); until then nothing is allowed. */
  setPort(port) {
    const names = new Set(LOOPBACK);
    if (WILDCARDS.has(this.host)) for (const a of this.addresses()) names.add(a);
    else names.add(hostName(this.host));
    this.hosts = new Set();
    this.origins = new Set();
    for (const name of names) {
      this.hosts.add(`${name}:${port}`);
      this.origins.add(`http://${name}:${port}`);
      if (port === 80) { this.hosts.add(name); this.origins.add(`http://${name}`); }
    }
  }

  /** The origins a page of the bridge has (for messages and tests). */
  get allowedOrigins() {
    return [...this.origins];
  }

  /** null when an HTTP request may be answered, else the reason it is refused. */
  checkHost(req) {
    const host = req.headers.host;
    if (host === undefined) return 'no Host header';
    if (!this.hosts.has(host.toLowerCase())) return `Host ${JSON.stringify(host.slice(0, 80))} is not an address of this bridge`;
    return null;
  }

  /** null when a WebSocket upgrade may be accepted, else the reason it is refused. */
  checkUpgrade(req) {
    const hostProblem = this.checkHost(req);
    if (hostProblem) return hostProblem;
    const origin = req.headers.origin;
    if (origin === undefined) {
      return this.allowNoOrigin ? null : 'no Origin header (a program, not a page of the bridge; start the bridge with --allow-no-origin to accept it)';
    }
    if (!this.origins.has(origin.toLowerCase())) return `Origin ${JSON.stringify(origin.slice(0, 80))} is not a page of this bridge`;
    return null;
  }
}
