// Example 02 (figure 6 of the paper): a robot follows recursive TPS (beta = 0.5) and centripetal
// CR through waypoints. Halfway toward the third waypoint it sees that an obstacle blocks it,
// retargets through an evasion point instead (paper sect. 4) and reaches its goal without stopping.
#include <threepoint/threepoint.hpp>

#include <cstdio>

using namespace threepoint;
using P = point<double, 2>;

int main() {
  const P waypoints[] = {{{0, 0}}, {{2, 1.5}}, {{4, 0.5}}, {{6, 2}}, {{8, 0.5}}, {{10, 1.5}}};
  const int n = 6;
  const P evasion{{3.5, -1.0}};  // replaces the blocked waypoints[2]
  const double dt = 0.01;
  for (tangent_rule rule : {tangent_rule::three_point, tangent_rule::catmull_rom}) {
    stream_options<double, 2> o;
    o.rule = rule;
    o.knots = knot_rule::power;  // parameter-driven clock: a segment lasts |D|^0.5
    o.beta = 0.5;
    stream<double, 2> robot(o);
    std::printf("%s\n", rule == tangent_rule::three_point ? "recursive three-point spline (beta 0.5)"
                                                          : "centripetal catmull-rom");
    // the planner hands over a waypoint whenever the robot enters the newest final segment
    int next = 0;
    while (robot.segments() < 1) robot.push(waypoints[next++]);
    bool retargeted = false;
    double min_speed = 1e300;
    for (int i = 0;; ++i) {
      const double t = i * dt;
      if (next < n && t >= robot.segment(robot.segments() - 1).t0) robot.push(waypoints[next++]);
      if (next == n && robot.lag() > 0) robot.finish();  // CR: the goal needs no point after it
      kinematics<double, 2> k{};
      robot.sample(t, k);
      const double speed = norm(k.velocity);
      if (i > 0 && speed < min_speed) min_speed = speed;
      if (i % 50 == 0) std::printf("  t = %5.2f  at (%8.4f, %8.4f)  speed %.4f\n", t, k.position[0], k.position[1], speed);
      // halfway along the segment toward waypoints[2] the obstacle is seen
      if (!retargeted && robot.ready_until() > 0 && next >= 3) {
        for (std::size_t s = 0; s < robot.segments(); ++s) {
          const auto& seg = robot.segment(s);
          if (max_abs(seg.end() - waypoints[2]) < 1e-9 && t >= seg.t0 + 0.5 * seg.h) {
            robot.retarget(evasion, t);  // the plan after this point is dropped
            retargeted = true;
            next = 3;  // continue with waypoints[3] after the evasion point
            std::printf("  t = %5.2f  obstacle at (%.1f, %.1f): retarget through (%.1f, %.1f) at (%.4f, %.4f)\n", t,
                        waypoints[2][0], waypoints[2][1], evasion[0], evasion[1], k.position[0], k.position[1]);
            break;
          }
        }
      }
      if (next == n && robot.lag() == 0 && t >= robot.ready_until()) {
        std::printf("  goal (%.4f, %.4f) at t = %.2f, lowest speed on the way %.4f\n", k.position[0], k.position[1], t,
                    min_speed);
        break;
      }
    }
  }
}
