// The page's WebSocket to the ground station: reconnects after a second when it drops, hands
// each message (or each of a batch, a JSON array) to the handler registered for its type ("t"),
// and says whether it is open.
// While it is closed nothing is sent, so the drone's own failsafe acts (see docs/ground-station.md).
export class Connection {
  constructor(onStatus) {
    this.handlers = new Map();
    this.onStatus = onStatus;
    this.socket = null;
    this.clientId = 0;
    this.open();
  }

  on(type, handler) { this.handlers.set(type, handler); }

  get isOpen() { return this.socket !== null && this.socket.readyState === WebSocket.OPEN; }

  send(message) {
    if (!this.isOpen) return false;
    this.socket.send(JSON.stringify(message));
    return true;
  }

  open() {
    const url = (location.protocol === 'https:' ? 'wss://' : 'ws://') + location.host + '/ws';
    const socket = new WebSocket(url);
    this.socket = socket;
    socket.onopen = () => this.onStatus(true);
    socket.onclose = () => {
      this.onStatus(false);
      this.clientId = 0;
      setTimeout(() => this.open(), 1000);
    };
    socket.onmessage = (event) => {
      let m;
      try { m = JSON.parse(event.data); } catch { return; }
      // Snapshots that arrived while the page was still reading come together, oldest first.
      for (const one of Array.isArray(m) ? m : [m]) {
        if (one === null || typeof one !== 'object') continue;
        if (one.t === 'hello') this.clientId = one.client;
        const h = this.handlers.get(one.t);
        if (h) h(one);
      }
    };
  }
}
