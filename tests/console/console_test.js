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
// - a screenshot is kept: WORK_DIR/console.png.
//
// usage: node console_test.js WINDPITCH WORK_DIR DOMAIN PORT

"use strict";
const path = require("path");
const fs = require("fs");
const {harness} = require("./harness");

const [windpitch, work, domain, port] = process.argv.slice(2);
const {start, check, failures, sleep, step, until, inPage, logOf, launch, run} = harness(windpitch, work, domain);
const journal = () => fs.readFileSync(path.join(work, "alarms.jsonl"), "utf8").trim().split("\n")
                        .filter(l => l).map(l => JSON.parse(l));

async function main() {
  start("monitor", ["monitor", "--dds", "cyclonedds", "--journal", path.join(work, "alarms.jsonl"),
                    "--report", path.join(work, "report.json")]);
  await until("the monitor's first line", () => /windpitch monitor: .*journal/.test(logOf("monitor")), 15000);
  const controller = start("controller", ["controller", "--law", "mnacc", "--dds", "fastdds"]);
  await until("the controller's first line", () => /windpitch controller: law/.test(logOf("controller")), 15000);
  start("plant", ["plant", "--turbines", "2", "--dds", "cyclonedds"]);
  // The rotor passes its speed limit at the start: an alarm before the console exists.
  await until("the start's rotor-speed alarm in the journal", () => journal().some(
      a => a.kind === "ALARM_ROTOR_SPEED_LIMIT" && a.turbine_id === 1 && a.state === "ALARM_ACTIVE_UNACKED"), 15000);
  const early = journal().find(a => a.kind === "ALARM_ROTOR_SPEED_LIMIT" && a.turbine_id === 1);
  const consoleStartedNs = BigInt(Date.now()) * 1000000n;
  start("console", ["console", "--port", port, "--dds", "fastdds"]);
  const api = async p => (await fetch(`http://127.0.0.1:${port}${p}`)).json();
  await until("the console's API", async () => (await api("/api/state")).turbines.length === 2, 15000);

  const browser = await launch();
  const page = await browser.newPage({viewport: {width: 1400, height: 1800}});
  page.on("pageerror", e => failures.push("page error: " + e.message));
  await page.goto(`http://127.0.0.1:${port}/`);

  // Live, changing values: new samples, counted on the page itself over 2 s.
  const speed = page.locator("#turbine-1 .rotor-speed");
  await inPage(page, "waiting for the turbine's values",
               () => /\d/.test(document.querySelector("#turbine-1 .sim-time")?.textContent || ""), 10000);
  const seen = new Set([await speed.textContent()]);
  for (let i = 0; i < 10; i++) { await sleep(200); seen.add(await speed.textContent()); }
  check(seen.size >= 5, `rotor speed changes on the page (${[...seen].join(", ")})`);
  const samplesPerSecond = await page.evaluate(() => new Promise(done => {
    const shown = new Set();
    const cell = document.querySelector("#turbine-1 .sim-time");
    const observer = new MutationObserver(() => shown.add(cell.textContent));
    observer.observe(cell, {childList: true, characterData: true, subtree: true});
    setTimeout(() => { observer.disconnect(); done(shown.size / 2); }, 2000);
  }));
  check(samplesPerSecond >= 10, `at least 10 new samples a second on the page (${samplesPerSecond})`);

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
  await page.fill("#fault-value", "0.05");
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
  await page.screenshot({path: path.join(work, "console.png"), fullPage: true});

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
  await sleep(500);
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
  await sleep(1000);
  check((await page.locator("#link").textContent()) === "live", "the page stays live without a controller");
  check((await speed.textContent()) !== speedBefore, "values still change without a controller");
  await page.screenshot({path: path.join(work, "console-controller-gone.png"), fullPage: true});
  await browser.close();
}

run(main);
