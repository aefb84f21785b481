// The operator console: polls /api/state, draws the field on a canvas, sends instructions and
// commands. Plain JavaScript, no library, no build step: it works offline on a field laptop.
// Each poll is its own request, so a dropped link heals by itself; the badge says when the page
// cannot reach the view (offline) or the view has had no vehicle pose for a while (stale).
"use strict";

const POLL_MS = 300;
const STALE_S = 2.0;
const canvas = document.getElementById("field");
const ctx = canvas.getContext("2d");
const $ = (id) => document.getElementById(id);
const view = { lastOk: 0, failures: 0, snap: null, drone: null, transform: null };
window.skypilotView = view; // for the browser test and the curious operator

function token() { return $("token").value || sessionStorage.getItem("skypilot-token") || ""; }

function transformFor(field) {
  // metres (ENU, north up) -> canvas pixels; one cell = `cell` pixels, a margin round the field
  const margin = 10;
  const cell = Math.floor(Math.min((canvas.width - 2 * margin) / field.width, (canvas.height - 2 * margin) / field.height));
  const ox = field.origin[0], oy = field.origin[1], r = field.resolution;
  return {
    cell, margin,
    px: (x) => margin + ((x - ox) / r) * cell,
    py: (y) => margin + (field.height - (y - oy) / r) * cell,
    mx: (px) => ox + ((px - margin) / cell) * r,
    my: (py) => oy + (field.height - (py - margin) / cell) * r,
  };
}

function line(points, t, colour, width) {
  if (!points || points.length < 2) return;
  ctx.strokeStyle = colour; ctx.lineWidth = width; ctx.lineJoin = "round";
  ctx.beginPath();
  points.forEach(([x, y], i) => (i ? ctx.lineTo(t.px(x), t.py(y)) : ctx.moveTo(t.px(x), t.py(y))));
  ctx.stroke();
}

function drawField(snap) {
  const f = snap.field;
  ctx.clearRect(0, 0, canvas.width, canvas.height);
  if (!f) { ctx.fillText("waiting for the coverage map", 20, 30); return; }
  const t = (view.transform = transformFor(f));
  const names = ["free", "covered", "no_fly", "obstacle", "detected"];
  for (let y = 0; y < f.height; y++) {
    for (let x = 0; x < f.width; x++) {
      ctx.fillStyle = snap.palette[names[f.classes[y * f.width + x]]];
      ctx.fillRect(t.margin + x * t.cell, t.margin + (f.height - 1 - y) * t.cell, t.cell - 1, t.cell - 1);
    }
  }
  const centre = ([x, y]) => [f.origin[0] + (x + 0.5) * f.resolution, f.origin[1] + (y + 0.5) * f.resolution];
  if (snap.plan) {
    line([centre(snap.plan.start), ...snap.plan.waypoints], t, "#1e78b4", 2);
    snap.plan.sweeps.forEach((run) => line(run, t, "#cc1ab3", 3));
  }
  line(snap.track, t, "#212121", 2);
  view.drone = null;
  if (snap.pose) {
    const px = t.px(snap.pose.x), py = t.py(snap.pose.y);
    ctx.fillStyle = "#ffcc00"; ctx.strokeStyle = "#000"; ctx.lineWidth = 2;
    ctx.beginPath(); ctx.arc(px, py, Math.max(5, t.cell / 4), 0, 2 * Math.PI); ctx.fill(); ctx.stroke();
    ctx.beginPath(); ctx.moveTo(px, py);
    ctx.lineTo(px + Math.cos(snap.pose.yaw) * t.cell / 2, py - Math.sin(snap.pose.yaw) * t.cell / 2); ctx.stroke();
    view.drone = { px, py, x: t.mx(px), y: t.my(py) }; // what was drawn, back in metres
  }
}

function pct(v) { return v === undefined || v === null ? "-" : (100 * v).toFixed(1) + " %"; }

function showText(snap) {
  const m = snap.metrics || {};
  $("metrics").textContent = `CR ${pct(m.coverage_rate)}  DR ${pct(m.duplicate_rate)}  cells left ${m.cells_left ?? "-"}`;
  const a = snap.action || {};
  $("mission").textContent = "mission: " + (a.state || a.goal_status || "no goal") +
    (a.cells_remaining !== undefined ? ` (${a.cells_remaining} left)` : "");
  const v = snap.vehicle || {};
  $("vehicle").textContent = "vehicle: " + (v.flight_mode ? `${v.flight_mode}${v.armed ? " armed" : ""} ${v.bridge_state || ""}` : "-");
  $("understood").textContent = snap.spec.words || "-";
  const p = snap.plan;
  $("plan").textContent = p ? `#${p.plan_id} ${p.backend}: ${p.cells.length} cells, ${p.sweeps.length} focus sweeps, ` +
    `predicted CR ${pct(p.predicted_coverage_rate)}` : "-";
  $("foxglove").textContent = (snap.server && snap.server.foxglove) || "-";
  const list = $("diagnostics"); list.innerHTML = "";
  Object.entries(snap.diagnostics || {}).forEach(([name, d]) => {
    const li = document.createElement("li");
    li.className = "lvl" + d.level; li.textContent = `${name}: ${d.message}`; list.appendChild(li);
  });
}

function setBadge(kind, text) { const b = $("link"); b.className = "badge " + kind; b.textContent = text; }

function showLink(snap) {
  const age = snap.ages.pose;
  if (age === undefined) setBadge("stale", "live, no vehicle pose yet");
  else if (age > STALE_S) setBadge("stale", `stale: no vehicle pose for ${age.toFixed(0)} s`);
  else setBadge("live", "live");
}

async function poll() {
  const abort = new AbortController();
  const timer = setTimeout(() => abort.abort(), 2000);
  try {
    const r = await fetch("/api/state", { cache: "no-store", signal: abort.signal });
    if (!r.ok) throw new Error("HTTP " + r.status);
    const snap = await r.json();
    if (!view.snap) legend(snap.palette);
    view.snap = snap; view.lastOk = Date.now(); view.failures = 0;
    drawField(snap); showText(snap); showLink(snap);
  } catch (e) {
    view.failures += 1;
    const since = view.lastOk ? ((Date.now() - view.lastOk) / 1000).toFixed(0) + " s" : "start";
    setBadge("offline", `offline since ${since}: reconnecting`);
  } finally {
    clearTimeout(timer);
    setTimeout(poll, view.failures ? Math.min(2000, POLL_MS * (1 + view.failures)) : POLL_MS);
  }
}

async function post(path, body) {
  try {
    const r = await fetch(path, { method: "POST", headers: { "Content-Type": "application/json", "X-Skypilot-Token": token() },
      body: JSON.stringify(body) });
    const answer = await r.json();
    $("result").textContent = answer.ok === false ? `refused: ${answer.error || answer.message}` : (answer.message || "sent");
    return answer;
  } catch (e) {
    $("result").textContent = "not sent: the view is unreachable";
    return null;
  }
}

$("instruction-form").addEventListener("submit", (ev) => {
  ev.preventDefault();
  $("understood").textContent = "reading ...";
  post("/api/instruction", { text: $("instruction").value });
});
document.querySelectorAll("#commands button").forEach((b) =>
  b.addEventListener("click", () => post("/api/command", { name: b.dataset.cmd })));
$("token").addEventListener("change", () => sessionStorage.setItem("skypilot-token", $("token").value));
function legend(palette) { // the cells' colours as the view sends them, then the lines drawn here
  const cells = Object.entries(palette).map(([n, c]) => [n.replace("_", "-"), c]);
  $("legend").innerHTML = [...cells, ["plan", "#1e78b4"], ["focus sweep", "#cc1ab3"], ["track", "#212121"]]
    .map(([n, c]) => `<span><i style="background:${c}"></i>${n}</span>`).join("");
}
poll();
