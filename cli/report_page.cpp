#include "report_page.hpp"

namespace mfstab::cli {

namespace {

constexpr const char* head = R"HTML(<!doctype html>
<html lang="en"><head><meta charset="utf-8">
<meta name="viewport" content="width=device-width, initial-scale=1">
<title>mfstab report</title>
<style>
body { font-family: sans-serif; margin: 1em 2em; color: #222; }
#panels { display: flex; flex-wrap: wrap; gap: 1.5em; }
h2 { font-size: 1.05em; }
svg { background: #fff; border: 1px solid #ccc; }
#tooltip { position: fixed; pointer-events: none; background: #fffbe6; border: 1px solid #aaa;
  padding: 4px 8px; font-size: 13px; display: none; white-space: pre; }
#map rect.state:hover { stroke: #000; stroke-width: 1.5; }
table { border-collapse: collapse; margin-top: .5em; }
td, th { border: 1px solid #ccc; padding: 2px 8px; text-align: right; }
.legend span { display: inline-block; width: 1em; height: 1em; margin: 0 .3em 0 1em;
  vertical-align: middle; border: 1px solid #999; }
small { color: #666; }
</style></head><body>
<h1 id="title">mfstab report</h1>
<p id="about"></p>
<div id="panels">
<div><svg id="map" width="520" height="520"></svg>
<div class="legend" id="legend"></div></div>
<div><h2 id="branch-title">Click a state for its dispersion branches</h2>
<svg id="branches" width="580" height="400"></svg>
<table><tr><th></th><th>branch 1</th><th>branch 2</th></tr>
<tr><td>min Re &omega;&sup2; (rad&sup2;/s&sup2;)</td><td id="min1"></td><td id="min2"></td></tr>
<tr><td>max growth rate Im &omega; (1/s)</td><td id="growth" colspan="2"></td></tr></table>
<p><small id="branch-note"></small></p></div>
</div>
<p><small id="source"></small></p>
<div id="tooltip"></div>
<script type="application/json" id="data">)HTML";

constexpr const char* tail = R"HTML(</script>
<script>
"use strict";
const D = JSON.parse(document.getElementById("data").textContent);
const NS = "http://www.w3.org/2000/svg";
const colours = { stable: "#9ed39b", neutral: "#cfe8a9", unstable: "#f4f4f4", degenerate: "#b0b0b0" };
const n1 = D.lambda1.length, n2 = D.lambda2.length;
// six significant digits without trailing zeros: 1.5, 2.5e+10
function g(v) {
  if (v === null || !isFinite(v)) return String(v);
  const [m, e] = Number(v).toPrecision(6).split("e");
  const t = m.includes(".") ? m.replace(/\.?0+$/, "") : m;
  return e === undefined ? t : t + "e" + e;
}
function el(name, attrs, parent) {
  const e = document.createElementNS(NS, name);
  for (const k in attrs) e.setAttribute(k, attrs[k]);
  if (parent) parent.appendChild(e);
  return e;
}
function text(parent, x, y, s, anchor) {
  const t = el("text", { x: x, y: y, "font-size": 12, "text-anchor": anchor || "middle" }, parent);
  t.textContent = s;
  return t;
}
// a linear scale [lo, hi] -> [a, b]
const scale = (lo, hi, a, b) => (v) => a + (b - a) * (hi === lo ? 0.5 : (v - lo) / (hi - lo));

document.getElementById("title").textContent = D.title;
const disc = D.discretisation, mat = D.material;
document.getElementById("about").textContent =
  disc.kernel + " kernel, " + disc.integration + ", " + disc.arrangement + " arrangement, " +
  disc.weight + " weight, R0 = " + disc.support_ratio + " h, " + disc.gradient + " gradient; " +
  mat.name + " material; " + n1 + " x " + n2 + " states, branches of " +
  Object.keys(D.branches).length + ". Hover a state for its verdict, click it for its branches.";
document.getElementById("source").textContent =
  "map: " + D.source.map + " (" + D.source.map_command_line + "); report: " +
  D.source.report.command_line + ", mfstab " + D.source.report.version + " (" +
  D.source.report.git_revision + ")";
const legend = document.getElementById("legend");
for (const v of ["stable", "neutral", "unstable", "degenerate"])
  legend.insertAdjacentHTML("beforeend", '<span style="background:' + colours[v] + '"></span>' + v);
legend.insertAdjacentHTML("beforeend",
  '<br><span style="background:#1b5e20;height:3px"></span>method boundary' +
  '<span style="background:#000;height:2px"></span>exact (material) boundary, dashed');

// --- the map ---
const map = document.getElementById("map");
const M = { l: 60, r: 20, t: 20, b: 50 }, W = 520, H = 520;
const step1 = n1 > 1 ? D.lambda1[1] - D.lambda1[0] : 1, step2 = n2 > 1 ? D.lambda2[1] - D.lambda2[0] : 1;
const x = scale(D.lambda1[0] - step1 / 2, D.lambda1[n1 - 1] + step1 / 2, M.l, W - M.r);
const y = scale(D.lambda2[0] - step2 / 2, D.lambda2[n2 - 1] + step2 / 2, H - M.b, M.t);
const tip = document.getElementById("tooltip");
for (let j = 0; j < n2; ++j)
  for (let i = 0; i < n1; ++i) {
    const idx = j * n1 + i, s = D.states[idx];
    const r = el("rect", {
      class: "state", x: x(D.lambda1[i] - step1 / 2), y: y(D.lambda2[j] + step2 / 2),
      width: x(D.lambda1[i] + step1 / 2) - x(D.lambda1[i] - step1 / 2) + 0.3,
      height: y(D.lambda2[j] - step2 / 2) - y(D.lambda2[j] + step2 / 2) + 0.3,
      fill: colours[s[0]] || "#f00", "data-i1": i, "data-i2": j, "data-index": idx }, map);
    r.addEventListener("mousemove", (ev) => {
      tip.style.display = "block";
      tip.style.left = ev.clientX + 14 + "px";
      tip.style.top = ev.clientY + 14 + "px";
      tip.dataset.index = idx;
      tip.dataset.verdict = s[0];
      tip.dataset.growth = s[1];
      const h = disc.spacing_m, pi = Math.PI;
      tip.textContent =
        D.axes[0] + " = " + g(D.lambda1[i]) + ", " + D.axes[1] + " = " + g(D.lambda2[j]) + "\n" +
        "verdict: " + s[0] + "\n" +
        "growth rate Im omega = " + g(s[1]) + " 1/s\n" +
        "critical k = (" + g(s[2]) + ", " + g(s[3]) + ") rad/m = (" + g(s[2] * h / pi) + ", " +
        g(s[3] * h / pi) + ") pi/h\n" +
        "min Re(mu)/(mu0 V0 |k|^2) = " + g(s[4]);
    });
    r.addEventListener("mouseleave", () => { tip.style.display = "none"; });
    r.addEventListener("click", () => showBranches(i, j));
  }
function segments(list, attrs) {
  for (const s of list) el("line", Object.assign({ x1: x(s[0]), y1: y(s[1]), x2: x(s[2]), y2: y(s[3]),
    "pointer-events": "none" }, attrs), map);
}
segments(D.boundary, { stroke: "#1b5e20", "stroke-width": 3, class: "method-boundary" });
segments(D.exact_boundary, { stroke: "#000", "stroke-width": 2, "stroke-dasharray": "6,4",
  class: "exact-boundary" });
for (let k = 0; k <= 4; ++k) {
  const a = D.lambda1[0] + (D.lambda1[n1 - 1] - D.lambda1[0]) * k / 4;
  const b = D.lambda2[0] + (D.lambda2[n2 - 1] - D.lambda2[0]) * k / 4;
  text(map, x(a), H - M.b + 18, g(a));
  text(map, M.l - 6, y(b) + 4, g(b), "end");
}
text(map, (M.l + W - M.r) / 2, H - 10, D.axes[0]);
text(map, 14, (M.t + H - M.b) / 2, D.axes[1]).setAttribute("transform",
  "rotate(-90 14 " + (M.t + H - M.b) / 2 + ")");

// --- the branches of one state ---
let marker = null;
function showBranches(i, j) {
  let idx = j * n1 + i, note = "";
  if (!(idx in D.branches)) { // the nearest state with branches
    let best = null, bd = Infinity;
    for (const key in D.branches) {
      const k = Number(key), di = (k % n1) - i, dj = Math.floor(k / n1) - j, d = di * di + dj * dj;
      if (d < bd) { bd = d; best = k; }
    }
    if (best === null) { document.getElementById("branch-note").textContent = "no branches"; return; }
    note = "Branches are embedded for the states at stride " + D.branch_stride + " per axis: " +
      "shown is the nearest one to the state clicked.";
    idx = best; i = idx % n1; j = Math.floor(idx / n1);
  }
  const B = D.branches[idx], s = D.states[idx];
  const svg = document.getElementById("branches");
  svg.replaceChildren();
  svg.dataset.index = idx;
  const P = { l: 100, r: 20, t: 20, b: 40 }, w = 580, h = 400;
  const all = B.re1.concat(B.re2, [0]);
  const lo = Math.min(...all), hi = Math.max(...all);
  const X = scale(B.s[0], B.s[B.s.length - 1], P.l, w - P.r), Y = scale(lo, hi, h - P.b, P.t);
  el("line", { x1: P.l, x2: w - P.r, y1: Y(0), y2: Y(0), stroke: "#999" }, svg);
  for (const [s0, name] of D.ticks) {
    el("line", { x1: X(s0), x2: X(s0), y1: P.t, y2: h - P.b, stroke: "#ddd" }, svg);
    text(svg, X(s0), h - P.b + 16, name === "G" ? "\u0393" : name);
  }
  for (let k = 0; k <= 4; ++k) text(svg, P.l - 6, Y(lo + (hi - lo) * k / 4) + 4, g(lo + (hi - lo) * k / 4), "end");
  text(svg, (P.l + w - P.r) / 2, h - 6, "path through the Brillouin zone");
  const line = (v, colour, cls) => el("polyline", { class: cls, fill: "none", stroke: colour, "stroke-width": 2,
    points: B.s.map((s0, k) => X(s0) + "," + Y(v[k])).join(" ") }, svg);
  line(B.re1, "#1f77b4", "branch branch1");
  line(B.re2, "#d62728", "branch branch2");
  const min1 = Math.min(...B.re1), min2 = Math.min(...B.re2), gr = Math.max(...B.growth);
  const set = (id, v) => { const c = document.getElementById(id); c.textContent = g(v); c.dataset.value = v; };
  set("min1", min1); set("min2", min2); set("growth", gr);
  const t = document.getElementById("branch-title");
  t.textContent = "Re \u03c9\u00b2 (rad\u00b2/s\u00b2) along \u0393-X-M-Y-\u0393 at " + D.axes[0] + " = " + g(D.lambda1[i]) +
    ", " + D.axes[1] + " = " + g(D.lambda2[j]) + " (" + s[0] + ")";
  t.dataset.l1 = D.lambda1[i]; t.dataset.l2 = D.lambda2[j];
  document.getElementById("branch-note").textContent = note +
    (note ? " " : "") + "Branch 1 blue, branch 2 red; " + B.s.length + " samples.";
  if (marker) marker.remove();
  marker = el("circle", { cx: x(D.lambda1[i]), cy: y(D.lambda2[j]), r: 5, fill: "none", stroke: "#00f",
    "stroke-width": 2, "pointer-events": "none" }, map);
}
</script></body></html>
)HTML";

} // namespace

std::string report_page(const nlohmann::json& data) {
  std::string json = data.dump();
  // "</" would end the script element early
  for (std::size_t p = json.find("</"); p != std::string::npos; p = json.find("</", p + 2))
    json.replace(p, 2, "<\\/");
  return head + json + tail;
}

} // namespace mfstab::cli
