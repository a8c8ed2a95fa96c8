// What every view of the page shares: the world-to-screen transform, drawing helpers, and the
// interface main.ts drives (pointer input in world coordinates, one draw per animation frame).

export interface Box { x0: number; y0: number; x1: number; y1: number }

export interface View {
  readonly name: string;
  readonly world: Box; // the region that is fitted into the canvas
  mount(panel: HTMLElement): void; // build the controls
  unmount(): void;
  pointerDown(x: number, y: number, e: PointerEvent): void;
  pointerMove(x: number, y: number, e: PointerEvent): void;
  pointerUp(x: number, y: number, e: PointerEvent): void;
  frame(g: Graphics, now: number, dt: number): void; // now, dt in seconds
  // for the browser test: screen positions of what can be dragged, and counters
  probe(g: Graphics): Record<string, unknown>;
}

// Canvas 2D context with the world transform (y up), in CSS pixels.
export class Graphics {
  readonly ctx: CanvasRenderingContext2D;
  width = 1; // CSS pixels
  height = 1;
  scale = 1; // CSS pixels per world unit
  ox = 0;
  oy = 0;
  constructor(readonly canvas: HTMLCanvasElement) {
    const ctx = canvas.getContext('2d');
    if (!ctx) throw new Error('threepoint demo: no 2D canvas context');
    this.ctx = ctx;
  }
  // Fit `world` into the canvas, keeping the aspect ratio; handles device pixel ratio.
  fit(world: Box): void {
    const dpr = window.devicePixelRatio || 1;
    const w = Math.max(1, this.canvas.clientWidth), h = Math.max(1, this.canvas.clientHeight);
    if (this.canvas.width !== Math.round(w * dpr) || this.canvas.height !== Math.round(h * dpr)) {
      this.canvas.width = Math.round(w * dpr);
      this.canvas.height = Math.round(h * dpr);
    }
    this.width = w;
    this.height = h;
    const pad = 24;
    const ww = world.x1 - world.x0, wh = world.y1 - world.y0;
    this.scale = Math.min((w - 2 * pad) / ww, (h - 2 * pad) / wh);
    this.ox = (w - ww * this.scale) / 2 - world.x0 * this.scale;
    this.oy = (h + wh * this.scale) / 2 + world.y0 * this.scale;
    this.ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
    this.ctx.clearRect(0, 0, w, h);
  }
  sx(x: number): number { return this.ox + x * this.scale; }
  sy(y: number): number { return this.oy - y * this.scale; }
  wx(px: number): number { return (px - this.ox) / this.scale; }
  wy(py: number): number { return (this.oy - py) / this.scale; }

  // A polyline through flat xy pairs (world), from point `from` to `to` (exclusive).
  polyline(xy: ArrayLike<number>, from: number, to: number, color: string, width: number, dash: number[] = []): void {
    if (to - from < 2) return;
    const c = this.ctx;
    c.beginPath();
    c.moveTo(this.sx(xy[2 * from]!), this.sy(xy[2 * from + 1]!));
    for (let i = from + 1; i < to; ++i) c.lineTo(this.sx(xy[2 * i]!), this.sy(xy[2 * i + 1]!));
    c.strokeStyle = color;
    c.lineWidth = width;
    c.setLineDash(dash);
    c.lineJoin = 'round';
    c.lineCap = 'round';
    c.stroke();
    c.setLineDash([]);
  }
  dot(x: number, y: number, r: number, fill: string, stroke?: string): void {
    const c = this.ctx;
    c.beginPath();
    c.arc(this.sx(x), this.sy(y), r, 0, 2 * Math.PI);
    c.fillStyle = fill;
    c.fill();
    if (stroke) {
      c.strokeStyle = stroke;
      c.lineWidth = 1.5;
      c.stroke();
    }
  }
  text(s: string, x: number, y: number, color = '#6b7280', align: CanvasTextAlign = 'left'): void {
    const c = this.ctx;
    c.font = '12px system-ui, sans-serif';
    c.fillStyle = color;
    c.textAlign = align;
    c.fillText(s, this.sx(x), this.sy(y));
  }
  grid(world: Box, step: number): void {
    const c = this.ctx;
    c.beginPath();
    for (let x = Math.ceil(world.x0 / step) * step; x <= world.x1; x += step) {
      c.moveTo(this.sx(x), this.sy(world.y0));
      c.lineTo(this.sx(x), this.sy(world.y1));
    }
    for (let y = Math.ceil(world.y0 / step) * step; y <= world.y1; y += step) {
      c.moveTo(this.sx(world.x0), this.sy(y));
      c.lineTo(this.sx(world.x1), this.sy(y));
    }
    c.strokeStyle = '#eef2f7';
    c.lineWidth = 1;
    c.stroke();
  }
}

// Small DOM helpers for the panels.
export function el<K extends keyof HTMLElementTagNameMap>(tag: K, attrs: Record<string, string> = {}, ...children: (Node | string)[]): HTMLElementTagNameMap[K] {
  const e = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs)) e.setAttribute(k, v);
  for (const c of children) e.append(c);
  return e;
}

export function slider(label: string, min: number, max: number, step: number, value: number, onInput: (v: number) => void,
  cls = ''): { row: HTMLElement; input: HTMLInputElement; out: HTMLElement } {
  const input = el('input', { type: 'range', min: String(min), max: String(max), step: String(step), value: String(value), class: cls });
  const out = el('span', {}, value.toFixed(2));
  input.addEventListener('input', () => {
    const v = Number(input.value);
    out.textContent = v.toFixed(2);
    onInput(v);
  });
  const row = el('div', {}, el('div', { class: 'row' }, el('label', {}, label), out), input);
  return { row, input, out };
}

export function checkbox(label: string, color: string, checked: boolean, onChange: (v: boolean) => void): HTMLElement {
  const input = el('input', { type: 'checkbox' });
  input.checked = checked;
  input.addEventListener('change', () => onChange(input.checked));
  return el('div', { class: 'row' }, el('label', {}, input, ' ', el('span', { class: 'swatch', style: `background:${color}` }), label));
}

// Slow (dark violet) to fast (yellow): the viridis colour map in five stops.
const stops = [[68, 1, 84], [59, 82, 139], [33, 145, 140], [94, 201, 98], [253, 231, 37]];
export function speedColor(f: number): string {
  const x = Math.min(1, Math.max(0, f)) * (stops.length - 1);
  const i = Math.min(stops.length - 2, Math.floor(x)), u = x - i;
  const a = stops[i]!, b = stops[i + 1]!;
  return `rgb(${Math.round(a[0]! + u * (b[0]! - a[0]!))},${Math.round(a[1]! + u * (b[1]! - a[1]!))},${Math.round(a[2]! + u * (b[2]! - a[2]!))})`;
}
