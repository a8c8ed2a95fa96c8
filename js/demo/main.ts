// The page: three views on one canvas, chosen by the URL hash (#curves, #live, #robot).
import { CurvesView } from './curves.js';
import { LiveView } from './live.js';
import { RobotView } from './robot.js';
import { Graphics, type View } from './view.js';

const canvas = document.getElementById('canvas') as HTMLCanvasElement;
const panel = document.getElementById('panel') as HTMLElement;
const perf = document.getElementById('perf') as HTMLElement;
const g = new Graphics(canvas);
const views: Record<string, View> = { curves: new CurvesView(), live: new LiveView(), robot: new RobotView() };
let view: View = views.curves!;

// what the browser test reads
const probe = { view: '', frame: 0, fps: 0, drawMs: 0, errors: [] as string[], data: {} as Record<string, unknown> };
(window as unknown as { __threepoint: typeof probe }).__threepoint = probe;
window.addEventListener('error', (e) => probe.errors.push(String(e.message)));

function select(): void {
  const name = location.hash.replace('#', '') || 'curves';
  const next = views[name] ?? views.curves!;
  view.unmount();
  view = next;
  panel.replaceChildren();
  view.mount(panel);
  probe.view = view.name;
  for (const a of document.querySelectorAll<HTMLAnchorElement>('#tabs a')) a.classList.toggle('active', a.dataset.view === view.name);
}
window.addEventListener('hashchange', select);
select();

// Pointer events cover mouse, pen and touch; coordinates go to the view in world units.
function world(e: PointerEvent): [number, number] {
  const r = canvas.getBoundingClientRect();
  return [g.wx(e.clientX - r.left), g.wy(e.clientY - r.top)];
}
canvas.addEventListener('pointerdown', (e) => {
  canvas.setPointerCapture(e.pointerId);
  view.pointerDown(...world(e), e);
});
canvas.addEventListener('pointermove', (e) => view.pointerMove(...world(e), e));
canvas.addEventListener('pointerup', (e) => view.pointerUp(...world(e), e));
canvas.addEventListener('pointercancel', (e) => view.pointerUp(...world(e), e));

let last = performance.now();
function loop(ms: number): void {
  const dt = Math.max(0, (ms - last) / 1000);
  last = ms;
  const t0 = performance.now();
  g.fit(view.world);
  view.frame(g, ms / 1000, dt);
  const drawMs = performance.now() - t0;
  probe.frame++;
  probe.drawMs = probe.drawMs * 0.9 + drawMs * 0.1;
  if (dt > 0) probe.fps = probe.fps * 0.9 + (1 / dt) * 0.1;
  probe.data = view.probe(g);
  if (probe.frame % 15 === 0) perf.textContent = `${probe.fps.toFixed(0)} fps · ${probe.drawMs.toFixed(1)} ms/frame`;
  requestAnimationFrame(loop);
}
requestAnimationFrame(loop);
