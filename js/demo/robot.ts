// Robot: figure 6 of the paper. Two robots follow recursive TPS (beta 0.5) and centripetal CR
// through waypoints, on a parameter-driven clock (a segment lasts |D|^0.5, docs/streaming.md).
// Drop an obstacle on a waypoint: when a robot heads for it, it retargets mid-segment to an
// evasion point (paper sect. 4, eq. 12 / 13) and goes on without stopping.
import { CatmullRomSpline, Status, Stream, ThreePointSpline, makeKinematics, type Curve } from '../src/index.js';
import { button } from './curves.js';
import { checkbox, el, speedColor, type Box, type Graphics, type View } from './view.js';

const WAYPOINTS = [[0, 0], [2, 1.5], [4, 0.5], [6, 2], [8, 0.5], [10, 1.5]];
const OBSTACLE = 1.0; // half size of an obstacle
const TRAIL = 4000;
const SPEED_MAX = 3;

interface Obstacle { x: number; y: number }

class Robot {
  stream: Stream;
  plan: number[][];
  next = 0;
  t = 0;
  done = false;
  retargets = 0;
  minSpeed = Infinity;
  speed = 0;
  trail = new Float64Array(3 * TRAIL); // x, y, speed
  trailN = 0;
  k = makeKinematics(2);
  planned?: Curve;
  planBuf = new Float64Array(0);
  log: string[] = [];
  constructor(readonly label: string, readonly rule: 'threePoint' | 'catmullRom', readonly color: string) {
    this.stream = new Stream({ dim: 2, rule, knots: 'power', beta: 0.5, history: 64 });
    this.plan = WAYPOINTS.map((p) => p.slice());
    this.restart();
  }
  restart(): void {
    this.stream.reset();
    this.plan = WAYPOINTS.map((p) => p.slice());
    this.next = 0;
    this.t = 0;
    this.done = false;
    this.retargets = 0;
    this.minSpeed = Infinity;
    this.trailN = 0;
    this.log = [];
    while (this.stream.segments() < 1) this.stream.push(this.plan[this.next++]!);
    this.replan();
  }
  // The planned path from here on: the batch curve through the plan (dotted).
  replan(): void {
    const pts = this.plan;
    this.planned = this.rule === 'threePoint' ? new ThreePointSpline(pts, { beta: 0.5 }) : new CatmullRomSpline(pts, { beta: 0.5 });
    const need = this.planned.sampleCount(16) * 2;
    if (this.planBuf.length !== need) this.planBuf = new Float64Array(need);
    this.planned.sample(16, this.planBuf);
  }
  // The waypoint the robot is heading for: the end of the segment its clock is in.
  target(): number {
    const s = this.stream;
    for (let i = s.segments(); i-- > 0;) {
      const seg = s.segment(i);
      if (seg.skipped() || seg.t0 > this.t) continue;
      if (this.t > seg.t1()) return -1;
      const e = seg.end();
      for (let j = 0; j < this.plan.length; ++j)
        if (Math.abs(e[0]! - this.plan[j]![0]!) < 1e-9 && Math.abs(e[1]! - this.plan[j]![1]!) < 1e-9) return j;
      return -1;
    }
    return -1;
  }
  step(dt: number, blocked: (p: number[]) => boolean): void {
    if (this.done) return;
    const s = this.stream, n = this.plan.length;
    this.t += dt;
    // the planner hands over a waypoint whenever the robot enters the newest final segment
    if (this.next < n && this.t >= s.segment(s.segments() - 1).t0) s.push(this.plan[this.next++]!);
    if (this.next === n && s.lag() > 0) s.finish(); // CR: the goal needs no point after it
    // heading for a blocked waypoint: retarget now, mid-segment, to an evasion point
    const j = this.target();
    if (j > 0 && j < n - 1 && blocked(this.plan[j]!)) {
      const ev = this.evasion(j, blocked);
      const st = s.retarget(ev, this.t);
      if (st === Status.ok) {
        this.plan[j] = ev;
        this.next = j + 1; // the old plan after this point was dropped
        ++this.retargets;
        this.log.push(`t = ${this.t.toFixed(2)}: retarget to (${ev[0]!.toFixed(2)}, ${ev[1]!.toFixed(2)})`);
        this.replan();
      } else {
        this.log.push(`t = ${this.t.toFixed(2)}: retarget rejected (${st})`);
      }
    }
    s.sample(this.t, this.k);
    const v = this.k.velocity;
    this.speed = Math.hypot(v[0]!, v[1]!);
    if (this.t > dt) this.minSpeed = Math.min(this.minSpeed, this.speed);
    if (this.trailN < TRAIL) {
      this.trail[3 * this.trailN] = this.k.position[0]!;
      this.trail[3 * this.trailN + 1] = this.k.position[1]!;
      this.trail[3 * this.trailN + 2] = this.speed;
      ++this.trailN;
    }
    if (this.next === n && s.lag() === 0 && this.t >= s.readyUntil()) this.done = true;
  }
  // Out of the obstacle, to the side away from its centre (perpendicular to the path if the
  // waypoint is the centre itself).
  evasion(j: number, blocked: (p: number[]) => boolean): number[] {
    const p = this.plan[j]!, a = this.plan[j - 1]!, b = this.plan[j + 1]!;
    let nx = -(b[1]! - a[1]!), ny = b[0]! - a[0]!;
    const l = Math.hypot(nx, ny) || 1;
    nx /= l;
    ny /= l;
    for (let d = 0.5; d < 6; d += 0.25) {
      for (const sgn of [-1, 1]) {
        const q = [p[0]! + sgn * nx * d, p[1]! + sgn * ny * d];
        if (!blocked(q)) return q;
      }
    }
    return [p[0]! + nx * 3, p[1]! + ny * 3];
  }
}

export class RobotView implements View {
  readonly name = 'robot';
  readonly world: Box = { x0: -0.6, y0: -2.6, x1: 10.6, y1: 3.6 };
  private robots = [new Robot('TPS, β = 0.5', 'threePoint', '#2563eb'), new Robot('CR, centripetal', 'catmullRom', '#dc2626')];
  private obstacles: Obstacle[] = [];
  private userObstacle = false;
  private auto = true;
  private pace = 1;
  private doneFor = 0;
  private readout?: HTMLElement;

  mount(panel: HTMLElement): void {
    this.readout = el('div', { class: 'readout', id: 'readout' });
    const pace = el('input', { type: 'range', min: '0.25', max: '3', step: '0.25', value: String(this.pace) });
    pace.addEventListener('input', () => { this.pace = Number(pace.value); });
    panel.append(
      el('h2', {}, 'Robot (figure 6)'),
      el('p', {}, 'Two robots follow the waypoints: recursive TPS (β = 0.5) and centripetal CR. Click or tap to drop an obstacle on a waypoint ahead: the robot heading for it retargets mid-segment to an evasion point (sect. 4) and keeps moving, C1.'),
      el('p', {}, 'Dotted: the plan. Solid: the path taken, coloured by speed.'),
      el('div', { class: 'legend' }), el('div', { class: 'row' }, el('span', {}, 'slow'), el('span', { style: 'margin-left:auto' }, `fast (${SPEED_MAX}/s)`)),
      checkbox('drop an obstacle by itself on waypoint 2', '#9ca3af', this.auto, (v) => { this.auto = v; }),
      el('div', { class: 'row' }, el('label', {}, 'pace'), pace),
      this.readout,
      el('div', { class: 'row' }, button('restart', () => this.restart())));
  }
  unmount(): void {}

  private restart(): void {
    this.obstacles = [];
    this.userObstacle = false;
    this.doneFor = 0;
    for (const r of this.robots) r.restart();
  }
  private blocked = (p: number[]): boolean =>
    this.obstacles.some((o) => Math.abs(p[0]! - o.x) < OBSTACLE + 0.2 && Math.abs(p[1]! - o.y) < OBSTACLE + 0.2);

  pointerDown(x: number, y: number): void {
    this.obstacles.push({ x, y });
    this.userObstacle = true;
  }
  pointerMove(): void {}
  pointerUp(): void {}

  frame(g: Graphics, _now: number, dt: number): void {
    const step = Math.min(dt, 0.05) * this.pace;
    // the paper's scenario by itself: halfway to waypoint 2 an obstacle appears there
    const tps = this.robots[0]!;
    if (this.auto && !this.userObstacle && this.obstacles.length === 0 && tps.target() === 2) {
      const seg = tps.stream.segment(tps.stream.segments() - 1);
      if (tps.t >= seg.t0 + 0.5 * seg.h || tps.stream.segments() > 2) this.obstacles.push({ x: WAYPOINTS[2]![0]!, y: WAYPOINTS[2]![1]! });
    }
    for (const r of this.robots) r.step(step, this.blocked);
    if (this.robots.every((r) => r.done)) {
      this.doneFor += dt;
      if (this.doneFor > 2.5) this.restart();
    }
    g.grid(this.world, 1);
    const ctx = g.ctx;
    for (const o of this.obstacles) {
      ctx.fillStyle = '#9ca3af';
      ctx.fillRect(g.sx(o.x - OBSTACLE), g.sy(o.y + OBSTACLE), 2 * OBSTACLE * g.scale, 2 * OBSTACLE * g.scale);
    }
    for (const r of this.robots) {
      g.polyline(r.planBuf, 0, r.planBuf.length / 2, r.color + '88', 1.5, [2, 5]);
      // the path taken, coloured by speed
      ctx.lineWidth = 3.5;
      ctx.lineCap = 'round';
      for (let i = 1; i < r.trailN; ++i) {
        ctx.beginPath();
        ctx.moveTo(g.sx(r.trail[3 * i - 3]!), g.sy(r.trail[3 * i - 2]!));
        ctx.lineTo(g.sx(r.trail[3 * i]!), g.sy(r.trail[3 * i + 1]!));
        ctx.strokeStyle = speedColor(r.trail[3 * i + 2]! / SPEED_MAX);
        ctx.stroke();
      }
      ctx.lineWidth = 1;
      // the robot, with its velocity
      const p = r.k.position, v = r.k.velocity;
      ctx.beginPath();
      ctx.moveTo(g.sx(p[0]!), g.sy(p[1]!));
      ctx.lineTo(g.sx(p[0]! + 0.4 * v[0]!), g.sy(p[1]! + 0.4 * v[1]!));
      ctx.strokeStyle = r.color;
      ctx.lineWidth = 2;
      ctx.stroke();
      g.dot(p[0]!, p[1]!, 8, r.color, '#fff');
    }
    WAYPOINTS.forEach((w, i) => {
      g.dot(w[0]!, w[1]!, 5, '#fff', '#111827');
      g.text(`P${i}`, w[0]! + 0.15, w[1]! + 0.2);
    });
    if (this.readout) {
      this.readout.innerHTML = this.robots.map((r) =>
        `<div><span class="swatch" style="background:${r.color}"></span>${r.label}: speed <b>${r.speed.toFixed(2)}</b>, lowest <b>${Number.isFinite(r.minSpeed) ? r.minSpeed.toFixed(2) : '-'}</b>, retargets ${r.retargets}${r.done ? ' · at the goal' : ''}</div>` +
        r.log.slice(-2).map((s) => `<div style="color:#6b7280">${s}</div>`).join('')).join('');
    }
  }

  probe(g: Graphics): Record<string, unknown> {
    return {
      retargets: this.robots.map((r) => r.retargets),
      minSpeed: this.robots.map((r) => r.minSpeed),
      t: this.robots.map((r) => r.t),
      waypoints: WAYPOINTS.map((w) => [g.sx(w[0]!), g.sy(w[1]!)]),
      obstacles: this.obstacles.length,
    };
  }
}
