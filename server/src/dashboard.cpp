#include "dashboard.hpp"

namespace coopsim::server {

namespace {

// Element ids (#run-title, #steps, #ap50, #ap70, #kbpm, #status, #buckets, #run-build)
// are what the headless-browser test reads: keep them stable.
const char* kPage = R"html(<!doctype html>
<html lang="en"><head><meta charset="utf-8"><title>coopsim server</title>
<style>
body{font:14px/1.4 system-ui,sans-serif;margin:0;background:#14161a;color:#dde}
header{padding:10px 18px;background:#1e2128;display:flex;gap:24px;align-items:baseline}
h1{font-size:18px;margin:0} .muted{color:#889}
main{display:grid;grid-template-columns:1fr 420px;gap:14px;padding:14px}
.card{background:#1e2128;border-radius:6px;padding:10px}
.kpis{display:flex;gap:18px;flex-wrap:wrap} .kpi b{display:block;font-size:20px;color:#fff}
canvas{width:100%;height:150px;display:block} img{width:400px;height:400px;background:#000}
table{border-collapse:collapse;width:100%;font-size:12px} td,th{padding:2px 6px;text-align:right}
th{color:#99a;border-bottom:1px solid #333} td:first-child,th:first-child{text-align:left}
select{background:#2a2e36;color:#dde;border:1px solid #444}
</style></head><body>
<header><h1>coopsim</h1><span id="run-title" class="muted">no run yet</span>
<span>status <b id="status">-</b></span><select id="run-select"></select>
<span id="run-build" class="muted"></span><a href="/bench" style="color:#9bf">benchmark nights</a></header>
<main><section>
<div class="card kpis">
<div class="kpi">steps<b id="steps">0</b></div><div class="kpi">AP@0.5<b id="ap50">-</b></div>
<div class="kpi">AP@0.7<b id="ap70">-</b></div><div class="kpi">KB/message<b id="kbpm">-</b></div>
<div class="kpi">RTF<b id="rtf">-</b></div><div class="kpi">partners<b id="partners">-</b></div>
<div class="kpi">collisions<b id="collisions">-</b></div></div>
<div class="card"><div class="muted">AP@0.5 (green), AP@0.7 (blue)</div><canvas id="c-ap"></canvas></div>
<div class="card"><div class="muted">KB per message</div><canvas id="c-kb"></canvas></div>
<div class="card"><div class="muted">real-time factor (orange), partners heard (violet)</div><canvas id="c-rtf"></canvas></div>
<div class="card"><div class="muted">per connectivity condition</div><table id="buckets"></table></div>
</section><aside class="card"><div class="muted">latest BEV frame: GT green, predicted red</div>
<img id="frame" alt="latest BEV frame"></aside></main>
<script>
const $ = id => document.getElementById(id);
let runId = new URLSearchParams(location.search).get('run');
let cache = {run: null, rows: []};
const fmt = (v, d) => (v === null || v === undefined) ? '-' : Number(v).toFixed(d);
async function get(url) { const r = await fetch(url, {cache: 'no-store'}); if (!r.ok) throw new Error(url + ' ' + r.status); return r.json(); }
function chart(canvas, series) {
  const w = canvas.width = canvas.clientWidth, h = canvas.height = canvas.clientHeight;
  const g = canvas.getContext('2d'); g.clearRect(0, 0, w, h);
  let n = 0, hi = 0;
  for (const s of series) { n = Math.max(n, s.v.length); for (const v of s.v) hi = Math.max(hi, v); }
  hi = hi > 0 ? hi * 1.1 : 1;
  g.strokeStyle = '#333'; g.fillStyle = '#889'; g.font = '11px sans-serif';
  for (let k = 0; k <= 4; ++k) { const y = h - 14 - k * (h - 24) / 4; g.beginPath(); g.moveTo(36, y); g.lineTo(w, y); g.stroke(); g.fillText((hi * k / 4).toFixed(2), 2, y + 4); }
  for (const s of series) {
    g.strokeStyle = s.c; g.lineWidth = 2; g.beginPath();
    s.v.forEach((v, i) => { const x = 36 + (w - 40) * (n > 1 ? i / (n - 1) : 0), y = h - 14 - (h - 24) * v / hi; i ? g.lineTo(x, y) : g.moveTo(x, y); });
    g.stroke();
  }
}
// Stored strings (scenario, method, bucket labels) come from clients: they only ever
// reach the page as text nodes (el() sets textContent), never as markup.
function el(tag, text) { const e = document.createElement(tag); if (text !== undefined) e.textContent = String(text); return e; }
function row(tag, cells) { const tr = el('tr'); for (const c of cells) tr.appendChild(el(tag, c)); return tr; }
function table(tables) {
  const rows = [row('th', ['condition', 'CAV-steps', 'AP@0.5', 'AP@0.7', 'IoU veh', 'KB/msg', 'partners', 'drops'])];
  for (const dim of Object.keys(tables).sort()) for (const b of tables[dim])
    rows.push(row('td', [`${dim} ${b.label}`, b.cav_steps, fmt(b.ap50, 3), fmt(b.ap70, 3), fmt(b.iou_vehicle, 3), fmt(b.bytes_per_message / 1000, 2), fmt(b.partners_mean, 2), b.drops]));
  $('buckets').replaceChildren(...rows);
}
async function refresh() {
  try {
    const list = (await get('/api/runs')).runs;
    $('run-select').replaceChildren(...list.map(r => { const o = el('option', `run ${r.id} ${r.method}`); o.value = r.id; return o; }));
    if (!list.length) return;
    if (runId === null) runId = String(list[0].id);
    $('run-select').value = runId;
    const run = await get('/api/runs/' + runId);
    $('run-title').textContent = `run ${run.id} · ${run.scenario} · ${run.method}`;
    $('status').textContent = run.status + (run.live ? ' (live)' : '');
    const mc = run.machine || {};
    $('run-build').textContent = `commit ${(run.git_commit || '?').slice(0, 12)} · ` +
      (run.machine ? `${mc.cpu_model}, ${mc.cores} cores, ${mc.hostname}` : 'machine not recorded');
    $('steps').textContent = run.steps;
    // Only the new rows: a long run is not re-sent every second.
    if (cache.run !== runId) cache = {run: runId, rows: []};
    const from = cache.rows.length ? cache.rows[cache.rows.length - 1].step + 1 : 0;
    cache.rows = cache.rows.concat((await get('/api/runs/' + runId + '/metrics?from=' + from)).metrics);
    const m = cache.rows;
    if (m.length) {
      const last = m[m.length - 1];
      $('ap50').textContent = fmt(last.ap50, 3); $('ap70').textContent = fmt(last.ap70, 3);
      $('kbpm').textContent = fmt(last.kb_per_message, 2); $('rtf').textContent = fmt(last.rtf, 2);
      $('partners').textContent = fmt(last.partners_mean, 2);
      $('collisions').textContent = m.reduce((a, r) => a + r.collisions, 0);
      chart($('c-ap'), [{v: m.map(r => r.ap50), c: '#4c4'}, {v: m.map(r => r.ap70), c: '#48f'}]);
      chart($('c-kb'), [{v: m.map(r => r.kb_per_message), c: '#ddd'}]);
      chart($('c-rtf'), [{v: m.map(r => r.rtf), c: '#f93'}, {v: m.map(r => r.partners_mean), c: '#a7f'}]);
      $('frame').src = '/api/runs/' + runId + '/frame.png?step=' + last.step;
    }
    table((await get('/api/runs/' + runId + '/buckets')).buckets);
  } catch (e) { $('status').textContent = 'error: ' + e.message; }
}
$('run-select').onchange = e => { runId = e.target.value; refresh(); };
refresh(); setInterval(refresh, 1000);
</script></body></html>
)html";

}  // namespace

const std::string& dashboard_html() {
  static const std::string page = kPage;
  return page;
}

}  // namespace coopsim::server
