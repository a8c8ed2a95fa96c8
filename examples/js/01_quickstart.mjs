// Example 01: a recursive Three-Point-Spline and a centripetal Catmull-Rom through five points.
// The same example, printing the same numbers, is in examples/cpp (and examples/python).
// Run: cd js && npm run build && node ../examples/js/01_quickstart.mjs
import { CatmullRomSpline, ThreePointSpline } from '../../js/dist/index.js';

const f = (x, digits) => x.toFixed(digits);

const pts = [[0, 0], [1, 2], [3, 3], [4, 1], [6, 2]];
const tps = new ThreePointSpline(pts, { beta: 0.5 });
const cr = new CatmullRomSpline(pts, { beta: 0.5 }); // centripetal
for (const [c, name] of [[tps, 'three-point spline'], [cr, 'catmull-rom spline']]) {
  console.log(`${name}, beta = 0.5`);
  for (let r = 0; r < c.size(); ++r) {
    const s = c.segments[r];
    const t = s.t0 + 0.5 * s.h; // the middle of segment r
    const p = c.evaluate(t), v = c.evaluate(t, 1);
    const dev = c.chordDeviation(r);
    console.log(`  segment ${r}: knots [${f(c.knots[r], 6)}, ${f(c.knots[r + 1], 6)}]  F(mid) = (${f(p[0], 6)}, ${f(p[1], 6)})` +
      `  F'(mid) = (${f(v[0], 6)}, ${f(v[1], 6)})  chord deviation ${f(dev.distance, 6)} at w = ${f(dev.w, 6)}` +
      `  loop-free ${c.loopFree(r) ? 'yes' : 'no'}`);
  }
}
