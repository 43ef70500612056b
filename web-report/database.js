// Derivatives vs a parameter across the cases of one geometry family: the
// CFD values, the engineering estimates as a second series, and reference
// points from a JSON file in cases/reference/ (the paper's derivative-vs-CG
// figures); the table as CSV. Each flow model's CFD values are a series of
// their own, so Euler and RANS results sit side by side; the time method
// (dual time, harmonic balance) is a column and a filter.
"use strict";

const THEORIES = ["slender_body", "newtonian", "linear_supersonic", "piston",
                  "slender_body_fins"];
const COLORS = ["#b3261e", "#8a5a00", "#6a3fa0", "#00796b", "#5d4037"];
// RANS_SA with Spalart's compressibility correction is a model of its own
// here: its base pressures differ from standard SA's by a third.
const MODELS = ["EULER", "LAMINAR", "RANS_SA", "RANS_SA (SA-comp)"];
const MODEL_COLORS = { EULER: "#1f5fbf", LAMINAR: "#2e7d32", RANS_SA: "#c2185b",
                       "RANS_SA (SA-comp)": "#ef6c00" };
const modelOf = (r) => (r.flow_model || "") +
  (r.sa_compressibility_correction ? " (SA-comp)" : "");
let rows = [];

function value(id) { return document.getElementById(id).value.trim(); }

async function reference() {
  const file = value("reference");
  if (!file) return null;
  try {
    const r = await fetch("/reference/" + encodeURIComponent(file));
    if (!r.ok) return { error: "reference file " + file + ": HTTP " + r.status };
    return await r.json();
  } catch (e) {
    return { error: "reference file " + file + " is not JSON: " + e.message };
  }
}

async function refresh() {
  const stale = newQuery();
  const parameter = value("parameter");
  const q = new URLSearchParams({ family: value("family"), name: value("name"),
                                  normalization: value("normalization"),
                                  page_size: "10000" });
  for (const k of ["mach_min", "mach_max", "time_method"]) {
    if (value(k)) q.set(k, value(k));
  }
  // "RANS_SA standard" and "RANS_SA SA-comp" narrow RANS_SA by the
  // correction; "RANS_SA" alone takes both.
  const [model, variant] = value("model").split(" ");
  if (model) q.set("model", model);
  if (variant) q.set("sa_comp", variant === "SA-comp" ? "true" : "false");
  let data;
  try {
    data = await api("/api/derivatives?" + q);
  } catch (e) {
    if (stale()) return;
    showMessage("status", "Cannot query the database: " + e.message, "error");
    return;
  }
  if (stale()) return;
  const status = document.getElementById("status");
  status.replaceChildren();
  const method = value("method");
  rows = data.rows.filter((r) => r.derivative.method === method ||
                                 THEORIES.includes(r.derivative.method));
  const point = (r) => ({ x: r[parameter], y: r.derivative.value,
                          case: r.derivative.provenance.case_id });
  const cfd = rows.filter((r) => r.derivative.method === method);
  const datasets = MODELS.filter((m) => cfd.some((r) => modelOf(r) === m))
    .map((m) => ({
      label: "CFD " + m + " (" + method + ")", borderColor: MODEL_COLORS[m],
      backgroundColor: MODEL_COLORS[m], pointRadius: 5, showLine: true,
      data: cfd.filter((r) => modelOf(r) === m).map(point)
               .sort((a, b) => a.x - b.x) }));
  THEORIES.forEach((t, i) => {
    const pts = rows.filter((r) => r.derivative.method === t).map(point)
                    .sort((a, b) => a.x - b.x);
    if (pts.length) datasets.push({ label: t + " (estimate)", data: pts,
      borderColor: COLORS[i], backgroundColor: COLORS[i], pointRadius: 4,
      borderDash: [6, 4], showLine: true });
  });
  const ref = await reference();
  if (stale()) return;
  if (ref && ref.error) {
    status.append(el("div", { class: "message warning", text: ref.error }));
  } else if (ref && ref.parameter === parameter && ref.derivative === value("name") &&
             (!ref.family || ref.family === value("family"))) {
    // Rate values scale with the normalization; the file says which it
    // holds (is_rate), as every derivative the API returns does.
    const differs = (ref.normalization || "L_OVER_V") !== value("normalization");
    if (differs && typeof ref.is_rate !== "boolean") {
      status.append(el("div", { class: "message warning",
        text: "reference file " + value("reference") + " gives no is_rate: " +
              "its points are shown as they are, in " + (ref.normalization || "L_OVER_V") }));
    }
    const scale = differs && ref.is_rate === true
      ? (value("normalization") === "L_OVER_2V" ? 2 : 0.5) : 1;
    datasets.push({ label: ref.title || "reference", pointStyle: "rectRot",
      pointRadius: 7, borderColor: "#000", backgroundColor: "#fff",
      data: ref.points.map((p) => ({ x: p.x, y: p.y * scale })) });
  }
  if (!cfd.length) {
    status.append(el("div", { class: "message",
      text: "No " + method + " values of " + value("name") + " for this family yet." }));
  }
  document.getElementById("plot-title").textContent =
    value("name") + " vs " + parameter + " (" + value("family") + ")";
  makeChart("database", document.getElementById("plot"), { type: "scatter",
    data: { datasets },
    options: { scales: {
      x: { type: "linear", title: { display: true, text: parameter } },
      y: { title: { display: true, text: value("name") } } } } });
  const body = document.querySelector("#rows tbody");
  body.replaceChildren(...rows.map((r) => el("tr", {},
    el("td", {}, el("a", { href: "case.html?id=" + r.derivative.provenance.case_id,
                           text: r.derivative.provenance.case_id })),
    el("td", { text: r.case_name }), el("td", { text: modelOf(r) }),
    el("td", { text: r.time_method || "" }),
    el("td", { text: r.derivative.method }),
    el("td", { class: "num", text: fmt(r.derivative.value) +
      (r.derivative.provenance.quality === "ITERATIONS_UNCONVERGED" ? " !" : "") }),
    el("td", { class: "num", text: fmt(r.derivative.std_error, 2) }),
    el("td", { class: "num", text: fmtGiven(r.mach) }),
    el("td", { class: "num", text: fmtGiven(r.reduced_frequency) }),
    el("td", { class: "num", text: fmt(r.cg_x_fraction, 4) }))));
}

function csv() {
  const header = ["case_id", "case_name", "derivative", "method", "value",
                  "std_error", "normalization", "mach", "alpha_deg",
                  "reduced_frequency", "amplitude_deg", "cg_x_fraction",
                  "spec_hash", "solver_version", "grid_cells", "cycles_used",
                  "quality", "flow_model", "time_method"];
  const quote = (s) => /[",\n]/.test(String(s)) ? '"' + String(s).replace(/"/g, '""') + '"' : String(s);
  const lines = [header.join(",")].concat(rows.map((r) => {
    const d = r.derivative, p = d.provenance;
    return [p.case_id, r.case_name, d.name, d.method, d.value, d.std_error,
            d.normalization, r.mach, r.alpha_deg, r.reduced_frequency,
            r.amplitude_deg, r.cg_x_fraction, p.spec_hash, p.solver_version,
            p.grid_cells, p.cycles_used, p.quality, modelOf(r),
            r.time_method].map(quote).join(",");
  }));
  const blob = new Blob([lines.join("\n") + "\n"], { type: "text/csv" });
  const a = el("a", { href: URL.createObjectURL(blob), download: "derivatives.csv" });
  document.body.append(a);
  a.click();
  a.remove();
}

for (const id of ["family", "name", "parameter", "method", "mach_min", "mach_max",
                  "model", "normalization", "reference"]) {
  document.getElementById(id).addEventListener("change", refresh);
}
document.getElementById("csv").addEventListener("click", csv);
refresh();
