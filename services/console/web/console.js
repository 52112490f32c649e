// windpitch console: draws what /events pushes (the console's whole state,
// twenty times a second), and sends acknowledgements and fault orders to
// /api. No library, nothing from the internet. Everything that came from the
// bus is put into the page as text (el() below), never parsed as markup: a
// participant may name itself "<img onerror=...>".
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

// An element whose children are elements or text (strings become text nodes).
function el(tag, props = {}, ...children) {
  const e = document.createElement(tag);
  for (const [k, v] of Object.entries(props)) {
    if (k === "class") e.className = v;
    else if (k === "data") Object.assign(e.dataset, v);
    else e.setAttribute(k, v);
  }
  e.append(...children.map(c => (c instanceof Node ? c : String(c))));
  return e;
}

// Replaces a table body's rows only when what they show changed (`key`).
const shownKeys = new WeakMap();  // table body -> the key of its rows
function replaceRows(body, key, makeRows) {
  if (shownKeys.get(body) === key) return;
  body.replaceChildren(...makeRows());
  shownKeys.set(body, key);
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
  const value = cls => el("b", {class: cls}, "-");
  const numbers = el("div", {class: "numbers"},
    el("span", {}, "t ", value("sim-time"), " s"),
    el("span", {}, "mode ", value("mode")),
    el("span", {}, "rotor speed ", value("rotor-speed"), " rad/s"),
    el("span", {}, "power ", value("power"), " MW"),
    el("span", {}, "pitch ref ", value("pitch-ref"), " deg"),
    el("span", {}, "pitch ", value("pitch"), " deg"),
    el("span", {}, "wind ", value("wind"), " m/s"),
    el("span", {}, "PM ", value("pm"), " % (mean ", value("pm-mean"), ", max ", value("pm-max"), ")"),
    el("span", {}, "law ", value("law")),
    el("span", {}, "round trip p50 ", value("rtt-p50"), " ms, p99 ", value("rtt-p99"), " ms, p99.9 ", value("rtt-p999"),
       " ms, max ", value("rtt-max"), " ms"),
    el("span", {}, "late ", value("late"), ", unanswered ", value("unanswered")),
    el("span", {}, "faults ", value("faults")));
  const charts = el("div", {class: "charts"}, ...CHARTS.map(([title, key]) =>
    el("div", {class: "chart"}, el("div", {class: "title"}, title), el("canvas", {data: {chart: key}}))));
  card = el("div", {class: "turbine", id: "turbine-" + id}, el("h3", {}, "Turbine " + id), numbers, charts);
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
    set("rtt-p50", fmt(r.round_trip_p50_s * 1e3, 3)); set("rtt-p99", fmt(r.round_trip_p99_s * 1e3, 3));
    set("rtt-p999", fmt(r.round_trip_p999_s * 1e3, 3)); set("rtt-max", fmt(r.round_trip_max_s * 1e3, 3));
    set("late", String(r.late_commands)); set("unanswered", String(r.samples_unanswered));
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

// The per-run token state-changing requests must carry (the console refuses
// them without it: a page on another site cannot read it).
const session = fetch("/api/session").then(r => r.json()).then(j => j.token);

async function post(path, body) {
  const res = await fetch(path, {method: "POST", body: JSON.stringify(body),
                                 headers: {"Content-Type": "application/json", "X-Windpitch-Token": await session}});
  const reply = await res.json().catch(() => ({}));
  if (!res.ok) throw new Error(reply.error || res.statusText);
  return reply;
}

const lowerName = (text, prefix) => String(text).replace(prefix, "").toLowerCase();

function showAlarms(alarms) {
  const shown = alarms.filter(a => a.state !== "ALARM_CLEARED").sort((a, b) => b.alarm_id - a.alarm_id);
  replaceRows(document.querySelector("#alarms tbody"), JSON.stringify(shown), () => {
    if (shown.length === 0) return [el("tr", {}, el("td", {colspan: "9", class: "empty"}, "No alarm."))];
    return shown.map(a => {
      const unacked = a.state === "ALARM_ACTIVE_UNACKED" || a.state === "ALARM_RETURNED_UNACKED";
      const ids = {turbine: a.turbine_id, kind: a.kind};
      const ack = unacked ? el("button", {class: "ack", data: {...ids, id: a.alarm_id}}, "Ack") : "";
      return el("tr", {class: `${a.severity} ${a.state}`, data: {alarmId: a.alarm_id, ...ids}},
        el("td", {}, a.turbine_id), el("td", {}, lowerName(a.kind, "ALARM_")), el("td", {}, a.alarm_id),
        el("td", {class: "severity"}, lowerName(a.severity, "SEVERITY_")),
        el("td", {class: "state"}, lowerName(a.state, "ALARM_")),
        el("td", {}, fmt(a.value, 4)), el("td", {}, fmt(a.limit, 4)), el("td", {class: "message"}, a.message),
        el("td", {}, ack));
    });
  });
}

function showServices(services) {
  replaceRows(document.querySelector("#services tbody"), JSON.stringify(services), () => services.map(s =>
    el("tr", {class: s.alive ? "" : "gone"},
      el("td", {}, s.service_name), el("td", {}, lowerName(s.role, "ROLE_")),
      el("td", {}, lowerName(s.vendor, "VENDOR_")), el("td", {}, lowerName(s.law, "LAW_")),
      el("td", {}, s.turbine_count), el("td", {}, s.process_id), el("td", {}, s.host_name),
      el("td", {}, fmt(s.uptime_s, 0)), el("td", {}, s.deadline_overruns),
      el("td", {}, s.alive ? "alive" : "gone " + fmt(s.seconds_since_seen, 0) + " s"))));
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
