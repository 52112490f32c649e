// What the console trusts, in Debian's chromium (playwright-core):
// - a stranger on the bus announces a ServiceStatus and raises an Alarm whose
//   strings are markup (an <img> with an onerror, a <script>, an <svg
//   onload>): the page shows them as literal text, and no element of theirs,
//   no script of theirs, is in the page;
// - the console's responses carry a Content-Security-Policy with no inline
//   script and nothing from another origin;
// - a page of another origin (a web server of this test on another port)
//   submits a form to /api/inject and fires a no-cors fetch at it; a script
//   POSTs without the run's token; another POSTs with the token but as
//   text/plain; and one names another host (DNS rebinding): each refused,
//   and the plant injects nothing (its PlantTruth's faults stay none);
// - then the same order with the token, from the console's own page's way
//   of sending it, is applied (so the refusals above were not a broken path);
// - off loopback the console does not start without the operator's password
//   hash (status 2), nor with a file that is no hash; with one (here on
//   loopback, PORT + 2), every request without the password or with a wrong
//   one is refused with 401, and with it answered.
//
// usage: node console_trust_test.js WINDPITCH JSON_PUBLISHER WORK_DIR DOMAIN PORT FOREIGN_PORT OPEN_PORT
// (tests/common/pooled.py gives the domain and the ports)

"use strict";
const http = require("http");
const fs = require("fs");
const path = require("path");
const {spawnSync} = require("child_process");
const {harness} = require("./harness");

const [windpitch, publisher, work, domain, port, foreignPort, openPort] = process.argv.slice(2);
const {start, check, failures, until, inPage, logOf, launch, run} = harness(windpitch, work, domain);
const consoleUrl = `http://127.0.0.1:${port}`;

const MARKUP = {
  service_name: '<img src=x id="pwn1">',
  host_name: '<b id="pwn2">host</b><script>window.pwned=2</script>',
  message: '<img src=x onerror="window.pwned=3" id="pwn3"><svg onload="window.pwned=4" id="pwn4"></svg>',
};
const ORDER = {turbine_id: 1, kind: "FAULT_PITCH_BIAS", pitch_bias_rad: 0.05, duration_s: 0};

// A raw request, so that Host and Origin are ours to choose.
function request(method, pathname, headers, body, to = port) {
  return new Promise((resolve, reject) => {
    const r = http.request({host: "127.0.0.1", port: to, path: pathname, method, headers}, res => {
      let data = "";
      res.on("data", c => { data += c; });
      res.on("end", () => resolve({status: res.statusCode, headers: res.headers, body: data}));
    });
    r.on("error", reject);
    r.end(body);
  });
}
const state = async () => JSON.parse((await request("GET", "/api/state", {})).body);
const faultsOfTurbine1 = async () => (await state()).turbines.find(t => t.turbine_id === 1)?.truth?.active_faults;
const injectedLines = () => (logOf("plant").match(/injected/g) || []).length;

// The other site: a form that posts the order as text/plain (what a form can
// send without asking), and a no-cors fetch.
function foreignSite() {
  const page = `<!doctype html><html><body>
<form id="f" method="POST" action="${consoleUrl}/api/inject" enctype="text/plain">
<input type="hidden" name='${JSON.stringify(ORDER).slice(0, -1)}, "pad": "' value='"}'></form>
<script>
fetch("${consoleUrl}/api/inject", {method: "POST", mode: "no-cors", body: '${JSON.stringify(ORDER)}',
                                    headers: {"Content-Type": "text/plain"}}).finally(() => {
  fetch("${consoleUrl}/api/inject", {method: "POST", mode: "no-cors", body: '${JSON.stringify(ORDER)}',
                                      headers: {"Content-Type": "application/json"}}).catch(() => {}).finally(() =>
    document.getElementById("f").submit());
});
</script></body></html>`;
  const server = http.createServer((req, res) => { res.writeHead(200, {"Content-Type": "text/html"}); res.end(page); });
  server.listen(Number(foreignPort), "127.0.0.1");
  return server;
}

async function main() {
  start("plant", ["plant", "--dds", "cyclonedds", "--duration", "600"]);
  start("console", ["console", "--port", port, "--dds", "fastdds"]);
  start("stranger-status", ["ServiceStatus", JSON.stringify({
    service_name: MARKUP.service_name, host_name: MARKUP.host_name, role: "ROLE_CONTROLLER", vendor: "VENDOR_FASTDDS",
    law: "LAW_MNACC", turbine_count: 1, process_id: 4242}), "--dds", "cyclonedds", "--every-ms", "200"], publisher);
  start("stranger-alarm", ["Alarm", JSON.stringify({
    turbine_id: 1, kind: "ALARM_VALUE_INVALID", alarm_id: 99999, severity: "SEVERITY_CRITICAL",
    state: "ALARM_ACTIVE_UNACKED", value: 1, limit: 0, message: MARKUP.message}), "--dds", "fastdds"], publisher);
  await until("the console's API with turbine 1", async () => (await faultsOfTurbine1()) !== undefined, 20000);

  const browser = await launch();
  const page = await browser.newPage({viewport: {width: 1400, height: 1400}});
  const dialogs = [];
  page.on("dialog", d => { dialogs.push(d.message()); d.dismiss(); });
  const response = await page.goto(consoleUrl + "/");
  const csp = response.headers()["content-security-policy"] || "";
  check(/script-src 'self'/.test(csp) && !/unsafe-inline|unsafe-eval/.test(csp) && /default-src 'none'/.test(csp),
        `the page's Content-Security-Policy forbids inline scripts and other origins (${csp})`);

  // Markup from the bus is text.
  await inPage(page, "the stranger's ServiceStatus on the page",
               name => [...document.querySelectorAll("#services td")].some(td => td.textContent === name), 15000,
               MARKUP.service_name);
  await inPage(page, "the stranger's Alarm on the page",
               message => [...document.querySelectorAll("#alarms td")].some(td => td.textContent === message), 15000,
               MARKUP.message);
  const found = await page.evaluate(() => ({
    planted: ["pwn1", "pwn2", "pwn3", "pwn4"].filter(id => document.getElementById(id)),
    pwned: window.pwned,
    inCells: [...document.querySelectorAll("#services td, #alarms td")].flatMap(
        td => [...td.querySelectorAll("*")].map(e => e.tagName)).filter(t => t !== "BUTTON"),
    host: [...document.querySelectorAll("#services td")].some(td => td.textContent.includes("<script>window.pwned=2")),
  }));
  check(found.planted.length === 0, `no element the stranger's strings name is in the page (${found.planted})`);
  check(found.inCells.length === 0, `the table cells hold text only (elements found: ${found.inCells})`);
  check(found.pwned === undefined && dialogs.length === 0, `no script of the stranger's ran (${found.pwned})`);
  check(found.host, "the host name's markup is shown as its literal text");

  // Orders from another site, or without the token, are refused.
  const foreign = foreignSite();
  const other = await browser.newPage();
  await other.goto(`http://localhost:${foreignPort}/`);
  await until("the form's answer", async () => other.url().startsWith(consoleUrl), 10000);
  const formAnswer = await other.evaluate(() => document.body.textContent);
  check(/another site/.test(formAnswer), `a cross-origin form POST is refused (${formAnswer})`);
  foreign.close();

  const token = JSON.parse((await request("GET", "/api/session", {})).body).token;
  const json = {"Content-Type": "application/json"};
  const tries = [
    ["without the token", {...json}],
    ["with a wrong token", {...json, "X-Windpitch-Token": "0".repeat(64)}],
    ["as text/plain", {"Content-Type": "text/plain", "X-Windpitch-Token": token}],
    ["from another Origin", {...json, "X-Windpitch-Token": token, Origin: "http://evil.example"}],
    ["to another Host (DNS rebinding)", {...json, "X-Windpitch-Token": token, Host: `evil.example:${port}`}],
  ];
  for (const [what, headers] of tries) {
    const answer = await request("POST", "/api/inject", headers, JSON.stringify(ORDER));
    check(answer.status === 403, `an order ${what} is refused: ${answer.status} ${answer.body}`);
  }
  const rebound = await request("GET", "/api/session", {Host: `evil.example:${port}`});
  check(rebound.status === 403, `the token is not given to another host name (${rebound.status})`);
  await new Promise(r => setTimeout(r, 1000));  // anything sent would have reached the plant by now
  check(injectedLines() === 0 && (await faultsOfTurbine1()) === 0,
        `nothing was injected (plant: ${injectedLines()} injection(s), turbine 1's faults ${await faultsOfTurbine1()})`);

  // The page's own way works: the token it fetched, JSON.
  const sent = await page.evaluate(async order => {
    const t = (await (await fetch("/api/session")).json()).token;
    const r = await fetch("/api/inject", {method: "POST", body: JSON.stringify(order),
                                          headers: {"Content-Type": "application/json", "X-Windpitch-Token": t}});
    return r.status;
  }, ORDER);
  await until("the plant's injection", async () => (await faultsOfTurbine1()) !== 0, 5000);
  check(sent === 200 && injectedLines() === 1, `the console's own order is applied (${sent}, ${injectedLines()})`);
  await page.screenshot({path: path.join(work, "console-markup.png"), fullPage: true});
  await browser.close();
  await passwordRequired();
}

async function passwordRequired() {
  const console2 = (args, input) => spawnSync(windpitch, ["console", ...args], {input, encoding: "utf8", timeout: 30000});
  const open = console2(["--address", "0.0.0.0", "--port", openPort, "--duration", "1"]);
  check(open.status === 2 && /--password-file/.test(open.stderr),
        `off loopback without a password hash: status ${open.status}, ${open.stderr.trim().split("\n")[0]}`);
  const hashed = console2(["--hash-password"], "correct horse battery\n");
  const hashFile = path.join(work, "operator.hash"), badFile = path.join(work, "not-a-hash");
  fs.writeFileSync(hashFile, hashed.stdout);
  fs.writeFileSync(badFile, "correct horse battery\n");
  check(hashed.status === 0 && /^pbkdf2-sha256:\d+:[0-9a-f]{32}:[0-9a-f]{64}\n$/.test(hashed.stdout),
        `--hash-password prints a salted hash (${hashed.stdout.trim().slice(0, 30)}...)`);
  const bad = console2(["--password-file", badFile, "--port", openPort, "--duration", "1"]);
  check(bad.status === 2 && /not a password hash/.test(bad.stderr), `a file that is no hash: status ${bad.status}`);

  const guarded = openPort;  // the consoles that must not start, then the one with a password
  start("console-password", ["console", "--port", String(guarded), "--password-file", hashFile, "--dds", "cyclonedds"]);
  const basic = password => ({Authorization: "Basic " + Buffer.from("operator:" + password).toString("base64")});
  const host = {Host: `127.0.0.1:${guarded}`};
  await until("the guarded console", async () => (await request("GET", "/", host, "", guarded)).status === 401, 15000);
  for (const [what, headers, expected] of [["without the password", host, 401],
                                           ["with a wrong one", {...host, ...basic("correct horse")}, 401],
                                           ["with it", {...host, ...basic("correct horse battery")}, 200]]) {
    const answers = [await request("GET", "/", headers, "", guarded),
                     await request("GET", "/api/session", headers, "", guarded)].map(a => a.status);
    check(answers.every(s => s === expected), `the page and the token ${what}: ${answers} (expected ${expected})`);
  }
}

run(main);
