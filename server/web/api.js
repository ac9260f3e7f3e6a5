// The API over the web view's WebSocket (docs/api.md, one JSON line per message), shared by the
// live page (fleet.js) and the history page (history.js): connect, say hello with the token (never
// in a URL), send requests and match their replies by id, and hand stream lines to a callback.
"use strict";

const api = {
  socket: null,
  nextId: 1,
  pending: new Map(),
  onEvent: () => {},

  // Opens the WebSocket; `onOpen(hello)` runs once hello has been answered, `onClose()` when the
  // connection is gone.
  connect(token, client, onOpen, onClose) {
    if (this.socket) this.socket.close();
    const socket = new WebSocket((location.protocol === "https:" ? "wss://" : "ws://") + location.host + "/api");
    this.socket = socket;
    socket.onmessage = (message) => this.onLine(JSON.parse(message.data));
    socket.onopen = async () => {
      onOpen(await this.request("hello", { protocol: 1, client, ...(token ? { token } : {}) }));
    };
    socket.onclose = () => {
      for (const resolve of this.pending.values())
        resolve({ ok: false, error: { code: "unavailable", message: "connection closed" } });
      this.pending.clear();
      if (this.socket === socket) onClose();
    };
  },

  connected() { return this.socket !== null && this.socket.readyState === WebSocket.OPEN; },

  // One request; resolves with the reply, whose `ok` says whether it succeeded.
  request(type, fields = {}) {
    return new Promise((resolve) => {
      if (!this.connected()) {
        resolve({ ok: false, error: { code: "unavailable", message: "not connected" } });
        return;
      }
      const id = this.nextId++;
      this.pending.set(id, resolve);
      this.socket.send(JSON.stringify({ type, id, ...fields }));
    });
  },

  onLine(line) {
    if (line.type === "event" || line.type === "dropped") return this.onEvent(line);
    const resolve = this.pending.get(line.id);
    this.pending.delete(line.id);
    if (resolve) resolve(line);
  },
};

function $(id) { return document.getElementById(id); }

// A failed reply on the page (the element with id "error"), as "what: code: message".
function showError(text) {
  const box = $("error");
  box.textContent = text;
  box.hidden = !text;
}

function check(reply, what) {
  if (reply.ok) return true;
  showError(what + ": " + reply.error.code + ": " + reply.error.message);
  return false;
}
