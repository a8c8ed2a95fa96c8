// Example 03: a network client smooths an entity's position. The server sends a timestamped
// sample every 50 ms; each arrives 100 ms later, give or take 15 ms of jitter. The client draws at
// 60 Hz, sampling the stream a little in the past: TPS needs one sample interval of delay, CR two.
#include <threepoint/threepoint.hpp>

#include <cmath>
#include <cstdio>

using namespace threepoint;
using P = point<double, 2>;

// The entity's true path: a circle of radius 5, one radian per second.
P truth(double t) { return {{5 * std::cos(t), 5 * std::sin(t)}}; }

int main() {
  const double send_dt = 0.05, latency = 0.100, jitter = 0.015, frame = 1.0 / 60;
  for (tangent_rule rule : {tangent_rule::three_point, tangent_rule::catmull_rom}) {
    stream_options<double, 2> o;
    o.rule = rule;
    o.knots = knot_rule::times;
    stream<double, 2> net(o);
    // render at server time now - latency - jitter - (1 + latency_points) sample intervals
    const double delay = latency + jitter + (1 + net.latency_points()) * send_dt;
    unsigned x = 1;  // a small deterministic generator (ZX81), the same in every language
    int sent = 0, frames = 0, extrapolated = 0;
    double next_arrival = latency, max_err = 0, sum_err = 0;
    for (int f = 0; f * frame < 4.0; ++f) {
      const double now = f * frame;
      while (next_arrival <= now) {  // deliver every sample that has arrived
        const double ts = sent * send_dt;
        net.push(truth(ts), ts);
        ++sent;
        x = (75 * x + 74) % 65537;
        next_arrival = sent * send_dt + latency + jitter * (2.0 * x / 65537.0 - 1.0);
      }
      const double t = now - delay;
      if (sent < 2 || t < net.domain_begin()) continue;
      kinematics<double, 2> k{};
      net.sample(t, k);
      if (t > net.ready_until()) ++extrapolated;
      const double err = norm(k.position - truth(t));
      max_err = std::fmax(max_err, err);
      sum_err += err;
      ++frames;
    }
    std::printf("%-22s delay %.0f ms  frames %d  extrapolated %d  error mean %.6f max %.6f\n",
                rule == tangent_rule::three_point ? "three-point (times)" : "catmull-rom (times)", delay * 1000,
                frames, extrapolated, sum_err / frames, max_err);
  }
}
