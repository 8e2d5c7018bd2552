// Plots of log.csv with uPlot: each quantity against its reference, tolerance bands from
// X_min/X_max, phases shaded, markers at the summary's singular instants, a time marker linked
// to the replay slider. Grouping rules are in docs/report.md ("Plots").
import uPlot from 'uplot';
import 'uplot/dist/uPlot.min.css';
import { formatNumber } from './summary.js';

const PALETTE = ['#0969da', '#cf222e', '#1a7f37', '#8250df', '#bf8700', '#1b7c83', '#e16f24', '#6e7781'];
const PHASE_FILLS = ['rgba(9,105,218,0.06)', 'rgba(191,135,0,0.08)', 'rgba(26,127,55,0.07)', 'rgba(130,80,223,0.07)'];
const REF_SUFFIXES = ['_ref', '_designed', '_des'];
const MIN_SUFFIX = '_min';
const MAX_SUFFIX = '_max';

/** {section, stem, group, role} of a column name. */
export function classifyColumn(name, bounds = true) {
  let section = '';
  let rest = name;
  const sep = rest.search(/[./:]/);
  if (sep > 0) {
    section = rest.slice(0, sep);
    rest = rest.slice(sep + 1);
  }
  let role = 'value';
  let stem = rest;
  for (const s of REF_SUFFIXES) {
    if (stem.endsWith(s) && stem.length > s.length) { role = 'ref'; stem = stem.slice(0, -s.length); break; }
  }
  if (bounds && role === 'value' && stem.endsWith(MIN_SUFFIX) && stem.length > 4) { role = 'min'; stem = stem.slice(0, -4); }
  if (bounds && role === 'value' && stem.endsWith(MAX_SUFFIX) && stem.length > 4) { role = 'max'; stem = stem.slice(0, -4); }
  // The components of a vector quantity share a plot: q1, q2 → q; tau1_scaled → tau_scaled.
  // An index is a word of digits (q_1) or digits ending a word (q1, sigma_A2).
  const group = stem.split('_')
    .map((tok) => tok.replace(/^([A-Za-z]+)\d+$/, '$1'))
    .filter((tok, i) => i === 0 || !/^\d+$/.test(tok))
    .join('_');
  return { section, stem, group, role };
}

/** Tick labels that stay distinct for small values (uPlot's default rounds 1e-4 to 0). */
function formatTick(v) {
  if (v === 0) return '0';
  const a = Math.abs(v);
  if (a < 1e-3 || a >= 1e6) return v.toExponential(1);
  return String(Number(v.toPrecision(4)));
}

function phaseIntervals(t, phase) {
  if (!phase) return [];
  const out = [];
  let start = 0;
  for (let i = 1; i <= t.length; ++i) {
    if (i === t.length || phase[i] !== phase[start]) {
      if (phase[start] !== '') out.push({ name: phase[start], t0: t[start], t1: t[Math.min(i, t.length - 1)] });
      start = i;
    }
  }
  return out;
}

/** Singular instants and other events from the summary, as {t, label}. */
export function summaryEvents(summary) {
  const out = [];
  if (!summary) return out;
  if (Array.isArray(summary.singularities)) {
    for (const s of summary.singularities) if (s && typeof s.t === 'number') out.push({ t: s.t, label: s.kind || 'singular' });
  }
  const u = summary.unavoidable_singularity;
  if (u && typeof u.t === 'number') out.push({ t: u.t, label: 'unavoidable' });
  if (Array.isArray(summary.events)) {
    for (const e of summary.events) if (e && typeof e.t === 'number') out.push({ t: e.t, label: e.name || e.kind || 'event' });
  }
  // Injected faults (hybrid runs): a solid line when injected, a dashed one when detected.
  if (Array.isArray(summary.faults)) {
    for (const f of summary.faults) {
      if (!f || typeof f.at !== 'number') continue;
      out.push({ t: f.at, label: f.type || 'fault', fault: 'injected' });
      if (typeof f.detected_at === 'number') out.push({ t: f.detected_at, label: `${f.type} detected: ${f.response}`, fault: 'detected' });
    }
  }
  return out;
}

/** Groups the numeric columns into plots: [{section, title, members: [{name, role, stem}]}]. */
export function groupColumns(log, time_name) {
  const groups = new Map();
  const names = new Set(log.columns);
  for (const name of log.columns) {
    if (name === time_name || !(name in log.numeric)) continue;
    let c = classifyColumn(name);
    // X_min / X_max are bounds only next to a column X (max_sigma_min alone is a quantity).
    if ((c.role === 'min' || c.role === 'max') && !names.has(name.slice(0, -4))) {
      c = classifyColumn(name, false);
    }
    const key = `${c.section}\u0000${c.group}`;
    if (!groups.has(key)) groups.set(key, { section: c.section, title: c.group, members: [] });
    groups.get(key).members.push({ name, role: c.role, stem: c.stem });
  }
  // A group of only references or bounds (no measured value) still gets plotted.
  return [...groups.values()];
}

function makeSeries(group, log) {
  const stems = [...new Set(group.members.map((m) => m.stem))];
  const colour = (stem) => PALETTE[stems.indexOf(stem) % PALETTE.length];
  const series = [{ label: 't (s)', value: (u, v) => (v === null ? '–' : v.toFixed(3)) }];
  const data = [];
  const bands = [];
  const order = { value: 0, ref: 1, max: 2, min: 3 };
  const members = [...group.members].sort((a, b) => stems.indexOf(a.stem) - stems.indexOf(b.stem) || order[a.role] - order[b.role]);
  const index_of = new Map();
  for (const m of members) {
    const col = colour(m.stem);
    const s = { label: m.name, stroke: col, width: m.role === 'value' ? 1.5 : 1, spanGaps: false, points: { show: false },
      value: (u, v) => formatNumber(v) };
    if (m.role === 'ref') s.dash = [6, 4];
    if (m.role === 'min' || m.role === 'max') { s.dash = [2, 3]; s.width = 1; s.stroke = col + '99'; }
    series.push(s);
    data.push(log.numeric[m.name]);
    index_of.set(`${m.stem}:${m.role}`, series.length - 1);
  }
  for (const stem of stems) {
    const hi = index_of.get(`${stem}:max`);
    const lo = index_of.get(`${stem}:min`);
    if (hi !== undefined && lo !== undefined) bands.push({ series: [hi, lo], fill: colour(stem) + '22' });
  }
  return { series, data, bands };
}

/** Builds all plots of log.csv and the run's other CSV files; returns a controller. */
export function renderPlots(container, data) {
  container.replaceChildren();
  const plots = [];
  const state = { t: null };
  let main = { range: null, phases: [], events: [] };
  if (!data.log || data.log.rows === 0) {
    container.append(Object.assign(document.createElement('p'), { className: 'note', textContent: 'no log.csv in this run' }));
  } else {
    main = renderLog(container, data.log, data.summary, '', plots);
  }
  const ranges = main.range ? [main.range] : [];
  for (const extra of data.extra_logs || []) {
    if (!extra.log || extra.log.rows === 0) continue;
    const r = renderLog(container, extra.log, null, extra.name, plots);
    if (r.range) ranges.push(r.range);
  }
  const width = (box) => Math.max(300, (box.clientWidth || 560) - 10);
  const setTime = (time) => {
    state.t = time;
    for (const p of plots) {
      const left = p.u.valToPos(time, 'x');
      const visible = Number.isFinite(left) && left >= 0 && left <= p.u.over.clientWidth;
      p.marker.style.display = visible ? 'block' : 'none';
      if (visible) p.marker.style.left = `${left}px`;
      p.marker.dataset.left = String(left);
      p.u.setCursor({ left: visible ? left : -10, top: visible ? p.u.over.clientHeight / 2 : -10 }, false);
    }
  };
  window.addEventListener('resize', () => {
    for (const p of plots) p.u.setSize({ width: width(p.box), height: 220 });
    if (state.t !== null) setTime(state.t);
  });
  const range = ranges.length ? { t0: Math.min(...ranges.map((r) => r.t0)), t1: Math.max(...ranges.map((r) => r.t1)) } : null;
  return { plots, setTime, range, phases: main.phases, events: main.events };
}

/** The plots of one CSV file (`file`: '' for log.csv, else its name as a section heading). */
function renderLog(container, log, summary, file, plots) {
  const time_name = 't' in log.numeric ? 't' : log.columns[0];
  let t = log.numeric[time_name];
  let x_label = 't (s)';
  let monotone = !!t;
  if (t) for (let i = 1; i < t.length; ++i) if (!(t[i] >= t[i - 1])) { monotone = false; break; }
  if (!monotone) {
    t = Array.from({ length: log.rows }, (_, i) => i);
    x_label = 'row';
  }
  const phases = phaseIntervals(t, log.text.phase || null);
  const events = summaryEvents(summary).filter(() => monotone);
  const groups = groupColumns(log, time_name);
  let last_section = null;
  const width = (box) => Math.max(300, (box.clientWidth || 560) - 10);

  for (const group of groups) {
    const heading = [file, group.section].filter(Boolean).join(': ');
    if (heading !== last_section && heading !== '') {
      const h = document.createElement('h3');
      h.className = 'plot-section';
      h.textContent = heading;
      container.append(h);
    }
    last_section = heading;
    const box = document.createElement('div');
    box.className = 'plot';
    box.dataset.title = `${file ? file + ': ' : ''}${group.section ? group.section + '.' : ''}${group.title}`;
    const title = document.createElement('div');
    title.className = 'plot-title';
    title.textContent = box.dataset.title;
    box.append(title);
    container.append(box);

    const { series, data: ys, bands } = makeSeries(group, log);
    series[0].label = x_label;
    const opts = {
      width: width(box),
      height: 220,
      series,
      bands,
      scales: { x: { time: false } },
      axes: [{ label: x_label, size: 36 }, { size: 70, values: (u, splits) => splits.map(formatTick) }],
      cursor: { y: false, sync: { key: 'taskframe', setSeries: false }, drag: { x: true, y: false } },
      legend: { live: true },
      hooks: {
        drawClear: [
          (u) => {
            const ctx = u.ctx;
            const { top, height } = u.bbox;
            ctx.save();
            phases.forEach((p, i) => {
              const x0 = u.valToPos(p.t0, 'x', true);
              const x1 = u.valToPos(p.t1, 'x', true);
              ctx.fillStyle = PHASE_FILLS[i % PHASE_FILLS.length];
              ctx.fillRect(x0, top, x1 - x0, height);
              ctx.fillStyle = '#57606a';
              ctx.font = `${11 * devicePixelRatio}px system-ui, sans-serif`;
              if (x1 - x0 > 30 * devicePixelRatio) ctx.fillText(p.name, x0 + 3 * devicePixelRatio, top + 12 * devicePixelRatio);
            });
            ctx.restore();
          },
        ],
        draw: [
          (u) => {
            if (!events.length) return;
            const ctx = u.ctx;
            const { top, height } = u.bbox;
            ctx.save();
            ctx.strokeStyle = '#cf222e';
            ctx.setLineDash([4 * devicePixelRatio, 3 * devicePixelRatio]);
            ctx.lineWidth = devicePixelRatio;
            for (const e of events) {
              const x = u.valToPos(e.t, 'x', true);
              ctx.strokeStyle = e.fault ? '#8250df' : '#cf222e';
              ctx.setLineDash(e.fault === 'injected' ? [] : [4 * devicePixelRatio, 3 * devicePixelRatio]);
              ctx.beginPath();
              ctx.moveTo(x, top);
              ctx.lineTo(x, top + height);
              ctx.stroke();
              if (e.fault === 'injected') {
                ctx.fillStyle = '#8250df';
                ctx.font = `${11 * devicePixelRatio}px system-ui, sans-serif`;
                ctx.fillText(e.label, x + 3 * devicePixelRatio, top + 26 * devicePixelRatio);
              }
            }
            ctx.restore();
          },
        ],
      },
    };
    const u = new uPlot(opts, [t, ...ys], box);
    const marker = document.createElement('div');
    marker.className = 'tf-time-marker';
    marker.style.cssText = 'position:absolute;top:0;bottom:0;width:0;border-left:2px solid #bf8700;pointer-events:none;display:none;';
    u.over.append(marker);
    const points = ys.reduce((n, y) => n + y.filter((v) => v !== null && Number.isFinite(v)).length, 0);
    plots.push({ u, marker, title: box.dataset.title, series: ys.length, points, box });
  }

  const range = monotone && t.length ? { t0: t[0], t1: t[t.length - 1] } : null;
  return { range, phases, events };
}
