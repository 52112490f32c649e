// windpitch console: draws what /events pushes (the console's whole state,
// twenty times a second), and sends acknowledgements and fault orders to
// /api. No library, nothing from the internet.
"use strict";

const DEG = 180 / Math.PI;
const HISTORY = 400;  // points per chart: 20 s at 20 updates a second
const ROTOR_SPEED_LIMIT = 1.736;  // delta_omega_r [rad/s]

const history = new Map();  // turbine id -> {series name -> [values]}
// Updates: pushes that brought a turbine's new sample (the server pushes
// twenty times a second whether or not anything changed).
let lastUpdate = 0, updates = 0, rateWindowStart = performance.now(), lastSampleTimes = "";

function push(turbine, name, value) {
  if (!history.has(turbine)) history.set(turbine, {});
  const h = history.get(turbine);
  (h[name] = h[name] || []).push(value);
  if (h[name].length > HISTORY) h[name].shift();
}

function fmt(x, digits) {
  return (x === undefined || x === null || !isFinite(x)) ? "-" : Number(x).toFixed(digits);
}

// One chart: lines (solid) and limits (dashed), on a common vertical scale.
function draw(canvas, lines, limits) {
  const ctx = canvas.getContext("2d");
  const w = canvas.width = canvas.clientWidth, h = canvas.height = canvas.clientHeight;
  ctx.clearRect(0, 0, w, h);
  const all = [...lines, ...limits].flatMap(s => s.values.filter(isFinite));
  if (all.length === 0) return;
  let lo = Math.min(...all), hi = Math.max(...all);
  if (hi - lo < 1e-9) { lo -= 1; hi += 1; }
  const pad = 0.08 * (hi - lo);
  lo -= pad; hi += pad;
  const y = v => h - (v - lo) / (hi - lo) * h;
  for (const [i, s] of [...lines.map(s => [false, s]), ...limits.map(s => [true, s])].entries()) {
    const [dashed, series] = s;
    ctx.beginPath();
    ctx.setLineDash(dashed ? [5, 4] : []);
    ctx.strokeStyle = series.color;
    ctx.lineWidth = 1.2;
    series.values.forEach((v, k) => {
      const x = k / (HISTORY - 1) * w;
      if (k === 0) ctx.moveTo(x, y(v)); else ctx.lineTo(x, y(v));
    });
    ctx.stroke();
  }
  ctx.setLineDash([]);
  ctx.fillStyle = "#445";
  ctx.font = "10px sans-serif";
  ctx.fillText(hi.toPrecision(4), 2, 10);
  ctx.fillText(lo.toPrecision(4), 2, h - 2);
}

const CHARTS = [
  ["rotor speed [rad/s]: limit, nominal", "rotor"],
  ["generated power [MW]: band", "power"],
  ["pitch [deg]: reference, measured", "pitch"],
  ["e1 [rad/s] in its constraints", "e1"],
  ["e2 [rad/s^2] in its constraints", "e2"],
  ["Nussbaum gain N, adaptive estimate theta_F", "adaptive"],
];

function turbineCard(id) {
  let card = document.getElementById("turbine-" + id);
  if (card) return card;
  document.querySelector("#turbines .empty")?.remove();
  card = document.createElement("div");
  card.className = "turbine";
  card.id = "turbine-" + id;
  card.innerHTML = `<h3>Turbine ${id}</h3><div class="numbers">
      <span>t <b class="sim-time">-</b> s</span>
      <span>mode <b class="mode">-</b></span>
      <span>rotor speed <b class="rotor-speed">-</b> rad/s</span>
      <span>power <b class="power">-</b> MW</span>
      <span>pitch ref <b class="pitch-ref">-</b> deg</span>
      <span>pitch <b class="pitch">-</b> deg</span>
      <span>wind <b class="wind">-</b> m/s</span>
      <span>PM <b class="pm">-</b> % (mean <b class="pm-mean">-</b>, max <b class="pm-max">-</b>)</span>
      <span>law <b class="law">-</b></span>
      <span>loop latency p50 <b class="latency-p50">-</b> ms, p99 <b class="latency-p99">-</b> ms</span>
      <span>faults <b class="faults">-</b></span>
    </div><div class="charts">${CHARTS.map(([title, key]) =>
      `<div class="chart"><div class="title">${title}</div><canvas data-chart="${key}"></canvas></div>`).join("")}</div>`;
  document.getElementById("turbines").appendChild(card);
  return card;
}

const FAULT_NAMES = ["bias", "effectiveness", "dynamics", "aero profile", "efficiency"];

function showTurbine(t) {
  const card = turbineCard(t.turbine_id);
  const set = (cls, text) => { card.querySelector("." + cls).textContent = text; };
  const id = t.turbine_id, truth = t.truth, c = t.controller, r = t.report;
  if (truth) {
    set("sim-time", fmt(truth.sim_time_s, 2));
    set("mode", truth.mode.replace("PLANT_", "").toLowerCase());
    set("rotor-speed", fmt(truth.rotor_speed_rad_s, 4));
    set("power", fmt(truth.electrical_power_w / 1e6, 3));
    set("pitch", fmt(truth.pitch_rad[0] * DEG, 2));
    set("wind", fmt(truth.hub_wind_m_s, 2));
    set("faults", FAULT_NAMES.filter((_, k) => truth.active_faults & (1 << k)).join(", ") || "none");
    push(id, "rotor", truth.rotor_speed_rad_s);
    push(id, "power", truth.electrical_power_w / 1e6);
    push(id, "pitch", truth.pitch_rad[0] * DEG);
  }
  if (c) {
    set("pitch-ref", fmt(c.pitch_reference_rad[0] * DEG, 2));
    set("law", c.law.replace("LAW_", "").toLowerCase() + " (" + c.controller_name + ")");
    push(id, "pitch_ref", c.pitch_reference_rad[0] * DEG);
    push(id, "e1", c.e1_rad_s); push(id, "e1_up", c.e1_upper_rad_s); push(id, "e1_low", c.e1_lower_rad_s);
    push(id, "e2", c.e2_rad_s2); push(id, "e2_up", c.e2_upper_rad_s2); push(id, "e2_low", c.e2_lower_rad_s2);
    push(id, "nussbaum", c.nussbaum_gain); push(id, "theta", c.theta_f_estimate);
  }
  if (r) {
    set("pm", fmt(r.pm_percent, 3)); set("pm-mean", fmt(r.pm_mean_percent, 3)); set("pm-max", fmt(r.pm_max_percent, 3));
    set("latency-p50", fmt(r.loop_latency_p50_s * 1e3, 2)); set("latency-p99", fmt(r.loop_latency_p99_s * 1e3, 2));
  }
  const h = history.get(id) || {};
  const flat = (v, n) => new Array(n).fill(v);
  const n = (h.rotor || []).length;
  const nominal = 162 / 95, band = ROTOR_SPEED_LIMIT / nominal - 1;
  const charts = {
    rotor: [[{values: h.rotor || [], color: "#1565c0"}],
            [{values: flat(ROTOR_SPEED_LIMIT, n), color: "#c62828"}, {values: flat(nominal, n), color: "#2e7d32"}]],
    power: [[{values: h.power || [], color: "#1565c0"}],
            [{values: flat(4.8 * (1 + band), n), color: "#c62828"}, {values: flat(4.8 * (1 - band), n), color: "#c62828"},
             {values: flat(4.8, n), color: "#2e7d32"}]],
    pitch: [[{values: h.pitch_ref || [], color: "#6a1b9a"}, {values: h.pitch || [], color: "#ef6c00"}], []],
    e1: [[{values: h.e1 || [], color: "#1565c0"}],
         [{values: h.e1_up || [], color: "#c62828"}, {values: h.e1_low || [], color: "#c62828"}]],
    e2: [[{values: h.e2 || [], color: "#1565c0"}],
         [{values: h.e2_up || [], color: "#c62828"}, {values: h.e2_low || [], color: "#c62828"}]],
    adaptive: [[{values: h.nussbaum || [], color: "#00838f"}, {values: h.theta || [], color: "#ad1457"}], []],
  };
  card.querySelectorAll("canvas").forEach(cv => { const [l, m] = charts[cv.dataset.chart]; draw(cv, l, m); });
}

async function post(path, body) {
  const res = await fetch(path, {method: "POST", headers: {"Content-Type": "application/json"}, body: JSON.stringify(body)});
  const reply = await res.json().catch(() => ({}));
  if (!res.ok) throw new Error(reply.error || res.statusText);
  return reply;
}

function showAlarms(alarms) {
  const body = document.querySelector("#alarms tbody");
  const rows = alarms.filter(a => a.state !== "ALARM_CLEARED")
                     .sort((a, b) => b.alarm_id - a.alarm_id)
                     .map(a => {
    const unacked = a.state === "ALARM_ACTIVE_UNACKED" || a.state === "ALARM_RETURNED_UNACKED";
    return `<tr class="${a.severity} ${a.state}" data-alarm-id="${a.alarm_id}" data-kind="${a.kind}" data-turbine="${a.turbine_id}">
      <td>${a.turbine_id}</td><td>${a.kind.replace("ALARM_", "").toLowerCase()}</td><td>${a.alarm_id}</td>
      <td class="severity">${a.severity.replace("SEVERITY_", "").toLowerCase()}</td>
      <td class="state">${a.state.replace("ALARM_", "").toLowerCase()}</td>
      <td>${fmt(a.value, 4)}</td><td>${fmt(a.limit, 4)}</td><td>${a.message}</td>
      <td>${unacked ? `<button class="ack" data-turbine="${a.turbine_id}" data-kind="${a.kind}" data-id="${a.alarm_id}">Ack</button>` : ""}</td></tr>`;
  });
  const html = rows.join("") || `<tr><td colspan="9" class="empty">No alarm.</td></tr>`;
  if (body.dataset.html !== html) { body.innerHTML = html; body.dataset.html = html; }
}

function showServices(services) {
  const body = document.querySelector("#services tbody");
  const html = services.map(s => `<tr class="${s.alive ? "" : "gone"}"><td>${s.service_name}</td>
      <td>${s.role.replace("ROLE_", "").toLowerCase()}</td><td>${s.vendor.replace("VENDOR_", "").toLowerCase()}</td>
      <td>${s.law.replace("LAW_", "").toLowerCase()}</td><td>${s.turbine_count}</td><td>${s.process_id}</td>
      <td>${s.host_name}</td><td>${fmt(s.uptime_s, 0)}</td><td>${s.deadline_overruns}</td>
      <td>${s.alive ? "alive" : "gone " + fmt(s.seconds_since_seen, 0) + " s"}</td></tr>`).join("");
  if (body.dataset.html !== html) { body.innerHTML = html; body.dataset.html = html; }
}

document.querySelector("#alarms").addEventListener("click", async ev => {
  const b = ev.target.closest("button.ack");
  if (!b) return;
  b.disabled = true;
  try {
    await post("/api/ack", {turbine_id: Number(b.dataset.turbine), kind: b.dataset.kind, alarm_id: Number(b.dataset.id)});
  } catch (e) { b.disabled = false; alert("acknowledgement failed: " + e.message); }
});

async function sendFault(clear) {
  const kind = document.getElementById("fault-kind");
  const option = kind.selectedOptions[0];
  const value = Number(document.getElementById("fault-value").value);
  const body = {turbine_id: Number(document.getElementById("fault-turbine").value), kind: kind.value, clear,
                duration_s: Number(document.getElementById("fault-duration").value) || 0};
  if (!clear) {
    body[option.dataset.field] = option.dataset.unit === "deg" ? value / DEG : value;
    if (kind.value === "FAULT_PITCH_DYNAMICS") body.alpha_f2 = Number(document.getElementById("fault-value2").value);
  }
  const out = document.getElementById("fault-result");
  try {
    const r = await post("/api/inject", body);
    out.textContent = (clear ? "cleared" : "injected") + " (command " + r.command_id + ")";
  } catch (e) { out.textContent = "refused: " + e.message; }
}
document.getElementById("inject").addEventListener("click", () => sendFault(false));
document.getElementById("clear").addEventListener("click", () => sendFault(true));
document.getElementById("fault-kind").addEventListener("change", ev => {
  document.getElementById("fault-value").value = ev.target.selectedOptions[0].dataset.default;
});

// ?turbine=ID shows one turbine: the server sends only its data and alarms
// (a farm's page need not carry every turbine). The selector reloads the
// page with it, so a view can be bookmarked.
const onlyTurbine = new URLSearchParams(location.search).get("turbine") || "";
const filter = document.getElementById("turbine-filter");
function showKnownTurbines(ids) {
  for (const id of ids) {
    if (filter.querySelector(`option[value="${id}"]`)) continue;
    const option = document.createElement("option");
    option.value = String(id);
    option.textContent = "turbine " + id;
    filter.appendChild(option);
  }
  filter.value = onlyTurbine;
}
filter.addEventListener("change", () => {
  location.search = filter.value ? "?turbine=" + encodeURIComponent(filter.value) : "";
});
if (onlyTurbine) document.getElementById("fault-turbine").value = onlyTurbine;

const events = new EventSource("/events" + (onlyTurbine ? "?turbine=" + encodeURIComponent(onlyTurbine) : ""));
events.onmessage = ev => {
  const state = JSON.parse(ev.data);
  showKnownTurbines(state.known_turbines);
  state.turbines.forEach(showTurbine);
  showAlarms(state.alarms);
  showServices(state.services);
  lastUpdate = performance.now();
  const sampleTimes = state.turbines.map(t => t.truth ? t.truth.sim_time_s : "").join(",");
  if (sampleTimes !== lastSampleTimes) updates++;
  lastSampleTimes = sampleTimes;
};
// A refused view (?turbine=abc) says why instead of retrying for ever.
let viewError = "";
events.onerror = async () => {
  if (!onlyTurbine) return;
  const res = await fetch("/api/state?turbine=" + encodeURIComponent(onlyTurbine)).catch(() => null);
  if (res && res.status === 400) {
    events.close();
    viewError = (await res.json()).error;
  }
};
setInterval(() => {
  const link = document.getElementById("link");
  const up = performance.now() - lastUpdate < 1000;
  link.textContent = viewError || (up ? "live" : "disconnected");
  link.className = "link " + (up ? "up" : "down");
  const now = performance.now();
  document.getElementById("rate").textContent = fmt(updates / ((now - rateWindowStart) / 1000), 1) + " updates/s";
  updates = 0; rateWindowStart = now;
}, 1000);
