// Live: the pointer's movement becomes a timestamped stream (knots = times, ERRATA D). The TPS
// curve is final up to the newest point (no look-ahead); CR needs the point after, so its final
// curve ends one point behind (docs/streaming.md, "Methods and their latency").
import { Status, Stream, type Kinematics, makeKinematics } from '../src/index.js';
import { el, type Box, type Graphics, type View } from './view.js';

const MIN_DT = 0.03; // push at most one point per 30 ms of pointer time
const HISTORY = 256;
const PER_SEGMENT = 12;

interface Lane { label: string; color: string; stream: Stream; buf: Float64Array; latency: number }

export class LiveView implements View {
  readonly name = 'live';
  readonly world: Box = { x0: 0, y0: 0, x1: 1, y1: 0.62 };
  private lanes: Lane[] = [
    { label: 'TPS', color: '#2563eb', stream: makeStream('threePoint'), buf: new Float64Array(2 * HISTORY * PER_SEGMENT + 2), latency: 0 },
    { label: 'CR', color: '#dc2626', stream: makeStream('catmullRom'), buf: new Float64Array(2 * HISTORY * PER_SEGMENT + 2), latency: 0 },
  ];
  private raw = new Float64Array(2 * HISTORY); // the pushed points, a ring
  private rawHead = 0;
  private rawCount = 0;
  private lastT = -Infinity; // seconds, pointer clock
  private lastUser = -Infinity;
  private ghostT = 0;
  private pushes = 0;
  private readout?: HTMLElement;
  private readonly k: Kinematics = makeKinematics(2);
  private readonly p = new Float64Array(2);

  mount(panel: HTMLElement): void {
    this.readout = el('div', { class: 'readout', id: 'readout' });
    panel.append(
      el('h2', {}, 'Live'),
      el('p', {}, 'Move the pointer (or a finger) over the canvas: every 30 ms its position is pushed, with its timestamp, into two streams.'),
      el('p', {}, el('span', { class: 'swatch', style: 'background:#2563eb' }), 'TPS is final up to the newest point: no look-ahead, zero latency.'),
      el('p', {}, el('span', { class: 'swatch', style: 'background:#dc2626' }), 'CR needs the point after a segment before it is final, so it lags one point behind.'),
      this.readout,
      el('p', {}, 'Latency: from the newest point to the end of the final curve (readyUntil), in the pointer\u2019s own time. Idle for 2 s, and a ghost pointer draws.'));
  }
  unmount(): void {}

  private reset(): void {
    for (const l of this.lanes) l.stream.reset();
    this.rawCount = 0;
    this.lastT = -Infinity;
  }

  private feed(x: number, y: number, t: number): void {
    if (t - this.lastT < MIN_DT) return;
    if (t - this.lastT > 0.5) this.reset(); // a new stroke after a pause
    this.p[0] = x;
    this.p[1] = y;
    for (const l of this.lanes) {
      const s = l.stream.push(this.p, t);
      if (s !== Status.ok) console.warn(`threepoint demo: push rejected: ${s}`);
    }
    this.lastT = t;
    ++this.pushes;
    this.raw[2 * this.rawHead] = x;
    this.raw[2 * this.rawHead + 1] = y;
    this.rawHead = (this.rawHead + 1) % HISTORY;
    this.rawCount = Math.min(HISTORY, this.rawCount + 1);
  }

  pointerDown(x: number, y: number, e: PointerEvent): void { this.pointerMove(x, y, e); }
  pointerMove(x: number, y: number, e: PointerEvent): void {
    this.lastUser = e.timeStamp / 1000;
    this.feed(x, y, e.timeStamp / 1000);
  }
  pointerUp(): void {}

  frame(g: Graphics, now: number, dt: number): void {
    // a ghost pointer on a lemniscate when nobody draws
    if (now - this.lastUser > 2) {
      this.ghostT += dt;
      const a = this.ghostT * 1.3;
      const d = 1 + Math.sin(a) * Math.sin(a);
      this.feed(0.5 + 0.38 * Math.cos(a) / d, 0.31 + 0.38 * Math.sin(a) * Math.cos(a) / d + 0.03 * Math.sin(5 * a), now);
    }
    g.grid(this.world, 0.1);
    const lines: string[] = [];
    for (const l of this.lanes) {
      const s = l.stream;
      // the final curve, segment after segment (allocation-free: positionAt into a typed array)
      let n = 0;
      for (let i = 0; i < s.segments(); ++i) {
        const seg = s.segment(i);
        if (seg.skipped()) continue;
        for (let k = 0; k < PER_SEGMENT; ++k) {
          seg.positionAt(k / PER_SEGMENT, this.p);
          l.buf[2 * n] = this.p[0]!;
          l.buf[2 * n + 1] = this.p[1]!;
          ++n;
        }
      }
      // the output plays up to the ready end: sample() moves the clock there, so that the ring may
      // drop the segments behind it (a push that would drop one not yet played is history_full)
      if (s.ready() && s.sample(s.readyUntil(), this.k) === Status.ok) {
        l.buf[2 * n] = this.k.position[0]!;
        l.buf[2 * n + 1] = this.k.position[1]!;
        ++n;
        g.polyline(l.buf, 0, n, l.label === 'TPS' ? '#2563eb99' : l.color, l.label === 'TPS' ? 6 : 2);
        g.dot(this.k.position[0]!, this.k.position[1]!, 6, '#fff', l.color);
      }
      // latency: from the newest point to the end of the final curve, in pointer time
      const lat = s.ready() ? s.lag() * 1000 : 0;
      l.latency = l.latency * 0.8 + lat * 0.2;
      lines.push(`<div><span class="swatch" style="background:${l.color}"></span>${l.label}: latency <b>${l.latency.toFixed(0)} ms</b>` +
        ` · ${s.latencyPoints()} point${s.latencyPoints() === 1 ? '' : 's'} of look-ahead</div>`);
    }
    // the raw points
    for (let i = 0; i < this.rawCount; ++i) {
      const j = (this.rawHead - 1 - i + HISTORY) % HISTORY;
      g.dot(this.raw[2 * j]!, this.raw[2 * j + 1]!, i === 0 ? 3.5 : 1.8, i === 0 ? '#111827' : '#64748b');
    }
    if (this.readout) this.readout.innerHTML = lines.join('') + `<div>${this.pushes} points pushed</div>`;
  }

  probe(): Record<string, unknown> {
    return {
      pushes: this.pushes,
      latencyMs: this.lanes.map((l) => (l.stream.ready() ? l.stream.lag() * 1000 : 0)),
      readyUntil: this.lanes.map((l) => l.stream.readyUntil()),
      newestKnot: this.lanes.map((l) => l.stream.newestKnot()),
    };
  }
}

function makeStream(rule: 'threePoint' | 'catmullRom'): Stream {
  return new Stream({ dim: 2, rule, knots: 'times', history: HISTORY });
}
