// The LF fleet's history page (docs/web.md): reads goals, plans and telemetry with get_history,
// page after page (showing its progress), and plots them on canvases with time along x.
"use strict";

const MAX_PAGES = 500;  // per kind: 500000 rows at most, so that a huge history cannot hang the page
const drawn = {};       // points drawn per plot, for the browser test

// Every row of `kind` since `from_ms`, following next_cursor.
async function readAll(kind, fromMs) {
  const rows = [];
  let cursor = null;
  for (let page = 0; page < MAX_PAGES; page++) {
    const reply = await api.request("get_history", { kind, from_ms: fromMs, limit: 1000, ...(cursor ? { cursor } : {}) });
    if (!check(reply, "get_history " + kind)) return rows;
    rows.push(...reply.result.items);
    $("progress").textContent = "reading " + kind + ": " + rows.length + " rows";
    cursor = reply.result.next_cursor;
    if (!cursor) return rows;
  }
  showError("get_history " + kind + ": more than " + MAX_PAGES * 1000 + " rows; showing the first");
  return rows;
}

// Points [t_ms, value, colour] on axes: time along x, value along y from 0.
function plot(id, points, fromMs, toMs) {
  const canvas = $(id), ctx = canvas.getContext("2d");
  ctx.clearRect(0, 0, canvas.width, canvas.height);
  const left = 50, bottom = canvas.height - 25, right = canvas.width - 10, top = 10;
  const yMax = points.reduce((most, p) => Math.max(most, p[1]), 1e-9) * 1.05;
  ctx.strokeStyle = "#263238";
  ctx.strokeRect(left, top, right - left, bottom - top);
  ctx.fillStyle = "#263238";
  ctx.fillText(yMax.toFixed(yMax < 10 ? 2 : 0), 2, top + 8);
  ctx.fillText("0", 30, bottom);
  ctx.fillText(new Date(fromMs).toLocaleTimeString(), left, canvas.height - 8);
  ctx.fillText(new Date(toMs).toLocaleTimeString(), right - 60, canvas.height - 8);
  const span = Math.max(1, toMs - fromMs);
  for (const [t, value, colour] of points) {
    ctx.fillStyle = colour || "#1565c0";
    ctx.fillRect(left + ((t - fromMs) / span) * (right - left) - 1, bottom - (value / yMax) * (bottom - top) - 1, 3, 3);
  }
  drawn[id] = { points: points.length, max: points.reduce((most, p) => Math.max(most, p[1]), 0) };
}

// Goals reached per minute, in minutes counted from the window's start. A last bin shorter than a
// minute is scaled to a rate and drawn lighter; one under 15 s is left out as too short to tell,
// unless it is all there is.
function perMinute(goals, fromMs, toMs) {
  const starts = [];
  for (let start = fromMs; start < toMs; start += 60000)
    if (toMs - start >= 15000 || start === fromMs) starts.push(start);
  const counts = new Array(starts.length).fill(0);
  for (const goal of goals) {
    if (goal.state !== "reached" || goal.updated_ms < fromMs) continue;
    const bin = Math.floor((goal.updated_ms - fromMs) / 60000);
    if (bin < counts.length) counts[bin]++;
  }
  return starts.map((start, i) => {
    const length = Math.min(60000, toMs - start);
    return [start, (counts[i] * 60000) / length, length < 60000 ? "#81c784" : "#2e7d32"];
  });
}

// How long each ended goal waited in the queue (created to active) and took (active to its end),
// by when it was created; a goal that never became active waited all its life.
function goalTimes(goals) {
  const waited = [], took = [];
  for (const g of goals) {
    if (g.state === "queued" || g.state === "active") continue;
    const started = g.started_ms ?? g.updated_ms;
    waited.push([g.created_ms, (started - g.created_ms) / 1000, "#6a1b9a"]);
    if (g.started_ms !== null && g.started_ms !== undefined)
      took.push([g.created_ms, (g.updated_ms - g.started_ms) / 1000, g.state === "reached" ? "#2e7d32" : "#c62828"]);
  }
  return { waited, took };
}

// The window: the last N minutes up to now, or, for a recorded history served read-only
// (lf-history-server), up to its newest row.
async function load(minutes, history) {
  showError("");
  const toMs = history && history.last_ms !== null ? history.last_ms + 1 : Date.now();
  const windowFromMs = toMs - minutes * 60000;
  const [goals, plans, telemetry] = [await readAll("goals", windowFromMs),
    await readAll("plans", windowFromMs), await readAll("telemetry", windowFromMs)];
  // Time starts at the oldest row in the window, so that a short history fills the plots.
  let oldest = Infinity;  // a loop, not Math.min(...): a long history overflows the argument list
  for (const g of goals) oldest = Math.min(oldest, g.created_ms);
  for (const p of plans) oldest = Math.min(oldest, p.time_ms);
  for (const t of telemetry) oldest = Math.min(oldest, t.time_ms);
  const fromMs = Number.isFinite(oldest) ? Math.max(windowFromMs, oldest) : windowFromMs;
  plot("goals-per-minute", perMinute(goals, fromMs, toMs), fromMs, toMs);
  plot("replan-times", plans.map((p) => [p.time_ms, p.solve_ms, p.status === "solved" ? "#1565c0" : "#ef6c00"]), fromMs, toMs);
  plot("tracking-error", telemetry.map((t) => [t.time_ms, 100 * t.tracking_error]), fromMs, toMs);
  const times = goalTimes(goals);
  plot("goal-waits", times.waited, fromMs, toMs);
  plot("goal-durations", times.took, fromMs, toMs);
  $("progress").textContent = goals.length + " goals, " + plans.length + " replans, " + telemetry.length + " states" +
    (history ? " (recorded history, read-only: up to " + new Date(toMs).toLocaleString() + ")" : "");
}

function connectAndLoad() {
  const token = $("token").value, minutes = Number($("minutes").value) || 60;
  api.connect(token, "lf-web-history 0.1.0", (hello) => {
    if (check(hello, "hello")) load(minutes, hello.result.history);
  }, () => {});
}

window.addEventListener("load", () => {
  $("load").onsubmit = (event) => { event.preventDefault(); connectAndLoad(); };
  connectAndLoad();
});
