// Browser test: the built page (demo/dist) in Debian's Chromium through playwright-core. For each
// view it loads the page, drags (mouse and touch), checks that the canvas changed, that the
// console shows no error, and saves screenshots to tests/artifacts/. Run: npm run build:demo &&
// node test/browser.mjs (npm test does both). CHROMIUM overrides /usr/bin/chromium.
import { createServer } from 'node:http';
import { existsSync, mkdirSync, mkdtempSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { extname, join, normalize } from 'node:path';
import { fileURLToPath } from 'node:url';
import { chromium } from 'playwright-core';

const here = fileURLToPath(new URL('.', import.meta.url));
const dist = join(here, '..', 'demo', 'dist');
const artifacts = join(here, '..', '..', 'tests', 'artifacts');
const executablePath = process.env.CHROMIUM ?? '/usr/bin/chromium';
if (!existsSync(join(dist, 'index.html'))) throw new Error(`browser test: ${dist}/index.html is missing; run npm run build:demo`);
if (!existsSync(executablePath)) throw new Error(`browser test: no Chromium at ${executablePath} (apt-get install chromium, or scripts/setup.sh browser)`);
mkdirSync(artifacts, { recursive: true });

// A static server for demo/dist (module scripts do not load from file://).
const types = { '.html': 'text/html', '.js': 'text/javascript', '.css': 'text/css', '.png': 'image/png', '.svg': 'image/svg+xml' };
const server = createServer((req, res) => {
  const path = normalize(decodeURIComponent(new URL(req.url ?? '/', 'http://x').pathname)).replace(/^(\.\.[/\\])+/, '');
  const file = join(dist, path === '/' ? 'index.html' : path);
  if (!file.startsWith(dist) || !existsSync(file)) { res.writeHead(404).end('not found'); return; }
  res.writeHead(200, { 'content-type': types[extname(file)] ?? 'application/octet-stream' }).end(readFileSync(file));
});
await new Promise((r) => server.listen(0, '127.0.0.1', r));
const base = `http://127.0.0.1:${server.address().port}/index.html`;

const profile = mkdtempSync(join(tmpdir(), 'threepoint-chromium-'));
const context = await chromium.launchPersistentContext(profile, {
  executablePath,
  headless: true,
  args: ['--headless', '--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run', '--disable-background-networking',
    '--disable-component-update', '--disable-sync'],
  viewport: { width: 1280, height: 760 },
  hasTouch: true,
});
const page = context.pages()[0] ?? (await context.newPage());
const problems = [];
page.on('console', (m) => { if (m.type() === 'error' || m.type() === 'warning') problems.push(`console.${m.type()}: ${m.text()}`); });
page.on('pageerror', (e) => problems.push(`page error: ${e.message}`));
page.on('requestfailed', (r) => problems.push(`request failed: ${r.url()}`));

let passed = 0, failed = 0;
async function check(name, f) {
  const before = problems.length;
  try {
    await f();
    if (problems.length > before) throw new Error(problems.slice(before).join('\n'));
    ++passed;
    console.log(`  ok   ${name}`);
  } catch (e) {
    ++failed;
    console.log(`  FAIL ${name}\n       ${String(e?.stack ?? e).split('\n').join('\n       ')}`);
  }
}
function assert(cond, what) { if (!cond) throw new Error(what); }

const probe = () => page.evaluate(() => window.__threepoint);
async function frames(n) {
  const f0 = (await probe()).frame;
  await page.waitForFunction((f) => window.__threepoint.frame >= f, f0 + n, { timeout: 15000 });
}
const canvasPixels = () => page.evaluate(() => document.getElementById('canvas').toDataURL('image/png'));
let loads = 0;
async function open(view) {
  await page.goto(`${base}?load=${++loads}#${view}`); // a new document each time
  await page.waitForFunction((v) => window.__threepoint?.view === v && window.__threepoint.frame > 3, view, { timeout: 15000 });
  await frames(3);
}
async function shot(name) {
  const png = await page.screenshot();
  writeFileSync(join(artifacts, `web-${name}.png`), png);
  return png;
}
async function drag(x0, y0, x1, y1, steps = 12) {
  await page.mouse.move(x0, y0);
  await page.mouse.down();
  for (let i = 1; i <= steps; ++i) await page.mouse.move(x0 + (x1 - x0) * i / steps, y0 + (y1 - y0) * i / steps);
  await page.mouse.up();
}
// A touch drag through the DevTools protocol (pointer events with pointerType 'touch').
async function touchDrag(x0, y0, x1, y1, steps = 10) {
  const cdp = await context.newCDPSession(page);
  await cdp.send('Input.dispatchTouchEvent', { type: 'touchStart', touchPoints: [{ x: x0, y: y0 }] });
  for (let i = 1; i <= steps; ++i)
    await cdp.send('Input.dispatchTouchEvent', { type: 'touchMove', touchPoints: [{ x: x0 + (x1 - x0) * i / steps, y: y0 + (y1 - y0) * i / steps }] });
  await cdp.send('Input.dispatchTouchEvent', { type: 'touchEnd', touchPoints: [] });
  await cdp.detach();
}
const canvasBox = () => page.locator('#canvas').boundingBox();

console.log('browser test: Chromium', (await context.browser()?.version()) ?? '', 'against', base);

await check('curves: loads, drawn, a mouse drag moves a control point and redraws', async () => {
  await open('curves');
  const b = await canvasBox();
  const before = await canvasPixels();
  await shot('curves');
  const [hx, hy] = (await probe()).data.handles[3];
  await drag(b.x + hx, b.y + hy, b.x + hx + 60, b.y + hy - 90);
  await frames(3);
  const [gx, gy] = (await probe()).data.handles[3];
  assert(Math.abs(gx - hx - 60) < 2 && Math.abs(gy - hy + 90) < 2, `control point 3 did not follow the drag: ${hx},${hy} -> ${gx},${gy}`);
  assert((await canvasPixels()) !== before, 'the canvas did not change after the drag');
  await shot('curves-dragged');
});

await check('curves: a touch drag moves a control point', async () => {
  const b = await canvasBox();
  const [hx, hy] = (await probe()).data.handles[1];
  const before = await canvasPixels();
  await touchDrag(b.x + hx, b.y + hy, b.x + hx - 50, b.y + hy + 40);
  await frames(3);
  const [gx, gy] = (await probe()).data.handles[1];
  assert(Math.abs(gx - hx + 50) < 2 && Math.abs(gy - hy - 40) < 2, `touch: control point 1 did not follow: ${hx},${hy} -> ${gx},${gy}`);
  assert((await canvasPixels()) !== before, 'the canvas did not change after the touch drag');
});

await check('curves: the alpha slider; the loop guarantee ends at alpha = 4 (ERRATA B2)', async () => {
  const set = (v) => page.evaluate((x) => {
    const s = document.getElementById('alpha');
    s.value = String(x);
    s.dispatchEvent(new Event('input'));
  }, v);
  await set(3.95);
  await frames(2);
  assert((await probe()).data.loopFreeTpsA.every((x) => x), 'alpha 3.95: every segment should carry the guarantee');
  const before = await canvasPixels();
  await set(4.5);
  await frames(2);
  const lf = (await probe()).data.loopFreeTpsA;
  assert(lf.length > 0 && lf.every((x) => !x), 'alpha 4.5: no segment should carry the guarantee');
  assert((await canvasPixels()) !== before, 'the canvas did not change with alpha');
  await shot('curves-alpha-4.5');
  await set(1);
});

await check('curves: hundreds of points draw within a 60 fps frame budget', async () => {
  for (let i = 0; i < 3; ++i) await page.getByRole('button', { name: '+100 points' }).click();
  await frames(30);
  const p = await probe();
  assert(p.data.points >= 300, `expected >= 300 points, got ${p.data.points}`);
  console.log(`       ${p.data.points} points: ${p.drawMs.toFixed(2)} ms per frame (${p.fps.toFixed(0)} fps in headless Chromium)`);
  assert(p.drawMs < 16.7, `drawing takes ${p.drawMs.toFixed(1)} ms per frame, over the 16.7 ms of 60 fps`);
  await shot('curves-300-points');
  await page.getByRole('button', { name: 'reset' }).click();
});

await check('curves: the canvas scales to the window', async () => {
  await page.setViewportSize({ width: 700, height: 900 });
  await frames(3);
  const dims = await page.evaluate(() => { const c = document.getElementById('canvas'); return [c.width, c.height, c.clientWidth, c.clientHeight]; });
  assert(dims[2] <= 700 && dims[0] === Math.round(dims[2] * (await page.evaluate(() => devicePixelRatio))), `canvas does not follow the window: ${dims}`);
  await shot('curves-narrow');
  await page.setViewportSize({ width: 1280, height: 760 });
  await frames(3);
  await open('curves');
  await shot('curves');
});

await check('live: pointer movement becomes a stream; TPS has no lag, CR lags one point', async () => {
  await open('live');
  const b = await canvasBox();
  const before = await canvasPixels();
  const p0 = (await probe()).data.pushes;
  await page.mouse.move(b.x + 100, b.y + 300);
  for (let i = 0; i <= 40; ++i) {
    const a = i / 40 * 2 * Math.PI;
    await page.mouse.move(b.x + b.width / 2 + 250 * Math.cos(a), b.y + b.height / 2 + 150 * Math.sin(2 * a));
    await page.waitForTimeout(35);
  }
  await frames(2);
  const p = (await probe()).data;
  assert(p.pushes > p0 + 20, `too few points pushed: ${p.pushes - p0}`);
  assert(p.latencyMs[0] === 0, `TPS latency should be 0, got ${p.latencyMs[0]}`);
  assert(p.latencyMs[1] > 20 && p.latencyMs[1] < 200, `CR latency should be about one sample interval, got ${p.latencyMs[1]}`);
  assert(p.readyUntil[0] > p.readyUntil[1], 'the TPS curve should end after the CR curve');
  assert((await canvasPixels()) !== before, 'the canvas did not change');
  await shot('live');
});

await check('robot: a dropped obstacle makes a robot retarget mid-segment without stopping', async () => {
  await open('robot');
  // no automatic obstacle: the test drops its own
  await page.getByLabel('drop an obstacle by itself on waypoint 2').uncheck();
  await page.getByRole('button', { name: 'restart' }).click();
  await page.waitForFunction(() => window.__threepoint.data.retargets?.every((r) => r === 0), null, { timeout: 20000 });
  const b = await canvasBox();
  const before = await canvasPixels();
  const wp = (await probe()).data.waypoints;
  await page.touchscreen.tap(b.x + wp[3][0], b.y + wp[3][1]); // on waypoint 3, ahead of both robots
  await page.waitForFunction(() => window.__threepoint.data.retargets?.every((r) => r > 0), null, { timeout: 20000 });
  const p = (await probe()).data;
  assert(p.obstacles === 1, `expected one obstacle, got ${p.obstacles}`);
  assert(p.minSpeed.every((s) => s > 0.1), `a robot stopped: lowest speeds ${p.minSpeed}`);
  assert((await canvasPixels()) !== before, 'the canvas did not change');
  await shot('robot');
});

await check('robot: by itself, the figure 6 scenario (obstacle on waypoint 2)', async () => {
  await page.getByLabel('drop an obstacle by itself on waypoint 2').check();
  await page.getByRole('button', { name: 'restart' }).click();
  await page.waitForFunction(() => window.__threepoint.data.retargets?.[0] === 0, null, { timeout: 20000 });
  await page.waitForFunction(() => window.__threepoint.data.retargets?.every((r) => r > 0), null, { timeout: 20000 });
  const p = (await probe()).data;
  assert(p.obstacles === 1, `expected the automatic obstacle, got ${p.obstacles}`);
  await page.waitForFunction(() => window.__threepoint.data.t?.[0] > 6, null, { timeout: 20000 });
  assert((await probe()).data.minSpeed.every((s) => s > 0.1), 'a robot stopped');
  await shot('robot-auto');
});

await check('no console errors or warnings in any view', async () => {
  assert(problems.length === 0, problems.join('\n'));
  assert((await probe()).errors.length === 0, 'window errors');
});

await context.close();
server.close();
rmSync(profile, { recursive: true, force: true });
console.log(`browser test: screenshots in ${artifacts}`);
console.log(`${passed} passed, ${failed} failed`);
process.exit(failed === 0 ? 0 : 1);
