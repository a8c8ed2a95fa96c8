// Adapter: Eigen fixed-size column vectors (Eigen::Matrix<T, N, 1>) as threepoint points.
#pragma once

#include <Eigen/Core>

#include "../point.hpp"

namespace threepoint {
template <class T, int N, int Options, int MaxRows, int MaxCols>
struct vector_traits<Eigen::Matrix<T, N, 1, Options, MaxRows, MaxCols>, std::enable_if_t<(N > 0)>> {
  using V = Eigen::Matrix<T, N, 1, Options, MaxRows, MaxCols>;
  using scalar = T;
  static constexpr int dim = N;
  static T get(const V& v, int i) noexcept { return v(i); }
  static V make(const point<T, N>& p) noexcept {
    V v;
    for (int i = 0; i < N; ++i) v(i) = p.v[i];
    return v;
  }
};
}  // namespace threepoint
