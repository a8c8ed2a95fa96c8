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
  alpha?: number; // uniform knots: eq. (2) / (3); default 1
  beta?: number; // power knots: s = |D|^beta, eq. (7); default 0.5
  timeScale?: number; // parameter-driven clock: a segment lasts f (uniform) or f s_r (power); default 1
  start?: EndConditionLike; // default extend
  end?: EndConditionLike; // CR: used by finish() for the last segment; default extend
  horizon?: number; // how far the output may run past the newest ready point, then it holds; <= 0: the newest segment's length
  retargetBeta0?: number; // 0: retarget is C1 (eq. 12 with beta_0 = 0); otherwise G1 with m = P' / |P'|^beta_0
  catchUp?: number; // times: a late segment lasts at least this fraction of its data interval; default 0.5
  history?: number; // segments kept for sampling behind the clock; default 16
}

export interface StreamSettings {
  readonly dim: number;
  readonly rule: TangentRule;
  readonly knots: KnotRule;
  readonly alpha: number;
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
  const alpha = o.alpha ?? 1, beta = o.beta ?? 0.5, timeScale = o.timeScale ?? 1, horizon = o.horizon ?? 0;
  const retargetBeta0 = o.retargetBeta0 ?? 0, catchUp = o.catchUp ?? 0.5, history = o.history ?? 16;
  if (!Number.isFinite(alpha)) throw new InvalidInput(Status.notFinite, 'threepoint stream: alpha is not finite');
  if (!Number.isFinite(beta) || beta < 0) bad('beta must be finite and >= 0');
  if (!Number.isFinite(timeScale) || !(timeScale > 0)) bad('timeScale must be finite and > 0');
  if (!Number.isFinite(horizon)) bad('horizon must be finite');
  if (!Number.isFinite(retargetBeta0) || retargetBeta0 < 0) bad('retargetBeta0 must be finite and >= 0');
  if (!Number.isFinite(catchUp) || !(catchUp > 0) || catchUp > 1) bad('catchUp must be in (0, 1]');
  if (!(Number.isInteger(history) && history >= 4)) bad('history must be an integer of at least 4 segments');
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

export class Stream {
  private readonly opt_: StreamSettings;
  private readonly N: number;
  private readonly ring_: HermiteSegment[] = [];
  private head_ = 0;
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
  private readonly p0_: Float64Array;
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
  private readonly kt_: Kinematics; // the tail at the clock
  private readonly kr_: Kinematics; // retarget
  private readonly k0_: Kinematics; // retarget: the start of the current segment
  private readonly ta_: Kinematics; // commitTail
  private readonly tb_: Kinematics;
  private readonly tc_: Kinematics;

  // Validates the options (throws InvalidInput) and allocates the fixed state.
  constructor(options: StreamOptions = {}) {
    const o = settingsOf(options);
    this.opt_ = o;
    const N = (this.N = o.dim);
    for (let i = 0; i < o.history; ++i) this.ring_.push(new HermiteSegment(N));
    const v = (): Float64Array => new Float64Array(N);
    this.pa_ = v(); this.ma_ = v(); this.pp_ = v(); this.in_ = v(); this.p0_ = v(); this.d_ = v(); this.di_ = v();
    this.m0_ = v(); this.m1_ = v(); this.mr_ = v();
    this.qp_ = chordQuotient(N); this.q_ = chordQuotient(N); this.qpl_ = chordQuotient(N); this.absent_ = chordQuotient(N);
    this.k_ = makeKinematics(N); this.kt_ = makeKinematics(N); this.kr_ = makeKinematics(N); this.k0_ = makeKinematics(N);
    this.ta_ = makeKinematics(N); this.tb_ = makeKinematics(N); this.tc_ = makeKinematics(N);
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
    const s = this.pendingChord(late, this.qpl_);
    if (s !== Status.ok) return s;
    if (late) {
      this.commitTail(this.clock_);
      copyQuotient(this.qpl_, this.qp_);
    }
    this.hasPending_ = false;
    if (!this.qp_.present) return Status.ok;
    const o = this.opt_;
    this.finalizePending(knotTangent(o.rule, this.qp_, this.absent_, this.scale(), o.start, o.end, this.m1_));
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
    const count = this.count_, ring = this.ring_, len = ring.length, head = this.head_;
    if (t < (count > 0 ? ring[head]!.t0 : this.ka_)) return Status.outOfDomain; // domainBegin()
    const N = this.N, P = out.position, V = out.velocity, A = out.acceleration;
    if (t > this.ka_ || count === 0) { // tailAt(t)
      const o = this.opt_;
      const H = o.horizon > 0 ? o.horizon : this.lastH_ > 0 ? this.lastH_ : o.timeScale;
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
      const si = ring[(head + i) % len]!;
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

  reset(): void {
    this.head_ = this.count_ = 0;
    this.countPoints_ = this.pushed_ = 0;
    this.hasPending_ = this.hasClock_ = false;
  }

  // ---- the ring of final segments -----------------------------------------------------------
  private ringAt(i: number): HermiteSegment {
    return this.ring_[(this.head_ + i) % this.ring_.length]!;
  }
  // append(segment_type::make(...)) in C++, built in the ring slot itself
  private append(t0: number, h: number, p0: PointLike, p1: PointLike, m0: PointLike, m1: PointLike): void {
    if (this.count_ === this.ring_.length) { // drop the oldest
      this.head_ = (this.head_ + 1) % this.ring_.length;
      --this.count_;
    }
    this.ringAt(this.count_++).set(t0, h, p0, p1, m0, m1);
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
    return this.lastH_ > 0 ? this.lastH_ : this.opt_.timeScale;
  }
  private tailAt(t: number, k: Kinematics): Kinematics {
    const N = this.N, H = this.horizon(), known = this.maKnown_, pa = this.pa_, ma = this.ma_;
    let tau = t - this.ka_;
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
  private commitTail(t: number): void {
    const H = this.horizon();
    const tEnd = t < this.ka_ + H ? t : this.ka_ + H;
    const a = this.tailAt(this.ka_, this.ta_), b = this.tailAt(tEnd, this.tb_);
    if (tEnd > this.ka_) this.append(this.ka_, tEnd - this.ka_, a.position, b.position, a.velocity, b.velocity);
    const c = this.tailAt(t, this.tc_);
    if (t > tEnd) this.append(tEnd, t - tEnd, b.position, c.position, b.velocity, c.velocity);
    this.ka_ = t;
    this.pa_.set(c.position);
    this.ma_.set(c.velocity);
    this.maKnown_ = true;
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
    return this.opt_.knots === 'uniform' ? uniformScale(this.opt_.rule, this.opt_.alpha) : 1;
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

  // The point the output is at now: the tail at the clock if the clock is past the anchor.
  private startPoint(late: boolean, out: Float64Array): Float64Array {
    if (late) out.set(this.tailAt(this.clock_, this.kt_).position);
    else out.set(this.pa_);
    return out;
  }

  // The chord from where the curve goes on to p: the anchor, or for a late point the clock, so
  // that the output rejoins from where it is, C1 (docs/streaming.md). On success the tail already
  // output is committed and p is counted. The quotient is written into this.q_.
  private acceptFromAnchor(p: Point, time: number): Status {
    const late = this.hasClock_ && this.clock_ > this.ka_;
    const p0 = this.startPoint(late, this.p0_);
    const s = this.interval(p0, late ? this.clock_ : this.ka_, this.anchorDataTime_, p, time, this.iv_);
    if (s !== Status.ok) return s;
    const q = makeQuotient(sub(p, p0, this.d_), this.iv_.h, this.q_);
    if (!allFinite(q.q, this.N)) return Status.badParameter;
    if (late) this.commitTail(this.clock_);
    ++this.pushed_;
    this.lastDataTime_ = time;
    return Status.ok;
  }

  // TPS: the segment anchor -> p is final as soon as p arrives (eq. 2 / 7.2.1 / ERRATA D).
  private pushThreePoint(p: Point, time: number): Status {
    const s = this.acceptFromAnchor(p, time);
    if (s !== Status.ok) return s;
    const q = this.q_;
    if (!q.present) return Status.ok; // repeated point under the power rule: skipped
    const h = q.h;
    const m1 = threePointTangent(q, this.scale(), this.m1_);
    const m0 = this.maKnown_
      ? this.ma_
      : knotTangent(this.opt_.rule, this.absent_, q, this.scale(), this.opt_.start, this.opt_.start, this.m0_);
    this.append(this.ka_, h, this.pa_, p, m0, m1);
    this.ka_ += h;
    this.pa_.set(p);
    this.ma_.set(m1);
    this.maKnown_ = true;
    this.anchorDataTime_ = time;
    this.lastH_ = h;
    ++this.countPoints_;
    return Status.ok;
  }

  // CR: the segment anchor -> pending becomes final when the point after it arrives (eq. 9).
  private pushCatmullRom(p: Point, time: number): Status {
    if (!this.hasPending_) { // the first point after the anchor
      const s = this.acceptFromAnchor(p, time);
      if (s !== Status.ok) return s;
      const q = this.q_;
      if (!q.present) return Status.ok;
      if (!this.maKnown_)
        knotTangent(this.opt_.rule, this.absent_, q, this.scale(), this.opt_.start, this.opt_.start, this.ma_);
      this.maKnown_ = true;
      this.setPending(p, time, q);
      return Status.ok;
    }
    // a late point: the output is already past the anchor, so the pending segment restarts from
    // the clock (docs/streaming.md); computed first, committed only once p is accepted
    const late = this.hasClock_ && this.clock_ > this.ka_;
    const qp = this.qpl_;
    let s = this.pendingChord(late, qp);
    if (s !== Status.ok) return s;
    // the chord pending -> p decides the pending point's tangent (eq. 9)
    s = this.interval(this.pp_, (late ? this.clock_ : this.ka_) + qp.h, this.pendingDataTime_, p, time, this.iv_);
    if (s !== Status.ok) return s;
    const q = makeQuotient(sub(p, this.pp_, this.d_), this.iv_.h, this.q_);
    if (!allFinite(q.q, this.N)) return Status.badParameter;
    ++this.pushed_;
    this.lastDataTime_ = time;
    if (!q.present) return Status.ok; // repeated pending point under the power rule: skipped
    if (late) {
      this.commitTail(this.clock_);
      copyQuotient(qp, this.qp_);
      if (!this.qp_.present) { // the clock stands on the pending point itself
        this.setPending(p, time, q);
        return Status.ok;
      }
    }
    this.finalizePending(catmullRomTangent(this.qp_, q, this.scale(), this.m1_));
    this.setPending(p, time, q);
    return Status.ok;
  }
  // The chord anchor -> pending point, into `out`: as it stands, or for a late point re-measured
  // from the clock (docs/streaming.md). Changes no state.
  private pendingChord(late: boolean, out: ChordQuotient): Status {
    if (!late) {
      copyQuotient(this.qp_, out);
      return Status.ok;
    }
    const from = this.startPoint(true, this.p0_);
    const s = this.interval(from, this.clock_, this.anchorDataTime_, this.pp_, this.pendingDataTime_, this.iv_);
    if (s !== Status.ok) return s;
    makeQuotient(sub(this.pp_, from, this.d_), this.iv_.h, out);
    return allFinite(out.q, this.N) ? Status.ok : Status.badParameter;
  }
  // The segment anchor -> pending point is final, with end tangent mp; the pending point is the anchor.
  private finalizePending(mp: Point): void {
    this.append(this.ka_, this.qp_.h, this.pa_, this.pp_, this.ma_, mp);
    this.ka_ += this.qp_.h;
    this.lastH_ = this.qp_.h;
    this.pa_.set(this.pp_);
    this.ma_.set(mp);
    this.anchorDataTime_ = this.pendingDataTime_;
    ++this.countPoints_;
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
    // accepted: truncate the history at `at`
    if (at > this.ka_ || this.count_ === 0) {
      if (at > this.ka_) this.commitTail(at);
    } else {
      const i = this.find(at);
      const cur = this.ringAt(i);
      if (cur.t0 < at && !cur.skipped()) {
        const a = cur.kinematicsAt(0, this.k0_);
        cur.set(cur.t0, at - cur.t0, a.position, k.position, a.velocity, k.velocity);
        this.count_ = cur.skipped() ? i : i + 1; // a piece too short to carry a tangent is dropped
      } else {
        this.count_ = i; // `at` is the start of that segment: drop it
      }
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
    if (this.opt_.rule === 'threePoint') {
      const m1 = threePointTangent(q, this.scale(), this.m1_);
      this.append(this.ka_, h, this.pa_, p, this.ma_, m1);
      this.ka_ += h;
      this.pa_.set(p);
      this.ma_.set(m1);
      this.anchorDataTime_ = time;
      this.lastH_ = h;
    } else {
      this.setPending(p, time, q);
    }
    ++this.countPoints_;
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
      case Status.badParameter:
        if (this.timed() && time === undefined) return `a timestamped stream needs ${timeName}`;
        if (!this.timed() && time !== undefined) return `${timeName} given, but the stream assigns its own knots (knots = '${this.opt_.knots}')`;
        return 'the knot interval to p overflows or underflows; scale the points';
      default: return s;
    }
  }
}
