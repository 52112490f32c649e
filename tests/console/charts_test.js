// The console's chart history (services/console/web/charts.js), in Node
// without a browser: the last 10 min kept, the window drawn, a peak never
// lost to the thinning of a long window, a new run starting afresh.
//
// usage: node --test charts_test.js
"use strict";
const test = require("node:test");
const assert = require("node:assert");
const {KEEP_S, MAX_POINTS, TurbineHistory, visibleLine} = require("../../services/console/web/charts.js");

const RATE_HZ = 20;  // the console's pushes
const sample = (t, rotor, controller = true) => ({
  truth: {sim_time_s: t, rotor_speed_rad_s: rotor, electrical_power_w: 4.8e6, pitch_rad: [0.1, 0.1, 0.1]},
  controller: controller ? {pitch_reference_rad: [0.1, 0.1, 0.1], e1_rad_s: 0.01, e1_upper_rad_s: 0.03,
                            e1_lower_rad_s: -0.03, e2_rad_s2: 0, e2_upper_rad_s2: 1, e2_lower_rad_s2: -1,
                            nussbaum_gain: 2, theta_f_estimate: 0.5} : undefined,
});
function run(seconds, rotorAt = () => 1.7) {
  const h = new TurbineHistory();
  for (let k = 0; k <= seconds * RATE_HZ; k++) h.add(sample(k / RATE_HZ, rotorAt(k)));
  return h;
}
const xs = points => points.map(p => p.x);

test("keeps the last 10 minutes and draws the window asked for", () => {
  const h = run(700);
  assert.ok(h.t[0] >= 700 - KEEP_S * 1.05 && h.t[0] <= 100, `oldest kept ${h.t[0]} s`);
  const tenMinutes = visibleLine(h, h.buckets(600), "rotor");
  assert.ok(Math.min(...xs(tenMinutes)) >= 100 - 1e-9 && Math.min(...xs(tenMinutes)) < 100.1,
            `10 min window starts at ${Math.min(...xs(tenMinutes))} s`);
  assert.ok(tenMinutes.length <= MAX_POINTS, `${tenMinutes.length} points drawn for 10 min`);
  const twenty = visibleLine(h, h.buckets(20), "rotor");
  assert.strictEqual(twenty.length, 20 * RATE_HZ + 1, "20 s at 20 Hz: every sample, none thinned");
  assert.ok(Math.abs(twenty[0].x - 680) < 1e-9 && twenty[twenty.length - 1].x === 700);
});

test("a one-sample peak and dip survive the thinning of 10 minutes", () => {
  const spikeAt = 4321, dipAt = 9876;
  const h = run(600, k => (k === spikeAt ? 1.9 : k === dipAt ? 1.5 : 1.7));
  const line = visibleLine(h, h.buckets(600), "rotor");
  assert.ok(line.length < 12001 / 10, `${line.length} points: thinned`);
  const ys = line.map(p => p.y);
  assert.strictEqual(Math.max(...ys), 1.9);
  assert.strictEqual(Math.min(...ys), 1.5);
  const peak = line.find(p => p.y === 1.9);
  assert.ok(Math.abs(peak.x - spikeAt / RATE_HZ) < 1, `the peak drawn at ${peak.x} s, was at ${spikeAt / RATE_HZ} s`);
});

test("a sample pushed again is kept once; a new run starts afresh", () => {
  const h = new TurbineHistory();
  h.add(sample(5, 1.7));
  h.add(sample(5, 1.7));
  h.add(sample(5.01, 1.71));
  assert.deepStrictEqual(h.t, [5, 5.01]);
  h.add(sample(0, 1.6));  // the plant restarted
  assert.deepStrictEqual(h.t, [0]);
  assert.deepStrictEqual(h.values.rotor, [1.6]);
});

test("a signal not heard is a gap, not zero", () => {
  const h = new TurbineHistory();
  h.add(sample(0, 1.7, false));
  h.add(sample(0.05, 1.7, true));
  assert.deepStrictEqual(h.values.e1, [null, 0.01]);
  assert.deepStrictEqual(h.values.power, [4.8, 4.8]);  // MW
});
