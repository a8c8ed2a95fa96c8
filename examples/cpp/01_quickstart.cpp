// Example 01: a recursive Three-Point-Spline and a centripetal Catmull-Rom through five points.
// The same example, printing the same numbers, is in examples/python and examples/js.
#include <threepoint/threepoint.hpp>

#include <array>
#include <cstdio>
#include <vector>

int main() {
  using namespace threepoint;
  const std::vector<std::array<double, 2>> pts{{0, 0}, {1, 2}, {3, 3}, {4, 1}, {6, 2}};
  const auto tps = three_point_spline(pts, parameterization<double>::power(0.5));
  const auto cr = catmull_rom_spline(pts, parameterization<double>::centripetal());
  for (const auto* c : {&tps, &cr}) {
    std::printf("%s, beta = 0.5\n", c == &tps ? "three-point spline" : "catmull-rom spline");
    for (std::size_t r = 0; r < c->size(); ++r) {
      const auto& s = c->segments()[r];
      const double t = s.t0 + 0.5 * s.h;  // the middle of segment r
      const auto p = c->evaluate(t), v = c->evaluate(t, 1);
      const auto dev = c->max_chord_deviation(r);
      std::printf("  segment %zu: knots [%.6f, %.6f]  F(mid) = (%.6f, %.6f)  F'(mid) = (%.6f, %.6f)"
                  "  chord deviation %.6f at w = %.6f  loop-free %s\n",
                  r, c->knots()[r], c->knots()[r + 1], p[0], p[1], v[0], v[1], dev.distance, dev.w,
                  c->loop_free(r) ? "yes" : "no");
    }
  }
}
