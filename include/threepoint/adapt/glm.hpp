// Adapter: glm::vec<N, T, Q> as threepoint points.
#pragma once

#include <glm/glm.hpp>

#include "../point.hpp"

namespace threepoint {
template <glm::length_t N, class T, glm::qualifier Q>
struct vector_traits<glm::vec<N, T, Q>> {
  using V = glm::vec<N, T, Q>;
  using scalar = T;
  static constexpr int dim = static_cast<int>(N);
  static T get(const V& v, int i) noexcept { return v[static_cast<glm::length_t>(i)]; }
  static V make(const point<T, static_cast<int>(N)>& p) noexcept {
    V v;
    for (int i = 0; i < dim; ++i) v[static_cast<glm::length_t>(i)] = p.v[i];
    return v;
  }
};
}  // namespace threepoint
