// The run report in a real headless Chromium (Debian's chromium, driven by playwright-core):
// no console errors, every plot has data, the replay advances when played, the slider moves the
// plot cursor, a failed expectation is shown as failed; screenshots under the build folder.
//   node browser_test.mjs --test-program test_report --node-modules DIR --chromium /usr/bin/chromium --out DIR
// The run folders come from test_report's "synthetic runs for the browser test".
import { execFileSync } from 'node:child_process';
import fs from 'node:fs';
import { createRequire } from 'node:module';
import os from 'node:os';
import path from 'node:path';
import { pathToFileURL } from 'node:url';

const args = process.argv.slice(2);
const option = (name) => {
  const i = args.indexOf(name);
  if (i < 0 || i + 1 >= args.length) throw new Error(`missing ${name}`);
  return args[i + 1];
};
const test_program = option('--test-program');
const node_modules = path.resolve(option('--node-modules'));
const chromium_path = option('--chromium');
const out = path.resolve(option('--out'));
const { chromium } = createRequire(path.join(node_modules, '..', 'x.js'))('playwright-core');

const failures = [];
const check = (condition, what) => {
  console.log(`${condition ? 'ok  ' : 'FAIL'} ${what}`);
  if (!condition) failures.push(what);
};

fs.rmSync(out, { recursive: true, force: true });
fs.mkdirSync(path.join(out, 'runs'), { recursive: true });
execFileSync(test_program, ['synthetic runs for the browser test'], {
  env: { ...process.env, TASKFRAME_REPORT_FIXTURE_DIR: path.join(out, 'runs') },
  stdio: 'inherit',
});

const profile = fs.mkdtempSync(path.join(os.tmpdir(), 'taskframe-chromium-'));
// A fresh profile folder (Playwright passes it as --user-data-dir).
const browser = await chromium.launchPersistentContext(profile, {
  executablePath: chromium_path,
  headless: true,
  viewport: { width: 1400, height: 1000 },
  // The flags this machine needs (no network, no sandbox as root) and a software WebGL.
  args: ['--headless', '--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run',
    '--disable-background-networking', '--disable-component-update', '--disable-sync',
    '--use-angle=swiftshader', '--enable-unsafe-swiftshader'],
});

async function openReport(name) {
  const page = await browser.newPage();
  const errors = [];
  page.on('console', (m) => { if (m.type() === 'error') errors.push(m.text()); });
  page.on('pageerror', (e) => errors.push(String(e)));
  page.on('requestfailed', (r) => errors.push(`request failed: ${r.url()}`));
  await page.goto(pathToFileURL(path.join(out, 'runs', name, 'report.html')).href);
  await page.waitForSelector('body[data-ready="true"]', { timeout: 20000 });
  return { page, errors };
}

const plotInfo = (page) => page.evaluate(() => window.taskframeReport.plots.map((p) => ({
  title: p.title, series: p.series, points: p.points, marker: p.markerLeft(), cursor: p.cursorLeft(),
})));

try {
  // A passing simulated run: everything on the page works.
  {
    const { page, errors } = await openReport('contact');
    const r = await page.evaluate(() => ({ status: window.taskframeReport.status,
      replay: window.taskframeReport.replayAvailable, range: window.taskframeReport.range }));
    check(r.status === 'ok', `contact: status ok (got ${r.status})`);
    check((await page.textContent('#status')) === 'all expectations met', 'contact: header says all expectations met');
    const plots = await plotInfo(page);
    const titles = plots.map((p) => p.title).join(',');
    check(titles === 'f_z,v_x,v_y,path_error,q,tau', `contact: one plot per quantity, q and tau grouped (${titles})`);
    check(plots.every((p) => p.series > 0 && p.points > 0), 'contact: every plot has data');
    check(plots.some((p) => p.title === 'f_z' && p.series === 4), 'contact: f_z plotted with reference and both bounds');
    check(r.replay, 'contact: the 3D replay is shown (WebGL)');

    const frame0 = await page.evaluate(() => window.taskframeReport.replayFrame());
    const t0 = await page.evaluate(() => window.taskframeReport.time());
    await page.click('#play');
    await page.waitForTimeout(700);
    const playing = await page.evaluate(() => ({ t: window.taskframeReport.time(), frame: window.taskframeReport.replayFrame() }));
    await page.click('#play'); // pause
    check(playing.t > t0 + 0.2, `contact: time advances on play (${t0.toFixed(3)} → ${playing.t.toFixed(3)} s)`);
    check(playing.frame > frame0, `contact: the replay advances on play (frame ${frame0} → ${playing.frame})`);

    const before = await plotInfo(page);
    const slider = await page.$('#slider');
    const box = await slider.boundingBox();
    await page.mouse.click(box.x + 0.8 * box.width, box.y + box.height / 2);
    const after = await plotInfo(page);
    const t_slider = await page.evaluate(() => window.taskframeReport.time());
    check(Math.abs(t_slider - 0.8 * r.range.t1) < 0.1, `contact: the slider sets the time (${t_slider.toFixed(3)} s)`);
    check(after.every((p, i) => p.marker > before[i].marker + 10), 'contact: the slider moves every plot\'s time marker');
    check(after.every((p, i) => p.cursor > before[i].cursor + 10), 'contact: the slider moves every plot\'s cursor');
    const frame_slider = await page.evaluate(() => window.taskframeReport.replayFrame());
    // replay.json is at 50 Hz from t = 0: the frame shown is the last one at or before t.
    const frame_expected = Math.min(150, Math.floor(t_slider / 0.02 + 1e-6));
    check(frame_slider === frame_expected, `contact: the slider moves the replay (frame ${frame_slider}, expected ${frame_expected})`);
    // The screenshot: mid-slide, force arrow on.
    await page.evaluate(() => window.taskframeReport.setTime(1.8));
    await page.screenshot({ path: path.join(out, 'report-contact.png'), fullPage: true });
    await page.screenshot({ path: path.join(out, 'report-contact-top.png') });
    check(errors.length === 0, `contact: no console errors${errors.length ? ': ' + errors.join(' | ') : ''}`);
    await page.close();
  }
  // The same run with a failed expectation.
  {
    const { page, errors } = await openReport('contact-failed');
    const status = await page.evaluate(() => window.taskframeReport.status);
    check(status === 'fail', `contact-failed: status fail (got ${status})`);
    check((await page.textContent('#status')) === 'FAILED', 'contact-failed: header says FAILED');
    const failed_rows = await page.$$eval('#expectation-table tr.fail', (rows) => rows.map((r) => r.textContent));
    check(failed_rows.length === 1 && failed_rows[0].includes('f_z') && failed_rows[0].includes('FAILED'),
      `contact-failed: the f_z expectation is shown as FAILED (${failed_rows.join(' | ')})`);
    const met_rows = await page.$$eval('#expectation-table tr.ok', (rows) => rows.length);
    check(met_rows === 1, 'contact-failed: the path_error expectation is still shown as met');
    await page.screenshot({ path: path.join(out, 'report-contact-failed.png') });
    check(errors.length === 0, `contact-failed: no console errors${errors.length ? ': ' + errors.join(' | ') : ''}`);
    await page.close();
  }
  // A run without replay (kinematic): plots only, and it says why there is no 3D view.
  {
    const { page, errors } = await openReport('kinematic');
    const r = await page.evaluate(() => ({ replay: window.taskframeReport.replayAvailable }));
    check(!r.replay, 'kinematic: no replay');
    check((await page.textContent('#replay')).includes('no 3D replay'), 'kinematic: the page says there is no replay');
    const plots = await plotInfo(page);
    const titles = plots.map((p) => p.title).join(',');
    check(titles === 'sigma,e,qd,analysis.csv: reachable,analysis.csv: max_sigma_min',
      `kinematic: log.csv and analysis.csv plotted (${titles})`);
    check(plots.every((p) => p.points > 0), 'kinematic: every plot has data');
    await page.screenshot({ path: path.join(out, 'report-kinematic.png'), fullPage: true });
    check(errors.length === 0, `kinematic: no console errors${errors.length ? ': ' + errors.join(' | ') : ''}`);
    await page.close();
  }
} finally {
  await browser.close();
  fs.rmSync(profile, { recursive: true, force: true });
}

console.log(`screenshots: ${out}`);
if (failures.length) {
  console.error(`${failures.length} check(s) failed`);
  process.exit(1);
}
