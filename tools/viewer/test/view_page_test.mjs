// The viewer in headless Chromium (CTest label "browser"): runs `drogue compare` on a case,
// loads its DIR/view.html from file:// and checks that
//   - the page logs no console error and throws no exception;
//   - the 3-D canvas is not blank (its pixels are not one colour);
//   - setTime(T of a row) puts window.drogueView.bodies at that row's X,Y,Z / XP,YP,ZP of
//     legacy.csv, and ghostBodies at quaternion.csv's;
//   - window.drogueView.freezeWindows and the timeline's marks match the FROZEN column;
//   - file names and units holding markup run no script and are shown as text
//     (checkHostileText).
// Usage: node view_page_test.mjs DROGUE CASE WORKDIR   (DROGUE_VIEW_SCREENSHOT=PNG: also save
// a screenshot). Exit 0 pass, 1 fail, 77 skipped (no Chromium or no node modules: CTest's
// SKIP_RETURN_CODE), with the reason on stdout.
import { execFileSync } from 'node:child_process';
import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath, pathToFileURL } from 'node:url';

const SKIP = 77;
const here = path.dirname(fileURLToPath(import.meta.url));
const [drogue, casePath, workDir] = process.argv.slice(2);
if (!drogue || !casePath || !workDir) {
  console.error('usage: node view_page_test.mjs DROGUE CASE WORKDIR');
  process.exit(1);
}
const chromium = process.env.CHROMIUM || '/usr/bin/chromium';
if (!fs.existsSync(chromium)) {
  console.log(`SKIP: no Chromium at ${chromium} (apt-get install chromium, or set CHROMIUM)`);
  process.exit(SKIP);
}
let puppeteer;
try {
  puppeteer = (await import('puppeteer-core')).default;
} catch (e) {
  console.log('SKIP: puppeteer-core is not installed (npm ci in tools/viewer/, or ' +
              `scripts/install-deps.sh): ${e.message.split('\n')[0]}`);
  process.exit(SKIP);
}
if (!fs.existsSync(path.join(here, '..', 'node_modules', 'three', 'build'))) {
  console.log('SKIP: three is not installed (npm ci in tools/viewer/)');
  process.exit(SKIP);
}

// At a row's time the page shows the row itself; only the decimal round trip CSV -> double
// -> JSON -> double stands between them, which is exact: any real difference is a bug.
// The tolerance only absorbs a last-bit difference of a future number formatter [ft or m].
const kPositionTolerance = 1e-9;

const failures = [];
const check = (ok, what) => { if (!ok) failures.push(what); };

function readCsv(file) {
  const lines = fs.readFileSync(file, 'utf8').trim().split('\n');
  const names = lines[0].split(',');
  const rows = lines.slice(1).map((l) => l.split(',').map(Number));
  const col = (name) => {
    const i = names.indexOf(name);
    if (i < 0) throw new Error(`${file}: no column ${name}`);
    return rows.map((r) => r[i]);
  };
  return { rows: rows.length, col };
}

// Rows whose T no other row shares (at a repeated T the page shows the last such row).
function uniqueRows(t, count) {
  const seen = new Map();
  t.forEach((v) => seen.set(v, (seen.get(v) || 0) + 1));
  const unique = t.map((v, i) => i).filter((i) => seen.get(t[i]) === 1);
  const step = Math.max(1, Math.floor(unique.length / count));
  const picked = unique.filter((_, k) => k % step === 0);
  picked.push(unique[unique.length - 1]);
  return picked;
}

function expectedFreezeWindows(t, frozen) {
  const windows = [];
  let open = false;
  frozen.forEach((f, i) => {
    if (f === 1) {
      if (!open) windows.push([t[i], t[i]]);
      windows[windows.length - 1][1] = t[i];
      open = true;
    } else {
      open = false;
    }
  });
  return windows;
}

// Text from files reaches the page as text (issue 24): file names (the title and the
// labels) and units holding markup, "<!--<script>" and "</script>" run no script, leave the
// page working and are shown as they are. Was: an <img onerror> in a unit or a name ran
// (the HUD's innerHTML), and "<!--<script>" in the embedded JSON blanked the page.
async function checkHostileText(browser) {
  const dir = path.join(workDir, 'hostile');
  fs.mkdirSync(dir, { recursive: true });
  const mainName = '<img src=x onerror=window.__drogueInjected=1><!--<script>.csv';
  const ghostName = '<svg onload=window.__drogueInjected=2>.csv';
  const tensUnit = '<img src=x onerror=window.__drogueInjected=3></script>';
  const lengthUnit = '<!--<script>&amp;';
  const units = fs.readFileSync(path.join(workDir, 'legacy.csv.units'), 'utf8')
    .replace(/^TENS,.*$/m, `TENS,${tensUnit}`)
    .replace(/^(X|Y|Z|XP|YP|ZP),.*$/mg, `$1,${lengthUnit}`);
  for (const name of [mainName, ghostName]) {
    fs.copyFileSync(path.join(workDir, 'legacy.csv'), path.join(dir, name));
    fs.writeFileSync(path.join(dir, `${name}.units`), units);
  }
  const pagePath = path.join(dir, 'view.html');
  execFileSync(drogue, ['view', path.join(dir, mainName), path.join(dir, ghostName), '-o', pagePath],
               { stdio: ['ignore', 'ignore', 'inherit'] });
  const page = await browser.newPage();
  const errors = [];
  page.on('console', (m) => { if (m.type() === 'error') errors.push(m.text()); });
  page.on('pageerror', (e) => errors.push(String(e)));
  page.on('requestfailed', (r) => errors.push(`request failed: ${r.url()}`));
  await page.goto(pathToFileURL(pagePath).href, { waitUntil: 'load' });
  let ready = true;
  try {
    await page.waitForFunction(() => window.drogueView && window.drogueView.ready, { timeout: 10000 });
  } catch (e) {
    ready = false;
  }
  check(ready, 'hostile text: the page never became ready (the data broke the page)');
  const injected = await page.evaluate(() => window.__drogueInjected);
  check(injected === undefined, `hostile text: a script from a file ran (flag ${injected})`);
  const hud = await page.evaluate(() => document.getElementById('hud').textContent);
  for (const text of [mainName, 'onerror=window.__drogueInjected=1><!--<script>', tensUnit, lengthUnit]) {
    check(hud.includes(text), `hostile text: the HUD does not show ${text} as text: ${hud}`);
  }
  const elements = await page.evaluate(() => document.querySelectorAll('#hud img, #hud svg, #hud script').length);
  check(elements === 0, `hostile text: ${elements} elements made from file text in the HUD`);
  check(errors.length === 0, `hostile text: console errors: ${errors.join(' | ')}`);
  await page.close();
}

fs.rmSync(workDir, { recursive: true, force: true });
const started = Date.now();
const lap = (what) => { if (process.env.DROGUE_VIEW_TIMING) console.log(`${what}: ${(Date.now() - started) / 1000} s`); };
try {
  execFileSync(drogue, ['compare', casePath, '-o', workDir, '-q'], {
    env: { ...process.env, DROGUE_PLOT_SCRIPT: path.join(here, 'no_plots.py') },
    stdio: ['ignore', 'ignore', 'inherit'],
  });
} catch (e) {
  // 4: no matplotlib for the (stand-in) plots; view.html is written before them.
  if (e.status !== 4) throw e;
}
lap('compare');
const page_path = path.join(workDir, 'view.html');
check(fs.existsSync(page_path), `drogue compare wrote no ${page_path}`);

const browser = await puppeteer.launch({
  executablePath: chromium,
  headless: true,
  args: ['--no-sandbox', '--disable-dev-shm-usage', '--use-angle=swiftshader',
         '--enable-unsafe-swiftshader', '--disable-gpu-sandbox'],
});
try {
  lap('launch');
  const page = await browser.newPage();
  await page.setViewport({ width: Number(process.env.DROGUE_VIEW_WIDTH || 800),
                          height: Number(process.env.DROGUE_VIEW_HEIGHT || 500) });
  const consoleErrors = [];
  page.on('console', (m) => { if (m.type() === 'error') consoleErrors.push(m.text()); });
  page.on('pageerror', (e) => consoleErrors.push(String(e)));
  page.on('requestfailed', (r) => consoleErrors.push(`request failed: ${r.url()}`));
  page.on('request', (r) => {
    const url = r.url();
    if (!url.startsWith('file:') && !url.startsWith('blob:') && !url.startsWith('data:')) {
      consoleErrors.push(`the page asked the network for ${url}`);
    }
  });
  await page.goto(pathToFileURL(page_path).href, { waitUntil: 'load' });
  await page.waitForFunction(() => window.drogueView && window.drogueView.ready, { timeout: 10000 });

  lap('loaded');
  const legacy = readCsv(path.join(workDir, 'legacy.csv'));
  const quaternion = readCsv(path.join(workDir, 'quaternion.csv'));

  // A mid-run time so both bodies and the tether are in view, then the pixels.
  const tLegacy = legacy.col('T');
  await page.evaluate((t) => window.drogueView.setTime(t), tLegacy[Math.floor(tLegacy.length / 2)]);
  const pixels = await page.evaluate(() => {
    const gl = document.querySelector('#scene canvas');
    const c = document.createElement('canvas');
    c.width = gl.width;
    c.height = gl.height;
    const g = c.getContext('2d');
    g.drawImage(gl, 0, 0);
    const d = g.getImageData(0, 0, c.width, c.height).data;
    const colours = new Set();
    let differing = 0;
    for (let i = 0; i < d.length; i += 4) {
      colours.add((d[i] >> 3) << 10 | (d[i + 1] >> 3) << 5 | (d[i + 2] >> 3));
      if (d[i] !== d[0] || d[i + 1] !== d[1] || d[i + 2] !== d[2]) ++differing;
    }
    return { colours: colours.size, differing, total: d.length / 4 };
  });
  // Blank would be one colour; the bodies shaded by a light give many.
  const kMinColours = 8;
  check(pixels.colours >= kMinColours && pixels.differing > 0,
        `canvas looks blank: ${pixels.colours} colours, ${pixels.differing}/${pixels.total} ` +
        'pixels unlike the first');

  async function checkRows(csv, which, label) {
    const t = csv.col('T');
    const cols = { X: csv.col('X'), Y: csv.col('Y'), Z: csv.col('Z'),
                   XP: csv.col('XP'), YP: csv.col('YP'), ZP: csv.col('ZP') };
    for (const i of uniqueRows(t, 8)) {
      const b = await page.evaluate((time, w) => {
        window.drogueView.setTime(time);
        return JSON.parse(JSON.stringify(window.drogueView[w]));
      }, t[i], which);
      const want = { booster: [cols.X[i], cols.Y[i], cols.Z[i]],
                     drogue: [cols.XP[i], cols.YP[i], cols.ZP[i]] };
      for (const body of ['booster', 'drogue']) {
        const got = [b[body].x, b[body].y, b[body].z];
        const err = Math.max(...got.map((g, k) => Math.abs(g - want[body][k])));
        check(err <= kPositionTolerance,
              `${label} row ${i + 2} (T = ${t[i]}): ${body} at ${got} instead of ` +
              `${want[body]} (off by ${err})`);
      }
    }
  }
  lap('pixels');
  await checkRows(legacy, 'bodies', 'legacy.csv');
  await checkRows(quaternion, 'ghostBodies', 'quaternion.csv');

  // The divergence plot: at every legacy row that falls on a reference row, the page's
  // attitude divergence equals compare's differences.csv (both the angle of the relative
  // rotation; 1e-6 deg covers the CSVs' 10 significant digits: ~1e-8 deg here).
  const kDivergenceTolerance = 1e-6;
  const differences = readCsv(path.join(workDir, 'differences.csv'));
  const count = (ts) => ts.reduce((m, t) => m.set(t, (m.get(t) || 0) + 1), new Map());
  const tDiff = differences.col('T[s]');
  const nDiff = count(tDiff);
  const nLegacy = count(tLegacy);
  const dAttitude = new Map(tDiff.map((t, k) => [t, differences.col('attitude[deg]')[k]]));
  const tRef = new Set(quaternion.col('T'));
  let compared = 0;
  for (let i = 0; i < tLegacy.length; ++i) {
    const t = tLegacy[i];  // rows at a repeated T, or off the reference grid, are skipped
    if (!tRef.has(t) || nDiff.get(t) !== 1 || nLegacy.get(t) !== 1) continue;
    const want = dAttitude.get(t);
    const got = await page.evaluate((k) => window.drogueView.attitudeDivergence(k), i);
    check(Math.abs(got - want) <= kDivergenceTolerance + 1e-6 * Math.abs(want),
          `attitude divergence at legacy row ${i + 2} (T = ${t}): page ${got}, ` +
          `differences.csv ${want}`);
    ++compared;
  }
  check(compared > 400, `only ${compared} legacy rows on the reference grid`);

  lap('rows');
  const want = expectedFreezeWindows(tLegacy, legacy.col('FROZEN'));
  const got = await page.evaluate(() => window.drogueView.freezeWindows);
  check(want.length > 0, 'the sample has no FROZEN rows: the freeze-window check tests nothing');
  check(JSON.stringify(got) === JSON.stringify(want),
        `freezeWindows ${JSON.stringify(got)}, FROZEN column gives ${JSON.stringify(want)}`);
  const marks = await page.$$eval('.freeze-mark',
                                  (els) => els.map((e) => [Number(e.dataset.t0), Number(e.dataset.t1)]));
  check(JSON.stringify(marks) === JSON.stringify(want),
        `timeline marks ${JSON.stringify(marks)}, FROZEN column gives ${JSON.stringify(want)}`);

  if (process.env.DROGUE_VIEW_SCREENSHOT) {
    await page.evaluate((t) => window.drogueView.setTime(t), Number(process.env.DROGUE_VIEW_TIME || 1.2));
    await page.screenshot({ path: process.env.DROGUE_VIEW_SCREENSHOT });
  }
  check(consoleErrors.length === 0, `console errors: ${consoleErrors.join(' | ')}`);
  lap('page');
  await checkHostileText(browser);
  lap('hostile text');
} finally {
  await browser.close();
}

const seconds = ((Date.now() - started) / 1000).toFixed(1);
if (failures.length > 0) {
  for (const f of failures) console.log(`FAIL: ${f}`);
  console.log(`0 passed, 1 failed (${seconds} s)`);
  process.exit(1);
}
console.log(`view.html: canvas, positions at rows, freeze windows, no console errors: ok (${seconds} s)`);
