// windpitch console: each turbine's recent history and its charts, drawn
// with Chart.js (Debian's libjs-chart.js, served by the console at
// /lib/chart.js). The x axis is the simulation time [s]; the window shown is
// chosen in the page (20 s to 10 min); the limits come from the monitor's
// configuration (GET /api/limits), never from this file.
(function () {  // its names stay its own: console.js takes what it needs from windpitchCharts
  "use strict";

  const DEG = 180 / Math.PI;
  const KEEP_S = 600;          // the longest window [s]
  const MAX_POINTS = 800;      // per line drawn: beyond, each bucket's lowest and highest value
  const REDRAW_MS = 200;       // charts redraw five times a second; the numbers at every push

  // Every series a turbine's history keeps, from one console push.
  const SERIES = {
    rotor: t => t.truth?.rotor_speed_rad_s,
    power: t => t.truth && t.truth.electrical_power_w / 1e6,
    pitch1: t => t.truth && t.truth.pitch_rad[0] * DEG,
    pitch2: t => t.truth && t.truth.pitch_rad[1] * DEG,
    pitch3: t => t.truth && t.truth.pitch_rad[2] * DEG,
    pitchRef: t => t.controller && t.controller.pitch_reference_rad[0] * DEG,
    e1: t => t.controller?.e1_rad_s,
    e1Upper: t => t.controller?.e1_upper_rad_s,
    e1Lower: t => t.controller?.e1_lower_rad_s,
    e2: t => t.controller?.e2_rad_s2,
    e2Upper: t => t.controller?.e2_upper_rad_s2,
    e2Lower: t => t.controller?.e2_lower_rad_s2,
    nussbaum: t => t.controller?.nussbaum_gain,
    theta: t => t.controller?.theta_f_estimate,
  };

  const SERIES_ENTRIES = Object.entries(SERIES);  // once, not at every sample

  // A line is a series of the history, or a limit of the configuration
  // (drawn dashed). Colours: measured blue, references green, limits red.
  const CHARTS = [
    {key: "rotor", title: "rotor speed", unit: "rad/s", digits: 4, lines: [
      {label: "measured ω_r", series: "rotor", color: "#1565c0"},
      {label: "limit δω_r", limit: l => l.rotor_speed_limit_rad_s, color: "#c62828"},
      {label: "reference ω_r,d", limit: l => l.rotor_speed_reference_rad_s, color: "#2e7d32"}]},
    {key: "power", title: "generated power", unit: "MW", digits: 3, lines: [
      {label: "measured P_g", series: "power", color: "#1565c0"},
      {label: "band upper", limit: l => l.power_band_upper_w / 1e6, color: "#c62828"},
      {label: "band lower", limit: l => l.power_band_lower_w / 1e6, color: "#c62828"},
      {label: "rated P_g,N", limit: l => l.rated_power_w / 1e6, color: "#2e7d32"}]},
    {key: "pitch", title: "pitch angle", unit: "deg", digits: 2, lines: [
      {label: "reference β_r", series: "pitchRef", color: "#2e7d32"},
      {label: "measured β_1", series: "pitch1", color: "#1565c0"},
      {label: "measured β_2", series: "pitch2", color: "#ef6c00"},
      {label: "measured β_3", series: "pitch3", color: "#6a1b9a"}]},
    {key: "e1", title: "speed error e1 in its constraints", unit: "rad/s", digits: 4, lines: [
      {label: "e1", series: "e1", color: "#1565c0"},
      {label: "upper bound", series: "e1Upper", color: "#c62828", dashed: true},
      {label: "lower bound", series: "e1Lower", color: "#c62828", dashed: true}]},
    {key: "e2", title: "virtual error e2 in its constraints", unit: "rad/s²", digits: 4, lines: [
      {label: "e2", series: "e2", color: "#1565c0"},
      {label: "upper bound", series: "e2Upper", color: "#c62828", dashed: true},
      {label: "lower bound", series: "e2Lower", color: "#c62828", dashed: true}]},
    {key: "adaptive", title: "Nussbaum gain and fault estimate", unit: "-", digits: 4, lines: [
      {label: "Nussbaum gain N", series: "nussbaum", color: "#00838f"},
      {label: "estimate θ_F (right axis)", series: "theta", color: "#ad1457", axis: "y1"}]},
  ];

  // The first index of sorted `a` whose value is at least `v`.
  function lowerBound(a, v) {
    let lo = 0, hi = a.length;
    while (lo < hi) { const mid = (lo + hi) >> 1; if (a[mid] < v) lo = mid + 1; else hi = mid; }
    return lo;
  }

  // One turbine's samples, one per new simulation time, the last KEEP_S.
  class TurbineHistory {
    constructor() { this.clear(); }
    clear() {
      this.t = [];
      this.values = Object.fromEntries(Object.keys(SERIES).map(k => [k, []]));
      this.version = 0;
    }
    add(turbine) {
      const t = turbine.truth?.sim_time_s;
      if (!isFinite(t)) return;
      const last = this.t[this.t.length - 1];
      if (t === last) return;          // the same sample pushed again
      if (t < last) this.clear();      // a new run of the plant
      this.t.push(t);
      for (const [k, get] of SERIES_ENTRIES) {
        const v = get(turbine);
        this.values[k].push(isFinite(v) ? v : null);
      }
      this.version++;
      if (t - this.t[0] > KEEP_S * 1.05) {  // trimmed in batches, not shifted at every sample
        const drop = lowerBound(this.t, t - KEEP_S);
        this.t.splice(0, drop);
        for (const v of Object.values(this.values)) v.splice(0, drop);
      }
    }
    // The indices drawn for the last `window_s` seconds: every sample, or,
    // beyond MAX_POINTS, each bucket's first and last index, to which
    // visibleLine() gives the bucket's lowest and highest values (a peak
    // against a limit is never lost to the thinning).
    buckets(window_s) {
      const end = this.t.length;
      const start = lowerBound(this.t, this.t[end - 1] - window_s);
      const n = end - start, out = [];
      const size = n <= MAX_POINTS ? 1 : Math.ceil(n / (MAX_POINTS / 2));
      for (let a = start; a < end; a += size) out.push([a, Math.min(a + size, end)]);
      return out;
    }
  }

  function visibleLine(history, buckets, series) {
    const t = history.t, v = history.values[series], points = [];
    for (const [a, b] of buckets) {
      if (b - a === 1) { points.push({x: t[a], y: v[a]}); continue; }
      let lo = a, hi = a;
      for (let i = a; i < b; i++) {
        if (v[i] === null) continue;
        if (v[lo] === null || v[i] < v[lo]) lo = i;
        if (v[hi] === null || v[i] > v[hi]) hi = i;
      }
      const [first, second] = lo <= hi ? [lo, hi] : [hi, lo];
      points.push({x: t[a], y: v[first]}, {x: t[b - 1], y: v[second]});
    }
    return points;
  }

  function makeChart(canvas, spec) {
    const fmt = (x, digits) => (x === null || !isFinite(x)) ? "-" : Number(x).toFixed(digits);
    const scales = {
      x: {type: "linear", title: {display: true, text: "simulation time [s]"}, ticks: {maxTicksLimit: 8, includeBounds: false}},
      y: {title: {display: true, text: spec.unit === "-" ? "N [-]" : spec.unit}},
    };
    if (spec.lines.some(l => l.axis === "y1")) {
      scales.y1 = {position: "right", title: {display: true, text: "θ_F [-]"}, grid: {drawOnChartArea: false}};
    }
    return new Chart(canvas, {
      type: "line",
      data: {datasets: spec.lines.map(l => ({
        label: l.label, data: [], yAxisID: l.axis || "y", borderColor: l.color, backgroundColor: l.color,
        borderWidth: l.limit || l.dashed ? 1 : 1.5, borderDash: l.limit || l.dashed ? [6, 4] : [],
        pointRadius: 0, pointHoverRadius: 3, spanGaps: false}))},
      options: {
        animation: false, parsing: false, normalized: true, responsive: true, maintainAspectRatio: false,
        interaction: {mode: "index", intersect: false},
        scales,
        plugins: {
          title: {display: true, text: `${spec.title} [${spec.unit}]`, align: "start"},
          legend: {position: "bottom", labels: {boxWidth: 14, boxHeight: 2}},
          tooltip: {callbacks: {
            title: items => items.length ? `t = ${fmt(items[0].parsed.x, 2)} s` : "",
            label: item => `${item.dataset.label}: ${fmt(item.parsed.y, spec.digits)}`}},
        },
      },
    });
  }

  // A turbine's charts: made once, redrawn when its history or the window changed.
  class TurbineCharts {
    constructor(container) {
      this.charts = CHARTS.map(spec => {
        const canvas = document.createElement("canvas");
        canvas.dataset.chart = spec.key;
        const box = document.createElement("div");
        box.className = "chart";
        box.appendChild(canvas);
        container.appendChild(box);
        return {spec, chart: makeChart(canvas, spec)};
      });
      this.drawn = "";
    }
    draw(history, window_s, limits) {
      const key = `${history.version},${window_s},${limits !== null}`;
      if (key === this.drawn || history.t.length === 0) return;
      this.drawn = key;
      const buckets = history.buckets(window_s);
      const t = history.t, last = t[t.length - 1];
      const xs = buckets.flatMap(([a, b]) => (b - a === 1 ? [t[a]] : [t[a], t[b - 1]]));
      for (const {spec, chart} of this.charts) {
        spec.lines.forEach((line, k) => {
          chart.data.datasets[k].data = line.series ? visibleLine(history, buckets, line.series)
            : limits ? xs.map(x => ({x, y: line.limit(limits)})) : [];
        });
        chart.options.scales.x.min = Math.max(t[0], last - window_s);
        chart.options.scales.x.max = last;
        chart.update("none");
      }
    }
  }

  const windpitchCharts = {DEG, KEEP_S, MAX_POINTS, REDRAW_MS, CHARTS, TurbineHistory, TurbineCharts, visibleLine};
  if (typeof module === "object") module.exports = windpitchCharts;  // tests/console/charts_test.js, in Node
  else window.windpitchCharts = windpitchCharts;
})();
