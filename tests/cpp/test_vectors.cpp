// The shared golden vectors (tests/vectors/*.json, written by reference/generate.py at 50 digits),
// in double (1e-12 relative to the segment's scale) and float (1e-5).
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <string>

#include "common.hpp"

namespace {
using json = nlohmann::json;
using namespace threepoint;
using tpt::pt;

json load(const std::string& name) {
  std::ifstream f(std::string(THREEPOINT_VECTORS_DIR) + "/" + name);
  if (!f) throw std::runtime_error("cannot open tests/vectors/" + name);
  return json::parse(f);
}

// Non-finite numbers are written as the strings "nan", "inf", "-inf" (reference/README.md).
double num(const json& j) {
  if (j.is_string()) {
    const std::string s = j.get<std::string>();
    if (s == "nan") return std::numeric_limits<double>::quiet_NaN();
    if (s == "inf") return std::numeric_limits<double>::infinity();
    if (s == "-inf") return -std::numeric_limits<double>::infinity();
    throw std::runtime_error("bad number string " + s);
  }
  return j.get<double>();
}

template <class T, int N>
pt<T, N> to_pt(const json& j) {
  pt<T, N> p{};
  for (int i = 0; i < N; ++i) p[i] = static_cast<T>(num(j.at(static_cast<std::size_t>(i))));
  return p;
}

template <class T>
parameterization<T> param_of(knot_rule rule, const json& j) {
  std::vector<T> v;
  if (!j.is_array()) return {rule, {static_cast<T>(num(j))}, false};
  for (const auto& x : j) v.push_back(static_cast<T>(num(x)));
  return {rule, v, rule != knot_rule::times};
}

template <class T>
std::vector<T> values(const json& j) {
  std::vector<T> v;
  if (j.is_array())
    for (const auto& x : j) v.push_back(static_cast<T>(num(x)));
  else
    v.push_back(static_cast<T>(num(j)));
  return v;
}

template <class T, int N>
end_condition<T, N> to_end(const json& c, const json& key) {
  if (!c.contains(key)) return end_condition<T, N>::extend();
  const json& e = c.at(key);
  const std::string kind = e.at("kind");
  if (kind == "zero") return end_condition<T, N>::at_rest();
  if (kind == "tangent") return end_condition<T, N>::given(to_pt<T, N>(e.at("tangent")));
  return end_condition<T, N>::extend();
}

template <class T, int N>
spline<T, N> generator_of(const json& c) {
  spline<T, N> g;
  for (const auto& p : c.at("points")) g.points.push_back(to_pt<T, N>(p));
  g.rule = c.at("method") == "tps" ? tangent_rule::three_point : tangent_rule::catmull_rom;
  const std::string k = c.at("knots");
  if (k == "uniform") g.param = param_of<T>(knot_rule::uniform, c.at("alpha"));
  else if (k == "power") g.param = param_of<T>(knot_rule::power, c.at("beta"));
  else g.param = param_of<T>(knot_rule::times, c.at("times"));
  g.start = to_end<T, N>(c, "start");
  g.end = to_end<T, N>(c, "end");
  return g;
}

template <class T, int N>
void check_case(const json& c, double rtol) {
  const std::string name = c.at("name");
  SCOPED_TRACE(name + (sizeof(T) == 4 ? " [float]" : " [double]"));
  const curve<T, N> cv = generator_of<T, N>(c).build();
  const json& kv = c.at("knot_values");
  ASSERT_EQ(cv.knots().size(), kv.size());
  for (std::size_t j = 0; j < kv.size(); ++j) {
    const double k = num(kv[j]);
    EXPECT_NEAR(static_cast<double>(cv.knots()[j]), k, rtol * (1 + std::fabs(k)) * static_cast<double>(kv.size()))
        << "knot " << j;
  }
  // per segment, the largest tolerance of its samples (a knot's other one-sided value is judged
  // with the tolerance of the segment it belongs to)
  std::vector<std::array<double, 3>> seg_tol(cv.size(), {0.0, 0.0, 0.0});
  for (const auto& s : c.at("samples")) {
    const auto tol = values<double>(s.at("tol"));
    auto& st = seg_tol[s.at("segment").get<std::size_t>()];
    for (std::size_t q = 0; q < 3; ++q) st[q] = std::max(st[q], tol[q]);
  }
  std::vector<double> seg_scale(cv.size(), 0.0);
  for (std::size_t r = 0; r < cv.size(); ++r) seg_scale[r] = seg_tol[r][0];
  for (const auto& s : c.at("samples")) {
    const double t = num(s.at("t"));
    const auto tol = values<double>(s.at("tol"));
    const std::size_t seg = s.at("segment");
    const auto loc = cv.locate(static_cast<T>(t));
    const kinematics<T, N> k = cv.kinematics_unchecked(static_cast<T>(t));
    const char* what[3] = {"p", "d1", "d2"};
    const pt<T, N> got[3] = {k.position, k.velocity, k.acceleration};
    for (std::size_t q = 0; q < 3; ++q) {
      const pt<T, N> want = to_pt<T, N>(s.at(what[q]));
      const double err = static_cast<double>(tpt::dist_inf(got[q], want));
      bool ok = err <= rtol * tol[q] + std::numeric_limits<double>::min();
      if (!ok && q == 2 && s.contains("d2_left") && c.at("knots") == "power") {
        // at an interior knot the second derivative is two-valued (C1, not C2): computed power-rule
        // knots may put t on the other side; judge it by that segment's tolerance (uniform and
        // timed knots are exact, so there the assigned side must match)
        double other_tol = seg_tol[seg][2];
        for (std::size_t r = seg; r-- > 0;)  // nearest sampled (not skipped) segment on each side
          if (seg_tol[r][2] > 0) { other_tol = std::max(other_tol, seg_tol[r][2]); break; }
        for (std::size_t r = seg + 1; r < cv.size(); ++r)
          if (seg_tol[r][2] > 0) { other_tol = std::max(other_tol, seg_tol[r][2]); break; }
        for (const char* side : {"d2_left", "d2_right"})
          if (s.contains(side) && tpt::dist_inf(got[q], to_pt<T, N>(s.at(side))) <= rtol * other_tol) ok = true;
      } else if (q == 2 && s.at("at_knot").get<bool>() && !s.contains("d2_left") && loc.segment != seg &&
                 c.at("knots") != "power") {
        ADD_FAILURE() << "t=" << t << " located in segment " << loc.segment << ", reference says " << seg;
      }
      EXPECT_TRUE(ok) << what[q] << " at t=" << t << " (segment " << seg << ", w=" << num(s.at("w")) << "): error "
                      << err << " > " << rtol * tol[q];
    }
  }
  const json& dev = c.at("chord_deviation");
  const json& loop = c.at("loop_free");
  ASSERT_EQ(dev.size(), cv.size());
  for (std::size_t r = 0; r < cv.size(); ++r) {
    const auto d = cv.max_chord_deviation(r);
    EXPECT_NEAR(static_cast<double>(d.distance), num(dev[r]), rtol * seg_scale[r] + 1e-300) << "chord deviation " << r;
    if (c.at("method") == "tps" && num(dev[r]) > 0) {
      EXPECT_NEAR(static_cast<double>(d.w), 1.0 / 3.0, 1e-6);
    }
    EXPECT_EQ(cv.loop_free(r), loop[r].get<bool>()) << "loop guarantee of segment " << r;
  }
}

template <class T>
void check_dim(const json& c, double rtol) {
  switch (c.at("dim").get<int>()) {
    case 1: return check_case<T, 1>(c, rtol);
    case 2: return check_case<T, 2>(c, rtol);
    case 3: return check_case<T, 3>(c, rtol);
    case 4: return check_case<T, 4>(c, rtol);
    default: FAIL() << "unsupported dim";
  }
}

void run_file(const std::string& file) {
  const json v = load(file);
  ASSERT_EQ(v.at("format"), 1);
  const double r64 = v.at("tolerance").at("float64"), r32 = v.at("tolerance").at("float32");
  ASSERT_LE(r64, 1e-12) << "the double tolerance of the contract is 1e-12";
  ASSERT_LE(r32, 1e-5) << "the float tolerance of the contract is 1e-5";
  std::size_t n64 = 0, n32 = 0;
  for (const auto& c : v.at("cases")) {
    const auto dt = c.at("dtypes");
    if (std::find(dt.begin(), dt.end(), "float64") != dt.end()) {
      check_dim<double>(c, r64);
      ++n64;
    }
    if (std::find(dt.begin(), dt.end(), "float32") != dt.end()) {
      check_dim<float>(c, r32);
      ++n32;
    }
  }
  EXPECT_GT(n64, 20u);
  EXPECT_GT(n32, 10u);
}

TEST(Vectors, ThreePoint) { run_file("tps.json"); }
TEST(Vectors, CatmullRom) { run_file("catmull_rom.json"); }

template <int N>
void check_error(const json& c, const std::string& expected) {
  // C++ types fix the dimension, so rows of another length never reach the library here.
  for (const auto& p : c.at("points"))
    if (p.size() != static_cast<std::size_t>(N)) return;
  for (const char* key : {"start", "end"})
    if (c.contains(key) && c.at(key).contains("tangent") && c.at(key).at("tangent").size() != static_cast<std::size_t>(N))
      return;
  try {
    generator_of<double, N>(c).build();
    ADD_FAILURE() << "accepted bad input " << c.at("name");
  } catch (const invalid_input& e) {
    EXPECT_STREQ(to_string(e.code()), expected.c_str()) << c.at("name") << ": " << e.what();
    EXPECT_NE(std::string(e.what()).find("threepoint:"), std::string::npos);
  }
}

TEST(Vectors, Errors) {
  const json v = load("errors.json");
  std::size_t n = 0;
  for (const auto& c : v.at("cases")) {
    SCOPED_TRACE(c.at("name").get<std::string>());
    const std::string expected = c.at("error");
    const int dim = c.at("points").empty() ? 2 : static_cast<int>(c.at("points")[0].size());
    if (dim == 1) check_error<1>(c, expected);
    else if (dim == 2) check_error<2>(c, expected);
    else check_error<3>(c, expected);
    ++n;
  }
  EXPECT_GE(n, 10u);
}
}  // namespace
