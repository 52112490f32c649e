// The console in a real headless Chromium (Debian's, driven by playwright-core)
// against a running plant, controller and monitor, each started once the one
// before it is up (its first line, the monitor's journal), not after a sleep:
// - the console joins late and still lists the alarm raised before it came
//   (the journal dates it before the console's start);
// - the page shows live values that change, at least 10 new samples a second
//   (the simulation time shown changes; the server pushes whether or not);
// - a fault injected from the page (5 % actuator effectiveness, for good)
//   overspeeds the rotor: the rotor-speed alarm of that turbine is raised after
//   the injection and shows on the page; acknowledged from the page it is
//   active and acknowledged, on the page and in the monitor's journal;
// - every participant is listed with its role, DDS vendor and turbines, and when the
//   controller goes the page goes on and shows it gone;
// - ?turbine=2 (and the page's selector) shows one turbine of the two, its
//   alarms only; a bad id is refused with its reason, on the page too;
// - the charts (Chart.js, served by the console: no request leaves it) have
//   a time axis, axis titles, legends, values on hover, a window from 20 s
//   to 10 min, power in MW, and draw the limits of the monitor's
//   configuration: the test gives the monitor and the console one of its own
//   (rotor speed limit 1.735 rad/s, not the shipped 1.736);
// - the fault form shows only the chosen fault's fields;
// - screenshots are kept: WORK_DIR/console*.png (and, with
//   WINDPITCH_SCREENSHOT_DIR set, there too: docs/ takes them from here).
//
// usage: node console_test.js WINDPITCH WORK_DIR DOMAIN PORT CONFIG_DIR

"use strict";
const path = require("path");
const fs = require("fs");
const {harness} = require("./harness");

const [windpitch, work, domain, port, configDir] = process.argv.slice(2);
const {start, check, failures, sleep, step, until, inPage, logOf, launch, run} = harness(windpitch, work, domain);
const journal = () => fs.readFileSync(path.join(work, "alarms.jsonl"), "utf8").trim().split("\n")
                        .filter(l => l).map(l => JSON.parse(l));

// The shipped monitor configuration with another rotor speed limit.
const SPEED_LIMIT = 1.735;  // rad/s; the shipped file's is 1.736
function monitorConfig() {
  const shipped = fs.readFileSync(path.join(configDir, "monitor", "monitor.yaml"), "utf8");
  const ours = shipped.replace(/^rotor_speed_limit_rad_s: 1\.736 /m, `rotor_speed_limit_rad_s: ${SPEED_LIMIT} `)
                      .replace(/^turbine: \.\.\//m, `turbine: ${configDir}/`);
  if (!ours.includes(`rotor_speed_limit_rad_s: ${SPEED_LIMIT}`) || !ours.includes(`turbine: ${configDir}/`)) {
    throw new Error("the shipped monitor.yaml changed: the test cannot make its own from it");
  }
  const file = path.join(work, "monitor.yaml");
  fs.writeFileSync(file, ours);
  return file;
}

// Screenshots in WORK_DIR, and in WINDPITCH_SCREENSHOT_DIR when it is set.
async function screenshot(page, name, options = {}) {
  await page.screenshot({path: path.join(work, name), ...options});
  const docs = process.env.WINDPITCH_SCREENSHOT_DIR;
  if (docs) fs.copyFileSync(path.join(work, name), path.join(docs, name));
}

// What each chart is: its axes, legend, lines and their values, from the
// Chart.js object the page made of it.
const chartsOf = (page, turbine) => page.evaluate(id => [...document.querySelectorAll(`#turbine-${id} canvas`)]
  .map(canvas => {
    const chart = Chart.getChart(canvas);
    if (!chart) return {key: canvas.dataset.chart};
    const x = chart.scales.x;
    return {
      key: canvas.dataset.chart,
      xType: chart.options.scales.x.type, xTitle: chart.options.scales.x.title.text, xMin: x.min, xMax: x.max,
      yTitle: chart.options.scales.y.title.display && chart.options.scales.y.title.text,
      legend: chart.options.plugins.legend.display !== false ? chart.legend.legendItems.map(i => i.text) : [],
      lines: Object.fromEntries(chart.data.datasets.map(d => [d.label, d.data.map(p => p.y)])),
    };
  }), turbine);

async function checkCharts(page, limits, opened, firstShown) {
  await inPage(page, "waiting for the charts to draw", () => {
    const chart = Chart.getChart(document.querySelector("#turbine-1 canvas[data-chart=rotor]"));
    return chart && chart.data.datasets[0].data.length > 20 && chart.data.datasets[1].data.length > 0;
  }, 10000);
  const charts = await chartsOf(page, 1);
  check(charts.length === 6 && charts.every(c => c.xType === "linear" && c.xTitle === "simulation time [s]" && c.yTitle),
        `six charts, each with a time axis and a titled value axis (${charts.map(c => c.key)})`);
  check(charts.every(c => c.legend.length >= 2), "every chart has a legend");
  const byKey = Object.fromEntries(charts.map(c => [c.key, c]));
  const pitch = byKey.pitch.legend;
  check(pitch.includes("reference β_r") && pitch.includes("measured β_1"),
        `the pitch chart's legend tells the reference from the measured (${pitch})`);

  // The limits drawn are the configuration's: the test's own arithmetic of
  // the file it wrote, the reference from the turbine's gearbox (162/95).
  const reference = 162 / 95, band = SPEED_LIMIT / reference - 1;
  const all = (ys, v) => ys.length > 0 && ys.every(y => Math.abs(y - v) < 1e-9);
  const rotor = byKey.rotor.lines;
  check(all(rotor["limit δω_r"], SPEED_LIMIT) && all(rotor["reference ω_r,d"], reference),
        `the rotor chart draws the configured limit ${SPEED_LIMIT} rad/s and reference ${reference.toFixed(4)} rad/s`);
  check(limits.rotor_speed_limit_rad_s === SPEED_LIMIT && limits.source === path.join(work, "monitor.yaml"),
        `/api/limits gives the console's --monitor-config (${limits.source}: ${limits.rotor_speed_limit_rad_s} rad/s)`);
  const power = byKey.power.lines;
  check(all(power["band upper"], 4.8 * (1 + band)) && all(power["band lower"], 4.8 * (1 - band)) &&
        all(power["rated P_g,N"], 4.8), `the power band drawn is the configured limit's: 4.8 MW ± ${(100 * band).toFixed(3)} %`);
  const measured = power["measured P_g"].filter(y => y !== null);
  check(measured.length > 0 && measured.every(y => y > 3 && y < 6), `power is drawn in MW (${measured.slice(-1)})`);
  const limitsText = await page.locator("#limits").textContent();
  check(limitsText.includes(`at most ${SPEED_LIMIT.toFixed(4)} rad/s`) && limitsText.includes("monitor.yaml"),
        `the page states the configured limits and their file: "${limitsText.slice(0, 80)}..."`);

  // Hover: the values under the pointer, each line named.
  const box = await page.locator("#turbine-1 canvas[data-chart=rotor]").boundingBox();
  await page.mouse.move(box.x + box.width * 0.6, box.y + box.height * 0.4);
  await inPage(page, "waiting for the hover values", () =>
    Chart.getChart(document.querySelector("#turbine-1 canvas[data-chart=rotor]")).tooltip.getActiveElements().length > 0,
  5000);
  const tip = await page.evaluate(() => {
    const t = Chart.getChart(document.querySelector("#turbine-1 canvas[data-chart=rotor]")).tooltip;
    return {title: t.title, body: t.body.flatMap(b => b.lines)};
  });
  check(/^t = \d+\.\d\d s$/.test(tip.title[0]) && tip.body.some(l => /^measured ω_r: \d\.\d{4}$/.test(l)) &&
        tip.body.some(l => l === `limit δω_r: ${SPEED_LIMIT.toFixed(4)}`), `hover shows the values (${tip.title}; ${tip.body})`);
  await page.mouse.move(0, 0);

  // The window: 20 s shows 20 s; 10 min shows every sample the page has had,
  // from its first (no older than the page, no newer than the first the test
  // read from it: the test reads later than the page draws, by seconds under load).
  const span = async () => { const c = (await chartsOf(page, 1))[0]; return c.xMax - c.xMin; };
  await page.selectOption("#window", "20");
  await inPage(page, "waiting for 20 s of samples", from =>
    Number(document.querySelector("#turbine-1 .sim-time").textContent) > from + 22, 30000, firstShown);
  await sleep(500);  // timed: the charts' next redraws
  const twenty = await span();
  check(Math.abs(twenty - 20) < 0.2, `the 20 s window shows 20 s (${twenty.toFixed(2)} s)`);
  await page.selectOption("#window", "600");
  await sleep(500);  // timed: the charts' next redraws
  const tenMinutes = await span(), from = (await chartsOf(page, 1))[0].xMin;
  check(tenMinutes > twenty + 1 && from >= opened - 0.01 && from <= firstShown,
        `the 10 min window shows every sample since the page opened (${tenMinutes.toFixed(1)} s from ` +
        `${from.toFixed(2)} s; opened at ${opened.toFixed(2)} s, first read ${firstShown} s)`);
  await page.selectOption("#window", "60");
}

// The fault form: the chosen fault's fields only.
async function checkFaultForm(page) {
  const fields = {
    FAULT_PITCH_BIAS: ["pitch_bias_rad"], FAULT_PITCH_EFFECTIVENESS: ["pitch_effectiveness"],
    FAULT_PITCH_DYNAMICS: ["alpha_f1", "alpha_f2"], FAULT_BLADE_AERO_PROFILE: ["aero_torque_scale"],
    FAULT_DRIVETRAIN_EFFICIENCY: ["drivetrain_efficiency"],
  };
  for (const [kind, names] of Object.entries(fields)) {
    await page.selectOption("#fault-kind", kind);
    const visible = await page.evaluate(() => [...document.querySelectorAll("#fault-form fieldset input")]
      .filter(i => i.offsetParent !== null).map(i => i.name));
    check(JSON.stringify(visible) === JSON.stringify(names), `the fault form for ${kind} shows ${visible}`);
  }
}

async function main() {
  const config = monitorConfig();
  start("monitor", ["monitor", "--dds", "cyclonedds", "--journal", path.join(work, "alarms.jsonl"),
                    "--report", path.join(work, "report.json"), "--config", config]);
  await until("the monitor's first line", () => /windpitch monitor: .*journal/.test(logOf("monitor")), 15000);
  const controller = start("controller", ["controller", "--law", "mnacc", "--dds", "fastdds"]);
  await until("the controller's first line", () => /windpitch controller: law/.test(logOf("controller")), 15000);
  start("plant", ["plant", "--turbines", "2", "--dds", "cyclonedds"]);
  // The rotor passes its speed limit at the start: an alarm before the console exists.
  await until("the start's rotor-speed alarm in the journal", () => journal().some(
      a => a.kind === "ALARM_ROTOR_SPEED_LIMIT" && a.turbine_id === 1 && a.state === "ALARM_ACTIVE_UNACKED"), 15000);
  const early = journal().find(a => a.kind === "ALARM_ROTOR_SPEED_LIMIT" && a.turbine_id === 1);
  const consoleStartedNs = BigInt(Date.now()) * 1000000n;
  start("console", ["console", "--port", port, "--dds", "fastdds", "--monitor-config", config]);
  const api = async p => (await fetch(`http://127.0.0.1:${port}${p}`)).json();
  await until("the console's API", async () => (await api("/api/state")).turbines.length === 2, 15000);

  const browser = await launch();
  const page = await browser.newPage({viewport: {width: 1400, height: 1800}});
  page.on("pageerror", e => failures.push("page error: " + e.message));
  page.on("console", m => { if (m.type() === "error") failures.push("page console: " + m.text()); });
  page.on("response", r => { if (r.status() >= 400) failures.push(`the page asked for ${r.url()}: ${r.status()}`); });
  const elsewhere = [];
  page.on("request", r => { if (!r.url().startsWith(`http://127.0.0.1:${port}/`)) elsewhere.push(r.url()); });
  // The turbine's time as the page opens [s]: the page's first sample is no older.
  const opened = (await api("/api/state")).turbines.find(t => t.turbine_id === 1)?.truth?.sim_time_s ?? 0;
  await page.goto(`http://127.0.0.1:${port}/`);
  check(await page.evaluate(() => typeof Chart === "function" && Chart.version.startsWith("3.")),
        "the page has Chart.js 3, from the console");

  // Live, changing values: new samples, counted on the page itself over 2 s.
  const speed = page.locator("#turbine-1 .rotor-speed");
  await inPage(page, "waiting for the turbine's values",
               () => /\d/.test(document.querySelector("#turbine-1 .sim-time")?.textContent || ""), 10000);
  const firstShown = Number(await page.locator("#turbine-1 .sim-time").textContent());
  const seen = new Set([await speed.textContent()]);
  for (let i = 0; i < 10; i++) { await sleep(200); seen.add(await speed.textContent()); }  // timed: the values over two seconds
  check(seen.size >= 5, `rotor speed changes on the page (${[...seen].join(", ")})`);
  const samplesPerSecond = await page.evaluate(() => new Promise(done => {
    const shown = new Set();
    const cell = document.querySelector("#turbine-1 .sim-time");
    const observer = new MutationObserver(() => shown.add(cell.textContent));
    observer.observe(cell, {childList: true, characterData: true, subtree: true});
    setTimeout(() => { observer.disconnect(); done(shown.size / 2); }, 2000);
  }));
  check(samplesPerSecond >= 10, `at least 10 new samples a second on the page (${samplesPerSecond})`);

  await checkCharts(page, await api("/api/limits"), opened, firstShown);
  await checkFaultForm(page);

  // The late-joining console lists the alarm raised before it started.
  check(BigInt(early.raised_wall_time_ns) < consoleStartedNs, "the early alarm was raised before the console started");
  const earlyRow = page.locator(`#alarms tr[data-alarm-id="${early.alarm_id}"]`);
  check(await earlyRow.count() === 1 && await earlyRow.getAttribute("data-kind") === "ALARM_ROTOR_SPEED_LIMIT",
        `the alarm raised before the console started is listed (id ${early.alarm_id})`);

  // Inject a fault from the page: an actuator at 5 % effectiveness, for good,
  // cannot pitch the blades far enough, and the rotor overspeeds.
  const injectedAt = (await api("/api/state?turbine=1")).turbines[0].truth.sim_time_s;
  await page.fill("#fault-turbine", "1");
  await page.selectOption("#fault-kind", "FAULT_PITCH_EFFECTIVENESS");
  await page.fill("#fault-form [name=pitch_effectiveness]", "0.05");
  await page.fill("#fault-duration", "0");
  await page.click("#inject");
  await inPage(page, "waiting for the order to be sent",
               () => /injected/.test(document.querySelector("#fault-result").textContent), 5000);
  const overspeed = async () => (await api("/api/alarms")).find(
      a => a.kind === "ALARM_ROTOR_SPEED_LIMIT" && a.turbine_id === 1 && a.state === "ALARM_ACTIVE_UNACKED" &&
           a.changed_sim_time_s > injectedAt);
  await until("the fault's rotor-speed alarm", overspeed, 20000);
  const raised = await overspeed();
  check(raised.value > raised.limit, `the injected fault overspeeds the rotor: ${raised.value} > ${raised.limit} rad/s`);
  const row = page.locator(`#alarms tr[data-alarm-id="${raised.alarm_id}"][data-kind="ALARM_ROTOR_SPEED_LIMIT"]`);
  await step("waiting for the fault's alarm on the page", row.locator(".state").filter({hasText: "active_unacked"})
      .waitFor({timeout: 5000}));
  check(true, `the injected fault's alarm is on the page (id ${raised.alarm_id}, at ${raised.changed_sim_time_s} s)`);
  const value = await row.locator(".value").textContent(), limit = await row.locator(".limit").textContent();
  check(/^\d\.\d{4} rad\/s$/.test(value) && limit === `${SPEED_LIMIT.toFixed(4)} rad/s`,
        `the alarm's value and limit carry their unit (${value}, ${limit})`);
  await sleep(2 * 200);  // timed: the charts' next redraw shows the overspeed
  await screenshot(page, "console.png", {fullPage: true});
  const card = await page.locator("#turbine-1").boundingBox();
  await screenshot(page, "console-turbine.png", {clip: {x: 0, y: 0, width: 1400, height: card.y + card.height + 8}});

  // Acknowledge it from the page: the fault stays, so the alarm stays active.
  await row.locator("button.ack").click();
  await step("waiting for the acknowledgement on the page", row.locator(".state").filter({hasText: /^active_acked$/})
      .waitFor({timeout: 10000}));
  await until("the acknowledgement in the journal", () => journal().some(
      a => a.alarm_id === raised.alarm_id && a.state === "ALARM_ACTIVE_ACKED"), 5000);
  check(true, "acknowledged from the page: active_acked on the page and in the journal");

  // Every participant, its role and vendor.
  const rows = await page.locator("#services tbody tr").evaluateAll(
      trs => trs.map(tr => [...tr.querySelectorAll("td")].map(td => td.textContent)));
  for (const [name, role, vendor] of [["plant", "plant", "cyclonedds"], ["controller", "controller", "fastdds"],
                                      ["monitor", "monitor", "cyclonedds"], ["console", "console", "fastdds"]]) {
    const row = rows.find(r => r[0] === name);
    check(row && row[1] === role && row[2] === vendor, `participant ${name}: role ${role}, vendor ${vendor}`);
    if (name !== "console") check(row && row[4] === "2", `participant ${name} serves or watches 2 turbines (${row && row[4]})`);
  }

  // One turbine of the farm: ?turbine=2 carries only turbine 2 and its alarms.
  const farm = await browser.newPage({viewport: {width: 1400, height: 1000}});
  farm.on("pageerror", e => failures.push("page error: " + e.message));
  await farm.goto(`http://127.0.0.1:${port}/?turbine=2`);
  await inPage(farm, "waiting for turbine 2 alone",
               () => /\d/.test(document.querySelector("#turbine-2 .rotor-speed")?.textContent || ""), 10000);
  await sleep(500);  // timed: the page's next redraws
  check(await farm.locator("#turbine-1").count() === 0, "?turbine=2 shows no other turbine");
  const alarmTurbines = await farm.locator("#alarms tbody tr[data-turbine]").evaluateAll(
      trs => [...new Set(trs.map(tr => tr.dataset.turbine))]);
  check(alarmTurbines.length > 0 && alarmTurbines.every(t => t === "2"),
        `?turbine=2 lists turbine 2's alarms only (${alarmTurbines})`);
  const options = await farm.locator("#turbine-filter option").evaluateAll(os => os.map(o => o.value));
  check(options.includes("1") && options.includes("2") && await farm.inputValue("#turbine-filter") === "2",
        `the selector knows both turbines and shows 2 (${options})`);
  check(await farm.inputValue("#fault-turbine") === "2", "the fault panel aims at the turbine shown");
  await farm.selectOption("#turbine-filter", "");
  await inPage(farm, "waiting for every turbine again",
               () => document.querySelector("#turbine-1") && document.querySelector("#turbine-2"), 10000);
  check(!farm.url().includes("turbine="), "choosing every turbine leaves the filter");
  const refused = await farm.request.get(`http://127.0.0.1:${port}/api/state?turbine=abc`);
  check(refused.status() === 400 && /turbine must be/.test((await refused.json()).error),
        `a bad turbine id is refused with its reason (${refused.status()})`);
  await farm.goto(`http://127.0.0.1:${port}/?turbine=abc`);
  await inPage(farm, "waiting for the page to say why",
               () => /turbine must be/.test(document.querySelector("#link").textContent), 10000);
  check(true, "the page says why a bad turbine id shows nothing");
  await farm.close();

  // The controller goes: the page goes on, and shows it gone.
  controller.kill("SIGTERM");
  await inPage(page, "waiting for the controller to show gone",
               () => /gone/.test(document.querySelector("#services tbody").textContent), 10000);
  const speedBefore = await speed.textContent();
  await sleep(1000);  // timed: a second on, the values have moved
  check((await page.locator("#link").textContent()) === "live", "the page stays live without a controller");
  check((await speed.textContent()) !== speedBefore, "values still change without a controller");
  await page.screenshot({path: path.join(work, "console-controller-gone.png"), fullPage: true});
  check(elsewhere.length === 0, `every request the page made went to the console (${elsewhere.slice(0, 3)})`);
  await browser.close();
}

run(main);
