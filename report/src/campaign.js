// The campaign page (taskframe sweep, docs/campaigns.md): counts, failures by reason, the success
// map over every pair of varied parameters, each metric's distribution, and the worst samples
// with links to their own run reports. Plain SVG: no plot library needed for dots and bars.
import { parseCsv } from './data.js';

const SVG = 'http://www.w3.org/2000/svg';
const COLORS = { ok: '#1a7f37', failed: '#cf222e', not_run: '#8c959f' };

function el(tag, attrs = {}, text = null, ns = null) {
  const e = ns ? document.createElementNS(ns, tag) : document.createElement(tag);
  for (const [k, v] of Object.entries(attrs)) e.setAttribute(k, v);
  if (text !== null) e.textContent = text;
  return e;
}

function fmt(v) {
  if (v === null || v === undefined || Number.isNaN(v)) return '';
  const a = Math.abs(v);
  return a !== 0 && (a < 1e-3 || a >= 1e5) ? v.toExponential(2) : String(Number(v.toPrecision(4)));
}

/** A parameter's axis: numeric (linear or log) or categorical (its words in order). */
function axisOf(name, log) {
  const numeric = log.numeric[name];
  if (numeric) {
    const vals = numeric.filter((v) => v !== null);
    const lo = Math.min(...vals);
    const hi = Math.max(...vals);
    const logScale = lo > 0 && hi / lo > 20;
    const f = logScale ? Math.log10 : (x) => x;
    const a = f(lo);
    const b = f(hi) === a ? a + 1 : f(hi);
    return { name, kind: logScale ? 'log' : 'linear', lo, hi,
      pos: (i) => (numeric[i] === null ? null : (f(numeric[i]) - a) / (b - a)), ticks: [fmt(lo), fmt(hi)] };
  }
  const words = [...new Set(log.text[name])];
  return { name, kind: 'words', words,
    pos: (i) => (words.length === 1 ? 0.5 : words.indexOf(log.text[name][i]) / (words.length - 1)),
    ticks: [words[0], words[words.length - 1]] };
}

function outcome(log, i) {
  const exit = log.numeric.exit ? log.numeric.exit[i] : null;
  if (exit === null || exit === undefined) return 'not_run';
  return exit === 0 ? 'ok' : 'failed';
}

/** One scatter of parameter `ax` against `ay`, a dot per sample coloured by its outcome. */
function scatter(log, ax, ay, onPick) {
  const W = 280, H = 230, L = 44, B = 34, R = 10, T = 10;
  const svg = el('svg', { width: W, height: H, class: 'map' }, null, SVG);
  svg.append(el('rect', { x: L, y: T, width: W - L - R, height: H - T - B, fill: '#fafbfc', stroke: '#d0d7de' }, null, SVG));
  const order = [...Array(log.rows).keys()].sort((a, b) => (outcome(log, a) === 'failed') - (outcome(log, b) === 'failed'));
  for (const i of order) {
    const px = ax.pos(i), py = ay.pos(i);
    if (px === null || py === null) continue;
    const kind = outcome(log, i);
    const dot = el('circle', { cx: L + 4 + px * (W - L - R - 8), cy: H - B - 4 - py * (H - T - B - 8),
      r: kind === 'failed' ? 3.5 : 2.5, fill: COLORS[kind], 'fill-opacity': 0.8 }, null, SVG);
    dot.append(el('title', {}, `sample ${log.numeric.sample[i]}: ${ax.name} = ${cell(log, ax.name, i)}, ` +
      `${ay.name} = ${cell(log, ay.name, i)} (${kind.replace('_', ' ')})`, SVG));
    dot.addEventListener('click', () => onPick(i));
    svg.append(dot);
  }
  const label = (x, y, text, anchor = 'middle', rotate = false) => {
    const t = el('text', { x, y, 'font-size': 10, 'text-anchor': anchor, fill: '#57606a' }, text, SVG);
    if (rotate) t.setAttribute('transform', `rotate(-90 ${x} ${y})`);
    svg.append(t);
  };
  label(L, H - B + 12, ax.ticks[0], 'start');
  label(W - R, H - B + 12, ax.ticks[1], 'end');
  label((L + W - R) / 2, H - 6, ax.name + (ax.kind === 'log' ? ' (log)' : ''));
  label(L - 4, H - B, ay.ticks[0], 'end');
  label(L - 4, T + 8, ay.ticks[1], 'end');
  label(12, (T + H - B) / 2, ay.name + (ay.kind === 'log' ? ' (log)' : ''), 'middle', true);
  return svg;
}

function cell(log, name, i) {
  if (log.numeric[name]) return log.numeric[name][i] === null ? '' : String(log.numeric[name][i]);
  return log.text[name] ? log.text[name][i] : '';
}

/** A histogram of one metric over the samples that have it, failed samples stacked in red. */
function histogram(log, name) {
  const W = 250, H = 120, L = 6, B = 26, T = 16;
  const v = log.numeric[name];
  const idx = [...Array(log.rows).keys()].filter((i) => v[i] !== null);
  const lo = Math.min(...idx.map((i) => v[i]));
  const hi = Math.max(...idx.map((i) => v[i]));
  const bins = 20;
  const ok = new Array(bins).fill(0), bad = new Array(bins).fill(0);
  for (const i of idx) {
    const k = hi > lo ? Math.min(bins - 1, Math.floor(((v[i] - lo) / (hi - lo)) * bins)) : 0;
    (outcome(log, i) === 'ok' ? ok : bad)[k] += 1;
  }
  const top = Math.max(...ok.map((c, k) => c + bad[k]), 1);
  const svg = el('svg', { width: W, height: H, class: 'hist' }, null, SVG);
  svg.append(el('text', { x: L, y: 11, 'font-size': 11, 'font-weight': 600 }, name, SVG));
  const bw = (W - 2 * L) / bins;
  for (let k = 0; k < bins; ++k) {
    const h1 = (ok[k] / top) * (H - T - B), h2 = (bad[k] / top) * (H - T - B);
    svg.append(el('rect', { x: L + k * bw, y: H - B - h1, width: bw - 1, height: h1, fill: '#0969da' }, null, SVG));
    svg.append(el('rect', { x: L + k * bw, y: H - B - h1 - h2, width: bw - 1, height: h2, fill: COLORS.failed }, null, SVG));
  }
  svg.append(el('text', { x: L, y: H - B + 12, 'font-size': 10, fill: '#57606a' }, fmt(lo), SVG));
  svg.append(el('text', { x: W - L, y: H - B + 12, 'font-size': 10, fill: '#57606a', 'text-anchor': 'end' }, fmt(hi), SVG));
  svg.append(el('text', { x: W / 2, y: H - 4, 'font-size': 10, fill: '#57606a', 'text-anchor': 'middle' },
    `${idx.length} samples`, SVG));
  return svg;
}

function table(headers, rows) {
  const t = el('table');
  const head = el('tr');
  for (const h of headers) head.append(el('th', {}, h));
  t.append(head);
  for (const r of rows) t.append(r);
  return t;
}

export function renderCampaign(data) {
  const summary = data.summary || {};
  const meta = data.meta || {};
  const log = data.results;
  document.title = `taskframe campaign: ${summary.name || ''}`;
  document.getElementById('title').textContent = `taskframe campaign: ${summary.name || ''}`;
  for (const id of ['summary-section', 'timebar-section', 'replay-section', 'plots-section', 'files-section']) {
    const s = document.getElementById(id);
    if (s) s.hidden = true;
  }
  const main = document.querySelector('main');
  const status = document.getElementById('status');
  const all_ok = summary.samples > 0 && summary.ok === summary.samples;
  status.textContent = `${summary.ok ?? 0} of ${summary.samples ?? 0} samples ok`;
  status.className = `status ${all_ok ? 'ok' : 'fail'}`;

  const counts = el('section', { id: 'campaign-counts' });
  counts.append(el('h2', {}, 'Campaign'));
  const line = (k, v) => { const r = el('tr'); r.append(el('th', {}, k), el('td', {}, String(v))); return r; };
  counts.append(table([], [
    line('base', summary.base || ''), line('design', summary.design || ''),
    line('samples', summary.samples ?? ''), line('ok', summary.ok ?? ''), line('failed', summary.failed ?? ''),
    line('not run', summary.not_run ?? ''), line('wall time', `${fmt(summary.wall_time_s)} s`),
    line('time in samples', `${fmt(summary.sample_time_s)} s`),
  ]));
  if ((summary.failures_by_reason || []).length) {
    counts.append(el('h3', {}, 'Failures by reason (numbers shown as #)'));
    counts.append(table(['count', 'reason', 'samples'], summary.failures_by_reason.map((f) => {
      const r = el('tr', { class: 'fail' });
      r.append(el('td', { class: 'num' }, String(f.count)), el('td', {}, f.reason), el('td', {}, f.samples.join(', ')));
      return r;
    })));
  }
  main.append(counts);
  if (!log) {
    main.append(el('p', { class: 'warning' }, 'results.csv is missing: run taskframe sweep collect DIR'));
    window.taskframeReport = { campaign: true, problems: data.problems };
    return;
  }

  const parameters = summary.parameters || [];
  const reports = new Set(meta.reports || []);
  const detail = el('div', { id: 'campaign-pick', class: 'note' }, 'Click a dot to see its sample.');
  const pick = (i) => {
    const n = log.numeric.sample[i];
    const pad = String(n).padStart(4, '0');
    detail.replaceChildren(el('span', {}, `sample ${n} (${outcome(log, i).replace('_', ' ')}): ` +
      parameters.map((p) => `${p} = ${cell(log, p, i)}`).join(', ') + (log.text.reason && log.text.reason[i] ? ` — ${log.text.reason[i]}` : '') + ' '));
    if (reports.has(n)) detail.append(el('a', { href: `samples/${pad}/report.html` }, 'run report'));
  };
  const map = el('section', { id: 'campaign-map' });
  map.append(el('h2', {}, 'Success map'));
  map.append(el('p', { class: 'note' }, 'Each dot is a sample: green met every expectation, red did not, grey did not run.'));
  const grid = el('div', { class: 'maps' });
  const axes = parameters.map((p) => axisOf(p, log));
  if (axes.length === 1) {
    const index = { name: 'sample', kind: 'linear', pos: (i) => i / Math.max(1, log.rows - 1), ticks: ['1', String(log.rows)] };
    grid.append(scatter(log, axes[0], index, pick));
  }
  for (let a = 0; a < axes.length; ++a) {
    for (let b = a + 1; b < axes.length; ++b) grid.append(scatter(log, axes[a], axes[b], pick));
  }
  map.append(grid, detail);
  main.append(map);

  const fixed = new Set(['sample', 'exit', ...parameters]);
  const metrics = log.columns.filter((c) => !fixed.has(c) && log.numeric[c] && log.numeric[c].some((v) => v !== null));
  const dist = el('section', { id: 'campaign-metrics' });
  dist.append(el('h2', {}, 'Metrics'));
  const hists = el('div', { class: 'maps' });
  const constant = [];
  for (const m of metrics) {
    const v = log.numeric[m].filter((x) => x !== null);
    if (Math.min(...v) === Math.max(...v)) constant.push(`${m} = ${fmt(v[0])}`);
    else hists.append(histogram(log, m));
  }
  dist.append(hists);
  if (constant.length) dist.append(el('p', { class: 'note' }, `The same in every sample: ${constant.join(', ')}`));
  main.append(dist);

  // Worst samples: the failed ones first, then by the chosen metric, largest first.
  const worst = el('section', { id: 'campaign-worst' });
  worst.append(el('h2', {}, 'Worst samples'));
  const select = el('select', { id: 'rank-by' });
  for (const m of metrics) select.append(el('option', { value: m }, m));
  const holder = el('div');
  const render = () => {
    const m = select.value;
    const v = log.numeric[m] || [];
    const order = [...Array(log.rows).keys()].sort((a, b) => {
      const fa = outcome(log, a) === 'failed', fb = outcome(log, b) === 'failed';
      if (fa !== fb) return fb - fa;
      return (v[b] ?? -Infinity) - (v[a] ?? -Infinity);
    }).slice(0, 25);
    holder.replaceChildren(table(['sample', ...parameters, 'exit', m, 'reason', 'run'], order.map((i) => {
      const n = log.numeric.sample[i];
      const r = el('tr', { class: outcome(log, i) === 'ok' ? '' : 'fail' });
      r.append(el('td', { class: 'num' }, String(n)));
      for (const p of parameters) r.append(el('td', { class: 'num' }, cell(log, p, i)));
      r.append(el('td', { class: 'num' }, cell(log, 'exit', i)), el('td', { class: 'num' }, fmt(v[i])),
        el('td', {}, log.text.reason ? log.text.reason[i] : ''));
      const link = el('td');
      if (reports.has(n)) link.append(el('a', { href: `samples/${String(n).padStart(4, '0')}/report.html` }, 'report'));
      else link.append(el('code', {}, `taskframe sweep FILE --sample ${n}`));
      r.append(link);
      return r;
    })));
  };
  select.addEventListener('change', render);
  const label = el('label', {}, 'rank by ');
  label.append(select);
  worst.append(label, holder);
  render();
  main.append(worst);

  window.taskframeReport = {
    campaign: true, problems: data.problems, samples: log.rows,
    maps: grid.children.length, histograms: hists.children.length,
    outcomes: [...Array(log.rows).keys()].map((i) => outcome(log, i)),
  };
}

/** The results block, when the page is a campaign's. */
export function loadCampaignResults(problems) {
  const el_ = document.getElementById('tf-results');
  if (!el_) return null;
  try {
    return parseCsv(el_.textContent);
  } catch (e) {
    problems.push(`results.csv: ${e.message}`);
    return null;
  }
}
