// The shared golden vectors (tests/vectors/*.json, written by reference/generate.py at 50 digits
// from the paper's own formulas, not from our code). Mirrors tests/cpp/test_vectors.cpp for the
// float64 cases: tolerance = rtol(float64) * tol[k] per sample, inf-norm.
import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import {
  CatmullRomSpline, InvalidInput, ThreePointSpline, makeKinematics,
  type Curve, type EndConditionLike, type SplineOptions,
} from '../src/index.js';

const dir = new URL('../../tests/vectors/', import.meta.url);
// The smallest normal double (C++ std::numeric_limits<double>::min()).
const DBL_MIN = 2.2250738585072014e-308;

type Num = number | string;
interface Sample {
  t: Num; segment: number; w: Num; at_knot: boolean;
  p: Num[]; d1: Num[]; d2: Num[]; d2_left?: Num[]; d2_right?: Num[]; tol: Num[];
}
interface Case {
  name: string; method: 'tps' | 'catmull_rom'; knots: 'uniform' | 'power' | 'times';
  alpha?: Num | Num[]; beta?: Num | Num[]; times?: Num[];
  start?: { kind: string; tangent?: Num[] }; end?: { kind: string; tangent?: Num[] };
  dim: number; dtypes: string[]; points: Num[][];
  knot_values: Num[]; chord_deviation: Num[]; loop_free: boolean[]; samples: Sample[];
  error?: string;
}
interface VectorFile { format: number; tolerance: { float64: number; float32: number }; cases: Case[] }

function load(name: string): VectorFile {
  return JSON.parse(readFileSync(new URL(name, dir), 'utf8')) as VectorFile;
}

// Non-finite numbers are written as the strings "nan", "inf", "-inf" (reference/README.md).
function num(x: Num): number {
  if (typeof x === 'number') return x;
  if (x === 'nan') return NaN;
  if (x === 'inf') return Infinity;
  if (x === '-inf') return -Infinity;
  throw new Error('bad number string ' + x);
}
const nums = (v: Num | Num[]): number | number[] => (Array.isArray(v) ? v.map(num) : num(v));
const vec = (v: Num[]): number[] => v.map(num);

function endOf(e: Case['start']): EndConditionLike | undefined {
  if (e === undefined) return undefined;
  return e.tangent !== undefined
    ? { kind: e.kind as EndConditionLike['kind'], tangent: vec(e.tangent) }
    : { kind: e.kind as EndConditionLike['kind'] };
}

function optionsOf(c: Case): SplineOptions {
  const o: SplineOptions = {};
  if (c.knots === 'uniform' && c.alpha !== undefined) o.alpha = nums(c.alpha);
  if (c.knots === 'power' && c.beta !== undefined) o.beta = nums(c.beta);
  if (c.knots === 'times' && c.times !== undefined) o.times = vec(c.times);
  const start = endOf(c.start), end = endOf(c.end);
  if (start) o.start = start;
  if (end) o.end = end;
  return o;
}

// Both input forms: number[][] and { data: Float64Array, dim }.
function build(c: Case, flat: boolean): Curve {
  const rows = c.points.map(vec);
  const pts = flat ? { data: Float64Array.from(rows.flat()), dim: rows[0]?.length ?? 0 } : rows;
  return c.method === 'tps' ? new ThreePointSpline(pts, optionsOf(c)) : new CatmullRomSpline(pts, optionsOf(c));
}

function distInf(a: ArrayLike<number>, b: ArrayLike<number>): number {
  let m = 0;
  for (let i = 0; i < a.length; ++i) {
    const x = Math.abs(a[i]! - b[i]!);
    if (!(x <= m)) m = x; // NaN propagates
  }
  return m;
}

function checkCase(c: Case, rtol: number, flat: boolean): void {
  const cv = build(c, flat);
  const kv = c.knot_values.map(num);
  expect(cv.knots.length).toBe(kv.length);
  for (let j = 0; j < kv.length; ++j) {
    const err = Math.abs(cv.knots[j]! - kv[j]!);
    expect(err, `knot ${j}`).toBeLessThanOrEqual(rtol * (1 + Math.abs(kv[j]!)) * kv.length);
  }
  // per segment, the largest tolerance of its samples (a knot's other one-sided value is judged
  // with the tolerance of the segment it belongs to)
  const segTol: number[][] = Array.from({ length: cv.size() }, () => [0, 0, 0]);
  for (const s of c.samples) {
    const tol = s.tol.map(num), st = segTol[s.segment]!;
    for (let q = 0; q < 3; ++q) st[q] = Math.max(st[q]!, tol[q]!);
  }
  const segScale = segTol.map((st) => st[0]!);
  const k = makeKinematics(c.dim);
  const loc = { segment: 0, w: 0 };
  for (const s of c.samples) {
    const t = num(s.t);
    const tol = s.tol.map(num);
    const seg = s.segment;
    cv.locate(t, loc);
    cv.kinematicsUnchecked(t, k);
    const got = [k.position, k.velocity, k.acceleration];
    const want = [s.p, s.d1, s.d2];
    for (let q = 0; q < 3; ++q) {
      const err = distInf(got[q]!, vec(want[q]!));
      let ok = err <= rtol * tol[q]! + DBL_MIN;
      // computed power-rule knots may put t on the other side of a knot; uniform and timed knots are exact
      if (!ok && q === 2 && s.d2_left !== undefined && c.knots === 'power') {
        // at an interior knot the second derivative is two-valued (C1, not C2): the side the
        // computed knot put t on may be the other one; judge it by that segment's tolerance
        let otherTol = segTol[seg]![2]!;
        for (let r = seg; r-- > 0;) // nearest sampled (not skipped) segment on each side
          if (segTol[r]![2]! > 0) { otherTol = Math.max(otherTol, segTol[r]![2]!); break; }
        for (let r = seg + 1; r < cv.size(); ++r)
          if (segTol[r]![2]! > 0) { otherTol = Math.max(otherTol, segTol[r]![2]!); break; }
        for (const side of [s.d2_left, s.d2_right])
          if (side !== undefined && distInf(got[q]!, vec(side)) <= rtol * otherTol) ok = true;
      } else if (q === 2 && s.at_knot && s.d2_left === undefined && c.knots !== 'power') {
        expect(loc.segment, `t=${t} located in segment ${loc.segment}, reference says ${seg}`).toBe(seg);
      }
      expect(ok, `${['p', 'd1', 'd2'][q]} at t=${t} (segment ${seg}, w=${num(s.w)}): error ${err} > ${rtol * tol[q]!}`).toBe(true);
    }
  }
  const dev = c.chord_deviation.map(num);
  expect(dev.length).toBe(cv.size());
  const all = cv.maxChordDeviation();
  for (let r = 0; r < cv.size(); ++r) {
    const d = cv.chordDeviation(r);
    expect(all[r]).toBe(d.distance);
    expect(Math.abs(d.distance - dev[r]!), `chord deviation ${r}`).toBeLessThanOrEqual(rtol * segScale[r]! + 1e-300);
    if (c.method === 'tps' && dev[r]! > 0) expect(Math.abs(d.w - 1 / 3)).toBeLessThanOrEqual(1e-6);
    expect(cv.loopFree(r), `loop guarantee of segment ${r}`).toBe(c.loop_free[r]);
  }
}

for (const file of ['tps.json', 'catmull_rom.json']) {
  describe(`golden vectors ${file}`, () => {
    const v = load(file);
    it('has the format and the contract tolerance', () => {
      expect(v.format).toBe(1);
      expect(v.tolerance.float64).toBeLessThanOrEqual(1e-12);
      expect(v.cases.filter((c) => c.dtypes.includes('float64')).length).toBeGreaterThan(20);
    });
    const rtol = v.tolerance.float64;
    for (const c of v.cases.filter((x) => x.dtypes.includes('float64'))) {
      it(c.name, () => {
        checkCase(c, rtol, false);
        checkCase(c, rtol, true);
      });
    }
  });
}

describe('golden vectors errors.json', () => {
  const v = load('errors.json');
  it('has enough cases', () => expect(v.cases.length).toBeGreaterThanOrEqual(10));
  for (const c of v.cases) {
    it(c.name, () => {
      let thrown: unknown;
      try {
        build(c, false);
      } catch (e) {
        thrown = e;
      }
      expect(thrown, `accepted bad input ${c.name}`).toBeInstanceOf(InvalidInput);
      const e = thrown as InvalidInput;
      expect(e).toBeInstanceOf(Error);
      expect(e.code).toBe(c.error);
      expect(e.message).toContain('threepoint:');
      // the message names the argument
      const named = c.error === 'too_few_points' ? /points/ : /tangent/.test(c.name) ? /tangent/ : /alpha/.test(c.name) ? /alpha/ : /beta/.test(c.name) ? /beta/
        : /times/.test(c.name) ? /times/ : /points|P\[/;
      expect(e.message).toMatch(named);
    });
  }
});
