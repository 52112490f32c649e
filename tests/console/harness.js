// What the console's browser tests share: services started as children with
// their logs in WORK_DIR, checks that print and are counted, waits that name
// what they waited for, and Debian's chromium.
"use strict";
const {chromium} = require("playwright-core");
const {spawn} = require("child_process");
const fs = require("fs");
const path = require("path");

const sleep = ms => new Promise(r => setTimeout(r, ms));

// A wait that names itself when it times out.
async function step(name, promise) {
  try { return await promise; } catch (e) { throw new Error(`${name}: ${e.message.split("\n")[0]}`); }
}

// Waits until `ready()` is true (polled every 100 ms), or fails naming `what`.
async function until(what, ready, timeoutMs) {
  const deadline = Date.now() + timeoutMs;
  for (;;) {
    try { if (await ready()) return; } catch (e) { /* not yet */ }
    if (Date.now() > deadline) throw new Error(`${what}: not within ${timeoutMs / 1000} s`);
    await sleep(100);  // poll
  }
}

// Waits until `predicate` is true in the page. Not page.waitForFunction: it
// evaluates a string there, which the console's Content-Security-Policy
// (no eval) refuses, as it should.
const inPage = (page, what, predicate, timeoutMs, arg) =>
  until(what, () => page.evaluate(predicate, arg), timeoutMs);

function harness(windpitch, work, domain) {
  const children = [];
  const failures = [];
  fs.rmSync(work, {recursive: true, force: true});
  fs.mkdirSync(work, {recursive: true});
  return {
    failures, sleep, step, until, inPage,
    logOf: name => fs.readFileSync(path.join(work, name + ".log"), "utf8"),
    // `program` defaults to windpitch; every child gets --domain.
    start(name, args, program = windpitch) {
      const log = fs.openSync(path.join(work, name + ".log"), "w");
      const child = spawn(program, [...args, "--domain", domain], {stdio: ["ignore", log, log]});
      children.push(child);
      return child;
    },
    check(ok, message) {
      if (!ok) failures.push(message);
      console.log((ok ? "ok   " : "FAIL ") + message);
    },
    launch: () => chromium.launch({
      executablePath: "/usr/bin/chromium",
      args: ["--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run", "--disable-background-networking",
             "--disable-component-update", "--disable-sync"],
    }),
    // Runs `main`, stops every child, prints the failures, exits 0 or 1.
    run(main) {
      main()
        .catch(e => failures.push(String(e && e.stack || e)))
        .finally(() => {
          for (const c of children) c.kill("SIGTERM");
          for (const f of failures) console.log("FAIL:", f);
          console.log(`${failures.length} failures; logs and screenshots in ${work}`);
          process.exit(failures.length ? 1 : 0);
        });
    },
  };
}

module.exports = {harness};
