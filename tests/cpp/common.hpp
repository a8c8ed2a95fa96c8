// Shared helpers for the C++ tests.
#pragma once

#include <threepoint/threepoint.hpp>

#include <cstdint>
#include <random>
#include <vector>

namespace tpt {
extern std::uint64_t g_seed;
extern int g_count;

template <class T, int N>
using pt = threepoint::point<T, N>;

template <class T, int N>
pt<T, N> random_point(std::mt19937_64& rng, T lo = -10, T hi = 10) {
  std::uniform_real_distribution<double> u(static_cast<double>(lo), static_cast<double>(hi));
  pt<T, N> p{};
  for (int i = 0; i < N; ++i) p[i] = static_cast<T>(u(rng));
  return p;
}

template <class T, int N>
std::vector<pt<T, N>> random_points(std::mt19937_64& rng, std::size_t n) {
  std::vector<pt<T, N>> v(n);
  for (auto& p : v) p = random_point<T, N>(rng);
  return v;
}

// max |a_i - b_i|, and NaN if a difference is NaN (max_abs passes over NaN, which would let a NaN
// result pass a test's bound).
template <class T, int N>
T dist_inf(const pt<T, N>& a, const pt<T, N>& b) {
  return threepoint::largest_magnitude(a - b);
}

}  // namespace tpt
