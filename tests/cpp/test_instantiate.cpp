// Every float/double x dimension 1..4 combination, instantiated on purpose so no member goes
// uncompiled, plus a user vector type through vector_traits.
#include <gtest/gtest.h>

#include <limits>
#include <random>
#include <vector>

#include "common.hpp"

#define THREEPOINT_INSTANTIATE(T, N)                    \
  template struct threepoint::point<T, N>;              \
  template struct threepoint::hermite_segment<T, N>;    \
  template struct threepoint::end_condition<T, N>;      \
  template class threepoint::curve<T, N>;               \
  template struct threepoint::spline<T, N>;

THREEPOINT_INSTANTIATE(float, 1)
THREEPOINT_INSTANTIATE(float, 2)
THREEPOINT_INSTANTIATE(float, 3)
THREEPOINT_INSTANTIATE(float, 4)
THREEPOINT_INSTANTIATE(double, 1)
THREEPOINT_INSTANTIATE(double, 2)
THREEPOINT_INSTANTIATE(double, 3)
THREEPOINT_INSTANTIATE(double, 4)

namespace {
using namespace threepoint;

template <class T, int N>
void smoke() {
  for (tangent_rule rule : {tangent_rule::three_point, tangent_rule::catmull_rom}) {
    spline<T, N> g;
    g.rule = rule;
    for (int i = 0; i < 5; ++i) {
      point<T, N> p{};
      for (int k = 0; k < N; ++k) p[k] = static_cast<T>((i * (k + 2)) % 7) - T(3);
      g.points.push_back(p);
    }
    for (const auto& param : {parameterization<T>::uniform(T(0.5)), parameterization<T>::centripetal(),
                              parameterization<T>::timestamps({0, 1, 3, 4, 6})}) {
      g.param = param;
      const curve<T, N> c = g.build();
      for (std::size_t j = 0; j < g.points.size(); ++j)
        EXPECT_LE(max_abs(c(c.knots()[j]) - g.points[j]), T(4) * std::numeric_limits<T>::epsilon() * T(8));
      std::vector<T> buf(c.sample_count(7) * N);
      EXPECT_EQ(c.sample(7, buf.data(), buf.size()), status::ok);
      for (std::size_t r = 0; r < c.size(); ++r) EXPECT_GE(c.max_chord_deviation(r).distance, T(0));
    }
  }
}

TEST(Instantiate, AllScalarsAndDims) {
  smoke<float, 1>(); smoke<float, 2>(); smoke<float, 3>(); smoke<float, 4>();
  smoke<double, 1>(); smoke<double, 2>(); smoke<double, 3>(); smoke<double, 4>();
}
}  // namespace

namespace {
using namespace threepoint;

// sample() computes in vectors whose lanes hold parts of several points (curve.hpp,
// rows_horner): every scalar, dimension, derivative and number of points per segment, with an
// output that is not vector-aligned, must give each segment's own values.
template <class T, int N>
void sample_lanes(std::mt19937_64& rng, std::size_t points, const std::vector<std::size_t>& pers, int offset) {
  spline<T, N> g;
  g.points = tpt::random_points<T, N>(rng, points);
  g.param = parameterization<T>::centripetal();
  const curve<T, N> c = g.build();
  for (std::size_t per : pers)
    for (int d = 0; d <= 2; ++d) {
      std::vector<T> buf(c.sample_count(per) * N + std::size_t(offset), std::numeric_limits<T>::quiet_NaN());
      T* out = buf.data() + offset;
      ASSERT_EQ(c.sample(per, out, buf.size() - std::size_t(offset), d), status::ok);
      const T step = T(1) / static_cast<T>(per);
      for (std::size_t r = 0; r < c.size(); ++r) {
        const auto& s = c.segments()[r];
        // the scale of this segment's values: the rounding of each value is a few ulps of it
        const T scale = max_abs(s.derivative_at(0, d)) + max_abs(s.derivative_at(T(0.5), d)) + max_abs(s.derivative_at(1, d));
        for (std::size_t i = 0; i < per; ++i) {
          const auto want = s.derivative_at(static_cast<T>(i) * step, d);
          for (int k = 0; k < N; ++k)
            ASSERT_NEAR(out[(r * per + i) * N + k], want[k], T(16) * std::numeric_limits<T>::epsilon() * scale)
                << "per " << per << " derivative " << d << " segment " << r << " point " << i << " coordinate " << k;
        }
      }
      const auto last = c.segments().back().derivative_at(1, d);  // the end point: w = 1 of the last segment
      for (int k = 0; k < N; ++k) EXPECT_EQ(out[c.size() * per * N + k], last[k]);
    }
}

template <class T, int N>
void sample_lanes_all(std::mt19937_64& rng) {
  const std::vector<std::size_t> pers = {1, 2, 3, 4, 5, 7, 8, 9, 15, 16, 17, 31, 32, 33, 48, 63, 64, 65, 100, 257};
  for (int offset : {0, 1}) sample_lanes<T, N>(rng, 9, pers, offset);
  // beyond streaming_store_bytes (8 MiB): the non-temporal path through the tile, with segments
  // that do not fit one tile (per 2000) and segments that share one (per 7)
  const std::size_t values = (std::size_t(9) << 20) / sizeof(T), per = values / N / 200 + 1;
  sample_lanes<T, N>(rng, 201, {per}, 1);
  sample_lanes<T, N>(rng, 201 * per / 7 + 2, {7}, 0);
  sample_lanes<T, N>(rng, 201 * per / 2000 + 2, {2000}, 1);
}

TEST(Instantiate, SampleEveryLanePattern) {
  std::mt19937_64 rng(tpt::g_seed + 77);
  sample_lanes_all<float, 1>(rng); sample_lanes_all<float, 2>(rng); sample_lanes_all<float, 3>(rng); sample_lanes_all<float, 4>(rng);
  sample_lanes_all<double, 1>(rng); sample_lanes_all<double, 2>(rng); sample_lanes_all<double, 3>(rng); sample_lanes_all<double, 4>(rng);
}
}  // namespace
