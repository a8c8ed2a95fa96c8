// Curves: draggable control points; TPS (uniform alpha, recursive beta) and CR (uniform,
// centripetal) drawn together, with the chord-deviation envelope of each segment (eq. 4 / 10).
import { CatmullRomSpline, ThreePointSpline, type Curve } from '../src/index.js';
import { checkbox, el, slider, type Box, type Graphics, type View } from './view.js';

interface Drawn {
  key: string;
  label: string;
  color: string;
  show: boolean;
  make: (pts: number[][]) => Curve;
  curve?: Curve;
  buf: Float64Array; // sample() output, reused while the point count stays
  dev: Float64Array; // maxChordDeviation() per segment
}

const PER_SEGMENT = 24;
const initial = [[0.05, 0.1], [0.22, 0.52], [0.42, 0.12], [0.5, 0.45], [0.62, 0.4], [0.78, 0.05], [0.95, 0.5]];

export class CurvesView implements View {
  readonly name = 'curves';
  readonly world: Box = { x0: 0, y0: -0.05, x1: 1, y1: 0.62 };
  private pts = initial.map((p) => p.slice());
  private alpha = 1;
  private beta = 0.5;
  private envelope = 'tpsA';
  private drag = -1;
  private dirty = true;
  private drawMs = 0;
  private readout?: HTMLElement;
  private readonly curves: Drawn[] = [
    { key: 'tpsA', label: 'TPS, uniform α', color: '#2563eb', show: true, make: (p) => new ThreePointSpline(p, { alpha: this.alpha }), buf: new Float64Array(0), dev: new Float64Array(0) },
    { key: 'tpsB', label: 'TPS, recursive β', color: '#0d9488', show: true, make: (p) => new ThreePointSpline(p, { beta: this.beta }), buf: new Float64Array(0), dev: new Float64Array(0) },
    { key: 'crU', label: 'CR, uniform (α = 0.5)', color: '#ea580c', show: true, make: (p) => new CatmullRomSpline(p, { alpha: 0.5 }), buf: new Float64Array(0), dev: new Float64Array(0) },
    { key: 'crC', label: 'CR, centripetal (β = 0.5)', color: '#dc2626', show: true, make: (p) => new CatmullRomSpline(p, { beta: 0.5 }), buf: new Float64Array(0), dev: new Float64Array(0) },
  ];

  mount(panel: HTMLElement): void {
    const a = slider('TPS α (eq. 2)', 0, 6, 0.05, this.alpha, (v) => { this.alpha = v; this.dirty = true; }, 'alpha');
    a.input.id = 'alpha';
    const scale = el('div', { class: 'scale' },
      el('span', { style: 'left:2%' }, '0'), el('span', { style: 'left:33.3%' }, '2'),
      el('span', { style: 'left:66.67%', title: 'ERRATA B2: loop-free for 0 <= alpha < 4, a cusp at 4, a loop beyond' }, '▲ 4: guarantee ends'),
      el('span', { style: 'left:97%' }, '6'));
    const b = slider('TPS β (eq. 7)', 0, 2, 0.05, this.beta, (v) => { this.beta = v; this.dirty = true; });
    b.input.id = 'beta';
    const select = el('select', { id: 'envelope' });
    for (const c of this.curves) select.append(el('option', { value: c.key }, c.label));
    select.append(el('option', { value: 'none' }, 'none'));
    select.value = this.envelope;
    select.addEventListener('change', () => { this.envelope = select.value; });
    this.readout = el('div', { class: 'readout', id: 'readout' });
    const buttons = el('div', { class: 'row' },
      button('+100 points', () => this.addPoints(100)), button('reset', () => this.reset()));
    panel.append(
      el('h2', {}, 'Curves'),
      el('p', {}, 'Drag the control points (mouse or touch). All four methods are cubic Hermite segments; only the tangents and the knots differ.'),
      ...this.curves.map((c) => checkbox(c.label, c.color, c.show, (v) => { c.show = v; })),
      a.row, scale,
      el('p', {}, 'Green: every uniform-TPS segment is proven loop-free (ERRATA B2). From α = 4 on (red) the guarantee ends: a cusp at 4, a loop beyond.'),
      b.row,
      el('label', { for: 'envelope' }, 'Chord-deviation envelope of'), el('div', { class: 'row' }, select),
      el('p', {}, 'The band is the exact maximum distance of each segment from its chord: (4/27) h |m⊥| at w = 1/3 for TPS (eq. 4 / 10), the exact maximum for CR.'),
      this.readout, buttons);
  }
  unmount(): void { this.drag = -1; }

  private reset(): void {
    this.pts = initial.map((p) => p.slice());
    this.dirty = true;
  }
  // More points along a wave, to show that hundreds of points draw at frame rate.
  private addPoints(k: number): void {
    const n = this.pts.length + k;
    const pts: number[][] = [];
    for (let i = 0; i < n; ++i) {
      const x = 0.03 + 0.94 * i / (n - 1);
      pts.push([x, 0.28 + 0.2 * Math.sin(i * 0.9) * Math.cos(i * 0.13) + 0.04 * Math.sin(i * 2.3)]);
    }
    this.pts = pts;
    this.dirty = true;
  }

  private hit(x: number, y: number, g?: Graphics): number {
    const r = g ? 14 / g.scale : 0.03;
    let best = -1, bd = r * r;
    for (let i = 0; i < this.pts.length; ++i) {
      const dx = this.pts[i]![0]! - x, dy = this.pts[i]![1]! - y;
      if (dx * dx + dy * dy <= bd) { bd = dx * dx + dy * dy; best = i; }
    }
    return best;
  }
  private g?: Graphics;
  pointerDown(x: number, y: number): void { this.drag = this.hit(x, y, this.g); }
  pointerMove(x: number, y: number): void {
    if (this.drag < 0) return;
    const w = this.world;
    this.pts[this.drag] = [Math.min(w.x1, Math.max(w.x0, x)), Math.min(w.y1, Math.max(w.y0, y))];
    this.dirty = true;
  }
  pointerUp(): void { this.drag = -1; }

  private rebuild(): void {
    for (const c of this.curves) {
      c.curve = c.make(this.pts);
      const need = c.curve.sampleCount(PER_SEGMENT) * 2;
      if (c.buf.length !== need) c.buf = new Float64Array(need);
      c.curve.sample(PER_SEGMENT, c.buf); // into the preallocated buffer
      if (c.dev.length !== c.curve.size()) c.dev = new Float64Array(c.curve.size());
      c.curve.maxChordDeviation(c.dev);
    }
    this.dirty = false;
    this.updateReadout();
  }

  private updateReadout(): void {
    if (!this.readout) return;
    const lines: string[] = [];
    for (const c of this.curves) {
      const cv = c.curve!;
      let free = 0, max = 0;
      for (let r = 0; r < cv.size(); ++r) { if (cv.loopFree(r)) ++free; max = Math.max(max, c.dev[r]!); }
      lines.push(`<div><span class="swatch" style="background:${c.color}"></span>${c.label}: max deviation <b>${max.toFixed(3)}</b>, loop-free proof ${free}/${cv.size()}</div>`);
    }
    lines.push(`<div>${this.pts.length} points · draw <b>${this.drawMs.toFixed(1)} ms</b>/frame</div>`);
    this.readout.innerHTML = lines.join('');
  }

  frame(g: Graphics, _now: number, _dt: number): void {
    this.g = g;
    const t0 = performance.now();
    if (this.dirty) this.rebuild();
    g.grid(this.world, 0.1);
    const env = this.curves.find((c) => c.key === this.envelope);
    if (env?.curve && env.show) this.drawEnvelope(g, env);
    // control polygon
    const poly = new Float64Array(this.pts.flat());
    g.polyline(poly, 0, this.pts.length, '#cbd5e1', 1, [4, 4]);
    for (const c of this.curves) if (c.show && c.curve) g.polyline(c.buf, 0, c.buf.length / 2, c.color, 2.2);
    const many = this.pts.length > 40;
    for (let i = 0; i < this.pts.length; ++i)
      g.dot(this.pts[i]![0]!, this.pts[i]![1]!, many ? 2.5 : i === this.drag ? 8 : 6, i === this.drag ? '#111827' : '#fff', many ? undefined : '#111827');
    const ms = performance.now() - t0;
    this.drawMs = this.drawMs * 0.9 + ms * 0.1;
    if (++this.frames % 30 === 0) this.updateReadout();
  }
  private frames = 0;

  // One band per segment: from the chord out to the maximum distance, on the side the curve is
  // on (for TPS the whole segment lies on one side, sect. 2), with the point where it is reached.
  private drawEnvelope(g: Graphics, c: Drawn): void {
    const cv = c.curve!, ctx = g.ctx;
    const p0 = new Float64Array(2), p1 = new Float64Array(2), f = new Float64Array(2);
    for (let r = 0; r < cv.size(); ++r) {
      const s = cv.segments[r]!;
      if (s.skipped()) continue;
      const d = cv.chordDeviation(r);
      s.start(p0);
      s.end(p1);
      const dx = p1[0]! - p0[0]!, dy = p1[1]! - p0[1]!, len = Math.hypot(dx, dy);
      if (!(len > 0) || !(d.distance > 0)) continue;
      s.positionAt(d.w, f);
      let nx = -dy / len, ny = dx / len;
      if ((f[0]! - p0[0]!) * nx + (f[1]! - p0[1]!) * ny < 0) { nx = -nx; ny = -ny; }
      const ox = nx * d.distance, oy = ny * d.distance;
      ctx.beginPath();
      ctx.moveTo(g.sx(p0[0]!), g.sy(p0[1]!));
      ctx.lineTo(g.sx(p1[0]!), g.sy(p1[1]!));
      ctx.lineTo(g.sx(p1[0]! + ox), g.sy(p1[1]! + oy));
      ctx.lineTo(g.sx(p0[0]! + ox), g.sy(p0[1]! + oy));
      ctx.closePath();
      ctx.fillStyle = c.color + '1f';
      ctx.fill();
      ctx.beginPath();
      ctx.moveTo(g.sx(p0[0]! + ox), g.sy(p0[1]! + oy));
      ctx.lineTo(g.sx(p1[0]! + ox), g.sy(p1[1]! + oy));
      ctx.strokeStyle = c.color + '99';
      ctx.setLineDash([3, 3]);
      ctx.lineWidth = 1;
      ctx.stroke();
      ctx.setLineDash([]);
      // the maximum: the curve point and its foot on the chord
      ctx.beginPath();
      ctx.moveTo(g.sx(f[0]!), g.sy(f[1]!));
      ctx.lineTo(g.sx(f[0]! - ox), g.sy(f[1]! - oy));
      ctx.strokeStyle = c.color;
      ctx.stroke();
      g.dot(f[0]!, f[1]!, 3, c.color);
    }
  }

  probe(g: Graphics): Record<string, unknown> {
    return {
      handles: this.pts.map((p) => [g.sx(p[0]!), g.sy(p[1]!)]),
      points: this.pts.length,
      drawMs: this.drawMs,
      alpha: this.alpha,
      loopFreeTpsA: this.curves[0]!.curve ? Array.from({ length: this.curves[0]!.curve.size() }, (_, r) => this.curves[0]!.curve!.loopFree(r)) : [],
    };
  }
}

function button(label: string, onClick: () => void): HTMLButtonElement {
  const b = el('button', { type: 'button' }, label);
  b.addEventListener('click', onClick);
  return b;
}
export { button };
