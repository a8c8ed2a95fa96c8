// The real-time stream: equals the batch curve, C1 across joins, retargets and late rejoins,
// allocates nothing after construction, and a rejected call changes nothing.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <cstdlib>
#include <memory>
#include <new>

#include "common.hpp"

// Count every allocation in this test binary.
static std::atomic<long> g_news{0};
void* operator new(std::size_t n) {
  ++g_news;
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t n) { return operator new(n); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }

namespace {
using namespace threepoint;
using tpt::pt;
using P3 = pt<double, 3>;
using opts = stream_options<double, 3>;

struct method {
  tangent_rule rule;
  knot_rule knots;
  double value;
  const char* name;
};
const method methods[] = {
    {tangent_rule::three_point, knot_rule::uniform, 1.0, "tps uniform"},
    {tangent_rule::three_point, knot_rule::uniform, 0.7, "tps alpha 0.7"},
    {tangent_rule::three_point, knot_rule::power, 0.5, "tps beta 0.5"},
    {tangent_rule::three_point, knot_rule::times, 0, "tps times"},
    {tangent_rule::catmull_rom, knot_rule::uniform, 0.5, "cr uniform"},
    {tangent_rule::catmull_rom, knot_rule::power, 0.5, "cr centripetal"},
    {tangent_rule::catmull_rom, knot_rule::times, 0, "cr times"},
};

opts options_of(const method& m) {
  opts o;
  o.rule = m.rule;
  o.knots = m.knots;
  if (m.knots == knot_rule::uniform) o.alpha = m.value;
  if (m.knots == knot_rule::power) o.beta = m.value;
  return o;
}

spline<double, 3> batch_of(const method& m, const std::vector<P3>& pts, const std::vector<double>& times) {
  spline<double, 3> g;
  g.points = pts;
  g.rule = m.rule;
  g.param = m.knots == knot_rule::uniform ? parameterization<double>::uniform(m.value)
            : m.knots == knot_rule::power ? parameterization<double>::power(m.value)
                                          : parameterization<double>::timestamps(times);
  return g;
}

status push(stream<double, 3>& s, const P3& p, double t) { return s.timed() ? s.push(p, t) : s.push(p); }

double seg_scale(const hermite_segment<double, 3>& s) {
  double m = 0;
  for (const auto& c : s.c) m = std::max(m, max_abs(c));
  return m;
}

// Position and velocity continuous across every join the stream has kept.
void expect_c1(const stream<double, 3>& s, const char* where) {
  for (std::size_t i = 1; i < s.segments(); ++i) {
    const auto& a = s.segment(i - 1);
    const auto& b = s.segment(i);
    const double S = std::max(seg_scale(a), seg_scale(b));
    ASSERT_NEAR(a.t1(), b.t0, 1e-12 * std::max(1.0, std::fabs(b.t0))) << where;
    EXPECT_LE(tpt::dist_inf(a.position_at(1), b.position_at(0)), 1e-12 * S) << where << " join " << i;
    EXPECT_LE(tpt::dist_inf(a.velocity_at(1), b.velocity_at(0)), 1e-12 * S * std::max(a.inv_h, b.inv_h))
        << where << " join " << i;
  }
}

TEST(Stream, EqualsTheBatchCurve) {
  std::mt19937_64 rng(tpt::g_seed + 10);
  for (int it = 0; it < tpt::g_count; ++it)
    for (const method& m : methods) {
      SCOPED_TRACE(m.name);
      const std::size_t n = 3 + rng() % 10;
      const auto pts = tpt::random_points<double, 3>(rng, n);
      std::vector<double> times(n);
      for (std::size_t i = 0; i < n; ++i) times[i] = 0.5 * double(i) + 0.3 * std::sin(double(i * i));
      auto o = options_of(m);
      o.history = 64;
      stream<double, 3> s(o);
      for (std::size_t i = 0; i < n; ++i) ASSERT_EQ(push(s, pts[i], times[i]), status::ok);
      const auto c = batch_of(m, pts, times).build();
      EXPECT_EQ(s.latency_points(), m.rule == tangent_rule::three_point ? 0 : 1);
      const double ready = s.ready_until();
      EXPECT_NEAR(ready, c.knots()[n - 1 - std::size_t(s.latency_points())], 1e-12 * (1 + std::fabs(ready)));
      for (int k = 0; k <= 200; ++k) {
        const double t = c.domain_begin() + (ready - c.domain_begin()) * k / 200.0;
        kinematics<double, 3> got;
        ASSERT_EQ(s.peek(t, got), status::ok);
        const auto want = c.kinematics_unchecked(t);
        const auto& seg = c.segments()[c.locate(t).segment];
        const double S = seg_scale(seg);
        EXPECT_LE(tpt::dist_inf(got.position, want.position), 1e-12 * S) << t;
        EXPECT_LE(tpt::dist_inf(got.velocity, want.velocity), 1e-12 * S * seg.inv_h) << t;
      }
    }
}

// Random push / sample / retarget sequences, with the clock sometimes ahead of the data.
TEST(Stream, C1AcrossJoinsRetargetsAndLatePoints) {
  std::mt19937_64 rng(tpt::g_seed + 11);
  std::uniform_real_distribution<double> u(0, 1);
  int retargets = 0, late = 0;
  for (int it = 0; it < tpt::g_count; ++it)
    for (const method& m : methods) {
      SCOPED_TRACE(std::string(m.name) + " iteration " + std::to_string(it));
      auto o = options_of(m);
      o.history = 64;
      stream<double, 3> s(o);
      double data_t = 0, clock = 0;
      for (int step = 0; step < 40; ++step) {
        const double r = u(rng);
        if (r < 0.5 || s.pushed() < 3) {
          data_t += 0.2 + u(rng);
          P3 p = tpt::random_point<double, 3>(rng);
          if (u(rng) < 0.1 && s.pushed() > 0) {  // repeated point
            kinematics<double, 3> k;
            s.peek(s.newest_knot(), k);
            p = k.position;
          }
          const bool was_late = s.clock() > s.ready_until();
          if (push(s, p, data_t) == status::ok && was_late) ++late;
        } else if (r < 0.85) {
          // the clock advances; sometimes past the ready end (a late point)
          clock = std::max(clock, s.clock());
          clock += (s.ready_until() - clock) * u(rng) + (u(rng) < 0.2 ? 0.5 : 0.0);
          kinematics<double, 3> k;
          ASSERT_EQ(s.sample(std::max(clock, s.domain_begin()), k), status::ok);
          ASSERT_TRUE(all_finite(k.position) && all_finite(k.velocity));
        } else {
          const double lo = std::max(s.clock(), s.domain_begin());
          const double at = lo + 0.3 * u(rng) * (std::max(s.ready_until(), lo) - lo);
          data_t = std::max(data_t, at) + 0.5;
          const P3 p = tpt::random_point<double, 3>(rng);
          const status st = s.timed() ? s.retarget(p, at, data_t) : s.retarget(p, at);
          if (st == status::ok) ++retargets;
        }
        expect_c1(s, "after a step");
        if (HasFailure()) return;
      }
    }
  // the sequences did exercise what they are meant to
  EXPECT_GT(retargets, tpt::g_count);
  EXPECT_GT(late, tpt::g_count);
  std::printf("C1 sequences: %d retargets, %d late-point rejoins\n", retargets, late);
}

TEST(Stream, RetargetIsC1AndRepeatable) {
  for (const method& m : methods) {
    SCOPED_TRACE(m.name);
    stream<double, 3> s(options_of(m));
    const P3 pts[] = {{{0, 0, 0}}, {{1, 0, 0}}, {{2, 1, 0}}, {{3, 1, 1}}};
    for (int i = 0; i < 4; ++i) ASSERT_EQ(push(s, pts[i], i), status::ok);
    const double k0 = s.segment(s.segments() - 1).t0, k1 = s.ready_until();
    kinematics<double, 3> before, after;
    double at = k0 + 0.3 * (k1 - k0);
    for (int rep = 0; rep < 3; ++rep) {  // several times within one segment
      ASSERT_EQ(s.sample(at, before), status::ok);
      const P3 target{{2.0 + rep, -1.0, 0.5}};
      ASSERT_EQ(s.timed() ? s.retarget(target, at, at + 1.0) : s.retarget(target, at), status::ok);
      ASSERT_EQ(s.peek(at, after), status::ok);
      EXPECT_LE(tpt::dist_inf(before.position, after.position), 1e-14);
      EXPECT_LE(tpt::dist_inf(before.velocity, after.velocity), 1e-12);
      if (m.rule == tangent_rule::catmull_rom) {
        ASSERT_EQ(push(s, P3{{4, 0, 0}}, at + 2.0), status::ok);  // CR needs the point after the target
      }
      kinematics<double, 3> end;
      ASSERT_EQ(s.peek(s.ready_until(), end), status::ok);
      EXPECT_LE(tpt::dist_inf(end.position, target), 1e-12) << "reaches the new target";
      expect_c1(s, "after retarget");
      at = at + 0.25 * (s.ready_until() - at);
    }
    // rejected: before the clock, and past the current segment
    EXPECT_EQ(s.timed() ? s.retarget(P3{{0, 0, 0}}, s.clock() - 0.1, 99.0) : s.retarget(P3{{0, 0, 0}}, s.clock() - 0.1),
              status::out_of_domain);
  }
}

TEST(Stream, LatePointExtrapolatesHoldsAndRejoins) {
  for (const method& m : methods) {
    SCOPED_TRACE(m.name);
    auto o = options_of(m);
    o.horizon = 0.5;
    stream<double, 3> s(o);
    for (int i = 0; i < 4; ++i) ASSERT_EQ(push(s, P3{{double(i), double(i % 2), 0}}, i), status::ok);
    const double end = s.ready_until();
    kinematics<double, 3> k0, k1, k2;
    ASSERT_EQ(s.sample(end, k0), status::ok);
    ASSERT_EQ(s.sample(end + 0.25, k1), status::ok);
    EXPECT_GT(dot(k1.velocity, k0.velocity), 0.0) << "continues along the end tangent";
    ASSERT_EQ(s.sample(end + 2.0, k2), status::ok);
    EXPECT_EQ(k2.velocity, (P3{{0, 0, 0}})) << "holds after the horizon";
    const auto hold = k2.position;
    EXPECT_LE(tpt::dist_inf(hold, k0.position + 0.25 * k0.velocity), 1e-12) << "stops at P + m H / 2";
    ASSERT_EQ(push(s, P3{{5, 0, 0}}, 10.0), status::ok);
    if (m.rule == tangent_rule::catmull_rom) {
      ASSERT_EQ(push(s, P3{{6, 1, 0}}, 11.0), status::ok);
    }
    kinematics<double, 3> again;
    ASSERT_EQ(s.peek(end + 2.0, again), status::ok);
    EXPECT_LE(tpt::dist_inf(again.position, hold), 1e-12) << "the past output is kept";
    expect_c1(s, "after rejoin");
  }
}

// t -> S t with the points unchanged is the same motion in slower time, so the tail at the same
// fraction of its horizon is at the same position for every S. At S = 1e200, tau^2 overflowed.
TEST(Stream, TailScalesWithTheKnots) {
  for (const method& m : methods) {
    if (m.knots != knot_rule::uniform) continue;  // uniform knots: the horizon is time_scale
    SCOPED_TRACE(m.name);
    std::vector<P3> ref;
    for (const double scale : {1.0, 1e100, 1e200, 1e300}) {
      auto o = options_of(m);
      o.time_scale = scale;
      stream<double, 3> s(o);
      for (int i = 0; i < 4; ++i) ASSERT_EQ(s.push(P3{{double(i), double(i % 2), 1}}), status::ok);
      std::vector<P3> got;
      for (const double f : {0.0, 0.25, 0.5, 0.75, 0.999, 1.0, 2.0}) {
        kinematics<double, 3> k;
        ASSERT_EQ(s.peek(s.ready_until() + f * scale, k), status::ok);
        ASSERT_TRUE(all_finite(k.position)) << scale << " " << f;
        got.push_back(k.position);
      }
      if (ref.empty()) ref = got;
      for (std::size_t i = 0; i < got.size(); ++i) EXPECT_LE(tpt::dist_inf(got[i], ref[i]), 1e-14) << scale << " " << i;
    }
  }
}

// A knot that would overflow is refused, as the curve's knots are (it made ready_until() inf and
// every later point unreachable).
TEST(Stream, KnotsThatOverflowAreRefused) {
  for (const method& m : methods) {
    if (m.knots == knot_rule::times) continue;  // its knots are the given (finite) times
    SCOPED_TRACE(m.name);
    auto o = options_of(m);
    o.time_scale = m.knots == knot_rule::uniform ? 1e308 : 1e307;
    stream<double, 3> s(o);
    status st = status::ok;
    int accepted = 0;
    for (int i = 0; i < 40 && st == status::ok; ++i) {
      st = s.push(P3{{double(i), double(i % 2), 0}});
      if (st == status::ok) ++accepted;
      EXPECT_TRUE(std::isfinite(s.ready_until()) && std::isfinite(s.newest_knot())) << i;
    }
    EXPECT_EQ(st, status::bad_parameter);
    EXPECT_GE(accepted, 2);
    EXPECT_EQ(s.pushed(), std::size_t(accepted));
    kinematics<double, 3> k;
    ASSERT_EQ(s.peek(s.ready_until(), k), status::ok);
    EXPECT_TRUE(all_finite(k.position));
  }
}

TEST(Stream, RejectsBadInputAndKeepsItsState) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  opts timed;
  timed.knots = knot_rule::times;
  stream<double, 3> s(timed);
  kinematics<double, 3> k;
  EXPECT_EQ(s.peek(0, k), status::not_ready);
  ASSERT_EQ(s.push(P3{{0, 0, 0}}, 1.0), status::ok);
  ASSERT_EQ(s.push(P3{{1, 0, 0}}, 2.0), status::ok);
  EXPECT_EQ(s.push(P3{{1, 1, 0}}, 2.0), status::not_increasing);
  EXPECT_EQ(s.push(P3{{1, 1, 0}}, 1.5), status::not_increasing);
  EXPECT_EQ(s.push(P3{{nan, 1, 0}}, 3.0), status::not_finite);
  EXPECT_EQ(s.push(P3{{1, 1, 0}}, nan), status::not_finite);
  EXPECT_EQ(s.push(P3{{1, 1, 0}}), status::bad_parameter);
  EXPECT_EQ(s.pushed(), 2u);
  EXPECT_EQ(s.ready_until(), 2.0);
  opts bad;
  bad.beta = -1;
  bad.knots = knot_rule::power;
  EXPECT_THROW((stream<double, 3>{bad}), invalid_input);
  // too few; and more than a ring twice as large can hold (the storage rounds up to a power of two)
  const std::size_t most = std::vector<hermite_segment<double, 3>>().max_size() / 2;
  for (std::size_t history : {std::size_t(3), most + 1, std::numeric_limits<std::size_t>::max() / 2 + 1,
                              std::numeric_limits<std::size_t>::max()}) {
    opts big;
    big.history = history;
    EXPECT_THROW((stream<double, 3>{big}), invalid_input) << history;
  }
}

struct snapshot {
  std::size_t pushed, segments;
  double ready, newest, clock;
  std::vector<double> coeffs;
  bool operator==(const snapshot& o) const {
    return pushed == o.pushed && segments == o.segments && ready == o.ready && newest == o.newest &&
           (clock == o.clock || (std::isinf(clock) && std::isinf(o.clock))) && coeffs == o.coeffs;
  }
};
snapshot snap(const stream<double, 3>& s) {
  snapshot n{s.pushed(), s.segments(), s.ready_until(), s.newest_knot(), s.clock(), {}};
  for (std::size_t i = 0; i < s.segments(); ++i) {
    const auto& g = s.segment(i);
    for (double x : {g.t0, g.h, g.inv_h}) n.coeffs.push_back(x);
    for (const auto& c : {g.c[0], g.c[1], g.c[2], g.c[3], g.d})
      for (int j = 0; j < 3; ++j) n.coeffs.push_back(c[j]);
  }
  // the tail past the ready end shows the anchor's tangent and the horizon
  for (double dt : {0.0, 0.1, 1.0, 10.0}) {
    kinematics<double, 3> k{};
    if (s.peek(s.ready_until() + dt, k) == status::ok)
      for (const auto& v : {k.position, k.velocity, k.acceleration})
        for (int j = 0; j < 3; ++j) n.coeffs.push_back(v[j]);
  }
  return n;
}

// Valid and invalid calls at random: no NaN, bounded output, rejected calls change nothing, and
// after construction not one allocation.
TEST(Stream, FuzzNoAllocationNoNaN) {
  std::mt19937_64 rng(tpt::g_seed + 12);
  std::uniform_real_distribution<double> u(0, 1);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (const method& m : methods)
  for (const double scale_in : {1.0, 1e-150, 1e150}) {
    SCOPED_TRACE(std::string(m.name) + " scale " + std::to_string(scale_in));
    auto o = options_of(m);
    // the parameter-driven clock on the data's scale (docs/streaming.md): knots |D|^beta f ~ 1
    if (m.knots == knot_rule::power) o.time_scale = std::pow(scale_in, -m.value);
    stream<double, 3> s(o);
    std::vector<snapshot> before_buf;
    before_buf.reserve(4);
    double data_t = 0, maxin = scale_in;
    long rejected = 0, accepted = 0, bad_output = 0, changed_on_reject = 0;
    snapshot before = snap(s);
    before.coeffs.reserve(20000);
    const int steps = 50 * tpt::g_count;
    std::vector<snapshot> keep(1, before);
    keep[0].coeffs.reserve(20000);
    const long news0 = g_news.load();
    long news_in_calls = 0;
    for (int i = 0; i < steps; ++i) {
      const double r = u(rng);
      P3 p = scale_in * tpt::random_point<double, 3>(rng);
      if (u(rng) < 0.03) p[static_cast<int>(rng() % 3)] = 7e307;  // near overflow
      maxin = std::max(maxin, max_abs(p));
      if (u(rng) < 0.1) p[static_cast<int>(rng() % 3)] = nan;
      double t = data_t + (u(rng) < 0.15 ? -0.5 : 0.1 + u(rng));
      if (u(rng) < 0.05) t = nan;
      // a snapshot of the state (allocation here is the test's, not the stream's)
      const long a0 = g_news.load();
      keep[0] = snap(s);
      const long a1 = g_news.load();
      status st;
      if (r < 0.45) {
        st = push(s, p, t);
        if (st == status::ok) data_t = t;
      } else if (r < 0.55) {
        st = s.timed() ? s.push(p) : s.push(p, t);  // the wrong overload
      } else if (r < 0.9) {
        kinematics<double, 3> k;
        const double at = s.domain_begin() + (u(rng) * 1.3) * (s.newest_knot() + 1 - s.domain_begin());
        st = s.sample(at, k);
        if (st == status::ok) {
          const double scale = 50 * maxin;
          if (!all_finite(k.position) || !all_finite(k.velocity) || !all_finite(k.acceleration) ||
              !(max_abs(k.position) <= scale)) {
            ++bad_output;
            ADD_FAILURE() << "t=" << at << " p=" << k.position[0] << "," << k.position[1] << "," << k.position[2]
                          << " v=" << k.velocity[0] << " a=" << k.acceleration[0] << " maxin=" << maxin;
          }
        }
      } else {
        const double at = s.clock() + (u(rng) - 0.2) * 0.5;
        st = s.timed() ? s.retarget(p, at, t) : s.retarget(p, at);
        if (st == status::ok && s.timed()) data_t = std::max(data_t, t);
      }
      const long a2 = g_news.load();
      news_in_calls += a2 - a1;
      (void)a0;
      if (st == status::ok) {
        ++accepted;
      } else {
        ++rejected;
        if (!(snap(s) == keep[0])) ++changed_on_reject;
      }
      expect_c1(s, "fuzz");
      if (HasFailure()) return;
    }
    (void)news0;
    EXPECT_EQ(news_in_calls, 0) << "the stream allocated";
    EXPECT_EQ(bad_output, 0);
    EXPECT_EQ(changed_on_reject, 0);
    EXPECT_GT(accepted, steps / 4);
    EXPECT_GT(rejected, steps / 20);
  }
}
}  // namespace

namespace {
// Regression: a retarget a subnormal step after a segment start left a segment with 1/h = inf.
TEST(Stream, SubnormalTruncationStaysFinite) {
  opts o;
  o.rule = tangent_rule::catmull_rom;
  o.knots = knot_rule::power;
  stream<double, 3> s(o);
  for (int i = 0; i < 4; ++i) ASSERT_EQ(s.push(P3{{0, 0, 0}}), status::ok);
  ASSERT_EQ(s.retarget(P3{{0, 0, 0.03}}, 0.0), status::ok);
  ASSERT_EQ(s.push(P3{{0, 0, 0}}), status::ok);
  ASSERT_EQ(s.retarget(P3{{0, 0, 0}}, 5e-324), status::ok);
  for (double t : {s.domain_begin(), 1e-300, 0.1, 1.0}) {
    kinematics<double, 3> k;
    ASSERT_EQ(s.peek(t, k), status::ok) << t;
    EXPECT_TRUE(all_finite(k.position) && all_finite(k.velocity) && all_finite(k.acceleration)) << t;
  }
  for (std::size_t i = 0; i < s.segments(); ++i) EXPECT_TRUE(std::isfinite(s.segment(i).inv_h));
}
}  // namespace

namespace {
// A point whose segment would overflow is refused (no inf or NaN gets out), the state unchanged.
TEST(Stream, OverflowIsRefused) {
  stream<double, 3> s(opts{});
  ASSERT_EQ(s.push(P3{{0, 0, 0}}), status::ok);
  EXPECT_EQ(s.push(P3{{7e307, 0, 0}}), status::bad_parameter);
  EXPECT_EQ(s.pushed(), 1u);
  EXPECT_EQ(s.push(P3{{1, 0, 0}}), status::ok);
  for (double t = 0; t <= 3; t += 0.25) {
    kinematics<double, 3> k;
    ASSERT_EQ(s.peek(t, k), status::ok);
    EXPECT_TRUE(all_finite(k.position) && all_finite(k.velocity) && all_finite(k.acceleration)) << t;
  }
  opts timed;
  timed.knots = knot_rule::times;
  stream<double, 3> st(timed);
  ASSERT_EQ(st.push(P3{{0, 0, 0}}, 0.0), status::ok);
  EXPECT_EQ(st.push(P3{{1, 0, 0}}, 1e-200), status::bad_parameter) << "acceleration 1e400 in the tail";
}

// Nothing accepted is lost: a push that would drop a segment the clock has not passed is refused.
TEST(Stream, HistoryFullRefusesUnplayedSegments) {
  opts o;
  o.history = 8;
  stream<double, 3> s(o);
  std::size_t accepted = 0;
  for (int i = 0; i < 12; ++i)
    if (s.push(P3{{double(i), 0, 0}}) == status::ok) ++accepted;
  EXPECT_EQ(accepted, 9u);  // 8 segments
  kinematics<double, 3> k;
  ASSERT_EQ(s.peek(0.5, k), status::ok) << "the first segment is still there";
  EXPECT_EQ(s.push(P3{{9, 0, 0}}), status::history_full);
  ASSERT_EQ(s.sample(3.5, k), status::ok);  // the clock passes three segments
  for (int i = 9; i < 12; ++i) EXPECT_EQ(s.push(P3{{double(i), 0, 0}}), status::ok);
  EXPECT_EQ(s.push(P3{{12, 0, 0}}), status::history_full);
}

// A push builds its segment in the ring's spare slot. With the ring full (history of every size,
// a power of two or not), a refused push, on time or late, leaves every kept segment and the tail
// as they were, and an accepted one drops only the oldest.
TEST(Stream, FullRingRefusalKeepsEverySegment) {
  for (const method& m : methods)
    for (std::size_t history : {4u, 5u, 7u, 8u, 16u}) {
      SCOPED_TRACE(std::string(m.name) + " history " + std::to_string(history));
      auto o = options_of(m);
      o.history = history;
      stream<double, 3> s(o);
      std::mt19937_64 rng(tpt::g_seed + 41 + history);
      double t = 0;
      kinematics<double, 3> k;
      for (std::size_t i = 0; i < 3 * history; ++i) {
        ASSERT_EQ(push(s, tpt::random_point<double, 3>(rng), t += 1), status::ok);
        ASSERT_EQ(s.sample(s.ready_until(), k), status::ok);  // the clock keeps up: old segments may go
      }
      ASSERT_EQ(s.segments(), history);
      for (bool late : {false, true}) {
        if (late) {
          ASSERT_EQ(s.sample(s.ready_until() + 0.25 * s.segment(history - 1).h, k), status::ok);
        }
        stream<double, 3> probe = s;  // s goes on below
        snapshot before = snap(probe);
        status st = push(probe, P3{{7e307, -7e307, 0}}, t + 1);
        if (st == status::ok && m.rule == tangent_rule::catmull_rom && m.knots == knot_rule::power) {
          // centripetal CR takes the far point as pending (its interval is only ~1e154); the
          // segment to it is refused when the next point decides its tangent
          before = snap(probe);
          st = push(probe, P3{{0, 0, 0}}, t + 2);
        }
        EXPECT_EQ(st, status::bad_parameter) << (late ? "late" : "on time");
        EXPECT_TRUE(snap(probe) == before) << (late ? "late" : "on time");
      }
      {  // the ring full of segments the clock has not reached: history_full, nothing changed
        stream<double, 3> probe = s;
        double tp = t;
        for (std::size_t i = 0; i < history; ++i) ASSERT_EQ(push(probe, tpt::random_point<double, 3>(rng), tp += 1), status::ok);
        const snapshot before = snap(probe);
        EXPECT_EQ(push(probe, tpt::random_point<double, 3>(rng), tp + 1), status::history_full);
        EXPECT_TRUE(snap(probe) == before) << "history_full";
      }
      std::vector<hermite_segment<double, 3>> old;
      for (std::size_t i = 0; i < s.segments(); ++i) old.push_back(s.segment(i));
      ASSERT_EQ(push(s, tpt::random_point<double, 3>(rng), t += 1), status::ok);  // late: with tail pieces
      ASSERT_EQ(s.segments(), history);
      std::size_t fresh = 0;  // the segments this push added, all after the old ones
      for (std::size_t i = 0; i < history; ++i) fresh += s.segment(i).t0 >= old.back().t1() ? 1 : 0;
      ASSERT_GE(fresh, 1u);
      for (std::size_t i = 0; i + fresh < history; ++i) {
        const auto &a = s.segment(i), &b = old[i + fresh];
        EXPECT_TRUE(a.t0 == b.t0 && a.h == b.h && a.c[0] == b.c[0] && a.c[1] == b.c[1] && a.c[2] == b.c[2] &&
                    a.c[3] == b.c[3] && a.d == b.d)
            << "segment " << i << " of " << history << ", " << fresh << " new";
      }
      expect_c1(s, "after the refusals");
    }
}

// Whatever a stream accepts, it samples finite: position, velocity and acceleration, on the
// segments and in the tail, at the edges of the range (regressions: an accepted segment whose
// acceleration, 8 M / h^2, overflowed where 6 M / h^2 did not; a tail checked with m / H but
// computed as (-1/H) m; a subnormal horizon, whose -1/H is -inf; CR's first pending point checked
// against the horizon from before it was pending).
struct probe_case {
  const char* name;
  stream_options<double, 1> o;
  std::vector<double> points;
};
TEST(Stream, AcceptedMeansFinite) {
  using P1 = point<double, 1>;
  const double big = std::numeric_limits<double>::max();
  std::vector<probe_case> cases;
  {
    probe_case c{"tps alpha 2.5 from rest", {}, {0.0, 0.3 * big}};
    c.o.alpha = 2.5;
    c.o.start = end_condition<double, 1>::at_rest();
    cases.push_back(c);
  }
  {
    probe_case c{"start tangent at the horizon's limit", {}, {0.0, 1.0}};
    c.o.horizon = 0.24698145349975675;
    c.o.start = end_condition<double, 1>::given(P1{{4.4399686339482897e307}});
    cases.push_back(c);
  }
  {
    probe_case c{"cr first pending point", {}, {0.0, 1e-200, 2e-200}};
    c.o.rule = tangent_rule::catmull_rom;
    c.o.knots = knot_rule::power;
    c.o.start = end_condition<double, 1>::given(P1{{1e300}});
    cases.push_back(c);
  }
  // and a sweep of large chords and tangents against the checks' edges
  for (double f : {0.05, 0.06, 0.0625, 0.07, 0.1, 0.125, 0.2, 0.3, 0.5})
    for (double alpha : {0.5, 1.0, 2.0, 2.5}) {
      probe_case c{"sweep", {}, {0.0, f * big, 0.0}};
      c.o.alpha = alpha;
      cases.push_back(c);
    }
  for (const auto& c : cases) {
    SCOPED_TRACE(c.name);
    std::unique_ptr<stream<double, 1>> s;
    try {
      s = std::make_unique<stream<double, 1>>(c.o);
    } catch (const invalid_input&) {
      continue;  // refused up front: nothing to sample
    }
    for (double x : c.points) {
      if (s->push(P1{{x}}) != status::ok) continue;
      const double a = s->domain_begin(), b = s->newest_knot() + 3 * std::max(1.0, s->lag());
      for (int i = 0; i <= 64; ++i) {
        kinematics<double, 1> k;
        const double t = a + (b - a) * i / 64;
        ASSERT_EQ(s->peek(t, k), status::ok);
        EXPECT_TRUE(std::isfinite(k.position[0]) && std::isfinite(k.velocity[0]) && std::isfinite(k.acceleration[0]))
            << "after " << x << " at t = " << t << ": " << k.position[0] << " " << k.velocity[0] << " "
            << k.acceleration[0];
      }
      for (std::size_t i = 0; i < s->segments(); ++i) {
        const auto& g = s->segment(i);
        for (double w : {0.0, 1.0})
          EXPECT_TRUE(std::isfinite(g.acceleration_at(w)[0]) && std::isfinite(g.velocity_at(w)[0])) << i << " " << w;
      }
    }
  }
  stream_options<double, 1> tiny;
  tiny.horizon = 1e-310;  // its reciprocal overflows: -1/H would be -inf in the tail
  EXPECT_THROW((stream<double, 1>{tiny}), invalid_input);
}

TEST(Stream, ResetIsAFreshStream) {
  for (const method& m : methods) {
    SCOPED_TRACE(m.name);
    auto o = options_of(m);
    o.start = end_condition<double, 3>::given(P3{{1, 0, 0}});
    stream<double, 3> used(o), fresh(o);
    for (int i = 0; i < 5; ++i) push(used, P3{{100.0 * i, 3.0 * i, 0}}, 10.0 * i);
    kinematics<double, 3> k;
    used.sample(25, k);
    used.reset();
    EXPECT_EQ(snap(used), snap(fresh));
    for (auto* s : {&used, &fresh}) ASSERT_EQ(push(*s, P3{{0, 0, 0}}, 0.0), status::ok);
    EXPECT_EQ(snap(used), snap(fresh));
  }
}
}  // namespace
