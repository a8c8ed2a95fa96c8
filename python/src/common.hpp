// Shared by the binding translation units: array conversion, dispatch on (scalar, dim), errors.
// No spline math here: every curve value comes from include/threepoint/.
#pragma once

#include <nanobind/nanobind.h>
#include <nanobind/ndarray.h>
#include <nanobind/stl/optional.h>
#include <nanobind/stl/pair.h>
#include <nanobind/stl/string.h>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <new>
#include <string>
#include <type_traits>
#include <vector>

#include <threepoint/threepoint.hpp>

namespace tpy {

namespace nb = nanobind;
namespace tp = threepoint;

// Any CPU array: dtype, shape and strides are checked by hand so that the messages name the argument.
using any_array = nb::ndarray<nb::ro, nb::device::cpu>;

// The largest dimension bound (points of 1 to 4 coordinates).
inline constexpr int max_dim = 4;

template <class T>
struct scalar_tag {
  using type = T;
};
template <int N>
using dim_tag = std::integral_constant<int, N>;

// Calls f(scalar_tag<T>{}, dim_tag<N>{}) for T = float (f32) or double, N = dim in 1..4.
template <class F>
decltype(auto) dispatch(bool f32, int dim, F&& f) {
  if (f32) {
    switch (dim) {
      case 1: return f(scalar_tag<float>{}, dim_tag<1>{});
      case 2: return f(scalar_tag<float>{}, dim_tag<2>{});
      case 3: return f(scalar_tag<float>{}, dim_tag<3>{});
      default: return f(scalar_tag<float>{}, dim_tag<4>{});
    }
  }
  switch (dim) {
    case 1: return f(scalar_tag<double>{}, dim_tag<1>{});
    case 2: return f(scalar_tag<double>{}, dim_tag<2>{});
    case 3: return f(scalar_tag<double>{}, dim_tag<3>{});
    default: return f(scalar_tag<double>{}, dim_tag<4>{});
  }
}

// ---- errors ---------------------------------------------------------------------------------
// threepoint::invalid_input becomes threepoint.InvalidInput (a ValueError with a `status` attribute).
[[noreturn]] inline void fail(tp::status s, const std::string& msg) { throw tp::invalid_input(s, msg); }
// A status of a real-time call, with the status name appended: "... [not_finite]".
[[noreturn]] inline void fail_status(tp::status s, const std::string& msg) {
  fail(s, msg + " [" + tp::to_string(s) + "]");
}
[[noreturn]] inline void type_fail(const std::string& msg) { throw nb::type_error(msg.c_str()); }

std::string dtype_name(const nb::dlpack::dtype& dt);
std::string shape_string(const any_array& a);
std::string number(double x);  // shortest round-trip form, for messages

inline bool is_f64(const any_array& a) { return a.dtype() == nb::dtype<double>(); }
inline bool is_f32(const any_array& a) { return a.dtype() == nb::dtype<float>(); }

// The scalar of a float32 or float64 array; anything else is a TypeError naming `name`.
inline bool require_float(const any_array& a, const char* name) {
  if (is_f64(a)) return false;
  if (is_f32(a)) return true;
  type_fail(std::string(name) + ": dtype " + dtype_name(a.dtype()) + " is not supported; pass float64 or float32");
}

// What becomes of a finite value beyond T's range (float32 only): data (points, times) is refused
// rather than turned into an infinity; a parameter t saturates to the largest finite T, so that
// the outside= policy decides (clamp it, or name it out of the domain).
enum class beyond { refuse, saturate };

// x as T (see beyond).
template <class T>
inline T narrow(double x, const char* name, beyond b = beyond::refuse) {
  const T v = static_cast<T>(x);
  if (std::isinf(v) && std::isfinite(x) && b == beyond::saturate)
    return std::copysign(std::numeric_limits<T>::max(), v);
  if (std::isinf(v) && std::isfinite(x))
    fail(tp::status::not_finite, std::string(name) + ": " + number(x) + " does not fit in float32 (largest " +
                                     number(double(std::numeric_limits<T>::max())) + "); pass float64 [not_finite]");
  return v;
}

// Element (i) or (i, j) of a float32/float64 array with any strides, as T.
template <class T>
inline T element(const any_array& a, bool f32, const char* name, std::size_t i, std::size_t j = 0,
                 beyond b = beyond::refuse) {
  const std::int64_t off = static_cast<std::int64_t>(i) * a.stride(0) +
                           (a.ndim() > 1 ? static_cast<std::int64_t>(j) * a.stride(1) : 0);
  if (f32) return static_cast<T>(static_cast<const float*>(a.data())[off]);
  return narrow<T>(static_cast<const double*>(a.data())[off], name, b);
}

// Points: shape (n, N), float32 or float64 of the expected kind, any strides (copied once).
template <class T, int N>
std::vector<tp::point<T, N>> read_points(const any_array& a, const char* name) {
  const bool f32 = require_float(a, name);
  if (a.ndim() != 2 || a.shape(1) != static_cast<std::size_t>(N))
    throw nb::value_error((std::string(name) + ": expected shape (n, " + std::to_string(N) + "), got " +
                           shape_string(a)).c_str());
  std::vector<tp::point<T, N>> pts(a.shape(0));
  for (std::size_t i = 0; i < pts.size(); ++i)
    for (int j = 0; j < N; ++j) pts[i].v[j] = element<T>(a, f32, name, i, static_cast<std::size_t>(j));
  return pts;
}

// One point: shape (N,).
template <class T, int N>
tp::point<T, N> read_point(const any_array& a, const char* name) {
  const bool f32 = require_float(a, name);
  if (a.ndim() != 1 || a.shape(0) != static_cast<std::size_t>(N))
    throw nb::value_error((std::string(name) + ": expected shape (" + std::to_string(N) + ",), got " +
                           shape_string(a)).c_str());
  tp::point<T, N> p{};
  for (int j = 0; j < N; ++j) p.v[j] = element<T>(a, f32, name, static_cast<std::size_t>(j));
  return p;
}

// A 1-D array of values (parameters, times), any strides (copied once).
template <class T>
std::vector<T> read_values(const any_array& a, const char* name, beyond b = beyond::refuse) {
  const bool f32 = require_float(a, name);
  if (a.ndim() != 1)
    throw nb::value_error((std::string(name) + ": expected a 1-D array, got shape " + shape_string(a)).c_str());
  std::vector<T> v(a.shape(0));
  for (std::size_t i = 0; i < v.size(); ++i) v[i] = element<T>(a, f32, name, i, 0, b);
  return v;
}

// A new numpy array that owns its buffer; `data` points into it.
template <class T>
nb::object new_array(std::initializer_list<std::size_t> shape, T*& data) {
  std::size_t n = 1;
  for (std::size_t s : shape) {
    if (s != 0 && n > std::size_t(PTRDIFF_MAX) / sizeof(T) / s) throw std::bad_alloc();  // numpy's MemoryError
    n *= s;
  }
  T* buf = new T[n == 0 ? 1 : n];  // not zero-filled: every caller writes all of it
  nb::capsule owner(buf, [](void* p) noexcept { delete[] static_cast<T*>(p); });
  data = buf;
  return nb::cast(nb::ndarray<nb::numpy, T>(buf, shape.size(), shape.begin(), owner));
}

// End condition from its Python spelling: "extend", "zero" or "tangent" with a vector.
template <class T, int N>
tp::end_condition<T, N> end_of(const std::string& kind, const any_array* tangent, const char* name) {
  if (kind == "extend") return tp::end_condition<T, N>::extend();
  if (kind == "zero") return tp::end_condition<T, N>::at_rest();
  if (kind == "tangent") {
    if (tangent == nullptr) throw nb::value_error((std::string(name) + ": a tangent end needs a vector").c_str());
    return tp::end_condition<T, N>::given(read_point<T, N>(*tangent, name));
  }
  throw nb::value_error((std::string(name) + ": must be 'extend', 'zero' or a tangent vector, got '" + kind + "'").c_str());
}

inline tp::tangent_rule rule_of(const std::string& method) {
  if (method == "tps") return tp::tangent_rule::three_point;
  if (method == "catmull_rom") return tp::tangent_rule::catmull_rom;
  throw nb::value_error(("method: must be 'tps' or 'catmull_rom', got '" + method + "'").c_str());
}

// per_segment within curve::max_per_segment(): beyond it the output would not fit in memory.
template <class C>
void check_per_segment(const C& c, std::size_t per) {
  if (per > c.max_per_segment())
    throw nb::value_error(("per_segment: at most " + std::to_string(c.max_per_segment()) + " for " +
                           std::to_string(c.size()) + " segments (beyond it the output cannot be addressed), got " +
                           std::to_string(per)).c_str());
}

inline int check_derivative(int d) {
  if (d < 0 || d > 2) throw nb::value_error(("derivative: must be 0, 1 or 2, got " + std::to_string(d)).c_str());
  return d;
}

void bind_curve(nb::module_& m);
void bind_stream(nb::module_& m);

}  // namespace tpy
