// The JavaScript side of the threepoint benchmark: our TypeScript port against three.js
// CatmullRomCurve3 and the curve-interpolator package, on the control points that bench/peers.py
// wrote (raw float64, 3 per point), sampled at the same parameters into a Float64Array.
//
//   node --expose-gc bench/js/peers.mjs --points FILE [--per 100] [--quick] [--json FILE]
//
// * ours: CatmullRomSpline(points, { alpha: 0.5 } | { beta: 0.5 }).sample(100, out), and
//   ThreePointSpline({ beta: 0.5 }) for reference;
// * three.js: new CatmullRomCurve3(points, false, 'catmullrom', 0.5) or 'centripetal', getPoint(t,
//   target) at t = (r + i/100) / (n-1) reusing one Vector3;
// * curve-interpolator: new CurveInterpolator(points, { tension: 0, alpha: 0 | 0.5 }),
//   getPointAtTime(t, target) at the same t (its parametric time: segment index plus local t, not
//   arc length), reusing one target array.
// Both peers extend the ends as we do (P_{-1} = 2 P_0 - P_1), so every segment is compared.
// * warm-up, the same for every implementation (ours, both peers and the limits below): before
//   anything is timed, build a curve and sample it (a limit: write out) again and again, until 3
//   calls in a row have not beaten the fastest call so far by 2% (at least 5 calls, at most 30;
//   --quick: 3 and 10). A fixed small count is not enough: V8 compiles in the background, and
//   pinned to one core its compiler and garbage collector share that core, so after 3 calls an
//   implementation could still run code of an earlier tier (js/src/curve.ts, SAMPLE_RUN). The
//   JSON has the number of warm-up calls. Each timed phase starts with a full garbage collection
//   and 50 ms of untimed calls (bestOf).
//   Run it as `node --expose-gc bench/js/peers.mjs ...` (bench/run.sh does).
// * the limit of the JS side: a plain loop writing the same samples * 3 doubles into the same out
//   (out[o] = o), best of as many repeats as ours; the same with one point (three stores) per
//   iteration; and out.fill(), what one core's stores reach without V8's checks.
import { readFileSync, writeFileSync, mkdirSync } from 'node:fs';
import { dirname, join, relative } from 'node:path';
import { fileURLToPath } from 'node:url';
import { CatmullRomCurve3, Vector3, REVISION } from 'three';
import { CurveInterpolator } from 'curve-interpolator';

const here = dirname(fileURLToPath(import.meta.url));
const root = join(here, '..', '..');
const { CatmullRomSpline, ThreePointSpline, version } = await import(join(root, 'js', 'dist', 'index.js'));
const pkgVersion = (name) => JSON.parse(readFileSync(join(here, 'node_modules', name, 'package.json'), 'utf8')).version;
const TOLERANCE = 1e-9;
const DIM = 3;

function args() {
  const a = { points: join(root, 'build', 'bench', 'peers-points.f64'), per: 100, quick: false, json: null };
  const v = process.argv.slice(2);
  for (let i = 0; i < v.length; ++i) {
    if (v[i] === '--points') a.points = v[++i];
    else if (v[i] === '--per') a.per = Number(v[++i]);
    else if (v[i] === '--quick') a.quick = true;
    else if (v[i] === '--json') a.json = v[++i];
    else throw new Error(`usage: node peers.mjs --points FILE [--per 100] [--quick] [--json FILE]; got ${v[i]}`);
  }
  return a;
}

const now = () => Number(process.hrtime.bigint()) / 1e9;
// A full collection before each timed phase (node --expose-gc, as bench/run.sh starts it), so that
// no phase pays for the garbage of an earlier one: without it, V8 was still collecting the curves
// built during warm-up while the next phase ran, and even a plain store loop, which allocates
// nothing, took 2.6 to 5.2 ms from run to run instead of 2.7.
const collectGarbage = typeof globalThis.gc === 'function' ? globalThis.gc : () => {};
if (typeof globalThis.gc !== 'function')
  console.log('  note: node runs without --expose-gc; the timed phases may pay for earlier garbage');
function bestOf(repeats, f) {
  collectGarbage();
  // then untimed calls for at least 50 ms: V8 sweeps the collected heap on another thread after
  // gc() returns, and while it did, a memory-bound call right after took up to 1.6 times as long
  // (the same curve, timed again 40 ms later, at its usual time)
  for (const t0 = now(); now() - t0 < 0.05;) f();
  let best = Infinity, out;
  for (let i = 0; i < repeats; ++i) {
    const t0 = now();
    out = f();
    best = Math.min(best, now() - t0);
  }
  return [best, out];
}

// Calls f until its time has stopped improving (see the header); returns the number of calls.
function warmUp(f, quick) {
  const least = quick ? 3 : 5, most = quick ? 10 : 30;
  let best = Infinity, calm = 0, calls = 0;
  while (calls < most && (calls < least || calm < 3)) {
    const t0 = now();
    f();
    const t = now() - t0;
    ++calls;
    if (t < best * 0.98) calm = 0;
    else ++calm;
    best = Math.min(best, t);
  }
  return calls;
}

function maxRelDiff(a, b, scale) {
  if (a.length !== b.length) return Infinity;
  let m = 0;
  for (let i = 0; i < a.length; ++i) m = Math.max(m, Math.abs(a[i] - b[i]));
  return m / scale;
}

// ---- the implementations: build from the flat points, then sample into out -----------------------
const ours = {
  'uniform CR': (data) => new CatmullRomSpline({ data, dim: DIM }, { alpha: 0.5 }),
  'centripetal CR': (data) => new CatmullRomSpline({ data, dim: DIM }, { beta: 0.5 }),
  'recursive TPS': (data) => new ThreePointSpline({ data, dim: DIM }, { beta: 0.5 }),
};

function threeBuild(data, variant) {
  const pts = [];
  for (let i = 0; i < data.length; i += 3) pts.push(new Vector3(data[i], data[i + 1], data[i + 2]));
  return variant === 'uniform CR' ? new CatmullRomCurve3(pts, false, 'catmullrom', 0.5)
    : new CatmullRomCurve3(pts, false, 'centripetal');
}
function threeSample(curve, n, per, out) {
  const v = new Vector3(), segs = n - 1;
  let o = 0;
  for (let r = 0; r < segs; ++r)
    for (let i = 0; i < per; ++i) {
      curve.getPoint((r + i / per) / segs, v);
      out[o++] = v.x; out[o++] = v.y; out[o++] = v.z;
    }
  curve.getPoint(1, v);
  out[o++] = v.x; out[o++] = v.y; out[o++] = v.z;
  return out;
}

function ciBuild(data, variant) {
  const pts = [];
  for (let i = 0; i < data.length; i += 3) pts.push([data[i], data[i + 1], data[i + 2]]);
  return new CurveInterpolator(pts, { tension: 0, alpha: variant === 'uniform CR' ? 0 : 0.5 });
}
function ciSample(curve, n, per, out) {
  const v = [0, 0, 0], segs = n - 1;
  let o = 0;
  for (let r = 0; r < segs; ++r)
    for (let i = 0; i < per; ++i) {
      curve.getPointAtTime((r + i / per) / segs, v);
      out[o++] = v[0]; out[o++] = v[1]; out[o++] = v[2];
    }
  curve.getPointAtTime(1, v);
  out[o++] = v[0]; out[o++] = v[1]; out[o++] = v[2];
  return out;
}

// ---- the limit: the same stores with nothing to compute ------------------------------------------
function storeLoop(out, values) {
  for (let o = 0; o < values; ++o) out[o] = o;
  return out;
}
function storePoints(out, values) {
  for (let o = 0; o < values; o += 3) {
    out[o] = o; out[o + 1] = o; out[o + 2] = o;
  }
  return out;
}
function storeFill(out, values) {
  return out.fill(1, 0, values);
}

function main() {
  const a = args();
  const bytes = readFileSync(a.points);
  const data = new Float64Array(bytes.buffer, bytes.byteOffset, bytes.byteLength / 8).slice();
  const n = data.length / DIM, per = a.per, samples = (n - 1) * per + 1;
  let scale = 0;
  for (const x of data) scale = Math.max(scale, Math.abs(x));
  // the same number of timed calls for every implementation: a best of more calls would favour one.
  // 20, not 10: a collection can discard V8's optimised code of a sampler whose objects it frees
  // (--trace-deopt: "weak objects"), and re-optimising took 5 to 95 ms, longer than 10 of our calls
  // (25 ms), which then all ran slow; in 3 of 8 runs one of our rows was 1.2 to 2.2 times its time.
  const reps = a.quick ? 3 : 20, repsSlow = reps;
  const versions = {
    node: process.versions.node, v8: process.versions.v8, threepoint: version,
    three: pkgVersion('three') + ` (r${REVISION})`,
    'curve-interpolator': pkgVersion('curve-interpolator'),
  };
  const rows = [{ kind: 'js_machine', ...versions }];
  rows.push({ kind: 'workload', points: n, per_segment: per, dim: DIM, samples, scalar: 'double' });
  console.log(`  workload: ${n} control points x ${per} per segment, ${DIM}-D double (${samples} samples)`);
  console.log('  versions: ' + Object.entries(versions).map(([k, v]) => `${k} ${v}`).join(', '));

  const add = (impl, variant, warm, build, evalS, total, diff, note) => {
    rows.push({
      kind: 'peer', lang: 'js', impl, variant, points: n, per_segment: per, samples, warmup_calls: warm,
      build_ms: build * 1e3, eval_ms: evalS * 1e3, total_ms: total * 1e3, ns_per_point: total / samples * 1e9,
      max_rel_diff: diff, agrees: diff === null ? null : diff <= TOLERANCE,
      compared: diff === null ? '' : 'all segments (both extend the ends as we do)', note,
    });
    const agree = diff === null ? '' : `  diff ${diff.toExponential(1)} (${diff <= TOLERANCE ? 'ok' : 'DIFFERS'})`;
    console.log(`  ${impl.padEnd(18)} ${variant.padEnd(15)} build ${(build * 1e3).toFixed(2).padStart(8)} ms  eval `
      + `${(evalS * 1e3).toFixed(2).padStart(9)} ms  total ${(total * 1e3).toFixed(2).padStart(9)} ms  warm-up ${String(warm).padStart(2)}${agree}`);
  };

  const out = new Float64Array(samples * DIM);
  const reference = {};
  for (const [variant, make] of Object.entries(ours)) {
    const warm = warmUp(() => make(data).sample(per, out), a.quick);
    const [b, c] = bestOf(reps, () => make(data));
    const [e] = bestOf(reps, () => c.sample(per, out));
    const [t] = bestOf(reps, () => make(data).sample(per, out));
    reference[variant] = out.slice();
    add('threepoint', variant, warm, b, e, t, null, 'sample(perSegment, out) into a preallocated Float64Array');
  }
  const values = samples * DIM;
  const oursEval = rows.filter((r) => r.impl === 'threepoint').map((r) => [r.variant, r.eval_ms / 1e3]);
  const limits = [
    ['js_store_limit', storeLoop, 'out[o] = o'],
    ['js_store_limit_point', storePoints, 'out[o], out[o+1], out[o+2] = o'],
    ['js_fill_limit', storeFill, 'out.fill(1)'],
  ];
  for (const [kind, store, loop] of limits) {
    const warm = warmUp(() => store(out, values), a.quick);
    const [s] = bestOf(reps, () => store(out, values));
    rows.push({ kind, loop, values, warmup_calls: warm, ns_per_point: s / samples * 1e9, gb_per_s: values * 8 / s / 1e9 });
    console.log(`  ${kind.padEnd(20)} ${loop.padEnd(30)} ${(s * 1e3).toFixed(2).padStart(6)} ms = `
      + `${(s / samples * 1e9).toFixed(2)} ns/point, ${(values * 8 / s / 1e9).toFixed(1)} GB/s; threepoint eval / this: `
      + oursEval.map(([v, e]) => `${(e / s).toFixed(2)} (${v})`).join(', '));
  }
  const peers = [
    ['three.js', threeBuild, threeSample, 'CatmullRomCurve3.getPoint(t, target), one Vector3 reused'],
    ['curve-interpolator', ciBuild, ciSample, 'getPointAtTime(t, target), one target array reused'],
  ];
  for (const [impl, build, sample, note] of peers)
    for (const variant of ['uniform CR', 'centripetal CR']) {
      out.fill(NaN);
      const warm = warmUp(() => sample(build(data, variant), n, per, out), a.quick);
      const [b, c] = bestOf(repsSlow, () => build(data, variant));
      const [e] = bestOf(repsSlow, () => sample(c, n, per, out));  // warm: curve-interpolator's coefficient cache is filled
      out.fill(NaN);
      const [t] = bestOf(repsSlow, () => sample(build(data, variant), n, per, out));
      add(impl, variant, warm, b, e, t, maxRelDiff(out, reference[variant], scale), note);
    }

  if (a.json) {
    mkdirSync(dirname(a.json), { recursive: true });
    writeFileSync(a.json, '[\n' + rows.map((r) => '  ' + JSON.stringify(r)).join(',\n') + '\n]\n');
    console.log(`  figures written to ${relative(process.cwd(), a.json)}`);
  }
  for (const r of rows.filter((r) => r.agrees === false))
    console.log(`  DISAGREEMENT: ${r.impl} ${r.variant} differs from ours by ${r.max_rel_diff.toExponential(2)}`);
}

main();
