// The summary table and the expectations, each shown as met or not (docs/report.md).

const STATUS_KEYS = ['ok', 'met', 'holds', 'condition_holds', 'feasible', 'passed'];

export function formatNumber(v) {
  if (v === null || v === undefined) return '–';
  if (typeof v !== 'number') return String(v);
  if (v === 0) return '0';
  const a = Math.abs(v);
  if (a >= 1e-3 && a < 1e6) return Number(v.toPrecision(6)).toString();
  return v.toExponential(4);
}

function el(tag, attrs = {}, ...children) {
  const e = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs)) {
    if (k === 'class') e.className = v;
    else e.setAttribute(k, v);
  }
  for (const c of children) e.append(c instanceof Node ? c : document.createTextNode(String(c)));
  return e;
}

function badge(ok) {
  return el('span', { class: `badge ${ok ? 'ok' : 'fail'}` }, ok ? 'met' : 'FAILED');
}

/** Every object in the summary with a boolean status key, with its path: the expectations. */
export function collectExpectations(summary) {
  const found = [];
  const walk = (value, path) => {
    if (Array.isArray(value)) {
      value.forEach((v, i) => walk(v, `${path}[${(v && typeof v === 'object' && (v.name || v.quantity)) || i}]`));
      return;
    }
    if (!value || typeof value !== 'object') return;
    for (const key of STATUS_KEYS) {
      if (typeof value[key] === 'boolean' && path !== '') {
        found.push({ path, key, ok: value[key], value });
        break;
      }
    }
    for (const [k, v] of Object.entries(value)) {
      if (v && typeof v === 'object') walk(v, path ? `${path}.${k}` : k);
    }
  };
  walk(summary, '');
  return found;
}

/** 'ok' | 'fail' | 'unknown', from the exit code, summary.ok and the expectations. */
export function overallStatus(summary, meta, expectations) {
  if (typeof meta.exit_code === 'number' && meta.exit_code !== 0) return 'fail';
  if (summary && summary.ok === false) return 'fail';
  if (expectations.some((e) => !e.ok)) return 'fail';
  if (summary && summary.ok === true) return 'ok';
  if (meta.exit_code === 0) return 'ok';
  return 'unknown';
}

function renderValue(value, depth) {
  if (value === null || typeof value !== 'object') {
    if (typeof value === 'boolean') return el('span', {}, String(value));
    return document.createTextNode(formatNumber(value));
  }
  if (Array.isArray(value)) {
    if (value.every((v) => v === null || typeof v !== 'object')) {
      return document.createTextNode(`[${value.map(formatNumber).join(', ')}]`);
    }
    if (value.every((v) => Array.isArray(v) && v.every((x) => typeof x !== 'object' || x === null))) {
      const t = el('table');
      for (const row of value) t.append(el('tr', {}, ...row.map((x) => el('td', { class: 'num' }, formatNumber(x)))));
      return t;
    }
    const flat = (v) => v && typeof v === 'object' && !Array.isArray(v) &&
      Object.values(v).every((x) => x === null || typeof x !== 'object' || (Array.isArray(x) && x.every((y) => typeof y !== 'object')));
    if (value.every(flat)) {
      // A list of records (phases, expectations, singularities): one row each.
      const keys = [...new Set(value.flatMap((v) => Object.keys(v)))];
      const t = el('table', {}, el('tr', {}, ...keys.map((k) => el('th', {}, k))));
      for (const v of value) {
        const status = STATUS_KEYS.find((k) => typeof v[k] === 'boolean');
        const cells = keys.map((k) => {
          const td = el('td', { class: typeof v[k] === 'number' ? 'num' : '' }, renderValue(v[k], depth + 1));
          if (k === status) td.append(' ', badge(v[k]));
          return td;
        });
        t.append(el('tr', status ? { class: v[status] ? 'ok' : 'fail' } : {}, ...cells));
      }
      return t;
    }
    const t = el('table');
    value.forEach((v, i) => t.append(el('tr', {}, el('th', {}, String(i)), el('td', {}, renderValue(v, depth + 1)))));
    return t;
  }
  return renderObject(value, depth + 1);
}

function renderObject(obj, depth) {
  const t = el('table');
  for (const [k, v] of Object.entries(obj)) {
    const status = STATUS_KEYS.includes(k) && typeof v === 'boolean';
    const td = el('td', { class: typeof v === 'number' ? 'num' : '' }, renderValue(v, depth));
    if (status) td.append(' ', badge(v));
    const tr = el('tr', {}, el('th', {}, k), td);
    if (v && typeof v === 'object' && !Array.isArray(v)) {
      for (const key of STATUS_KEYS) {
        if (typeof v[key] === 'boolean') { tr.className = v[key] ? 'ok' : 'fail'; break; }
      }
    }
    t.append(tr);
  }
  return t;
}

export function renderSummary(data) {
  const { summary, meta } = data;
  const expectations = summary ? collectExpectations(summary) : [];
  const status = overallStatus(summary, meta, expectations);
  const status_el = document.getElementById('status');
  status_el.className = `status ${status === 'ok' ? 'ok' : status === 'fail' ? 'fail' : ''}`;
  const checked = expectations.length > 0 || (summary && typeof summary.ok === 'boolean');
  status_el.textContent = status === 'fail' ? 'FAILED'
    : status === 'ok' ? (checked ? 'all expectations met' : 'finished (exit 0), no expectations') : 'no expectations';
  if (typeof meta.exit_code === 'number') status_el.title = `exit code ${meta.exit_code}`;
  document.body.dataset.status = status;

  const name = (summary && (summary.name || summary.task)) || meta.name || '';
  const kind = (summary && summary.kind) || meta.kind || '';
  document.getElementById('title').textContent = `taskframe run report${name ? ': ' + name : ''}${kind ? ` (${kind})` : ''}`;
  document.title = `${name || 'run'} – taskframe report`;

  const exp_div = document.getElementById('expectations');
  exp_div.replaceChildren();
  if (expectations.length) {
    const t = el('table', { id: 'expectation-table' }, el('tr', {}, el('th', {}, 'expectation'), el('th', {}, 'status'), el('th', {}, 'values')));
    for (const e of expectations) {
      const values = Object.entries(e.value)
        .filter(([k, v]) => k !== e.key && (v === null || typeof v !== 'object'))
        .map(([k, v]) => `${k} = ${formatNumber(v)}`)
        .join(', ');
      t.append(el('tr', { class: e.ok ? 'ok' : 'fail' }, el('td', {}, e.path), el('td', {}, badge(e.ok)), el('td', {}, values)));
    }
    exp_div.append(t);
  }
  if (typeof meta.exit_code === 'number' && meta.exit_code !== 0) {
    const reason = { 1: 'the run finished but an expectation failed', 2: 'bad input', 3: 'the run itself failed' }[meta.exit_code] || '';
    exp_div.append(el('p', { class: 'warning' }, `exit code ${meta.exit_code}${reason ? ': ' + reason : ''}`));
  }

  const sum_div = document.getElementById('summary');
  sum_div.replaceChildren(summary ? renderObject(summary, 0) : el('p', { class: 'note' }, 'no summary.json in this run'));
  return { status, expectations };
}

export function renderFiles(data) {
  const div = document.getElementById('files');
  const { meta, problems } = data;
  const list = el('ul');
  if (meta.dir) list.append(el('li', {}, `run folder: ${meta.dir}`));
  if (meta.log_rows !== undefined) {
    list.append(el('li', {}, `log.csv: ${meta.log_rows} rows, ${meta.log_rows_kept} kept in this page` +
      (meta.log_rows_kept < meta.log_rows ? ' (decimated; phase changes and each column\'s extremes kept)' : '')));
  }
  for (const f of meta.missing || []) list.append(el('li', { class: 'note' }, `${f}: not in this run`));
  for (const p of problems) list.append(el('li', { class: 'warning' }, p));
  if (meta.generated) list.append(el('li', {}, `generated ${meta.generated} by taskframe ${meta.version || ''}`));
  div.replaceChildren(list);
}
