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

function perMinute(goals, fromMs, toMs) {
  const counts = new Map();
  for (const goal of goals) {
    if (goal.state !== "reached") continue;
    const minute = Math.floor(goal.updated_ms / 60000) * 60000;
    counts.set(minute, (counts.get(minute) || 0) + 1);
  }
  const points = [];
  for (let minute = Math.floor(fromMs / 60000) * 60000; minute < toMs; minute += 60000)
    points.push([Math.max(minute, fromMs), counts.get(minute) || 0, "#2e7d32"]);
  return points;
}

async function load(token, minutes) {
  showError("");
  const toMs = Date.now(), windowFromMs = toMs - minutes * 60000;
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
  const ended = goals.filter((g) => g.state !== "queued" && g.state !== "active");
  plot("goal-durations", ended.map((g) => [g.created_ms, (g.updated_ms - g.created_ms) / 1000,
    g.state === "reached" ? "#2e7d32" : "#c62828"]), fromMs, toMs);
  $("progress").textContent = goals.length + " goals, " + plans.length + " replans, " + telemetry.length + " states";
}

function connectAndLoad() {
  const token = $("token").value, minutes = Number($("minutes").value) || 60;
  api.connect(token, "lf-web-history 0.1.0", (hello) => {
    if (check(hello, "hello")) load(token, minutes);
  }, () => {});
}

window.addEventListener("load", () => {
  $("load").onsubmit = (event) => { event.preventDefault(); connectAndLoad(); };
  connectAndLoad();
});
