// The console in a real headless Chromium (Debian's, driven by playwright-core)
// against a running plant, controller and monitor:
// - the console joins late and still lists the alarm raised before it came;
// - the page shows live values that change, at least 10 updates a second;
// - a fault injected from the page raises an alarm that appears on the page,
//   and acknowledging it from the page changes its state;
// - every participant is listed with its role, DDS vendor and turbines, and when the
//   controller goes the page goes on and shows it gone;
// - ?turbine=2 (and the page's selector) shows one turbine of the two, its
//   alarms only; a bad id is refused with its reason, on the page too;
// - a screenshot is kept: WORK_DIR/console.png.
//
// usage: node console_test.js WINDPITCH WORK_DIR DOMAIN PORT

"use strict";
const {chromium} = require("playwright-core");
const {spawn} = require("child_process");
const fs = require("fs");
const path = require("path");

const [windpitch, work, domain, port] = process.argv.slice(2);
const children = [];
const failures = [];

function start(name, args) {
  const log = fs.openSync(path.join(work, name + ".log"), "w");
  const child = spawn(windpitch, [...args, "--domain", domain], {stdio: ["ignore", log, log]});
  children.push(child);
  return child;
}

function check(ok, message) {
  if (!ok) failures.push(message);
  console.log((ok ? "ok   " : "FAIL ") + message);
}

const sleep = ms => new Promise(r => setTimeout(r, ms));

// A wait that names itself when it times out.
async function step(name, promise) {
  try { return await promise; } catch (e) { throw new Error(`${name}: ${e.message.split("\n")[0]}`); }
}

async function main() {
  fs.rmSync(work, {recursive: true, force: true});
  fs.mkdirSync(work, {recursive: true});
  start("monitor", ["monitor", "--dds", "cyclonedds", "--journal", path.join(work, "alarms.jsonl"),
                    "--report", path.join(work, "report.json")]);
  const controller = start("controller", ["controller", "--law", "mnacc", "--dds", "fastdds"]);
  await sleep(1000);
  start("plant", ["plant", "--turbines", "2", "--dds", "cyclonedds"]);
  await sleep(3000);  // the rotor passes its speed limit at the start: an alarm before the console exists
  start("console", ["console", "--port", port, "--dds", "fastdds"]);
  await sleep(1500);

  const browser = await chromium.launch({
    executablePath: "/usr/bin/chromium",
    args: ["--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run", "--disable-background-networking",
           "--disable-component-update", "--disable-sync"],
  });
  const page = await browser.newPage({viewport: {width: 1400, height: 1800}});
  page.on("pageerror", e => failures.push("page error: " + e.message));
  await page.goto(`http://127.0.0.1:${port}/`);

  // Live, changing values.
  const speed = page.locator("#turbine-1 .rotor-speed");
  await step("waiting for the turbine's values", page.waitForFunction(
      () => /\d/.test(document.querySelector("#turbine-1 .rotor-speed")?.textContent || ""), null, {timeout: 10000}));
  const first = await speed.textContent();
  const seen = new Set([first]);
  for (let i = 0; i < 10; i++) { await sleep(200); seen.add(await speed.textContent()); }
  check(seen.size >= 5, `rotor speed changes on the page (${[...seen].join(", ")})`);
  const rate = parseFloat(await page.locator("#rate").textContent());
  check(rate >= 10, `at least 10 updates a second (${rate})`);

  // The late-joining console lists the alarm raised before it started.
  const early = page.locator('#alarms tr[data-kind="ALARM_ROTOR_SPEED_LIMIT"][data-turbine="1"]');
  check(await early.count() === 1, "the alarm raised before the console started is listed");

  // Inject a fault from the page: an actuator at 5 % effectiveness cannot
  // pitch the blades far enough, and the rotor overspeeds.
  const activeKinds = () => page.locator('#alarms tr.ALARM_ACTIVE_UNACKED[data-turbine="1"]').evaluateAll(
      trs => trs.map(tr => tr.dataset.kind));
  const before = new Set(await activeKinds());
  await page.selectOption("#fault-kind", "FAULT_PITCH_EFFECTIVENESS");
  await page.fill("#fault-value", "0.05");
  await page.click("#inject");
  await step("waiting for the order to be sent", page.waitForFunction(
      () => /injected/.test(document.querySelector("#fault-result").textContent), null, {timeout: 5000}));
  await step("waiting for the fault's alarm", page.waitForFunction(
      old => [...document.querySelectorAll('#alarms tr.ALARM_ACTIVE_UNACKED[data-turbine="1"]')]
                 .some(tr => !old.includes(tr.dataset.kind)),
      [...before], {timeout: 15000}));
  const raised = (await activeKinds()).find(k => !before.has(k));
  check(raised !== undefined, `the injected fault raised an alarm on the page (${raised})`);
  await page.screenshot({path: path.join(work, "console.png"), fullPage: true});

  // Acknowledge it from the page.
  const row = page.locator(`#alarms tr[data-kind="${raised}"][data-turbine="1"]`);
  await row.locator("button.ack").click();
  // Acknowledged: active_acked, or gone from the list if it had already
  // returned (acknowledged and returned is cleared).
  await step("waiting for the acknowledgement", page.waitForFunction(kind => {
    const state = document.querySelector(`#alarms tr[data-kind="${kind}"][data-turbine="1"] .state`);
    return !state || (/acked/.test(state.textContent) && !/unacked/.test(state.textContent));
  }, raised, {timeout: 10000}));
  check(true, `acknowledged from the page: ${await row.locator(".state").textContent().catch(() => "cleared")}`);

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
  await step("waiting for turbine 2 alone", farm.waitForFunction(
      () => /\d/.test(document.querySelector("#turbine-2 .rotor-speed")?.textContent || ""), null, {timeout: 10000}));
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
  await step("waiting for every turbine again", farm.waitForFunction(
      () => document.querySelector("#turbine-1") && document.querySelector("#turbine-2"), null, {timeout: 10000}));
  check(!farm.url().includes("turbine="), "choosing every turbine leaves the filter");
  const refused = await farm.request.get(`http://127.0.0.1:${port}/api/state?turbine=abc`);
  check(refused.status() === 400 && /turbine must be/.test((await refused.json()).error),
        `a bad turbine id is refused with its reason (${refused.status()})`);
  await farm.goto(`http://127.0.0.1:${port}/?turbine=abc`);
  await step("waiting for the page to say why", farm.waitForFunction(
      () => /turbine must be/.test(document.querySelector("#link").textContent), null, {timeout: 10000}));
  check(true, "the page says why a bad turbine id shows nothing");
  await farm.close();

  // The controller goes: the page goes on, and shows it gone.
  controller.kill("SIGTERM");
  await step("waiting for the controller to show gone", page.waitForFunction(
      () => /gone/.test(document.querySelector("#services tbody").textContent), null, {timeout: 10000}));
  const speedBefore = await speed.textContent();
  await sleep(1000);
  check((await page.locator("#link").textContent()) === "live", "the page stays live without a controller");
  check((await speed.textContent()) !== speedBefore, "values still change without a controller");
  await page.screenshot({path: path.join(work, "console-controller-gone.png"), fullPage: true});
  await browser.close();
}

main()
  .catch(e => failures.push(String(e && e.stack || e)))
  .finally(() => {
    for (const c of children) c.kill("SIGTERM");
    for (const f of failures) console.log("FAIL:", f);
    console.log(`${failures.length} failures; screenshots in ${work}`);
    process.exit(failures.length ? 1 : 0);
  });
