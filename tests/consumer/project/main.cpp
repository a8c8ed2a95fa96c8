// A consumer of the installed / embedded library: builds a curve and checks it interpolates.
#include <threepoint/threepoint.hpp>

#include <array>
#include <cstdio>
#include <vector>

int main() {
  const std::vector<std::array<double, 2>> pts{{0, 0}, {1, 0}, {1, 1}};
  const auto c = threepoint::three_point_spline(pts, threepoint::parameterization<double>::centripetal());
  const auto p = c(c.knots()[1]);
  std::printf("threepoint %s: F(k1) = (%g, %g)\n", threepoint::version_string, p[0], p[1]);
  return (p[0] == 1.0 && p[1] == 0.0) ? 0 : 1;
}
