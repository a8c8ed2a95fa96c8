// The real-time stream (stream.hpp): push points as they arrive, sample at any moment, change the
// next point during an ongoing interpolation (paper sect. 4). Fixed-size state; after
// construction nothing allocates, the status-returning calls throw nothing, and every call takes
// bounded time. Policy: docs/streaming.md.
import { powerInterval, type Interval, type KnotRule } from './knotRules.js';
import { allFinite, copy, norm, sub, type Point, type PointLike } from './point.js';
import { HermiteSegment, makeKinematics, type Kinematics } from './segment.js';
import { InvalidInput, Status } from './status.js';
import {
  catmullRomTangent, chordQuotient, copyQuotient, knotTangent, makeQuotient, threePointTangent, uniformScale,
  type ChordQuotient, type EndCondition, type EndConditionLike, type TangentRule,
} from './tangentRules.js';

export interface StreamOptions {
  dim?: number; // coordinates per point (C++: the template parameter N); default 2
  rule?: TangentRule; // default 'threePoint'
  knots?: KnotRule; // uniform (alpha), power (beta) or times (push with a time); default 'uniform'
  alpha?: number; // uniform knots: eq. (2) / (3); unset: 1 for TPS, 0.5 for CR (the classic alpha)
  beta?: number; // power knots: s = |D|^beta, eq. (7); default 0.5
  timeScale?: number; // parameter-driven clock: a segment lasts f (uniform) or f s_r (power); default 1
  start?: EndConditionLike; // default extend
  end?: EndConditionLike; // CR: used by finish() for the last segment; default extend
  horizon?: number; // how far the output may run past the newest ready point, then it holds; <= 0: the newest segment's length
  retargetBeta0?: number; // 0: retarget is C1 (eq. 12 with beta_0 = 0); otherwise G1 with m = P' / |P'|^beta_0
  catchUp?: number; // times: a late segment lasts at least this fraction of its data interval; default 0.5
  history?: number; // segments kept; a push that would drop one the clock has not passed is refused; default 16
}

export interface StreamSettings {
  readonly dim: number;
  readonly rule: TangentRule;
  readonly knots: KnotRule;
  readonly alpha: number | undefined; // undefined: 1 for TPS, 0.5 for CR (C++: an empty std::optional)
  readonly beta: number;
  readonly timeScale: number;
  readonly start: Readonly<EndCondition>;
  readonly end: Readonly<EndCondition>;
  readonly horizon: number;
  readonly retargetBeta0: number;
  readonly catchUp: number;
  readonly history: number;
}

function bad(what: string): never {
  throw new InvalidInput(Status.badParameter, 'threepoint stream: ' + what);
}

function settingsOf(o: StreamOptions): StreamSettings {
  const dim = o.dim ?? 2;
  if (!(Number.isInteger(dim) && dim >= 1)) throw new InvalidInput(Status.sizeMismatch, `threepoint stream: dim must be a positive integer, got ${dim}`);
  const rule = o.rule ?? 'threePoint';
  if (rule !== 'threePoint' && rule !== 'catmullRom') bad(`rule must be 'threePoint' or 'catmullRom', got ${String(rule)}`);
  const knots = o.knots ?? 'uniform';
  if (knots !== 'uniform' && knots !== 'power' && knots !== 'times') bad(`knots must be 'uniform', 'power' or 'times', got ${String(knots)}`);
  const alpha = o.alpha, beta = o.beta ?? 0.5, timeScale = o.timeScale ?? 1, horizon = o.horizon ?? 0;
  const retargetBeta0 = o.retargetBeta0 ?? 0, catchUp = o.catchUp ?? 0.5, history = o.history ?? 16;
  if (alpha !== undefined && !Number.isFinite(alpha)) throw new InvalidInput(Status.notFinite, 'threepoint stream: alpha is not finite');
  if (!Number.isFinite(beta) || beta < 0) bad('beta must be finite and >= 0');
  if (!Number.isFinite(timeScale) || !(timeScale > 0)) bad('timeScale must be finite and > 0');
  if (!Number.isFinite(horizon)) bad('horizon must be finite');
  if (horizon > 0 && !Number.isFinite(1 / horizon)) bad('horizon is too small: its reciprocal overflows');
  if (!Number.isFinite(retargetBeta0) || retargetBeta0 < 0) bad('retargetBeta0 must be finite and >= 0');
  if (!Number.isFinite(catchUp) || !(catchUp > 0) || catchUp > 1) bad('catchUp must be in (0, 1]');
  if (!(Number.isInteger(history) && history >= 4)) bad('history must be an integer of at least 4 segments');
  if (history > 2 ** 30) bad('history is too large for a ring of segments (at most 2^30)');
  const start = endOf(o.start, 'start', dim), end = endOf(o.end, 'end', dim);
  return { dim, rule, knots, alpha, beta, timeScale, start, end, horizon, retargetBeta0, catchUp, history };
}

function endOf(e: EndConditionLike | undefined, name: string, dim: number): EndCondition {
  const kind = e?.kind ?? 'extend';
  if (kind !== 'extend' && kind !== 'zero' && kind !== 'tangent') bad(`${name}: kind must be 'extend', 'zero' or 'tangent', got ${String(kind)}`);
  const tangent = new Float64Array(dim);
  if (kind === 'tangent') {
    const t = e?.tangent;
    if (t === undefined || t.length !== dim)
      throw new InvalidInput(Status.sizeMismatch, `threepoint stream: ${name}.tangent needs ${dim} coordinates, got ${t?.length ?? 'none'}`);
    copy(t, tangent);
    if (!allFinite(tangent, dim)) throw new InvalidInput(Status.notFinite, `threepoint stream: ${name} tangent is not finite`);
  }
  return { kind, tangent };
}

// A segment the stream may keep: position, velocity and acceleration finite at every w in [0, 1]:
// 16 M, 16 M / h and 16 M / h^2 finite for the largest coefficient M (C++: the static member
// well_formed, which says why 16).
function wellFormed(s: HermiteSegment): boolean {
  const N = s.dim, c = s.c, ih = s.invH;
  let big = 0;
  for (let k = 0; k < 4 * N; ++k) {
    const x = Math.abs(c[k]!);
    if (!(x <= big)) big = x; // a NaN stays: nothing compares above it
    if (Number.isNaN(big)) return false;
  }
  const x = 16 * big, v = x * ih;
  return Number.isFinite(x) && Number.isFinite(v) && Number.isFinite(v * ih);
}
// The tail from an anchor with tangent m over horizon H stays finite (position, acceleration)
// (C++: the static member tail_ok).
function tailOk(m: PointLike, H: number, N: number): boolean {
  const invH = 1 / H; // the acceleration is (-1/H) m, as tailAfter computes it
  for (let i = 0; i < N; ++i)
    if (!Number.isFinite(m[i]! * H) || !Number.isFinite(m[i]! * invH)) return false;
  return true;
}

export class Stream {
  private readonly opt_: StreamSettings;
  private readonly N: number;
  private readonly ring_: HermiteSegment[] = [];
  private head_ = 0;
  private mask_ = 0;
  private count_ = 0;
  // the anchor: the end of the final curve (knot, point, tangent)
  private ka_ = 0;
  private readonly pa_: Float64Array;
  private readonly ma_: Float64Array;
  private maKnown_ = false;
  private anchorDataTime_ = 0;
  private lastDataTime_ = 0;
  private lastH_ = 0;
  // CR: the newest point, whose segment is not final yet, and the chord to it
  private hasPending_ = false;
  private readonly pp_: Float64Array;
  private pendingDataTime_ = 0;
  private readonly qp_: ChordQuotient;
  private hasClock_ = false;
  private clock_ = 0;
  private countPoints_ = 0;
  private pushed_ = 0;
  // scratch, so that no call allocates (the C++ locals)
  private readonly in_: Float64Array; // the caller's point
  private readonly d_: Float64Array;
  private readonly di_: Float64Array; // interval()'s chord
  private readonly m0_: Float64Array;
  private readonly m1_: Float64Array;
  private readonly mr_: Float64Array;
  private readonly q_: ChordQuotient;
  private readonly qpl_: ChordQuotient;
  private readonly absent_: ChordQuotient;
  private readonly iv_: Interval = { h: 0 };
  private readonly k_: Kinematics; // sample / evaluate
  private readonly kt_: Kinematics; // the tail at the clock (pendingChord)
  private readonly kf_: Kinematics; // resumeState: where the curve goes on from
  private readonly kr_: Kinematics; // retarget
  private readonly k0_: Kinematics; // retarget: the start of the current segment
  private readonly ta_: Kinematics; // commitTail
  private readonly tb_: Kinematics;
  private readonly tc_: Kinematics;
  private readonly seg_: HermiteSegment; // the segment a call would append (candidate)
  private readonly cut_: HermiteSegment; // retarget: the current segment cut at `at`
  private readonly tseg_: HermiteSegment; // commitTail: one piece of the tail

  // Validates the options (throws InvalidInput) and allocates the fixed state.
  constructor(options: StreamOptions = {}) {
    const o = settingsOf(options);
    this.opt_ = o;
    const N = (this.N = o.dim);
    const v = (): Float64Array => new Float64Array(N);
    this.pa_ = v(); this.ma_ = v(); this.pp_ = v(); this.in_ = v(); this.d_ = v(); this.di_ = v();
    this.m0_ = v(); this.m1_ = v(); this.mr_ = v();
    this.qp_ = chordQuotient(N); this.q_ = chordQuotient(N); this.qpl_ = chordQuotient(N); this.absent_ = chordQuotient(N);
    this.k_ = makeKinematics(N); this.kt_ = makeKinematics(N); this.kf_ = makeKinematics(N); this.kr_ = makeKinematics(N);
    this.k0_ = makeKinematics(N); this.ta_ = makeKinematics(N); this.tb_ = makeKinematics(N); this.tc_ = makeKinematics(N);
    this.seg_ = new HermiteSegment(N); this.cut_ = new HermiteSegment(N); this.tseg_ = new HermiteSegment(N);
    if (o.start.kind === 'tangent' && !tailOk(o.start.tangent, this.horizon(), N))
      bad('start tangent too large for the horizon (its extrapolation overflows)');
    // storage rounded up to a power of two, so that a ring index is a mask, not a division
    let storage = 1;
    while (storage < o.history) storage *= 2;
    for (let i = 0; i < storage; ++i) this.ring_.push(new HermiteSegment(N));
    this.mask_ = storage - 1;
  }

  settings(): StreamSettings { return this.opt_; }
  timed(): boolean { return this.opt_.knots === 'times'; }
  get dim(): number { return this.N; }

  // ---- pushing ---------------------------------------------------------------------------
  // push(p) for parameter-driven streams, push(p, time) for timestamped ones (the two C++
  // overloads). Returns a status; a rejected call leaves the state exactly as it was.
  push(p: PointLike, time?: number): Status {
    if (p.length !== this.N) return Status.sizeMismatch;
    if (time === undefined) {
      if (this.timed()) return Status.badParameter; // a timed stream needs push(p, time)
      return this.pushImpl(copy(p, this.in_), 0);
    }
    if (!this.timed()) return Status.badParameter; // only a timed stream takes times
    if (!Number.isFinite(time)) return Status.notFinite;
    if (this.countPoints_ > 0 && !(time > this.lastDataTime_)) return Status.notIncreasing;
    return this.pushImpl(copy(p, this.in_), time);
  }
  // The same, throwing InvalidInput that names the argument.
  pushOrThrow(p: PointLike, time?: number): void {
    const s = this.push(p, time);
    if (s !== Status.ok) throw new InvalidInput(s, 'threepoint stream: push rejected: ' + this.explain(s, p, time, 'time'));
  }

  // The stream ends: CR's pending segment becomes final with the end condition (options.end),
  // as the batch curve's last segment. TPS has nothing pending. Later pushes continue from there.
  finish(): Status {
    if (!this.hasPending_) return Status.ok;
    const late = this.hasClock_ && this.clock_ > this.ka_; // the output already ran past the anchor: rejoin first
    const qp = this.qpl_;
    const s = this.pendingChord(late, qp);
    if (s !== Status.ok) return s;
    const seg = this.seg_, mp = this.m1_;
    if (qp.present) {
      const o = this.opt_;
      knotTangent(o.rule, qp, this.absent_, this.scale(), o.start, o.end, mp);
      const c = this.candidate(late, qp.h, this.pp_, mp, seg);
      if (c !== Status.ok) return c;
    }
    if (!this.roomFor((late ? this.tailPieces(this.clock_) : 0) + (qp.present ? 1 : 0), this.count_)) return Status.historyFull;
    if (late) this.commitTail(this.clock_);
    copyQuotient(qp, this.qp_);
    this.hasPending_ = false;
    if (qp.present) this.finalizePending(seg, mp);
    return Status.ok;
  }

  // ---- sampling --------------------------------------------------------------------------
  // Position, velocity and acceleration at t (velocity per unit of t). Advances the clock to t
  // if t is later; the clock decides where a late point rejoins (docs/streaming.md).
  sample(t: number, out: Kinematics): Status {
    const s = this.peek(t, out);
    if (s === Status.ok && (!this.hasClock_ || t > this.clock_)) {
      this.clock_ = t;
      this.hasClock_ = true;
    }
    return s;
  }
  evaluate(t: number, derivative: number, out: Point): Status {
    if (derivative !== 0 && derivative !== 1 && derivative !== 2) return Status.badParameter;
    if (out.length < this.N) return Status.sizeMismatch;
    const k = this.k_;
    const s = this.sample(t, k);
    if (s !== Status.ok) return s;
    out.set(derivative === 0 ? k.position : derivative === 1 ? k.velocity : k.acceleration);
    return Status.ok;
  }
  // The same without moving the clock. The segment and tail formulas are written out here (as
  // HermiteSegment.kinematicsAt and tailAt) so that the hot path passes no double to a call that
  // might not be inlined: such a double would be boxed, an allocation.
  peek(t: number, out: Kinematics): Status {
    if (this.countPoints_ === 0) return Status.notReady;
    if (!Number.isFinite(t)) return Status.notFinite;
    const count = this.count_, ring = this.ring_, mask = this.mask_, head = this.head_;
    if (t < (count > 0 ? ring[head]!.t0 : this.ka_)) return Status.outOfDomain; // domainBegin()
    const N = this.N, P = out.position, V = out.velocity, A = out.acceleration;
    if (t > this.ka_ || count === 0) { // tailAt(t)
      const o = this.opt_;
      const H = o.horizon > 0 ? o.horizon : this.lastH_ > 0 ? this.lastH_ : this.hasPending_ ? this.qp_.h : o.timeScale;
      const known = this.maKnown_, pa = this.pa_, ma = this.ma_;
      let tau = t - this.ka_;
      if (tau < 0) tau = 0;
      if (tau < H) {
        const f = tau - tau * tau / (2 * H), v = 1 - tau / H, a = -1 / H;
        for (let i = 0; i < N; ++i) {
          const m = known ? ma[i]! : 0;
          P[i] = pa[i]! + f * m;
          V[i] = v * m;
          A[i] = a * m;
        }
      } else {
        const f = H / 2;
        for (let i = 0; i < N; ++i) {
          P[i] = pa[i]! + f * (known ? ma[i]! : 0);
          V[i] = 0;
          A[i] = 0;
        }
      }
      return Status.ok;
    }
    // find(t): the newest retained segment containing t
    let seg = ring[head]!;
    for (let i = count; i-- > 0;) {
      const si = ring[(head + i) & mask]!;
      if (si.h > 0 && si.t0 <= t) {
        seg = si;
        break;
      }
    }
    // kinematicsAt(local(t))
    const ih = seg.invH, c = seg.c;
    const w = seg.h > 0 ? (t - seg.t0) * ih : 0;
    for (let i = 0; i < N; ++i) {
      const c0 = c[i]!, c1 = c[N + i]!, c2 = c[2 * N + i]!, c3 = c[3 * N + i]!;
      P[i] = c0 + w * (c1 + w * (c2 + w * c3));
      V[i] = (c1 + w * (2 * c2 + w * (3 * c3))) * ih;
      A[i] = ((2 * c2 + 6 * w * c3) * ih) * ih;
    }
    return Status.ok;
  }

  // ---- retarget (paper sect. 4) -------------------------------------------------------------
  // Stop the current segment at `at` and continue from the position and velocity there toward
  // p (eq. 12 for TPS, eq. 13 for CR, both the Hermite with start tangent P', ERRATA B8). `at`
  // must not precede the clock and must lie in the segment the clock is in. Points pushed after
  // the current segment belonged to the old plan and are dropped. retarget(p, at) for
  // parameter-driven streams, retarget(p, at, time) for timestamped ones.
  retarget(p: PointLike, at: number, time?: number): Status {
    if (p.length !== this.N) return Status.sizeMismatch;
    if (time === undefined) {
      if (this.timed()) return Status.badParameter;
      return this.retargetImpl(copy(p, this.in_), at, 0);
    }
    if (!this.timed()) return Status.badParameter;
    if (!Number.isFinite(time)) return Status.notFinite;
    if (Number.isFinite(at) && !(time > at)) return Status.notIncreasing;
    return this.retargetImpl(copy(p, this.in_), at, time);
  }
  retargetOrThrow(p: PointLike, at: number, time?: number): void {
    const s = this.retarget(p, at, time);
    if (s !== Status.ok) throw new InvalidInput(s, 'threepoint stream: retarget rejected: ' + this.explain(s, p, time, 'time', at));
  }

  // ---- what the stream knows -----------------------------------------------------------------
  pushed(): number { return this.pushed_; }
  segments(): number { return this.count_; } // retained, final segments
  segment(i: number): HermiteSegment { // 0 = oldest
    if (!(Number.isInteger(i) && i >= 0 && i < this.count_)) throw new RangeError(`threepoint stream: segment index i = ${i} is outside [0, ${this.count_})`);
    return this.ringAt(i);
  }
  // Points a segment needs beyond its end point before it is final: TPS 0, CR 1.
  latencyPoints(): number { return this.opt_.rule === 'threePoint' ? 0 : 1; }
  // The curve is final up to here; past it the output extrapolates (docs/streaming.md).
  readyUntil(): number { return this.ka_; }
  // The knot of the newest point (for CR one interval past readyUntil()).
  newestKnot(): number { return this.hasPending_ ? this.ka_ + this.qp_.h : this.ka_; }
  // How far the final curve runs behind the newest point, in the curve parameter.
  lag(): number { return this.newestKnot() - this.readyUntil(); }
  clock(): number { return this.hasClock_ ? this.clock_ : -Infinity; }
  domainBegin(): number { return this.count_ > 0 ? this.ringAt(0).t0 : this.ka_; }
  ready(): boolean { return this.countPoints_ > 0; }

  // Back to the state after construction, keeping the ring's allocation.
  reset(): void {
    this.head_ = this.count_ = 0;
    this.ka_ = this.anchorDataTime_ = this.lastDataTime_ = this.lastH_ = this.pendingDataTime_ = this.clock_ = 0;
    this.pa_.fill(0); this.ma_.fill(0); this.pp_.fill(0);
    this.qp_.q.fill(0);
    this.qp_.h = 0;
    this.qp_.present = false;
    this.maKnown_ = this.hasPending_ = this.hasClock_ = false;
    this.countPoints_ = this.pushed_ = 0;
  }

  // ---- the ring of final segments -----------------------------------------------------------
  private ringAt(i: number): HermiteSegment {
    return this.ring_[(this.head_ + i) & this.mask_]!;
  }
  // Copies s into the ring (the slots are allocated once; s is a scratch segment).
  private append(s: HermiteSegment): void {
    if (this.count_ === this.opt_.history) { // drop the oldest
      this.head_ = (this.head_ + 1) & this.mask_;
      --this.count_;
    }
    this.ringAt(this.count_++).copyFrom(s);
  }
  // Whether k more segments fit when `count` are kept: every segment they would push out of the
  // ring must be behind the clock, so that nothing the output has not reached is lost.
  private roomFor(k: number, count: number): boolean {
    const cap = this.opt_.history;
    if (count + k <= cap) return true;
    if (count === 0) return true; // only new tail pieces (behind the clock) would go
    if (!this.hasClock_) return false;
    const drop = count + k - cap;
    return this.ringAt((drop < count ? drop : count) - 1).t1() <= this.clock_;
  }
  private horizonAfter(h: number): number {
    return this.opt_.horizon > 0 ? this.opt_.horizon : h;
  }

  // Newest retained segment containing t (right-continuous, skipped segments passed over).
  private find(t: number): number {
    let i = this.count_;
    while (i-- > 0) {
      const s = this.ringAt(i);
      if (!s.skipped() && s.t0 <= t) return i;
    }
    return 0;
  }

  // ---- the state past readyUntil(): extrapolate along the end tangent, then hold -----------
  // p = P_a + m (tau - tau^2 / 2H) for tau < H, velocity m (1 - tau/H): C1 into a stop at P_a + m H / 2.
  private horizon(): number {
    if (this.opt_.horizon > 0) return this.opt_.horizon;
    if (this.lastH_ > 0) return this.lastH_;
    return this.hasPending_ ? this.qp_.h : this.opt_.timeScale; // CR before its first final segment: the pending chord
  }
  private tailAt(t: number, k: Kinematics): Kinematics {
    return this.tailAfter(t - this.ka_, k);
  }
  private tailAfter(tau: number, k: Kinematics): Kinematics {
    const N = this.N, H = this.horizon(), known = this.maKnown_, pa = this.pa_, ma = this.ma_;
    if (tau < 0) tau = 0;
    if (tau < H) {
      const s = tau - tau * tau / (2 * H), v = 1 - tau / H, a = -1 / H;
      for (let i = 0; i < N; ++i) {
        const m = known ? ma[i]! : 0;
        k.position[i] = pa[i]! + s * m;
        k.velocity[i] = v * m;
        k.acceleration[i] = a * m;
      }
    } else {
      const s = H / 2;
      for (let i = 0; i < N; ++i) {
        const m = known ? ma[i]! : 0;
        k.position[i] = pa[i]! + s * m;
        k.velocity[i] = 0;
        k.acceleration[i] = 0;
      }
    }
    return k;
  }
  // Record the tail from readyUntil() to t as segments, and make t the new anchor (used when a
  // late point rejoins and by retarget inside the tail). A Hermite piece reproduces the quadratic.
  // The pieces get their lengths from tau, not from differences of knots, so that the chain stays
  // continuous even where k_a + H rounds to k_a (knots far larger than the horizon).
  private commitTail(t: number): void {
    const H = this.horizon(), tau = t - this.ka_;
    const tauEnd = tau < H ? tau : H;
    const a = this.tailAfter(0, this.ta_), b = this.tailAfter(tauEnd, this.tb_), c = this.tailAfter(tau, this.tc_);
    const piece = this.tseg_;
    if (tauEnd > 0) this.append(piece.set(this.ka_, tauEnd, a.position, b.position, a.velocity, b.velocity));
    if (tau > tauEnd) this.append(piece.set(this.ka_ + tauEnd, tau - tauEnd, b.position, c.position, b.velocity, c.velocity));
    this.ka_ = t;
    this.pa_.set(c.position);
    this.ma_.set(c.velocity);
    this.maKnown_ = true;
  }

  private tailPieces(t: number): number {
    const H = this.horizon(), tau = t - this.ka_;
    const tauEnd = tau < H ? tau : H;
    return (tauEnd > 0 ? 1 : 0) + (tau > tauEnd ? 1 : 0);
  }

  // ---- knots --------------------------------------------------------------------------------
  // Parameter length of the segment from `from` (at knot kFrom) to p, whose data time is `time`.
  private interval(from: Point, kFrom: number, dataFrom: number, p: Point, time: number, iv: Interval): Status {
    const o = this.opt_;
    if (o.knots === 'uniform') {
      iv.h = o.timeScale; // sect. 2: one unit per segment
      return Status.ok;
    }
    if (o.knots === 'power') { // eq. (7)
      const s = powerInterval(sub(p, from, this.di_), this.N, o.beta, iv);
      iv.h *= o.timeScale;
      return s !== Status.ok ? s : Number.isFinite(iv.h) ? Status.ok : Status.badParameter;
    }
    // times (ERRATA D): the data interval; a segment that starts late is shortened, but to no
    // less than catchUp of the data interval
    iv.h = time - kFrom;
    const floor = o.catchUp * (time - dataFrom);
    if (!(iv.h >= floor)) iv.h = floor;
    return Number.isFinite(iv.h) && iv.h > 0 ? Status.ok : Status.badParameter;
  }
  private scale(): number {
    const o = this.opt_;
    if (o.knots !== 'uniform') return 1;
    const alpha = o.alpha !== undefined ? o.alpha : o.rule === 'threePoint' ? 1 : 0.5;
    return uniformScale(o.rule, alpha);
  }

  // ---- push ---------------------------------------------------------------------------------
  private pushImpl(p: Point, time: number): Status {
    if (!allFinite(p, this.N)) return Status.notFinite;
    if (this.countPoints_ === 0) { // the first point: the anchor
      const start = this.opt_.start;
      this.ka_ = this.timed() ? time : 0;
      this.pa_.set(p);
      this.maKnown_ = start.kind !== 'extend';
      if (start.kind === 'tangent') this.ma_.set(start.tangent);
      else this.ma_.fill(0);
      this.anchorDataTime_ = this.lastDataTime_ = time;
      this.countPoints_ = 1;
      ++this.pushed_;
      return Status.ok;
    }
    return this.opt_.rule === 'threePoint' ? this.pushThreePoint(p, time) : this.pushCatmullRom(p, time);
  }

  // Where the curve goes on from, into `out`: the anchor, or for a late point the tail at the
  // clock, so that the output rejoins from where it is, C1 (docs/streaming.md).
  private resumeState(late: boolean, out: Kinematics): Kinematics {
    if (late) return this.tailAt(this.clock_, out);
    out.position.set(this.pa_);
    out.velocity.set(this.ma_);
    out.acceleration.fill(0);
    return out;
  }
  // The chord from there to p, into q (nothing changes).
  private chordTo(late: boolean, p: Point, time: number, q: ChordQuotient): Status {
    const from = this.resumeState(late, this.kf_).position;
    const s = this.interval(from, late ? this.clock_ : this.ka_, this.anchorDataTime_, p, time, this.iv_);
    if (s !== Status.ok) return s;
    makeQuotient(sub(p, from, this.d_), this.iv_.h, q);
    return allFinite(q.q, this.N) ? Status.ok : Status.badParameter;
  }
  // The segment the stream would append from where it goes on to `to` (length h, end tangent m1),
  // into seg, checked to stay finite, also in the tail that would follow it.
  private candidate(late: boolean, h: number, to: Point, m1: Point, seg: HermiteSegment): Status {
    const from = this.resumeState(late, this.kf_);
    seg.set(late ? this.clock_ : this.ka_, h, from.position, to, from.velocity, m1);
    return wellFormed(seg) && tailOk(m1, this.horizonAfter(h), this.N) ? Status.ok : Status.badParameter;
  }
  // The point is accepted: the tail already output is recorded, p is counted.
  private accept(late: boolean, time: number): void {
    if (late) this.commitTail(this.clock_);
    ++this.pushed_;
    this.lastDataTime_ = time;
  }

  // TPS: the segment anchor -> p is final as soon as p arrives (eq. 2 / 7.2.1 / ERRATA D).
  private pushThreePoint(p: Point, time: number): Status {
    const late = this.hasClock_ && this.clock_ > this.ka_;
    const q = this.q_;
    let s = this.chordTo(late, p, time, q);
    if (s !== Status.ok) return s;
    const seg = this.seg_, m1 = this.m1_;
    if (q.present) {
      threePointTangent(q, this.scale(), m1);
      if (!late && !this.maKnown_) { // the first segment: its start tangent from the start condition
        const m0 = knotTangent(this.opt_.rule, this.absent_, q, this.scale(), this.opt_.start, this.opt_.start, this.m0_);
        seg.set(this.ka_, q.h, this.pa_, p, m0, m1);
        s = wellFormed(seg) && tailOk(m1, this.horizonAfter(q.h), this.N) ? Status.ok : Status.badParameter;
      } else {
        s = this.candidate(late, q.h, p, m1, seg);
      }
      if (s !== Status.ok) return s;
    }
    if (!this.roomFor((late ? this.tailPieces(this.clock_) : 0) + (q.present ? 1 : 0), this.count_)) return Status.historyFull;
    this.accept(late, time);
    if (!q.present) return Status.ok; // repeated point under the power rule: skipped
    this.makeFinal(seg, q.h, p, m1, time);
    return Status.ok;
  }
  // seg (length h, ending at p with tangent m, data time `time`) is final; its end is the anchor.
  private makeFinal(seg: HermiteSegment, h: number, p: PointLike, m: PointLike, time: number): void {
    this.append(seg);
    this.ka_ = seg.t0 + h;
    this.lastH_ = h;
    this.pa_.set(p);
    this.ma_.set(m);
    this.maKnown_ = true;
    this.anchorDataTime_ = time;
    ++this.countPoints_;
  }

  // CR: the segment anchor -> pending becomes final when the point after it arrives (eq. 9).
  private pushCatmullRom(p: Point, time: number): Status {
    const late = this.hasClock_ && this.clock_ > this.ka_;
    const pieces = late ? this.tailPieces(this.clock_) : 0;
    if (!this.hasPending_) { // the first point after the anchor
      const q = this.q_;
      const s = this.chordTo(late, p, time, q);
      if (s !== Status.ok) return s;
      const m0 = q.present && !late && !this.maKnown_
        ? knotTangent(this.opt_.rule, this.absent_, q, this.scale(), this.opt_.start, this.opt_.start, this.m0_)
        : this.resumeState(late, this.kf_).velocity;
      // the horizon of the tail once p is pending (before the first final segment, its chord's)
      const H = this.opt_.horizon > 0 || this.lastH_ > 0 || !q.present ? this.horizon() : q.h;
      if (!tailOk(m0, H, this.N)) return Status.badParameter;
      if (!this.roomFor(pieces, this.count_)) return Status.historyFull;
      this.accept(late, time);
      if (!q.present) return Status.ok;
      this.ma_.set(m0);
      this.maKnown_ = true;
      this.setPending(p, time, q);
      return Status.ok;
    }
    // the chord anchor -> pending (from the clock for a late point), then pending -> p, which
    // decides the pending point's tangent (eq. 9); all computed first, committed once accepted
    const qp = this.qpl_;
    let s = this.pendingChord(late, qp);
    if (s !== Status.ok) return s;
    s = this.interval(this.pp_, (late ? this.clock_ : this.ka_) + qp.h, this.pendingDataTime_, p, time, this.iv_);
    if (s !== Status.ok) return s;
    const q = makeQuotient(sub(p, this.pp_, this.d_), this.iv_.h, this.q_);
    if (!allFinite(q.q, this.N)) return Status.badParameter;
    if (!q.present) { // repeated pending point under the power rule: skipped
      ++this.pushed_;
      this.lastDataTime_ = time;
      return Status.ok;
    }
    const seg = this.seg_, mp = this.m1_;
    if (qp.present) {
      catmullRomTangent(qp, q, this.scale(), mp);
      s = this.candidate(late, qp.h, this.pp_, mp, seg);
      if (s !== Status.ok) return s;
    }
    if (!this.roomFor(pieces + (qp.present ? 1 : 0), this.count_)) return Status.historyFull;
    this.accept(late, time);
    copyQuotient(qp, this.qp_);
    if (qp.present) this.finalizePending(seg, mp); // else the clock stands on the pending point itself
    this.setPending(p, time, q);
    return Status.ok;
  }
  // The chord anchor -> pending point, into `qp`: as it stands, or for a late point re-measured
  // from the clock (docs/streaming.md). Changes nothing.
  private pendingChord(late: boolean, qp: ChordQuotient): Status {
    if (!late) {
      copyQuotient(this.qp_, qp);
      return Status.ok;
    }
    const from = this.tailAt(this.clock_, this.kt_).position;
    const s = this.interval(from, this.clock_, this.anchorDataTime_, this.pp_, this.pendingDataTime_, this.iv_);
    if (s !== Status.ok) return s;
    makeQuotient(sub(this.pp_, from, this.d_), this.iv_.h, qp);
    return allFinite(qp.q, this.N) ? Status.ok : Status.badParameter;
  }
  // The segment anchor -> pending point (seg, end tangent mp) is final; the pending point is the anchor.
  private finalizePending(seg: HermiteSegment, mp: Point): void {
    this.makeFinal(seg, this.qp_.h, this.pp_, mp, this.pendingDataTime_);
  }
  private setPending(p: Point, time: number, q: ChordQuotient): void {
    this.pp_.set(p);
    this.pendingDataTime_ = time;
    copyQuotient(q, this.qp_);
    this.hasPending_ = true;
  }

  // ---- retarget -----------------------------------------------------------------------------
  private retargetImpl(p: Point, at: number, time: number): Status {
    const N = this.N;
    if (!allFinite(p, N)) return Status.notFinite;
    if (!Number.isFinite(at)) return Status.notFinite;
    if (this.countPoints_ === 0) return Status.notReady;
    // the current segment: the one the clock is in (the newest one before any sample)
    const lo = this.hasClock_ ? this.clock_ : this.count_ > 0 ? this.ringAt(this.count_ - 1).t0 : this.ka_;
    if (at < lo) return Status.outOfDomain;
    // inside the final curve the current segment ends at its knot; past it the tail is current
    if (lo < this.ka_ && this.count_ > 0 && at > this.ringAt(this.find(lo)).t1()) return Status.outOfDomain;
    const k = this.kr_;
    if (this.peek(at, k) !== Status.ok) return Status.outOfDomain;
    const speed = norm(k.velocity, N);
    const b0 = this.opt_.retargetBeta0;
    const m = this.mr_;
    if (b0 === 0 || !(speed > 0)) {
      m.set(k.velocity);
    } else {
      const f = 1 / Math.pow(speed, b0); // eq. 12, G1 for beta_0 != 0
      for (let i = 0; i < N; ++i) m[i] = f * k.velocity[i]!;
    }
    const s = this.interval(k.position, at, at, p, time, this.iv_);
    if (s !== Status.ok) return s;
    const h = this.iv_.h;
    const q = makeQuotient(sub(p, k.position, this.d_), h, this.q_);
    if (!allFinite(q.q, N) || !allFinite(m, N)) return Status.badParameter;
    // the plan: keep the history up to `at` (the current segment cut there), then the new segment
    const inTail = at > this.ka_ || this.count_ === 0;
    let keep = this.count_;
    const cut = this.cut_;
    let hasCut = false;
    if (!inTail) {
      const i = this.find(at);
      const cur = this.ringAt(i);
      keep = i; // `at` is the start of that segment: drop it
      if (cur.t0 < at && !cur.skipped()) {
        const a = cur.kinematicsAt(0, this.k0_);
        cut.set(cur.t0, at - cur.t0, a.position, k.position, a.velocity, k.velocity);
        hasCut = !cut.skipped(); // a piece too short to carry a tangent is dropped
        if (hasCut && !wellFormed(cut)) return Status.badParameter;
        keep = hasCut ? i + 1 : i;
      }
    }
    const tps = this.opt_.rule === 'threePoint';
    const seg = this.seg_;
    const m1 = threePointTangent(q, this.scale(), this.m1_);
    if (tps && q.present) {
      seg.set(at, h, k.position, p, m, m1);
      if (!wellFormed(seg) || !tailOk(m1, this.horizonAfter(h), N)) return Status.badParameter;
    } else if (!tailOk(m, this.horizon(), N)) {
      return Status.badParameter;
    }
    const pieces = at > this.ka_ ? this.tailPieces(at) : 0;
    if (!this.roomFor(pieces + (tps && q.present ? 1 : 0), keep)) return Status.historyFull;
    // accepted
    if (at > this.ka_) this.commitTail(at);
    if (!inTail) {
      this.count_ = keep;
      if (hasCut) this.ringAt(keep - 1).copyFrom(cut);
    }
    this.ka_ = at;
    this.pa_.set(k.position);
    this.ma_.set(m);
    this.maKnown_ = true;
    this.hasPending_ = false;
    this.anchorDataTime_ = at;
    ++this.pushed_;
    this.lastDataTime_ = this.timed() ? time : this.lastDataTime_;
    if (!q.present) return Status.ok;
    if (tps) {
      this.makeFinal(seg, h, p, m1, time);
    } else {
      this.setPending(p, time, q);
      ++this.countPoints_;
    }
    return Status.ok;
  }

  // The message of a throwing variant: which argument was rejected, and why.
  private explain(s: Status, p: PointLike, time: number | undefined, timeName: string, at?: number): string {
    switch (s) {
      case Status.sizeMismatch: return `p must have ${this.N} coordinates, got ${p.length}`;
      case Status.notFinite:
        if (!allFinite(p, p.length)) return `p = [${Array.from(p).join(', ')}] is not finite`;
        if (at !== undefined && !Number.isFinite(at)) return `at = ${at} is not finite`;
        return `${timeName} = ${time} is not finite`;
      case Status.notIncreasing:
        return at !== undefined
          ? `${timeName} = ${time} must be later than at = ${at}`
          : `${timeName} = ${time} must be later than the previous time ${this.lastDataTime_}`;
      case Status.notReady: return 'the stream has no point yet';
      case Status.outOfDomain:
        return `at = ${at} must lie in the current segment, from the clock ${this.clock()} on (docs/streaming.md)`;
      case Status.historyFull:
        return `the stream holds history = ${this.opt_.history} segments the clock has not passed yet; sample further first, or raise history`;
      case Status.badParameter:
        if (this.timed() && time === undefined) return `a timestamped stream needs ${timeName}`;
        if (!this.timed() && time !== undefined) return `${timeName} given, but the stream assigns its own knots (knots = '${this.opt_.knots}')`;
        return 'the segment to p would overflow or underflow (its knot interval, velocity or acceleration); scale the points or the times';
      default: return s;
    }
  }
}
