#!/usr/bin/env node
// The web report in a real browser (issue: the web report): headless
// Chromium from Debian driven by playwright-core, against a dynderivd with
// a finished and a running case. The three pages render, plots have data
// points, the hysteresis plot is a closed loop turning the way the
// identified damping says, the normalization toggle doubles the rate
// derivatives, the finned family plots CFD, estimate and free-flight range
// versus Mach, empty states and errors are messages, the pages fit a narrow
// screen, and no page logs a JavaScript error. Screenshots go to ARTIFACTS.
//
//   report_browser_test.js DYNDERIVD DYNDERIV SCRATCH ARTIFACTS
"use strict";

const { chromium } = require("playwright-core");
const { spawn, execFileSync } = require("child_process");
const fs = require("fs");
const path = require("path");

const [DAEMON, CLI, SCRATCH_ROOT, ARTIFACTS] = process.argv.slice(2);
const SCRATCH = path.join(SCRATCH_ROOT, "report_browser");
const FLAGS = ["--no-sandbox", "--disable-gpu", "--no-first-run",
               "--disable-background-networking", "--disable-component-update",
               "--disable-sync"];

// The daemon under test: a failed check exits at once, past main's
// finally, and must not leave it running.
let daemonChild = null;
function fail(message) {
  console.log("FAIL: " + message);
  if (daemonChild) daemonChild.kill("SIGTERM");
  process.exit(1);
}
function check(condition, message) { if (!condition) fail(message); }

const CASE = {
  name: "browser diamond pitch",
  geometry: { section: { shape: "DIAMOND", thickness_ratio: 0.03, chord: 1 } },
  grid: { axial: 48, normal: 20, wall_spacing: 0.01, growth_limit: 1.3,
          outer_distance: 4 },
  flow: { mach: 2 },
  reference: { moment_center: { x: 0.35 } },
  motion: { pitch: { amplitude_deg: 1, reduced_frequency: 0.2 } },
  // Line iterations at CFL 10 with a cap of 20 leave some steps short of
  // the target: the page must show that warning (the default solver
  // converges them all).
  numerics: { inner_solver: "line_implicit", steps_per_cycle: 32, cfl: 10,
              max_inner_iterations: 20, steady_residual_drop: 3,
              checkpoint_interval: 8, threads: 1 },
  identification: { min_cycles: 2, max_cycles: 4, convergence_tolerance: 1e-9 },
};

// A coarse Basic Finner solved by harmonic balance (a second each), at the
// range's two Mach numbers: the finned family's CFD and estimate series.
const FINNER = {
  geometry: { finned_body: {
    cone_cylinder: { diameter: 1, nose_length_calibers: 2.84, total_length_calibers: 10 },
    fins: { count: 4, roll: "PLUS", root_chord: 1, span: 1 } } },
  grid: { axial: 24, circumferential: 8, normal: 20, half_body: true,
          wall_spacing: 0.04, growth_limit: 1.3 },
  reference: { moment_center: { x: 5.5 } },
  motion: { pitch: { amplitude_deg: 1, reduced_frequency: 0.1 } },
  numerics: { time_method: "harmonic_balance", harmonics: 1, threads: 1 },
};
const FINNER_MACHS = [2.375, 3.147];

function startDaemon() {
  fs.rmSync(SCRATCH, { recursive: true, force: true });
  fs.mkdirSync(SCRATCH, { recursive: true });
  const config = path.join(SCRATCH, "dynderivd.json");
  fs.writeFileSync(config, JSON.stringify({
    listen: "127.0.0.1:0", http: "127.0.0.1:0", workers: 1,
    db: path.join(SCRATCH, "dynderiv.db"), data_dir: path.join(SCRATCH, "data"),
  }));
  const child = spawn(DAEMON, ["--config", config], { stdio: ["ignore", "ignore", "pipe"] });
  return new Promise((resolve, reject) => {
    let grpc = null, http = null, log = "";
    const timer = setTimeout(() => reject(new Error("dynderivd did not start:\n" + log)), 20000);
    child.stderr.on("data", (chunk) => {
      log += chunk;
      const g = log.match(/serving dynderiv\.v1 on (\S+)/);
      const h = log.match(/web report on http:\/\/(\S+)\//);
      if (g) grpc = g[1];
      if (h) http = h[1];
      if (grpc && http) { clearTimeout(timer); resolve({ child, grpc, http }); }
    });
  });
}

function submit(grpc, spec) {
  const file = path.join(SCRATCH, spec.name.replace(/ /g, "_") + ".json");
  fs.writeFileSync(file, JSON.stringify(spec));
  const out = execFileSync(CLI, ["submit", file, "--server", grpc, "--json"],
                           { encoding: "utf8" });
  return JSON.parse(out).case.id;
}

async function getJson(base, p) {
  const r = await fetch("http://" + base + p);
  return r.json();
}

async function waitFor(base, id, predicate, what) {
  for (let i = 0; i < 1200; i++) {
    const c = await getJson(base, "/api/cases/" + id);
    if (predicate(c)) return c;
    await new Promise((r) => setTimeout(r, 100));
  }
  fail(`timed out waiting for ${id} to be ${what}`);
}

async function main() {
  fs.mkdirSync(ARTIFACTS, { recursive: true });
  const daemon = await startDaemon();
  daemonChild = daemon.child;
  const base = "http://" + daemon.http;
  try {
    const done = submit(daemon.grpc, CASE);
    await waitFor(daemon.http, done, (c) => c.state === "SUCCEEDED", "SUCCEEDED");
    const finners = FINNER_MACHS.map((mach) => submit(daemon.grpc, Object.assign(
      {}, FINNER, { name: "browser finner M " + mach, flow: { mach } })));
    const finnerDamping = [];
    for (const id of finners) {
      await waitFor(daemon.http, id, (c) => c.state === "SUCCEEDED", "SUCCEEDED");
      const d = await getJson(daemon.http, "/api/cases/" + id + "/derivatives");
      finnerDamping.push(d.derivatives.find(
        (x) => x.name === "Cm_q_plus_alphadot" && x.method === "integral").value);
    }
    const long = Object.assign({}, CASE, { name: "browser long run",
      identification: { min_cycles: 2, max_cycles: 150, convergence_tolerance: 1e-9 } });
    const running = submit(daemon.grpc, long);
    await waitFor(daemon.http, running,
                  (c) => c.state === "RUNNING" && ((c.progress || {}).step || 0) > 40,
                  "RUNNING past step 40");
    const derivatives = await getJson(daemon.http, "/api/cases/" + done + "/derivatives");
    const damping = derivatives.derivatives.find(
      (d) => d.name === "Cm_q_plus_alphadot" && d.method === "integral").value;

    const profile = fs.mkdtempSync(path.join(SCRATCH, "chromium-"));
    const context = await chromium.launchPersistentContext(profile, {
      executablePath: "/usr/bin/chromium", headless: true, args: FLAGS,
      viewport: { width: 1280, height: 900 }, acceptDownloads: true });
    const errors = [];
    const page = await context.newPage();
    page.on("console", (m) => { if (m.type() === "error") errors.push(page.url() + ": " + m.text()); });
    page.on("pageerror", (e) => errors.push(page.url() + ": " + e.message));
    const shot = (name) => page.screenshot({ path: path.join(ARTIFACTS, name + ".png"), fullPage: true });

    // Cases: both cases listed, the finished one with its headline.
    await page.goto(base + "/index.html");
    await page.waitForSelector(`tr[data-id="${running}"]`);
    const doneHeadline = await page.textContent(`tr[data-id="${done}"] .headline`);
    check(doneHeadline.startsWith(damping.toPrecision(5)),
          `headline ${doneHeadline}, expected ${damping}`);
    check(await page.getAttribute(`tr[data-id="${running}"]`, "data-state") === "RUNNING",
          "the long case is not shown RUNNING");
    check(await page.$(`tr[data-id="${running}"] .bar`), "no progress bar");
    await shot("cases_1280");

    // Case: plots with data, a closed loop turning counter-clockwise for a
    // damped case (Cm_q + Cm_alphadot < 0), the toggle doubles rates.
    await page.goto(base + "/case.html?id=" + done);
    await page.waitForFunction(() => window.dynderivCharts.hysteresis &&
                               document.querySelector("#derivative-table"));
    const plots = await page.evaluate(() => Object.fromEntries(
      Object.entries(window.dynderivCharts).map(([k, c]) =>
        [k, c.data.datasets.map((d) => d.data)])));
    check(plots.angles[0].length === 129, `α plot has ${plots.angles[0].length} points`);
    check(plots.loads[0].length === 129 && plots.residuals[0].length === 129,
          "load or residual plot lacks points");
    // The initial flow's steady convergence, residual falling.
    await page.waitForFunction(() => window.dynderivCharts.steady);
    const steady = await page.evaluate(
      () => window.dynderivCharts.steady.data.datasets[0].data);
    check(steady.length > 1 && steady[steady.length - 1].y < steady[0].y,
          `steady convergence plot: ${steady.length} points`);
    const loop = plots.hysteresis[0];
    check(loop.length === 33, `the last cycle has ${loop.length} points, expected 33`);
    const ys = loop.map((p) => p.y);
    const range = Math.max(...ys) - Math.min(...ys);
    const first = loop[0], last = loop[loop.length - 1];
    check(Math.abs(first.x - last.x) < 1e-9 && Math.abs(first.y - last.y) < 0.05 * range,
          `the loop does not close: ${JSON.stringify(first)} vs ${JSON.stringify(last)}`);
    const rotation = await page.textContent("#rotation");
    check(damping < 0 && rotation.includes("counter-clockwise"),
          `damping ${damping} but the loop is marked "${rotation}"`);
    const cell = `td[data-name="Cm_q_plus_alphadot"][data-method="integral"]`;
    const stiff = `td[data-name="Cm_alpha"][data-method="integral"]`;
    const perV = Number(await page.getAttribute(cell, "data-value"));
    const alphaV = Number(await page.getAttribute(stiff, "data-value"));
    check(Math.abs(perV - damping) < 1e-12, "table value differs from the API");
    await shot("case_done_1280");
    await page.selectOption("#normalization", "L_OVER_2V");
    await page.waitForFunction(([sel, v]) => Number(document.querySelector(sel).dataset.value) !== v,
                               [cell, perV]);
    const per2V = Number(await page.getAttribute(cell, "data-value"));
    check(Math.abs(per2V / perV - 2) < 1e-12, `toggle: ${perV} -> ${per2V}, not x2`);
    check(Number(await page.getAttribute(stiff, "data-value")) === alphaV,
          "the toggle changed a static derivative");
    check((await page.textContent("#warnings")).includes("max_inner_iterations"),
          "the unconverged-inner-iteration warning is not shown");

    // The running case: live progress and partial histories.
    await page.goto(base + "/case.html?id=" + running);
    await page.waitForFunction(() => window.dynderivCharts.angles);
    check((await page.textContent('[data-fact="state"]')).includes("RUNNING"),
          "the running case's page does not say RUNNING");
    const partial = await page.evaluate(() => window.dynderivCharts.angles.data.datasets[0].data.length);
    check(partial > 10, `the running case plots ${partial} points`);
    check((await page.textContent("#derivatives")).includes("No derivatives yet"),
          "the running case shows no empty-state message for its derivatives");
    await shot("case_running_1280");

    // Database: CFD and estimate series for the section family, CSV.
    await page.goto(base + "/database.html");
    await page.selectOption("#family", "SECTION");
    // (A family without results has no CFD series: the chart may have no
    // dataset at all until the section's rows arrive.)
    await page.waitForFunction(() => window.dynderivCharts.database &&
      window.dynderivCharts.database.data.datasets.some(
        (d) => d.label.startsWith("CFD") && d.data.length > 0));
    const series = await page.evaluate(() => window.dynderivCharts.database.data.datasets.map(
      (d) => [d.label, d.data.length]));
    check(series.some(([l]) => l.includes("linear_supersonic")),
          `no estimate series: ${JSON.stringify(series)}`);
    // Each flow model is a CFD series of its own (these cases are Euler).
    check(series.some(([l, n]) => l.startsWith("CFD EULER") && n > 0) &&
          !series.some(([l]) => l.startsWith("CFD RANS_SA")),
          `CFD series by flow model: ${JSON.stringify(series)}`);
    check((await page.textContent("#rows tbody")).includes("EULER"),
          "the table has no flow-model column");
    const [download] = await Promise.all([page.waitForEvent("download"), page.click("#csv")]);
    const csv = fs.readFileSync(await download.path(), "utf8").trim().split("\n");
    check(csv[0].startsWith("case_id,case_name,derivative,method,value") && csv.length >= 3,
          `CSV: ${csv.slice(0, 2)}`);
    await shot("database_1280");
    // The model filter goes to the query: no RANS results are stored.
    await page.selectOption("#model", "RANS_SA");
    await page.waitForSelector("#status .message");
    check((await page.textContent("#status")).includes("No integral values"),
          "the RANS_SA filter still shows Euler values");
    // SA-comp narrows RANS_SA through the API's sa_comp filter (a refused
    // filter would say "Cannot query").
    await page.selectOption("#model", "");
    await page.waitForFunction(() => window.dynderivCharts.database.data.datasets
      .some((d) => d.label.startsWith("CFD EULER")));
    await page.selectOption("#model", "RANS_SA SA-comp");
    await page.waitForSelector("#status .message");
    check((await page.textContent("#status")).includes("No integral values"),
          `the SA-comp filter: ${await page.textContent("#status")}`);
    await page.selectOption("#model", "");
    await page.waitForFunction(() => window.dynderivCharts.database.data.datasets
      .some((d) => d.label.startsWith("CFD EULER")));
    await page.selectOption("#family", "BLUNT_CONE");
    await page.waitForSelector("#status .message");
    check((await page.textContent("#status")).includes("No integral values"),
          "no empty-state message for a family without cases");
    // The reference points follow the L/V <-> L/2V toggle by the file's
    // is_rate (slender-body Cmq+Cmadot is -8.0 per L/V at CG 3 cal).
    const referenceAt = async (normalization, expected) => {
      await page.selectOption("#family", "OGIVE_CYLINDER");
      await page.selectOption("#normalization", normalization);
      try {
        await page.waitForFunction((y) => {
          const chart = window.dynderivCharts.database;
          const ref = chart && chart.data.datasets.find((d) => d.pointStyle === "rectRot");
          return ref && ref.data[1].y === y;
        }, expected, { timeout: 10000 });
      } catch (e) {
        const got = await page.evaluate(() => window.dynderivCharts.database.data.datasets
          .filter((d) => d.pointStyle === "rectRot").map((d) => d.data.map((p) => p.y)));
        check(false, `reference points per ${normalization}: ${JSON.stringify(got)}, ` +
                     `expected ${expected} at CG 3 cal`);
      }
    };
    await referenceAt("L_OVER_V", -8.0);
    await referenceAt("L_OVER_2V", -16.0);
    await page.selectOption("#normalization", "L_OVER_V");
    // The Basic Finner's range points versus Mach on the finned family, the
    // damping per q·d/(2V) as the file holds it and halved per q·d/V.
    const rangeAt = async (normalization, expected) => {
      await page.selectOption("#normalization", normalization);
      try {
        await page.waitForFunction((want) => {
          const chart = window.dynderivCharts.database;
          const ref = chart && chart.data.datasets.find((d) => d.pointStyle === "rectRot");
          return ref && ref.label.includes("Basic Finner") &&
                 JSON.stringify(ref.data.map((p) => [p.x, p.y])) === JSON.stringify(want);
        }, expected, { timeout: 10000 });
      } catch (e) {
        const got = await page.evaluate(() => window.dynderivCharts.database.data.datasets
          .filter((d) => d.pointStyle === "rectRot").map((d) => [d.label, d.data]));
        check(false, `range points per ${normalization}: ${JSON.stringify(got)}, ` +
                     `expected ${JSON.stringify(expected)}`);
      }
    };
    await page.selectOption("#family", "FINNED_BODY");
    await page.selectOption("#parameter", "mach");
    await page.fill("#reference", "basic_finner_range_damping.json");
    await page.dispatchEvent("#reference", "change");
    await rangeAt("L_OVER_2V", [[2.375, -306.5], [3.147, -260.1]]);
    await rangeAt("L_OVER_V", [[2.375, -153.25], [3.147, -130.05]]);
    check((await page.textContent("#rows tbody")).includes("2.375"),
          "the rows round the range's Mach 2.375");
    // Beside them the finned cases' CFD damping versus Mach, as the API
    // gives it, and the slender-body/linear-theory estimate at the same
    // Mach numbers.
    const finned = await page.evaluate(() => window.dynderivCharts.database.data.datasets
      .map((d) => [d.label, d.data.map((p) => [p.x, p.y])]));
    const cfd = finned.find(([l]) => l.startsWith("CFD EULER"));
    check(cfd && JSON.stringify(cfd[1]) ===
          JSON.stringify(FINNER_MACHS.map((m, i) => [m, finnerDamping[i]])),
          `finned CFD series ${JSON.stringify(finned)}, expected ` +
          JSON.stringify(finnerDamping));
    const estimate = finned.find(([l]) => l.includes("slender_body_fins"));
    check(estimate && JSON.stringify(estimate[1].map(([x]) => x)) ===
          JSON.stringify(FINNER_MACHS) &&
          estimate[1].every(([, y], i) => y < 0 && Math.abs(y / finnerDamping[i] - 1) < 0.3),
          `finned estimate series ${JSON.stringify(finned)}`);
    await shot("database_finner_range_1280");

    // A narrow screen: no page scrolls sideways (tables scroll in place).
    await page.setViewportSize({ width: 390, height: 800 });
    for (const [name, url] of [["cases", "/index.html"], ["case", "/case.html?id=" + done],
                               ["database", "/database.html"]]) {
      await page.goto(base + url);
      await page.waitForLoadState("networkidle");
      const width = await page.evaluate(() => [document.documentElement.scrollWidth, innerWidth]);
      check(width[0] <= width[1] + 1, `${name} is ${width[0]} px wide on a ${width[1]} px screen`);
      await shot(name + "_390");
    }
    check(errors.length === 0, "JavaScript errors:\n" + errors.join("\n"));

    // An unknown case is a message, not a blank page (its 404 is expected).
    await page.goto(base + "/case.html?id=c-999999");
    await page.waitForSelector("#status .message.error");
    check((await page.textContent("#status")).includes("does not exist"),
          "the unknown case gives no message");
    await shot("case_unknown_390");
    await context.close();
    execFileSync(CLI, ["cancel", running, "--server", daemon.grpc], { stdio: "ignore" });
  } finally {
    daemon.child.kill("SIGTERM");
  }
  console.log("report browser test: OK (screenshots in " + ARTIFACTS + ")");
}

main().catch((e) => fail(e.stack || String(e)));
