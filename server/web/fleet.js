// The LF fleet's live web view (docs/web.md), over api.js: the streams of robot states, plans,
// goals, obstacles and server events, and get_state twice a second for what the streams do not
// carry (goals, lost robots, the planner's statistics).
"use strict";

const STATUS_COLOURS = {
  idle: "#9e9e9e", tracking: "#2e7d32", holding: "#1565c0", failsafe: "#c62828", unseen: "#bdbdbd",
};
const POLL_MS = 500;

const view = {
  world: null, robots: new Map(), plans: new Map(), obstacles: [], planner: null,
  solveTimes: [], selected: null,
  mapCells: [],  // the map's occupied cells at the slider's height: [x, y, size]
};

function log(text) {
  const item = document.createElement("li");
  item.textContent = new Date().toLocaleTimeString() + " " + text;
  const list = $("events");
  list.prepend(item);
  while (list.children.length > 200) list.lastChild.remove();
}

function onEvent(line) {
  if (line.type === "dropped") return log(line.count + " " + line.stream + " events dropped");
  const data = line.data;
  if (line.stream === "robot_states") {
    view.robots.set(data.robot, { ...(view.robots.get(data.robot) || {}), ...data });
  } else if (line.stream === "plans") {
    for (const path of data.robots) view.plans.set(path.robot, path.waypoints);
  } else if (line.stream === "goal_events") {
    log("goal " + data.goal_id + " of " + data.robot + ": " + (data.from || "new") + " -> " + data.to);
  } else if (line.stream === "server_events") {
    log(data.kind + (data.robot ? " " + data.robot : "") + ": " + data.message);
  } else if (line.stream === "obstacle_changes") {
    log("obstacle " + data.id + " " + data.change);
  }
}

function start(hello) {
  if (!check(hello, "hello")) return;
  $("connection").textContent = "connected";
  view.world = hello.result.world;
  $("role").textContent = "role: " + hello.result.role;
  for (const button of ["pause", "resume", "estop"]) $(button).disabled = false;
  setUpSlice(view.world.map);
  const streams = [{ stream: "robot_states", rate_hz: 10 }, { stream: "plans" }, { stream: "goal_events" },
    { stream: "server_events" }, { stream: "obstacle_changes" }];
  api.request("subscribe", { streams }).then((reply) => check(reply, "subscribe"));
  poll();
}

// The slider over the map's heights (within the workspace's), and the slice at the chosen one.
function setUpSlice(map) {
  $("slice").hidden = !map;
  view.mapCells = [];
  if (!map) return;
  const ws = view.world.workspace;
  const low = Math.max(map.min[2], ws.min[2]), high = Math.min(map.max[2], ws.max[2]);
  const slider = $("slice-z");
  slider.min = low;
  slider.max = Math.max(low, high);
  slider.step = map.resolution / 2;
  // A planar fleet's workspace is one height: a little above it, not the floor itself.
  slider.value = high > low ? (low + high) / 2 : low + map.resolution / 2;
  slider.oninput = () => loadSlice(Number(slider.value));
  loadSlice(Number(slider.value));
}

async function loadSlice(z) {
  $("slice-z-value").textContent = z.toFixed(2);
  const reply = await api.request("get_map_slice", { z });
  if (!check(reply, "get_map_slice") || Number($("slice-z").value) !== z) return;
  view.mapCells = reply.result.cells;
  $("slice-cells").textContent = "(" + view.mapCells.length + " cells" + (reply.result.truncated ? ", truncated" : "") + ")";
}

async function poll() {
  if (!api.connected()) return;
  const reply = await api.request("get_state");
  if (reply.ok) {
    for (const robot of reply.result.robots)
      view.robots.set(robot.robot, { ...(view.robots.get(robot.robot) || {}), ...robot });
    view.obstacles = reply.result.obstacles;
    view.planner = reply.result.planner;
    const last = view.planner.statistics.last_solve_ms;
    if (last !== undefined) view.solveTimes.push(last);
    if (view.solveTimes.length > 60) view.solveTimes.shift();
    showPanels();
  }
  setTimeout(poll, POLL_MS);
}

function connect(token) {
  $("connection").textContent = "connecting";
  showError("");
  api.onEvent = onEvent;
  api.connect(token, "lf-web 0.1.0", start, () => { $("connection").textContent = "disconnected"; });
}

function showPanels() {
  const p = view.planner, s = p.statistics;
  const rows = [["state", p.state], ["health", p.health], ["rate", s.achieved_rate_hz.toFixed(1) + " of " + p.rate_hz + " Hz"],
    ["replans", s.replans], ["deadline misses", s.deadline_misses], ["last solve", s.last_solve_ms.toFixed(1) + " ms"],
    ["last status", s.last_status + (s.last_message ? " (" + s.last_message + ")" : "")]];
  $("planner").innerHTML = "";
  for (const [name, value] of rows) {
    const term = document.createElement("dt"), detail = document.createElement("dd");
    term.textContent = name;
    detail.textContent = value;
    $("planner").append(term, detail);
  }
  showRobotRows();
}

// One row per robot, made once and updated in place, so that a click on a row is never lost to a
// refresh.
function showRobotRows() {
  const body = $("robots").tBodies[0];
  for (const [id, robot] of [...view.robots].sort()) {
    let row = body.querySelector(`tr[data-robot="${CSS.escape(id)}"]`);
    if (!row) {
      row = body.insertRow();
      row.dataset.robot = id;
      for (let i = 0; i < 4; i++) row.insertCell();
      row.onclick = () => { view.selected = id; showSelection(); };
    }
    row.className = id === view.selected ? "selected" : "";
    const goal = robot.goal ? robot.goal.position.map((v) => v.toFixed(1)).join(", ") : "-";
    const cells = [id, robot.lost ? "lost" : robot.status, ((robot.tracking_error || 0) * 100).toFixed(1), goal];
    cells.forEach((text, i) => { row.cells[i].textContent = text; });
  }
}

function showSelection() {
  $("selection").textContent = view.selected ? "Selected " + view.selected + ": click a point to send it there."
    : "Click a robot, then a point, to send it there.";
}

// Workspace to canvas: the top view maps x right and y up, the side view x right and z up.
function transform(canvas, uAxis, vAxis) {
  const min = view.world.workspace.min, max = view.world.workspace.max;
  const width = max[uAxis] - min[uAxis], height = Math.max(max[vAxis] - min[vAxis], 0.5);
  const scale = Math.min((canvas.width - 20) / width, (canvas.height - 20) / height);
  return {
    scale,
    at: (p) => [10 + (p[uAxis] - min[uAxis]) * scale, canvas.height - 10 - ((p[vAxis] ?? 0) - min[vAxis]) * scale],
    back: (x, y) => [min[uAxis] + (x - 10) / scale, min[vAxis] + (canvas.height - 10 - y) / scale],
  };
}

function drawShape(ctx, t, shape, side, fill) {
  ctx.fillStyle = fill;
  if (shape.type === "box") {
    const [x0, y0] = t.at(side ? [shape.min[0], 0, shape.min[2]] : shape.min);
    const [x1, y1] = t.at(side ? [shape.max[0], 0, shape.max[2]] : shape.max);
    ctx.fillRect(Math.min(x0, x1), Math.min(y0, y1), Math.abs(x1 - x0), Math.abs(y1 - y0));
  } else if (shape.type === "cylinder" && side) {
    const [x0, y0] = t.at([shape.center[0] - shape.radius, 0, shape.z[0]]);
    const [x1, y1] = t.at([shape.center[0] + shape.radius, 0, shape.z[1]]);
    ctx.fillRect(x0, y1, x1 - x0, y0 - y1);
  } else {
    const c = side ? [shape.center[0], 0, shape.center[2] ?? 0] : shape.center;
    const [x, y] = t.at(c);
    ctx.beginPath();
    ctx.arc(x, y, shape.radius * t.scale, 0, 2 * Math.PI);
    ctx.fill();
  }
}

function drawRobot(ctx, t, id, robot, side) {
  if (!robot.position) return;
  // Each robot at its own radius (a mixed fleet's differ), the fleet's from an older server.
  const r = robot.radius ?? view.world.agent_radius;
  const path = view.plans.get(id);
  if (path && path.length > 1) {
    ctx.strokeStyle = "#90a4ae";
    ctx.beginPath();
    path.forEach((p, i) => (i ? ctx.lineTo(...t.at(p)) : ctx.moveTo(...t.at(p))));
    ctx.stroke();
  }
  if (robot.goal) {
    const [gx, gy] = t.at(robot.goal.position);
    ctx.strokeStyle = "#6a1b9a";
    ctx.beginPath();
    ctx.moveTo(gx - 5, gy - 5); ctx.lineTo(gx + 5, gy + 5); ctx.moveTo(gx + 5, gy - 5); ctx.lineTo(gx - 5, gy + 5);
    ctx.stroke();
  }
  const [x, y] = t.at(robot.position);
  ctx.beginPath();
  ctx.arc(x, y, r * t.scale, 0, 2 * Math.PI);
  ctx.fillStyle = robot.lost ? "#ffffff" : STATUS_COLOURS[robot.status] || STATUS_COLOURS.unseen;
  ctx.fill();
  ctx.strokeStyle = id === view.selected ? "#ff6f00" : "#263238";
  ctx.lineWidth = id === view.selected ? 3 : 1;
  ctx.stroke();
  ctx.lineWidth = 1;
  if (!side) {
    ctx.beginPath();
    ctx.moveTo(x, y);
    ctx.lineTo(x + Math.cos(robot.yaw || 0) * r * t.scale, y - Math.sin(robot.yaw || 0) * r * t.scale);
    ctx.stroke();
    ctx.fillStyle = "#000";
    // Its id, and how far it is off its plan's reference (the agent's tracking error).
    const error = robot.tracking_error ? " " + (100 * robot.tracking_error).toFixed(0) + " cm" : "";
    ctx.fillText(id + (robot.lost ? " (lost)" : error), x + r * t.scale + 2, y - 2);
  }
}

const GUESS_STYLES = {  // how each of the planner's guesses is drawn: colour and dashes
  ahead: ["rgba(239, 108, 0, 0.9)", []], held: ["rgba(106, 27, 154, 0.7)", [2, 3]],
  turning_back: ["rgba(106, 27, 154, 0.7)", [6, 3]],
};

// What the planner predicts of a moving obstacle (get_state's prediction): for each guess, its
// centre's way and its grown footprint each second and at the horizon. A vertical cylinder (a
// person) spans its height, so the side view draws only spheres' guesses.
function drawPrediction(ctx, t, obstacle, side) {
  if (side && obstacle.shape.type === "cylinder") return;
  const at = (sample) => t.at(side ? [sample[1], 0, sample[3]] : [sample[1], sample[2]]);
  for (const guess of obstacle.prediction) {
    const [colour, dashes] = GUESS_STYLES[guess.guess] || GUESS_STYLES.ahead;
    ctx.strokeStyle = colour;
    ctx.setLineDash(dashes);
    ctx.beginPath();
    guess.path.forEach((sample, i) => (i ? ctx.lineTo(...at(sample)) : ctx.moveTo(...at(sample))));
    ctx.stroke();
    guess.path.forEach((sample, i) => {
      const last = i === guess.path.length - 1;
      if (i === 0 || (!last && Math.abs(sample[0] - Math.round(sample[0])) > 1e-6)) return;
      ctx.beginPath();
      ctx.arc(...at(sample), sample[4] * t.scale, 0, 2 * Math.PI);
      ctx.stroke();
    });
    ctx.setLineDash([]);
  }
}

function drawView(canvas, side) {
  const ctx = canvas.getContext("2d");
  ctx.clearRect(0, 0, canvas.width, canvas.height);
  if (!view.world) return;
  const t = transform(canvas, 0, side ? 2 : 1);
  const [x0, y0] = t.at(view.world.workspace.min), [x1, y1] = t.at(view.world.workspace.max);
  ctx.strokeStyle = "#263238";
  ctx.strokeRect(x0, y1, x1 - x0, y0 - y1);
  if (!side) {
    ctx.fillStyle = "#455a64";
    for (const [x, y, size] of view.mapCells) {
      const [cx, cy] = t.at([x - size / 2, y + size / 2]);
      ctx.fillRect(cx, cy, size * t.scale, size * t.scale);
    }
  }
  for (const obstacle of view.world.obstacles || []) drawShape(ctx, t, obstacle, side, "#78909c");
  for (const obstacle of view.obstacles) {
    drawShape(ctx, t, obstacle.shape, side, "rgba(255, 143, 0, 0.6)");
    if (obstacle.prediction) drawPrediction(ctx, t, obstacle, side);
  }
  for (const [id, robot] of view.robots) drawRobot(ctx, t, id, robot, side);
}

function drawSparkline() {
  const canvas = $("sparkline"), ctx = canvas.getContext("2d");
  ctx.clearRect(0, 0, canvas.width, canvas.height);
  if (view.solveTimes.length < 2 || !view.planner) return;
  const top = Math.max(1000 / view.planner.rate_hz, ...view.solveTimes);
  ctx.strokeStyle = "#1565c0";
  ctx.beginPath();
  view.solveTimes.forEach((ms, i) => {
    const x = (i / 59) * canvas.width, y = canvas.height - (ms / top) * canvas.height;
    i ? ctx.lineTo(x, y) : ctx.moveTo(x, y);
  });
  ctx.stroke();
}

function frame() {
  drawView($("top"), false);
  drawView($("side"), true);
  drawSparkline();
  requestAnimationFrame(frame);
}

// A click on a robot selects it; a click elsewhere sends the selected robot there (at its height).
async function onTopClick(event) {
  if (!view.world) return;
  const canvas = $("top"), box = canvas.getBoundingClientRect();
  const t = transform(canvas, 0, 1);
  const [x, y] = t.back(event.clientX - box.left, event.clientY - box.top);
  for (const [id, robot] of view.robots) {
    if (robot.position && Math.hypot(robot.position[0] - x, robot.position[1] - y) < 1.5 * (robot.radius ?? view.world.agent_radius)) {
      view.selected = id;
      showSelection();
      return;
    }
  }
  const robot = view.robots.get(view.selected);
  if (!robot || !robot.position) return;
  const reply = await api.request("set_goals", { goals: [{ robot: view.selected, position: [x, y, robot.position[2]] }] });
  if (check(reply, "set_goals " + view.selected)) log("goal sent to " + view.selected);
}

window.addEventListener("load", () => {
  $("connect").onsubmit = (event) => { event.preventDefault(); connect($("token").value); };
  $("top").onclick = onTopClick;
  $("pause").onclick = async () => check(await api.request("pause"), "pause");
  $("resume").onclick = async () => check(await api.request("resume"), "resume");
  $("estop").onclick = async () => check(await api.request("emergency_stop", { mode: "hold" }), "emergency_stop");
  requestAnimationFrame(frame);
  connect("");
});
