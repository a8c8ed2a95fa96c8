// Properties on seeded random input (--seed, --count): interpolation, C1 at joins, affine and
// similarity invariance, derivatives against finite differences, the chord-deviation maximum, and
// loops (none where the guarantee holds, one for uniform TPS with alpha > 4).
#include <gtest/gtest.h>

#include <cmath>

#include "common.hpp"

namespace {
using namespace threepoint;
using tpt::pt;

struct config {
  tangent_rule rule;
  knot_rule knots;
  double value;  // alpha or beta
  const char* name;
};

const config configs[] = {
    {tangent_rule::three_point, knot_rule::uniform, 1.0, "tps alpha 1"},
    {tangent_rule::three_point, knot_rule::uniform, 0.5, "tps alpha 0.5"},
    {tangent_rule::three_point, knot_rule::uniform, 3.5, "tps alpha 3.5"},
    {tangent_rule::three_point, knot_rule::power, 0.5, "tps beta 0.5"},
    {tangent_rule::three_point, knot_rule::power, 1.0, "tps beta 1"},
    {tangent_rule::three_point, knot_rule::power, 2.0, "tps beta 2"},
    {tangent_rule::three_point, knot_rule::times, 0.0, "tps times"},
    {tangent_rule::catmull_rom, knot_rule::uniform, 0.5, "cr alpha 0.5"},
    {tangent_rule::catmull_rom, knot_rule::power, 0.5, "cr centripetal"},
    {tangent_rule::catmull_rom, knot_rule::power, 1.0, "cr chordal"},
    {tangent_rule::catmull_rom, knot_rule::times, 0.0, "cr times"},
};

std::vector<double> random_times(std::mt19937_64& rng, std::size_t n) {
  std::uniform_real_distribution<double> u(0.05, 2.0);
  std::vector<double> t(n);
  t[0] = u(rng) - 1.0;
  for (std::size_t i = 1; i < n; ++i) t[i] = t[i - 1] + u(rng);
  return t;
}

template <int N>
spline<double, N> make(const config& c, std::vector<pt<double, N>> pts, const std::vector<double>& times) {
  spline<double, N> g;
  g.points = std::move(pts);
  g.rule = c.rule;
  if (c.knots == knot_rule::uniform) g.param = parameterization<double>::uniform(c.value);
  else if (c.knots == knot_rule::power) g.param = parameterization<double>::power(c.value);
  else g.param = parameterization<double>::timestamps(times);
  return g;
}

double scale_of(const curve<double, 3>& cv, std::size_t r) {
  const auto& s = cv.segments()[r];
  double m = 0;
  for (const auto& c : s.c) m = std::max(m, max_abs(c));
  return m;
}

template <int N>
double seg_scale(const hermite_segment<double, N>& s) {
  double m = 0;
  for (const auto& c : s.c) m = std::max(m, max_abs(c));
  return m;
}

TEST(Properties, InterpolationAndC1) {
  std::mt19937_64 rng(tpt::g_seed);
  for (int it = 0; it < tpt::g_count; ++it) {
    for (const config& c : configs) {
      SCOPED_TRACE(std::string(c.name) + " iteration " + std::to_string(it));
      const std::size_t n = 2 + rng() % 12;
      auto pts = tpt::random_points<double, 3>(rng, n);
      if (it % 5 == 4 && n > 3) pts[2] = pts[1];  // a repeated point
      const auto times = random_times(rng, n);
      const auto cv = make<3>(c, pts, times).build();
      for (std::size_t j = 0; j < n; ++j) {
        const double S = std::max(1.0, max_abs(pts[j]));
        EXPECT_LE(tpt::dist_inf(cv(cv.knots()[j]), pts[j]), 1e-13 * S) << "knot " << j;
      }
      // consecutive segments that are not skipped join C1, also across repeated points
      const hermite_segment<double, 3>* prev = nullptr;
      for (const auto& b : cv.segments()) {
        if (b.skipped()) continue;
        if (prev != nullptr) {
          const auto& a = *prev;
          const double S = std::max(seg_scale(a) * a.inv_h, seg_scale(b) * b.inv_h);
          EXPECT_LE(tpt::dist_inf(a.position_at(1.0), b.position_at(0.0)), 1e-13 * std::max(seg_scale(a), seg_scale(b)));
          EXPECT_LE(tpt::dist_inf(a.velocity_at(1.0), b.velocity_at(0.0)), 1e-12 * S) << "join at " << b.t0;
        }
        prev = &b;
      }
    }
  }
}

// Uniform and timed forms: any affine map. Recursive forms: similarities only (ERRATA B7), with the
// knots scaled by lambda^beta.
TEST(Properties, Invariance) {
  std::mt19937_64 rng(tpt::g_seed + 1);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int it = 0; it < tpt::g_count; ++it) {
    for (const config& c : configs) {
      SCOPED_TRACE(std::string(c.name) + " iteration " + std::to_string(it));
      const std::size_t n = 3 + rng() % 8;
      const auto pts = tpt::random_points<double, 2>(rng, n);
      const auto times = random_times(rng, n);
      double A[2][2], b[2] = {5 * u(rng), 5 * u(rng)}, knot_scale = 1;
      if (c.knots == knot_rule::power) {
        const double lambda = 0.25 + 3 * (u(rng) + 1), phi = 3 * u(rng), refl = u(rng) < 0 ? -1 : 1;
        A[0][0] = lambda * std::cos(phi); A[0][1] = -lambda * std::sin(phi) * refl;
        A[1][0] = lambda * std::sin(phi); A[1][1] = lambda * std::cos(phi) * refl;
        knot_scale = std::pow(lambda, c.value);
      } else {
        A[0][0] = 2 * u(rng); A[0][1] = 2 * u(rng); A[1][0] = 2 * u(rng); A[1][1] = 2 * u(rng);
        if (std::fabs(A[0][0] * A[1][1] - A[0][1] * A[1][0]) < 0.1) A[0][0] += 1;
      }
      auto map = [&](const pt<double, 2>& p) {
        return pt<double, 2>{{A[0][0] * p[0] + A[0][1] * p[1] + b[0], A[1][0] * p[0] + A[1][1] * p[1] + b[1]}};
      };
      std::vector<pt<double, 2>> mapped;
      for (const auto& p : pts) mapped.push_back(map(p));
      const auto c1 = make<2>(c, pts, times).build();
      const auto c2 = make<2>(c, mapped, times).build();
      for (double s = 0; s <= 1.0; s += 0.0625) {
        const double t = c1.domain_begin() + s * (c1.domain_end() - c1.domain_begin());
        const double t2 = c.knots == knot_rule::power ? t * knot_scale : t;
        const auto want = map(c1.evaluate_clamped(t));
        const auto got = c2.evaluate_clamped(t2);
        EXPECT_LE(tpt::dist_inf(want, got), 1e-12 * (1 + max_abs(want))) << "s=" << s;
      }
    }
  }
  // A shear changes a recursive curve: the similarity restriction is real.
  std::vector<pt<double, 2>> p{{{0, 0}}, {{1, 0}}, {{1, 2}}, {{3, 3}}}, q;
  for (const auto& x : p) q.push_back({{x[0] + 0.7 * x[1], x[1]}});
  const config tps_b{tangent_rule::three_point, knot_rule::power, 0.5, ""};
  const auto c1 = make<2>(tps_b, p, {}).build(), c2 = make<2>(tps_b, q, {}).build();
  const auto a = c1.evaluate(c1.domain_end() * 0.5);
  const pt<double, 2> sheared{{a[0] + 0.7 * a[1], a[1]}};
  EXPECT_GT(tpt::dist_inf(sheared, c2.evaluate(c2.domain_end() * 0.5)), 1e-3);
}

TEST(Properties, DerivativesMatchFiniteDifferences) {
  std::mt19937_64 rng(tpt::g_seed + 2);
  std::uniform_real_distribution<double> u(0.05, 0.95);
  for (int it = 0; it < tpt::g_count; ++it) {
    for (const config& c : configs) {
      SCOPED_TRACE(std::string(c.name) + " iteration " + std::to_string(it));
      const std::size_t n = 3 + rng() % 6;
      const auto cv = make<3>(c, tpt::random_points<double, 3>(rng, n), random_times(rng, n)).build();
      for (std::size_t r = 0; r < cv.size(); ++r) {
        const auto& s = cv.segments()[r];
        if (s.skipped()) continue;
        const double t = s.t0 + u(rng) * s.h, e = 1e-5 * s.h;
        const auto k = cv.kinematics_unchecked(t);
        const auto fp = cv.evaluate_unchecked(t + e), fm = cv.evaluate_unchecked(t - e);
        const auto vp = cv.evaluate_unchecked(t + e, 1), vm = cv.evaluate_unchecked(t - e, 1);
        const double S = scale_of(cv, r);
        for (int i = 0; i < 3; ++i) {
          EXPECT_NEAR(k.velocity[i], (fp[i] - fm[i]) / (2 * e), 1e-6 * S / s.h);
          EXPECT_NEAR(k.acceleration[i], (vp[i] - vm[i]) / (2 * e), 1e-6 * S / (s.h * s.h));
        }
      }
    }
  }
}

// TPS: the maximum is at u = 1/3 and equals eq. (4) / (10) from the points (ERRATA A10, B5).
// CR: the exact maximum agrees with a dense search and is never below it.
TEST(Properties, ChordDeviation) {
  std::mt19937_64 rng(tpt::g_seed + 3);
  for (int it = 0; it < tpt::g_count; ++it) {
    for (const config& c : configs) {
      SCOPED_TRACE(std::string(c.name) + " iteration " + std::to_string(it));
      const std::size_t n = 3 + rng() % 6;
      const auto pts = tpt::random_points<double, 3>(rng, n);
      const auto cv = make<3>(c, pts, random_times(rng, n)).build();
      for (std::size_t r = 0; r < cv.size(); ++r) {
        const auto& s = cv.segments()[r];
        const auto dev = cv.max_chord_deviation(r);
        const pt<double, 3> d = pts[r + 1] - pts[r];
        auto dist = [&](double w) {
          const pt<double, 3> x = s.position_at(w) - pts[r];
          const pt<double, 3> perp = x - (dot(x, d) / dot(d, d)) * d;
          return norm(perp);
        };
        double best = 0, best_w = 0;
        for (int i = 0; i <= 4000; ++i) {
          const double w = i / 4000.0;
          if (dist(w) > best) best = dist(w), best_w = w;
        }
        const double S = scale_of(cv, r);
        EXPECT_GE(dev.distance, best - 1e-12 * S);
        EXPECT_NEAR(dev.distance, best, 1e-6 * S);
        EXPECT_NEAR(dist(dev.w), dev.distance, 1e-12 * S);
        if (c.rule == tangent_rule::three_point && r > 0) {
          EXPECT_NEAR(dev.w, 1.0 / 3.0, 1e-15);
          EXPECT_NEAR(best_w, 1.0 / 3.0, 1e-3);
          const pt<double, 3> d1 = pts[r] - pts[r - 1];
          const double cos_t = dot(d1, d) / (norm(d1) * norm(d)), sin_t = std::sqrt(std::max(0.0, 1 - cos_t * cos_t));
          double closed;
          if (c.knots == knot_rule::uniform) closed = 4.0 / 27.0 * std::fabs(c.value) * norm(d1) * sin_t;  // eq. 4
          else if (c.knots == knot_rule::power)  // eq. 10
            closed = 4.0 / 27.0 * std::pow(norm(d), c.value) * std::pow(norm(d1), 1 - c.value) * sin_t;
          else closed = 4.0 / 27.0 * s.h / cv.segments()[r - 1].h * norm(d1) * sin_t;  // ERRATA D
          EXPECT_NEAR(dev.distance, closed, 1e-10 * S);
        }
      }
    }
  }
}

// Does a 2-D segment cross itself? Polyline of M pieces, any two non-adjacent pieces that cross.
bool self_intersects(const hermite_segment<double, 2>& s, int M = 600) {
  std::vector<pt<double, 2>> q(static_cast<std::size_t>(M) + 1);
  for (int i = 0; i <= M; ++i) q[static_cast<std::size_t>(i)] = s.position_at(double(i) / M);
  auto orient = [](const pt<double, 2>& a, const pt<double, 2>& b, const pt<double, 2>& c) {
    return (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]);
  };
  for (std::size_t i = 0; i < static_cast<std::size_t>(M); ++i)
    for (std::size_t j = i + 2; j < static_cast<std::size_t>(M); ++j) {
      const double o1 = orient(q[i], q[i + 1], q[j]), o2 = orient(q[i], q[i + 1], q[j + 1]);
      const double o3 = orient(q[j], q[j + 1], q[i]), o4 = orient(q[j], q[j + 1], q[i + 1]);
      if (((o1 > 0 && o2 < 0) || (o1 < 0 && o2 > 0)) && ((o3 > 0 && o4 < 0) || (o3 < 0 && o4 > 0))) return true;
    }
  return false;
}

TEST(Properties, LoopFreedom) {
  std::mt19937_64 rng(tpt::g_seed + 4);
  std::uniform_real_distribution<double> ua(-3.0, 3.9), ub(0.0, 3.0);  // ERRATA B2: alpha < 0 too
  int loops_found = 0, loop_cases = 0;
  for (int it = 0; it < tpt::g_count; ++it) {
    const auto pts = tpt::random_points<double, 2>(rng, 6);
    // guaranteed: uniform TPS alpha < 4, recursive TPS any beta, centripetal CR
    const config guaranteed[] = {{tangent_rule::three_point, knot_rule::uniform, ua(rng), "tps alpha"},
                                 {tangent_rule::three_point, knot_rule::power, ub(rng), "tps beta"},
                                 {tangent_rule::catmull_rom, knot_rule::power, 0.5, "centripetal"}};
    for (const config& c : guaranteed) {
      SCOPED_TRACE(std::string(c.name) + " " + std::to_string(c.value));
      const auto cv = make<2>(c, pts, {}).build();
      for (std::size_t r = 0; r < cv.size(); ++r) {
        ASSERT_TRUE(cv.loop_free(r));
        // TPS segment 0 under `extend` lies on its chord (both tangents parallel to it): no loop
        // can form there, but for alpha > 3 it retraces the line (ERRATA B4), which the polyline
        // test would count; the guarantee is about loops of non-collinear configurations.
        if (r == 0 && c.rule == tangent_rule::three_point) continue;
        EXPECT_FALSE(self_intersects(cv.segments()[r])) << "segment " << r;
      }
    }
    // alpha > 4: a loop inside every segment of non-collinear points (ERRATA B2)
    const config loopy{tangent_rule::three_point, knot_rule::uniform, 4.5 + it % 4, "tps alpha > 4"};
    const auto cv = make<2>(loopy, pts, {}).build();
    for (std::size_t r = 1; r < cv.size(); ++r) {
      EXPECT_FALSE(cv.loop_free(r));
      ++loop_cases;
      if (self_intersects(cv.segments()[r], 3000)) ++loops_found;
    }
  }
  // every segment with a real corner loops; allow only near-collinear triples to escape the polyline test
  EXPECT_GE(loops_found, loop_cases * 9 / 10) << loops_found << " of " << loop_cases;
  const config uniform_cr{tangent_rule::catmull_rom, knot_rule::uniform, 0.5, ""};
  EXPECT_FALSE(make<2>(uniform_cr, tpt::random_points<double, 2>(rng, 4), {}).build().loop_free(1));
}
}  // namespace
