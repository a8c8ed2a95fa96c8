"""Example 01: a recursive Three-Point-Spline and a centripetal Catmull-Rom through five points.
The same example, printing the same numbers, is in examples/cpp and examples/js."""

import numpy as np

import threepoint as tp

pts = np.array([[0, 0], [1, 2], [3, 3], [4, 1], [6, 2]], dtype=np.float64)
tps = tp.ThreePointSpline(pts, beta=0.5)
cr = tp.CatmullRomSpline(pts, beta=0.5)  # centripetal
for name, c in (("three-point spline", tps), ("catmull-rom spline", cr)):
    print(f"{name}, beta = 0.5")
    k = c.knots
    t = k[:-1] + 0.5 * np.diff(k)  # the middle of each segment
    p, v = c.evaluate(t), c.evaluate(t, 1)
    dev, w = c.max_chord_deviation(return_w=True)
    loop_free = c.loop_free
    for r in range(c.segment_count):
        print(
            f"  segment {r}: knots [{k[r]:.6f}, {k[r + 1]:.6f}]  F(mid) = ({p[r, 0]:.6f}, {p[r, 1]:.6f})"
            f"  F'(mid) = ({v[r, 0]:.6f}, {v[r, 1]:.6f})"
            f"  chord deviation {dev[r]:.6f} at w = {w[r]:.6f}  loop-free {'yes' if loop_free[r] else 'no'}"
        )
