// windpitch console: draws what /events pushes (the console's whole state,
// twenty times a second), and sends acknowledgements and fault orders to
// /api; the charts are charts.js's. Nothing from the internet. Everything
// that came from the bus is put into the page as text (el() below), never
// parsed as markup: a participant may name itself "<img onerror=...>".
"use strict";

const {DEG, REDRAW_MS, TurbineHistory, TurbineCharts} = window.windpitchCharts;

const histories = new Map();  // turbine id -> TurbineHistory
const chartsOf = new Map();   // turbine id -> TurbineCharts
let limits = null;            // GET /api/limits: the monitor's configuration
// Updates: pushes that brought a turbine's new sample (the server pushes
// twenty times a second whether or not anything changed).
let lastUpdate = 0, updates = 0, rateWindowStart = performance.now(), lastSampleTimes = "";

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

// The window the charts show [s], kept across reloads.
const windowSelect = document.getElementById("window");
windowSelect.value = localStorage.getItem("windpitch.window_s") || "60";
if (!windowSelect.value) windowSelect.value = "60";
windowSelect.addEventListener("change", () => localStorage.setItem("windpitch.window_s", windowSelect.value));

fetch("/api/limits").then(r => (r.ok ? r.json() : Promise.reject(new Error(r.statusText)))).then(l => {
  limits = l;
  const band = 100 * l.power_band_fraction;
  document.getElementById("limits").textContent =
    `Limits (the monitor's ${l.source}): rotor speed at most ${fmt(l.rotor_speed_limit_rad_s, 4)} rad/s ` +
    `(reference ${fmt(l.rotor_speed_reference_rad_s, 4)} rad/s), rotor acceleration at most ` +
    `${fmt(l.rotor_acceleration_limit_rad_s2, 4)} rad/s², power ${fmt(l.rated_power_w / 1e6, 3)} MW ± ` +
    `${fmt(band, 2)} % (${fmt(l.power_band_lower_w / 1e6, 3)} to ${fmt(l.power_band_upper_w / 1e6, 3)} MW), ` +
    `pitch ${fmt(l.min_pitch_rad * DEG, 1)} to ${fmt(l.max_pitch_rad * DEG, 1)} deg.`;
}).catch(e => { document.getElementById("limits").textContent = "Limits unavailable: " + e.message; });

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
  const charts = el("div", {class: "charts"});
  card = el("div", {class: "turbine", id: "turbine-" + id}, el("h3", {}, "Turbine " + id), numbers, charts);
  document.getElementById("turbines").appendChild(card);
  chartsOf.set(id, new TurbineCharts(charts));
  histories.set(id, new TurbineHistory());
  return card;
}

const FAULT_NAMES = ["bias", "effectiveness", "dynamics", "aero profile", "efficiency"];

function showTurbine(t) {
  const card = turbineCard(t.turbine_id);
  const set = (cls, text) => { card.querySelector("." + cls).textContent = text; };
  const truth = t.truth, c = t.controller, r = t.report;
  if (truth) {
    set("sim-time", fmt(truth.sim_time_s, 2));
    set("mode", truth.mode.replace("PLANT_", "").toLowerCase());
    set("rotor-speed", fmt(truth.rotor_speed_rad_s, 4));
    set("power", fmt(truth.electrical_power_w / 1e6, 3));
    set("pitch", fmt(truth.pitch_rad[0] * DEG, 2));
    set("wind", fmt(truth.hub_wind_m_s, 2));
    set("faults", FAULT_NAMES.filter((_, k) => truth.active_faults & (1 << k)).join(", ") || "none");
  }
  if (c) {
    set("pitch-ref", fmt(c.pitch_reference_rad[0] * DEG, 2));
    set("law", c.law.replace("LAW_", "").toLowerCase() + " (" + c.controller_name + ")");
  }
  if (r) {
    set("pm", fmt(r.pm_percent, 3)); set("pm-mean", fmt(r.pm_mean_percent, 3)); set("pm-max", fmt(r.pm_max_percent, 3));
    set("rtt-p50", fmt(r.round_trip_p50_s * 1e3, 3)); set("rtt-p99", fmt(r.round_trip_p99_s * 1e3, 3));
    set("rtt-p999", fmt(r.round_trip_p999_s * 1e3, 3)); set("rtt-max", fmt(r.round_trip_max_s * 1e3, 3));
    set("late", String(r.late_commands)); set("unanswered", String(r.samples_unanswered));
  }
  histories.get(t.turbine_id).add(t);
}

setInterval(() => {
  if (document.hidden) return;
  for (const [id, charts] of chartsOf) charts.draw(histories.get(id), Number(windowSelect.value), limits);
}, REDRAW_MS);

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

// An alarm's value and limit in the unit of its check (power in MW); the
// other kinds (stale, lost, ...) carry no quantity.
const ALARM_UNITS = {
  ALARM_E1_CONSTRAINT: ["rad/s", 1, 4], ALARM_E2_CONSTRAINT: ["rad/s²", 1, 4],
  ALARM_ROTOR_SPEED_LIMIT: ["rad/s", 1, 4], ALARM_ROTOR_ACCELERATION_LIMIT: ["rad/s²", 1, 4],
  ALARM_POWER_BAND: ["MW", 1e-6, 4],
};
function quantity(kind, x) {
  const unit = ALARM_UNITS[kind];
  return unit ? `${fmt(x * unit[1], unit[2])} ${unit[0]}` : "-";
}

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
        el("td", {class: "value"}, quantity(a.kind, a.value)), el("td", {class: "limit"}, quantity(a.kind, a.limit)),
        el("td", {class: "message"}, a.message),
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

// The fault form shows the fields of the chosen fault only; those are sent,
// each under its JSON name (data-unit="deg": converted to rad).
const faultKind = document.getElementById("fault-kind");
const faultFields = () => document.querySelector(`#fault-form fieldset[data-kind="${faultKind.value}"]`);
function showFaultFields() {
  for (const f of document.querySelectorAll("#fault-form fieldset[data-kind]")) f.hidden = f !== faultFields();
}
faultKind.addEventListener("change", showFaultFields);
showFaultFields();

async function sendFault(clear) {
  const body = {turbine_id: Number(document.getElementById("fault-turbine").value), kind: faultKind.value, clear,
                duration_s: Number(document.getElementById("fault-duration").value) || 0};
  if (!clear) {
    for (const input of faultFields().querySelectorAll("input")) {
      const value = Number(input.value);
      body[input.name] = input.dataset.unit === "deg" ? value / DEG : value;
    }
  }
  const out = document.getElementById("fault-result");
  try {
    const r = await post("/api/inject", body);
    out.textContent = (clear ? "cleared" : "injected") + " (command " + r.command_id + ")";
  } catch (e) { out.textContent = "refused: " + e.message; }
}
document.getElementById("inject").addEventListener("click", () => sendFault(false));
document.getElementById("clear").addEventListener("click", () => sendFault(true));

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
