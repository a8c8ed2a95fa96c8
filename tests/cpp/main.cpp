// Test main: GoogleTest plus --seed=N and --count=N for the seeded random tests
// (also THREEPOINT_SEED / THREEPOINT_COUNT in the environment). A short run by default.
#include <gtest/gtest.h>

#include <cstdlib>
#include <cstring>
#include <string>

#include "common.hpp"

namespace tpt {
std::uint64_t g_seed = 12345;
int g_count = 40;
}  // namespace tpt

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  if (const char* s = std::getenv("THREEPOINT_SEED")) tpt::g_seed = std::strtoull(s, nullptr, 10);
  if (const char* s = std::getenv("THREEPOINT_COUNT")) tpt::g_count = std::atoi(s);
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a.rfind("--seed=", 0) == 0) tpt::g_seed = std::strtoull(a.c_str() + 7, nullptr, 10);
    else if (a.rfind("--count=", 0) == 0) tpt::g_count = std::atoi(a.c_str() + 8);
    else {
      std::fprintf(stderr, "unknown argument %s (use --seed=N --count=N)\n", a.c_str());
      return 2;
    }
  }
  std::printf("threepoint tests: seed=%llu count=%d\n", static_cast<unsigned long long>(tpt::g_seed), tpt::g_count);
  return RUN_ALL_TESTS();
}
