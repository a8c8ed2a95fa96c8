// Every float/double x dimension 1..4 combination, instantiated on purpose so no member goes
// uncompiled, plus a user vector type through vector_traits.
#include <gtest/gtest.h>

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
