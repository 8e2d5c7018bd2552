// Reads the run's data that `taskframe report` inlined into the page (docs/report.md).

/** Text of an inlined <script> block, or null when the run had no such file. */
function blockText(id) {
  const el = document.getElementById(id);
  if (!el) return null;
  // The writer escapes "</" as "<\/" so that the block cannot close early; JSON reads that
  // escape natively, the CSV needs it undone.
  return el.textContent;
}

function parseJson(id, problems) {
  const text = blockText(id);
  if (text === null || text.trim() === '') return null;
  try {
    return JSON.parse(text);
  } catch (e) {
    problems.push(`${id.replace('tf-', '')}: not valid JSON (${e.message})`);
    return null;
  }
}

/** Splits one CSV line (RFC 4180 quotes allowed). */
function splitCsvLine(line) {
  if (!line.includes('"')) return line.split(',');
  const out = [];
  let cur = '';
  let quoted = false;
  for (let i = 0; i < line.length; ++i) {
    const c = line[i];
    if (quoted) {
      if (c === '"' && line[i + 1] === '"') { cur += '"'; ++i; }
      else if (c === '"') quoted = false;
      else cur += c;
    } else if (c === '"') quoted = true;
    else if (c === ',') { out.push(cur); cur = ''; }
    else cur += c;
  }
  out.push(cur);
  return out;
}

/**
 * Parses log.csv: { columns: [names], numeric: {name: Float64Array-like array with null for
 * missing}, text: {name: [strings]}, rows }. A column is numeric when every non-empty cell parses
 * as a number (nan/inf cells become null: a gap in the plot).
 */
export function parseCsv(text) {
  const lines = text.replaceAll('<\\/', '</').split(/\r?\n/).filter((l) => l.length > 0);
  if (lines.length === 0) return null;
  const columns = splitCsvLine(lines[0]).map((s) => s.trim());
  const cells = columns.map(() => []);
  for (let r = 1; r < lines.length; ++r) {
    const parts = splitCsvLine(lines[r]);
    for (let c = 0; c < columns.length; ++c) cells[c].push(parts[c] === undefined ? '' : parts[c].trim());
  }
  const numeric = {};
  const text_columns = {};
  columns.forEach((name, c) => {
    const raw = cells[c];
    const values = new Array(raw.length);
    let ok = true;
    for (let i = 0; i < raw.length; ++i) {
      const s = raw[i];
      if (s === '' || /^[-+]?(nan|inf(inity)?)$/i.test(s)) { values[i] = null; continue; }
      const v = Number(s);
      if (Number.isNaN(v)) { ok = false; break; }
      values[i] = v;
    }
    if (ok) numeric[name] = values;
    else text_columns[name] = raw;
  });
  return { columns, numeric, text: text_columns, rows: lines.length - 1 };
}

/** Everything the page shows; missing parts are null and listed in `problems`. */
export function loadRunData() {
  const problems = [];
  const meta = parseJson('tf-meta', problems) || {};
  const summary = parseJson('tf-summary', problems);
  const replay = parseJson('tf-replay', problems);
  const csv = blockText('tf-log');
  let log = null;
  if (csv !== null && csv.trim() !== '') {
    try {
      log = parseCsv(csv);
    } catch (e) {
      problems.push(`log.csv: ${e.message}`);
    }
  }
  // The run's other CSV files (e.g. a time-optimal profile), each plotted in its own section.
  const extra_logs = [];
  for (const el of document.querySelectorAll('script[type="text/csv"][data-name]')) {
    try {
      extra_logs.push({ name: el.dataset.name, log: parseCsv(el.textContent) });
    } catch (e) {
      problems.push(`${el.dataset.name}: ${e.message}`);
    }
  }
  if (replay && (!replay.frames || !Array.isArray(replay.frames.t) || !Array.isArray(replay.bodies))) {
    problems.push('replay.json: no frames or bodies');
  }
  return { meta, summary, replay, log, extra_logs, problems };
}
